"""casteljau.numeric.triangular (jaklic2013 ch. 5) against exact references written here with
fractions.Fraction only (independent of the module), at 15 and 50 digits."""

from __future__ import annotations

import doctest
import importlib
import random
from fractions import Fraction as F
from math import comb, factorial

import mpmath
import pytest

from casteljau.numeric import triangular as tr

DIGITS = (15, 50)


# -- exact references (Fractions only) --------------------------------------------------------


def idx(n):
    return [(i, j, n - i - j) for i in range(n + 1) for j in range(n + 1 - i)]


def rnet(rng, n, dim=3):
    return {key: tuple(F(rng.randint(-50, 50), rng.randint(1, 13)) for _ in range(dim))
            for key in idx(n)}


def rtriple(rng, total=1):
    a, b = F(rng.randint(-30, 60), 37), F(rng.randint(-30, 60), 41)
    return (a, b, total - a - b)


def rweights(rng, n):
    return {key: F(rng.randint(1, 40), rng.randint(1, 9)) for key in idx(n)}


def ref_B(key, u):
    i, j, k = key
    if min(key) < 0:
        return F(0)
    return F(factorial(i + j + k), factorial(i) * factorial(j) * factorial(k)) * u[0] ** i \
        * u[1] ** j * u[2] ** k


def ref_bez(net, u):
    dim = len(next(iter(net.values())))
    return tuple(sum((ref_B(key, u) * p[c] for key, p in net.items()), F(0)) for c in range(dim))


def ref_step(level, u):
    m = sum(next(iter(level))) - 1
    return {(i, j, k): tuple(u[0] * a + u[1] * b + u[2] * c for a, b, c in zip(
        level[(i + 1, j, k)], level[(i, j + 1, k)], level[(i, j, k + 1)], strict=True))
        for i, j, k in idx(m)}


def ref_blossom(net, args):
    level = dict(net)
    for a in args:
        level = ref_step(level, a)
    return level[(0, 0, 0)]


def pmul(p, q):
    out = [F(0)] * (len(p) + len(q) - 1)
    for a, x in enumerate(p):
        for b, y in enumerate(q):
            out[a + b] += x * y
    return out


def ppow(p, e):
    out = [F(1)]
    for _ in range(e):
        out = pmul(out, p)
    return out


def ref_dir_derivative(net, u, d, r):
    """d^r/dt^r of the Bernstein sum at u + t d, t = 0, by exact polynomial expansion in t."""
    dim = len(next(iter(net.values())))
    n = sum(next(iter(net)))
    acc = [[F(0)] * (n + 1) for _ in range(dim)]
    lin = [[u[c], d[c]] for c in range(3)]
    for (i, j, k), p in net.items():
        coef = F(factorial(n), factorial(i) * factorial(j) * factorial(k))
        poly = pmul(pmul(ppow(lin[0], i), ppow(lin[1], j)), ppow(lin[2], k))
        for c in range(dim):
            for e, x in enumerate(poly):
                acc[c][e] += coef * x * p[c]
    return tuple(factorial(r) * acc[c][r] if r <= n else F(0) for c in range(dim))


def close(a, b, digits):
    tol = mpmath.mpf(10) ** (-(digits - 4))
    va = a if isinstance(a, (tuple, list)) else (a,)
    vb = b if isinstance(b, (tuple, list)) else (b,)
    assert len(va) == len(vb)
    scale = max([mpmath.mpf(1)] + [abs(mpmath.mpf(x.numerator) / x.denominator) if isinstance(
        x, F) else abs(x) for x in list(va) + list(vb)])
    for x, y in zip(va, vb, strict=True):
        xm = mpmath.mpf(x.numerator) / x.denominator if isinstance(x, F) else x
        ym = mpmath.mpf(y.numerator) / y.denominator if isinstance(y, F) else y
        assert abs(xm - ym) <= tol * scale, (x, y)


# -- tests -----------------------------------------------------------------------------------


@pytest.mark.parametrize("digits", DIGITS)
def test_bernstein_sum_and_casteljau(digits):
    rng = random.Random(digits)
    with mpmath.workdps(digits):
        for n in range(0, 6):
            net = rnet(rng, n)
            u = rtriple(rng)
            close(tr.tri_bezier(net, u), ref_bez(net, u), digits)
            close(tr.tri_casteljau(net, u), ref_bez(net, u), digits)
            levels = tr.tri_casteljau(net, u, all_levels=True)
            lev = dict(net)
            for r in range(n + 1):
                assert set(levels[r]) == set(idx(n - r))
                for key in lev:
                    close(levels[r][key], lev[key], digits)
                if r < n:
                    lev = ref_step(lev, u)
            for key in idx(n):
                close(tr.tri_bernstein3(key, u), ref_B(key, u), digits)


@pytest.mark.parametrize("digits", DIGITS)
def test_blossom(digits):
    rng = random.Random(digits + 1)
    with mpmath.workdps(digits):
        for n in range(1, 6):
            net = rnet(rng, n)
            args = [rtriple(rng, rng.choice([0, 1, 2])) for _ in range(n)]
            close(tr.tri_blossom(net, args), ref_blossom(net, args), digits)
            e = [(1, 0, 0), (0, 1, 0), (0, 0, 1)]
            for key in idx(n):
                pt = tr.tri_blossom(net, [e[0]] * key[0] + [e[1]] * key[1] + [e[2]] * key[2])
                close(pt, net[key], digits)
    with pytest.raises(ValueError):
        tr.tri_blossom(rnet(rng, 2), [(1, 0, 0)])


@pytest.mark.parametrize("digits", DIGITS)
def test_directional_derivatives(digits):
    rng = random.Random(digits + 2)
    with mpmath.workdps(digits):
        for n in range(0, 6):
            net = rnet(rng, n, dim=2)
            u, d = rtriple(rng), rtriple(rng, 0)
            for r in range(0, n + 2):
                ref = ref_dir_derivative(net, u, d, r)
                close(tr.directional_derivative(net, u, [d] * r), ref, digits)
                if r <= 3:
                    close(tr.directional_derivative_taylor(net, u, d, r), ref, digits - 8)
            # mixed: D_{d1} D_{d2} = d/ds d/dt b(u + s d1 + t d2)
            if n >= 2:
                d2 = rtriple(rng, 0)
                plus = ref_dir_derivative(net, u, tuple(a + b for a, b in zip(d, d2, strict=True)), 2)
                dd1 = ref_dir_derivative(net, u, d, 2)
                dd2 = ref_dir_derivative(net, u, d2, 2)
                mixed = tuple((p - a - b) / 2 for p, a, b in zip(plus, dd1, dd2, strict=True))
                close(tr.directional_derivative(net, u, [d, d2]), mixed, digits)


@pytest.mark.parametrize("digits", DIGITS)
def test_domain_change_extension_subdivision(digits):
    rng = random.Random(digits + 3)
    with mpmath.workdps(digits):
        for n in range(1, 5):
            net = rnet(rng, n)
            v = rtriple(rng)
            ext = tr.extend(net, v)
            for key in idx(n):
                args = [v] * key[0] + [(0, 1, 0)] * key[1] + [(0, 0, 1)] * key[2]
                close(ext[key], ref_blossom(net, args), digits)
            # the extended net represents the same polynomial: at u' (wrt b, â, c) the point is
            # u = u'_1 v + u'_2 e2 + u'_3 e3
            up = rtriple(rng)
            u = (up[0] * v[0], up[0] * v[1] + up[1], up[0] * v[2] + up[2])
            close(tr.tri_bezier(ext, up), ref_bez(net, u), digits)
            for sub, pos in zip(tr.subdivide3(net, v), range(3), strict=True):
                img = [(1, 0, 0), (0, 1, 0), (0, 0, 1)]
                img[pos] = v
                uu = tuple(sum(up[a] * img[a][c] for a in range(3)) for c in range(3))
                close(tr.tri_bezier(sub, up), ref_bez(net, uu), digits)


@pytest.mark.parametrize("digits", DIGITS)
def test_elevation(digits):
    rng = random.Random(digits + 4)
    with mpmath.workdps(digits):
        for n in range(0, 5):
            net = rnet(rng, n)
            up = tr.elevate3(net)
            ref = {}
            for i, j, k in idx(n + 1):
                acc = [F(0)] * 3
                for c, key in ((i, (i - 1, j, k)), (j, (i, j - 1, k)), (k, (i, j, k - 1))):
                    if c:
                        acc = [a + F(c, n + 1) * x for a, x in zip(acc, net[key], strict=True)]
                ref[(i, j, k)] = tuple(acc)
            for key in ref:
                close(up[key], ref[key], digits)
            u = rtriple(rng)
            close(tr.tri_bezier(tr.elevate3(net, 3), u), ref_bez(net, u), digits)


@pytest.mark.parametrize("digits", DIGITS)
def test_rational(digits):
    rng = random.Random(digits + 5)
    with mpmath.workdps(digits):
        for n in range(0, 5):
            net, ws = rnet(rng, n), rweights(rng, n)
            u = (F(rng.randint(1, 30), 97), F(rng.randint(1, 30), 97), F(0))
            u = (u[0], u[1], 1 - u[0] - u[1])
            hom = {key: tuple(ws[key] * c for c in p) for key, p in net.items()}
            num = ref_bez(hom, u)
            den = sum((ws[key] * ref_B(key, u) for key in net), F(0))
            ref = tuple(x / den for x in num)
            close(tr.rational_tri_bezier(net, ws, u), ref, digits)
            close(tr.rational_tri_casteljau(net, ws, u), ref, digits)
            levels = tr.rational_tri_casteljau(net, ws, u, all_levels=True)
            close((levels[n][(0, 0, 0)][1],), (den,), digits)
            if n >= 1:
                q = tr.weight_points(net, ws)
                for i, j, k in idx(n - 1):
                    keys = ((i + 1, j, k), (i, j + 1, k), (i, j, k + 1))
                    s = sum(ws[key] for key in keys)
                    close(q[(i, j, k)], tuple(sum(ws[key] * net[key][c] for key in keys) / s
                                              for c in range(3)), digits)
            # derivatives: exact quotient rule on the t-polynomials of numerator and denominator
            d = rtriple(rng, 0)
            for r in range(0, 3):
                P = [ref_dir_derivative(hom, u, d, q) for q in range(r + 1)]
                W = [ref_dir_derivative({key: (ws[key],) for key in net}, u, d, q)[0]
                     for q in range(r + 1)]
                vals = []
                for q in range(r + 1):
                    acc = list(P[q])
                    for jj in range(1, q + 1):
                        acc = [a - comb(q, jj) * W[jj] * y for a, y in zip(acc, vals[q - jj],
                                                                           strict=True)]
                    vals.append(tuple(a / W[0] for a in acc))
                close(tr.rational_directional_derivative(net, ws, u, d, r), vals[r], digits)


def test_barycentric_and_area():
    with mpmath.workdps(30):
        a, b, c = (F(1), F(0)), (F(3), F(1)), (F(0), F(2))
        p = (F(1, 3) * a[0] + F(1, 2) * b[0] + F(1, 6) * c[0], F(1, 3) * a[1] + F(1, 2) * b[1]
             + F(1, 6) * c[1])
        close(tr.barycentric(p, a, b, c), (F(1, 3), F(1, 2), F(1, 6)), 30)
        close((tr.area(a, b, c),), (F(5, 2),), 30)
        with pytest.raises(ValueError):
            tr.barycentric(p, (0, 0), (1, 1), (2, 2))


def test_net_validation_and_conversion():
    with pytest.raises(ValueError):
        tr.tri_degree({(1, 0, 0): (0,), (0, 1, 0): (0,)})
    with pytest.raises(ValueError):
        tr.tri_degree({(1, 0, 0): (0,), (0, 1, 0): (0, 1), (0, 0, 1): (0,)})
    net = tr.from_ij_net({(0, 0): (1,), (1, 0): (2,), (0, 1): (3,)})
    assert net == {(0, 0, 1): (1,), (1, 0, 0): (2,), (0, 1, 0): (3,)}
    assert tr.multi_indices(2) == [(0, 0, 2), (1, 0, 1), (2, 0, 0), (0, 1, 1), (1, 1, 0), (0, 2, 0)]


def test_doctests():
    module = importlib.import_module("casteljau.numeric.triangular")
    result = doctest.testmod(module, optionflags=doctest.ELLIPSIS)
    assert result.attempted > 0 and result.failed == 0
