"""Parameter maps of kms2007 (3), (6), (8) between Q = [0, 1]^2 and Δ, with their inverses.

Kind of the result: if every input is rational (int, Fraction) the arithmetic is exact and
Fractions are returned; otherwise every input is converted with `to_mpf` and mpf is returned.

Degenerate points, as the text treats them:

* (3) collapses the edge u = 1 of Q to the vertex (1, 0) of Δ; ``map3_inverse`` returns
  (1, v_free) there, so ``map3 o map3_inverse`` is the identity on all of Δ.
* (6) with u = 0 gives s = v and the text's choice t = 0; symmetrically ``map6_inverse`` takes
  v = 0 when s = 0.  The relations (6) hold in every case, but the single point (u, v) = (0, 1)
  is all that reaches the edge s = 1, so ``map6 o map6_inverse`` is the identity on Q except on
  {s = 1, t > 0} (where it returns (1, 0); B2(1, t) = P_0n is constant there).
* (8) is (6) with v' = 1 - v, with the same exceptional edge s = 1.
"""

from __future__ import annotations

from fractions import Fraction  # noqa: F401  (the doctests' numbers)

from casteljau.numeric.precision import exact_or_mpf

__all__ = [
    "map3",
    "map3_inverse",
    "map6",
    "map6_inverse",
    "map8",
    "map8_inverse",
]


def map3(u: object, v: object) -> tuple:
    """(3): x = u, y = (1-u) v; sends Q onto Δ.

    >>> map3(Fraction(1, 2), Fraction(1, 2))
    (Fraction(1, 2), Fraction(1, 4))
    """
    u, v = exact_or_mpf(u, v)
    return u, (1 - u) * v


def map3_inverse(x: object, y: object, v_free: object = 0) -> tuple:
    """Inverse of (3) on Δ: (x, y/(1-x)) if x < 1; (1, v_free) if x == 1 (then y = 0).

    >>> map3_inverse(Fraction(1, 2), Fraction(1, 4)), map3_inverse(1, 0, Fraction(1, 3))
    ((Fraction(1, 2), Fraction(1, 2)), (Fraction(1, 1), Fraction(1, 3)))
    """
    x, y, v_free = exact_or_mpf(x, y, v_free)
    if x == 1:
        return x, v_free
    return x, y / (1 - x)


def map6(u: object, v: object) -> tuple:
    """(6): s = (1-u) v, (1-s) t = u; t = u/(1-s) if u > 0, and t = 0 if u = 0 (as in the text).

    >>> map6(Fraction(1, 2), Fraction(1, 2)), map6(0, Fraction(1, 3))
    ((Fraction(1, 4), Fraction(2, 3)), (Fraction(1, 3), Fraction(0, 1)))
    """
    u, v = exact_or_mpf(u, v)
    s = (1 - u) * v
    if u == 0:
        return s, u * 0
    return s, u / (1 - s)


def map6_inverse(s: object, t: object) -> tuple:
    """Inverse of (6), the symmetric direction: u = (1-s) t; v = s/(1-u) if s > 0, v = 0 if s = 0.

    >>> map6_inverse(Fraction(1, 4), Fraction(2, 3)), map6_inverse(0, Fraction(1, 2))
    ((Fraction(1, 2), Fraction(1, 2)), (Fraction(1, 2), Fraction(0, 1)))
    """
    s, t = exact_or_mpf(s, t)
    u = (1 - s) * t
    if s == 0:
        return u, s
    return u, s / (1 - u)


def map8(u: object, v: object) -> tuple:
    """(8): s = (1-u)(1-v), (1-s) t = u; equal to map6(u, 1 - v).

    >>> map8(Fraction(1, 2), Fraction(1, 2))
    (Fraction(1, 4), Fraction(2, 3))
    """
    u, v = exact_or_mpf(u, v)
    return map6(u, 1 - v)


def map8_inverse(s: object, t: object) -> tuple:
    """Inverse of (8): (u, v') = map6_inverse(s, t), v = 1 - v'.

    >>> map8_inverse(Fraction(1, 4), Fraction(2, 3))
    (Fraction(1, 2), Fraction(1, 2))
    """
    u, w = map6_inverse(s, t)
    return u, 1 - w
