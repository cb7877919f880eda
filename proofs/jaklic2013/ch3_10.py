"""jaklic2013 §3.10: degree elevation (3.30)-(3.32), Izrek 9, Izrek 10 (3.33), (3.34)."""

from __future__ import annotations

import random
from fractions import Fraction
from typing import Any

import mpmath
import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import (
    Claim,
    IndexRange,
    Interval,
    Kind,
    Natural,
    Verdict,
    awaiting_kernel,
)
from casteljau.model.outcome import NumericOutcome
from casteljau.strategies.blossom import (
    ExactCheck,
    LimitFixed,
    falling_ratio,
)
from casteljau.strategies.core import SumIdentity, TermIdentity
from casteljau.strategies.rational import AllOf, Deduction
from casteljau.symbolic.functions import binom
from casteljau.symbolic.linear import LinearDomain

from .ch3_blossom_common import NET, P_, S310, eq, grid_ni, nbez, vadd
from .common import b, claim, i, j, k, n, r, t

# ============================================================================================
# §3.10 degree elevation (3.30)-(3.32), Izrek 9
# ============================================================================================

E1 = (1 - j / (n + 1)) * b[j] + j / (n + 1) * b[j - 1]  # (3.31)
EL_LHS = sp.Sum(b[j] * binom(n, j) * t**j * (1 - t) ** (n - j), (j, 0, n))
EL_STEP1 = sp.Sum(b[j] * binom(n, j) * (t**j * (1 - t) ** (n - j + 1) + t ** (j + 1) * (1 - t) ** (n - j)),
                  (j, 0, n))
EL_COEFF = sp.Sum((b[j] * binom(n, j) + b[j - 1] * binom(n, j - 1)) * t**j * (1 - t) ** (n + 1 - j),
                  (j, 0, n + 1))
EL_RHS = sp.Sum(E1 * binom(n + 1, j) * t**j * (1 - t) ** (n + 1 - j), (j, 0, n + 1))
SYM_E = {**NET, n: Natural(0), t: Interval(0, 1)}


def _nelev(p: list[tuple]) -> list[tuple]:
    m = len(p) - 1
    out = []
    for q in range(m + 2):
        w = mpmath.mpf(q) / (m + 1)
        terms = []
        if q <= m:
            terms.append((1 - w, p[q]))
        if q >= 1:
            terms.append((w, p[q - 1]))
        out.append(vadd(*terms))
    return out


def _el_num(which: str) -> Any:
    def f(S: Any) -> tuple:
        p, x, m = P_(S), S.t, S.n
        lhs = vadd(*[(nm.binom(m, q) * x**q * (1 - x) ** (m - q), p[q]) for q in range(m + 1)])
        if which == "step1":
            return lhs, vadd(*[(nm.binom(m, q) * (x**q * (1 - x) ** (m - q + 1)
                                                  + x ** (q + 1) * (1 - x) ** (m - q)), p[q])
                               for q in range(m + 1)])
        if which == "coeff":
            terms = []
            for q in range(m + 2):
                w = x**q * (1 - x) ** (m + 1 - q)
                if q <= m:
                    terms.append((nm.binom(m, q) * w, p[q]))
                if q >= 1:
                    terms.append((nm.binom(m, q - 1) * w, p[q - 1]))
            return lhs, vadd(*terms)
        return lhs, nbez(_nelev(p), x)

    return f


SYM_J = {**NET, n: Natural(0), j: IndexRange(0, n + 1)}


def _e1_num(S: Any) -> tuple:
    p, m, q = P_(S), S.n, S.j
    pad = [(mpmath.mpf(0),) * 3]
    ext = pad + list(p) + pad  # b_{-1}, b_{n+1} enter with coefficient 0
    lhs = tuple(nm.binom(m + 1, q) * x for x in _nelev(p)[q])
    return lhs, vadd((nm.binom(m, q), ext[q + 1]), (nm.binom(m, q - 1) if q >= 1 else 0, ext[q]))


# Izrek 9
def thm9_rhs(rr: Any, ii: Any) -> sp.Expr:
    return sp.Sum(b[j] * binom(n, j) * binom(rr, ii - j) / binom(n + rr, ii), (j, 0, n))


def _nthm9(p: list[tuple], rr: int, ii: int) -> tuple:
    m = len(p) - 1
    return vadd(*[(mpmath.mpf(nm.binom(m, q) * nm.binom(rr, ii - q) if 0 <= ii - q <= rr else 0)
                   / nm.binom(m + rr, ii), p[q]) for q in range(m + 1)])


def _nelev_r(p: list[tuple], rr: int) -> list[tuple]:
    for _ in range(rr):
        p = _nelev(p)
    return p


THM9_BASE_L1 = b[i] * binom(n, i) / binom(n + 1, i) + b[i - 1] * binom(n, i - 1) / binom(n + 1, i)
THM9_BASE_L2 = (1 - i / (n + 1)) * b[i] + i / (n + 1) * b[i - 1]
SYM_BASE = {**NET, n: Natural(0), i: IndexRange(0, n + 1)}
PD_BASE = LinearDomain((n, i), [n, i, n + 1 - i])
STEP_L1 = (i / (n + k + 1) * thm9_rhs(k, i - 1) + (1 - i / (n + k + 1)) * thm9_rhs(k, i))
SYM_STEP = {**NET, n: Natural(0), k: Natural(0), i: IndexRange(1, n + k)}
PD_STEP = LinearDomain((n, k, i), [n, k, i - 1, n + k - i])


def _step_num(S: Any) -> tuple:
    p, kk, ii, m = P_(S), S.k, S.i, S.n
    w = mpmath.mpf(ii) / (m + kk + 1)
    return (vadd((w, _nthm9(p, kk, ii - 1)), (1 - w, _nthm9(p, kk, ii))), _nthm9(p, kk + 1, ii))


def _base_num(S: Any) -> tuple:
    p, ii = P_(S), S.i
    return _nthm9(p, 1, ii), _nelev(p)[ii]


FACT1 = (binom(k, i - 1 - j) / binom(n + k, i - 1),
         sp.factorial(k) * sp.factorial(i - 1) * sp.factorial(n + k - i + 1)
         / (sp.factorial(i - j - 1) * sp.factorial(k - i + j + 1) * sp.factorial(n + k)))
FACT2 = (binom(k, i - j) / binom(n + k, i),
         sp.factorial(k) * sp.factorial(i) * sp.factorial(n + k - i)
         / (sp.factorial(i - j) * sp.factorial(k - i + j) * sp.factorial(n + k)))


def _fact_num(S: Any) -> tuple:
    f = mpmath.factorial
    kk, ii, jj, m = S.k, S.i, S.j, S.n
    if not 0 <= ii - 1 - jj <= kk:
        return 0, 0  # the printed factorials are undefined here (see the note)
    a = mpmath.mpf(nm.binom(kk, ii - 1 - jj)) / nm.binom(m + kk, ii - 1)
    b2 = f(kk) * f(ii - 1) * f(m + kk - ii + 1) / (f(ii - jj - 1) * f(kk - ii + jj + 1) * f(m + kk))
    return a, b2


def _thm9_exact(max_n: int, rng: random.Random) -> tuple[bool, dict | None, str]:
    """(3.32) against r-fold application of (3.31), exactly with Fractions, n, r <= max_n."""
    count = 0
    for m in range(max_n + 1):
        p = [Fraction(rng.randint(-50, 50), rng.randint(1, 9)) for _ in range(m + 1)]
        cur = list(p)
        for rr in range(1, max_n + 1):
            mm = len(cur) - 1
            cur = [(1 - Fraction(q, mm + 1)) * (cur[q] if q <= mm else 0)
                   + Fraction(q, mm + 1) * (cur[q - 1] if q >= 1 else 0) for q in range(mm + 2)]
            for ii in range(m + rr + 1):
                val = sum((Fraction(nm.binom(m, q) * nm.binom(rr, ii - q), nm.binom(m + rr, ii))
                           * p[q] for q in range(m + 1) if 0 <= ii - q <= rr), Fraction(0))
                count += 1
                if val != cur[ii]:
                    return False, {"n": m, "r": rr, "i": ii, "formula": str(val),
                                   "elevated": str(cur[ii])}, ""
    return True, None, f"(3.32) equals r-fold (3.31) at {count} (n, r, i), n, r <= {max_n}"


def _thm9_num(S: Any) -> tuple:
    p, rr = P_(S), S.r
    ii = min(S.i, S.n + rr)
    return _nelev_r(p, rr)[ii], _nthm9(p, rr, ii)


def _grid_nk(m: int) -> list:
    return [{n: a, k: q} for a in range(m + 1) for q in range(m + 1)]


REMARK = sp.Sum(binom(n, j) * binom(r, i - j) / binom(n + r, i), (j, 0, n))

ELEVATION = [
    claim(label="eq3.30/step1", title="(3.30): the left side multiplied by 1 = (1-t) + t", section=S310,
          printed="after (3.30)", where="Levo stran enačbe pomnožimo z 1 = (1-t) + t", kind=Kind.IDENTITY,
          statement=eq(EL_LHS, EL_STEP1), symbols=SYM_E, strategy=SumIdentity(EL_LHS, EL_STEP1, (t,)),
          numeric=_el_num("step1"), expect=Verdict.PROVED_GENERAL, note="All n >= 0, with merged blocks."),
    claim(label="eq3.30/coeff", title="collecting the coefficients of t^j (1-t)^{n+1-j}", section=S310,
          printed="after (3.30)", where="primerjamo koeficiente pri t^j(1-t)^{n-j+1}", kind=Kind.IDENTITY,
          statement=eq(EL_STEP1, EL_COEFF), symbols=SYM_E, strategy=SumIdentity(EL_STEP1, EL_COEFF, (t,)),
          numeric=_el_num("coeff"), expect=Verdict.PROVED_GENERAL,
          note="All n >= 0 (the terms j = 0 and j = n + 1 vanish by the zero convention). "
               "Comparing coefficients then uses the linear independence of the Bernstein basis "
               "of degree n + 1, stated in the text's §3.1 (not re-proved here)."),
    claim(label="eq3.31",
          title="(3.31): b_j^(1) = (1 - j/(n+1)) b_j + j/(n+1) b_{j-1} solves "
                "b_j^(1) C(n+1,j) = b_j C(n,j) + b_{j-1} C(n,j-1)", section=S310, printed="(3.31)",
          where="Izraz poenostavimo in dobimo", kind=Kind.IDENTITY,
          statement=eq(binom(n + 1, j) * E1, b[j] * binom(n, j) + b[j - 1] * binom(n, j - 1)), symbols=SYM_J,
          strategy=SumIdentity(binom(n + 1, j) * E1, b[j] * binom(n, j) + b[j - 1] * binom(n, j - 1), (),
                             params=(n, j), param_domain=LinearDomain((n, j), [n, j, n + 1 - j]),
                             grid=lambda m: [{n: a, j: q} for a in range(m + 1) for q in range(a + 2)]),
          numeric=_e1_num, expect=Verdict.PROVED_GENERAL,
          note="For all n >= 0 and j = 0..n+1 (b_{-1} and b_{n+1} enter with coefficient 0)."),
    claim(label="elevation", title="one step of degree elevation: (3.30) holds with (3.31)", section=S310,
          printed="(3.30), (3.31)", where="the elevated polygon describes the same curve", kind=Kind.IDENTITY,
          statement=eq(EL_LHS, EL_RHS), symbols=SYM_E, strategy=SumIdentity(EL_LHS, EL_RHS, (t,)),
          numeric=_el_num("elev"), expect=Verdict.PROVED_GENERAL, uses=("jaklic2013:eq3.31",),
          note="All n >= 0: the blocks of b_j are merged, and the boundary terms j = n + 1 (for "
               "b_j) and j = 0 (for b_{j-1}) are cut off and shown to have coefficient 0."),
    claim(label="thm9/base/line1", title="r = 1: only the terms j = i and j = i - 1 remain", section=S310,
          printed="proof of Izrek 9", where="Ostaneta le člena pri j = i in j = i - 1", kind=Kind.IDENTITY,
          statement=eq(thm9_rhs(1, i), THM9_BASE_L1), symbols=SYM_BASE,
          strategy=SumIdentity(thm9_rhs(1, i), THM9_BASE_L1, (), params=(n, i), param_domain=PD_BASE,
                               grid=grid_ni(lambda a: a + 1)),
          numeric=lambda S: (_nthm9(P_(S), 1, S.i), vadd(
                      (mpmath.mpf(nm.binom(S.n, S.i)) / nm.binom(S.n + 1, S.i),
                       P_(S)[S.i] if S.i <= S.n else (0, 0, 0)),
                      (mpmath.mpf(nm.binom(S.n, S.i - 1) if S.i >= 1 else 0) / nm.binom(S.n + 1, S.i),
                       P_(S)[S.i - 1] if S.i >= 1 else (0, 0, 0)))), expect=Verdict.PROVED_GENERAL,
          note="All n >= 0, i = 0..n+1: the range of j is cut at j = i, j = i - 1 and the other "
               "terms vanish (C(1, i - j) = 0)."),
    claim(label="thm9/base/line2", title="r = 1: = (1 - i/(n+1)) b_i + i/(n+1) b_{i-1}", section=S310,
          printed="proof of Izrek 9", where="second line of the base case", kind=Kind.IDENTITY,
          statement=eq(THM9_BASE_L1, THM9_BASE_L2), symbols=SYM_BASE,
          strategy=SumIdentity(THM9_BASE_L1, THM9_BASE_L2, (), params=(n, i), param_domain=PD_BASE,
                             grid=grid_ni(lambda a: a + 1)),
          numeric=lambda S: (_nthm9(P_(S), 1, S.i), _nelev(P_(S))[S.i]), expect=Verdict.PROVED_GENERAL),
    claim(label="thm9/base", title="Izrek 9 for r = 1 is (3.31)", section=S310, printed="proof of Izrek 9",
          where="in za r = 1 izrek velja", kind=Kind.IDENTITY, statement=eq(thm9_rhs(1, i), THM9_BASE_L2),
          symbols=SYM_BASE,
          strategy=SumIdentity(thm9_rhs(1, i), THM9_BASE_L2, (), params=(n, i), param_domain=PD_BASE,
                               grid=grid_ni(lambda a: a + 1)), numeric=_base_num,
          expect=Verdict.PROVED_GENERAL, uses=("jaklic2013:thm9/base/line1", "jaklic2013:thm9/base/line2")),
    claim(label="thm9/step/factorials", title="the binomial quotients written with factorials", section=S310,
          printed="proof of Izrek 9", where="third line of the induction step", kind=Kind.IDENTITY,
          statement=sp.And(eq(*FACT1), eq(*FACT2)),
          symbols={n: Natural(0), k: Natural(0), i: IndexRange(1, n + k), j: IndexRange(0, n)},
          strategy=AllOf((TermIdentity(FACT1[0], FACT1[1],
                                       LinearDomain((n, k, i, j), [n, k, j, n - j, i - 1 - j, k - i + 1 + j,
                                                                   i - 1, n + k + 1 - i])),
                          TermIdentity(FACT2[0], FACT2[1],
                                       LinearDomain((n, k, i, j), [n, k, j, n - j, i - j, k - i + j, i,
                                                                   n + k - i])))), numeric=_fact_num,
          expect=Verdict.PROVED_GENERAL,
          note="Proved where the printed factorials are defined, 0 <= i-1-j <= k (first "
               "quotient; the second is the same identity with i - 1 -> i); outside, the "
               "binomials are 0 by convention and the factorials of negative integers are "
               "undefined, so the printed line is read on its support.  The numeric check samples "
               "the full index box and compares only where defined."),
    claim(label="thm9/step", title="induction step: (3.31) applied to (3.32) at r = k gives (3.32) at k + 1",
          section=S310, printed="proof of Izrek 9", where="Pri r = k + 1 ... (whole display)",
          kind=Kind.IDENTITY, statement=eq(STEP_L1, thm9_rhs(k + 1, i)), symbols=SYM_STEP,
          strategy=SumIdentity(STEP_L1, thm9_rhs(k + 1, i), (), params=(n, k, i), param_domain=PD_STEP,
                             grid=lambda m: [{n: a, k: q, i: e} for a in range(m + 1) for q in range(m + 1)
                                             for e in range(1, a + q + 1)]), numeric=_step_num,
          expect=Verdict.PROVED_GENERAL, uses=("jaklic2013:thm9/step/factorials",),
          note="All n, k >= 0 and 1 <= i <= n + k: merged blocks, the coefficient range cut at "
               "i - j = 0 and i - j = k + 1 (outside, every binomial is 0), each term a verified "
               "multiple (i-j)/(k+1), ... of C(n,j) C(k+1,i-j)/C(n+k+1,i). At i = 0 and "
               "i = n + k + 1 the printed middle lines contain 0 * C(k, -1-j)/C(n+k, -1) (0/0); "
               "those ends are thm9/step-ends."),
    claim(label="thm9/step-ends", title="induction step at i = 0 and i = n + k + 1", section=S310,
          printed="proof of Izrek 9", where="the end points of the elevated polygon", kind=Kind.IDENTITY,
          statement=sp.And(eq(thm9_rhs(k, 0), thm9_rhs(k + 1, 0)),
                           eq(thm9_rhs(k, n + k), thm9_rhs(k + 1, n + k + 1))),
          symbols={**NET, n: Natural(0), k: Natural(0)},
          strategy=AllOf((SumIdentity(thm9_rhs(k, 0), thm9_rhs(k + 1, 0), (), params=(n, k), grid=_grid_nk),
                          SumIdentity(thm9_rhs(k, n + k), thm9_rhs(k + 1, n + k + 1), (), params=(n, k),
                                      grid=_grid_nk))),
          numeric=lambda S: (_nthm9(P_(S), S.k, 0) + _nthm9(P_(S), S.k, S.n + S.k),
                             _nthm9(P_(S), S.k + 1, 0) + _nthm9(P_(S), S.k + 1, S.n + S.k + 1)),
          expect=Verdict.PROVED_GENERAL,
          note="By (3.31) b_0^(k+1) = b_0^(k) and b_{n+k+1}^(k+1) = b_{n+k}^(k); both ends of "
               "(3.32) are b_0 and b_n; proved for all n, k >= 0 (merged sums, the range cut at "
               "j = 1, resp. j = n - 1)."),
    claim(label="thm9", title="Izrek 9 (3.32): b_i^(r) = sum_j b_j C(n,j) C(r,i-j)/C(n+r,i)", section=S310,
          printed="Izrek 9, (3.32)", where="the r-fold elevated polygon", kind=Kind.IDENTITY,
          statement=eq(sp.Symbol("b_i^{(r)}"), thm9_rhs(r, i)),
          symbols={**NET, n: Natural(0), r: Natural(1), i: IndexRange(0, n + r)},
          strategy=Deduction(("jaklic2013:thm9/base", "jaklic2013:thm9/step", "jaklic2013:thm9/step-ends"),
                             "induction on r: the base r = 1 is (3.31) (thm9/base); if (3.32) holds at "
                             "r = k, one step (3.31) at degree n + k gives (3.32) at k + 1 for "
                             "1 <= i <= n+k (thm9/step) and at the ends (thm9/step-ends)",
                             exact_check=lambda rng: _thm9_exact(4, rng)), numeric=_thm9_num,
          expect=Verdict.PROVED_GENERAL,
          uses=("jaklic2013:thm9/base", "jaklic2013:thm9/step", "jaklic2013:thm9/step-ends"),
          note="Exact cross-check: r-fold (3.31) with rational points against (3.32) for "
               "n, r <= 4; numeric: repeated elevation in mpmath."),
    claim(label="thm9/remark",
          title="the coefficients of (3.32) form the hypergeometric distribution "
                "(they sum to 1)", section=S310, printed="Opomba after (3.32)",
          where="hipergeometrijska porazdelitev", kind=Kind.IDENTITY, statement=eq(REMARK, 1),
          symbols={n: Natural(0), r: Natural(0), i: IndexRange(0, n + r)},
          strategy=SumIdentity(REMARK, sp.Integer(1), (), params=(n, r, i), general=False,
                             grid=lambda m: [{n: a, r: q, i: e} for a in range(m + 1) for q in range(m + 1)
                                             for e in range(a + q + 1)]),
          numeric=lambda S: (sum(mpmath.mpf(nm.binom(S.n, q) * nm.binom(S.r, S.i - q))
                                 / nm.binom(S.n + S.r, S.i) for q in range(S.n + 1)
                                 if 0 <= S.i - q <= S.r), 1), expect=Verdict.PROVED_FIXED,
          note="Vandermonde's identity, a sum without control points (outside the sum prover); "
               "exact for n, r <= max_n and all i. Only the normalization of a hypergeometric "
               "distribution (n, r, i) is checked, not the naming."),
]

# ============================================================================================
# Izrek 10 (3.33), (3.34) and the Stirling lines
# ============================================================================================

LIM_SYMS = {n: Natural(0), j: IndexRange(0, n), t: Interval("1/97", "96/97")}


def _lim_items(nn: int) -> list:
    out = []
    for jj in range(nn + 1):
        d = LinearDomain((i, r), [r, i - jj, r + jj - i])
        out.append((binom(r, i - jj) / binom(r + nn, i), falling_ratio(nn, jj, i, r), d,
                    t**jj * (1 - t) ** (nn - jj), f"j = {jj}"))
    return out


def _sqrt_items(nn: int) -> list:
    out = []
    for jj in range(nn + 1):
        rad = r * i * (r + nn - i) / ((i - jj) * (r - i + jj) * (r + nn))
        out.append((rad, rad, None, sp.Integer(1), f"radicand, j = {jj}"))
    return out


def _rate_check(f: Any, label: str) -> Any:
    """Numeric evidence for a limit r -> oo: the error at r = 10^2..10^6 (i nearest t(n+r))
    decreases like 1/r (each tenfold r divides it by at least 5) and ends below 10^-4."""

    def check(digits: int, seed: int) -> NumericOutcome:
        rng = random.Random(f"{seed}:{label}")
        worst, bad, count = mpmath.mpf(0), [], 0
        with mpmath.workdps(digits):
            for _ in range(12):
                nn = rng.randint(0, 8)
                jj = rng.randint(0, nn)
                x = mpmath.mpf(rng.randint(5, 95)) / 100
                errs = []
                for e in range(2, 7):
                    rr = 10**e
                    ii = int(mpmath.nint(x * (nn + rr)))
                    errs.append(abs(f(nn, jj, rr, ii, x)))
                    count += 1
                # errors below the working precision are rounding noise, not a rate
                floor = mpmath.mpf(10) ** (-(digits - 8))
                if errs[-1] > mpmath.mpf(10) ** -4 or any(
                        b2 > a2 / 5 for a2, b2 in zip(errs, errs[1:], strict=False)
                        if a2 > floor and b2 > floor):
                    bad.append(f"n={nn}, j={jj}, t={x}: errors {[mpmath.nstr(z, 3) for z in errs]}")
                worst = max(worst, errs[-1])
        return NumericOutcome(ok=not bad, digits=digits, max_error=worst, points=count,
                              tolerance=mpmath.mpf(10) ** -4,
                              method="mpmath: error at r = 10^2..10^6 decreases like 1/r",
                              worst={"bad": bad[:3]} if bad else None)

    return check


def _ratio_err(nn: int, jj: int, rr: int, ii: int, x: Any) -> Any:
    val = mpmath.binomial(rr, ii - jj) / mpmath.binomial(rr + nn, ii)
    return val - (ii / mpmath.mpf(nn + rr)) ** jj * (1 - ii / mpmath.mpf(nn + rr)) ** (nn - jj)


def _stirling1(nn: int, jj: int, rr: int, ii: int) -> Any:
    R, I, N, J = (mpmath.mpf(z) for z in (rr, ii, nn, jj))
    root = mpmath.sqrt(R * I * (R + N - I) / ((I - J) * (R - I + J) * (R + N)))
    return root * mpmath.exp(R * mpmath.log(R) + I * mpmath.log(I) + (R + N - I) * mpmath.log(R + N - I)
                             - (I - J) * mpmath.log(I - J) - (R - I + J) * mpmath.log(R - I + J)
                             - (R + N) * mpmath.log(R + N))


def _stirling_err(nn: int, jj: int, rr: int, ii: int, x: Any) -> Any:
    exact = mpmath.binomial(rr, ii - jj) / mpmath.binomial(rr + nn, ii)
    return _stirling1(nn, jj, rr, ii) / exact - 1


def _rewrite_check(max_n: int, rng: random.Random) -> tuple[bool, dict | None, str]:
    """The second Stirling line equals the first: squares compared exactly in Q."""
    count = 0
    for nn in range(max_n + 1):
        for jj in range(nn + 1):
            for _ in range(4):
                rr = rng.randint(jj + 2, 30)
                ii = rng.randint(jj + 1, rr + jj - 1)
                R, I, N, J = (Fraction(z) for z in (rr, ii, nn, jj))
                if I - J <= 0 or R - I + J <= 0 or R + N - I <= 0:
                    continue
                rad1 = R * I * (R + N - I) / ((I - J) * (R - I + J) * (R + N))
                pow1 = (R**rr * I**ii * (R + N - I) ** (rr + nn - ii)
                        / ((I - J) ** (ii - jj) * (R - I + J) ** (rr - ii + jj) * (R + N) ** (rr + nn)))
                rad2 = R * I * (1 - I / (R + N)) / ((I - J) * (1 - (I - J) / R) * R)
                pow2 = ((1 - I / (R + N)) ** (rr + nn - ii) * (I / (R + N)) ** ii
                        / (((I - J) / R) ** rr * (R / (I - J) - 1) ** (rr - ii + jj)))
                count += 1
                if rad1 * pow1**2 != rad2 * pow2**2:
                    return False, {"n": nn, "j": jj, "r": rr, "i": ii}, ""
    return True, None, f"squares of both lines equal exactly at {count} integer points (n <= {max_n})"


def _thm10_items(nn: int) -> list:
    return [(binom(r, i - jj) / binom(r + nn, i), falling_ratio(nn, jj, i, r),
             LinearDomain((i, r), [r, i - nn, r - i]), t**jj * (1 - t) ** (nn - jj),
             f"coefficient of b_{jj}") for jj in range(nn + 1)]


def _thm10_num(digits: int, seed: int) -> NumericOutcome:
    """Elevated polygons converge: max over a few t of |b_i^(r) - b(t)|, i nearest t(n+r),
    for r = 2^2..2^8 by repeated (3.31); the error must decrease (about like 1/r)."""
    rng = random.Random(f"{seed}:thm10")
    bad, worst, count = [], mpmath.mpf(0), 0
    with mpmath.workdps(digits):
        for deg in (1, 2, 3, 5):
            net = nm.random_net(rng, deg)
            p = [tuple(nm.to_mpf(z) for z in net[(q, deg - q)]) for q in range(deg + 1)]
            errs, cur, done = [], list(p), 0
            for e in range(2, 9):
                cur = _nelev_r(cur, 2**e - done)
                done = 2**e
                err = mpmath.mpf(0)
                for x in (mpmath.mpf(1) / 5, mpmath.mpf(1) / 2, mpmath.mpf(4) / 5):
                    ii = int(mpmath.nint(x * (deg + done)))
                    xi = mpmath.mpf(ii) / (deg + done)
                    err = max(err, mpmath.norm(mpmath.matrix(vadd((1, cur[ii]), (-1, nbez(p, xi))))))
                    count += 1
                errs.append(err)
            floor = mpmath.mpf(10) ** (-(digits - 8))  # below it: rounding noise (degree 1 is exact)
            if any(b2 > a2 * mpmath.mpf("0.75") for a2, b2 in zip(errs, errs[1:], strict=False)
                   if a2 > floor and b2 > floor):
                bad.append(f"degree {deg}: {[mpmath.nstr(z, 3) for z in errs]}")
            worst = max(worst, errs[-1])
    return NumericOutcome(ok=not bad and worst < 0.1, digits=digits, max_error=worst, points=count,
                          tolerance=mpmath.mpf("0.1"),
                          method="mpmath: |b_i^(r) - b(i/(n+r))| for r = 4..256 decreasing",
                          worst={"bad": bad} if bad else None)


LIMITS = [
    claim(label="eq3.34", title="(3.34): C(r, i-j)/C(r+n, i) -> t^j (1-t)^{n-j} as i/(n+r) -> t",
          section=S310, printed="(3.34)", where="Dokažimo, da velja", kind=Kind.LIMIT,
          statement=sp.Eq(sp.Limit(binom(r, i - j) / binom(r + n, i), r, sp.oo),
                          t**j * (1 - t) ** (n - j), evaluate=False),
          latex=r"\lim_{\frac{i}{n+r}\to t}\frac{\binom{r}{i-j}}{\binom{r+n}{i}} = t^j(1-t)^{n-j}",
          symbols=LIM_SYMS,
          strategy=LimitFixed(_lim_items, i, r, numeric_check=_rate_check(_ratio_err, "eq3.34")),
          numeric=None, expect=Verdict.PROVED_FIXED,
          note="For fixed n and j the quotient is a finite product of j + (n - j) linear factors "
               "over n (term prover, symbolic i and r, on j <= i <= r + j, which holds eventually "
               "for 0 < t < 1); with h = 1/(n+r) it is a rational function continuous at h = 0 "
               "whose value there is t^j (1-t)^{n-j}: exact for every n <= min(max_n, 12) and all "
               "j <= n. The end points t = 0, 1 are not covered. Numerically: the error decreases "
               "like 1/r."),
    claim(label="eq3.34/stirling-rewrite", title="the second Stirling line is the first rearranged",
          section=S310, printed="proof of (3.34)", where="Dobljeni izraz preoblikujemo v", kind=Kind.IDENTITY,
          statement=sp.Symbol("Stirling line 1 = Stirling line 2"),
          symbols={n: Natural(0), j: IndexRange(0, n)},
          strategy=ExactCheck(_rewrite_check, numeric_check=None),
          numeric=lambda S: (_stirling1(S.n, S.j, 40, 20 + S.j // 2),
                             _stirling2(S.n, S.j, 40, 20 + S.j // 2)), expect=Verdict.PROVED_FIXED,
          note="Both lines are sqrt(rational) * rational at integer arguments; their squares are "
               "compared exactly in Q at random integer points (fixed values only)."),
    claim(label="eq3.34/stirling-sqrt", title="the square root in the Stirling line tends to 1", section=S310,
          printed="proof of (3.34)", where="Izraz pod korenom konvergira proti 1", kind=Kind.LIMIT,
          statement=sp.Symbol("sqrt(r i (r+n-i)/((i-j)(r-i+j)(r+n))) -> 1"), symbols=LIM_SYMS,
          strategy=LimitFixed(_sqrt_items, i, r, numeric_check=_rate_check(
                       lambda nn, jj, rr, ii, x: mpmath.sqrt(mpmath.mpf(rr) * ii * (rr + nn - ii)
                                                             / ((ii - jj) * (rr - ii + jj) * (rr + nn))) - 1,
                       "sqrt")), numeric=None, expect=Verdict.PROVED_FIXED,
          note="The radicand is a rational function of (i, r): its limit 1 is exact for every "
               "n <= min(max_n, 12), j <= n, 0 < t < 1 (sqrt is continuous)."),
    claim(label="eq3.34/stirling",
          title="Stirling's approximation of C(r,i-j)/C(r+n,i) is asymptotic "
                "(ratio -> 1)", section=S310, printed="proof of (3.34)",
          where="Z uporabo Stirlingove formule", kind=Kind.LIMIT,
          statement=sp.Symbol("Stirling approximation / exact -> 1"), symbols=LIM_SYMS,
          strategy=ExactCheck(None, numeric_check=_rate_check(_stirling_err, "stirling")), numeric=None,
          expect=Verdict.NUMERIC_ONLY,
          note="The printed '≈' is read as an asymptotic statement: approximation / exact -> 1 "
               "as r -> oo with i/(n+r) -> t (it is not an equality: at finite r the ratio "
               "differs from 1 by O(1/r)). Checked numerically only (the error decreases like "
               "1/r); the text's remaining claim that the non-root factor tends to "
               "t^j (1-t)^{n-j} is implied by eq3.34 together with this and eq3.34/stirling-sqrt."),
    claim(label="thm10", title="Izrek 10 (3.33): the elevated polygons converge to the curve", section=S310,
          printed="Izrek 10, (3.33)", where="lim E^r P = B P", kind=Kind.LIMIT,
          statement=sp.Symbol(r"\lim_{r\to\infty} E^r P = B P"),
          latex=r"\lim_{r\to\infty}\mathcal{E}^r\mathbf{P} = \mathcal{B}\mathbf{P}",
          symbols={n: Natural(0), t: Interval("1/97", "96/97")},
          strategy=LimitFixed(_thm10_items, i, r, numeric_check=_thm10_num), numeric=None,
          expect=Verdict.PROVED_FIXED, uses=("jaklic2013:thm9", "jaklic2013:eq3.34"),
          note="By (3.32) b_i^(r) = sum_j b_j C(n,j) q_j(i, r) with q_j the quotient of (3.34); "
               "each q_j tends to t^j(1-t)^{n-j} (exact for every fixed n <= min(max_n, 12), on "
               "n <= i <= r, which holds eventually for 0 < t < 1), so the finite sum tends to "
               "sum_j b_j B_j^n(t). Numerically: polygons elevated up to r = 256 by (3.31) approach "
               "the curve with decreasing error."),
]


def _stirling2(nn: int, jj: int, rr: int, ii: int) -> Any:
    R, I, N, J = (mpmath.mpf(z) for z in (rr, ii, nn, jj))
    root = mpmath.sqrt(R * I * (1 - I / (R + N)) / ((I - J) * (1 - (I - J) / R) * R))
    return root * (1 - I / (R + N)) ** (R + N - I) * (I / (R + N)) ** I / (
        ((I - J) / R) ** R * (R / (I - J) - 1) ** (R - I + J))


CLAIMS: list[Claim] = [*ELEVATION, *LIMITS]


# claims whose argument the kernel cannot check yet: the verdict the kernel gives (an
# earlier prover's proof stays in the record as untrusted evidence)
CLAIMS = awaiting_kernel(CLAIMS, {
    "eq3.34": (Verdict.NUMERIC_ONLY,
        "a limit (Stirling's formula), checked outside the kernel; limits are not in the "
        "kernel's language."),
    "eq3.34/stirling-rewrite": (Verdict.NUMERIC_ONLY,
        "a step of a limit computation (Stirling's formula), checked outside the kernel; limits "
        "are not in the kernel's language."),
    "eq3.34/stirling-sqrt": (Verdict.NUMERIC_ONLY,
        "a step of a limit computation (Stirling's formula), checked outside the kernel; limits "
        "are not in the kernel's language."),
    "thm10": (Verdict.NUMERIC_ONLY,
        "a limit (the convergence of Bernstein polynomials), checked outside the kernel; limits "
        "are not in the kernel's language."),
})
