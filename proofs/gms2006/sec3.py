"""gms2006 §3°: Proposition 2, the standard form (6) with w~1 = sqrt(mu).

Claims: ``map8`` and ``map9`` (each sends [0, 1] into [0, 1]), ``maps-inverse`` ((8) and (9) are
mutually inverse), ``subst/line1`` and ``subst/line2`` (the two lines of (8) substituted into
(1)), ``subst/divide`` (dividing by w2 gives (6)), ``eq10`` ((9) substituted into (6)),
``wt-rho`` (w~1 rho = w1/w0), ``eq10/multiply`` (multiplying (10) by w0 gives (1)) and
``prop2`` (the set equality (7)).

The printed rho = sqrt(w2/w0) and w~1 = sqrt(mu) are SymPy square roots of positive symbols
(exact).  For the inequalities the weights are written as w1 = wt w0 rho, w2 = w0 rho^2 with
w0, rho, wt > 0: this is a bijection of the positive weight triples (rho = sqrt(w2/w0),
wt = w1/sqrt(w0 w2)), so a statement proved for all positive (w0, rho, wt) holds for all
positive (w0, w1, w2).
"""

from __future__ import annotations

import mpmath
import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import Claim, Interval, Kind, Positive, Real, Verdict, awaiting_kernel
from casteljau.strategies.core import PolyIdentity, SetEquality
from casteljau.strategies.rational import AllOf, CurveInclusion, Sign

from .common import MU, P0, P1, P2, SYM, R, claim, identity, t, u, w0, w1, w2

__all__ = ["CLAIMS"]

SEC = "3°"
rho, wt = sp.symbols("rho wt", positive=True)
RHO = sp.sqrt(w2 / w0)
WT = sp.sqrt(MU)
U8 = t / (rho * (1 - t) + t)
T9 = rho * u / ((1 - u) + rho * u)
RT = ((1 - t) ** 2 * P0 + 2 * wt * (1 - t) * t * P1 + t**2 * P2) / (
    (1 - t) ** 2 + 2 * wt * (1 - t) * t + t**2)
REPARAM = {w1: wt * w0 * rho, w2: w0 * rho**2}
SYM_T = {t: Interval(0, 1), u: Interval(0, 1), rho: Positive(), wt: Positive(), w0: Positive(),
         w1: Positive(), w2: Positive(), P0: Real(), P1: Real(), P2: Real()}
LINE1 = (w0 * rho**2 * (1 - t) ** 2 * P0 + 2 * w1 * rho * (1 - t) * t * P1 + w2 * t**2 * P2) / (
    w0 * rho**2 * (1 - t) ** 2 + 2 * w1 * rho * (1 - t) * t + w2 * t**2)
LINE2 = (w2 * (1 - t) ** 2 * P0 + 2 * w1 * RHO * (1 - t) * t * P1 + w2 * t**2 * P2) / (
    w2 * (1 - t) ** 2 + 2 * w1 * RHO * (1 - t) * t + w2 * t**2)
EQ10 = ((1 - u) ** 2 * P0 + 2 * wt * rho * (1 - u) * u * P1 + rho**2 * u**2 * P2) / (
    (1 - u) ** 2 + 2 * wt * rho * (1 - u) * u + rho**2 * u**2)


def _r(S, par):
    return nm.rational_bezier([(S.P0,), (S.P1,), (S.P2,)], (S.w0, S.w1, S.w2), par)[0]


def _rt(S, par):
    wtv = mpmath.sqrt(nm.mu(S.w0, S.w1, S.w2))
    return nm.rational_bezier([(S.P0,), (S.P1,), (S.P2,)], (1, wtv, 1), par)[0]


def _rho(S):
    return mpmath.sqrt(S.w2 / S.w0)


def _u8(S):
    return S.t / (_rho(S) * (1 - S.t) + S.t)


def _t9(S):
    return _rho(S) * S.u / ((1 - S.u) + _rho(S) * S.u)


R_RE = R.subs(REPARAM, simultaneous=True)

PROP2 = SetEquality(
    forward=CurveInclusion(R_RE, u, RT, t, T9, (w0, rho, wt), "R(u) = R~(t(u)) by (9)", SYM_T),
    backward=CurveInclusion(RT, t, R_RE, u, U8, (w0, rho, wt), "R~(t) = R(u(t)) by (8)", SYM_T),
)

CLAIMS: list[Claim] = [
    claim(label="map8", title="(8) u = t/(rho(1-t) + t) maps [0, 1] into [0, 1]", section=SEC, printed="(8)",
          where="отображением (8) отрезка [0,1] на себя при ρ = √(w2/w0)", kind=Kind.INEQUALITY,
          statement=sp.And(sp.Ge(U8, 0), sp.Le(U8, 1)), symbols=SYM_T,
          strategy=AllOf((Sign(U8, t, (rho,)), Sign(1 - U8, t, (rho,)))),
          numeric=lambda S: (min(0, _u8(S), 1 - _u8(S)), 0), expect=Verdict.PROVED_GENERAL),
    claim(label="map9", title="(9) t = rho u/((1-u) + rho u) maps [0, 1] into [0, 1]", section=SEC,
          printed="(9)", where="с обратным отображением (9)", kind=Kind.INEQUALITY,
          statement=sp.And(sp.Ge(T9, 0), sp.Le(T9, 1)), symbols=SYM_T,
          strategy=AllOf((Sign(T9, u, (rho,)), Sign(1 - T9, u, (rho,)))),
          numeric=lambda S: (min(0, _t9(S), 1 - _t9(S)), 0), expect=Verdict.PROVED_GENERAL),
    claim(label="maps-inverse", title="(8) and (9) are mutually inverse", section=SEC, printed="(8), (9)",
          where="с обратным отображением", kind=Kind.IDENTITY,
          statement=sp.And(sp.Eq(U8.subs(t, T9), u), sp.Eq(T9.subs(u, U8), t)), symbols=SYM_T,
          strategy=AllOf((PolyIdentity(U8.subs(t, T9), u, (u, rho)),
                          PolyIdentity(T9.subs(u, U8), t, (t, rho)))),
          numeric=lambda S: ((_rho(S) * _u8(S) / ((1 - _u8(S)) + _rho(S) * _u8(S)),),
                             (S.t,)), expect=Verdict.PROVED_GENERAL),
    identity(label="subst/line1", title="(8) in (1): first line", section=SEC, printed="proof of Prop. 2",
             where="Подставив (8) в (1), получим (first line)", lhs=R.subs(u, U8), rhs=LINE1,
             numeric=lambda S: (_r(S, _u8(S)), _line1(S)), symbols=SYM_T, cont=(t, rho),
             expect=Verdict.PROVED_GENERAL),
    identity(label="subst/line2", title="(8) in (1): second line, rho = sqrt(w2/w0)", section=SEC,
             printed="proof of Prop. 2", where="second line", lhs=LINE1.subs(rho, RHO), rhs=LINE2,
             numeric=lambda S: (_line1(S), _r(S, _u8(S))), symbols=SYM_T, cont=(t,),
             expect=Verdict.PROVED_GENERAL),
    identity(label="subst/divide", title="dividing by w2 gives (6) with w~1 = sqrt(mu)", section=SEC,
             printed="proof of Prop. 2",
             where="После деления числителя и знаменателя на w2 придём к R(u) = R~(t)", lhs=LINE2,
             rhs=RT.subs(wt, WT), numeric=lambda S: (_r(S, _u8(S)), _rt(S, S.t)), symbols=SYM_T, cont=(t,),
             expect=Verdict.PROVED_GENERAL),
    identity(label="eq10", title="(10): (9) substituted into (6)", section=SEC, printed="(10)",
             where="Подставив (9) в (6), получим", lhs=RT.subs(t, T9), rhs=EQ10,
             numeric=lambda S: (_rt(S, _t9(S)), _eq10(S)), symbols=SYM_T, cont=(u, rho, wt),
             expect=Verdict.PROVED_GENERAL),
    identity(label="wt-rho", title="w~1 rho = w1/w0", section=SEC, printed="after (10)",
             where="Отметим, что w~1 ρ = w1/w0", lhs=WT * RHO, rhs=w1 / w0,
             numeric=lambda S: (mpmath.sqrt(nm.mu(S.w0, S.w1, S.w2)) * _rho(S),
                               S.w1 / S.w0), symbols=SYM_T, cont=(), expect=Verdict.PROVED_GENERAL),
    identity(label="eq10/multiply", title="multiplying (10) by w0 gives (1): R~(t) = R(u)", section=SEC,
             printed="after (10)", where="После умножения ... на w0 придём к R~(t) = R(u)",
             lhs=EQ10.subs({wt: WT, rho: RHO}), rhs=R, numeric=lambda S: (_eq10(S), _r(S, S.u)),
             symbols=SYM_T, cont=(u,), expect=Verdict.PROVED_GENERAL),
    claim(label="prop2", title="Proposition 2: {R(u)} = {R~(t)} (the standard form)", section=SEC,
          printed="Proposition 2, (7)", where="the set equality (7)", kind=Kind.SET_EQUALITY,
          statement=sp.Eq(sp.Symbol(r"\{\mathfrak{R}(u)\}"), sp.Symbol(r"\{\tilde{\mathfrak{R}}(t)\}")),
          latex=r"\{\mathfrak{R}(u) \mid u\in[0,1]\} = \{\tilde{\mathfrak{R}}(t) \mid t\in[0,1]\},"
                r"\quad \tilde w_1 = \sqrt{\mu}", symbols={**SYM, **SYM_T}, strategy=PROP2,
          numeric=lambda S: ((_r(S, S.u), _rt(S, S.t)), (_rt(S, _t9(S)), _r(S, _u8(S)))),
          expect=Verdict.PROVED_GENERAL,
          uses=("gms2006:map8", "gms2006:map9", "gms2006:subst/divide", "gms2006:eq10/multiply")),
]


def _line1(S):
    rh, a = _rho(S), S.t
    num = S.w0 * rh**2 * (1 - a) ** 2 * S.P0 + 2 * S.w1 * rh * (1 - a) * a * S.P1 + S.w2 * a**2 * S.P2
    den = S.w0 * rh**2 * (1 - a) ** 2 + 2 * S.w1 * rh * (1 - a) * a + S.w2 * a**2
    return num / den


def _eq10(S):
    rh, a = _rho(S), S.u
    k = mpmath.sqrt(nm.mu(S.w0, S.w1, S.w2)) * rh
    num = (1 - a) ** 2 * S.P0 + 2 * k * (1 - a) * a * S.P1 + rh**2 * a**2 * S.P2
    return num / ((1 - a) ** 2 + 2 * k * (1 - a) * a + rh**2 * a**2)


# claims whose argument the kernel cannot check yet: the verdict the kernel gives (an
# earlier prover's proof stays in the record as untrusted evidence)
CLAIMS = awaiting_kernel(CLAIMS, {
    "subst/line2": (Verdict.NUMERIC_ONLY,
        "the substitution involves the square root of a variable (x^(-1/2)); the kernel reads "
        "square roots of integers only."),
    "subst/divide": (Verdict.NUMERIC_ONLY,
        "the substitution involves the square root of a variable (x^(-1/2)); the kernel reads "
        "square roots of integers only."),
    "prop2": (Verdict.NUMERIC_ONLY,
        "a set equality by two piecewise maps; the maps' Bernstein certificates and the "
        "identities on each piece are not yet one kernel certificate."),
})
