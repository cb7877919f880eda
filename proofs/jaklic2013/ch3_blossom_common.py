r"""jaklic2013 Poglavje 3, §3.5 (end) - §3.10: derivatives by de Casteljau points (Izrek 6),

This module holds the notation and builders its sections share; the claims are in
``ch3_5`` ... ``ch3_10``, one module per section of the text.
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

from typing import Any

import mpmath
import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import (
    Points,
)
from casteljau.strategies.blossom import (
    num_points,
)
from casteljau.symbolic.functions import bern, binom

from .common import b, i, j, n, r, t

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




def eq(lhs: Any, rhs: Any) -> sp.Eq:
    return sp.Eq(lhs, rhs, evaluate=False)
