"""The engine (casteljau.runner.engine): verdicts of small claims built here, the combination
table, errors and time limits, and the whole kms2007 document as a smoke test.

Every counterexample the engine reports is re-evaluated in this file with ``fractions`` /
``math.comb`` (never with the code that produced it): its two sides must really differ.
"""

from __future__ import annotations

import math
import multiprocessing as mp
import os
import re
import time
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

import pytest
import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import (
    Claim,
    IndexRange,
    Interval,
    Kind,
    Natural,
    Points,
    Source,
    Verdict,
)
from casteljau.model.outcome import FAILED, NA, PROVED, REFUTED, NumericOutcome, Outcome
from casteljau.proofs.kms2007 import maps as km
from casteljau.proofs.kms2007 import patches as kp
from casteljau.runner.engine import Config, combine, run_claim, run_claims
from casteljau.runner.registry import select
from casteljau.strategies.core import (
    Box,
    Nonnegative,
    PolyIdentity,
    SumIdentity,
    TermIdentity,
)
from casteljau.symbolic.functions import C, bern
from casteljau.symbolic.linear import LinearDomain

n = sp.Symbol("n", integer=True)  # the same symbol as casteljau.strategies.core.N
i, j = sp.symbols("i j", integer=True)
u, v, s, t = sp.symbols("u v s t", real=True)
P = sp.IndexedBase("P")

CFG = Config(max_n=6)
LINE = LinearDomain((n, i), [n, i, n - i])
LINE1 = LinearDomain((n, i), [n - 1, i, n - i])
TRI = LinearDomain((n, i, j), [n, i, n - i, j, n - i - j])
SYM_LINE = {n: Natural(0), i: IndexRange(0, n)}
SYM_LINE1 = {n: Natural(1), i: IndexRange(0, n)}
SYM_TRI = {n: Natural(0), i: IndexRange(0, n), j: IndexRange(0, n - i)}
SYM_ST = {P: Points(3), n: Natural(0), s: Interval(0, 1), t: Interval(0, 1)}
SYM_UV = {u: Interval(0, 1), v: Interval(0, 1)}
SYM_NET_UV = {P: Points(3), n: Natural(0), **SYM_UV}


def dsum(term, a=i, b=j):
    return sp.Sum(sp.Sum(term, (b, 0, n - a)), (a, 0, n))


def make(label: str, strategy: Any, numeric: Any, symbols: dict, statement: Any = None,
         expect: Verdict = Verdict.PROVED_GENERAL, kind: Kind = Kind.IDENTITY) -> Claim:
    return Claim(id=f"test:{label}", title=label, source=Source("test", "0", label, "a test"),
                 kind=kind, statement=sp.Integer(0) if statement is None else statement,
                 symbols=symbols, strategy=strategy, numeric=numeric, expect=expect)


# -- independent references (fractions only) --------------------------------------------------


def cb(m: int, k: int) -> int:
    return math.comb(m, k) if 0 <= k <= m else 0


def fb(k: int, m: int, z: Fraction) -> Fraction:
    return cb(m, k) * z**k * (1 - z) ** (m - k) if cb(m, k) else Fraction(0)


def coefficients(nn: int, weight, index) -> dict:
    out: dict = {}
    for a in range(nn + 1):
        for b in range(nn - a + 1):
            out[index(a, b)] = out.get(index(a, b), Fraction(0)) + weight(a, b)
    return out


def mp_sum(S: Any, weight, index=lambda a, b: (a, b)) -> tuple:
    """``sum_a sum_{b <= n-a} weight(a, b) * P[index(a, b)]`` at the sample's random net."""
    acc = [nm.to_mpf(0)] * 3
    for a in range(S.n + 1):
        for b in range(S.n - a + 1):
            w = weight(a, b)
            p = S.P[index(a, b)]
            for r in range(3):
                acc[r] += w * p[r]
    return tuple(acc)


# -- claims -----------------------------------------------------------------------------------

MULTI = sp.factorial(n) / (sp.factorial(i) * sp.factorial(j) * sp.factorial(n - i - j))
SWAP_L = sp.Sum(sp.Sum(P[i, j] * bern(j, n, s) * bern(i, n - j, t), (j, 0, n - i)), (i, 0, n))
SWAP_R = sp.Sum(sp.Sum(P[i, j] * bern(j, n, s) * bern(i, n - j, t), (i, 0, n - j)), (j, 0, n))
X, Y = sp.symbols("x y", real=True)
B0 = dsum(P[i, j] * MULTI * X**i * Y**j * (1 - X - Y) ** (n - i - j))
B1 = dsum(P[i, j] * bern(i, n, u) * bern(j, n - i, v))
B2 = dsum(P[j, i] * bern(i, n, s) * bern(j, n - i, t))
B3 = dsum(P[j, n - i - j] * bern(i, n, s) * bern(j, n - i, t))


def absorption(rhs_factor: int = 1) -> Claim:
    return make("absorption", TermIdentity(i * C(n, i), n * C(n - 1, i - 1), LINE),
                lambda S: (nm.to_mpf(S.i * nm.binom(S.n, S.i)),
                           nm.to_mpf(rhs_factor * S.n * nm.binom(S.n - 1, S.i - 1))), SYM_LINE,
                sp.Eq(i * C(n, i), n * C(n - 1, i - 1)))


def multinomial_claim() -> Claim:
    return make("multinomial", TermIdentity(C(n, i) * C(n - i, j), MULTI, TRI),
                lambda S: (nm.to_mpf(nm.binom(S.n, S.i) * nm.binom(S.n - S.i, S.j)),
                           nm.to_mpf(nm.multinomial(S.n, S.i, S.j))), SYM_TRI)


def swap_claim() -> Claim:
    return make("swap", SumIdentity(SWAP_L, SWAP_R, (s, t)),
                lambda S: (mp_sum(S, lambda a, b: nm.bernstein(b, S.n, S.s)
                                  * nm.bernstein(a, S.n - b, S.t)),
                           mp_sum(S, lambda b, a: nm.bernstein(b, S.n, S.s)
                                  * nm.bernstein(a, S.n - b, S.t), lambda b, a: (a, b))), SYM_ST)


def b1_b0_claim() -> Claim:
    return make("B1=B0(3)", SumIdentity(B0, B1, (u, v), subs={X: u, Y: (1 - u) * v}),
                lambda S: (kp.B0(S.P_exact, *km.map3(S.exact["u"], S.exact["v"])),
                           kp.B1(S.P_exact, S.exact["u"], S.exact["v"])), SYM_NET_UV)


def poly_claim() -> Claim:
    return make("poly", PolyIdentity((1 - u) * (1 - v), 1 - u - v + u * v, (u, v)),
                lambda S: ((1 - S.u) * (1 - S.v), 1 - S.u - S.v + S.u * S.v), SYM_UV)


def nonneg_claim() -> Claim:
    return make("nonneg", Nonnegative(((1 - u) * (1 - v),), Box((u, v))),
                lambda S: (min(0, (1 - S.u) * (1 - S.v)), 0), SYM_UV, kind=Kind.INEQUALITY)


def pascal(domain: LinearDomain, symbols: dict, label: str, expect: Verdict,
           numeric=None) -> Claim:
    numeric = numeric or (lambda S: (nm.to_mpf(nm.binom(S.n, S.i)),
                                     nm.to_mpf(nm.binom(S.n - 1, S.i - 1)
                                               + nm.binom(S.n - 1, S.i))))
    return make(label, TermIdentity(C(n, i), C(n - 1, i - 1) + C(n - 1, i), domain), numeric,
                symbols, sp.Eq(C(n, i), C(n - 1, i - 1) + C(n - 1, i)), expect=expect)


TRUE_CLAIMS = {
    "absorption (boundary case i = 0)": absorption,
    "multinomial": multinomial_claim,
    "swap the summation order": swap_claim,
    "B1 = B0 under (3)": b1_b0_claim,
    "poly identity": poly_claim,
    "nonnegative on the box": nonneg_claim,
}


@pytest.mark.parametrize("name", list(TRUE_CLAIMS))
def test_true_claims_are_proved_general(name):
    rec = run_claim(TRUE_CLAIMS[name](), CFG)
    assert rec["verdict"] == Verdict.PROVED_GENERAL.value, rec["reason"] + rec["evidence"][
        "general"]["detail"]
    assert rec["ok"] is True
    assert rec["counterexample"] is None
    assert rec["evidence"]["errors"] == []
    assert rec["numeric"]["points"] > 0


# -- false claims: REFUTED with a genuine counterexample --------------------------------------


def _term_cex_check(rec: dict, lhs_fn, rhs_fn, names=("n", "i")) -> None:
    cex = rec["counterexample"]
    assert cex is not None
    env = {k: int(cex[k]) for k in names}
    lv, rv = lhs_fn(**env), rhs_fn(**env)
    assert lv != rv, f"reported counterexample {cex} is not one"
    assert Fraction(cex["lhs"]) == lv and Fraction(cex["rhs"]) == rv


def _assert_refuted(rec: dict) -> None:
    assert rec["verdict"] == Verdict.REFUTED.value, (rec["reason"], rec["evidence"])
    assert rec["ok"] is True  # expected REFUTED
    assert rec["evidence"]["general"]["status"] != PROVED
    assert rec["evidence"]["exact"]["status"] == REFUTED
    assert rec["evidence"]["numeric"]["ok"] is False


def test_sign_slip_is_refuted():
    claim = make("sign slip", TermIdentity(C(n, i) * C(n - i, j), -C(n, j) * C(n - j, i), TRI),
                 lambda S: (nm.to_mpf(nm.binom(S.n, S.i) * nm.binom(S.n - S.i, S.j)),
                            nm.to_mpf(-nm.binom(S.n, S.j) * nm.binom(S.n - S.j, S.i))), SYM_TRI,
                 expect=Verdict.REFUTED)
    rec = run_claim(claim, CFG)
    _assert_refuted(rec)
    _term_cex_check(rec, lambda n, i, j: cb(n, i) * cb(n - i, j),
                    lambda n, i, j: -cb(n, j) * cb(n - j, i), ("n", "i", "j"))


def test_shifted_index_is_refuted():
    claim = make("shifted", TermIdentity(C(n, i), C(n, i + 1), LINE),
                 lambda S: (nm.to_mpf(nm.binom(S.n, S.i)), nm.to_mpf(nm.binom(S.n, S.i + 1))),
                 SYM_LINE, expect=Verdict.REFUTED)
    rec = run_claim(claim, CFG)
    _assert_refuted(rec)
    _term_cex_check(rec, lambda n, i: cb(n, i), lambda n, i: cb(n, i + 1))


def test_wrong_binomial_is_refuted():
    """C_n^i C_{n-i}^j = C_{i+j}^i C_n^{i+j} with C_n^i printed for C_n^{i+j}."""
    claim = make("wrong binomial", TermIdentity(C(n, i) * C(n - i, j), C(i + j, i) * C(n, i), TRI),
                 lambda S: (nm.to_mpf(nm.binom(S.n, S.i) * nm.binom(S.n - S.i, S.j)),
                            nm.to_mpf(nm.binom(S.i + S.j, S.i) * nm.binom(S.n, S.i))), SYM_TRI,
                 expect=Verdict.REFUTED)
    rec = run_claim(claim, CFG)
    _assert_refuted(rec)
    _term_cex_check(rec, lambda n, i, j: cb(n, i) * cb(n - i, j),
                    lambda n, i, j: cb(i + j, i) * cb(n, i), ("n", "i", "j"))


def test_absorption_with_a_factor_2_is_refuted():
    claim = make("factor 2", TermIdentity(i * C(n, i), 2 * n * C(n - 1, i - 1), LINE),
                 lambda S: (nm.to_mpf(S.i * nm.binom(S.n, S.i)),
                            nm.to_mpf(2 * S.n * nm.binom(S.n - 1, S.i - 1))), SYM_LINE,
                 expect=Verdict.REFUTED)
    rec = run_claim(claim, CFG)
    _assert_refuted(rec)
    _term_cex_check(rec, lambda n, i: i * cb(n, i), lambda n, i: 2 * n * cb(n - 1, i - 1))


def test_pascal_for_all_n_ge_0_misses_the_boundary_case_n_0():
    """C(n,i) = C(n-1,i-1) + C(n-1,i) fails at n = i = 0 under the zero convention (1 vs 0)."""
    assert cb(0, 0) == 1 and cb(-1, -1) + cb(-1, 0) == 0
    rec = run_claim(pascal(LINE, SYM_LINE, "pascal n>=0", Verdict.REFUTED), CFG)
    _assert_refuted(rec)
    _term_cex_check(rec, lambda n, i: cb(n, i), lambda n, i: cb(n - 1, i - 1) + cb(n - 1, i))
    assert rec["counterexample"]["n"] == 0


def test_pascal_for_n_ge_1_is_not_refuted():
    rec = run_claim(pascal(LINE1, SYM_LINE1, "pascal n>=1", Verdict.PROVED_GENERAL), CFG)
    assert rec["verdict"] == Verdict.PROVED_GENERAL.value, rec
    assert rec["counterexample"] is None


def _sum_cex_check(rec: dict, left, right) -> None:
    """``left``/``right``: nn, Fraction values -> {subscript: coefficient} (fractions only)."""
    cex = rec["counterexample"]
    assert cex is not None
    # the kernel's counterexample: a value for every control point (``P[i,j]``) and real symbol
    values = {}
    for k, val in cex.items():
        m = re.fullmatch(r"P\[(-?\d+),\s*(-?\d+)\]", k)
        if m:
            values[(int(m.group(1)), int(m.group(2)))] = Fraction(val)
    assert values, cex
    nn = int(cex["n"])
    pt = {k: Fraction(val) for k, val in cex.items() if k in ("s", "t", "u", "v")}
    lv = sum((c * values.get(key, Fraction(0)) for key, c in left(nn, **pt).items()), Fraction(0))
    rv = sum((c * values.get(key, Fraction(0)) for key, c in right(nn, **pt).items()), Fraction(0))
    assert lv != rv, f"reported counterexample {cex} is not one"
    assert Fraction(cex["lhs"]) == lv and Fraction(cex["rhs"]) == rv


def test_b2_vs_b3_is_refuted():
    claim = make("B2=B3", SumIdentity(B2, B3, (s, t)),
                 lambda S: (kp.B2(S.P_exact, S.exact["s"], S.exact["t"]),
                            kp.B3(S.P_exact, S.exact["s"], S.exact["t"])), SYM_ST,
                 expect=Verdict.REFUTED)
    rec = run_claim(claim, CFG)
    _assert_refuted(rec)
    _sum_cex_check(
        rec,
        lambda nn, s, t: coefficients(nn, lambda a, b: fb(a, nn, s) * fb(b, nn - a, t),
                                      lambda a, b: (b, a)),
        lambda nn, s, t: coefficients(nn, lambda a, b: fb(a, nn, s) * fb(b, nn - a, t),
                                      lambda a, b: (b, nn - a - b)))


TAIL = sp.Sum(sp.Sum(P[i, j] * bern(i, n, u) * bern(j, n - i, v), (j, 0, n - i)), (i, 1, n))


def _tail_numeric(shift_weights: bool):
    """Both sides at the sample's net; the right side runs over P[a + 1, b], a + b <= n - 1."""

    def f(S):
        lhs = mp_sum(S, lambda a, b: nm.bernstein(a, S.n, S.u) * nm.bernstein(b, S.n - a, S.v)
                     if a >= 1 else 0)
        d = 1 if shift_weights else 0
        acc = [nm.to_mpf(0)] * 3
        for a in range(S.n):
            for b in range(S.n - a):
                w = nm.bernstein(a + d, S.n, S.u) * nm.bernstein(b, S.n - a - d, S.v)
                for r in range(3):
                    acc[r] += w * S.P[(a + 1, b)][r]
        return lhs, tuple(acc)

    return f


def test_shifted_subscript_done_right_is_proved():
    rhs = sp.Sum(sp.Sum(P[i + 1, j] * bern(i + 1, n, u) * bern(j, n - i - 1, v),
                        (j, 0, n - i - 1)), (i, 0, n - 1))
    rec = run_claim(make("shift ok", SumIdentity(TAIL, rhs, (u, v)), _tail_numeric(True),
                         SYM_NET_UV), CFG)
    assert rec["verdict"] == Verdict.PROVED_GENERAL.value, rec["reason"]


def test_shifted_subscript_sum_is_refuted():
    """The subscript is shifted, P[i+1, j], but the weights are not."""
    rhs = sp.Sum(sp.Sum(P[i + 1, j] * bern(i, n, u) * bern(j, n - i, v), (j, 0, n - i - 1)),
                 (i, 0, n - 1))
    claim = make("shifted subscript", SumIdentity(TAIL, rhs, (u, v)), _tail_numeric(False),
                 SYM_NET_UV, expect=Verdict.REFUTED)
    rec = run_claim(claim, CFG)
    _assert_refuted(rec)

    def left(nn, u, v):
        c = coefficients(nn, lambda a, b: fb(a, nn, u) * fb(b, nn - a, v), lambda a, b: (a, b))
        return {key: w for key, w in c.items() if key[0] >= 1}

    def right(nn, u, v):
        return coefficients(nn - 1, lambda a, b: fb(a, nn, u) * fb(b, nn - a, v),
                            lambda a, b: (a + 1, b))

    _sum_cex_check(rec, left, right)


def test_false_poly_identity_is_refuted():
    claim = make("poly false", PolyIdentity((1 - u) * (1 - v), 1 - u - v, (u, v)),
                 lambda S: ((1 - S.u) * (1 - S.v), 1 - S.u - S.v), SYM_UV,
                 expect=Verdict.REFUTED)
    rec = run_claim(claim, CFG)
    _assert_refuted(rec)
    cex = rec["counterexample"]
    uu, vv = Fraction(cex["u"]), Fraction(cex["v"])
    assert (1 - uu) * (1 - vv) != 1 - uu - vv
    assert Fraction(cex["lhs"]) == (1 - uu) * (1 - vv) and Fraction(cex["rhs"]) == 1 - uu - vv


def test_false_inequality_is_refuted():
    claim = make("u >= v", Nonnegative((u - v,), Box((u, v))),
                 lambda S: (min(0, S.u - S.v), 0), SYM_UV, expect=Verdict.REFUTED,
                 kind=Kind.INEQUALITY)
    rec = run_claim(claim, CFG)
    _assert_refuted(rec)
    cex = rec["counterexample"]
    assert Fraction(cex["u"]) - Fraction(cex["v"]) == Fraction(cex["value"]) < 0


# -- the combination table, row by row --------------------------------------------------------


def _num(ok: bool) -> NumericOutcome:
    return NumericOutcome(ok=ok, digits=30, max_error=0 if ok else 1, points=10, tolerance=1e-20)


def _o(status: str) -> Outcome:
    return Outcome(status, "test")


COMBINE_ROWS = [
    # general, exact, numeric ok (None: no numeric check), verdict
    (PROVED, PROVED, True, Verdict.PROVED_GENERAL),
    (PROVED, NA, True, Verdict.PROVED_GENERAL),
    (PROVED, FAILED, True, Verdict.PROVED_GENERAL),
    (PROVED, PROVED, None, Verdict.PROVED_GENERAL),
    (PROVED, REFUTED, True, Verdict.CONFLICT),
    (PROVED, REFUTED, False, Verdict.CONFLICT),
    (PROVED, PROVED, False, Verdict.CONFLICT),
    (PROVED, NA, False, Verdict.CONFLICT),
    (FAILED, PROVED, True, Verdict.PROVED_FIXED),
    (NA, PROVED, True, Verdict.PROVED_FIXED),
    (FAILED, PROVED, False, Verdict.CONFLICT),
    (NA, PROVED, False, Verdict.CONFLICT),
    (FAILED, REFUTED, False, Verdict.REFUTED),
    (NA, REFUTED, False, Verdict.REFUTED),
    (FAILED, REFUTED, True, Verdict.CONFLICT),
    (NA, REFUTED, True, Verdict.CONFLICT),
    (FAILED, NA, True, Verdict.NUMERIC_ONLY),
    (FAILED, FAILED, True, Verdict.NUMERIC_ONLY),
    (NA, NA, True, Verdict.NUMERIC_ONLY),
    (FAILED, NA, False, Verdict.UNKNOWN),
    (FAILED, FAILED, False, Verdict.UNKNOWN),
    (NA, FAILED, False, Verdict.UNKNOWN),
    (FAILED, NA, None, Verdict.UNKNOWN),
]


@pytest.mark.parametrize("general,exact,num_ok,verdict", COMBINE_ROWS)
def test_combine_table(general, exact, num_ok, verdict):
    numeric = None if num_ok is None else _num(num_ok)
    got, why = combine(_o(general), _o(exact), numeric)
    assert got is verdict
    assert (why == "") == (verdict in (Verdict.PROVED_GENERAL, Verdict.PROVED_FIXED,
                                       Verdict.REFUTED))


def test_refuted_without_a_numeric_encoding_is_refuted():
    claim = make("shifted/no-numeric", TermIdentity(C(n, i), C(n, i + 1), LINE), None, SYM_LINE,
                 expect=Verdict.REFUTED)
    rec = run_claim(claim, CFG)
    assert rec["evidence"]["exact"]["status"] == REFUTED
    assert rec["evidence"]["numeric"] is None
    assert rec["verdict"] == Verdict.REFUTED.value, rec["reason"]


def test_conflict_general_proved_but_numeric_disagrees():
    rec = run_claim(absorption(rhs_factor=2), CFG)  # true claim, wrong numeric encoding
    assert rec["evidence"]["general"]["status"] == PROVED
    assert rec["verdict"] == Verdict.CONFLICT.value
    assert "numeric" in rec["reason"]


@dataclass
class LyingProver(TermIdentity):
    """A broken strategy that claims a general proof of anything."""

    def prove(self, claim: Any) -> Outcome:
        return Outcome(PROVED, "lying prover")


def test_conflict_general_proved_but_exact_refutes():
    claim = make("liar", LyingProver(C(n, i), C(n, i + 1), LINE),
                 lambda S: (nm.to_mpf(nm.binom(S.n, S.i)), nm.to_mpf(nm.binom(S.n, S.i))),
                 SYM_LINE)
    rec = run_claim(claim, CFG)
    assert rec["verdict"] == Verdict.CONFLICT.value
    assert "exact" in rec["reason"]
    assert rec["counterexample"] is not None  # the exact refutation is kept as evidence


def test_conflict_exact_refutes_but_numeric_agrees():
    lying_numeric = lambda S: (nm.to_mpf(nm.binom(S.n, S.i)), nm.to_mpf(nm.binom(S.n, S.i)))  # noqa: E731
    rec = run_claim(pascal(LINE, SYM_LINE, "pascal/liar", Verdict.REFUTED, lying_numeric), CFG)
    assert rec["verdict"] == Verdict.CONFLICT.value


def test_conflict_exact_proved_but_numeric_disagrees():
    bad = lambda S: (nm.to_mpf(nm.binom(S.n, S.i)), nm.to_mpf(nm.binom(S.n, S.i) + 1))  # noqa: E731
    rec = run_claim(pascal(LINE1, SYM_LINE1, "pascal1/bad-num", Verdict.PROVED_FIXED, bad), CFG)
    # Pascal's rule is proved for all n >= 1 (sum of terms) and exactly: the numeric disagreement
    # must still make the verdict a conflict, not a proof
    assert rec["evidence"]["general"]["status"] == PROVED
    assert rec["verdict"] == Verdict.CONFLICT.value


# -- errors and time limits -------------------------------------------------------------------


@dataclass
class Raises:
    where: str = "prove"

    def prove(self, claim: Any) -> Outcome:
        if self.where == "prove":
            raise RuntimeError("boom in prove")
        return Outcome(FAILED, "x")

    def exact(self, claim: Any, max_n: int, rng: Any) -> Outcome:
        if self.where == "exact":
            raise ZeroDivisionError("boom in exact")
        return Outcome(NA, "x")

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        if self.where == "numeric":
            raise ValueError("boom in numeric")
        return _num(True)


@pytest.mark.parametrize("where,exc", [("prove", "RuntimeError"), ("exact", "ZeroDivisionError"),
                                       ("numeric", "ValueError")])
def test_a_strategy_that_raises_gives_error(where, exc):
    claim = make(f"raises/{where}", Raises(where), lambda S: (0, 0), SYM_UV)
    rec = run_claim(claim, CFG)
    assert rec["verdict"] == Verdict.ERROR.value
    assert rec["reason"].startswith(exc)
    assert any(exc in e for e in rec["evidence"]["errors"])


def test_a_numeric_encoding_that_raises_gives_error():
    rec = run_claim(make("num raises", PolyIdentity(u, u, (u,)), lambda S: 1 / 0, SYM_UV), CFG)
    assert rec["verdict"] == Verdict.ERROR.value


@dataclass
class Sleeps:
    seconds: float = 60.0

    def prove(self, claim: Any) -> Outcome:
        time.sleep(self.seconds)
        return Outcome(PROVED, "slept")

    def exact(self, claim: Any, max_n: int, rng: Any) -> Outcome:
        return Outcome(NA, "x")

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        return _num(True)


@dataclass
class Dies:
    def prove(self, claim: Any) -> Outcome:
        os._exit(3)

    exact = Sleeps.exact
    numeric = Sleeps.numeric


def test_timeout_does_not_hang_and_the_others_still_get_verdicts():
    claims = [poly_claim(), make("sleeper", Sleeps(60.0), lambda S: (0, 0), SYM_UV),
              make("dies", Dies(), lambda S: (0, 0), SYM_UV), absorption()]
    t0 = time.perf_counter()
    recs = run_claims(claims, Config(max_n=4, digits=30, timeout=1.0, jobs=1))
    elapsed = time.perf_counter() - t0
    assert elapsed < 20, f"run_claims took {elapsed:.1f} s with a 1 s time limit"
    assert [r["id"] for r in recs] == [c.id for c in claims]
    verdicts = [r["verdict"] for r in recs]
    assert verdicts == [Verdict.PROVED_GENERAL.value, Verdict.TIMEOUT.value,
                        Verdict.ERROR.value, Verdict.PROVED_GENERAL.value]
    assert "1 s" in recs[1]["reason"]
    assert "worker" in recs[2]["reason"]  # "exited without a result" or "died (exit code 3)"
    time.sleep(0.2)
    assert not [p for p in mp.active_children() if p.is_alive()], "a worker was left running"


def test_run_claims_in_parallel_keeps_the_order():
    claims = [absorption(), make("sleeper2", Sleeps(60.0), lambda S: (0, 0), SYM_UV),
              poly_claim(), nonneg_claim()]
    recs = run_claims(claims, Config(max_n=4, digits=30, timeout=1.0, jobs=2))
    assert [r["id"] for r in recs] == [c.id for c in claims]
    assert [r["verdict"] for r in recs] == [Verdict.PROVED_GENERAL.value, Verdict.TIMEOUT.value,
                                            Verdict.PROVED_GENERAL.value,
                                            Verdict.PROVED_GENERAL.value]


# -- the whole document -----------------------------------------------------------------------


def test_kms2007_every_expected_verdict_is_met_quick_run():
    # FULL-DOCUMENT SMOKE TEST: every kms2007 claim, quick settings (about 5-10 s on 2 cores).
    claims = select(["kms2007"])
    assert len(claims) > 40
    recs = run_claims(claims, Config(max_n=4, digits=30, timeout=120.0, jobs=2))
    wrong = [(r["id"], r["verdict"], r["expected_verdict"], r["reason"]) for r in recs
             if r["verdict"] != r["expected_verdict"]]
    assert not wrong, wrong
    assert all(r["ok"] for r in recs)


def test_an_untrusted_proof_is_evidence_never_a_verdict():
    # jaklic2013:eq3.39: an earlier prover proves the index inequality; the kernel cannot check
    # that argument, so the verdict is the kernel's and the untrusted result is only recorded
    (rec,) = run_claims(select(patterns=["jaklic2013:eq3.39"]), Config(max_n=4, digits=30))
    assert rec["verdict"] not in ("PROVED_GENERAL", "PROVED_FIXED")
    assert rec["untrusted_verdict"] == "PROVED_GENERAL" and rec["untrusted"]["general"]["status"] == PROVED
    assert "untrusted prover" in rec["reason"] and rec["ok"]


def test_a_kernel_proved_claim_needs_no_earlier_exact_search():
    """Proved for all n by the kernel, a claim's exact cross-check is the kernel's own check of
    the certificate at every point with n <= max_n; the earlier prover's exact search (often the
    slowest part) does not run."""
    from casteljau.strategies.rational import AllOf

    class NoExactSearch(AllOf):
        def exact(self, claim, max_n, rng):
            raise AssertionError("the earlier prover's exact search ran")

    n, i = sp.symbols("n i", integer=True)
    dom = LinearDomain((n, i), [i, n - i])
    part = TermIdentity(C(n, i), C(n, n - i), dom)
    c = Claim(id="t:sym", title="t", source=Source("t", "1", "(1)", "w"), kind=Kind.IDENTITY,
              statement=sp.Eq(C(n, i), C(n, n - i)), symbols={n: Natural(0), i: IndexRange(0, n)},
              strategy=NoExactSearch((part,)), numeric=None, expect=Verdict.PROVED_GENERAL)
    rec = run_claim(c, Config(max_n=4, digits=30))
    assert rec["verdict"] == Verdict.PROVED_GENERAL.value, rec["reason"]
    assert rec["kernel"]["exact"]["level"] in ("fixed", "general"), rec["kernel"]
    assert not rec["evidence"]["errors"]
