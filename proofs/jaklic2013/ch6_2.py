"""jaklic2013 §6.2: directional derivatives, Lemma 2, Lemma 3, (6.5)-(6.7)."""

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
    Facts,
    coords,
    dpow,
    general_poly,
    multi_indices,
    net,
    sbary,
    sbern,
    sbform,
    spoly,
    taylor_blossom,
)
from casteljau.symbolic.functions import binom
from casteljau.symbolic.linear import LinearDomain
from casteljau.symbolic.sums import differentiate

from .ch6_1 import _le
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
        along = sp.diff(
            f.subs({x: x + tt * y for x, y in zip(X, Y, strict=True)}, simultaneous=True), tt
        ).subs(tt, 0)
        out.append((along, sum((y * sp.diff(f, x) for x, y in zip(X, Y, strict=True)), sp.S.Zero)))
    return out


def _f_eq65(n: int) -> list:
    out = []
    for m in (1, 2, 3):
        c = net("c", n + 1, m + 1)

        def E(a: tuple, q: int) -> tuple:
            return a[:q] + (a[q] + 1,) + a[q + 1 :]

        ok = all(
            sp.expand((c[E(a, i_)] - c[E(a, j_)]) + (c[E(a, j_)] - c[E(a, k_)]) - (c[E(a, i_)] - c[E(a, k_)]))
            == 0
            for a in multi_indices(n, m + 1)
            for i_ in range(m + 1)
            for j_ in range(m + 1)
            for k_ in range(m + 1)
        )
        num = nsx.difference({a: 0 for a in c}, 0, m)
        out.append(
            (
                f"m={m}: Delta_ij + Delta_jk = Delta_ik, Delta_ij = -Delta_ji (E_i shifts the "
                f"i-th index); the evaluator's Delta has the {len(num)} entries |alpha| = n-1",
                ok and len(num) == len(multi_indices(n, m + 1)),
                {},
            )
        )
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
                    return a[:q] + (a[q] + 1,) + a[q + 1 :]

                rhs = n * sum(
                    ((c[E(a, i_)] - c[E(a, j_)]) * sbern(a, lam) for a in multi_indices(n - 1, m + 1)),
                    sp.S.Zero,
                )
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
                    lhs = sum(((V[i_][q] - V[j_][q]) * sp.diff(p, X[q]) for q in range(m)), sp.S.Zero)
                    out.append((lhs, (sp.diff(P, L[i_]) - sp.diff(P, L[j_])).subs(at, simultaneous=True)))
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
                            rhs += (
                                nsx.binom_multi(g, eta)
                                * (-1) ** (d - dd)
                                * taylor_blossom(p, X, _lemma3_args(X, n, eta))
                            )
                out.append((dpow(p, X, g), sp.Integer(factorial(n) // factorial(n - d)) * rhs))
    return out


def _n_lemma3(rng: random.Random) -> list:
    m, n = rng.randint(1, 3), rng.randint(0, 4)
    V = [_rand_pt(rng, m) for _ in range(m + 1)]
    c = _rand_net(rng, n, m + 1)
    x = _rand_pt(rng, m)
    d = rng.randint(0, n)
    g = multi_indices(d, m)[rng.randrange(len(multi_indices(d, m)))]
    rhs = mpmath.fsum(
        nsx.binom_multi(g, eta) * (-1) ** (d - dd) * nsx.blossom(c, V, _lemma3_args(x, n, eta))
        for dd in range(d + 1)
        for eta in multi_indices(dd, m)
        if _le(eta, g)
    )
    return [(nsx.partial_derivative(c, V, x, g), factorial(n) // factorial(n - d) * rhs)]


def _b_eq67(n: int) -> list:
    out = []
    for m in (1, 2, 3):
        X = coords("x", m)
        lam = sp.symbols(f"l1:{m + 1}", real=True)
        lam0 = 1 - sum(lam)
        u1 = [X[c_] + sum(lam[q] * _unit(m, q)[c_] for q in range(m)) for c_ in range(m)]
        u2 = [lam0 * X[c_] + sum(lam[q] * _plus(X, _unit(m, q))[c_] for q in range(m)) for c_ in range(m)]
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
        rhs = sum(
            (
                taylor_blossom(p, X, [verts[q] for q in range(m + 1) for _ in range(al[q])]) * sbern(al, lamv)
                for al in multi_indices(n, m + 1)
            ),
            sp.S.Zero,
        )
        out.append((p.subs(dict(zip(X, U, strict=True)), simultaneous=True), rhs))
    return out


def _delta_pow(c: dict, n: int, m: int, g: tuple) -> sp.Expr:
    """``Delta_21^g1 ... Delta_(m+1),1^gm c_(n-|g|, 0, .., 0)`` by repeated shifts."""
    expr = {(n - sum(g),) + (0,) * m: sp.S.One}  # formal combination of indices
    for q in range(m):
        for _ in range(g[q]):
            new: dict = {}
            for a, w in expr.items():
                up = a[: q + 1] + (a[q + 1] + 1,) + a[q + 2 :]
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
                rhs = sum(
                    (
                        nsx.binom_multi(g, eta) * (-1) ** (d - dd) * c[(n - dd, *eta)]
                        for dd in range(d + 1)
                        for eta in multi_indices(dd, m)
                        if _le(eta, g)
                    ),
                    sp.S.Zero,
                )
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
EQ66_M1 = SumIdentity(
    differentiate(P1, L1) - differentiate(P1, L2),
    N * sp.Sum((_c[_i + 1] - _c[_i]) * binom(N - 1, _i) * L1**_i * L2 ** (N - 1 - _i), (_i, 0, N - 1)),
    HOM2,
    nonzero=HOM2,
    param_domain=NPOS,
)
P2 = _S2(_c[_i, _j, N - _i - _j] * _TB(N, _i, _j), N)
_SHIFT = {0: (_i + 1, _j, _k1), 1: (_i, _j + 1, _k1), 2: (_i, _j, _k1 + 1)}
EQ66_M2 = AllOf(
    tuple(
        SumIdentity(
            differentiate(P2, HOM3[a]) - differentiate(P2, HOM3[c_]),
            N * _S2((_c[_SHIFT[a]] - _c[_SHIFT[c_]]) * _TB(N - 1, _i, _j), N - 1),
            HOM3,
            nonzero=HOM3,
            param_domain=NPOS,
        )
        for a, c_ in ((0, 1), (0, 2), (1, 2))
    )
)


def _b_66_m2(n: int) -> list:
    """Fixed n: the same identity with explicit sums (for the exact check)."""
    c = net("c", n, 3)
    P = sbform(c, HOM3)
    out = []
    for a, c_ in ((0, 1), (0, 2), (1, 2)):

        def E(al: tuple, q: int) -> tuple:
            return al[:q] + (al[q] + 1,) + al[q + 1 :]

        rhs = n * sum(
            ((c[E(al, a)] - c[E(al, c_)]) * sbern(al, HOM3) for al in multi_indices(n - 1, 3)), sp.S.Zero
        )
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
        return (nsx.directional_derivative(c, V, x, [y]), nsx.derivative_ij(c, i_, j_, nsx.barycentric(x, V)))

    return num


CLAIMS: list[Claim] = [
    # §6.2
    claim(
        label="dirderiv",
        title="Directional derivative: d/dt f(x + t(B - A))|_0 = (B - A) . grad f(x)",
        section=S62,
        printed="definition",
        where="§6.2",
        kind=Kind.DEFINITION,
        statement=sp.Symbol("dirderiv"),
        latex=r"(D_{B-A}f)(x)=\frac{d}{dt}f(x+t(B-A))|_{t=0}=(B-A)\cdot\nabla f(x)",
        symbols=dict(NAT),
        strategy=PerDegree(_x(_b_dirderiv), "general polynomials f, m = 1..3", lo=0, hi=5),
        numeric=None,
        expect=FIXED,
        note="The printed equality of the two definitions, for polynomials.",
    ),
    claim(
        label="eq6.5",
        title="(6.5) Delta_ij a_alpha := E_i a_alpha - E_j a_alpha",
        section=S62,
        printed="(6.5)",
        where="§6.2",
        kind=Kind.DEFINITION,
        statement=sp.Symbol("eq6.5"),
        latex=r"\Delta_{ij}a_\alpha:=E_ia_\alpha-E_ja_\alpha",
        symbols=dict(NAT),
        strategy=Facts(_f_eq65, "the difference operator on symbolic nets", lo=0, hi=4),
        numeric=None,
        expect=FIXED,
        note="A definition: checked Delta_ij + Delta_jk = Delta_ik (so Delta_ii = 0, "
        "Delta_ji = -Delta_ij) on symbolic nets; the evaluator implements it.",
    ),
    claim(
        label="eq6.6/step",
        title="Proof of Lema 2: D_ij p_n = (d/d lambda_i - d/d lambda_j) p_n",
        section=S62,
        printed="Lema 2, proof",
        where="line 2",
        kind=Kind.IDENTITY,
        statement=sp.Symbol("eq6.6/step"),
        latex=r"(D_{ij}p_n)(x)=\left(\frac{\partial}{\partial\lambda_i}-\frac{\partial}{\partial"
        r"\lambda_j}\right)p_n(x)",
        symbols=dict(NAT),
        strategy=PerDegree(
            _x(_b_lemma2_step), "B-form with independent lambda, evaluated at lambda(x)", lo=1, hi=5
        ),
        numeric=None,
        expect=FIXED,
        note="The printed line 1, 'x_k = sum_l lambda_l x_l^k, k = 1..m+1', is (6.1) with v for "
        "x and k <= m (a typo); it is eq6.1.",
    ),
    claim(
        label="eq6.6",
        title="Lema 2 (6.6): D_ij p_n = n sum_{|alpha|=n-1} Delta_ij c_alpha B_alpha(lambda)",
        section=S62,
        printed="Lema 2, (6.6)",
        where="§6.2",
        kind=Kind.IDENTITY,
        statement=sp.Symbol("eq6.6"),
        latex=r"(D_{ij}p_n)(x)=n\sum_{|\alpha|=n-1}\Delta_{ij}c_\alpha B_\alpha(\lambda)",
        symbols=dict(NAT),
        strategy=PerDegree(
            _x(_b_lemma2),
            "symbolic B-coefficients on concrete simplices, all i != j",
            lo=1,
            hi=5,
            numeric_check=numeric_pairs(_n_lemma2),
        ),
        numeric=None,
        expect=FIXED,
        note="m = 1 for n <= 5, m = 2 for n <= 4, m = 3 for n <= 3; B_alpha of degree n - 1 with "
        "the corrected normalization.",
    ),
    claim(
        label="eq6.6/m1-general",
        title="Lema 2 (6.6) for m = 1, all n: (d/d lambda_1 - d/d lambda_2) "
        "sum c_alpha B_alpha = n sum Delta_12 c_alpha B_alpha",
        section=S62,
        printed="Lema 2, (6.6)",
        where="m = 1, barycentric form",
        kind=Kind.IDENTITY,
        statement=sp.Symbol("eq6.6/m1-general"),
        latex=r"\left(\frac{\partial}{\partial\lambda_1}-\frac{\partial}{\partial\lambda_2}\right)"
        r"\sum_{|\alpha|=n}c_\alpha B_\alpha(\lambda)=n\sum_{|\alpha|=n-1}\Delta_{12}c_\alpha "
        r"B_\alpha(\lambda)",
        symbols={N: Natural(1)},
        strategy=EQ66_M1,
        numeric=_n_66(1),
        expect=Verdict.PROVED_GENERAL,
        uses=(f"{KEY}:eq6.6/step",),
        note="The index shift of the printed proof, for all n >= 1 (sum algebra, independent "
        "lambda); with eq6.6/step (D_ij = d/d lambda_i - d/d lambda_j, checked for fixed n) this "
        "is (6.6).  The numeric check compares the blossom-based directional derivative with "
        "n sum Delta c B.",
    ),
    claim(
        label="eq6.6/m2-general",
        title="Lema 2 (6.6) for m = 2, all n, every pair i != j",
        section=S62,
        printed="Lema 2, (6.6)",
        where="m = 2, barycentric form",
        kind=Kind.IDENTITY,
        statement=sp.Symbol("eq6.6/m2-general"),
        latex=r"\left(\frac{\partial}{\partial\lambda_i}-\frac{\partial}{\partial\lambda_j}\right)"
        r"\sum_{|\alpha|=n}c_\alpha B_\alpha(\lambda)=n\sum_{|\alpha|=n-1}\Delta_{ij}c_\alpha "
        r"B_\alpha(\lambda)",
        symbols={N: Natural(1)},
        strategy=Argued(EQ66_M2, PerDegree(_x(_b_66_m2), "explicit sums for fixed n", lo=1, hi=6)),
        numeric=_n_66(2),
        expect=Verdict.PROVED_GENERAL,
        uses=(f"{KEY}:eq6.6/step",),
        note="Sums over c[i, j, n-i-j] with B_alpha = binom(n, i) binom(n-i, j) lambda^alpha, "
        "for (i, j) = (1, 2), (1, 3), (2, 3) (Delta_ji = -Delta_ij); all n >= 1.",
    ),
    claim(
        label="lemma3",
        title="Lema 3: D^gamma p_n(x) = n!/(n-|gamma|)! sum_{eta <= gamma} binom(gamma, eta) "
        "(-1)^|gamma-eta| B(p_n)(x^(n-|eta|), (x+e^1)^eta_1, ..)",
        section=S62,
        printed="Lema 3",
        where="§6.2",
        kind=Kind.IDENTITY,
        statement=sp.Symbol("lemma3"),
        latex=r"D^\gamma p_n(x)=\frac{n!}{(n-|\gamma|)!}\sum_{\eta\le\gamma}\binom{\gamma}{\eta}"
        r"(-1)^{|\gamma-\eta|}\mathcal{B}(p_n)(x,\dots,x,x+e^1,\dots,x+e^m,\dots)",
        symbols=dict(NAT),
        strategy=PerDegree(
            _x(_b_lemma3),
            "general p_n, symbolic x, every |gamma| <= n",
            lo=0,
            hi=4,
            numeric_check=numeric_pairs(_n_lemma3),
        ),
        numeric=None,
        expect=FIXED,
        uses=(f"{KEY}:thm20",),
        note="m = 1 for n <= 4, m = 2 for n <= 3, m = 3 for n <= 2.",
    ),
    claim(
        label="eq6.7",
        title="(6.7) standard simplex T; u = x + sum lambda_i e^i = lambda_0 x + sum lambda_i (x + e^i)",
        section=S62,
        printed="(6.7)",
        where="proof of Lema 3",
        kind=Kind.IDENTITY,
        statement=sp.Symbol("eq6.7"),
        latex=r"T:=\{\sum_{i=1}^m\lambda_ie^i:\lambda_i\ge0,\sum\lambda_i\le1\},\ u=\lambda_0x+\sum"
        r"\lambda_i(x+e^i)",
        symbols=dict(NAT),
        strategy=PerDegree(_x(_b_eq67), "symbolic x and lambda, m = 1..3", lo=0, hi=0),
        numeric=None,
        expect=FIXED,
        note="The identity does not depend on n (checked once).",
    ),
    claim(
        label="lemma3/step1",
        title="Proof of Lema 3: p_n(u) = sum_{|alpha|=n} B(p_n)(x^alpha_1, "
        "(x+e^1)^alpha_2, ..) B_alpha(lambda) on x + T",
        section=S62,
        printed="Lema 3, proof",
        where="B-form on x + T",
        kind=Kind.IDENTITY,
        statement=sp.Symbol("lemma3/step1"),
        latex=r"p_n(u)=\sum_{|\alpha|=n}\mathcal{B}(p_n)(x,\dots,x+e^1,\dots)B_\alpha(\lambda)",
        symbols=dict(NAT),
        strategy=PerDegree(_x(_b_lemma3_step1), "general p_n, symbolic x and lambda", lo=0, hi=4),
        numeric=None,
        expect=FIXED,
    ),
    claim(
        label="lemma3/step2",
        title="Proof of Lema 3: D^gamma p_n(x) = n!/(n-|gamma|)! Delta_21^gamma_1 .. "
        "Delta_(m+1)1^gamma_m c_(n-|gamma|, 0, .., 0)",
        section=S62,
        printed="Lema 3, proof",
        where="line 1",
        kind=Kind.IDENTITY,
        statement=sp.Symbol("lemma3/step2"),
        latex=r"D^\gamma p_n(x)=\frac{n!}{(n-|\gamma|)!}\Delta_{21}^{\gamma_1}\cdots\Delta_{m+1,1}^"
        r"{\gamma_m}c_{(n-|\gamma|,0,\dots,0)}",
        symbols=dict(NAT),
        strategy=PerDegree(
            _x(_b_lemma3_step2), "symbolic B-coefficients on x + T with symbolic x", lo=0, hi=4
        ),
        numeric=None,
        expect=FIXED,
    ),
    claim(
        label="lemma3/step3",
        title="Proof of Lema 3: Delta_21^gamma_1 .. c = sum_{eta <= gamma} "
        "binom(gamma, eta) (-1)^|gamma-eta| c_(n-|eta|, eta)",
        section=S62,
        printed="Lema 3, proof",
        where="line 2",
        kind=Kind.IDENTITY,
        statement=sp.Symbol("lemma3/step3"),
        latex=r"\Delta_{21}^{\gamma_1}\cdots c_{(n-|\gamma|,0,..)}=\sum_{\eta\le\gamma}\binom{\gamma}"
        r"{\eta}(-1)^{|\gamma-\eta|}c_{(n-|\eta|,\eta_1,\dots,\eta_m)}",
        symbols=dict(NAT),
        strategy=PerDegree(_x(_b_lemma3_step3), "symbolic nets, m = 1..3", lo=0, hi=5),
        numeric=None,
        expect=FIXED,
    ),
]


# claims whose argument the kernel cannot check yet: the verdict the kernel gives (an
# earlier prover's proof stays in the record as untrusted evidence)
CLAIMS = awaiting_kernel(
    CLAIMS,
    {
        "eq6.5": (
            Verdict.UNKNOWN,
            "one fact counts the numeric evaluator's entries, which is not a comparison the kernel "
            "re-decides.",
        ),
    },
)
