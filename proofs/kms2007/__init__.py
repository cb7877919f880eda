"""Claims of kms2007 (Kapelyukhin, Malozemov, Sergeev: Bézier surfaces on a triangle, 2007)."""

TITLE = "Kapelyukhin, Malozemov, Sergeev: Bézier surfaces on a triangle. Reparametrization (2007)"
#: the modules holding ``CLAIMS``, in the order of the text
PARTS = ("sec1", "sec2", "sec3", "sec4", "sec5")
