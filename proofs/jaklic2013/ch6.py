r"""jaklic2013 Poglavje 6: blossoms of polynomials in R^m and smoothness in blossom form
((6.1)-(6.9), Izrek 20-23, Lema 1-3).

Claims, in the order of the text:

§6 ``def/affine``, ``def/multiaffine``, ``def/symmetric``, ``ex/p2-blossom``, ``quadform``;
§6.1 ``multiindex``, ``simplex/volume``, ``eq6.1`` (barycentric coordinates as volume ratios),
``bform/bernstein`` (AS PRINTED ``n/alpha!``: refuted), ``bform/bernstein-corrected``,
``bform/basis``, ``lemma1``, ``lemma1/step2``, ``lemma1/step3``, ``lemma1/final``,
``thm20/m1-sigma``, ``thm20/m1-taylor``, ``thm20/m1-blossom``, ``eq6.2``, ``eq6.3``, ``eq6.4``,
``thm20``, ``sigma/diagonal``, ``sigma/homogeneous``, ``sigma/split`` (AS PRINTED with
``beta < alpha``: refuted), ``sigma/split-corrected``, ``alg/modified-casteljau``,
``alg/standard``;
§6.2 ``dirderiv``, ``eq6.5``, ``eq6.6/step``, ``eq6.6`` (Lema 2), ``eq6.6/m1-general``,
``eq6.6/m2-general``, ``lemma3``, ``eq6.7``,
``lemma3/step1``, ``lemma3/step2``, ``lemma3/step3``, ``eq6.8``, ``eq6.8/pbar``, ``thm21``,
``thm21/k0``, ``thm21/k=m-1``, ``eq6.9/step1``, ``eq6.9/step2``, ``eq6.9/step3``, ``eq6.9``,
``eq6.9/iff``, ``thm22``, ``thm23/rings``, ``thm23``, ``ex/m1-spline``, ``ex/type1-S42``.

Everything here is for fixed dimensions m and degrees n (PROVED_FIXED at most): polynomials are
built with independent symbolic coefficients (power form or B-form on concrete rational
simplices) and every identity is decided by exact expansion over Q; the "iff" statements
(Izrek 21-23, (6.8), (6.9)) are equalities of linear subspaces of the coefficients of the pieces
(:class:`~casteljau.strategies.simplex.SameSubspace`: ranks of exact rational matrices).
Numeric cross-checks use
:mod:`casteljau.numeric.simplex` (mpmath).
"""

from __future__ import annotations

import random
from collections.abc import Sequence
from fractions import Fraction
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
    affine_degree,
    binom_n,
    common_vertices,
    coords,
    diagonal,
    diagonal_injective,
    dpow,
    forms,
    general_poly,
    is_affine,
    is_multiaffine,
    is_symmetric,
    monomial_blossom,
    multi_indices,
    multisets,
    net,
    same,
    sbary,
    sbern,
    sbform,
    sblossom_at,
    sigma,
    spoly,
    svolume,
    taylor_blossom,
    taylor_coeffs,
)
from casteljau.symbolic.functions import binom
from casteljau.symbolic.linear import LinearDomain
from casteljau.symbolic.sums import differentiate

from .common import KEY, src

__all__ = ["CLAIMS"]

S6, S61, S62 = "6", "6.1", "6.2"
NAT = {sp.Symbol("n", integer=True): Natural(0)}
FIXED = Verdict.PROVED_FIXED
#: concrete rational m-simplices (vertices v^(1), ..., v^(m+1)) for fixed-degree identities
SIMPLEX = {1: ((-1,), (2,)), 2: ((0, 0), (3, 1), (1, 2)), 3: ((0, 0, 0), (2, 0, 1), (1, 3, 0),
                                                             (0, 1, 2))}
#: degree caps per dimension so that a default run stays fast
CAP = {1: 5, 2: 4, 3: 3}


def claim(label: str, title: str, section: str, printed: str, where: str, strategy: Any,
          latex: str, expect: Verdict = FIXED, kind: Kind = Kind.IDENTITY,
          symbols: dict | None = None, **kw: Any) -> Claim:
    return Claim(id=f"{KEY}:{label}", title=title, source=src(section, printed, where), kind=kind,
                 statement=sp.Symbol(label), symbols=dict(NAT) if symbols is None else symbols,
                 strategy=strategy, latex=latex, expect=expect, **kw)


def _x(build: Any) -> Any:
    """Both sides expanded first (all sides here are polynomials over Q; PerDegree then cancels
    their difference, which is immediate on expanded forms)."""
    def run(n: int) -> list:
        return [(sp.expand(a), sp.expand(c)) for a, c in build(n)]
    run.__name__ = getattr(build, "__name__", "build")
    return run


def _ms(n: int) -> list[int]:
    return [m for m in (1, 2, 3) if n <= CAP[m]]


def _args(n: int, m: int, name: str = "y") -> list[tuple[sp.Symbol, ...]]:
    return [coords(f"{name}{k + 1}_", m) for k in range(n)]


def _rand_pt(rng: random.Random, m: int) -> tuple[Fraction, ...]:
    return tuple(nm.random_rational(rng, -2, 2) for _ in range(m))


def _rand_power(rng: random.Random, m: int, n: int) -> dict[tuple[int, ...], Fraction]:
    return {g: nm.random_rational(rng, -3, 3) for d in range(n + 1) for g in multi_indices(d, m)}


def _rand_net(rng: random.Random, n: int, k: int) -> dict[tuple[int, ...], Fraction]:
    return {a: nm.random_rational(rng, -3, 3) for a in multi_indices(n, k)}


def _power_eval(a: dict, x: Sequence[Any]) -> mpmath.mpf:
    return mpmath.fsum(nm.to_mpf(c) * mpmath.fprod([nm.to_mpf(xi) ** e for xi, e in zip(x, g,
                                                                                        strict=True)])
                       for g, c in a.items())


# ------------------------------------------------------------------------------------------------
# §6: definitions, the example, the quadratic-form analogy
# ------------------------------------------------------------------------------------------------
def _f_affine(m: int) -> list:
    X = coords("x", m)
    a = sp.symbols(f"a0:{m + 1}")
    aff = a[0] + sum(a[q + 1] * X[q] for q in range(m))
    out = [("a_0 + a.x is affine (printed definition)", is_affine(aff, X), {}),
           ("x_1^2 is not affine", not is_affine(X[0] ** 2, X), {}),
           ("definition <=> total degree <= 1 on these", is_affine(aff, X) == affine_degree(aff, X)
            and is_affine(X[0] ** 2, X) == affine_degree(X[0] ** 2, X), {})]
    if m >= 2:
        out.append(("x_1 x_2 is not affine", not is_affine(X[0] * X[1], X), {}))
    return out


def _p2() -> tuple[sp.Expr, sp.Expr, list, tuple]:
    x, y, u1, v1, u2, v2 = sp.symbols("x y u1 v1 u2 v2", real=True)
    a = sp.symbols("a0:6")
    p2 = a[0] + a[1] * x + a[2] * y + a[3] * x**2 + a[4] * x * y + a[5] * y**2
    printed = (a[0] + a[1] * (u1 + u2) / 2 + a[2] * (v1 + v2) / 2 + a[3] * u1 * u2
               + a[4] * (u1 * v2 + u2 * v1) / 2 + a[5] * v1 * v2)
    return p2, printed, [(u1, v1), (u2, v2)], (x, y)


def _f_multiaffine(m: int) -> list:
    p2, printed, args, _ = _p2()
    (u1, v1), (u2, v2) = args
    return [("B(p2) as printed is 2-affine (printed definition in each argument)",
             is_multiaffine(printed, args, literal=True), {}),
            ("u1^2 u2 is not 2-affine", not is_multiaffine(u1**2 * u2, args, literal=True), {}),
            ("u1 v1 is not 2-affine (two coordinates of one argument)",
             not is_multiaffine(u1 * v1, args, literal=True), {})]


def _f_symmetric(m: int) -> list:
    _, printed, args, _ = _p2()
    (u1, v1), (u2, v2) = args
    return [("B(p2) as printed is symmetric", is_symmetric(printed, args), {}),
            ("u1 v2 is not symmetric", not is_symmetric(u1 * v2, args), {})]


def _f_p2(n: int) -> list:
    p2, printed, args, X = _p2()
    diag = diagonal(printed, args, X)
    return [("symmetric", is_symmetric(printed, args), {}),
            ("2-affine", is_multiaffine(printed, args, literal=True), {}),
            ("diagonal = p2", same(diag, p2), {"lhs": str(diag), "rhs": str(p2)}),
            ("= (6.4) construction of Izrek 20", same(printed, taylor_blossom(p2, X, args)), {})]


def _n_p2(rng: random.Random) -> list:
    a = [nm.random_rational(rng, -3, 3) for _ in range(6)]
    pw = {(0, 0): a[0], (1, 0): a[1], (0, 1): a[2], (2, 0): a[3], (1, 1): a[4], (0, 2): a[5]}
    (u1, v1), (u2, v2) = _rand_pt(rng, 2), _rand_pt(rng, 2)
    printed = (a[0] + a[1] * (u1 + u2) / 2 + a[2] * (v1 + v2) / 2 + a[3] * u1 * u2
               + a[4] * (u1 * v2 + u2 * v1) / 2 + a[5] * v1 * v2)
    return [(nm.to_mpf(printed), nsx.power_blossom(pw, [(u1, v1), (u2, v2)]))]


def _f_quadform(d: int) -> list:
    A = sp.Matrix(d, d, lambda i_, j_: sp.Symbol(f"A{i_}{j_}"))
    v = sp.Matrix(coords("v", d))
    w = sp.Matrix(coords("w", d))
    F = sp.expand((v.T * A * v)[0])
    half = (A + A.T) / 2
    f = sp.expand((v.T * half * w)[0])
    S = sp.Matrix(d, d, lambda i_, j_: sp.Symbol(f"S{min(i_, j_)}{max(i_, j_)}"))
    g = sp.expand((v.T * S * v)[0])
    unk = sorted(S.free_symbols, key=str)
    sol = sp.solve(forms([g - F], list(v)), unk, dict=True)
    unique = len(sol) == 1 and all(sp.expand(sol[0][S[i_, j_]] - half[i_, j_]) == 0
                                   for i_ in range(d) for j_ in range(d))
    return [("f(v, v) = F(v)", sp.expand(f.subs(dict(zip(w, v, strict=True)), simultaneous=True)
                                         - F) == 0, {}),
            ("f symmetric", is_symmetric(f, [tuple(v), tuple(w)]), {}),
            ("f bilinear", is_multiaffine(f, [tuple(v), tuple(w)]) and sp.expand(f.subs(
                dict.fromkeys(v, 0))) == 0 and sp.expand(f.subs(dict.fromkeys(w, 0))) == 0, {}),
            ("unique: a symmetric S with v^T S v = F(v) is (A + A^T)/2", unique, {})]


# ------------------------------------------------------------------------------------------------
# §6.1: multi-indices, simplices, B-form, Lemma 1, Izrek 20
# ------------------------------------------------------------------------------------------------
def _f_multiindex(n: int) -> list:
    out = []
    for m in (1, 2, 3):
        X = coords("x", m)
        P = sp.Poly(sp.expand((1 + sum(X)) ** n), *X)
        for d in range(n + 2):
            for al in multi_indices(d, m):
                want = P.coeff_monomial(sp.prod([x**e for x, e in zip(X, al, strict=True)]))
                got = binom_n(n, al)
                if want != got:
                    return [(f"binom({n}, {al})", False, {"lhs": str(got), "rhs": str(want)})]
        for al in multi_indices(n, m):
            Q = sp.Poly(sp.expand(sp.prod([(1 + x) ** e for x, e in zip(X, al, strict=True)])), *X)
            for d in range(n + 1):
                for be in multi_indices(d, m):
                    want = Q.coeff_monomial(sp.prod([x**e for x, e in zip(X, be, strict=True)]))
                    if nsx.binom_multi(al, be) != want:
                        return [(f"binom({al}, {be})", False, {"lhs": str(nsx.binom_multi(al, be)),
                                                               "rhs": str(want)})]
        out.append((f"m={m}: binom(n, alpha) = [x^alpha](1 + x_1 + .. + x_m)^n (0 for |alpha| > n); "
                    "binom(alpha, beta) = [x^beta] prod (1 + x_j)^alpha_j", True, {}))
    return out


def _f_volume(m: int) -> list:
    V = [coords(f"v{q}_", m) for q in range(m + 1)]
    edge = sp.Matrix([[V[q][c] - V[0][c] for c in range(m)] for q in range(1, m + 1)])
    X = coords("x", m)
    lims = []
    for q in range(m - 1, -1, -1):
        lims.append((X[q], 0, 1 - sum(X[:q])))
    integral = sp.integrate(1, *lims)
    std = [(0,) * m] + [tuple(1 if c == q else 0 for c in range(m)) for q in range(m)]
    return [("det[1 v] / m! = det(v^(i) - v^(1)) / m!", sp.expand(svolume(V) - edge.det()
                                                                   / factorial(m)) == 0, {}),
            ("standard simplex: formula = iterated integral = 1/m!", svolume(std) == integral
             == sp.Rational(1, factorial(m)), {"lhs": str(svolume(std)), "rhs": str(integral)})]


def _f_bary(m: int) -> list:
    V = [coords(f"v{q}_", m) for q in range(m + 1)]
    X = coords("x", m)
    lam = sbary(X, V)
    rec = [sp.cancel(sum(lam[q] * V[q][c] for q in range(m + 1)) - X[c]) for c in range(m)]
    return [("sum lambda_i = 1", sp.cancel(sum(lam) - 1) == 0, {}),
            ("sum lambda_i v^(i) = x", all(e == 0 for e in rec), {})]


def _n_bary(rng: random.Random) -> list:
    out = []
    for m in (1, 2, 3):
        V = [_rand_pt(rng, m) for _ in range(m + 1)]
        x = _rand_pt(rng, m)
        lam = nsx.barycentric(x, V)
        out.append((sum(lam), 1))
        out += [(mpmath.fsum(lam[q] * nm.to_mpf(V[q][c]) for q in range(m + 1)), nm.to_mpf(x[c]))
                for c in range(m)]
    return out


def _lam_sym(m: int) -> list[sp.Expr]:
    lam = list(sp.symbols(f"l1:{m + 1}", real=True))
    return lam + [1 - sum(lam)]


def _b_bern_printed(n: int) -> list:
    out = []
    for m in _ms(n):
        lam = _lam_sym(m)
        tot = sum((sp.Integer(n) / sp.prod([factorial(a) for a in al]) * sp.prod(
            [x**a for x, a in zip(lam, al, strict=True)]) for al in multi_indices(n, m + 1)),
                  sp.S.Zero)
        out.append((tot, sp.S.One))
    return out


def _b_bern(n: int) -> list:
    return [(sum((sbern(al, _lam_sym(m)) for al in multi_indices(n, m + 1)), sp.S.Zero), sp.S.One)
            for m in _ms(n)]


def _n_bern(rng: random.Random) -> list:
    n = rng.randint(0, 5)
    lam = [nm.random_rational(rng, 0, 1) for _ in range(2)]
    lam.append(1 - sum(lam))
    return [(mpmath.fsum(nsx.bernstein(a, lam) for a in multi_indices(n, 3)), 1)]


def _n_bern_printed(rng: random.Random) -> list:
    n = rng.randint(0, 5)
    lam = [nm.random_rational(rng, 0, 1) for _ in range(2)]
    lam.append(1 - sum(lam))
    tot = mpmath.fsum(mpmath.mpf(n) / nsx.multi_factorial(a) * mpmath.fprod(
        [nm.to_mpf(x) ** e for x, e in zip(lam, a, strict=True)]) for a in multi_indices(n, 3))
    return [(tot, 1)]


def _f_basis(n: int) -> list:
    out = []
    for m in _ms(n):
        X = coords("x", m)
        polys = [sp.expand(sbern(al, sbary(X, SIMPLEX[m]))) for al in multi_indices(n, m + 1)]
        mons = [sp.prod([x**e for x, e in zip(X, g, strict=True)]) for d in range(n + 1)
                for g in multi_indices(d, m)]
        M = sp.Matrix([[sp.Poly(p_, *X).coeff_monomial(mo) for mo in mons] for p_ in polys])
        out.append((f"m={m}: the {len(polys)} B_alpha are a basis of Pi_n (dim {len(mons)})",
                    M.shape[0] == M.shape[1] and M.rank() == len(mons), {}))
    return out


def _b_lemma1(n: int) -> list:
    out = []
    for m in [m_ for m_ in (1, 2, 3) if n <= {1: 5, 2: 3, 3: 3}[m_]]:
        V = SIMPLEX[m]
        c = net("c", n, m + 1)
        tc = taylor_coeffs(spoly(c, V, coords("x", m)), coords("x", m), n)
        for al, ca in c.items():
            pts = [V[q] for q in range(m + 1) for _ in range(al[q])]
            out.append((taylor_blossom(tc, coords("x", m), pts), ca))
    return out


def _n_lemma1(rng: random.Random) -> list:
    m = rng.randint(1, 3)
    n = rng.randint(0, 3)
    V = [_rand_pt(rng, m) for _ in range(m + 1)]
    c = _rand_net(rng, n, m + 1)
    return [(nsx.blossom(c, V, [V[q] for q in range(m + 1) for _ in range(al[q])]), c[al])
            for al in c]


def _lemma1_parts(n: int, m: int) -> tuple:
    X = coords("x", m)
    p, _ = general_poly("a", X, n)
    V = SIMPLEX[m]
    lam = sbary(X, V)
    return X, p, V, lam


def _b_lemma1_step2(n: int) -> list:
    out = []
    for m in [m_ for m_ in (1, 2, 3) if n <= {1: 4, 2: 3, 3: 2}[m_]]:
        if n == 0:
            continue
        X, p, V, lam = _lemma1_parts(n, m)
        rhs = sum((lam[q] * taylor_blossom(p, X, [V[q]] + [X] * (n - 1)) for q in range(m + 1)),
                  sp.S.Zero)
        out.append((p, rhs))
    return out


def _b_lemma1_step3(n: int) -> list:
    out = []
    for m in [m_ for m_ in (1, 2, 3) if n <= {1: 4, 2: 3, 3: 2}[m_]]:
        if n < 2:
            continue
        X, p, V, lam = _lemma1_parts(n, m)
        rhs = sum((lam[q] * lam[s] * taylor_blossom(p, X, [V[q], V[s]] + [X] * (n - 2))
                   for q in range(m + 1) for s in range(m + 1)), sp.S.Zero)
        out.append((p, rhs))
    return out


def _b_lemma1_final(n: int) -> list:
    out = []
    for m in [m_ for m_ in (1, 2, 3) if n <= {1: 4, 2: 3, 3: 2}[m_]]:
        X, p, V, lam = _lemma1_parts(n, m)
        rhs = sum((taylor_blossom(p, X, [V[q] for q in range(m + 1) for _ in range(al[q])])
                   * sbern(al, lam) for al in multi_indices(n, m + 1)), sp.S.Zero)
        out.append((p, rhs))
    return out


def _n_lemma1_final(rng: random.Random) -> list:
    m, n = rng.randint(1, 3), rng.randint(0, 3)
    a = _rand_power(rng, m, n)
    V = [_rand_pt(rng, m) for _ in range(m + 1)]
    x = _rand_pt(rng, m)
    lam = nsx.barycentric(x, V)
    c = {al: nsx.power_blossom(a, [V[q] for q in range(m + 1) for _ in range(al[q])])
         for al in multi_indices(n, m + 1)}
    return [(_power_eval(a, x), nsx.bform(c, lam))]


# -- Izrek 20, m = 1 -----------------------------------------------------------------------------
def _b_m1_sigma(n: int) -> list:
    x = sp.Symbol("x", real=True)
    return [(sigma((k_,), [(x,)] * n), sp.binomial(n, k_) * x**k_) for k_ in range(n + 1)]


def _n_m1_sigma(rng: random.Random) -> list:
    n = rng.randint(0, 5)
    x = nm.random_rational(rng, -2, 2)
    return [(nsx.sigma((k_,), [(x,)] * n), nm.binom(n, k_) * nm.to_mpf(x) ** k_) for k_ in range(n + 1)]


def _b_m1_taylor(n: int) -> list:
    x = sp.Symbol("x1", real=True)
    p, _ = general_poly("a", (x,), n)
    return [(p, sum((sp.diff(p, x, j_).subs(x, 0) / factorial(j_) * x**j_ for j_ in range(n + 1)),
                    sp.S.Zero))]


def _f_m1_blossom(n: int) -> list:
    x = sp.Symbol("x1", real=True)
    p, _ = general_poly("a", (x,), n)
    U = [(sp.Symbol(f"u{k_ + 1}", real=True),) for k_ in range(n)]
    B = sp.expand(sum((sp.diff(p, x, j_).subs(x, 0) / factorial(j_) / sp.binomial(n, j_)
                       * sigma((j_,), U) for j_ in range(n + 1)), sp.S.Zero))
    return [("symmetric", is_symmetric(B, U), {}), ("n-affine", is_multiaffine(B, U), {}),
            ("diagonal = p_n", same(diagonal(B, U, (x,)), p), {})]


def _f_eq62(n: int) -> list:
    out = []
    for m in (1, 2, 3):
        args = _args(n, m)
        ok_s = ok_a = True
        for d in range(n + 1):
            for g in multi_indices(d, m):
                s_ = sigma(g, args)
                ok_s = ok_s and is_symmetric(s_, args)
                ok_a = ok_a and is_multiaffine(s_, args)
        out.append((f"m={m}: every sigma_gamma, |gamma| <= n, is symmetric", ok_s, {}))
        out.append((f"m={m}: every sigma_gamma is n-affine", ok_a, {}))
    return out


def _b_eq63(n: int) -> list:
    out = []
    for m in (1, 2, 3):
        X = coords("x", m)
        p, _ = general_poly("a", X, n)
        zero = dict.fromkeys(X, 0)
        tay = sum((dpow(p, X, g).subs(zero) / sp.prod([factorial(e) for e in g])
                   * sp.prod([x**e for x, e in zip(X, g, strict=True)])
                   for d in range(n + 1) for g in multi_indices(d, m)), sp.S.Zero)
        out.append((p, tay))
    return out


def _f_eq64(n: int) -> list:
    out = []
    for m in (1, 2, 3):
        X, args = coords("x", m), _args(n, m)
        ok = True
        for d in range(n + 1):
            for g in multi_indices(d, m):
                B = monomial_blossom(g, args)
                mono = sp.prod([x**e for x, e in zip(X, g, strict=True)])
                ok = ok and is_symmetric(B, args) and is_multiaffine(B, args) and same(
                    diagonal(B, args, X), mono)
                if not ok:
                    return [(f"m={m}, gamma={g}", False, {})]
        out.append((f"m={m}: binom(n, gamma)^-1 sigma_gamma is symmetric, n-affine, with diagonal "
                    "x^gamma, for every |gamma| <= n", True, {}))
    return out


def _n_eq64(rng: random.Random) -> list:
    m, n = rng.randint(1, 3), rng.randint(1, 4)
    g = tuple(rng.randint(0, 1) for _ in range(m))
    if sum(g) > n:
        g = (0,) * m
    x = _rand_pt(rng, m)
    pts = [_rand_pt(rng, m) for _ in range(n)]
    perm = pts[::-1]
    y = _rand_pt(rng, m)
    t = nm.random_rational(rng, -2, 2)
    comb = [t * a + (1 - t) * b for a, b in zip(pts[0], y, strict=True)]
    mono = mpmath.fprod([nm.to_mpf(xi) ** e for xi, e in zip(x, g, strict=True)])
    return [(nsx.monomial_blossom(g, [x] * n), mono),
            (nsx.monomial_blossom(g, pts), nsx.monomial_blossom(g, perm)),
            (nsx.monomial_blossom(g, [comb] + pts[1:]),
             nm.to_mpf(t) * nsx.monomial_blossom(g, pts) + (1 - nm.to_mpf(t))
             * nsx.monomial_blossom(g, [y] + pts[1:]))]


def _f_thm20(n: int) -> list:
    out = []
    for m in (1, 2, 3):
        X, args = coords("x", m), _args(n, m)
        p, _ = general_poly("a", X, n)
        B = taylor_blossom(p, X, args)
        mono_ok = all(is_symmetric(monomial_blossom(g, args), args) and is_multiaffine(
            monomial_blossom(g, args), args) for d in range(n + 1) for g in multi_indices(d, m))
        out.append((f"m={m}: each binom(n,gamma)^-1 sigma_gamma symmetric and n-affine (so is "
                    "every linear combination, B(p_n) included)", mono_ok, {}))
        out.append((f"m={m}: diagonal of B(p_n) = p_n (general p_n)", sp.expand(
            diagonal(B, args, X) - p) == 0, {}))
        ok, text = diagonal_injective(n, m)
        out.append((f"m={m}: uniqueness -- " + text, ok, {}))
    return out


def _n_thm20(rng: random.Random) -> list:
    m, n = rng.randint(1, 3), rng.randint(0, 4)
    a = _rand_power(rng, m, n)
    x = _rand_pt(rng, m)
    pts = [_rand_pt(rng, m) for _ in range(n)]
    return [(nsx.power_blossom(a, [x] * n), _power_eval(a, x)),
            (nsx.power_blossom(a, pts), nsx.power_blossom(a, pts[::-1]))]


def _b_sigma_diag(n: int) -> list:
    out = []
    for m in (1, 2, 3):
        X = coords("x", m)
        for d in range(n + 1):
            for al in multi_indices(d, m):
                out.append((sigma(al, [X] * n), binom_n(n, al) * sp.prod(
                    [x**e for x, e in zip(X, al, strict=True)])))
    return out


def _n_sigma_diag(rng: random.Random) -> list:
    m, n = rng.randint(1, 3), rng.randint(0, 5)
    x = _rand_pt(rng, m)
    d = rng.randint(0, n)
    al = multi_indices(d, m)[rng.randrange(len(multi_indices(d, m)))]
    mono = mpmath.fprod([nm.to_mpf(xi) ** e for xi, e in zip(x, al, strict=True)])
    return [(nsx.sigma(al, [x] * n), nsx.binom_n_alpha(n, al) * mono)]


def _n_standard(rng: random.Random) -> list:
    m, n = rng.randint(1, 3), rng.randint(0, 5)
    V = [_rand_pt(rng, m) for _ in range(m + 1)]
    c = _rand_net(rng, n, m + 1)
    x = _rand_pt(rng, m)
    return [(nsx.evaluate(c, V, x), nsx.bform(c, nsx.barycentric(x, V)))]


def _n_eq69_step1(rng: random.Random) -> list:
    m, n = rng.randint(1, 3), rng.randint(1, 4)
    T = [_rand_pt(rng, m) for _ in range(m + 1)]
    c = _rand_net(rng, n, m + 1)
    x, u_ = _rand_pt(rng, m), _rand_pt(rng, m)
    lam0 = nsx.barycentric(u_, T)
    return [(nsx.blossom(c, T, [x] * (n - 1) + [u_]),
             mpmath.fsum(lam0[q] * nsx.blossom(c, T, [x] * (n - 1) + [T[q]]) for q in range(m + 1)))]


def _n_volume(rng: random.Random) -> list:
    m = rng.randint(1, 3)
    V = [_rand_pt(rng, m) for _ in range(m + 1)]
    edge = mpmath.matrix([[nm.to_mpf(V[q][c_]) - nm.to_mpf(V[0][c_]) for c_ in range(m)]
                          for q in range(1, m + 1)])
    return [(nsx.volume(V), mpmath.det(edge) / factorial(m))]


def _b_sigma_hom(n: int) -> list:
    tt = sp.Symbol("t", real=True)
    out = []
    for m in (1, 2, 3):
        args = _args(n, m)
        for d in range(n + 1):
            for al in multi_indices(d, m):
                out.append((sigma(al, [tuple(tt * c for c in a) for a in args]),
                            tt**d * sigma(al, args)))
    return out


def _n_sigma(rng: random.Random) -> list:
    m, n = rng.randint(1, 3), rng.randint(1, 4)
    al = tuple(rng.randint(0, 1) for _ in range(m))
    pts = [_rand_pt(rng, m) for _ in range(n)]
    t = nm.random_rational(rng, -2, 2)
    return [(nsx.sigma(al, [tuple(t * c for c in p_) for p_ in pts]),
             nm.to_mpf(t) ** sum(al) * nsx.sigma(al, pts))]


def _le(b_: tuple, a: tuple) -> bool:
    return all(x <= y for x, y in zip(b_, a, strict=True))


def _b_split(strict: bool):
    def build(n: int) -> list:
        out = []
        for m in (1, 2):
            args = _args(n, m)
            for rr in range(1, n):
                for d in range(n + 1):
                    for al in multi_indices(d, m):
                        rhs = sp.S.Zero
                        for dd in range(d + 1):
                            for be in multi_indices(dd, m):
                                if _le(be, al) and not (strict and be == al):
                                    diff_ = tuple(x - y for x, y in zip(al, be, strict=True))
                                    rhs += sigma(be, args[:rr]) * sigma(diff_, args[rr:])
                        out.append((sigma(al, args), rhs))
        return out
    return build


def _n_split(rng: random.Random) -> list:
    m, n = rng.randint(1, 2), rng.randint(2, 4)
    rr = rng.randint(1, n - 1)
    pts = [_rand_pt(rng, m) for _ in range(n)]
    al = tuple(rng.randint(0, 1) for _ in range(m))
    rhs = mpmath.fsum(nsx.sigma(be, pts[:rr]) * nsx.sigma(tuple(x - y for x, y in zip(
        al, be, strict=True)), pts[rr:]) for d in range(sum(al) + 1) for be in multi_indices(d, m)
        if _le(be, al))
    return [(nsx.sigma(al, pts), rhs)]


def _n_split_printed(rng: random.Random) -> list:
    m, n = 1, rng.randint(2, 4)
    rr = rng.randint(1, n - 1)
    pts = [_rand_pt(rng, m) for _ in range(n)]
    al = (1,)
    rhs = nsx.sigma((0,), pts[:rr]) * nsx.sigma((1,), pts[rr:])
    return [(nsx.sigma(al, pts), rhs)]


def _b_casteljau(n: int) -> list:
    out = []
    for m in [m_ for m_ in (1, 2, 3) if n <= {1: 4, 2: 3, 3: 2}[m_]]:
        V, X = SIMPLEX[m], coords("x", m)
        c = net("c", n, m + 1)
        args = _args(n, m)
        out.append((sblossom_at(c, V, args), taylor_blossom(spoly(c, V, X), X, args)))
    return out


def _n_casteljau(rng: random.Random) -> list:
    m, n = rng.randint(1, 3), rng.randint(1, 4)
    V = [_rand_pt(rng, m) for _ in range(m + 1)]
    c = _rand_net(rng, n, m + 1)
    pts = [_rand_pt(rng, m) for _ in range(n)]
    # power coefficients of p_n from the B-form (exact: interpolate by the blossom on the diagonal)
    x = _rand_pt(rng, m)
    return [(nsx.blossom(c, V, pts), nsx.blossom(c, V, pts[::-1])),
            (nsx.blossom(c, V, [x] * n), nsx.bform(c, nsx.barycentric(x, V)))]


def _b_standard(n: int) -> list:
    out = []
    for m in _ms(n):
        V, X = SIMPLEX[m], coords("x", m)
        c = net("c", n, m + 1)
        out.append((sblossom_at(c, V, [X] * n), spoly(c, V, X)))
    return out


# ------------------------------------------------------------------------------------------------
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
    claim("def/affine", "Affine functions: f(sum u_i x_i) = sum u_i f(x_i) for sum u_i = 1", S6,
          "definition", "§6 intro", Facts(_f_affine, "the printed definition as an executable "
                                          "predicate on polynomials of R^m", lo=1, hi=3),
          r"f\left(\sum_i u_i x_i\right)=\sum_i u_i f(x_i),\ \sum_i u_i=1", kind=Kind.DEFINITION,
          note="A definition: the predicate (two-point affine combinations with symbolic points "
          "and weight; the general sum follows by induction) accepts a_0 + a.x and rejects x_1^2, "
          "x_1 x_2 for m = 1..3, and agrees with 'total degree <= 1' there."),
    claim("def/multiaffine", "Multi-affine: affine in each argument", S6, "definition",
          "§6 intro", Facts(_f_multiaffine, "multi-affinity as an executable predicate", lo=2, hi=2,
                                kernel=True),
          r"f \text{ affine in each argument}", kind=Kind.DEFINITION,
          note="A definition: the printed B(p2) is accepted; u1^2 u2 and u1 v1 are rejected."),
    claim("def/symmetric", "Symmetric: invariant under permutations of the arguments", S6,
          "definition", "§6 intro", Facts(_f_symmetric, "symmetry as an executable predicate "
                                          "(adjacent transpositions generate S_n)", lo=2, hi=2,
                                          kernel=True),
          r"f(x_{\pi(1)},\dots,x_{\pi(n)})=f(x_1,\dots,x_n)", kind=Kind.DEFINITION,
          note="A definition: the printed B(p2) is accepted, u1 v2 rejected."),
    claim("ex/p2-blossom", "Example: the blossom of p2(x, y) = a0 + a1 x + ... + a5 y^2", S6,
          "Primer", "§6 intro, B(p2)((u1,v1),(u2,v2))",
          Facts(_f_p2, "the printed formula is symmetric, 2-affine, has diagonal p2 and equals the "
                "construction (6.3)-(6.4)", lo=2, hi=2, numeric_check=numeric_pairs(_n_p2),
                kernel=True),
          r"\mathcal{B}(p_2)((u_1,v_1),(u_2,v_2))=a_0+a_1\frac{u_1+u_2}{2}+a_2\frac{v_1+v_2}{2}"
          r"+a_3u_1u_2+a_4\frac{u_1v_2+u_2v_1}{2}+a_5v_1v_2"),
    claim("quadform", "Quadratic forms: F(v) = f(v, v) for a unique symmetric bilinear f", S6,
          "analogy", "§6 intro, quadratic and bilinear forms",
          Facts(_f_quadform, "W = R^d, d = 1..3, F(v) = v^T A v with symbolic A", lo=1, hi=3),
          r"F(v)=f(v,v),\ v\in W", note="Checked for W = R^1, R^2, R^3: f(v, w) = v^T (A + A^T)/2 w "
          "is symmetric, bilinear, f(v, v) = F(v), and the symmetric matrix with v^T S v = F(v) is "
          "unique (exact linear solve)."),
    # §6.1
    claim("multiindex", "Multi-index notation: |alpha|, alpha!, x^alpha, binom(n, alpha), "
          "binom(alpha, beta)", S61, "definitions", "§6.1",
          Facts(_f_multiindex, "the generalized binomials as coefficients of (1 + x_1 + .. + x_m)^n "
                "and of prod (1 + x_j)^alpha_j", lo=0, hi=5),
          r"\binom{n}{\alpha}=\frac{n!}{\alpha!(n-|\alpha|)!},\ \binom{\alpha}{\beta}="
          r"\prod_j\binom{\alpha_j}{\beta_j}", kind=Kind.DEFINITION,
          note="A definition: the printed case formulas (0 outside the range) agree with the "
          "multinomial coefficients for m = 1..3, n <= 5."),
    claim("simplex/volume", "vol<v^(1..m+1)> = det[1 v^(i)] / m!", S61, "volume formula",
          "§6.1", Facts(_f_volume, "symbolic vertices, m = 1..3", lo=1, hi=3,
                        numeric_check=numeric_pairs(_n_volume)),
          r"\operatorname{vol}\langle v^{(1)},\dots,v^{(m+1)}\rangle=\frac{1}{m!}\det[1\ v^{(i)}]",
          kind=Kind.DEFINITION,
          note="The printed determinant is the signed volume: equal to det(v^(i) - v^(1))/m! "
          "(symbolic vertices), and 1/m! = the iterated integral for the standard simplex, "
          "m = 1..3; the volume of an affine image is |det| times it (change of variables, cited)."),
    claim("eq6.1", "Barycentric coordinates as volume ratios satisfy (6.1)", S61, "(6.1)",
          "Lema 1, barycentric coordinates",
          Facts(_f_bary, "symbolic vertices and x, m = 1..3 (Cramer's rule)", lo=1, hi=3,
                numeric_check=numeric_pairs(_n_bary)),
          r"x=\sum_{i=1}^{m+1}\lambda_i v^{(i)},\quad\sum_{i=1}^{m+1}\lambda_i=1,\quad \lambda_i="
          r"\frac{\operatorname{vol}\langle\dots,x,\dots\rangle}{\operatorname{vol}T}"),
    claim("bform/bernstein", "AS PRINTED: B_alpha(lambda) = n/alpha! lambda^alpha (partition of "
          "unity)", S61, "B-form", "§6.1, Bernstein polynomials (printed twice)",
          PerDegree(_x(_b_bern_printed), "sum_{|alpha| = n} n/alpha! lambda^alpha = 1?", lo=0, hi=5,
                    numeric_check=numeric_pairs(_n_bern_printed)),
          r"B_\alpha(\lambda)=\frac{n}{\alpha!}\lambda^\alpha", expect=Verdict.REFUTED,
          corrected_by=f"{KEY}:bform/bernstein-corrected",
          note="As printed the B_alpha do not sum to 1: at n = 0 the sum is 0; in general it is "
          "(n/n!) (sum lambda)^n, = 1 only for n = 1, 2.  The correction n!/alpha! is the "
          "normalization of (3.1) and (5.8)."),
    claim("bform/bernstein-corrected", "B_alpha(lambda) = n!/alpha! lambda^alpha: partition of "
          "unity", S61, "B-form (corrected)", "§6.1",
          PerDegree(_x(_b_bern), "sum_{|alpha| = n} n!/alpha! lambda^alpha = (sum lambda)^n = 1",
                    lo=0, hi=5, numeric_check=numeric_pairs(_n_bern)),
          r"B_\alpha(\lambda)=\frac{n!}{\alpha!}\lambda^\alpha,\ \sum_{|\alpha|=n}B_\alpha=1",
          corrects=f"{KEY}:bform/bernstein"),
    claim("bform/basis", "Every p_n in Pi_n(R^m) has a B-form sum c_alpha B_alpha(lambda)", S61,
          "B-form", "§6.1", Facts(_f_basis, "the B_alpha(lambda(x)) on a concrete simplex are a "
                                  "basis of Pi_n(R^m) (exact rank)", lo=0, hi=5),
          r"p_n(x)=\sum_{|\alpha|=n}c_\alpha B_\alpha(\lambda)", kind=Kind.CLASSIFICATION,
          note="With the corrected normalization (any nonzero scaling gives the same span)."),
    claim("lemma1", "Lema 1: c_alpha = B(p_n)(v^(1) x alpha_1, ..., v^(m+1) x alpha_(m+1))", S61,
          "Lema 1", "§6.1",
          PerDegree(_x(_b_lemma1), "symbolic B-coefficients on a concrete simplex; B(p_n) by "
                    "(6.3)-(6.4) evaluated at the vertices", lo=0, hi=5,
                    numeric_check=numeric_pairs(_n_lemma1)),
          r"c_\alpha=\mathcal{B}(p_n)(\underbrace{v^{(1)},\dots}_{\alpha_1},\dots,"
          r"\underbrace{v^{(m+1)},\dots}_{\alpha_{m+1}})", uses=(f"{KEY}:thm20",),
          note="m = 1 for n <= 5, m = 2, 3 for n <= 3."),
    claim("lemma1/step2", "Proof of Lema 1: p_n(x) = sum_i lambda_i B(p_n)(v^(i), x, .., x)", S61,
          "Lema 1, proof", "line 2", PerDegree(_x(_b_lemma1_step2), "general p_n, symbolic x",
                                              lo=1, hi=4),
          r"p_n(x)=\sum_{i=1}^{m+1}\lambda_i\mathcal{B}(p_n)(v^{(i)},x,\dots,x)"),
    claim("lemma1/step3", "Proof of Lema 1: p_n(x) = sum_i sum_j lambda_i lambda_j "
          "B(p_n)(v^(i), v^(j), x, .., x)", S61, "Lema 1, proof", "line 3",
          PerDegree(_x(_b_lemma1_step3), "general p_n, symbolic x", lo=2, hi=4),
          r"p_n(x)=\sum_{i,j}\lambda_i\lambda_j\mathcal{B}(p_n)(v^{(i)},v^{(j)},x,\dots,x)"),
    claim("lemma1/final", "Proof of Lema 1: p_n(x) = sum_{|alpha|=n} B(p_n)(v^alpha) B_alpha(lambda)",
          S61, "Lema 1, proof", "last line",
          PerDegree(_x(_b_lemma1_final), "general p_n, symbolic x", lo=0, hi=4,
                    numeric_check=numeric_pairs(_n_lemma1_final)),
          r"p_n(x)=\sum_{|\alpha|=n}\mathcal{B}(p_n)(v^{(1)}{}^{\alpha_1},\dots)B_\alpha(\lambda)",
          note="With B_alpha = n!/alpha! lambda^alpha (the corrected normalization)."),
    claim("thm20/m1-sigma", "Izrek 20, m = 1: sigma_k(x, .., x) = binom(n, k) x^k", S61,
          "proof of Izrek 20", "m = 1",
          PerDegree(_x(_b_m1_sigma), "elementary symmetric functions of n equal arguments", lo=0, hi=6,
                    numeric_check=numeric_pairs(_n_m1_sigma)),
          r"\sigma_k(x,\dots,x)=\binom{n}{k}x^k"),
    claim("thm20/m1-taylor", "Izrek 20, m = 1: p_n(x) = sum_j D^j p_n(0)/j! x^j", S61,
          "proof of Izrek 20", "m = 1", PerDegree(_x(_b_m1_taylor), "general p_n", lo=0, hi=6),
          r"p_n(x)=\sum_{j=0}^n\frac{1}{j!}D^jp_n(0)x^j"),
    claim("thm20/m1-blossom", "Izrek 20, m = 1: B(p_n) = sum_j D^j p_n(0)/j! binom(n,j)^-1 sigma_j",
          S61, "proof of Izrek 20", "m = 1",
          Facts(_f_m1_blossom, "symmetric, n-affine, diagonal p_n (general p_n)", lo=0, hi=6,
                kernel=True),
          r"\mathcal{B}(p_n)(u_1,\dots,u_n)=\sum_{j=0}^n\frac{D^jp_n(0)}{j!}\binom{n}{j}^{-1}"
          r"\sigma_j(u_1,\dots,u_n)"),
    claim("eq6.2", "(6.2) elementary symmetric functions in several variables", S61, "(6.2)",
          "proof of Izrek 20", Facts(_f_eq62, "each sigma_gamma is symmetric and n-affine, m = 1..3",
                                     lo=0, hi=5, kernel=True),
          r"\sigma_\gamma(x^{(1)},\dots,x^{(n)})=\sum_{e^{i_1}+\dots+e^{i_n}=\gamma}(x^{(1)})^{e^{i_1}}"
          r"\cdots(x^{(n)})^{e^{i_n}}", kind=Kind.DEFINITION,
          note="A definition (the sum over i_1..i_n in {0..m} with e^0 = 0); checked to be "
          "symmetric and n-affine, which the construction needs."),
    claim("eq6.3", "(6.3) Taylor expansion p_n(x) = sum_{|gamma|<=n} D^gamma p_n(0)/gamma! x^gamma",
          S61, "(6.3)", "proof of Izrek 20", PerDegree(_x(_b_eq63), "general p_n, m = 1..3", lo=0, hi=5),
          r"p_n(x)=\sum_{|\gamma|\le n}\frac{1}{\gamma!}D^\gamma p_n(0)x^\gamma"),
    claim("eq6.4", "(6.4) blossom of a monomial: B(x^gamma) = binom(n, gamma)^-1 sigma_gamma", S61,
          "(6.4)", "proof of Izrek 20", Facts(_f_eq64, "symmetric, n-affine, diagonal x^gamma; "
                                              "m = 1..3", lo=0, hi=5,
                                              numeric_check=numeric_pairs(_n_eq64), kernel=True),
          r"\mathcal{B}(x^\gamma)(x^{(1)},\dots,x^{(n)})=\binom{n}{\gamma}^{-1}\sigma_\gamma"),
    claim("thm20", "Izrek 20: every p_n has a unique symmetric n-affine blossom with the diagonal "
          "property", S61, "Izrek 20", "§6.1",
          Facts(_f_thm20, "existence by (6.3)-(6.4); uniqueness: the diagonal map is injective on "
                "symmetric n-affine functions (exact linear algebra)", lo=0, hi=5,
                numeric_check=numeric_pairs(_n_thm20)),
          r"\exists!\ \mathcal{B}(p_n)\ \text{symmetric, } n\text{-affine, }\mathcal{B}(p_n)(x,\dots,x)"
          r"=p_n(x)", kind=Kind.EQUIVALENCE, uses=(f"{KEY}:eq6.3", f"{KEY}:eq6.4"),
          note="m = 1, 2, 3 and n <= 5 (capped by max_n).  Uniqueness: a multi-affine polynomial "
          "is a combination of prod_k x^(k)_(s_k); symmetry = constant coefficients on the "
          "S_n-classes of label tuples; the classes have distinct diagonal monomials, so "
          "diagonal 0 forces 0."),
    claim("sigma/diagonal", "sigma_alpha(x, .., x) = binom(n, alpha) x^alpha", S61,
          "after Izrek 20", "properties of sigma, line 1",
          PerDegree(_x(_b_sigma_diag), "m = 1..3, every |alpha| <= n", lo=0, hi=5,
                    numeric_check=numeric_pairs(_n_sigma_diag)),
          r"\sigma_\alpha(x,\dots,x)=\binom{n}{\alpha}x^\alpha",
          note="Index-general it is a count of sequences (a multinomial coefficient); not proved "
          "for all n here."),
    claim("sigma/homogeneous", "sigma_alpha(t x^(1), .., t x^(n)) = t^|alpha| sigma_alpha", S61,
          "after Izrek 20", "properties of sigma, line 2",
          PerDegree(_x(_b_sigma_hom), "m = 1..3, every |alpha| <= n", lo=0, hi=5,
                    numeric_check=numeric_pairs(_n_sigma)),
          r"\sigma_\alpha(tx^{(1)},\dots,tx^{(n)})=t^{|\alpha|}\sigma_\alpha(x^{(1)},\dots,x^{(n)})"),
    claim("sigma/split", "AS PRINTED: sigma_alpha(x^(1..n)) = sum_{beta < alpha} "
          "sigma_beta(x^(1..r)) sigma_(alpha-beta)(x^(r+1..n))", S61, "after Izrek 20",
          "properties of sigma, line 3",
          PerDegree(_x(_b_split(True)), "the sum over beta < alpha (strict, as defined in §6.1)",
                    lo=2, hi=4, numeric_check=numeric_pairs(_n_split_printed)),
          r"\sigma_\alpha(x^{(1)},\dots,x^{(n)})=\sum_{\beta<\alpha}\sigma_\beta(x^{(1)},\dots,"
          r"x^{(r)})\sigma_{\alpha-\beta}(x^{(r+1)},\dots,x^{(n)})", expect=Verdict.REFUTED,
          corrected_by=f"{KEY}:sigma/split-corrected",
          note="§6.1 defines beta < alpha as beta <= alpha with beta != alpha, so the term "
          "beta = alpha is missing: already alpha = 0 gives sigma_0 = 1 against the empty sum 0 "
          "(the counterexample found), and m = 1, n = 2, r = 1, alpha = 1 gives x1 + x2 against "
          "x2.  The sum must run over beta <= alpha."),
    claim("sigma/split-corrected", "sigma_alpha = sum_{beta <= alpha} sigma_beta(x^(1..r)) "
          "sigma_(alpha-beta)(x^(r+1..n))", S61, "after Izrek 20 (corrected)",
          "properties of sigma, line 3",
          PerDegree(_x(_b_split(False)), "m = 1, 2, 1 <= r < n, every |alpha| <= n (sigma_beta = 0 "
                    "for |beta| > r)", lo=2, hi=4, numeric_check=numeric_pairs(_n_split)),
          r"\sigma_\alpha=\sum_{\beta\le\alpha}\sigma_\beta(x^{(1)},\dots,x^{(r)})\sigma_{\alpha-\beta}"
          r"(x^{(r+1)},\dots,x^{(n)})", corrects=f"{KEY}:sigma/split"),
    claim("alg/modified-casteljau", "The modified de Casteljau algorithm returns "
          "B(p_n)(x^(1), .., x^(n))", S61, "algorithm", "§6.1, modified de Casteljau",
          PerDegree(_x(_b_casteljau), "symbolic B-coefficients and arguments; compared with the "
                    "blossom (6.3)-(6.4) of Izrek 20", lo=0, hi=4,
                    numeric_check=numeric_pairs(_n_casteljau)),
          r"c_\alpha=\sum_{i=1}^{m+1}\lambda_i^kc_{\alpha+e^i},\ |\alpha|=n-k;\quad c_0="
          r"\mathcal{B}(p_n)(x^{(1)},\dots,x^{(n)})", kind=Kind.ALGORITHM,
          uses=(f"{KEY}:thm20",), note="m = 1 for n <= 4, m = 2 for n <= 3, m = 3 for n <= 2."),
    claim("alg/standard", "Equal arguments: the modified algorithm is the standard de Casteljau "
          "algorithm, c_0 = p_n(x)", S61, "algorithm", "§6.1",
          PerDegree(_x(_b_standard), "symbolic B-coefficients, symbolic x", lo=0, hi=5,
                    numeric_check=numeric_pairs(_n_standard)),
          r"x^{(1)}=\dots=x^{(n)}=x\Rightarrow c_0=p_n(x)", kind=Kind.ALGORITHM),
    # §6.2
    claim("dirderiv", "Directional derivative: d/dt f(x + t(B - A))|_0 = (B - A) . grad f(x)", S62,
          "definition", "§6.2", PerDegree(_x(_b_dirderiv), "general polynomials f, m = 1..3", lo=0,
                                          hi=5),
          r"(D_{B-A}f)(x)=\frac{d}{dt}f(x+t(B-A))|_{t=0}=(B-A)\cdot\nabla f(x)",
          kind=Kind.DEFINITION, note="The printed equality of the two definitions, for polynomials."),
    claim("eq6.5", "(6.5) Delta_ij a_alpha := E_i a_alpha - E_j a_alpha", S62, "(6.5)", "§6.2",
          Facts(_f_eq65, "the difference operator on symbolic nets", lo=0, hi=4),
          r"\Delta_{ij}a_\alpha:=E_ia_\alpha-E_ja_\alpha", kind=Kind.DEFINITION,
          note="A definition: checked Delta_ij + Delta_jk = Delta_ik (so Delta_ii = 0, "
          "Delta_ji = -Delta_ij) on symbolic nets; the evaluator implements it."),
    claim("eq6.6/step", "Proof of Lema 2: D_ij p_n = (d/d lambda_i - d/d lambda_j) p_n", S62,
          "Lema 2, proof", "line 2",
          PerDegree(_x(_b_lemma2_step), "B-form with independent lambda, evaluated at lambda(x)", lo=1,
                    hi=5),
          r"(D_{ij}p_n)(x)=\left(\frac{\partial}{\partial\lambda_i}-\frac{\partial}{\partial"
          r"\lambda_j}\right)p_n(x)",
          note="The printed line 1, 'x_k = sum_l lambda_l x_l^k, k = 1..m+1', is (6.1) with v for "
          "x and k <= m (a typo); it is eq6.1."),
    claim("eq6.6", "Lema 2 (6.6): D_ij p_n = n sum_{|alpha|=n-1} Delta_ij c_alpha B_alpha(lambda)",
          S62, "Lema 2, (6.6)", "§6.2",
          PerDegree(_x(_b_lemma2), "symbolic B-coefficients on concrete simplices, all i != j", lo=1,
                    hi=5, numeric_check=numeric_pairs(_n_lemma2)),
          r"(D_{ij}p_n)(x)=n\sum_{|\alpha|=n-1}\Delta_{ij}c_\alpha B_\alpha(\lambda)",
          note="m = 1 for n <= 5, m = 2 for n <= 4, m = 3 for n <= 3; B_alpha of degree n - 1 with "
          "the corrected normalization."),
    claim("eq6.6/m1-general", "Lema 2 (6.6) for m = 1, all n: (d/d lambda_1 - d/d lambda_2) "
          "sum c_alpha B_alpha = n sum Delta_12 c_alpha B_alpha", S62, "Lema 2, (6.6)",
          "m = 1, barycentric form", EQ66_M1,
          r"\left(\frac{\partial}{\partial\lambda_1}-\frac{\partial}{\partial\lambda_2}\right)"
          r"\sum_{|\alpha|=n}c_\alpha B_\alpha(\lambda)=n\sum_{|\alpha|=n-1}\Delta_{12}c_\alpha "
          r"B_\alpha(\lambda)", expect=Verdict.PROVED_GENERAL, symbols={N: Natural(1)},
          numeric=_n_66(1), uses=(f"{KEY}:eq6.6/step",),
          note="The index shift of the printed proof, for all n >= 1 (sum algebra, independent "
          "lambda); with eq6.6/step (D_ij = d/d lambda_i - d/d lambda_j, checked for fixed n) this "
          "is (6.6).  The numeric check compares the blossom-based directional derivative with "
          "n sum Delta c B."),
    claim("eq6.6/m2-general", "Lema 2 (6.6) for m = 2, all n, every pair i != j", S62,
          "Lema 2, (6.6)", "m = 2, barycentric form",
          Argued(EQ66_M2, PerDegree(_x(_b_66_m2), "explicit sums for fixed n", lo=1, hi=6)),
          r"\left(\frac{\partial}{\partial\lambda_i}-\frac{\partial}{\partial\lambda_j}\right)"
          r"\sum_{|\alpha|=n}c_\alpha B_\alpha(\lambda)=n\sum_{|\alpha|=n-1}\Delta_{ij}c_\alpha "
          r"B_\alpha(\lambda)", expect=Verdict.PROVED_GENERAL, symbols={N: Natural(1)},
          numeric=_n_66(2), uses=(f"{KEY}:eq6.6/step",),
          note="Sums over c[i, j, n-i-j] with B_alpha = binom(n, i) binom(n-i, j) lambda^alpha, "
          "for (i, j) = (1, 2), (1, 3), (2, 3) (Delta_ji = -Delta_ij); all n >= 1."),
    claim("lemma3", "Lema 3: D^gamma p_n(x) = n!/(n-|gamma|)! sum_{eta <= gamma} binom(gamma, eta) "
          "(-1)^|gamma-eta| B(p_n)(x^(n-|eta|), (x+e^1)^eta_1, ..)", S62, "Lema 3", "§6.2",
          PerDegree(_x(_b_lemma3), "general p_n, symbolic x, every |gamma| <= n", lo=0, hi=4,
                    numeric_check=numeric_pairs(_n_lemma3)),
          r"D^\gamma p_n(x)=\frac{n!}{(n-|\gamma|)!}\sum_{\eta\le\gamma}\binom{\gamma}{\eta}"
          r"(-1)^{|\gamma-\eta|}\mathcal{B}(p_n)(x,\dots,x,x+e^1,\dots,x+e^m,\dots)",
          uses=(f"{KEY}:thm20",), note="m = 1 for n <= 4, m = 2 for n <= 3, m = 3 for n <= 2."),
    claim("eq6.7", "(6.7) standard simplex T; u = x + sum lambda_i e^i = lambda_0 x + sum "
          "lambda_i (x + e^i)", S62, "(6.7)", "proof of Lema 3",
          PerDegree(_x(_b_eq67), "symbolic x and lambda, m = 1..3", lo=0, hi=0),
          r"T:=\{\sum_{i=1}^m\lambda_ie^i:\lambda_i\ge0,\sum\lambda_i\le1\},\ u=\lambda_0x+\sum"
          r"\lambda_i(x+e^i)", note="The identity does not depend on n (checked once)."),
    claim("lemma3/step1", "Proof of Lema 3: p_n(u) = sum_{|alpha|=n} B(p_n)(x^alpha_1, "
          "(x+e^1)^alpha_2, ..) B_alpha(lambda) on x + T", S62, "Lema 3, proof", "B-form on x + T",
          PerDegree(_x(_b_lemma3_step1), "general p_n, symbolic x and lambda", lo=0, hi=4),
          r"p_n(u)=\sum_{|\alpha|=n}\mathcal{B}(p_n)(x,\dots,x+e^1,\dots)B_\alpha(\lambda)"),
    claim("lemma3/step2", "Proof of Lema 3: D^gamma p_n(x) = n!/(n-|gamma|)! Delta_21^gamma_1 .. "
          "Delta_(m+1)1^gamma_m c_(n-|gamma|, 0, .., 0)", S62, "Lema 3, proof", "line 1",
          PerDegree(_x(_b_lemma3_step2), "symbolic B-coefficients on x + T with symbolic x", lo=0,
                    hi=4),
          r"D^\gamma p_n(x)=\frac{n!}{(n-|\gamma|)!}\Delta_{21}^{\gamma_1}\cdots\Delta_{m+1,1}^"
          r"{\gamma_m}c_{(n-|\gamma|,0,\dots,0)}"),
    claim("lemma3/step3", "Proof of Lema 3: Delta_21^gamma_1 .. c = sum_{eta <= gamma} "
          "binom(gamma, eta) (-1)^|gamma-eta| c_(n-|eta|, eta)", S62, "Lema 3, proof", "line 2",
          PerDegree(_x(_b_lemma3_step3), "symbolic nets, m = 1..3", lo=0, hi=5),
          r"\Delta_{21}^{\gamma_1}\cdots c_{(n-|\gamma|,0,..)}=\sum_{\eta\le\gamma}\binom{\gamma}"
          r"{\eta}(-1)^{|\gamma-\eta|}c_{(n-|\eta|,\eta_1,\dots,\eta_m)}"),
    claim("eq6.8", "(6.8): C^r across K iff B(p_n)(x^(n-|beta|), (x+e^i)^beta_i) = B(q_n)(...) "
          "for |beta| <= r, x in K", S62, "(6.8)", "§6.2",
          SameSubspace(_pair_cases(_CR, _E68), "iff", "m = 1, 2; n <= 3 (4 for m = 1); 0 <= r <= n"),
          r"\mathcal{B}(p_n)(x,\dots,x,x+e^1,\dots)=\mathcal{B}(q_n)(x,\dots,x,x+e^1,\dots),\ "
          r"|\beta|\le r,\ x\in K", kind=Kind.EQUIVALENCE, uses=(f"{KEY}:lemma3",), note=CR_NOTE),
    claim("eq6.8/pbar", "(6.8) iff B(p_n)(x^(n-r), w^1..w^r) = B(q_n)(x^(n-r), w^1..w^r) for all w, "
          "x in K (p-bar_r = q-bar_r)", S62, "after (6.8)", "p-bar_r, q-bar_r",
          SameSubspace(_pair_cases(_E68_forms, _PB), "iff", "m = 1, 2; n <= 3 (4 for m = 1); r <= n"),
          r"\mathcal{B}(p_n)(x,\dots,x,w^1,\dots,w^r)=\mathcal{B}(q_n)(x,\dots,x,w^1,\dots,w^r)",
          kind=Kind.EQUIVALENCE, note="The two polynomials p-bar_r, q-bar_r on x + T have the "
          "(6.8) values as B-coefficients (Lema 1), hence are equal; encoded as the equality of "
          "the subspaces cut out by (6.8) and by the identity in w."),
    claim("thm21", "Izrek 21: F in C^r(T1 u T2) iff B(p_n)(v^(i_1..i_(n-r)), w^1..w^r) = "
          "B(q_n)(...) for all w, i_j in {1..k+1}", S62, "Izrek 21", "§6.2",
          SameSubspace(_pair_cases(_CR, _T21), "iff", "m = 1, 2 (k = 0, 1); n <= 3 (4 for m = 1); "
                       "r <= n"),
          r"F\in C^r\iff\mathcal{B}(p_n)(v^{i_1},\dots,v^{i_{n-r}},w^1,\dots,w^r)=\mathcal{B}(q_n)"
          r"(v^{i_1},\dots,w^r)", kind=Kind.EQUIVALENCE, note=CR_NOTE),
    claim("thm21/k0", "Izrek 21, k = 0: common vertex v^(1): C^r iff B(p_n)(v^(1) x (n-r), w) = "
          "B(q_n)(v^(1) x (n-r), w)", S62, "Izrek 21, k = 0", "special case",
          SameSubspace(_pair_cases(_CR, _T21, geoms=K0), "iff", "m = 1, 2; n <= 3; r <= n"),
          r"F\in C^r\iff\mathcal{B}(p_n)(v^{(1)},\dots,v^{(1)},w^1,\dots,w^r)=\mathcal{B}(q_n)"
          r"(v^{(1)},\dots,v^{(1)},w^1,\dots,w^r)", kind=Kind.EQUIVALENCE, note=CR_NOTE),
    claim("thm21/k=m-1", "Izrek 21, k = m - 1: C^r iff B(p_n)(x^(n-r), w) = B(q_n)(x^(n-r), w) for "
          "all w, x in K", S62, "Izrek 21, k = m - 1", "special case",
          SameSubspace(_pair_cases(_CR, _PB, geoms=KM1), "iff", "m = 1, 2; n <= 3; r <= n"),
          r"F\in C^r\iff\mathcal{B}(p_n)(x,\dots,x,w^1,\dots,w^r)=\mathcal{B}(q_n)(x,\dots,x,w^1,"
          r"\dots,w^r),\ x\in K", kind=Kind.EQUIVALENCE, note=CR_NOTE),
    claim("eq6.9/step1", "B(q_n)(x^(n-1), u^(m+1)) = sum_i lambda^0_i B(q_n)(x^(n-1), v^(i))", S62,
          "before (6.9)", "k = m - 1",
          PerDegree(_x(_b_eq69_step1), "symbolic q_n on T2, symbolic x", lo=1, hi=4,
                    numeric_check=numeric_pairs(_n_eq69_step1)),
          r"\mathcal{B}(q_n)(x,\dots,x,u^{(m+1)})=\sum_i\lambda_i^0\mathcal{B}(q_n)(x,\dots,x,"
          r"v^{(i)})"),
    claim("eq6.9/step2", "B(q_n)(x^(n-r), u^r) = sum_{|alpha|=r} B(q_n)(x^(n-r), v^alpha) "
          "B_alpha(lambda^0)", S62, "before (6.9)", "'Podobno lahko zapisemo', first equality",
          PerDegree(_x(_b_eq69_step2), "symbolic q_n on T2, symbolic x, 0 <= r <= n", lo=0, hi=4,
                    numeric_check=numeric_pairs(_n_eq69_step2)),
          r"\mathcal{B}(q_n)(x,\dots,x,u,\dots,u)=\sum_{|\alpha|=r}\mathcal{B}(q_n)(x,\dots,x,"
          r"v^{(1)},\dots)B_\alpha(\lambda^0)",
          note="B_alpha of degree r with the corrected normalization r!/alpha!."),
    claim("eq6.9/step3", "Under C^r: B(q_n)(x^(n-r), u^r) = sum_{|alpha|=r} B(p_n)(x^(n-r), "
          "v^alpha) B_alpha(lambda^0), x in K", S62, "before (6.9)", "second equality",
          SameSubspace(_pair_cases(_CR, _E69_x, geoms=KM1), "only-if", "m = 1, 2; n <= 3; r <= n"),
          r"\mathcal{B}(q_n)(x,..,x,u,..,u)=\sum_{|\alpha|=r}\mathcal{B}(p_n)(x,..,x,v^{(1)},..)"
          r"B_\alpha(\lambda^0)", kind=Kind.EQUIVALENCE, note=CR_NOTE),
    claim("eq6.9", "(6.9): under C^r, B(q_n)(v^(i_1..i_(n-r)), u^r) = sum_{|alpha|=r} "
          "B(p_n)(v^(i..), v^alpha) B_alpha(lambda^0)", S62, "(6.9)", "k = m - 1",
          SameSubspace(_pair_cases(_CR, _E69, geoms=KM1), "only-if", "m = 1, 2; n <= 3; r <= n"),
          r"\mathcal{B}(q_n)(v^{(i_1)},\dots,v^{(i_{n-r})},u^{(m+1)},\dots)=\sum_{|\alpha|=r}"
          r"\mathcal{B}(p_n)(v^{(i_1)},\dots,v^{(1)},\dots)B_\alpha(\lambda^0)",
          kind=Kind.EQUIVALENCE, note=CR_NOTE + "  As derived: C^r implies (6.9) (for one r it "
          "is not sufficient; see eq6.9/iff)."),
    claim("eq6.9/iff", "(6.9) for every order rho = 0..r iff C^r (the generalization of (5.23))",
          S62, "(6.9)", "remark after (6.9)",
          SameSubspace(_pair_cases(_CR, _E69_all, geoms=KM1), "iff", "m = 1, 2; n <= 3; r <= n"),
          r"F\in C^r\iff(6.9)\text{ for }\rho=0,\dots,r", kind=Kind.EQUIVALENCE, note=CR_NOTE),
    claim("thm22", "Izrek 22: K = T1 cap T2 a k-simplex: C^r iff the blossom conditions with "
          "u^(j) = sum lambda^j_i v^(i)", S62, "Izrek 22", "§6.2",
          SameSubspace(_pair_cases(_CR, _T22), "iff", "m = 1, 2 (k = 0, 1); n <= 3 (4 for m = 1); "
                       "r <= n"),
          r"\mathcal{B}(q_n)(v^{(i)},v^{(1)}{}^{\gamma_1},..,u^{(k+2)}{}^{\gamma_{k+2}},..)=\sum"
          r"\prod_jB_{\alpha(j)}(\lambda^j)\mathcal{B}(p_n)(v^{(i)},..)", kind=Kind.EQUIVALENCE,
          note=CR_NOTE + "  The printed statement is garbled; read as: for |gamma| = r (the only "
          "count giving n arguments), left arguments v^(i_1..i_(n-r)), v^(1..k+1) with "
          "multiplicities gamma_1..gamma_(k+1) and u^(k+2..m+1) with gamma_(k+2..m+1); on the right "
          "the multiplicity of v^(q) is gamma_q (q <= k+1, dropped in print) plus "
          "sum_j alpha^j_q, with |alpha(j)| = gamma_j."),
    claim("thm23/rings", "The rings L_k(T_0): every T_k in L_k is reached by a chain "
          "T_i in L_i, T_i cap T_(i+1) != 0", S62, "rings L_k", "before Izrek 23",
          Facts(_f_rings, "type-1 triangulation of [0,3]^2", lo=1, hi=3),
          r"L_k(T_0):=\{T:T\cap T'\neq\emptyset,\ T'\in L_{k-1}(T_0)\}\setminus L_{k-1}(T_0)",
          kind=Kind.DEFINITION,
          note="Read with T cap T' (the printed 'T cap T_0' leaves T' unused).  As printed, "
          "L_k removes only L_(k-1), so T_0 is in L_2(T_0); the rings condition is then trivial "
          "for it and the chain property still holds (checked)."),
    claim("thm23", "Izrek 23: s in S_n^r iff B_T and B_(T_k) satisfy the smoothness conditions on "
          "every ring k <= r_0 = floor(n/(n-r))", S62, "Izrek 23", "§6.2",
          SameSubspace(_thm23_cases, "iff", "m = 1 (4 intervals) and m = 2 (4 triangles of a "
                       "type-1 triangulation); n <= 3, 0 <= r < n", numeric_samples=2),
          r"\mathcal{B}_T(v^{1,1},..,v^{k,n-r},x^1,..,x^{n-k(n-r)})=\mathcal{B}_{T_k}(v^{1,1},..,"
          r"x^{n-k(n-r)})", kind=Kind.EQUIVALENCE,
          note="S_n^r is encoded as C^r (derivatives up to r) across the common face of every pair "
          "of pieces that meet; the rings conditions for every T, k <= r_0, T_k in L_k(T), every "
          "chain and every choice of vertices v^(i,.) in T_(i-1) cap T_i, x's symbolic."),
    claim("ex/m1-spline", "Example m = 1: s in S_n^(n-1) iff B_i(v^(i+1..i+k), w) = "
          "B_(i+k)(v^(i+1..i+k), w), 1 <= k <= n", S62, "Primer", "m = 1 after Izrek 23",
          SameSubspace(_m1_spline_cases, "iff", "knots 0, 1, 3, 4, 6; n <= 3"),
          r"\mathcal{B}_i(v^{(i+1)},\dots,v^{(i+k)},w_1,\dots,w_{n-k})=\mathcal{B}_{i+k}(v^{(i+1)},"
          r"\dots,v^{(i+k)},w_1,\dots,w_{n-k})", kind=Kind.EQUIVALENCE,
          note="The text states the 'only if'; the 'if' holds too (k = 1 is Izrek 21), so the iff "
          "is checked."),
    claim("ex/type1-S42", "Example m = 2, S_4^2 on a type-1 triangulation: B_T1(x,y,u,v) = "
          "B_T2(x,y,u,v), B_T1(y,y,v,v) = B_T3(y,y,v,v)", S62, "Primer", "Slika 6.1 (missing)",
          SameSubspace(_type1_cases, "only-if", "n = 4, r = 2 on five triangles", numeric_samples=1),
          r"\mathcal{B}_{T_1}(x,y,u,v)=\mathcal{B}_{T_2}(x,y,u,v),\ \mathcal{B}_{T_1}(y,y,v,v)="
          r"\mathcal{B}_{T_3}(y,y,v,v)", kind=Kind.EQUIVALENCE,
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
    "def/affine": (Verdict.UNKNOWN,
        "one fact compares two predicates ('definition <=> total degree <= 1'), and the degree "
        "test is not a comparison the kernel re-decides."),
    "quadform": (Verdict.UNKNOWN,
        "uniqueness is decided by SymPy's solve, not by comparisons the kernel re-decides."),
    "multiindex": (Verdict.UNKNOWN,
        "coefficients are extracted by SymPy's Poly and compared as numbers outside the kernel."),
    "simplex/volume": (Verdict.NUMERIC_ONLY,
        "the volume of the standard simplex is an iterated integral computed by SymPy; "
        "integrals are not in the kernel's language."),
    "eq6.1": (Verdict.NUMERIC_ONLY,
        "barycentric coordinates as volume ratios hold where the simplex is nondegenerate, a "
        "hypothesis the facts do not state to the kernel yet."),
    "bform/basis": (Verdict.UNKNOWN,
        "a basis by the rank of a coefficient matrix; the kernel has no rank certificate."),
    "thm20": (Verdict.NUMERIC_ONLY,
        "uniqueness by the injectivity of the diagonal map, decided by a count of symmetry "
        "classes outside the kernel."),
    "eq6.5": (Verdict.UNKNOWN,
        "one fact counts the numeric evaluator's entries, which is not a comparison the kernel "
        "re-decides."),
    "thm23/rings": (Verdict.UNKNOWN,
        "the rings of a triangulation are counted by an enumeration outside the kernel."),
})
