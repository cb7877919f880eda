"""Claims of jaklic2013 (G. Jaklič, lecture notes on curves and surfaces in CAGD, 2013)."""
