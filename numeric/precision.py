"""Working precision and conversion to mpmath numbers (the base layer of `casteljau.numeric`).

All evaluators of kms2007 (1), B1, B2, B3 run in `mpmath.mpf` at the precision set by
:func:`workdps`; exact inputs (int, Fraction, decimal strings) enter through :func:`to_mpf`.
"""

from __future__ import annotations

import numbers
from collections.abc import Iterator
from contextlib import contextmanager
from fractions import Fraction

import mpmath

__all__ = [
    "exact_or_mpf","workdps", "to_mpf", "one_minus", "rel_diff"]


@contextmanager
def workdps(digits: int) -> Iterator[int]:
    """Evaluate the block with ``digits`` significant decimal digits (wraps `mpmath.workdps`).

    >>> with workdps(30):
    ...     print(to_mpf(Fraction(1, 3)))
    0.333333333333333333333333333333
    """
    if isinstance(digits, bool) or not isinstance(digits, int) or digits < 1:
        raise ValueError(f"digits must be a positive int, got {digits!r}")
    with mpmath.workdps(digits):
        yield digits


def to_mpf(x: object) -> mpmath.mpf:
    """Convert int, Fraction (any Rational), str, float or mpf to an mpf at the current precision.

    A rational p/q is rounded once: ``mpf(p) / mpf(q)``.

    >>> with workdps(20):
    ...     print(to_mpf(Fraction(2, 3)), to_mpf("0.1"), to_mpf(7))
    0.66666666666666666667 0.1 7.0
    """
    if isinstance(x, mpmath.mpf):
        return +x  # unary plus rounds to the current precision
    if isinstance(x, numbers.Integral):
        return mpmath.mpf(int(x))
    if isinstance(x, numbers.Rational):
        return mpmath.mpf(x.numerator) / mpmath.mpf(x.denominator)
    if isinstance(x, (str, float)):
        return mpmath.mpf(x)
    if isinstance(x, numbers.Real):
        return mpmath.mpf(float(x))
    raise TypeError(f"cannot convert {type(x).__name__} to mpf")


def one_minus(*xs: object) -> mpmath.mpf:
    """Return ``1 - sum(xs)`` as mpf, computed exactly first when every x is rational.

    Used for the third barycentric coordinate 1 - x - y of (1) and for 1 - x in b_k^m(x),
    so that exact inputs near the hypotenuse do not lose digits to cancellation.

    >>> with workdps(15):
    ...     print(one_minus(Fraction(1, 3), Fraction(2, 3)))
    0.0
    """
    if all(isinstance(x, numbers.Rational) for x in xs):
        return to_mpf(1 - sum((Fraction(x) for x in xs), Fraction(0)))
    acc = mpmath.mpf(1)
    for x in xs:
        acc -= to_mpf(x)
    return acc


def _as_vector(a: object) -> list[mpmath.mpf] | None:
    if isinstance(a, (str, bytes)) or not hasattr(a, "__len__"):
        return None
    return [to_mpf(x) for x in a]  # type: ignore[union-attr]


def rel_diff(a: object, b: object) -> mpmath.mpf:
    """Relative difference ``max_k |a_k - b_k| / max(1, max_k |a_k|, max_k |b_k|)``.

    ``a`` and ``b`` are both scalars or both equal-length sequences; the error is relative to
    the size of the terms and absolute near zero.

    >>> print(rel_diff([1, 2], [1, "2.5"]))
    0.2
    >>> print(rel_diff(Fraction(1, 10**20), 0))
    1.0e-20
    """
    va, vb = _as_vector(a), _as_vector(b)
    if (va is None) != (vb is None):
        raise TypeError("rel_diff: cannot compare a scalar with a sequence")
    if va is None:
        va, vb = [to_mpf(a)], [to_mpf(b)]
    assert vb is not None
    if len(va) != len(vb):
        raise ValueError(f"rel_diff: lengths differ ({len(va)} != {len(vb)})")
    if not va:
        return mpmath.mpf(0)
    num = max(abs(x - y) for x, y in zip(va, vb, strict=True))
    den = max([mpmath.mpf(1)] + [abs(x) for x in va] + [abs(y) for y in vb])
    return num / den


def exact_or_mpf(*xs: object) -> list:
    """All-rational inputs -> Fractions (exact arithmetic); anything else -> everything to mpf.

    >>> exact_or_mpf(1, Fraction(1, 2)), exact_or_mpf(1, "0.5")
    ([Fraction(1, 1), Fraction(1, 2)], [mpf('1.0'), mpf('0.5')])
    """
    if all(isinstance(x, numbers.Rational) for x in xs):
        return [Fraction(x) for x in xs]  # type: ignore[arg-type]
    return [to_mpf(x) for x in xs]
