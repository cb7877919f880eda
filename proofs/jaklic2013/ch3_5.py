"""jaklic2013 §3.5: Izrek 6 (3.21)."""

from __future__ import annotations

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
)
from casteljau.strategies.blossom import (
    DerivativeFixed,
)
from casteljau.strategies.core import SumIdentity
from casteljau.strategies.rational import Argued, Deduction
from casteljau.symbolic.functions import bern, binom
from casteljau.symbolic.linear import LinearDomain

from .ch3_blossom_common import (
    CURVE,
    NET,
    P_,
    S35,
    casteljau_pt,
    delta,
    eq,
    grid_nr,
    ncolumn,
    ndelta,
    nderiv,
    vadd,
)
from .common import b, claim, i, j, n, r, t

# ============================================================================================
# Izrek 6 (3.21)
# ============================================================================================

THM6_L2 = sp.Sum(binom(r, i) * (-1) ** (r - i) * casteljau_pt(i, n - r, t), (i, 0, r))
THM6_L3 = sp.Sum(sp.Sum(binom(r, i) * (-1) ** (r - i) * b[i + j] * bern(j, n - r, t), (i, 0, r)),
                 (j, 0, n - r))
THM6_L4 = sp.Sum(delta(r, j) * bern(j, n - r, t), (j, 0, n - r))
SYM_NR = {**NET, n: Natural(0), r: IndexRange(0, n), t: Interval(0, 1)}
PD_NR = LinearDomain((n, r), [n, r, n - r])


def _thm6_num(S: Any) -> tuple:
    p = P_(S)
    col = ncolumn(p, S.t, S.n - S.r)
    lhs = vadd(*[(nm.bernstein(q, S.n - S.r, S.t), ndelta(p, S.r, q))
                 for q in range(S.n - S.r + 1)])
    return lhs, ndelta(col, S.r, 0)


def _eq321_num(S: Any) -> tuple:
    p = P_(S)
    col = ncolumn(p, S.t, S.n - S.r)
    fac = mpmath.factorial(S.n) / mpmath.factorial(S.n - S.r)
    return nderiv(p, S.r, S.t), tuple(fac * x for x in ndelta(col, S.r, 0))


def _r1_num(S: Any) -> tuple:
    p = P_(S)
    col = ncolumn(p, S.t, S.n - 1)
    return nderiv(p, 1, S.t), tuple(S.n * (x - y) for x, y in zip(col[1], col[0], strict=True))


THM6 = [
    claim(label="thm6/swap", title="proof of Izrek 6: sum_i C(r,i)(-1)^(r-i) b_i^{n-r}(t) = sum_j sum_i ...",
          section=S35, printed="proof of Izrek 6",
          where="lines 2-3 of the display (3.8 inserted, sums swapped)", kind=Kind.IDENTITY,
          statement=eq(THM6_L2, THM6_L3), symbols=SYM_NR,
          strategy=SumIdentity(THM6_L2, THM6_L3, (t,), params=(n, r), param_domain=PD_NR, grid=grid_nr()),
          numeric=_thm6_num, expect=Verdict.PROVED_GENERAL, uses=("jaklic2013:thm5",),
          note="b_i^{n-r}(t) written by (3.8) (Izrek 5, thm5); the double sum over b_{i+j} keeps "
               "i as an inner index of the subscript i + j, and the swapped sums are compared "
               "whole over the same rectangle."),
    claim(label="thm6/suffices", title="sum_j Delta^r b_j B_j^{n-r}(t) = Delta^r b_0^{n-r}(t)", section=S35,
          printed="proof of Izrek 6", where="Dovolj je dokazati ... (first and last line of the display)",
          kind=Kind.IDENTITY, statement=eq(THM6_L4, THM6_L2), symbols=SYM_NR,
          strategy=SumIdentity(THM6_L4, THM6_L2, (t,), params=(n, r), param_domain=PD_NR, grid=grid_nr()),
          numeric=_thm6_num, expect=Verdict.PROVED_GENERAL, uses=("jaklic2013:thm6/swap", "jaklic2013:thm5")),
    claim(label="eq3.21", title="Izrek 6 (3.21): d^r/dt^r b^n(t) = n!/(n-r)! Delta^r b_0^{n-r}(t)",
          section=S35, printed="Izrek 6, (3.21)", where="derivatives by de Casteljau intermediate points",
          kind=Kind.IDENTITY,
          statement=eq(sp.Derivative(CURVE, (t, r)), sp.factorial(n) / sp.factorial(n - r) * THM6_L2),
          symbols=SYM_NR,
          strategy=Argued(Deduction(("jaklic2013:eq3.17", "jaklic2013:thm6/suffices"),
                                    "d^r/dt^r b^n = n!/(n-r)! sum_j Delta^r b_j B_j^{n-r} (3.17) "
                                    "= n!/(n-r)! Delta^r b_0^{n-r}(t) (thm6/suffices, the intermediate "
                                    "points by Izrek 5)"),
                          DerivativeFixed(CURVE, sp.factorial(n) / sp.factorial(n - r) * THM6_L2, t, r,
                                          (t,), grid_nr())), numeric=_eq321_num,
          expect=Verdict.PROVED_GENERAL, uses=("jaklic2013:eq3.17", "jaklic2013:thm6/suffices"),
          note="Exact check: the expanded polynomials differentiated for every n <= max_n and "
               "r <= n (numeric side: power form of the curve, differentiated termwise)."),
    claim(label="thm6/r1", title="r = 1: d/dt b^n(t) = n [b_1^{n-1}(t) - b_0^{n-1}(t)]", section=S35,
          printed="after Izrek 6", where="V primeru r = 1", kind=Kind.IDENTITY,
          statement=eq(sp.Derivative(CURVE, t),
                       n * (casteljau_pt(1, n - 1, t) - casteljau_pt(0, n - 1, t))),
          symbols={**NET, n: Natural(1), t: Interval(0, 1)},
          strategy=Argued(SumIdentity(sp.Derivative(CURVE, t),
                                      n * (casteljau_pt(1, n - 1, t) - casteljau_pt(0, n - 1, t)), (t,),
                                      params=(n,), param_domain=LinearDomain((n,), [n - 1])),
                          DerivativeFixed(CURVE, n * (casteljau_pt(1, n - 1, t) - casteljau_pt(0, n - 1, t)),
                                          t, sp.Integer(1), (t,),
                                          lambda m: [{n: a} for a in range(1, m + 1)])), numeric=_r1_num,
          expect=Verdict.PROVED_GENERAL, uses=("jaklic2013:thm5",),
          note="General: the curve differentiated summand by summand, the intermediate points by "
               "(3.8); exact check by differentiating the expanded polynomial at each n."),
]


CLAIMS: list[Claim] = [*THM6]
