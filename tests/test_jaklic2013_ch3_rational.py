"""jaklic2013 §3.11-3.18 (Izrek 11-14, rational curves, composite curves): every claim gets its
expected verdict; the two printed errata are refuted by separating counterexamples; the exact
helpers (root counting, the linear-algebra iff) are not vacuous."""

from __future__ import annotations

import random
from fractions import Fraction

import sympy as sp
from expected import chapter, verdict_tests

from casteljau.runner.engine import Config, run_claim
from casteljau.runner.registry import by_id
from casteljau.strategies.per_degree import (
    PerDegree,
    SolutionSetsEqual,
    curve_crossings,
    distinct_roots,
    elevate,
    numeric_pairs,
    polygon_crossings,
)

#: §3.11-3.18, one module per section over ch3_rational_common
mod = chapter("ch3_rational_common", "ch3_11", "ch3_12", "ch3_14", "ch3_15", "ch3_16", "ch3_18",
              "ch3_11_converse")

CFG = Config(max_n=4, digits=30)
BY_ID = {c.id: c for c in mod.CLAIMS}


records, test_expected_verdict = verdict_tests(mod.CLAIMS, CFG)


def test_ids_unique_and_registered():
    ids = [c.id for c in mod.CLAIMS]
    assert len(ids) == len(set(ids))
    assert by_id("jaklic2013:thm14/only-if").id == "jaklic2013:thm14/only-if"


def test_eq3_42_counterexample_separates():
    rec = run_claim(BY_ID["jaklic2013:eq3.42"], CFG)
    cex = rec["counterexample"]
    # the kernel's counterexample: n = 0, the printed sum is empty (0), the right side b_0 != 0
    assert cex["n"] == 0 and Fraction(cex["lhs"]) == 0 and Fraction(cex["rhs"]) != 0


def test_eq3_55_counterexample_separates():
    rec = run_claim(BY_ID["jaklic2013:eq3.55"], CFG)
    cex = rec["counterexample"]
    assert Fraction(cex["lhs"]) != Fraction(cex["rhs"])
    assert rec["evidence"]["numeric"]["ok"] is False


def test_root_counting_is_exact():
    # (t - 1/3)(t - 1/2)^2 (t - 2): two distinct roots in (0, 1]
    t = sp.Symbol("t")
    p = sp.Poly(sp.expand((t - sp.Rational(1, 3)) * (t - sp.Rational(1, 2)) ** 2 * (t - 2)), t)
    coeffs = [Fraction(int(c.p), int(c.q)) for c in reversed(p.all_coeffs())]
    assert distinct_roots(coeffs, Fraction(0), Fraction(1)) == 2
    # coefficients 1, -1, 1: (1 - 2t)^2, one (double) root; 1, -2, 1: 6t^2 - 6t + 1, two roots
    assert curve_crossings([Fraction(1), Fraction(-1), Fraction(1)]) == 1
    assert curve_crossings([Fraction(1), Fraction(-2), Fraction(1)]) == 2
    assert polygon_crossings([Fraction(1), Fraction(-2), Fraction(1)]) == 2
    # coefficients 1, -1/4, 1: polygon crosses twice, curve never (2 - ... > 0)
    assert curve_crossings([Fraction(1), Fraction(-1, 4), Fraction(1)]) == 0
    assert elevate([Fraction(0), Fraction(1)]) == [Fraction(0), Fraction(1, 2), Fraction(1)]


def test_iff_strategy_detects_a_wrong_extrapolation_parameter():
    wrong = SolutionSetsEqual(
        mod.cr_conditions,
        lambda nn, r_: [mod.pts(2 * nn + 1)[nn + i_] - mod._ext(mod.pts(nn + 1), mod.h1 / mod.h0)[i_]
                        for i_ in range(r_ + 1)],
        mod.unknowns, lambda max_n: [(2, 1)], mod.POS, "only-if", "wrong t",
        numeric_pairs(lambda rng: []))
    out = wrong.exact(None, 2, random.Random(0))
    assert out.status == "refuted" and out.counterexample


def test_per_degree_refutes_a_false_identity():
    x = sp.Symbol("x")
    bad = PerDegree(lambda nn: [(sp.integrate(mod.B(0, nn, x), (x, 0, 1)), sp.Rational(1, nn + 2))],
                    "wrong integral", numeric_pairs(lambda rng: []))
    out = bad.exact(None, 2, random.Random(0))
    assert out.status == "refuted"
