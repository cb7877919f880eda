"""Claims of jaklic2013 (G. Jaklič, lecture notes on curves and surfaces in CAGD, 2013)."""

TITLE = "Jaklič: Curves and surfaces in computer-aided geometric design (lecture notes, 2013)"
#: the modules holding ``CLAIMS``, in the order of the text: one per section (``ch3_bernstein``
#: is §3.1-3.4, ``ch3_11_converse`` the converse of the Posledica of §3.11, checked last)
PARTS = (
    "ch2", "ch3_bernstein", *(f"ch3_{k}" for k in range(5, 12)), "ch3_12", "ch3_14", "ch3_15",
    "ch3_16", "ch3_18", "ch3_11_converse", *(f"ch4_1_{k}" for k in range(1, 9)),
    *(f"ch5_{k}" for k in range(1, 11)), "ch6_0", "ch6_1", "ch6_2",
)
