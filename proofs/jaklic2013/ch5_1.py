"""jaklic2013 §5.1: barycentric coordinates."""

from __future__ import annotations

import random
from fractions import Fraction
from typing import Any

import mpmath
import sympy as sp

from casteljau.model.claim import Claim, Kind, Real, Verdict, awaiting_kernel
from casteljau.model.outcome import NumericOutcome
from casteljau.numeric import triangular as tr
from casteljau.strategies.core import PolyIdentity
from casteljau.strategies.numcheck import tolerance
from casteljau.strategies.per_degree import NumericOnly
from casteljau.strategies.rational import AllOf, Argued, Deduction
from casteljau.strategies.triangular import (
    Witness,
)

from .ch5_common import S51, before, bool_check, eq, fr, mp, nbary, srng, sym
from .common import KEY, claim, u, v, w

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
    claim(label="eq5.1",
          title="(5.1): p = u a + v b + w c, u + v + w = 1 has a unique solution for "
                "non-collinear a, b, c (the determinant is 2 pl(a, b, c) != 0)", section=S51, printed="(5.1)",
          where="barycentric coordinates",
          statement=eq(
                        sym(
                            r"\det\begin{pmatrix}\mathbf{a}&\mathbf{b}&\mathbf{c}"
                            r"\\1&1&1\end{pmatrix}"
                        ),
                        2 * sym(r"\mathrm{pl}(a,b,c)"),
                    ),
          latex=r"\det\begin{pmatrix}a_x&b_x&c_x\\a_y&b_y&c_y\\1&1&1\end{pmatrix} = "
                r"2\,\mathrm{pl}(\mathbf{a},\mathbf{b},\mathbf{c}) \neq 0", symbols=REAL_PTS, strategy=EQ51,
          numeric=_num51, expect=Verdict.PROVED_GENERAL,
          note="Existence and uniqueness of (u, v, w) is the invertibility of this 3x3 system; its "
               "determinant is twice the signed area, nonzero exactly for non-collinear points."),
    claim(label="eq5.1/sign",
          title="AS PRINTED: points inside the triangle have positive coordinates, the "
                "other points have some negative coordinate", section=S51, printed="definition after (5.1)",
          where="Točke znotraj trikotnika ... pozitivne ..., ostale ... negativno", kind=Kind.EQUIVALENCE,
          statement=sym(r"\mathbf{p}\ \text{inside} \Rightarrow u,v,w>0;\ \text{otherwise some} < 0"),
          symbols={},
          strategy=Witness(
                       _sign_witness,
                       "p = a (a vertex): coordinates (1, 0, 0)",
                       bool_check(_sign_trial(True), 6),
                       universal=True,
                   ), expect=Verdict.REFUTED, corrected_by=f"{KEY}:eq5.1/sign-corrected",
          note="False on the boundary under either reading of 'inside': a vertex has coordinates "
               "(1, 0, 0) -- not all positive (closed triangle) and none negative (open triangle)."),
    claim(label="eq5.1/sign-corrected",
          title="Open triangle <=> u, v, w > 0; closed triangle <=> u, v, w >= 0; "
                "outside the closed triangle <=> some coordinate < 0", section=S51,
          printed="definition after (5.1)", where="corrected", kind=Kind.EQUIVALENCE,
          statement=sym(
                        r"\mathbf{p}\in\triangle^\circ\iff u,v,w>0,\ \mathbf{p}\in\triangle\iff "
                        r"u,v,w\ge0"
                    ), symbols={},
          strategy=Argued(
                       Deduction(
                           (f"{KEY}:eq5.1",),
                           "The closed triangle is {u a + v b + w c : u, v, w >= 0, u + v + w = 1} and its "
                           "interior the same set with > 0; by the uniqueness of (5.1) (eq5.1) the "
                           "coordinates of p are these coefficients, so the three equivalences hold.",
                       ),
                       NumericOnly("half-plane test", bool_check(_sign_trial(False), 60)),
                   ), expect=Verdict.PROVED_GENERAL, corrects=f"{KEY}:eq5.1/sign", uses=(f"{KEY}:eq5.1",),
          note="Numeric check: a half-plane test independent of (5.2) at vertices, edge points, "
               "interior and exterior points."),
    claim(label="eq5.2",
          title="(5.2): u = pl(p,b,c)/pl(a,b,c), v = pl(a,p,c)/pl(a,b,c), w = pl(a,b,p)/pl(a,b,c)",
          section=S51, printed="(5.2)", where="Cramer's rule",
          statement=eq(sym(r"u\mathbf{a}+v\mathbf{b}+w\mathbf{c}"), sym(r"\mathbf{p}")),
          latex=r"u = \frac{\mathrm{pl}(\mathbf{p},\mathbf{b},\mathbf{c})}{\mathrm{pl}(\mathbf{a},"
                r"\mathbf{b},\mathbf{c})},\ v = \frac{\mathrm{pl}(\mathbf{a},\mathbf{p},\mathbf{c})}"
                r"{\mathrm{pl}(\mathbf{a},\mathbf{b},\mathbf{c})},\ w = \frac{\mathrm{pl}(\mathbf{a},"
                r"\mathbf{b},\mathbf{p})}{\mathrm{pl}(\mathbf{a},\mathbf{b},\mathbf{c})}", symbols=REAL_PTS,
          strategy=AllOf(
                       (
                           PolyIdentity(BARY[0] * ax + BARY[1] * bx + BARY[2] * cx, px, (*PLANE, px, py),
                                        nonzero=NONDEGENERATE),
                           PolyIdentity(BARY[0] * ay + BARY[1] * by + BARY[2] * cy, py, (*PLANE, px, py),
                                        nonzero=NONDEGENERATE),
                           PolyIdentity(BARY[0] + BARY[1] + BARY[2], sp.S.One, (*PLANE, px, py),
                                        nonzero=NONDEGENERATE),
                       )
                   ), numeric=_num52, expect=Verdict.PROVED_GENERAL, uses=(f"{KEY}:eq5.1",),
          note="Proved: these u, v, w satisfy u a + v b + w c = p (both coordinates) and "
               "u + v + w = 1 identically; by eq5.1 they are the coordinates."),
    claim(label="bary/affine/step1",
          title="Affine invariance, line 1 -> 2: A p + z = A(u a + v b + w c) + (u+v+w) z", section=S51,
          printed="proof of affine invariance", where="line 2 (uses u + v + w = 1)",
          statement=eq(sym(r"A\mathbf{p}+\mathbf{z}"),
                       sym(r"A(u\mathbf{a}+v\mathbf{b}+w\mathbf{c})+(u+v+w)\mathbf{z}")),
          symbols={}, strategy=_affine_parts(AFF_L1, AFF_L2, AFF_CONT, ONE), numeric=_aff_num(0, 1, True),
          expect=Verdict.PROVED_GENERAL,
          note="p = u a + v b + w c with u + v + w = 1 (substituted w = 1 - u - v); A 3x3, z in R^3."),
    claim(label="bary/affine/step2", title="Affine invariance, line 2 -> 3: distribute", section=S51,
          printed="proof of affine invariance", where="line 3",
          statement=eq(
                        sym(r"A(u\mathbf{a}+v\mathbf{b}+w\mathbf{c})+(u+v+w)\mathbf{z}"),
                        sym(r"uA\mathbf{a}+vA\mathbf{b}+wA\mathbf{c}+u\mathbf{z}+v\mathbf{z}+w\mathbf{z}"),
                    ), symbols={}, strategy=_affine_parts(AFF_L2, AFF_L3, AFF_CONT),
          numeric=_aff_num(1, 2, False), expect=Verdict.PROVED_GENERAL),
    claim(label="bary/affine/step3", title="Affine invariance, line 3 -> 4: = u Phi(a) + v Phi(b) + w Phi(c)",
          section=S51, printed="proof of affine invariance", where="line 4",
          statement=eq(
                        sym(r"uA\mathbf{a}+vA\mathbf{b}+wA\mathbf{c}+u\mathbf{z}+v\mathbf{z}+w\mathbf{z}"),
                        sym(r"u\Phi\mathbf{a}+v\Phi\mathbf{b}+w\Phi\mathbf{c}"),
                    ), symbols={}, strategy=_affine_parts(AFF_L3, AFF_L4, AFF_CONT),
          numeric=_aff_num(2, 3, False), expect=Verdict.PROVED_GENERAL),
    claim(label="bary/affine",
          title="Barycentric coordinates are affinely invariant: Phi(p) = u Phi(a) + v Phi(b) + "
                "w Phi(c) for u + v + w = 1", section=S51, printed="affine invariance", where="conclusion",
          statement=eq(sym(r"\Phi(\mathbf{p})"), sym(r"u\Phi\mathbf{a}+v\Phi\mathbf{b}+w\Phi\mathbf{c}")),
          symbols={}, strategy=_affine_parts(AFF_L1, AFF_L4, AFF_CONT, ONE), numeric=_aff_num(0, 3, True),
          expect=Verdict.PROVED_GENERAL,
          uses=(f"{KEY}:bary/affine/step1", f"{KEY}:bary/affine/step2", f"{KEY}:bary/affine/step3")),
    claim(label="eq5.3",
          title="(5.3): p(u) = u p1 + v p2 + w p3, u + v + w = 1, lies in the plane of p1, p2, p3",
          section=S51, printed="(5.3)", where="linear interpolation",
          statement=eq(sym(r"\det[\mathbf{p}-\mathbf{p}_1,\mathbf{p}_2-\mathbf{p}_1,"
                           r"\mathbf{p}_3-\mathbf{p}_1]"), 0),
          symbols={}, strategy=PolyIdentity(DET53, sp.S.Zero, (*P1, *P2, *P3, u, v)), numeric=_plane_num,
          expect=Verdict.PROVED_GENERAL),
    claim(label="eq5.3/affine-map",
          title="Linear interpolation (5.3) composed with (5.2) is an affine map of the "
                "domain triangle: p(lambda x + (1-lambda) y) = lambda p(x) + (1-lambda) p(y)", section=S51,
          printed="after (5.3)", where="je linearna interpolacija afina preslikava",
          statement=eq(sym(r"\mathbf{p}(\lambda x+(1-\lambda)y)"),
                       sym(r"\lambda\mathbf{p}(x)+(1-\lambda)\mathbf{p}(y)")),
          symbols={}, strategy=AFFMAP, numeric=_affmap_num, expect=Verdict.PROVED_GENERAL,
          uses=(f"{KEY}:eq5.2",)),
]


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
    before(CLAIMS, "eq5.2"),
    claim(label="fig5.1",
          title="Slika 5.1: p = (0.3, 0.2, 0.5) and r = (-0.3, 0.5, 0.8) are barycentric coordinates "
                "(sum 1); p is inside, r outside", section=S51, printed="Slika 5.1", where="caption",
          kind=Kind.CLASSIFICATION, statement=sym(r"(0.3,0.2,0.5),\ (-0.3,0.5,0.8)"), symbols={},
          strategy=Witness(_fig51, "the two printed triples", _fig51_num), expect=Verdict.PROVED_FIXED,
          uses=(f"{KEY}:eq5.1/sign-corrected",),
          note="Only the printed coordinates are checked (the figure's points are not in the text)."),
)


# claims whose argument the kernel cannot check yet: the verdict the kernel gives (an
# earlier prover's proof stays in the record as untrusted evidence)
CLAIMS = awaiting_kernel(CLAIMS, {
    "fig5.1": (Verdict.NUMERIC_ONLY,
        "one concrete configuration (sums and signs of explicit rationals) decided outside the "
        "kernel."),
})
