"""Claims of gms2006 (Grigoriev, Malozemov, Sergeev: can a circle be built with Bézier curves?)."""
