"""Claims of gms2006 (Grigoriev, Malozemov, Sergeev: can a circle be built with Bézier curves?)."""

TITLE = "Grigoriev, Malozemov, Sergeev: Can a circle be built with Bézier curves? (2006)"
#: the modules holding ``CLAIMS``, in the order of the text
PARTS = ("sec1", "sec2", "sec3", "sec4")
