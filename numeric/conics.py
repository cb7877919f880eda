"""Plane conics a11 x^2 + 2 a12 xy + a22 y^2 + 2 a1 x + 2 a2 y + a = 0 (gms2006 (11), section 4).

A conic is the coefficient tuple ``c = (a11, a12, a22, a1, a2, a)``.  :func:`fit_conic` recovers
it from sample points, :func:`conic_invariants` gives (Δ, δ, ε) of gms2006, section 4, and
:func:`classify_conic` applies the classification of real conics by these invariants (Privalov,
*Analytic Geometry*, cited as [2] in gms2006) that yields Proposition 3.
"""

from __future__ import annotations

from collections.abc import Sequence

import mpmath

from .precision import to_mpf

__all__ = ["conic_value", "fit_conic", "conic_invariants", "classify_conic"]

Conic = tuple[mpmath.mpf, mpmath.mpf, mpmath.mpf, mpmath.mpf, mpmath.mpf, mpmath.mpf]


def _mpf_conic(c: Sequence[object]) -> Conic:
    if len(c) != 6:
        raise ValueError(f"a conic has 6 coefficients (a11, a12, a22, a1, a2, a), got {len(c)}")
    a11, a12, a22, a1, a2, a = (to_mpf(x) for x in c)
    return a11, a12, a22, a1, a2, a


def conic_value(c: Sequence[object], x: object, y: object) -> mpmath.mpf:
    """The left side a11 x^2 + 2 a12 xy + a22 y^2 + 2 a1 x + 2 a2 y + a of (11) at (x, y).

    >>> print(conic_value((1, 0, 1, 0, 0, -25), 3, 4), conic_value((1, 0, 1, 0, 0, -25), 0, 0))
    0.0 -25.0
    """
    a11, a12, a22, a1, a2, a = _mpf_conic(c)
    xm, ym = to_mpf(x), to_mpf(y)
    return mpmath.fsum([a11 * xm * xm, 2 * a12 * xm * ym, a22 * ym * ym, 2 * a1 * xm, 2 * a2 * ym, a])


def _normalized(c: Sequence[mpmath.mpf]) -> Conic:
    """c scaled so that max |coef| = 1, the first coefficient of modulus >= 1/2 being positive.

    (The sign rule ignores rounding noise in near-ties of the largest coefficients.)
    """
    big = max(abs(x) for x in c)
    if big == 0:
        raise ValueError("the zero polynomial is not a conic")
    lead = next(x for x in c if 2 * abs(x) >= big)
    scale = big if lead > 0 else -big
    a11, a12, a22, a1, a2, a = (x / scale for x in c)
    return a11, a12, a22, a1, a2, a


def fit_conic(points: Sequence[Sequence[object]]) -> Conic:
    """Least-squares conic (11) through >= 5 points: the null vector of the design matrix.

    The points are first centred at their centroid and scaled to mean distance sqrt(2) (so that
    the columns x^2, 2xy, y^2, 2x, 2y, 1 have comparable size); the conic of the normalised
    points is the right singular vector of the smallest singular value (`mpmath.svd_r`), and it
    is mapped back by M = T^T M' T, M the symmetric 3x3 matrix of (11) and T the normalising map
    in homogeneous coordinates.  The result is scaled so that max |coef| = 1, with the first
    coefficient of modulus >= 1/2 positive.

    >>> pts = [(1, 0), (0, 1), (-1, 0), (0, -1), ("0.6", "0.8"), ("-0.8", "0.6")]
    >>> [round(float(v), 12) + 0.0 for v in fit_conic(pts)]  # x^2 + y^2 - 1
    [1.0, 0.0, 1.0, 0.0, 0.0, -1.0]
    """
    if any(len(p) != 2 for p in points):
        raise ValueError("fit_conic needs plane points (x, y)")
    pts = [(to_mpf(p[0]), to_mpf(p[1])) for p in points]
    if len(pts) < 5:
        raise ValueError(f"fit_conic needs at least 5 points, got {len(pts)}")
    m = len(pts)
    cx = mpmath.fsum(x for x, _ in pts) / m
    cy = mpmath.fsum(y for _, y in pts) / m
    spread = mpmath.fsum(mpmath.hypot(x - cx, y - cy) for x, y in pts) / m
    if spread == 0:
        raise ValueError("fit_conic: all points coincide")
    s = mpmath.sqrt(2) / spread
    rows = []
    for x, y in pts:
        X, Y = s * (x - cx), s * (y - cy)
        rows.append([X * X, 2 * X * Y, Y * Y, 2 * X, 2 * Y, mpmath.mpf(1)])
    rows += [[mpmath.mpf(0)] * 6 for _ in range(6 - m)]  # zero rows keep the null space (m = 5)
    _, S, V = mpmath.svd_r(mpmath.matrix(rows))
    k = min(range(6), key=lambda i: S[i])
    b11, b12, b22, b1, b2, b = (V[k, j] for j in range(6))
    Mp = mpmath.matrix([[b11, b12, b1], [b12, b22, b2], [b1, b2, b]])
    T = mpmath.matrix([[s, 0, -s * cx], [0, s, -s * cy], [0, 0, 1]])
    M = T.T * Mp * T
    return _normalized([M[0, 0], M[0, 1], M[1, 1], M[0, 2], M[1, 2], M[2, 2]])


def conic_invariants(c: Sequence[object]) -> tuple[mpmath.mpf, mpmath.mpf, mpmath.mpf]:
    """(Δ, δ, ε) of gms2006, section 4: Δ = det [[a11, a12, a1], [a12, a22, a2], [a1, a2, a]],
    δ = a11 a22 - a12^2 and ε = a11 + a22 (invariant under rotations and translations).

    >>> [float(v) for v in conic_invariants((1, 0, 1, 0, 0, -1))]  # the unit circle
    [-1.0, 1.0, 2.0]
    """
    a11, a12, a22, a1, a2, a = _mpf_conic(c)
    Delta = a11 * (a22 * a - a2 * a2) - a12 * (a12 * a - a2 * a1) + a1 * (a12 * a2 - a22 * a1)
    return Delta, a11 * a22 - a12 * a12, a11 + a22


def classify_conic(c: Sequence[object], tol: object = None) -> str:
    """'ellipse', 'hyperbola', 'parabola' or 'degenerate' by the invariants (Privalov; gms2006 [2]).

    With c scaled so that max |coef| = 1 (Δ, δ, ε are homogeneous of degrees 3, 2, 1, so only
    signs and the tests below matter), the classification of real conics reads:

    * δ > tol: elliptic type; Δ ≠ 0 and Δ ε < 0 is a real **ellipse**.  Δ ε > 0 is the imaginary
      ellipse (no real point) and Δ = 0 a point (a pair of imaginary lines): both 'degenerate';
    * δ < -tol: hyperbolic type; Δ ≠ 0 is a **hyperbola**, Δ = 0 a pair of crossing lines;
    * |δ| <= tol: parabolic type; Δ ≠ 0 is a **parabola**, Δ = 0 a pair of parallel, coincident
      or imaginary lines.

    Here "Δ ≠ 0" means |Δ| > tol.  ``tol`` is relative to the size of the coefficients (it is
    applied after the scaling); it must exceed the error of c, and by default it is
    10^-(dps // 2) at the current precision.  Proposition 3 of gms2006 is this table applied to
    (11): Δ > 0, δ = 4 μ x1^2 y2^2 (1 - μ), and ε < 0 when μ < 1.

    >>> classify_conic((1, 0, 4, 0, 0, -4)), classify_conic((1, 0, -4, 0, 0, -4))
    ('ellipse', 'hyperbola')
    >>> classify_conic((0, 0, 1, -2, 0, 0)), classify_conic((1, 0, 1, 0, 0, 1))  # y^2 = 2x; no real point
    ('parabola', 'degenerate')
    >>> classify_conic((1, 0, -1, 0, 0, 0)), classify_conic((1, 0, 0, 0, 0, -1))  # x = ±y; x = ±1
    ('degenerate', 'degenerate')
    """
    t = mpmath.mpf(10) ** (-(mpmath.mp.dps // 2)) if tol is None else to_mpf(tol)
    if t < 0:
        raise ValueError("tol must be >= 0")
    Delta, delta, eps = conic_invariants(_normalized(list(_mpf_conic(c))))
    nonsingular = abs(Delta) > t
    if delta > t:
        return "ellipse" if nonsingular and Delta * eps < 0 else "degenerate"
    if delta < -t:
        return "hyperbola" if nonsingular else "degenerate"
    return "parabola" if nonsingular else "degenerate"
