"""The four representations of one Bézier surface in kms2007: B0 (1) and B1, B2, B3 on Q.

A control net is a dict ``{(i, j): point}`` (:mod:`casteljau.numeric.nets`).  These evaluators
are the document's own (its numeric side: they import only :mod:`casteljau.numeric` and mpmath).
"""

from __future__ import annotations

from collections.abc import Callable

import mpmath

from casteljau.numeric.bernstein import bernstein_basis, multinomial
from casteljau.numeric.nets import Net, degree
from casteljau.numeric.precision import one_minus, to_mpf

__all__ = ["B0", "B0_casteljau", "B1", "B2", "B3"]

Point = tuple[mpmath.mpf, ...]


def _mpf_net(net: Net) -> tuple[int, dict[tuple[int, int], Point]]:
    n = degree(net)
    return n, {k: tuple(to_mpf(c) for c in p) for k, p in net.items()}


def _axpy(acc: list[mpmath.mpf], w: mpmath.mpf, p: Point) -> None:
    for k, c in enumerate(p):
        acc[k] += w * c


def B0(net: Net, x: object, y: object) -> Point:
    """Triangular Bernstein sum (1): sum_ij P_ij n!/(i! j! (n-i-j)!) x^i y^j (1-x-y)^(n-i-j).

    >>> net = {(0, 0): (0, 0), (1, 0): (1, 0), (0, 1): (0, 1)}  # degree 1: B0(x, y) = (x, y)
    >>> [float(c) for c in B0(net, "0.25", "0.5")]
    [0.25, 0.5]
    """
    n, pts = _mpf_net(net)
    xm, ym, wm = to_mpf(x), to_mpf(y), one_minus(x, y)
    one = mpmath.mpf(1)
    xp = [one] + [xm**e for e in range(1, n + 1)]
    yp = [one] + [ym**e for e in range(1, n + 1)]
    wp = [one] + [wm**e for e in range(1, n + 1)]
    acc = [mpmath.mpf(0)] * len(pts[(0, 0)])
    for (i, j), p in pts.items():
        _axpy(acc, multinomial(n, i, j) * xp[i] * yp[j] * wp[n - i - j], p)
    return tuple(acc)


def B0_casteljau(net: Net, x: object, y: object) -> Point:
    """B0 of (1) by the triangular de Casteljau algorithm (independent of the Bernstein sum).

    P_ij has barycentric index (i, j, n-i-j); each step replaces the net of degree r by the net
    of degree r-1 with points x P_{i+1,j} + y P_{i,j+1} + (1-x-y) P_ij.

    >>> net = {(0, 0): (0,), (1, 0): (0,), (0, 1): (0,), (2, 0): (1,), (1, 1): (0,), (0, 2): (0,)}
    >>> print(B0_casteljau(net, "0.5", "0.25")[0])  # B0 = x^2
    0.25
    """
    n, pts = _mpf_net(net)
    xm, ym, wm = to_mpf(x), to_mpf(y), one_minus(x, y)
    level = pts
    for r in range(n - 1, -1, -1):
        level = {
            (i, j): tuple(
                xm * a + ym * b + wm * c
                for a, b, c in zip(level[(i + 1, j)], level[(i, j + 1)], level[(i, j)], strict=True)
            )
            for i in range(r + 1)
            for j in range(r + 1 - i)
        }
    return level[(0, 0)]


def _square_sum(
    net: Net, s: object, t: object, index: Callable[[int, int, int], tuple[int, int]]
) -> Point:
    """Kernel of B1, B2, B3: sum_i sum_{j<=n-i} P_{index(n,i,j)} b_i^n(s) b_j^{n-i}(t)."""
    n, pts = _mpf_net(net)
    bs = bernstein_basis(n, s)
    acc = [mpmath.mpf(0)] * len(pts[(0, 0)])
    for i in range(n + 1):
        bt = bernstein_basis(n - i, t)
        for j in range(n - i + 1):
            _axpy(acc, bs[i] * bt[j], pts[index(n, i, j)])
    return tuple(acc)


def B1(net: Net, u: object, v: object) -> Point:
    """B1(u, v) = sum_i sum_{j<=n-i} P_ij b_i^n(u) b_j^{n-i}(v) on Q (kms2007, section 2).

    >>> net = {(0, 0): (0, 0), (1, 0): (1, 0), (0, 1): (0, 1)}  # B1(u, v) = (u, (1-u) v)
    >>> [float(c) for c in B1(net, "0.5", "0.5")]
    [0.5, 0.25]
    """
    return _square_sum(net, u, v, lambda n, i, j: (i, j))


def B2(net: Net, s: object, t: object) -> Point:
    """B2(s, t) = sum_i sum_{j<=n-i} P_ji b_i^n(s) b_j^{n-i}(t) on Q (kms2007, section 3).

    >>> net = {(0, 0): (0, 0), (1, 0): (1, 0), (0, 1): (0, 1)}  # B2(s, t) = ((1-s) t, s)
    >>> [float(c) for c in B2(net, "0.5", "0.5")]
    [0.25, 0.5]
    """
    return _square_sum(net, s, t, lambda n, i, j: (j, i))


def B3(net: Net, s: object, t: object) -> Point:
    """B3(s, t) = sum_i sum_{j<=n-i} P_{j,n-i-j} b_i^n(s) b_j^{n-i}(t) on Q (kms2007, section 4).

    >>> net = {(0, 0): (0, 0), (1, 0): (1, 0), (0, 1): (0, 1)}  # B3 = ((1-s) t, (1-s)(1-t))
    >>> [float(c) for c in B3(net, "0.5", "0.25")]
    [0.125, 0.375]
    """
    return _square_sum(net, s, t, lambda n, i, j: (j, n - i - j))
