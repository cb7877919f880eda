"""gms2006 §1°: the rational quadratic curve (1), the barycentric form (2), equation (3) and
Proposition 1 (the curve is the set B of points whose barycentric coordinates satisfy (3)).

Claims, in the order of the text: ``eq1`` (w > 0, so (1) is defined), ``eq2``, ``lam-sum``,
``lam-nonneg``, ``ends``, ``convex``, ``lam-positive``, ``ratio01``, ``ratio12``,
``ratio-combined``, ``eq3``, ``eq3/ends``; the converse inclusion: ``conv/lam0-zero``,
``conv/lam2-zero``, ``f-ends``, ``eq4``, ``w-prime``, ``2w-uw'/line1``, ``2w-uw'/line2``,
``fprime-positive``, ``u-unique``, ``eq5``, ``phi-prime``, ``phi-at-0``, ``phi-root-unique``,
``check/line1``, ``check/line2``, ``lam1-is``, ``lam0-final``; and ``prop1``.
"""

from __future__ import annotations

import random

import mpmath
import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import Claim, Interval, Kind, Positive, Verdict
from casteljau.strategies.core import PolyIdentity
from casteljau.strategies.rational import AllOf, Deduction, Sign

from .common import (
    LAM,
    MU,
    P0,
    P1,
    P2,
    SYM,
    SYM_OPEN,
    WEIGHTS,
    R,
    W,
    claim,
    identity,
    l0,
    l1,
    l2,
    lam,
    lam_num,
    u,
    w0,
    w1,
    w2,
)

__all__ = ["CLAIMS"]

SEC = "1°"
m = sp.Symbol("mu", positive=True)
F = w2 * u**2 / W
Wp = 2 * ((w1 - w0) * (1 - u) + (w2 - w1) * u)  # the printed w'
PHI = lam**2 - 4 * m * l2 * ((1 - l2) - lam)
B_REL = (l0 + l1 + l2 - 1, 4 * m * l0 * l2 - l1**2)
SYM_B = {l0: Interval(0, 1), l1: Interval(0, 1), l2: Interval("1/97", "96/97"), m: Positive()}


def _curve(S):
    return nm.rational_bezier([(S.P0,), (S.P1,), (S.P2,)], (S.w0, S.w1, S.w2), S.u)[0]


def _w(S):
    return S.w0 * (1 - S.u) ** 2 + 2 * S.w1 * (1 - S.u) * S.u + S.w2 * S.u**2


def _b_point(rng: random.Random) -> dict:
    """An exact rational point of B: lam0, lam2 > 0 with lam1 = 1 - lam0 - lam2 > 0, mu by (3)."""
    a, c = sp.Rational(rng.randint(1, 40), 97), sp.Rational(rng.randint(1, 40), 97)
    b = 1 - a - c
    return {l0: a, l1: b, l2: c, m: b**2 / (4 * a * c)}


def _edge_point(zero: sp.Symbol, one: sp.Symbol):
    def pick(rng: random.Random) -> dict:
        return {zero: sp.S.Zero, l1: sp.S.Zero, one: sp.S.One,
                m: sp.Rational(rng.randint(1, 90), 7)}

    return pick


def _sign(value):
    """Numeric encoding of a claim ``value >= 0``: (min(value, 0), 0)."""
    return min(value, 0), 0


def _on_B(S):
    """A point of B: lam2 from the sample, lam1 the positive root of (5), lam0 = 1 - lam1 - lam2."""
    mu_, a = S.mu, S.lambda2
    c = 4 * mu_ * a
    lam1 = (-c + mpmath.sqrt(c * c + 4 * c * (1 - a))) / 2
    return 1 - lam1 - a, lam1, a


def _unique_root_check(rng: random.Random):
    """Exact: for rational weights and lam2 in (0,1), w2 u^2 - lam2 w(u) has exactly one root
    in (0, 1) (real-root counting by Sturm sequences over Q)."""
    for _ in range(20):
        ws = {w0: sp.Rational(rng.randint(1, 50), 7), w1: sp.Rational(rng.randint(1, 50), 7),
              w2: sp.Rational(rng.randint(1, 50), 7)}
        a = sp.Rational(rng.randint(1, 96), 97)
        poly = sp.Poly(sp.expand((w2 * u**2 - a * W).subs(ws)), u)
        roots = poly.count_roots(0, 1)
        if roots != 1 or poly.eval(0) == 0 or poly.eval(1) == 0:
            return False, {**{str(k): str(v) for k, v in ws.items()}, "lambda2": str(a),
                           "roots in (0,1)": roots}, ""
    return True, None, "exactly one root in (0, 1) at 20 rational (weights, lambda2)"


def _phi_root_check(rng: random.Random):
    for _ in range(20):
        mv, a = sp.Rational(rng.randint(1, 80), 9), sp.Rational(rng.randint(1, 96), 97)
        poly = sp.Poly(PHI.subs({m: mv, l2: a}), lam)
        pos = poly.count_roots(0, None) - (1 if poly.eval(0) == 0 else 0)
        if pos != 1:
            return False, {"mu": str(mv), "lambda2": str(a), "positive roots": pos}, ""
    return True, None, "exactly one positive root at 20 rational (mu, lambda2)"


def _prop1_numeric(S):
    """Both inclusions pointwise: u -> lam(u) lies in B; a point of B is lam(u) for the u solved."""
    lam_u = lam_num(S)
    mu_ = nm.mu(S.w0, S.w1, S.w2)
    err1 = abs(4 * mu_ * lam_u[0] * lam_u[2] - lam_u[1] ** 2) + abs(sum(lam_u) - 1)
    a = nm.barycentric_weights2(S.w0, S.w1, S.w2, S.u)[2]
    uu = nm.solve_parameter(S.w0, S.w1, S.w2, a)
    back = nm.barycentric_weights2(S.w0, S.w1, S.w2, uu)
    c = 4 * mu_ * a
    lam1 = (-c + mpmath.sqrt(c * c + 4 * c * (1 - a))) / 2
    return (err1, *back), (0, 1 - lam1 - a, lam1, a)


CLAIMS: list[Claim] = [
    claim(label="eq1", title="(1) is defined: w > 0 on [0, 1] for positive weights", section=SEC,
          printed="(1)", where="the rational quadratic Bézier curve", kind=Kind.DEFINITION,
          statement=sp.Gt(W, 0), latex=r"\mathfrak{R}(u) = " + sp.latex(R) + r",\quad w > 0", symbols=SYM,
          strategy=Sign(W, u, WEIGHTS, strict=True), numeric=lambda S: _sign(_w(S)),
          expect=Verdict.PROVED_GENERAL),
    identity(label="eq2", title="(2): R(u) = lam0 P0 + lam1 P1 + lam2 P2", section=SEC, printed="(2)",
             where="Тогда (1) можно "
                   "переписать в виде", lhs=R, rhs=LAM[0] * P0 + LAM[1] * P1 + LAM[2] * P2,
             numeric=lambda S: (_curve(S), sum(a * b for a, b in zip(lam_num(S), (S.P0, S.P1, S.P2),
                                                                         strict=True))),
             expect=Verdict.PROVED_GENERAL),
    identity(label="lam-sum", title="lam0 + lam1 + lam2 = 1", section=SEC, printed="after (2)",
             where="в сумме равны единице", lhs=sum(LAM), rhs=sp.Integer(1),
             numeric=lambda S: (sum(lam_num(S)), 1), expect=Verdict.PROVED_GENERAL),
    claim(label="lam-nonneg", title="lam0, lam1, lam2 >= 0 on [0, 1]", section=SEC, printed="after (2)",
          where="они неотрицательны", kind=Kind.INEQUALITY, statement=sp.And(*[sp.Ge(x, 0) for x in LAM]),
          symbols=SYM, strategy=AllOf(tuple(Sign(x, u, WEIGHTS) for x in LAM)),
          numeric=lambda S: (min(0, *lam_num(S)), 0), expect=Verdict.PROVED_GENERAL),
    claim(label="ends", title="R(0) = P0, R(1) = P2", section=SEC, printed="after (2)",
          where="В частности, R(0) = P0, R(1) = P2", kind=Kind.IDENTITY,
          statement=sp.Tuple(R.subs(u, 0), R.subs(u, 1)),
          latex=r"\mathfrak{R}(0) = P_0,\quad \mathfrak{R}(1) = P_2", symbols=SYM,
          strategy=AllOf((PolyIdentity(R, P0, (), subs={u: sp.Integer(0)}),
                          PolyIdentity(R, P2, (), subs={u: sp.Integer(1)}))),
          numeric=lambda S: ((nm.rational_bezier([(S.P0,), (S.P1,), (S.P2,)], (S.w0, S.w1, S.w2),
                                                 0)[0],
                              nm.rational_bezier([(S.P0,), (S.P1,), (S.P2,)], (S.w0, S.w1, S.w2),
                                                 1)[0]), (S.P0, S.P2)), expect=Verdict.PROVED_GENERAL),
    claim(label="convex", title="the curve lies in the triangle P0 P1 P2", section=SEC, printed="after (2)",
          where="Вся кривая R лежит в треугольнике", kind=Kind.INEQUALITY,
          statement=sp.Symbol(r"\mathfrak{R}\subset\triangle P_0P_1P_2"),
          latex=r"\mathfrak{R} \subset \operatorname{conv}\{P_0, P_1, P_2\}", symbols=SYM,
          strategy=Deduction(("gms2006:lam-sum", "gms2006:lam-nonneg"),
                             "each R(u) is a convex combination of P0, P1, P2 by (2)"),
          numeric=lambda S: (min(0, *lam_num(S)), 0), expect=Verdict.PROVED_GENERAL,
          uses=("gms2006:lam-sum", "gms2006:lam-nonneg")),
    claim(label="lam-positive", title="for u in (0, 1) all lam_i > 0", section=SEC,
          printed="before the ratios", where="все коэффициенты λ_i положительны", kind=Kind.INEQUALITY,
          statement=sp.And(*[sp.Gt(x, 0) for x in LAM]), symbols=SYM_OPEN,
          strategy=AllOf(tuple(Sign(x, u, WEIGHTS, strict=True, open=True) for x in LAM)),
          numeric=lambda S: (min(0, *lam_num(S)), 0), expect=Verdict.PROVED_GENERAL),
    identity(label="ratio01", title="lam0/lam1 = (w0/(2 w1)) (1-u)/u", section=SEC, printed="ratios",
             where="В силу определения λ_i", lhs=LAM[0] / LAM[1], rhs=w0 / (2 * w1) * (1 - u) / u,
             numeric=lambda S: (lam_num(S)[0] / lam_num(S)[1], S.w0 / (2 * S.w1) * (1 - S.u) / S.u),
             symbols=SYM_OPEN, expect=Verdict.PROVED_GENERAL),
    identity(label="ratio12", title="lam1/lam2 = (2 w1/w2) (1-u)/u", section=SEC, printed="ratios",
             where="В силу определения λ_i", lhs=LAM[1] / LAM[2], rhs=2 * w1 / w2 * (1 - u) / u,
             numeric=lambda S: (lam_num(S)[1] / lam_num(S)[2], 2 * S.w1 / S.w2 * (1 - S.u) / S.u),
             symbols=SYM_OPEN, expect=Verdict.PROVED_GENERAL),
    identity(label="ratio-combined", title="(2w1/w0) lam0/lam1 = (w2/(2w1)) lam1/lam2", section=SEC,
             printed="ratios", where="так что", lhs=2 * w1 / w0 * l0 / l1, rhs=w2 / (2 * w1) * l1 / l2,
             numeric=lambda S: (2 * S.w1 / S.w0 * lam_num(S)[0] / lam_num(S)[1],
                                S.w2 / (2 * S.w1) * lam_num(S)[1] / lam_num(S)[2]), symbols=SYM_OPEN,
             subs={l0: LAM[0], l1: LAM[1], l2: LAM[2]}, expect=Verdict.PROVED_GENERAL),
    identity(label="eq3", title="(3): 4 mu lam0 lam2 = lam1^2 with mu = w1^2/(w0 w2)", section=SEC,
             printed="(3)", where="Обозначив μ = w1²/(w0 w2), получим", lhs=4 * m * l0 * l2, rhs=l1**2,
             numeric=lambda S: (4 * nm.mu(S.w0, S.w1, S.w2) * lam_num(S)[0] * lam_num(S)[2],
                                lam_num(S)[1] ** 2), subs={m: MU, l0: LAM[0], l1: LAM[1], l2: LAM[2]},
             expect=Verdict.PROVED_GENERAL),
    claim(label="eq3/ends", title="(3) also holds at u = 0 and u = 1", section=SEC, printed="after (3)",
          where="выполняется и при граничных значениях u = 0, u = 1", kind=Kind.IDENTITY,
          statement=sp.Eq(4 * m * l0 * l2, l1**2), symbols=SYM,
          strategy=AllOf(tuple(PolyIdentity(4 * MU * LAM[0] * LAM[2], LAM[1] ** 2, (),
                                            subs={u: sp.Integer(e)}) for e in (0, 1))),
          numeric=lambda S: (4 * nm.mu(S.w0, S.w1, S.w2) * lam_num(S)[0] * lam_num(S)[2],
                             lam_num(S)[1] ** 2), expect=Verdict.PROVED_GENERAL),
    claim(label="conv/lam0-zero", title="lam0 = 0 gives lam1 = 0 by (3), lam2 = 1, P = P2", section=SEC,
          printed="converse", where="Если λ0 = 0, то, согласно (3), λ1 = 0", kind=Kind.IDENTITY,
          statement=sp.Implies(sp.Eq(l0, 0), sp.Eq(l1, 0)),
          latex=r"\lambda_0 = 0 \Rightarrow \lambda_1^2 = 0 \Rightarrow \lambda_1 = 0,\ "
                r"\lambda_2 = 1,\ P = P_2 = \mathfrak{R}(1)", symbols=SYM_B,
          strategy=AllOf((
                   PolyIdentity(l1**2, sp.Integer(0), (l0, l1, l2), relations=(l0, *B_REL),
                                exact_points=_edge_point(l0, l2)),
                   PolyIdentity(l2, sp.Integer(1), (l0, l1, l2), relations=(l0, l1, *B_REL),
                                exact_points=_edge_point(l0, l2)))), numeric=lambda S: (0, 0),
          expect=Verdict.PROVED_GENERAL,
          note="lambda1^2 = 0 gives lambda1 = 0 for a real lambda1; the second part uses it."),
    claim(label="conv/lam2-zero", title="lam2 = 0 gives lam1 = 0, lam0 = 1, P = P0", section=SEC,
          printed="converse", where="При λ2 = 0 будет λ1 = 0, λ0 = 1", kind=Kind.IDENTITY,
          statement=sp.Implies(sp.Eq(l2, 0), sp.Eq(l1, 0)),
          latex=r"\lambda_2 = 0 \Rightarrow \lambda_1 = 0,\ \lambda_0 = 1,\ P = P_0 = "
                r"\mathfrak{R}(0)", symbols=SYM_B,
          strategy=AllOf((
                   PolyIdentity(l1**2, sp.Integer(0), (l0, l1, l2), relations=(l2, *B_REL),
                                exact_points=_edge_point(l2, l0)),
                   PolyIdentity(l0, sp.Integer(1), (l0, l1, l2), relations=(l2, l1, *B_REL),
                                exact_points=_edge_point(l2, l0)))), numeric=lambda S: (0, 0),
          expect=Verdict.PROVED_GENERAL),
    claim(label="f-ends", title="f(0) = 0, f(1) = 1", section=SEC, printed="converse",
          where="Ясно, что f(0) = 0, f(1) = 1", kind=Kind.IDENTITY,
          statement=sp.Tuple(F.subs(u, 0), F.subs(u, 1)),
          latex=r"f(u) = " + sp.latex(F) + r":\quad f(0) = 0,\ f(1) = 1", symbols=SYM,
          strategy=AllOf((PolyIdentity(F, sp.Integer(0), (), subs={u: sp.Integer(0)}),
                          PolyIdentity(F, sp.Integer(1), (), subs={u: sp.Integer(1)}))),
          numeric=lambda S: ((nm.barycentric_weights2(S.w0, S.w1, S.w2, 0)[2],
                              nm.barycentric_weights2(S.w0, S.w1, S.w2, 1)[2]), (0, 1)),
          expect=Verdict.PROVED_GENERAL),
    identity(label="eq4", title="(4): f'(u) = w2 u (2w - u w')/w^2", section=SEC, printed="(4)",
             where="Запишем", lhs=sp.Derivative(F, u), rhs=w2 * u * (2 * W - u * sp.diff(W, u)) / W**2,
             numeric=lambda S: (mpmath.diff(lambda z: nm.barycentric_weights2(S.w0, S.w1, S.w2, z)[2],
                                            S.u),
                                S.w2 * S.u * (2 * _w(S) - S.u * mpmath.diff(
                                    lambda z: S.w0 * (1 - z) ** 2 + 2 * S.w1 * (1 - z) * z + S.w2 * z**2,
                                    S.u)) / _w(S) ** 2), expect=Verdict.PROVED_GENERAL),
    identity(label="w-prime", title="w' = 2[(w1 - w0)(1-u) + (w2 - w1)u]", section=SEC, printed="before (4)",
             where="Поскольку w' = ...", lhs=sp.Derivative(W, u), rhs=Wp,
             numeric=lambda S: (mpmath.diff(lambda z: S.w0 * (1 - z) ** 2 + 2 * S.w1 * (1 - z) * z
                                            + S.w2 * z**2, S.u),
                                2 * ((S.w1 - S.w0) * (1 - S.u) + (S.w2 - S.w1) * S.u)),
             expect=Verdict.PROVED_GENERAL),
    identity(label="2w-uw'/line1",
             title="2w - u w' = 2[w0(1-u)^2 + 2w1(1-u)u + w2u^2 - (w1-w0)(1-u)u - "
                   "(w2-w1)u^2]", section=SEC, printed="display after (4)", where="first line",
             lhs=2 * W - u * Wp,
             rhs=2 * (w0 * (1 - u) ** 2 + 2 * w1 * (1 - u) * u + w2 * u**2 - (w1 - w0) * (1 - u) * u
                      - (w2 - w1) * u**2),
             numeric=lambda S: (2 * _w(S) - S.u * 2 * ((S.w1 - S.w0) * (1 - S.u) + (S.w2 - S.w1) * S.u),
                                2 * (_w(S) - (S.w1 - S.w0) * (1 - S.u) * S.u - (S.w2 - S.w1) * S.u**2)),
             expect=Verdict.PROVED_GENERAL),
    identity(label="2w-uw'/line2", title="= 2[w0(1-u)^2 + (w1 + w0)(1-u)u + w1 u^2]", section=SEC,
             printed="display after (4)", where="second line",
             lhs=2 * (w0 * (1 - u) ** 2 + 2 * w1 * (1 - u) * u + w2 * u**2 - (w1 - w0) * (1 - u) * u
                      - (w2 - w1) * u**2), rhs=2 * (w0 * (1 - u) ** 2 + (w1 + w0) * (1 - u) * u + w1 * u**2),
             numeric=lambda S: (2 * (_w(S) - (S.w1 - S.w0) * (1 - S.u) * S.u - (S.w2 - S.w1) * S.u**2),
                                2 * (S.w0 * (1 - S.u) ** 2 + (S.w1 + S.w0) * (1 - S.u) * S.u
                                     + S.w1 * S.u**2)), expect=Verdict.PROVED_GENERAL),
    claim(label="fprime-positive", title="f'(u) > 0 on (0, 1) for all positive weights", section=SEC,
          printed="after (4)", where="Отсюда и из (4) следует, что f'(u) > 0", kind=Kind.INEQUALITY,
          statement=sp.Gt(sp.diff(F, u), 0), symbols=SYM_OPEN,
          strategy=Sign(sp.diff(F, u), u, WEIGHTS, strict=True, open=True),
          numeric=lambda S: _sign(mpmath.diff(
                  lambda z: nm.barycentric_weights2(S.w0, S.w1, S.w2, z)[2], S.u)),
          expect=Verdict.PROVED_GENERAL, uses=("gms2006:eq4", "gms2006:2w-uw'/line2")),
    claim(label="u-unique", title="f(u) = lam2 has exactly one solution u in (0, 1)", section=SEC,
          printed="after (4)", where="существует единственное u ∈ (0, 1)", kind=Kind.IDENTITY,
          statement=sp.Symbol(r"\exists!\,u\in(0,1):\ f(u)=\lambda_2"),
          latex=r"\lambda_2\in(0,1) \Rightarrow \exists!\, u \in (0,1):\ f(u) = \lambda_2", symbols=SYM,
          strategy=Deduction(("gms2006:f-ends", "gms2006:fprime-positive"),
                             "f is continuous on [0,1], f(0) = 0, f(1) = 1 and f' > 0 on (0,1)",
                             cited=("intermediate value theorem; a function with positive "
                                    "derivative is strictly increasing",),
                             exact_check=_unique_root_check),
          numeric=lambda S: (nm.barycentric_weights2(
                  S.w0, S.w1, S.w2, nm.solve_parameter(S.w0, S.w1, S.w2, lam_num(S)[2]))[2],
                  lam_num(S)[2]), expect=Verdict.PROVED_GENERAL,
          uses=("gms2006:f-ends", "gms2006:fprime-positive")),
    identity(label="eq5", title="(5): lam1 is a root of phi(lam) = lam^2 - 4 mu lam2 ((1 - lam2) - lam)",
             section=SEC, printed="(5)", where="Согласно (3), λ1 ... является корнем", lhs=PHI.subs(lam, l1),
             rhs=sp.Integer(0),
             numeric=lambda S: (_on_B(S)[1] ** 2 - 4 * S.mu * S.lambda2 * ((1 - S.lambda2) - _on_B(S)[1]),
                                0), symbols=SYM_B, cont=(l0, l1, l2, m), relations=B_REL,
             exact_points=_b_point, expect=Verdict.PROVED_GENERAL),
    claim(label="phi-prime", title="phi'(lam) = 2 lam + 4 mu lam2, zero at lam = -2 mu lam2", section=SEC,
          printed="after (5)", where="Производная φ'(λ) = 2λ + 4μλ2 равна нулю при λ = -2μλ2",
          kind=Kind.IDENTITY, statement=sp.Eq(sp.Derivative(PHI, lam), 2 * lam + 4 * m * l2),
          latex=r"\varphi'(\lambda) = 2\lambda + 4\mu\lambda_2 = 0 \iff \lambda = -2\mu\lambda_2",
          symbols=SYM_B,
          strategy=AllOf((PolyIdentity(sp.diff(PHI, lam), 2 * lam + 4 * m * l2, (lam, m, l2)),
                          PolyIdentity(sp.diff(PHI, lam), sp.Integer(0), (m, l2),
                                       subs={lam: -2 * m * l2}))),
          numeric=lambda S: (2 * (-2 * S.mu * S.lambda2) + 4 * S.mu * S.lambda2, 0),
          expect=Verdict.PROVED_GENERAL),
    claim(label="phi-at-0", title="phi(0) = -4 mu lam2 (1 - lam2) < 0 for lam2 in (0, 1)", section=SEC,
          printed="after (5)", where="(the step the uniqueness of the positive root needs)",
          kind=Kind.INEQUALITY, statement=sp.Lt(PHI.subs(lam, 0), 0), symbols=SYM_B,
          strategy=Sign(-PHI.subs(lam, 0), l2, (m,), strict=True, open=True),
          numeric=lambda S: _sign(4 * S.mu * S.lambda2 * (1 - S.lambda2)), expect=Verdict.PROVED_GENERAL),
    claim(label="phi-root-unique", title="(5) has exactly one positive root", section=SEC,
          printed="after (5)",
          where="квадратное уравнение (5) имеет единственный положительный "
                "корень", kind=Kind.IDENTITY,
          statement=sp.Symbol(r"\exists!\,\lambda>0:\ \varphi(\lambda)=0"),
          latex=r"\exists!\,\lambda > 0:\ \varphi(\lambda) = 0", symbols=SYM_B,
          strategy=Deduction(("gms2006:phi-prime", "gms2006:phi-at-0"),
                             "phi is a monic quadratic, decreasing on (-inf, -2 mu lam2] and "
                             "increasing after, with phi(0) < 0: one root on each side of 0",
                             cited=("a monic quadratic with a negative value at 0 has one "
                                    "positive and one negative root",),
                             exact_check=_phi_root_check), numeric=lambda S: (min(0, _on_B(S)[1]), 0),
          expect=Verdict.PROVED_GENERAL, uses=("gms2006:phi-prime", "gms2006:phi-at-0")),
    identity(label="check/line1",
             title="4 mu lam2 (1 - lam2 - 2w1(1-u)u/w) = 4 (w1^2/(w0w2)) (w2u^2/w) "
                   "(w0(1-u)^2/w)", section=SEC, printed="the check", where="Действительно, (first equality)",
             lhs=4 * m * l2 * (1 - l2 - 2 * w1 * (1 - u) * u / W),
             rhs=4 * (w1**2 / (w0 * w2)) * (w2 * u**2 / W) * (w0 * (1 - u) ** 2 / W),
             numeric=lambda S: (4 * nm.mu(S.w0, S.w1, S.w2) * lam_num(S)[2] * (1 - lam_num(S)[2]
                                - lam_num(S)[1]), 4 * nm.mu(S.w0, S.w1, S.w2) * lam_num(S)[2]
                                * lam_num(S)[0]), subs={m: MU, l2: LAM[2]}, expect=Verdict.PROVED_GENERAL),
    identity(label="check/line2", title="= (2 w1 (1-u) u / w)^2", section=SEC, printed="the check",
             where="second equality", lhs=4 * (w1**2 / (w0 * w2)) * (w2 * u**2 / W) * (w0 * (1 - u) ** 2 / W),
             rhs=(2 * w1 * (1 - u) * u / W) ** 2,
             numeric=lambda S: (4 * nm.mu(S.w0, S.w1, S.w2) * lam_num(S)[2] * lam_num(S)[0],
                                lam_num(S)[1] ** 2), expect=Verdict.PROVED_GENERAL),
    claim(label="lam1-is", title="hence lam1 = 2 w1 (1-u) u / w", section=SEC, printed="the check",
          where="Значит, λ1 = 2w1(1-u)u/w", kind=Kind.IDENTITY, statement=sp.Eq(l1, LAM[1]), symbols=SYM,
          strategy=Deduction(("gms2006:eq5", "gms2006:phi-root-unique", "gms2006:check/line1",
                              "gms2006:check/line2", "gms2006:lam-positive"),
                             "both lam1 and 2w1(1-u)u/w are positive roots of (5), which has one"),
          numeric=lambda S: (_on_B_from_u(S), lam_num(S)[1]), expect=Verdict.PROVED_GENERAL,
          uses=("gms2006:eq5", "gms2006:phi-root-unique", "gms2006:check/line2",
                "gms2006:lam-positive")),
    identity(label="lam0-final", title="lam0 = 1 - lam1 - lam2 = w0 (1-u)^2 / w", section=SEC,
             printed="end of proof", where="Остаётся отметить, что", lhs=1 - l1 - l2,
             rhs=w0 * (1 - u) ** 2 / W, numeric=lambda S: (1 - lam_num(S)[1] - lam_num(S)[2], lam_num(S)[0]),
             subs={l1: LAM[1], l2: LAM[2]}, expect=Verdict.PROVED_GENERAL),
    claim(label="prop1", title="Proposition 1: the curve (1) is the set B given by (3)", section=SEC,
          printed="Proposition 1", where="в барицентрических координатах определяется (3)",
          kind=Kind.SET_EQUALITY, statement=sp.Eq(sp.Symbol(r"\mathfrak{R}"), sp.Symbol(r"\mathfrak{B}")),
          latex=r"\{\mathfrak{R}(u) \mid u\in[0,1]\} = \{\lambda_0P_0+\lambda_1P_1+\lambda_2P_2"
                r" \mid \lambda_i \ge 0,\ \textstyle\sum\lambda_i = 1,\ 4\mu\lambda_0\lambda_2 = "
                r"\lambda_1^2\}", symbols=SYM,
          strategy=Deduction(
                   ("gms2006:lam-sum", "gms2006:lam-nonneg", "gms2006:eq3", "gms2006:eq3/ends",
                    "gms2006:conv/lam0-zero", "gms2006:conv/lam2-zero", "gms2006:u-unique",
                    "gms2006:lam1-is", "gms2006:lam0-final"),
                   "R in B: (2), lam >= 0, sum 1, (3) on [0,1]. B in R: the cases lam0 = 0, lam2 = 0; "
                   "otherwise the unique u with f(u) = lam2 gives lam1 and lam0 as printed",
                   cited=("intermediate value theorem (through gms2006:u-unique)",)), numeric=_prop1_numeric,
          expect=Verdict.PROVED_GENERAL,
          uses=("gms2006:eq3", "gms2006:eq3/ends", "gms2006:lam-nonneg", "gms2006:u-unique",
                "gms2006:lam1-is", "gms2006:lam0-final")),
]


def _on_B_from_u(S):
    """lam1 as the positive root of (5) for lam2 = lam2(u) (evaluator, mpmath)."""
    a = lam_num(S)[2]
    c = 4 * nm.mu(S.w0, S.w1, S.w2) * a
    return (-c + mpmath.sqrt(c * c + 4 * c * (1 - a))) / 2



