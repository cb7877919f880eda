"""jaklic2013 §5.2: the de Casteljau algorithm."""

from __future__ import annotations

import random
from fractions import Fraction
from typing import Any

import mpmath
import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import Claim, Kind, Triangle, Verdict, awaiting_kernel
from casteljau.model.outcome import NumericOutcome
from casteljau.numeric import triangular as tr
from casteljau.strategies.core import Nonnegative, PolyIdentity, Simplex, SumIdentity, TermIdentity
from casteljau.strategies.numcheck import tolerance
from casteljau.strategies.per_degree import NumericOnly, PerDegree
from casteljau.strategies.rational import AllOf, Argued
from casteljau.strategies.triangular import (
    Witness,
    keys,
    sbez,
    slevels,
    snet,
)
from casteljau.symbolic.functions import binom
from casteljau.symbolic.linear import LinearDomain

from .ch5_1 import BARY, NONDEGENERATE, PLANE, _tri, ax, ay, bx, by, cx, cy, px, py
from .ch5_common import NAT, PATCH, S52, U1, before, check_all, eq, fr, mp, nbary, nnet, srng, sym
from .common import KEY, b, claim, i, n, u, v, w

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


CLAIMS: list[Claim] = [
    claim(label="tri/dimPn", title="The control net has dim P^n = binom(n+2, 2) = (n+1)(n+2)/2 points",
          section=S52, printed="§5.2", where="Kontrolno mrežo določa dim P^n ...",
          statement=eq(binom(n + 2, 2), (n + 1) * (n + 2) / 2), symbols=dict(NAT),
          strategy=TermIdentity(binom(n + 2, 2), (n + 1) * (n + 2) / 2, LinearDomain((n,), [n])),
          numeric=lambda S: (mpmath.mpf(len(tr.multi_indices(S.n))), mpmath.mpf((S.n + 1) * (S.n + 2)) / 2),
          expect=Verdict.PROVED_GENERAL,
          note="Numeric: the count of the evaluator's multi-indices i + j + k = n."),
    claim(label="eq5.4",
          title="(5.4): the de Casteljau algorithm; every b_i^r(u) is an affine combination of "
                "the control points (weights sum to 1 for u + v + w = 1)", section=S52, printed="(5.4)",
          where="de Casteljau", kind=Kind.DEFINITION,
          statement=eq(
                        sym(r"\mathbf{b}_{\mathbf{i}}^r(\mathbf{u})"),
                        sym(
                            r"u\mathbf{b}^{r-1}_{\mathbf{i}+\mathbf{e}_1}+v\mathbf{b}^{r-1}_{\mathbf{i}+\mathbf{e}_2}"
                            r"+w\mathbf{b}^{r-1}_{\mathbf{i}+\mathbf{e}_3}"
                        ),
                    ), symbols=dict(NAT),
          strategy=PerDegree(
                       _b54,
                       "every level of (5.4) on the all-ones net is 1 (u + v + w = 1)",
                       check_all(
                           lambda rng: [
                               (tr.tri_casteljau({k: (1,) for k in tr.multi_indices(dd)}, nbary(rng)),
                                (mpmath.mpf(1),))
                               for dd in range(6)
                           ]
                       ),
                   ), expect=Verdict.PROVED_FIXED,
          note="A definition: checked that each point of each level is an affine combination of the "
               "net (exact, n <= 6); that b_0^n is the Bernstein form is Izrek 18 / (5.11)."),
    claim(label="tri/affine",
          title="Triangular patches are affinely invariant (de Casteljau uses only linear interpolation)",
          section=S52, printed="Afina invariantnost", where="§5.2 properties",
          statement=eq(sym(r"\Phi(\mathbf{b}^n(\mathbf{u}))"), sym(r"(\Phi\mathbf{b})^n(\mathbf{u})")),
          symbols=dict(NAT),
          strategy=PerDegree(
                       _b_aff,
                       "A b(u) + z = de Casteljau of the mapped net, points in R^2, A, z symbolic",
                       check_all(_n_aff),
                       hi=4,
                   ), expect=Verdict.PROVED_FIXED),
    claim(label="tri/param-affine",
          title="Invariance under affine maps of the parameter: barycentric "
                "coordinates do not change under an affine map of the domain triangle", section=S52,
          printed="Invariantnost za afine transformacije parametra", where="§5.2 properties",
          statement=eq(
                        sym(r"\mathbf{u}(\Psi\mathbf{p};\Psi\mathbf{a},\Psi\mathbf{b},\Psi\mathbf{c})"),
                        sym(r"\mathbf{u}(\mathbf{p};\mathbf{a},\mathbf{b},\mathbf{c})"),
                    ), symbols={},
          strategy=AllOf(tuple(PolyIdentity(c.subs(PSI, simultaneous=True), c, PARAM_CONT,
                                            nonzero=(*NONDEGENERATE, gA.det())) for c in BARY)),
          numeric=lambda S: _n_param(srng(S))[0], expect=Verdict.PROVED_GENERAL, uses=(f"{KEY}:eq5.2",),
          note="By (5.2): each area is multiplied by det A, which cancels (det A != 0)."),
    claim(label="tri/convex-hull",
          title="Convex hull property: for 0 <= u, v, w <= 1 every b_i^r is a convex combination of the "
                "b^{r-1}",
          section=S52, printed="Lastnost konveksne ovojnice", where="§5.2 properties", kind=Kind.INEQUALITY,
          statement=sym(r"u,v,w\ge0,\ u+v+w=1"), symbols={(u, v): Triangle()},
          strategy=Nonnegative((u, v, 1 - u - v), Simplex(u, v)), numeric=_convex_num,
          expect=Verdict.PROVED_GENERAL,
          note="The weights of each step of (5.4) are u, v, w = 1 - u - v: nonnegative on the "
               "triangle (certificate) and summing to 1, for every n, r and i."),
    claim(label="tri/boundary-curves",
          title="Boundary curves: b^n(u, 0, 1-u) is the Bézier curve of the boundary points b_{i,0,n-i}",
          section=S52, printed="Robne krivulje", where="for v = 0",
          statement=eq(
                        sym(r"\mathbf{b}^n(u,0,1-u)"),
                        sp.Sum(b[i, 0, n - i] * binom(n, i) * u**i * (1 - u) ** (n - i), (i, 0, n)),
                    ), symbols=dict(NAT),
          strategy=Argued(
                       SumIdentity(
                           PATCH,
                           sp.Sum(b[i, 0, n - i] * binom(n, i) * u**i * (1 - u) ** (n - i), (i, 0, n)),
                           (u,),
                           subs={v: sp.S.Zero, w: 1 - u},
                       ),
                       NumericOnly("boundary curve", check_all(lambda rng: _n_boundary(rng)[:1])),
                   ), expect=Verdict.PROVED_GENERAL, uses=(f"{KEY}:eq5.11",)),
    claim(label="tri/boundary-curves/casteljau",
          title="At v = 0: b_i^r(u, 0, w) = u b^{r-1}_{i+e1} + w b^{r-1}_{i+e3}, "
                "and the row j = 0 is the curve de Casteljau scheme of the boundary points", section=S52,
          printed="Robne krivulje", where="displayed formula",
          statement=eq(
                        sym(r"\mathbf{b}_{\mathbf{i}}^r(u,0,w)"),
                        sym(r"u\mathbf{b}^{r-1}_{\mathbf{i}+\mathbf{e}_1}+w\mathbf{b}^{r-1}_{\mathbf{i}+\mathbf{e}_3}"),
                    ), symbols=dict(NAT),
          strategy=PerDegree(
                       _b_boundary_levels,
                       "levels at (u, 0, 1-u) against the curve scheme",
                       check_all(lambda rng: _n_boundary(rng)[1:]),
                   ), expect=Verdict.PROVED_FIXED),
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
    before(CLAIMS, "tri/dimPn"),
    claim(label="tri/scheme-n4",
          title="The n = 4 scheme of control points: row i (from the bottom) has middle index i, "
                "the first index runs 0..n-i from left to right, k = n - i - j", section=S52, printed="§5.2",
          where="V primeru n = 4", kind=Kind.CLASSIFICATION,
          statement=sym(
                        r"\mathbf{b}_{040};\ \mathbf{b}_{031}\,\mathbf{b}_{130};\ \ldots;\ "
                        r"\mathbf{b}_{004}\cdots\mathbf{b}_{400}"
                    ), symbols={}, strategy=Witness(_scheme, "the printed array", _scheme_num),
          expect=Verdict.PROVED_FIXED),
)


# claims whose argument the kernel cannot check yet: the verdict the kernel gives (an
# earlier prover's proof stays in the record as untrusted evidence)
CLAIMS = awaiting_kernel(CLAIMS, {
    "tri/scheme-n4": (Verdict.NUMERIC_ONLY,
        "one concrete configuration decided outside the kernel."),
})
