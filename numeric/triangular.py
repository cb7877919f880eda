"""Triangular Bézier patches in barycentric form (jaklic2013, chapter 5: (5.1)-(5.30)).

A control net is a dict ``{(i, j, k): point}`` over all multi-indices ``i + j + k = n`` with
``i, j, k >= 0`` (a point is a tuple of numbers of any dimension); the degree n is inferred.
A parameter ``u = (u, v, w)`` is a triple of numbers (int, Fraction, str or mpf); the patch is
evaluated in homogeneous form, so ``u + v + w = 1`` is *not* enforced (a direction
``d = (d, e, f)`` with ``d + e + f = 0`` is a legal blossom argument, (5.15)-(5.20)).  Results are
tuples of mpf at the current precision (see :func:`casteljau.numeric.workdps`).

:mod:`casteljau.numeric.nets` holds the nets ``{(i, j): P}`` with ``k = n - i - j``;
:func:`from_ij_net` converts one to this module's keys.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from fractions import Fraction
from math import factorial

import mpmath

from .precision import to_mpf

__all__ = [
    "TriNet",
    "multi_indices",
    "tri_degree",
    "from_ij_net",
    "barycentric",
    "area",
    "tri_bernstein3",
    "tri_bezier",
    "tri_casteljau",
    "tri_blossom",
    "directional_derivative",
    "directional_derivative_taylor",
    "change_domain",
    "extend",
    "subdivide3",
    "elevate3",
    "rational_tri_bezier",
    "rational_tri_casteljau",
    "weight_points",
    "rational_directional_derivative",
]

TriNet = Mapping[tuple[int, int, int], Sequence[object]]
Point = tuple[mpmath.mpf, ...]
E1, E2, E3 = (1, 0, 0), (0, 1, 0), (0, 0, 1)


def multi_indices(n: int) -> list[tuple[int, int, int]]:
    """All (i, j, k) with i + j + k = n, i, j, k >= 0, in the order of the text's rows.

    Row ``j`` (middle index) holds ``(0, j, n-j), (1, j, n-j-1), ...`` (jaklic2013 §5.2, n = 4
    scheme); there are (n+1)(n+2)/2 of them (dim P^n).

    >>> multi_indices(1)
    [(0, 0, 1), (1, 0, 0), (0, 1, 0)]
    >>> len(multi_indices(4))
    15
    """
    if n < 0:
        return []
    return [(i, j, n - i - j) for j in range(n + 1) for i in range(n - j + 1)]


def tri_degree(net: TriNet) -> int:
    """Degree n of a triangular net (validates the keys and the dimensions).

    >>> tri_degree({(1, 0, 0): (0,), (0, 1, 0): (1,), (0, 0, 1): (2,)})
    1
    """
    if not net:
        raise ValueError("empty control net")
    sizes = {sum(key) for key in net}
    if len(sizes) != 1:
        raise ValueError("control net keys must all have the same size |i| = n")
    n = sizes.pop()
    if set(net) != set(multi_indices(n)):
        raise ValueError(f"control net keys must be exactly {{(i, j, k): i + j + k = {n}, >= 0}}")
    dims = {len(p) for p in net.values()}
    if len(dims) != 1:
        raise ValueError(f"control points of mixed dimensions {sorted(dims)}")
    return n


def from_ij_net(net: Mapping[tuple[int, int], Sequence[object]]) -> dict[tuple[int, int, int], tuple]:
    """A kms2007 net ``{(i, j): P}`` as ``{(i, j, n-i-j): P}``.

    >>> sorted(from_ij_net({(0, 0): (0,), (1, 0): (1,), (0, 1): (2,)}))
    [(0, 0, 1), (0, 1, 0), (1, 0, 0)]
    """
    n = max(i + j for i, j in net)
    return {(i, j, n - i - j): tuple(p) for (i, j), p in net.items()}


def _mpf_net(net: TriNet) -> tuple[int, dict[tuple[int, int, int], Point]]:
    n = tri_degree(net)
    return n, {key: tuple(to_mpf(c) for c in p) for key, p in net.items()}


def _triple(u: Sequence[object]) -> tuple[mpmath.mpf, mpmath.mpf, mpmath.mpf]:
    if len(u) != 3:
        raise ValueError(f"a barycentric argument has 3 components, got {len(u)}")
    return tuple(to_mpf(c) for c in u)  # type: ignore[return-value]


def _ipow(x: mpmath.mpf, e: int) -> mpmath.mpf:
    return mpmath.mpf(1) if e == 0 else x**e


# -- (5.1), (5.2): barycentric coordinates ---------------------------------------------------


def area(a: Sequence[object], b: Sequence[object], c: Sequence[object]) -> mpmath.mpf:
    """Signed area pl(a, b, c) of a triangle in the plane (positive counter-clockwise).

    >>> print(area((0, 0), (1, 0), (0, 1)))
    0.5
    """
    ax, ay = map(to_mpf, a)
    bx, by = map(to_mpf, b)
    cx, cy = map(to_mpf, c)
    return ((bx - ax) * (cy - ay) - (cx - ax) * (by - ay)) / 2


def barycentric(p: Sequence[object], a: Sequence[object], b: Sequence[object],
                c: Sequence[object]) -> tuple[mpmath.mpf, mpmath.mpf, mpmath.mpf]:
    """Barycentric coordinates (u, v, w) of p wrt a, b, c by the area quotients (5.2).

    >>> [mpmath.nstr(x, 10) for x in barycentric(("0.3", "0.2"), (1, 0), (0, 1), (0, 0))]
    ['0.3', '0.2', '0.5']
    """
    whole = area(a, b, c)
    if whole == 0:
        raise ValueError("barycentric: a, b, c are collinear")
    return area(p, b, c) / whole, area(a, p, c) / whole, area(a, b, p) / whole


# -- (5.8), (5.11): Bernstein polynomials and the Bernstein sum -------------------------------


def tri_bernstein3(idx: tuple[int, int, int], u: Sequence[object]) -> mpmath.mpf:
    """B_ijk^n(u) = n!/(i! j! k!) u^i v^j w^k with n = i + j + k (5.8); 0 if an index is < 0.

    >>> print(tri_bernstein3((1, 1, 0), ("0.5", "0.25", "0.25")))
    0.25
    >>> print(tri_bernstein3((-1, 2, 0), (1, 1, 1)))
    0.0
    """
    i, j, k = idx
    if min(i, j, k) < 0:
        return mpmath.mpf(0)
    uu, vv, ww = _triple(u)
    c = factorial(i + j + k) // (factorial(i) * factorial(j) * factorial(k))
    return c * _ipow(uu, i) * _ipow(vv, j) * _ipow(ww, k)


def tri_bezier(net: TriNet, u: Sequence[object]) -> Point:
    """b^n(u) = sum_{|i|=n} b_i B_i^n(u), the Bernstein form (5.11).

    >>> net = {(1, 0, 0): (1, 0), (0, 1, 0): (0, 1), (0, 0, 1): (0, 0)}
    >>> [float(c) for c in tri_bezier(net, ("0.25", "0.5", "0.25"))]
    [0.25, 0.5]
    """
    _, pts = _mpf_net(net)
    dim = len(next(iter(pts.values())))
    return tuple(mpmath.fsum(tri_bernstein3(key, u) * p[c] for key, p in pts.items())
                 for c in range(dim))


# -- (5.4): de Casteljau, (5.5)-(5.7): the blossom ------------------------------------------


def _step(level: dict[tuple[int, int, int], Point], u: tuple) -> dict[tuple[int, int, int], Point]:
    uu, vv, ww = u
    m = sum(next(iter(level))) - 1
    out = {}
    for i, j, k in multi_indices(m):
        a, b, c = level[(i + 1, j, k)], level[(i, j + 1, k)], level[(i, j, k + 1)]
        out[(i, j, k)] = tuple(uu * x + vv * y + ww * z for x, y, z in zip(a, b, c, strict=True))
    return out


def _levels(net: TriNet, args: Sequence[Sequence[object]]) -> list[dict[tuple[int, int, int], Point]]:
    _, pts = _mpf_net(net)
    levels = [pts]
    for a in args:
        levels.append(_step(levels[-1], _triple(a)))
    return levels


def tri_casteljau(net: TriNet, u: Sequence[object], all_levels: bool = False,
                  ) -> Point | list[dict[tuple[int, int, int], Point]]:
    """b_i^r(u) = u b_{i+e1}^{r-1} + v b_{i+e2}^{r-1} + w b_{i+e3}^{r-1}, |i| = n - r (5.4).

    Returns b_0^n(u), or with ``all_levels=True`` the levels r = 0..n, level r being the dict
    ``{i: b_i^r(u)}`` over |i| = n - r.

    >>> net = {(2, 0, 0): (4,), (1, 1, 0): (0,), (1, 0, 1): (0,), (0, 2, 0): (0,), (0, 1, 1): (0,),
    ...        (0, 0, 2): (0,)}  # b(u) = 4 u^2
    >>> print(tri_casteljau(net, ("0.5", "0.25", "0.25"))[0])
    1.0
    >>> lev = tri_casteljau(net, ("0.5", "0.25", "0.25"), all_levels=True)
    >>> [float(lev[1][key][0]) for key in [(1, 0, 0), (0, 1, 0), (0, 0, 1)]]
    [2.0, 0.0, 0.0]
    """
    n = tri_degree(net)
    levels = _levels(net, [u] * n)
    return levels if all_levels else levels[-1][(0, 0, 0)]


def tri_blossom(net: TriNet, args: Sequence[Sequence[object]]) -> Point:
    """The blossom b[u_1, ..., u_n]: step r of (5.4) with argument u_r (§5.3).

    Symmetric, multi-affine; b[u^<n>] = b(u); b[e1^<i>, e2^<j>, e3^<k>] = b_ijk (Izrek 16).

    >>> net = {(1, 0, 0): (1,), (0, 1, 0): (2,), (0, 0, 1): (3,)}
    >>> print(tri_blossom(net, [(0, 1, 0)])[0])
    2.0
    """
    n = tri_degree(net)
    if len(args) != n:
        raise ValueError(f"a degree-{n} blossom takes {n} arguments, got {len(args)}")
    return _levels(net, args)[-1][(0, 0, 0)]


# -- (5.13)-(5.21): directional derivatives ---------------------------------------------------


def directional_derivative(net: TriNet, u: Sequence[object], dirs: Sequence[Sequence[object]]
                           ) -> Point:
    """D_{d_1} ... D_{d_r} b^n(u) = n!/(n-r)! b[d_1, ..., d_r, u^<n-r>] ((5.16)-(5.18)).

    ``dirs`` lists the r directions (each d + e + f = 0 in the text; any triple is accepted and
    gives the derivative of the homogeneous form); r > n gives the zero vector.

    >>> net = {(2, 0, 0): (1,), (1, 1, 0): (0,), (1, 0, 1): (0,), (0, 2, 0): (0,), (0, 1, 1): (0,),
    ...        (0, 0, 2): (0,)}  # b = u^2, D_d b = 2 u d
    >>> print(directional_derivative(net, ("0.5", "0.25", "0.25"), [(1, -1, 0)])[0])
    1.0
    """
    n = tri_degree(net)
    r = len(dirs)
    dim = len(next(iter(net.values())))
    if r > n:
        return tuple(mpmath.mpf(0) for _ in range(dim))
    val = tri_blossom(net, [*dirs, *([u] * (n - r))])
    scale = factorial(n) // factorial(n - r)
    return tuple(scale * c for c in val)


def directional_derivative_taylor(net: TriNet, u: Sequence[object], d: Sequence[object], r: int
                                  ) -> Point:
    """d^r/dt^r b^n(u + t d) at t = 0, from the Bernstein sum (5.11) by mpmath.diff (the
    definition (5.13) iterated; independent of the blossom).

    >>> net = {(2, 0, 0): (1,), (1, 1, 0): (0,), (1, 0, 1): (0,), (0, 2, 0): (0,), (0, 1, 1): (0,),
    ...        (0, 0, 2): (0,)}
    >>> print(mpmath.nstr(directional_derivative_taylor(net, ("0.5", "0.25", "0.25"), (1, -1, 0), 2)[0], 10))
    2.0
    """
    uu, dd = _triple(u), _triple(d)
    n = tri_degree(net)
    dim = len(next(iter(net.values())))
    if r > n:
        return tuple(mpmath.mpf(0) for _ in range(dim))

    def comp(c: int):
        return lambda t: tri_bezier(net, [x + t * y for x, y in zip(uu, dd, strict=True)])[c]

    return tuple(mpmath.diff(comp(c), 0, r) if r else comp(c)(0) for c in range(dim))


# -- (5.7), (5.22): change of domain, extension and subdivision -------------------------------


def change_domain(net: TriNet, f1: Sequence[object], f2: Sequence[object], f3: Sequence[object]
                  ) -> dict[tuple[int, int, int], Point]:
    """c_i = b[f1^<i>, f2^<j>, f3^<k>]: the net over the triangle f1, f2, f3 (5.7).

    >>> net = {(1, 0, 0): (1,), (0, 1, 0): (2,), (0, 0, 1): (3,)}
    >>> {k: float(p[0]) for k, p in change_domain(net, (0, 1, 0), (1, 0, 0), (0, 0, 1)).items()}
    {(0, 0, 1): 3.0, (1, 0, 0): 2.0, (0, 1, 0): 1.0}
    """
    n = tri_degree(net)
    return {(i, j, k): tri_blossom(net, [f1] * i + [f2] * j + [f3] * k)
            for i, j, k in multi_indices(n)}


def extend(net: TriNet, v: Sequence[object]) -> dict[tuple[int, int, int], Point]:
    """c_i = b[v^<i>, e2^<j>, e3^<k>] (5.22): the net over the triangle b, â, c with
    â = v1 a + v2 b + v3 c (first index with â); for v inside the triangle a subdivision.

    >>> net = {(1, 0, 0): (1,), (0, 1, 0): (2,), (0, 0, 1): (3,)}
    >>> print(extend(net, (-1, 1, 1))[(1, 0, 0)][0])  # b(â) for â = b + c - a
    4.0
    """
    return change_domain(net, v, E2, E3)


def subdivide3(net: TriNet, v: Sequence[object]) -> tuple[dict, dict, dict]:
    """The three sub-nets of the split at the point v (§5.6): over (v, e2, e3), (e1, v, e3) and
    (e1, e2, v); each is a set of intermediate points of de Casteljau at v (5.6).

    >>> net = {(1, 0, 0): (1,), (0, 1, 0): (2,), (0, 0, 1): (3,)}
    >>> [float(s[(1, 0, 0)][0]) for s in subdivide3(net, ("0.5", "0.25", "0.25"))]
    [1.75, 1.0, 1.0]
    """
    return (change_domain(net, v, E2, E3), change_domain(net, E1, v, E3),
            change_domain(net, E1, E2, v))


# -- (5.24), (5.25): degree elevation --------------------------------------------------------


def elevate3(net: TriNet, times: int = 1) -> dict[tuple[int, int, int], Point]:
    """b_i^(1) = (i b_{i-e1} + j b_{i-e2} + k b_{i-e3}) / (n+1), |i| = n + 1 (5.25), repeated.

    >>> net = {(1, 0, 0): (3,), (0, 1, 0): (0,), (0, 0, 1): (0,)}  # b = 3u
    >>> {k: float(p[0]) for k, p in elevate3(net).items() if k[0]}
    {(1, 0, 1): 1.5, (2, 0, 0): 3.0, (1, 1, 0): 1.5}
    """
    n, pts = _mpf_net(net)
    dim = len(next(iter(pts.values())))
    for _ in range(times):
        m = n + 1
        new = {}
        for i, j, k in multi_indices(m):
            acc = [mpmath.mpf(0)] * dim
            for c, key in ((i, (i - 1, j, k)), (j, (i, j - 1, k)), (k, (i, j, k - 1))):
                if c:
                    q = to_mpf(Fraction(c, m))
                    acc = [a + q * x for a, x in zip(acc, pts[key], strict=True)]
            new[(i, j, k)] = tuple(acc)
        pts, n = new, m
    return pts


# -- (5.27)-(5.30): rational triangular patches ----------------------------------------------


def _weights(net: TriNet, weights: Mapping[tuple[int, int, int], object]) -> dict:
    if set(weights) != set(net):
        raise ValueError("weights must have the keys of the control net")
    return {key: to_mpf(w) for key, w in weights.items()}


def rational_tri_bezier(net: TriNet, weights: Mapping[tuple[int, int, int], object],
                        u: Sequence[object]) -> Point:
    """b^n(u) = sum w_i b_i B_i^n(u) / sum w_i B_i^n(u) (5.27).

    >>> net = {(1, 0, 0): (1,), (0, 1, 0): (0,), (0, 0, 1): (0,)}
    >>> ws = {(1, 0, 0): 3, (0, 1, 0): 1, (0, 0, 1): 1}
    >>> print(rational_tri_bezier(net, ws, ("0.25", "0.5", "0.25"))[0])
    0.5
    """
    _, pts = _mpf_net(net)
    ws = _weights(net, weights)
    dim = len(next(iter(pts.values())))
    den = mpmath.fsum(ws[key] * tri_bernstein3(key, u) for key in pts)
    return tuple(mpmath.fsum(ws[key] * p[c] * tri_bernstein3(key, u) for key, p in pts.items()) / den
                 for c in range(dim))


def rational_tri_casteljau(net: TriNet, weights: Mapping[tuple[int, int, int], object],
                           u: Sequence[object], all_levels: bool = False):
    """The rational de Casteljau algorithm (5.28): w_i^r = u w_{i+e1}^{r-1} + v w_{i+e2}^{r-1}
    + w w_{i+e3}^{r-1}, b_i^r = (u w_{i+e1}^{r-1} b_{i+e1}^{r-1} + ...) / w_i^r.

    Returns b_0^n(u), or with ``all_levels=True`` the levels r = 0..n, each a dict
    ``{i: (b_i^r, w_i^r)}``.

    >>> net = {(1, 0, 0): (1,), (0, 1, 0): (0,), (0, 0, 1): (0,)}
    >>> ws = {(1, 0, 0): 3, (0, 1, 0): 1, (0, 0, 1): 1}
    >>> print(rational_tri_casteljau(net, ws, ("0.25", "0.5", "0.25"))[0])
    0.5
    """
    n, pts = _mpf_net(net)
    ws = _weights(net, weights)
    uu = _triple(u)
    level = {key: (pts[key], ws[key]) for key in pts}
    levels = [level]
    for r in range(1, n + 1):
        nxt = {}
        for i, j, k in multi_indices(n - r):
            terms = [(c, level[key]) for c, key in zip(uu, ((i + 1, j, k), (i, j + 1, k), (i, j, k + 1)),
                                                        strict=True)]
            wr = mpmath.fsum(c * w for c, (_, w) in terms)
            p = tuple(mpmath.fsum(c * w * q[d] for c, (q, w) in terms) / wr
                      for d in range(len(terms[0][1][0])))
            nxt[(i, j, k)] = (p, wr)
        level = nxt
        levels.append(level)
    return levels if all_levels else level[(0, 0, 0)][0]


def weight_points(net: TriNet, weights: Mapping[tuple[int, int, int], object]
                  ) -> dict[tuple[int, int, int], Point]:
    """q_i = (w_{i+e1} b_{i+e1} + w_{i+e2} b_{i+e2} + w_{i+e3} b_{i+e3}) / (w_{i+e1} + w_{i+e2}
    + w_{i+e3}), |i| = n - 1 (§5.10).

    >>> net = {(1, 0, 0): (3,), (0, 1, 0): (0,), (0, 0, 1): (0,)}
    >>> print(weight_points(net, {(1, 0, 0): 1, (0, 1, 0): 1, (0, 0, 1): 1})[(0, 0, 0)][0])
    1.0
    """
    n, pts = _mpf_net(net)
    ws = _weights(net, weights)
    out = {}
    for i, j, k in multi_indices(n - 1):
        keys = ((i + 1, j, k), (i, j + 1, k), (i, j, k + 1))
        s = mpmath.fsum(ws[key] for key in keys)
        out[(i, j, k)] = tuple(mpmath.fsum(ws[key] * pts[key][d] for key in keys) / s
                               for d in range(len(pts[keys[0]])))
    return out


def rational_directional_derivative(net: TriNet, weights: Mapping[tuple[int, int, int], object],
                                    u: Sequence[object], d: Sequence[object], r: int) -> Point:
    """D_d^r of the rational patch (5.27) by Leibniz's rule on p = w b:
    D^r b = (D^r p - sum_{j=1}^r C(r, j) D^j w D^{r-j} b) / w (the corrected (5.30)); the
    derivatives of p and w by the blossom (5.17).

    >>> net = {(1, 0, 0): (1,), (0, 1, 0): (0,), (0, 0, 1): (0,)}
    >>> ws = {(1, 0, 0): 2, (0, 1, 0): 1, (0, 0, 1): 1}   # b = 2u / (1 + u)
    >>> print(mpmath.nstr(rational_directional_derivative(net, ws, (0, "0.5", "0.5"), (1, -1, 0), 1)[0], 10))
    2.0
    """
    n, pts = _mpf_net(net)
    ws = _weights(net, weights)
    dim = len(next(iter(pts.values())))
    hom = {key: (*(ws[key] * c for c in p), ws[key]) for key, p in pts.items()}
    dP = [directional_derivative(hom, u, [d] * q) for q in range(r + 1)]
    vals: list[Point] = []
    w0 = dP[0][dim]
    for q in range(r + 1):
        acc = list(dP[q][:dim])
        for jj in range(1, q + 1):
            c = factorial(q) // (factorial(jj) * factorial(q - jj))
            acc = [a - c * dP[jj][dim] * y for a, y in zip(acc, vals[q - jj], strict=True)]
        vals.append(tuple(a / w0 for a in acc))
    return vals[r]
