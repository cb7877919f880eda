"""Polynomial Bézier curves of any degree n in R^d (jaklic2013, chapter 3: (3.6)-(3.37), (3.52)).

b^n(t) = sum_j b_j B_j^n(t).  Control points are sequences of numbers (int, Fraction, str, mpf),
all of one dimension d >= 1; parameters are int, Fraction, str or mpf; results are tuples of mpf
at the current precision (see :func:`workdps`).  Exact rational coefficients (j/(n+1), binomial
quotients) are formed exactly and rounded once.
"""

from __future__ import annotations

from collections.abc import Sequence
from fractions import Fraction
from math import comb, factorial
from typing import Literal, overload

import mpmath

from .bernstein import bernstein_basis
from .precision import one_minus, to_mpf
from .rational import _mpf_points

__all__ = [
    "de_casteljau",
    "bezier",
    "blossom",
    "forward_difference",
    "hodograph",
    "derivative",
    "subdivide",
    "elevate",
    "elevate_direct",
    "reduce_forward",
    "reduce_backward",
    "cross_ratio",
]

Point = tuple[mpmath.mpf, ...]


_points = _mpf_points  # one validation of control points for curves and rational curves


def _lerp(p: Point, q: Point, s: mpmath.mpf, one_minus_s: mpmath.mpf) -> Point:
    """(1 - s) p + s q, with 1 - s passed in (computed exactly when s is rational)."""
    return tuple(one_minus_s * x + s * y for x, y in zip(p, q, strict=True))


def _step(level: list[Point], t: object) -> list[Point]:
    """One column of the de Casteljau scheme (3.7) at parameter t."""
    tm, um = to_mpf(t), one_minus(t)
    return [_lerp(p, q, tm, um) for p, q in zip(level, level[1:], strict=False)]


@overload
def de_casteljau(points: Sequence[Sequence[object]], t: object,
                 all_levels: Literal[False] = ...) -> Point: ...


@overload
def de_casteljau(points: Sequence[Sequence[object]], t: object,
                 all_levels: Literal[True]) -> list[list[Point]]: ...


def de_casteljau(
    points: Sequence[Sequence[object]], t: object, all_levels: bool = False
) -> Point | list[list[Point]]:
    """b_i^r(t) = (1-t) b_i^(r-1)(t) + t b_(i+1)^(r-1)(t), b_i^0 = b_i (jaklic2013 (3.7)).

    Returns b^n(t) = b_0^n(t), or with ``all_levels=True`` the levels r = 0..n of the de Casteljau
    scheme, level r being [b_0^r, ..., b_(n-r)^r].  Any real t is allowed (t outside [0, 1]
    extrapolates).

    >>> [float(c) for c in de_casteljau([(0, 0), (1, 2), (2, 0)], "0.5")]
    [1.0, 1.0]
    >>> [[float(p[0]) for p in lev] for lev in de_casteljau([(0,), (2,), (4,)], "0.25", all_levels=True)]
    [[0.0, 2.0, 4.0], [0.5, 2.5], [1.0]]
    """
    level = _points(points)
    levels = [level]
    for _ in range(len(level) - 1):
        level = _step(level, t)
        levels.append(level)
    return levels if all_levels else level[0]


def bezier(points: Sequence[Sequence[object]], t: object) -> Point:
    """The Bernstein sum b^n(t) = sum_j b_j B_j^n(t) (jaklic2013 (3.6), (3.8)-(3.9)).

    >>> [float(c) for c in bezier([(0, 0), (1, 2), (2, 0)], "0.5")]
    [1.0, 1.0]
    """
    pts = _points(points)
    basis = bernstein_basis(len(pts) - 1, t)
    return tuple(mpmath.fsum(b * p[k] for b, p in zip(basis, pts, strict=True)) for k in range(len(pts[0])))


def blossom(points: Sequence[Sequence[object]], args: Sequence[object]) -> Point:
    """The blossom (polar form) b[t_1, ..., t_n]: de Casteljau with t_r in column r (jaklic2013 3.6).

    Symmetric and affine in each argument (3.24); b[t^<n>] = b^n(t) (diagonal property) and
    b[0^<n-r>, 1^<r>] = b_r (Izrek 7, (3.22)).

    >>> pts = [(0,), (1,), (3,), (7,)]
    >>> [float(p[0]) for p in (blossom(pts, [0, 1, 1]), blossom(pts, ["0.5"] * 3), bezier(pts, "0.5"))]
    [3.0, 2.375, 2.375]
    """
    level = _points(points)
    if len(args) != len(level) - 1:
        n = len(level) - 1
        raise ValueError(f"a degree-{n} blossom takes {n} arguments, got {len(args)}")
    for t in args:
        level = _step(level, t)
    return level[0]


def forward_difference(points: Sequence[Sequence[object]], r: int, j: int) -> Point:
    """Δ^r b_j = Δ^(r-1) b_(j+1) - Δ^(r-1) b_j = sum_i C_r^i (-1)^(r-i) b_(j+i) (jaklic2013 (3.18)).

    Needs r >= 0 and 0 <= j <= n - r.

    >>> [float(forward_difference([(0,), (1,), (4,), (9,)], r, 0)[0]) for r in range(4)]
    [0.0, 1.0, 2.0, 0.0]
    """
    pts = _points(points)
    if r < 0 or j < 0 or j + r > len(pts) - 1:
        raise ValueError(f"need r >= 0 and 0 <= j <= n - r (n = {len(pts) - 1}), got r={r}, j={j}")
    level = pts[j:j + r + 1]
    for _ in range(r):
        level = [tuple(y - x for x, y in zip(p, q, strict=True))
                 for p, q in zip(level, level[1:], strict=False)]
    return level[0]


def hodograph(points: Sequence[Sequence[object]]) -> list[Point]:
    """Control points n Δ b_j, j = 0..n-1, of the derivative curve (jaklic2013 (3.16)); [] for n = 0.

    >>> [[float(c) for c in p] for p in hodograph([(0, 0), (1, 2), (2, 0)])]
    [[2.0, 4.0], [2.0, -4.0]]
    """
    pts = _points(points)
    n = len(pts) - 1
    return [tuple(n * (y - x) for x, y in zip(p, q, strict=True)) for p, q in zip(pts, pts[1:], strict=False)]


def derivative(points: Sequence[Sequence[object]], t: object, order: int = 1) -> Point:
    """d^r/dt^r b^n(t) = n!/(n-r)! sum_j Δ^r b_j B_j^(n-r)(t) (jaklic2013 (3.17), (3.18)).

    The differences Δ^r b_j are evaluated by de Casteljau; order 0 gives b^n(t), order > n the
    zero vector.

    >>> [float(derivative([(0,), (1,), (4,), (9,)], 0, r)[0]) for r in range(5)]  # (3.19): n!/(n-r)! Δ^r b_0
    [0.0, 3.0, 12.0, 0.0, 0.0]
    """
    if isinstance(order, bool) or not isinstance(order, int) or order < 0:
        raise ValueError(f"order must be a non-negative int, got {order!r}")
    pts = _points(points)
    n = len(pts) - 1
    if order > n:
        return tuple(mpmath.mpf(0) for _ in pts[0])
    diffs = [forward_difference(pts, order, j) for j in range(n - order + 1)]
    scale = factorial(n) // factorial(n - order)
    return tuple(scale * c for c in de_casteljau(diffs, t))


def subdivide(points: Sequence[Sequence[object]], c: object) -> tuple[list[Point], list[Point]]:
    """Control polygons of b^n over [0, c] and over [c, 1], from the de Casteljau scheme at c.

    Left: c_j = b_0^j(c) (jaklic2013 (3.26)); right: d_j = b_j^(n-j)(c), j = 0..n, so that
    left(s) = b^n(c s) and right(s) = b^n(c + s (1 - c)).  For c outside [0, 1] the same formulas
    extrapolate (section 3.7: the polygon over [1, d] is the right piece for c = d, reversed).

    >>> left, right = subdivide([(0,), (1,), (3,)], "0.5")
    >>> [float(p[0]) for p in left], [float(p[0]) for p in right]
    ([0.0, 0.5, 1.25], [1.25, 2.0, 3.0])
    """
    levels = de_casteljau(points, c, all_levels=True)
    n = len(levels) - 1
    return [levels[j][0] for j in range(n + 1)], [levels[n - j][j] for j in range(n + 1)]


def _elevate_once(pts: list[Point]) -> list[Point]:
    m = len(pts)  # n + 1
    out = [pts[0]]
    for j in range(1, m):
        out.append(_lerp(pts[j], pts[j - 1], to_mpf(Fraction(j, m)), to_mpf(Fraction(m - j, m))))
    out.append(pts[-1])
    return out


def elevate(points: Sequence[Sequence[object]], r: int = 1) -> list[Point]:
    """Degree elevation by r steps of b_j^(1) = j/(n+1) b_(j-1) + (1 - j/(n+1)) b_j (jaklic2013 (3.31)).

    >>> [float(p[0]) for p in elevate([(0,), (3,)], 2)]
    [0.0, 1.0, 2.0, 3.0]
    """
    if isinstance(r, bool) or not isinstance(r, int) or r < 0:
        raise ValueError(f"r must be a non-negative int, got {r!r}")
    pts = _points(points)
    for _ in range(r):
        pts = _elevate_once(pts)
    return pts


def elevate_direct(points: Sequence[Sequence[object]], r: int) -> list[Point]:
    """E^r P in closed form: b_i^(r) = sum_j b_j C_n^j C_r^(i-j) / C_(n+r)^i (jaklic2013 (3.32), Izrek 9).

    >>> [float(p[0]) for p in elevate_direct([(0,), (1,), (0,)], 2)]
    [0.0, 0.5, 0.6666666666666666, 0.5, 0.0]
    """
    if isinstance(r, bool) or not isinstance(r, int) or r < 0:
        raise ValueError(f"r must be a non-negative int, got {r!r}")
    pts = _points(points)
    n, d = len(pts) - 1, len(pts[0])
    out = []
    for i in range(n + r + 1):
        js = range(max(0, i - r), min(n, i) + 1)
        coeffs = [to_mpf(Fraction(comb(n, j) * comb(r, i - j), comb(n + r, i))) for j in js]
        out.append(tuple(mpmath.fsum(a * pts[j][k] for a, j in zip(coeffs, js, strict=True))
                         for k in range(d)))
    return out


def _check_reducible(points: Sequence[Sequence[object]]) -> list[Point]:
    pts = _points(points)
    if len(pts) < 2:
        raise ValueError("degree reduction needs degree n >= 1")
    return pts


def reduce_forward(points: Sequence[Sequence[object]]) -> list[Point]:
    """Degree n -> n-1 by c_i = (n b_i - i c_(i-1)) / (n - i), i = 0..n-1 (jaklic2013 (3.36)).

    Inverts (3.35) b_i = i/n c_(i-1) + (n-i)/n c_i from the left (exact near b_0; c_0 = b_0).
    An extrapolation: numerically unstable for large n (section 3.12).

    >>> [float(p[0]) for p in reduce_forward(elevate([(0,), (5,), (1,)]))]
    [0.0, 5.0, 1.0]
    """
    pts = _check_reducible(points)
    n = len(pts) - 1
    out: list[Point] = []
    for i in range(n):
        prev = out[-1] if out else tuple(mpmath.mpf(0) for _ in pts[0])
        out.append(tuple((n * b - i * c) / (n - i) for b, c in zip(pts[i], prev, strict=True)))
    return out


def reduce_backward(points: Sequence[Sequence[object]]) -> list[Point]:
    """Degree n -> n-1 by c_(i-1) = (n b_i - (n-i) c_i) / i, i = n..1 (jaklic2013 (3.37)).

    Inverts (3.35) from the right (exact near b_n; c_(n-1) = b_n).  Unstable for large n.

    >>> [float(p[0]) for p in reduce_backward(elevate([(0,), (5,), (1,)]))]
    [0.0, 5.0, 1.0]
    """
    pts = _check_reducible(points)
    n = len(pts) - 1
    out: list[Point] = [tuple(mpmath.mpf(0) for _ in pts[0])] * n
    nxt = out[0]  # c_n, multiplied by n - n = 0
    for i in range(n, 0, -1):
        nxt = tuple((n * b - (n - i) * c) / i for b, c in zip(pts[i], nxt, strict=True))
        out[i - 1] = nxt
    return out


def cross_ratio(
    a: Sequence[object], b: Sequence[object], c: Sequence[object], d: Sequence[object]
) -> mpmath.mpf:
    """cr(a, b, c, d) = ratio(a, b, d) / ratio(a, c, d) of four collinear points (jaklic2013 (3.52)).

    ratio(a, x, b) = dist(a, x) / dist(x, b) with signed distances along the line (2.5).  With
    the coordinate s(p) = <p - a, d - a> / <d - a, d - a> this is (s_b / (1 - s_b)) / (s_c / (1 - s_c)).
    Needs a != d, c != a and b != d (else a ratio is 0 or infinite: ZeroDivisionError); points
    off the line a d (beyond rounding) raise ValueError.

    >>> print(cross_ratio((0,), (1,), (2,), (3,)), cross_ratio((0, 0), (2, 2), (1, 1), (3, 3)))
    0.25 4.0
    """
    pa, pb, pc, pd = _points([a, b, c, d])
    u = tuple(y - x for x, y in zip(pa, pd, strict=True))
    uu = mpmath.fsum(x * x for x in u)
    if uu == 0:
        raise ZeroDivisionError("cross_ratio: a == d")
    scale = max([mpmath.mpf(1)] + [abs(x) for p in (pa, pb, pc, pd) for x in p])
    s = []
    for p in (pb, pc):
        v = tuple(y - x for x, y in zip(pa, p, strict=True))
        sp = mpmath.fsum(x * y for x, y in zip(v, u, strict=True)) / uu
        off = max(abs(x - sp * y) for x, y in zip(v, u, strict=True))
        if off > scale * mpmath.mpf(2) ** (16 - mpmath.mp.prec):
            raise ValueError("cross_ratio: the points are not collinear")
        s.append(sp)
    sb, sc = s
    return (sb * (1 - sc)) / ((1 - sb) * sc)
