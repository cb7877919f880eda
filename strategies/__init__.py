"""Proof strategies: untrusted search.  A strategy holds a claim's statement and finds the
certificate the kernel checks (:mod:`.kernel_bridge`, :mod:`.trace`); the numeric cross-check
(:mod:`.numcheck`) samples the claim's declared domain; :mod:`.context` is what a strategy may
read of the run.

* :mod:`.core` -- identities, sums, telescoping, sets, maps, positivity, definitions;
* :mod:`.rational` -- rational curves, signs, sums of squares, deductions, conjunctions;
* :mod:`.affine_sums` -- affine combinations with a symbolic number of points;
* :mod:`.bernstein` -- induction, sums over several indices, products of nonnegative factors;
* :mod:`.blossom` -- fixed-degree derivatives, blossoms, limits;
* :mod:`.per_degree` -- identities built per fixed degree, solution sets;
* :mod:`.tensor` -- exact polynomials over the points of a tensor net, pair checks;
* :mod:`.triangular` -- row spaces and witnesses of triangular patches;
* :mod:`.simplex` -- B-forms on an m-simplex, facts per degree, equal subspaces.
"""
