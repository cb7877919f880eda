"""jaklic2013 §3.1-3.3 (Bernstein basis, Izrek 3-5, symmetry): every claim gets its verdict."""

from __future__ import annotations

from expected import verdict_tests

from casteljau.proofs.jaklic2013.ch3_bernstein import CLAIMS
from casteljau.runner.engine import Config, run_claim

CFG = Config(max_n=4, digits=30)


records, test_expected_verdict = verdict_tests(CLAIMS, CFG)


def test_ids_unique():
    ids = [c.id for c in CLAIMS]
    assert len(ids) == len(set(ids))


def _by_id(label):
    return next(c for c in CLAIMS if c.id == f"jaklic2013:{label}")


def test_refuted_roots_counterexample_separates():
    import mpmath

    from casteljau import numeric as nm

    rec = run_claim(_by_id("dB/roots"), Config(max_n=4, digits=30))
    cex = rec["counterexample"]
    nn, ii, x0 = int(cex["n"]), int(cex["i"]), mpmath.mpf(sp_fraction(cex["t"]))
    with mpmath.workdps(30):
        d = mpmath.diff(lambda z: nm.bernstein(ii, nn, z), x0)
    assert abs(d) > mpmath.mpf("0.5")
    assert _by_id("dB/roots").corrected_by == "jaklic2013:dB/roots-corrected"


def sp_fraction(text):
    from fractions import Fraction

    return float(Fraction(text))


def test_term_sum_rejects_a_false_recursion():
    import sympy as sp

    from casteljau.symbolic.functions import bern
    from casteljau.symbolic.linear import LinearDomain
    from casteljau.symbolic.terms import prove_term_sum

    n, i = sp.symbols("n i", integer=True)
    t = sp.Symbol("t", real=True)
    dom = LinearDomain((n, i), [n - 1, i, n - i])
    proof = prove_term_sum([bern(i, n, t), -(1 - t) * bern(i, n - 1, t), -bern(i - 1, n - 1, t)],
                           dom, (t,))
    assert not proof.proved
    proof = prove_term_sum([bern(i, n, t), -(1 - t) * bern(i, n - 1, t),
                            -t * bern(i - 1, n - 1, t)], dom, (t,))
    assert proof.proved


def test_sum_identity_on_a_parameter_grid_refutes_a_wrong_step():
    import random

    import sympy as sp

    from casteljau.strategies.core import SumIdentity
    from casteljau.symbolic.functions import bern
    from casteljau.symbolic.linear import LinearDomain

    r, i, j = sp.symbols("r i j", integer=True)
    t = sp.Symbol("t", real=True)
    b = sp.IndexedBase("b")
    lhs = sp.Sum(b[i + j] * bern(j, r, t), (j, 0, r))
    rhs = sp.Sum(b[i + j] * bern(j, r, t), (j, 0, r - 1))
    s = SumIdentity(lhs, rhs, (t,), params=(r, i), param_domain=LinearDomain((r, i), [r, i]),
                    grid="domain")
    assert s.exact(None, 3, random.Random(0)).status == "refuted"
