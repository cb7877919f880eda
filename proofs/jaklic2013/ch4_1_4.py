"""jaklic2013 §4.1.4: properties."""

from __future__ import annotations

from fractions import Fraction
from math import comb

import mpmath
import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import (
    Claim,
    Kind,
    Natural,
    Points,
    Real,
    Verdict,
    awaiting_kernel,
)
from casteljau.numeric import tensor as nt
from casteljau.strategies.core import SumIdentity
from casteljau.strategies.rational import AllOf, Argued, Deduction
from casteljau.strategies.tensor import ExactFacts, PairCheck
from casteljau.symbolic.exact import Exact
from casteljau.symbolic.functions import bern

from .ch4_1_3 import IPTS
from .ch4_common import S_MN, UV, _bs, _id, _rnet, _sum2, _sum_pairs, _vec
from .common import b, claim, i, j, m, n, u, v

# =============================================================================================
# 4.1.4 Properties
# =============================================================================================
SEC4 = "4.1.4"
A0, A1 = sp.symbols("alpha0 alpha1", real=True)
S_AFF_L = A1 * S_MN + A0
S_AFF_R = sp.Sum((A1 * b[i, j] + A0) * bern(i, m, u) * bern(j, n, v), (i, 0, m), (j, 0, n))
SUM_BB = sp.Sum(bern(i, m, u) * bern(j, n, v), (i, 0, m), (j, 0, n))
SUM_BB_NESTED = sp.Sum(sp.Sum(bern(i, m, u), (i, 0, m)) * bern(j, n, v), (j, 0, n))
S_AFF_LIN = A1 * S_MN + A0 * SUM_BB


def _not_projective() -> tuple[bool, str, dict | None]:
    """P(x) = x / (1 + x) on the line; the bilinear net b_00 = b_01 = 0, b_10 = b_11 = 1
    (x(u, v) = u) at (1/2, 1/2): P(x) = 1/3 but the surface of the mapped net gives 1/4."""
    half = Fraction(1, 2)
    net = [[Fraction(0), Fraction(0)], [Fraction(1), Fraction(1)]]

    def surf(g):
        return sum(g[p][q] * (half if p else 1 - half) * (half if q else 1 - half)
                   for p in (0, 1) for q in (0, 1))

    def proj(x):
        return x / (1 + x)

    lhs = proj(surf(net))
    rhs = surf([[proj(x) for x in row] for row in net])
    ok = lhs != rhs
    return ok, f"P(x(1/2,1/2)) = {lhs}, surface of P(b_ij) at (1/2,1/2) = {rhs}", None


def _num_not_projective(S):
    """P(x) = x/(1+x) against the net b_00 = b_01 = 0, b_10 = b_11 = 1, at (u, v): the
    difference P(x(u,v)) - (surface of P(b_ij))(u,v) = u/(1+u) - u/2."""
    net = [[(0,), (0,)], [(1,), (1,)]]
    mapped = [[(nm.to_mpf(p[0]) / (1 + nm.to_mpf(p[0])),) for p in row] for row in net]
    x = nt.tensor_bezier(net, S.u, S.v)[0]
    return x / (1 + x) - nt.tensor_bezier(mapped, S.u, S.v)[0], S.u / (1 + S.u) - S.u / 2


def _nonneg_check(a: int, cc: int) -> tuple[bool, dict | None]:
    for p in range(a + 1):
        for q in range(cc + 1):
            for x in (Fraction(e, 7) for e in range(8)):
                for y in (Fraction(e, 5) for e in range(6)):
                    val = comb(a, p) * x**p * (1 - x) ** (a - p) * comb(cc, q) * y**q * (1 - y) ** (cc - q)
                    if val < 0:
                        return False, {"m": a, "n": cc, "i": p, "j": q, "u": str(x), "v": str(y)}
    return True, None


def _boundary(lhs_sub: dict, rhs: sp.Expr, cont: tuple) -> SumIdentity:
    return SumIdentity(S_MN, rhs, cont, params=(m, n), subs=lhs_sub)


BOUNDARY = (({v: sp.Integer(0)}, sp.Sum(b[i, 0] * bern(i, m, u), (i, 0, m)), (u,)),
            ({v: sp.Integer(1)}, sp.Sum(b[i, n] * bern(i, m, u), (i, 0, m)), (u,)),
            ({u: sp.Integer(0)}, sp.Sum(b[0, j] * bern(j, n, v), (j, 0, n)), (v,)),
            ({u: sp.Integer(1)}, sp.Sum(b[m, j] * bern(j, n, v), (j, 0, n)), (v,)))
CORNERS = (({u: 0, v: 0}, b[0, 0]), ({u: 1, v: 0}, b[m, 0]), ({u: 0, v: 1}, b[0, n]),
           ({u: 1, v: 1}, b[m, n]))


def _corner_pairs() -> PairCheck:
    def check(a: int, cc: int) -> tuple[bool, dict | None]:
        E = Exact(())
        for sub, rhs in CORNERS:
            env = {m: a, n: cc}
            if not E.equal(E.evaluate(S_MN.subs(sub), env), E.evaluate(rhs, env)):
                return False, {"m": a, "n": cc, **{str(x): str(y) for x, y in sub.items()}}
        return True, None

    return PairCheck(check, "")


def _boundary_pairs() -> PairCheck:
    def check(a: int, cc: int) -> tuple[bool, dict | None]:
        for sub, rhs, cont in BOUNDARY:
            E = Exact(cont)
            env = {m: a, n: cc}
            if not E.equal(E.evaluate(S_MN.subs(sub), env), E.evaluate(rhs, env)):
                return False, {"m": a, "n": cc, **{str(x): str(y) for x, y in sub.items()}}
        return True, None

    return PairCheck(check, "")


def _num_boundary(S):
    net = _rnet(S, S.m, S.n)
    bc = nt.boundary_curves(net)
    lhs = (_sum2(net, S.u, 0) + _sum2(net, S.u, 1) + _sum2(net, 0, S.v) + _sum2(net, 1, S.v))
    rhs = (nm.bezier(bc["v=0"], S.u) + nm.bezier(bc["v=1"], S.u) + nm.bezier(bc["u=0"], S.v)
           + nm.bezier(bc["u=1"], S.v))
    return lhs, rhs


def _num_corners(S):
    net = _rnet(S, S.m, S.n)
    return (_sum2(net, 0, 0) + _sum2(net, 1, 0) + _sum2(net, 0, 1) + _sum2(net, 1, 1),
            _vec(net[0][0]) + _vec(net[S.m][0]) + _vec(net[0][S.n]) + _vec(net[S.m][S.n]))


def _num_weights(S) -> list:
    return [_bs(S.m, p, S.u) * _bs(S.n, q, S.v) for p in range(S.m + 1) for q in range(S.n + 1)]


def _num_affine_net(S) -> list:
    return [[tuple(S.alpha1 * nm.to_mpf(x) + S.alpha0 for x in p) for p in row]
            for row in _rnet(S, S.m, S.n)]


CLAIMS: list[Claim] = [
    claim(label="tensor/affine-invariance/linearity",
          title="linearity of the double sum: sum sum (alpha1 b_ij + "
                "alpha0) B_i^m B_j^n = alpha1 sum sum b_ij B_i^m B_j^n + alpha0 sum sum B_i^m B_j^n",
          section=SEC4, printed="4.1.4", where="Invariantnost za afine preslikave",
          statement=sp.Eq(S_AFF_R, S_AFF_LIN), symbols={**IPTS, A0: Real(), A1: Real()},
          strategy=Argued(SumIdentity(S_AFF_R, S_AFF_LIN, (u, v, A0, A1), params=(m, n)),
                          _sum_pairs(S_AFF_R, S_AFF_LIN, (u, v, A0, A1))),
          numeric=lambda S: (_sum2(_num_affine_net(S), S.u, S.v),
                             tuple(S.alpha1 * x + S.alpha0 * mpmath.fsum(_num_weights(S))
                                   for x in _sum2(_rnet(S, S.m, S.n), S.u, S.v))),
          expect=Verdict.PROVED_GENERAL,
          note="The step of tensor/affine-invariance that the text leaves implicit (proved here "
               "by the sum algebra; formerly cited as not machine-checked)."),
    claim(label="tensor/affine-invariance",
          title="affine invariance: Phi(b^{m,n}(u,v)) = sum sum Phi(b_ij) B_i^m "
                "B_j^n for Phi(x) = alpha1 x + alpha0", section=SEC4, printed="4.1.4",
          where="Invariantnost za afine preslikave", statement=sp.Eq(S_AFF_L, S_AFF_R),
          symbols={**IPTS, A0: Real(), A1: Real()},
          strategy=Argued(Deduction((_id("tensor/affine-invariance/linearity"), _id("eq4.9")),
                                    "sum sum (alpha1 b_ij + alpha0) B B = alpha1 sum sum b_ij B B + alpha0 "
                                    "sum sum B B (tensor/affine-invariance/linearity), and sum sum B B = 1 "
                                    "(eq4.9)"),
                          _sum_pairs(S_AFF_L, S_AFF_R, (u, v, A0, A1))),
          numeric=lambda S: (tuple(S.alpha1 * x + S.alpha0 for x in _sum2(_rnet(S, S.m, S.n), S.u, S.v)),
                             _sum2(_num_affine_net(S), S.u, S.v)), expect=Verdict.PROVED_GENERAL,
          uses=(_id("tensor/affine-invariance/linearity"), _id("eq4.9")),
          note="Phi acts coordinatewise (x -> alpha1 x + alpha0 on each coordinate symbol); by "
               "linearity in the points a full affine map acts the same way. The text argues "
               "through the de Casteljau algorithm (compositions of bilinear interpolations)."),
    claim(label="tensor/not-projective",
          title="tensor Bézier surfaces are not projectively invariant (explicit "
                "counterexample)", section=SEC4, printed="4.1.4",
          where="Tenzorske Bezierove ploskve pa niso projektivno invariantne", kind=Kind.CLASSIFICATION,
          statement=sp.Ne(sp.Symbol(r"P(\mathbf{x}(u,v))"), sp.Symbol(r"\sum P(\mathbf{b}_{ij})B_i^1B_j^1")),
          symbols=UV, strategy=ExactFacts(_not_projective, "exact rational arithmetic on an explicit net"),
          numeric=_num_not_projective, expect=Verdict.PROVED_GENERAL,
          note="P(x) = x/(1+x), bilinear net with x(u,v) = u, at u = v = 1/2: 1/3 versus 1/4."),
    claim(label="eq4.9/nonneg", title="for 0 <= u, v <= 1 the terms B_i^m(u) B_j^n(v) are >= 0", section=SEC4,
          printed="4.1.4", where="Lastnost konveksne ovojnice: ... so cleni B_i^m(u)B_j^n(v) nenegativni",
          kind=Kind.INEQUALITY, statement=sp.Ge(bern(i, m, u) * bern(j, n, v), 0), symbols=IPTS,
          strategy=Argued(Deduction((_id("thm4/nonneg"),), "each factor is >= 0 on [0, 1] (thm4/nonneg), "
                                    "and a product of nonnegative reals is nonnegative"),
                          PairCheck(_nonneg_check, "")),
          numeric=lambda S: (min(min(_num_weights(S)), 0), mpmath.mpf(0)), expect=Verdict.PROVED_GENERAL,
          uses=(_id("thm4/nonneg"),), note="Exact check: every term at u = p/7, v = q/5 for m, n <= 8."),
    claim(label="eq4.9/nested",
          title="the double sum of (4.9) nested: sum_j sum_i B_i^m(u) B_j^n(v) = sum_j "
                "(sum_i B_i^m(u)) B_j^n(v)", section=SEC4, printed="(4.9)",
          where="Lastnost konveksne ovojnice", statement=sp.Eq(SUM_BB, SUM_BB_NESTED),
          symbols={m: Natural(0), n: Natural(0), **UV},
          strategy=Argued(SumIdentity(SUM_BB, SUM_BB_NESTED, (u, v), params=(m, n)),
                          _sum_pairs(SUM_BB, SUM_BB_NESTED, (u, v))),
          numeric=lambda S: (mpmath.fsum(_num_weights(S)), mpmath.fsum(
                      mpmath.fsum(_bs(S.m, p, S.u) for p in range(S.m + 1)) * _bs(S.n, q, S.v)
                      for q in range(S.n + 1))), expect=Verdict.PROVED_GENERAL,
          note="The distributivity step of eq4.9 (B_j^n(v) does not depend on i; proved here "
               "by the sum algebra, formerly cited as not machine-checked)."),
    claim(label="eq4.9", title="(4.9) sum_j sum_i B_i^m(u) B_j^n(v) = 1", section=SEC4, printed="(4.9)",
          where="Lastnost konveksne ovojnice", statement=sp.Eq(SUM_BB, 1),
          symbols={m: Natural(0), n: Natural(0),
                   **UV},
          strategy=Argued(Deduction((_id("eq4.9/nested"), _id("thm4")),
                                    "sum_j sum_i B_i^m(u) B_j^n(v) = sum_j (sum_i B_i^m(u)) B_j^n(v) "
                                    "(eq4.9/nested), and the inner sum is 1 (Izrek 4 at degree m, thm4), "
                                    "then sum_j B_j^n(v) = 1 (Izrek 4 at degree n)"),
                          _sum_pairs(SUM_BB, sp.S.One, (u, v))),
          numeric=lambda S: (mpmath.fsum(_num_weights(S)), mpmath.mpf(1)), expect=Verdict.PROVED_GENERAL,
          uses=(_id("eq4.9/nested"), _id("thm4"))),
    claim(label="tensor/convex-hull",
          title="convex hull property: b^{m,n}(u,v) is a convex combination of the b_ij "
                "for 0 <= u, v <= 1", section=SEC4, printed="4.1.4", where="Lastnost konveksne ovojnice",
          kind=Kind.INEQUALITY,
          statement=sp.Symbol(r"\mathbf{b}^{m,n}(u,v)\in\operatorname{conv}\{\mathbf{b}_{ij}\}"),
          symbols={m: Natural(0), n: Natural(0), **UV},
          strategy=Deduction((_id("eq4.9/nonneg"), _id("eq4.9")), "weights >= 0 (eq4.9/nonneg) "
                             "summing to 1 (eq4.9)"),
          numeric=lambda S: (min(min(_num_weights(S)), 0) + mpmath.fsum(_num_weights(S)), mpmath.mpf(1)),
          expect=Verdict.PROVED_GENERAL, uses=(_id("eq4.9/nonneg"), _id("eq4.9"))),
    claim(label="tensor/boundary-curves",
          title="the boundary curves are the Bézier curves of the boundary polygons: "
                "b(u,0), b(u,1), b(0,v), b(1,v)", section=SEC4, printed="4.1.4", where="Robne krivulje",
          statement=sp.And(*[sp.Eq(S_MN.subs(sub), rhs) for sub, rhs, _ in BOUNDARY]), symbols=IPTS,
          strategy=Argued(AllOf(tuple(_boundary(sub, rhs, cont) for sub, rhs, cont in BOUNDARY)),
                             _boundary_pairs()), numeric=_num_boundary, expect=Verdict.PROVED_GENERAL),
    claim(label="tensor/corners", title="the surface interpolates the corner points b_00, b_m0, b_0n, b_mn",
          section=SEC4, printed="4.1.4", where="tenzorska ploskev interpolira 'kotne' tocke kontrolne mreze",
          statement=sp.And(*[sp.Eq(S_MN.subs(sub), rhs) for sub, rhs in CORNERS]),
          symbols={b: Points(3), m: Natural(0), n: Natural(0)},
          strategy=Argued(AllOf(tuple(SumIdentity(S_MN, rhs, (), params=(m, n), subs={
                       x: sp.Integer(y) for x, y in sub.items()}) for sub, rhs in CORNERS)),
                             _corner_pairs()), numeric=_num_corners, expect=Verdict.PROVED_GENERAL,
          uses=(_id("tensor/boundary-curves"),)),
]


# claims whose argument the kernel cannot check yet: the verdict the kernel gives (an
# earlier prover's proof stays in the record as untrusted evidence)
CLAIMS = awaiting_kernel(CLAIMS, {
    "tensor/not-projective": (Verdict.NUMERIC_ONLY,
        "a counterexample net computed exactly outside the kernel (rational numbers); it hands "
        "the kernel no statement yet."),
})
