r"""jaklic2013 Poglavje 4: tensor-product Bézier surfaces ((4.1)-(4.17), Izrek 15, subdivision).

Claims, in the order of the text:
§4.1.1 ``eq4.1``, ``eq4.2``, ``eq4.1/paraboloid``, ``eq4.1/corners``, ``eq4.1/bilinear``, ``eq4.1/isolines``,
``eq4.3``, ``eq4.3/u-first``, ``eq4.3/biaffine``;
§4.1.2 ``eq4.4/base``, ``eq4.4/step``, ``eq4.4/intermediate``, ``eq4.4``, ``eq4.4/unequal``;
§4.1.3 ``eq4.5``, ``eq4.6``, ``eq4.7``, ``eq4.7/curve-v0``, ``tensor/iso/v``, ``tensor/iso/v/casteljau``,
``tensor/iso/u``, ``eq4.8``, ``eq4.8/product-weights``, ``eq4.8/not-product``;
§4.1.4 ``tensor/affine-invariance/linearity``, ``tensor/affine-invariance``, ``tensor/not-projective``,
``eq4.9/nonneg``, ``eq4.9/nested``, ``eq4.9``,
``tensor/convex-hull``, ``tensor/boundary-curves``, ``tensor/corners``;
§4.1.5 ``eq4.10``, ``eq4.11``, ``eq4.11/v``, ``eq4.12/stepwise``, ``eq4.12``,
``eq4.12/direct``;
§4.1.6 ``eq4.13/line1``, ``eq4.13/du``, ``eq4.13/dv``, ``eq4.13/base``, ``eq4.13/step``,
``eq4.13``, ``eq4.13/v-step``, ``eq4.13/v``, ``eq4.14/step``, ``eq4.14``, ``eq4.15/step``,
``eq4.15``, ``eq4.15/u1-step``, ``eq4.15/u1``, ``eq4.15/locality``;
§4.1.7 ``eq4.17/chain-step``, ``eq4.17/chain``, ``eq4.17``, ``eq4.17/coefficients``, ``thm15``,
``thm15/r1`` (AS PRINTED, ratio Δu_I : Δu_{I+1}: refuted), ``thm15/r1-corrected``;
§4.1.8 ``tensor/subdivision/u``, ``tensor/subdivision/v``, ``tensor/subdivision/four``,
``tensor/subdivision/smooth``.

Not encoded: the variation-diminishing remark (the text says the property is not defined for
surfaces) and the remark that the other three boundary curves could serve as the initial curve
(covered by ``tensor/iso/u`` and ``tensor/boundary-curves``).

A net is ``b[i, j]`` (``i = 0..m`` in u, ``j = 0..n`` in v), independent indexed points.  The
exact method for fixed degrees expands both sides on python-flint polynomials whose generators
are the control points (:class:`~casteljau.strategies.tensor.Poly`), for every ``m, n <= 8``
(fewer where noted).
The general proofs are the core strategies: ``SumIdentity`` (sums differentiated summand by
summand by :func:`casteljau.symbolic.sums.differentiate`) and ``Deduction`` from registered
premises, each paired with its exact fixed-degree check by ``Argued``.
The numeric encodings use only mpmath and :mod:`casteljau.numeric` (``numeric/tensor.py``), with
nets drawn from a generator seeded by the sample.
"""

from __future__ import annotations

import random
from collections.abc import Callable
from fractions import Fraction
from math import comb, factorial
from typing import Any

import flint
import mpmath
import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import (
    Claim,
    IndexRange,
    Interval,
    Kind,
    Natural,
    Points,
    Positive,
    Real,
    Verdict,
    awaiting_kernel,
)
from casteljau.numeric import tensor as nt
from casteljau.strategies.bernstein import FixedCheck
from casteljau.strategies.core import Definition, PolyIdentity, SumIdentity
from casteljau.strategies.rational import AllOf, Argued, Deduction
from casteljau.strategies.tensor import ExactFacts, PairCheck, Poly, delta_u, delta_uv
from casteljau.symbolic.exact import Exact
from casteljau.symbolic.functions import bern
from casteljau.symbolic.linear import LinearDomain
from casteljau.symbolic.sums import differentiate

from .common import KEY, b, i, j, k, m, n, r, src, u, v

__all__ = ["CLAIMS"]

s, l = sp.symbols("s l", integer=True)  # noqa: E741 - the text's index names
vh, uh, c = sp.symbols(r"\hat{v} \hat{u} c", real=True)
UV = {u: Interval(0, 1), v: Interval(0, 1)}
MN = {b: Points(3), m: Natural(0), n: Natural(0), **UV}
D_MN = LinearDomain((m, n), [m, n])


def _id(label: str) -> str:
    return f"{KEY}:{label}"


def _claim(label: str, title: str, printed: str, where: str, statement, strategy, numeric,
           symbols: dict, section: str, kind: Kind = Kind.IDENTITY, **kw) -> Claim:
    return Claim(id=_id(label), title=title, source=src(section, printed, where), kind=kind,
                 statement=statement, symbols=symbols, strategy=strategy, numeric=numeric, **kw)


# -- numeric helpers (mpmath and casteljau.numeric only) --------------------------------------
def _rng(S, tag: str) -> random.Random:
    key = sorted((kk, str(vv)) for kk, vv in S.exact.items() if not isinstance(vv, tuple))
    return random.Random(f"{tag}:{key}")


def _rnet(S, mm: int, nn: int, tag: str = "b", dim: int = 3) -> list[list[tuple]]:
    """A seeded random net of degree (mm, nn) (exact Fractions) for the sample S."""
    rng = _rng(S, tag)
    return [[tuple(Fraction(rng.randint(-400, 400), rng.randint(1, 97)) for _ in range(dim))
             for _ in range(nn + 1)] for _ in range(mm + 1)]


def _rweights(S, mm: int, nn: int, tag: str = "w") -> list[list[Fraction]]:
    rng = _rng(S, tag)
    return [[Fraction(rng.randint(1, 400), rng.randint(1, 97)) for _ in range(nn + 1)]
            for _ in range(mm + 1)]


def _bs(deg: int, kk: int, x) -> mpmath.mpf:
    return nm.bernstein(kk, deg, x) if 0 <= kk <= deg else mpmath.mpf(0)


def _sum2(net, x, y) -> tuple:
    """sum_i sum_j net[i][j] B_i^m(x) B_j^n(y), written out here (not the module's function)."""
    mm, nn = len(net) - 1, len(net[0]) - 1
    return tuple(mpmath.fsum(_bs(mm, a, x) * _bs(nn, q, y) * nm.to_mpf(net[a][q][d])
                             for a in range(mm + 1) for q in range(nn + 1))
                 for d in range(len(net[0][0])))


def _vec(p) -> tuple:
    return tuple(nm.to_mpf(x) for x in p)


def _lin(*terms) -> tuple:
    """sum of coefficient * point."""
    dim = len(terms[0][1])
    return tuple(mpmath.fsum(nm.to_mpf(cf) * nm.to_mpf(p[d]) for cf, p in terms) for d in range(dim))


# -- exact helpers ----------------------------------------------------------------------------
def _sum_pairs(lhs: sp.Expr, rhs: sp.Expr, cont: tuple, cap: int = 8, lo=(0, 0),
               extra: dict | None = None) -> PairCheck:
    """Exact check of a statement in m, n (SymPy sums) on flint, for every m, n <= cap."""

    def check(a: int, cc: int) -> tuple[bool, dict | None]:
        E = Exact(cont)
        env = {m: a, n: cc, **(extra or {})}
        ok = E.equal(E.evaluate(lhs, env), E.evaluate(rhs, env))
        return ok, None if ok else {"m": a, "n": cc}

    def family(top: int) -> tuple[sp.Expr, sp.Expr, tuple, list]:
        # the kernel evaluates the sides itself at each point (no SymPy substitution)
        fixed = dict(extra or {})
        cons = [m - lo[0], top - m, n - lo[1], top - n]
        cons += [g for sym, val in fixed.items() for g in (sym - val, val - sym)]
        return lhs, rhs, (m, n, *fixed), cons

    return PairCheck(check, "exact for fixed degrees only", cap, lo, family=family)


def _ring(a: int, cc: int, cont=("u", "v"), nets=None) -> tuple[Poly, list]:
    P = Poly(cont, nets or {"b": (a + 1, cc + 1)})
    return P, P.net("b")


S_MN = sp.Sum(b[i, j] * bern(i, m, u) * bern(j, n, v), (i, 0, m), (j, 0, n))


# =============================================================================================
# 4.1.1 Bilinear interpolation
# =============================================================================================
SEC1 = "4.1.1"
B00, B01, B10, B11 = sp.symbols(r"b_{0\,0} b_{0\,1} b_{1\,0} b_{1\,1}", real=True)
BPTS = ((B00, B01), (B10, B11))
X41 = sum(BPTS[a][q] * bern(a, 1, u) * bern(q, 1, v) for a in range(2) for q in range(2))
X41_U = sum(BPTS[a][q] * ((1 - u) if a == 0 else u) * ((1 - v) if q == 0 else v)
            for a in range(2) for q in range(2))
X42 = (sp.Matrix([[1 - u, u]]) * sp.Matrix([[B00, B01], [B10, B11]]) * sp.Matrix([1 - v, v]))[0]
LAM, U1, U2 = sp.symbols("lam u1 u2", real=True)
BIL_SYMS = {u: Real(), v: Real(), B00: Real(), B01: Real(), B10: Real(), B11: Real()}


def _bil(S, x, y) -> tuple:
    net = _rnet(S, 1, 1)
    return nt.bilinear(net[0][0], net[0][1], net[1][0], net[1][1], x, y)


def _bil_ref(S, x, y) -> tuple:
    return _sum2(_rnet(S, 1, 1), x, y)


def _bil_point(S, a: int, q: int) -> tuple:
    return _vec(_rnet(S, 1, 1)[a][q])


B03_V0 = (1 - v) * B00 + v * B01  # b_{0,0}^{0,1}
B03_V1 = (1 - v) * B10 + v * B11  # b_{1,0}^{0,1}
B03_U0 = (1 - u) * B00 + u * B10  # first stage in the other direction
B03_U1 = (1 - u) * B01 + u * B11

# (4.1) in the affine frame (b_00; b_10 - b_00, b_01 - b_00, d): coordinates (u, v, uv)
D_TWIST = B00 - B01 - B10 + B11
X41_FRAME = B00 + u * (B10 - B00) + v * (B01 - B00) + u * v * D_TWIST
PQ = {(a, q): sp.Matrix(sp.symbols(f"b{a}{q}_x b{a}{q}_y b{a}{q}_z", real=True))
      for a in (0, 1) for q in (0, 1)}
VA, VC = PQ[1, 0] - PQ[0, 0], PQ[0, 1] - PQ[0, 0]
VD = PQ[0, 0] - PQ[0, 1] - PQ[1, 0] + PQ[1, 1]
DET_FRAME = sp.Matrix.hstack(VA, VC, VD).det()
DET_PLANE = sp.Matrix.hstack(VA, VC, PQ[1, 1] - PQ[0, 0]).det()
PQ_SYMS = tuple(x for vec in PQ.values() for x in vec)


def _num_paraboloid(S):
    net = _rnet(S, 1, 1)
    P_ = {(a, q): mpmath.matrix([nm.to_mpf(x) for x in net[a][q]]) for a in (0, 1) for q in (0, 1)}
    va, vc = P_[1, 0] - P_[0, 0], P_[0, 1] - P_[0, 0]
    vd = P_[0, 0] - P_[0, 1] - P_[1, 0] + P_[1, 1]
    frame = P_[0, 0] + S.u * va + S.v * vc + S.u * S.v * vd

    def det3(x, y, z):
        return mpmath.det(mpmath.matrix([[x[k], y[k], z[k]] for k in range(3)]))

    return (_bil(S, S.u, S.v) + (det3(va, vc, vd),),
            tuple(frame) + (det3(va, vc, P_[1, 1] - P_[0, 0]),))


CLAIMS: list[Claim] = [
    _claim("eq4.1", "(4.1) the bilinear interpolant x(u,v) = sum_{i,j=0}^1 b_ij B_i^1(u) B_j^1(v)",
           "(4.1)", "hiperbolicni paraboloid skozi b_ij",
           sp.Eq(sp.Symbol(r"\mathbf{x}(u,v)"), sp.Sum(b[i, j] * bern(i, 1, u) * bern(j, 1, v),
                                                       (i, 0, 1), (j, 0, 1))),
           Definition(sp.Sum(b[i, j] * bern(i, 1, u) * bern(j, 1, v), (i, 0, 1), (j, 0, 1)),
                      (u, v), b, params=(n,), net=lambda _: {(0, 0), (0, 1), (1, 0), (1, 1)}),
           lambda S: (_bil(S, S.u, S.v), _bil_ref(S, S.u, S.v)), {b: Points(3), **UV}, SEC1,
           kind=Kind.DEFINITION, expect=Verdict.PROVED_FIXED,
           note="A definition: its weights B_i^1(u) B_j^1(v) sum to 1 exactly (an affine "
                "combination); the numeric check compares numeric.tensor.bilinear with the "
                "Bernstein sum."),
    _claim("eq4.2", "(4.2) matrix form [1-u, u] [b_ij] [1-v, v]^T equals (4.1)", "(4.2)",
           "v matricni obliki", sp.Eq(X41, X42), PolyIdentity(X41.replace(
               lambda e: isinstance(e, bern), lambda e: e.unfold()), X42, (u, v)),
           lambda S: (_bil(S, S.u, S.v), _bil_ref(S, S.u, S.v)), BIL_SYMS, SEC1,
           note="Scalar symbols b_{i j} stand for every coordinate (the identity is linear in "
                "the points); no indices, so the exact expansion proves it for all values."),
    _claim("eq4.1/paraboloid", "(4.1) in the affine frame (b_00; b_10 - b_00, b_01 - b_00, d), "
           "d = b_00 - b_01 - b_10 + b_11, has coordinates (u, v, uv) (the paraboloid z = xy), "
           "and the frame is a basis iff the four points are not coplanar", "(4.1)",
           "imenujemo hiperbolicni paraboloid skozi podane tocke",
           sp.And(sp.Eq(X41_U, X41_FRAME), sp.Eq(DET_FRAME, DET_PLANE)),
           AllOf((PolyIdentity(X41_U, X41_FRAME, (u, v)),
                  PolyIdentity(DET_FRAME, DET_PLANE, PQ_SYMS))),
           _num_paraboloid, {b: Points(3), **UV}, SEC1,
           note="det(b_10 - b_00, b_01 - b_00, d) = det(b_10 - b_00, b_01 - b_00, b_11 - b_00): for "
                "non-coplanar points the surface is the hyperbolic paraboloid z = xy in that "
                "frame. The text only asks for distinct points; for distinct coplanar points "
                "(e.g. a planar square) the surface is a piece of a plane, a degenerate case of "
                "the name."),
    _claim("eq4.1/corners", "the bilinear interpolant interpolates b_00, b_01, b_10, b_11",
           "(4.1)", "ter interpolira podane tocke",
           sp.And(*[sp.Eq(X41_U.subs({u: a, v: q}), BPTS[a][q]) for a in (0, 1) for q in (0, 1)]),
           AllOf(tuple(PolyIdentity(X41_U, BPTS[a][q], (u, v), subs={u: a, v: q})
                       for a in (0, 1) for q in (0, 1))),
           lambda S: (tuple(x for a in (0, 1) for q in (0, 1) for x in _bil(S, a, q)),
                      tuple(x for a in (0, 1) for q in (0, 1) for x in _bil_point(S, a, q))),
           {b: Points(3)}, SEC1),
    _claim("eq4.1/bilinear", "x(u,v) is linear in u and in v: d^2x/du^2 = d^2x/dv^2 = 0",
           "(4.1)", "linearna v u in v", sp.And(sp.Eq(sp.Derivative(X41_U, (u, 2)), 0),
                                                sp.Eq(sp.Derivative(X41_U, (v, 2)), 0)),
           AllOf((PolyIdentity(sp.Derivative(X41_U, (u, 2)), sp.S.Zero, (u, v)),
                  PolyIdentity(sp.Derivative(X41_U, (v, 2)), sp.S.Zero, (u, v)))),
           lambda S: ((mpmath.diff(lambda x: _bil(S, x, S.v)[0], S.u, 2),
                       mpmath.diff(lambda y: _bil(S, S.u, y)[0], S.v, 2)),
                      (mpmath.mpf(0), mpmath.mpf(0))), {b: Points(3), **UV}, SEC1),
    _claim("eq4.1/isolines", "every isoparametric curve of the hyperbolic paraboloid is a straight "
           "segment: x(u0, v) = (1-v) x(u0, 0) + v x(u0, 1), and the same in u",
           "Slika 4.1", "Vse izoparametricne krivulje ... so ravne crte",
           sp.And(sp.Eq(X41_U, (1 - v) * X41_U.subs(v, 0) + v * X41_U.subs(v, 1)),
                  sp.Eq(X41_U, (1 - u) * X41_U.subs(u, 0) + u * X41_U.subs(u, 1))),
           AllOf((PolyIdentity(X41_U, (1 - v) * X41_U.subs(v, 0) + v * X41_U.subs(v, 1), (u, v)),
                  PolyIdentity(X41_U, (1 - u) * X41_U.subs(u, 0) + u * X41_U.subs(u, 1),
                               (u, v)))),
           lambda S: (_bil(S, S.u, S.v) + _bil(S, S.u, S.v),
                      _lin((1 - S.v, _bil(S, S.u, 0)), (S.v, _bil(S, S.u, 1)))
                      + _lin((1 - S.u, _bil(S, 0, S.v)), (S.u, _bil(S, 1, S.v)))),
           {b: Points(3), **UV}, SEC1),
    _claim("eq4.3", "(4.3) two-stage evaluation: b^{0,1}_{0,0}, b^{0,1}_{1,0} in v, then "
           "(1-u) b^{0,1}_{0,0} + u b^{0,1}_{1,0} = x(u,v)", "(4.3)",
           "dvo-stopenjski proces (najprej v = konst)",
           sp.Eq((1 - u) * B03_V0 + u * B03_V1, X41_U),
           PolyIdentity((1 - u) * B03_V0 + u * B03_V1, X41_U, (u, v)),
           lambda S: (nt.two_stage(_rnet(S, 1, 1), S.u, S.v, "v"), _bil_ref(S, S.u, S.v)),
           {b: Points(3), **UV}, SEC1),
    _claim("eq4.3/u-first", "(4.3) in the other order: first u = const, then v", "(4.3)",
           "Do istega rezultata pridemo tudi z uporabo postopka v drugi smeri",
           sp.Eq((1 - v) * B03_U0 + v * B03_U1, X41_U),
           PolyIdentity((1 - v) * B03_U0 + v * B03_U1, X41_U, (u, v)),
           lambda S: (nt.two_stage(_rnet(S, 1, 1), S.u, S.v, "u"), _bil_ref(S, S.u, S.v)),
           {b: Points(3), **UV}, SEC1),
    _claim("eq4.3/biaffine", "bilinear interpolation is biaffine: affine in u for fixed v and in v "
           "for fixed u", "4.1.1", "se za bilinearno interpolacijo uporablja tudi izraz biafina "
           "preslikava",
           sp.And(sp.Eq(X41_U.subs(u, (1 - LAM) * U1 + LAM * U2),
                        (1 - LAM) * X41_U.subs(u, U1) + LAM * X41_U.subs(u, U2)),
                  sp.Eq(X41_U.subs(v, (1 - LAM) * U1 + LAM * U2),
                        (1 - LAM) * X41_U.subs(v, U1) + LAM * X41_U.subs(v, U2))),
           AllOf((PolyIdentity(X41_U.subs(u, (1 - LAM) * U1 + LAM * U2),
                               (1 - LAM) * X41_U.subs(u, U1) + LAM * X41_U.subs(u, U2),
                               (v, LAM, U1, U2)),
                  PolyIdentity(X41_U.subs(v, (1 - LAM) * U1 + LAM * U2),
                               (1 - LAM) * X41_U.subs(v, U1) + LAM * X41_U.subs(v, U2),
                               (u, LAM, U1, U2)))),
           lambda S: (_bil(S, (1 - S.lam) * S.u1 + S.lam * S.u2, S.v),
                      _lin((1 - S.lam, _bil(S, S.u1, S.v)), (S.lam, _bil(S, S.u2, S.v)))),
           {b: Points(3), v: Interval(0, 1), LAM: Real(), U1: Real(), U2: Real()}, SEC1),
]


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

CLAIMS += [
    _claim("eq4.4/base", "(4.4) base r = 0: sum_{k,l=0}^0 b_{i+k,j+l} B_k^0 B_l^0 = b_{i,j}",
           "(4.4)", "kjer je b^{0,0}_{i,j} = b_{i,j}", sp.Eq(_P(0, 0, 0), b[i, j]),
           SumIdentity(_P(0, 0, 0), b[i, j], (u, v), params=(i, j)),
           lambda S: (_sum2([[_rnet(S, 0, 0)[0][0]]], S.u, S.v), _vec(_rnet(S, 0, 0)[0][0])),
           {b: Points(3), n: Natural(0), i: IndexRange(0, n), j: IndexRange(0, n), **UV}, SEC2),
    _claim("eq4.4/step", "(4.4) induction step: [1-u, u] [b^{r-1,r-1}] [1-v, v]^T of the formula "
           "for r-1 is sum_{k,l=0}^r b_{i+k,j+l} B_k^r(u) B_l^r(v)", "(4.4)",
           "Za r = 1, ..., n ter i, j = 0, ..., n - r izracunaj", sp.Eq(STEP_L, STEP_R),
           Argued(SumIdentity(STEP_L, STEP_R, (u, v), params=(r, i, j), param_domain=D_RIJ),
                     PairCheck(_step_check, "", cap=6, lo=(1, 0))),
           lambda S: (_lin(((1 - S.u) * (1 - S.v), _sum2(_sub(S, 0, 0, S.r - 1), S.u, S.v)),
                           ((1 - S.u) * S.v, _sum2(_sub(S, 0, 1, S.r - 1), S.u, S.v)),
                           (S.u * (1 - S.v), _sum2(_sub(S, 1, 0, S.r - 1), S.u, S.v)),
                           (S.u * S.v, _sum2(_sub(S, 1, 1, S.r - 1), S.u, S.v))),
                      _sum2(_sub(S, 0, 0, S.r), S.u, S.v)),
           {b: Points(3), n: Natural(1), r: IndexRange(1, n), i: IndexRange(0, n - r),
            j: IndexRange(0, n - r), **UV}, SEC2, uses=(_id("eq4.4/base"),),
           note="The four blocks of each product B_k^r B_l^r (Izrek 3 in u and in v) are merged "
                "by the block algebra of symbolic/sums.py. Exact check: r = 1..6 and the "
                "windows (i, j) = (q, ceil(q/2)), q = 0..6."),
]


def _sub(S, di: int, dj: int, rr: int) -> list:
    net = _rnet(S, S.n + 1, S.n + 1)
    return [[net[S.i + di + p][S.j + dj + q] for q in range(rr + 1)] for p in range(rr + 1)]


CLAIMS += [
    _claim("eq4.4/intermediate", "(4.4): b^{r,r}_{i,j}(u,v) = sum_{k,l=0}^r b_{i+k,j+l} B_k^r(u) "
           "B_l^r(v)", "(4.4)", "intermediate points of the de Casteljau scheme",
           sp.Eq(sp.Symbol(r"\mathbf{b}^{r,r}_{i,j}(u,v)"), STEP_R),
           Argued(Deduction((_id("eq4.4/base"), _id("eq4.4/step")), CASTELJAU_ARG),
                  PairCheck(_intermediate_check, "")),
           _num_intermediate, NRIJ, SEC2, uses=(_id("eq4.4/base"), _id("eq4.4/step")),
           note="The tensor-product analogue of Izrek 5 (3.8); exact check by the recursion (4.4) "
                "on flint polynomials for n <= 8, every r, i, j."),
    _claim("eq4.4", "(4.4): b^{n,n}_{0,0}(u,v) is the point b^{n,n}(u,v) of (4.7)", "(4.4)",
           "b^{n,n}_{0,0} je tocka ... na Bezierovi ploskvi b^{n,n}; 'sta ekvivalentni'",
           sp.Eq(sp.Symbol(r"\mathbf{b}^{n,n}_{0,0}(u,v)"), S_MN.subs(m, n)),
           Argued(Deduction((_id("eq4.4/intermediate"),), "eq4.4/intermediate at r = n, i = j = 0"),
                  PairCheck(_intermediate_check, "")),
           _num_casteljau, {b: Points(3), n: Natural(0), **UV}, SEC2,
           uses=(_id("eq4.4/intermediate"),)),
    _claim("eq4.4/unequal", "the direct de Casteljau algorithm for degree (m, n), m != n: square "
           "steps on the subnet, then the curve algorithm, gives (4.7)", "4.1.2",
           "se najprej izvede algoritem na 'kvadratni kontrolni podmrezi', nato ... za krivulje",
           sp.Eq(sp.Symbol(r"\mathrm{dC}_{m,n}(u,v)"), S_MN),
           PairCheck(_unequal_check, "no general proof: after min(m, n) square steps the curve "
                     "scheme gives sum_i b^{n,n}_{i,0} B_i^{m-n}(u), and the coefficient of "
                     "b_{k,l} is the convolution sum_{i+p=k} B_i^{m-n} B_p^n = B_k^m, a (3.10)-"
                     "type identity (Vandermonde): the sum algebra compares such an inner sum only whole "
                     "(renaming, reflection), and SumIdentity does not prove it"),
           _num_unequal, MN, SEC2, expect=Verdict.PROVED_FIXED, uses=(_id("eq4.4/intermediate"),),
           note="PROVED_FIXED: exact for every m, n <= 8 (both m > n and n > m)."),
]


# =============================================================================================
# 4.1.3 Tensor product of Bézier curves
# =============================================================================================
SEC3 = "4.1.3"
CURVE_45 = sp.Sum(sp.IndexedBase("c")[i] * bern(i, m, u), (i, 0, m))
ROW_46 = sp.Sum(b[i, j] * bern(j, n, v), (j, 0, n))
S_NESTED = sp.Sum(ROW_46 * bern(i, m, u), (i, 0, m))
S_ISO_V = S_MN.subs(v, vh)
S_ISO_V_R = sp.Sum(sp.Sum(b[i, j] * bern(j, n, vh), (j, 0, n)) * bern(i, m, u), (i, 0, m))
S_ISO_U = S_MN.subs(u, uh)
S_ISO_U_R = sp.Sum(sp.Sum(b[i, j] * bern(i, m, uh), (i, 0, m)) * bern(j, n, v), (j, 0, n))


def _num_rows(S, x):
    net = _rnet(S, S.m, S.n)
    return [tuple(mpmath.fsum(_bs(S.n, q, x) * nm.to_mpf(net[a][q][d]) for q in range(S.n + 1))
                  for d in range(3)) for a in range(S.m + 1)]


def _curve_num(pts, x) -> tuple:
    deg = len(pts) - 1
    return tuple(mpmath.fsum(_bs(deg, a, x) * p[d] for a, p in enumerate(pts)) for d in range(3))


def _iso_casteljau_check(a: int, cc: int) -> tuple[bool, dict | None]:
    P, net = _ring(a, cc, cont=("u", "v"))
    y = P.var("v")
    for row in net:
        if P.casteljau(row, y)[-1][0] != P.curve(row, y):
            return False, {"m": a, "n": cc}
    return True, None


def _eq48_check(a: int, cc: int) -> tuple[bool, dict | None]:
    """The lifted net (w b, w) evaluated by the direct algorithm gives numerator and
    denominator of (4.8)."""
    P = Poly(("u", "v"), {"b": (a + 1, cc + 1), "w": (a + 1, cc + 1)})
    x, y = P.var("u"), P.var("v")
    B, W = P.net("b"), P.net("w")
    lifted_num = _direct(P, [[W[p][q] * B[p][q] for q in range(cc + 1)] for p in range(a + 1)], x, y)
    lifted_den = _direct(P, W, x, y)
    num = sum((W[p][q] * B[p][q] * P.bern(p, a, x) * P.bern(q, cc, y)
               for p in range(a + 1) for q in range(cc + 1)), P.const(0))
    den = sum((W[p][q] * P.bern(p, a, x) * P.bern(q, cc, y)
               for p in range(a + 1) for q in range(cc + 1)), P.const(0))
    ok = lifted_num == num and lifted_den == den
    return ok, None if ok else {"m": a, "n": cc}


def _product_weights_check(a: int, cc: int) -> tuple[bool, dict | None]:
    """w_ij = alpha_i beta_j: each rational basis function of (4.8) is R_i^m(u; alpha) R_j^n(v;
    beta), cross-multiplied: w_ij B_i B_j (sum alpha B)(sum beta B) = alpha_i B_i beta_j B_j W."""
    P = Poly(("u", "v"), {"al": (a + 1, 1), "be": (1, cc + 1)})
    x, y = P.var("u"), P.var("v")
    al, be = [row[0] for row in P.net("al")], P.net("be")[0]
    A = sum((al[p] * P.bern(p, a, x) for p in range(a + 1)), P.const(0))
    Bv = sum((be[q] * P.bern(q, cc, y) for q in range(cc + 1)), P.const(0))
    W = sum((al[p] * be[q] * P.bern(p, a, x) * P.bern(q, cc, y)
             for p in range(a + 1) for q in range(cc + 1)), P.const(0))
    for p in range(a + 1):
        for q in range(cc + 1):
            lhs = al[p] * be[q] * P.bern(p, a, x) * P.bern(q, cc, y) * A * Bv
            rhs = al[p] * P.bern(p, a, x) * be[q] * P.bern(q, cc, y) * W
            if lhs != rhs:
                return False, {"m": a, "n": cc, "i": p, "j": q}
    return True, None


def _not_product() -> tuple[bool, str, dict | None]:
    """w = [[1, 1], [1, 2]]: W(u,v) W(0,0) - W(u,0) W(0,v) = u v, not 0 (a product f(u) g(v)
    would give 0), so the weight function of (4.8) is not a tensor product."""
    U, V = sp.symbols("u v")
    W = sum(wt * bern(p, 1, U).unfold() * bern(q, 1, V).unfold()
            for (p, q), wt in {(0, 0): 1, (0, 1): 1, (1, 0): 1, (1, 1): 2}.items())
    diff = sp.expand(W * W.subs({U: 0, V: 0}) - W.subs(V, 0) * W.subs(U, 0))
    ok = diff == sp.expand(U * V)
    return ok, f"W = {sp.expand(W)}; W(u,v) W(0,0) - W(u,0) W(0,v) = {diff}", None


def _num_rational(S):
    net, ws = _rnet(S, S.m, S.n), _rweights(S, S.m, S.n)
    lifted = nt.tensor_lift(net, ws)
    X = nt.tensor_bezier(lifted, S.u, S.v)
    return nt.rational_tensor(net, ws, S.u, S.v), tuple(x / X[-1] for x in X[:-1])


def _num_product_weights(S):
    rng = _rng(S, "ab")
    al = [Fraction(rng.randint(1, 99), rng.randint(1, 9)) for _ in range(S.m + 1)]
    be = [Fraction(rng.randint(1, 99), rng.randint(1, 9)) for _ in range(S.n + 1)]
    net = _rnet(S, S.m, S.n)
    ws = [[x * y for y in be] for x in al]
    # a net whose point b_ij has coordinate k = (i-th u-curve coordinate) for the check
    rows = [[(Fraction(p), Fraction(q), Fraction(1)) for q in range(S.n + 1)] for p in range(S.m + 1)]
    del net
    lhs = nt.rational_tensor(rows, ws, S.u, S.v)
    ru = nm.rational_bezier([(Fraction(p),) for p in range(S.m + 1)], al, S.u)
    rv = nm.rational_bezier([(Fraction(q),) for q in range(S.n + 1)], be, S.v)
    return lhs, (ru[0], rv[0], mpmath.mpf(1))


def _num_not_product(S):
    """W(u,v) W(0,0) - W(u,0) W(0,v) for the weights [[1, 1], [1, 2]] (as 1-D points)."""
    W = [[(1,), (1,)], [(1,), (2,)]]

    def w(x, y):
        return nt.tensor_bezier(W, x, y)[0]

    return w(S.u, S.v) * w(0, 0) - w(S.u, 0) * w(0, S.v), S.u * S.v


IPTS = {b: Points(3), m: Natural(0), n: Natural(0), **UV}
CLAIMS += [
    _claim("eq4.5", "(4.5) the moving curve b^m(u) = sum_i b_i B_i^m(u)", "(4.5)", "osnovna krivulja",
           sp.Eq(sp.Symbol(r"\mathbf{b}^m(u)"), CURVE_45),
           Definition(CURVE_45, (u,), sp.IndexedBase("c"), params=(m,),
                      net=lambda m: {(k,) for k in range(m + 1)}),
           lambda S: (nm.bezier([p[0] for p in _rnet(S, S.m, 0)], S.u),
                      _curve_num([_vec(p[0]) for p in _rnet(S, S.m, 0)], S.u)),
           {m: Natural(0), u: Interval(0, 1)}, SEC3, kind=Kind.DEFINITION,
           expect=Verdict.PROVED_FIXED, note="A definition: an affine combination (weights summing to 1 "
           "exactly) of exactly the points of its net."),
    _claim("eq4.6", "(4.6) each control point moves on a degree-n curve b_i(v) = sum_j b_ij B_j^n(v)",
           "(4.6)", "kontrolne tocke pa naj potujejo po Bezierovi krivulji",
           sp.Eq(sp.Symbol(r"\mathbf{b}_i(v)"), ROW_46), Definition(ROW_46, (v,), b, params=(n, i),
                                                        net=lambda n, i: {(i, k) for k in range(n + 1)}),
           lambda S: (nm.bezier(_rnet(S, 0, S.n)[0], S.v),
                      _curve_num([_vec(p) for p in _rnet(S, 0, S.n)[0]], S.v)),
           {n: Natural(0), i: Natural(0), v: Interval(0, 1)}, SEC3, kind=Kind.DEFINITION,
           expect=Verdict.PROVED_FIXED, note="A definition: an affine combination (weights summing to 1 "
           "exactly) of exactly the points of its net."),
    _claim("eq4.7", "(4.7): (4.6) substituted into (4.5) is sum_i sum_j b_ij B_i^m(u) B_j^n(v)",
           "(4.7)", "Enacbi zdruzimo", sp.Eq(S_NESTED, S_MN),
           Argued(SumIdentity(S_NESTED, S_MN, (u, v), params=(m, n)),
                     _sum_pairs(S_NESTED, S_MN, (u, v))),
           lambda S: (_curve_num(_num_rows(S, S.v), S.u), _sum2(_rnet(S, S.m, S.n), S.u, S.v)),
           IPTS, SEC3, uses=(_id("eq4.5"), _id("eq4.6"))),
    _claim("eq4.7/curve-v0", "the original curve b^m(u) has the control points b_{i,0}: b_i(0) = "
           "b_{i,0}", "(4.7)", "V tej notaciji ima originalna ... kontrolne tocke b_{i,0}",
           sp.Eq(ROW_46.subs(v, 0), b[i, 0]),
           SumIdentity(ROW_46, b[i, 0], (), params=(n, i), subs={v: sp.Integer(0)}),
           lambda S: (_num_rows(S, 0)[S.i], _vec(_rnet(S, S.m, S.n)[S.i][0])),
           {b: Points(3), m: Natural(0), n: Natural(0), i: IndexRange(0, m)}, SEC3),
    _claim("tensor/iso/v", "the isoparametric curve v = v^ is a degree-m curve in u with control points "
           "b^{0n}_{i,0}(v^) = sum_j b_ij B_j^n(v^)", "4.1.3", "Poljubna izoparametricna krivulja",
           sp.Eq(S_ISO_V, S_ISO_V_R),
           Argued(SumIdentity(S_ISO_V, S_ISO_V_R, (u, vh), params=(m, n)),
                     _sum_pairs(S_ISO_V, S_ISO_V_R, (u, vh))),
           lambda S: (_sum2(_rnet(S, S.m, S.n), S.u, S.v),
                      nm.bezier(nt.iso_v(_rnet(S, S.m, S.n), S.v), S.u)), IPTS, SEC3),
    _claim("tensor/iso/v/casteljau", "the control points b^{0n}_{i,0}(v^) are given by m+1 curve de "
           "Casteljau runs (one per row)", "4.1.3", "z izvajanjem m+1 de Casteljauovih algoritmov",
           sp.Eq(sp.Symbol(r"\mathbf{b}^{0,n}_{i,0}(\hat v)"), ROW_46.subs(v, vh)),
           Argued(Deduction((_id("thm5"),), "Izrek 5 (3.8) with r = n, i = 0 on each row "
                            "b_{i,0}, ..., b_{i,n}"),
                  PairCheck(_iso_casteljau_check, "")),
           lambda S: (nt.iso_v(_rnet(S, S.m, S.n), S.v)[S.i], _num_rows(S, S.v)[S.i]),
           {b: Points(3), m: Natural(0), n: Natural(0), i: IndexRange(0, m), **UV}, SEC3,
           uses=(_id("thm5"),)),
    _claim("tensor/iso/u", "likewise u = u^: a degree-n curve in v with control points sum_i b_ij "
           "B_i^m(u^)", "4.1.3", "Na enak nacin ... izoparametricne krivulje u = konst",
           sp.Eq(S_ISO_U, S_ISO_U_R),
           Argued(SumIdentity(S_ISO_U, S_ISO_U_R, (uh, v), params=(m, n)),
                     _sum_pairs(S_ISO_U, S_ISO_U_R, (uh, v))),
           lambda S: (_sum2(_rnet(S, S.m, S.n), S.u, S.v),
                      nm.bezier(nt.iso_u(_rnet(S, S.m, S.n), S.u), S.v)), IPTS, SEC3),
    _claim("eq4.8", "(4.8) rational tensor surfaces are the projections of tensor surfaces of R^4 "
           "with the control points (w_ij b_ij, w_ij)", "(4.8)",
           "Dobimo jih kot projekcijo tenzorskih Bezierovih ploskev iz R^4",
           sp.Eq(sp.Symbol(r"\pi(\mathbf{B}^{m,n}(u,v))"),
                 sp.Sum(sp.IndexedBase("w")[i, j] * b[i, j] * bern(i, m, u) * bern(j, n, v),
                        (i, 0, m), (j, 0, n))
                 / sp.Sum(sp.IndexedBase("w")[i, j] * bern(i, m, u) * bern(j, n, v),
                          (i, 0, m), (j, 0, n))),
           PairCheck(_eq48_check, "no general proof attempted: the statement is a product of "
                     "two indexed families (w_ij b_ij), outside the linear block algebra", cap=5),
           _num_rational, {**IPTS, sp.IndexedBase("w"): Positive()}, SEC3,
           expect=Verdict.PROVED_FIXED,
           note="PROVED_FIXED for m, n <= 5: the lifted net evaluated by the direct de Casteljau "
                "algorithm has the numerator and denominator of (4.8), with b_ij and w_ij as "
                "independent generators."),
    _claim("eq4.8/product-weights", "if w_ij = alpha_i beta_j, the rational basis functions of "
           "(4.8) are products R_i^m(u; alpha) R_j^n(v; beta) (a tensor product)", "(4.8)",
           "Racionalne tenzorske ploskve ... vecinoma nimajo lastnosti ... tenzorskega produkta",
           sp.Symbol(r"w_{ij} = \alpha_i\beta_j \Rightarrow R_{ij}(u,v) = R_i^m(u)R_j^n(v)"),
           PairCheck(_product_weights_check, "no general proof attempted (products of indexed "
                     "families)", cap=5), _num_product_weights,
           {m: Natural(0), n: Natural(0), **UV}, SEC3, expect=Verdict.PROVED_FIXED,
           note="The case where the tensor-product property survives; PROVED_FIXED, m, n <= 5."),
    _claim("eq4.8/not-product", "in general it does not: for w = [[1, 1], [1, 2]] the weight "
           "function W = sum w_ij B_i^1 B_j^1 = 1 + uv is not a product f(u) g(v)", "(4.8)",
           "vecinoma nimajo lastnosti ploskev, nastalih iz tenzorskega produkta",
           sp.Ne(sp.Symbol("W(u,v)W(0,0) - W(u,0)W(0,v)"), 0),
           ExactFacts(_not_product, "exact polynomial arithmetic: W(u,v)W(0,0) - W(u,0)W(0,v) = "
                      "uv, which would vanish for W = f(u) g(v)"),
           _num_not_product, UV, SEC3, kind=Kind.CLASSIFICATION,
           note="The text's 'vecinoma' (mostly) is not a precise statement; encoded as: the "
                "tensor-product structure holds for rank-one weights (eq4.8/product-weights) and "
                "fails for this explicit rank-two weight matrix."),
]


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


CLAIMS += [
    _claim("tensor/affine-invariance/linearity", "linearity of the double sum: sum sum (alpha1 b_ij + "
           "alpha0) B_i^m B_j^n = alpha1 sum sum b_ij B_i^m B_j^n + alpha0 sum sum B_i^m B_j^n",
           "4.1.4", "Invariantnost za afine preslikave", sp.Eq(S_AFF_R, S_AFF_LIN),
           Argued(SumIdentity(S_AFF_R, S_AFF_LIN, (u, v, A0, A1), params=(m, n)),
                  _sum_pairs(S_AFF_R, S_AFF_LIN, (u, v, A0, A1))),
           lambda S: (_sum2(_num_affine_net(S), S.u, S.v),
                      tuple(S.alpha1 * x + S.alpha0 * mpmath.fsum(_num_weights(S))
                            for x in _sum2(_rnet(S, S.m, S.n), S.u, S.v))),
           {**IPTS, A0: Real(), A1: Real()}, SEC4,
           note="The step of tensor/affine-invariance that the text leaves implicit (proved here "
                "by the sum algebra; formerly cited as not machine-checked)."),
    _claim("tensor/affine-invariance", "affine invariance: Phi(b^{m,n}(u,v)) = sum sum Phi(b_ij) B_i^m "
           "B_j^n for Phi(x) = alpha1 x + alpha0", "4.1.4", "Invariantnost za afine preslikave",
           sp.Eq(S_AFF_L, S_AFF_R),
           Argued(Deduction((_id("tensor/affine-invariance/linearity"), _id("eq4.9")),
                            "sum sum (alpha1 b_ij + alpha0) B B = alpha1 sum sum b_ij B B + alpha0 "
                            "sum sum B B (tensor/affine-invariance/linearity), and sum sum B B = 1 "
                            "(eq4.9)"),
                  _sum_pairs(S_AFF_L, S_AFF_R, (u, v, A0, A1))),
           lambda S: (tuple(S.alpha1 * x + S.alpha0 for x in _sum2(_rnet(S, S.m, S.n), S.u, S.v)),
                      _sum2(_num_affine_net(S), S.u, S.v)),
           {**IPTS, A0: Real(), A1: Real()}, SEC4,
           uses=(_id("tensor/affine-invariance/linearity"), _id("eq4.9")),
           note="Phi acts coordinatewise (x -> alpha1 x + alpha0 on each coordinate symbol); by "
                "linearity in the points a full affine map acts the same way. The text argues "
                "through the de Casteljau algorithm (compositions of bilinear interpolations)."),
    _claim("tensor/not-projective", "tensor Bézier surfaces are not projectively invariant (explicit "
           "counterexample)", "4.1.4", "Tenzorske Bezierove ploskve pa niso projektivno invariantne",
           sp.Ne(sp.Symbol(r"P(\mathbf{x}(u,v))"), sp.Symbol(r"\sum P(\mathbf{b}_{ij})B_i^1B_j^1")),
           ExactFacts(_not_projective, "exact rational arithmetic on an explicit net"),
           _num_not_projective, UV, SEC4,
           kind=Kind.CLASSIFICATION,
           note="P(x) = x/(1+x), bilinear net with x(u,v) = u, at u = v = 1/2: 1/3 versus 1/4."),
    _claim("eq4.9/nonneg", "for 0 <= u, v <= 1 the terms B_i^m(u) B_j^n(v) are >= 0", "4.1.4",
           "Lastnost konveksne ovojnice: ... so cleni B_i^m(u)B_j^n(v) nenegativni",
           sp.Ge(bern(i, m, u) * bern(j, n, v), 0),
           Argued(Deduction((_id("thm4/nonneg"),), "each factor is >= 0 on [0, 1] (thm4/nonneg), "
                            "and a product of nonnegative reals is nonnegative"),
                  PairCheck(_nonneg_check, "")),
           lambda S: (min(min(_num_weights(S)), 0), mpmath.mpf(0)), IPTS, SEC4,
           kind=Kind.INEQUALITY, uses=(_id("thm4/nonneg"),),
           note="Exact check: every term at u = p/7, v = q/5 for m, n <= 8."),
    _claim("eq4.9/nested", "the double sum of (4.9) nested: sum_j sum_i B_i^m(u) B_j^n(v) = sum_j "
           "(sum_i B_i^m(u)) B_j^n(v)", "(4.9)", "Lastnost konveksne ovojnice",
           sp.Eq(SUM_BB, SUM_BB_NESTED),
           Argued(SumIdentity(SUM_BB, SUM_BB_NESTED, (u, v), params=(m, n)),
                  _sum_pairs(SUM_BB, SUM_BB_NESTED, (u, v))),
           lambda S: (mpmath.fsum(_num_weights(S)), mpmath.fsum(
               mpmath.fsum(_bs(S.m, p, S.u) for p in range(S.m + 1)) * _bs(S.n, q, S.v)
               for q in range(S.n + 1))), {m: Natural(0), n: Natural(0), **UV}, SEC4,
           note="The distributivity step of eq4.9 (B_j^n(v) does not depend on i; proved here "
                "by the sum algebra, formerly cited as not machine-checked)."),
    _claim("eq4.9", "(4.9) sum_j sum_i B_i^m(u) B_j^n(v) = 1", "(4.9)", "Lastnost konveksne ovojnice",
           sp.Eq(SUM_BB, 1),
           Argued(Deduction((_id("eq4.9/nested"), _id("thm4")),
                            "sum_j sum_i B_i^m(u) B_j^n(v) = sum_j (sum_i B_i^m(u)) B_j^n(v) "
                            "(eq4.9/nested), and the inner sum is 1 (Izrek 4 at degree m, thm4), "
                            "then sum_j B_j^n(v) = 1 (Izrek 4 at degree n)"),
                  _sum_pairs(SUM_BB, sp.S.One, (u, v))),
           lambda S: (mpmath.fsum(_num_weights(S)), mpmath.mpf(1)), {m: Natural(0), n: Natural(0),
                                                                     **UV}, SEC4,
           uses=(_id("eq4.9/nested"), _id("thm4"))),
    _claim("tensor/convex-hull", "convex hull property: b^{m,n}(u,v) is a convex combination of the b_ij "
           "for 0 <= u, v <= 1", "4.1.4", "Lastnost konveksne ovojnice",
           sp.Symbol(r"\mathbf{b}^{m,n}(u,v)\in\operatorname{conv}\{\mathbf{b}_{ij}\}"),
           Deduction((_id("eq4.9/nonneg"), _id("eq4.9")), "weights >= 0 (eq4.9/nonneg) "
                     "summing to 1 (eq4.9)"),
           lambda S: (min(min(_num_weights(S)), 0) + mpmath.fsum(_num_weights(S)), mpmath.mpf(1)),
           {m: Natural(0), n: Natural(0), **UV}, SEC4, kind=Kind.INEQUALITY,
           uses=(_id("eq4.9/nonneg"), _id("eq4.9"))),
    _claim("tensor/boundary-curves", "the boundary curves are the Bézier curves of the boundary polygons: "
           "b(u,0), b(u,1), b(0,v), b(1,v)", "4.1.4", "Robne krivulje",
           sp.And(*[sp.Eq(S_MN.subs(sub), rhs) for sub, rhs, _ in BOUNDARY]),
           Argued(AllOf(tuple(_boundary(sub, rhs, cont) for sub, rhs, cont in BOUNDARY)),
                     _boundary_pairs()), _num_boundary, IPTS, SEC4),
    _claim("tensor/corners", "the surface interpolates the corner points b_00, b_m0, b_0n, b_mn", "4.1.4",
           "tenzorska ploskev interpolira 'kotne' tocke kontrolne mreze",
           sp.And(*[sp.Eq(S_MN.subs(sub), rhs) for sub, rhs in CORNERS]),
           Argued(AllOf(tuple(SumIdentity(S_MN, rhs, (), params=(m, n), subs={
               x: sp.Integer(y) for x, y in sub.items()}) for sub, rhs in CORNERS)),
                     _corner_pairs()), _num_corners, {b: Points(3), m: Natural(0), n: Natural(0)},
           SEC4, uses=(_id("tensor/boundary-curves"),)),
]


# =============================================================================================
# 4.1.5 Degree elevation
# =============================================================================================
SEC5 = "4.1.5"
E10 = (1 - i / (m + 1)) * b[i, j] + i / (m + 1) * b[i - 1, j]  # (4.11)
E01 = (1 - j / (n + 1)) * b[i, j] + j / (n + 1) * b[i, j - 1]
E11 = (sp.Matrix([[i / (m + 1), 1 - i / (m + 1)]]) * sp.Matrix(
    [[b[i - 1, j - 1], b[i - 1, j]], [b[i, j - 1], b[i, j]]]) * sp.Matrix(
    [j / (n + 1), 1 - j / (n + 1)]))[0]  # (4.12)
ROW_EL_L = sp.Sum(b[i, j] * bern(i, m, u), (i, 0, m))
ROW_EL_R = sp.Sum(E10 * bern(i, m + 1, u), (i, 0, m + 1))
S_E10 = sp.Sum(sp.Sum(E10 * bern(i, m + 1, u), (i, 0, m + 1)) * bern(j, n, v), (j, 0, n))
S_E01 = sp.Sum(E01 * bern(i, m, u) * bern(j, n + 1, v), (i, 0, m), (j, 0, n + 1))
S_E11 = sp.Sum(E11 * bern(i, m + 1, u) * bern(j, n + 1, v), (i, 0, m + 1), (j, 0, n + 1))
S_E11X = sp.Sum(sp.expand(E11) * bern(i, m + 1, u) * bern(j, n + 1, v), (i, 0, m + 1),
                (j, 0, n + 1))  # the matrix product of (4.12) multiplied out
# stepwise: v-elevation of the u-elevated net, and u-elevation of the v-elevated net
UV_STEP = (1 - j / (n + 1)) * E10 + j / (n + 1) * E10.subs(j, j - 1)
VU_STEP = (1 - i / (m + 1)) * E01 + i / (m + 1) * E01.subs(i, i - 1)


def _num_elev(S, which: str):
    net = _rnet(S, S.m, S.n)
    if which == "u":
        return _sum2(net, S.u, S.v), _sum2(nt.tensor_elevate_u(net), S.u, S.v)
    if which == "v":
        return _sum2(net, S.u, S.v), _sum2(nt.tensor_elevate_v(net), S.u, S.v)
    return _sum2(net, S.u, S.v), _sum2(nt.tensor_elevate_onestep(net), S.u, S.v)


def _num_e11_formula(S):
    """(4.12) written out here with the weights of the printed matrix product."""
    net = _rnet(S, S.m, S.n)

    def at(p, q):
        return _vec(net[p][q]) if 0 <= p <= S.m and 0 <= q <= S.n else (mpmath.mpf(0),) * 3

    ii, jj = S.i, S.j
    al, be = Fraction(ii, S.m + 1), Fraction(jj, S.n + 1)
    lhs = _lin((al * be, at(ii - 1, jj - 1)), (al * (1 - be), at(ii - 1, jj)),
               ((1 - al) * be, at(ii, jj - 1)), ((1 - al) * (1 - be), at(ii, jj)))
    return lhs, nt.tensor_elevate_v(nt.tensor_elevate_u(net))[ii][jj]


def _row_elev_num(S):
    net = _rnet(S, S.m, S.n)
    col = [row[S.j] for row in net]
    return nm.bezier(col, S.u), nm.bezier([row[S.j] for row in nt.tensor_elevate_u(net)], S.u)


D_ELEV = LinearDomain((m, n, i, j), [m, n, i, m + 1 - i, j, n + 1 - j])

CLAIMS += [
    _claim("eq4.10", "(4.10)/(3.31): each bracket is a curve elevation, sum_{i=0}^{m+1} "
           "b^{(1,0)}_{ij} B_i^{m+1}(u) = sum_{i=0}^m b_ij B_i^m(u) for every j", "(4.10)",
           "Cleni v oklepaju predstavljajo natanko n+1 primerov visanja stopnje",
           sp.Eq(ROW_EL_L, ROW_EL_R),
           Argued(SumIdentity(ROW_EL_L, ROW_EL_R, (u,), params=(m, j)),
                     _sum_pairs(ROW_EL_L, ROW_EL_R, (u,), extra={j: 0})),
           _row_elev_num, {b: Points(3), m: Natural(0), n: Natural(0), j: IndexRange(0, n),
                           u: Interval(0, 1)}, SEC5, uses=(_id("eq3.31"),)),
    _claim("eq4.11", "(4.11) u-elevation: b^{m,n} = sum_j [sum_i b^{(1,0)}_ij B_i^{m+1}(u)] B_j^n(v) "
           "with b^{(1,0)}_ij = (1 - i/(m+1)) b_ij + i/(m+1) b_{i-1,j}", "(4.11)",
           "Enacbe resimo z uporabo (3.31)", sp.Eq(S_MN, S_E10),
           Argued(SumIdentity(S_MN, S_E10, (u, v), params=(m, n)),
                     _sum_pairs(S_MN, S_E10, (u, v))),
           lambda S: _num_elev(S, "u"), IPTS, SEC5, uses=(_id("eq4.10"),),
           note="The two blocks b_{i,j} and b_{i-1,j} of the right side have one subscript range "
                "and are merged by the block algebra."),
    _claim("eq4.11/v", "elevation in v 'runs analogously': b^{(0,1)}_ij = (1 - j/(n+1)) b_ij + "
           "j/(n+1) b_{i,j-1}", "4.1.5", "Visanje stopnje v v-smeri tece povsem analogno",
           sp.Eq(S_MN, S_E01),
           Argued(SumIdentity(S_MN, S_E01, (u, v), params=(m, n)),
                     _sum_pairs(S_MN, S_E01, (u, v))),
           lambda S: _num_elev(S, "v"), IPTS, SEC5),
    _claim("eq4.12/stepwise", "(4.12) is u-elevation followed by v-elevation, and v- followed by "
           "u-elevation (either order)", "(4.12)", "postopoma, recimo najprej v u, nato ... ali "
           "pa obratno", sp.And(sp.Eq(E11, UV_STEP), sp.Eq(E11, VU_STEP)),
           AllOf((SumIdentity(E11, UV_STEP, (), params=(m, n, i, j), param_domain=D_ELEV),
                  SumIdentity(E11, VU_STEP, (), params=(m, n, i, j), param_domain=D_ELEV))),
           _num_e11_formula, {b: Points(3), m: Natural(0), n: Natural(0),
                              i: IndexRange(0, m + 1), j: IndexRange(0, n + 1)}, SEC5,
           uses=(_id("eq4.11"), _id("eq4.11/v"))),
    _claim("eq4.12", "(4.12) one-step elevation: b^{m,n} = sum sum b^{(1,1)}_ij B_i^{m+1}(u) "
           "B_j^{n+1}(v)", "(4.12)", "Novo kontrolno mrezo lahko najdemo tudi v enem koraku",
           sp.Eq(S_MN, S_E11),
           Argued(Deduction((_id("eq4.11"), _id("eq4.11/v"), _id("eq4.12/stepwise")),
                            "b^{(1,1)} is the v-elevation of the u-elevated net (eq4.12/stepwise); "
                            "u-elevation keeps the surface (eq4.11), and v-elevation keeps it for "
                            "every net, in particular for b^{(1,0)} of degree (m+1, n) (eq4.11/v)"),
                  _sum_pairs(S_MN, S_E11, (u, v), cap=6)),
           lambda S: _num_elev(S, "uv"), IPTS, SEC5,
           uses=(_id("eq4.11"), _id("eq4.11/v"), _id("eq4.12/stepwise")),
           note="Exact check m, n <= 6."),
    _claim("eq4.12/direct", "(4.12) directly: the four blocks of the one-step net merged",
           "(4.12)", "Novo kontrolno mrezo dobimo iz stare z odsekoma bilinearno interpolacijo",
           sp.Eq(S_MN, S_E11),
           Argued(SumIdentity(S_MN, S_E11X, (u, v), params=(m, n)),
                     _sum_pairs(S_MN, S_E11, (u, v), cap=6)),
           lambda S: _num_elev(S, "uv"), IPTS, SEC5,
           note="A direct proof by block merging (b_{i-1,j-1}, b_{i-1,j}, b_{i,j-1}, b_{i,j} "
                "merged cell by cell); eq4.12 is proved independently by deduction."),
]


# =============================================================================================
# 4.1.6 Derivatives (4.13)-(4.15)
# =============================================================================================
SEC6 = "4.1.6"
DL_R = sp.IndexedBase(r"\Delta^{r-1,0}\mathbf{b}")  # any net; in the step it is Delta^{r-1,0} b
DL = sp.IndexedBase(r"\Delta^{r,0}\mathbf{b}")
DLV_S = sp.IndexedBase(r"\Delta^{0,s-1}\mathbf{b}")
DLV = sp.IndexedBase(r"\Delta^{0,s}\mathbf{b}")
DLM_S = sp.IndexedBase(r"\Delta^{r,s-1}\mathbf{b}")
DLM = sp.IndexedBase(r"\Delta^{r,s}\mathbf{b}")
F = sp.factorial
DU1 = m * sp.Sum((b[i + 1, j] - b[i, j]) * bern(i, m - 1, u) * bern(j, n, v), (i, 0, m - 1), (j, 0, n))
DV1 = n * sp.Sum((b[i, j + 1] - b[i, j]) * bern(j, n - 1, v) * bern(i, m, u), (i, 0, m), (j, 0, n - 1))
# sum_j [d/du sum_i b_ij B_i^m(u)] B_j^n(v): the bracket differentiated summand by summand, the
# outer sum written over each of its sums (the bracket is an Add of sums over different ranges)
LINE1_R = sp.Add(*[sp.Sum(p.function * bern(j, n, v), *p.limits, (j, 0, n)) for p in sp.Add.make_args(
    differentiate(sp.Sum(b[i, j] * bern(i, m, u), (i, 0, m)), u))])
STEP_RL = F(m) / F(m - r + 1) * sp.Sum(DL_R[i, j] * bern(i, m - r + 1, u) * bern(j, n, v),
                                       (i, 0, m - r + 1), (j, 0, n))
STEP_RR = F(m) / F(m - r) * sp.Sum((DL_R[i + 1, j] - DL_R[i, j]) * bern(i, m - r, u) * bern(j, n, v),
                                   (i, 0, m - r), (j, 0, n))
EQ413_R = F(m) / F(m - r) * sp.Sum(DL[i, j] * bern(i, m - r, u) * bern(j, n, v), (i, 0, m - r),
                                   (j, 0, n))
STEP_SL = F(n) / F(n - s + 1) * sp.Sum(DLV_S[i, j] * bern(j, n - s + 1, v) * bern(i, m, u),
                                       (i, 0, m), (j, 0, n - s + 1))
STEP_SR = F(n) / F(n - s) * sp.Sum((DLV_S[i, j + 1] - DLV_S[i, j]) * bern(j, n - s, v)
                                   * bern(i, m, u), (i, 0, m), (j, 0, n - s))
EQ413_V = F(n) / F(n - s) * sp.Sum(DLV[i, j] * bern(j, n - s, v) * bern(i, m, u), (i, 0, m),
                                   (j, 0, n - s))
CMIX = F(m) * F(n) / (F(m - r) * F(n - s))
MIX_L = F(m) * F(n) / (F(m - r) * F(n - s + 1)) * sp.Sum(
    DLM_S[i, j] * bern(i, m - r, u) * bern(j, n - s + 1, v), (i, 0, m - r), (j, 0, n - s + 1))
MIX_R = CMIX * sp.Sum((DLM_S[i, j + 1] - DLM_S[i, j]) * bern(i, m - r, u) * bern(j, n - s, v),
                      (i, 0, m - r), (j, 0, n - s))
EQ414_R = CMIX * sp.Sum(DLM[i, j] * bern(i, m - r, u) * bern(j, n - s, v), (i, 0, m - r), (j, 0, n - s))
EQ415_R = F(m) / F(m - r) * sp.Sum(DL[0, j] * bern(j, n, v), (j, 0, n))
EQ415_1 = F(m) / F(m - r) * sp.Sum(DL[m - r, j] * bern(j, n, v), (j, 0, n))
D_MNR = LinearDomain((m, n, r), [r, m - r, n])
D_MNR1 = LinearDomain((m, n, r), [r - 1, m - r, n])
D_MNS1 = LinearDomain((m, n, s), [m, s - 1, n - s])
D_MIX = LinearDomain((m, n, r, s), [r, m - r, s - 1, n - s])


def _deriv_pairs(kind: str, cap: int = 6) -> PairCheck:
    """Exact: the polynomial of the net differentiated on flint equals the printed formula, for
    every order (kind 'u': r = 0..m; 'v': s = 0..n; 'uv': all r, s; 'u0'/'u1': at u = 0 / 1)."""

    def check(a: int, cc: int) -> tuple[bool, dict | None]:
        P, net = _ring(a, cc)
        x, y = P.var("u"), P.var("v")
        X = P.surface(net, x, y)
        orders = {"u": [(q, 0) for q in range(a + 1)], "v": [(0, q) for q in range(cc + 1)],
                  "uv": [(p, q) for p in range(a + 1) for q in range(cc + 1)],
                  "u0": [(q, 0) for q in range(a + 1)], "u1": [(q, 0) for q in range(a + 1)]}[kind]
        for rr, ss in orders:
            lhs = P.diff(P.diff(X, "u", rr), "v", ss)
            scale = (factorial(a) // factorial(a - rr)) * (factorial(cc) // factorial(cc - ss))
            if kind in ("u0", "u1"):
                lhs = P.subs(lhs, {"u": P.const(0 if kind == "u0" else 1)})
                i0 = 0 if kind == "u0" else a - rr
                rhs = scale * P.curve([delta_u(net, rr, i0, q) for q in range(cc + 1)], y)
            else:
                diffs = [[delta_uv(net, rr, ss, p, q) for q in range(cc - ss + 1)]
                         for p in range(a - rr + 1)]
                rhs = scale * P.surface(diffs, x, y)
            if lhs != rhs:
                return False, {"m": a, "n": cc, "r": rr, "s": ss}
        return True, None

    return PairCheck(check, "", cap)


def _first_pairs(which: str) -> PairCheck:
    def check(a: int, cc: int) -> tuple[bool, dict | None]:
        P, net = _ring(a, cc)
        x, y = P.var("u"), P.var("v")
        X = P.surface(net, x, y)
        if which == "u":
            rhs = a * P.surface([[net[p + 1][q] - net[p][q] for q in range(cc + 1)]
                                 for p in range(a)], x, y)
            ok = P.diff(X, "u") == rhs
        else:
            rhs = cc * P.surface([[net[p][q + 1] - net[p][q] for q in range(cc)]
                                  for p in range(a + 1)], x, y)
            ok = P.diff(X, "v") == rhs
        return ok, None if ok else {"m": a, "n": cc}

    return PairCheck(check, "", lo=(1, 0) if which == "u" else (0, 1))


def _num_partial(S, rr: int, ss: int, net=None):
    """The partial derivative of the Bernstein sum, each B_i^m differentiated by mpmath.diff
    (numerical differentiation, independent of the differences of the module)."""
    net = net or _rnet(S, S.m, S.n)
    mm, nn = len(net) - 1, len(net[0]) - 1
    du = [mpmath.diff(lambda z, a=a: _bs(mm, a, z), S.u, rr) for a in range(mm + 1)]
    dv = [mpmath.diff(lambda z, q=q: _bs(nn, q, z), S.v, ss) for q in range(nn + 1)]
    return tuple(mpmath.fsum(du[a] * dv[q] * nm.to_mpf(net[a][q][d]) for a in range(mm + 1)
                             for q in range(nn + 1)) for d in range(3))


def _num_formula(S, rr: int, ss: int, net=None):
    net = net or _rnet(S, S.m, S.n)
    return nt.tensor_partial(net, S.u, S.v, rr, ss)


def _num_step_u(S):
    """The step identity for an arbitrary net D of degree (m - r + 1, n)."""
    D = _rnet(S, S.m - S.r + 1, S.n, "D")
    scale = mpmath.factorial(S.m) / mpmath.factorial(S.m - S.r + 1)
    lhs = tuple(scale * x for x in _num_partial(S, 1, 0, D))
    diffs = [[tuple(nm.to_mpf(p) - nm.to_mpf(q) for p, q in zip(D[a + 1][c2], D[a][c2], strict=True))
              for c2 in range(S.n + 1)] for a in range(S.m - S.r + 1)]
    rhs = tuple(mpmath.factorial(S.m) / mpmath.factorial(S.m - S.r) * x
                for x in _sum2(diffs, S.u, S.v))
    return lhs, rhs


def _num_step_v(S):
    D = _rnet(S, S.m, S.n - S.s + 1, "D")
    scale = mpmath.factorial(S.n) / mpmath.factorial(S.n - S.s + 1)
    lhs = tuple(scale * x for x in _num_partial(S, 0, 1, D))
    diffs = [[tuple(nm.to_mpf(p) - nm.to_mpf(q) for p, q in zip(D[a][c2 + 1], D[a][c2], strict=True))
              for c2 in range(S.n - S.s + 1)] for a in range(S.m + 1)]
    rhs = tuple(mpmath.factorial(S.n) / mpmath.factorial(S.n - S.s) * x
                for x in _sum2(diffs, S.u, S.v))
    return lhs, rhs


def _num_step_mix(S):
    D = _rnet(S, S.m - S.r, S.n - S.s + 1, "D")
    c0 = mpmath.factorial(S.m) * mpmath.factorial(S.n) / mpmath.factorial(S.m - S.r)
    lhs = tuple(c0 / mpmath.factorial(S.n - S.s + 1) * x for x in _num_partial(S, 0, 1, D))
    diffs = [[tuple(nm.to_mpf(p) - nm.to_mpf(q) for p, q in zip(D[a][c2 + 1], D[a][c2], strict=True))
              for c2 in range(S.n - S.s + 1)] for a in range(S.m - S.r + 1)]
    rhs = tuple(c0 / mpmath.factorial(S.n - S.s) * x for x in _sum2(diffs, S.u, S.v))
    return lhs, rhs


def _num_edge(S, at: int):
    net = _rnet(S, S.m, S.n)
    lhs = tuple(mpmath.diff(lambda x, d=d: _sum2(net, x, S.v)[d], at, S.r) for d in range(3))
    i0 = 0 if at == 0 else S.m - S.r
    pts = [nt.tensor_difference(net, S.r, 0, i0, q) for q in range(S.n + 1)]
    scale = mpmath.factorial(S.m) / mpmath.factorial(S.m - S.r)
    return lhs, tuple(scale * x for x in nm.bezier(pts, S.v))


def _num_edge_step(S, at: int):
    D = _rnet(S, S.m - S.r, S.n, "D")
    scale = mpmath.factorial(S.m) / mpmath.factorial(S.m - S.r)
    lhs = tuple(scale * x for x in _sum2(D, at, S.v))
    row = D[0] if at == 0 else D[S.m - S.r]
    return lhs, tuple(scale * x for x in nm.bezier(row, S.v))


def _locality_check(a: int, cc: int) -> tuple[bool, dict | None]:
    """The r-th u-derivative at u = 0 has coefficient 0 at every b_{i,j} with i > r."""
    P, net = _ring(a, cc)
    X = P.surface(net, P.var("u"), P.var("v"))
    for rr in range(a + 1):
        edge = P.subs(P.diff(X, "u", rr), {"u": P.const(0)})
        for p in range(rr + 1, a + 1):
            for q in range(cc + 1):
                if not P.coefficient_of(edge, f"b_{p}_{q}").is_zero():
                    return False, {"m": a, "n": cc, "r": rr, "i": p, "j": q}
    return True, None


def _num_locality(S):
    """Changing the columns i > r does not change the r-th derivative at u = 0."""
    net = _rnet(S, S.m, S.n)
    other = [row if p <= S.r else [tuple(x + 1 for x in pt) for pt in row]
             for p, row in enumerate(net)]
    return (tuple(mpmath.diff(lambda x, d=d: _sum2(net, x, S.v)[d], 0, S.r) for d in range(3)),
            tuple(mpmath.diff(lambda x, d=d: _sum2(other, x, S.v)[d], 0, S.r) for d in range(3)))


MNR = {b: Points(3), m: Natural(0), n: Natural(0), r: IndexRange(0, m), **UV}
MNR1 = {b: Points(3), m: Natural(1), n: Natural(0), r: IndexRange(1, m), **UV}
MNS = {b: Points(3), m: Natural(0), n: Natural(0), s: IndexRange(0, n), **UV}
MNS1 = {b: Points(3), m: Natural(0), n: Natural(1), s: IndexRange(1, n), **UV}
MIX = {b: Points(3), m: Natural(0), n: Natural(0), r: IndexRange(0, m), s: IndexRange(0, n), **UV}
MIX1 = {b: Points(3), m: Natural(0), n: Natural(1), r: IndexRange(0, m), s: IndexRange(1, n), **UV}
DIFF_NOTE = ("The finite sum is differentiated summand by summand (casteljau.symbolic.sums."
             "differentiate: product and power rules on B_i^M unfolded, end terms that vanish "
             "identically dropped), then compared by the sum algebra.")

CLAIMS += [
    _claim("eq4.13/line1", "d/du b^{m,n} = sum_j [d/du sum_i b_ij B_i^m(u)] B_j^n(v)", "4.1.6",
           "Parcialni odvod je tangentni vektor na izoparametricno krivuljo",
           sp.Eq(sp.Derivative(S_MN, u), sp.Symbol(
               r"\sum_{j=0}^n\left[\frac{\partial}{\partial u}\sum_{i=0}^m \mathbf{b}_{i,j}"
               r"B_i^m(u)\right]B_j^n(v)")),
           Argued(SumIdentity(sp.Derivative(S_MN, u), LINE1_R, (u, v), params=(m, n),
                              param_domain=LinearDomain((m, n), [m - 1, n])),
                  _first_pairs("u")),
           lambda S: (_num_partial(S, 1, 0), tuple(mpmath.fsum(
               _bs(S.n, q, S.v) * mpmath.diff(lambda x, q=q, d=d: _curve_num(
                   [_vec(row[q]) for row in _rnet(S, S.m, S.n)], x)[d], S.u)
               for q in range(S.n + 1)) for d in range(3))),
           {b: Points(3), m: Natural(1), n: Natural(0), **UV}, SEC6,
           note=DIFF_NOTE + " The bracket of the right side is differentiated the same way, and the "
                "outer sum is written over each of its two sums (different ranges of i). m >= 1 "
                "(for m = 0 both sides are 0)."),
    _claim("eq4.13/du", "d/du b^{m,n} = m sum_j sum_{i=0}^{m-1} Delta^{1,0} b_ij B_i^{m-1}(u) "
           "B_j^n(v) (by (3.16))", "4.1.6", "uporabimo enacbo za odvod Bezierove krivulje (3.16)",
           sp.Eq(sp.Derivative(S_MN, u), DU1),
           Argued(SumIdentity(sp.Derivative(S_MN, u), DU1, (u, v), params=(m, n),
                              param_domain=LinearDomain((m, n), [m - 1, n])),
                  _first_pairs("u")),
           lambda S: (_num_partial(S, 1, 0), _num_formula(S, 1, 0)),
           {b: Points(3), m: Natural(1), n: Natural(0), **UV}, SEC6,
           uses=(_id("eq3.16"),), note=DIFF_NOTE),
    _claim("eq4.13/dv", "d/dv b^{m,n} = n sum_i sum_{j=0}^{n-1} Delta^{0,1} b_ij B_j^{n-1}(v) "
           "B_i^m(u)", "4.1.6", "Podobno dobimo tudi parcialni odvod ... na v",
           sp.Eq(sp.Derivative(S_MN, v), DV1),
           Argued(SumIdentity(sp.Derivative(S_MN, v), DV1, (u, v), params=(m, n),
                              param_domain=LinearDomain((m, n), [m, n - 1])),
                  _first_pairs("v")),
           lambda S: (_num_partial(S, 0, 1), _num_formula(S, 0, 1)),
           {b: Points(3), m: Natural(0), n: Natural(1), **UV}, SEC6,
           note=DIFF_NOTE),
    _claim("eq4.13/base", "(4.13) at r = 0: Delta^{0,0} b = b and m!/m! = 1", "(4.13)",
           "induction base", sp.Eq(S_MN, EQ413_R.subs(r, 0).subs(DL, b)),
           SumIdentity(S_MN, EQ413_R.subs(r, 0).subs(DL, b), (u, v), params=(m, n)),
           lambda S: (_sum2(_rnet(S, S.m, S.n), S.u, S.v), _num_formula(S, 0, 0)), IPTS, SEC6),
    _claim("eq4.13/step", "(4.13) step r-1 -> r: d/du of m!/(m-r+1)! sum sum Delta^{r-1,0} b_ij "
           "B_i^{m-r+1} B_j^n is m!/(m-r)! sum sum Delta^{r,0} b_ij B_i^{m-r} B_j^n",
           "(4.13)", "Z nadaljevanjem postopka ...; Delta^{r,0} b_ij = Delta^{r-1,0} b_{i+1,j} - "
           "Delta^{r-1,0} b_ij", sp.Eq(sp.Derivative(STEP_RL, u), STEP_RR),
           Argued(SumIdentity(sp.Derivative(STEP_RL, u), STEP_RR, (u, v),
                              params=(m, n, r), param_domain=D_MNR1),
                  _deriv_pairs("u")),
           _num_step_u, MNR1, SEC6,
           note=DIFF_NOTE + " The net Delta^{r-1,0} b is an arbitrary indexed family here; the "
                "printed recursion turns its first difference into Delta^{r,0} b."),
    _claim("eq4.13", "(4.13): d^r/du^r b^{m,n} = m!/(m-r)! sum_j sum_{i=0}^{m-r} Delta^{r,0} b_ij "
           "B_i^{m-r}(u) B_j^n(v)", "(4.13)", "parcialni odvodi visjih redov",
           sp.Eq(sp.Derivative(S_MN, (u, r)), EQ413_R),
           Argued(Deduction((_id("eq4.13/base"), _id("eq4.13/step")),
                            "induction on r: base eq4.13/base, step eq4.13/step with the net "
                            "Delta^{r-1,0} b"),
                  _deriv_pairs("u")),
           lambda S: (_num_partial(S, S.r, 0), _num_formula(S, S.r, 0)), MNR, SEC6,
           uses=(_id("eq4.13/base"), _id("eq4.13/step")),
           note="Exact check on flint: the net's polynomial differentiated r times, every r <= m, "
                "m, n <= 6, with Delta^{r,0} by the printed recursion."),
    _claim("eq4.13/v-step", "(4.13), v-part, step s-1 -> s", "(4.13)",
           "Delta^{0,s} b_ij = Delta^{0,s-1} b_{i,j+1} - Delta^{0,s-1} b_ij",
           sp.Eq(sp.Derivative(STEP_SL, v), STEP_SR),
           Argued(SumIdentity(sp.Derivative(STEP_SL, v), STEP_SR, (u, v),
                              params=(m, n, s), param_domain=D_MNS1),
                  _deriv_pairs("v")),
           _num_step_v, MNS1, SEC6, note=DIFF_NOTE),
    _claim("eq4.13/v", "(4.13): d^s/dv^s b^{m,n} = n!/(n-s)! sum_i sum_{j=0}^{n-s} Delta^{0,s} b_ij "
           "B_j^{n-s}(v) B_i^m(u)", "(4.13)", "second line",
           sp.Eq(sp.Derivative(S_MN, (v, s)), EQ413_V),
           Argued(Deduction((_id("eq4.13/base"), _id("eq4.13/v-step")),
                            "induction on s: base eq4.13/base (s = 0), step eq4.13/v-step"),
                  _deriv_pairs("v")),
           lambda S: (_num_partial(S, 0, S.s), _num_formula(S, 0, S.s)), MNS, SEC6,
           uses=(_id("eq4.13/base"), _id("eq4.13/v-step"))),
    _claim("eq4.14/step", "(4.14) step s-1 -> s for the mixed derivative", "(4.14)",
           "Enostavno izracunamo tudi mesane odvode", sp.Eq(sp.Derivative(MIX_L, v), MIX_R),
           Argued(SumIdentity(sp.Derivative(MIX_L, v), MIX_R, (u, v),
                              params=(m, n, r, s), param_domain=D_MIX),
                  _deriv_pairs("uv", cap=5)),
           _num_step_mix, MIX1, SEC6,
           note=DIFF_NOTE + " Delta^{r,s} is not defined in the text; read as Delta^{r,0} applied "
                "to Delta^{0,s} b (they commute), so Delta^{r,s} b_ij = Delta^{r,s-1} b_{i,j+1} - "
                "Delta^{r,s-1} b_ij."),
    _claim("eq4.14", "(4.14): d^{r+s}/du^r dv^s b^{m,n} = m! n!/((m-r)!(n-s)!) sum sum Delta^{r,s} "
           "b_ij B_i^{m-r}(u) B_j^{n-s}(v)", "(4.14)", "mesani odvodi",
           sp.Eq(sp.Derivative(S_MN, (u, r), (v, s)), EQ414_R),
           Argued(Deduction((_id("eq4.13"), _id("eq4.14/step")),
                            "induction on s: base s = 0 is (4.13) (eq4.13), step eq4.14/step"),
                  _deriv_pairs("uv", cap=5)),
           lambda S: (_num_partial(S, S.r, S.s), _num_formula(S, S.r, S.s)), MIX, SEC6,
           uses=(_id("eq4.13"), _id("eq4.14/step")), note="Exact check m, n <= 5, all r, s."),
    _claim("eq4.15/step", "(4.13) at u = 0: sum_i Delta^{r,0} b_ij B_i^{m-r}(0) = Delta^{r,0} b_0j",
           "(4.15)", "Zapisimo enacbo (4.13) pri u = 0", sp.Eq(EQ413_R.subs(u, 0), EQ415_R),
           SumIdentity(EQ413_R, EQ415_R, (v,), params=(m, n, r), param_domain=D_MNR,
                       subs={u: sp.Integer(0)}),
           lambda S: _num_edge_step(S, 0), MNR, SEC6),
    _claim("eq4.15", "(4.15): d^r/du^r b^{m,n}(0, v) = m!/(m-r)! sum_j Delta^{r,0} b_0j B_j^n(v)",
           "(4.15)", "parcialni odvod preko roba u = 0",
           sp.Eq(sp.Derivative(S_MN, (u, r)).subs(u, 0), EQ415_R),
           Argued(Deduction((_id("eq4.13"), _id("eq4.15/step")), "(4.13) at u = 0 (eq4.15/step)"),
                  _deriv_pairs("u0")),
           lambda S: _num_edge(S, 0), MNR, SEC6, uses=(_id("eq4.13"), _id("eq4.15/step"))),
    _claim("eq4.15/u1-step", "(4.13) at u = 1: the sum reduces to Delta^{r,0} b_{m-r,j}", "(4.15)",
           "Podobno velja tudi za odvode preko preostalih robov", sp.Eq(EQ413_R.subs(u, 1), EQ415_1),
           SumIdentity(EQ413_R, EQ415_1, (v,), params=(m, n, r), param_domain=D_MNR,
                       subs={u: sp.Integer(1)}),
           lambda S: _num_edge_step(S, 1), MNR, SEC6),
    _claim("eq4.15/u1", "across u = 1: d^r/du^r b^{m,n}(1, v) = m!/(m-r)! sum_j Delta^{r,0} "
           "b_{m-r,j} B_j^n(v)", "(4.15)", "Podobno velja ... preostalih robov",
           sp.Eq(sp.Derivative(S_MN, (u, r)).subs(u, 1), EQ415_1),
           Argued(Deduction((_id("eq4.13"), _id("eq4.15/u1-step")), "(4.13) at u = 1"),
                  _deriv_pairs("u1")),
           lambda S: _num_edge(S, 1), MNR, SEC6, uses=(_id("eq4.13"), _id("eq4.15/u1-step"))),
    _claim("eq4.15/locality", "the r-th derivative across u = 0 depends only on the r+1 columns "
           "b_{0..r, j} next to the edge", "(4.15)", "odvisen samo od r+1 stolpcev",
           sp.Symbol(r"\partial b_{i,j}\text{-coefficient of }\partial_u^r\mathbf{b}(0,v) = 0,\ i > r"),
           PairCheck(_locality_check, "no general proof attempted: Delta^{r,0} b_0j = sum_k "
                     "binom(r,k) (-1)^(r-k) b_{k,j} (3.18) involves only k <= r", cap=6),
           _num_locality, MNR, SEC6, expect=Verdict.PROVED_FIXED, uses=(_id("eq4.15"),),
           note="PROVED_FIXED for m, n <= 6: every coefficient of b_{i,j}, i > r, in the "
                "expanded r-th derivative at u = 0 is the zero polynomial."),
]


# =============================================================================================
# 4.1.7 Smoothness (4.16), (4.17), Izrek 15
# =============================================================================================
SEC7 = "4.1.7"
DU0, DU1_ = sp.symbols(r"\Delta{u}_{I-1} \Delta{u}_I", positive=True)
EQ417 = sp.Eq((1 / DU0) ** r * sp.Sum(sp.IndexedBase(r"\Delta^{r,0}\mathbf{b}")[m - r, j]
                                      * bern(j, n, v), (j, 0, n)),
              (1 / DU1_) ** r * sp.Sum(sp.IndexedBase(r"\Delta^{r,0}\mathbf{b}")[m, j]
                                       * bern(j, n, v), (j, 0, n)))


def _patches(a: int, cc: int) -> tuple[Poly, list, Any, Any]:
    """The composite net b_{i,j}, 0 <= i <= 2m, and the two patches in the global u:
    x(u, v) = X(a0 (u - uI) + 1, v) on [u_{I-1}, u_I], y(u, v) = Y(a1 (u - uI), v) on
    [u_I, u_{I+1}], a0 = 1/Δu_{I-1}, a1 = 1/Δu_I (polynomial in a0, a1)."""
    P = Poly(("u", "v", "uI", "a0", "a1"), {"b": (2 * a + 1, cc + 1)})
    net = P.net("b")
    x, y, uI, g0, g1 = (P.var(nm_) for nm_ in ("u", "v", "uI", "a0", "a1"))
    X = P.surface(net[:a + 1], g0 * (x - uI) + 1, y)
    Y = P.surface(net[a:], g1 * (x - uI), y)
    return P, net, X, Y


def _eq417_check(a: int, cc: int) -> tuple[bool, dict | None]:
    """d^r x/du^r (u_I, v) = m!/(m-r)! a0^r sum_j Delta^r b_{m-r,j} B_j^n(v) and d^r y/du^r (u_I, v)
    = m!/(m-r)! a1^r sum_j Delta^r b_{m,j} B_j^n(v); so (4.16) <=> (4.17) (m!/(m-r)! != 0)."""
    P, net, X, Y = _patches(a, cc)
    y, uI, g0, g1 = P.var("v"), P.var("uI"), P.var("a0"), P.var("a1")
    for rr in range(a + 1):
        scale = factorial(a) // factorial(a - rr)
        dx = P.subs(P.diff(X, "u", rr), {"u": uI})
        dy = P.subs(P.diff(Y, "u", rr), {"u": uI})
        ex = scale * g0**rr * P.curve([delta_u(net, rr, a - rr, q) for q in range(cc + 1)], y)
        ey = scale * g1**rr * P.curve([delta_u(net, rr, a, q) for q in range(cc + 1)], y)
        if dx != ex or dy != ey:
            return False, {"m": a, "n": cc, "r": rr}
    return True, None


def _vcoeff(P: Poly, p, e: int) -> Any:
    """The coefficient of v^e of a polynomial (e-fold derivative at v = 0, over e!)."""
    return P.subs(P.diff(p, "v", e), {"v": P.const(0)}) * flint.fmpq(1, factorial(e))


def _thm15(rmax: int | None = None) -> Callable:
    def check(a: int, cc: int) -> tuple[bool, dict | None]:
        """For each order k <= r: the coefficients A_k (of v^e) of d^k x - d^k y at u_I and the
        row conditions B_kj = a0^k Delta^k b_{m-k,j} - a1^k Delta^k b_{m,j} (3.61) satisfy
        A_k = T_k B_k and B_k = T_k^{-1} A_k with T_k = m!/(m-k)! [coefficient of v^e in
        B_j^n] (constant): A_k = 0 <=> B_k = 0 (both directions, each an identity)."""
        P, net, X, Y = _patches(a, cc)
        uI, g0, g1 = P.var("uI"), P.var("a0"), P.var("a1")
        tv = sp.Symbol("tv")
        T = sp.Matrix(cc + 1, cc + 1, lambda e, q: sp.Poly(
            sp.expand(comb(cc, q) * tv**q * (1 - tv) ** (cc - q)), tv).coeff_monomial(tv**e))
        det = T.det()
        if det == 0:
            return False, {"m": a, "n": cc, "note": "Bernstein-to-monomial matrix singular"}
        Ti = T.inv()

        def q_(x: Any) -> flint.fmpq:
            return flint.fmpq(int(sp.Rational(x).p), int(sp.Rational(x).q))

        top = a if rmax is None else min(rmax, a)
        for kk in range(top + 1):
            scale = factorial(a) // factorial(a - kk)
            diff = P.subs(P.diff(X, "u", kk) - P.diff(Y, "u", kk), {"u": uI})
            rows = [g0**kk * delta_u(net, kk, a - kk, q) - g1**kk * delta_u(net, kk, a, q)
                    for q in range(cc + 1)]
            coeffs = [_vcoeff(P, diff, e) for e in range(cc + 1)]
            for e in range(cc + 1):
                comb_ = sum((scale * q_(T[e, q]) * rows[q] for q in range(cc + 1)), P.const(0))
                if coeffs[e] != comb_:
                    return False, {"m": a, "n": cc, "k": kk, "e": e}
            for q in range(cc + 1):  # and back: B_k = T_k^{-1} A_k / (m!/(m-k)!)
                back = sum((q_(Ti[q, e] / scale) * coeffs[e] for e in range(cc + 1)), P.const(0))
                if rows[q] != back:
                    return False, {"m": a, "n": cc, "k": kk, "j": q}
        return True, None

    return check


def _bernstein_independent(deg: int) -> tuple[bool, dict | None]:
    tv = sp.Symbol("tv")
    T = sp.Matrix(deg + 1, deg + 1, lambda e, q: sp.Poly(
        sp.expand(comb(deg, q) * tv**q * (1 - tv) ** (deg - q)), tv).coeff_monomial(tv**e))
    det = T.det()
    return det != 0, None if det != 0 else {"n": deg}


def _num_independent(S):
    """|det [B_j^n(x_k)]| > 0 at x_k = (k+1)/(n+2) (the collocation matrix is nonsingular)."""
    nn = S.n
    M = mpmath.matrix([[_bs(nn, q, mpmath.mpf(kk + 1) / (nn + 2)) for q in range(nn + 1)]
                       for kk in range(nn + 1)])
    return mpmath.mpf(1) if abs(mpmath.det(M)) > mpmath.mpf(10) ** -20 else mpmath.mpf(0), \
        mpmath.mpf(1)


def _num_r1_printed(S):
    """The example of _r1_printed: C^1 (first u-derivatives of the two patches agree at u_I,
    by the module), ratio 1 : 2 of the rows, against the printed Δu_I : Δu_{I+1} = 2 : 3."""
    X = [[(0,), (1,)], [(1,), (2,)]]
    Y = [[(1,), (2,)], [(3,), (4,)]]
    dx = nt.tensor_partial(X, 1, "0.5", 1, 0)[0] / 1
    dy = nt.tensor_partial(Y, 0, "0.5", 1, 0)[0] / 2
    ratio = (nm.to_mpf(X[1][0][0]) - X[0][0][0]) / (nm.to_mpf(Y[1][0][0]) - Y[0][0][0])
    return (dx - dy, ratio), (mpmath.mpf(0), mpmath.mpf(2) / 3)


def _r1_printed() -> tuple[bool, str, dict | None]:
    """Δu_{I-1} = 1, Δu_I = 2, Δu_{I+1} = 3; m = n = 1, rows b_{0,j} = j, b_{1,j} = 1 + j,
    b_{2,j} = 3 + j: the patches are C^1 across u = u_I (checked by differentiation), the ratio
    of b_{m-1,j} b_{m,j} : b_{m,j} b_{m+1,j} is 1 : 2 = Δu_{I-1} : Δu_I, not Δu_I : Δu_{I+1} = 2 : 3."""
    U, V = sp.symbols("u v")
    h0, h1, h2 = sp.Integer(1), sp.Integer(2), sp.Integer(3)
    rows = [[sp.Integer(q) + off for q in (0, 1)] for off in (0, 1, 3)]

    def patch(rws, sloc):
        return sum(rws[p][q] * bern(p, 1, sloc).unfold() * bern(q, 1, V).unfold()
                   for p in (0, 1) for q in (0, 1))

    uI = h0
    x = patch(rows[:2], (U - (uI - h0)) / h0)
    y = patch(rows[1:], (U - uI) / h1)
    c0 = sp.expand((x - y).subs(U, uI)) == 0
    c1 = sp.expand((sp.diff(x, U) - sp.diff(y, U)).subs(U, uI)) == 0
    lhs = [(rows[1][q] - rows[0][q]) / (rows[2][q] - rows[1][q]) for q in (0, 1)]
    printed = h1 / h2
    ok = c0 and c1 and all(x_ == printed for x_ in lhs)
    text = (f"C^0: {c0}, C^1: {c1}; |b_m - b_(m-1)| : |b_(m+1) - b_m| = {lhs[0]} (both j), printed "
            f"Δu_I : Δu_(I+1) = {printed}, Δu_(I-1) : Δu_I = {h0 / h1}")
    return ok, text, None if ok else {"Δu_(I-1)": "1", "Δu_I": "2", "Δu_(I+1)": "3", "m": 1,
                                      "n": 1, "b_(0,j)": "j", "b_(1,j)": "1 + j",
                                      "b_(2,j)": "3 + j", "lhs": str(lhs[0]),
                                      "rhs": str(printed)}


def _num_417(S):
    """Both sides of (4.16) on random patches, against m!/(m-r)! times (4.17)'s sides."""
    h0, h1 = S.h0, S.h1
    net = _rnet(S, 2 * S.m, S.n)
    X, Y = net[:S.m + 1], net[S.m:]
    dx = tuple(mpmath.diff(lambda x, d=d: _sum2(X, (x + h0) / h0, S.v)[d], 0, S.r) for d in range(3))
    dy = tuple(mpmath.diff(lambda x, d=d: _sum2(Y, x / h1, S.v)[d], 0, S.r) for d in range(3))
    scale = mpmath.factorial(S.m) / mpmath.factorial(S.m - S.r)
    ex = tuple(scale * (1 / h0) ** S.r * x for x in nm.bezier(
        [nt.tensor_difference(X, S.r, 0, S.m - S.r, q) for q in range(S.n + 1)], S.v))
    ey = tuple(scale * (1 / h1) ** S.r * x for x in nm.bezier(
        [nt.tensor_difference(Y, S.r, 0, 0, q) for q in range(S.n + 1)], S.v))
    return dx + dy, ex + ey


def _num_thm15(S):
    """A C^r composite built from (3.60)-type extrapolation of one global patch (subdivision
    at u = 1/(1 + h1/h0)... i.e. the global polynomial on [u_{I-1}, u_{I+1}]): its rows satisfy
    (3.61) for every k <= m."""
    h0, h1 = S.h0, S.h1
    net = _rnet(S, S.m, S.n)
    left, right = nt.tensor_subdivide_u(net, h0 / (h0 + h1))
    out_l, out_r = [], []
    for kk in range(S.m + 1):
        for q in range(S.n + 1):
            out_l += list(x / h0**kk for x in nt.tensor_difference(left, kk, 0, S.m - kk, q))
            out_r += list(x / h1**kk for x in nt.tensor_difference(right, kk, 0, 0, q))
    return tuple(out_l), tuple(out_r)


SM = {b: Points(3), m: Natural(0), n: Natural(0), r: IndexRange(0, m), v: Interval(0, 1),
      sp.Symbol("h0"): Positive(), sp.Symbol("h1"): Positive()}

# the chain rule for the affine change of parameter s = ga (u - gu) + gc of a patch: x is the left
# patch with ga = 1/Δu_{I-1}, gc = 1 (s = (u - u_{I-1})/Δu_{I-1}), y the right one with ga = 1/Δu_I,
# gc = 0, both with gu = u_I
GA, GU, GC = sp.symbols("ga gu gc", real=True)
ARG = GA * (u - GU) + GC
CH_D = sp.IndexedBase(r"\mathbf{d}")  # an arbitrary net; in the step it is Delta^{r-1,0} b
CHAIN_SL = GA ** (r - 1) * F(m) / F(m - r + 1) * sp.Sum(CH_D[i, j] * bern(i, m - r + 1, ARG)
                                                       * bern(j, n, v), (i, 0, m - r + 1), (j, 0, n))
CHAIN_SR = GA**r * F(m) / F(m - r) * sp.Sum((CH_D[i + 1, j] - CH_D[i, j]) * bern(i, m - r, ARG)
                                            * bern(j, n, v), (i, 0, m - r), (j, 0, n))
CHAIN_R = GA**r * EQ413_R.subs(u, ARG)
CH_SYMS = {GA: Positive(), GU: Interval(0, 1), GC: Interval(0, 1)}


def _chain_pairs(step: bool) -> PairCheck:
    """Exact on flint: with s = ga (u - gu) + gc, d/du of the step's left side is its right side
    (``step``), or d^r/du^r X(s, v) = ga^r m!/(m-r)! sum sum Delta^{r,0} b_ij B_i^{m-r}(s) B_j^n(v)
    for every r <= m (Delta by the printed recursion)."""

    def check(a: int, cc: int) -> tuple[bool, dict | None]:
        P, net = _ring(a + 1, cc, cont=("u", "v", "ga", "gu", "gc"))
        x, y, g, g0, g1 = (P.var(q) for q in ("u", "v", "ga", "gu", "gc"))
        arg = g * (x - g0) + g1
        if step:
            for rr in range(1, a + 1):
                left = g ** (rr - 1) * (factorial(a) // factorial(a - rr + 1)) * P.surface(
                    [row for row in net[:a - rr + 2]], arg, y)
                diffs = [[net[p + 1][q] - net[p][q] for q in range(cc + 1)] for p in range(a - rr + 1)]
                right = g**rr * (factorial(a) // factorial(a - rr)) * P.surface(diffs, arg, y)
                if P.diff(left, "u") != right:
                    return False, {"m": a, "n": cc, "r": rr}
            return True, None
        net = net[:a + 1]
        X = P.surface(net, arg, y)
        for rr in range(a + 1):
            diffs = [[delta_u(net, rr, p, q) for q in range(cc + 1)] for p in range(a - rr + 1)]
            if P.diff(X, "u", rr) != g**rr * (factorial(a) // factorial(a - rr)) * P.surface(
                    diffs, arg, y):
                return False, {"m": a, "n": cc, "r": rr}
        return True, None

    return PairCheck(check, "", cap=6)


def _num_chain_step(S):
    D = _rnet(S, S.m - S.r + 1, S.n, "D")
    diffs = [[tuple(nm.to_mpf(p) - nm.to_mpf(q) for p, q in zip(D[a + 1][c2], D[a][c2], strict=True))
              for c2 in range(S.n + 1)] for a in range(S.m - S.r + 1)]
    fm = mpmath.factorial(S.m)
    lhs = tuple(S.ga ** (S.r - 1) * fm / mpmath.factorial(S.m - S.r + 1) * mpmath.diff(
        lambda x, d=d: _sum2(D, S.ga * (x - S.gu) + S.gc, S.v)[d], S.u) for d in range(3))
    rhs = tuple(S.ga**S.r * fm / mpmath.factorial(S.m - S.r) * x
                for x in _sum2(diffs, S.ga * (S.u - S.gu) + S.gc, S.v))
    return lhs, rhs


def _num_chain(S):
    net = _rnet(S, S.m, S.n)
    lhs = tuple(mpmath.diff(lambda x, d=d: _sum2(net, S.ga * (x - S.gu) + S.gc, S.v)[d], S.u, S.r)
                for d in range(3))
    diffs = [[nt.tensor_difference(net, S.r, 0, p, q) for q in range(S.n + 1)]
             for p in range(S.m - S.r + 1)]
    scale = S.ga**S.r * mpmath.factorial(S.m) / mpmath.factorial(S.m - S.r)
    return lhs, tuple(scale * x for x in _sum2(diffs, S.ga * (S.u - S.gu) + S.gc, S.v))


CLAIMS += [
    _claim("eq4.17/chain-step", "the chain rule for s = a (u - u_I) + c, step r-1 -> r: d/du of "
           "a^{r-1} m!/(m-r+1)! sum sum d_ij B_i^{m-r+1}(s) B_j^n(v) is a^r m!/(m-r)! sum sum "
           "(d_{i+1,j} - d_ij) B_i^{m-r}(s) B_j^n(v)", "(4.17)", "s pomocjo verizhnega pravila",
           sp.Eq(sp.Derivative(CHAIN_SL, u), CHAIN_SR),
           Argued(SumIdentity(sp.Derivative(CHAIN_SL, u), CHAIN_SR, (u, v, GA, GU, GC),
                              params=(m, n, r), param_domain=D_MNR1),
                  _chain_pairs(step=True)),
           _num_chain_step, {**MNR1, **CH_SYMS}, SEC7,
           note=DIFF_NOTE + " The net d is an arbitrary indexed family (Delta^{r-1,0} b in the "
                "induction)."),
    _claim("eq4.17/chain", "d^r/du^r b^{m,n}(a (u - u_I) + c, v) = a^r m!/(m-r)! sum sum "
           "Delta^{r,0} b_ij B_i^{m-r}(a (u - u_I) + c) B_j^n(v)", "(4.17)",
           "s pomocjo verizhnega pravila ... v globalne koordinate",
           sp.Eq(sp.Derivative(S_MN.subs(u, ARG), (u, r)), CHAIN_R),
           Argued(Deduction((_id("eq4.13/base"), _id("eq4.17/chain-step")),
                            "induction on r: base eq4.13/base (an identity in u, so also at u = "
                            "a (u - u_I) + c), step eq4.17/chain-step with the net "
                            "d = Delta^{r-1,0} b and Delta^{r,0} b_ij = d_{i+1,j} - d_ij (4.13)"),
                  _chain_pairs(step=False)),
           _num_chain, {**MNR, **CH_SYMS}, SEC7, uses=(_id("eq4.13/base"), _id("eq4.17/chain-step"))),
    _claim("eq4.17", "(4.16) <=> (4.17): by the chain rule both sides of (4.16) are m!/(m-r)! "
           "times the sides of (4.17)", "(4.17)", "s pomocjo verizhnega pravila ... v globalne "
           "koordinate", EQ417,
           Argued(Deduction((_id("eq4.17/chain"), _id("eq4.15/u1-step"), _id("eq4.15/step")),
                            "x(u, v) = X(a0 (u - u_I) + 1, v) with a0 = 1/Δu_{I-1} and y(u, v) = "
                            "Y(a1 (u - u_I), v) with a1 = 1/Δu_I, Y the net b_{m+i,j}; by "
                            "eq4.17/chain at u = u_I (where the parameter is c = 1, resp. 0) and "
                            "the end values eq4.15/u1-step, eq4.15/step, d^r x(u_I, v) = m!/(m-r)! "
                            "a0^r sum_j Delta^{r,0} b_{m-r,j} B_j^n(v) and d^r y(u_I, v) = "
                            "m!/(m-r)! a1^r sum_j Delta^{r,0} b_{m,j} B_j^n(v); m!/(m-r)! != 0"),
                  PairCheck(_eq417_check, "", cap=6)),
           _num_417, SM, SEC7, kind=Kind.EQUIVALENCE,
           uses=(_id("eq4.17/chain"), _id("eq4.15/u1-step"), _id("eq4.15/step")),
           note="x and y are the patches in the global parameter (local s = (u - u_{I-1})/Δu_{I-1}, "
                "t = (u - u_I)/Δu_I). Formerly PROVED_FIXED (chain rule only by exact "
                "differentiation); the chain rule is now proved by induction (eq4.17/chain). "
                "Exact check: m, n <= 6, every r <= m, with a0, a1 polynomial variables."),
    _claim("eq4.17/coefficients", "the B_j^n(v) are linearly independent, so (4.17) holds iff "
           "(1/Δu_{I-1})^r Delta^{r,0} b_{m-r,j} = (1/Δu_I)^r Delta^{r,0} b_{m,j} for every j",
           "(4.17)", "Ker so B_j^n(v) linearno neodvisni, lahko primerjamo koeficiente",
           sp.Ne(sp.Symbol(r"\det[\text{coefficient of }v^e\text{ in }B_j^n(v)]"), 0),
           FixedCheck(_bernstein_independent, "no general proof attempted (the matrix is "
                      "triangular with diagonal binom(n, j), not machine-checked for symbolic n)"),
           _num_independent, {n: Natural(0)}, SEC7,
           expect=Verdict.PROVED_FIXED,
           note="PROVED_FIXED: the Bernstein-to-monomial matrix has nonzero determinant for "
                "every n <= max_n (exact). The numeric check is vacuous (no evaluator content)."),
    _claim("thm15", "Izrek 15: adjacent tensor patches are C^r across the common edge iff every "
           "row b_{0,j}, ..., b_{2m,j} is the polygon of a piecewise C^r Bézier curve (3.61)",
           "Izrek 15", "natanko takrat, ko so vse vrstice ... kontrolni poligoni odsekoma "
           "Bezierovih krivulj tipa C^r",
           sp.Equivalent(sp.Symbol(r"\partial_u^k\mathbf{x}(u_I,v)=\partial_u^k\mathbf{y}(u_I,v),"
                                   r"\ k\le r"),
                         sp.Symbol(r"(1/\Delta u_{I-1})^k\Delta^k\mathbf{b}_{m-k,j}="
                                   r"(1/\Delta u_I)^k\Delta^k\mathbf{b}_{m,j},\ k\le r,\ \forall j")),
           PairCheck(_thm15(), "no general proof attempted: exact linear algebra for fixed "
                     "degrees", cap=6),
           _num_thm15, SM, SEC7, kind=Kind.EQUIVALENCE, expect=Verdict.PROVED_FIXED,
           uses=(_id("eq4.17"), _id("eq4.17/coefficients"), _id("thm14")),
           note="Both directions, PROVED_FIXED for m, n <= 6 and every r <= m: for each order "
                "k the coefficients (of v^e) of d^k x - d^k y at u_I are T_k times the row "
                "conditions of (3.61), T_k = m!/(m-k)! times the Bernstein-to-monomial matrix, "
                "constant and invertible; so the surface conditions vanish iff the row "
                "conditions do, for all Δu_{I-1}, Δu_I > 0 and all control points (symbols). "
                "Numeric: the two halves of a subdivided patch satisfy the row conditions."),
    _claim("thm15/r1", "r = 1 (AS PRINTED): b_{m-1,j}, b_{m,j}, b_{m+1,j} collinear in the ratio "
           "Δu_I : Δu_{I+1}", "Izrek 15", "V primeru r = 1 ... v razmerju (ratio) Δu_I : Δu_{I+1}",
           sp.Eq(sp.Symbol(r"\mathrm{ratio}(\mathbf{b}_{m-1,j},\mathbf{b}_{m,j},\mathbf{b}_{m+1,j})"),
                 sp.Symbol(r"\Delta u_I/\Delta u_{I+1}")),
           ExactFacts(_r1_printed, "exact differentiation of an explicit C^1 pair of patches",
                      general=False),
           _num_r1_printed, {}, SEC7, expect=Verdict.REFUTED,
           corrected_by=_id("thm15/r1-corrected"),
           note="Index slip: with x on [u_{I-1}, u_I], y on [u_I, u_{I+1}] and Δu_I = u_{I+1} - "
                "u_I (the text's own notation in (4.17)), C^1 gives the ratio Δu_{I-1} : Δu_I (as "
                "(3.62) gives Δu_0 : Δu_1 for curves); Δu_{I+1} is not a parameter of the two "
                "patches at all. Counterexample: Δu = 1, 2, 3, a C^1 pair with ratio 1 : 2."),
    _claim("thm15/r1-corrected", "r = 1 corrected: C^1 iff Δu_I (b_{m,j} - b_{m-1,j}) = Δu_{I-1} "
           "(b_{m+1,j} - b_{m,j}) for all j (collinear, ratio Δu_{I-1} : Δu_I, the same for all j)",
           "Izrek 15", "corrects thm15/r1",
           sp.Equivalent(sp.Symbol(r"C^1"), sp.Symbol(
               r"\Delta u_I(\mathbf{b}_{m,j}-\mathbf{b}_{m-1,j})=\Delta u_{I-1}"
               r"(\mathbf{b}_{m+1,j}-\mathbf{b}_{m,j})")),
           PairCheck(_thm15(1), "no general proof attempted: exact linear algebra for fixed "
                     "degrees", cap=6, lo=(1, 0)),
           lambda S: _num_thm15_r1(S), {**SM, m: Natural(1)}, SEC7, kind=Kind.EQUIVALENCE,
           expect=Verdict.PROVED_FIXED, corrects=_id("thm15/r1"), uses=(_id("thm15"),),
           note="The r = 1 case of thm15 (k = 0, 1), multiplied by Δu_{I-1} Δu_I > 0."),
]


def _num_thm15_r1(S):
    h0, h1 = S.h0, S.h1
    net = _rnet(S, S.m, S.n)
    left, right = nt.tensor_subdivide_u(net, h0 / (h0 + h1))
    lhs, rhs = [], []
    for q in range(S.n + 1):
        bm1, bm, bp1 = left[S.m - 1][q], left[S.m][q], right[1][q]
        lhs += [h1 * (x - y) for x, y in zip(bm, bm1, strict=True)]
        rhs += [h0 * (x - y) for x, y in zip(bp1, bm, strict=True)]
    return tuple(lhs), tuple(rhs)


# =============================================================================================
# 4.1.8 Subdivision
# =============================================================================================
SEC8 = "4.1.8"


def _subdiv_u_nets(P: Poly, net: list, cc) -> tuple[list, list]:
    a, nn = len(net) - 1, len(net[0]) - 1
    left = [[None] * (nn + 1) for _ in range(a + 1)]
    right = [[None] * (nn + 1) for _ in range(a + 1)]
    for q in range(nn + 1):
        levels = P.casteljau([row[q] for row in net], cc)
        for p in range(a + 1):
            left[p][q] = levels[p][0]
            right[p][q] = levels[a - p][p]
    return left, right


def _transpose(g: list) -> list:
    return [[g[p][q] for p in range(len(g))] for q in range(len(g[0]))]


def _subdiv_check(which: str) -> Callable:
    def check(a: int, cc_: int) -> tuple[bool, dict | None]:
        P, net = _ring(a, cc_, cont=("u", "v", "s", "t", "c", "d"))
        x, y, s_, t_, c_, d_ = (P.var(q) for q in ("u", "v", "s", "t", "c", "d"))
        X = P.surface(net, x, y)
        if which == "u":
            left, right = _subdiv_u_nets(P, net, c_)
            ok = (P.surface(left, s_, y) == P.subs(X, {"u": c_ * s_})
                  and P.surface(right, s_, y) == P.subs(X, {"u": c_ + s_ * (1 - c_)}))
        elif which == "v":
            lo, hi = _subdiv_u_nets(P, _transpose(net), d_)
            lo, hi = _transpose(lo), _transpose(hi)
            ok = (P.surface(lo, x, t_) == P.subs(X, {"v": d_ * t_})
                  and P.surface(hi, x, t_) == P.subs(X, {"v": d_ + t_ * (1 - d_)}))
        else:
            ok = True
            for half, umap in zip(_subdiv_u_nets(P, net, c_), (c_ * s_, c_ + s_ * (1 - c_)),
                                  strict=True):
                for quarter, vmap in zip(_subdiv_u_nets(P, _transpose(half), d_),
                                         (d_ * t_, d_ + t_ * (1 - d_)), strict=True):
                    ok = ok and P.surface(_transpose(quarter), s_, t_) == P.subs(
                        X, {"u": umap, "v": vmap})
        return ok, None if ok else {"m": a, "n": cc_}

    return check


def _subdiv_smooth_check(a: int, cc: int) -> tuple[bool, dict | None]:
    P, net = _ring(a, cc, cont=("c",))
    c_ = P.var("c")
    left, right = _subdiv_u_nets(P, net, c_)
    for kk in range(a + 1):
        for q in range(cc + 1):
            if (1 - c_) ** kk * delta_u(left, kk, a - kk, q) != c_**kk * delta_u(right, kk, 0, q):
                return False, {"m": a, "n": cc, "k": kk, "j": q}
    return True, None


def _num_subdiv_smooth(S):
    net = _rnet(S, S.m, S.n)
    cu = S.u
    left, right = nt.tensor_subdivide_u(net, cu)
    lhs, rhs = (), ()
    for kk in range(S.m + 1):
        for q in range(S.n + 1):
            lhs += tuple((1 - cu) ** kk * x for x in nt.tensor_difference(left, kk, 0, S.m - kk, q))
            rhs += tuple(cu**kk * x for x in nt.tensor_difference(right, kk, 0, 0, q))
    return lhs, rhs


def _num_subdiv(S, which: str):
    net = _rnet(S, S.m, S.n)
    cu, cv = S.u, S.v
    s0, t0 = mpmath.mpf(1) / 3, mpmath.mpf(5) / 7
    if which == "u":
        left, right = nt.tensor_subdivide_u(net, cu)
        return (nm.rel_diff and _sum2(left, s0, t0) + _sum2(right, s0, t0),
                _sum2(net, cu * s0, t0) + _sum2(net, cu + s0 * (1 - cu), t0))
    if which == "v":
        lo, hi = nt.tensor_subdivide_v(net, cv)
        return (_sum2(lo, s0, t0) + _sum2(hi, s0, t0),
                _sum2(net, s0, cv * t0) + _sum2(net, s0, cv + t0 * (1 - cv)))
    out_l, out_r = (), ()
    for half, um in zip(nt.tensor_subdivide_u(net, cu), (cu * s0, cu + s0 * (1 - cu)), strict=True):
        for quarter, vm in zip(nt.tensor_subdivide_v(half, cv), (cv * t0, cv + t0 * (1 - cv)),
                               strict=True):
            out_l += _sum2(quarter, s0, t0)
            out_r += _sum2(net, um, vm)
    return out_l, out_r


SUB_NOTE = ("PROVED_FIXED for m, n <= 5 with the split parameter a symbol: the nets from the "
            "curve subdivision of every polygon (3.26) give b(c s, v) and b(c + s(1-c), v) "
            "exactly.")
CLAIMS += [
    _claim("tensor/subdivision/u", "subdivision along u = u^: subdividing every polygon b_{0,j}..b_{m,j} "
           "at u^ gives the nets of the two subpatches", "4.1.8",
           "vse vrstice kontrolne mreze vzamemo za kontrolne poligone ... razdelimo pri u = u^",
           sp.Symbol(r"\mathbf{b}_L(s,v)=\mathbf{b}(\hat u s,v),\ \mathbf{b}_R(s,v)="
                     r"\mathbf{b}(\hat u+s(1-\hat u),v)"),
           PairCheck(_subdiv_check("u"), "no general proof attempted", cap=5),
           lambda S: _num_subdiv(S, "u"), IPTS, SEC8, expect=Verdict.PROVED_FIXED,
           note=SUB_NOTE + " The text also says the rows are 'n-th degree' C^n curves; in the "
                "(m, n) notation the rows in u have degree m (and the two halves of one "
                "polynomial meet C^k for every k)."),
    _claim("tensor/subdivision/v", "subdivision along v = v^ 'poteka podobno'", "4.1.8",
           "Delitev vzdolz izoparametricne krivulje v = v^ poteka podobno",
           sp.Symbol(r"\mathbf{b}_L(u,t)=\mathbf{b}(u,\hat v t),\ \mathbf{b}_R(u,t)="
                     r"\mathbf{b}(u,\hat v+t(1-\hat v))"),
           PairCheck(_subdiv_check("v"), "no general proof attempted", cap=5),
           lambda S: _num_subdiv(S, "v"), IPTS, SEC8, expect=Verdict.PROVED_FIXED, note=SUB_NOTE),
    _claim("tensor/subdivision/four", "subdividing along u = u^ and then v = v^ gives the four subpatches",
           "4.1.8", "ploskev razdelimo v stiri podploskve",
           sp.Symbol(r"\mathbf{b}_{ab}(s,t)=\mathbf{b}(u_a(s),v_b(t))"),
           PairCheck(_subdiv_check("four"), "no general proof attempted", cap=4),
           lambda S: _num_subdiv(S, "four"), IPTS, SEC8, expect=Verdict.PROVED_FIXED,
           note="PROVED_FIXED for m, n <= 4."),
    _claim("tensor/subdivision/smooth", "the two subpatches of a subdivision at u = u^ meet with every "
           "order k <= m: their rows satisfy the C^k conditions (3.61) with Δu_{I-1} = u^, "
           "Δu_I = 1 - u^", "4.1.8", "sta C^n na skupnem robu, torej morajo vse vrstice ... "
           "razreda C^n",
           sp.Eq((1 - uh) ** k * sp.IndexedBase(r"\Delta^{k,0}\mathbf{b}^L")[m - k, j],
                 uh**k * sp.IndexedBase(r"\Delta^{k,0}\mathbf{b}^R")[0, j]),
           PairCheck(_subdiv_smooth_check, "no general proof attempted", cap=5),
           _num_subdiv_smooth, IPTS, SEC8, expect=Verdict.PROVED_FIXED,
           uses=(_id("tensor/subdivision/u"), _id("thm15")),
           note="PROVED_FIXED for m, n <= 5 with u^ a symbol: (1 - u^)^k Δ^k b^L_{m-k,j} = "
                "u^^k Δ^k b^R_{0,j} for all k <= m, j (the conditions of Izrek 15 multiplied by "
                "(u^ (1 - u^))^k). The text says 'C^n' and rows of 'degree n': in the (m, n) "
                "notation the rows in u have degree m, so C^m (every k <= m) is what is checked."),
]


# claims whose argument the kernel cannot check yet: the verdict the kernel gives (an
# earlier prover's proof stays in the record as untrusted evidence)
CLAIMS = awaiting_kernel(CLAIMS, {
    "eq4.8/not-product": (Verdict.NUMERIC_ONLY,
        "a counterexample net computed exactly outside the kernel; it hands the kernel no "
        "statement yet."),
    "tensor/not-projective": (Verdict.NUMERIC_ONLY,
        "a counterexample net computed exactly outside the kernel (rational numbers); it hands "
        "the kernel no statement yet."),
    "eq4.17/coefficients": (Verdict.NUMERIC_ONLY,
        "a determinant is nonzero (the Bernstein-to-monomial matrix); the kernel has no "
        "determinant certificate."),
})
