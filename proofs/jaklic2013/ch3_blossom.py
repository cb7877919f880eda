r"""jaklic2013 Poglavje 3, §3.5 (end) - §3.10: derivatives by de Casteljau points (Izrek 6),
blossoms (Izrek 7, (3.22)-(3.25)), subdivision (3.26), blossom and polar ((3.27)), the cubic
blossom, the matrix form (3.28)-(3.29) (Izrek 8) and degree elevation (3.30)-(3.34)
(Izrek 9, Izrek 10).

Conventions: control points ``b[j]`` are independent symbolic points; the de Casteljau points
are :math:`b_i^k(t) = \sum_{j=0}^k b_{i+j} B_j^k(t)` (3.8) and the forward differences
:math:`\Delta^r b_j = \sum_{i=0}^r \binom{r}{i}(-1)^{r-i} b_{i+j}` (3.18), both from §3.4-3.5.
Blossom values with at most two distinct arguments are proved for all ``n`` through
``blossom/two-values`` (Izrek 5 applied twice); other blossom statements are checked as exact
polynomial identities for each ``n = 1..4`` (``PROVED_FIXED``), the blossom being built by the
generalized de Casteljau algorithm with symbolic points and arguments.

Claims, in the order of this module: ``thm6/swap``, ``thm6/suffices``, ``eq3.21``, ``thm6/r1``,
``blossom/two-values``, ``eq3.22``, ``thm7/proof``, ``thm7/proof-at0``, ``thm7/proof-at1``,
``eq3.23``, ``eq3.23/points``, ``blossom/diagonal``, ``blossom/symmetry``, ``eq3.24``,
``blossom/multiaffine``, ``eq3.25``, ``subdiv/blossom``, ``eq3.26/sum``, ``eq3.26``,
``subdiv/right``, ``subdiv/extrapolation``, ``polar/def/sum``, ``polar/def``, ``polar/line2``,
``polar/line3``, ``eq3.27``, ``polar/t1=0/sums``, ``polar/t1=0``, ``polar/osculating``,
``cubic/line1``, ``cubic/line2`` (as printed: refuted), ``cubic/line2-corrected``,
``cubic/line3``, ``cubic/diagonal``, ``thm8/line2``, ``thm8/line3``, ``thm8/line4``,
``thm8/line5``, ``thm8/line4-5``, ``thm8/line6``, ``eq3.29``, ``eq3.30/step1``, ``eq3.30/coeff``,
``eq3.31``, ``elevation``, ``thm9/base/line1``, ``thm9/base/line2``, ``thm9/base``,
``thm9/step/factorials``, ``thm9/step``, ``thm9/step-ends``, ``thm9``, ``thm9/remark``,
``eq3.34``, ``eq3.34/stirling-rewrite``, ``eq3.34/stirling-sqrt``, ``eq3.34/stirling``, ``thm10``.
"""

from __future__ import annotations

import random
from fractions import Fraction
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
    Points,
    Real,
    Verdict,
    awaiting_kernel,
)
from casteljau.model.outcome import NumericOutcome
from casteljau.strategies.blossom import (
    BlossomFixed,
    DerivativeFixed,
    ExactCheck,
    LimitFixed,
    blossom,
    casteljau_column,
    curve,
    falling_ratio,
    num_blossom,
    num_points,
    pts,
)
from casteljau.strategies.core import SumIdentity, TermIdentity
from casteljau.strategies.rational import AllOf, Argued, Deduction
from casteljau.symbolic.functions import bern, binom
from casteljau.symbolic.linear import LinearDomain

from .common import KEY, b, i, j, k, n, r, src, t

__all__ = ["CLAIMS"]

t1, t2, t3, c, d, s, al = sp.symbols("t1 t2 t3 c d s alpha", real=True)
a_, b_ = sp.symbols("a beta", real=True)
S35, S36, S37, S38, S39, S310 = ("3.5", "3.6", "3.7", "3.8", "3.9", "3.10")
NET = {b: Points(3)}
DEG = (1, 2, 3, 4)


# -- sympy shorthands -------------------------------------------------------------------------


def casteljau_pt(ii: Any, kk: Any, x: Any, q: sp.Symbol = j) -> sp.Expr:
    """The de Casteljau point b_i^k(x) by (3.8)."""
    return sp.Sum(b[ii + q] * bern(q, kk, x), (q, 0, kk))


def delta(rr: Any, jj: Any, q: sp.Symbol = i) -> sp.Expr:
    """Delta^r b_j by (3.18)."""
    return sp.Sum(binom(rr, q) * (-1) ** (rr - q) * b[q + jj], (q, 0, rr))


CURVE = sp.Sum(b[j] * bern(j, n, t), (j, 0, n))


def grid_nr(lo_n: int = 0, lo_r: int = 0) -> Any:
    return lambda m: [{n: a, r: q} for a in range(lo_n, m + 1) for q in range(lo_r, a + 1)]


def grid_ni(hi: Any = lambda a: a, lo: int = 0) -> Any:
    return lambda m: [{n: a, i: q} for a in range(m + 1) for q in range(lo, hi(a) + 1)]


# -- numeric shorthands (mpmath and casteljau.numeric only) -----------------------------------


def P_(S: Any, deg: int | None = None) -> list[tuple]:
    return num_points(S, S.n if deg is None else deg)


def vadd(*terms: tuple[Any, tuple]) -> tuple:
    acc = [mpmath.mpf(0)] * 3
    for w, p in terms:
        for q in range(3):
            acc[q] += w * p[q]
    return tuple(acc)


def nbez(points: list[tuple], x: Any) -> tuple:
    m = len(points) - 1
    return vadd(*[(nm.bernstein(q, m, x), p) for q, p in enumerate(points)])


def ncolumn(points: list[tuple], x: Any, steps: int) -> list[tuple]:
    col = list(points)
    for _ in range(steps):
        col = [vadd((1 - x, col[q]), (x, col[q + 1])) for q in range(len(col) - 1)]
    return col


def ndelta(points: list[tuple], rr: int, jj: int) -> tuple:
    return vadd(*[(nm.binom(rr, q) * (-1) ** (rr - q), points[q + jj]) for q in range(rr + 1)])


def nderiv(points: list[tuple], rr: int, x: Any) -> tuple:
    """d^r/dx^r of the curve from its power form (binomial expansion of (1-x)^(m-q))."""
    m = len(points) - 1
    out = []
    for q in range(m + 1):
        for e in range(m - q + 1):
            deg = q + e
            coef = nm.binom(m, q) * nm.binom(m - q, e) * (-1) ** e
            if deg >= rr:
                fall = 1
                for a in range(rr):
                    fall *= deg - a
                out.append((coef * fall * mpmath.mpf(x) ** (deg - rr), points[q]))
    return vadd(*out) if out else (mpmath.mpf(0),) * 3


def args_of(S: Any, count: int) -> list[Any]:
    """``count`` blossom arguments from the sampled t and s (distinct in general)."""
    return [(S.t * (q + 1) + S.s * (count - q)) / (count + 1) + mpmath.mpf(q) / 7
            for q in range(count)]


def claim(label: str, title: str, section: str, printed: str, where: str, kind: Kind,
          statement: Any, symbols: dict, strategy: Any, numeric: Any, expect: Verdict,
          **kw: Any) -> Claim:
    return Claim(id=f"{KEY}:{label}", title=title, source=src(section, printed, where),
                 kind=kind, statement=statement, symbols=symbols, strategy=strategy,
                 numeric=numeric, expect=expect, **kw)


def eq(lhs: Any, rhs: Any) -> sp.Eq:
    return sp.Eq(lhs, rhs, evaluate=False)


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
    claim("thm6/swap", "proof of Izrek 6: sum_i C(r,i)(-1)^(r-i) b_i^{n-r}(t) = sum_j sum_i ...",
          S35, "proof of Izrek 6", "lines 2-3 of the display (3.8 inserted, sums swapped)",
          Kind.IDENTITY, eq(THM6_L2, THM6_L3), SYM_NR,
          SumIdentity(THM6_L2, THM6_L3, (t,), params=(n, r), param_domain=PD_NR, grid=grid_nr()),
          _thm6_num, Verdict.PROVED_GENERAL, uses=("jaklic2013:thm5",),
          note="b_i^{n-r}(t) written by (3.8) (Izrek 5, thm5); the double sum over b_{i+j} keeps "
               "i as an inner index of the subscript i + j, and the swapped sums are compared "
               "whole over the same rectangle."),
    claim("thm6/suffices", "sum_j Delta^r b_j B_j^{n-r}(t) = Delta^r b_0^{n-r}(t)", S35,
          "proof of Izrek 6", "Dovolj je dokazati ... (first and last line of the display)",
          Kind.IDENTITY, eq(THM6_L4, THM6_L2), SYM_NR,
          SumIdentity(THM6_L4, THM6_L2, (t,), params=(n, r), param_domain=PD_NR, grid=grid_nr()),
          _thm6_num, Verdict.PROVED_GENERAL, uses=("jaklic2013:thm6/swap", "jaklic2013:thm5")),
    claim("eq3.21", "Izrek 6 (3.21): d^r/dt^r b^n(t) = n!/(n-r)! Delta^r b_0^{n-r}(t)", S35,
          "Izrek 6, (3.21)", "derivatives by de Casteljau intermediate points", Kind.IDENTITY,
          eq(sp.Derivative(CURVE, (t, r)), sp.factorial(n) / sp.factorial(n - r) * THM6_L2),
          SYM_NR,
          Argued(Deduction(("jaklic2013:eq3.17", "jaklic2013:thm6/suffices"),
                           "d^r/dt^r b^n = n!/(n-r)! sum_j Delta^r b_j B_j^{n-r} (3.17) "
                           "= n!/(n-r)! Delta^r b_0^{n-r}(t) (thm6/suffices, the intermediate "
                           "points by Izrek 5)"),
                 DerivativeFixed(CURVE, sp.factorial(n) / sp.factorial(n - r) * THM6_L2, t, r,
                                 (t,), grid_nr())),
          _eq321_num, Verdict.PROVED_GENERAL,
          uses=("jaklic2013:eq3.17", "jaklic2013:thm6/suffices"),
          note="Exact check: the expanded polynomials differentiated for every n <= max_n and "
               "r <= n (numeric side: power form of the curve, differentiated termwise)."),
    claim("thm6/r1", "r = 1: d/dt b^n(t) = n [b_1^{n-1}(t) - b_0^{n-1}(t)]", S35,
          "after Izrek 6", "V primeru r = 1", Kind.IDENTITY,
          eq(sp.Derivative(CURVE, t),
             n * (casteljau_pt(1, n - 1, t) - casteljau_pt(0, n - 1, t))),
          {**NET, n: Natural(1), t: Interval(0, 1)},
          Argued(SumIdentity(sp.Derivative(CURVE, t),
                             n * (casteljau_pt(1, n - 1, t) - casteljau_pt(0, n - 1, t)), (t,),
                             params=(n,), param_domain=LinearDomain((n,), [n - 1])),
                 DerivativeFixed(CURVE, n * (casteljau_pt(1, n - 1, t) - casteljau_pt(0, n - 1, t)),
                                 t, sp.Integer(1), (t,),
                                 lambda m: [{n: a} for a in range(1, m + 1)])),
          _r1_num, Verdict.PROVED_GENERAL, uses=("jaklic2013:thm5",),
          note="General: the curve differentiated summand by summand, the intermediate points by "
               "(3.8); exact check by differentiating the expanded polynomial at each n."),
]


# ============================================================================================
# §3.6 blossoms: Izrek 7 (3.22), (3.23), diagonal, symmetry, (3.24), multi-affinity, (3.25)
# ============================================================================================


def _bl_syms(extra: dict | None = None) -> dict:
    return {**NET, n: Natural(1), t: Interval(0, 1), s: Interval(0, 1), **(extra or {})}


def _arg_syms(deg: int) -> list[sp.Symbol]:
    return list(sp.symbols(f"u1:{deg + 1}", real=True))


def _two_values(deg: int) -> list:
    p = pts(deg)
    return [(blossom(p, [t] * (deg - q) + [s] * q), curve(casteljau_column(p, [t] * (deg - q)), s),
             f"p = {deg - q}, q = {q}") for q in range(deg + 1)]


def _thm7(deg: int) -> list:
    p = pts(deg)
    return [(blossom(p, [0] * (deg - q) + [1] * q), p[q], f"r = {q}") for q in range(deg + 1)]


def _thm7_proof(deg: int) -> list:
    """sum_i b_i^{n-r}(0) B_i^r(1) = b[0^{n-r}, 1^r] = b_r."""
    p = pts(deg)
    out = []
    for q in range(deg + 1):
        col = casteljau_column(p, [0] * (deg - q))
        lhs = sum(col[a] * sp.binomial(q, a) * 1**a * 0 ** (q - a) for a in range(q + 1))
        out.append((lhs, blossom(p, [0] * (deg - q) + [1] * q), f"r = {q}, first equality"))
        out.append((lhs, p[q], f"r = {q}, = b_r"))
    return out


def _eq323(deg: int) -> list:
    p = pts(deg)
    out = []
    for rr in range(1, deg + 1):
        for ii in range(deg - rr + 1):
            z = deg - rr - ii
            lhs = blossom(p, [0] * z + [t] * rr + [1] * ii)
            rhs = ((1 - t) * blossom(p, [0] * (z + 1) + [t] * (rr - 1) + [1] * ii)
                   + t * blossom(p, [0] * z + [t] * (rr - 1) + [1] * (ii + 1)))
            out.append((lhs, rhs, f"r = {rr}, i = {ii}"))
    return out


def _points323(deg: int) -> list:
    p = pts(deg)
    out = []
    for rr in range(deg + 1):
        col = casteljau_column(p, [t] * rr)
        for ii in range(deg - rr + 1):
            out.append((blossom(p, [0] * (deg - rr - ii) + [t] * rr + [1] * ii), col[ii],
                        f"r = {rr}, i = {ii}"))
    return out


def _diagonal(deg: int) -> list:
    p = pts(deg)
    return [(blossom(p, [t] * deg), curve(p, t), "b[t^<n>] = b^n(t)")]


def _symmetry(deg: int) -> list:
    p, u = pts(deg), _arg_syms(deg)
    base = blossom(p, u)
    out = []
    for q in range(deg - 1):
        v = list(u)
        v[q], v[q + 1] = v[q + 1], v[q]
        out.append((blossom(p, v), base, f"swap arguments {q + 1}, {q + 2}"))
    return out


def _eq324(deg: int) -> list:
    p, u = pts(deg), _arg_syms(deg)
    rest = u[1:]
    lhs = blossom(p, [al * a_ + (1 - al) * b_] + rest)
    rhs = al * blossom(p, [a_] + rest) + (1 - al) * blossom(p, [b_] + rest)
    return [(lhs, rhs, "first argument, beta = 1 - alpha")]


def _multiaffine(deg: int) -> list:
    p, u = pts(deg), _arg_syms(deg)
    out = []
    for q in range(deg):
        def at(x: sp.Expr, q: int = q) -> sp.Expr:
            return blossom(p, u[:q] + [x] + u[q + 1:])

        out.append((at(al * a_ + (1 - al) * b_), al * at(a_) + (1 - al) * at(b_),
                    f"argument {q + 1}"))
    return out


A_, B_ = sp.symbols("a b", real=True)  # the interval [a, b] of (3.25)


def _interval_blossom(p: list, args: list) -> sp.Expr:
    return blossom(p, [(x - A_) / (B_ - A_) for x in args])


def _eq325(deg: int) -> list:
    p = pts(deg)
    out = [(sp.cancel(_interval_blossom(p, [A_] * (deg - q) + [B_] * q)), p[q], f"i = {q}")
           for q in range(deg + 1)]
    out.append((sp.cancel(_interval_blossom(p, [t] * deg)),
                sp.cancel(curve(p, (t - A_) / (B_ - A_))), "diagonal on [a, b]"))
    return out


def _bl_num(fn: Any) -> Any:
    """Numeric encoding for a blossom claim: ``fn(points, S) -> (lhs, rhs)``."""
    return lambda S: fn(P_(S), S)


def _num_thm7(p: list, S: Any) -> tuple:
    m = len(p) - 1
    return num_blossom(p, [0] * (m - S.r) + [1] * S.r), p[S.r]


def _num_thm7_proof(p: list, S: Any) -> tuple:
    m, rr = len(p) - 1, S.r
    col = ncolumn(p, 0, m - rr)
    return nbez(col, 1), p[rr]


def _num_eq323(p: list, S: Any) -> tuple:
    m, rr = len(p) - 1, max(S.r, 1)
    ii = min(S.i, m - rr)
    z = m - rr - ii
    lhs = num_blossom(p, [0] * z + [S.t] * rr + [1] * ii)
    rhs = vadd((1 - S.t, num_blossom(p, [0] * (z + 1) + [S.t] * (rr - 1) + [1] * ii)),
               (S.t, num_blossom(p, [0] * z + [S.t] * (rr - 1) + [1] * (ii + 1))))
    return lhs, rhs


def _num_points323(p: list, S: Any) -> tuple:
    m, rr = len(p) - 1, S.r
    ii = min(S.i, m - rr)
    return num_blossom(p, [0] * (m - rr - ii) + [S.t] * rr + [1] * ii), ncolumn(p, S.t, rr)[ii]


def _num_sym(p: list, S: Any) -> tuple:
    m = len(p) - 1
    u = args_of(S, m)
    return num_blossom(p, u), num_blossom(p, list(reversed(u)))


def _num_aff(p: list, S: Any, q: int = 0) -> tuple:
    m = len(p) - 1
    u = args_of(S, m)
    x, y, w = S.t, S.s + 2, S.alpha
    q = min(q, m - 1)

    def at(z: Any) -> tuple:
        return num_blossom(p, u[:q] + [z] + u[q + 1:])

    return at(w * x + (1 - w) * y), vadd((w, at(x)), (1 - w, at(y)))


def _num_325(p: list, S: Any) -> tuple:
    m = len(p) - 1
    lo, hi = S.s - 1, S.s + 2
    q = min(S.r, m)
    args = [(x - lo) / (hi - lo) for x in [lo] * (m - q) + [hi] * q]
    return num_blossom(p, args), p[q]


SYM_R = {r: IndexRange(0, n)}
SYM_RI = {r: IndexRange(0, n), i: IndexRange(0, n)}

BLOSSOM = [
    claim("blossom/two-values", "b[x^<p>, y^<q>] = sum_m b_m^p(x) B_m^q(y) (p + q = n; the "
          "generalized de Casteljau algorithm with the p steps at x first)", S36, "§3.6",
          "the blossom by the generalized de Casteljau algorithm (3.23)", Kind.IDENTITY,
          sp.Symbol("b[x^{<p>}, y^{<q>}] = sum_m b_m^p(x) B_m^q(y)"), _bl_syms(SYM_R),
          Argued(Deduction(("jaklic2013:thm5",),
                           "the first p columns of the generalized algorithm, all at x, are the "
                           "de Casteljau columns b_m^p(x) (Izrek 5); the remaining q steps, all "
                           "at y, are the de Casteljau algorithm of degree q on the points "
                           "b_0^p(x), ..., b_q^p(x), whose result is sum_m b_m^p(x) B_m^q(y) "
                           "(Izrek 5 with i = 0, r = q)"),
                 BlossomFixed(_two_values, DEG)),
          _bl_num(lambda p, S: (num_blossom(p, [S.t] * (len(p) - 1 - S.r) + [S.s] * S.r),
                                nbez(ncolumn(p, S.t, len(p) - 1 - S.r), S.s))),
          Verdict.PROVED_GENERAL, uses=("jaklic2013:thm5",),
          latex=r"\mathbf{b}[x^{\langle p\rangle}, y^{\langle q\rangle}] = \sum_{m=0}^q "
                r"\mathbf{b}_m^p(x) B_m^q(y)",
          note="The lemma behind the blossom values with two distinct arguments (Izrek 7, "
               "(3.26), the polar); exact check by the generalized de Casteljau algorithm for "
               "n = 1..4 and every split p + q = n (symbolic x, y)."),
    claim("eq3.22", "Izrek 7 (3.22): b_r = b[0^<n-r>, 1^<r>]", S36, "Izrek 7, (3.22)",
          "Bézier points as blossom values", Kind.IDENTITY,
          eq(b[r], sp.Function("b")(sp.Symbol("0^{<n-r>}"), sp.Symbol("1^{<r>}"))),
          _bl_syms(SYM_R),
          Argued(Deduction(("jaklic2013:blossom/two-values", "jaklic2013:thm7/proof"),
                           "b[0^<n-r>, 1^<r>] = sum_i b_i^{n-r}(0) B_i^r(1) (blossom/two-values "
                           "with x = 0, y = 1) = b_r (thm7/proof)"),
                 BlossomFixed(_thm7, DEG)),
          _bl_num(_num_thm7), Verdict.PROVED_GENERAL,
          uses=("jaklic2013:blossom/two-values", "jaklic2013:thm7/proof"),
          latex=r"\mathbf{b}_r = \mathbf{b}[0^{\langle n-r\rangle}, 1^{\langle r\rangle}]",
          note="Exact check: the blossom of a degree-n curve for n = 1..4."),
    claim("thm7/proof", "proof of Izrek 7: sum_i b_i^{n-r}(0) B_i^r(1) = b[0^<n-r>,1^<r>] = b_r",
          S36, "proof of Izrek 7", "the displayed equation", Kind.IDENTITY,
          eq(sp.Sum(casteljau_pt(i, n - r, 0) * bern(i, r, 1), (i, 0, r)), b[r]),
          _bl_syms(SYM_R),
          Argued(SumIdentity(sp.Sum(casteljau_pt(i, n - r, 0) * bern(i, r, 1), (i, 0, r)), b[r], (),
                             params=(n, r), param_domain=PD_NR, grid=grid_nr()),
                 BlossomFixed(_thm7_proof, DEG)),
          _bl_num(_num_thm7_proof), Verdict.PROVED_GENERAL,
          uses=("jaklic2013:thm7/proof-at0", "jaklic2013:thm7/proof-at1"),
          note="All n, r: B_i^r(1) leaves i = r, B_j^{n-r}(0) leaves j = 0 (zero convention); the "
               "equality with the blossom value is blossom/two-values (eq3.22)."),
    claim("thm7/proof-at0", "at t = 0 the de Casteljau points are the control points: "
          "b_i^{n-r}(0) = b_i", S36, "proof of Izrek 7",
          "pri t = 0 se kontrolne točke ohranjajo", Kind.IDENTITY,
          eq(casteljau_pt(i, n - r, 0), b[i]),
          {**NET, n: Natural(0), r: IndexRange(0, n), i: IndexRange(0, r)},
          SumIdentity(casteljau_pt(i, n - r, 0), b[i], (), params=(n, r, i),
                    param_domain=LinearDomain((n, r, i), [n, r, n - r, i, r - i]),
                    grid=lambda m: [{n: a, r: q, i: e} for a in range(m + 1)
                                    for q in range(a + 1) for e in range(q + 1)]),
          lambda S: (ncolumn(P_(S), 0, S.n - S.r)[S.i], P_(S)[S.i]), Verdict.PROVED_GENERAL),
    claim("thm7/proof-at1", "sum_{i=0}^r b_i B_i^r(1) = b_r", S36, "proof of Izrek 7",
          "the curve of degree r at parameter 1", Kind.IDENTITY,
          eq(sp.Sum(b[i] * bern(i, r, 1), (i, 0, r)), b[r]),
          {**NET, n: Natural(0), r: IndexRange(0, n)},
          SumIdentity(sp.Sum(b[i] * bern(i, r, 1), (i, 0, r)), b[r], (), params=(r,)),
          lambda S: (nbez(P_(S, S.r), 1), P_(S, S.r)[S.r]), Verdict.PROVED_GENERAL),
    claim("eq3.23", "(3.23): the de Casteljau algorithm in blossom form", S36, "(3.23)",
          "b[0^<n-r-i>, t^<r>, 1^<i>] = (1-t) b[0^<n-r-i+1>, ...] + t b[..., 1^<i+1>]",
          Kind.IDENTITY, sp.Symbol("(3.23)"), _bl_syms(SYM_RI), BlossomFixed(_eq323, DEG),
          _bl_num(_num_eq323), Verdict.PROVED_FIXED,
          latex=r"\mathbf{b}[0^{\langle n-r-i\rangle}, t^{\langle r\rangle}, 1^{\langle i\rangle}]"
                r" = (1-t)\mathbf{b}[0^{\langle n-r-i+1\rangle}, t^{\langle r-1\rangle}, "
                r"1^{\langle i\rangle}] + t\mathbf{b}[0^{\langle n-r-i\rangle}, "
                r"t^{\langle r-1\rangle}, 1^{\langle i+1\rangle}]",
          note="Exact for n = 1..4, all r >= 1 and i <= n - r."),
    claim("eq3.23/points", "the de Casteljau points are blossom values: "
          "b_i^r(t) = b[0^<n-r-i>, t^<r>, 1^<i>]", S36, "(3.23)",
          "(3.7) in blossom form (the identification behind (3.23))", Kind.IDENTITY,
          sp.Symbol("b_i^r(t) = b[0^{n-r-i}, t^r, 1^i]"), _bl_syms(SYM_RI),
          BlossomFixed(_points323, DEG), _bl_num(_num_points323), Verdict.PROVED_FIXED,
          latex=r"\mathbf{b}_i^r(t) = \mathbf{b}[0^{\langle n-r-i\rangle}, t^{\langle r\rangle},"
                r" 1^{\langle i\rangle}]",
          note="Exact for n = 1..4, all r and i <= n - r."),
    claim("blossom/diagonal", "diagonal property: b[t^<n>] = b^n(t)", S36, "after (3.23)",
          "diagonalna lastnost", Kind.IDENTITY, sp.Symbol("b[t^{<n>}] = b^n(t)"), _bl_syms(),
          Argued(Deduction(("jaklic2013:blossom/two-values", "jaklic2013:thm5"),
                           "b[t^<n>] is blossom/two-values with p = n, q = 0: b_0^n(t) B_0^0 = "
                           "b_0^n(t) = b^n(t) (Izrek 5 at i = 0, r = n)"),
                 BlossomFixed(_diagonal, DEG)),
          _bl_num(lambda p, S: (num_blossom(p, [S.t] * (len(p) - 1)), nbez(p, S.t))),
          Verdict.PROVED_GENERAL, latex=r"\mathbf{b}[t^{\langle n\rangle}] = \mathbf{b}^n(t)",
          note="Exact check for n = 1..4."),
    claim("blossom/symmetry", "the blossom is symmetric in its arguments", S36, "after (3.23)",
          "Razcvet je simetrična funkcija svojih argumentov", Kind.IDENTITY,
          sp.Symbol("b[t_{pi(1)},...,t_{pi(n)}] = b[t_1,...,t_n]"), _bl_syms(),
          BlossomFixed(_symmetry, DEG), _bl_num(_num_sym), Verdict.PROVED_FIXED,
          latex=r"\mathbf{b}[t_{\pi(1)},\dots,t_{\pi(n)}] = \mathbf{b}[t_1,\dots,t_n]",
          note="Exact for n = 1..4 (adjacent transpositions generate all permutations). The text "
               "derives it from Menelaus' theorem (2.11), (2.12); here it is checked directly."),
    claim("eq3.24", "(3.24): the blossom is affine in its first argument", S36, "(3.24)",
          "Za alpha + beta = 1", Kind.IDENTITY, sp.Symbol("(3.24)"),
          _bl_syms({sp.Symbol("alpha", real=True): Real()}), BlossomFixed(_eq324, DEG),
          _bl_num(_num_aff), Verdict.PROVED_FIXED,
          latex=r"\mathbf{b}[\alpha r + \beta s, t_2, \dots, t_n] = \alpha\mathbf{b}[r, t_2, "
                r"\dots, t_n] + \beta\mathbf{b}[s, t_2, \dots, t_n],\ \alpha+\beta=1",
          note="Exact for n = 1..4 with symbolic alpha, r, s, t_2..t_n (beta = 1 - alpha)."),
    claim("blossom/multiaffine", "the blossom is affine in each argument", S36, "after (3.24)",
          "razcvet je afina preslikava v vseh svojih argumentih", Kind.IDENTITY,
          sp.Symbol("multi-affine"), _bl_syms({sp.Symbol("alpha", real=True): Real()}),
          BlossomFixed(_multiaffine, DEG),
          _bl_num(lambda p, S: _num_aff(p, S, q=len(p) - 1)), Verdict.PROVED_FIXED,
          latex=r"\mathbf{b}[\dots, \alpha r + \beta s, \dots] = \alpha\mathbf{b}[\dots, r, "
                r"\dots] + \beta\mathbf{b}[\dots, s, \dots]",
          note="Exact for n = 1..4, each argument position."),
    claim("eq3.25", "(3.25): on [a, b] the Bézier points are b_i = b[a^<n-i>, b^<i>]", S36,
          "(3.25)", "razcvet krivulje nad intervalom [a, b]", Kind.IDENTITY,
          sp.Symbol("(3.25)"), _bl_syms(SYM_R), BlossomFixed(_eq325, DEG, (B_ - A_,)), _bl_num(_num_325),
          Verdict.PROVED_FIXED,
          latex=r"\mathbf{b}_i = \mathbf{b}[a^{\langle n-i\rangle}, b^{\langle i\rangle}]",
          note="The generalized de Casteljau algorithm over [a, b] uses the local parameter "
               "(u-a)/(b-a); exact rational-function identities for n = 1..4 with symbolic a, b "
               "(and the diagonal over [a, b])."),
]


# ============================================================================================
# §3.7 subdivision (3.26), extrapolation
# ============================================================================================


def _subdiv(deg: int) -> list:
    p = pts(deg)
    cs = [blossom(p, [0] * (deg - q) + [c] * q) for q in range(deg + 1)]
    return [(curve(cs, s), curve(p, c * s), "the polygon c_i describes b on [0, c]")]


def _eq326(deg: int) -> list:
    p = pts(deg)
    return [(blossom(p, [0] * (deg - q) + [c] * q), casteljau_column(p, [c] * q)[0],
             f"j = {q}") for q in range(deg + 1)]


def _right(deg: int) -> list:
    p = pts(deg)
    ds = [casteljau_column(p, [c] * (deg - q))[q] for q in range(deg + 1)]
    out = [(ds[q], blossom(p, [c] * (deg - q) + [1] * q), f"d_{q} = b[c^<n-{q}>, 1^<{q}>]")
           for q in range(deg + 1)]
    out.append((curve(ds, s), curve(p, c + (1 - c) * s), "the polygon describes b on [c, 1]"))
    return out


def _extra(deg: int) -> list:
    p = pts(deg)
    ds = [blossom(p, [1] * (deg - q) + [d] * q) for q in range(deg + 1)]
    out = [(ds[q], casteljau_column(p, [d] * q)[deg - q], f"j = {q}") for q in range(deg + 1)]
    out.append((curve(ds, s), curve(p, 1 + (d - 1) * s), "the polygon describes b on [1, d]"))
    return out


SYM_C = {c: Interval(0, 1)}

EQ326_SUM = sp.Sum(casteljau_pt(i, n - j, 0, q=k) * bern(i, j, c), (i, 0, j))
SUBDIV = [
    claim("subdiv/blossom", "c_i = b[0^<n-i>, c^<i>] is the Bézier polygon of b on [0, c]", S37,
          "§3.7", "c_i = b[0^{<n-i>}, c^{<i>}]", Kind.IDENTITY,
          sp.Symbol("sum c_i B_i^n(s) = b^n(c s)"), _bl_syms(SYM_C), BlossomFixed(_subdiv, DEG),
          _bl_num(lambda p, S: (nbez([num_blossom(p, [0] * (len(p) - 1 - q) + [S.c] * q)
                                      for q in range(len(p))], S.s), nbez(p, S.c * S.s))),
          Verdict.PROVED_FIXED,
          latex=r"\sum_i \mathbf{c}_i B_i^n(s) = \mathbf{b}^n(cs),\ \mathbf{c}_i = "
                r"\mathbf{b}[0^{\langle n-i\rangle}, c^{\langle i\rangle}]",
          note="Exact for n = 1..4 with symbolic c and s."),
    claim("eq3.26/sum", "sum_i b_i^{n-j}(0) B_i^j(c) = b_0^j(c)", S37, "(3.26)",
          "b[0^<n-j>, c^<j>] through blossom/two-values", Kind.IDENTITY,
          eq(EQ326_SUM, casteljau_pt(0, j, c, q=k)), _bl_syms({**SYM_C, j: IndexRange(0, n)}),
          SumIdentity(EQ326_SUM, casteljau_pt(0, j, c, q=k), (c,), params=(n, j),
                      param_domain=LinearDomain((n, j), [n, j, n - j]),
                      grid=lambda m: [{n: a, j: q} for a in range(m + 1) for q in range(a + 1)]),
          _bl_num(lambda p, S: (nbez(ncolumn(p, 0, len(p) - 1 - S.j), S.c),
                                ncolumn(p, S.c, S.j)[0])),
          Verdict.PROVED_GENERAL, uses=("jaklic2013:thm7/proof-at0",)),
    claim("eq3.26", "(3.26): c_j = b_0^j(c)", S37, "(3.26)", "formula delitve", Kind.IDENTITY,
          eq(sp.Symbol("c_j"), casteljau_pt(0, j, c, q=k)), _bl_syms({**SYM_C, j: IndexRange(0, n)}),
          Argued(Deduction(("jaklic2013:blossom/two-values", "jaklic2013:eq3.26/sum"),
                           "c_j = b[0^<n-j>, c^<j>] = sum_i b_i^{n-j}(0) B_i^j(c) "
                           "(blossom/two-values with x = 0, y = c) = b_0^j(c) (eq3.26/sum)"),
                 BlossomFixed(_eq326, DEG)),
          _bl_num(lambda p, S: (num_blossom(p, [0] * (len(p) - 1 - S.j) + [S.c] * S.j),
                                ncolumn(p, S.c, S.j)[0])),
          Verdict.PROVED_GENERAL, uses=("jaklic2013:subdiv/blossom", "jaklic2013:eq3.26/sum"),
          note="c_j is the blossom value b[0^<n-j>, c^<j>] (subdiv/blossom); exact check by the "
               "blossom of a degree-n curve for n = 1..4."),
    claim("subdiv/right", "the polygon on [c, 1] is b_j^{n-j}(c)", S37, "after (3.26)",
          "Zaradi simetrije ... b_i^{n-j}(c)", Kind.IDENTITY,
          sp.Symbol("d_j = b_j^{n-j}(c)"), _bl_syms(SYM_C), BlossomFixed(_right, DEG),
          _bl_num(lambda p, S: (nbez([ncolumn(p, S.c, len(p) - 1 - q)[q] for q in range(len(p))],
                                     S.s), nbez(p, S.c + (1 - S.c) * S.s))),
          Verdict.PROVED_FIXED,
          latex=r"\mathbf{d}_j = \mathbf{b}_j^{n-j}(c) = \mathbf{b}[c^{\langle n-j\rangle}, "
                r"1^{\langle j\rangle}]",
          note="Printed b_i^{n-j}(c) mixes the indices i and j; read as b_j^{n-j}(c) (the only "
               "reading with n+1 points). Exact for n = 1..4."),
    claim("subdiv/extrapolation", "extrapolation to [1, d]: d_j = b[1^<n-j>, d^<j>] = "
          "b_{n-j}^j(d)", S37, "§3.7", "ekstrapolacija", Kind.IDENTITY,
          sp.Symbol("d_j = b[1^{n-j}, d^j] = b_{n-j}^j(d)"), _bl_syms({d: Real()}),
          BlossomFixed(_extra, DEG),
          _bl_num(lambda p, S: (nbez([num_blossom(p, [1] * (len(p) - 1 - q) + [S.d] * q)
                                      for q in range(len(p))], S.s),
                                nbez(p, 1 + (S.d - 1) * S.s))),
          Verdict.PROVED_FIXED,
          latex=r"\mathbf{d}_j = \mathbf{b}[1^{\langle n-j\rangle}, d^{\langle j\rangle}] = "
                r"\mathbf{b}_{n-j}^j(d)",
          note="Both equalities and that the polygon describes the curve on [1, d]; exact for "
               "n = 1..4 with symbolic d."),
]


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
    claim("polar/def/sum", "sum_i b_i^1(t_1) B_i^{n-1}(t) = sum_i ((1-t_1) b_i + t_1 b_{i+1}) "
          "B_i^{n-1}(t)", S38, "§3.8", "b[t_1, t^<n-1>] through blossom/two-values",
          Kind.IDENTITY, eq(POLAR_SUM, POLAR_L1), SYM_P,
          SumIdentity(POLAR_SUM, POLAR_L1, (t, t1), params=(n,),
                      param_domain=LinearDomain((n,), [n - 1]), min_n=1),
          lambda S: (_polar_l1_num(S), _polar_l1_num(S)), Verdict.PROVED_GENERAL,
          note="(3.8) for r = 1: b_i^1(t_1) = (1-t_1) b_i + t_1 b_{i+1}."),
    claim("polar/def", "first polar: p_1(t) = b[t_1, t^<n-1>] (one de Casteljau step at t_1)",
          S38, "§3.8", "p_1(t) = b[t_1, t^{<n-1>}]", Kind.IDENTITY,
          eq(sp.Symbol("b[t_1, t^{<n-1>}]"), POLAR_L1), SYM_P,
          Argued(Deduction(("jaklic2013:blossom/two-values", "jaklic2013:polar/def/sum"),
                           "b[t_1, t^<n-1>] = sum_i b_i^1(t_1) B_i^{n-1}(t) (blossom/two-values "
                           "with x = t_1, p = 1, y = t) = the printed sum (polar/def/sum)"),
                 BlossomFixed(_polar_def, DEG)),
          lambda S: (num_blossom(P_(S), [S.t1] + [S.t] * (S.n - 1)), _polar_l1_num(S)),
          Verdict.PROVED_GENERAL, note="Exact check for n = 1..4."),
    claim("polar/line2", "p_1(t): adding and subtracting b_i^1(t)", S38, "derivation of (3.27)",
          "first = second line", Kind.IDENTITY, eq(POLAR_L1, POLAR_L2), SYM_P,
          SumIdentity(POLAR_L1, POLAR_L2, (t, t1), params=(n,), param_domain=LinearDomain((n,), [n - 1]),
                    min_n=1),
          lambda S: (_polar_l1_num(S), _polar_l2_num(S)), Verdict.PROVED_GENERAL,
          note="Proved for all n >= 1 with the blocks of each point merged."),
    claim("polar/line3", "(1-t_1)b_i + t_1 b_{i+1} - b_i^1(t) = (t_1 - t)(b_{i+1} - b_i), summed",
          S38, "derivation of (3.27)", "second = third line", Kind.IDENTITY,
          eq(POLAR_L2, POLAR_L3), SYM_P,
          SumIdentity(POLAR_L2, POLAR_L3, (t, t1), params=(n,), param_domain=LinearDomain((n,), [n - 1]),
                    min_n=1),
          lambda S: (_polar_l1_num(S), _polar_l3_num(S)), Verdict.PROVED_GENERAL,
          note="Proved for all n >= 1 (merged blocks)."),
    claim("eq3.27", "(3.27): p_1(t) = b^n(t) + (t_1 - t)/n d/dt b^n(t)", S38, "(3.27)",
          "the first polar through the derivative", Kind.IDENTITY,
          eq(POLAR_L1, CURVE + (t1 - t) / n * sp.Derivative(CURVE, t)), SYM_P,
          Argued(SumIdentity(POLAR_L1, CURVE + (t1 - t) / n * sp.Derivative(CURVE, t), (t, t1),
                             params=(n,), param_domain=LinearDomain((n,), [n - 1]), min_n=1),
                 BlossomFixed(_eq327, DEG)),
          lambda S: (_polar_l1_num(S), vadd((1, nbez(P_(S), S.t)),
                                            ((S.t1 - S.t) / S.n, nderiv(P_(S), 1, S.t)))),
          Verdict.PROVED_GENERAL, uses=("jaklic2013:polar/line3", "jaklic2013:thm6/r1"),
          note="All n >= 1: the derivative taken summand by summand, the blocks of each point "
               "merged (the printed route polar/line2, polar/line3 is proved separately). "
               "Geometrically: p_1(t) lies on the tangent of b^n at b^n(t)."),
    claim("polar/t1=0/sums", "sum_i b_i^1(0) B_i^{n-1}(t) = sum_{i<n} b_i B_i^{n-1}(t) and "
          "sum_i b_i^1(1) B_i^{n-1}(t) = sum_{i<n} b_{i+1} B_i^{n-1}(t)", S38, "§3.8",
          "V primeru t_1 = 0 ... Podobno", Kind.IDENTITY,
          sp.And(eq(POLAR_SUM.subs(t1, 0), CURVE_LOW), eq(POLAR_SUM.subs(t1, 1), CURVE_HIGH)), SYM_P,
          AllOf((SumIdentity(POLAR_SUM.subs(t1, 0), CURVE_LOW, (t,), params=(n,),
                             param_domain=LinearDomain((n,), [n - 1]), min_n=1),
                 SumIdentity(POLAR_SUM.subs(t1, 1), CURVE_HIGH, (t,), params=(n,),
                             param_domain=LinearDomain((n,), [n - 1]), min_n=1))),
          lambda S: (nbez(ncolumn(P_(S), 0, 1), S.t) + nbez(ncolumn(P_(S), 1, 1), S.t),
                     nbez(P_(S)[:-1], S.t) + nbez(P_(S)[1:], S.t)), Verdict.PROVED_GENERAL),
    claim("polar/t1=0", "b[0, t^<n-1>] has polygon b_0..b_{n-1}; b[1, t^<n-1>] has b_1..b_n",
          S38, "§3.8", "V primeru t_1 = 0 ... Podobno", Kind.IDENTITY,
          sp.Symbol("b[0,t^{<n-1>}] = sum_{i<n} b_i B_i^{n-1}(t)"), SYM_P,
          Argued(Deduction(("jaklic2013:blossom/two-values", "jaklic2013:polar/t1=0/sums"),
                           "blossom/two-values with x = 0 (resp. 1), p = 1, y = t, and "
                           "polar/t1=0/sums"),
                 BlossomFixed(_t1_ends, DEG)),
          lambda S: (num_blossom(P_(S), [0] + [S.t] * (S.n - 1))
                     + num_blossom(P_(S), [1] + [S.t] * (S.n - 1)),
                     nbez(P_(S)[:-1], S.t) + nbez(P_(S)[1:], S.t)),
          Verdict.PROVED_GENERAL, note="Both statements; exact check for n = 1..4."),
    claim("polar/osculating", "cubic: the polar p_1 lies in the osculating plane at b(t_1)",
          S38, "§3.8", "polara p_1 leži v pritisnjeni ravnini", Kind.IDENTITY,
          sp.Symbol("det[p_1(t) - b(t_1), b'(t_1), b''(t_1)] = 0"),
          {**NET, n: Natural(3), t: Interval(0, 1), t1: Interval(0, 1)},
          BlossomFixed(_osculating, (3,)), _osc_num, Verdict.PROVED_FIXED,
          note="n = 3 with points of R^3 (12 coordinates symbolic): the determinant expands to 0. "
               "The further statement that b[t_1, t_2, t_3] is the intersection of three "
               "osculating planes is not encoded."),
    claim("cubic/line1", "b[t_1,t_2,t_3] = (1-t_1) b[0,t_2,t_3] + t_1 b[1,t_2,t_3]", S38,
          "explicit cubic blossom", "line 1", Kind.IDENTITY,
          sp.Symbol("cubic line 1"), SYM_CUBIC, _cubic([(BB(t1, t2, t3), CUBIC_L1, "line 1")]),
          _cubic_num("line1"), Verdict.PROVED_FIXED),
    claim("cubic/line2", "line 2 as printed: ... + t_1[(1-t_2) b[0,1,t_3]] + t_2 b[1,1,t_3]",
          S38, "explicit cubic blossom", "line 2 (bracket closed after b[0,1,t_3])",
          Kind.IDENTITY, sp.Symbol("cubic line 2 printed"), SYM_CUBIC,
          _cubic([(CUBIC_L1, CUBIC_L2_PRINTED, "line 2 as printed")]),
          _cubic_num("line2-printed"), Verdict.REFUTED,
          corrected_by="jaklic2013:cubic/line2-corrected",
          note="As printed the bracket t_1[...] closes after b[0,1,t_3], leaving t_2 b[1,1,t_3] "
               "outside (and a stray ']'); the term t_2 b[1,1,t_3] must be multiplied by t_1."),
    claim("cubic/line2-corrected", "line 2 corrected: ... + t_1[(1-t_2) b[0,1,t_3] + "
          "t_2 b[1,1,t_3]]", S38, "explicit cubic blossom", "line 2, bracket corrected",
          Kind.IDENTITY, sp.Symbol("cubic line 2"), SYM_CUBIC,
          _cubic([(CUBIC_L1, CUBIC_L2, "line 2 corrected")]), _cubic_num("line2"),
          Verdict.PROVED_FIXED, corrects="jaklic2013:cubic/line2"),
    claim("cubic/line3", "the explicit cubic blossom in b[0,0,0], b[0,0,1], b[0,1,1], b[1,1,1]",
          S38, "explicit cubic blossom", "last two lines", Kind.IDENTITY,
          sp.Symbol("cubic line 3"), SYM_CUBIC,
          _cubic([(CUBIC_L2, CUBIC_L3, "line 2 -> 3"), (BB(t1, t2, t3), CUBIC_L3, "total"),
                  (BB(0, 0, 1), _b3[1], "b[0,0,1] = b_1"), (BB(0, 1, 1), _b3[2], "b[0,1,1] = b_2")]),
          _cubic_num("line3"), Verdict.PROVED_FIXED),
    claim("cubic/diagonal", "for t_1 = t_2 = t_3 the coefficients are the cubic Bernstein "
          "polynomials", S38, "explicit cubic blossom", "Opazimo, da za t_1 = t_2 = t_3",
          Kind.IDENTITY, sp.Symbol("cubic diagonal"), SYM_CUBIC,
          _cubic([(CUBIC_DIAG_L, curve(_b3, t1), "diagonal")]), _cubic_num("diag"),
          Verdict.PROVED_FIXED),
]


# ============================================================================================
# §3.9 matrix form: Izrek 8 (3.29)
# ============================================================================================

_kk = sp.Symbol("kk", integer=True)
M8 = [
    bern(i, n, t),
    binom(n, i) * t**i * sp.Sum(binom(n - i, _kk) * (-1) ** (n - i - _kk) * t ** (n - i - _kk),
                                (_kk, 0, n - i)),
    sp.Sum(binom(n, i) * binom(n - i, _kk) * (-1) ** (n - i - _kk) * t ** (n - _kk), (_kk, 0, n - i)),
    sp.Sum(binom(n, i) * binom(n - i, n - j) * (-1) ** (j - i) * t**j, (j, i, n)),
    sp.Sum(binom(n, j) * binom(j, i) * (-1) ** (j - i) * t**j, (j, i, n)),
    sp.Sum(binom(n, j) * binom(j, i) * (-1) ** (j - i) * t**j, (j, 0, n)),
]
SYM_M = {n: Natural(0), i: IndexRange(0, n), t: Interval(0, 1)}


def _m_num(q: int) -> Any:
    def val(S: Any) -> Any:
        nn, ii, x = S.n, S.i, S.t
        if q == 0:
            return nm.bernstein(ii, nn, x)
        if q in (1, 2):
            return sum(nm.binom(nn, ii) * nm.binom(nn - ii, e) * (-1) ** (nn - ii - e)
                       * x ** (nn - e) for e in range(nn - ii + 1))
        if q == 3:
            return sum(nm.binom(nn, ii) * nm.binom(nn - ii, nn - e) * (-1) ** (e - ii) * x**e
                       for e in range(ii, nn + 1))
        return sum(nm.binom(nn, e) * nm.binom(e, ii) * (-1) ** (e - ii) * x**e
                   for e in range(0, nn + 1))

    return val


def _mline(q: int, label: str, where: str, general: bool = False) -> Claim:
    """A line of the proof of Izrek 8; ``general``: the two sums agree summand by summand (the
    kernel compares point-free sums with symbolic bounds term by term, for all n, i)."""
    return claim(label, f"proof of Izrek 8, line {q} = line {q + 1}", S39, "proof of Izrek 8",
                 where, Kind.IDENTITY, eq(M8[q - 1], M8[q]), SYM_M,
                 SumIdentity(M8[q - 1], M8[q], (t,), params=(n, i), general=False,
                           param_domain=LinearDomain((n, i), [n, i, n - i]), grid=grid_ni()),
                 lambda S, q=q: (_m_num(q - 1)(S), _m_num(q)(S)),
                 Verdict.PROVED_GENERAL if general else Verdict.PROVED_FIXED,
                 note="Summand by summand: proved for all n and i by the kernel." if general else
                      "A sum over monomials that does not agree summand by summand (a binomial "
                      "expansion, a reflection of the index) is outside the kernel's sum method; "
                      "exact for all n <= max_n and i <= n.")


MATRIX = [
    _mline(1, "thm8/line2", "binomial expansion of (1-t)^{n-i}"),
    _mline(2, "thm8/line3", "t^i taken into the sum", general=True),
    _mline(3, "thm8/line4", "re-indexed by j = n - k"),
    claim("thm8/line5", "C(n,i) C(n-i,n-j) = C(n,j) C(j,i)", S39, "proof of Izrek 8",
          "line 4 = line 5 (the coefficients)", Kind.IDENTITY,
          eq(binom(n, i) * binom(n - i, n - j), binom(n, j) * binom(j, i)),
          {n: Natural(0), i: IndexRange(0, n), j: IndexRange(i, n)},
          TermIdentity(binom(n, i) * binom(n - i, n - j), binom(n, j) * binom(j, i),
                       LinearDomain((n, i, j), [n, i, n - i, j - i, n - j])),
          lambda S: (nm.to_mpf(nm.binom(S.n, S.i) * nm.binom(S.n - S.i, S.n - S.j)),
                     nm.to_mpf(nm.binom(S.n, S.j) * nm.binom(S.j, S.i))),
          Verdict.PROVED_GENERAL),
    _mline(4, "thm8/line4-5", "line 4 = line 5 as sums", general=True),
    _mline(5, "thm8/line6", "the range extended to j = 0 (C(j, i) = 0 for j < i)", general=True),
    claim("eq3.29", "Izrek 8 (3.29): B_i^n(t) = sum_j (-1)^{j-i} C(n,j) C(j,i) t^j", S39,
          "Izrek 8, (3.28), (3.29)", "m_ij = (-1)^{j-i} C(n,j) C(j,i)", Kind.IDENTITY,
          eq(M8[0], M8[5]), SYM_M,
          SumIdentity(M8[0], M8[5], (t,), params=(n, i), general=False,
                    param_domain=LinearDomain((n, i), [n, i, n - i]), grid=grid_ni()),
          lambda S: (_m_num(0)(S), _m_num(5)(S)), Verdict.PROVED_FIXED,
          uses=("jaklic2013:thm8/line5",),
          note="Exact for all n <= max_n, i <= n (sums of monomials are outside the sum prover)."),
]


# ============================================================================================
# §3.10 degree elevation (3.30)-(3.32), Izrek 9
# ============================================================================================

E1 = (1 - j / (n + 1)) * b[j] + j / (n + 1) * b[j - 1]  # (3.31)
EL_LHS = sp.Sum(b[j] * binom(n, j) * t**j * (1 - t) ** (n - j), (j, 0, n))
EL_STEP1 = sp.Sum(b[j] * binom(n, j) * (t**j * (1 - t) ** (n - j + 1) + t ** (j + 1) * (1 - t) ** (n - j)),
                  (j, 0, n))
EL_COEFF = sp.Sum((b[j] * binom(n, j) + b[j - 1] * binom(n, j - 1)) * t**j * (1 - t) ** (n + 1 - j),
                  (j, 0, n + 1))
EL_RHS = sp.Sum(E1 * binom(n + 1, j) * t**j * (1 - t) ** (n + 1 - j), (j, 0, n + 1))
SYM_E = {**NET, n: Natural(0), t: Interval(0, 1)}


def _nelev(p: list[tuple]) -> list[tuple]:
    m = len(p) - 1
    out = []
    for q in range(m + 2):
        w = mpmath.mpf(q) / (m + 1)
        terms = []
        if q <= m:
            terms.append((1 - w, p[q]))
        if q >= 1:
            terms.append((w, p[q - 1]))
        out.append(vadd(*terms))
    return out


def _el_num(which: str) -> Any:
    def f(S: Any) -> tuple:
        p, x, m = P_(S), S.t, S.n
        lhs = vadd(*[(nm.binom(m, q) * x**q * (1 - x) ** (m - q), p[q]) for q in range(m + 1)])
        if which == "step1":
            return lhs, vadd(*[(nm.binom(m, q) * (x**q * (1 - x) ** (m - q + 1)
                                                  + x ** (q + 1) * (1 - x) ** (m - q)), p[q])
                               for q in range(m + 1)])
        if which == "coeff":
            terms = []
            for q in range(m + 2):
                w = x**q * (1 - x) ** (m + 1 - q)
                if q <= m:
                    terms.append((nm.binom(m, q) * w, p[q]))
                if q >= 1:
                    terms.append((nm.binom(m, q - 1) * w, p[q - 1]))
            return lhs, vadd(*terms)
        return lhs, nbez(_nelev(p), x)

    return f


SYM_J = {**NET, n: Natural(0), j: IndexRange(0, n + 1)}


def _e1_num(S: Any) -> tuple:
    p, m, q = P_(S), S.n, S.j
    pad = [(mpmath.mpf(0),) * 3]
    ext = pad + list(p) + pad  # b_{-1}, b_{n+1} enter with coefficient 0
    lhs = tuple(nm.binom(m + 1, q) * x for x in _nelev(p)[q])
    return lhs, vadd((nm.binom(m, q), ext[q + 1]), (nm.binom(m, q - 1) if q >= 1 else 0, ext[q]))


# Izrek 9
def thm9_rhs(rr: Any, ii: Any) -> sp.Expr:
    return sp.Sum(b[j] * binom(n, j) * binom(rr, ii - j) / binom(n + rr, ii), (j, 0, n))


def _nthm9(p: list[tuple], rr: int, ii: int) -> tuple:
    m = len(p) - 1
    return vadd(*[(mpmath.mpf(nm.binom(m, q) * nm.binom(rr, ii - q) if 0 <= ii - q <= rr else 0)
                   / nm.binom(m + rr, ii), p[q]) for q in range(m + 1)])


def _nelev_r(p: list[tuple], rr: int) -> list[tuple]:
    for _ in range(rr):
        p = _nelev(p)
    return p


THM9_BASE_L1 = b[i] * binom(n, i) / binom(n + 1, i) + b[i - 1] * binom(n, i - 1) / binom(n + 1, i)
THM9_BASE_L2 = (1 - i / (n + 1)) * b[i] + i / (n + 1) * b[i - 1]
SYM_BASE = {**NET, n: Natural(0), i: IndexRange(0, n + 1)}
PD_BASE = LinearDomain((n, i), [n, i, n + 1 - i])
STEP_L1 = (i / (n + k + 1) * thm9_rhs(k, i - 1) + (1 - i / (n + k + 1)) * thm9_rhs(k, i))
SYM_STEP = {**NET, n: Natural(0), k: Natural(0), i: IndexRange(1, n + k)}
PD_STEP = LinearDomain((n, k, i), [n, k, i - 1, n + k - i])


def _step_num(S: Any) -> tuple:
    p, kk, ii, m = P_(S), S.k, S.i, S.n
    w = mpmath.mpf(ii) / (m + kk + 1)
    return (vadd((w, _nthm9(p, kk, ii - 1)), (1 - w, _nthm9(p, kk, ii))), _nthm9(p, kk + 1, ii))


def _base_num(S: Any) -> tuple:
    p, ii = P_(S), S.i
    return _nthm9(p, 1, ii), _nelev(p)[ii]


FACT1 = (binom(k, i - 1 - j) / binom(n + k, i - 1),
         sp.factorial(k) * sp.factorial(i - 1) * sp.factorial(n + k - i + 1)
         / (sp.factorial(i - j - 1) * sp.factorial(k - i + j + 1) * sp.factorial(n + k)))
FACT2 = (binom(k, i - j) / binom(n + k, i),
         sp.factorial(k) * sp.factorial(i) * sp.factorial(n + k - i)
         / (sp.factorial(i - j) * sp.factorial(k - i + j) * sp.factorial(n + k)))


def _fact_num(S: Any) -> tuple:
    f = mpmath.factorial
    kk, ii, jj, m = S.k, S.i, S.j, S.n
    if not 0 <= ii - 1 - jj <= kk:
        return 0, 0  # the printed factorials are undefined here (see the note)
    a = mpmath.mpf(nm.binom(kk, ii - 1 - jj)) / nm.binom(m + kk, ii - 1)
    b2 = f(kk) * f(ii - 1) * f(m + kk - ii + 1) / (f(ii - jj - 1) * f(kk - ii + jj + 1) * f(m + kk))
    return a, b2


def _thm9_exact(max_n: int, rng: random.Random) -> tuple[bool, dict | None, str]:
    """(3.32) against r-fold application of (3.31), exactly with Fractions, n, r <= max_n."""
    count = 0
    for m in range(max_n + 1):
        p = [Fraction(rng.randint(-50, 50), rng.randint(1, 9)) for _ in range(m + 1)]
        cur = list(p)
        for rr in range(1, max_n + 1):
            mm = len(cur) - 1
            cur = [(1 - Fraction(q, mm + 1)) * (cur[q] if q <= mm else 0)
                   + Fraction(q, mm + 1) * (cur[q - 1] if q >= 1 else 0) for q in range(mm + 2)]
            for ii in range(m + rr + 1):
                val = sum((Fraction(nm.binom(m, q) * nm.binom(rr, ii - q), nm.binom(m + rr, ii))
                           * p[q] for q in range(m + 1) if 0 <= ii - q <= rr), Fraction(0))
                count += 1
                if val != cur[ii]:
                    return False, {"n": m, "r": rr, "i": ii, "formula": str(val),
                                   "elevated": str(cur[ii])}, ""
    return True, None, f"(3.32) equals r-fold (3.31) at {count} (n, r, i), n, r <= {max_n}"


def _thm9_num(S: Any) -> tuple:
    p, rr = P_(S), S.r
    ii = min(S.i, S.n + rr)
    return _nelev_r(p, rr)[ii], _nthm9(p, rr, ii)


def _grid_nk(m: int) -> list:
    return [{n: a, k: q} for a in range(m + 1) for q in range(m + 1)]


REMARK = sp.Sum(binom(n, j) * binom(r, i - j) / binom(n + r, i), (j, 0, n))

ELEVATION = [
    claim("eq3.30/step1", "(3.30): the left side multiplied by 1 = (1-t) + t", S310,
          "after (3.30)", "Levo stran enačbe pomnožimo z 1 = (1-t) + t", Kind.IDENTITY,
          eq(EL_LHS, EL_STEP1), SYM_E, SumIdentity(EL_LHS, EL_STEP1, (t,)), _el_num("step1"),
          Verdict.PROVED_GENERAL, note="All n >= 0, with merged blocks."),
    claim("eq3.30/coeff", "collecting the coefficients of t^j (1-t)^{n+1-j}", S310,
          "after (3.30)", "primerjamo koeficiente pri t^j(1-t)^{n-j+1}", Kind.IDENTITY,
          eq(EL_STEP1, EL_COEFF), SYM_E, SumIdentity(EL_STEP1, EL_COEFF, (t,)), _el_num("coeff"),
          Verdict.PROVED_GENERAL,
          note="All n >= 0 (the terms j = 0 and j = n + 1 vanish by the zero convention). "
               "Comparing coefficients then uses the linear independence of the Bernstein basis "
               "of degree n + 1, stated in the text's §3.1 (not re-proved here)."),
    claim("eq3.31", "(3.31): b_j^(1) = (1 - j/(n+1)) b_j + j/(n+1) b_{j-1} solves "
          "b_j^(1) C(n+1,j) = b_j C(n,j) + b_{j-1} C(n,j-1)", S310, "(3.31)",
          "Izraz poenostavimo in dobimo", Kind.IDENTITY,
          eq(binom(n + 1, j) * E1, b[j] * binom(n, j) + b[j - 1] * binom(n, j - 1)), SYM_J,
          SumIdentity(binom(n + 1, j) * E1, b[j] * binom(n, j) + b[j - 1] * binom(n, j - 1), (),
                    params=(n, j), param_domain=LinearDomain((n, j), [n, j, n + 1 - j]),
                    grid=lambda m: [{n: a, j: q} for a in range(m + 1) for q in range(a + 2)]),
          _e1_num, Verdict.PROVED_GENERAL,
          note="For all n >= 0 and j = 0..n+1 (b_{-1} and b_{n+1} enter with coefficient 0)."),
    claim("elevation", "one step of degree elevation: (3.30) holds with (3.31)", S310,
          "(3.30), (3.31)", "the elevated polygon describes the same curve", Kind.IDENTITY,
          eq(EL_LHS, EL_RHS), SYM_E,
          SumIdentity(EL_LHS, EL_RHS, (t,)), _el_num("elev"),
          Verdict.PROVED_GENERAL, uses=("jaklic2013:eq3.31",),
          note="All n >= 0: the blocks of b_j are merged, and the boundary terms j = n + 1 (for "
               "b_j) and j = 0 (for b_{j-1}) are cut off and shown to have coefficient 0."),
    claim("thm9/base/line1", "r = 1: only the terms j = i and j = i - 1 remain", S310,
          "proof of Izrek 9", "Ostaneta le člena pri j = i in j = i - 1", Kind.IDENTITY,
          eq(thm9_rhs(1, i), THM9_BASE_L1), SYM_BASE,
          SumIdentity(thm9_rhs(1, i), THM9_BASE_L1, (), params=(n, i), param_domain=PD_BASE,
                      grid=grid_ni(lambda a: a + 1)),
          lambda S: (_nthm9(P_(S), 1, S.i), vadd(
              (mpmath.mpf(nm.binom(S.n, S.i)) / nm.binom(S.n + 1, S.i),
               P_(S)[S.i] if S.i <= S.n else (0, 0, 0)),
              (mpmath.mpf(nm.binom(S.n, S.i - 1) if S.i >= 1 else 0) / nm.binom(S.n + 1, S.i),
               P_(S)[S.i - 1] if S.i >= 1 else (0, 0, 0)))),
          Verdict.PROVED_GENERAL,
          note="All n >= 0, i = 0..n+1: the range of j is cut at j = i, j = i - 1 and the other "
               "terms vanish (C(1, i - j) = 0)."),
    claim("thm9/base/line2", "r = 1: = (1 - i/(n+1)) b_i + i/(n+1) b_{i-1}", S310,
          "proof of Izrek 9", "second line of the base case", Kind.IDENTITY,
          eq(THM9_BASE_L1, THM9_BASE_L2), SYM_BASE,
          SumIdentity(THM9_BASE_L1, THM9_BASE_L2, (), params=(n, i), param_domain=PD_BASE,
                    grid=grid_ni(lambda a: a + 1)),
          lambda S: (_nthm9(P_(S), 1, S.i), _nelev(P_(S))[S.i]), Verdict.PROVED_GENERAL),
    claim("thm9/base", "Izrek 9 for r = 1 is (3.31)", S310, "proof of Izrek 9",
          "in za r = 1 izrek velja", Kind.IDENTITY, eq(thm9_rhs(1, i), THM9_BASE_L2), SYM_BASE,
          SumIdentity(thm9_rhs(1, i), THM9_BASE_L2, (), params=(n, i), param_domain=PD_BASE,
                      grid=grid_ni(lambda a: a + 1)),
          _base_num, Verdict.PROVED_GENERAL,
          uses=("jaklic2013:thm9/base/line1", "jaklic2013:thm9/base/line2")),
    claim("thm9/step/factorials", "the binomial quotients written with factorials", S310,
          "proof of Izrek 9", "third line of the induction step", Kind.IDENTITY,
          sp.And(eq(*FACT1), eq(*FACT2)),
          {n: Natural(0), k: Natural(0), i: IndexRange(1, n + k), j: IndexRange(0, n)},
          AllOf((TermIdentity(FACT1[0], FACT1[1],
                              LinearDomain((n, k, i, j), [n, k, j, n - j, i - 1 - j, k - i + 1 + j,
                                                          i - 1, n + k + 1 - i])),
                 TermIdentity(FACT2[0], FACT2[1],
                              LinearDomain((n, k, i, j), [n, k, j, n - j, i - j, k - i + j, i,
                                                          n + k - i])))),
          _fact_num, Verdict.PROVED_GENERAL,
          note="Proved where the printed factorials are defined, 0 <= i-1-j <= k (first "
               "quotient; the second is the same identity with i - 1 -> i); outside, the "
               "binomials are 0 by convention and the factorials of negative integers are "
               "undefined, so the printed line is read on its support.  The numeric check samples "
               "the full index box and compares only where defined."),
    claim("thm9/step", "induction step: (3.31) applied to (3.32) at r = k gives (3.32) at k + 1",
          S310, "proof of Izrek 9", "Pri r = k + 1 ... (whole display)", Kind.IDENTITY,
          eq(STEP_L1, thm9_rhs(k + 1, i)), SYM_STEP,
          SumIdentity(STEP_L1, thm9_rhs(k + 1, i), (), params=(n, k, i), param_domain=PD_STEP,
                    grid=lambda m: [{n: a, k: q, i: e} for a in range(m + 1) for q in range(m + 1)
                                    for e in range(1, a + q + 1)]),
          _step_num, Verdict.PROVED_GENERAL, uses=("jaklic2013:thm9/step/factorials",),
          note="All n, k >= 0 and 1 <= i <= n + k: merged blocks, the coefficient range cut at "
               "i - j = 0 and i - j = k + 1 (outside, every binomial is 0), each term a verified "
               "multiple (i-j)/(k+1), ... of C(n,j) C(k+1,i-j)/C(n+k+1,i). At i = 0 and "
               "i = n + k + 1 the printed middle lines contain 0 * C(k, -1-j)/C(n+k, -1) (0/0); "
               "those ends are thm9/step-ends."),
    claim("thm9/step-ends", "induction step at i = 0 and i = n + k + 1", S310,
          "proof of Izrek 9", "the end points of the elevated polygon", Kind.IDENTITY,
          sp.And(eq(thm9_rhs(k, 0), thm9_rhs(k + 1, 0)),
                 eq(thm9_rhs(k, n + k), thm9_rhs(k + 1, n + k + 1))),
          {**NET, n: Natural(0), k: Natural(0)},
          AllOf((SumIdentity(thm9_rhs(k, 0), thm9_rhs(k + 1, 0), (), params=(n, k), grid=_grid_nk),
                 SumIdentity(thm9_rhs(k, n + k), thm9_rhs(k + 1, n + k + 1), (), params=(n, k),
                             grid=_grid_nk))),
          lambda S: (_nthm9(P_(S), S.k, 0) + _nthm9(P_(S), S.k, S.n + S.k),
                     _nthm9(P_(S), S.k + 1, 0) + _nthm9(P_(S), S.k + 1, S.n + S.k + 1)),
          Verdict.PROVED_GENERAL,
          note="By (3.31) b_0^(k+1) = b_0^(k) and b_{n+k+1}^(k+1) = b_{n+k}^(k); both ends of "
               "(3.32) are b_0 and b_n; proved for all n, k >= 0 (merged sums, the range cut at "
               "j = 1, resp. j = n - 1)."),
    claim("thm9", "Izrek 9 (3.32): b_i^(r) = sum_j b_j C(n,j) C(r,i-j)/C(n+r,i)", S310,
          "Izrek 9, (3.32)", "the r-fold elevated polygon", Kind.IDENTITY,
          eq(sp.Symbol("b_i^{(r)}"), thm9_rhs(r, i)),
          {**NET, n: Natural(0), r: Natural(1), i: IndexRange(0, n + r)},
          Deduction(("jaklic2013:thm9/base", "jaklic2013:thm9/step", "jaklic2013:thm9/step-ends"),
                    "induction on r: the base r = 1 is (3.31) (thm9/base); if (3.32) holds at "
                    "r = k, one step (3.31) at degree n + k gives (3.32) at k + 1 for "
                    "1 <= i <= n+k (thm9/step) and at the ends (thm9/step-ends)",
                    exact_check=lambda rng: _thm9_exact(4, rng)),
          _thm9_num, Verdict.PROVED_GENERAL,
          uses=("jaklic2013:thm9/base", "jaklic2013:thm9/step", "jaklic2013:thm9/step-ends"),
          note="Exact cross-check: r-fold (3.31) with rational points against (3.32) for "
               "n, r <= 4; numeric: repeated elevation in mpmath."),
    claim("thm9/remark", "the coefficients of (3.32) form the hypergeometric distribution "
          "(they sum to 1)", S310, "Opomba after (3.32)", "hipergeometrijska porazdelitev",
          Kind.IDENTITY, eq(REMARK, 1),
          {n: Natural(0), r: Natural(0), i: IndexRange(0, n + r)},
          SumIdentity(REMARK, sp.Integer(1), (), params=(n, r, i), general=False,
                    grid=lambda m: [{n: a, r: q, i: e} for a in range(m + 1) for q in range(m + 1)
                                    for e in range(a + q + 1)]),
          lambda S: (sum(mpmath.mpf(nm.binom(S.n, q) * nm.binom(S.r, S.i - q))
                         / nm.binom(S.n + S.r, S.i) for q in range(S.n + 1)
                         if 0 <= S.i - q <= S.r), 1),
          Verdict.PROVED_FIXED,
          note="Vandermonde's identity, a sum without control points (outside the sum prover); "
               "exact for n, r <= max_n and all i. Only the normalization of a hypergeometric "
               "distribution (n, r, i) is checked, not the naming."),
]

# ============================================================================================
# Izrek 10 (3.33), (3.34) and the Stirling lines
# ============================================================================================

LIM_SYMS = {n: Natural(0), j: IndexRange(0, n), t: Interval("1/97", "96/97")}


def _lim_items(nn: int) -> list:
    out = []
    for jj in range(nn + 1):
        d = LinearDomain((i, r), [r, i - jj, r + jj - i])
        out.append((binom(r, i - jj) / binom(r + nn, i), falling_ratio(nn, jj, i, r), d,
                    t**jj * (1 - t) ** (nn - jj), f"j = {jj}"))
    return out


def _sqrt_items(nn: int) -> list:
    out = []
    for jj in range(nn + 1):
        rad = r * i * (r + nn - i) / ((i - jj) * (r - i + jj) * (r + nn))
        out.append((rad, rad, None, sp.Integer(1), f"radicand, j = {jj}"))
    return out


def _rate_check(f: Any, label: str) -> Any:
    """Numeric evidence for a limit r -> oo: the error at r = 10^2..10^6 (i nearest t(n+r))
    decreases like 1/r (each tenfold r divides it by at least 5) and ends below 10^-4."""

    def check(digits: int, seed: int) -> NumericOutcome:
        rng = random.Random(f"{seed}:{label}")
        worst, bad, count = mpmath.mpf(0), [], 0
        with mpmath.workdps(digits):
            for _ in range(12):
                nn = rng.randint(0, 8)
                jj = rng.randint(0, nn)
                x = mpmath.mpf(rng.randint(5, 95)) / 100
                errs = []
                for e in range(2, 7):
                    rr = 10**e
                    ii = int(mpmath.nint(x * (nn + rr)))
                    errs.append(abs(f(nn, jj, rr, ii, x)))
                    count += 1
                # errors below the working precision are rounding noise, not a rate
                floor = mpmath.mpf(10) ** (-(digits - 8))
                if errs[-1] > mpmath.mpf(10) ** -4 or any(
                        b2 > a2 / 5 for a2, b2 in zip(errs, errs[1:], strict=False)
                        if a2 > floor and b2 > floor):
                    bad.append(f"n={nn}, j={jj}, t={x}: errors {[mpmath.nstr(z, 3) for z in errs]}")
                worst = max(worst, errs[-1])
        return NumericOutcome(ok=not bad, digits=digits, max_error=worst, points=count,
                              tolerance=mpmath.mpf(10) ** -4,
                              method="mpmath: error at r = 10^2..10^6 decreases like 1/r",
                              worst={"bad": bad[:3]} if bad else None)

    return check


def _ratio_err(nn: int, jj: int, rr: int, ii: int, x: Any) -> Any:
    val = mpmath.binomial(rr, ii - jj) / mpmath.binomial(rr + nn, ii)
    return val - (ii / mpmath.mpf(nn + rr)) ** jj * (1 - ii / mpmath.mpf(nn + rr)) ** (nn - jj)


def _stirling1(nn: int, jj: int, rr: int, ii: int) -> Any:
    R, I, N, J = (mpmath.mpf(z) for z in (rr, ii, nn, jj))
    root = mpmath.sqrt(R * I * (R + N - I) / ((I - J) * (R - I + J) * (R + N)))
    return root * mpmath.exp(R * mpmath.log(R) + I * mpmath.log(I) + (R + N - I) * mpmath.log(R + N - I)
                             - (I - J) * mpmath.log(I - J) - (R - I + J) * mpmath.log(R - I + J)
                             - (R + N) * mpmath.log(R + N))


def _stirling_err(nn: int, jj: int, rr: int, ii: int, x: Any) -> Any:
    exact = mpmath.binomial(rr, ii - jj) / mpmath.binomial(rr + nn, ii)
    return _stirling1(nn, jj, rr, ii) / exact - 1


def _rewrite_check(max_n: int, rng: random.Random) -> tuple[bool, dict | None, str]:
    """The second Stirling line equals the first: squares compared exactly in Q."""
    count = 0
    for nn in range(max_n + 1):
        for jj in range(nn + 1):
            for _ in range(4):
                rr = rng.randint(jj + 2, 30)
                ii = rng.randint(jj + 1, rr + jj - 1)
                R, I, N, J = (Fraction(z) for z in (rr, ii, nn, jj))
                if I - J <= 0 or R - I + J <= 0 or R + N - I <= 0:
                    continue
                rad1 = R * I * (R + N - I) / ((I - J) * (R - I + J) * (R + N))
                pow1 = (R**rr * I**ii * (R + N - I) ** (rr + nn - ii)
                        / ((I - J) ** (ii - jj) * (R - I + J) ** (rr - ii + jj) * (R + N) ** (rr + nn)))
                rad2 = R * I * (1 - I / (R + N)) / ((I - J) * (1 - (I - J) / R) * R)
                pow2 = ((1 - I / (R + N)) ** (rr + nn - ii) * (I / (R + N)) ** ii
                        / (((I - J) / R) ** rr * (R / (I - J) - 1) ** (rr - ii + jj)))
                count += 1
                if rad1 * pow1**2 != rad2 * pow2**2:
                    return False, {"n": nn, "j": jj, "r": rr, "i": ii}, ""
    return True, None, f"squares of both lines equal exactly at {count} integer points (n <= {max_n})"


def _thm10_items(nn: int) -> list:
    return [(binom(r, i - jj) / binom(r + nn, i), falling_ratio(nn, jj, i, r),
             LinearDomain((i, r), [r, i - nn, r - i]), t**jj * (1 - t) ** (nn - jj),
             f"coefficient of b_{jj}") for jj in range(nn + 1)]


def _thm10_num(digits: int, seed: int) -> NumericOutcome:
    """Elevated polygons converge: max over a few t of |b_i^(r) - b(t)|, i nearest t(n+r),
    for r = 2^2..2^8 by repeated (3.31); the error must decrease (about like 1/r)."""
    rng = random.Random(f"{seed}:thm10")
    bad, worst, count = [], mpmath.mpf(0), 0
    with mpmath.workdps(digits):
        for deg in (1, 2, 3, 5):
            net = nm.random_net(rng, deg)
            p = [tuple(nm.to_mpf(z) for z in net[(q, deg - q)]) for q in range(deg + 1)]
            errs, cur, done = [], list(p), 0
            for e in range(2, 9):
                cur = _nelev_r(cur, 2**e - done)
                done = 2**e
                err = mpmath.mpf(0)
                for x in (mpmath.mpf(1) / 5, mpmath.mpf(1) / 2, mpmath.mpf(4) / 5):
                    ii = int(mpmath.nint(x * (deg + done)))
                    xi = mpmath.mpf(ii) / (deg + done)
                    err = max(err, mpmath.norm(mpmath.matrix(vadd((1, cur[ii]), (-1, nbez(p, xi))))))
                    count += 1
                errs.append(err)
            floor = mpmath.mpf(10) ** (-(digits - 8))  # below it: rounding noise (degree 1 is exact)
            if any(b2 > a2 * mpmath.mpf("0.75") for a2, b2 in zip(errs, errs[1:], strict=False)
                   if a2 > floor and b2 > floor):
                bad.append(f"degree {deg}: {[mpmath.nstr(z, 3) for z in errs]}")
            worst = max(worst, errs[-1])
    return NumericOutcome(ok=not bad and worst < 0.1, digits=digits, max_error=worst, points=count,
                          tolerance=mpmath.mpf("0.1"),
                          method="mpmath: |b_i^(r) - b(i/(n+r))| for r = 4..256 decreasing",
                          worst={"bad": bad} if bad else None)


LIMITS = [
    claim("eq3.34", "(3.34): C(r, i-j)/C(r+n, i) -> t^j (1-t)^{n-j} as i/(n+r) -> t", S310,
          "(3.34)", "Dokažimo, da velja", Kind.LIMIT,
          sp.Eq(sp.Limit(binom(r, i - j) / binom(r + n, i), r, sp.oo),
                t**j * (1 - t) ** (n - j), evaluate=False), LIM_SYMS,
          LimitFixed(_lim_items, i, r, numeric_check=_rate_check(_ratio_err, "eq3.34")),
          None, Verdict.PROVED_FIXED,
          latex=r"\lim_{\frac{i}{n+r}\to t}\frac{\binom{r}{i-j}}{\binom{r+n}{i}} = t^j(1-t)^{n-j}",
          note="For fixed n and j the quotient is a finite product of j + (n - j) linear factors "
               "over n (term prover, symbolic i and r, on j <= i <= r + j, which holds eventually "
               "for 0 < t < 1); with h = 1/(n+r) it is a rational function continuous at h = 0 "
               "whose value there is t^j (1-t)^{n-j}: exact for every n <= min(max_n, 12) and all "
               "j <= n. The end points t = 0, 1 are not covered. Numerically: the error decreases "
               "like 1/r."),
    claim("eq3.34/stirling-rewrite", "the second Stirling line is the first rearranged", S310,
          "proof of (3.34)", "Dobljeni izraz preoblikujemo v", Kind.IDENTITY,
          sp.Symbol("Stirling line 1 = Stirling line 2"),
          {n: Natural(0), j: IndexRange(0, n)},
          ExactCheck(_rewrite_check, numeric_check=None),
          lambda S: (_stirling1(S.n, S.j, 40, 20 + S.j // 2),
                     _stirling2(S.n, S.j, 40, 20 + S.j // 2)),
          Verdict.PROVED_FIXED,
          note="Both lines are sqrt(rational) * rational at integer arguments; their squares are "
               "compared exactly in Q at random integer points (fixed values only)."),
    claim("eq3.34/stirling-sqrt", "the square root in the Stirling line tends to 1", S310,
          "proof of (3.34)", "Izraz pod korenom konvergira proti 1", Kind.LIMIT,
          sp.Symbol("sqrt(r i (r+n-i)/((i-j)(r-i+j)(r+n))) -> 1"), LIM_SYMS,
          LimitFixed(_sqrt_items, i, r, numeric_check=_rate_check(
              lambda nn, jj, rr, ii, x: mpmath.sqrt(mpmath.mpf(rr) * ii * (rr + nn - ii)
                                                    / ((ii - jj) * (rr - ii + jj) * (rr + nn))) - 1,
              "sqrt")),
          None, Verdict.PROVED_FIXED,
          note="The radicand is a rational function of (i, r): its limit 1 is exact for every "
               "n <= min(max_n, 12), j <= n, 0 < t < 1 (sqrt is continuous)."),
    claim("eq3.34/stirling", "Stirling's approximation of C(r,i-j)/C(r+n,i) is asymptotic "
          "(ratio -> 1)", S310, "proof of (3.34)", "Z uporabo Stirlingove formule",
          Kind.LIMIT, sp.Symbol("Stirling approximation / exact -> 1"), LIM_SYMS,
          ExactCheck(None, numeric_check=_rate_check(_stirling_err, "stirling")), None,
          Verdict.NUMERIC_ONLY,
          note="The printed '≈' is read as an asymptotic statement: approximation / exact -> 1 "
               "as r -> oo with i/(n+r) -> t (it is not an equality: at finite r the ratio "
               "differs from 1 by O(1/r)). Checked numerically only (the error decreases like "
               "1/r); the text's remaining claim that the non-root factor tends to "
               "t^j (1-t)^{n-j} is implied by eq3.34 together with this and eq3.34/stirling-sqrt."),
    claim("thm10", "Izrek 10 (3.33): the elevated polygons converge to the curve", S310,
          "Izrek 10, (3.33)", "lim E^r P = B P", Kind.LIMIT,
          sp.Symbol(r"\lim_{r\to\infty} E^r P = B P"), {n: Natural(0), t: Interval("1/97", "96/97")},
          LimitFixed(_thm10_items, i, r, numeric_check=_thm10_num), None, Verdict.PROVED_FIXED,
          uses=("jaklic2013:thm9", "jaklic2013:eq3.34"),
          latex=r"\lim_{r\to\infty}\mathcal{E}^r\mathbf{P} = \mathcal{B}\mathbf{P}",
          note="By (3.32) b_i^(r) = sum_j b_j C(n,j) q_j(i, r) with q_j the quotient of (3.34); "
               "each q_j tends to t^j(1-t)^{n-j} (exact for every fixed n <= min(max_n, 12), on "
               "n <= i <= r, which holds eventually for 0 < t < 1), so the finite sum tends to "
               "sum_j b_j B_j^n(t). Numerically: polygons elevated up to r = 256 by (3.31) approach "
               "the curve with decreasing error."),
]


def _stirling2(nn: int, jj: int, rr: int, ii: int) -> Any:
    R, I, N, J = (mpmath.mpf(z) for z in (rr, ii, nn, jj))
    root = mpmath.sqrt(R * I * (1 - I / (R + N)) / ((I - J) * (1 - (I - J) / R) * R))
    return root * (1 - I / (R + N)) ** (R + N - I) * (I / (R + N)) ** I / (
        ((I - J) / R) ** R * (R / (I - J) - 1) ** (R - I + J))


CLAIMS: list[Claim] = [*THM6, *BLOSSOM, *SUBDIV, *POLAR, *MATRIX, *ELEVATION, *LIMITS]


# claims whose argument the kernel cannot check yet: the verdict the kernel gives (an
# earlier prover's proof stays in the record as untrusted evidence)
CLAIMS = awaiting_kernel(CLAIMS, {
    "eq3.34": (Verdict.NUMERIC_ONLY,
        "a limit (Stirling's formula), checked outside the kernel; limits are not in the "
        "kernel's language."),
    "eq3.34/stirling-rewrite": (Verdict.NUMERIC_ONLY,
        "a step of a limit computation (Stirling's formula), checked outside the kernel; limits "
        "are not in the kernel's language."),
    "eq3.34/stirling-sqrt": (Verdict.NUMERIC_ONLY,
        "a step of a limit computation (Stirling's formula), checked outside the kernel; limits "
        "are not in the kernel's language."),
    "thm10": (Verdict.NUMERIC_ONLY,
        "a limit (the convergence of Bernstein polynomials), checked outside the kernel; limits "
        "are not in the kernel's language."),
})
