"""Triangular control nets in the (i, j) notation: ``{(i, j): point}`` over all i, j >= 0 with
i + j <= n (a point is a tuple of numbers of any dimension); the degree n is max(i + j)."""

from __future__ import annotations

import random
from collections.abc import Mapping, Sequence
from fractions import Fraction

from .sampling import random_rational

__all__ = ["Net", "degree", "random_net"]

Net = Mapping[tuple[int, int], Sequence[object]]


def degree(net: Net) -> int:
    """Degree n = max(i + j) of a triangular control net (validates the net).

    >>> degree({(0, 0): (0,), (1, 0): (1,), (0, 1): (2,)})
    1
    """
    if not net:
        raise ValueError("empty control net")
    n = max(i + j for i, j in net)
    expected = {(i, j) for i in range(n + 1) for j in range(n + 1 - i)}
    if set(net) != expected:
        raise ValueError(f"control net keys must be exactly {{(i, j): i, j >= 0, i + j <= {n}}}")
    dims = {len(p) for p in net.values()}
    if len(dims) != 1:
        raise ValueError(f"control points of mixed dimensions {sorted(dims)}")
    return n


def random_net(
    rng: random.Random, n: int, dim: int = 3, lo: int = -5, hi: int = 5, den: int = 97
) -> dict[tuple[int, int], tuple[Fraction, ...]]:
    """Random degree-n control net with Fraction coordinates p/q in [lo, hi], q in 1..den.

    >>> net = random_net(random.Random(0), 2, dim=2)
    >>> sorted(net) == [(0, 0), (0, 1), (0, 2), (1, 0), (1, 1), (2, 0)], degree(net)
    (True, 2)
    """
    if n < 0 or dim < 1:
        raise ValueError("need n >= 0 and dim >= 1")
    return {
        (i, j): tuple(random_rational(rng, lo, hi, den) for _ in range(dim))
        for i in range(n + 1)
        for j in range(n + 1 - i)
    }
