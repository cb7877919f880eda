"""Tests of casteljau.numeric.curves (jaklic2013, chapter 3: polynomial Bézier curves).

The references written here are independent of the module and exact (fractions.Fraction): the
Bernstein sum, the explicit blossom as a sum over subsets (jaklic2013, section 3.8), the power
form (3.29) for derivatives, the coefficient identity (3.30) for elevation and signed 1-D
ratios (2.5) for the cross ratio.  Module results (mpf) are compared at 15, 50 and 200 digits to
10^-(digits-5) relative (`rel_diff`).
"""

from __future__ import annotations

import ast
import itertools
import math
import random
from fractions import Fraction as F
from pathlib import Path

import mpmath
import pytest

from casteljau.numeric import (
    bezier,
    blossom,
    cross_ratio,
    de_casteljau,
    derivative,
    elevate,
    elevate_direct,
    forward_difference,
    hodograph,
    rational_casteljau,
    reduce_backward,
    reduce_forward,
    rel_diff,
    subdivide,
    to_mpf,
    workdps,
)

DIGITS = [15, 50, 200]
DEGREES = range(6)
CURVES_PY = Path(__file__).resolve().parents[1] / "numeric" / "curves.py"


def tol(digits: int) -> mpmath.mpf:
    return mpmath.mpf(10) ** (5 - digits)


def rnd(rng: random.Random, lo: int = -5, hi: int = 5) -> F:
    q = rng.randint(1, 97)
    return F(rng.randint(lo * q, hi * q), q)


def random_points(rng: random.Random, n: int, dim: int) -> list[tuple[F, ...]]:
    return [tuple(rnd(rng) for _ in range(dim)) for _ in range(n + 1)]


def close(a, b, digits: int) -> bool:
    return rel_diff(a, b) <= tol(digits)


def close_polys(A, B, digits: int) -> bool:
    return len(A) == len(B) and all(close(p, q, digits) for p, q in zip(A, B, strict=True))


# --- exact references (independent of the module) -------------------------------------------


def ref_binom(n: int, k: int) -> int:
    return math.comb(n, k) if 0 <= k <= n else 0


def ref_bernstein(j: int, n: int, t: F) -> F:
    return math.comb(n, j) * t**j * (1 - t) ** (n - j) if 0 <= j <= n else F(0)


def ref_bezier(points, t: F) -> tuple[F, ...]:
    n = len(points) - 1
    return tuple(sum((ref_bernstein(j, n, t) * p[k] for j, p in enumerate(points)), F(0))
                 for k in range(len(points[0])))


def ref_levels(points, t: F) -> list[list[tuple[F, ...]]]:
    """b_i^r = sum_j b_(i+j) B_j^r(t) (Izrek 5, (3.8))."""
    n = len(points) - 1
    return [[ref_bezier(points[i:i + r + 1], t) for i in range(n - r + 1)] for r in range(n + 1)]


def ref_blossom(points, args) -> tuple[F, ...]:
    """b[t_1..t_n] = sum_j b_j sum_{|S| = j} prod_{i in S} t_i prod_{i not in S} (1 - t_i) (section 3.8)."""
    n = len(points) - 1
    out = [F(0)] * len(points[0])
    for j, p in enumerate(points):
        w = F(0)
        for S in itertools.combinations(range(n), j):
            w += math.prod((F(args[i]) if i in S else 1 - F(args[i]) for i in range(n)), start=F(1))
        out = [o + w * c for o, c in zip(out, p, strict=True)]
    return tuple(out)


def ref_power(points) -> list[tuple[F, ...]]:
    """Monomial coefficients a_k = sum_i b_i m_ik, m_ik = (-1)^(k-i) C_n^k C_k^i (Izrek 8, (3.29))."""
    n = len(points) - 1
    return [tuple(sum((F((-1) ** (k - i) * math.comb(n, k) * math.comb(k, i)) * p[d]
                       for i, p in enumerate(points) if i <= k), F(0)) for d in range(len(points[0])))
            for k in range(n + 1)]


def ref_derivative(points, t: F, r: int) -> tuple[F, ...]:
    a = ref_power(points)
    return tuple(sum((F(math.perm(k, r)) * t ** (k - r) * c[d] for k, c in enumerate(a) if k >= r), F(0))
                 for d in range(len(points[0])))


def ref_elevate(points, r: int = 1) -> list[tuple[F, ...]]:
    """b_j^(1) C_(n+1)^j = b_j C_n^j + b_(j-1) C_n^(j-1), from (3.30), r times."""
    pts = [tuple(F(c) for c in p) for p in points]
    for _ in range(r):
        n, dim = len(pts) - 1, len(pts[0])
        zero = (F(0),) * dim
        pts = [tuple(((pts[j] if j <= n else zero)[k] * ref_binom(n, j)
                      + (pts[j - 1] if j >= 1 else zero)[k] * ref_binom(n, j - 1)) / ref_binom(n + 1, j)
                     for k in range(dim)) for j in range(n + 2)]
    return pts


def ref_reduce(points, forward: bool) -> list[tuple[F, ...]]:
    """Solve b_i = i/n c_(i-1) + (n-i)/n c_i (3.35) from the left (rows 0..n-1) or the right (rows n..1)."""
    n, dim = len(points) - 1, len(points[0])
    c: list[tuple[F, ...] | None] = [None] * n
    if forward:
        for i in range(n):
            prev = c[i - 1] if i else (F(0),) * dim
            c[i] = tuple((F(b) - F(i, n) * q) / F(n - i, n) for b, q in zip(points[i], prev, strict=True))
    else:
        for i in range(n, 0, -1):
            nxt = c[i] if i < n else (F(0),) * dim
            c[i - 1] = tuple((F(b) - F(n - i, n) * q) / F(i, n) for b, q in zip(points[i], nxt, strict=True))
    return c  # type: ignore[return-value]


# --- de Casteljau, Bernstein sum, blossom -----------------------------------------------------


@pytest.mark.parametrize("digits", DIGITS)
def test_de_casteljau_and_bezier_against_exact(digits: int) -> None:
    rng = random.Random(digits)
    with workdps(digits):
        for n in DEGREES:
            for dim in (1, 2, 3):
                pts = random_points(rng, n, dim)
                for t in (F(0), F(1), rnd(rng, 0, 1), rnd(rng, -2, 3), "0.3"):
                    ref = ref_bezier(pts, F(t))
                    assert close(bezier(pts, t), ref, digits)
                    assert close(de_casteljau(pts, t), ref, digits)
                    assert close(de_casteljau(pts, t), bezier(pts, t), digits)
                    levels = de_casteljau(pts, t, all_levels=True)
                    ref_lv = ref_levels(pts, F(t))
                    assert [len(lv) for lv in levels] == list(range(n + 1, 0, -1))
                    assert all(close_polys(a, b, digits) for a, b in zip(levels, ref_lv, strict=True))


def test_de_casteljau_endpoints_are_exact() -> None:
    pts = [(F(1, 3), 2), (5, F(-7, 9)), (0, 1)]
    with workdps(30):
        assert de_casteljau(pts, 0) == tuple(to_mpf(c) for c in pts[0])
        assert de_casteljau(pts, 1) == tuple(to_mpf(c) for c in pts[-1])
        assert all(isinstance(c, mpmath.mpf) for c in de_casteljau(pts, "0.5"))


@pytest.mark.parametrize("digits", DIGITS)
def test_blossom_against_exact_and_properties(digits: int) -> None:
    rng = random.Random(100 + digits)
    with workdps(digits):
        for n in range(1, 6):
            pts = random_points(rng, n, 2)
            args = [rnd(rng, -1, 2) for _ in range(n)]
            value = blossom(pts, args)
            assert close(value, ref_blossom(pts, args), digits)
            for perm in itertools.islice(itertools.permutations(args), 24):  # symmetric
                assert close(blossom(pts, list(perm)), value, digits)
            t = rnd(rng, 0, 1)
            assert close(blossom(pts, [t] * n), de_casteljau(pts, t), digits)  # diagonal property
            for r in range(n + 1):  # Izrek 7 (3.22)
                assert close(blossom(pts, [0] * (n - r) + [1] * r), pts[r], digits)
            for k in range(n):  # affine in every argument (3.24)
                alpha, r_, s_ = rnd(rng, -2, 2), rnd(rng), rnd(rng)
                mixed = list(args)
                mixed[k] = alpha * r_ + (1 - alpha) * s_
                at_r, at_s = list(args), list(args)
                at_r[k], at_s[k] = r_, s_
                combo = [alpha * x + (1 - alpha) * y
                         for x, y in zip(blossom(pts, at_r), blossom(pts, at_s), strict=True)]
                assert close(blossom(pts, mixed), combo, digits)
            a, b = rnd(rng, -1, 1), rnd(rng, 1, 3)  # (3.25): b_i = b[a^<n-i>, b^<i>] over [a, b]
            local = [blossom(pts, [a] * (n - i) + [b] * i) for i in range(n + 1)]
            s = rnd(rng, 0, 1)
            assert close(de_casteljau(local, s), ref_bezier(pts, a + s * (b - a)), digits)


def test_blossom_degree_zero_and_argument_count() -> None:
    assert blossom([(2, 3)], []) == (2, 3)
    with pytest.raises(ValueError):
        blossom([(0,), (1,)], [F(1, 2), F(1, 3)])


# --- derivatives --------------------------------------------------------------------------------


@pytest.mark.parametrize("digits", DIGITS)
def test_forward_difference_and_hodograph(digits: int) -> None:
    rng = random.Random(200 + digits)
    with workdps(digits):
        for n in DEGREES:
            pts = random_points(rng, n, 2)
            for r in range(n + 1):
                for j in range(n - r + 1):
                    ref = tuple(sum((math.comb(r, i) * (-1) ** (r - i) * pts[j + i][k]
                                     for i in range(r + 1)), F(0)) for k in range(2))  # (3.18)
                    assert close(forward_difference(pts, r, j), ref, digits)
            hodo = hodograph(pts)
            assert close_polys(hodo, [tuple(n * (q[k] - p[k]) for k in range(2))
                                      for p, q in zip(pts, pts[1:], strict=False)], digits)
            if n >= 1:
                t = rnd(rng, 0, 1)
                assert close(de_casteljau(hodo, t), ref_derivative(pts, t, 1), digits)
    with pytest.raises(ValueError):
        forward_difference([(0,), (1,)], 2, 0)
    with pytest.raises(ValueError):
        forward_difference([(0,), (1,)], 1, -1)
    assert hodograph([(1, 2)]) == []


@pytest.mark.parametrize("digits", DIGITS)
def test_derivative_against_exact(digits: int) -> None:
    rng = random.Random(300 + digits)
    with workdps(digits):
        for n in DEGREES:
            pts = random_points(rng, n, 3)
            for t in (F(0), F(1), rnd(rng, 0, 1), rnd(rng, -1, 2)):
                for r in range(n + 2):
                    assert close(derivative(pts, t, r), ref_derivative(pts, t, r), digits), (n, t, r)
            if n >= 1:  # (3.19), (3.20)
                assert close(derivative(pts, 0), [n * (pts[1][k] - pts[0][k]) for k in range(3)], digits)
                assert close(derivative(pts, 1), [n * (pts[n][k] - pts[n - 1][k]) for k in range(3)], digits)
    with pytest.raises(ValueError):
        derivative([(0,), (1,)], 0, -1)


@pytest.mark.parametrize("digits", DIGITS)
def test_derivative_against_central_difference(digits: int) -> None:
    rng = random.Random(400 + digits)
    for n in range(1, 6):
        pts = random_points(rng, n, 2)
        t = rnd(rng, 0, 1)
        with workdps(digits):
            d1, d2 = derivative(pts, t, 1), derivative(pts, t, 2)
        with workdps(3 * digits + 10):  # error h^2 + eps / h with h = 10^-digits
            h = mpmath.mpf(10) ** -digits
            tm = to_mpf(t)
            plus, minus, mid = bezier(pts, tm + h), bezier(pts, tm - h), bezier(pts, tm)
            fd1 = [(p - m) / (2 * h) for p, m in zip(plus, minus, strict=True)]
        with workdps(4 * digits + 10):  # error h^2 + eps / h^2
            h = mpmath.mpf(10) ** -digits
            tm = to_mpf(t)
            plus, minus, mid = bezier(pts, tm + h), bezier(pts, tm - h), bezier(pts, tm)
            fd2 = [(p - 2 * c + m) / h**2 for p, c, m in zip(plus, mid, minus, strict=True)]
        with workdps(digits):
            assert close(d1, fd1, digits)
            assert close(d2, fd2, digits)


# --- subdivision ----------------------------------------------------------------------------


@pytest.mark.parametrize("digits", DIGITS)
def test_subdivide(digits: int) -> None:
    rng = random.Random(500 + digits)
    with workdps(digits):
        for n in DEGREES:
            pts = random_points(rng, n, 2)
            for c in (F(1, 2), rnd(rng, 0, 1), F(3, 2), F(-1, 2), F(0), F(1)):
                left, right = subdivide(pts, c)
                ref_left = [ref_blossom(pts, [0] * (n - i) + [c] * i) for i in range(n + 1)]  # (3.26)
                ref_right = [ref_blossom(pts, [c] * (n - i) + [1] * i) for i in range(n + 1)]  # (3.25)
                assert close_polys(left, ref_left, digits)
                assert close_polys(right, ref_right, digits)
                assert close(left[-1], right[0], digits)
                for _ in range(3):  # the pieces reproduce the curve, reparametrised
                    s = rnd(rng, 0, 1)
                    assert close(de_casteljau(left, s), ref_bezier(pts, c * s), digits)
                    assert close(de_casteljau(right, s), ref_bezier(pts, c + s * (1 - c)), digits)


# --- degree elevation and reduction -------------------------------------------------------------


@pytest.mark.parametrize("digits", DIGITS)
def test_elevate(digits: int) -> None:
    rng = random.Random(600 + digits)
    with workdps(digits):
        for n in DEGREES:
            pts = random_points(rng, n, 2)
            for r in range(4):
                ref = ref_elevate(pts, r)
                up, direct = elevate(pts, r), elevate_direct(pts, r)
                assert len(up) == len(direct) == n + r + 1
                assert close_polys(up, ref, digits)
                assert close_polys(direct, ref, digits)
                assert close_polys(up, direct, digits)
                for t in (rnd(rng, 0, 1), rnd(rng, -1, 2)):  # the same curve
                    assert close(de_casteljau(up, t), ref_bezier(pts, t), digits)
                    assert close(bezier(direct, t), ref_bezier(pts, t), digits)
    assert elevate([(1, 2)], 0) == [(1, 2)]
    with pytest.raises(ValueError):
        elevate([(0,), (1,)], -1)
    with pytest.raises(ValueError):
        elevate_direct([(0,), (1,)], -1)


def test_reduce_after_elevate_is_exact_in_fractions() -> None:
    rng = random.Random(7)
    for n in range(0, 8):
        pts = random_points(rng, n, 3)
        up = ref_elevate(pts)
        assert ref_reduce(up, forward=True) == pts
        assert ref_reduce(up, forward=False) == pts


@pytest.mark.parametrize("digits", DIGITS)
def test_reduce(digits: int) -> None:
    rng = random.Random(700 + digits)
    with workdps(digits):
        for n in DEGREES:
            pts = random_points(rng, n, 2)
            up = ref_elevate(pts)  # exact elevated polygon: both recursions invert (3.35)
            assert close_polys(reduce_forward(up), pts, digits)
            assert close_polys(reduce_backward(up), pts, digits)
            assert close_polys(reduce_forward(elevate(pts)), pts, digits)
            assert close_polys(reduce_backward(elevate_direct(pts, 1)), pts, digits)
            general = random_points(rng, n + 1, 2)  # not of lower degree: the two recursions differ
            fwd, bwd = reduce_forward(general), reduce_backward(general)
            assert close_polys(fwd, ref_reduce(general, forward=True), digits)
            assert close_polys(bwd, ref_reduce(general, forward=False), digits)
            assert close(fwd[0], general[0], digits) and close(bwd[-1], general[-1], digits)
    with pytest.raises(ValueError):
        reduce_forward([(1,)])
    with pytest.raises(ValueError):
        reduce_backward([(1,)])


# --- cross ratio --------------------------------------------------------------------------------


@pytest.mark.parametrize("digits", DIGITS)
def test_cross_ratio_against_exact(digits: int) -> None:
    rng = random.Random(800 + digits)
    with workdps(digits):
        for dim in (1, 2, 3):
            for _ in range(10):
                origin = [rnd(rng) for _ in range(dim)]
                u = [rnd(rng) or F(1) for _ in range(dim)]
                sa, sb, sc, sd = (rnd(rng) for _ in range(4))
                if len({sa, sb, sc, sd}) < 4:
                    continue
                a, b, c, d = ([o + s * v for o, v in zip(origin, u, strict=True)] for s in (sa, sb, sc, sd))
                ref = ((sb - sa) / (sd - sb)) / ((sc - sa) / (sd - sc))  # ratio (2.5) with signed distances
                assert close(cross_ratio(a, b, c, d), ref, digits)
        with pytest.raises(ValueError):
            cross_ratio((0, 0), (1, 1), (2, 0), (3, 3))
        with pytest.raises(ZeroDivisionError):
            cross_ratio((1, 1), (2, 2), (3, 3), (1, 1))


@pytest.mark.parametrize("digits", DIGITS)
def test_cross_ratio_in_rational_de_casteljau(digits: int) -> None:
    """cr(b_i^r, q_i^r, b_i^(r+1), b_(i+1)^r) = (1-t)/t (jaklic2013, section 3.17).

    q_i^r is given by ratio(b_i^r, q_i^r, b_(i+1)^r) = w_(i+1)^r / w_i^r (3.53).
    """
    rng = random.Random(900 + digits)
    with workdps(digits):
        for n in range(1, 5):
            pts = random_points(rng, n, 2)
            ws = [rnd(rng, 1, 5) for _ in range(n + 1)]
            t = rnd(rng, 0, 1)
            if t in (0, 1):
                t = F(1, 3)
            levels = rational_casteljau(pts, ws, t, all_levels=True)
            expected = (1 - to_mpf(t)) / to_mpf(t)
            for r in range(n):
                for i in range(n - r):
                    (p, w), (q, v) = levels[r][i], levels[r][i + 1]
                    qi = [(w * x + v * y) / (w + v) for x, y in zip(p, q, strict=True)]
                    assert close(cross_ratio(p, qi, levels[r + 1][i][0], q), expected, digits)


# --- independence ---------------------------------------------------------------------------


def test_curves_imports_neither_sympy_nor_symbolic() -> None:
    tree = ast.parse(CURVES_PY.read_text(encoding="utf-8"), filename=str(CURVES_PY))
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            names = [("." * node.level) + (node.module or "")]
        else:
            continue
        for name in names:
            root = name.lstrip(".").split(".")[0]
            assert root != "sympy", name
            assert not name.startswith("casteljau"), name
            assert not name.startswith("..") and root not in {"symbolic", "proofs", "report"}, name
