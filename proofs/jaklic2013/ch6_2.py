"""jaklic2013 §6.2-6.3: directional derivatives, Lemma 2, Lemma 3, smoothness (6.8), Izrek 21-23, (6.9)."""

from __future__ import annotations

import random
from collections.abc import Sequence
from math import factorial
from typing import Any

import mpmath
import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import Claim, Kind, Natural, Verdict, awaiting_kernel
from casteljau.numeric import simplex as nsx
from casteljau.strategies.core import N, SumIdentity
from casteljau.strategies.per_degree import PerDegree, numeric_pairs
from casteljau.strategies.rational import AllOf, Argued
from casteljau.strategies.simplex import (
    Case,
    Facts,
    Piece,
    SameSubspace,
    common_vertices,
    coords,
    dpow,
    forms,
    general_poly,
    multi_indices,
    multisets,
    net,
    sbary,
    sbern,
    sbform,
    sblossom_at,
    spoly,
    taylor_blossom,
)
from casteljau.symbolic.functions import binom
from casteljau.symbolic.linear import LinearDomain
from casteljau.symbolic.sums import differentiate

from .ch6_1 import _le, _n_eq69_step1
from .ch6_common import CAP, FIXED, NAT, S62, SIMPLEX, _rand_net, _rand_pt, _x
from .common import KEY, claim


# §6.2: directional derivatives, Lemma 2, Lemma 3
# ------------------------------------------------------------------------------------------------
def _b_dirderiv(n: int) -> list:
    out = []
    tt = sp.Symbol("t", real=True)
    for m in (1, 2, 3):
        X, Y = coords("x", m), coords("y", m)
        f, _ = general_poly("a", X, n)
        along = sp.diff(f.subs({x: x + tt * y for x, y in zip(X, Y, strict=True)},
                               simultaneous=True), tt).subs(tt, 0)
        out.append((along, sum((y * sp.diff(f, x) for x, y in zip(X, Y, strict=True)), sp.S.Zero)))
    return out


def _f_eq65(n: int) -> list:
    out = []
    for m in (1, 2, 3):
        c = net("c", n + 1, m + 1)
        def E(a: tuple, q: int) -> tuple:
            return a[:q] + (a[q] + 1,) + a[q + 1:]
        ok = all(sp.expand((c[E(a, i_)] - c[E(a, j_)]) + (c[E(a, j_)] - c[E(a, k_)])
                           - (c[E(a, i_)] - c[E(a, k_)])) == 0
                 for a in multi_indices(n, m + 1) for i_ in range(m + 1) for j_ in range(m + 1)
                 for k_ in range(m + 1))
        num = nsx.difference({a: 0 for a in c}, 0, m)
        out.append((f"m={m}: Delta_ij + Delta_jk = Delta_ik, Delta_ij = -Delta_ji (E_i shifts the "
                    f"i-th index); the evaluator's Delta has the {len(num)} entries |alpha| = n-1",
                    ok and len(num) == len(multi_indices(n, m + 1)), {}))
    return out


def _lemma2_parts(n: int, m: int) -> tuple:
    V, X = SIMPLEX[m], coords("x", m)
    c = net("c", n, m + 1)
    return V, X, c, spoly(c, V, X), sbary(X, V)


def _b_lemma2(n: int) -> list:
    out = []
    for m in [m_ for m_ in (1, 2, 3) if 1 <= n <= CAP[m_]]:
        V, X, c, p, lam = _lemma2_parts(n, m)
        for i_ in range(m + 1):
            for j_ in range(m + 1):
                if i_ == j_:
                    continue
                lhs = sum(((V[i_][q] - V[j_][q]) * sp.diff(p, X[q]) for q in range(m)), sp.S.Zero)
                def E(a: tuple, q: int) -> tuple:
                    return a[:q] + (a[q] + 1,) + a[q + 1:]
                rhs = n * sum(((c[E(a, i_)] - c[E(a, j_)]) * sbern(a, lam)
                               for a in multi_indices(n - 1, m + 1)), sp.S.Zero)
                out.append((lhs, rhs))
    return out


def _n_lemma2(rng: random.Random) -> list:
    m, n = rng.randint(1, 3), rng.randint(1, 4)
    V = [_rand_pt(rng, m) for _ in range(m + 1)]
    c = _rand_net(rng, n, m + 1)
    x = _rand_pt(rng, m)
    lam = nsx.barycentric(x, V)
    i_, j_ = rng.sample(range(m + 1), 2)
    y = [nm.to_mpf(a) - nm.to_mpf(b) for a, b in zip(V[i_], V[j_], strict=True)]
    return [(nsx.derivative_ij(c, i_, j_, lam), nsx.directional_derivative(c, V, x, [y]))]


def _b_lemma2_step(n: int) -> list:
    out = []
    for m in [m_ for m_ in (1, 2, 3) if 1 <= n <= CAP[m_]]:
        V, X, c, p, lam = _lemma2_parts(n, m)
        L = sp.symbols(f"L1:{m + 2}", real=True)
        P = sbform(c, L)
        at = dict(zip(L, lam, strict=True))
        for i_ in range(m + 1):
            for j_ in range(m + 1):
                if i_ != j_:
                    lhs = sum(((V[i_][q] - V[j_][q]) * sp.diff(p, X[q]) for q in range(m)),
                              sp.S.Zero)
                    out.append((lhs, (sp.diff(P, L[i_]) - sp.diff(P, L[j_])).subs(at,
                                                                                 simultaneous=True)))
    return out


def _unit(m: int, q: int) -> tuple:
    return tuple(1 if c_ == q else 0 for c_ in range(m))


def _plus(x: Sequence[Any], e: Sequence[Any]) -> tuple:
    return tuple(a + b_ for a, b_ in zip(x, e, strict=True))


def _lemma3_args(X: tuple, n: int, eta: tuple) -> list:
    m = len(X)
    return [X] * (n - sum(eta)) + [_plus(X, _unit(m, q)) for q in range(m) for _ in range(eta[q])]


def _b_lemma3(n: int) -> list:
    out = []
    for m in [m_ for m_ in (1, 2, 3) if n <= {1: 4, 2: 3, 3: 2}[m_]]:
        X = coords("x", m)
        p, _ = general_poly("a", X, n)
        for d in range(n + 1):
            for g in multi_indices(d, m):
                rhs = sp.S.Zero
                for dd in range(d + 1):
                    for eta in multi_indices(dd, m):
                        if _le(eta, g):
                            rhs += nsx.binom_multi(g, eta) * (-1) ** (d - dd) * taylor_blossom(
                                p, X, _lemma3_args(X, n, eta))
                out.append((dpow(p, X, g), sp.Integer(factorial(n) // factorial(n - d)) * rhs))
    return out


def _n_lemma3(rng: random.Random) -> list:
    m, n = rng.randint(1, 3), rng.randint(0, 4)
    V = [_rand_pt(rng, m) for _ in range(m + 1)]
    c = _rand_net(rng, n, m + 1)
    x = _rand_pt(rng, m)
    d = rng.randint(0, n)
    g = multi_indices(d, m)[rng.randrange(len(multi_indices(d, m)))]
    rhs = mpmath.fsum(nsx.binom_multi(g, eta) * (-1) ** (d - dd) * nsx.blossom(
        c, V, _lemma3_args(x, n, eta)) for dd in range(d + 1) for eta in multi_indices(dd, m)
        if _le(eta, g))
    return [(nsx.partial_derivative(c, V, x, g), factorial(n) // factorial(n - d) * rhs)]


def _b_eq67(n: int) -> list:
    out = []
    for m in (1, 2, 3):
        X = coords("x", m)
        lam = sp.symbols(f"l1:{m + 1}", real=True)
        lam0 = 1 - sum(lam)
        u1 = [X[c_] + sum(lam[q] * _unit(m, q)[c_] for q in range(m)) for c_ in range(m)]
        u2 = [lam0 * X[c_] + sum(lam[q] * _plus(X, _unit(m, q))[c_] for q in range(m))
              for c_ in range(m)]
        out += list(zip(u1, u2, strict=True))
    return out


def _b_lemma3_step1(n: int) -> list:
    out = []
    for m in [m_ for m_ in (1, 2) if n <= {1: 4, 2: 3}[m_]]:
        X = coords("x", m)
        p, _ = general_poly("a", X, n)
        lam = sp.symbols(f"l1:{m + 1}", real=True)
        lamv = (1 - sum(lam), *lam)
        U = tuple(X[c_] + lam[c_] for c_ in range(m))
        verts = [X] + [_plus(X, _unit(m, q)) for q in range(m)]
        rhs = sum((taylor_blossom(p, X, [verts[q] for q in range(m + 1) for _ in range(al[q])])
                   * sbern(al, lamv) for al in multi_indices(n, m + 1)), sp.S.Zero)
        out.append((p.subs(dict(zip(X, U, strict=True)), simultaneous=True), rhs))
    return out


def _delta_pow(c: dict, n: int, m: int, g: tuple) -> sp.Expr:
    """``Delta_21^g1 ... Delta_(m+1),1^gm c_(n-|g|, 0, .., 0)`` by repeated shifts."""
    expr = {(n - sum(g),) + (0,) * m: sp.S.One}  # formal combination of indices
    for q in range(m):
        for _ in range(g[q]):
            new: dict = {}
            for a, w in expr.items():
                up = a[:q + 1] + (a[q + 1] + 1,) + a[q + 2:]
                first = (a[0] + 1,) + a[1:]
                new[up] = new.get(up, 0) + w
                new[first] = new.get(first, 0) - w
            expr = new
    return sum((w * c[a] for a, w in expr.items()), sp.S.Zero)


def _b_lemma3_step2(n: int) -> list:
    out = []
    for m in [m_ for m_ in (1, 2, 3) if n <= {1: 4, 2: 3, 3: 2}[m_]]:
        X = coords("x", m)
        Z = coords("z", m)  # the point x of the text, where x + T sits
        verts = [Z] + [_plus(Z, _unit(m, q)) for q in range(m)]
        c = net("c", n, m + 1)
        p = spoly(c, verts, X)
        for d in range(n + 1):
            for g in multi_indices(d, m):
                lhs = dpow(p, X, g).subs(dict(zip(X, Z, strict=True)), simultaneous=True)
                out.append((lhs, sp.Integer(factorial(n) // factorial(n - d)) * _delta_pow(c, n, m, g)))
    return out


def _b_lemma3_step3(n: int) -> list:
    out = []
    for m in (1, 2, 3):
        c = net("c", n, m + 1)
        for d in range(n + 1):
            for g in multi_indices(d, m):
                rhs = sum((nsx.binom_multi(g, eta) * (-1) ** (d - dd) * c[(n - dd, *eta)]
                           for dd in range(d + 1) for eta in multi_indices(dd, m) if _le(eta, g)),
                          sp.S.Zero)
                out.append((_delta_pow(c, n, m, g), rhs))
    return out


# -- (6.6) for all n in barycentric form (m = 1, 2): sums with symbolic bounds ----------------------
L1, L2, L3 = sp.symbols("lambda1 lambda2 lambda3", real=True)
HOM2, HOM3 = (L1, L2), (L1, L2, L3)
NPOS = LinearDomain((N,), [N - 1])  # n >= 1
_i, _j = sp.symbols("i j", integer=True)
_k1 = N - 1 - _i - _j


def _TB(deg: Any, a: Any, c_: Any) -> sp.Expr:
    """B^deg_(a, c, deg-a-c)(lambda) = binom(deg, a) binom(deg-a, c) lambda^(a, c, .) (zero
    convention of binom) = deg!/alpha! lambda^alpha."""
    return binom(deg, a) * binom(deg - a, c_) * L1**a * L2**c_ * L3 ** (deg - a - c_)


def _S2(term: sp.Expr, deg: Any) -> sp.Sum:
    return sp.Sum(sp.Sum(term, (_j, 0, deg - _i)), (_i, 0, deg))


_c = sp.IndexedBase("c")
P1 = sp.Sum(_c[_i] * binom(N, _i) * L1**_i * L2 ** (N - _i), (_i, 0, N))  # c_(i, n-i)
EQ66_M1 = SumIdentity(differentiate(P1, L1) - differentiate(P1, L2),
                      N * sp.Sum((_c[_i + 1] - _c[_i]) * binom(N - 1, _i) * L1**_i
                                 * L2 ** (N - 1 - _i), (_i, 0, N - 1)),
                      HOM2, nonzero=HOM2, param_domain=NPOS)
P2 = _S2(_c[_i, _j, N - _i - _j] * _TB(N, _i, _j), N)
_SHIFT = {0: (_i + 1, _j, _k1), 1: (_i, _j + 1, _k1), 2: (_i, _j, _k1 + 1)}
EQ66_M2 = AllOf(tuple(
    SumIdentity(differentiate(P2, HOM3[a]) - differentiate(P2, HOM3[c_]),
                N * _S2((_c[_SHIFT[a]] - _c[_SHIFT[c_]]) * _TB(N - 1, _i, _j), N - 1),
                HOM3, nonzero=HOM3, param_domain=NPOS)
    for a, c_ in ((0, 1), (0, 2), (1, 2))))


def _b_66_m2(n: int) -> list:
    """Fixed n: the same identity with explicit sums (for the exact check)."""
    c = net("c", n, 3)
    P = sbform(c, HOM3)
    out = []
    for a, c_ in ((0, 1), (0, 2), (1, 2)):
        def E(al: tuple, q: int) -> tuple:
            return al[:q] + (al[q] + 1,) + al[q + 1:]
        rhs = n * sum(((c[E(al, a)] - c[E(al, c_)]) * sbern(al, HOM3)
                       for al in multi_indices(n - 1, 3)), sp.S.Zero)
        out.append((sp.diff(P, HOM3[a]) - sp.diff(P, HOM3[c_]), rhs))
    return out


def _n_66(m: int):
    def num(S: Any) -> tuple:
        n_ = int(S.n)
        rng = random.Random(f"eq6.6:{m}:{n_}:{S.exact}")
        V = [_rand_pt(rng, m) for _ in range(m + 1)]
        c = _rand_net(rng, n_, m + 1)
        x = _rand_pt(rng, m)
        i_, j_ = rng.sample(range(m + 1), 2)
        y = [nm.to_mpf(a) - nm.to_mpf(b_) for a, b_ in zip(V[i_], V[j_], strict=True)]
        return (nsx.directional_derivative(c, V, x, [y]),
                nsx.derivative_ij(c, i_, j_, nsx.barycentric(x, V)))
    return num


# ------------------------------------------------------------------------------------------------
# smoothness conditions (6.8), Izrek 21-23, (6.9), the examples
# ------------------------------------------------------------------------------------------------
#: (label, T1, T2, k): T1 = <v^(1..m+1)>, T2 = <v^(1..k+1), u^(k+2..m+1)>, K = <v^(1..k+1)>
GEOMS = [
    ("m=1, k=0", ((1,), (0,)), ((1,), (3,)), 0),
    ("m=2, k=1", ((1, 0), (0, 1), (0, 0)), ((1, 0), (0, 1), (2, 1)), 1),
    ("m=2, k=0", ((0, 0), (1, 0), (0, 1)), ((0, 0), (-2, -1), (-1, -2)), 0),
]


def _mu(K: Sequence[tuple]) -> tuple[list[sp.Symbol], tuple]:
    mus = list(sp.symbols(f"mu1:{len(K)}", real=True))
    weights = mus + [1 - sum(mus)]
    m = len(K[0])
    x = tuple(sum(w_ * K[q][c_] for q, w_ in enumerate(weights)) for c_ in range(m))
    return mus, x


def cr_forms(pa: Piece, pb: Piece, K: Sequence[tuple], r: int) -> list[sp.Expr]:
    """``D^beta p_n = D^beta q_n`` on ``K`` for ``|beta| <= r`` (C^r across K), coefficientwise."""
    m = len(K[0])
    X = coords("x", m)
    diff_ = spoly(pa.net, pa.simplex, X) - spoly(pb.net, pb.simplex, X)
    mus, x = _mu(K)
    at = dict(zip(X, x, strict=True))
    return forms([dpow(diff_, X, g).subs(at, simultaneous=True) for d in range(r + 1)
                  for g in multi_indices(d, m)], mus)


class SymOps:
    """Symbolic evaluation of the printed conditions (sympy, symbolic coefficients)."""

    @staticmethod
    def bl(pc: Piece, pts: Sequence[Sequence[Any]]) -> sp.Expr:
        return sblossom_at(pc.net, pc.simplex, pts)

    bary = staticmethod(sbary)
    bern = staticmethod(sbern)


def _bl(pc: Piece, pts: Sequence[Sequence[Any]]) -> sp.Expr:
    return SymOps.bl(pc, pts)


def _points(P: Sequence[Any], count: int, m: int, start: int = 0) -> list[tuple]:
    return [tuple(P[start + q * m + c_] for c_ in range(m)) for q in range(count)]


def _on_face(K: Sequence[tuple], P: Sequence[Any]) -> tuple:
    """``x = sum mu_i K_i`` with ``mu = P[:len(K)-1]`` and the last weight ``1 - sum mu``."""
    weights = list(P[:len(K) - 1]) + [1 - sum(P[:len(K) - 1])]
    return tuple(sum(w_ * K[q][c_] for q, w_ in enumerate(weights)) for c_ in range(len(K[0])))


#: a condition family: (fn(ops, P) -> differences that must vanish, number of "for all" params)
Spec = tuple[Any, int]


def spec_thm21(pa: Piece, pb: Piece, K: Sequence[tuple], r: int, n: int) -> Spec:
    m = len(K[0])
    def fn(ops: Any, P: Sequence[Any]) -> list:
        W = _points(P, r, m)
        return [ops.bl(pa, list(vs) + W) - ops.bl(pb, list(vs) + W) for vs in multisets(K, n - r)]
    return fn, r * m


def spec_eq68(pa: Piece, pb: Piece, K: Sequence[tuple], r: int, n: int) -> Spec:
    m = len(K[0])
    def fn(ops: Any, P: Sequence[Any]) -> list:
        x = _on_face(K, P)
        return [ops.bl(pa, _lemma3_args(x, n, be)) - ops.bl(pb, _lemma3_args(x, n, be))
                for d in range(r + 1) for be in multi_indices(d, m)]
    return fn, len(K) - 1


def spec_pbar(pa: Piece, pb: Piece, K: Sequence[tuple], r: int, n: int) -> Spec:
    m = len(K[0])
    def fn(ops: Any, P: Sequence[Any]) -> list:
        x = _on_face(K, P)
        args = [x] * (n - r) + _points(P, r, m, len(K) - 1)
        return [ops.bl(pa, args) - ops.bl(pb, args)]
    return fn, len(K) - 1 + r * m


def spec_eq69(pa: Piece, pb: Piece, K: Sequence[tuple], orders: Sequence[int], n: int,
              at_vertices: bool = True) -> Spec:
    """(6.9): ``B(q)(v^(i_1..i_(n-rho)), u^rho) = sum_{|alpha|=rho} B(p)(v^i, v^alpha) B_alpha(lambda^0)``
    (``at_vertices=False``: the line before it, with ``x`` in K instead of the vertices)."""
    T1, u = pa.simplex, pb.simplex[-1]
    m = len(u)
    def fn(ops: Any, P: Sequence[Any]) -> list:
        lam0 = ops.bary(u, T1)
        out = []
        for rho in orders:
            heads = ([list(vs) for vs in multisets(K, n - rho)] if at_vertices
                     else [[_on_face(K, P)] * (n - rho)])
            for head in heads:
                rhs = sum((ops.bl(pa, head + [T1[q] for q in range(m + 1) for _ in range(al[q])])
                           * ops.bern(al, lam0) for al in multi_indices(rho, m + 1)), 0)
                out.append(ops.bl(pb, head + [u] * rho) - rhs)
        return out
    return fn, 0 if at_vertices else len(K) - 1


def spec_thm22(pa: Piece, pb: Piece, k_: int, r: int, n: int) -> Spec:
    """Izrek 22, read with ``|gamma| = r`` and the ``gamma_1 .. gamma_(k+1)`` copies of
    ``v^(1..k+1)`` kept on both sides (see the claim's note)."""
    T1, T2 = pa.simplex, pb.simplex
    m = len(T1) - 1
    K = T1[:k_ + 1]
    def fn(ops: Any, P: Sequence[Any]) -> list:
        lams = {j_: ops.bary(T2[j_], T1) for j_ in range(k_ + 1, m + 1)}
        out = []
        for g in multi_indices(r, m + 1):
            for vs in multisets(K, n - r):
                head = list(vs)
                lhs_args = head + [T2[q] for q in range(m + 1) for _ in range(g[q])]
                rhs = 0
                choices = [multi_indices(g[j_], m + 1) for j_ in range(k_ + 1, m + 1)]
                for alphas in _product(choices):
                    cnt = [g[q] if q <= k_ else 0 for q in range(m + 1)]
                    w_ = 1
                    for j_, al in zip(range(k_ + 1, m + 1), alphas, strict=True):
                        w_ = w_ * ops.bern(al, lams[j_])
                        cnt = [a + b_ for a, b_ in zip(cnt, al, strict=True)]
                    rhs = rhs + w_ * ops.bl(pa, head + [T1[q] for q in range(m + 1)
                                                        for _ in range(cnt[q])])
                out.append(ops.bl(pb, lhs_args) - rhs)
        return out
    return fn, 0


def spec_forms(spec: Spec) -> list[sp.Expr]:
    fn, count = spec
    P = list(sp.symbols(f"P0:{count}", real=True)) if count else []
    return forms(fn(SymOps, P), P)


def _product(lists: list[list]) -> list[tuple]:
    from itertools import product

    return list(product(*lists))


_LEFT: dict[tuple, list[sp.Expr]] = {}


def _pair_case(label: str, T1: tuple, T2: tuple, k_: int, n: int, r: int, left, right) -> Case:
    pa = Piece("p", T1, net("p", n, len(T1)))
    pb = Piece("q", T2, net("q", n, len(T2)))
    K = list(T1[:k_ + 1])
    spec = right(pa, pb, K, k_, n, r)
    key = (left.__name__, T1, T2, k_, n, r)  # the same symbols each time: share the forms
    if key not in _LEFT:
        _LEFT[key] = left(pa, pb, K, k_, n, r)
    return Case(f"{label}, n={n}, r={r}", [pa, pb], _LEFT[key], spec_forms(spec), r,
                [(0, 1, K)], right_spec=spec)


def _pair_cases(left, right, geoms=GEOMS, rmin: int = 0, nmax: dict | None = None):
    def cases(max_n: int) -> list[Case]:
        out = []
        for label, T1, T2, k_ in geoms:
            m = len(T1) - 1
            top = min(max_n, (nmax or {1: 4, 2: 3})[m])
            for n in range(1, top + 1):
                for r in range(rmin, n + 1):
                    out.append(_pair_case(label, T1, T2, k_, n, r, left, right))
        return out
    return cases


def _CR(pa, pb, K, k_, n, r):
    return cr_forms(pa, pb, K, r)


def _T21(pa, pb, K, k_, n, r):
    return spec_thm21(pa, pb, K, r, n)


def _E68(pa, pb, K, k_, n, r):
    return spec_eq68(pa, pb, K, r, n)


def _E68_forms(pa, pb, K, k_, n, r):
    return spec_forms(spec_eq68(pa, pb, K, r, n))


def _PB(pa, pb, K, k_, n, r):
    return spec_pbar(pa, pb, K, r, n)


def _E69(pa, pb, K, k_, n, r):
    return spec_eq69(pa, pb, K, [r], n)


def _E69_all(pa, pb, K, k_, n, r):
    return spec_eq69(pa, pb, K, list(range(r + 1)), n)


def _E69_x(pa, pb, K, k_, n, r):
    return spec_eq69(pa, pb, K, [r], n, at_vertices=False)


def _T22(pa, pb, K, k_, n, r):
    return spec_thm22(pa, pb, k_, r, n)


KM1 = [g for g in GEOMS if g[3] == len(g[1]) - 2]  # k = m - 1
K0 = [g for g in GEOMS if g[3] == 0]


def _b_eq69_step1(n: int) -> list:
    out = []
    for _label, T1, T2, _k in KM1:
        if n < 1 or n > {1: 4, 2: 3}[len(T1) - 1]:
            continue
        m = len(T1) - 1
        q = Piece("q", T2, net("q", n, m + 1))
        X = coords("x", m)
        lam0 = sbary(T2[-1], T1)
        out.append((_bl(q, [X] * (n - 1) + [T2[-1]]),
                    sum((lam0[i_] * _bl(q, [X] * (n - 1) + [T1[i_]]) for i_ in range(m + 1)),
                        sp.S.Zero)))
    return out


def _b_eq69_step2(n: int) -> list:
    out = []
    for _label, T1, T2, _k in KM1:
        m = len(T1) - 1
        if n > {1: 4, 2: 3}[m]:
            continue
        q = Piece("q", T2, net("q", n, m + 1))
        X = coords("x", m)
        lam0 = sbary(T2[-1], T1)
        for r in range(n + 1):
            rhs = sum((_bl(q, [X] * (n - r) + [T1[s] for s in range(m + 1) for _ in range(al[s])])
                       * sbern(al, lam0) for al in multi_indices(r, m + 1)), sp.S.Zero)
            out.append((_bl(q, [X] * (n - r) + [T2[-1]] * r), rhs))
    return out


def _n_eq69_step2(rng: random.Random) -> list:
    m, n = rng.randint(1, 3), rng.randint(1, 4)
    T = [_rand_pt(rng, m) for _ in range(m + 1)]
    c = _rand_net(rng, n, m + 1)
    x, u = _rand_pt(rng, m), _rand_pt(rng, m)
    r = rng.randint(0, n)
    lam0 = nsx.barycentric(u, T)
    rhs = mpmath.fsum(nsx.blossom(c, T, [x] * (n - r) + [T[s] for s in range(m + 1)
                                                          for _ in range(al[s])])
                      * nsx.bernstein(al, lam0) for al in multi_indices(r, m + 1))
    return [(nsx.blossom(c, T, [x] * (n - r) + [u] * r), rhs)]


# -- Izrek 23: rings on a partition ----------------------------------------------------------------
def type1(nx: int, ny: int, x0: int = 0, y0: int = 0) -> list[tuple[tuple[int, int], ...]]:
    """The type-1 (three-direction) triangulation of ``[x0, x0+nx] x [y0, y0+ny]``: each unit
    square cut by its diagonal of direction (1, 1) into a lower and an upper triangle."""
    out = []
    for a in range(x0, x0 + nx):
        for c_ in range(y0, y0 + ny):
            out.append(((a, c_), (a + 1, c_), (a + 1, c_ + 1)))
            out.append(((a, c_), (a + 1, c_ + 1), (a, c_ + 1)))
    return out


def rings(tris: Sequence[tuple], t0: int, kmax: int) -> list[set[int]]:
    """``L_0 = {T_0}``, ``L_k = {T : T cap T' != 0 for some T' in L_(k-1)} minus L_(k-1)`` (read
    with ``T'``: the printed ``T cap T_0`` leaves ``T'`` unused)."""
    meet = [[bool(common_vertices(a, b_)) for b_ in tris] for a in tris]
    L = [{t0}]
    for _ in range(kmax):
        prev = L[-1]
        L.append({q for q in range(len(tris)) if any(meet[q][p_] for p_ in prev)} - prev)
    return L


def chains(tris: Sequence[tuple], L: list[set[int]], k_: int) -> list[tuple[int, ...]]:
    """All chains ``T_0, T_1, .., T_k`` with ``T_i in L_i`` and ``T_i cap T_(i+1) != 0``."""
    out = [(next(iter(L[0])),)]
    for i_ in range(1, k_ + 1):
        out = [ch + (q,) for ch in out for q in L[i_] if common_vertices(tris[ch[-1]], tris[q])]
    return out


def partition_case(label: str, tris: Sequence[tuple], n: int, r: int) -> Case:
    m = len(tris[0]) - 1
    pieces = [Piece(f"T{q}", tuple(t), net(f"s{q}", n, m + 1)) for q, t in enumerate(tris)]
    pairs = [(a, b_, common_vertices(tris[a], tris[b_])) for a in range(len(tris))
             for b_ in range(a + 1, len(tris)) if common_vertices(tris[a], tris[b_])]
    left = [f_ for a, b_, K in pairs for f_ in cr_forms(pieces[a], pieces[b_], K, r)]
    r0 = n // (n - r)
    conds = []  # (T_0, T_k, the vertices v^(i, .), number of free points x)
    for t0 in range(len(tris)):
        L = rings(tris, t0, r0)
        for k_ in range(1, r0 + 1):
            for ch in chains(tris, L, k_):
                links = [multisets(common_vertices(tris[ch[i_ - 1]], tris[ch[i_]]), n - r)
                         for i_ in range(1, k_ + 1)]
                for vs in _product(links):
                    conds.append((t0, ch[-1], [v_ for grp in vs for v_ in grp], n - k_ * (n - r)))

    def fn(ops: Any, P: Sequence[Any]) -> list:
        return [ops.bl(pieces[a], vs + _points(P, nx_, m)) - ops.bl(pieces[b_], vs + _points(
            P, nx_, m)) for a, b_, vs, nx_ in conds]

    spec = (fn, r * m)
    return Case(f"{label}, n={n}, r={r}", pieces, left, spec_forms(spec), r, pairs, right_spec=spec)


KNOTS = [(0,), (1,), (3,), (4,), (6,)]
M1_PART = [(KNOTS[q], KNOTS[q + 1]) for q in range(len(KNOTS) - 1)]
M2_PART = type1(2, 1)


def _thm23_cases(max_n: int) -> list[Case]:
    out = []
    for n in range(1, min(max_n, 3) + 1):
        for r in range(0, n):
            out.append(partition_case("m=1, knots 0,1,3,4,6", M1_PART, n, r))
    for n in range(1, min(max_n, 3) + 1):
        for r in range(0, n):
            out.append(partition_case("m=2, type-1 triangulation of [0,2]x[0,1]", M2_PART, n, r))
    return out


def _f_rings(kmax: int) -> list:
    tris = type1(3, 3)
    out = []
    for t0 in range(len(tris)):
        L = rings(tris, t0, kmax)
        for k_ in range(1, kmax + 1):
            reach = {ch[-1] for ch in chains(tris, L, k_)}
            if reach != L[k_]:
                return [(f"T0 = {tris[t0]}, k = {k_}", False, {"lhs": str(sorted(reach)),
                                                                "rhs": str(sorted(L[k_]))})]
    out.append((f"type-1 triangulation of [0,3]^2 (18 triangles): every T_k in L_k(T_0), k <= "
                f"{kmax}, is the end of a chain T_i in L_i with T_i cap T_(i+1) != 0", True, {}))
    return out


def _m1_spline_cases(max_n: int) -> list[Case]:
    out = []
    for n in range(1, min(max_n, 3) + 1):
        pieces = [Piece(f"B{q}", iv, net(f"s{q}", n, 2)) for q, iv in enumerate(M1_PART)]
        pairs = [(q, q + 1, [KNOTS[q + 1]]) for q in range(len(M1_PART) - 1)]
        left = [f_ for a, b_, K in pairs for f_ in cr_forms(pieces[a], pieces[b_], K, n - 1)]
        conds = [(i_, k_) for i_ in range(len(M1_PART)) for k_ in range(1, n + 1)
                 if i_ + k_ < len(M1_PART)]

        def fn(ops: Any, P: Sequence[Any], pieces=pieces, conds=conds, n=n) -> list:
            out_ = []
            for i_, k_ in conds:
                args = [KNOTS[i_ + s_] for s_ in range(1, k_ + 1)] + _points(P, n - k_, 1)
                out_.append(ops.bl(pieces[i_], args) - ops.bl(pieces[i_ + k_], args))
            return out_

        spec = (fn, n - 1)
        out.append(Case(f"S_{n}^{n - 1}, knots 0,1,3,4,6", pieces, left, spec_forms(spec), n - 1,
                        pairs, right_spec=spec))
    return out


#: Slika 6.1 is missing: T1 = lower triangle of [0,1]^2; T' shares the edge {(1,0),(1,1)} with T1,
#: T2 shares only the vertex (2,1) with T'; T'' shares only the vertex (1,1) with T1, T3 only
#: (2,2) with T''.  T1 cap T2 = T1 cap T3 = empty.
TYPE1_EX = {
    "T1": ((0, 0), (1, 0), (1, 1)),
    "T'": ((1, 0), (2, 1), (1, 1)),
    "T2": ((2, 1), (3, 1), (3, 2)),
    "T''": ((1, 1), (2, 2), (1, 2)),
    "T3": ((2, 2), (3, 2), (3, 3)),
}


def _type1_cases(max_n: int) -> list[Case]:
    n, r = 4, 2
    names = list(TYPE1_EX)
    tris = [TYPE1_EX[k_] for k_ in names]
    pieces = [Piece(k_, TYPE1_EX[k_], net(f"s{q}", n, 3)) for q, k_ in enumerate(names)]
    pairs = [(a, b_, common_vertices(tris[a], tris[b_])) for a in range(len(tris))
             for b_ in range(a + 1, len(tris)) if common_vertices(tris[a], tris[b_])]
    left = [f_ for a, b_, K in pairs for f_ in cr_forms(pieces[a], pieces[b_], K, r)]
    P_ = dict(zip(names, pieces, strict=True))

    def fn(ops: Any, P: Sequence[Any]) -> list:
        out = []
        for x_ in ((1, 0), (1, 1)):
            for y_ in ((1, 0), (1, 1)):
                args = [x_, y_, (2, 1), (2, 1)]
                out.append(ops.bl(P_["T1"], args) - ops.bl(P_["T2"], args))
        args = [(1, 1), (1, 1), (2, 2), (2, 2)]
        out.append(ops.bl(P_["T1"], args) - ops.bl(P_["T3"], args))
        return out

    spec = (fn, 0)
    return [Case("S_4^2 on the type-1 triangles T1, T', T2, T'', T3", pieces, left,
                 spec_forms(spec), r, pairs, right_spec=spec)]


# ------------------------------------------------------------------------------------------------
CR_NOTE = ("C^r across K is encoded as in the text: D^beta p_n = D^beta q_n on K for |beta| <= r "
           "(x = sum mu_i v^(i) over K, coefficientwise in mu); p_n, q_n have independent symbolic "
           "B-coefficients on concrete rational simplices (m = 1: T1 = [0, 1], T2 = [1, 3]; m = 2, "
           "k = 1: T1 = <(1,0), (0,1), (0,0)>, T2 = <(1,0), (0,1), (2,1)>; m = 2, k = 0: "
           "T1 = <(0,0), (1,0), (0,1)>, T2 = <(0,0), (-2,-1), (-1,-2)>); 'for all w in R^m' by "
           "symbolic w, coefficientwise.  Both families cut out the same subspace (exact ranks).")



CLAIMS: list[Claim] = [
    # §6.2
    claim(label="dirderiv", title="Directional derivative: d/dt f(x + t(B - A))|_0 = (B - A) . grad f(x)",
          section=S62, printed="definition", where="§6.2", kind=Kind.DEFINITION,
          statement=sp.Symbol("dirderiv"),
          latex=r"(D_{B-A}f)(x)=\frac{d}{dt}f(x+t(B-A))|_{t=0}=(B-A)\cdot\nabla f(x)", symbols=dict(NAT),
          strategy=PerDegree(_x(_b_dirderiv), "general polynomials f, m = 1..3", lo=0,
                             hi=5), expect=FIXED,
          note="The printed equality of the two definitions, for polynomials."),
    claim(label="eq6.5", title="(6.5) Delta_ij a_alpha := E_i a_alpha - E_j a_alpha", section=S62,
          printed="(6.5)", where="§6.2", kind=Kind.DEFINITION, statement=sp.Symbol("eq6.5"),
          latex=r"\Delta_{ij}a_\alpha:=E_ia_\alpha-E_ja_\alpha", symbols=dict(NAT),
          strategy=Facts(_f_eq65, "the difference operator on symbolic nets", lo=0, hi=4), expect=FIXED,
          note="A definition: checked Delta_ij + Delta_jk = Delta_ik (so Delta_ii = 0, "
               "Delta_ji = -Delta_ij) on symbolic nets; the evaluator implements it."),
    claim(label="eq6.6/step", title="Proof of Lema 2: D_ij p_n = (d/d lambda_i - d/d lambda_j) p_n",
          section=S62, printed="Lema 2, proof", where="line 2", statement=sp.Symbol("eq6.6/step"),
          latex=r"(D_{ij}p_n)(x)=\left(\frac{\partial}{\partial\lambda_i}-\frac{\partial}{\partial"
                r"\lambda_j}\right)p_n(x)", symbols=dict(NAT),
          strategy=PerDegree(_x(_b_lemma2_step), "B-form with independent lambda, evaluated at lambda(x)",
                             lo=1,
                             hi=5), expect=FIXED,
          note="The printed line 1, 'x_k = sum_l lambda_l x_l^k, k = 1..m+1', is (6.1) with v for "
               "x and k <= m (a typo); it is eq6.1."),
    claim(label="eq6.6",
          title="Lema 2 (6.6): D_ij p_n = n sum_{|alpha|=n-1} Delta_ij c_alpha B_alpha(lambda)", section=S62,
          printed="Lema 2, (6.6)", where="§6.2", statement=sp.Symbol("eq6.6"),
          latex=r"(D_{ij}p_n)(x)=n\sum_{|\alpha|=n-1}\Delta_{ij}c_\alpha B_\alpha(\lambda)",
          symbols=dict(NAT),
          strategy=PerDegree(_x(_b_lemma2), "symbolic B-coefficients on concrete simplices, all i != j", lo=1,
                             hi=5, numeric_check=numeric_pairs(_n_lemma2)), expect=FIXED,
          note="m = 1 for n <= 5, m = 2 for n <= 4, m = 3 for n <= 3; B_alpha of degree n - 1 with "
               "the corrected normalization."),
    claim(label="eq6.6/m1-general",
          title="Lema 2 (6.6) for m = 1, all n: (d/d lambda_1 - d/d lambda_2) "
                "sum c_alpha B_alpha = n sum Delta_12 c_alpha B_alpha", section=S62, printed="Lema 2, (6.6)",
          where="m = 1, barycentric form", statement=sp.Symbol("eq6.6/m1-general"),
          latex=r"\left(\frac{\partial}{\partial\lambda_1}-\frac{\partial}{\partial\lambda_2}\right)"
                r"\sum_{|\alpha|=n}c_\alpha B_\alpha(\lambda)=n\sum_{|\alpha|=n-1}\Delta_{12}c_\alpha "
                r"B_\alpha(\lambda)", symbols={N: Natural(1)}, strategy=EQ66_M1, numeric=_n_66(1),
          expect=Verdict.PROVED_GENERAL, uses=(f"{KEY}:eq6.6/step",),
          note="The index shift of the printed proof, for all n >= 1 (sum algebra, independent "
               "lambda); with eq6.6/step (D_ij = d/d lambda_i - d/d lambda_j, checked for fixed n) this "
               "is (6.6).  The numeric check compares the blossom-based directional derivative with "
               "n sum Delta c B."),
    claim(label="eq6.6/m2-general", title="Lema 2 (6.6) for m = 2, all n, every pair i != j", section=S62,
          printed="Lema 2, (6.6)", where="m = 2, barycentric form", statement=sp.Symbol("eq6.6/m2-general"),
          latex=r"\left(\frac{\partial}{\partial\lambda_i}-\frac{\partial}{\partial\lambda_j}\right)"
                r"\sum_{|\alpha|=n}c_\alpha B_\alpha(\lambda)=n\sum_{|\alpha|=n-1}\Delta_{ij}c_\alpha "
                r"B_\alpha(\lambda)", symbols={N: Natural(1)},
          strategy=Argued(EQ66_M2, PerDegree(_x(_b_66_m2), "explicit sums for fixed n", lo=1, hi=6)),
          numeric=_n_66(2), expect=Verdict.PROVED_GENERAL, uses=(f"{KEY}:eq6.6/step",),
          note="Sums over c[i, j, n-i-j] with B_alpha = binom(n, i) binom(n-i, j) lambda^alpha, "
               "for (i, j) = (1, 2), (1, 3), (2, 3) (Delta_ji = -Delta_ij); all n >= 1."),
    claim(label="lemma3",
          title="Lema 3: D^gamma p_n(x) = n!/(n-|gamma|)! sum_{eta <= gamma} binom(gamma, eta) "
                "(-1)^|gamma-eta| B(p_n)(x^(n-|eta|), (x+e^1)^eta_1, ..)", section=S62, printed="Lema 3",
          where="§6.2", statement=sp.Symbol("lemma3"),
          latex=r"D^\gamma p_n(x)=\frac{n!}{(n-|\gamma|)!}\sum_{\eta\le\gamma}\binom{\gamma}{\eta}"
                r"(-1)^{|\gamma-\eta|}\mathcal{B}(p_n)(x,\dots,x,x+e^1,\dots,x+e^m,\dots)", symbols=dict(NAT),
          strategy=PerDegree(_x(_b_lemma3), "general p_n, symbolic x, every |gamma| <= n", lo=0, hi=4,
                             numeric_check=numeric_pairs(_n_lemma3)), expect=FIXED, uses=(f"{KEY}:thm20",),
          note="m = 1 for n <= 4, m = 2 for n <= 3, m = 3 for n <= 2."),
    claim(label="eq6.7",
          title="(6.7) standard simplex T; u = x + sum lambda_i e^i = lambda_0 x + sum "
                "lambda_i (x + e^i)", section=S62, printed="(6.7)", where="proof of Lema 3",
          statement=sp.Symbol("eq6.7"),
          latex=r"T:=\{\sum_{i=1}^m\lambda_ie^i:\lambda_i\ge0,\sum\lambda_i\le1\},\ u=\lambda_0x+\sum"
                r"\lambda_i(x+e^i)", symbols=dict(NAT),
          strategy=PerDegree(_x(_b_eq67), "symbolic x and lambda, m = 1..3", lo=0, hi=0), expect=FIXED,
          note="The identity does not depend on n (checked once)."),
    claim(label="lemma3/step1",
          title="Proof of Lema 3: p_n(u) = sum_{|alpha|=n} B(p_n)(x^alpha_1, "
                "(x+e^1)^alpha_2, ..) B_alpha(lambda) on x + T", section=S62, printed="Lema 3, proof",
          where="B-form on x + T", statement=sp.Symbol("lemma3/step1"),
          latex=r"p_n(u)=\sum_{|\alpha|=n}\mathcal{B}(p_n)(x,\dots,x+e^1,\dots)B_\alpha(\lambda)",
          symbols=dict(NAT),
          strategy=PerDegree(_x(_b_lemma3_step1), "general p_n, symbolic x and lambda", lo=0, hi=4),
          expect=FIXED),
    claim(label="lemma3/step2",
          title="Proof of Lema 3: D^gamma p_n(x) = n!/(n-|gamma|)! Delta_21^gamma_1 .. "
                "Delta_(m+1)1^gamma_m c_(n-|gamma|, 0, .., 0)", section=S62, printed="Lema 3, proof",
          where="line 1", statement=sp.Symbol("lemma3/step2"),
          latex=r"D^\gamma p_n(x)=\frac{n!}{(n-|\gamma|)!}\Delta_{21}^{\gamma_1}\cdots\Delta_{m+1,1}^"
                r"{\gamma_m}c_{(n-|\gamma|,0,\dots,0)}", symbols=dict(NAT),
          strategy=PerDegree(_x(_b_lemma3_step2), "symbolic B-coefficients on x + T with symbolic x", lo=0,
                             hi=4), expect=FIXED),
    claim(label="lemma3/step3",
          title="Proof of Lema 3: Delta_21^gamma_1 .. c = sum_{eta <= gamma} "
                "binom(gamma, eta) (-1)^|gamma-eta| c_(n-|eta|, eta)", section=S62, printed="Lema 3, proof",
          where="line 2", statement=sp.Symbol("lemma3/step3"),
          latex=r"\Delta_{21}^{\gamma_1}\cdots c_{(n-|\gamma|,0,..)}=\sum_{\eta\le\gamma}\binom{\gamma}"
                r"{\eta}(-1)^{|\gamma-\eta|}c_{(n-|\eta|,\eta_1,\dots,\eta_m)}", symbols=dict(NAT),
          strategy=PerDegree(_x(_b_lemma3_step3), "symbolic nets, m = 1..3", lo=0, hi=5), expect=FIXED),
    claim(label="eq6.8",
          title="(6.8): C^r across K iff B(p_n)(x^(n-|beta|), (x+e^i)^beta_i) = B(q_n)(...) "
                "for |beta| <= r, x in K", section=S62, printed="(6.8)", where="§6.2", kind=Kind.EQUIVALENCE,
          statement=sp.Symbol("eq6.8"),
          latex=r"\mathcal{B}(p_n)(x,\dots,x,x+e^1,\dots)=\mathcal{B}(q_n)(x,\dots,x,x+e^1,\dots),\ "
                r"|\beta|\le r,\ x\in K", symbols=dict(NAT),
          strategy=SameSubspace(_pair_cases(_CR, _E68), "iff", "m = 1, 2; n <= 3 (4 for m = 1); 0 <= r <= n"),
          expect=FIXED, uses=(f"{KEY}:lemma3",), note=CR_NOTE),
    claim(label="eq6.8/pbar",
          title="(6.8) iff B(p_n)(x^(n-r), w^1..w^r) = B(q_n)(x^(n-r), w^1..w^r) for all w, "
                "x in K (p-bar_r = q-bar_r)", section=S62, printed="after (6.8)", where="p-bar_r, q-bar_r",
          kind=Kind.EQUIVALENCE, statement=sp.Symbol("eq6.8/pbar"),
          latex=r"\mathcal{B}(p_n)(x,\dots,x,w^1,\dots,w^r)=\mathcal{B}(q_n)(x,\dots,x,w^1,\dots,w^r)",
          symbols=dict(NAT),
          strategy=SameSubspace(_pair_cases(_E68_forms, _PB), "iff",
                                "m = 1, 2; n <= 3 (4 for m = 1); r <= n"),
          expect=FIXED,
          note="The two polynomials p-bar_r, q-bar_r on x + T have the "
               "(6.8) values as B-coefficients (Lema 1), hence are equal; encoded as the equality of "
               "the subspaces cut out by (6.8) and by the identity in w."),
    claim(label="thm21",
          title="Izrek 21: F in C^r(T1 u T2) iff B(p_n)(v^(i_1..i_(n-r)), w^1..w^r) = "
                "B(q_n)(...) for all w, i_j in {1..k+1}", section=S62, printed="Izrek 21", where="§6.2",
          kind=Kind.EQUIVALENCE, statement=sp.Symbol("thm21"),
          latex=r"F\in C^r\iff\mathcal{B}(p_n)(v^{i_1},\dots,v^{i_{n-r}},w^1,\dots,w^r)=\mathcal{B}(q_n)"
                r"(v^{i_1},\dots,w^r)", symbols=dict(NAT),
          strategy=SameSubspace(_pair_cases(_CR, _T21), "iff", "m = 1, 2 (k = 0, 1); n <= 3 (4 for m = 1); "
                                "r <= n"), expect=FIXED, note=CR_NOTE),
    claim(label="thm21/k0",
          title="Izrek 21, k = 0: common vertex v^(1): C^r iff B(p_n)(v^(1) x (n-r), w) = "
                "B(q_n)(v^(1) x (n-r), w)", section=S62, printed="Izrek 21, k = 0", where="special case",
          kind=Kind.EQUIVALENCE, statement=sp.Symbol("thm21/k0"),
          latex=r"F\in C^r\iff\mathcal{B}(p_n)(v^{(1)},\dots,v^{(1)},w^1,\dots,w^r)=\mathcal{B}(q_n)"
                r"(v^{(1)},\dots,v^{(1)},w^1,\dots,w^r)", symbols=dict(NAT),
          strategy=SameSubspace(_pair_cases(_CR, _T21, geoms=K0), "iff", "m = 1, 2; n <= 3; r <= n"),
          expect=FIXED, note=CR_NOTE),
    claim(label="thm21/k=m-1",
          title="Izrek 21, k = m - 1: C^r iff B(p_n)(x^(n-r), w) = B(q_n)(x^(n-r), w) for "
                "all w, x in K", section=S62, printed="Izrek 21, k = m - 1", where="special case",
          kind=Kind.EQUIVALENCE, statement=sp.Symbol("thm21/k=m-1"),
          latex=r"F\in C^r\iff\mathcal{B}(p_n)(x,\dots,x,w^1,\dots,w^r)=\mathcal{B}(q_n)(x,\dots,x,w^1,"
                r"\dots,w^r),\ x\in K", symbols=dict(NAT),
          strategy=SameSubspace(_pair_cases(_CR, _PB, geoms=KM1), "iff", "m = 1, 2; n <= 3; r <= n"),
          expect=FIXED, note=CR_NOTE),
    claim(label="eq6.9/step1", title="B(q_n)(x^(n-1), u^(m+1)) = sum_i lambda^0_i B(q_n)(x^(n-1), v^(i))",
          section=S62, printed="before (6.9)", where="k = m - 1", statement=sp.Symbol("eq6.9/step1"),
          latex=r"\mathcal{B}(q_n)(x,\dots,x,u^{(m+1)})=\sum_i\lambda_i^0\mathcal{B}(q_n)(x,\dots,x,"
                r"v^{(i)})", symbols=dict(NAT),
          strategy=PerDegree(_x(_b_eq69_step1), "symbolic q_n on T2, symbolic x", lo=1, hi=4,
                             numeric_check=numeric_pairs(_n_eq69_step1)), expect=FIXED),
    claim(label="eq6.9/step2",
          title="B(q_n)(x^(n-r), u^r) = sum_{|alpha|=r} B(q_n)(x^(n-r), v^alpha) "
                "B_alpha(lambda^0)", section=S62, printed="before (6.9)",
          where="'Podobno lahko zapisemo', first equality", statement=sp.Symbol("eq6.9/step2"),
          latex=r"\mathcal{B}(q_n)(x,\dots,x,u,\dots,u)=\sum_{|\alpha|=r}\mathcal{B}(q_n)(x,\dots,x,"
                r"v^{(1)},\dots)B_\alpha(\lambda^0)", symbols=dict(NAT),
          strategy=PerDegree(_x(_b_eq69_step2), "symbolic q_n on T2, symbolic x, 0 <= r <= n", lo=0, hi=4,
                             numeric_check=numeric_pairs(_n_eq69_step2)), expect=FIXED,
          note="B_alpha of degree r with the corrected normalization r!/alpha!."),
    claim(label="eq6.9/step3",
          title="Under C^r: B(q_n)(x^(n-r), u^r) = sum_{|alpha|=r} B(p_n)(x^(n-r), "
                "v^alpha) B_alpha(lambda^0), x in K", section=S62, printed="before (6.9)",
          where="second equality", kind=Kind.EQUIVALENCE, statement=sp.Symbol("eq6.9/step3"),
          latex=r"\mathcal{B}(q_n)(x,..,x,u,..,u)=\sum_{|\alpha|=r}\mathcal{B}(p_n)(x,..,x,v^{(1)},..)"
                r"B_\alpha(\lambda^0)", symbols=dict(NAT),
          strategy=SameSubspace(_pair_cases(_CR, _E69_x, geoms=KM1), "only-if", "m = 1, 2; n <= 3; r <= n"),
          expect=FIXED, note=CR_NOTE),
    claim(label="eq6.9",
          title="(6.9): under C^r, B(q_n)(v^(i_1..i_(n-r)), u^r) = sum_{|alpha|=r} "
                "B(p_n)(v^(i..), v^alpha) B_alpha(lambda^0)", section=S62, printed="(6.9)", where="k = m - 1",
          kind=Kind.EQUIVALENCE, statement=sp.Symbol("eq6.9"),
          latex=r"\mathcal{B}(q_n)(v^{(i_1)},\dots,v^{(i_{n-r})},u^{(m+1)},\dots)=\sum_{|\alpha|=r}"
                r"\mathcal{B}(p_n)(v^{(i_1)},\dots,v^{(1)},\dots)B_\alpha(\lambda^0)", symbols=dict(NAT),
          strategy=SameSubspace(_pair_cases(_CR, _E69, geoms=KM1), "only-if", "m = 1, 2; n <= 3; r <= n"),
          expect=FIXED,
          note=CR_NOTE + "  As derived: C^r implies (6.9) (for one r it "
               "is not sufficient; see eq6.9/iff)."),
    claim(label="eq6.9/iff", title="(6.9) for every order rho = 0..r iff C^r (the generalization of (5.23))",
          section=S62, printed="(6.9)", where="remark after (6.9)", kind=Kind.EQUIVALENCE,
          statement=sp.Symbol("eq6.9/iff"), latex=r"F\in C^r\iff(6.9)\text{ for }\rho=0,\dots,r",
          symbols=dict(NAT),
          strategy=SameSubspace(_pair_cases(_CR, _E69_all, geoms=KM1), "iff", "m = 1, 2; n <= 3; r <= n"),
          expect=FIXED, note=CR_NOTE),
    claim(label="thm22",
          title="Izrek 22: K = T1 cap T2 a k-simplex: C^r iff the blossom conditions with "
                "u^(j) = sum lambda^j_i v^(i)", section=S62, printed="Izrek 22", where="§6.2",
          kind=Kind.EQUIVALENCE, statement=sp.Symbol("thm22"),
          latex=r"\mathcal{B}(q_n)(v^{(i)},v^{(1)}{}^{\gamma_1},..,u^{(k+2)}{}^{\gamma_{k+2}},..)=\sum"
                r"\prod_jB_{\alpha(j)}(\lambda^j)\mathcal{B}(p_n)(v^{(i)},..)", symbols=dict(NAT),
          strategy=SameSubspace(_pair_cases(_CR, _T22), "iff", "m = 1, 2 (k = 0, 1); n <= 3 (4 for m = 1); "
                                "r <= n"), expect=FIXED,
          note=CR_NOTE + "  The printed statement is garbled; read as: for |gamma| = r (the only "
               "count giving n arguments), left arguments v^(i_1..i_(n-r)), v^(1..k+1) with "
               "multiplicities gamma_1..gamma_(k+1) and u^(k+2..m+1) with gamma_(k+2..m+1); on the right "
               "the multiplicity of v^(q) is gamma_q (q <= k+1, dropped in print) plus "
               "sum_j alpha^j_q, with |alpha(j)| = gamma_j."),
    claim(label="thm23/rings",
          title="The rings L_k(T_0): every T_k in L_k is reached by a chain "
                "T_i in L_i, T_i cap T_(i+1) != 0", section=S62, printed="rings L_k", where="before Izrek 23",
          kind=Kind.DEFINITION, statement=sp.Symbol("thm23/rings"),
          latex=r"L_k(T_0):=\{T:T\cap T'\neq\emptyset,\ T'\in L_{k-1}(T_0)\}\setminus L_{k-1}(T_0)",
          symbols=dict(NAT), strategy=Facts(_f_rings, "type-1 triangulation of [0,3]^2", lo=1, hi=3),
          expect=FIXED,
          note="Read with T cap T' (the printed 'T cap T_0' leaves T' unused).  As printed, "
               "L_k removes only L_(k-1), so T_0 is in L_2(T_0); the rings condition is then trivial "
               "for it and the chain property still holds (checked)."),
    claim(label="thm23",
          title="Izrek 23: s in S_n^r iff B_T and B_(T_k) satisfy the smoothness conditions on "
                "every ring k <= r_0 = floor(n/(n-r))", section=S62, printed="Izrek 23", where="§6.2",
          kind=Kind.EQUIVALENCE, statement=sp.Symbol("thm23"),
          latex=r"\mathcal{B}_T(v^{1,1},..,v^{k,n-r},x^1,..,x^{n-k(n-r)})=\mathcal{B}_{T_k}(v^{1,1},..,"
                r"x^{n-k(n-r)})", symbols=dict(NAT),
          strategy=SameSubspace(_thm23_cases, "iff", "m = 1 (4 intervals) and m = 2 (4 triangles of a "
                                "type-1 triangulation); n <= 3, 0 <= r < n", numeric_samples=2), expect=FIXED,
          note="S_n^r is encoded as C^r (derivatives up to r) across the common face of every pair "
               "of pieces that meet; the rings conditions for every T, k <= r_0, T_k in L_k(T), every "
               "chain and every choice of vertices v^(i,.) in T_(i-1) cap T_i, x's symbolic."),
    claim(label="ex/m1-spline",
          title="Example m = 1: s in S_n^(n-1) iff B_i(v^(i+1..i+k), w) = "
                "B_(i+k)(v^(i+1..i+k), w), 1 <= k <= n", section=S62, printed="Primer",
          where="m = 1 after Izrek 23", kind=Kind.EQUIVALENCE, statement=sp.Symbol("ex/m1-spline"),
          latex=r"\mathcal{B}_i(v^{(i+1)},\dots,v^{(i+k)},w_1,\dots,w_{n-k})=\mathcal{B}_{i+k}(v^{(i+1)},"
                r"\dots,v^{(i+k)},w_1,\dots,w_{n-k})", symbols=dict(NAT),
          strategy=SameSubspace(_m1_spline_cases, "iff", "knots 0, 1, 3, 4, 6; n <= 3"), expect=FIXED,
          note="The text states the 'only if'; the 'if' holds too (k = 1 is Izrek 21), so the iff "
               "is checked."),
    claim(label="ex/type1-S42",
          title="Example m = 2, S_4^2 on a type-1 triangulation: B_T1(x,y,u,v) = "
                "B_T2(x,y,u,v), B_T1(y,y,v,v) = B_T3(y,y,v,v)", section=S62, printed="Primer",
          where="Slika 6.1 (missing)", kind=Kind.EQUIVALENCE, statement=sp.Symbol("ex/type1-S42"),
          latex=r"\mathcal{B}_{T_1}(x,y,u,v)=\mathcal{B}_{T_2}(x,y,u,v),\ \mathcal{B}_{T_1}(y,y,v,v)="
                r"\mathcal{B}_{T_3}(y,y,v,v)", symbols=dict(NAT),
          strategy=SameSubspace(_type1_cases, "only-if", "n = 4, r = 2 on five triangles", numeric_samples=1),
          expect=FIXED,
          note="Slika 6.1 is missing from the source.  Read: type-1 (three-direction) "
               "triangulation of the integer grid, squares cut by the (1,1) diagonal; T1 = <(0,0), "
               "(1,0), (1,1)>, T' = <(1,0), (2,1), (1,1)> shares the edge {x, y} = {(1,0), (1,1)} with "
               "T1, T2 = <(2,1), (3,1), (3,2)> shares only u = v = (2,1) with T'; T'' = <(1,1), (2,2), "
               "(1,2)> shares only y = (1,1) with T1, T3 = <(2,2), (3,2), (3,3)> only v = (2,2) with "
               "T''.  T1 meets neither T2 nor T3 (both in L_2(T1), r_0 = 2, n - 2(n - r) = 0 free "
               "arguments).  C^2 is imposed on every pair of the five triangles that meet (each is "
               "implied by s in S_4^2 on the whole triangulation); the conditions lie in its row space."),
]


# claims whose argument the kernel cannot check yet: the verdict the kernel gives (an
# earlier prover's proof stays in the record as untrusted evidence)
CLAIMS = awaiting_kernel(CLAIMS, {
    "eq6.5": (Verdict.UNKNOWN,
        "one fact counts the numeric evaluator's entries, which is not a comparison the kernel "
        "re-decides."),
    "thm23/rings": (Verdict.UNKNOWN,
        "the rings of a triangulation are counted by an enumeration outside the kernel."),
})
