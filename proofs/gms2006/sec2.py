"""gms2006 §2°: the quarter circle P0(r, 0), P1(r, r), P2(0, r).

Claims: ``qc/system`` (the barycentric coordinates of (r cos a, r sin a) and their solution),
``qc/nonneg`` (nonnegative on [0, pi/2]), ``qc/chain1``..``qc/chain3`` (lam1^2 = 2(1 - sin a -
cos a + sin a cos a) = 2(1 - sin a)(1 - cos a) = 2 lam0 lam2), ``qc/mu`` (mu = 1/2 and the weights
w0 = w2 = 1, w1 = sqrt(2)/2), ``qc/circle`` (the curve lies on x^2 + y^2 = r^2, exactly),
``qc/arc`` (the curve is the quarter circle) and ``qc/lift`` (the central projection of the
polynomial Bézier curve with control points (w_i x_i, w_i y_i, w_i)).

sin a and cos a are symbols ``S``, ``Cs`` with the relation S^2 + Cs^2 = 1; signs on [0, pi/2]
use the half-angle substitution tau = tan(a/2) in [0, 1] (a bijection of the arc).
"""

from __future__ import annotations

import mpmath
import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import Claim, Interval, Kind, Positive, Real, Verdict
from casteljau.strategies.core import PolyIdentity
from casteljau.strategies.rational import AllOf, Deduction, LinearSolve, Sign

from .common import MU, P0, P1, P2, W, claim, identity, l0, l1, l2, u, w0, w1, w2

__all__ = ["CLAIMS"]

SEC = "2°"
r = sp.Symbol("r", positive=True)
Sn, Cs = sp.symbols("S C", real=True)  # sin(alpha), cos(alpha)
tau = sp.Symbol("tau", real=True)
HALF = {Sn: 2 * tau / (1 + tau**2), Cs: (1 - tau**2) / (1 + tau**2)}
SOL = {l0: 1 - Sn, l2: 1 - Cs, l1: Sn + Cs - 1}
PYTH = (Sn**2 + Cs**2 - 1,)
SYM_A = {Sn: Interval(0, 1), Cs: Interval(0, 1), r: Positive(), tau: Interval(0, 1)}
CIRCLE_W = {w0: sp.Integer(1), w2: sp.Integer(1), w1: sp.sqrt(2) / 2}
XQ = (w0 * (1 - u) ** 2 * r + 2 * w1 * (1 - u) * u * r) / W  # x of (1) for this triangle
YQ = (2 * w1 * (1 - u) * u * r + w2 * u**2 * r) / W


def _ang(S):
    """(sin a, cos a) of a sampled angle a in [0, pi/2] (from tau = tan(a/2))."""
    a = 2 * mpmath.atan(S.tau)
    return mpmath.sin(a), mpmath.cos(a)


def _circle_pt(S):
    q = [(S.r, 0), (S.r, S.r), (0, S.r)]
    return nm.rational_bezier(q, (1, mpmath.sqrt(2) / 2, 1), S.u)


SYM_CIRCLE = {u: Interval(0, 1), r: Positive()}

CLAIMS: list[Claim] = [
    claim(label="qc/system",
          title="barycentric coordinates of (r cos a, r sin a): the three "
                "equations and their solution", section=SEC, printed="system",
          where="Имеем P = λ0(r,0) + "
                "λ1(r,r) + λ2(0,r), так что ... Отсюда", kind=Kind.IDENTITY,
          statement=sp.And(sp.Eq(l0 + l1, Cs), sp.Eq(l1 + l2, Sn),
                           sp.Eq(l0 + l1 + l2, 1)),
          latex=r"\lambda_0+\lambda_1=\cos\alpha,\ \lambda_1+\lambda_2=\sin\alpha,\ "
                r"\sum\lambda_i=1 \iff \lambda_0=1-\sin\alpha,\ \lambda_2=1-\cos\alpha,\ "
                r"\lambda_1=\sin\alpha+\cos\alpha-1", symbols=SYM_A,
          strategy=LinearSolve((r * l0 + r * l1 - r * Cs, r * l1 + r * l2 - r * Sn,
                                l0 + l1 + l2 - 1), (l0, l1, l2), SOL, nonzero=(r,)),
          numeric=lambda S: (tuple(mpmath.lu_solve(mpmath.matrix([[1, 1, 0], [0, 1, 1], [1, 1, 1]]),
                                                   mpmath.matrix([_ang(S)[1], _ang(S)[0], 1]))),
                             (1 - _ang(S)[0], _ang(S)[0] + _ang(S)[1] - 1, 1 - _ang(S)[1])),
          expect=Verdict.PROVED_GENERAL),
    claim(label="qc/nonneg", title="the three coordinates are >= 0 on [0, pi/2]", section=SEC,
          printed="system", where="причём все λ_i неотрицательны", kind=Kind.INEQUALITY,
          statement=sp.And(*[sp.Ge(v, 0) for v in SOL.values()]), symbols=SYM_A,
          strategy=AllOf(tuple(Sign(v, tau, (), subs=HALF) for v in SOL.values())),
          numeric=lambda S: (min(0, 1 - _ang(S)[0], 1 - _ang(S)[1], sum(_ang(S)) - 1), 0),
          expect=Verdict.PROVED_GENERAL),
    identity(label="qc/chain1", title="lam1^2 = 2(1 - sin a - cos a + sin a cos a)", section=SEC,
             printed="chain", where="Далее λ1² = 2(1 - sin α - cos α + sin α cos α)", lhs=(Sn + Cs - 1) ** 2,
             rhs=2 * (1 - Sn - Cs + Sn * Cs),
             numeric=lambda S: ((sum(_ang(S)) - 1) ** 2,
                                2 * (1 - _ang(S)[0] - _ang(S)[1] + _ang(S)[0] * _ang(S)[1])), symbols=SYM_A,
             cont=(Sn, Cs), relations=PYTH, exact_points=lambda rng: _pyth_point(rng),
             expect=Verdict.PROVED_GENERAL),
    identity(label="qc/chain2", title="= 2(1 - sin a)(1 - cos a)", section=SEC, printed="chain",
             where="= 2(1 - sin α)(1 - cos α)", lhs=2 * (1 - Sn - Cs + Sn * Cs), rhs=2 * (1 - Sn) * (1 - Cs),
             numeric=lambda S: (2 * (1 - _ang(S)[0] - _ang(S)[1] + _ang(S)[0] * _ang(S)[1]),
                                2 * (1 - _ang(S)[0]) * (1 - _ang(S)[1])), symbols=SYM_A, cont=(Sn, Cs),
             expect=Verdict.PROVED_GENERAL),
    identity(label="qc/chain3", title="= 2 lam0 lam2", section=SEC, printed="chain", where="= 2λ0λ2",
             lhs=2 * (1 - Sn) * (1 - Cs), rhs=2 * l0 * l2,
             numeric=lambda S: (2 * (1 - _ang(S)[0]) * (1 - _ang(S)[1]),
                                2 * (1 - _ang(S)[0]) * (1 - _ang(S)[1])), symbols=SYM_A, cont=(Sn, Cs),
             subs=SOL, expect=Verdict.PROVED_GENERAL),
    claim(label="qc/mu", title="so mu = 1/2, and w0 = w2 = 1, w1 = sqrt(2)/2 give it", section=SEC,
          printed="conclusion", where="с параметром μ = 1/2 ... w0 = w2 = 1, w1 = √2/2", kind=Kind.IDENTITY,
          statement=sp.Eq(MU.subs(CIRCLE_W), sp.Rational(1, 2)),
          latex=r"\lambda_1^2 = 2\lambda_0\lambda_2 = 4\cdot\tfrac12\,\lambda_0\lambda_2,\quad "
                r"\mu = \frac{w_1^2}{w_0w_2}\Big|_{w_0=w_2=1,\ w_1=\sqrt2/2} = \frac12", symbols={},
          strategy=AllOf((PolyIdentity(2 * l0 * l2, 4 * sp.Rational(1, 2) * l0 * l2,
                                        (l0, l2)),
                           PolyIdentity(MU.subs(CIRCLE_W), sp.Rational(1, 2), ()))),
          numeric=lambda S: (nm.mu(1, mpmath.sqrt(2) / 2, 1), mpmath.mpf(1) / 2),
          expect=Verdict.PROVED_GENERAL),
    identity(label="qc/circle",
             title="with w0 = w2 = 1, w1 = sqrt(2)/2 every curve point satisfies "
                   "x^2 + y^2 = r^2", section=SEC, printed="conclusion",
             where="получим кривую, совпадающую с C", lhs=XQ**2 + YQ**2, rhs=r**2,
             numeric=lambda S: (_circle_pt(S)[0] ** 2 + _circle_pt(S)[1] ** 2, S.r**2), symbols=SYM_CIRCLE,
             cont=(u, r), subs=CIRCLE_W, expect=Verdict.PROVED_GENERAL),
    claim(label="qc/arc", title="the curve is exactly the quarter circle C", section=SEC,
          printed="conclusion", where="Значит, кривая C ... совпадающую с C", kind=Kind.SET_EQUALITY,
          statement=sp.Eq(sp.Symbol(r"\mathfrak{R}"), sp.Symbol("C")),
          latex=r"\{\mathfrak{R}(u)\mid u\in[0,1]\} = \mathcal{C}", symbols=SYM_CIRCLE,
          strategy=Deduction(("gms2006:qc/circle", "gms2006:lam-nonneg", "gms2006:qc/system",
                              "gms2006:qc/nonneg", "gms2006:qc/chain1", "gms2006:qc/chain2",
                              "gms2006:qc/chain3", "gms2006:qc/mu", "gms2006:prop1"),
                             "curve in C: on the circle (qc/circle) and in the triangle (x, y >= 0)"
                             "; C in curve: every arc point satisfies (3) with mu = 1/2 and "
                             "nonnegative coordinates, so it is on the curve by Proposition 1"),
          numeric=lambda S: (_circle_pt(S)[0] ** 2 + _circle_pt(S)[1] ** 2, S.r**2),
          expect=Verdict.PROVED_GENERAL, uses=("gms2006:qc/circle", "gms2006:lam-nonneg", "gms2006:prop1")),
    claim(label="qc/lift",
          title="R(u) is the central projection of the Bézier curve with "
                "control points (w_i x_i, w_i y_i, w_i)", section=SEC, printed="homogeneous lift",
          where="строится с помощью обычной "
                "кривой Безье в R^3", kind=Kind.IDENTITY,
          statement=sp.Eq(
                    (w0 * (1 - u) ** 2 * P0 + 2 * w1 * (1 - u) * u * P1
                     + w2 * u**2 * P2) / W, sp.Symbol(r"X(u)/Z(u)")),
          latex=r"\mathfrak{R}(u) = \frac{\sum_i b_i^2(u)\,w_iP_i}{\sum_i b_i^2(u)\,w_i},\quad "
                r"\widehat P_i = (w_ix_i, w_iy_i, w_i)",
          symbols={u: Interval(0, 1), w0: Positive(), w1: Positive(), w2: Positive(),
                   P0: Real(), P2: Real(), P1: Real()},
          strategy=PolyIdentity(
                   sum(sp.binomial(2, i) * (1 - u) ** (2 - i) * u**i * wi * Pi
                       for i, (wi, Pi) in enumerate(((w0, P0), (w1, P1),
                                                      (w2, P2))))
                   / sum(sp.binomial(2, i) * (1 - u) ** (2 - i) * u**i * wi
                         for i, wi in enumerate((w0, w1, w2))),
                   (w0 * (1 - u) ** 2 * P0 + 2 * w1 * (1 - u) * u * P1
                    + w2 * u**2 * P2) / W, (u,)),
          numeric=lambda S: (nm.project(_lift_eval(S))[0],
                             nm.rational_bezier([(S.P0,), (S.P1,), (S.P2,)], (S.w0, S.w1, S.w2),
                                                S.u)[0]), expect=Verdict.PROVED_GENERAL),
]


def _lift_eval(S):
    """The polynomial quadratic Bézier curve of the lifted points, by Bernstein sums."""
    pts = nm.homogeneous_lift([(S.P0,), (S.P1,), (S.P2,)], (S.w0, S.w1, S.w2))
    return tuple(sum(nm.bernstein(i, 2, S.u) * pts[i][c] for i in range(3)) for c in range(2))


def _pyth_point(rng):
    """An exact rational point of S^2 + C^2 = 1 in the first quadrant (half-angle)."""
    tt = sp.Rational(rng.randint(0, 96), 96)
    return {Sn: HALF[Sn].subs(tau, tt), Cs: HALF[Cs].subs(tau, tt)}

