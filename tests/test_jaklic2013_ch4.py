"""jaklic2013 chapter 4 (tensor-product Bézier surfaces): every claim gets its expected verdict;
the printed r = 1 ratio of Izrek 15 is refuted by a separating counterexample; the exact
checks are not vacuous (wrong variants of (4.11), (4.13) and of the Izrek 15 row conditions are
refuted)."""

from __future__ import annotations

import random
from fractions import Fraction

import pytest
import sympy as sp
from expected import chapter, verdict_tests

from casteljau.runner.engine import Config, run_claim
from casteljau.strategies.core import SumIdentity
from casteljau.strategies.tensor import PairCheck
from casteljau.symbolic.functions import bern
from casteljau.symbolic.linear import LinearDomain
from casteljau.symbolic.sums import SumShapeError, differentiate

#: Poglavje 4 is one module per section (ch4_1_1 ... ch4_1_8) over ch4_common
mod = chapter("ch4_common", *(f"ch4_1_{k}" for k in range(1, 9)))

CFG = Config(max_n=3, digits=30)
BY_ID = {c.id: c for c in mod.CLAIMS}


records, test_expected_verdict = verdict_tests(mod.CLAIMS, CFG)


def test_ids_unique_and_in_order():
    ids = [c.id for c in mod.CLAIMS]
    assert len(ids) == len(set(ids))
    doc = mod.__doc__.replace("\n", " ")
    for c in mod.CLAIMS:
        assert f"``{c.id.removeprefix('jaklic2013:')}``" in doc
        assert c.corrects is None or c.corrects in BY_ID


def test_thm15_r1_counterexample_separates():
    rec = run_claim(BY_ID["jaklic2013:thm15/r1"], CFG)
    cex = rec["counterexample"]
    assert Fraction(cex["lhs"]) == Fraction(1, 2) and Fraction(cex["rhs"]) == Fraction(2, 3)
    assert rec["evidence"]["numeric"]["ok"] is False
    ok, text, _ = mod._r1_printed()
    assert not ok and "C^1: True" in text


def test_wrong_elevation_weights_refuted():
    i, j, m, n = mod.i, mod.j, mod.m, mod.n
    b, u, v = mod.b, mod.u, mod.v
    wrong = sp.Sum((i / (m + 1) * b[i, j] + (1 - i / (m + 1)) * b[i - 1, j]) * bern(i, m + 1, u)
                   * bern(j, n, v), (i, 0, m + 1), (j, 0, n))
    out = mod._sum_pairs(mod.S_MN, wrong, (u, v), cap=3).exact(None, 3, random.Random(0))
    assert out.status == "refuted" and out.counterexample == {"m": 0, "n": 0}


def test_wrong_derivative_factor_refuted():
    def check(a, cc):
        P, net = mod._ring(a, cc)
        x, y = P.var("u"), P.var("v")
        X = P.surface(net, x, y)
        for rr in range(a + 1):
            diffs = [[mod.delta_u(net, rr, p, q) for q in range(cc + 1)] for p in range(a - rr + 1)]
            if P.diff(X, "u", rr) != a**rr * P.surface(diffs, x, y):  # m^r instead of m!/(m-r)!
                return False, {"m": a, "n": cc, "r": rr}
        return True, None

    out = PairCheck(check, "", cap=3).exact(None, 3, random.Random(0))
    assert out.status == "refuted" and out.counterexample["r"] >= 2


def test_thm15_check_detects_swapped_interval_lengths():
    ok, _ = mod._thm15()(2, 1)
    assert ok
    P, net, X, Y = mod._patches(2, 1)
    # the r = 1 row condition with Δu_{I-1} and Δu_I exchanged is not a combination of the
    # surface condition: compare at a specific non-C^1 configuration through the exact forms
    g0, g1 = P.var("a0"), P.var("a1")
    wrong = g1 * (net[2][0] - net[1][0]) - g0 * (net[3][0] - net[2][0])
    right = g0 * (net[2][0] - net[1][0]) - g1 * (net[3][0] - net[2][0])
    diff = P.subs(P.diff(X, "u") - P.diff(Y, "u"), {"u": P.var("uI"), "v": P.const(0)})
    assert diff == 2 * right and diff != 2 * wrong


def test_termwise_derivative_not_vacuous():
    """The general proof of eq4.13/du rejects a wrong factor (m - 1 for m), and the termwise
    derivative refuses a product of two sums."""
    u, v, b, i, j, m, n = mod.u, mod.v, mod.b, mod.i, mod.j, mod.m, mod.n
    dom = LinearDomain((m, n), [m - 1, n])
    right = SumIdentity(differentiate(mod.S_MN, u), mod.DU1, (u, v), params=(m, n), param_domain=dom)
    assert right.prove(None).status == "proved"
    wrong = SumIdentity(differentiate(mod.S_MN, u), (m - 1) / m * mod.DU1, (u, v), params=(m, n),
                        param_domain=dom)
    assert wrong.prove(None).status != "proved"
    with pytest.raises(SumShapeError):
        differentiate(sp.Sum(b[i, 0] * bern(i, m, u), (i, 0, m)) * sp.Sum(bern(j, n, u), (j, 0, n)), u)


def test_no_cited_steps_left():
    """The linearity / distributivity steps are proved claims, not cited text."""
    for c in mod.CLAIMS:
        assert not getattr(c.strategy, "cited", ()), c.id


def test_chain_rule_factor_needed():
    """The chain-rule step is not vacuous: without the factor a of d/du (a (u - u_I) + c) the
    general proof fails and the flint expansion differs."""
    u, v, m, n, r = mod.u, mod.v, mod.m, mod.n, mod.r
    wrong = mod.CHAIN_SR / mod.GA
    out = SumIdentity(differentiate(mod.CHAIN_SL, u), wrong, (u, v, mod.GA, mod.GU, mod.GC),
                      params=(m, n, r), param_domain=mod.D_MNR1).prove(None)
    assert out.status != "proved"
    assert mod._chain_pairs(step=True).exact(None, 2, random.Random(0)).status == "proved"
    P, net = mod._ring(2, 1, cont=("u", "v", "ga", "gu", "gc"))
    x, y, g = P.var("u"), P.var("v"), P.var("ga")
    arg = g * (x - P.var("gu")) + P.var("gc")
    diffs = [[net[p + 1][q] - net[p][q] for q in range(2)] for p in range(2)]
    assert P.diff(P.surface(net, arg, y), "u") == 2 * g * P.surface(diffs, arg, y)
    assert P.diff(P.surface(net, arg, y), "u") != 2 * P.surface(diffs, arg, y)
