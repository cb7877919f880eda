"""jaklic2013 §5.5: directional derivatives."""

from __future__ import annotations

import random
from math import factorial
from typing import Any

import mpmath
import sympy as sp

from casteljau.model.claim import Claim, IndexRange, Kind, Natural, Verdict
from casteljau.numeric import triangular as tr
from casteljau.strategies.core import SumIdentity, TermIdentity
from casteljau.strategies.per_degree import PerDegree
from casteljau.strategies.rational import Argued, Deduction
from casteljau.strategies.triangular import (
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

from .ch5_4 import fa
from .ch5_common import (
    DIR,
    HOM,
    NAT,
    NPOS,
    PATCH,
    S55,
    U1,
    U3,
    UNIT,
    check_all,
    d,
    e,
    eq,
    f,
    fr,
    l1,
    l2,
    mp,
    nbary,
    nbern_sum,
    ndiff_dir,
    nnet,
    s_,
    sum_tri,
    sym,
    tri_bern,
)
from .common import KEY, b, claim, i, j, n, r, t, u, v, w

# == 5.5 directional derivatives ============================================================

k1 = n - 1 - i - j
LINE2 = n * sum_tri(
    binom(n - 1, i - 1) * binom(n - i, j) * u ** (i - 1) * v**j * w ** (n - i - j) * b[i, j, n - i - j], n
)
LINE3 = n * sum_tri(fa(n - 1) / (fa(i) * fa(j) * fa(k1)) * u**i * v**j * w**k1 * b[i + 1, j, k1], n - 1)
LINE4 = n * sum_tri(b[i + 1, j, k1] * tri_bern(n - 1, i, j), n - 1)
PD_L1 = SumIdentity(differentiate(PATCH, u), LINE2, HOM, nonzero=HOM)
PD_L2 = SumIdentity(LINE2, LINE3, HOM, nonzero=HOM, param_domain=NPOS)
PD_L3 = SumIdentity(LINE3, LINE4, HOM, param_domain=NPOS)
PD_V = SumIdentity(
    differentiate(PATCH, v),
    n * sum_tri(b[i, j + 1, k1] * tri_bern(n - 1, i, j), n - 1),
    HOM,
    nonzero=HOM,
    param_domain=NPOS,
)
PD_W = SumIdentity(
    differentiate(PATCH, w),
    n * sum_tri(b[i, j, k1 + 1] * tri_bern(n - 1, i, j), n - 1),
    HOM,
    nonzero=HOM,
    param_domain=NPOS,
)
DHOM = (u, v, w, d, e, f)
B1D = d * b[i + 1, j, k1] + e * b[i, j + 1, k1] + f * b[i, j, k1 + 1]
RHS514 = n * sum_tri(B1D * tri_bern(n - 1, i, j), n - 1)
DDIR = d * differentiate(PATCH, u) + e * differentiate(PATCH, v) + f * differentiate(PATCH, w)
EQ514 = SumIdentity(DDIR, RHS514, DHOM, nonzero=HOM, param_domain=NPOS)
EQ519_STEP = TermIdentity(
    fa(n) / fa(n - r) * (n - r), fa(n) / fa(n - r - 1), LinearDomain((n, r), [r, n - r - 1])
)

i_, j_ = sp.symbols("i j", integer=True)


def S4(term: sp.Expr, m1: Any, m2: Any) -> sp.Sum:
    """sum_{|(i, j, .)| = m1} sum_{|(l1, l2, .)| = m2} term."""
    return sp.Sum(sp.Sum(sp.Sum(sp.Sum(term, (l2, 0, m2 - l1)), (l1, 0, m2)), (j, 0, m1 - i)), (i, 0, m1))


L19D = S4(b[i + l1, j + l2, n - i - j - l1 - l2] * tri_bern(r, l1, l2, DIR[:2] + (f,))
          * tri_bern(n - r, i, j),
          n - r, r)
R20D = S4(b[i + l1, j + l2, n - i - j - l1 - l2] * tri_bern(n - r, l1, l2)
          * tri_bern(r, i, j, DIR[:2] + (f,)),
          r, n - r)
#: finite Fubini by the sum algebra (inner sums over b_{i+l}: compared whole after renaming i <-> l)
SWAP = SumIdentity(L19D, R20D, (d, e, f, u, v, w), params=(n, r),
                   param_domain=LinearDomain((n, r), [r, n - r]))
EDGE = SumIdentity(
    sum_tri(b[i, j, n - i - j] * tri_bern(n, i, j), n),
    sp.Sum(b[0, j, n - j] * tri_bern(n, 0, j), (j, 0, n)),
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
        (Dop(sbez(net, U3)),
         sp.expand(deg * (DIR[0] * lev[UNIT[0]] + DIR[1] * lev[UNIT[1]] + DIR[2] * lev[UNIT[2]])))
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
                for x, y, z in zip(lev[UNIT[0]], lev[UNIT[1]], lev[UNIT[2]], strict=True)
            ),
        )
    ]


def _b_tangent(deg: int) -> list:
    if deg == 0:
        return []
    net = snet(deg)
    lev = slevels(net, [U1] * (deg - 1))[deg - 1]
    P1, P2, P3 = lev[UNIT[0]], lev[UNIT[1]], lev[UNIT[2]]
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
    P1, P2, P3 = (tuple(mp(c) for c in lev[ee]) for ee in UNIT)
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
    for ee in UNIT:
        lev = slevels(net, [ee] * (deg - 1))[deg - 1]
        for em in UNIT:
            key = tuple((deg - 1) * ee[c] + em[c] for c in range(3))
            out.append((lev[em], net[key]))
    return out


def _n_corner(rng: random.Random) -> list:
    deg = rng.randint(1, 6)
    net = nnet(rng, deg)
    lev = tr.tri_casteljau(net, UNIT[1], all_levels=True)[deg - 1]
    return [
        (lev[UNIT[0]], tuple(mp(c) for c in net[(1, deg - 1, 0)])),
        (lev[UNIT[1]], tuple(mp(c) for c in net[(0, deg, 0)])),
        (lev[UNIT[2]], tuple(mp(c) for c in net[(0, deg - 1, 1)])),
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
    *,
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
    expect: Verdict,
    **kw: Any,
) -> Claim:
    """A claim of §5.5 proved for all n by ``proof`` and checked per degree by ``build``."""
    return claim(label=label, title=title, section=S55, printed=printed, where=where, statement=statement,
                 strategy=Argued(proof, PerDegree(build, where, check_all(num), lo=lo, hi=hi)),
                 symbols=kw.pop("symbols", dict(NAT)), expect=expect, uses=uses, **kw)


CLAIMS: list[Claim] = [
    claim(label="eq5.13",
          title="(5.13): D_d x = d x_u + e x_v + f x_w is the tangent of the image of the line "
                "u + t d at t = 0 (the geometric interpretation)", section=S55, printed="(5.13)",
          where="directional derivative", kind=Kind.DEFINITION,
          statement=eq(DB, sym(r"d\mathbf{x}_u+e\mathbf{x}_v+f\mathbf{x}_w")), symbols=dict(NAT),
          strategy=PerDegree(
                       lambda deg: [
                           (
                               Dop(sbez(snet(deg), U3)),
                               sp.expand(
                                   sp.diff(
                                       sbez(snet(deg), tuple(a + t * c for a, c in zip(U3, DIR,
                                                                                       strict=True))), t
                                   ).subs(t, 0)
                               ),
                           )
                       ],
                       "d/dt b(u + t d) at t = 0 against (5.13)",
                       check_all(_n_514),
                   ), expect=Verdict.PROVED_FIXED,
          note="A definition; checked that for the patch it is the derivative along the line through "
               "u parallel to d (chain rule), as the text interprets it."),
    claim(label="tri/partial/line1",
          title="Partial derivative, line 1 -> 2: d/du sum n!/(i!j!k!) u^i v^j w^k b_i = "
                "n sum (n-1)!/((i-1)! j! k!) u^{i-1} v^j w^k b_i", section=S55,
          printed="derivation of (5.14)", where="lines 1-2", statement=eq(sp.Derivative(PATCH, u), LINE2),
          symbols=dict(NAT),
          strategy=Argued(PD_L1, PerDegree(_pick([0]), "line 1-2", check_all(_n_partial(0)), lo=1)),
          expect=Verdict.PROVED_GENERAL,
          note="The sum is finite: differentiated summand by summand (casteljau.symbolic.sums."
               "differentiate); d/du of u^i is i u^(i-1); the (i-1)! of the text is read with the zero "
               "convention (the encoded binom(n-1, i-1) binom(n-i, j))."),
    claim(label="tri/partial/line2", title="Partial derivative, line 2 -> 3: the index shift i - 1 -> i",
          section=S55, printed="derivation of (5.14)", where="lines 2-3", statement=eq(LINE2, LINE3),
          symbols={n: Natural(1)},
          strategy=Argued(PD_L2, PerDegree(_pick([1]), "lines 2-3", check_all(_n_partial(0)), lo=1)),
          expect=Verdict.PROVED_GENERAL, note="Re-indexing i -> i + 1 (the term i = 0 vanishes)."),
    claim(label="tri/partial/line3",
          title="Partial derivative, line 3 -> 4: = n sum_{|i|=n-1} b_{i+e1} B_i^{n-1}(u)", section=S55,
          printed="derivation of (5.14)", where="lines 3-4", statement=eq(LINE3, LINE4),
          symbols={n: Natural(1)},
          strategy=Argued(PD_L3, PerDegree(_pick([2]), "lines 3-4", check_all(_n_partial(0)), lo=1)),
          expect=Verdict.PROVED_GENERAL, uses=(f"{KEY}:eq5.8",),
          note="(5.8) for degree n - 1. The extraction prints the last line with b_{i+e_i} (a bold "
               "multi-index i as the subscript of e); read as e_1, as the derivation requires."),
    claim(label="tri/partial/v", title="'Similarly' for v: d/dv b^n = n sum_{|i|=n-1} b_{i+e2} B_i^{n-1}(u)",
          section=S55, printed="derivation of (5.14)", where="Podobno dobimo še parcialna odvoda glede na v",
          statement=eq(sp.Derivative(PATCH, v), n * sum_tri(b[i, j + 1, k1] * tri_bern(n - 1, i, j), n - 1)),
          symbols={n: Natural(1)},
          strategy=Argued(PD_V, PerDegree(_pick([3]), "d/dv", check_all(_n_partial(1)), lo=1)),
          expect=Verdict.PROVED_GENERAL,
          note="As for u (summand-by-summand derivative, then the index shift)."),
    claim(label="tri/partial/w", title="'Similarly' for w: d/dw b^n = n sum_{|i|=n-1} b_{i+e3} B_i^{n-1}(u)",
          section=S55, printed="derivation of (5.14)", where="Podobno ... glede na w",
          statement=eq(sp.Derivative(PATCH, w), n * sum_tri(b[i, j, k1 + 1] * tri_bern(n - 1, i, j), n - 1)),
          symbols={n: Natural(1)},
          strategy=Argued(PD_W, PerDegree(_pick([4]), "d/dw", check_all(_n_partial(2)), lo=1)),
          expect=Verdict.PROVED_GENERAL,
          note="As for u (summand-by-summand derivative, then the index shift)."),
    dclaim(label="eq5.14",
           title="(5.14): D_d b^n = n sum_{|i|=n-1} [d b_{i+e1} + e b_{i+e2} + f b_{i+e3}] B_i^{n-1}",
           printed="(5.14)", where="directional derivative of the patch", statement=eq(DB, RHS514),
           proof=EQ514, build=_b_514, num=_n_514, lo=1, symbols={n: Natural(1)},
           uses=(f"{KEY}:eq5.13", f"{KEY}:tri/partial/line3", f"{KEY}:tri/partial/v", f"{KEY}:tri/partial/w"),
           expect=Verdict.PROVED_GENERAL),
    dclaim(label="eq5.15", title="(5.15): D_d b^n = n sum_{|i|=n-1} b_i^1(d) B_i^{n-1}(u)", printed="(5.15)",
           where="one de Casteljau step with d",
           statement=eq(DB, n * sum_tri(sym(r"\mathbf{b}^1_{\mathbf{i}}(\mathbf{d})") * tri_bern(n - 1, i, j),
                                        n - 1)),
           proof=Deduction(
                     (f"{KEY}:eq5.14",),
                     "By (5.4), b_i^1(d) = d b_{i+e1} + e b_{i+e2} + f b_{i+e3}: the bracket of (5.14).",
                 ), build=_b_514, num=_n_514, lo=1, symbols={n: Natural(1)}, uses=(f"{KEY}:eq5.14",),
           expect=Verdict.PROVED_GENERAL),
    dclaim(label="eq5.16", title="(5.16): D_d b^n(u) = n b[d, u^<n-1>]", printed="(5.16)",
           where="in blossom form",
           statement=eq(DB, n * sym(r"\mathbf{b}[\mathbf{d},\mathbf{u}^{\langle n-1\rangle}]")),
           proof=Deduction(
                     (f"{KEY}:eq5.15", f"{KEY}:eq5.11"),
                     "b[d, u^<n-1>] is (5.4) with d at step 1 and u at steps 2..n, i.e. de Casteljau at u "
                     "of the "
                     "degree n-1 net {b_i^1(d)}; by (5.11) (Izrek 18, for independent points, hence for "
                     "any) it "
                     "is sum b_i^1(d) B_i^{n-1}(u), so (5.15) is (5.16).",
                 ), build=_b_516, num=_n_516, lo=1, hi=5, symbols={n: Natural(1)},
           uses=(f"{KEY}:eq5.15", f"{KEY}:eq5.11"), expect=Verdict.PROVED_GENERAL),
    dclaim(label="eq5.17", title="(5.17): D_d^r b^n(u) = n!/(n-r)! b[d^<r>, u^<n-r>]", printed="(5.17)",
           where="r-th derivative",
           statement=eq(
                         sym(r"D^r_{\mathbf{d}}\mathbf{b}^n(\mathbf{u})"),
                         fa(n)
                         / fa(n - r)
                         * sym(r"\mathbf{b}[\mathbf{d}^{\langle r\rangle},\mathbf{u}^{\langle n-r\rangle}]"),
                     ),
           proof=Deduction(
                     (f"{KEY}:eq5.19", f"{KEY}:eq5.11"),
                     "(5.19), and b[d^<r>, u^<n-r>] = de Casteljau at u of the net {b_j^r(d)} = "
                     "sum b_j^r(d) B_j^{n-r}(u) by (5.11) for that net.",
                 ), build=_b_517, num=_n_517, hi=5, uses=(f"{KEY}:eq5.19", f"{KEY}:eq5.11"),
           expect=Verdict.PROVED_GENERAL),
    dclaim(label="eq5.18", title="(5.18): D^{r,s}_{d1,d2} b^n(u) = n!/(n-r-s)! b[d1^<r>, d2^<s>, u^<n-r-s>]",
           printed="(5.18)", where="mixed directional derivatives",
           statement=eq(
                         sym(r"D^{r,s}_{\mathbf{d}_1,\mathbf{d}_2}\mathbf{b}^n(\mathbf{u})"),
                         fa(n)
                         / fa(n - r - s_)
                         * sym(
                             r"\mathbf{b}[\mathbf{d}_1^{\langle r\rangle},\mathbf{d}_2^{\langle s\rangle},"
                             r"\mathbf{u}^{\langle n-r-s\rangle}]"
                         ),
                     ),
           proof=Deduction(
                     (f"{KEY}:eq5.19", f"{KEY}:eq5.17", f"{KEY}:eq5.11"),
                     "D_{d1}, D_{d2} are constant-coefficient operators and commute; D^r_{d1} b = n!/(n-r)! "
                     "sum b_j^r(d1) B_j^{n-r}(u) (5.19); (5.19) with d2 for the degree n-r net {b_j^r(d1)} "
                     "and "
                     "then (5.11) for the net after s steps with d2 give the blossom with arguments d1^<r>, "
                     "d2^<s>, u^<n-r-s> (in this order of de Casteljau steps).",
                 ), build=_b_518, num=_n_518, hi=4, uses=(f"{KEY}:eq5.19", f"{KEY}:eq5.17"),
           expect=Verdict.PROVED_GENERAL),
    claim(label="eq5.19/step", title="Induction step of (5.19): (n-r) n!/(n-r)! = n!/(n-r-1)!", section=S55,
          printed="(5.19)", where="factor of one more derivative",
          statement=eq(fa(n) / fa(n - r) * (n - r), fa(n) / fa(n - r - 1)),
          symbols={n: Natural(1), r: IndexRange(0, n - 1)}, strategy=EQ519_STEP,
          numeric=lambda S: (
                      mpmath.mpf(factorial(S.n)) / factorial(S.n - S.r) * (S.n - S.r),
                      mpmath.mpf(factorial(S.n)) / factorial(S.n - S.r - 1),
                  ), expect=Verdict.PROVED_GENERAL),
    dclaim(label="eq5.19", title="(5.19): D_d^r b^n(u) = n!/(n-r)! sum_{|j|=n-r} b_j^r(d) B_j^{n-r}(u)",
           printed="(5.19)", where="r-th derivative in Bernstein form",
           statement=eq(
                         sym(r"D^r_{\mathbf{d}}\mathbf{b}^n(\mathbf{u})"),
                         fa(n) / fa(n - r)
                         * sum_tri(sym(r"\mathbf{b}^r_{\mathbf{j}}(\mathbf{d})") * tri_bern(n - r, i, j),
                                   n - r),
                     ),
           proof=Deduction(
                     (f"{KEY}:eq5.15", f"{KEY}:eq5.11", f"{KEY}:eq5.19/step"),
                     "Induction on r. r = 0 is (5.11). Step: D_d of sum_{|j|=n-r} b_j^r(d) B_j^{n-r}(u) is "
                     "(5.15) "
                     "for the degree n-r net {b_j^r(d)} (proved for independent points, hence for these), "
                     "whose "
                     "one-step points at d are b_j^{r+1}(d) by (5.4); the factor is (n-r) n!/(n-r)! = "
                     "n!/(n-r-1)! (eq5.19/step).",
                 ), build=_b_519, num=_n_519, hi=5,
           uses=(f"{KEY}:eq5.15", f"{KEY}:eq5.11", f"{KEY}:eq5.19/step"), expect=Verdict.PROVED_GENERAL),
    claim(label="eq5.20/swap",
          title="(5.19) and (5.20) with (5.10) inserted are the same double sum "
                "sum_{|a|=n-r} sum_{|l|=r} b_{a+l} B_l^r(d) B_a^{n-r}(u) in the other order", section=S55,
          printed="(5.20)", where="Z izvajanjem de Casteljauovega algoritma v drugem vrstnem redu",
          statement=eq(L19D, R20D), symbols={},
          strategy=Argued(SWAP, PerDegree(_b_swap, "both orders expanded", check_all(_n_520))), numeric=None,
          expect=Verdict.PROVED_GENERAL, uses=(f"{KEY}:thm18",),
          note="The exchange of the order of summation (finite Fubini) by the sum algebra: the inner "
               "sums over b_{i+l} compared whole, the two summation multi-indices renamed into each other."),
    dclaim(label="eq5.20", title="(5.20): D_d^r b^n(u) = n!/(n-r)! sum_{|j|=r} b_j^{n-r}(u) B_j^r(d)",
           printed="(5.20)", where="the other order",
           statement=eq(
                         sym(r"D^r_{\mathbf{d}}\mathbf{b}^n(\mathbf{u})"),
                         fa(n)
                         / fa(n - r)
                         * sum_tri(sym(r"\mathbf{b}^{n-r}_{\mathbf{j}}(\mathbf{u})")
                                   * tri_bern(r, i, j, DIR[:2] + (f,)), r),
                     ),
           proof=Deduction(
                     (f"{KEY}:eq5.19", f"{KEY}:thm18", f"{KEY}:eq5.20/swap"),
                     "Insert (5.10) for b_j^r(d) in (5.19) and for b_j^{n-r}(u) in (5.20) (Izrek 18 holds "
                     "for "
                     "any triple in homogeneous form); the two double sums agree by eq5.20/swap.",
                 ), build=_b_520, num=_n_520, hi=5,
           uses=(f"{KEY}:eq5.19", f"{KEY}:thm18", f"{KEY}:eq5.20/swap"), expect=Verdict.PROVED_GENERAL),
    dclaim(label="eq5.20/r1",
           title="r = 1 in (5.20): D_d b^n = n (d b^{n-1}_{e1}(u) + e b^{n-1}_{e2}(u) + f b^{n-1}_{e3}(u))",
           printed="after (5.20)", where="V enačbo (5.20) postavimo r = 1",
           statement=eq(
                         DB,
                         n
                         * sym(
                             r"(d\mathbf{b}^{n-1}_{\mathbf{e}_1}+e\mathbf{b}^{n-1}_{\mathbf{e}_2}+f\mathbf{b}^{n-1}_"
                             r"{\mathbf{e}_3})"
                         ),
                     ),
           proof=Deduction(
                     (f"{KEY}:eq5.20",),
                     "(5.20) at r = 1 with B^1_{e1}(d) = d, B^1_{e2}(d) = e, B^1_{e3}(d) = f.",
                 ), build=_b_520r1, num=_n_520r1, lo=1, symbols={n: Natural(1)}, uses=(f"{KEY}:eq5.20",),
           expect=Verdict.PROVED_GENERAL),
    claim(label="tri/tangent-plane",
          title="The points b^{n-1}_{e1}(u), b^{n-1}_{e2}(u), b^{n-1}_{e3}(u) span the tangent "
                "plane at b^n(u): b^n(u) is their combination with u, v, w and every D_d b^n is parallel to "
                "their plane", section=S55, printed="after (5.20)", where="tangentno ravnino",
          statement=sym(
                        r"\mathbf{b}^n(\mathbf{u}),\ D_{\mathbf{d}}\mathbf{b}^n\in"
                        r"\text{plane of }\mathbf{b}^{n-1}_{\mathbf{e}_m}"
                    ), symbols=dict(NAT),
          strategy=PerDegree(
                       _b_tangent,
                       "b = u P1 + v P2 + w P3, D_d b = n (d (P1 - P3) + e (P2 - P3)) for d+e+f = 0",
                       check_all(_n_tangent),
                       lo=1,
                   ), expect=Verdict.PROVED_FIXED, uses=(f"{KEY}:eq5.20/r1",),
          note="The extraction lists b^{n-1}_{e3}(u) twice; the three points are those of e1, e2, e3."),
    claim(label="tri/tangent-plane/corner",
          title="At the corner b_{0,n,0} the tangent plane is spanned by b_{0,n,0}, "
                "b_{0,n-1,1}, b_{1,n-1,0} (analogously at b_{n,0,0}, b_{0,0,n})", section=S55,
          printed="after (5.20)", where="V posebnem primeru - robni kontrolni točki",
          statement=sym(
                        r"\mathbf{b}^{n-1}_{\mathbf{e}_m}(\mathbf{e}_2)\in\{\mathbf{b}_{1,n-1,0},\mathbf{b}_{0,n,0},\mathbf{b}_{0,n-1,1}\}"
                    ), symbols=dict(NAT),
          strategy=PerDegree(_b_corner, "the points of level n-1 at each corner", check_all(_n_corner), lo=1),
          expect=Verdict.PROVED_FIXED, uses=(f"{KEY}:tri/tangent-plane", f"{KEY}:thm16")),
    claim(label="eq5.21/edge", title="At u = 0 only the terms with i = 0 of a Bernstein sum remain",
          section=S55, printed="(5.21)", where="B_{i0}^{n-r}(u) at u = 0",
          statement=eq(
                        sum_tri(b[i, j, n - i - j] * tri_bern(n, i, j), n).subs(u, 0),
                        sp.Sum(b[0, j, n - j] * tri_bern(n, 0, j), (j, 0, n)),
                    ), symbols={n: Natural(0)}, strategy=EDGE,
          numeric=lambda S: (mpmath.mpf(1), mpmath.mpf(1)), expect=Verdict.PROVED_GENERAL,
          note="Zero base 0^i split off (i = 0 / i >= 1); the points stand for any net, here the "
               "net b^r(d) of (5.21). Numerically covered by eq5.21."),
    dclaim(label="eq5.21",
           title="(5.21): D_d^r b^n(u)|_{u=0} = n!/(n-r)! sum_{|i0|=n-r} b_{i0}^r(d) B_{i0}^{n-r}(u)|_{u=0}, "
                 "i0 = (0, j, k)", printed="(5.21)", where="derivatives at the edge u = 0",
           statement=eq(
                         sym(r"D^r_{\mathbf{d}}\mathbf{b}^n|_{u=0}"),
                         fa(n)
                         / fa(n - r)
                         * sp.Sum(sym(r"\mathbf{b}^r_{0,j,n-r-j}(\mathbf{d})") * tri_bern(n - r, 0, j),
                                  (j, 0, n - r)).subs(
                             u, 0
                         ),
                     ),
           proof=Deduction(
                     (f"{KEY}:eq5.19", f"{KEY}:eq5.21/edge"),
                     "(5.19) at u = 0 and eq5.21/edge for the net {b_j^r(d)}.",
                 ), build=_b_521, num=_n_521, hi=5, uses=(f"{KEY}:eq5.19", f"{KEY}:eq5.21/edge"),
           expect=Verdict.PROVED_GENERAL),
    claim(label="eq5.21/rows",
          title="The derivatives of order <= r at the edge u = 0 depend only on the r+1 rows "
                "b_{i,j,k}, i <= r, nearest the edge", section=S55, printed="after (5.21)",
          where="odvisen le od r+1 vrstic",
          statement=sym(r"\partial D^r_{\mathbf{d}}\mathbf{b}^n|_{u=0}/\partial\mathbf{b}_{ijk}=0,\ i>r"),
          symbols=dict(NAT),
          strategy=PerDegree(
                       _b_rows, "coefficient of every b_ijk with i > r in D_d^r b^n at u = 0 is 0",
                             check_all(_n_rows)
                   ), expect=Verdict.PROVED_FIXED, uses=(f"{KEY}:eq5.21",),
          note="Numeric: changing the rows i > r leaves the derivatives of order <= r at the edge "
               "unchanged."),
]
