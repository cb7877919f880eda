r"""Shared notation of kms2007 (Kapelyukhin, Malozemov, Sergeev, 10 March 2007).

Symbols as printed: the degree ``n``, indices ``i, j, k``, the triangle parameters ``(x, y)``,
the square parameters ``(u, v)`` and ``(s, t)``, the triangular array of poles ``P_{ij}``
(independent symbolic points of R^3), and the four representations

.. math::
   B_0(x,y) = \sum_{i=0}^n\sum_{j=0}^{n-i} P_{ij}\frac{n!}{i!j!(n-i-j)!}x^iy^j(1-x-y)^{n-i-j},\quad
   B_1(u,v) = \sum_{i=0}^n\sum_{j=0}^{n-i} P_{ij} b_i^n(u) b_j^{n-i}(v),

   B_2(s,t) = \sum\sum P_{ji} b_i^n(s) b_j^{n-i}(t),\quad
   B_3(s,t) = \sum\sum P_{j,n-i-j} b_i^n(s) b_j^{n-i}(t).

The numeric encodings (``num_*``) use only :mod:`casteljau.numeric`, never these SymPy objects.
"""

from __future__ import annotations

import random
from collections.abc import Callable
from fractions import Fraction
from functools import partial
from typing import Any

import mpmath
import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import Claim, Interval, Kind, Natural, Points, Source, Triangle, Verdict
from casteljau.model.claim import claim as make_claim
from casteljau.strategies.core import Box, Inclusion, N, Piece, SetEquality, SumIdentity
from casteljau.symbolic.functions import C, bern

from . import maps as km
from . import patches as kp

KEY = "kms2007"
#: the one claim constructor, bound to this document (every argument by keyword)
claim = partial(make_claim, doc=KEY)
n = N
i, j, k = sp.symbols("i j k", integer=True)
x, y, u, v, s, t = sp.symbols("x y u v s t", real=True)
P = sp.IndexedBase("P")


def dsum(term: sp.Expr, a: sp.Symbol = i, b: sp.Symbol = j) -> sp.Sum:
    r"""The double sum :math:`\sum_{a=0}^{n}\sum_{b=0}^{n-a}` of the text."""
    return sp.Sum(sp.Sum(term, (b, 0, n - a)), (a, 0, n))


def multinomial(a: sp.Expr, b: sp.Expr) -> sp.Expr:
    return sp.factorial(n) / (sp.factorial(a) * sp.factorial(b) * sp.factorial(n - a - b))


B0 = dsum(P[i, j] * multinomial(i, j) * x**i * y**j * (1 - x - y) ** (n - i - j))
B1 = dsum(P[i, j] * bern(i, n, u) * bern(j, n - i, v))
B2 = dsum(P[j, i] * bern(i, n, s) * bern(j, n - i, t))
B3 = dsum(P[j, n - i - j] * bern(i, n, s) * bern(j, n - i, t))
#: the second line of (4): B1 regrouped in u, (1-u)v, (1-u)(1-v)
EQ4 = dsum(P[i, j] * C(n, i) * C(n - i, j) * u**i * ((1 - u) * v) ** j
           * ((1 - u) * (1 - v)) ** (n - i - j))
MAP3 = {x: u, y: (1 - u) * v}
REL6 = (s - (1 - u) * v, (1 - s) * t - u)
REL8 = (s - (1 - u) * (1 - v), (1 - s) * t - u)
#: (6) and (8) solved for (s, t) where 1 - s != 0, and the one point where 1 - s = 0
PARAM6 = {"param": {s: (1 - u) * v, t: u / (1 - v + u * v)}, "param_den": 1 - v + u * v,
          "degenerate": ({u: sp.Integer(0), v: sp.Integer(1), s: sp.Integer(1)},)}
PARAM8 = {"param": {s: (1 - u) * (1 - v), t: u / (u + v - u * v)}, "param_den": u + v - u * v,
          "degenerate": ({u: sp.Integer(0), v: sp.Integer(0), s: sp.Integer(1)},)}

NET = {P: Points(3), n: Natural(0)}
SQ_UV = {u: Interval(0, 1), v: Interval(0, 1)}
SQ_ST = {s: Interval(0, 1), t: Interval(0, 1)}
TRI = {(x, y): Triangle()}


def src(section: str, label: str, where: str) -> Source:
    return Source(KEY, section, label, where)


# -- numeric encodings (casteljau.numeric only) ---------------------------------------------


def vsum(S: Any, weight: Callable[[int, int], Any], index: Callable[[int, int], tuple[int, int]]
         = lambda a, b: (a, b)) -> tuple:
    """``sum_a sum_{b <= n-a} weight(a, b) * P[index(a, b)]`` with the sample's random net."""
    acc = [mpmath.mpf(0)] * 3
    for a in range(S.n + 1):
        for b in range(S.n - a + 1):
            w = weight(a, b)
            p = S.P[index(a, b)]
            for r in range(3):
                acc[r] += w * p[r]
    return tuple(acc)


def on6(S: Any) -> tuple[Any, Any]:
    """(s, t) related to the sample's (u, v) by (6), as the evaluator computes it."""
    return km.map6(S.exact["u"], S.exact["v"])


def on8(S: Any) -> tuple[Any, Any]:
    return km.map8(S.exact["u"], S.exact["v"])


def exact_on(rel_map: Callable[[Fraction, Fraction], tuple[Fraction, Fraction]]
             ) -> Callable[[random.Random], dict[sp.Symbol, sp.Rational]]:
    """Exact rational points (u, v, s, t) on the relations, for counterexamples."""

    def pick(rng: random.Random) -> dict[sp.Symbol, sp.Rational]:
        uu, vv = nm.random_point_square(rng)
        ss, tt = rel_map(uu, vv)
        return {u: sp.Rational(uu), v: sp.Rational(vv), s: sp.Rational(ss), t: sp.Rational(tt)}

    return pick


def sum_claim(*, label: str, title: str, section: str, printed: str, where: str, lhs: sp.Expr,
              rhs: sp.Expr, cont: tuple[sp.Symbol, ...], numeric: Callable[[Any], Any],
              symbols: dict, uses: tuple[str, ...] = (), expect: Verdict, **kw: Any) -> Claim:
    """An identity between double sums over the poles, for all n."""
    strategy = SumIdentity(lhs, rhs, cont, **kw)
    latex = sp.latex(sp.Eq(lhs, rhs, evaluate=False))
    if kw.get("subs"):
        latex += r"\quad\text{where } " + ",\\ ".join(
            f"{sp.latex(a)} = {sp.latex(b)}" for a, b in kw["subs"].items())
    if kw.get("relations"):
        latex += r"\quad\text{on } " + ",\\ ".join(
            f"{sp.latex(r)} = 0" for r in kw["relations"])
    return claim(label=label, title=title, section=section, printed=printed, where=where, kind=Kind.IDENTITY,
                 statement=sp.Eq(lhs, rhs, evaluate=False), latex=latex, symbols=symbols, strategy=strategy,
                 numeric=numeric, expect=expect, uses=uses)


def inclusion_numeric(F: Callable, G: Callable, m: Callable, sample: Callable, inside: Callable,
                      ) -> Callable[[random.Random, int], tuple[Any, int]]:
    """Pointwise check of one inclusion: ``m(a)`` lies in the target and ``G(m(a)) = F(a)``."""

    def run(rng: random.Random, count: int) -> tuple[Any, int, list[str]]:
        worst, bad = mpmath.mpf(0), []
        for r in range(count):
            deg = r % 9
            net = nm.random_net(rng, deg)
            a = sample(rng, r)
            b = m(rng, *a)
            if not inside(*b):
                bad.append(f"m{a} = {b} leaves the target")
            worst = max(worst, nm.rel_diff(G(net, *b), F(net, *a)))
        return worst, count, bad

    return run


def set_numeric(forward: Callable, backward: Callable, image_a: Callable, image_b: Callable,
                ) -> Callable[[int, int], Any]:
    """Both inclusions pointwise, plus the sampled Hausdorff distance of the two images (n = 3)."""
    from casteljau.model.outcome import NumericOutcome
    from casteljau.strategies.numcheck import tolerance

    def check(digits: int, seed: int) -> NumericOutcome:
        rng = random.Random(seed)
        with mpmath.workdps(digits):
            e1, c1, b1 = forward(rng, 30)
            e2, c2, b2 = backward(rng, 30)
            net = nm.random_net(random.Random(seed + 3), 3)
            ha = image_a(net, 12)
            hb = image_b(net, 12)
            h = nm.hausdorff(ha, hb)
        worst = max(e1, e2)
        tol = tolerance(digits)
        return NumericOutcome(ok=bool(worst <= tol and not b1 and not b2), digits=digits,
                              max_error=worst, points=c1 + c2, tolerance=tol,
                              method="mpmath, both inclusions pointwise",
                              hausdorff=h, worst={"outside": (b1 + b2)[:3]} if b1 or b2 else None)

    return check


def square_sample(rng: random.Random, r: int) -> tuple[Fraction, Fraction]:
    pts = nm.boundary_points_square()
    return pts[r % len(pts)] if r % 3 == 0 else nm.random_point_square(rng)


def triangle_sample(rng: random.Random, r: int) -> tuple[Fraction, Fraction]:
    pts = nm.boundary_points_triangle()
    return pts[r % len(pts)] if r % 3 == 0 else nm.random_point_triangle(rng)


def square_equality(G: sp.Expr, G_num: Callable, alpha: tuple[Piece, ...], beta: tuple[Piece, ...],
                    num_map: Callable, num_inverse: Callable, forward: str, backward: str,
                    ) -> SetEquality:
    """{B1(u, v) : Q} = {G(s, t) : Q} by a piecewise map of Q onto Q each way (Props. 2, 3)."""
    uv, st = Box((u, v)), Box((s, t))
    return SetEquality(
        forward=Inclusion(B1, uv, G, st, alpha, text=forward),
        backward=Inclusion(G, st, B1, uv, beta, text=backward),
        numeric_check=set_numeric(
            inclusion_numeric(kp.B1, G_num, lambda r, a, b: num_map(a, b), square_sample,
                              nm.in_square),
            inclusion_numeric(G_num, kp.B1, lambda r, a, b: num_inverse(a, b), square_sample,
                              nm.in_square),
            lambda net, m: [kp.B1(net, *p) for p in nm.grid_square(m)],
            lambda net, m: [G_num(net, *p) for p in nm.grid_square(m)],
        ),
    )


def relation_sides(rel: Callable[[Any], tuple[Any, Any]]) -> Callable:
    """Numeric encodings over (u, v, s, t), with (s, t) from (u, v) by the evaluator's map."""

    def sides(lhs: Callable, rhs: Callable) -> Callable:
        def f(S: Any) -> tuple[Any, Any]:
            ss, tt = (nm.to_mpf(z) for z in rel(S))
            return lhs(S.u, S.v, ss, tt), rhs(S.u, S.v, ss, tt)

        return f

    return sides


def tri_net(n: int) -> set[tuple[int, int]]:
    """The subscripts (i, j), i + j <= n, of a triangular net of degree n."""
    return {(i, j) for i in range(n + 1) for j in range(n + 1 - i)}
