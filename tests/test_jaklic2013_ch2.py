"""jaklic2013 chapter 2: every claim gets its expected verdict; the helper strategies of
strategies.affine_sums reject false statements (soundness), with counterexamples whose sides differ."""

from __future__ import annotations

import random
from fractions import Fraction

import sympy as sp
from expected import verdict_tests

from casteljau.model.outcome import FAILED, PROVED, REFUTED
from casteljau.proofs.jaklic2013 import ch2
from casteljau.runner.engine import Config
from casteljau.strategies.affine_sums import FiniteSumIdentity, LinearSolveNZ
from casteljau.strategies.core import PolyIdentity

CFG = Config(max_n=3, digits=30)
alpha, b, j, n = ch2.alpha, ch2.b, ch2.j, ch2.n


records, test_expected_verdict = verdict_tests(ch2.CLAIMS, CFG)


def test_ids_are_unique_and_prefixed():
    ids = [c.id for c in ch2.CLAIMS]
    assert len(ids) == len(set(ids)) and all(i.startswith("jaklic2013:") for i in ids)


def _check_refuted(strategy):
    assert strategy.prove(None).status == FAILED
    out = strategy.exact(None, 3, random.Random(1))
    assert out.status == REFUTED
    cex = out.counterexample
    assert Fraction(cex["lhs"]) != Fraction(cex["rhs"])
    return cex


def test_sum_identity_needs_the_relation():
    lhs = sp.Sum(alpha[j] * b[j], (j, 0, n))
    rhs = b[0] + sp.Sum(alpha[j] * (b[j] - b[0]), (j, 1, n))
    assert FiniteSumIdentity(lhs, rhs, n, ch2.ALPHA0).prove(None).status == PROVED
    cex = _check_refuted(FiniteSumIdentity(lhs, rhs, n))
    # recompute the two sides of the counterexample independently
    nv = cex["n"]
    a = [Fraction(cex[f"alpha[{k}]"]) for k in range(nv + 1)]
    p = [Fraction(cex.get(f"b[{k}]", "0")) for k in range(nv + 1)]
    assert Fraction(cex["lhs"]) == sum(x * y for x, y in zip(a, p, strict=True))
    assert Fraction(cex["rhs"]) == p[0] + sum(a[k] * (p[k] - p[0]) for k in range(1, nv + 1))


def test_sum_identity_rejects_a_dropped_term():
    _check_refuted(FiniteSumIdentity(sp.Sum(alpha[j] * b[j], (j, 0, n)),
                                     sp.Sum(alpha[j] * b[j], (j, 1, n)), n))


def test_sum_identity_rejects_a_wrong_relation_use():
    # sum alpha_j (b_j + w) = sum alpha_j b_j is false when the weights sum to 1
    _check_refuted(FiniteSumIdentity(sp.Sum(alpha[j] * (b[j] + ch2.w0), (j, 0, n)),
                                     sp.Sum(alpha[j] * b[j], (j, 0, n)), n, ch2.ALPHA0))


def test_linear_solve_needs_the_hypothesis():
    base = ch2.INTERSECT
    bad = LinearSolveNZ(base.equations, base.unknowns, base.solution, nonzero=())
    assert bad.prove(None).status == FAILED
    wrong = LinearSolveNZ(base.equations, base.unknowns, {ch2.lam: ch2.t, ch2.mu_: ch2.s},
                          base.nonzero)
    assert wrong.prove(None).status == FAILED
    assert wrong.exact(None, 3, random.Random(2)).status == REFUTED


def test_ratio_identity_is_not_trivial():
    wrong = PolyIdentity(ch2.ratio(ch2.PA, ch2.XB, ch2.PB), ch2.al / ch2.be, (),
                         subs={ch2.al: 1 - ch2.be})
    assert wrong.prove(None).status == FAILED
    wrong13 = PolyIdentity(ch2.ratio(ch2.BS, ch2.BT, ch2.P2) * ch2.ratio(ch2.P2, ch2.AT, ch2.AS)
                           * ch2.ratio(ch2.AS, ch2.C_ON_T, ch2.BS), sp.Integer(1), ())
    assert wrong13.prove(None).status == FAILED
