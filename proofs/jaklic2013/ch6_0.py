"""jaklic2013 §6: definitions, the example, the quadratic-form analogy."""

from __future__ import annotations

import random

import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import Claim, Kind, Verdict, awaiting_kernel
from casteljau.numeric import simplex as nsx
from casteljau.strategies.per_degree import numeric_pairs
from casteljau.strategies.simplex import (
    Facts,
    affine_degree,
    coords,
    diagonal,
    forms,
    is_affine,
    is_multiaffine,
    is_symmetric,
    same,
    taylor_blossom,
)

from .ch6_common import FIXED, NAT, S6, _rand_pt
from .common import claim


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


CLAIMS: list[Claim] = [
    claim(label="def/affine", title="Affine functions: f(sum u_i x_i) = sum u_i f(x_i) for sum u_i = 1",
          section=S6, printed="definition", where="§6 intro", kind=Kind.DEFINITION,
          statement=sp.Symbol("def/affine"),
          latex=r"f\left(\sum_i u_i x_i\right)=\sum_i u_i f(x_i),\ \sum_i u_i=1", symbols=dict(NAT),
          strategy=Facts(_f_affine, "the printed definition as an executable "
                         "predicate on polynomials of R^m", lo=1, hi=3), expect=FIXED,
          note="A definition: the predicate (two-point affine combinations with symbolic points "
               "and weight; the general sum follows by induction) accepts a_0 + a.x and rejects x_1^2, "
               "x_1 x_2 for m = 1..3, and agrees with 'total degree <= 1' there."),
    claim(label="def/multiaffine", title="Multi-affine: affine in each argument", section=S6,
          printed="definition", where="§6 intro", kind=Kind.DEFINITION,
          statement=sp.Symbol("def/multiaffine"), latex=r"f \text{ affine in each argument}",
          symbols=dict(NAT),
          strategy=Facts(_f_multiaffine, "multi-affinity as an executable predicate", lo=2, hi=2,
                             kernel=True), expect=FIXED,
          note="A definition: the printed B(p2) is accepted; u1^2 u2 and u1 v1 are rejected."),
    claim(label="def/symmetric", title="Symmetric: invariant under permutations of the arguments", section=S6,
          printed="definition", where="§6 intro", kind=Kind.DEFINITION, statement=sp.Symbol("def/symmetric"),
          latex=r"f(x_{\pi(1)},\dots,x_{\pi(n)})=f(x_1,\dots,x_n)", symbols=dict(NAT),
          strategy=Facts(_f_symmetric, "symmetry as an executable predicate "
                         "(adjacent transpositions generate S_n)", lo=2, hi=2,
                         kernel=True), expect=FIXED,
          note="A definition: the printed B(p2) is accepted, u1 v2 rejected."),
    claim(label="ex/p2-blossom", title="Example: the blossom of p2(x, y) = a0 + a1 x + ... + a5 y^2",
          section=S6, printed="Primer", where="§6 intro, B(p2)((u1,v1),(u2,v2))",
          statement=sp.Symbol("ex/p2-blossom"),
          latex=r"\mathcal{B}(p_2)((u_1,v_1),(u_2,v_2))=a_0+a_1\frac{u_1+u_2}{2}+a_2\frac{v_1+v_2}{2}"
                r"+a_3u_1u_2+a_4\frac{u_1v_2+u_2v_1}{2}+a_5v_1v_2", symbols=dict(NAT),
          strategy=Facts(_f_p2, "the printed formula is symmetric, 2-affine, has diagonal p2 and equals the "
                         "construction (6.3)-(6.4)", lo=2, hi=2, numeric_check=numeric_pairs(_n_p2),
                         kernel=True), expect=FIXED),
    claim(label="quadform", title="Quadratic forms: F(v) = f(v, v) for a unique symmetric bilinear f",
          section=S6, printed="analogy", where="§6 intro, quadratic and bilinear forms",
          statement=sp.Symbol("quadform"), latex=r"F(v)=f(v,v),\ v\in W", symbols=dict(NAT),
          strategy=Facts(_f_quadform, "W = R^d, d = 1..3, F(v) = v^T A v with symbolic A", lo=1, hi=3),
          expect=FIXED,
          note="Checked for W = R^1, R^2, R^3: f(v, w) = v^T (A + A^T)/2 w "
               "is symmetric, bilinear, f(v, v) = F(v), and the symmetric matrix with v^T S v = F(v) is "
               "unique (exact linear solve)."),
]


# claims whose argument the kernel cannot check yet: the verdict the kernel gives (an
# earlier prover's proof stays in the record as untrusted evidence)
CLAIMS = awaiting_kernel(CLAIMS, {
    "def/affine": (Verdict.UNKNOWN,
        "one fact compares two predicates ('definition <=> total degree <= 1'), and the degree "
        "test is not a comparison the kernel re-decides."),
    "quadform": (Verdict.UNKNOWN,
        "uniqueness is decided by SymPy's solve, not by comparisons the kernel re-decides."),
})
