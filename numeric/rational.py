"""Rational Bézier curves of any degree n in R^d (gms2006 (1)-(3), Farin [1, ch. 12] as cited there).

R(u) = sum_i w_i b_i^n(u) P_i / sum_i w_i b_i^n(u) with positive weights w_i; for n = 2 this is
gms2006 (1).  Control points are sequences of numbers (int, Fraction, str, mpf), all of one
dimension d; results are tuples of mpf at the current precision (see :func:`workdps`).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Literal, overload

import mpmath

from .bernstein import bernstein_basis
from .precision import one_minus, to_mpf

__all__ = [
    "rational_bezier",
    "rational_casteljau",
    "homogeneous_lift",
    "project",
    "barycentric_weights2",
    "mu",
    "rational_derivative",
    "solve_parameter",
]

Point = tuple[mpmath.mpf, ...]
Level = list[tuple[Point, mpmath.mpf]]


def _mpf_points(points: Sequence[Sequence[object]]) -> list[Point]:
    if len(points) == 0:
        raise ValueError("need at least one control point")
    pts = [tuple(to_mpf(c) for c in p) for p in points]
    dims = {len(p) for p in pts}
    if len(dims) != 1 or 0 in dims:
        raise ValueError(f"control points must share one dimension >= 1, got {sorted(dims)}")
    return pts


def _mpf_weights(weights: Sequence[object], count: int) -> list[mpmath.mpf]:
    ws = [to_mpf(w) for w in weights]
    if len(ws) != count:
        raise ValueError(f"{count} control points but {len(ws)} weights")
    if any(not w > 0 for w in ws):
        raise ValueError("weights must be positive")
    return ws


def _curve(
    points: Sequence[Sequence[object]], weights: Sequence[object]
) -> tuple[list[Point], list[mpmath.mpf]]:
    pts = _mpf_points(points)
    return pts, _mpf_weights(weights, len(pts))


def rational_bezier(points: Sequence[Sequence[object]], weights: Sequence[object], u: object) -> Point:
    """Quotient form sum_i w_i b_i^n(u) P_i / sum_i w_i b_i^n(u) (gms2006 (1) for n = 2).

    >>> with mpmath.workdps(30):  # the quarter circle of gms2006, section 2, at u = 1/2: (cos, sin)(pi/4)
    ...     x, y = rational_bezier([(1, 0), (1, 1), (0, 1)], [1, mpmath.sqrt(2) / 2, 1], "0.5")
    ...     print(mpmath.nstr(x, 25), x == y, abs(x**2 + y**2 - 1) < mpmath.mpf(10) ** -29)
    0.7071067811865475244008444 True True
    """
    pts, ws = _curve(points, weights)
    basis = bernstein_basis(len(pts) - 1, u)
    coeffs = [w * b for w, b in zip(ws, basis, strict=True)]
    den = mpmath.fsum(coeffs)
    return tuple(mpmath.fsum(c * p[k] for c, p in zip(coeffs, pts, strict=True)) / den
                 for k in range(len(pts[0])))


def homogeneous_lift(points: Sequence[Sequence[object]], weights: Sequence[object]) -> list[Point]:
    """The points (w_i x_i1, ..., w_i x_id, w_i) of R^(d+1) (the P-hat_i of gms2006, section 2).

    >>> [[float(c) for c in q] for q in homogeneous_lift([(1, 2), (3, 4)], [2, "0.5"])]
    [[2.0, 4.0, 2.0], [1.5, 2.0, 0.5]]
    """
    pts, ws = _curve(points, weights)
    return [tuple(w * c for c in p) + (w,) for p, w in zip(pts, ws, strict=True)]


def project(X: Sequence[object]) -> Point:
    """Central projection (X_1 / X_{d+1}, ..., X_d / X_{d+1}) of R^(d+1) minus {X_{d+1} = 0} to R^d.

    >>> [float(c) for c in project((2, 4, 2))]
    [1.0, 2.0]
    """
    xs = [to_mpf(c) for c in X]
    if len(xs) < 2:
        raise ValueError("project needs a point of dimension >= 2")
    if xs[-1] == 0:
        raise ZeroDivisionError("project: last homogeneous coordinate is 0")
    return tuple(c / xs[-1] for c in xs[:-1])


@overload
def rational_casteljau(points: Sequence[Sequence[object]], weights: Sequence[object], u: object,
                       all_levels: Literal[False] = ...) -> Point: ...


@overload
def rational_casteljau(points: Sequence[Sequence[object]], weights: Sequence[object], u: object,
                       all_levels: Literal[True]) -> list[Level]: ...


def rational_casteljau(
    points: Sequence[Sequence[object]], weights: Sequence[object], u: object, all_levels: bool = False
) -> Point | list[Level]:
    """Rational de Casteljau algorithm: de Casteljau on the lift (w_i P_i, w_i), projected at every step.

    w_i^r = (1-u) w_i^(r-1) + u w_(i+1)^(r-1) and
    P_i^r = ((1-u) w_i^(r-1) P_i^(r-1) + u w_(i+1)^(r-1) P_(i+1)^(r-1)) / w_i^r  (Farin [1, ch. 12]),
    so for u in [0, 1] each intermediate point is a convex combination of two points of the level
    above (never a quotient of two separately computed sums).  Returns R(u) = P_0^n, or with
    ``all_levels=True`` the levels r = 0..n, each a list of (P_i^r, w_i^r).

    >>> levels = rational_casteljau([(0,), (1,), (2,)], [1, 2, 1], "0.5", all_levels=True)
    >>> [[(float(p[0]), float(w)) for p, w in lev] for lev in levels]
    [[(0.0, 1.0), (1.0, 2.0), (2.0, 1.0)], [(0.6666666666666666, 1.5), (1.3333333333333333, 1.5)], \
[(1.0, 1.5)]]
    """
    pts, ws = _curve(points, weights)
    um, vm = to_mpf(u), one_minus(u)
    level: Level = list(zip(pts, ws, strict=True))
    levels = [level]
    for _ in range(len(pts) - 1):
        nxt: Level = []
        for (p, w), (q, v) in zip(level, level[1:], strict=False):
            a, b = vm * w, um * v
            wr = a + b
            nxt.append((tuple((a * x + b * y) / wr for x, y in zip(p, q, strict=True)), wr))
        level = nxt
        levels.append(level)
    return levels if all_levels else level[0][0]


def rational_derivative(points: Sequence[Sequence[object]], weights: Sequence[object], u: object) -> Point:
    """R'(u) by the quotient rule on the lift X(u) = (W R, W): R' = (X'_(1..d) - W' R) / W.

    X' = n sum_i b_i^(n-1)(u) (Q_(i+1) - Q_i) over the lifted points Q_i (the hodograph).

    >>> [float(c) for c in rational_derivative([(0, 0), (1, 0), (1, 1)], [1, 1, 1], 0)]  # 2 (P1 - P0)
    [2.0, 0.0]
    """
    lifted = homogeneous_lift(points, weights)
    n = len(lifted) - 1
    d = len(lifted[0]) - 1
    basis = bernstein_basis(n, u)
    X = [mpmath.fsum(b * q[k] for b, q in zip(basis, lifted, strict=True)) for k in range(d + 1)]
    if n == 0:
        return tuple(mpmath.mpf(0) for _ in range(d))
    db = bernstein_basis(n - 1, u)
    dX = [n * mpmath.fsum(b * (q1[k] - q0[k]) for b, q0, q1 in zip(db, lifted, lifted[1:], strict=False))
          for k in range(d + 1)]
    W, dW = X[d], dX[d]
    return tuple((dX[k] - dW * X[k] / W) / W for k in range(d))


def barycentric_weights2(w0: object, w1: object, w2: object, u: object) -> tuple[mpmath.mpf, ...]:
    """(λ0, λ1, λ2) = (w0 (1-u)^2, 2 w1 (1-u) u, w2 u^2) / w of gms2006 (2), w their sum.

    >>> [float(x) for x in barycentric_weights2(1, 1, 1, "0.5")]
    [0.25, 0.5, 0.25]
    """
    ws = _mpf_weights([w0, w1, w2], 3)
    um, vm = to_mpf(u), one_minus(u)
    terms = (ws[0] * vm**2, 2 * ws[1] * vm * um, ws[2] * um**2)
    w = mpmath.fsum(terms)
    return tuple(t / w for t in terms)


def mu(w0: object, w1: object, w2: object) -> mpmath.mpf:
    """μ = w1^2 / (w0 w2) of gms2006 (3): 4 μ λ0 λ2 = λ1^2 (ellipse/parabola/hyperbola: μ <, =, > 1).

    >>> print(mu(1, 2, 4))
    1.0
    """
    a, b, c = _mpf_weights([w0, w1, w2], 3)
    return b**2 / (a * c)


def solve_parameter(w0: object, w1: object, w2: object, lam2: object) -> mpmath.mpf:
    """The unique u in [0, 1] with w2 u^2 / w(u) = λ2 (gms2006, proof of Proposition 1).

    For 0 < λ2 < 1 the root lies in (0, 1) and, with s = u / (1-u), w2 u^2 = λ2 w(u) divided by
    (1-u)^2 is the quadratic (1-λ2) w2 s^2 - 2 λ2 w1 s - λ2 w0 = 0, whose leading and constant
    terms have opposite signs: one positive root s = (λ2 w1 + sqrt(λ2^2 w1^2 + λ2 (1-λ2) w0 w2))
    / ((1-λ2) w2), a sum of positive terms (no cancellation).  Then u = s / (1+s).
    λ2 = 0 gives 0 and λ2 = 1 gives 1 (the endpoints P0, P2).

    >>> print(solve_parameter(1, 1, 1, "0.25"), solve_parameter(1, 2, 3, 0), solve_parameter(1, 2, 3, 1))
    0.5 0.0 1.0
    """
    a0, a1, a2 = _mpf_weights([w0, w1, w2], 3)
    lam = to_mpf(lam2)
    if not 0 <= lam <= 1:
        raise ValueError(f"lam2 must lie in [0, 1], got {lam2!r}")
    if lam == 0:
        return mpmath.mpf(0)
    rest = one_minus(lam2)  # exact for rational λ2
    if rest == 0:
        return mpmath.mpf(1)
    num = lam * a1 + mpmath.sqrt((lam * a1) ** 2 + lam * rest * a0 * a2)
    return num / (num + rest * a2)
