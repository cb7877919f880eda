"""jaklic2013 §4.1.8: subdivision."""

from __future__ import annotations

from collections.abc import Callable

import mpmath
import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import (
    Claim,
    Verdict,
)
from casteljau.numeric import tensor as nt
from casteljau.strategies.tensor import PairCheck, Poly, delta_u

from .ch4_1_3 import IPTS
from .ch4_common import _id, _ring, _rnet, _sum2, uh
from .common import claim, j, k, m

# =============================================================================================
# 4.1.8 Subdivision
# =============================================================================================
SEC8 = "4.1.8"


def _subdiv_u_nets(P: Poly, net: list, cc) -> tuple[list, list]:
    a, nn = len(net) - 1, len(net[0]) - 1
    left = [[None] * (nn + 1) for _ in range(a + 1)]
    right = [[None] * (nn + 1) for _ in range(a + 1)]
    for q in range(nn + 1):
        levels = P.casteljau([row[q] for row in net], cc)
        for p in range(a + 1):
            left[p][q] = levels[p][0]
            right[p][q] = levels[a - p][p]
    return left, right


def _transpose(g: list) -> list:
    return [[g[p][q] for p in range(len(g))] for q in range(len(g[0]))]


def _subdiv_check(which: str) -> Callable:
    def check(a: int, cc_: int) -> tuple[bool, dict | None]:
        P, net = _ring(a, cc_, cont=("u", "v", "s", "t", "c", "d"))
        x, y, s_, t_, c_, d_ = (P.var(q) for q in ("u", "v", "s", "t", "c", "d"))
        X = P.surface(net, x, y)
        if which == "u":
            left, right = _subdiv_u_nets(P, net, c_)
            ok = (P.surface(left, s_, y) == P.subs(X, {"u": c_ * s_})
                  and P.surface(right, s_, y) == P.subs(X, {"u": c_ + s_ * (1 - c_)}))
        elif which == "v":
            lo, hi = _subdiv_u_nets(P, _transpose(net), d_)
            lo, hi = _transpose(lo), _transpose(hi)
            ok = (P.surface(lo, x, t_) == P.subs(X, {"v": d_ * t_})
                  and P.surface(hi, x, t_) == P.subs(X, {"v": d_ + t_ * (1 - d_)}))
        else:
            ok = True
            for half, umap in zip(_subdiv_u_nets(P, net, c_), (c_ * s_, c_ + s_ * (1 - c_)),
                                  strict=True):
                for quarter, vmap in zip(_subdiv_u_nets(P, _transpose(half), d_),
                                         (d_ * t_, d_ + t_ * (1 - d_)), strict=True):
                    ok = ok and P.surface(_transpose(quarter), s_, t_) == P.subs(
                        X, {"u": umap, "v": vmap})
        return ok, None if ok else {"m": a, "n": cc_}

    return check


def _subdiv_smooth_check(a: int, cc: int) -> tuple[bool, dict | None]:
    P, net = _ring(a, cc, cont=("c",))
    c_ = P.var("c")
    left, right = _subdiv_u_nets(P, net, c_)
    for kk in range(a + 1):
        for q in range(cc + 1):
            if (1 - c_) ** kk * delta_u(left, kk, a - kk, q) != c_**kk * delta_u(right, kk, 0, q):
                return False, {"m": a, "n": cc, "k": kk, "j": q}
    return True, None


def _num_subdiv_smooth(S):
    net = _rnet(S, S.m, S.n)
    cu = S.u
    left, right = nt.tensor_subdivide_u(net, cu)
    lhs, rhs = (), ()
    for kk in range(S.m + 1):
        for q in range(S.n + 1):
            lhs += tuple((1 - cu) ** kk * x for x in nt.tensor_difference(left, kk, 0, S.m - kk, q))
            rhs += tuple(cu**kk * x for x in nt.tensor_difference(right, kk, 0, 0, q))
    return lhs, rhs


def _num_subdiv(S, which: str):
    net = _rnet(S, S.m, S.n)
    cu, cv = S.u, S.v
    s0, t0 = mpmath.mpf(1) / 3, mpmath.mpf(5) / 7
    if which == "u":
        left, right = nt.tensor_subdivide_u(net, cu)
        return (nm.rel_diff and _sum2(left, s0, t0) + _sum2(right, s0, t0),
                _sum2(net, cu * s0, t0) + _sum2(net, cu + s0 * (1 - cu), t0))
    if which == "v":
        lo, hi = nt.tensor_subdivide_v(net, cv)
        return (_sum2(lo, s0, t0) + _sum2(hi, s0, t0),
                _sum2(net, s0, cv * t0) + _sum2(net, s0, cv + t0 * (1 - cv)))
    out_l, out_r = (), ()
    for half, um in zip(nt.tensor_subdivide_u(net, cu), (cu * s0, cu + s0 * (1 - cu)), strict=True):
        for quarter, vm in zip(nt.tensor_subdivide_v(half, cv), (cv * t0, cv + t0 * (1 - cv)),
                               strict=True):
            out_l += _sum2(quarter, s0, t0)
            out_r += _sum2(net, um, vm)
    return out_l, out_r


SUB_NOTE = ("PROVED_FIXED for m, n <= 5 with the split parameter a symbol: the nets from the "
            "curve subdivision of every polygon (3.26) give b(c s, v) and b(c + s(1-c), v) "
            "exactly.")
CLAIMS: list[Claim] = [
    claim(label="tensor/subdivision/u",
          title="subdivision along u = u^: subdividing every polygon b_{0,j}..b_{m,j} "
                "at u^ gives the nets of the two subpatches", section=SEC8, printed="4.1.8",
          where="vse vrstice kontrolne mreze vzamemo za kontrolne poligone ... razdelimo pri u = u^",
          statement=sp.Symbol(r"\mathbf{b}_L(s,v)=\mathbf{b}(\hat u s,v),\ \mathbf{b}_R(s,v)="
                              r"\mathbf{b}(\hat u+s(1-\hat u),v)"), symbols=IPTS,
          strategy=PairCheck(_subdiv_check("u"), "no general proof attempted", cap=5),
          numeric=lambda S: _num_subdiv(S, "u"), expect=Verdict.PROVED_FIXED,
          note=SUB_NOTE + " The text also says the rows are 'n-th degree' C^n curves; in the "
               "(m, n) notation the rows in u have degree m (and the two halves of one "
               "polynomial meet C^k for every k)."),
    claim(label="tensor/subdivision/v", title="subdivision along v = v^ 'poteka podobno'", section=SEC8,
          printed="4.1.8", where="Delitev vzdolz izoparametricne krivulje v = v^ poteka podobno",
          statement=sp.Symbol(r"\mathbf{b}_L(u,t)=\mathbf{b}(u,\hat v t),\ \mathbf{b}_R(u,t)="
                              r"\mathbf{b}(u,\hat v+t(1-\hat v))"), symbols=IPTS,
          strategy=PairCheck(_subdiv_check("v"), "no general proof attempted", cap=5),
          numeric=lambda S: _num_subdiv(S, "v"), expect=Verdict.PROVED_FIXED, note=SUB_NOTE),
    claim(label="tensor/subdivision/four",
          title="subdividing along u = u^ and then v = v^ gives the four subpatches", section=SEC8,
          printed="4.1.8", where="ploskev razdelimo v stiri podploskve",
          statement=sp.Symbol(r"\mathbf{b}_{ab}(s,t)=\mathbf{b}(u_a(s),v_b(t))"), symbols=IPTS,
          strategy=PairCheck(_subdiv_check("four"), "no general proof attempted", cap=4),
          numeric=lambda S: _num_subdiv(S, "four"), expect=Verdict.PROVED_FIXED,
          note="PROVED_FIXED for m, n <= 4."),
    claim(label="tensor/subdivision/smooth",
          title="the two subpatches of a subdivision at u = u^ meet with every "
                "order k <= m: their rows satisfy the C^k conditions (3.61) with Δu_{I-1} = u^, "
                "Δu_I = 1 - u^", section=SEC8, printed="4.1.8",
          where="sta C^n na skupnem robu, torej morajo vse vrstice ... "
                "razreda C^n",
          statement=sp.Eq((1 - uh) ** k * sp.IndexedBase(r"\Delta^{k,0}\mathbf{b}^L")[m - k, j],
                          uh**k * sp.IndexedBase(r"\Delta^{k,0}\mathbf{b}^R")[0, j]), symbols=IPTS,
          strategy=PairCheck(_subdiv_smooth_check, "no general proof attempted", cap=5),
          numeric=_num_subdiv_smooth, expect=Verdict.PROVED_FIXED,
          uses=(_id("tensor/subdivision/u"), _id("thm15")),
          note="PROVED_FIXED for m, n <= 5 with u^ a symbol: (1 - u^)^k Δ^k b^L_{m-k,j} = "
               "u^^k Δ^k b^R_{0,j} for all k <= m, j (the conditions of Izrek 15 multiplied by "
               "(u^ (1 - u^))^k). The text says 'C^n' and rows of 'degree n': in the (m, n) "
               "notation the rows in u have degree m, so C^m (every k <= m) is what is checked."),
]
