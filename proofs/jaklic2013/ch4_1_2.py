"""jaklic2013 §4.1.2: the de Casteljau algorithm (4.4)."""

from __future__ import annotations

import sympy as sp

from casteljau.model.claim import (
    Claim,
    IndexRange,
    Natural,
    Points,
    Verdict,
)
from casteljau.numeric import tensor as nt
from casteljau.strategies.core import SumIdentity
from casteljau.strategies.rational import Argued, Deduction
from casteljau.strategies.tensor import PairCheck, Poly
from casteljau.symbolic.functions import bern
from casteljau.symbolic.linear import LinearDomain

from .ch4_common import MN, S_MN, UV, _id, _lin, _ring, _rnet, _sum2, _vec, l
from .common import b, claim, i, j, k, m, n, r, u, v

# =============================================================================================
# 4.1.2 The de Casteljau algorithm (4.4)
# =============================================================================================
SEC2 = "4.1.2"


def _P(di: int, dj: int, rr) -> sp.Expr:
    return sp.Sum(b[i + di + k, j + dj + l] * bern(k, rr, u) * bern(l, rr, v), (k, 0, rr), (l, 0, rr))


STEP_L = (1 - u) * (1 - v) * _P(0, 0, r - 1) + (1 - u) * v * _P(0, 1, r - 1) + u * (1 - v) * _P(
    1, 0, r - 1) + u * v * _P(1, 1, r - 1)
STEP_R = _P(0, 0, r)
D_RIJ = LinearDomain((r, i, j), [r - 1, i, j])


def _casteljau_levels(P: Poly, net: list, x, y) -> list:
    """The square scheme (4.4) on flint polynomials: levels r = 0..n of b^{r,r}_{i,j}."""
    levels = [net]
    while len(levels[-1]) > 1 and len(levels[-1][0]) > 1:
        g = levels[-1]
        levels.append([[(1 - x) * ((1 - y) * g[a][q] + y * g[a][q + 1])
                        + x * ((1 - y) * g[a + 1][q] + y * g[a + 1][q + 1])
                        for q in range(len(g[0]) - 1)] for a in range(len(g) - 1)])
    return levels


def _step_check(rr: int, ii: int) -> tuple[bool, dict | None]:
    """(4.4) applied to the hypothesis for r - 1 gives the formula for r (exact, fixed r, i, j)."""
    if rr < 1:
        return True, None
    jj = (ii + 1) // 2
    P, net = _ring(ii + rr + 1, jj + rr + 1)
    x, y = P.var("u"), P.var("v")

    def form(di, dj, deg):
        return sum((net[ii + di + a][jj + dj + q] * P.bern(a, deg, x) * P.bern(q, deg, y)
                    for a in range(deg + 1) for q in range(deg + 1)), P.const(0))

    lhs = (1 - x) * ((1 - y) * form(0, 0, rr - 1) + y * form(0, 1, rr - 1)) + x * (
        (1 - y) * form(1, 0, rr - 1) + y * form(1, 1, rr - 1))
    ok = lhs == form(0, 0, rr)
    return ok, None if ok else {"r": rr, "i": ii, "j": jj}


def _intermediate_check(a: int, cc: int) -> tuple[bool, dict | None]:
    """b^{r,r}_{i,j} by (4.4) = sum_k sum_l b_{i+k,j+l} B_k^r(u) B_l^r(v), every r, i, j (n = a)."""
    if cc != a:
        return True, None
    P, net = _ring(a, a)
    x, y = P.var("u"), P.var("v")
    for rr, grid in enumerate(_casteljau_levels(P, net, x, y)):
        for ii in range(len(grid)):
            for jj in range(len(grid[0])):
                want = sum((net[ii + p][jj + q] * P.bern(p, rr, x) * P.bern(q, rr, y)
                            for p in range(rr + 1) for q in range(rr + 1)), P.const(0))
                if grid[ii][jj] != want:
                    return False, {"n": a, "r": rr, "i": ii, "j": jj}
    return True, None


def _direct(P: Poly, net: list, x, y):
    """The direct algorithm of the text for any (m, n): square part, then the curve scheme."""
    g = _casteljau_levels(P, net, x, y)[-1]
    if len(g) > 1:
        return P.casteljau([row[0] for row in g], x)[-1][0]
    return P.casteljau(g[0], y)[-1][0]


def _unequal_check(a: int, cc: int) -> tuple[bool, dict | None]:
    P, net = _ring(a, cc)
    x, y = P.var("u"), P.var("v")
    ok = _direct(P, net, x, y) == P.surface(net, x, y)
    return ok, None if ok else {"m": a, "n": cc}


def _num_casteljau(S):
    net = _rnet(S, S.n, S.n)
    return nt.tensor_casteljau(net, S.u, S.v), _sum2(net, S.u, S.v)


def _num_intermediate(S):
    net = _rnet(S, S.n, S.n)
    levels = nt.tensor_casteljau(net, S.u, S.v, all_levels=True)
    got = levels[S.r][S.i][S.j]
    sub = [[net[S.i + p][S.j + q] for q in range(S.r + 1)] for p in range(S.r + 1)]
    return got, _sum2(sub, S.u, S.v)


def _num_unequal(S):
    net = _rnet(S, S.m, S.n)
    return nt.tensor_casteljau(net, S.u, S.v), _sum2(net, S.u, S.v)


NRIJ = {b: Points(3), n: Natural(0), r: IndexRange(0, n), i: IndexRange(0, n - r),
        j: IndexRange(0, n - r), **UV}
CASTELJAU_ARG = ("induction on r: the base r = 0 (eq4.4/base) and the step (eq4.4/step: the "
                 "bilinear combination (4.4) of the formula for r - 1 at (i, j), (i, j+1), "
                 "(i+1, j), (i+1, j+1) is the formula for r)")

CLAIMS: list[Claim] = [
    claim(label="eq4.4/base", title="(4.4) base r = 0: sum_{k,l=0}^0 b_{i+k,j+l} B_k^0 B_l^0 = b_{i,j}",
          section=SEC2, printed="(4.4)", where="kjer je b^{0,0}_{i,j} = b_{i,j}",
          statement=sp.Eq(_P(0, 0, 0), b[i, j]),
          symbols={b: Points(3), n: Natural(0), i: IndexRange(0, n), j: IndexRange(0, n), **UV},
          strategy=SumIdentity(_P(0, 0, 0), b[i, j], (u, v), params=(i, j)),
          numeric=lambda S: (_sum2([[_rnet(S, 0, 0)[0][0]]], S.u, S.v), _vec(_rnet(S, 0, 0)[0][0])),
          expect=Verdict.PROVED_GENERAL),
    claim(label="eq4.4/step",
          title="(4.4) induction step: [1-u, u] [b^{r-1,r-1}] [1-v, v]^T of the formula "
                "for r-1 is sum_{k,l=0}^r b_{i+k,j+l} B_k^r(u) B_l^r(v)", section=SEC2, printed="(4.4)",
          where="Za r = 1, ..., n ter i, j = 0, ..., n - r izracunaj", statement=sp.Eq(STEP_L, STEP_R),
          symbols={b: Points(3), n: Natural(1), r: IndexRange(1, n), i: IndexRange(0, n - r),
                   j: IndexRange(0, n - r), **UV},
          strategy=Argued(SumIdentity(STEP_L, STEP_R, (u, v), params=(r, i, j), param_domain=D_RIJ),
                             PairCheck(_step_check, "", cap=6, lo=(1, 0))),
          numeric=lambda S: (_lin(((1 - S.u) * (1 - S.v), _sum2(_sub(S, 0, 0, S.r - 1), S.u, S.v)),
                                  ((1 - S.u) * S.v, _sum2(_sub(S, 0, 1, S.r - 1), S.u, S.v)),
                                  (S.u * (1 - S.v), _sum2(_sub(S, 1, 0, S.r - 1), S.u, S.v)),
                                  (S.u * S.v, _sum2(_sub(S, 1, 1, S.r - 1), S.u, S.v))),
                             _sum2(_sub(S, 0, 0, S.r), S.u, S.v)), expect=Verdict.PROVED_GENERAL,
          uses=(_id("eq4.4/base"),),
          note="The four blocks of each product B_k^r B_l^r (Izrek 3 in u and in v) are merged "
               "by the block algebra of symbolic/sums.py. Exact check: r = 1..6 and the "
               "windows (i, j) = (q, ceil(q/2)), q = 0..6."),
]


def _sub(S, di: int, dj: int, rr: int) -> list:
    net = _rnet(S, S.n + 1, S.n + 1)
    return [[net[S.i + di + p][S.j + dj + q] for q in range(rr + 1)] for p in range(rr + 1)]


CLAIMS += [
    claim(label="eq4.4/intermediate",
          title="(4.4): b^{r,r}_{i,j}(u,v) = sum_{k,l=0}^r b_{i+k,j+l} B_k^r(u) "
                "B_l^r(v)", section=SEC2, printed="(4.4)",
          where="intermediate points of the de Casteljau scheme",
          statement=sp.Eq(sp.Symbol(r"\mathbf{b}^{r,r}_{i,j}(u,v)"), STEP_R), symbols=NRIJ,
          strategy=Argued(Deduction((_id("eq4.4/base"), _id("eq4.4/step")), CASTELJAU_ARG),
                          PairCheck(_intermediate_check, "")), numeric=_num_intermediate,
          expect=Verdict.PROVED_GENERAL, uses=(_id("eq4.4/base"), _id("eq4.4/step")),
          note="The tensor-product analogue of Izrek 5 (3.8); exact check by the recursion (4.4) "
               "on flint polynomials for n <= 8, every r, i, j."),
    claim(label="eq4.4", title="(4.4): b^{n,n}_{0,0}(u,v) is the point b^{n,n}(u,v) of (4.7)", section=SEC2,
          printed="(4.4)",
          where="b^{n,n}_{0,0} je tocka ... na Bezierovi ploskvi b^{n,n}; 'sta ekvivalentni'",
          statement=sp.Eq(sp.Symbol(r"\mathbf{b}^{n,n}_{0,0}(u,v)"), S_MN.subs(m, n)),
          symbols={b: Points(3), n: Natural(0), **UV},
          strategy=Argued(Deduction((_id("eq4.4/intermediate"),), "eq4.4/intermediate at r = n, i = j = 0"),
                          PairCheck(_intermediate_check, "")), numeric=_num_casteljau,
          expect=Verdict.PROVED_GENERAL, uses=(_id("eq4.4/intermediate"),)),
    claim(label="eq4.4/unequal",
          title="the direct de Casteljau algorithm for degree (m, n), m != n: square "
                "steps on the subnet, then the curve algorithm, gives (4.7)", section=SEC2, printed="4.1.2",
          where="se najprej izvede algoritem na 'kvadratni kontrolni podmrezi', nato ... za krivulje",
          statement=sp.Eq(sp.Symbol(r"\mathrm{dC}_{m,n}(u,v)"), S_MN), symbols=MN,
          strategy=PairCheck(_unequal_check, "no general proof: after min(m, n) square steps the curve "
                             "scheme gives sum_i b^{n,n}_{i,0} B_i^{m-n}(u), and the coefficient of "
                             "b_{k,l} is the convolution sum_{i+p=k} B_i^{m-n} B_p^n = B_k^m, a (3.10)-"
                             "type identity (Vandermonde): the sum algebra compares such an inner sum only "
                             "whole "
                             "(renaming, reflection), and SumIdentity does not prove it"),
          numeric=_num_unequal, expect=Verdict.PROVED_FIXED, uses=(_id("eq4.4/intermediate"),),
          note="PROVED_FIXED: exact for every m, n <= 8 (both m > n and n > m)."),
]
