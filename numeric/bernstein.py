"""Bernstein kernels: b_k^m(x) (kms2007, definition after (2)) and the triangular basis of (1)."""

from __future__ import annotations

from math import factorial

import mpmath

from .precision import one_minus, to_mpf

__all__ = ["binom", "multinomial", "bernstein", "bernstein_basis", "tri_bernstein"]


def binom(m: int, k: int) -> int:
    """Exact C_m^k, with the convention C_m^k = 0 unless 0 <= k <= m.

    >>> binom(5, 2), binom(3, 4), binom(-1, 0), binom(0, 0)
    (10, 0, 0, 1)
    """
    if not 0 <= k <= m:
        return 0
    return factorial(m) // (factorial(k) * factorial(m - k))


def multinomial(n: int, i: int, j: int) -> int:
    """Exact n! / (i! j! (n-i-j)!) of (1); 0 if i, j or n-i-j is negative.

    It equals C_n^i C_{n-i}^j (the identity used in the proof of Proposition 1).

    >>> multinomial(3, 1, 1), multinomial(2, 3, 0)
    (6, 0)
    """
    k = n - i - j
    if i < 0 or j < 0 or k < 0:
        return 0
    return factorial(n) // (factorial(i) * factorial(j) * factorial(k))


def _ipow(x: mpmath.mpf, e: int) -> mpmath.mpf:
    """x**e for an integer e >= 0, with 0**0 == 1."""
    return mpmath.mpf(1) if e == 0 else x**e


def bernstein(k: int, m: int, x: object) -> mpmath.mpf:
    """b_k^m(x) = C_m^k x^k (1-x)^(m-k); 0 unless 0 <= k <= m; 0**0 == 1.

    >>> print(bernstein(1, 2, "0.5"), bernstein(0, 0, 0), bernstein(3, 2, "0.5"))
    0.5 1.0 0.0
    """
    c = binom(m, k)
    if c == 0:
        return mpmath.mpf(0)
    return c * _ipow(to_mpf(x), k) * _ipow(one_minus(x), m - k)


def bernstein_basis(m: int, x: object) -> list[mpmath.mpf]:
    """All of b_0^m(x), ..., b_m^m(x) (empty for m < 0), sharing the powers of x and 1-x.

    >>> [float(b) for b in bernstein_basis(2, "0.5")]
    [0.25, 0.5, 0.25]
    """
    if m < 0:
        return []
    xm, wm = to_mpf(x), one_minus(x)
    xp = [_ipow(xm, e) for e in range(m + 1)]
    wp = [_ipow(wm, e) for e in range(m + 1)]
    return [binom(m, k) * xp[k] * wp[m - k] for k in range(m + 1)]


def tri_bernstein(i: int, j: int, n: int, x: object, y: object) -> mpmath.mpf:
    """n!/(i! j! (n-i-j)!) x^i y^j (1-x-y)^(n-i-j), the basis of (1); 0 if an index is negative.

    >>> print(tri_bernstein(1, 1, 2, "0.5", "0.5"), tri_bernstein(0, 0, 0, 1, 0))
    0.5 1.0
    """
    c = multinomial(n, i, j)
    if c == 0:
        return mpmath.mpf(0)
    return c * _ipow(to_mpf(x), i) * _ipow(to_mpf(y), j) * _ipow(one_minus(x, y), n - i - j)
