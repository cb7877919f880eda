"""Claims of jaklic2013 (G. Jaklič, lecture notes on curves and surfaces in CAGD, 2013)."""

TITLE = "Jaklič: Curves and surfaces in computer-aided geometric design (lecture notes, 2013)"
#: the modules holding ``CLAIMS``, in the order of the text
PARTS = ("ch2", "ch3_bernstein", "ch3_blossom", "ch3_rational", "ch4", *(f"ch5_{k}" for k in range(1, 11)),
         "ch6")
