"""jaklic2013 §3.18: composite curves, smoothness."""

from __future__ import annotations

import random
from fractions import Fraction
from typing import Any

import mpmath
import sympy as sp

from casteljau.model.claim import (
    Claim,
    Kind,
    Natural,
    Positive,
    Real,
    Verdict,
)
from casteljau.strategies.core import PolyIdentity
from casteljau.strategies.per_degree import (
    PerDegree,
    SolutionSetsEqual,
    numeric_pairs,
)

from .ch3_16 import _ratio
from .ch3_rational_common import (
    POS,
    S318,
    alpha,
    bez,
    casteljau_levels,
    fwd,
    h0,
    h1,
    mp,
    nbez,
    ndiff,
    nlevels,
    npar,
    npoints,
    pts,
    rq,
)
from .common import claim, n, t

# == 3.18: composite curves, smoothness ======================================================
ui = sp.Symbol("u_i", real=True)
hh = sp.Symbol("h", positive=True)
TAU = sp.Symbol("tau", real=True)
T_GLOBAL = (h0 + h1) / h0  # t = (u2 - u0)/(u1 - u0), with Δu_0 = h0, Δu_1 = h1


def _b_358(nn: int) -> list:
    cs = pts(nn + 1)
    uu = sp.Symbol("u", real=True)
    lhs = sp.diff(bez(cs, (uu - ui) / hh), uu)
    return [(lhs, (sp.diff(bez(cs, t), t) / hh).subs(t, (uu - ui) / hh))]


def _num_358(rng: random.Random) -> list:
    cs = npoints(rng, rng.randint(1, 8))
    a, h_ = mp(rq(rng)), mp(Fraction(rng.randint(1, 50), 7))
    uu = a + h_ * npar(rng)
    return [(mpmath.diff(lambda z: nbez(cs, (z - a) / h_), uu),
             mpmath.diff(lambda z: nbez(cs, z), (uu - a) / h_) / h_)]


def _ext(cs: list[Any], tt: Any) -> list[Any]:
    """b_{n+i} = b_{n-i}^i(t), i = 0..n (classical de Casteljau at t, levels i)."""
    nn = len(cs) - 1
    lev = casteljau_levels(cs, [(1 - tt, tt)] * nn)
    return [lev[i_][nn - i_] for i_ in range(nn + 1)]


def _b_359(nn: int) -> list:
    cs = pts(nn + 1)
    return [(bez(_ext(cs, T_GLOBAL), TAU), bez(cs, (h0 + TAU * h1) / h0))]


def _n_ext(cs: list[Any], tt: Any) -> list[Any]:
    nn = len(cs) - 1
    return [nlevels(cs, 1 - tt, tt, i_)[nn - i_] for i_ in range(nn + 1)]


def _num_359(rng: random.Random) -> list:
    cs = npoints(rng, rng.randint(1, 8))
    g0, g1 = (mp(Fraction(rng.randint(1, 50), 7)) for _ in range(2))
    tau = npar(rng)
    return [(nbez(_n_ext(cs, (g0 + g1) / g0), tau), nbez(cs, (g0 + tau * g1) / g0))]


def _b_359f(nn: int) -> list:
    bs = pts(2 * nn + 1)
    s1 = bez(bs[nn:], TAU)
    out = []
    for r_ in range(nn):
        for k_ in range(nn - r_):
            out.append((sp.diff(sp.diff(s1, TAU, k_).subs(TAU, 0), bs[2 * nn - r_]), sp.S.Zero))
    return out


def _num_359f(rng: random.Random) -> list:
    cs = npoints(rng, rng.randint(1, 6))
    nn = len(cs) - 1
    r_ = rng.randint(0, nn - 1) if nn >= 1 else 0
    moved = list(cs)
    moved[nn - r_] += 1 + mp(rng.random())
    return [(ndiff(lambda z: nbez(cs, z), 0, k_), ndiff(lambda z: nbez(moved, z), 0, k_))
            for k_ in range(nn - r_)]


def cr_conditions(nn: int, r_: int) -> list[sp.Expr]:
    """s0 over [u0, u1], s1 over [u1, u2]: derivatives of order 0..r agree at u1 (chain rule)."""
    bs = pts(2 * nn + 1)
    s0, s1 = bez(bs[:nn + 1], t), bez(bs[nn:], t)
    return [sp.diff(s0, t, i_).subs(t, 1) / h0**i_ - sp.diff(s1, t, i_).subs(t, 0) / h1**i_
            for i_ in range(r_ + 1)]


def eq360(nn: int, r_: int) -> list[sp.Expr]:
    bs = pts(2 * nn + 1)
    ext = _ext(bs[:nn + 1], T_GLOBAL)
    return [bs[nn + i_] - ext[i_] for i_ in range(r_ + 1)]


def eq361(nn: int, r_: int) -> list[sp.Expr]:
    bs = pts(2 * nn + 1)
    return [fwd(bs, i_)[nn - i_] / h0**i_ - fwd(bs, i_)[nn] / h1**i_ for i_ in range(r_ + 1)]


def eq362(nn: int, r_: int) -> list[sp.Expr]:
    bs = pts(2 * nn + 1)
    return [(bs[nn] - bs[nn - 1]) / h0 - (bs[nn + 1] - bs[nn]) / h1]


def unknowns(nn: int, r_: int) -> list[sp.Symbol]:
    return pts(2 * nn + 1)[nn + 1:nn + r_ + 1]


def all_cases(max_n: int) -> list[tuple[int, int]]:
    """n = 1..min(max_n, 5), r = 0..n (capped: exact solving over Q(h0, h1) grows fast)."""
    return [(nn, r_) for nn in range(1, min(max_n, 5) + 1) for r_ in range(nn + 1)]


def _num_thm14(rng: random.Random) -> list:
    """b_{n+i} by (3.60) from a random first polygon: derivatives 0..n agree at u1 (in u)."""
    cs = npoints(rng, rng.randint(1, 5))
    nn = len(cs) - 1
    g0, g1 = (mp(Fraction(rng.randint(1, 50), 7)) for _ in range(2))
    second = _n_ext(cs, (g0 + g1) / g0)
    return [(ndiff(lambda z: nbez(cs, z), 1, i_) / g0**i_,
             ndiff(lambda z: nbez(second, z), 0, i_) / g1**i_) for i_ in range(nn + 1)]


def _num_361(rng: random.Random) -> list:
    cs = npoints(rng, rng.randint(1, 5))
    nn = len(cs) - 1
    out = []
    for i_ in range(nn + 1):
        c = mpmath.factorial(nn) / mpmath.factorial(nn - i_)
        out.append((ndiff(lambda z: nbez(cs, z), 1, i_), c * fwd(cs, i_)[nn - i_]))
        out.append((ndiff(lambda z: nbez(cs, z), 0, i_), c * fwd(cs, i_)[0]))
    return out


def _b_361s(nn: int) -> list:
    bs = pts(2 * nn + 1)
    s0, s1 = bez(bs[:nn + 1], t), bez(bs[nn:], t)
    out = []
    for i_ in range(nn + 1):
        c = sp.factorial(nn) / sp.factorial(nn - i_)
        out += [(sp.diff(s0, t, i_).subs(t, 1), c * fwd(bs, i_)[nn - i_]),
                (sp.diff(s1, t, i_).subs(t, 0), c * fwd(bs, i_)[nn])]
    return out


BM, BN, BP = sp.symbols("b_{n-1} b_n b_{n+1}", real=True)
SOLVED_BP = BN + h1 / h0 * (BN - BM)  # (3.62) solved for b_{n+1} (coefficient 1/h1 != 0)
SYM_C1 = {BM: Real(), BN: Real(), BP: Real(), h0: Positive(), h1: Positive(), alpha: Positive()}
THM14_NOTE = ("Exact linear algebra over Q(h0, h1), h0 = Δu_0, h1 = Δu_1 > 0, with independent "
              "control points b0..b_{2n}: each system is solved uniquely for b_{n+1}..b_{n+r} "
              "(determinant a nonzero monomial in h0, h1) and its general solution satisfies the "
              "other system identically; n = 1..max_n, r = 0..n.  No index-general proof.")


def _cr_claim(*, label: str, title: str, direction: str, printed: str,
              expect: Verdict) -> Claim:
    return claim(label=label, title=title, section=S318, printed=printed,
                 where="r-krat zvezno odvedljivi ... natanko takrat", kind=Kind.EQUIVALENCE,
                 statement=sp.Symbol(r"C^r\text{ at }u_1\iff\mathbf{b}_{n+i}=\mathbf{b}^i_{n-i}(t),\ "
                                     r"i=0..r"), symbols={n: Natural(1), h0: Positive(), h1: Positive()},
                 strategy=SolutionSetsEqual(cr_conditions, eq360, unknowns, all_cases, POS, direction,
                                            "C^r conditions vs (3.60)", numeric_pairs(_num_thm14)),
                 expect=Verdict.PROVED_FIXED, note=THM14_NOTE)


CLAIMS: list[Claim] = [
    claim(label="eq3.58", title="(3.58): ds/du = (1/Δu_i) ds_i/dt", section=S318, printed="(3.58)",
          where="verižnega pravila",
          statement=sp.Symbol(r"\frac{d\mathbf{s}(u)}{du}=\frac{1}{\triangle "
                              r"u_i}\frac{d\mathbf{s}_i(t)}{dt}"),
          symbols={n: Natural(0), hh: Positive(), ui: Real()},
          strategy=PerDegree(_b_358, "exact differentiation of s_i((u - u_i)/h)", numeric_pairs(_num_358)),
          expect=Verdict.PROVED_FIXED,
          note="Fixed-degree Bézier segments (the chain rule itself holds for any segment)."),
    claim(label="eq3.59", title="(3.59): b_{n+i} = b^i_{n-i}(t) gives the same global polynomial",
          section=S318, printed="(3.59)", where="rezultat postopka delitve",
          statement=sp.Symbol(r"\mathbf{b}_{n+i}=\mathbf{b}^i_{n-i}(t),\ t=\frac{u_2-u_0}{u_1-u_0}"),
          symbols={n: Natural(0), h0: Positive(), h1: Positive()},
          strategy=PerDegree(_b_359, "s1(tau) = s0((h0 + tau h1)/h0), t = (h0 + h1)/h0",
                             numeric_pairs(_num_359)), expect=Verdict.PROVED_FIXED,
          note="Extrapolating de Casteljau at t = (u2 - u0)/(u1 - u0) > 1; both segments are "
               "arcs of one polynomial in the global parameter u."),
    claim(label="eq3.59/free-end", title="b_{2n-r} has no influence on derivatives of order < n - r at u1",
          section=S318, printed="after (3.59)", where="b_{2n} nima vpliva na odvode, redov manjših od n",
          statement=sp.Symbol(r"\partial\,\mathbf{s}_1^{(k)}(0)/\partial\mathbf{b}_{2n-r}=0,\ k<n-r"),
          symbols={n: Natural(0)},
          strategy=PerDegree(_b_359f, "coefficient of b_{2n-r} in s1^(k)(0), k = 0..n-r-1",
                             numeric_pairs(_num_359f)), expect=Verdict.PROVED_FIXED),
    _cr_claim(label="thm14", title="Izrek 14 (C^r condition): C^r at u1 iff (3.60)", direction="iff",
              printed="Izrek 14, (3.60)", expect=Verdict.PROVED_FIXED),
    _cr_claim(label="thm14/if", title="Izrek 14, if: (3.60) implies C^r at u1", direction="if",
              printed="Izrek 14", expect=Verdict.PROVED_FIXED),
    _cr_claim(label="thm14/only-if", title="Izrek 14, only if: C^r at u1 implies (3.60)", direction="only-if",
              printed="Izrek 14", expect=Verdict.PROVED_FIXED),
    claim(label="eq3.61/step",
          title="by (3.17): d^i s0(1)/dt^i = n!/(n-i)! Δ^i b_{n-i}, "
                "d^i s1(0)/dt^i = n!/(n-i)! Δ^i b_n", section=S318, printed="before (3.61)",
          where="Uporabimo enačbo (3.17)",
          statement=sp.Symbol(r"\frac{d^i\mathbf{s}_0(1)}{dt^i}=\frac{n!}{(n-i)!}\triangle^i\mathbf{b}_{n-i}"),
          symbols={n: Natural(0)},
          strategy=PerDegree(_b_361s, "exact differentiation, i = 0..n", numeric_pairs(_num_361)),
          expect=Verdict.PROVED_FIXED),
    claim(label="eq3.61", title="(3.61): C^r at u1 iff (1/Δu0)^i Δ^i b_{n-i} = (1/Δu1)^i Δ^i b_n, i = 0..r",
          section=S318, printed="(3.61)", where="poenostavimo, in dobimo rezultat", kind=Kind.EQUIVALENCE,
          statement=sp.Symbol(r"\left(\frac{1}{\Delta u_0}\right)^i\Delta^i\mathbf{b}_{n-i}=\left(\frac{1}"
                              r"{\Delta u_1}\right)^i\Delta^i\mathbf{b}_n"),
          symbols={n: Natural(1), h0: Positive(), h1: Positive()},
          strategy=SolutionSetsEqual(cr_conditions, eq361, unknowns, all_cases, POS, "iff",
                                     "C^r conditions vs (3.61)", numeric_pairs(_num_thm14)),
          expect=Verdict.PROVED_FIXED, note=THM14_NOTE),
    claim(label="eq3.62", title="(3.62): C^1 iff (b_n - b_{n-1})/Δu0 = (b_{n+1} - b_n)/Δu1", section=S318,
          printed="(3.62)", where="Pri C^1 gladkosti", kind=Kind.EQUIVALENCE,
          statement=sp.Eq((BN - BM) / h0, (BP - BN) / h1, evaluate=False),
          symbols={n: Natural(1), h0: Positive(), h1: Positive()},
          strategy=SolutionSetsEqual(cr_conditions, eq362, unknowns,
                                     lambda max_n: [(nn, 1) for nn in range(1, min(max_n, 5) + 1)], POS,
                                     "iff",
                                     "C^1 conditions vs (3.62)", numeric_pairs(_num_thm14)),
          expect=Verdict.PROVED_FIXED, note=THM14_NOTE),
    claim(label="eq3.62/ratio", title="(3.62): b_{n-1}, b_n, b_{n+1} collinear, ordered, in ratio Δu0 : Δu1",
          section=S318, printed="after (3.62)", where="v razmerju Δu_0 : Δu_1",
          statement=sp.Eq((BN - BM) / (BP - BN), h0 / h1, evaluate=False), symbols=SYM_C1,
          strategy=PolyIdentity((BN - BM) / (BP - BN), h0 / h1, (BM, BN, h0, h1), subs={BP: SOLVED_BP},
                                nonzero=(BN - BM,)),
          numeric=lambda S: (_ratio(_bm(S), _bn(S), SOLVED_N(S)), S.h0 / S.h1), expect=Verdict.PROVED_GENERAL,
          note="b_{n+1} from (3.62) (coefficient 1/Δu1 != 0): b_{n+1} - b_n = (h1/h0)(b_n - b_{n-1}),"
               " so the three points are collinear and the ratio h0/h1 > 0 puts b_n between them."),
    claim(label="g1/from-c1",
          title="a C^1 joint is G^1: b_{n+1} - b_n = alpha (b_n - b_{n-1}), alpha = "
                "Δu1/Δu0 > 0", section=S318, printed="G^1", where="pogoj za G^1 zveznost",
          statement=sp.Eq(BP - BN, alpha * (BN - BM), evaluate=False), symbols=SYM_C1,
          strategy=PolyIdentity(BP - BN, alpha * (BN - BM), (BM, BN, h0, h1),
                                subs={BP: SOLVED_BP, alpha: h1 / h0}),
          numeric=lambda S: (SOLVED_N(S) - _bn(S), S.h1 / S.h0 * (_bn(S) - _bm(S))),
          expect=Verdict.PROVED_GENERAL),
    claim(label="g1/reparam", title="G^1 with alpha > 0 is C^1 for the parametrization Δu1 = alpha Δu0",
          section=S318, printed="G^1", where="G^r natanko tedaj, ko je v neki parametrizaciji C^r (r = 1)",
          statement=sp.Eq((BN - BM) / h0, (BP - BN) / h1, evaluate=False), symbols=SYM_C1,
          strategy=PolyIdentity((BN - BM) / h0, (BP - BN) / h1, (BM, BN, h0, alpha),
                                subs={BP: BN + alpha * (BN - BM), h1: alpha * h0}),
          numeric=lambda S: ((_bn(S) - _bm(S)) / S.h0,
                             (_bn(S) + S.alpha * (_bn(S) - _bm(S)) - _bn(S)) / (S.alpha * S.h0)),
          expect=Verdict.PROVED_GENERAL,
          note="The general statement 'G^r iff C^r in some parametrization' is checked for r = 1 "
               "only (the G^1 condition with ordering, alpha > 0); G^2 is only mentioned."),
]


def _bm(S: Any) -> Any:
    return getattr(S, "b_{n-1}")


def _bn(S: Any) -> Any:
    return S.b_n


def SOLVED_N(S: Any) -> Any:  # noqa: N802 - mirrors SOLVED_BP
    """b_{n+1} from (3.62), evaluated numerically."""
    return _bn(S) + S.h1 / S.h0 * (_bn(S) - _bm(S))
