"""Sample points of Q and Δ (random, boundary, constant-step grids) and the Hausdorff distance.

The grids are the "constant step in each parameter" grids of kms2007, section 5 (figures 1-4).
"""

from __future__ import annotations

import math
import random
from collections.abc import Sequence
from fractions import Fraction

import mpmath
import numpy as np

from .precision import exact_or_mpf, to_mpf

__all__ = [
    "EXACT_PAIRS_LIMIT",
    "in_triangle",
    "in_square",
    "random_rational",
    "random_point_square",
    "random_point_triangle",
    "boundary_points_square",
    "boundary_points_triangle",
    "grid_square",
    "grid_triangle",
    "hausdorff",
]

#: `hausdorff` uses exact mpf arithmetic when len(A) * len(B) is at most this, else numpy float.
EXACT_PAIRS_LIMIT = 10_000

F = Fraction


def random_rational(
    rng: random.Random, lo: object = 0, hi: object = 1, den: int = 1000
) -> Fraction:
    """Random p/q in [lo, hi] with q uniform in 1..den and p uniform among the admissible ones.

    >>> x = random_rational(random.Random(1), -1, 1, 7)
    >>> -1 <= x <= 1 and x.denominator <= 7
    True
    """
    lo_f, hi_f = F(lo), F(hi)  # type: ignore[arg-type]
    if lo_f > hi_f or den < 1:
        raise ValueError("need lo <= hi and den >= 1")
    while True:
        q = rng.randint(1, den)
        a, b = math.ceil(lo_f * q), math.floor(hi_f * q)
        if a <= b:
            return F(rng.randint(a, b), q)


def random_point_square(rng: random.Random, den: int = 1000) -> tuple[Fraction, Fraction]:
    """Random rational point of Q = [0, 1]^2."""
    return random_rational(rng, 0, 1, den), random_rational(rng, 0, 1, den)


def random_point_triangle(rng: random.Random, den: int = 1000) -> tuple[Fraction, Fraction]:
    """Random rational point of Δ: a point of Q, reflected through (1/2, 1/2) if x + y > 1."""
    x, y = random_point_square(rng, den)
    return (1 - x, 1 - y) if x + y > 1 else (x, y)


def _unique(points: list[tuple[Fraction, Fraction]]) -> list[tuple[Fraction, Fraction]]:
    return list(dict.fromkeys(points))


def boundary_points_square() -> list[tuple[Fraction, Fraction]]:
    """Corners, edge midpoints and a few more edge points of Q (all exact).

    Contains the degenerate edges of (3), (6), (8): u = 0, u = 1, v = 0, v = 1, e.g. (0, 1).

    >>> pts = boundary_points_square()
    >>> all(p in pts for p in [(0, 0), (1, 0), (0, 1), (1, 1), (F(1, 2), 1)])
    True
    """
    ts = [F(0), F(1, 3), F(1, 2), F(3, 4), F(1)]
    pts = [(t, F(0)) for t in ts] + [(F(1), t) for t in ts]
    pts += [(t, F(1)) for t in ts] + [(F(0), t) for t in ts]
    return _unique(pts)


def boundary_points_triangle() -> list[tuple[Fraction, Fraction]]:
    """Corners, edge midpoints and a few more edge points of Δ (all exact).

    Contains the degenerate vertex (1, 0) of (3) and the hypotenuse x + y = 1.

    >>> pts = boundary_points_triangle()
    >>> all(p in pts for p in [(0, 0), (1, 0), (0, 1), (F(1, 2), F(1, 2))])
    True
    """
    ts = [F(0), F(1, 3), F(1, 2), F(3, 4), F(1)]
    pts = [(t, F(0)) for t in ts] + [(F(0), t) for t in ts] + [(t, 1 - t) for t in ts]
    return _unique(pts)


def grid_square(m: int) -> list[tuple[Fraction, Fraction]]:
    """(i/m, j/m) for 0 <= i, j <= m, row-major in i: the constant-step grid of Q.

    >>> len(grid_square(4)), [tuple(map(str, p)) for p in grid_square(2)[:4]]
    (25, [('0', '0'), ('0', '1/2'), ('0', '1'), ('1/2', '0')])
    """
    if m < 1:
        raise ValueError("grid step count m must be >= 1")
    return [(F(i, m), F(j, m)) for i in range(m + 1) for j in range(m + 1)]


def grid_triangle(m: int) -> list[tuple[Fraction, Fraction]]:
    """(i/m, j/m) for i, j >= 0, i + j <= m, row-major in i: the constant-step grid of Δ.

    >>> len(grid_triangle(4))
    15
    """
    if m < 1:
        raise ValueError("grid step count m must be >= 1")
    return [(F(i, m), F(j, m)) for i in range(m + 1) for j in range(m + 1 - i)]


def _hausdorff_exact(A: Sequence[Sequence[object]], B: Sequence[Sequence[object]]) -> mpmath.mpf:
    a = [[to_mpf(c) for c in p] for p in A]
    b = [[to_mpf(c) for c in p] for p in B]
    d2 = [[sum(((x - y) ** 2 for x, y in zip(p, q, strict=True)), mpmath.mpf(0)) for q in b]
          for p in a]
    ab = max(min(row) for row in d2)
    ba = max(min(d2[i][k] for i in range(len(a))) for k in range(len(b)))
    return mpmath.sqrt(max(ab, ba))


def _hausdorff_float(A: Sequence[Sequence[object]], B: Sequence[Sequence[object]]) -> mpmath.mpf:
    a = np.array([[float(c) for c in p] for p in A], dtype=float)  # type: ignore[arg-type]
    b = np.array([[float(c) for c in p] for p in B], dtype=float)  # type: ignore[arg-type]
    col_min = np.full(len(b), np.inf)
    ab = 0.0
    chunk = max(1, 4_000_000 // max(1, len(b) * a.shape[1]))
    for start in range(0, len(a), chunk):
        d2 = ((a[start : start + chunk, None, :] - b[None, :, :]) ** 2).sum(axis=2)
        ab = max(ab, float(d2.min(axis=1).max()))
        np.minimum(col_min, d2.min(axis=0), out=col_min)
    return mpmath.sqrt(mpmath.mpf(max(ab, float(col_min.max()))))


def hausdorff(
    A: Sequence[Sequence[object]], B: Sequence[Sequence[object]], exact: bool | None = None
) -> mpmath.mpf:
    """Two-sided Euclidean Hausdorff distance max(sup_a d(a, B), sup_b d(b, A)) of finite sets.

    With ``exact=None`` it is computed in mpf at the current precision if
    len(A) * len(B) <= EXACT_PAIRS_LIMIT, otherwise in numpy float64 (about 1e-16 relative
    accuracy, chunked to bound memory); ``exact=True/False`` forces either.  Returns mpf.

    >>> print(hausdorff([(0, 0)], [(3, 4), (0, 1)]))
    5.0
    >>> print(hausdorff([(0, 0), (1, 0)], [(0, 0)], exact=False))
    1.0
    """
    if not A or not B:
        raise ValueError("hausdorff: both point sets must be non-empty")
    dims = {len(p) for p in A} | {len(p) for p in B}
    if len(dims) != 1:
        raise ValueError(f"hausdorff: points of mixed dimensions {sorted(dims)}")
    if exact is None:
        exact = len(A) * len(B) <= EXACT_PAIRS_LIMIT
    return _hausdorff_exact(A, B) if exact else _hausdorff_float(A, B)


def in_triangle(x: object, y: object, tol: object = 0) -> bool:
    """(x, y) in Δ = {x >= 0, y >= 0, x + y <= 1}, up to ``tol`` (exact by default).

    >>> in_triangle(Fraction(1, 2), Fraction(1, 2)), in_triangle(Fraction(1, 2), Fraction(2, 3))
    (True, False)
    """
    x, y, tol = exact_or_mpf(x, y, tol)
    return x >= -tol and y >= -tol and x + y <= 1 + tol


def in_square(u: object, v: object, tol: object = 0) -> bool:
    """(u, v) in Q = [0, 1]^2, up to ``tol`` (exact by default).

    >>> in_square(0, 1), in_square(Fraction(-1, 10**9), 0), in_square(-1e-9, 0, tol=1e-6)
    (True, False, True)
    """
    u, v, tol = exact_or_mpf(u, v, tol)
    return -tol <= u <= 1 + tol and -tol <= v <= 1 + tol
