"""jaklic2013 Poglavje 6 (blossoms in R^m, Izrek 20-23, Lema 1-3, (6.1)-(6.9)): every claim gets
its expected verdict; the two printed errata (the normalization of B_alpha, the splitting formula
with beta < alpha) are refuted by separating counterexamples and corrected; the exact
linear-algebra iff is not vacuous (it rejects conditions that are too weak); the reading of the
missing Slika 6.1 has the properties the text needs."""

from __future__ import annotations

import random
from fractions import Fraction

import pytest
from expected import assert_expected, chapter, recorded

from casteljau.runner.engine import Config, run_claim
from casteljau.runner.registry import by_id
from casteljau.strategies.simplex import (
    Facts,
    SameSubspace,
    common_vertices,
    diagonal_injective,
    is_affine,
    is_symmetric,
    sigma,
)

#: Poglavje 6, one module per section over ch6_common
mod = chapter("ch6_common", "ch6_0", "ch6_1", "ch6_2")

CFG = Config(max_n=3, digits=30, jobs=1)
BY_ID = {c.id: c for c in mod.CLAIMS}
REQUIRED = ["eq6.1", "eq6.2", "eq6.3", "eq6.4", "eq6.5", "eq6.6", "eq6.7", "eq6.8", "eq6.9",
            "thm20", "thm21", "thm22", "thm23", "lemma1", "lemma3"]


@pytest.fixture(scope="module")
def records():
    """In this process, in the order of the text (as in test_jaklic2013_ch3_rational): the
    condition families of the iff claims are built once and shared between claims."""
    out = recorded(mod.CLAIMS)
    return {c.id: out[c.id] if c.id in out else run_claim(c, CFG) for c in mod.CLAIMS}


@pytest.mark.parametrize("claim", mod.CLAIMS, ids=lambda c: c.id)
def test_expected_verdict(claim, records):
    rec = records[claim.id]
    assert_expected(claim, rec)
    if claim.expect.value == "REFUTED":
        cex = rec["counterexample"]
        assert cex is not None and cex["lhs"] != cex["rhs"]
        assert claim.corrected_by in BY_ID
        assert BY_ID[claim.corrected_by].corrects == claim.id
        assert rec["evidence"]["numeric"]["ok"] is False  # the numeric check separates too


def test_ids_unique_registered_and_complete():
    ids = [c.id for c in mod.CLAIMS]
    assert len(ids) == len(set(ids))
    for label in REQUIRED:
        assert f"jaklic2013:{label}" in BY_ID
    assert by_id("jaklic2013:thm23").id == "jaklic2013:thm23"
    for label in ids:  # the module docstring lists every id in order
        assert f"``{label.split(':', 1)[1]}``" in mod.__doc__


def test_general_claims_are_the_sum_algebra_ones():
    general = {c.id for c in mod.CLAIMS if c.expect.value == "PROVED_GENERAL"}
    assert general == {"jaklic2013:eq6.6/m1-general", "jaklic2013:eq6.6/m2-general"}


def test_iff_claims_have_numeric_checks():
    for c in mod.CLAIMS:
        if isinstance(c.strategy, SameSubspace):
            assert c.strategy.numeric_check is not None


def test_bernstein_as_printed_fails_at_degree_zero_and_three(records):
    rec = records["jaklic2013:bform/bernstein"]
    assert rec["counterexample"]["n"] == 0
    assert Fraction(rec["counterexample"]["lhs"]) == 0
    # and at n = 3 the printed normalization sums to 1/2: (3/3!) (sum lambda)^3
    (tot, one), *_ = mod._b_bern_printed(3)
    import sympy as sp

    assert sp.expand(tot) == sp.Rational(1, 2) and one == 1


def test_split_as_printed_misses_beta_equal_alpha(records):
    import sympy as sp

    x1, x2 = sp.symbols("x1 x2")
    lhs = sigma((1,), [(x1,), (x2,)])
    rhs = sigma((0,), [(x1,)]) * sigma((1,), [(x2,)])  # beta < alpha = 1: only beta = 0
    assert sp.expand(lhs - rhs) == x1
    rec = records["jaklic2013:sigma/split"]
    assert rec["counterexample"]["n"] == 2


def _weak(pa, pb, K, k_, n, r):
    """Izrek 21 with one free argument too few (r - 1 of them): too weak for C^r when r >= 1."""
    return mod.spec_thm21(pa, pb, K, r - 1, n)


def test_iff_strategy_rejects_too_weak_conditions():
    geo = [g for g in mod.GEOMS if g[0] == "m=2, k=1"]
    strat = SameSubspace(mod._pair_cases(mod._CR, _weak, geoms=geo, rmin=1, nmax={2: 2}), "iff",
                         "weak")
    claim = BY_ID["jaklic2013:thm21"]
    out = strat.exact(claim, 2, random.Random(1))
    assert out.status == "refuted" and out.counterexample["lhs"] != out.counterexample["rhs"]


def test_eq69_at_one_order_only_is_not_sufficient():
    strat = SameSubspace(mod._pair_cases(mod._CR, mod._E69, geoms=mod.KM1, rmin=1, nmax={1: 2, 2: 2}),
                         "iff", "(6.9) at order r alone")
    out = strat.exact(BY_ID["jaklic2013:eq6.9"], 2, random.Random(2))
    assert out.status == "refuted"


def test_uniqueness_certificate_and_predicates():
    ok, text = diagonal_injective(3, 2)
    assert ok and "10 symmetry classes" in text
    import sympy as sp

    x, y = sp.symbols("x y")
    assert is_affine(2 * x - y + 3, (x, y)) and not is_affine(x * y, (x, y))
    assert not is_symmetric(x, [(x,), (y,)]) and is_symmetric(x + y, [(x,), (y,)])


def test_facts_refute_a_false_statement():
    f = Facts(lambda n: [("false", n < 2, {"lhs": "1", "rhs": "0"})], "demo", lo=0, hi=3)
    out = f.exact(None, 3, random.Random(0))
    assert out.status == "refuted" and out.counterexample["n"] == 2


def test_type1_reading_of_slika_6_1():
    ex = mod.TYPE1_EX
    tris = mod.type1(4, 4)
    for t in ex.values():
        assert any(set(t) == set(s) for s in tris)  # all five are triangles of the triangulation
    assert not common_vertices(ex["T1"], ex["T2"]) and not common_vertices(ex["T1"], ex["T3"])
    assert set(common_vertices(ex["T1"], ex["T'"])) == {(1, 0), (1, 1)}
    assert common_vertices(ex["T'"], ex["T2"]) == [(2, 1)]
    assert common_vertices(ex["T1"], ex["T''"]) == [(1, 1)]
    assert common_vertices(ex["T''"], ex["T3"]) == [(2, 2)]
    idx = {k: next(q for q, s in enumerate(tris) if set(s) == set(t)) for k, t in ex.items()}
    L = mod.rings(tris, idx["T1"], 2)
    assert idx["T'"] in L[1] and idx["T''"] in L[1]
    assert idx["T2"] in L[2] and idx["T3"] in L[2]
    assert idx["T1"] in L[2]  # L_k removes only L_(k-1), as printed
