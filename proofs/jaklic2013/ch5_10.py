"""jaklic2013 §5.10: rational triangular patches."""

from __future__ import annotations

import random
from math import comb
from typing import Any

import mpmath
import sympy as sp

from casteljau.model.claim import Claim, Kind, Verdict, awaiting_kernel
from casteljau.numeric import triangular as tr
from casteljau.strategies.core import Nonnegative, PolyIdentity, Simplex
from casteljau.strategies.per_degree import PerDegree
from casteljau.strategies.rational import AllOf, Argued
from casteljau.strategies.triangular import (
    Witness,
    keys,
    sB,
    slevels,
    snet,
)

from .ch5_2 import _w_exact, gA, gz
from .ch5_6 import _UV
from .ch5_common import (
    DIR,
    NAT,
    S510,
    TRI_UV,
    U1,
    UNIT,
    along,
    bool_check,
    check_all,
    eq,
    fr,
    mp,
    nbary,
    ninside,
    nnet,
    nweights,
    srng,
    sym,
)
from .common import KEY, claim, t, u, v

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
        ks = [tuple(a + c for a, c in zip(qi, em, strict=True)) for em in UNIT]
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
        ks = [tuple(a + c for a, c in zip(qi, em, strict=True)) for em in UNIT]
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
        ks = [tuple(a + c for a, c in zip(qi, em, strict=True)) for em in UNIT]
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
CLAIMS: list[Claim] = [
    claim(label="eq5.27",
          title="(5.27): the rational patch is the projection of the polynomial patch with control "
                "points (w_i b_i, w_i) of E^4 to w = 1", section=S510, printed="(5.27)",
          where="rational triangular patch",
          statement=eq(
                        RB,
                        sym(
                            r"\frac{\sum w_{\mathbf{i}}\mathbf{b}_{\mathbf{i}}B^n_{\mathbf{i}}}"
                            r"{\sum w_{\mathbf{i}}B^n_{\mathbf{i}}}"
                        ),
                    ), symbols=dict(NAT),
          strategy=PerDegree(
                       _b_527, "de Casteljau of the lifted net, projected", check_all(_n_527), hi=4,
                             positive=tuple(),
                       domains=TRI_UV
                   ), expect=Verdict.PROVED_FIXED, uses=(f"{KEY}:eq5.11",)),
    claim(label="eq5.27/convex",
          title="With positive weights the rational patch has the convex hull property "
                "(its weights w_i B_i / sum w B are >= 0 and sum to 1 on the triangle)", section=S510,
          printed="after (5.27)", where="lastnost konveksne ovojnice", kind=Kind.INEQUALITY,
          statement=sym(r"\frac{w_{\mathbf{i}}B^n_{\mathbf{i}}}{\sum w B}\ge0,\ \sum=1"), symbols=_UV,
          strategy=AllOf(
                       (
                           PerDegree(_b_527c, "the weights sum to 1", check_all(lambda rng: [])),
                           Nonnegative(
                               tuple(sp.expand(sB(key, U1)) for deg in range(1, 5) for key in keys(deg)),
                                       Simplex(u, v)
                           ),
                       )
                   ), numeric=_n_527c, expect=Verdict.PROVED_FIXED,
          note="Sum = 1 exactly for n <= max_n; B_i^n >= 0 on the triangle by Bernstein certificates "
               "for n = 1..4, times positive weights."),
    claim(label="eq5.27/affine", title="With positive weights the rational patch is affinely invariant",
          section=S510, printed="after (5.27)", where="invariantnosti za afine preslikave",
          statement=eq(sym(r"\Phi(\mathbf{b}^n(\mathbf{u}))"), sym(r"(\Phi\mathbf{b})^n(\mathbf{u})")),
          symbols=dict(NAT),
          strategy=PerDegree(_b_527a, "points in R^2, A, z symbolic", check_all(_n_527a), hi=3,
                             domains=TRI_UV),
          expect=Verdict.PROVED_FIXED),
    claim(label="eq5.28", title="(5.28): the rational de Casteljau algorithm gives the point (5.27)",
          section=S510, printed="(5.28)", where="rational de Casteljau",
          statement=eq(sym(r"\mathbf{b}^n_{\mathbf{0}}(\mathbf{u})"), RB), symbols=dict(NAT),
          strategy=PerDegree(_b_528, "symbolic points and positive weights", check_all(_n_528), hi=3,
                             domains=TRI_UV), expect=Verdict.PROVED_FIXED, uses=(f"{KEY}:eq5.27",)),
    claim(label="eq5.28/levels",
          title="The intermediate points of (5.28) are projections of the 4D de Casteljau "
                "points: w_i^r b_i^r and w_i^r are the polynomial schemes of (w b) and w", section=S510,
          printed="after (5.28)", where="s pomočjo projekcij vmesnih točk",
          statement=eq(sym(r"w^r_{\mathbf{i}}\mathbf{b}^r_{\mathbf{i}}"),
                       sym(r"(w\mathbf{b})^r_{\mathbf{i}}")),
          symbols=dict(NAT), strategy=PerDegree(_b_528l, "every level", check_all(_n_528l), hi=3),
          expect=Verdict.PROVED_FIXED),
    claim(label="tri/weight-points",
          title="Weight points q_i, |i| = n - 1: affine combinations of b_{i+e1}, b_{i+e2}, "
                "b_{i+e3} (weights summing to 1)", section=S510, printed="§5.10", where="utežne točke q_i",
          kind=Kind.DEFINITION,
          statement=eq(
                        sym(r"\mathbf{q}_{\mathbf{i}}"),
                        sym(
                            r"\frac{\sum_m w_{\mathbf{i}+\mathbf{e}_m}\mathbf{b}_{\mathbf{i}+\mathbf{e}_m}}"
                            r"{\sum_m w_{\mathbf{i}+\mathbf{e}_m}}"
                        ),
                    ), symbols=dict(NAT), strategy=PerDegree(_b_wp, "weights sum to 1", check_all(_n_wp)),
          expect=Verdict.PROVED_FIXED),
    claim(label="tri/n2/p-on-segments",
          title="AS PRINTED (n = 2): p = (w011 b011 + w101 b101 + w110 b110)/(w011 + w101 + "
                "w110) lies on the segments q001-b110, q010-b101, q100-b011", section=S510,
          printed="n = 2 example", where="leži na presečišču daljic", kind=Kind.CLASSIFICATION,
          statement=sym(
                        r"\mathbf{p}\in\overline{\mathbf{q}_{001}\mathbf{b}_{110}}\cap"
                        r"\overline{\mathbf{q}_{010}\mathbf{b}_{101}}\cap\overline{\mathbf{q}_{100}\mathbf{b}_{011}}"
                    ), symbols={},
          strategy=Witness(
                       _segments_witness,
                       "a concrete net in E^3 with positive weights",
                       bool_check(_n_segments, 10),
                       universal=True,
                   ), expect=Verdict.REFUTED, corrected_by=f"{KEY}:tri/n2/p-on-segments-corrected",
          note="With the weight points q_i of the text (three-point combinations, q_001 involves "
               "b_002) the segment q_001 b_110 leaves the plane of b_011, b_101, b_110 unless it "
               "ends at b_110, so p is not on it. The concurrency holds for the edge weight points "
               "of the inner triangle (Ceva)."),
    claim(label="tri/n2/p-on-segments-corrected",
          title="p lies on each segment from b_110 (b_101, b_011) to the weight "
                "point of the opposite edge of the inner triangle, e.g. (w101 b101 + w011 b011)/(w101 + "
                "w011)",
          section=S510, printed="n = 2 example", where="corrected (Ceva)", kind=Kind.IDENTITY,
          statement=eq(
                        P_N2,
                        sym(
                            r"\lambda\mathbf{b}_{110}+(1-\lambda)\frac{w_{101}\mathbf{b}_{101}+w_{011}\mathbf{b}_{011}}"
                            r"{w_{101}+w_{011}}"
                        ),
                    ), symbols={},
          strategy=AllOf(tuple(PolyIdentity(P_N2, _ceva(opp), (*Wp.values(), *Bp.values())) for opp in _IN)),
          numeric=_n_ceva, expect=Verdict.PROVED_GENERAL, corrects=f"{KEY}:tri/n2/p-on-segments",
          note="lambda = w110/(w011 + w101 + w110) in (0, 1) for positive weights: p is on the open "
               "segment; likewise for the other two vertices."),
    claim(label="tri/n2/arbitrary-q",
          title="For arbitrarily chosen weight points no weights exist (n = 2): a concrete "
                "configuration whose weight-point equations have only the zero solution", section=S510,
          printed="n = 2 example",
          where="s poljubno določenimi utežnimi točkami ne moremo najti ustrezne množice uteži",
          kind=Kind.CLASSIFICATION,
          statement=sym(r"\nexists w_{\mathbf{i}}>0:\ \mathbf{q}_{\mathbf{i}}\ \text{as chosen}"), symbols={},
          strategy=Witness(
                       _arbitrary_q,
                       "planar net, q_100 and q_010 the centroids of their triangles, q_001 with "
                       "barycentric coordinates (1/2, 1/4, 1/4)",
                       bool_check(_n_arbitrary_q, 20),
                   ), expect=Verdict.PROVED_FIXED,
          note="Exact: the 6 x 6 system sum_m w_{i+em} (b_{i+em} - q_i) = 0 has rank 6, so only w = 0 "
               "(the ratios w110:w101 = 1, w110:w011 = 1, w101:w011 = 2 contradict each other). "
               "Numeric: random q's in their triangles give a nonsingular system."),
    claim(label="eq5.29", title="(5.29): D_d b^n = (D_d p - D_d w * b^n)/w with p = w b^n", section=S510,
          printed="(5.29)", where="derivative of a rational patch",
          statement=eq(
                        sym(r"D_{\mathbf{d}}\mathbf{b}^n"),
                        sym(r"\frac{1}{w}[D_{\mathbf{d}}\mathbf{p}-D_{\mathbf{d}}w\cdot\mathbf{b}^n]"),
                    ), symbols=dict(NAT),
          strategy=Argued(QUOT, PerDegree(_b_529, "concrete rational patches", check_all(_n_529), hi=2,
                                          domains=TRI_UV)), expect=Verdict.PROVED_GENERAL),
    claim(label="eq5.30",
          title="AS PRINTED: (5.30) D^r b = (D^r p - sum_{j=1}^r D^j w D^{r-j} b)/w (no binomial "
                "coefficients)",
          section=S510, printed="(5.30)", where="higher derivatives",
          statement=eq(
                        sym(r"D^r_{\mathbf{d}}\mathbf{b}^n"),
                        sym(r"\frac{1}{w}[D^r\mathbf{p}-\sum_{j=1}^rD^jw\,D^{r-j}\mathbf{b}^n]"),
                    ), symbols=dict(NAT),
          strategy=PerDegree(
                       _b_530,
                       "r = 1, 2 for concrete rational patches",
                       check_all(_n_530),
                       hi=2,
                       positive=tuple(wnet(2).values()) + tuple(wnet(1).values()),
                   ), expect=Verdict.REFUTED, corrected_by=f"{KEY}:eq5.30-corrected",
          note="Leibniz's rule has binomial coefficients: for r = 2 the term D w D b must be counted "
               "twice. n = 1 (linear weights): D^2 w = D^2 p = 0, the printed right side is "
               "-D w D b / w, the true value -2 D w D b / w."),
    claim(label="eq5.30-corrected",
          title="(5.30) corrected: D^r b = (D^r p - sum_{j=1}^r C(r, j) D^j w D^{r-j} b)/w", section=S510,
          printed="(5.30)", where="with binomial coefficients",
          statement=eq(
                        sym(r"D^r_{\mathbf{d}}\mathbf{b}^n"),
                        sym(
                            r"\frac{1}{w}[D^r\mathbf{p}-\sum_{j=1}^r\binom{r}{j}D^jw\,D^{r-j}"
                            r"\mathbf{b}^n]"
                        ),
                    ), symbols=dict(NAT),
          strategy=PerDegree(
                       _b_530c,
                       "abstract functions w(t), b(t) along the line (every patch degree): exact "
                       "Leibniz expansion for each r",
                       check_all(_n_530c),
                       lo=0,
                       hi=6,
                   ), expect=Verdict.PROVED_FIXED, corrects=f"{KEY}:eq5.30",
          note="Fixed r = 0..max_n (capped at 6) for every n (only the product rule is used); "
               "numerically against mpmath derivatives of actual rational patches."),
]


# claims whose argument the kernel cannot check yet: the verdict the kernel gives (an
# earlier prover's proof stays in the record as untrusted evidence)
CLAIMS = awaiting_kernel(CLAIMS, {
    "tri/n2/arbitrary-q": (Verdict.NUMERIC_ONLY,
        "one concrete configuration decided outside the kernel."),
    "eq5.29": (Verdict.PROVED_FIXED,
        "the general quotient rule is a statement the kernel cannot read yet; the kernel checks "
        "the concrete patches of degree <= 2."),
    "eq5.30-corrected": (Verdict.NUMERIC_ONLY,
        "the statement uses an unspecified function X(t), which the kernel does not read."),
})
