"""jaklic2013 §3.8: blossom and polar (3.27), the cubic blossom."""

from __future__ import annotations

from typing import Any

import mpmath
import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import (
    Claim,
    Interval,
    Kind,
    Natural,
    Verdict,
)
from casteljau.strategies.blossom import (
    BlossomFixed,
    blossom,
    casteljau_column,
    curve,
    num_blossom,
    pts,
)
from casteljau.strategies.core import SumIdentity
from casteljau.strategies.rational import AllOf, Argued, Deduction
from casteljau.symbolic.functions import bern
from casteljau.symbolic.linear import LinearDomain

from .ch3_blossom_common import (
    CURVE,
    DEG,
    NET,
    P_,
    S38,
    casteljau_pt,
    eq,
    nbez,
    ncolumn,
    nderiv,
    t1,
    t2,
    t3,
    vadd,
)
from .common import b, claim, i, k, n, t

# ============================================================================================
# §3.8 blossom and polar: (3.27), the cubic blossom
# ============================================================================================

ONE_STEP = (1 - t1) * b[i] + t1 * b[i + 1]
BI1 = (1 - t) * b[i] + t * b[i + 1]  # b_i^1(t)
POLAR_L1 = sp.Sum(ONE_STEP * bern(i, n - 1, t), (i, 0, n - 1))
POLAR_L2 = (sp.Sum((ONE_STEP - BI1) * bern(i, n - 1, t), (i, 0, n - 1))
            + sp.Sum(BI1 * bern(i, n - 1, t), (i, 0, n - 1)))
POLAR_L3 = ((t1 - t) * sp.Sum((b[i + 1] - b[i]) * bern(i, n - 1, t), (i, 0, n - 1))
            + sp.Sum(BI1 * bern(i, n - 1, t), (i, 0, n - 1)))
SYM_P = {**NET, n: Natural(1), t: Interval(0, 1), t1: Interval(0, 1)}
POLAR_SUM = sp.Sum(casteljau_pt(i, 1, t1, q=k) * bern(i, n - 1, t), (i, 0, n - 1))
CURVE_LOW = sp.Sum(b[i] * bern(i, n - 1, t), (i, 0, n - 1))  # the polygon b_0 .. b_{n-1}
CURVE_HIGH = sp.Sum(b[i + 1] * bern(i, n - 1, t), (i, 0, n - 1))  # the polygon b_1 .. b_n


def _polar_l1_num(S: Any) -> Any:
    p = P_(S)
    return nbez(ncolumn(p, S.t1, 1), S.t)


def _polar_l2_num(S: Any) -> Any:
    p = P_(S)
    one, bi1 = ncolumn(p, S.t1, 1), ncolumn(p, S.t, 1)
    return vadd((1, nbez([vadd((1, x), (-1, y)) for x, y in zip(one, bi1, strict=True)], S.t)),
                (1, nbez(bi1, S.t)))


def _polar_l3_num(S: Any) -> Any:
    p = P_(S)
    diffs = [vadd((1, p[q + 1]), (-1, p[q])) for q in range(S.n)]
    return vadd((S.t1 - S.t, nbez(diffs, S.t)), (1, nbez(ncolumn(p, S.t, 1), S.t)))


def _polar_def(deg: int) -> list:
    p = pts(deg)
    return [(blossom(p, [t1] + [t] * (deg - 1)), curve(casteljau_column(p, [t1]), t),
             "p_1(t) = b[t_1, t^<n-1>]")]


def _eq327(deg: int) -> list:
    p = pts(deg)
    bt = curve(p, t)
    return [(curve(casteljau_column(p, [t1]), t), sp.expand(bt + (t1 - t) / deg * sp.diff(bt, t)),
             "(3.27)")]


def _t1_ends(deg: int) -> list:
    p = pts(deg)
    return [(blossom(p, [0] + [t] * (deg - 1)), curve(p[:-1], t), "t_1 = 0"),
            (blossom(p, [1] + [t] * (deg - 1)), curve(p[1:], t), "t_1 = 1")]


def _osculating(deg: int) -> list:
    """n = 3, points of R^3: det[p_1(t) - b(t_1), b'(t_1), b''(t_1)] = 0 for all t."""
    X = [sp.Matrix(sp.symbols(f"x{q}_0:3")) for q in range(4)]
    col = [X[q] * (1 - t1) + X[q + 1] * t1 for q in range(3)]
    p1 = sum((col[q] * sp.binomial(2, q) * t**q * (1 - t) ** (2 - q) for q in range(3)),
             sp.zeros(3, 1))
    bt = sum((X[q] * sp.binomial(3, q) * t1**q * (1 - t1) ** (3 - q) for q in range(4)),
             sp.zeros(3, 1))
    M = sp.Matrix.hstack(p1 - bt, sp.diff(bt, t1), sp.diff(bt, t1, 2))
    return [(sp.expand(M.det()), sp.S.Zero, "n = 3 in R^3")]


def _osc_num(S: Any) -> tuple:
    p = P_(S, 3)
    p1 = nbez(ncolumn(p, S.t1, 1), S.t)
    bt = nbez(p, S.t1)
    u, v, w = (vadd((1, p1), (-1, bt)), nderiv(p, 1, S.t1), nderiv(p, 2, S.t1))
    det = mpmath.matrix([list(u), list(v), list(w)])
    return mpmath.det(det), 0


def _cubic_blossom_at(a1: Any, a2: Any, a3: Any) -> sp.Expr:
    return blossom(pts(3), [a1, a2, a3])


BB = _cubic_blossom_at
CUBIC_L1 = (1 - t1) * BB(0, t2, t3) + t1 * BB(1, t2, t3)
CUBIC_L2_PRINTED = ((1 - t1) * ((1 - t2) * BB(0, 0, t3) + t2 * BB(0, 1, t3))
                    + t1 * ((1 - t2) * BB(0, 1, t3)) + t2 * BB(1, 1, t3))
CUBIC_L2 = ((1 - t1) * ((1 - t2) * BB(0, 0, t3) + t2 * BB(0, 1, t3))
            + t1 * ((1 - t2) * BB(0, 1, t3) + t2 * BB(1, 1, t3)))
CUBIC_L3 = (BB(0, 0, 0) * (1 - t1) * (1 - t2) * (1 - t3)
            + BB(0, 0, 1) * ((1 - t1) * (1 - t2) * t3 + (1 - t1) * t2 * (1 - t3)
                             + t1 * (1 - t2) * (1 - t3))
            + BB(0, 1, 1) * (t1 * t2 * (1 - t3) + t1 * (1 - t2) * t3 + (1 - t1) * t2 * t3)
            + BB(1, 1, 1) * t1 * t2 * t3)
SYM_CUBIC = {**NET, n: Natural(3), t1: Interval(0, 1), t2: Interval(0, 1), t3: Interval(0, 1)}


def _ncub(S: Any) -> Any:
    p = P_(S, 3)
    return lambda a1, a2, a3: num_blossom(p, [a1, a2, a3])


def _cubic_num(which: str) -> Any:
    def f(S: Any) -> tuple:
        B = _ncub(S)
        x1, x2, x3 = S.t1, S.t2, S.t3
        L1 = vadd((1 - x1, B(0, x2, x3)), (x1, B(1, x2, x3)))
        if which == "line1":
            return B(x1, x2, x3), L1
        if which == "line2-printed":
            return L1, vadd((1 - x1, vadd((1 - x2, B(0, 0, x3)), (x2, B(0, 1, x3)))),
                            (x1 * (1 - x2), B(0, 1, x3)), (x2, B(1, 1, x3)))
        if which == "line2":
            return L1, vadd((1 - x1, vadd((1 - x2, B(0, 0, x3)), (x2, B(0, 1, x3)))),
                            (x1, vadd((1 - x2, B(0, 1, x3)), (x2, B(1, 1, x3)))))
        if which == "line3":
            return B(x1, x2, x3), vadd(
                ((1 - x1) * (1 - x2) * (1 - x3), B(0, 0, 0)),
                ((1 - x1) * (1 - x2) * x3 + (1 - x1) * x2 * (1 - x3) + x1 * (1 - x2) * (1 - x3),
                 B(0, 0, 1)),
                (x1 * x2 * (1 - x3) + x1 * (1 - x2) * x3 + (1 - x1) * x2 * x3, B(0, 1, 1)),
                (x1 * x2 * x3, B(1, 1, 1)))
        p = P_(S, 3)
        return (vadd(*[(nm.bernstein(q, 3, x1), p[q]) for q in range(4)]),
                vadd(((1 - x1) ** 3, B(0, 0, 0)), (3 * x1 * (1 - x1) ** 2, B(0, 0, 1)),
                     (3 * x1**2 * (1 - x1), B(0, 1, 1)), (x1**3, B(1, 1, 1))))

    return f


def _cubic(pairs: list) -> BlossomFixed:
    return BlossomFixed(lambda deg: pairs, (3,))


_b3 = pts(3)
CUBIC_DIAG_L = CUBIC_L3.subs({t2: t1, t3: t1})

POLAR = [
    claim(label="polar/def/sum",
          title="sum_i b_i^1(t_1) B_i^{n-1}(t) = sum_i ((1-t_1) b_i + t_1 b_{i+1}) "
                "B_i^{n-1}(t)", section=S38, printed="§3.8",
          where="b[t_1, t^<n-1>] through blossom/two-values", kind=Kind.IDENTITY,
          statement=eq(POLAR_SUM, POLAR_L1), symbols=SYM_P,
          strategy=SumIdentity(POLAR_SUM, POLAR_L1, (t, t1), params=(n,),
                               param_domain=LinearDomain((n,), [n - 1]), min_n=1),
          numeric=lambda S: (_polar_l1_num(S), _polar_l1_num(S)), expect=Verdict.PROVED_GENERAL,
          note="(3.8) for r = 1: b_i^1(t_1) = (1-t_1) b_i + t_1 b_{i+1}."),
    claim(label="polar/def", title="first polar: p_1(t) = b[t_1, t^<n-1>] (one de Casteljau step at t_1)",
          section=S38, printed="§3.8", where="p_1(t) = b[t_1, t^{<n-1>}]", kind=Kind.IDENTITY,
          statement=eq(sp.Symbol("b[t_1, t^{<n-1>}]"), POLAR_L1), symbols=SYM_P,
          strategy=Argued(Deduction(("jaklic2013:blossom/two-values", "jaklic2013:polar/def/sum"),
                                    "b[t_1, t^<n-1>] = sum_i b_i^1(t_1) B_i^{n-1}(t) (blossom/two-values "
                                    "with x = t_1, p = 1, y = t) = the printed sum (polar/def/sum)"),
                          BlossomFixed(_polar_def, DEG)),
          numeric=lambda S: (num_blossom(P_(S), [S.t1] + [S.t] * (S.n - 1)), _polar_l1_num(S)),
          expect=Verdict.PROVED_GENERAL, note="Exact check for n = 1..4."),
    claim(label="polar/line2", title="p_1(t): adding and subtracting b_i^1(t)", section=S38,
          printed="derivation of (3.27)", where="first = second line", kind=Kind.IDENTITY,
          statement=eq(POLAR_L1, POLAR_L2), symbols=SYM_P,
          strategy=SumIdentity(POLAR_L1, POLAR_L2, (t, t1), params=(n,), param_domain=LinearDomain((n,),
                                                                                                   [n - 1]),
                             min_n=1), numeric=lambda S: (_polar_l1_num(S), _polar_l2_num(S)),
          expect=Verdict.PROVED_GENERAL, note="Proved for all n >= 1 with the blocks of each point merged."),
    claim(label="polar/line3", title="(1-t_1)b_i + t_1 b_{i+1} - b_i^1(t) = (t_1 - t)(b_{i+1} - b_i), summed",
          section=S38, printed="derivation of (3.27)", where="second = third line", kind=Kind.IDENTITY,
          statement=eq(POLAR_L2, POLAR_L3), symbols=SYM_P,
          strategy=SumIdentity(POLAR_L2, POLAR_L3, (t, t1), params=(n,), param_domain=LinearDomain((n,),
                                                                                                   [n - 1]),
                             min_n=1), numeric=lambda S: (_polar_l1_num(S), _polar_l3_num(S)),
          expect=Verdict.PROVED_GENERAL, note="Proved for all n >= 1 (merged blocks)."),
    claim(label="eq3.27", title="(3.27): p_1(t) = b^n(t) + (t_1 - t)/n d/dt b^n(t)", section=S38,
          printed="(3.27)", where="the first polar through the derivative", kind=Kind.IDENTITY,
          statement=eq(POLAR_L1, CURVE + (t1 - t) / n * sp.Derivative(CURVE, t)), symbols=SYM_P,
          strategy=Argued(SumIdentity(POLAR_L1, CURVE + (t1 - t) / n * sp.Derivative(CURVE, t), (t, t1),
                                      params=(n,), param_domain=LinearDomain((n,), [n - 1]), min_n=1),
                          BlossomFixed(_eq327, DEG)),
          numeric=lambda S: (_polar_l1_num(S), vadd((1, nbez(P_(S), S.t)),
                                                    ((S.t1 - S.t) / S.n, nderiv(P_(S), 1, S.t)))),
          expect=Verdict.PROVED_GENERAL, uses=("jaklic2013:polar/line3", "jaklic2013:thm6/r1"),
          note="All n >= 1: the derivative taken summand by summand, the blocks of each point "
               "merged (the printed route polar/line2, polar/line3 is proved separately). "
               "Geometrically: p_1(t) lies on the tangent of b^n at b^n(t)."),
    claim(label="polar/t1=0/sums",
          title="sum_i b_i^1(0) B_i^{n-1}(t) = sum_{i<n} b_i B_i^{n-1}(t) and "
                "sum_i b_i^1(1) B_i^{n-1}(t) = sum_{i<n} b_{i+1} B_i^{n-1}(t)", section=S38, printed="§3.8",
          where="V primeru t_1 = 0 ... Podobno", kind=Kind.IDENTITY,
          statement=sp.And(eq(POLAR_SUM.subs(t1, 0), CURVE_LOW), eq(POLAR_SUM.subs(t1, 1), CURVE_HIGH)),
          symbols=SYM_P,
          strategy=AllOf((SumIdentity(POLAR_SUM.subs(t1, 0), CURVE_LOW, (t,), params=(n,),
                                      param_domain=LinearDomain((n,), [n - 1]), min_n=1),
                          SumIdentity(POLAR_SUM.subs(t1, 1), CURVE_HIGH, (t,), params=(n,),
                                      param_domain=LinearDomain((n,), [n - 1]), min_n=1))),
          numeric=lambda S: (nbez(ncolumn(P_(S), 0, 1), S.t) + nbez(ncolumn(P_(S), 1, 1), S.t),
                             nbez(P_(S)[:-1], S.t) + nbez(P_(S)[1:], S.t)), expect=Verdict.PROVED_GENERAL),
    claim(label="polar/t1=0", title="b[0, t^<n-1>] has polygon b_0..b_{n-1}; b[1, t^<n-1>] has b_1..b_n",
          section=S38, printed="§3.8", where="V primeru t_1 = 0 ... Podobno", kind=Kind.IDENTITY,
          statement=sp.Symbol("b[0,t^{<n-1>}] = sum_{i<n} b_i B_i^{n-1}(t)"), symbols=SYM_P,
          strategy=Argued(Deduction(("jaklic2013:blossom/two-values", "jaklic2013:polar/t1=0/sums"),
                                    "blossom/two-values with x = 0 (resp. 1), p = 1, y = t, and "
                                    "polar/t1=0/sums"),
                          BlossomFixed(_t1_ends, DEG)),
          numeric=lambda S: (num_blossom(P_(S), [0] + [S.t] * (S.n - 1))
                             + num_blossom(P_(S), [1] + [S.t] * (S.n - 1)),
                             nbez(P_(S)[:-1], S.t) + nbez(P_(S)[1:], S.t)), expect=Verdict.PROVED_GENERAL,
          note="Both statements; exact check for n = 1..4."),
    claim(label="polar/osculating", title="cubic: the polar p_1 lies in the osculating plane at b(t_1)",
          section=S38, printed="§3.8", where="polara p_1 leži v pritisnjeni ravnini", kind=Kind.IDENTITY,
          statement=sp.Symbol("det[p_1(t) - b(t_1), b'(t_1), b''(t_1)] = 0"),
          symbols={**NET, n: Natural(3), t: Interval(0, 1), t1: Interval(0, 1)},
          strategy=BlossomFixed(_osculating, (3,)), numeric=_osc_num, expect=Verdict.PROVED_FIXED,
          note="n = 3 with points of R^3 (12 coordinates symbolic): the determinant expands to 0. "
               "The further statement that b[t_1, t_2, t_3] is the intersection of three "
               "osculating planes is not encoded."),
    claim(label="cubic/line1", title="b[t_1,t_2,t_3] = (1-t_1) b[0,t_2,t_3] + t_1 b[1,t_2,t_3]", section=S38,
          printed="explicit cubic blossom", where="line 1", kind=Kind.IDENTITY,
          statement=sp.Symbol("cubic line 1"), symbols=SYM_CUBIC,
          strategy=_cubic([(BB(t1, t2, t3), CUBIC_L1, "line 1")]), numeric=_cubic_num("line1"),
          expect=Verdict.PROVED_FIXED),
    claim(label="cubic/line2", title="line 2 as printed: ... + t_1[(1-t_2) b[0,1,t_3]] + t_2 b[1,1,t_3]",
          section=S38, printed="explicit cubic blossom", where="line 2 (bracket closed after b[0,1,t_3])",
          kind=Kind.IDENTITY, statement=sp.Symbol("cubic line 2 printed"), symbols=SYM_CUBIC,
          strategy=_cubic([(CUBIC_L1, CUBIC_L2_PRINTED, "line 2 as printed")]),
          numeric=_cubic_num("line2-printed"), expect=Verdict.REFUTED,
          corrected_by="jaklic2013:cubic/line2-corrected",
          note="As printed the bracket t_1[...] closes after b[0,1,t_3], leaving t_2 b[1,1,t_3] "
               "outside (and a stray ']'); the term t_2 b[1,1,t_3] must be multiplied by t_1."),
    claim(label="cubic/line2-corrected",
          title="line 2 corrected: ... + t_1[(1-t_2) b[0,1,t_3] + "
                "t_2 b[1,1,t_3]]", section=S38, printed="explicit cubic blossom",
          where="line 2, bracket corrected", kind=Kind.IDENTITY, statement=sp.Symbol("cubic line 2"),
          symbols=SYM_CUBIC, strategy=_cubic([(CUBIC_L1, CUBIC_L2, "line 2 corrected")]),
          numeric=_cubic_num("line2"), expect=Verdict.PROVED_FIXED, corrects="jaklic2013:cubic/line2"),
    claim(label="cubic/line3", title="the explicit cubic blossom in b[0,0,0], b[0,0,1], b[0,1,1], b[1,1,1]",
          section=S38, printed="explicit cubic blossom", where="last two lines", kind=Kind.IDENTITY,
          statement=sp.Symbol("cubic line 3"), symbols=SYM_CUBIC,
          strategy=_cubic([(CUBIC_L2, CUBIC_L3, "line 2 -> 3"), (BB(t1, t2, t3), CUBIC_L3, "total"),
                           (BB(0, 0, 1), _b3[1], "b[0,0,1] = b_1"), (BB(0, 1, 1), _b3[2], "b[0,1,1] = b_2")]),
          numeric=_cubic_num("line3"), expect=Verdict.PROVED_FIXED),
    claim(label="cubic/diagonal",
          title="for t_1 = t_2 = t_3 the coefficients are the cubic Bernstein "
                "polynomials", section=S38, printed="explicit cubic blossom",
          where="Opazimo, da za t_1 = t_2 = t_3", kind=Kind.IDENTITY, statement=sp.Symbol("cubic diagonal"),
          symbols=SYM_CUBIC, strategy=_cubic([(CUBIC_DIAG_L, curve(_b3, t1), "diagonal")]),
          numeric=_cubic_num("diag"), expect=Verdict.PROVED_FIXED),
]


CLAIMS: list[Claim] = [*POLAR]
