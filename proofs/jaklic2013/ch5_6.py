"""jaklic2013 §5.6: extension and subdivision."""

from __future__ import annotations

import random
from fractions import Fraction

import mpmath
import sympy as sp

from casteljau.model.claim import Claim, Kind, Triangle, Verdict
from casteljau.model.outcome import NumericOutcome
from casteljau.numeric import triangular as tr
from casteljau.strategies.core import Nonnegative, Simplex
from casteljau.strategies.numcheck import tolerance
from casteljau.strategies.per_degree import NumericOnly, PerDegree
from casteljau.strategies.rational import Argued, Deduction
from casteljau.strategies.triangular import (
    keys,
    sbez,
    sblossom,
    slevels,
    snet,
)

from .ch5_1 import _classify
from .ch5_2 import _convex_num
from .ch5_common import NAT, S56, U3, UNIT, bool_check, check_all, eq, fr, mp, nbary, ninside, nnet, sym
from .common import KEY, claim, u, v, w

# == 5.6 extension and subdivision ==========================================================

NU = sp.symbols("nu1:4", real=True)  # the barycentric coordinates v of the point â


def _ext_net(net: dict, V: tuple) -> dict:
    deg = sum(next(iter(net)))
    return {key: sblossom(net, [V] * key[0] + [UNIT[1]] * key[1] + [UNIT[2]] * key[2]) for key in keys(deg)}


def _b_522(deg: int) -> list:
    net = snet(deg)
    c = _ext_net(net, NU)
    img = tuple(u * NU[q] + v * UNIT[1][q] + w * UNIT[2][q] for q in range(3))
    return [(sbez(c, U3), sbez(net, img))]


def _n_522(rng: random.Random) -> list:
    deg = rng.randint(0, 5)
    net = nnet(rng, deg)
    V = nbary(rng, spread=2)
    c = tr.extend(net, V)
    up = nbary(rng)
    img = tuple(up[0] * V[q] + up[1] * UNIT[1][q] + up[2] * UNIT[2][q] for q in range(3))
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
        tri = list(UNIT)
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
        tri = list(UNIT)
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

CLAIMS: list[Claim] = [
    claim(label="eq5.22",
          title="(5.22): c_i = b[v^<i>, e2^<j>, e3^<k>] are the control points of b^n over the "
                "triangle with â = v1 a + v2 b + v3 c (first index with â)", section=S56, printed="(5.22)",
          where="extension",
          statement=eq(
                        sym(r"\mathbf{c}_{\mathbf{i}}"),
                        sym(
                            r"\mathbf{b}[\mathbf{v}^{\langle i\rangle},\mathbf{e}_2^{\langle j"
                            r"\rangle},\mathbf{e}_3^{\langle k\rangle}]"
                        ),
                    ), symbols=dict(NAT),
          strategy=PerDegree(
                       _b_522, "sum c_i B_i(u') = b(u'_1 v + u'_2 e2 + u'_3 e3), v symbolic",
                             check_all(_n_522), hi=4
                   ), expect=Verdict.PROVED_FIXED, uses=(f"{KEY}:eq5.7",),
          note="The text names the new triangle b, â, c; the formula puts â with the first index, "
               "which is how it is encoded."),
    claim(label="eq5.22/casteljau",
          title="The c_i are intermediate points of de Casteljau for b(v): c_{i,j,k} = b^i_{0,j,k}(v)",
          section=S56, printed="after (5.22)", where="vmesne točke de Casteljauovega algoritma za b(v)",
          statement=eq(sym(r"\mathbf{c}_{ijk}"), sym(r"\mathbf{b}^i_{0,j,k}(\mathbf{v})")), symbols=dict(NAT),
          strategy=PerDegree(_b_522c, "every multi-index, v symbolic", check_all(_n_522c), hi=5),
          expect=Verdict.PROVED_FIXED, uses=(f"{KEY}:eq5.6-corrected",)),
    claim(label="eq5.22/edge",
          title="On the common edge u = 0 the control points agree: c_{0,j,k} = b[e2^<j>, e3^<k>] = "
                "b_{0,j,k}",
          section=S56, printed="after (5.22)", where="skupni rob",
          statement=eq(sym(r"\mathbf{c}_{0,j,k}"), sym(r"\mathbf{b}_{0,j,k}")), symbols=dict(NAT),
          strategy=PerDegree(_b_522e, "j + k = n", check_all(_n_522e)), expect=Verdict.PROVED_FIXED,
          uses=(f"{KEY}:thm16",)),
    claim(label="tri/extension/extrapolation",
          title="For â outside the triangle the extension uses no convex "
                "combinations: some coordinate of v is negative", section=S56, printed="after (5.22)",
          where="odsekoma linearne ekstrapolacije", kind=Kind.INEQUALITY,
          statement=sym(r"\hat{\mathbf{a}}\notin\triangle\Rightarrow\min(v_1,v_2,v_3)<0"), symbols={},
          strategy=Argued(
                       Deduction(
                           (f"{KEY}:eq5.1/sign-corrected",),
                           "By eq5.1/sign-corrected a point outside "
                           "the closed triangle has a negative coordinate; the steps of (5.22) at v then "
                           "have "
                           "a negative weight.",
                       ),
                       NumericOnly("random exterior points", bool_check(_n_extrap, 40)),
                   ), expect=Verdict.PROVED_GENERAL, uses=(f"{KEY}:eq5.1/sign-corrected",),
          note="The accompanying remark 'hence not stable' is not a checkable statement."),
    claim(label="tri/subdivision",
          title="Subdivision at v: the three sub-nets over (v, e2, e3), (e1, v, e3), (e1, e2, v) reproduce "
                "the patch",
          section=S56, printed="§5.6", where="algoritem delitve",
          statement=eq(
                        sym(r"\sum\mathbf{c}^{(m)}_{\mathbf{i}}B_{\mathbf{i}}^n(\mathbf{u}')"),
                        sym(r"\mathbf{b}^n(\ldots)"),
                    ), symbols=dict(NAT),
          strategy=PerDegree(_b_sub, "each sub-triangle, v symbolic", check_all(_n_sub), hi=4),
          expect=Verdict.PROVED_FIXED, uses=(f"{KEY}:eq5.7",)),
    claim(label="tri/subdivision/convex",
          title="For â inside the triangle subdivision uses convex combinations (v1, v2, v3 >= 0)",
          section=S56, printed="§5.6", where="konveksne kombinacije", kind=Kind.INEQUALITY,
          statement=sym(r"v_1,v_2,v_3\ge0"), symbols=_UV,
          strategy=Nonnegative((NU[0], NU[1], 1 - NU[0] - NU[1]), Simplex(NU[0], NU[1])), numeric=_convex_num,
          expect=Verdict.PROVED_GENERAL),
    claim(label="tri/subdivision/convergence",
          title="With a dense enough sequence of inserted points the control nets converge to the surface",
          section=S56, printed="§5.6", where="zaporedje ustreznih kontrolnih mrež konvergira",
          kind=Kind.LIMIT, statement=sym(r"\max|\mathbf{c}_{\mathbf{i}}-\mathbf{b}(\ldots)|\to0"), symbols={},
          strategy=NumericOnly("convergence is a limit statement; measured on the 1/m grids", _subdiv_conv),
          expect=Verdict.NUMERIC_ONLY,
          note="Numeric experiment: the error of the sub-nets over the triangles of the grid of "
               "step 1/m decreases by a factor > 3 at each halving (O(1/m^2))."),
]
