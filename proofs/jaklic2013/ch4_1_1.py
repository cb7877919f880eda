"""jaklic2013 §4.1.1: bilinear interpolation."""

from __future__ import annotations

import mpmath
import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import (
    Claim,
    Interval,
    Kind,
    Points,
    Real,
    Verdict,
)
from casteljau.numeric import tensor as nt
from casteljau.strategies.core import Definition, PolyIdentity
from casteljau.strategies.rational import AllOf
from casteljau.symbolic.functions import bern

from .ch4_common import UV, _lin, _rnet, _sum2, _vec
from .common import b, claim, i, j, n, u, v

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
    claim(label="eq4.1", title="(4.1) the bilinear interpolant x(u,v) = sum_{i,j=0}^1 b_ij B_i^1(u) B_j^1(v)",
          section=SEC1, printed="(4.1)", where="hiperbolicni paraboloid skozi b_ij", kind=Kind.DEFINITION,
          statement=sp.Eq(sp.Symbol(r"\mathbf{x}(u,v)"), sp.Sum(b[i, j] * bern(i, 1, u) * bern(j, 1, v),
                                                                (i, 0, 1), (j, 0, 1))),
          symbols={b: Points(3), **UV},
          strategy=Definition(sp.Sum(b[i, j] * bern(i, 1, u) * bern(j, 1, v), (i, 0, 1), (j, 0, 1)),
                              (u, v), b, params=(n,), net=lambda _: {(0, 0), (0, 1), (1, 0), (1, 1)}),
          numeric=lambda S: (_bil(S, S.u, S.v), _bil_ref(S, S.u, S.v)), expect=Verdict.PROVED_FIXED,
          note="A definition: its weights B_i^1(u) B_j^1(v) sum to 1 exactly (an affine "
               "combination); the numeric check compares numeric.tensor.bilinear with the "
               "Bernstein sum."),
    claim(label="eq4.2", title="(4.2) matrix form [1-u, u] [b_ij] [1-v, v]^T equals (4.1)", section=SEC1,
          printed="(4.2)", where="v matricni obliki", statement=sp.Eq(X41, X42), symbols=BIL_SYMS,
          strategy=PolyIdentity(X41.replace(
                   lambda e: isinstance(e, bern), lambda e: e.unfold()), X42, (u, v)),
          numeric=lambda S: (_bil(S, S.u, S.v), _bil_ref(S, S.u, S.v)), expect=Verdict.PROVED_GENERAL,
          note="Scalar symbols b_{i j} stand for every coordinate (the identity is linear in "
               "the points); no indices, so the exact expansion proves it for all values."),
    claim(label="eq4.1/paraboloid",
          title="(4.1) in the affine frame (b_00; b_10 - b_00, b_01 - b_00, d), "
                "d = b_00 - b_01 - b_10 + b_11, has coordinates (u, v, uv) (the paraboloid z = xy), "
                "and the frame is a basis iff the four points are not coplanar", section=SEC1,
          printed="(4.1)", where="imenujemo hiperbolicni paraboloid skozi podane tocke",
          statement=sp.And(sp.Eq(X41_U, X41_FRAME), sp.Eq(DET_FRAME, DET_PLANE)),
          symbols={b: Points(3), **UV},
          strategy=AllOf((PolyIdentity(X41_U, X41_FRAME, (u, v)),
                          PolyIdentity(DET_FRAME, DET_PLANE, PQ_SYMS))), numeric=_num_paraboloid,
          expect=Verdict.PROVED_GENERAL,
          note="det(b_10 - b_00, b_01 - b_00, d) = det(b_10 - b_00, b_01 - b_00, b_11 - b_00): for "
               "non-coplanar points the surface is the hyperbolic paraboloid z = xy in that "
               "frame. The text only asks for distinct points; for distinct coplanar points "
               "(e.g. a planar square) the surface is a piece of a plane, a degenerate case of "
               "the name."),
    claim(label="eq4.1/corners", title="the bilinear interpolant interpolates b_00, b_01, b_10, b_11",
          section=SEC1, printed="(4.1)", where="ter interpolira podane tocke",
          statement=sp.And(*[sp.Eq(X41_U.subs({u: a, v: q}), BPTS[a][q]) for a in (0, 1) for q in (0, 1)]),
          symbols={b: Points(3)},
          strategy=AllOf(tuple(PolyIdentity(X41_U, BPTS[a][q], (u, v), subs={u: a, v: q})
                               for a in (0, 1) for q in (0, 1))),
          numeric=lambda S: (tuple(x for a in (0, 1) for q in (0, 1) for x in _bil(S, a, q)),
                             tuple(x for a in (0, 1) for q in (0, 1) for x in _bil_point(S, a, q))),
          expect=Verdict.PROVED_GENERAL),
    claim(label="eq4.1/bilinear", title="x(u,v) is linear in u and in v: d^2x/du^2 = d^2x/dv^2 = 0",
          section=SEC1, printed="(4.1)", where="linearna v u in v",
          statement=sp.And(sp.Eq(sp.Derivative(X41_U, (u, 2)), 0),
                           sp.Eq(sp.Derivative(X41_U, (v, 2)), 0)), symbols={b: Points(3), **UV},
          strategy=AllOf((PolyIdentity(sp.Derivative(X41_U, (u, 2)), sp.S.Zero, (u, v)),
                          PolyIdentity(sp.Derivative(X41_U, (v, 2)), sp.S.Zero, (u, v)))),
          numeric=lambda S: ((mpmath.diff(lambda x: _bil(S, x, S.v)[0], S.u, 2),
                              mpmath.diff(lambda y: _bil(S, S.u, y)[0], S.v, 2)),
                             (mpmath.mpf(0), mpmath.mpf(0))), expect=Verdict.PROVED_GENERAL),
    claim(label="eq4.1/isolines",
          title="every isoparametric curve of the hyperbolic paraboloid is a straight "
                "segment: x(u0, v) = (1-v) x(u0, 0) + v x(u0, 1), and the same in u", section=SEC1,
          printed="Slika 4.1", where="Vse izoparametricne krivulje ... so ravne crte",
          statement=sp.And(sp.Eq(X41_U, (1 - v) * X41_U.subs(v, 0) + v * X41_U.subs(v, 1)),
                           sp.Eq(X41_U, (1 - u) * X41_U.subs(u, 0) + u * X41_U.subs(u, 1))),
          symbols={b: Points(3), **UV},
          strategy=AllOf((PolyIdentity(X41_U, (1 - v) * X41_U.subs(v, 0) + v * X41_U.subs(v, 1), (u, v)),
                          PolyIdentity(X41_U, (1 - u) * X41_U.subs(u, 0) + u * X41_U.subs(u, 1),
                                       (u, v)))),
          numeric=lambda S: (_bil(S, S.u, S.v) + _bil(S, S.u, S.v),
                             _lin((1 - S.v, _bil(S, S.u, 0)), (S.v, _bil(S, S.u, 1)))
                             + _lin((1 - S.u, _bil(S, 0, S.v)), (S.u, _bil(S, 1, S.v)))),
          expect=Verdict.PROVED_GENERAL),
    claim(label="eq4.3",
          title="(4.3) two-stage evaluation: b^{0,1}_{0,0}, b^{0,1}_{1,0} in v, then "
                "(1-u) b^{0,1}_{0,0} + u b^{0,1}_{1,0} = x(u,v)", section=SEC1, printed="(4.3)",
          where="dvo-stopenjski proces (najprej v = konst)",
          statement=sp.Eq((1 - u) * B03_V0 + u * B03_V1, X41_U), symbols={b: Points(3), **UV},
          strategy=PolyIdentity((1 - u) * B03_V0 + u * B03_V1, X41_U, (u, v)),
          numeric=lambda S: (nt.two_stage(_rnet(S, 1, 1), S.u, S.v, "v"), _bil_ref(S, S.u, S.v)),
          expect=Verdict.PROVED_GENERAL),
    claim(label="eq4.3/u-first", title="(4.3) in the other order: first u = const, then v", section=SEC1,
          printed="(4.3)", where="Do istega rezultata pridemo tudi z uporabo postopka v drugi smeri",
          statement=sp.Eq((1 - v) * B03_U0 + v * B03_U1, X41_U), symbols={b: Points(3), **UV},
          strategy=PolyIdentity((1 - v) * B03_U0 + v * B03_U1, X41_U, (u, v)),
          numeric=lambda S: (nt.two_stage(_rnet(S, 1, 1), S.u, S.v, "u"), _bil_ref(S, S.u, S.v)),
          expect=Verdict.PROVED_GENERAL),
    claim(label="eq4.3/biaffine",
          title="bilinear interpolation is biaffine: affine in u for fixed v and in v "
                "for fixed u", section=SEC1, printed="4.1.1",
          where="se za bilinearno interpolacijo uporablja tudi izraz biafina "
                "preslikava",
          statement=sp.And(sp.Eq(X41_U.subs(u, (1 - LAM) * U1 + LAM * U2),
                                 (1 - LAM) * X41_U.subs(u, U1) + LAM * X41_U.subs(u, U2)),
                           sp.Eq(X41_U.subs(v, (1 - LAM) * U1 + LAM * U2),
                                 (1 - LAM) * X41_U.subs(v, U1) + LAM * X41_U.subs(v, U2))),
          symbols={b: Points(3), v: Interval(0, 1), LAM: Real(), U1: Real(), U2: Real()},
          strategy=AllOf((PolyIdentity(X41_U.subs(u, (1 - LAM) * U1 + LAM * U2),
                                       (1 - LAM) * X41_U.subs(u, U1) + LAM * X41_U.subs(u, U2),
                                       (v, LAM, U1, U2)),
                          PolyIdentity(X41_U.subs(v, (1 - LAM) * U1 + LAM * U2),
                                       (1 - LAM) * X41_U.subs(v, U1) + LAM * X41_U.subs(v, U2),
                                       (u, LAM, U1, U2)))),
          numeric=lambda S: (_bil(S, (1 - S.lam) * S.u1 + S.lam * S.u2, S.v),
                             _lin((1 - S.lam, _bil(S, S.u1, S.v)), (S.lam, _bil(S, S.u2, S.v)))),
          expect=Verdict.PROVED_GENERAL),
]
