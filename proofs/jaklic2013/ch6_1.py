"""jaklic2013 §6.1: multi-indices, simplices, B-form, Lemma 1, Izrek 20."""

from __future__ import annotations

import random
from math import factorial

import mpmath
import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import Claim, Kind, Verdict, awaiting_kernel
from casteljau.numeric import simplex as nsx
from casteljau.strategies.per_degree import PerDegree, numeric_pairs
from casteljau.strategies.simplex import (
    Facts,
    binom_n,
    coords,
    diagonal,
    diagonal_injective,
    dpow,
    general_poly,
    is_multiaffine,
    is_symmetric,
    monomial_blossom,
    multi_indices,
    net,
    same,
    sbary,
    sbern,
    sblossom_at,
    sigma,
    spoly,
    svolume,
    taylor_blossom,
    taylor_coeffs,
)

from .ch6_common import (
    FIXED,
    NAT,
    S61,
    SIMPLEX,
    _args,
    _ms,
    _power_eval,
    _rand_net,
    _rand_power,
    _rand_pt,
    _x,
)
from .common import KEY, claim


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


CLAIMS: list[Claim] = [
    # §6.1
    claim(label="multiindex",
          title="Multi-index notation: |alpha|, alpha!, x^alpha, binom(n, alpha), "
                "binom(alpha, beta)", section=S61, printed="definitions", where="§6.1", kind=Kind.DEFINITION,
          statement=sp.Symbol("multiindex"),
          latex=r"\binom{n}{\alpha}=\frac{n!}{\alpha!(n-|\alpha|)!},\ \binom{\alpha}{\beta}="
                r"\prod_j\binom{\alpha_j}{\beta_j}", symbols=dict(NAT),
          strategy=Facts(_f_multiindex, "the generalized binomials as coefficients of (1 + x_1 + .. + x_m)^n "
                         "and of prod (1 + x_j)^alpha_j", lo=0, hi=5), expect=FIXED,
          note="A definition: the printed case formulas (0 outside the range) agree with the "
               "multinomial coefficients for m = 1..3, n <= 5."),
    claim(label="simplex/volume", title="vol<v^(1..m+1)> = det[1 v^(i)] / m!", section=S61,
          printed="volume formula", where="§6.1", kind=Kind.DEFINITION, statement=sp.Symbol("simplex/volume"),
          latex=r"\operatorname{vol}\langle v^{(1)},\dots,v^{(m+1)}\rangle=\frac{1}{m!}\det[1\ v^{(i)}]",
          symbols=dict(NAT),
          strategy=Facts(_f_volume, "symbolic vertices, m = 1..3", lo=1, hi=3,
                         numeric_check=numeric_pairs(_n_volume)), expect=FIXED,
          note="The printed determinant is the signed volume: equal to det(v^(i) - v^(1))/m! "
               "(symbolic vertices), and 1/m! = the iterated integral for the standard simplex, "
               "m = 1..3; the volume of an affine image is |det| times it (change of variables, cited)."),
    claim(label="eq6.1", title="Barycentric coordinates as volume ratios satisfy (6.1)", section=S61,
          printed="(6.1)", where="Lema 1, barycentric coordinates", statement=sp.Symbol("eq6.1"),
          latex=r"x=\sum_{i=1}^{m+1}\lambda_i v^{(i)},\quad\sum_{i=1}^{m+1}\lambda_i=1,\quad \lambda_i="
                r"\frac{\operatorname{vol}\langle\dots,x,\dots\rangle}{\operatorname{vol}T}",
          symbols=dict(NAT),
          strategy=Facts(_f_bary, "symbolic vertices and x, m = 1..3 (Cramer's rule)", lo=1, hi=3,
                         numeric_check=numeric_pairs(_n_bary)), expect=FIXED),
    claim(label="bform/bernstein",
          title="AS PRINTED: B_alpha(lambda) = n/alpha! lambda^alpha (partition of "
                "unity)", section=S61, printed="B-form", where="§6.1, Bernstein polynomials (printed twice)",
          statement=sp.Symbol("bform/bernstein"), latex=r"B_\alpha(\lambda)=\frac{n}{\alpha!}\lambda^\alpha",
          symbols=dict(NAT),
          strategy=PerDegree(_x(_b_bern_printed), "sum_{|alpha| = n} n/alpha! lambda^alpha = 1?", lo=0, hi=5,
                             numeric_check=numeric_pairs(_n_bern_printed)), expect=Verdict.REFUTED,
          corrected_by=f"{KEY}:bform/bernstein-corrected",
          note="As printed the B_alpha do not sum to 1: at n = 0 the sum is 0; in general it is "
               "(n/n!) (sum lambda)^n, = 1 only for n = 1, 2.  The correction n!/alpha! is the "
               "normalization of (3.1) and (5.8)."),
    claim(label="bform/bernstein-corrected",
          title="B_alpha(lambda) = n!/alpha! lambda^alpha: partition of "
                "unity", section=S61, printed="B-form (corrected)", where="§6.1",
          statement=sp.Symbol("bform/bernstein-corrected"),
          latex=r"B_\alpha(\lambda)=\frac{n!}{\alpha!}\lambda^\alpha,\ \sum_{|\alpha|=n}B_\alpha=1",
          symbols=dict(NAT),
          strategy=PerDegree(_x(_b_bern), "sum_{|alpha| = n} n!/alpha! lambda^alpha = (sum lambda)^n = 1",
                             lo=0, hi=5, numeric_check=numeric_pairs(_n_bern)), expect=FIXED,
          corrects=f"{KEY}:bform/bernstein"),
    claim(label="bform/basis", title="Every p_n in Pi_n(R^m) has a B-form sum c_alpha B_alpha(lambda)",
          section=S61, printed="B-form", where="§6.1", kind=Kind.CLASSIFICATION,
          statement=sp.Symbol("bform/basis"), latex=r"p_n(x)=\sum_{|\alpha|=n}c_\alpha B_\alpha(\lambda)",
          symbols=dict(NAT),
          strategy=Facts(_f_basis, "the B_alpha(lambda(x)) on a concrete simplex are a "
                         "basis of Pi_n(R^m) (exact rank)", lo=0, hi=5), expect=FIXED,
          note="With the corrected normalization (any nonzero scaling gives the same span)."),
    claim(label="lemma1", title="Lema 1: c_alpha = B(p_n)(v^(1) x alpha_1, ..., v^(m+1) x alpha_(m+1))",
          section=S61, printed="Lema 1", where="§6.1", statement=sp.Symbol("lemma1"),
          latex=r"c_\alpha=\mathcal{B}(p_n)(\underbrace{v^{(1)},\dots}_{\alpha_1},\dots,"
                r"\underbrace{v^{(m+1)},\dots}_{\alpha_{m+1}})", symbols=dict(NAT),
          strategy=PerDegree(_x(_b_lemma1), "symbolic B-coefficients on a concrete simplex; B(p_n) by "
                             "(6.3)-(6.4) evaluated at the vertices", lo=0, hi=5,
                             numeric_check=numeric_pairs(_n_lemma1)), expect=FIXED, uses=(f"{KEY}:thm20",),
          note="m = 1 for n <= 5, m = 2, 3 for n <= 3."),
    claim(label="lemma1/step2", title="Proof of Lema 1: p_n(x) = sum_i lambda_i B(p_n)(v^(i), x, .., x)",
          section=S61, printed="Lema 1, proof", where="line 2", statement=sp.Symbol("lemma1/step2"),
          latex=r"p_n(x)=\sum_{i=1}^{m+1}\lambda_i\mathcal{B}(p_n)(v^{(i)},x,\dots,x)", symbols=dict(NAT),
          strategy=PerDegree(_x(_b_lemma1_step2), "general p_n, symbolic x",
                            lo=1, hi=4), expect=FIXED),
    claim(label="lemma1/step3",
          title="Proof of Lema 1: p_n(x) = sum_i sum_j lambda_i lambda_j "
                "B(p_n)(v^(i), v^(j), x, .., x)", section=S61, printed="Lema 1, proof", where="line 3",
          statement=sp.Symbol("lemma1/step3"),
          latex=r"p_n(x)=\sum_{i,j}\lambda_i\lambda_j\mathcal{B}(p_n)(v^{(i)},v^{(j)},x,\dots,x)",
          symbols=dict(NAT), strategy=PerDegree(_x(_b_lemma1_step3), "general p_n, symbolic x", lo=2, hi=4),
          expect=FIXED),
    claim(label="lemma1/final",
          title="Proof of Lema 1: p_n(x) = sum_{|alpha|=n} B(p_n)(v^alpha) B_alpha(lambda)", section=S61,
          printed="Lema 1, proof", where="last line", statement=sp.Symbol("lemma1/final"),
          latex=r"p_n(x)=\sum_{|\alpha|=n}\mathcal{B}(p_n)(v^{(1)}{}^{\alpha_1},\dots)B_\alpha(\lambda)",
          symbols=dict(NAT),
          strategy=PerDegree(_x(_b_lemma1_final), "general p_n, symbolic x", lo=0, hi=4,
                             numeric_check=numeric_pairs(_n_lemma1_final)), expect=FIXED,
          note="With B_alpha = n!/alpha! lambda^alpha (the corrected normalization)."),
    claim(label="thm20/m1-sigma", title="Izrek 20, m = 1: sigma_k(x, .., x) = binom(n, k) x^k", section=S61,
          printed="proof of Izrek 20", where="m = 1", statement=sp.Symbol("thm20/m1-sigma"),
          latex=r"\sigma_k(x,\dots,x)=\binom{n}{k}x^k", symbols=dict(NAT),
          strategy=PerDegree(_x(_b_m1_sigma), "elementary symmetric functions of n equal arguments", lo=0,
                             hi=6,
                             numeric_check=numeric_pairs(_n_m1_sigma)), expect=FIXED),
    claim(label="thm20/m1-taylor", title="Izrek 20, m = 1: p_n(x) = sum_j D^j p_n(0)/j! x^j", section=S61,
          printed="proof of Izrek 20", where="m = 1", statement=sp.Symbol("thm20/m1-taylor"),
          latex=r"p_n(x)=\sum_{j=0}^n\frac{1}{j!}D^jp_n(0)x^j", symbols=dict(NAT),
          strategy=PerDegree(_x(_b_m1_taylor), "general p_n", lo=0, hi=6), expect=FIXED),
    claim(label="thm20/m1-blossom",
          title="Izrek 20, m = 1: B(p_n) = sum_j D^j p_n(0)/j! binom(n,j)^-1 sigma_j", section=S61,
          printed="proof of Izrek 20", where="m = 1", statement=sp.Symbol("thm20/m1-blossom"),
          latex=r"\mathcal{B}(p_n)(u_1,\dots,u_n)=\sum_{j=0}^n\frac{D^jp_n(0)}{j!}\binom{n}{j}^{-1}"
                r"\sigma_j(u_1,\dots,u_n)", symbols=dict(NAT),
          strategy=Facts(_f_m1_blossom, "symmetric, n-affine, diagonal p_n (general p_n)", lo=0, hi=6,
                         kernel=True), expect=FIXED),
    claim(label="eq6.2", title="(6.2) elementary symmetric functions in several variables", section=S61,
          printed="(6.2)", where="proof of Izrek 20", kind=Kind.DEFINITION, statement=sp.Symbol("eq6.2"),
          latex=r"\sigma_\gamma(x^{(1)},\dots,x^{(n)})=\sum_{e^{i_1}+\dots+e^{i_n}=\gamma}(x^{(1)})^{e^{i_1}}"
                r"\cdots(x^{(n)})^{e^{i_n}}", symbols=dict(NAT),
          strategy=Facts(_f_eq62, "each sigma_gamma is symmetric and n-affine, m = 1..3",
                         lo=0, hi=5, kernel=True), expect=FIXED,
          note="A definition (the sum over i_1..i_n in {0..m} with e^0 = 0); checked to be "
               "symmetric and n-affine, which the construction needs."),
    claim(label="eq6.3",
          title="(6.3) Taylor expansion p_n(x) = sum_{|gamma|<=n} D^gamma p_n(0)/gamma! x^gamma", section=S61,
          printed="(6.3)", where="proof of Izrek 20", statement=sp.Symbol("eq6.3"),
          latex=r"p_n(x)=\sum_{|\gamma|\le n}\frac{1}{\gamma!}D^\gamma p_n(0)x^\gamma", symbols=dict(NAT),
          strategy=PerDegree(_x(_b_eq63), "general p_n, m = 1..3", lo=0, hi=5), expect=FIXED),
    claim(label="eq6.4", title="(6.4) blossom of a monomial: B(x^gamma) = binom(n, gamma)^-1 sigma_gamma",
          section=S61, printed="(6.4)", where="proof of Izrek 20", statement=sp.Symbol("eq6.4"),
          latex=r"\mathcal{B}(x^\gamma)(x^{(1)},\dots,x^{(n)})=\binom{n}{\gamma}^{-1}\sigma_\gamma",
          symbols=dict(NAT),
          strategy=Facts(_f_eq64, "symmetric, n-affine, diagonal x^gamma; "
                         "m = 1..3", lo=0, hi=5,
                         numeric_check=numeric_pairs(_n_eq64), kernel=True), expect=FIXED),
    claim(label="thm20",
          title="Izrek 20: every p_n has a unique symmetric n-affine blossom with the diagonal "
                "property", section=S61, printed="Izrek 20", where="§6.1", kind=Kind.EQUIVALENCE,
          statement=sp.Symbol("thm20"),
          latex=r"\exists!\ \mathcal{B}(p_n)\ \text{symmetric, } n\text{-affine, }\mathcal{B}(p_n)(x,\dots,x)"
                r"=p_n(x)", symbols=dict(NAT),
          strategy=Facts(_f_thm20, "existence by (6.3)-(6.4); uniqueness: the diagonal map is injective on "
                         "symmetric n-affine functions (exact linear algebra)", lo=0, hi=5,
                         numeric_check=numeric_pairs(_n_thm20)), expect=FIXED,
          uses=(f"{KEY}:eq6.3", f"{KEY}:eq6.4"),
          note="m = 1, 2, 3 and n <= 5 (capped by max_n).  Uniqueness: a multi-affine polynomial "
               "is a combination of prod_k x^(k)_(s_k); symmetry = constant coefficients on the "
               "S_n-classes of label tuples; the classes have distinct diagonal monomials, so "
               "diagonal 0 forces 0."),
    claim(label="sigma/diagonal", title="sigma_alpha(x, .., x) = binom(n, alpha) x^alpha", section=S61,
          printed="after Izrek 20", where="properties of sigma, line 1",
          statement=sp.Symbol("sigma/diagonal"), latex=r"\sigma_\alpha(x,\dots,x)=\binom{n}{\alpha}x^\alpha",
          symbols=dict(NAT),
          strategy=PerDegree(_x(_b_sigma_diag), "m = 1..3, every |alpha| <= n", lo=0, hi=5,
                             numeric_check=numeric_pairs(_n_sigma_diag)), expect=FIXED,
          note="Index-general it is a count of sequences (a multinomial coefficient); not proved "
               "for all n here."),
    claim(label="sigma/homogeneous", title="sigma_alpha(t x^(1), .., t x^(n)) = t^|alpha| sigma_alpha",
          section=S61, printed="after Izrek 20", where="properties of sigma, line 2",
          statement=sp.Symbol("sigma/homogeneous"),
          latex=r"\sigma_\alpha(tx^{(1)},\dots,tx^{(n)})=t^{|\alpha|}\sigma_\alpha(x^{(1)},\dots,x^{(n)})",
          symbols=dict(NAT),
          strategy=PerDegree(_x(_b_sigma_hom), "m = 1..3, every |alpha| <= n", lo=0, hi=5,
                             numeric_check=numeric_pairs(_n_sigma)), expect=FIXED),
    claim(label="sigma/split",
          title="AS PRINTED: sigma_alpha(x^(1..n)) = sum_{beta < alpha} "
                "sigma_beta(x^(1..r)) sigma_(alpha-beta)(x^(r+1..n))", section=S61, printed="after Izrek 20",
          where="properties of sigma, line 3", statement=sp.Symbol("sigma/split"),
          latex=r"\sigma_\alpha(x^{(1)},\dots,x^{(n)})=\sum_{\beta<\alpha}\sigma_\beta(x^{(1)},\dots,"
                r"x^{(r)})\sigma_{\alpha-\beta}(x^{(r+1)},\dots,x^{(n)})", symbols=dict(NAT),
          strategy=PerDegree(_x(_b_split(True)), "the sum over beta < alpha (strict, as defined in §6.1)",
                             lo=2, hi=4, numeric_check=numeric_pairs(_n_split_printed)),
          expect=Verdict.REFUTED, corrected_by=f"{KEY}:sigma/split-corrected",
          note="§6.1 defines beta < alpha as beta <= alpha with beta != alpha, so the term "
               "beta = alpha is missing: already alpha = 0 gives sigma_0 = 1 against the empty sum 0 "
               "(the counterexample found), and m = 1, n = 2, r = 1, alpha = 1 gives x1 + x2 against "
               "x2.  The sum must run over beta <= alpha."),
    claim(label="sigma/split-corrected",
          title="sigma_alpha = sum_{beta <= alpha} sigma_beta(x^(1..r)) "
                "sigma_(alpha-beta)(x^(r+1..n))", section=S61, printed="after Izrek 20 (corrected)",
          where="properties of sigma, line 3", statement=sp.Symbol("sigma/split-corrected"),
          latex=r"\sigma_\alpha=\sum_{\beta\le\alpha}\sigma_\beta(x^{(1)},\dots,x^{(r)})\sigma_{\alpha-\beta}"
                r"(x^{(r+1)},\dots,x^{(n)})", symbols=dict(NAT),
          strategy=PerDegree(_x(_b_split(False)), "m = 1, 2, 1 <= r < n, every |alpha| <= n (sigma_beta = 0 "
                             "for |beta| > r)", lo=2, hi=4, numeric_check=numeric_pairs(_n_split)),
          expect=FIXED, corrects=f"{KEY}:sigma/split"),
    claim(label="alg/modified-casteljau",
          title="The modified de Casteljau algorithm returns "
                "B(p_n)(x^(1), .., x^(n))", section=S61, printed="algorithm",
          where="§6.1, modified de Casteljau", kind=Kind.ALGORITHM,
          statement=sp.Symbol("alg/modified-casteljau"),
          latex=r"c_\alpha=\sum_{i=1}^{m+1}\lambda_i^kc_{\alpha+e^i},\ |\alpha|=n-k;\quad c_0="
                r"\mathcal{B}(p_n)(x^{(1)},\dots,x^{(n)})", symbols=dict(NAT),
          strategy=PerDegree(_x(_b_casteljau), "symbolic B-coefficients and arguments; compared with the "
                             "blossom (6.3)-(6.4) of Izrek 20", lo=0, hi=4,
                             numeric_check=numeric_pairs(_n_casteljau)), expect=FIXED, uses=(f"{KEY}:thm20",),
          note="m = 1 for n <= 4, m = 2 for n <= 3, m = 3 for n <= 2."),
    claim(label="alg/standard",
          title="Equal arguments: the modified algorithm is the standard de Casteljau "
                "algorithm, c_0 = p_n(x)", section=S61, printed="algorithm", where="§6.1",
          kind=Kind.ALGORITHM, statement=sp.Symbol("alg/standard"),
          latex=r"x^{(1)}=\dots=x^{(n)}=x\Rightarrow c_0=p_n(x)", symbols=dict(NAT),
          strategy=PerDegree(_x(_b_standard), "symbolic B-coefficients, symbolic x", lo=0, hi=5,
                             numeric_check=numeric_pairs(_n_standard)), expect=FIXED),
]


# claims whose argument the kernel cannot check yet: the verdict the kernel gives (an
# earlier prover's proof stays in the record as untrusted evidence)
CLAIMS = awaiting_kernel(CLAIMS, {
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
})
