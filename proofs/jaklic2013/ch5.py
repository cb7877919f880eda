r"""jaklic2013 Poglavje 5: triangular Bézier patches (§5.1-§5.10, (5.1)-(5.30), Izrek 16-19).

Claims, in the order of the text:

§5.1 ``eq5.1`` (unique barycentric coordinates), ``eq5.1/sign`` (AS PRINTED: refuted at the
boundary), ``eq5.1/sign-corrected``, ``fig5.1``, ``eq5.2``, ``bary/affine/step1``,
``bary/affine/step2``, ``bary/affine/step3``, ``bary/affine``, ``eq5.3``, ``eq5.3/affine-map``;
§5.2 ``tri/scheme-n4``, ``tri/dimPn``, ``eq5.4``, ``tri/affine``, ``tri/param-affine``,
``tri/convex-hull``, ``tri/boundary-curves``, ``tri/boundary-curves/casteljau``;
§5.3 ``tri/blossom/symmetric``, ``tri/blossom/multiaffine``, ``tri/blossom/diagonal``,
``thm16``, ``thm16/step1``, ``eq5.6`` (AS PRINTED with ``e_2^<i>``: refuted),
``eq5.6-corrected``, ``eq5.7``;
§5.4 ``eq5.8``, ``thm17``, ``thm17/step1``, ``thm17/step2``, ``thm17/step3``, ``thm18/base``,
``thm18/step3``, ``thm18/step4``, ``thm18``, ``eq5.11``, ``eq5.12``;
§5.5 ``eq5.13``, ``tri/partial/line1``, ``tri/partial/line2``, ``tri/partial/line3``,
``tri/partial/v``, ``tri/partial/w``, ``eq5.14``, ``eq5.15``, ``eq5.16``, ``eq5.17``,
``eq5.18``, ``eq5.19/step``, ``eq5.19``, ``eq5.20/swap``, ``eq5.20``, ``eq5.20/r1``,
``tri/tangent-plane``, ``tri/tangent-plane/corner``, ``eq5.21/edge``, ``eq5.21``,
``eq5.21/rows``;
§5.6 ``eq5.22``, ``eq5.22/casteljau``, ``eq5.22/edge``, ``tri/extension/extrapolation``,
``tri/subdivision``, ``tri/subdivision/convex``, ``tri/subdivision/convergence`` (numeric);
§5.7 ``eq5.23/only-if``, ``eq5.23/if``, ``eq5.23/C0``, ``eq5.23/C1``, ``tri/C1/coplanar``,
``tri/C1/coplanar-insufficient``;
§5.8 ``eq5.24``, ``thm19/step``, ``thm19``, ``thm19/convex``, ``thm19/convergence`` (numeric);
§5.9 ``tri/linear-precision/step``, ``tri/linear-precision``, ``eq5.26``;
§5.10 ``eq5.27``, ``eq5.27/convex``, ``eq5.27/affine``, ``eq5.28``, ``eq5.28/levels``,
``tri/weight-points``, ``tri/n2/p-on-segments`` (AS PRINTED: refuted),
``tri/n2/p-on-segments-corrected``, ``tri/n2/arbitrary-q``, ``eq5.29``, ``eq5.30`` (AS PRINTED
without binomials: refuted), ``eq5.30-corrected``.

General proofs use sums over ``b[i, j, k]`` with ``k = n - i - j`` and the triangular Bernstein
polynomial ``B^n_{ijk} = binom(n, i) binom(n-i, j) u^i v^j w^k`` (the zero convention of (5.8):
a binomial with an out-of-range lower index is 0); ``u, v, w`` are independent (homogeneous
form), which is how (5.4) and (5.8) read, and ``u + v + w = 1`` enters only where the text uses
it (then as a relation, Groebner basis).  Fixed-degree claims build both sides with one scalar
symbol per control point.  The numeric encodings use only mpmath, fractions and
:mod:`casteljau.numeric` (``casteljau.numeric.triangular``).
"""

from __future__ import annotations

import random
from fractions import Fraction
from math import comb, factorial
from typing import Any

import mpmath
import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import Claim, IndexRange, Kind, Natural, Real, Triangle, Verdict, awaiting_kernel
from casteljau.model.outcome import NumericOutcome
from casteljau.numeric import triangular as tr
from casteljau.strategies.core import N, Nonnegative, PolyIdentity, Simplex, SumIdentity, TermIdentity
from casteljau.strategies.numcheck import tolerance
from casteljau.strategies.per_degree import NumericOnly, PerDegree, numeric_pairs
from casteljau.strategies.rational import AllOf, Argued, Deduction
from casteljau.strategies.triangular import (
    RowSpaces,
    Witness,
    keys,
    sB,
    sbez,
    sblossom,
    slevels,
    snet,
)
from casteljau.symbolic.functions import binom
from casteljau.symbolic.linear import LinearDomain
from casteljau.symbolic.sums import differentiate

from .common import KEY, b, i, j, n, r, src, t, u, v, w

__all__ = ["CLAIMS"]

S51, S52, S53, S54, S55 = "5.1", "5.2", "5.3", "5.4", "5.5"
S56, S57, S58, S59, S510 = "5.6", "5.7", "5.8", "5.9", "5.10"
d, e, f = sp.symbols("d e f", real=True)  # a direction d = (d, e, f)
l1, l2, s_ = sp.symbols("l1 l2 s", integer=True)
U3 = (u, v, w)
U1 = (u, v, 1 - u - v)  # on u + v + w = 1
TRI_UV = {(u, v): Triangle()}  # the instances' (u, v): a point of the triangle
DIR = (d, e, -d - e)  # a direction, d + e + f = 0
E = ((1, 0, 0), (0, 1, 0), (0, 0, 1))
NAT = {n: Natural(0)}
HOM = (u, v, w)  # independent parameters (homogeneous form); nonzero where a power u^(i-1) occurs


def claim(
    label: str,
    title: str,
    section: str,
    printed: str,
    where: str,
    statement: Any,
    strategy: Any,
    expect: Verdict = Verdict.PROVED_FIXED,
    kind: Kind = Kind.IDENTITY,
    symbols: dict | None = None,
    numeric: Any = None,
    **kw: Any,
) -> Claim:
    return Claim(
        id=f"{KEY}:{label}",
        title=title,
        source=src(section, printed, where),
        kind=kind,
        statement=statement,
        symbols=symbols if symbols is not None else dict(NAT),
        strategy=strategy,
        numeric=numeric,
        expect=expect,
        **kw,
    )


def eq(a: Any, c: Any) -> sp.Eq:
    return sp.Eq(sp.sympify(a), sp.sympify(c), evaluate=False)


def sym(text: str) -> sp.Symbol:
    """A printed object as a symbol (for statements stated in words or with multi-indices)."""
    return sp.Symbol(text)


# -- general (symbolic n) building blocks ---------------------------------------------------


def TB(m: Any, a: Any, c: Any, X: tuple = U3) -> sp.Expr:
    """B^m_{a, c, m-a-c}(X) with the zero convention."""
    return binom(m, a) * binom(m - a, c) * X[0] ** a * X[1] ** c * X[2] ** (m - a - c)


def XTB(q: int, m: Any, a: Any, c: Any, X: tuple = U3) -> sp.Expr:
    """X_q * B^m_{a, c, m-a-c}(X) with the factor X_q absorbed into its power (so that no
    negative power occurs where the zero convention kills the term)."""
    ex = [a, c, m - a - c]
    ex[q] = ex[q] + 1
    return binom(m, a) * binom(m - a, c) * X[0] ** ex[0] * X[1] ** ex[1] * X[2] ** ex[2]


def S2(term: sp.Expr, m: Any, a: sp.Symbol = i, c: sp.Symbol = j) -> sp.Sum:
    """sum_{|(a, c, m-a-c)| = m} term."""
    return sp.Sum(sp.Sum(term, (c, 0, m - a)), (a, 0, m))


PATCH = S2(b[i, j, n - i - j] * TB(n, i, j), n)  # (5.11)
NPOS = LinearDomain((N,), [N - 1])  # n >= 1


# -- numeric helpers (mpmath, fractions and casteljau.numeric only) -------------------------


def fr(rng: random.Random, lo: int = -9, hi: int = 9, den: int = 13) -> Fraction:
    return Fraction(rng.randint(lo * den, hi * den), den)


def nnet(rng: random.Random, deg: int, dim: int = 3) -> dict:
    return {key: tuple(fr(rng) for _ in range(dim)) for key in tr.multi_indices(deg)}


def nbary(rng: random.Random, total: int = 1, spread: int = 1) -> tuple[Fraction, ...]:
    a, c = fr(rng, -spread, 1 + spread, 37), fr(rng, -spread, 1 + spread, 41)
    return (a, c, total - a - c)


def ninside(rng: random.Random) -> tuple[Fraction, ...]:
    a, c = Fraction(rng.randint(1, 40), 97), Fraction(rng.randint(1, 40), 97)
    return (a, c, 1 - a - c)


def nweights(rng: random.Random, deg: int) -> dict:
    return {key: Fraction(rng.randint(1, 60), rng.randint(1, 9)) for key in tr.multi_indices(deg)}


def mp(x: Any) -> mpmath.mpf:
    return nm.to_mpf(x)


def nsum(points: list, coeffs: list) -> tuple:
    dim = len(points[0])
    return tuple(
        mpmath.fsum(mp(c) * mp(p[q]) for c, p in zip(coeffs, points, strict=True)) for q in range(dim)
    )


def nbern_sum(net: dict, U: tuple) -> tuple:
    """sum b_i B_i(U) written out here with the printed multinomial (5.8)."""
    keys_ = list(net)
    return nsum(
        [net[key] for key in keys_],
        [
            mpmath.mpf(factorial(sum(key)))
            / (factorial(key[0]) * factorial(key[1]) * factorial(key[2]))
            * mp(U[0]) ** key[0]
            * mp(U[1]) ** key[1]
            * mp(U[2]) ** key[2]
            for key in keys_
        ],
    )


def along(U: tuple, D: tuple, x: Any) -> list:
    return [mp(a) + x * mp(c) for a, c in zip(U, D, strict=True)]


def ndiff_dir(net: dict, U: tuple, D: tuple, order: int) -> tuple:
    """d^order/dt^order b(U + t D) at t = 0 (mpmath.diff of the Bernstein sum; independent of
    the blossom formulas being checked)."""
    return tr.directional_derivative_taylor(net, U, D, order)


def flat(p: Any) -> list:
    return list(p) if isinstance(p, (tuple, list)) else [p]


def check_all(trials: Any, count: int = 12, method: str = "mpmath") -> Any:
    return numeric_pairs(trials, count=count, method=method)


def bool_check(trial: Any, count: int = 30, method: str = "mpmath") -> Any:
    """A numeric experiment ``trial(rng) -> message or ''`` (ok iff no message)."""

    def check(digits: int, seed: int) -> NumericOutcome:
        rng = random.Random(seed)
        bad: list[str] = []
        with mpmath.workdps(digits):
            for _ in range(count):
                msg = trial(rng)
                if msg:
                    bad.append(msg)
        return NumericOutcome(
            ok=not bad,
            digits=digits,
            max_error=mpmath.mpf(len(bad)),
            points=count,
            tolerance=tolerance(digits),
            method=method,
            worst={"violations": bad[:3]} if bad else None,
        )

    return check


def srng(S: Any) -> random.Random:
    """A generator seeded by a numeric sample (for the extra random data of a sample)."""
    return random.Random(repr(sorted((k, str(x)) for k, x in S.exact.items())))


# == 5.1 barycentric coordinates ============================================================

ax, ay, bx, by, cx, cy, px, py = sp.symbols("a_x a_y b_x b_y c_x c_y p_x p_y", real=True)
PLANE = (ax, ay, bx, by, cx, cy)


def pl(P: tuple, Q: tuple, R: tuple) -> sp.Expr:
    """pl(P, Q, R): the signed area of a triangle in the plane."""
    return ((Q[0] - P[0]) * (R[1] - P[1]) - (R[0] - P[0]) * (Q[1] - P[1])) / 2


A_, B_, C_, P_ = (ax, ay), (bx, by), (cx, cy), (px, py)
DET51 = sp.Matrix([[ax, bx, cx], [ay, by, cy], [1, 1, 1]]).det()
EQ51 = PolyIdentity(DET51, 2 * pl(A_, B_, C_), PLANE)
BARY = (pl(P_, B_, C_) / pl(A_, B_, C_), pl(A_, P_, C_) / pl(A_, B_, C_), pl(A_, B_, P_) / pl(A_, B_, C_))
NONDEGENERATE = (pl(A_, B_, C_),)  # the triangle a, b, c is not degenerate (§5.1)
REAL_PTS = {s: Real() for s in (*PLANE, px, py)}


def _num51(S: Any) -> tuple:
    a, b_, c = (S.a_x, S.a_y), (S.b_x, S.b_y), (S.c_x, S.c_y)
    M = mpmath.matrix([[a[0], b_[0], c[0]], [a[1], b_[1], c[1]], [1, 1, 1]])
    return mpmath.det(M), 2 * tr.area(a, b_, c)


def _num52(S: Any) -> tuple:
    a, b_, c, p = (S.a_x, S.a_y), (S.b_x, S.b_y), (S.c_x, S.c_y), (S.p_x, S.p_y)
    uu, vv, ww = tr.barycentric(p, a, b_, c)
    return (
        (uu * a[0] + vv * b_[0] + ww * c[0], uu * a[1] + vv * b_[1] + ww * c[1], uu + vv + ww),
        (p[0], p[1], mpmath.mpf(1)),
    )


def _orient(P: tuple, Q: tuple, R: tuple) -> int:
    x = (mp(Q[0]) - mp(P[0])) * (mp(R[1]) - mp(P[1])) - (mp(R[0]) - mp(P[0])) * (mp(Q[1]) - mp(P[1]))
    return 0 if x == 0 else (1 if x > 0 else -1)


def _classify(p: tuple, a: tuple, b_: tuple, c: tuple) -> str:
    """Half-plane test (independent of (5.2)): 'open', 'boundary' or 'outside'."""
    signs = [
        _orient(p, b_, c) * _orient(a, b_, c),
        _orient(a, p, c) * _orient(a, b_, c),
        _orient(a, b_, p) * _orient(a, b_, c),
    ]
    if min(signs) < 0:
        return "outside"
    return "open" if min(signs) > 0 else "tri/boundary-curves"


def _sample_point(rng: random.Random, a: tuple, b_: tuple, c: tuple) -> tuple:
    kind = rng.randint(0, 3)
    if kind == 0:
        return [a, b_, c][rng.randint(0, 2)]
    lam = nbary(rng, spread=0 if kind == 1 else 2)
    if kind == 2:  # on an edge
        q = Fraction(rng.randint(0, 12), 12)
        lam = [(q, 1 - q, 0), (0, q, 1 - q), (q, 0, 1 - q)][rng.randint(0, 2)]
    return tuple(lam[0] * a[m] + lam[1] * b_[m] + lam[2] * c[m] for m in range(2))


def _tri(rng: random.Random) -> tuple:
    while True:
        a, b_, c = ((fr(rng), fr(rng)) for _ in range(3))
        if (b_[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b_[1] - a[1]) != 0:
            return a, b_, c


def _sign_trial(printed: bool) -> Any:
    def trial(rng: random.Random) -> str:
        a, b_, c = _tri(rng)
        p = a if printed else _sample_point(rng, a, b_, c)
        lam = tr.barycentric(p, a, b_, c)
        where = _classify(p, a, b_, c)
        lo = min(lam)
        if printed:  # inside (either reading) => all > 0, otherwise some < 0
            ok_open = (lo > 0) if where == "open" else (lo < 0)
            ok_closed = (lo > 0) if where != "outside" else (lo < 0)
            return "" if (ok_open or ok_closed) else f"p = a: coordinates {[float(x) for x in lam]}"
        want = {"open": lo > 0, "tri/boundary-curves": lo == 0, "outside": lo < 0}[where]
        return "" if want else f"{where}: {[float(x) for x in lam]}"

    return trial


def _sign_witness() -> tuple[bool, dict]:
    a, b_, c = (sp.Integer(0), sp.Integer(0)), (sp.Integer(1), sp.Integer(0)), (sp.Integer(0), 1)
    sub = {ax: a[0], ay: a[1], bx: b_[0], by: b_[1], cx: c[0], cy: c[1], px: a[0], py: a[1]}
    lam = [sp.nsimplify(x.subs(sub)) for x in BARY]
    holds = (min(lam) > 0) or (min(lam) < 0)  # neither "all > 0" nor "some < 0" at p = a
    return holds, {
        "a": str(a),
        "b": str(b_),
        "c": str(c),
        "p": "a",
        "lhs": f"(u, v, w) = {tuple(lam)}",
        "rhs": "printed: all > 0 (inside) or some < 0 (outside); p = a is on the boundary: min = 0",
    }


def _affine_parts(lhs: sp.Matrix, rhs: sp.Matrix, cont: tuple, subs: dict | None = None) -> AllOf:
    return AllOf(tuple(PolyIdentity(lhs[q], rhs[q], cont, subs=subs or {}) for q in range(lhs.rows)))


Am = sp.Matrix(3, 3, sp.symbols("A11:14 A21:24 A31:34", real=True))
zv = sp.Matrix(sp.symbols("z1:4", real=True))
av, bv, cv = (sp.Matrix(sp.symbols(f"{x}1:4", real=True)) for x in ("a", "b", "c"))
AFF_CONT = (*Am, *zv, *av, *bv, *cv, u, v, w)
pv = u * av + v * bv + w * cv


def Phi(x: sp.Matrix) -> sp.Matrix:
    return Am * x + zv


AFF_L1 = Am * pv + zv
AFF_L2 = Am * (u * av + v * bv + w * cv) + (u + v + w) * zv
AFF_L3 = u * Am * av + v * Am * bv + w * Am * cv + u * zv + v * zv + w * zv
AFF_L4 = u * Phi(av) + v * Phi(bv) + w * Phi(cv)
ONE = {w: 1 - u - v}


def _aff_num(k1: int, k2: int, relation: bool) -> Any:
    def num(S: Any) -> tuple:
        rng = srng(S)
        A = mpmath.matrix([[mp(fr(rng)) for _ in range(3)] for _ in range(3)])
        z = mpmath.matrix([mp(fr(rng)) for _ in range(3)])
        a, b_, c = (mpmath.matrix([mp(fr(rng)) for _ in range(3)]) for _ in range(3))
        uu, vv = mp(fr(rng)), mp(fr(rng))
        ww = 1 - uu - vv if relation else mp(fr(rng))
        p = uu * a + vv * b_ + ww * c

        def phi(x: Any) -> Any:
            return A * x + z

        lines = [
            A * p + z,
            A * (uu * a + vv * b_ + ww * c) + (uu + vv + ww) * z,
            uu * (A * a) + vv * (A * b_) + ww * (A * c) + uu * z + vv * z + ww * z,
            uu * phi(a) + vv * phi(b_) + ww * phi(c),
        ]
        return list(lines[k1]), list(lines[k2])

    return num


def _plane_num(S: Any) -> tuple:
    rng = srng(S)
    p1, p2, p3 = ([mp(fr(rng)) for _ in range(3)] for _ in range(3))
    uu, vv = mp(fr(rng)), mp(fr(rng))
    p = [uu * x + vv * y + (1 - uu - vv) * z for x, y, z in zip(p1, p2, p3, strict=True)]
    M = mpmath.matrix([[p[q] - p1[q], p2[q] - p1[q], p3[q] - p1[q]] for q in range(3)])
    return mpmath.det(M), mpmath.mpf(0)


P1, P2, P3 = (sp.Matrix(sp.symbols(f"{x}1:4", real=True)) for x in ("p", "q", "s"))
PLANE_P = u * P1 + v * P2 + (1 - u - v) * P3
DET53 = sp.Matrix.hstack(PLANE_P - P1, P2 - P1, P3 - P1).det()

xx, xy, yx, yy, lam_ = sp.symbols("x_x x_y y_x y_y lambda", real=True)
p1s, p2s, p3s = sp.symbols("p_1 p_2 p_3", real=True)


def lin_interp(X: tuple) -> sp.Expr:
    """(5.3) with the barycentric coordinates of X wrt a, b, c by (5.2) (one scalar per point)."""
    lam = [c.subs({px: X[0], py: X[1]}, simultaneous=True) for c in BARY]
    return lam[0] * p1s + lam[1] * p2s + lam[2] * p3s


MIX = (lam_ * xx + (1 - lam_) * yx, lam_ * xy + (1 - lam_) * yy)
AFFMAP = PolyIdentity(
    lin_interp(MIX),
    lam_ * lin_interp((xx, xy)) + (1 - lam_) * lin_interp((yx, yy)),
    (*PLANE, xx, xy, yx, yy, lam_, p1s, p2s, p3s),
    nonzero=NONDEGENERATE,
)


def _affmap_num(S: Any) -> tuple:
    rng = srng(S)
    a, b_, c = _tri(rng)
    X, Y = (fr(rng), fr(rng)), (fr(rng), fr(rng))
    lam = fr(rng)
    P = [mp(fr(rng)) for _ in range(3)]

    def L(Z: tuple) -> Any:
        co = tr.barycentric(Z, a, b_, c)
        return mpmath.fsum(x * y for x, y in zip(co, P, strict=True))

    Z = tuple(lam * x + (1 - lam) * y for x, y in zip(X, Y, strict=True))
    return L(Z), mp(lam) * L(X) + (1 - mp(lam)) * L(Y)


CLAIMS: list[Claim] = [
    claim(
        "eq5.1",
        "(5.1): p = u a + v b + w c, u + v + w = 1 has a unique solution for "
        "non-collinear a, b, c (the determinant is 2 pl(a, b, c) != 0)",
        S51,
        "(5.1)",
        "barycentric coordinates",
        eq(
            sym(
                r"\det\begin{pmatrix}\mathbf{a}&\mathbf{b}&\mathbf{c}"
                r"\\1&1&1\end{pmatrix}"
            ),
            2 * sym(r"\mathrm{pl}(a,b,c)"),
        ),
        EQ51,
        expect=Verdict.PROVED_GENERAL,
        symbols=REAL_PTS,
        numeric=_num51,
        latex=r"\det\begin{pmatrix}a_x&b_x&c_x\\a_y&b_y&c_y\\1&1&1\end{pmatrix} = "
        r"2\,\mathrm{pl}(\mathbf{a},\mathbf{b},\mathbf{c}) \neq 0",
        note="Existence and uniqueness of (u, v, w) is the invertibility of this 3x3 system; its "
        "determinant is twice the signed area, nonzero exactly for non-collinear points.",
    ),
    claim(
        "eq5.1/sign",
        "AS PRINTED: points inside the triangle have positive coordinates, the "
        "other points have some negative coordinate",
        S51,
        "definition after (5.1)",
        "Točke znotraj trikotnika ... pozitivne ..., ostale ... negativno",
        sym(r"\mathbf{p}\ \text{inside} \Rightarrow u,v,w>0;\ \text{otherwise some} < 0"),
        Witness(
            _sign_witness,
            "p = a (a vertex): coordinates (1, 0, 0)",
            bool_check(_sign_trial(True), 6),
            universal=True,
        ),
        expect=Verdict.REFUTED,
        kind=Kind.EQUIVALENCE,
        symbols={},
        corrected_by=f"{KEY}:eq5.1/sign-corrected",
        note="False on the boundary under either reading of 'inside': a vertex has coordinates "
        "(1, 0, 0) -- not all positive (closed triangle) and none negative (open triangle).",
    ),
    claim(
        "eq5.1/sign-corrected",
        "Open triangle <=> u, v, w > 0; closed triangle <=> u, v, w >= 0; "
        "outside the closed triangle <=> some coordinate < 0",
        S51,
        "definition after (5.1)",
        "corrected",
        sym(
            r"\mathbf{p}\in\triangle^\circ\iff u,v,w>0,\ \mathbf{p}\in\triangle\iff "
            r"u,v,w\ge0"
        ),
        Argued(
            Deduction(
                (f"{KEY}:eq5.1",),
                "The closed triangle is {u a + v b + w c : u, v, w >= 0, u + v + w = 1} and its "
                "interior the same set with > 0; by the uniqueness of (5.1) (eq5.1) the "
                "coordinates of p are these coefficients, so the three equivalences hold.",
            ),
            NumericOnly("half-plane test", bool_check(_sign_trial(False), 60)),
        ),
        expect=Verdict.PROVED_GENERAL,
        kind=Kind.EQUIVALENCE,
        symbols={},
        corrects=f"{KEY}:eq5.1/sign",
        uses=(f"{KEY}:eq5.1",),
        note="Numeric check: a half-plane test independent of (5.2) at vertices, edge points, "
        "interior and exterior points.",
    ),
    claim(
        "eq5.2",
        "(5.2): u = pl(p,b,c)/pl(a,b,c), v = pl(a,p,c)/pl(a,b,c), w = pl(a,b,p)/pl(a,b,c)",
        S51,
        "(5.2)",
        "Cramer's rule",
        eq(sym(r"u\mathbf{a}+v\mathbf{b}+w\mathbf{c}"), sym(r"\mathbf{p}")),
        AllOf(
            (
                PolyIdentity(BARY[0] * ax + BARY[1] * bx + BARY[2] * cx, px, (*PLANE, px, py),
                             nonzero=NONDEGENERATE),
                PolyIdentity(BARY[0] * ay + BARY[1] * by + BARY[2] * cy, py, (*PLANE, px, py),
                             nonzero=NONDEGENERATE),
                PolyIdentity(BARY[0] + BARY[1] + BARY[2], sp.S.One, (*PLANE, px, py),
                             nonzero=NONDEGENERATE),
            )
        ),
        expect=Verdict.PROVED_GENERAL,
        symbols=REAL_PTS,
        numeric=_num52,
        uses=(f"{KEY}:eq5.1",),
        latex=r"u = \frac{\mathrm{pl}(\mathbf{p},\mathbf{b},\mathbf{c})}{\mathrm{pl}(\mathbf{a},"
        r"\mathbf{b},\mathbf{c})},\ v = \frac{\mathrm{pl}(\mathbf{a},\mathbf{p},\mathbf{c})}"
        r"{\mathrm{pl}(\mathbf{a},\mathbf{b},\mathbf{c})},\ w = \frac{\mathrm{pl}(\mathbf{a},"
        r"\mathbf{b},\mathbf{p})}{\mathrm{pl}(\mathbf{a},\mathbf{b},\mathbf{c})}",
        note="Proved: these u, v, w satisfy u a + v b + w c = p (both coordinates) and "
        "u + v + w = 1 identically; by eq5.1 they are the coordinates.",
    ),
    claim(
        "bary/affine/step1",
        "Affine invariance, line 1 -> 2: A p + z = A(u a + v b + w c) + (u+v+w) z",
        S51,
        "proof of affine invariance",
        "line 2 (uses u + v + w = 1)",
        eq(sym(r"A\mathbf{p}+\mathbf{z}"), sym(r"A(u\mathbf{a}+v\mathbf{b}+w\mathbf{c})+(u+v+w)\mathbf{z}")),
        _affine_parts(AFF_L1, AFF_L2, AFF_CONT, ONE),
        expect=Verdict.PROVED_GENERAL,
        symbols={},
        numeric=_aff_num(0, 1, True),
        note="p = u a + v b + w c with u + v + w = 1 (substituted w = 1 - u - v); A 3x3, z in R^3.",
    ),
    claim(
        "bary/affine/step2",
        "Affine invariance, line 2 -> 3: distribute",
        S51,
        "proof of affine invariance",
        "line 3",
        eq(
            sym(r"A(u\mathbf{a}+v\mathbf{b}+w\mathbf{c})+(u+v+w)\mathbf{z}"),
            sym(r"uA\mathbf{a}+vA\mathbf{b}+wA\mathbf{c}+u\mathbf{z}+v\mathbf{z}+w\mathbf{z}"),
        ),
        _affine_parts(AFF_L2, AFF_L3, AFF_CONT),
        expect=Verdict.PROVED_GENERAL,
        symbols={},
        numeric=_aff_num(1, 2, False),
    ),
    claim(
        "bary/affine/step3",
        "Affine invariance, line 3 -> 4: = u Phi(a) + v Phi(b) + w Phi(c)",
        S51,
        "proof of affine invariance",
        "line 4",
        eq(
            sym(r"uA\mathbf{a}+vA\mathbf{b}+wA\mathbf{c}+u\mathbf{z}+v\mathbf{z}+w\mathbf{z}"),
            sym(r"u\Phi\mathbf{a}+v\Phi\mathbf{b}+w\Phi\mathbf{c}"),
        ),
        _affine_parts(AFF_L3, AFF_L4, AFF_CONT),
        expect=Verdict.PROVED_GENERAL,
        symbols={},
        numeric=_aff_num(2, 3, False),
    ),
    claim(
        "bary/affine",
        "Barycentric coordinates are affinely invariant: Phi(p) = u Phi(a) + v Phi(b) + "
        "w Phi(c) for u + v + w = 1",
        S51,
        "affine invariance",
        "conclusion",
        eq(sym(r"\Phi(\mathbf{p})"), sym(r"u\Phi\mathbf{a}+v\Phi\mathbf{b}+w\Phi\mathbf{c}")),
        _affine_parts(AFF_L1, AFF_L4, AFF_CONT, ONE),
        expect=Verdict.PROVED_GENERAL,
        symbols={},
        numeric=_aff_num(0, 3, True),
        uses=(f"{KEY}:bary/affine/step1", f"{KEY}:bary/affine/step2", f"{KEY}:bary/affine/step3"),
    ),
    claim(
        "eq5.3",
        "(5.3): p(u) = u p1 + v p2 + w p3, u + v + w = 1, lies in the plane of p1, p2, p3",
        S51,
        "(5.3)",
        "linear interpolation",
        eq(sym(r"\det[\mathbf{p}-\mathbf{p}_1,\mathbf{p}_2-\mathbf{p}_1,\mathbf{p}_3-\mathbf{p}_1]"), 0),
        PolyIdentity(DET53, sp.S.Zero, (*P1, *P2, *P3, u, v)),
        expect=Verdict.PROVED_GENERAL,
        symbols={},
        numeric=_plane_num,
    ),
    claim(
        "eq5.3/affine-map",
        "Linear interpolation (5.3) composed with (5.2) is an affine map of the "
        "domain triangle: p(lambda x + (1-lambda) y) = lambda p(x) + (1-lambda) p(y)",
        S51,
        "after (5.3)",
        "je linearna interpolacija afina preslikava",
        eq(sym(r"\mathbf{p}(\lambda x+(1-\lambda)y)"), sym(r"\lambda\mathbf{p}(x)+(1-\lambda)\mathbf{p}(y)")),
        AFFMAP,
        expect=Verdict.PROVED_GENERAL,
        symbols={},
        numeric=_affmap_num,
        uses=(f"{KEY}:eq5.2",),
    ),
]


def _before(label: str) -> int:
    """The position of a claim in CLAIMS (to keep the order of the text)."""
    return [c.label for c in CLAIMS].index(label)


def _fig51() -> tuple[bool, dict]:
    R = sp.Rational
    p, r_ = (R(3, 10), R(2, 10), R(5, 10)), (R(-3, 10), R(5, 10), R(8, 10))
    holds = sum(p) == 1 and sum(r_) == 1 and min(p) > 0 and min(r_) < 0
    return holds, {"p": str(p), "r": str(r_), "sums": f"{sum(p)}, {sum(r_)}"}


def _fig51_num(digits: int, seed: int) -> NumericOutcome:
    with mpmath.workdps(digits):
        p = [mpmath.mpf(x) for x in ("0.3", "0.2", "0.5")]
        r_ = [mpmath.mpf(x) for x in ("-0.3", "0.5", "0.8")]
        err = max(abs(mpmath.fsum(p) - 1), abs(mpmath.fsum(r_) - 1))
        ok = err <= tolerance(digits) and min(p) > 0 and min(r_) < 0
    return NumericOutcome(ok=bool(ok), digits=digits, max_error=err, points=2, tolerance=tolerance(digits))


CLAIMS.insert(
    _before("eq5.2"),
    claim(
        "fig5.1",
        "Slika 5.1: p = (0.3, 0.2, 0.5) and r = (-0.3, 0.5, 0.8) are barycentric coordinates "
        "(sum 1); p is inside, r outside",
        S51,
        "Slika 5.1",
        "caption",
        sym(r"(0.3,0.2,0.5),\ (-0.3,0.5,0.8)"),
        Witness(_fig51, "the two printed triples", _fig51_num),
        kind=Kind.CLASSIFICATION,
        symbols={},
        uses=(f"{KEY}:eq5.1/sign-corrected",),
        note="Only the printed coordinates are checked (the figure's points are not in the text).",
    ),
)


# == 5.2 the de Casteljau algorithm ==========================================================

gA = sp.Matrix(2, 2, sp.symbols("G11:13 G21:23", real=True))
gz = sp.Matrix(sp.symbols("h1:3", real=True))


def _ones(deg: int) -> dict:
    return {key: sp.S.One for key in keys(deg)}


def _b54(deg: int) -> list:
    lev = slevels(_ones(deg), [U1] * deg)
    return [(sp.expand(p), sp.S.One) for level in lev for p in level.values()]


def _b_aff(deg: int) -> list:
    X, Y = snet(deg, "x"), snet(deg, "y")
    mapped = {key: (gA * sp.Matrix([X[key], Y[key]]) + gz) for key in X}
    px_, py_ = sbez(X, U1), sbez(Y, U1)
    lhs = gA * sp.Matrix([px_, py_]) + gz
    cx_ = slevels({key: m[0] for key, m in mapped.items()}, [U1] * deg)[-1][(0, 0, 0)]
    cy_ = slevels({key: m[1] for key, m in mapped.items()}, [U1] * deg)[-1][(0, 0, 0)]
    return [(lhs[0], cx_), (lhs[1], cy_)]


def _n_aff(rng: random.Random) -> list:
    deg = rng.randint(0, 5)
    net = nnet(rng, deg, 2)
    G = [[mp(fr(rng)) for _ in range(2)] for _ in range(2)]
    h = [mp(fr(rng)) for _ in range(2)]

    def phi(p: tuple) -> tuple:
        return tuple(G[q][0] * mp(p[0]) + G[q][1] * mp(p[1]) + h[q] for q in range(2))

    uu = nbary(rng)
    return [(phi(tr.tri_casteljau(net, uu)), tr.tri_casteljau({k: phi(p) for k, p in net.items()}, uu))]


PSI = {
    ax: gA[0, 0] * ax + gA[0, 1] * ay + gz[0],
    ay: gA[1, 0] * ax + gA[1, 1] * ay + gz[1],
    bx: gA[0, 0] * bx + gA[0, 1] * by + gz[0],
    by: gA[1, 0] * bx + gA[1, 1] * by + gz[1],
    cx: gA[0, 0] * cx + gA[0, 1] * cy + gz[0],
    cy: gA[1, 0] * cx + gA[1, 1] * cy + gz[1],
    px: gA[0, 0] * px + gA[0, 1] * py + gz[0],
    py: gA[1, 0] * px + gA[1, 1] * py + gz[1],
}
PARAM_CONT = (*PLANE, px, py, *gA, *gz)


def _n_param(rng: random.Random) -> list:
    a, b_, c = _tri(rng)
    p = (fr(rng), fr(rng))
    G = [[fr(rng) for _ in range(2)] for _ in range(2)]
    while G[0][0] * G[1][1] - G[0][1] * G[1][0] == 0:
        G = [[fr(rng) for _ in range(2)] for _ in range(2)]
    h = (fr(rng), fr(rng))

    def psi(x: tuple) -> tuple:
        return tuple(G[q][0] * x[0] + G[q][1] * x[1] + h[q] for q in range(2))

    return [(tr.barycentric(psi(p), psi(a), psi(b_), psi(c)), tr.barycentric(p, a, b_, c))]


def _b_boundary_levels(deg: int) -> list:
    net = snet(deg)
    lev = slevels(net, [(u, 0, 1 - u)] * deg)
    curve = [[net[(q, 0, deg - q)] for q in range(deg + 1)]]
    for _ in range(deg):
        prev = curve[-1]
        curve.append([sp.expand((1 - u) * prev[q] + u * prev[q + 1]) for q in range(len(prev) - 1)])
    out = []
    for rr in range(1, deg + 1):
        for a, c, k_ in keys(deg - rr):
            step = u * lev[rr - 1][(a + 1, c, k_)] + (1 - u) * lev[rr - 1][(a, c, k_ + 1)]
            out.append((lev[rr][(a, c, k_)], sp.expand(step)))
            if c == 0:
                out.append((lev[rr][(a, 0, k_)], curve[rr][a]))
    return out


def _n_boundary(rng: random.Random) -> list:
    deg = rng.randint(0, 6)
    net = nnet(rng, deg)
    x = fr(rng, 0, 1, 97)
    pts = [net[(q, 0, deg - q)] for q in range(deg + 1)]
    levels = tr.tri_casteljau(net, (x, 0, 1 - x), all_levels=True)
    curve = nm.de_casteljau(pts, x, all_levels=True)
    return [(tr.tri_bezier(net, (x, 0, 1 - x)), nm.bezier(pts, x))] + [
        (levels[rr][(q, 0, deg - rr - q)], curve[rr][q]) for rr in range(deg + 1) for q in range(deg - rr + 1)
    ]


def _w_exact(S: Any) -> Any:
    """w = 1 - u - v from the exact sample values (a point on the edge w = 0 stays on it)."""
    w = 1 - Fraction(S.exact["u"]) - Fraction(S.exact["v"])
    return mpmath.mpf(w.numerator) / w.denominator


def _convex_num(S: Any) -> tuple:
    return (mpmath.mpf(1) if min(S.u, S.v, _w_exact(S)) >= 0 else mpmath.mpf(0)), mpmath.mpf(1)


CLAIMS += [
    claim(
        "tri/dimPn",
        "The control net has dim P^n = binom(n+2, 2) = (n+1)(n+2)/2 points",
        S52,
        "§5.2",
        "Kontrolno mrežo določa dim P^n ...",
        eq(binom(n + 2, 2), (n + 1) * (n + 2) / 2),
        TermIdentity(binom(n + 2, 2), (n + 1) * (n + 2) / 2, LinearDomain((n,), [n])),
        expect=Verdict.PROVED_GENERAL,
        numeric=lambda S: (mpmath.mpf(len(tr.multi_indices(S.n))), mpmath.mpf((S.n + 1) * (S.n + 2)) / 2),
        note="Numeric: the count of the evaluator's multi-indices i + j + k = n.",
    ),
    claim(
        "eq5.4",
        "(5.4): the de Casteljau algorithm; every b_i^r(u) is an affine combination of "
        "the control points (weights sum to 1 for u + v + w = 1)",
        S52,
        "(5.4)",
        "de Casteljau",
        eq(
            sym(r"\mathbf{b}_{\mathbf{i}}^r(\mathbf{u})"),
            sym(
                r"u\mathbf{b}^{r-1}_{\mathbf{i}+\mathbf{e}_1}+v\mathbf{b}^{r-1}_{\mathbf{i}+\mathbf{e}_2}"
                r"+w\mathbf{b}^{r-1}_{\mathbf{i}+\mathbf{e}_3}"
            ),
        ),
        PerDegree(
            _b54,
            "every level of (5.4) on the all-ones net is 1 (u + v + w = 1)",
            check_all(
                lambda rng: [
                    (tr.tri_casteljau({k: (1,) for k in tr.multi_indices(dd)}, nbary(rng)), (mpmath.mpf(1),))
                    for dd in range(6)
                ]
            ),
        ),
        kind=Kind.DEFINITION,
        note="A definition: checked that each point of each level is an affine combination of the "
        "net (exact, n <= 6); that b_0^n is the Bernstein form is Izrek 18 / (5.11).",
    ),
    claim(
        "tri/affine",
        "Triangular patches are affinely invariant (de Casteljau uses only linear interpolation)",
        S52,
        "Afina invariantnost",
        "§5.2 properties",
        eq(sym(r"\Phi(\mathbf{b}^n(\mathbf{u}))"), sym(r"(\Phi\mathbf{b})^n(\mathbf{u})")),
        PerDegree(
            _b_aff,
            "A b(u) + z = de Casteljau of the mapped net, points in R^2, A, z symbolic",
            check_all(_n_aff),
            hi=4,
        ),
    ),
    claim(
        "tri/param-affine",
        "Invariance under affine maps of the parameter: barycentric "
        "coordinates do not change under an affine map of the domain triangle",
        S52,
        "Invariantnost za afine transformacije parametra",
        "§5.2 properties",
        eq(
            sym(r"\mathbf{u}(\Psi\mathbf{p};\Psi\mathbf{a},\Psi\mathbf{b},\Psi\mathbf{c})"),
            sym(r"\mathbf{u}(\mathbf{p};\mathbf{a},\mathbf{b},\mathbf{c})"),
        ),
        AllOf(tuple(PolyIdentity(c.subs(PSI, simultaneous=True), c, PARAM_CONT,
                                 nonzero=(*NONDEGENERATE, gA.det())) for c in BARY)),
        expect=Verdict.PROVED_GENERAL,
        symbols={},
        numeric=lambda S: _n_param(srng(S))[0],
        uses=(f"{KEY}:eq5.2",),
        note="By (5.2): each area is multiplied by det A, which cancels (det A != 0).",
    ),
    claim(
        "tri/convex-hull",
        "Convex hull property: for 0 <= u, v, w <= 1 every b_i^r is a convex combination of the b^{r-1}",
        S52,
        "Lastnost konveksne ovojnice",
        "§5.2 properties",
        sym(r"u,v,w\ge0,\ u+v+w=1"),
        Nonnegative((u, v, 1 - u - v), Simplex(u, v)),
        expect=Verdict.PROVED_GENERAL,
        kind=Kind.INEQUALITY,
        symbols={(u, v): Triangle()},
        numeric=_convex_num,
        note="The weights of each step of (5.4) are u, v, w = 1 - u - v: nonnegative on the "
        "triangle (certificate) and summing to 1, for every n, r and i.",
    ),
    claim(
        "tri/boundary-curves",
        "Boundary curves: b^n(u, 0, 1-u) is the Bézier curve of the boundary points b_{i,0,n-i}",
        S52,
        "Robne krivulje",
        "for v = 0",
        eq(
            sym(r"\mathbf{b}^n(u,0,1-u)"),
            sp.Sum(b[i, 0, n - i] * binom(n, i) * u**i * (1 - u) ** (n - i), (i, 0, n)),
        ),
        Argued(
            SumIdentity(
                PATCH,
                sp.Sum(b[i, 0, n - i] * binom(n, i) * u**i * (1 - u) ** (n - i), (i, 0, n)),
                (u,),
                subs={v: sp.S.Zero, w: 1 - u},
            ),
            NumericOnly("boundary curve", check_all(lambda rng: _n_boundary(rng)[:1])),
        ),
        expect=Verdict.PROVED_GENERAL,
        uses=(f"{KEY}:eq5.11",),
    ),
    claim(
        "tri/boundary-curves/casteljau",
        "At v = 0: b_i^r(u, 0, w) = u b^{r-1}_{i+e1} + w b^{r-1}_{i+e3}, "
        "and the row j = 0 is the curve de Casteljau scheme of the boundary points",
        S52,
        "Robne krivulje",
        "displayed formula",
        eq(
            sym(r"\mathbf{b}_{\mathbf{i}}^r(u,0,w)"),
            sym(r"u\mathbf{b}^{r-1}_{\mathbf{i}+\mathbf{e}_1}+w\mathbf{b}^{r-1}_{\mathbf{i}+\mathbf{e}_3}"),
        ),
        PerDegree(
            _b_boundary_levels,
            "levels at (u, 0, 1-u) against the curve scheme",
            check_all(lambda rng: _n_boundary(rng)[1:]),
        ),
    ),
]


SCHEME_N4 = [
    ["040"],
    ["031", "130"],
    ["022", "121", "220"],
    ["013", "112", "211", "310"],
    ["004", "103", "202", "301", "400"],
]


def _scheme() -> tuple[bool, dict]:
    """The printed n = 4 scheme: rows from the top; row i from the bottom has middle index i and
    the first index 0..n-i from left to right; together all 15 multi-indices of size 4."""
    rows = [[tuple(int(x) for x in key) for key in row] for row in SCHEME_N4]
    n4 = 4
    ok = sorted(k for row in rows for k in row) == sorted(keys(n4))
    for pos, row in enumerate(rows):
        mid = n4 - pos
        ok = ok and all(k[1] == mid for k in row) and [k[0] for k in row] == list(range(n4 - mid + 1))
    return ok, {"rows": str(SCHEME_N4)}


def _scheme_num(digits: int, seed: int) -> NumericOutcome:
    got = sorted(tr.multi_indices(4))
    want = sorted(tuple(int(x) for x in key) for row in SCHEME_N4 for key in row)
    return NumericOutcome(
        ok=got == want,
        digits=digits,
        max_error=mpmath.mpf(0),
        points=15,
        tolerance=tolerance(digits),
        method="the evaluator's multi-indices",
    )


CLAIMS.insert(
    _before("tri/dimPn"),
    claim(
        "tri/scheme-n4",
        "The n = 4 scheme of control points: row i (from the bottom) has middle index i, "
        "the first index runs 0..n-i from left to right, k = n - i - j",
        S52,
        "§5.2",
        "V primeru n = 4",
        sym(
            r"\mathbf{b}_{040};\ \mathbf{b}_{031}\,\mathbf{b}_{130};\ \ldots;\ "
            r"\mathbf{b}_{004}\cdots\mathbf{b}_{400}"
        ),
        Witness(_scheme, "the printed array", _scheme_num),
        kind=Kind.CLASSIFICATION,
        symbols={},
    ),
)


# == 5.3 the triangular blossom =============================================================


def argsyms(count: int, name: str = "x") -> list[tuple[sp.Symbol, ...]]:
    return [tuple(sp.symbols(f"{name}{q}_1:4", real=True)) for q in range(count)]


def _b_sym(deg: int) -> list:
    net, X = snet(deg), argsyms(deg)
    base = sblossom(net, X)
    out = []
    for q in range(deg - 1):
        Y = list(X)
        Y[q], Y[q + 1] = Y[q + 1], Y[q]
        out.append((base, sblossom(net, Y)))
    return out


alpha = sp.Symbol("alpha", real=True)


def _b_aff_blossom(deg: int) -> list:
    net, X = snet(deg), argsyms(deg)
    Y = argsyms(1, "y")[0]
    out = []
    for q in range(deg):
        mix = list(X)
        mix[q] = tuple(alpha * x + (1 - alpha) * y for x, y in zip(X[q], Y, strict=True))
        other = list(X)
        other[q] = Y
        out.append(
            (sblossom(net, mix), sp.expand(alpha * sblossom(net, X) + (1 - alpha) * sblossom(net, other)))
        )
    return out


def _n_sym(rng: random.Random) -> list:
    deg = rng.randint(1, 6)
    net = nnet(rng, deg)
    X = [nbary(rng, rng.choice([0, 1])) for _ in range(deg)]
    Y = list(X)
    rng.shuffle(Y)
    return [(tr.tri_blossom(net, X), tr.tri_blossom(net, Y))]


def _n_aff_blossom(rng: random.Random) -> list:
    deg = rng.randint(1, 6)
    net = nnet(rng, deg)
    X = [nbary(rng) for _ in range(deg)]
    Y = nbary(rng)
    a = fr(rng)
    q = rng.randrange(deg)
    mix, other = list(X), list(X)
    mix[q] = tuple(a * x + (1 - a) * y for x, y in zip(X[q], Y, strict=True))
    other[q] = Y
    lhs = tr.tri_blossom(net, mix)
    rhs = tuple(
        mp(a) * x + (1 - mp(a)) * y
        for x, y in zip(tr.tri_blossom(net, X), tr.tri_blossom(net, other), strict=True)
    )
    return [(lhs, rhs)]


def _n_diag(rng: random.Random) -> list:
    deg = rng.randint(0, 6)
    net, uu = nnet(rng, deg), nbary(rng)
    return [(tr.tri_blossom(net, [uu] * deg), nbern_sum(net, uu))]


def _ek(key: tuple) -> list:
    return [E[0]] * key[0] + [E[1]] * key[1] + [E[2]] * key[2]


def _b_thm16(deg: int) -> list:
    net = snet(deg)
    return [(sblossom(net, _ek(key)), net[key]) for key in keys(deg)]


def _n_thm16(rng: random.Random) -> list:
    deg = rng.randint(0, 6)
    net = nnet(rng, deg)
    return [(tr.tri_blossom(net, _ek(key)), tuple(mp(c) for c in net[key])) for key in net]


def _b_thm16_step(deg: int) -> list:
    if deg == 0:
        return []
    net = snet(deg)
    lev = slevels(net, [E[0]])[1]
    return [(lev[(a, c, k_)], net[(a + 1, c, k_)]) for a, c, k_ in keys(deg - 1)]


def _n_thm16_step(rng: random.Random) -> list:
    deg = rng.randint(1, 6)
    net = nnet(rng, deg)
    lev = tr.tri_casteljau(net, E[0], all_levels=True)[1]
    return [
        (lev[(a, c, k_)], tuple(mp(x) for x in net[(a + 1, c, k_)])) for a, c, k_ in tr.multi_indices(deg - 1)
    ]


def _b_56c(deg: int) -> list:
    net = snet(deg)
    out = []
    for rr in range(deg + 1):
        lev = slevels(net, [U3] * rr)[rr]
        for key in keys(deg - rr):
            out.append((lev[key], sblossom(net, [U3] * rr + _ek(key))))
    return out


def _n_56c(rng: random.Random) -> list:
    deg = rng.randint(0, 5)
    net = nnet(rng, deg)
    uu = nbary(rng)
    levels = tr.tri_casteljau(net, uu, all_levels=True)
    return [
        (levels[rr][key], tr.tri_blossom(net, [uu] * rr + _ek(key)))
        for rr in range(deg + 1)
        for key in tr.multi_indices(deg - rr)
    ]


def _eq56_witness() -> tuple[bool, dict]:
    # n = 1, r = 0, i = (1, 0, 0): the printed right side b[e1^<1>, e2^<1>] has 2 arguments
    return False, {
        "n": 1,
        "r": 0,
        "i": "(1, 0, 0)",
        "lhs": "b_100",
        "rhs": "b[e1, e2]: 2 arguments for a degree-1 blossom (undefined); for i != j the "
        "printed argument count r + 2i + k = n + i - j is never n",
    }


def _n_eq56(digits: int, seed: int) -> NumericOutcome:
    rng = random.Random(seed)
    bad = []
    with mpmath.workdps(digits):
        for _ in range(10):
            deg = rng.randint(1, 5)
            net = nnet(rng, deg)
            for rr in range(deg + 1):
                for a, c, k_ in tr.multi_indices(deg - rr):
                    args = [nbary(rng)] * rr + [E[0]] * a + [E[1]] * a + [E[2]] * k_
                    try:
                        tr.tri_blossom(net, args)
                    except ValueError as exc:
                        bad.append(f"n={deg}, r={rr}, i=({a},{c},{k_}): {exc}")
    return NumericOutcome(
        ok=not bad,
        digits=digits,
        max_error=mpmath.mpf(len(bad)),
        points=10,
        tolerance=tolerance(digits),
        method="mpmath (printed argument list)",
        worst={"malformed": bad[:3]} if bad else None,
    )


F9 = argsyms(3, "f")


def _b_57(deg: int) -> list:
    net = snet(deg)
    c = {key: sblossom(net, [F9[0]] * key[0] + [F9[1]] * key[1] + [F9[2]] * key[2]) for key in keys(deg)}
    img = tuple(u * F9[0][q] + v * F9[1][q] + w * F9[2][q] for q in range(3))
    return [(sbez(c, U3), sbez(net, img))]


def _n_57(rng: random.Random) -> list:
    deg = rng.randint(0, 5)
    net = nnet(rng, deg)
    fs = [nbary(rng) for _ in range(3)]
    c = tr.change_domain(net, *fs)
    up = nbary(rng)
    img = tuple(sum(up[m] * fs[m][q] for m in range(3)) for q in range(3))
    return [(tr.tri_bezier(c, up), tr.tri_bezier(net, img))]


CLAIMS += [
    claim(
        "tri/blossom/symmetric",
        "The triangular blossom is symmetric in its arguments",
        S53,
        "§5.3",
        "simetrična funkcija svojih parametrov",
        eq(
            sym(r"\mathbf{b}[\mathbf{u}_1,\ldots,\mathbf{u}_n]"),
            sym(r"\mathbf{b}[\mathbf{u}_{\pi(1)},\ldots,\mathbf{u}_{\pi(n)}]"),
        ),
        PerDegree(
            _b_sym,
            "adjacent transpositions (they generate the symmetric group), symbolic arguments",
            check_all(_n_sym),
            hi=4,
        ),
    ),
    claim(
        "tri/blossom/multiaffine",
        "The triangular blossom is affine in each argument",
        S53,
        "§5.3",
        "afina glede na vse parametre",
        eq(
            sym(r"\mathbf{b}[\alpha\mathbf{x}+(1-\alpha)\mathbf{y},\ldots]"),
            sym(r"\alpha\mathbf{b}[\mathbf{x},\ldots]+(1-\alpha)\mathbf{b}[\mathbf{y},\ldots]"),
        ),
        PerDegree(
            _b_aff_blossom, "every argument position, symbolic arguments", check_all(_n_aff_blossom), hi=4
        ),
    ),
    claim(
        "tri/blossom/diagonal",
        "Diagonal property b(u) = b[u^<n>]",
        S53,
        "§5.3",
        r"b(u) = b[u^<n>]",
        eq(sym(r"\mathbf{b}(\mathbf{u})"), sym(r"\mathbf{b}[\mathbf{u}^{\langle n\rangle}]")),
        PerDegree(
            lambda deg: [(sblossom(snet(deg), [U3] * deg), sbez(snet(deg), U3))],
            "blossom with n equal symbolic arguments against the Bernstein sum",
            check_all(_n_diag),
        ),
        uses=(f"{KEY}:eq5.11",),
    ),
    claim(
        "thm16",
        "Izrek 16 (5.5): b_i = b[e1^<i>, e2^<j>, e3^<k>]",
        S53,
        "Izrek 16, (5.5)",
        "control points as blossom values",
        eq(
            sym(r"\mathbf{b}_{\mathbf{i}}"),
            sym(
                r"\mathbf{b}[\mathbf{e}_1^{\langle i\rangle},\mathbf{e}_2^"
                r"{\langle j\rangle},\mathbf{e}_3^{\langle k\rangle}]"
            ),
        ),
        PerDegree(_b_thm16, "every multi-index", check_all(_n_thm16)),
        kind=Kind.IDENTITY,
        uses=(f"{KEY}:thm16/step1",),
        note="For each fixed n (n <= max_n, capped at 6): no general proof (the blossom with "
        "symbolic n arguments is not a closed sum here).",
    ),
    claim(
        "thm16/step1",
        "Proof of Izrek 16: one step with e1 gives b^1_i(e1) = b_{i+1,j,k}, |i| = n-1",
        S53,
        "proof of Izrek 16",
        "first display",
        eq(sym(r"\mathbf{b}^1_{\mathbf{i}}(\mathbf{e}_1)"), sym(r"\mathbf{b}_{i+1,j,k}")),
        PerDegree(_b_thm16_step, "level 1 at e1", check_all(_n_thm16_step)),
        note="The text adds: the result is the degree n-1 net without the points b_{0,j,k}; "
        "repeating with e2, e3 gives Izrek 16.",
    ),
    claim(
        "eq5.6",
        "AS PRINTED: (5.6) b_i^r(u) = b[u^<r>, e1^<i>, e2^<i>, e3^<k>], i + j + k = n - r",
        S53,
        "(5.6)",
        "intermediate points as blossom values",
        eq(
            sym(r"\mathbf{b}^r_{\mathbf{i}}(\mathbf{u})"),
            sym(
                r"\mathbf{b}[\mathbf{u}^{\langle r\rangle},\mathbf{e}_1^{\langle i\rangle},\mathbf{e}_2^"
                r"{\langle i\rangle},\mathbf{e}_3^{\langle k\rangle}]"
            ),
        ),
        Witness(_eq56_witness, "n = 1, r = 0, i = (1, 0, 0)", _n_eq56, universal=True),
        expect=Verdict.REFUTED,
        corrected_by=f"{KEY}:eq5.6-corrected",
        symbols={},
        note="The exponent of e2 is printed <i> (a slip for <j>): the right side then has "
        "r + 2i + k = n + i - j arguments, a blossom of degree n only when i = j.",
    ),
    claim(
        "eq5.6-corrected",
        "(5.6) corrected: b_i^r(u) = b[u^<r>, e1^<i>, e2^<j>, e3^<k>]",
        S53,
        "(5.6)",
        "corrected (e2^<j>)",
        eq(
            sym(r"\mathbf{b}^r_{\mathbf{i}}(\mathbf{u})"),
            sym(
                r"\mathbf{b}[\mathbf{u}^{\langle r\rangle},\mathbf{e}_1^{\langle i\rangle},\mathbf{e}_2^"
                r"{\langle j\rangle},\mathbf{e}_3^{\langle k\rangle}]"
            ),
        ),
        PerDegree(_b_56c, "all r and |i| = n - r, symbolic u", check_all(_n_56c), hi=5),
        corrects=f"{KEY}:eq5.6",
    ),
    claim(
        "eq5.7",
        "(5.7): c_i = b[f1^<i>, f2^<j>, f3^<k>] are the control points over the domain triangle f1, f2, f3",
        S53,
        "(5.7)",
        "change of the domain triangle",
        eq(
            sym(r"\mathbf{c}_{\mathbf{i}}"),
            sym(
                r"\mathbf{b}[\mathbf{f}_1^{\langle i\rangle},\mathbf{f}_2^"
                r"{\langle j\rangle},\mathbf{f}_3^{\langle k\rangle}]"
            ),
        ),
        PerDegree(
            _b_57,
            "sum c_i B_i(u') = b(u'_1 f1 + u'_2 f2 + u'_3 f3), f and u' symbolic",
            check_all(_n_57),
            hi=3,
        ),
    ),
]


# == 5.4 Bernstein polynomials ==============================================================

TRI = LinearDomain((n, i, j), [i, j, n - i - j])
fa = sp.factorial
kk = n - i - j
BFACT = fa(n) / (fa(i) * fa(j) * fa(kk)) * u**i * v**j * w**kk  # (5.8) as printed
I1 = LinearDomain((n, i, j), [i - 1, j, n - i - j])
I111 = LinearDomain((n, i, j), [i - 1, j - 1, n - i - j - 1])
STEP2_L = (
    fa(n - 1) / (fa(i - 1) * fa(j) * fa(kk))
    + fa(n - 1) / (fa(i) * fa(j - 1) * fa(kk))
    + fa(n - 1) / (fa(i) * fa(j) * fa(kk - 1))
)

i1, i2, i3, j1, j2 = sp.symbols("i1 i2 i3 j1 j2", integer=True)
MPAR = (r, i1, i2, i3)
MDOM = LinearDomain(MPAR, list(MPAR))


def SJ(term: sp.Expr, m: Any) -> sp.Sum:
    """sum over |j| = m, j = (j1, j2, m - j1 - j2)."""
    return sp.Sum(sp.Sum(term, (j2, 0, m - j1)), (j1, 0, m))


def PI(a: Any, c: Any, g: Any) -> sp.Indexed:
    """b_{i + (a, c, g)} for the multi-index i = (i1, i2, i3)."""
    return b[i1 + a, i2 + c, i3 + g]


TH18_L2 = (
    u * SJ(PI(j1 + 1, j2, r - j1 - j2) * TB(r, j1, j2), r)
    + v * SJ(PI(j1, j2 + 1, r - j1 - j2) * TB(r, j1, j2), r)
    + w * SJ(PI(j1, j2, r - j1 - j2 + 1) * TB(r, j1, j2), r)
)
_pt = PI(j1, j2, r + 1 - j1 - j2)
TH18_L3 = SJ(_pt * XTB(0, r, j1 - 1, j2) + _pt * XTB(1, r, j1, j2 - 1) + _pt * XTB(2, r, j1, j2), r + 1)
TH18_L4 = SJ(_pt * TB(r + 1, j1, j2), r + 1)
TH18_BASE = SumIdentity(
    SJ(PI(j1, j2, -j1 - j2) * TB(0, j1, j2), 0),
    b[i1, i2, i3],
    HOM,
    params=(i1, i2, i3),
    param_domain=LinearDomain((i1, i2, i3), [i1, i2, i3]),
)
TH18_S3 = SumIdentity(TH18_L2, TH18_L3, HOM, params=MPAR, param_domain=MDOM, nonzero=HOM)
TH18_S4 = SumIdentity(TH18_L3, TH18_L4, HOM, params=MPAR, param_domain=MDOM, nonzero=HOM)
TRI1 = LinearDomain((n, i, j), [i, j, n - i - j, n - 1])
THM17 = TermIdentity(
    TB(n, i, j),
    u * TB(n - 1, i - 1, j) + v * TB(n - 1, i, j - 1) + w * TB(n - 1, i, j),
    TRI1,
    HOM,
    nonzero=HOM,
)
THM18_PREMISES = (f"{KEY}:thm18/base", f"{KEY}:thm18/step3", f"{KEY}:thm18/step4", f"{KEY}:thm17")
THM18_ARG = (
    "Induction on r. r = 0: b_i^0 = b_i (thm18/base). Step: by (5.4) b_i^{r+1} = u b^r_{i+e1} "
    "+ v b^r_{i+e2} + w b^r_{i+e3}; inserting the hypothesis gives line 2, which equals "
    "line 3 (thm18/step3: re-indexing, zero convention) and line 4 (thm18/step4, which is "
    "(5.9) coefficientwise). All identities hold for independent u, v, w."
)


def _b_thm18(deg: int) -> list:
    net = snet(deg)
    out = []
    for rr in range(deg + 1):
        lev = slevels(net, [U3] * rr)[rr]
        for key in keys(deg - rr):
            rhs = sp.Add(
                *[net[tuple(a + c for a, c in zip(key, jj, strict=True))] * sB(jj, U3) for jj in keys(rr)]
            )
            out.append((lev[key], sp.expand(rhs)))
    return out


def _n_thm18(rng: random.Random) -> list:
    deg = rng.randint(0, 6)
    net = nnet(rng, deg)
    uu = nbary(rng)
    levels = tr.tri_casteljau(net, uu, all_levels=True)
    out = []
    for rr in range(deg + 1):
        for key in tr.multi_indices(deg - rr):
            sub = {jj: net[tuple(a + c for a, c in zip(key, jj, strict=True))] for jj in tr.multi_indices(rr)}
            out.append((levels[rr][key], nbern_sum(sub, uu)))
    return out


def _b_511(deg: int) -> list:
    net = snet(deg)
    return [(slevels(net, [U3] * deg)[deg][(0, 0, 0)], sbez(net, U3))]


def _n_511(rng: random.Random) -> list:
    deg = rng.randint(0, 7)
    net = nnet(rng, deg)
    uu = nbary(rng)
    return [(tr.tri_casteljau(net, uu), nbern_sum(net, uu)), (tr.tri_bezier(net, uu), nbern_sum(net, uu))]


def _b_512(deg: int) -> list:
    net = snet(deg)
    out = []
    for rr in range(deg + 1):
        lev = slevels(net, [U3] * rr)[rr]
        out.append((sbez(net, U3), sp.expand(sp.Add(*[lev[key] * sB(key, U3) for key in keys(deg - rr)]))))
    return out


def _n_512(rng: random.Random) -> list:
    deg = rng.randint(0, 6)
    net = nnet(rng, deg)
    uu = nbary(rng)
    levels = tr.tri_casteljau(net, uu, all_levels=True)
    return [(nbern_sum(net, uu), nbern_sum(levels[rr], uu)) for rr in range(deg + 1)]


def _n_b(S: Any) -> tuple:
    return (
        tr.tri_bernstein3((S.i, S.j, S.n - S.i - S.j), (S.u, S.v, S.w)),
        mpmath.mpf(factorial(S.n))
        / (factorial(S.i) * factorial(S.j) * factorial(S.n - S.i - S.j))
        * S.u**S.i
        * S.v**S.j
        * S.w ** (S.n - S.i - S.j),
    )


def _TB_num(m: int, a: int, c: int, U: tuple) -> Any:
    return tr.tri_bernstein3((a, c, m - a - c), U)


IJ = {n: Natural(0), i: IndexRange(0, n), j: IndexRange(0, n - i), u: Real(), v: Real(), w: Real()}


def _n_thm17(S: Any) -> tuple:
    U = (S.u, S.v, S.w)
    return (
        _TB_num(S.n, S.i, S.j, U),
        S.u * _TB_num(S.n - 1, S.i - 1, S.j, U)
        + S.v * _TB_num(S.n - 1, S.i, S.j - 1, U)
        + S.w * _TB_num(S.n - 1, S.i, S.j, U),
    )


def _b_thm17(deg: int) -> list:
    return [
        (
            sB(key, U3),
            sp.expand(
                u * sB((key[0] - 1, key[1], key[2]), U3)
                + v * sB((key[0], key[1] - 1, key[2]), U3)
                + w * sB((key[0], key[1], key[2] - 1), U3)
            ),
        )
        for key in keys(deg)
    ]


def _nf(x: int) -> mpmath.mpf:
    return mpmath.mpf(factorial(x))


def _n_step1(S: Any) -> tuple:
    nn, a, c = S.n, S.i, S.j
    U = (S.u, S.v, S.w)
    if a < 1:
        return mpmath.mpf(0), mpmath.mpf(0)
    return (
        S.u * _TB_num(nn - 1, a - 1, c, U),
        _nf(nn - 1) / (_nf(a - 1) * _nf(c) * _nf(nn - a - c)) * S.u**a * S.v**c * S.w ** (nn - a - c),
    )


def _step2_val(nn: int, a: int, c: int) -> tuple:
    k_ = nn - a - c
    lhs = (
        _nf(nn - 1) / (_nf(a - 1) * _nf(c) * _nf(k_))
        + _nf(nn - 1) / (_nf(a) * _nf(c - 1) * _nf(k_))
        + _nf(nn - 1) / (_nf(a) * _nf(c) * _nf(k_ - 1))
    )
    return lhs, _nf(nn) / (_nf(a) * _nf(c) * _nf(k_))


IJ111 = {n: Natural(3), i: IndexRange(1, n - 2), j: IndexRange(1, n - i - 1)}


def _n_step2(S: Any) -> tuple:
    return _step2_val(S.n, S.i, S.j)


def _n_step3(S: Any) -> tuple:
    lhs, _ = _step2_val(S.n, S.i, S.j)
    return lhs * _nf(S.i) * _nf(S.j) * _nf(S.n - S.i - S.j) / _nf(S.n - 1), mpmath.mpf(S.n)


BPRINT = sym(r"B^n_{\mathbf{i}}(\mathbf{u})")
CLAIMS += [
    claim(
        "eq5.8",
        "(5.8): B_i^n(u) = n!/(i! j! k!) u^i v^j w^k (encoded with binomials and the zero convention)",
        S54,
        "(5.8)",
        "Bernstein polynomials of two variables",
        eq(BFACT, TB(n, i, j)),
        TermIdentity(BFACT, TB(n, i, j), TRI, HOM),
        expect=Verdict.PROVED_GENERAL,
        kind=Kind.DEFINITION,
        symbols=IJ,
        numeric=_n_b,
        note="A definition: proved that the printed multinomial form equals the encoding "
        "binom(n, i) binom(n-i, j) u^i v^j w^(n-i-j) used by the general proofs on "
        "i, j, k >= 0; B := 0 for a negative index is the zero convention of binom.",
    ),
    claim(
        "thm17",
        "Izrek 17 (5.9): B_i^n = u B^{n-1}_{i-e1} + v B^{n-1}_{i-e2} + w B^{n-1}_{i-e3}",
        S54,
        "Izrek 17, (5.9)",
        "recursion of the Bernstein polynomials",
        eq(TB(n, i, j), u * TB(n - 1, i - 1, j) + v * TB(n - 1, i, j - 1) + w * TB(n - 1, i, j)),
        Argued(THM17, PerDegree(_b_thm17, "every multi-index", lo=1)),
        expect=Verdict.PROVED_GENERAL,
        symbols={**IJ, n: Natural(1)},
        numeric=_n_thm17,
        uses=(f"{KEY}:eq5.8", f"{KEY}:thm17/step2"),
        note="For all n >= 1 (B^{n-1} needs n >= 1; at n = 0 the right side is 0) and i + j + k = n "
        "(k = n - i - j), boundary cases split; u, v, w "
        "independent and declared nonzero for the power rewrites -- both sides are "
        "polynomials, so the identity extends to u, v, w = 0.",
    ),
    claim(
        "thm17/step1",
        "Proof of Izrek 17: u B^{n-1}_{i-e1} = (n-1)!/((i-1)! j! k!) u^i v^j w^k",
        S54,
        "proof of Izrek 17",
        "first display",
        eq(u * TB(n - 1, i - 1, j), fa(n - 1) / (fa(i - 1) * fa(j) * fa(kk)) * u**i * v**j * w**kk),
        TermIdentity(
            u * TB(n - 1, i - 1, j),
            fa(n - 1) / (fa(i - 1) * fa(j) * fa(kk)) * u**i * v**j * w**kk,
            I1,
            HOM,
            nonzero=HOM,
        ),
        expect=Verdict.PROVED_GENERAL,
        numeric=_n_step1,
        symbols={
            n: Natural(1),
            i: IndexRange(1, n),
            j: IndexRange(0, n - i),
            u: Real(),
            v: Real(),
            w: Real(),
        },
        note="On i >= 1 (where (i-1)! is defined); for i = 0 the left side is 0 by (5.8).",
    ),
    claim(
        "thm17/step2",
        "Proof of Izrek 17: (n-1)!/((i-1)!j!k!) + (n-1)!/(i!(j-1)!k!) + (n-1)!/(i!j!(k-1)!) = n!/(i!j!k!)",
        S54,
        "proof of Izrek 17",
        "second display",
        eq(STEP2_L, fa(n) / (fa(i) * fa(j) * fa(kk))),
        TermIdentity(STEP2_L, fa(n) / (fa(i) * fa(j) * fa(kk)), I111),
        expect=Verdict.PROVED_GENERAL,
        symbols=IJ111,
        numeric=_n_step2,
        note="On i, j, k >= 1 where every factorial is defined; an index 0 drops its term "
        "(zero convention), which thm17 covers with its boundary cases.",
    ),
    claim(
        "thm17/step3",
        "Proof of Izrek 17: multiplying by i! j! k!/(n-1)! and using i + j + k = n",
        S54,
        "proof of Izrek 17",
        "Pomnožimo enačbo z i j k",
        eq(STEP2_L * fa(i) * fa(j) * fa(kk) / fa(n - 1), n),
        TermIdentity(STEP2_L * fa(i) * fa(j) * fa(kk) / fa(n - 1), n, I111),
        expect=Verdict.PROVED_GENERAL,
        symbols=IJ111,
        numeric=_n_step3,
        note="The extraction prints the multiplier as 'i j k'; the factorial quotients cancel to "
        "i + j + k only with i! j! k!/(n-1)!, which is encoded (the step is an instruction, "
        "not a formula).",
    ),
    claim(
        "thm18/base",
        "Proof of Izrek 18, r = 0: sum_{|j|=0} b_{i+j} B^0_j = b_i",
        S54,
        "proof of Izrek 18",
        "induction base",
        eq(SJ(PI(j1, j2, -j1 - j2) * TB(0, j1, j2), 0), b[i1, i2, i3]),
        TH18_BASE,
        expect=Verdict.PROVED_GENERAL,
        symbols={},
        numeric=lambda S: (mpmath.mpf(1), mpmath.mpf(1)),
        note="Trivial base case; numeric encoding: the one-term sum (nothing to evaluate).",
    ),
    claim(
        "thm18/step3",
        "Proof of Izrek 18, line 2 = line 3: u sum_{|j|=r} b_{i+j+e1} B^r_j + ... = "
        "sum_{|j|=r+1} (u b_{i+j} B^r_{j-e1} + v b_{i+j} B^r_{j-e2} + w b_{i+j} B^r_{j-e3})",
        S54,
        "proof of Izrek 18",
        "lines 2-3",
        eq(TH18_L2, TH18_L3),
        TH18_S3,
        expect=Verdict.PROVED_GENERAL,
        symbols={},
        numeric=lambda S: (mpmath.mpf(1), mpmath.mpf(1)),
        note="Index shifts j + e_m -> j; the terms with j_m = 0 vanish (zero convention). The "
        "numeric side of this step is covered by thm18.",
    ),
    claim(
        "thm18/step4",
        "Proof of Izrek 18, line 3 = line 4: = sum_{|j|=r+1} b_{i+j} B^{r+1}_j (by (5.9))",
        S54,
        "proof of Izrek 18",
        "lines 3-4",
        eq(TH18_L3, TH18_L4),
        TH18_S4,
        expect=Verdict.PROVED_GENERAL,
        symbols={},
        numeric=lambda S: (mpmath.mpf(1), mpmath.mpf(1)),
        uses=(f"{KEY}:thm17",),
        note="Three blocks over the same point merged; the coefficient identity is (5.9).",
    ),
    claim(
        "thm18",
        "Izrek 18 (5.10): b_i^r(u) = sum_{|j|=r} b_{i+j} B_j^r(u), |i| = n - r",
        S54,
        "Izrek 18, (5.10)",
        "intermediate points in Bernstein form",
        eq(
            sym(r"\mathbf{b}^r_{\mathbf{i}}(\mathbf{u})"),
            sym(
                r"\sum_{|\mathbf{j}|=r}\mathbf{b}_{\mathbf{i}+"
                r"\mathbf{j}}B^r_{\mathbf{j}}(\mathbf{u})"
            ),
        ),
        Argued(Deduction(THM18_PREMISES, THM18_ARG), PerDegree(_b_thm18, "all r, i", check_all(_n_thm18))),
        expect=Verdict.PROVED_GENERAL,
        uses=(f"{KEY}:thm18/base", f"{KEY}:thm18/step3", f"{KEY}:thm18/step4", f"{KEY}:thm17"),
    ),
    claim(
        "eq5.11",
        "(5.11): b^n(u) = b_0^n(u) = sum_{|j|=n} b_j B_j^n(u)",
        S54,
        "(5.11)",
        "r = n in Izrek 18",
        eq(sym(r"\mathbf{b}^n_{\mathbf{0}}(\mathbf{u})"), PATCH),
        Argued(
            Deduction((f"{KEY}:thm18",), "Izrek 18 at r = n, i = 0."),
            PerDegree(_b_511, "b_0^n against the Bernstein sum", check_all(_n_511)),
        ),
        expect=Verdict.PROVED_GENERAL,
        uses=(f"{KEY}:thm18",),
    ),
    claim(
        "eq5.12",
        "(5.12): b^n(u) = sum_{|j|=n-r} b_j^r(u) B_j^{n-r}(u), 0 <= r <= n",
        S54,
        "(5.12)",
        "patch from the intermediate points",
        eq(
            sym(r"\mathbf{b}^n(\mathbf{u})"),
            sym(
                r"\sum_{|\mathbf{j}|=n-r}\mathbf{b}^r_{\mathbf{j}}(\mathbf{u})"
                r"B^{n-r}_{\mathbf{j}}(\mathbf{u})"
            ),
        ),
        Argued(
            Deduction(
                (f"{KEY}:thm18", f"{KEY}:eq5.11"),
                "By (5.4) the levels r..n of the scheme of the net b are the levels "
                "0..n-r of the scheme of the net {b_j^r(u)}; (5.11) (Izrek 18 at r = n) for that "
                "net of degree n - r, proved for independent points and hence for any points, "
                "gives the claim.",
            ),
            PerDegree(_b_512, "every r", check_all(_n_512)),
        ),
        expect=Verdict.PROVED_GENERAL,
        uses=(f"{KEY}:thm18", f"{KEY}:eq5.11"),
    ),
]


# == 5.5 directional derivatives ============================================================

k1 = n - 1 - i - j
LINE2 = n * S2(
    binom(n - 1, i - 1) * binom(n - i, j) * u ** (i - 1) * v**j * w ** (n - i - j) * b[i, j, n - i - j], n
)
LINE3 = n * S2(fa(n - 1) / (fa(i) * fa(j) * fa(k1)) * u**i * v**j * w**k1 * b[i + 1, j, k1], n - 1)
LINE4 = n * S2(b[i + 1, j, k1] * TB(n - 1, i, j), n - 1)
PD_L1 = SumIdentity(differentiate(PATCH, u), LINE2, HOM, nonzero=HOM)
PD_L2 = SumIdentity(LINE2, LINE3, HOM, nonzero=HOM, param_domain=NPOS)
PD_L3 = SumIdentity(LINE3, LINE4, HOM, param_domain=NPOS)
PD_V = SumIdentity(
    differentiate(PATCH, v),
    n * S2(b[i, j + 1, k1] * TB(n - 1, i, j), n - 1),
    HOM,
    nonzero=HOM,
    param_domain=NPOS,
)
PD_W = SumIdentity(
    differentiate(PATCH, w),
    n * S2(b[i, j, k1 + 1] * TB(n - 1, i, j), n - 1),
    HOM,
    nonzero=HOM,
    param_domain=NPOS,
)
DHOM = (u, v, w, d, e, f)
B1D = d * b[i + 1, j, k1] + e * b[i, j + 1, k1] + f * b[i, j, k1 + 1]
RHS514 = n * S2(B1D * TB(n - 1, i, j), n - 1)
DDIR = d * differentiate(PATCH, u) + e * differentiate(PATCH, v) + f * differentiate(PATCH, w)
EQ514 = SumIdentity(DDIR, RHS514, DHOM, nonzero=HOM, param_domain=NPOS)
EQ519_STEP = TermIdentity(
    fa(n) / fa(n - r) * (n - r), fa(n) / fa(n - r - 1), LinearDomain((n, r), [r, n - r - 1])
)

i_, j_ = sp.symbols("i j", integer=True)


def S4(term: sp.Expr, m1: Any, m2: Any) -> sp.Sum:
    """sum_{|(i, j, .)| = m1} sum_{|(l1, l2, .)| = m2} term."""
    return sp.Sum(sp.Sum(sp.Sum(sp.Sum(term, (l2, 0, m2 - l1)), (l1, 0, m2)), (j, 0, m1 - i)), (i, 0, m1))


L19D = S4(b[i + l1, j + l2, n - i - j - l1 - l2] * TB(r, l1, l2, DIR[:2] + (f,)) * TB(n - r, i, j), n - r, r)
R20D = S4(b[i + l1, j + l2, n - i - j - l1 - l2] * TB(n - r, l1, l2) * TB(r, i, j, DIR[:2] + (f,)), r, n - r)
#: finite Fubini by the sum algebra (inner sums over b_{i+l}: compared whole after renaming i <-> l)
SWAP = SumIdentity(L19D, R20D, (d, e, f, u, v, w), params=(n, r),
                   param_domain=LinearDomain((n, r), [r, n - r]))
EDGE = SumIdentity(
    S2(b[i, j, n - i - j] * TB(n, i, j), n),
    sp.Sum(b[0, j, n - j] * TB(n, 0, j), (j, 0, n)),
    (v, w),
    subs={u: sp.S.Zero},
)


def Dop(F: sp.Expr, D: tuple = DIR) -> sp.Expr:
    """(5.13): D_d F = d F_u + e F_v + f F_w (partial derivatives of the homogeneous form)."""
    return sp.expand(D[0] * sp.diff(F, u) + D[1] * sp.diff(F, v) + D[2] * sp.diff(F, w))


def Dpow(F: sp.Expr, order: int, D: tuple = DIR) -> sp.Expr:
    for _ in range(order):
        F = Dop(F, D)
    return F


def _b_partial(deg: int) -> list:
    net = snet(deg)
    bz = sbez(net, U3)
    l2_ = deg * sp.Add(
        *[
            fa(deg - 1) / (fa(a - 1) * fa(c) * fa(k_)) * u ** (a - 1) * v**c * w**k_ * net[(a, c, k_)]
            for a, c, k_ in keys(deg)
            if a >= 1
        ]
    )
    l3_ = deg * sp.Add(
        *[
            fa(deg - 1) / (fa(a) * fa(c) * fa(k_)) * u**a * v**c * w**k_ * net[(a + 1, c, k_)]
            for a, c, k_ in keys(deg - 1)
        ]
    )
    l4_ = deg * sp.Add(*[net[(a + 1, c, k_)] * sB((a, c, k_), U3) for a, c, k_ in keys(deg - 1)])
    pv_ = deg * sp.Add(*[net[(a, c + 1, k_)] * sB((a, c, k_), U3) for a, c, k_ in keys(deg - 1)])
    pw_ = deg * sp.Add(*[net[(a, c, k_ + 1)] * sB((a, c, k_), U3) for a, c, k_ in keys(deg - 1)])
    return [(sp.diff(bz, u), l2_), (l2_, l3_), (l3_, l4_), (sp.diff(bz, v), pv_), (sp.diff(bz, w), pw_)]


def _pick(which: list[int]) -> Any:
    return lambda deg: [_b_partial(deg)[q] for q in which]


def _n_partial(which: int) -> Any:
    def trial(rng: random.Random) -> list:
        deg = rng.randint(1, 6)
        net = nnet(rng, deg)
        uu = nbary(rng)
        D = [(1, 0, 0), (0, 1, 0), (0, 0, 1)][which]  # the partial derivative of the homogeneous form
        shift = [(1, 0, 0), (0, 1, 0), (0, 0, 1)][which]
        sub = {
            key: net[tuple(a + c for a, c in zip(key, shift, strict=True))]
            for key in tr.multi_indices(deg - 1)
        }
        rhs = tuple(deg * x for x in nbern_sum(sub, uu))
        return [(ndiff_dir(net, uu, D, 1), rhs)]

    return trial


def _b_514(deg: int) -> list:
    net = snet(deg)
    lev1 = slevels(net, [DIR])[1]
    return [
        (Dop(sbez(net, U3)), sp.expand(deg * sp.Add(*[lev1[key] * sB(key, U3) for key in keys(deg - 1)])))
    ]


def _n_514(rng: random.Random) -> list:
    deg = rng.randint(1, 6)
    net = nnet(rng, deg)
    uu, D = nbary(rng), nbary(rng, 0)
    br = {
        key: tuple(
            mp(D[0]) * mp(x) + mp(D[1]) * mp(y) + mp(D[2]) * mp(z)
            for x, y, z in zip(
                net[(key[0] + 1, key[1], key[2])],
                net[(key[0], key[1] + 1, key[2])],
                net[(key[0], key[1], key[2] + 1)],
                strict=True,
            )
        )
        for key in tr.multi_indices(deg - 1)
    }
    return [(ndiff_dir(net, uu, D, 1), tuple(deg * x for x in nbern_sum(br, uu)))]


def _b_516(deg: int) -> list:
    net = snet(deg)
    return [(Dop(sbez(net, U3)), sp.expand(deg * sblossom(net, [DIR] + [U3] * (deg - 1))))] if deg else []


def _n_516(rng: random.Random) -> list:
    deg = rng.randint(1, 6)
    net = nnet(rng, deg)
    uu, D = nbary(rng), nbary(rng, 0)
    return [(ndiff_dir(net, uu, D, 1), tuple(deg * x for x in tr.tri_blossom(net, [D] + [uu] * (deg - 1))))]


def _b_519(deg: int) -> list:
    net = snet(deg)
    bz = sbez(net, U3)
    out = []
    for rr in range(deg + 1):
        lev = slevels(net, [DIR] * rr)[rr]
        rhs = fa(deg) / fa(deg - rr) * sp.Add(*[lev[key] * sB(key, U3) for key in keys(deg - rr)])
        out.append((Dpow(bz, rr), sp.expand(rhs)))
    return out


def _n_519(rng: random.Random) -> list:
    deg = rng.randint(0, 5)
    net = nnet(rng, deg)
    uu, D = nbary(rng), nbary(rng, 0)
    out = []
    for rr in range(min(deg, 3) + 1):
        lev = tr.tri_casteljau(net, D, all_levels=True)[rr] if deg else net
        out.append(
            (
                ndiff_dir(net, uu, D, rr),
                tuple(mpmath.mpf(factorial(deg) // factorial(deg - rr)) * x for x in nbern_sum(lev, uu)),
            )
        )
    return out


def _b_517(deg: int) -> list:
    net = snet(deg)
    bz = sbez(net, U3)
    return [
        (Dpow(bz, rr), sp.expand(fa(deg) / fa(deg - rr) * sblossom(net, [DIR] * rr + [U3] * (deg - rr))))
        for rr in range(deg + 1)
    ]


def _n_517(rng: random.Random) -> list:
    deg = rng.randint(0, 5)
    net = nnet(rng, deg)
    uu, D = nbary(rng), nbary(rng, 0)
    return [
        (
            ndiff_dir(net, uu, D, rr),
            tuple(
                mpmath.mpf(factorial(deg) // factorial(deg - rr)) * x
                for x in tr.tri_blossom(net, [D] * rr + [uu] * (deg - rr))
            ),
        )
        for rr in range(min(deg, 3) + 1)
    ]


D2 = sp.symbols("g h", real=True)
DIR2 = (D2[0], D2[1], -D2[0] - D2[1])


def _b_518(deg: int) -> list:
    net = snet(deg)
    bz = sbez(net, U3)
    out = []
    for rr in range(deg + 1):
        for ss in range(deg - rr + 1):
            lhs = Dpow(Dpow(bz, ss, DIR2), rr, DIR)
            rhs = (
                fa(deg) / fa(deg - rr - ss) * sblossom(net, [DIR] * rr + [DIR2] * ss + [U3] * (deg - rr - ss))
            )
            out.append((lhs, sp.expand(rhs)))
    return out


def _n_518(rng: random.Random) -> list:
    deg = rng.randint(0, 4)
    net = nnet(rng, deg, 1)
    uu, Da, Db = nbary(rng), nbary(rng, 0), nbary(rng, 0)
    out = []
    for rr in range(min(deg, 2) + 1):
        for ss in range(min(deg - rr, 2) + 1):

            def F(x: Any, y: Any) -> Any:
                pt = [mp(a) + x * mp(c) + y * mp(g) for a, c, g in zip(uu, Da, Db, strict=True)]
                return tr.tri_bezier(net, pt)[0]

            lhs = mpmath.diff(F, (0, 0), (rr, ss)) if rr + ss else F(0, 0)
            rhs = (
                mpmath.mpf(factorial(deg) // factorial(deg - rr - ss))
                * tr.tri_blossom(net, [Da] * rr + [Db] * ss + [uu] * (deg - rr - ss))[0]
            )
            out.append((lhs, rhs))
    return out


def _b_swap(deg: int) -> list:
    net = snet(deg)
    out = []
    for rr in range(deg + 1):
        lhs = sp.Add(
            *[
                net[tuple(a + c for a, c in zip(al, be, strict=True))] * sB(be, DIR) * sB(al, U3)
                for al in keys(deg - rr)
                for be in keys(rr)
            ]
        )
        rhs = sp.Add(
            *[
                net[tuple(a + c for a, c in zip(al, be, strict=True))] * sB(al, DIR) * sB(be, U3)
                for al in keys(rr)
                for be in keys(deg - rr)
            ]
        )
        out.append((sp.expand(lhs), sp.expand(rhs)))
    return out


def _b_520(deg: int) -> list:
    net = snet(deg)
    bz = sbez(net, U3)
    out = []
    for rr in range(deg + 1):
        lev = slevels(net, [U3] * (deg - rr))[deg - rr]
        rhs = fa(deg) / fa(deg - rr) * sp.Add(*[lev[key] * sB(key, DIR) for key in keys(rr)])
        out.append((Dpow(bz, rr), sp.expand(rhs)))
    return out


def _n_520(rng: random.Random) -> list:
    deg = rng.randint(0, 5)
    net = nnet(rng, deg)
    uu, D = nbary(rng), nbary(rng, 0)
    levels = tr.tri_casteljau(net, uu, all_levels=True)
    return [
        (
            ndiff_dir(net, uu, D, rr),
            tuple(
                mpmath.mpf(factorial(deg) // factorial(deg - rr)) * x for x in nbern_sum(levels[deg - rr], D)
            ),
        )
        for rr in range(min(deg, 3) + 1)
    ]


def _b_520r1(deg: int) -> list:
    if deg == 0:
        return []
    net = snet(deg)
    lev = slevels(net, [U3] * (deg - 1))[deg - 1]
    return [
        (Dop(sbez(net, U3)), sp.expand(deg * (DIR[0] * lev[E[0]] + DIR[1] * lev[E[1]] + DIR[2] * lev[E[2]])))
    ]


def _n_520r1(rng: random.Random) -> list:
    deg = rng.randint(1, 6)
    net = nnet(rng, deg)
    uu, D = nbary(rng), nbary(rng, 0)
    lev = tr.tri_casteljau(net, uu, all_levels=True)[deg - 1]
    return [
        (
            ndiff_dir(net, uu, D, 1),
            tuple(
                deg * (mp(D[0]) * x + mp(D[1]) * y + mp(D[2]) * z)
                for x, y, z in zip(lev[E[0]], lev[E[1]], lev[E[2]], strict=True)
            ),
        )
    ]


def _b_tangent(deg: int) -> list:
    if deg == 0:
        return []
    net = snet(deg)
    lev = slevels(net, [U1] * (deg - 1))[deg - 1]
    P1, P2, P3 = lev[E[0]], lev[E[1]], lev[E[2]]
    bz = sbez(net, U1)
    Dd = sp.expand(
        DIR[0] * sp.diff(sbez(net, U3), u)
        + DIR[1] * sp.diff(sbez(net, U3), v)
        + DIR[2] * sp.diff(sbez(net, U3), w)
    ).subs(w, 1 - u - v)
    return [
        (bz, sp.expand(u * P1 + v * P2 + (1 - u - v) * P3)),
        (sp.expand(Dd), sp.expand(deg * (d * (P1 - P3) + e * (P2 - P3)))),
    ]


def _n_tangent(rng: random.Random) -> list:
    deg = rng.randint(1, 6)
    net = nnet(rng, deg)
    uu, D = nbary(rng), nbary(rng, 0)
    lev = tr.tri_casteljau(net, uu, all_levels=True)[deg - 1]
    P1, P2, P3 = (tuple(mp(c) for c in lev[ee]) for ee in E)
    nrm = (
        (P1[1] - P3[1]) * (P2[2] - P3[2]) - (P1[2] - P3[2]) * (P2[1] - P3[1]),
        (P1[2] - P3[2]) * (P2[0] - P3[0]) - (P1[0] - P3[0]) * (P2[2] - P3[2]),
        (P1[0] - P3[0]) * (P2[1] - P3[1]) - (P1[1] - P3[1]) * (P2[0] - P3[0]),
    )
    X = tr.tri_bezier(net, uu)
    dX = ndiff_dir(net, uu, D, 1)
    dot = mpmath.fsum(a * (x - p) for a, x, p in zip(nrm, X, P3, strict=True))
    dot2 = mpmath.fsum(a * x for a, x in zip(nrm, dX, strict=True))
    return [((dot, dot2), (mpmath.mpf(0), mpmath.mpf(0)))]


def _b_corner(deg: int) -> list:
    if deg == 0:
        return []
    net = snet(deg)
    out = []
    for ee in E:
        lev = slevels(net, [ee] * (deg - 1))[deg - 1]
        for em in E:
            key = tuple((deg - 1) * ee[c] + em[c] for c in range(3))
            out.append((lev[em], net[key]))
    return out


def _n_corner(rng: random.Random) -> list:
    deg = rng.randint(1, 6)
    net = nnet(rng, deg)
    lev = tr.tri_casteljau(net, E[1], all_levels=True)[deg - 1]
    return [
        (lev[E[0]], tuple(mp(c) for c in net[(1, deg - 1, 0)])),
        (lev[E[1]], tuple(mp(c) for c in net[(0, deg, 0)])),
        (lev[E[2]], tuple(mp(c) for c in net[(0, deg - 1, 1)])),
    ]


EDGE_U = (0, v, w)


def _b_521(deg: int) -> list:
    net = snet(deg)
    bz = sbez(net, U3)
    out = []
    for rr in range(deg + 1):
        lev = slevels(net, [DIR] * rr)[rr]
        rhs = (
            fa(deg)
            / fa(deg - rr)
            * sp.Add(
                *[lev[(0, c, deg - rr - c)] * sB((0, c, deg - rr - c), EDGE_U) for c in range(deg - rr + 1)]
            )
        )
        out.append((Dpow(bz, rr).subs(u, 0), sp.expand(rhs)))
    return out


def _n_521(rng: random.Random) -> list:
    deg = rng.randint(0, 5)
    net = nnet(rng, deg)
    x = fr(rng, 0, 1, 97)
    uu, D = (0, x, 1 - x), nbary(rng, 0)
    out = []
    for rr in range(min(deg, 3) + 1):
        lev = tr.tri_casteljau(net, D, all_levels=True)[rr] if deg else net
        sub = {key: p for key, p in lev.items()}
        out.append(
            (
                ndiff_dir(net, uu, D, rr),
                tuple(mpmath.mpf(factorial(deg) // factorial(deg - rr)) * c for c in nbern_sum(sub, uu)),
            )
        )
    return out


def _b_rows(deg: int) -> list:
    net = snet(deg)
    bz = sbez(net, U3)
    out = []
    for rr in range(deg + 1):
        expr = sp.expand(Dpow(bz, rr).subs(u, 0))
        out += [(expr.coeff(net[key]), sp.S.Zero) for key in keys(deg) if key[0] > rr]
    return out


def _n_rows(rng: random.Random) -> list:
    deg = rng.randint(1, 5)
    net = nnet(rng, deg)
    rr = rng.randint(0, deg - 1)
    other = {key: (p if key[0] <= rr else tuple(c + fr(rng) for c in p)) for key, p in net.items()}
    x = fr(rng, 0, 1, 97)
    D = nbary(rng, 0)
    return [
        (ndiff_dir(net, (0, x, 1 - x), D, q), ndiff_dir(other, (0, x, 1 - x), D, q)) for q in range(rr + 1)
    ]


DB = sym(r"D_{\mathbf{d}}\mathbf{b}^n(\mathbf{u})")


def dclaim(
    label: str,
    title: str,
    printed: str,
    where: str,
    statement: Any,
    proof: Any,
    build: Any,
    num: Any,
    uses: tuple = (),
    lo: int = 0,
    hi: int | None = 6,
    **kw: Any,
) -> Claim:
    return claim(
        label,
        title,
        S55,
        printed,
        where,
        statement,
        Argued(proof, PerDegree(build, where, check_all(num), lo=lo, hi=hi)),
        expect=Verdict.PROVED_GENERAL,
        uses=uses,
        **kw,
    )


CLAIMS += [
    claim(
        "eq5.13",
        "(5.13): D_d x = d x_u + e x_v + f x_w is the tangent of the image of the line "
        "u + t d at t = 0 (the geometric interpretation)",
        S55,
        "(5.13)",
        "directional derivative",
        eq(DB, sym(r"d\mathbf{x}_u+e\mathbf{x}_v+f\mathbf{x}_w")),
        PerDegree(
            lambda deg: [
                (
                    Dop(sbez(snet(deg), U3)),
                    sp.expand(
                        sp.diff(
                            sbez(snet(deg), tuple(a + t * c for a, c in zip(U3, DIR, strict=True))), t
                        ).subs(t, 0)
                    ),
                )
            ],
            "d/dt b(u + t d) at t = 0 against (5.13)",
            check_all(_n_514),
        ),
        kind=Kind.DEFINITION,
        note="A definition; checked that for the patch it is the derivative along the line through "
        "u parallel to d (chain rule), as the text interprets it.",
    ),
    claim(
        "tri/partial/line1",
        "Partial derivative, line 1 -> 2: d/du sum n!/(i!j!k!) u^i v^j w^k b_i = "
        "n sum (n-1)!/((i-1)! j! k!) u^{i-1} v^j w^k b_i",
        S55,
        "derivation of (5.14)",
        "lines 1-2",
        eq(sp.Derivative(PATCH, u), LINE2),
        Argued(PD_L1, PerDegree(_pick([0]), "line 1-2", check_all(_n_partial(0)), lo=1)),
        expect=Verdict.PROVED_GENERAL,
        note="The sum is finite: differentiated summand by summand (casteljau.symbolic.sums."
        "differentiate); d/du of u^i is i u^(i-1); the (i-1)! of the text is read with the zero "
        "convention (the encoded binom(n-1, i-1) binom(n-i, j)).",
    ),
    claim(
        "tri/partial/line2",
        "Partial derivative, line 2 -> 3: the index shift i - 1 -> i",
        S55,
        "derivation of (5.14)",
        "lines 2-3",
        eq(LINE2, LINE3),
        Argued(PD_L2, PerDegree(_pick([1]), "lines 2-3", check_all(_n_partial(0)), lo=1)),
        expect=Verdict.PROVED_GENERAL,
        symbols={n: Natural(1)},
        note="Re-indexing i -> i + 1 (the term i = 0 vanishes).",
    ),
    claim(
        "tri/partial/line3",
        "Partial derivative, line 3 -> 4: = n sum_{|i|=n-1} b_{i+e1} B_i^{n-1}(u)",
        S55,
        "derivation of (5.14)",
        "lines 3-4",
        eq(LINE3, LINE4),
        Argued(PD_L3, PerDegree(_pick([2]), "lines 3-4", check_all(_n_partial(0)), lo=1)),
        expect=Verdict.PROVED_GENERAL,
        symbols={n: Natural(1)},
        uses=(f"{KEY}:eq5.8",),
        note="(5.8) for degree n - 1. The extraction prints the last line with b_{i+e_i} (a bold "
        "multi-index i as the subscript of e); read as e_1, as the derivation requires.",
    ),
    claim(
        "tri/partial/v",
        "'Similarly' for v: d/dv b^n = n sum_{|i|=n-1} b_{i+e2} B_i^{n-1}(u)",
        S55,
        "derivation of (5.14)",
        "Podobno dobimo še parcialna odvoda glede na v",
        eq(sp.Derivative(PATCH, v), n * S2(b[i, j + 1, k1] * TB(n - 1, i, j), n - 1)),
        Argued(PD_V, PerDegree(_pick([3]), "d/dv", check_all(_n_partial(1)), lo=1)),
        expect=Verdict.PROVED_GENERAL,
        symbols={n: Natural(1)},
        note="As for u (summand-by-summand derivative, then the index shift).",
    ),
    claim(
        "tri/partial/w",
        "'Similarly' for w: d/dw b^n = n sum_{|i|=n-1} b_{i+e3} B_i^{n-1}(u)",
        S55,
        "derivation of (5.14)",
        "Podobno ... glede na w",
        eq(sp.Derivative(PATCH, w), n * S2(b[i, j, k1 + 1] * TB(n - 1, i, j), n - 1)),
        Argued(PD_W, PerDegree(_pick([4]), "d/dw", check_all(_n_partial(2)), lo=1)),
        expect=Verdict.PROVED_GENERAL,
        symbols={n: Natural(1)},
        note="As for u (summand-by-summand derivative, then the index shift).",
    ),
    dclaim(
        "eq5.14",
        "(5.14): D_d b^n = n sum_{|i|=n-1} [d b_{i+e1} + e b_{i+e2} + f b_{i+e3}] B_i^{n-1}",
        "(5.14)",
        "directional derivative of the patch",
        eq(DB, RHS514),
        EQ514,
        _b_514,
        _n_514,
        lo=1,
        symbols={n: Natural(1)},
        uses=(f"{KEY}:eq5.13", f"{KEY}:tri/partial/line3", f"{KEY}:tri/partial/v", f"{KEY}:tri/partial/w"),
    ),
    dclaim(
        "eq5.15",
        "(5.15): D_d b^n = n sum_{|i|=n-1} b_i^1(d) B_i^{n-1}(u)",
        "(5.15)",
        "one de Casteljau step with d",
        eq(DB, n * S2(sym(r"\mathbf{b}^1_{\mathbf{i}}(\mathbf{d})") * TB(n - 1, i, j), n - 1)),
        Deduction(
            (f"{KEY}:eq5.14",),
            "By (5.4), b_i^1(d) = d b_{i+e1} + e b_{i+e2} + f b_{i+e3}: the bracket of (5.14).",
        ),
        _b_514,
        _n_514,
        lo=1,
        symbols={n: Natural(1)},
        uses=(f"{KEY}:eq5.14",),
    ),
    dclaim(
        "eq5.16",
        "(5.16): D_d b^n(u) = n b[d, u^<n-1>]",
        "(5.16)",
        "in blossom form",
        eq(DB, n * sym(r"\mathbf{b}[\mathbf{d},\mathbf{u}^{\langle n-1\rangle}]")),
        Deduction(
            (f"{KEY}:eq5.15", f"{KEY}:eq5.11"),
            "b[d, u^<n-1>] is (5.4) with d at step 1 and u at steps 2..n, i.e. de Casteljau at u of the "
            "degree n-1 net {b_i^1(d)}; by (5.11) (Izrek 18, for independent points, hence for any) it "
            "is sum b_i^1(d) B_i^{n-1}(u), so (5.15) is (5.16).",
        ),
        _b_516,
        _n_516,
        lo=1,
        hi=5,
        symbols={n: Natural(1)},
        uses=(f"{KEY}:eq5.15", f"{KEY}:eq5.11"),
    ),
    dclaim(
        "eq5.17",
        "(5.17): D_d^r b^n(u) = n!/(n-r)! b[d^<r>, u^<n-r>]",
        "(5.17)",
        "r-th derivative",
        eq(
            sym(r"D^r_{\mathbf{d}}\mathbf{b}^n(\mathbf{u})"),
            fa(n)
            / fa(n - r)
            * sym(r"\mathbf{b}[\mathbf{d}^{\langle r\rangle},\mathbf{u}^{\langle n-r\rangle}]"),
        ),
        Deduction(
            (f"{KEY}:eq5.19", f"{KEY}:eq5.11"),
            "(5.19), and b[d^<r>, u^<n-r>] = de Casteljau at u of the net {b_j^r(d)} = "
            "sum b_j^r(d) B_j^{n-r}(u) by (5.11) for that net.",
        ),
        _b_517,
        _n_517,
        hi=5,
        uses=(f"{KEY}:eq5.19", f"{KEY}:eq5.11"),
    ),
    dclaim(
        "eq5.18",
        "(5.18): D^{r,s}_{d1,d2} b^n(u) = n!/(n-r-s)! b[d1^<r>, d2^<s>, u^<n-r-s>]",
        "(5.18)",
        "mixed directional derivatives",
        eq(
            sym(r"D^{r,s}_{\mathbf{d}_1,\mathbf{d}_2}\mathbf{b}^n(\mathbf{u})"),
            fa(n)
            / fa(n - r - s_)
            * sym(
                r"\mathbf{b}[\mathbf{d}_1^{\langle r\rangle},\mathbf{d}_2^{\langle s\rangle},"
                r"\mathbf{u}^{\langle n-r-s\rangle}]"
            ),
        ),
        Deduction(
            (f"{KEY}:eq5.19", f"{KEY}:eq5.17", f"{KEY}:eq5.11"),
            "D_{d1}, D_{d2} are constant-coefficient operators and commute; D^r_{d1} b = n!/(n-r)! "
            "sum b_j^r(d1) B_j^{n-r}(u) (5.19); (5.19) with d2 for the degree n-r net {b_j^r(d1)} and "
            "then (5.11) for the net after s steps with d2 give the blossom with arguments d1^<r>, "
            "d2^<s>, u^<n-r-s> (in this order of de Casteljau steps).",
        ),
        _b_518,
        _n_518,
        hi=4,
        uses=(f"{KEY}:eq5.19", f"{KEY}:eq5.17"),
    ),
    claim(
        "eq5.19/step",
        "Induction step of (5.19): (n-r) n!/(n-r)! = n!/(n-r-1)!",
        S55,
        "(5.19)",
        "factor of one more derivative",
        eq(fa(n) / fa(n - r) * (n - r), fa(n) / fa(n - r - 1)),
        EQ519_STEP,
        expect=Verdict.PROVED_GENERAL,
        symbols={n: Natural(1), r: IndexRange(0, n - 1)},
        numeric=lambda S: (
            mpmath.mpf(factorial(S.n)) / factorial(S.n - S.r) * (S.n - S.r),
            mpmath.mpf(factorial(S.n)) / factorial(S.n - S.r - 1),
        ),
    ),
    dclaim(
        "eq5.19",
        "(5.19): D_d^r b^n(u) = n!/(n-r)! sum_{|j|=n-r} b_j^r(d) B_j^{n-r}(u)",
        "(5.19)",
        "r-th derivative in Bernstein form",
        eq(
            sym(r"D^r_{\mathbf{d}}\mathbf{b}^n(\mathbf{u})"),
            fa(n) / fa(n - r) * S2(sym(r"\mathbf{b}^r_{\mathbf{j}}(\mathbf{d})") * TB(n - r, i, j), n - r),
        ),
        Deduction(
            (f"{KEY}:eq5.15", f"{KEY}:eq5.11", f"{KEY}:eq5.19/step"),
            "Induction on r. r = 0 is (5.11). Step: D_d of sum_{|j|=n-r} b_j^r(d) B_j^{n-r}(u) is (5.15) "
            "for the degree n-r net {b_j^r(d)} (proved for independent points, hence for these), whose "
            "one-step points at d are b_j^{r+1}(d) by (5.4); the factor is (n-r) n!/(n-r)! = "
            "n!/(n-r-1)! (eq5.19/step).",
        ),
        _b_519,
        _n_519,
        hi=5,
        uses=(f"{KEY}:eq5.15", f"{KEY}:eq5.11", f"{KEY}:eq5.19/step"),
    ),
    claim(
        "eq5.20/swap",
        "(5.19) and (5.20) with (5.10) inserted are the same double sum "
        "sum_{|a|=n-r} sum_{|l|=r} b_{a+l} B_l^r(d) B_a^{n-r}(u) in the other order",
        S55,
        "(5.20)",
        "Z izvajanjem de Casteljauovega algoritma v drugem vrstnem redu",
        eq(L19D, R20D),
        Argued(SWAP, PerDegree(_b_swap, "both orders expanded", check_all(_n_520))),
        expect=Verdict.PROVED_GENERAL,
        symbols={},
        numeric=None,
        uses=(f"{KEY}:thm18",),
        note="The exchange of the order of summation (finite Fubini) by the sum algebra: the inner "
        "sums over b_{i+l} compared whole, the two summation multi-indices renamed into each other.",
    ),
    dclaim(
        "eq5.20",
        "(5.20): D_d^r b^n(u) = n!/(n-r)! sum_{|j|=r} b_j^{n-r}(u) B_j^r(d)",
        "(5.20)",
        "the other order",
        eq(
            sym(r"D^r_{\mathbf{d}}\mathbf{b}^n(\mathbf{u})"),
            fa(n)
            / fa(n - r)
            * S2(sym(r"\mathbf{b}^{n-r}_{\mathbf{j}}(\mathbf{u})") * TB(r, i, j, DIR[:2] + (f,)), r),
        ),
        Deduction(
            (f"{KEY}:eq5.19", f"{KEY}:thm18", f"{KEY}:eq5.20/swap"),
            "Insert (5.10) for b_j^r(d) in (5.19) and for b_j^{n-r}(u) in (5.20) (Izrek 18 holds for "
            "any triple in homogeneous form); the two double sums agree by eq5.20/swap.",
        ),
        _b_520,
        _n_520,
        hi=5,
        uses=(f"{KEY}:eq5.19", f"{KEY}:thm18", f"{KEY}:eq5.20/swap"),
    ),
    dclaim(
        "eq5.20/r1",
        "r = 1 in (5.20): D_d b^n = n (d b^{n-1}_{e1}(u) + e b^{n-1}_{e2}(u) + f b^{n-1}_{e3}(u))",
        "after (5.20)",
        "V enačbo (5.20) postavimo r = 1",
        eq(
            DB,
            n
            * sym(
                r"(d\mathbf{b}^{n-1}_{\mathbf{e}_1}+e\mathbf{b}^{n-1}_{\mathbf{e}_2}+f\mathbf{b}^{n-1}_"
                r"{\mathbf{e}_3})"
            ),
        ),
        Deduction(
            (f"{KEY}:eq5.20",),
            "(5.20) at r = 1 with B^1_{e1}(d) = d, B^1_{e2}(d) = e, B^1_{e3}(d) = f.",
        ),
        _b_520r1,
        _n_520r1,
        lo=1,
        symbols={n: Natural(1)},
        uses=(f"{KEY}:eq5.20",),
    ),
    claim(
        "tri/tangent-plane",
        "The points b^{n-1}_{e1}(u), b^{n-1}_{e2}(u), b^{n-1}_{e3}(u) span the tangent "
        "plane at b^n(u): b^n(u) is their combination with u, v, w and every D_d b^n is parallel to "
        "their plane",
        S55,
        "after (5.20)",
        "tangentno ravnino",
        sym(
            r"\mathbf{b}^n(\mathbf{u}),\ D_{\mathbf{d}}\mathbf{b}^n\in"
            r"\text{plane of }\mathbf{b}^{n-1}_{\mathbf{e}_m}"
        ),
        PerDegree(
            _b_tangent,
            "b = u P1 + v P2 + w P3, D_d b = n (d (P1 - P3) + e (P2 - P3)) for d+e+f = 0",
            check_all(_n_tangent),
            lo=1,
        ),
        uses=(f"{KEY}:eq5.20/r1",),
        note="The extraction lists b^{n-1}_{e3}(u) twice; the three points are those of e1, e2, e3.",
    ),
    claim(
        "tri/tangent-plane/corner",
        "At the corner b_{0,n,0} the tangent plane is spanned by b_{0,n,0}, "
        "b_{0,n-1,1}, b_{1,n-1,0} (analogously at b_{n,0,0}, b_{0,0,n})",
        S55,
        "after (5.20)",
        "V posebnem primeru - robni kontrolni točki",
        sym(
            r"\mathbf{b}^{n-1}_{\mathbf{e}_m}(\mathbf{e}_2)\in\{\mathbf{b}_{1,n-1,0},\mathbf{b}_{0,n,0},\mathbf{b}_{0,n-1,1}\}"
        ),
        PerDegree(_b_corner, "the points of level n-1 at each corner", check_all(_n_corner), lo=1),
        uses=(f"{KEY}:tri/tangent-plane", f"{KEY}:thm16"),
    ),
    claim(
        "eq5.21/edge",
        "At u = 0 only the terms with i = 0 of a Bernstein sum remain",
        S55,
        "(5.21)",
        "B_{i0}^{n-r}(u) at u = 0",
        eq(
            S2(b[i, j, n - i - j] * TB(n, i, j), n).subs(u, 0),
            sp.Sum(b[0, j, n - j] * TB(n, 0, j), (j, 0, n)),
        ),
        EDGE,
        expect=Verdict.PROVED_GENERAL,
        symbols={n: Natural(0)},
        numeric=lambda S: (mpmath.mpf(1), mpmath.mpf(1)),
        note="Zero base 0^i split off (i = 0 / i >= 1); the points stand for any net, here the "
        "net b^r(d) of (5.21). Numerically covered by eq5.21.",
    ),
    dclaim(
        "eq5.21",
        "(5.21): D_d^r b^n(u)|_{u=0} = n!/(n-r)! sum_{|i0|=n-r} b_{i0}^r(d) B_{i0}^{n-r}(u)|_{u=0}, "
        "i0 = (0, j, k)",
        "(5.21)",
        "derivatives at the edge u = 0",
        eq(
            sym(r"D^r_{\mathbf{d}}\mathbf{b}^n|_{u=0}"),
            fa(n)
            / fa(n - r)
            * sp.Sum(sym(r"\mathbf{b}^r_{0,j,n-r-j}(\mathbf{d})") * TB(n - r, 0, j), (j, 0, n - r)).subs(
                u, 0
            ),
        ),
        Deduction(
            (f"{KEY}:eq5.19", f"{KEY}:eq5.21/edge"),
            "(5.19) at u = 0 and eq5.21/edge for the net {b_j^r(d)}.",
        ),
        _b_521,
        _n_521,
        hi=5,
        uses=(f"{KEY}:eq5.19", f"{KEY}:eq5.21/edge"),
    ),
    claim(
        "eq5.21/rows",
        "The derivatives of order <= r at the edge u = 0 depend only on the r+1 rows "
        "b_{i,j,k}, i <= r, nearest the edge",
        S55,
        "after (5.21)",
        "odvisen le od r+1 vrstic",
        sym(r"\partial D^r_{\mathbf{d}}\mathbf{b}^n|_{u=0}/\partial\mathbf{b}_{ijk}=0,\ i>r"),
        PerDegree(
            _b_rows, "coefficient of every b_ijk with i > r in D_d^r b^n at u = 0 is 0", check_all(_n_rows)
        ),
        uses=(f"{KEY}:eq5.21",),
        note="Numeric: changing the rows i > r leaves the derivatives of order <= r at the edge unchanged.",
    ),
]


# == 5.6 extension and subdivision ==========================================================

NU = sp.symbols("nu1:4", real=True)  # the barycentric coordinates v of the point â


def _ext_net(net: dict, V: tuple) -> dict:
    deg = sum(next(iter(net)))
    return {key: sblossom(net, [V] * key[0] + [E[1]] * key[1] + [E[2]] * key[2]) for key in keys(deg)}


def _b_522(deg: int) -> list:
    net = snet(deg)
    c = _ext_net(net, NU)
    img = tuple(u * NU[q] + v * E[1][q] + w * E[2][q] for q in range(3))
    return [(sbez(c, U3), sbez(net, img))]


def _n_522(rng: random.Random) -> list:
    deg = rng.randint(0, 5)
    net = nnet(rng, deg)
    V = nbary(rng, spread=2)
    c = tr.extend(net, V)
    up = nbary(rng)
    img = tuple(up[0] * V[q] + up[1] * E[1][q] + up[2] * E[2][q] for q in range(3))
    return [(tr.tri_bezier(c, up), tr.tri_bezier(net, img))]


def _b_522c(deg: int) -> list:
    net = snet(deg)
    c = _ext_net(net, NU)
    out = []
    for key in keys(deg):
        lev = slevels(net, [NU] * key[0])[key[0]]
        out.append((c[key], lev[(0, key[1], key[2])]))
    return out


def _n_522c(rng: random.Random) -> list:
    deg = rng.randint(0, 6)
    net = nnet(rng, deg)
    V = nbary(rng, spread=2)
    c = tr.extend(net, V)
    levels = tr.tri_casteljau(net, V, all_levels=True)
    return [(c[key], levels[key[0]][(0, key[1], key[2])]) for key in c]


def _b_522e(deg: int) -> list:
    net = snet(deg)
    c = _ext_net(net, NU)
    return [(c[(0, c_, deg - c_)], net[(0, c_, deg - c_)]) for c_ in range(deg + 1)]


def _n_522e(rng: random.Random) -> list:
    deg = rng.randint(0, 6)
    net = nnet(rng, deg)
    c = tr.extend(net, nbary(rng, spread=2))
    return [(c[(0, q, deg - q)], tuple(mp(x) for x in net[(0, q, deg - q)])) for q in range(deg + 1)]


def _b_sub(deg: int) -> list:
    net = snet(deg)
    out = []
    for pos in range(3):
        tri = list(E)
        tri[pos] = NU
        c = {
            key: sblossom(net, [tri[0]] * key[0] + [tri[1]] * key[1] + [tri[2]] * key[2]) for key in keys(deg)
        }
        img = tuple(u * tri[0][q] + v * tri[1][q] + w * tri[2][q] for q in range(3))
        out.append((sbez(c, U3), sbez(net, img)))
    return out


def _n_sub(rng: random.Random) -> list:
    deg = rng.randint(0, 5)
    net = nnet(rng, deg)
    V = ninside(rng)
    out = []
    for pos, sub in enumerate(tr.subdivide3(net, V)):
        tri = list(E)
        tri[pos] = V
        up = nbary(rng)
        img = tuple(sum(up[m] * tri[m][q] for m in range(3)) for q in range(3))
        out.append((tr.tri_bezier(sub, up), tr.tri_bezier(net, img)))
    return out


def _subdiv_conv(digits: int, seed: int) -> NumericOutcome:
    """Sub-nets over the triangles of the uniform grid of step 1/m (a dense set of inserted
    points): the largest distance between a sub-net point c_i and the patch at the corresponding
    parameter point decreases like 1/m^2."""
    rng = random.Random(seed)
    errs = []
    with mpmath.workdps(digits):
        net = nnet(rng, 3)
        for m in (1, 2, 4, 8):
            worst = mpmath.mpf(0)
            tris = [((a + 1, c, k_), (a, c + 1, k_), (a, c, k_ + 1)) for a, c, k_ in tr.multi_indices(m - 1)]
            tris += [
                ((a + 1, c + 1, k_), (a + 1, c, k_ + 1), (a, c + 1, k_ + 1))
                for a, c, k_ in tr.multi_indices(m - 2)
            ]
            for tri in tris:
                f1, f2, f3 = (tuple(Fraction(x, m) for x in p) for p in tri)
                sub = tr.change_domain(net, f1, f2, f3)
                for key, p in sub.items():
                    par = tuple((key[0] * f1[q] + key[1] * f2[q] + key[2] * f3[q]) / 3 for q in range(3))
                    s_pt = tr.tri_bezier(net, par)
                    worst = max(worst, max(abs(x - y) for x, y in zip(p, s_pt, strict=True)))
            errs.append(worst)
    ratios = [errs[q] / errs[q + 1] for q in range(len(errs) - 1)]
    ok = all(x > 3 for x in ratios)
    return NumericOutcome(
        ok=ok,
        digits=digits,
        max_error=errs[-1],
        points=len(errs),
        tolerance=tolerance(digits),
        method="mpmath, sub-nets over the 1/m grid",
        worst={"errors": [mpmath.nstr(x, 5) for x in errs], "ratios": [mpmath.nstr(x, 4) for x in ratios]},
    )


def _n_extrap(rng: random.Random) -> str:
    a, b_, c = (0, 0), (1, 0), (0, 1)
    while True:
        p = (fr(rng, -3, 3), fr(rng, -3, 3))
        if _classify(p, a, b_, c) == "outside":
            break
    return "" if min(tr.barycentric(p, a, b_, c)) < 0 else f"outside point {p} with v >= 0"


_UV = {(u, v): Triangle()}

CLAIMS += [
    claim(
        "eq5.22",
        "(5.22): c_i = b[v^<i>, e2^<j>, e3^<k>] are the control points of b^n over the "
        "triangle with â = v1 a + v2 b + v3 c (first index with â)",
        S56,
        "(5.22)",
        "extension",
        eq(
            sym(r"\mathbf{c}_{\mathbf{i}}"),
            sym(
                r"\mathbf{b}[\mathbf{v}^{\langle i\rangle},\mathbf{e}_2^{\langle j"
                r"\rangle},\mathbf{e}_3^{\langle k\rangle}]"
            ),
        ),
        PerDegree(
            _b_522, "sum c_i B_i(u') = b(u'_1 v + u'_2 e2 + u'_3 e3), v symbolic", check_all(_n_522), hi=4
        ),
        uses=(f"{KEY}:eq5.7",),
        note="The text names the new triangle b, â, c; the formula puts â with the first index, "
        "which is how it is encoded.",
    ),
    claim(
        "eq5.22/casteljau",
        "The c_i are intermediate points of de Casteljau for b(v): c_{i,j,k} = b^i_{0,j,k}(v)",
        S56,
        "after (5.22)",
        "vmesne točke de Casteljauovega algoritma za b(v)",
        eq(sym(r"\mathbf{c}_{ijk}"), sym(r"\mathbf{b}^i_{0,j,k}(\mathbf{v})")),
        PerDegree(_b_522c, "every multi-index, v symbolic", check_all(_n_522c), hi=5),
        uses=(f"{KEY}:eq5.6-corrected",),
    ),
    claim(
        "eq5.22/edge",
        "On the common edge u = 0 the control points agree: c_{0,j,k} = b[e2^<j>, e3^<k>] = b_{0,j,k}",
        S56,
        "after (5.22)",
        "skupni rob",
        eq(sym(r"\mathbf{c}_{0,j,k}"), sym(r"\mathbf{b}_{0,j,k}")),
        PerDegree(_b_522e, "j + k = n", check_all(_n_522e)),
        uses=(f"{KEY}:thm16",),
    ),
    claim(
        "tri/extension/extrapolation",
        "For â outside the triangle the extension uses no convex "
        "combinations: some coordinate of v is negative",
        S56,
        "after (5.22)",
        "odsekoma linearne ekstrapolacije",
        sym(r"\hat{\mathbf{a}}\notin\triangle\Rightarrow\min(v_1,v_2,v_3)<0"),
        Argued(
            Deduction(
                (f"{KEY}:eq5.1/sign-corrected",),
                "By eq5.1/sign-corrected a point outside "
                "the closed triangle has a negative coordinate; the steps of (5.22) at v then have "
                "a negative weight.",
            ),
            NumericOnly("random exterior points", bool_check(_n_extrap, 40)),
        ),
        expect=Verdict.PROVED_GENERAL,
        kind=Kind.INEQUALITY,
        symbols={},
        uses=(f"{KEY}:eq5.1/sign-corrected",),
        note="The accompanying remark 'hence not stable' is not a checkable statement.",
    ),
    claim(
        "tri/subdivision",
        "Subdivision at v: the three sub-nets over (v, e2, e3), (e1, v, e3), (e1, e2, v) reproduce the patch",
        S56,
        "§5.6",
        "algoritem delitve",
        eq(
            sym(r"\sum\mathbf{c}^{(m)}_{\mathbf{i}}B_{\mathbf{i}}^n(\mathbf{u}')"),
            sym(r"\mathbf{b}^n(\ldots)"),
        ),
        PerDegree(_b_sub, "each sub-triangle, v symbolic", check_all(_n_sub), hi=4),
        uses=(f"{KEY}:eq5.7",),
    ),
    claim(
        "tri/subdivision/convex",
        "For â inside the triangle subdivision uses convex combinations (v1, v2, v3 >= 0)",
        S56,
        "§5.6",
        "konveksne kombinacije",
        sym(r"v_1,v_2,v_3\ge0"),
        Nonnegative((NU[0], NU[1], 1 - NU[0] - NU[1]), Simplex(NU[0], NU[1])),
        expect=Verdict.PROVED_GENERAL,
        kind=Kind.INEQUALITY,
        symbols=_UV,
        numeric=_convex_num,
    ),
    claim(
        "tri/subdivision/convergence",
        "With a dense enough sequence of inserted points the control nets converge to the surface",
        S56,
        "§5.6",
        "zaporedje ustreznih kontrolnih mrež konvergira",
        sym(r"\max|\mathbf{c}_{\mathbf{i}}-\mathbf{b}(\ldots)|\to0"),
        NumericOnly("convergence is a limit statement; measured on the 1/m grids", _subdiv_conv),
        expect=Verdict.NUMERIC_ONLY,
        kind=Kind.LIMIT,
        symbols={},
        note="Numeric experiment: the error of the sub-nets over the triangles of the grid of "
        "step 1/m decreases by a factor > 3 at each halving (O(1/m^2)).",
    ),
]


# == 5.7 differentiability (C^s) ==============================================================

TDIR = (1, -1, 0)  # a direction transversal to the edge u' = 0


def _delta(deg: int) -> dict:
    return snet(deg, "delta")


def _edge_forms(deg: int, s: int, D: tuple = TDIR) -> list[sp.Expr]:
    """Coefficients in t of D^rho P at (0, t, 1-t), rho = 0..s, P = sum delta_i B_i."""
    P = sbez(_delta(deg), U3)
    out = []
    for rho in range(s + 1):
        ex = sp.expand(Dpow(P, rho, D).subs({u: 0, v: t, w: 1 - t}))
        out += sp.Poly(ex, t).all_coeffs() if ex != 0 else []
    return [x for x in out if x != 0]


def _rows_forms(deg: int, s: int) -> list[sp.Expr]:
    return [p for key, p in _delta(deg).items() if key[0] <= s]


def _cases(max_n: int) -> list[tuple[int, int]]:
    return [(nn, ss) for nn in range(1, min(max_n, 6) + 1) for ss in range(nn + 1)]


def _b_if(deg: int) -> list:
    out = []
    dl = _delta(deg)
    for ss in range(deg + 1):
        P = sbez({key: (0 if key[0] <= ss else p) for key, p in dl.items()}, U3)
        for rho in range(ss + 1):
            out.append((sp.expand(Dpow(P, rho, DIR).subs(u, 0)), sp.S.Zero))
    return out


def _cs_pair(rng: random.Random, break_row: int | None) -> tuple:
    deg = rng.randint(1, 5)
    net = nnet(rng, deg)
    V = nbary(rng, spread=2)
    while V[0] == 0:
        V = nbary(rng, spread=2)
    ss = rng.randint(0, deg)
    c = tr.extend(net, V)
    hat = {key: tuple(x + (fr(rng) if key[0] > ss else 0) for x in p) for key, p in c.items()}
    if break_row is not None:
        key = (min(break_row, ss), deg - min(break_row, ss), 0)
        hat[key] = tuple(x + 1 for x in hat[key])
    x = fr(rng, 0, 1, 97)
    up, dp = (0, x, 1 - x), nbary(rng, 0)
    uu = tuple(up[0] * V[q] + up[1] * E[1][q] + up[2] * E[2][q] for q in range(3))
    dd = tuple(dp[0] * V[q] + dp[1] * E[1][q] + dp[2] * E[2][q] for q in range(3))
    return net, hat, uu, dd, up, dp, ss


def _n_if(rng: random.Random) -> list:
    net, hat, uu, dd, up, dp, ss = _cs_pair(rng, None)
    return [(ndiff_dir(net, uu, dd, rho), ndiff_dir(hat, up, dp, rho)) for rho in range(min(ss, 3) + 1)]


def _n_onlyif(rng: random.Random) -> str:
    net, hat, uu, dd, up, dp, ss = _cs_pair(rng, 0)
    rows = [rho for rho in range(ss + 1)]
    diffs = [nm.rel_diff(ndiff_dir(net, uu, dd, rho), ndiff_dir(hat, up, dp, rho)) for rho in rows[:4]]
    return "" if max(diffs) > mpmath.mpf(10) ** (-10) else "derivatives agree although (5.23) fails"


def _b_c1(deg: int) -> list:
    net = snet(deg)
    lev = slevels(net, [NU])[1] if deg else {}
    return [
        (
            lev[(0, c_, deg - 1 - c_)],
            sp.expand(
                NU[0] * net[(1, c_, deg - 1 - c_)]
                + NU[1] * net[(0, c_ + 1, deg - 1 - c_)]
                + NU[2] * net[(0, c_, deg - c_)]
            ),
        )
        for c_ in range(deg)
    ]


def _b_c0(deg: int) -> list:
    net = snet(deg)
    return [(slevels(net, [])[0][(0, c_, deg - c_)], net[(0, c_, deg - c_)]) for c_ in range(deg + 1)]


Q1, Q2, Q3 = (sp.Matrix(sp.symbols(f"{x}1:4", real=True)) for x in ("B1_", "B2_", "B3_"))
BH = NU[0] * Q1 + NU[1] * Q2 + (1 - NU[0] - NU[1]) * Q3
COPLANAR = sp.Matrix.hstack(BH - Q2, Q1 - Q2, Q3 - Q2).det()


def _coplanar_num(S: Any) -> tuple:
    rng = srng(S)
    B1p, B2p, B3p = ([mp(fr(rng)) for _ in range(3)] for _ in range(3))
    V = [mp(x) for x in nbary(rng, spread=2)]
    bh = [V[0] * x + V[1] * y + V[2] * z for x, y, z in zip(B1p, B2p, B3p, strict=True)]
    M = mpmath.matrix([[bh[q] - B2p[q], B1p[q] - B2p[q], B3p[q] - B2p[q]] for q in range(3)])
    return mpmath.det(M), mpmath.mpf(0)


def _insufficient() -> tuple[bool, dict]:
    """n = 2, v = (-1, 1, 1): each pair of sub-triangles along the edge is coplanar, but the
    second patch is not C^1 (the two combinations differ)."""
    R = sp.Rational
    net = {
        (2, 0, 0): (R(0), R(0), R(1)),
        (1, 1, 0): (R(1), R(0), R(2)),
        (1, 0, 1): (R(0), R(1), R(0)),
        (0, 2, 0): (R(2), R(0), R(3)),
        (0, 1, 1): (R(1), R(1), R(-1)),
        (0, 0, 2): (R(0), R(2), R(1)),
    }
    V, V2 = (R(-1), R(1), R(1)), (R(-1), R(2), R(0))
    hat = {
        (0, 2, 0): net[(0, 2, 0)],
        (0, 1, 1): net[(0, 1, 1)],
        (0, 0, 2): net[(0, 0, 2)],
        (1, 1, 0): tuple(
            V2[0] * a + V2[1] * b_ + V2[2] * c
            for a, b_, c in zip(net[(1, 1, 0)], net[(0, 2, 0)], net[(0, 1, 1)], strict=True)
        ),
        (1, 0, 1): tuple(
            V[0] * a + V[1] * b_ + V[2] * c
            for a, b_, c in zip(net[(1, 0, 1)], net[(0, 1, 1)], net[(0, 0, 2)], strict=True)
        ),
        (2, 0, 0): (R(3), R(3), R(3)),
    }

    def det(p: tuple, q: tuple, r_: tuple, s4: tuple) -> sp.Expr:
        return sp.Matrix([[p[m] - q[m], r_[m] - q[m], s4[m] - q[m]] for m in range(3)]).det()

    cop = [
        det(hat[(1, 1, 0)], net[(0, 2, 0)], net[(1, 1, 0)], net[(0, 1, 1)]),
        det(hat[(1, 0, 1)], net[(0, 1, 1)], net[(1, 0, 1)], net[(0, 0, 2)]),
    ]
    ext = {
        key: tuple(
            sblossom({k: p[m] for k, p in net.items()}, [V] * key[0] + [E[1]] * key[1] + [E[2]] * key[2])
            for m in range(3)
        )
        for key in keys(2)
    }
    mism = []
    for m in range(3):
        P = sbez({key: hat[key][m] - ext[key][m] for key in keys(2)}, U3)
        mism.append(sp.expand(Dop(P, TDIR).subs({u: 0, v: t, w: 1 - t})))
    holds = all(x == 0 for x in cop) and any(x != 0 for x in mism)
    return holds, {
        "n": 2,
        "v": str(V),
        "coplanarity determinants": str(cop),
        "cross-boundary derivative difference on the edge": str(mism),
    }


def _insufficient_num(digits: int, seed: int) -> NumericOutcome:
    holds, _ = _insufficient()
    return NumericOutcome(
        ok=holds,
        digits=digits,
        max_error=mpmath.mpf(0),
        points=1,
        tolerance=tolerance(digits),
        method="exact configuration re-evaluated",
    )


CLAIMS += [
    claim(
        "eq5.23/only-if",
        "(5.23) is necessary: a C^s join forces b̂_(r,j,k) = b^r_{0,j,k}(v), r <= s",
        S57,
        "(5.23)",
        "potreben pogoj",
        sym(r"C^s\Rightarrow\hat{\mathbf{b}}_{(r,j,k)}=\mathbf{b}^r_{0,j,k}(\mathbf{v}),\ r\le s"),
        RowSpaces(
            _edge_forms,
            _rows_forms,
            lambda nn, ss: list(_delta(nn).values()),
            _cases,
            "only-if",
            "delta = b̂ - c (c the extension (5.22), c_{r,j,k} = b^r_{0,j,k}(v)): the derivatives "
            "of order <= s of sum delta_i B_i across the edge vanish => delta_i = 0 for i <= s",
            bool_check(_n_onlyif, 20),
        ),
        kind=Kind.EQUIVALENCE,
        uses=(f"{KEY}:eq5.22", f"{KEY}:eq5.22/casteljau", f"{KEY}:eq5.21/rows"),
        note="Both patches over the second triangle: the first by its extension (5.22); the join is "
        "C^s iff the difference polynomial has vanishing derivatives up to order s on the edge. "
        "Exact ranks for n <= 6, s <= n, one transversal direction (1, -1, 0).",
    ),
    claim(
        "eq5.23/if",
        "(5.23) is sufficient: b̂_(r,j,k) = b^r_{0,j,k}(v) for r <= s gives a C^s join",
        S57,
        "(5.23)",
        "zadosten pogoj",
        sym(r"\hat{\mathbf{b}}_{(r,j,k)}=\mathbf{b}^r_{0,j,k}(\mathbf{v}),\ r\le s\Rightarrow C^s"),
        PerDegree(
            _b_if,
            "delta_i = 0 for i <= s: every derivative of order <= s in every direction vanishes on the edge",
            check_all(_n_if),
        ),
        kind=Kind.EQUIVALENCE,
        uses=(f"{KEY}:eq5.22", f"{KEY}:eq5.22/casteljau"),
        note="Exact for n <= 6, every s <= n, symbolic direction (d, e, -d-e) and edge parameter.",
    ),
    claim(
        "eq5.23/C0",
        "s = 0: the patches share the boundary polygon, b̂_(0,j,k) = b_{0,j,k}",
        S57,
        "after (5.23)",
        "pogoj zveznosti",
        eq(sym(r"\hat{\mathbf{b}}_{(0,j,k)}"), sym(r"\mathbf{b}_{0,j,k}")),
        PerDegree(_b_c0, "b^0_{0,j,k}(v) = b_{0,j,k}", check_all(lambda rng: _n_522c(rng)[:1])),
    ),
    claim(
        "eq5.23/C1",
        "s = 1: b̂_(1,j,k) = v1 b_{1,j,k} + v2 b_{0,j+1,k} + v3 b_{0,j,k+1}",
        S57,
        "after (5.23)",
        "primer s = 1",
        eq(
            sym(r"\hat{\mathbf{b}}_{(1,j,k)}"),
            sym(r"v_1\mathbf{b}_{1,j,k}+v_2\mathbf{b}_{0,j+1,k}+v_3\mathbf{b}_{0,j,k+1}"),
        ),
        PerDegree(_b_c1, "b^1_{0,j,k}(v) by (5.4)", check_all(_n_522c)),
        uses=(f"{KEY}:eq5.23/if",),
    ),
    claim(
        "tri/C1/coplanar",
        "Under the C^1 condition each pair of sub-triangles of the nets along the common edge is coplanar",
        S57,
        "after (5.23)",
        "koplanaren",
        eq(
            sym(
                r"\det[\hat{\mathbf{b}}-\mathbf{b}_{0,j+1,k},\mathbf{b}_{1,j,k}-\mathbf{b}_{0,j+1,k},"
                r"\mathbf{b}_{0,j,k+1}-\mathbf{b}_{0,j+1,k}]"
            ),
            0,
        ),
        PolyIdentity(COPLANAR, sp.S.Zero, (*Q1, *Q2, *Q3, NU[0], NU[1])),
        expect=Verdict.PROVED_GENERAL,
        symbols={},
        numeric=_coplanar_num,
        uses=(f"{KEY}:eq5.23/C1",),
        note="The same combination v for all j + k = n - 1 (and v the coordinates of â) is the "
        "'affine image of the pair of domain triangles' of the text.",
    ),
    claim(
        "tri/C1/coplanar-insufficient",
        "Coplanarity of the sub-triangle pairs alone is not sufficient for C^1",
        S57,
        "after (5.23)",
        "Samo koplanarnost ... ni zadosti",
        sym(r"\exists\ \text{coplanar pairs, not}\ C^1"),
        Witness(
            _insufficient,
            "n = 2, v = (-1, 1, 1): the pair at (1,1,0) coplanar with the "
            "combination (-1, 2, 0) instead of v",
            _insufficient_num,
        ),
        kind=Kind.CLASSIFICATION,
        symbols={},
        uses=(f"{KEY}:eq5.23/only-if",),
        note="A concrete configuration, exact: both coplanarity determinants are 0 and the "
        "cross-boundary derivative difference on the edge is a nonzero polynomial.",
    ),
]


# == 5.8 degree elevation ===================================================================

ELEV = S2(
    (i * b[i - 1, j, n + 1 - i - j] + j * b[i, j - 1, n + 1 - i - j] + (n + 1 - i - j) * b[i, j, n - i - j])
    / (n + 1)
    * TB(n + 1, i, j),
    n + 1,
)
EQ524 = SumIdentity(PATCH, ELEV, HOM, relations=(u + v + w - 1,), nonzero=HOM)
TH19_STEP = SumIdentity((u + v + w) * PATCH, ELEV, HOM, nonzero=HOM)


def _elev_net(net: dict) -> dict:
    deg = sum(next(iter(net)))
    out = {}
    for a, c, k_ in keys(deg + 1):
        acc = sp.S.Zero
        for coef, key in ((a, (a - 1, c, k_)), (c, (a, c - 1, k_)), (k_, (a, c, k_ - 1))):
            if coef:
                acc += sp.Rational(coef, deg + 1) * net[key]
        out[(a, c, k_)] = acc
    return out


def _b_thm19(deg: int) -> list:
    net = snet(deg)
    up = _elev_net(net)
    out = [(sbez(net, U1), sbez(up, U1))]
    # uniqueness: the B^{n+1}_i restricted to u + v + w = 1 are linearly independent
    polys = [sp.Poly(sp.expand(sB(key, U1)), u, v) for key in keys(deg + 1)]
    mons = sorted({m for p in polys for m in p.as_dict()})
    M = sp.Matrix([[p.as_dict().get(m, 0) for m in mons] for p in polys])
    out.append((sp.Integer(M.rank()), sp.Integer(len(polys))))
    return out


def _n_elev(rng: random.Random) -> list:
    deg = rng.randint(0, 6)
    net = nnet(rng, deg)
    uu = nbary(rng)
    return [(tr.tri_bezier(net, uu), tr.tri_bezier(tr.elevate3(net), uu))]


def _elev_conv(digits: int, seed: int) -> NumericOutcome:
    rng = random.Random(seed)
    errs = []
    with mpmath.workdps(digits):
        net = nnet(rng, 3)
        for m in (1, 2, 4, 8, 16):
            up = tr.elevate3(net, m)
            nn = 3 + m
            errs.append(
                max(
                    max(
                        abs(x - y)
                        for x, y in zip(
                            p, tr.tri_bezier(net, tuple(Fraction(c, nn) for c in key)), strict=True
                        )
                    )
                    for key, p in up.items()
                )
            )
    ok = all(errs[q + 1] < errs[q] for q in range(len(errs) - 1)) and errs[-1] < errs[0] / 4
    return NumericOutcome(
        ok=ok,
        digits=digits,
        max_error=errs[-1],
        points=len(errs),
        tolerance=tolerance(digits),
        method="mpmath, repeated elevation (5.25)",
        worst={"errors": [mpmath.nstr(x, 5) for x in errs]},
    )


def _n_convex19(S: Any) -> tuple:
    nn, a, c = S.n, S.i, S.j
    return (
        mpmath.mpf(a) / (nn + 1) + mpmath.mpf(c) / (nn + 1) + mpmath.mpf(nn + 1 - a - c) / (nn + 1),
        mpmath.mpf(1),
    )


CLAIMS += [
    claim(
        "eq5.24",
        "(5.24) holds for the points (5.25): sum_{|i|=n} b_i B_i^n = sum_{|i|=n+1} b_i^(1) "
        "B_i^{n+1} on u + v + w = 1",
        S58,
        "(5.24)",
        "degree elevation",
        eq(PATCH, ELEV),
        Argued(EQ524, PerDegree(lambda deg: _b_thm19(deg)[:1], "w = 1 - u - v", check_all(_n_elev))),
        expect=Verdict.PROVED_GENERAL,
        uses=(f"{KEY}:thm19/step",),
    ),
    claim(
        "thm19/step",
        "Proof of Izrek 19: (u + v + w) sum b_i B_i^n = sum b_i^(1) B_i^{n+1} "
        "(multiply by u + v + w = 1 and compare coefficients)",
        S58,
        "proof of Izrek 19",
        "Dokaz",
        eq((u + v + w) * PATCH, ELEV),
        Argued(
            TH19_STEP,
            PerDegree(
                lambda deg: [(sp.expand((u + v + w) * sbez(snet(deg), U3)), sbez(_elev_net(snet(deg)), U3))],
                "homogeneous",
                check_all(_n_elev),
            ),
        ),
        expect=Verdict.PROVED_GENERAL,
    ),
    claim(
        "thm19",
        "Izrek 19 (5.25): the elevated points are b_i^(1) = (i b_{i-e1} + j b_{i-e2} + k b_{i-e3})/(n+1)",
        S58,
        "Izrek 19, (5.25)",
        "degree elevation",
        eq(
            sym(r"\mathbf{b}^{(1)}_{\mathbf{i}}"),
            sym(
                r"\frac{1}{n+1}[i\mathbf{b}_{\mathbf{i}-\mathbf{e}_1}+j\mathbf{b}_"
                r"{\mathbf{i}-\mathbf{e}_2}+k\mathbf{b}_{\mathbf{i}-\mathbf{e}_3}]"
            ),
        ),
        Argued(
            Deduction(
                (f"{KEY}:eq5.24", f"{KEY}:thm19/step"),
                "(5.25) satisfies (5.24) (eq5.24, thm19/step); the points are unique: on u + v + w = 1 "
                "a degree n+1 form is determined by its values (homogeneity), and the B_i^{n+1} are "
                "distinct monomials times nonzero constants, hence linearly independent (checked "
                "exactly per degree as a rank).",
            ),
            PerDegree(
                _b_thm19, "(5.25) satisfies (5.24); rank of the B^{n+1} = their number", check_all(_n_elev)
            ),
        ),
        expect=Verdict.PROVED_GENERAL,
        uses=(f"{KEY}:eq5.24", f"{KEY}:thm19/step"),
    ),
    claim(
        "thm19/convex",
        "Elevation is piecewise linear interpolation: the weights i/(n+1), j/(n+1), "
        "k/(n+1) are >= 0 and sum to 1 (the new net lies in the convex hull)",
        S58,
        "after Izrek 19",
        "konveksni ovojnici",
        eq(i / (n + 1) + j / (n + 1) + (n + 1 - i - j) / (n + 1), 1),
        TermIdentity(
            i / (n + 1) + j / (n + 1) + (n + 1 - i - j) / (n + 1),
            sp.S.One,
            LinearDomain((n, i, j), [n, i, j, n + 1 - i - j]),
        ),
        expect=Verdict.PROVED_GENERAL,
        kind=Kind.IDENTITY,
        symbols={n: Natural(0), i: IndexRange(0, n + 1), j: IndexRange(0, n + 1 - i)},
        numeric=_n_convex19,
        note="Nonnegativity is that of the indices i, j, k >= 0 over n + 1 > 0.",
    ),
    claim(
        "thm19/convergence",
        "Repeated degree elevation gives control nets converging to the surface",
        S58,
        "after Izrek 19",
        "S ponavljanjem postopka višanja stopnje ... konvergira",
        sym(r"\max_{\mathbf{i}}|\mathbf{b}^{(m)}_{\mathbf{i}}-\mathbf{b}(\mathbf{i}/(n+m))|\to0"),
        NumericOnly("a limit statement; measured for m = 1..16", _elev_conv),
        expect=Verdict.NUMERIC_ONLY,
        kind=Kind.LIMIT,
        symbols={},
        note="Numeric experiment (cubic net): the distance between the m-times elevated net and the "
        "patch at the points i/(n+m) decreases monotonically (about like 1/m).",
    ),
]


# == 5.9 non-parametric patches =============================================================


def _b_lin(deg: int) -> list:
    if deg == 0:
        return []
    return [
        (sp.expand(sp.Add(*[sp.Rational(key[q], deg) * sB(key, U1) for key in keys(deg)])), sp.expand(U1[q]))
        for q in range(3)
    ]


def _n_lin(rng: random.Random) -> list:
    deg = rng.randint(1, 8)
    uu = nbary(rng)
    return [
        (
            mpmath.fsum(
                mpmath.mpf(key[q]) / deg * tr.tri_bernstein3(key, uu) for key in tr.multi_indices(deg)
            ),
            mp(uu[q]),
        )
        for q in range(3)
    ]


def _b_linstep(deg: int) -> list:
    net = snet(deg)
    out = []
    for q in range(3):
        up = {key: tuple(a + (m == q) for m, a in enumerate(key)) for key in keys(deg - 1)}
        out.append((
            sp.expand(sp.Add(*[sp.Rational(key[q], deg) * net[key] * sB(key, U3) for key in keys(deg)])),
            sp.expand(U3[q] * sp.Add(*[net[up[key]] * sB(key, U3) for key in keys(deg - 1)])),
        ))
    return out


def _n_linstep(rng: random.Random) -> list:
    deg = rng.randint(1, 7)
    net = nnet(rng, deg, 1)
    uu = nbary(rng, total=rng.randint(-3, 3))  # homogeneous: u + v + w arbitrary
    out = []
    for q in range(3):
        lhs = mpmath.fsum(mpmath.mpf(key[q]) / deg * mp(net[key][0]) * tr.tri_bernstein3(key, uu)
                          for key in tr.multi_indices(deg))
        rhs = mp(uu[q]) * mpmath.fsum(
            mp(net[tuple(a + (m == q) for m, a in enumerate(key))][0]) * tr.tri_bernstein3(key, uu)
            for key in tr.multi_indices(deg - 1))
        out.append((lhs, rhs))
    return out


#: sum_{|i|=n} (i_q/n) b_i B_i^n = u_q sum_{|i|=n-1} b_{i+e_q} B_i^{n-1} (independent u, v, w, any net)
LIN_STEP = AllOf(tuple(
    SumIdentity(S2(c / n * b[i, j, n - i - j] * TB(n, i, j), n), X * S2(p * TB(n - 1, i, j), n - 1), HOM,
                nonzero=HOM, param_domain=NPOS)
    for c, X, p in ((i, u, b[i + 1, j, k1]), (j, v, b[i, j + 1, k1]), (n - i - j, w, b[i, j, k1 + 1]))
))


def _b_526(deg: int) -> list:
    if deg == 0:
        return []
    net = snet(deg)
    return _b_lin(deg) + [(sbez(net, U1), sp.expand(sp.Add(*[net[key] * sB(key, U1) for key in keys(deg)])))]


def _n_526(rng: random.Random) -> list:
    deg = rng.randint(1, 7)
    zs = {key: (fr(rng),) for key in tr.multi_indices(deg)}
    lifted = {
        key: (Fraction(key[0], deg), Fraction(key[1], deg), Fraction(key[2], deg), zs[key][0]) for key in zs
    }
    uu = nbary(rng)
    surf = tr.tri_bezier(lifted, uu)
    return [(surf, (mp(uu[0]), mp(uu[1]), mp(uu[2]), tr.tri_bezier(zs, uu)[0]))]


CLAIMS += [
    claim(
        "tri/linear-precision/step",
        "Linear precision, the step: sum_{|i|=n} (i/n) b_i B_i^n(u) = u sum_{|i|=n-1} b_{i+e1} "
        "B_i^{n-1}(u) (likewise j/n with v, e2 and k/n with w, e3), n >= 1, any net",
        S59,
        "§5.9",
        "ohranjanja premic (index shift)",
        eq(S2(i / n * b[i, j, n - i - j] * TB(n, i, j), n), u * S2(b[i + 1, j, k1] * TB(n - 1, i, j), n - 1)),
        Argued(LIN_STEP, PerDegree(_b_linstep, "the three coordinates, independent u, v, w",
                                   check_all(_n_linstep), lo=1)),
        expect=Verdict.PROVED_GENERAL,
        symbols={n: Natural(1)},
        note="Not printed: the index shift behind linear precision, for independent u, v, w and "
        "independent points (i/n binom(n, i) = binom(n-1, i-1); the terms i = 0 vanish).",
    ),
    claim(
        "tri/linear-precision",
        "Linear precision: u = sum_{|i|=n} (i/n) B_i^n(u) (and likewise v, w) on u + v + w = 1",
        S59,
        "§5.9",
        "ohranjanja premic",
        eq(u, sym(r"\sum_{|\mathbf{i}|=n}\frac{i}{n}B^n_{\mathbf{i}}(\mathbf{u})")),
        Argued(
            Deduction(
                (f"{KEY}:tri/linear-precision/step", f"{KEY}:eq5.24"),
                "tri/linear-precision/step with every b_i = 1 (an identity for independent points "
                "holds for any values) gives sum (i/n) B_i^n = u sum_{|i|=n-1} B_i^{n-1}. (5.24) "
                "with every b_i = 1, whose elevated points (5.25) are (i + j + k)/(m + 1) = 1, gives "
                "sum_{|i|=m} B_i^m = sum_{|i|=m+1} B_i^{m+1} on u + v + w = 1, so by induction on m "
                "sum_{|i|=n-1} B_i^{n-1} = B_0^0 = 1. Likewise for v, w.",
            ),
            PerDegree(_b_lin, "w = 1 - u - v, the three coordinates", check_all(_n_lin), lo=1, hi=8),
        ),
        expect=Verdict.PROVED_GENERAL,
        uses=(f"{KEY}:tri/linear-precision/step", f"{KEY}:eq5.24"),
        note="General for n >= 1: the index shift (step) and the partition of unity on u + v + w = 1, "
        "which is (5.24) for the constant net (induction on the degree); exact check n = 1..8.",
    ),
    claim(
        "eq5.26",
        "(5.26): the function z = sum b_i B_i^n is the surface [u, v, w, z] = sum [i/n, j/n, k/n, b_i] B_i^n",
        S59,
        "(5.26)",
        "non-parametric patch",
        eq(
            sym(r"[u,v,w,z]^T"),
            sym(r"\sum_{|\mathbf{i}|=n}[i/n,j/n,k/n,b_{\mathbf{i}}]^TB^n_{\mathbf{i}}(\mathbf{u})"),
        ),
        Argued(
            Deduction(
                (f"{KEY}:tri/linear-precision",),
                "The first three coordinates are linear precision (u, v and w on u + v + w = 1); "
                "the fourth is the definition of z.",
            ),
            PerDegree(_b_526, "the four coordinates", check_all(_n_526), lo=1, hi=8),
        ),
        expect=Verdict.PROVED_GENERAL,
        uses=(f"{KEY}:tri/linear-precision",),
    ),
]


# == 5.10 rational triangular patches ========================================================


def wnet(deg: int) -> dict:
    return {key: sp.Symbol(f"w_{key[0]}{key[1]}{key[2]}", positive=True) for key in keys(deg)}


def srat(net: dict, wt: dict, U: tuple) -> sp.Expr:
    """(5.27) with the printed sums."""
    return sp.Add(*[wt[key] * net[key] * sB(key, U) for key in net]) / sp.Add(
        *[wt[key] * sB(key, U) for key in net]
    )


def srat_levels(net: dict, wt: dict, U: tuple) -> list[dict]:
    """The rational de Casteljau algorithm (5.28): levels of (b_i^r, w_i^r)."""
    deg = sum(next(iter(net)))
    level = {key: (net[key], wt[key]) for key in net}
    out = [level]
    for rr in range(1, deg + 1):
        nxt = {}
        for a, c, k_ in keys(deg - rr):
            ks = ((a + 1, c, k_), (a, c + 1, k_), (a, c, k_ + 1))
            wr = sp.Add(*[U[m] * level[ks[m]][1] for m in range(3)])
            nxt[(a, c, k_)] = (sp.Add(*[U[m] * level[ks[m]][1] * level[ks[m]][0] for m in range(3)]) / wr, wr)
        level = nxt
        out.append(level)
    return out


def _zero(e: sp.Expr) -> sp.Expr:
    return sp.cancel(sp.together(e))


def _b_527(deg: int) -> list:
    net, wt = snet(deg), wnet(deg)
    hom = {key: wt[key] * net[key] for key in net}
    P = slevels(hom, [U1] * deg)[-1][(0, 0, 0)]
    Wt = slevels(wt, [U1] * deg)[-1][(0, 0, 0)]
    return [(P / Wt, srat(net, wt, U1))]


def _n_527(rng: random.Random) -> list:
    deg = rng.randint(0, 5)
    net, ws = nnet(rng, deg), nweights(rng, deg)
    uu = ninside(rng)
    hom = {key: (*(ws[key] * c for c in p), ws[key]) for key, p in net.items()}
    X = tr.tri_casteljau(hom, uu)
    return [(tuple(x / X[-1] for x in X[:-1]), tr.rational_tri_bezier(net, ws, uu))]


def _b_527c(deg: int) -> list:
    wt = wnet(deg)
    den = sp.Add(*[wt[key] * sB(key, U1) for key in wt])
    return [(sp.Add(*[wt[key] * sB(key, U1) / den for key in wt]), sp.S.One)]


def _n_527c(S: Any) -> tuple:
    rng = srng(S)
    deg = rng.randint(0, 6)
    ws = nweights(rng, deg)
    uu = (S.u, S.v, _w_exact(S))
    den = mpmath.fsum(mp(ws[key]) * tr.tri_bernstein3(key, uu) for key in ws)
    coefs = [mp(ws[key]) * tr.tri_bernstein3(key, uu) / den for key in ws]
    return (mpmath.mpf(1) if min(coefs) >= 0 else mpmath.mpf(0), mpmath.fsum(coefs)), (
        mpmath.mpf(1),
        mpmath.mpf(1),
    )


def _b_527a(deg: int) -> list:
    X, Y, wt = snet(deg, "x"), snet(deg, "y"), wnet(deg)
    lhs = gA * sp.Matrix([srat(X, wt, U1), srat(Y, wt, U1)]) + gz
    mx = {key: gA[0, 0] * X[key] + gA[0, 1] * Y[key] + gz[0] for key in X}
    my = {key: gA[1, 0] * X[key] + gA[1, 1] * Y[key] + gz[1] for key in X}
    return [(lhs[0], srat(mx, wt, U1)), (lhs[1], srat(my, wt, U1))]


def _n_527a(rng: random.Random) -> list:
    deg = rng.randint(0, 5)
    net, ws = nnet(rng, deg, 2), nweights(rng, deg)
    G = [[mp(fr(rng)) for _ in range(2)] for _ in range(2)]
    h = [mp(fr(rng)) for _ in range(2)]

    def phi(p: tuple) -> tuple:
        return tuple(G[q][0] * mp(p[0]) + G[q][1] * mp(p[1]) + h[q] for q in range(2))

    uu = ninside(rng)
    return [
        (
            phi(tr.rational_tri_bezier(net, ws, uu)),
            tr.rational_tri_bezier({k: phi(p) for k, p in net.items()}, ws, uu),
        )
    ]


def _b_528(deg: int) -> list:
    net, wt = snet(deg), wnet(deg)
    return [(srat_levels(net, wt, U1)[-1][(0, 0, 0)][0], srat(net, wt, U1))]


def _n_528(rng: random.Random) -> list:
    deg = rng.randint(0, 5)
    net, ws = nnet(rng, deg), nweights(rng, deg)
    uu = ninside(rng)
    return [(tr.rational_tri_casteljau(net, ws, uu), tr.rational_tri_bezier(net, ws, uu))]


def _b_528l(deg: int) -> list:
    net, wt = snet(deg), wnet(deg)
    hom = {key: wt[key] * net[key] for key in net}
    rl, pl_, wl = srat_levels(net, wt, U1), slevels(hom, [U1] * deg), slevels(wt, [U1] * deg)
    out = []
    for rr in range(deg + 1):
        for key in keys(deg - rr):
            out.append((rl[rr][key][1], wl[rr][key]))
            out.append((rl[rr][key][0] * rl[rr][key][1], pl_[rr][key]))
    return out


def _n_528l(rng: random.Random) -> list:
    deg = rng.randint(0, 5)
    net, ws = nnet(rng, deg), nweights(rng, deg)
    uu = ninside(rng)
    rl = tr.rational_tri_casteljau(net, ws, uu, all_levels=True)
    hom = {key: (*(ws[key] * c for c in p), ws[key]) for key, p in net.items()}
    hl = tr.tri_casteljau(hom, uu, all_levels=True)
    return [
        ((*(rl[rr][key][1] * x for x in rl[rr][key][0]), rl[rr][key][1]), hl[rr][key])
        for rr in range(deg + 1)
        for key in tr.multi_indices(deg - rr)
    ]


def _b_wp(deg: int) -> list:
    if deg == 0:
        return []
    wt = wnet(deg)
    out = []
    for a, c, k_ in keys(deg - 1):
        ks = ((a + 1, c, k_), (a, c + 1, k_), (a, c, k_ + 1))
        s3 = sp.Add(*[wt[q] for q in ks])
        out.append((sp.Add(*[wt[q] / s3 for q in ks]), sp.S.One))
    return out


def _n_wp(rng: random.Random) -> list:
    deg = rng.randint(1, 6)
    net, ws = nnet(rng, deg), nweights(rng, deg)
    q = tr.weight_points(net, ws)
    out = []
    for a, c, k_ in tr.multi_indices(deg - 1):
        ks = ((a + 1, c, k_), (a, c + 1, k_), (a, c, k_ + 1))
        s3 = sum(ws[x] for x in ks)
        out.append(
            (
                q[(a, c, k_)],
                tuple(mpmath.fsum(mp(ws[x]) * mp(net[x][m]) for x in ks) / mp(s3) for m in range(3)),
            )
        )
    return out


def _n2_config() -> tuple[dict, dict]:
    R = sp.Rational
    net = {
        (2, 0, 0): (R(0), R(0), R(0)),
        (0, 2, 0): (R(4), R(0), R(0)),
        (0, 0, 2): (R(0), R(4), R(0)),
        (1, 1, 0): (R(2), R(0), R(1)),
        (0, 1, 1): (R(2), R(2), R(1)),
        (1, 0, 1): (R(0), R(2), R(3)),
    }
    wt = {
        (2, 0, 0): R(1),
        (0, 2, 0): R(1),
        (0, 0, 2): R(2),
        (1, 1, 0): R(1),
        (0, 1, 1): R(3),
        (1, 0, 1): R(2),
    }
    return net, wt


def _segments_witness() -> tuple[bool, dict]:
    net, wt = _n2_config()
    inner = ((0, 1, 1), (1, 0, 1), (1, 1, 0))
    p = tuple(sum(wt[key] * net[key][m] for key in inner) / sum(wt[key] for key in inner) for m in range(3))
    tvar = sp.Symbol("tau")
    out, holds = {}, True
    for qi, opp in (((0, 0, 1), (1, 1, 0)), ((0, 1, 0), (1, 0, 1)), ((1, 0, 0), (0, 1, 1))):
        ks = [tuple(a + c for a, c in zip(qi, em, strict=True)) for em in E]
        s3 = sum(wt[x] for x in ks)
        q = tuple(sum(wt[x] * net[x][m] for x in ks) / s3 for m in range(3))
        sol = sp.solve([(1 - tvar) * q[m] + tvar * net[opp][m] - p[m] for m in range(3)], tvar, dict=True)
        on = bool(sol) and 0 <= sol[0][tvar] <= 1
        holds = holds and on
        out[f"q{qi} - b{opp}"] = (
            "contains p" if on else "does not contain p (no parameter solves the 3 equations)"
        )
    return holds, {
        "points": str(net),
        "weights": str(wt),
        "p": str(p),
        **out,
        "lhs": "p",
        "rhs": "not on the segment q_001 b_110",
    }


def _n_segments(rng: random.Random) -> str:
    net, ws = nnet(rng, 2), nweights(rng, 2)
    q = tr.weight_points(net, ws)
    inner = ((0, 1, 1), (1, 0, 1), (1, 1, 0))
    sw = sum(ws[key] for key in inner)
    p = [mpmath.fsum(mp(ws[key]) * mp(net[key][m]) for key in inner) / mp(sw) for m in range(3)]
    a, c = [mp(x) for x in q[(0, 0, 1)]], [mp(x) for x in net[(1, 1, 0)]]
    dvec = [y - x for x, y in zip(a, c, strict=True)]
    pv_ = [y - x for x, y in zip(a, p, strict=True)]
    cross = [
        dvec[1] * pv_[2] - dvec[2] * pv_[1],
        dvec[2] * pv_[0] - dvec[0] * pv_[2],
        dvec[0] * pv_[1] - dvec[1] * pv_[0],
    ]
    dist = mpmath.sqrt(mpmath.fsum(x * x for x in cross)) / mpmath.sqrt(mpmath.fsum(x * x for x in dvec))
    return (
        f"p is {mpmath.nstr(dist, 5)} away from the line q_001 b_110" if dist > mpmath.mpf(10) ** -20 else ""
    )


Wp = {key: sp.Symbol(f"w_{key[0]}{key[1]}{key[2]}", positive=True) for key in keys(2)}
Bp = {key: sp.Symbol(f"b_{key[0]}{key[1]}{key[2]}", real=True) for key in keys(2)}
_IN = ((0, 1, 1), (1, 0, 1), (1, 1, 0))
P_N2 = sp.Add(*[Wp[x] * Bp[x] for x in _IN]) / sp.Add(*[Wp[x] for x in _IN])


def _ceva(opp: tuple) -> tuple:
    rest = [x for x in _IN if x != opp]
    lam = Wp[opp] / sp.Add(*[Wp[x] for x in _IN])
    r_ = sp.Add(*[Wp[x] * Bp[x] for x in rest]) / sp.Add(*[Wp[x] for x in rest])
    return lam * Bp[opp] + (1 - lam) * r_


def _n_ceva(S: Any) -> tuple:
    rng = srng(S)
    net, ws = nnet(rng, 2), nweights(rng, 2)
    sw = sum(ws[x] for x in _IN)
    p = tuple(mpmath.fsum(mp(ws[x]) * mp(net[x][m]) for x in _IN) / mp(sw) for m in range(3))
    out = []
    for opp in _IN:
        rest = [x for x in _IN if x != opp]
        lam = mp(ws[opp]) / mp(sw)
        rr = [
            mpmath.fsum(mp(ws[x]) * mp(net[x][m]) for x in rest) / mp(sum(ws[x] for x in rest))
            for m in range(3)
        ]
        out += [lam * mp(net[opp][m]) + (1 - lam) * rr[m] for m in range(3)]
    return tuple(out), p * 3


def _arbitrary_q() -> tuple[bool, dict]:
    R = sp.Rational
    net = {
        (2, 0, 0): (R(0), R(0)),
        (0, 2, 0): (R(4), R(0)),
        (0, 0, 2): (R(0), R(4)),
        (1, 1, 0): (R(2), R(0)),
        (0, 1, 1): (R(2), R(2)),
        (1, 0, 1): (R(0), R(2)),
    }
    bary = {
        (1, 0, 0): (R(1, 3), R(1, 3), R(1, 3)),
        (0, 1, 0): (R(1, 3), R(1, 3), R(1, 3)),
        (0, 0, 1): (R(1, 2), R(1, 4), R(1, 4)),
    }
    ws = list(keys(2))
    rows = []
    qs = {}
    for qi, lam in bary.items():
        ks = [tuple(a + c for a, c in zip(qi, em, strict=True)) for em in E]
        q = tuple(sum(lam[m] * net[ks[m]][c] for m in range(3)) for c in range(2))
        qs[qi] = q
        for c in range(2):
            rows.append([(net[key][c] - q[c]) if key in ks else 0 for key in ws])
    M = sp.Matrix(rows)
    null = M.nullspace()
    return not null, {
        "points": str(net),
        "weight points q (in their triangles)": str(qs),
        "system": "sum_m w_{i+em} (b_{i+em} - q_i) = 0, |i| = 1 (6 x 6)",
        "rank": int(M.rank()),
        "nullspace dimension": len(null),
    }


def _n_arbitrary_q(rng: random.Random) -> str:
    net = nnet(rng, 2, 2)
    rows = []
    ws = tr.multi_indices(2)
    for qi in tr.multi_indices(1):
        ks = [tuple(a + c for a, c in zip(qi, em, strict=True)) for em in E]
        lam = ninside(rng)
        q = [mpmath.fsum(mp(lam[m]) * mp(net[ks[m]][c]) for m in range(3)) for c in range(2)]
        for c in range(2):
            rows.append([(mp(net[key][c]) - q[c]) if key in ks else mpmath.mpf(0) for key in ws])
    sv = mpmath.svd_r(mpmath.matrix(rows), compute_uv=False)
    return "" if min(sv) > mpmath.mpf(10) ** -20 else "a weight vector exists for random q"


Wf, Xf = sp.Function("W")(t), sp.Function("X")(t)
QUOT = PolyIdentity(sp.Derivative(Xf, t), (sp.Derivative(Wf * Xf, t) - sp.Derivative(Wf, t) * Xf) / Wf, (t,))


def _line_rat(deg: int) -> tuple:
    net, wt = snet(deg), wnet(deg)
    pt = tuple(a + t * c for a, c in zip(U1, DIR, strict=True))
    Nn = sp.Add(*[wt[key] * net[key] * sB(key, pt) for key in net])
    Ww = sp.Add(*[wt[key] * sB(key, pt) for key in net])
    return Nn, Ww


def _b_529(deg: int) -> list:
    Nn, Ww = _line_rat(deg)
    X = Nn / Ww
    lhs = sp.diff(X, t).subs(t, 0)
    rhs = ((sp.diff(Nn, t) - sp.diff(Ww, t) * X) / Ww).subs(t, 0)
    return [(lhs, rhs)]


def _rat_diffs(rng: random.Random, deg: int, order: int) -> tuple:
    net, ws = nnet(rng, deg, 1), nweights(rng, deg)
    uu, D = ninside(rng), nbary(rng, 0)
    hom = {key: (ws[key] * p[0], ws[key]) for key, p in net.items()}

    def X(x: Any) -> Any:
        return tr.rational_tri_bezier(net, ws, along(uu, D, x))[0]

    Xd = [mpmath.diff(X, 0, q) if q else X(0) for q in range(order + 1)]
    Pd = [tr.directional_derivative(hom, uu, [D] * q)[0] for q in range(order + 1)]
    Wd = [tr.directional_derivative(hom, uu, [D] * q)[1] for q in range(order + 1)]
    return Xd, Pd, Wd, (net, ws, uu, D)


def _n_529(rng: random.Random) -> list:
    Xd, Pd, Wd, _ = _rat_diffs(rng, rng.randint(0, 5), 1)
    return [(Xd[1], (Pd[1] - Wd[1] * Xd[0]) / Wd[0])]


def _b_530(deg: int) -> list:
    Nn, Ww = _line_rat(deg)
    X = Nn / Ww
    out = []
    for rr in (1, 2):
        lhs = sp.diff(X, t, rr).subs(t, 0)
        rhs = (
            sp.diff(Nn, t, rr)
            - sp.Add(*[sp.diff(Ww, t, jj) * sp.diff(X, t, rr - jj) for jj in range(1, rr + 1)])
        ) / Ww
        out.append((lhs, rhs.subs(t, 0)))
    return out


def _n_530(rng: random.Random) -> list:
    Xd, Pd, Wd, _ = _rat_diffs(rng, rng.randint(1, 5), 2)
    return [(Xd[2], (Pd[2] - Wd[1] * Xd[1] - Wd[2] * Xd[0]) / Wd[0])]


def _b_530c(rr: int) -> list:
    rhs = (sp.Derivative(Wf * Xf, t, rr) if rr else Wf * Xf) - sp.Add(
        *[
            sp.binomial(rr, jj)
            * sp.Derivative(Wf, t, jj)
            * (sp.Derivative(Xf, t, rr - jj) if rr - jj else Xf)
            for jj in range(1, rr + 1)
        ]
    )
    return [(sp.Derivative(Xf, t, rr) if rr else Xf, rhs / Wf)]


def _n_530c(rng: random.Random) -> list:
    order = rng.randint(0, 3)
    Xd, Pd, Wd, (net, ws, uu, D) = _rat_diffs(rng, rng.randint(0, 4), order)
    vals = []
    for q in range(order + 1):
        acc = Pd[q] - mpmath.fsum(comb(q, jj) * Wd[jj] * vals[q - jj] for jj in range(1, q + 1))
        vals.append(acc / Wd[0])
    return [
        (Xd[order], vals[order]),
        (Xd[order], tr.rational_directional_derivative(net, ws, uu, D, order)[0]),
    ]


RB = sym(r"\mathbf{b}^n(\mathbf{u})")
CLAIMS += [
    claim(
        "eq5.27",
        "(5.27): the rational patch is the projection of the polynomial patch with control "
        "points (w_i b_i, w_i) of E^4 to w = 1",
        S510,
        "(5.27)",
        "rational triangular patch",
        eq(
            RB,
            sym(
                r"\frac{\sum w_{\mathbf{i}}\mathbf{b}_{\mathbf{i}}B^n_{\mathbf{i}}}"
                r"{\sum w_{\mathbf{i}}B^n_{\mathbf{i}}}"
            ),
        ),
        PerDegree(
            _b_527, "de Casteljau of the lifted net, projected", check_all(_n_527), hi=4, positive=tuple(),
            domains=TRI_UV
        ),
        uses=(f"{KEY}:eq5.11",),
    ),
    claim(
        "eq5.27/convex",
        "With positive weights the rational patch has the convex hull property "
        "(its weights w_i B_i / sum w B are >= 0 and sum to 1 on the triangle)",
        S510,
        "after (5.27)",
        "lastnost konveksne ovojnice",
        sym(r"\frac{w_{\mathbf{i}}B^n_{\mathbf{i}}}{\sum w B}\ge0,\ \sum=1"),
        AllOf(
            (
                PerDegree(_b_527c, "the weights sum to 1", check_all(lambda rng: [])),
                Nonnegative(
                    tuple(sp.expand(sB(key, U1)) for deg in range(1, 5) for key in keys(deg)), Simplex(u, v)
                ),
            )
        ),
        kind=Kind.INEQUALITY,
        symbols=_UV,
        numeric=_n_527c,
        note="Sum = 1 exactly for n <= max_n; B_i^n >= 0 on the triangle by Bernstein certificates "
        "for n = 1..4, times positive weights.",
    ),
    claim(
        "eq5.27/affine",
        "With positive weights the rational patch is affinely invariant",
        S510,
        "after (5.27)",
        "invariantnosti za afine preslikave",
        eq(sym(r"\Phi(\mathbf{b}^n(\mathbf{u}))"), sym(r"(\Phi\mathbf{b})^n(\mathbf{u})")),
        PerDegree(_b_527a, "points in R^2, A, z symbolic", check_all(_n_527a), hi=3, domains=TRI_UV),
    ),
    claim(
        "eq5.28",
        "(5.28): the rational de Casteljau algorithm gives the point (5.27)",
        S510,
        "(5.28)",
        "rational de Casteljau",
        eq(sym(r"\mathbf{b}^n_{\mathbf{0}}(\mathbf{u})"), RB),
        PerDegree(_b_528, "symbolic points and positive weights", check_all(_n_528), hi=3,
                  domains=TRI_UV),
        uses=(f"{KEY}:eq5.27",),
    ),
    claim(
        "eq5.28/levels",
        "The intermediate points of (5.28) are projections of the 4D de Casteljau "
        "points: w_i^r b_i^r and w_i^r are the polynomial schemes of (w b) and w",
        S510,
        "after (5.28)",
        "s pomočjo projekcij vmesnih točk",
        eq(sym(r"w^r_{\mathbf{i}}\mathbf{b}^r_{\mathbf{i}}"), sym(r"(w\mathbf{b})^r_{\mathbf{i}}")),
        PerDegree(_b_528l, "every level", check_all(_n_528l), hi=3),
    ),
    claim(
        "tri/weight-points",
        "Weight points q_i, |i| = n - 1: affine combinations of b_{i+e1}, b_{i+e2}, "
        "b_{i+e3} (weights summing to 1)",
        S510,
        "§5.10",
        "utežne točke q_i",
        eq(
            sym(r"\mathbf{q}_{\mathbf{i}}"),
            sym(
                r"\frac{\sum_m w_{\mathbf{i}+\mathbf{e}_m}\mathbf{b}_{\mathbf{i}+\mathbf{e}_m}}"
                r"{\sum_m w_{\mathbf{i}+\mathbf{e}_m}}"
            ),
        ),
        PerDegree(_b_wp, "weights sum to 1", check_all(_n_wp)),
        kind=Kind.DEFINITION,
    ),
    claim(
        "tri/n2/p-on-segments",
        "AS PRINTED (n = 2): p = (w011 b011 + w101 b101 + w110 b110)/(w011 + w101 + "
        "w110) lies on the segments q001-b110, q010-b101, q100-b011",
        S510,
        "n = 2 example",
        "leži na presečišču daljic",
        sym(
            r"\mathbf{p}\in\overline{\mathbf{q}_{001}\mathbf{b}_{110}}\cap"
            r"\overline{\mathbf{q}_{010}\mathbf{b}_{101}}\cap\overline{\mathbf{q}_{100}\mathbf{b}_{011}}"
        ),
        Witness(
            _segments_witness,
            "a concrete net in E^3 with positive weights",
            bool_check(_n_segments, 10),
            universal=True,
        ),
        expect=Verdict.REFUTED,
        kind=Kind.CLASSIFICATION,
        symbols={},
        corrected_by=f"{KEY}:tri/n2/p-on-segments-corrected",
        note="With the weight points q_i of the text (three-point combinations, q_001 involves "
        "b_002) the segment q_001 b_110 leaves the plane of b_011, b_101, b_110 unless it "
        "ends at b_110, so p is not on it. The concurrency holds for the edge weight points "
        "of the inner triangle (Ceva).",
    ),
    claim(
        "tri/n2/p-on-segments-corrected",
        "p lies on each segment from b_110 (b_101, b_011) to the weight "
        "point of the opposite edge of the inner triangle, e.g. (w101 b101 + w011 b011)/(w101 + w011)",
        S510,
        "n = 2 example",
        "corrected (Ceva)",
        eq(
            P_N2,
            sym(
                r"\lambda\mathbf{b}_{110}+(1-\lambda)\frac{w_{101}\mathbf{b}_{101}+w_{011}\mathbf{b}_{011}}"
                r"{w_{101}+w_{011}}"
            ),
        ),
        AllOf(tuple(PolyIdentity(P_N2, _ceva(opp), (*Wp.values(), *Bp.values())) for opp in _IN)),
        expect=Verdict.PROVED_GENERAL,
        kind=Kind.IDENTITY,
        symbols={},
        numeric=_n_ceva,
        corrects=f"{KEY}:tri/n2/p-on-segments",
        note="lambda = w110/(w011 + w101 + w110) in (0, 1) for positive weights: p is on the open "
        "segment; likewise for the other two vertices.",
    ),
    claim(
        "tri/n2/arbitrary-q",
        "For arbitrarily chosen weight points no weights exist (n = 2): a concrete "
        "configuration whose weight-point equations have only the zero solution",
        S510,
        "n = 2 example",
        "s poljubno določenimi utežnimi točkami ne moremo najti ustrezne množice uteži",
        sym(r"\nexists w_{\mathbf{i}}>0:\ \mathbf{q}_{\mathbf{i}}\ \text{as chosen}"),
        Witness(
            _arbitrary_q,
            "planar net, q_100 and q_010 the centroids of their triangles, q_001 with "
            "barycentric coordinates (1/2, 1/4, 1/4)",
            bool_check(_n_arbitrary_q, 20),
        ),
        kind=Kind.CLASSIFICATION,
        symbols={},
        note="Exact: the 6 x 6 system sum_m w_{i+em} (b_{i+em} - q_i) = 0 has rank 6, so only w = 0 "
        "(the ratios w110:w101 = 1, w110:w011 = 1, w101:w011 = 2 contradict each other). "
        "Numeric: random q's in their triangles give a nonsingular system.",
    ),
    claim(
        "eq5.29",
        "(5.29): D_d b^n = (D_d p - D_d w * b^n)/w with p = w b^n",
        S510,
        "(5.29)",
        "derivative of a rational patch",
        eq(
            sym(r"D_{\mathbf{d}}\mathbf{b}^n"),
            sym(r"\frac{1}{w}[D_{\mathbf{d}}\mathbf{p}-D_{\mathbf{d}}w\cdot\mathbf{b}^n]"),
        ),
        Argued(QUOT, PerDegree(_b_529, "concrete rational patches", check_all(_n_529), hi=2,
                               domains=TRI_UV)),
        expect=Verdict.PROVED_GENERAL,
    ),
    claim(
        "eq5.30",
        "AS PRINTED: (5.30) D^r b = (D^r p - sum_{j=1}^r D^j w D^{r-j} b)/w (no binomial coefficients)",
        S510,
        "(5.30)",
        "higher derivatives",
        eq(
            sym(r"D^r_{\mathbf{d}}\mathbf{b}^n"),
            sym(r"\frac{1}{w}[D^r\mathbf{p}-\sum_{j=1}^rD^jw\,D^{r-j}\mathbf{b}^n]"),
        ),
        PerDegree(
            _b_530,
            "r = 1, 2 for concrete rational patches",
            check_all(_n_530),
            hi=2,
            positive=tuple(wnet(2).values()) + tuple(wnet(1).values()),
        ),
        expect=Verdict.REFUTED,
        corrected_by=f"{KEY}:eq5.30-corrected",
        note="Leibniz's rule has binomial coefficients: for r = 2 the term D w D b must be counted "
        "twice. n = 1 (linear weights): D^2 w = D^2 p = 0, the printed right side is "
        "-D w D b / w, the true value -2 D w D b / w.",
    ),
    claim(
        "eq5.30-corrected",
        "(5.30) corrected: D^r b = (D^r p - sum_{j=1}^r C(r, j) D^j w D^{r-j} b)/w",
        S510,
        "(5.30)",
        "with binomial coefficients",
        eq(
            sym(r"D^r_{\mathbf{d}}\mathbf{b}^n"),
            sym(
                r"\frac{1}{w}[D^r\mathbf{p}-\sum_{j=1}^r\binom{r}{j}D^jw\,D^{r-j}"
                r"\mathbf{b}^n]"
            ),
        ),
        PerDegree(
            _b_530c,
            "abstract functions w(t), b(t) along the line (every patch degree): exact "
            "Leibniz expansion for each r",
            check_all(_n_530c),
            lo=0,
            hi=6,
        ),
        corrects=f"{KEY}:eq5.30",
        note="Fixed r = 0..max_n (capped at 6) for every n (only the product rule is used); "
        "numerically against mpmath derivatives of actual rational patches.",
    ),
]


# claims whose argument the kernel cannot check yet: the verdict the kernel gives (an
# earlier prover's proof stays in the record as untrusted evidence)
CLAIMS = awaiting_kernel(CLAIMS, {
    "fig5.1": (Verdict.NUMERIC_ONLY,
        "one concrete configuration (sums and signs of explicit rationals) decided outside the "
        "kernel."),
    "tri/scheme-n4": (Verdict.NUMERIC_ONLY,
        "one concrete configuration decided outside the kernel."),
    "tri/C1/coplanar-insufficient": (Verdict.NUMERIC_ONLY,
        "one concrete configuration decided outside the kernel."),
    "tri/n2/arbitrary-q": (Verdict.NUMERIC_ONLY,
        "one concrete configuration decided outside the kernel."),
    "eq5.29": (Verdict.PROVED_FIXED,
        "the general quotient rule is a statement the kernel cannot read yet; the kernel checks "
        "the concrete patches of degree <= 2."),
    "eq5.30-corrected": (Verdict.NUMERIC_ONLY,
        "the statement uses an unspecified function X(t), which the kernel does not read."),
})
