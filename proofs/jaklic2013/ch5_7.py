"""jaklic2013 §5.7: differentiability (C^s)."""

from __future__ import annotations

import random
from typing import Any

import mpmath
import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import Claim, Kind, Verdict, awaiting_kernel
from casteljau.model.outcome import NumericOutcome
from casteljau.numeric import triangular as tr
from casteljau.strategies.core import PolyIdentity
from casteljau.strategies.numcheck import tolerance
from casteljau.strategies.per_degree import PerDegree
from casteljau.strategies.triangular import (
    RowSpaces,
    Witness,
    keys,
    sbez,
    sblossom,
    slevels,
    snet,
)

from .ch5_5 import Dop, Dpow
from .ch5_6 import NU, _n_522c
from .ch5_common import (
    DIR,
    NAT,
    S57,
    U3,
    UNIT,
    bool_check,
    check_all,
    eq,
    fr,
    mp,
    nbary,
    ndiff_dir,
    nnet,
    srng,
    sym,
)
from .common import KEY, claim, t, u, v, w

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
    uu = tuple(up[0] * V[q] + up[1] * UNIT[1][q] + up[2] * UNIT[2][q] for q in range(3))
    dd = tuple(dp[0] * V[q] + dp[1] * UNIT[1][q] + dp[2] * UNIT[2][q] for q in range(3))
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
            sblossom({k: p[m] for k, p in net.items()},
                     [V] * key[0] + [UNIT[1]] * key[1] + [UNIT[2]] * key[2])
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


CLAIMS: list[Claim] = [
    claim(label="eq5.23/only-if",
          title="(5.23) is necessary: a C^s join forces b̂_(r,j,k) = b^r_{0,j,k}(v), r <= s", section=S57,
          printed="(5.23)", where="potreben pogoj", kind=Kind.EQUIVALENCE,
          statement=sym(r"C^s\Rightarrow\hat{\mathbf{b}}_{(r,j,k)}=\mathbf{b}^r_{0,j,k}(\mathbf{v}),\ r\le "
                        r"s"),
          symbols=dict(NAT),
          strategy=RowSpaces(
                       _edge_forms,
                       _rows_forms,
                       lambda nn, ss: list(_delta(nn).values()),
                       _cases,
                       "only-if",
                       "delta = b̂ - c (c the extension (5.22), c_{r,j,k} = b^r_{0,j,k}(v)): the derivatives "
                       "of order <= s of sum delta_i B_i across the edge vanish => delta_i = 0 for i <= s",
                       bool_check(_n_onlyif, 20),
                   ), expect=Verdict.PROVED_FIXED,
          uses=(f"{KEY}:eq5.22", f"{KEY}:eq5.22/casteljau", f"{KEY}:eq5.21/rows"),
          note="Both patches over the second triangle: the first by its extension (5.22); the join is "
               "C^s iff the difference polynomial has vanishing derivatives up to order s on the edge. "
               "Exact ranks for n <= 6, s <= n, one transversal direction (1, -1, 0)."),
    claim(label="eq5.23/if",
          title="(5.23) is sufficient: b̂_(r,j,k) = b^r_{0,j,k}(v) for r <= s gives a C^s join", section=S57,
          printed="(5.23)", where="zadosten pogoj", kind=Kind.EQUIVALENCE,
          statement=sym(r"\hat{\mathbf{b}}_{(r,j,k)}=\mathbf{b}^r_{0,j,k}(\mathbf{v}),\ r\le s\Rightarrow "
                        r"C^s"),
          symbols=dict(NAT),
          strategy=PerDegree(
                       _b_if,
                       "delta_i = 0 for i <= s: every derivative of order <= s in every direction vanishes "
                       "on the edge",
                       check_all(_n_if),
                   ), expect=Verdict.PROVED_FIXED, uses=(f"{KEY}:eq5.22", f"{KEY}:eq5.22/casteljau"),
          note="Exact for n <= 6, every s <= n, symbolic direction (d, e, -d-e) and edge parameter."),
    claim(label="eq5.23/C0", title="s = 0: the patches share the boundary polygon, b̂_(0,j,k) = b_{0,j,k}",
          section=S57, printed="after (5.23)", where="pogoj zveznosti",
          statement=eq(sym(r"\hat{\mathbf{b}}_{(0,j,k)}"), sym(r"\mathbf{b}_{0,j,k}")), symbols=dict(NAT),
          strategy=PerDegree(_b_c0, "b^0_{0,j,k}(v) = b_{0,j,k}", check_all(lambda rng: _n_522c(rng)[:1])),
          expect=Verdict.PROVED_FIXED),
    claim(label="eq5.23/C1", title="s = 1: b̂_(1,j,k) = v1 b_{1,j,k} + v2 b_{0,j+1,k} + v3 b_{0,j,k+1}",
          section=S57, printed="after (5.23)", where="primer s = 1",
          statement=eq(
                        sym(r"\hat{\mathbf{b}}_{(1,j,k)}"),
                        sym(r"v_1\mathbf{b}_{1,j,k}+v_2\mathbf{b}_{0,j+1,k}+v_3\mathbf{b}_{0,j,k+1}"),
                    ), symbols=dict(NAT),
          strategy=PerDegree(_b_c1, "b^1_{0,j,k}(v) by (5.4)", check_all(_n_522c)),
          expect=Verdict.PROVED_FIXED, uses=(f"{KEY}:eq5.23/if",)),
    claim(label="tri/C1/coplanar",
          title="Under the C^1 condition each pair of sub-triangles of the nets along the common edge is "
                "coplanar",
          section=S57, printed="after (5.23)", where="koplanaren",
          statement=eq(
                        sym(
                            r"\det[\hat{\mathbf{b}}-\mathbf{b}_{0,j+1,k},\mathbf{b}_{1,j,k}-\mathbf{b}_{0,j+1,k},"
                            r"\mathbf{b}_{0,j,k+1}-\mathbf{b}_{0,j+1,k}]"
                        ),
                        0,
                    ), symbols={}, strategy=PolyIdentity(COPLANAR, sp.S.Zero, (*Q1, *Q2, *Q3, NU[0], NU[1])),
          numeric=_coplanar_num, expect=Verdict.PROVED_GENERAL, uses=(f"{KEY}:eq5.23/C1",),
          note="The same combination v for all j + k = n - 1 (and v the coordinates of â) is the "
               "'affine image of the pair of domain triangles' of the text."),
    claim(label="tri/C1/coplanar-insufficient",
          title="Coplanarity of the sub-triangle pairs alone is not sufficient for C^1", section=S57,
          printed="after (5.23)", where="Samo koplanarnost ... ni zadosti", kind=Kind.CLASSIFICATION,
          statement=sym(r"\exists\ \text{coplanar pairs, not}\ C^1"), symbols={},
          strategy=Witness(
                       _insufficient,
                       "n = 2, v = (-1, 1, 1): the pair at (1,1,0) coplanar with the "
                       "combination (-1, 2, 0) instead of v",
                       _insufficient_num,
                   ), expect=Verdict.PROVED_FIXED, uses=(f"{KEY}:eq5.23/only-if",),
          note="A concrete configuration, exact: both coplanarity determinants are 0 and the "
               "cross-boundary derivative difference on the edge is a nonzero polynomial."),
]


# claims whose argument the kernel cannot check yet: the verdict the kernel gives (an
# earlier prover's proof stays in the record as untrusted evidence)
CLAIMS = awaiting_kernel(CLAIMS, {
    "tri/C1/coplanar-insufficient": (Verdict.NUMERIC_ONLY,
        "one concrete configuration decided outside the kernel."),
})
