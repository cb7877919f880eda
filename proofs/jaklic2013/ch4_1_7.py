"""jaklic2013 §4.1.7: smoothness (4.16), (4.17), Izrek 15."""

from __future__ import annotations

from collections.abc import Callable
from math import comb, factorial
from typing import Any

import flint
import mpmath
import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import (
    Claim,
    IndexRange,
    Interval,
    Kind,
    Natural,
    Points,
    Positive,
    Verdict,
    awaiting_kernel,
)
from casteljau.numeric import tensor as nt
from casteljau.strategies.bernstein import FixedCheck
from casteljau.strategies.core import SumIdentity
from casteljau.strategies.rational import Argued, Deduction
from casteljau.strategies.tensor import ExactFacts, PairCheck, Poly, delta_u
from casteljau.symbolic.functions import bern

from .ch4_1_6 import D_MNR1, DIFF_NOTE, EQ413_R, MNR, MNR1, F
from .ch4_common import S_MN, _bs, _id, _ring, _rnet, _sum2
from .common import b, claim, i, j, m, n, r, u, v

# =============================================================================================
# 4.1.7 Smoothness (4.16), (4.17), Izrek 15
# =============================================================================================
SEC7 = "4.1.7"
DU0, DU1_ = sp.symbols(r"\Delta{u}_{I-1} \Delta{u}_I", positive=True)
EQ417 = sp.Eq((1 / DU0) ** r * sp.Sum(sp.IndexedBase(r"\Delta^{r,0}\mathbf{b}")[m - r, j]
                                      * bern(j, n, v), (j, 0, n)),
              (1 / DU1_) ** r * sp.Sum(sp.IndexedBase(r"\Delta^{r,0}\mathbf{b}")[m, j]
                                       * bern(j, n, v), (j, 0, n)))


def _patches(a: int, cc: int) -> tuple[Poly, list, Any, Any]:
    """The composite net b_{i,j}, 0 <= i <= 2m, and the two patches in the global u:
    x(u, v) = X(a0 (u - uI) + 1, v) on [u_{I-1}, u_I], y(u, v) = Y(a1 (u - uI), v) on
    [u_I, u_{I+1}], a0 = 1/Δu_{I-1}, a1 = 1/Δu_I (polynomial in a0, a1)."""
    P = Poly(("u", "v", "uI", "a0", "a1"), {"b": (2 * a + 1, cc + 1)})
    net = P.net("b")
    x, y, uI, g0, g1 = (P.var(nm_) for nm_ in ("u", "v", "uI", "a0", "a1"))
    X = P.surface(net[:a + 1], g0 * (x - uI) + 1, y)
    Y = P.surface(net[a:], g1 * (x - uI), y)
    return P, net, X, Y


def _eq417_check(a: int, cc: int) -> tuple[bool, dict | None]:
    """d^r x/du^r (u_I, v) = m!/(m-r)! a0^r sum_j Delta^r b_{m-r,j} B_j^n(v) and d^r y/du^r (u_I, v)
    = m!/(m-r)! a1^r sum_j Delta^r b_{m,j} B_j^n(v); so (4.16) <=> (4.17) (m!/(m-r)! != 0)."""
    P, net, X, Y = _patches(a, cc)
    y, uI, g0, g1 = P.var("v"), P.var("uI"), P.var("a0"), P.var("a1")
    for rr in range(a + 1):
        scale = factorial(a) // factorial(a - rr)
        dx = P.subs(P.diff(X, "u", rr), {"u": uI})
        dy = P.subs(P.diff(Y, "u", rr), {"u": uI})
        ex = scale * g0**rr * P.curve([delta_u(net, rr, a - rr, q) for q in range(cc + 1)], y)
        ey = scale * g1**rr * P.curve([delta_u(net, rr, a, q) for q in range(cc + 1)], y)
        if dx != ex or dy != ey:
            return False, {"m": a, "n": cc, "r": rr}
    return True, None


def _vcoeff(P: Poly, p, e: int) -> Any:
    """The coefficient of v^e of a polynomial (e-fold derivative at v = 0, over e!)."""
    return P.subs(P.diff(p, "v", e), {"v": P.const(0)}) * flint.fmpq(1, factorial(e))


def _thm15(rmax: int | None = None) -> Callable:
    def check(a: int, cc: int) -> tuple[bool, dict | None]:
        """For each order k <= r: the coefficients A_k (of v^e) of d^k x - d^k y at u_I and the
        row conditions B_kj = a0^k Delta^k b_{m-k,j} - a1^k Delta^k b_{m,j} (3.61) satisfy
        A_k = T_k B_k and B_k = T_k^{-1} A_k with T_k = m!/(m-k)! [coefficient of v^e in
        B_j^n] (constant): A_k = 0 <=> B_k = 0 (both directions, each an identity)."""
        P, net, X, Y = _patches(a, cc)
        uI, g0, g1 = P.var("uI"), P.var("a0"), P.var("a1")
        tv = sp.Symbol("tv")
        T = sp.Matrix(cc + 1, cc + 1, lambda e, q: sp.Poly(
            sp.expand(comb(cc, q) * tv**q * (1 - tv) ** (cc - q)), tv).coeff_monomial(tv**e))
        det = T.det()
        if det == 0:
            return False, {"m": a, "n": cc, "note": "Bernstein-to-monomial matrix singular"}
        Ti = T.inv()

        def q_(x: Any) -> flint.fmpq:
            return flint.fmpq(int(sp.Rational(x).p), int(sp.Rational(x).q))

        top = a if rmax is None else min(rmax, a)
        for kk in range(top + 1):
            scale = factorial(a) // factorial(a - kk)
            diff = P.subs(P.diff(X, "u", kk) - P.diff(Y, "u", kk), {"u": uI})
            rows = [g0**kk * delta_u(net, kk, a - kk, q) - g1**kk * delta_u(net, kk, a, q)
                    for q in range(cc + 1)]
            coeffs = [_vcoeff(P, diff, e) for e in range(cc + 1)]
            for e in range(cc + 1):
                comb_ = sum((scale * q_(T[e, q]) * rows[q] for q in range(cc + 1)), P.const(0))
                if coeffs[e] != comb_:
                    return False, {"m": a, "n": cc, "k": kk, "e": e}
            for q in range(cc + 1):  # and back: B_k = T_k^{-1} A_k / (m!/(m-k)!)
                back = sum((q_(Ti[q, e] / scale) * coeffs[e] for e in range(cc + 1)), P.const(0))
                if rows[q] != back:
                    return False, {"m": a, "n": cc, "k": kk, "j": q}
        return True, None

    return check


def _bernstein_independent(deg: int) -> tuple[bool, dict | None]:
    tv = sp.Symbol("tv")
    T = sp.Matrix(deg + 1, deg + 1, lambda e, q: sp.Poly(
        sp.expand(comb(deg, q) * tv**q * (1 - tv) ** (deg - q)), tv).coeff_monomial(tv**e))
    det = T.det()
    return det != 0, None if det != 0 else {"n": deg}


def _num_independent(S):
    """|det [B_j^n(x_k)]| > 0 at x_k = (k+1)/(n+2) (the collocation matrix is nonsingular)."""
    nn = S.n
    M = mpmath.matrix([[_bs(nn, q, mpmath.mpf(kk + 1) / (nn + 2)) for q in range(nn + 1)]
                       for kk in range(nn + 1)])
    return mpmath.mpf(1) if abs(mpmath.det(M)) > mpmath.mpf(10) ** -20 else mpmath.mpf(0), \
        mpmath.mpf(1)


def _num_r1_printed(S):
    """The example of _r1_printed: C^1 (first u-derivatives of the two patches agree at u_I,
    by the module), ratio 1 : 2 of the rows, against the printed Δu_I : Δu_{I+1} = 2 : 3."""
    X = [[(0,), (1,)], [(1,), (2,)]]
    Y = [[(1,), (2,)], [(3,), (4,)]]
    dx = nt.tensor_partial(X, 1, "0.5", 1, 0)[0] / 1
    dy = nt.tensor_partial(Y, 0, "0.5", 1, 0)[0] / 2
    ratio = (nm.to_mpf(X[1][0][0]) - X[0][0][0]) / (nm.to_mpf(Y[1][0][0]) - Y[0][0][0])
    return (dx - dy, ratio), (mpmath.mpf(0), mpmath.mpf(2) / 3)


def _r1_printed() -> tuple[bool, str, dict | None]:
    """Δu_{I-1} = 1, Δu_I = 2, Δu_{I+1} = 3; m = n = 1, rows b_{0,j} = j, b_{1,j} = 1 + j,
    b_{2,j} = 3 + j: the patches are C^1 across u = u_I (checked by differentiation), the ratio
    of b_{m-1,j} b_{m,j} : b_{m,j} b_{m+1,j} is 1 : 2 = Δu_{I-1} : Δu_I, not Δu_I : Δu_{I+1} = 2 : 3."""
    U, V = sp.symbols("u v")
    h0, h1, h2 = sp.Integer(1), sp.Integer(2), sp.Integer(3)
    rows = [[sp.Integer(q) + off for q in (0, 1)] for off in (0, 1, 3)]

    def patch(rws, sloc):
        return sum(rws[p][q] * bern(p, 1, sloc).unfold() * bern(q, 1, V).unfold()
                   for p in (0, 1) for q in (0, 1))

    uI = h0
    x = patch(rows[:2], (U - (uI - h0)) / h0)
    y = patch(rows[1:], (U - uI) / h1)
    c0 = sp.expand((x - y).subs(U, uI)) == 0
    c1 = sp.expand((sp.diff(x, U) - sp.diff(y, U)).subs(U, uI)) == 0
    lhs = [(rows[1][q] - rows[0][q]) / (rows[2][q] - rows[1][q]) for q in (0, 1)]
    printed = h1 / h2
    ok = c0 and c1 and all(x_ == printed for x_ in lhs)
    text = (f"C^0: {c0}, C^1: {c1}; |b_m - b_(m-1)| : |b_(m+1) - b_m| = {lhs[0]} (both j), printed "
            f"Δu_I : Δu_(I+1) = {printed}, Δu_(I-1) : Δu_I = {h0 / h1}")
    return ok, text, None if ok else {"Δu_(I-1)": "1", "Δu_I": "2", "Δu_(I+1)": "3", "m": 1,
                                      "n": 1, "b_(0,j)": "j", "b_(1,j)": "1 + j",
                                      "b_(2,j)": "3 + j", "lhs": str(lhs[0]),
                                      "rhs": str(printed)}


def _num_417(S):
    """Both sides of (4.16) on random patches, against m!/(m-r)! times (4.17)'s sides."""
    h0, h1 = S.h0, S.h1
    net = _rnet(S, 2 * S.m, S.n)
    X, Y = net[:S.m + 1], net[S.m:]
    dx = tuple(mpmath.diff(lambda x, d=d: _sum2(X, (x + h0) / h0, S.v)[d], 0, S.r) for d in range(3))
    dy = tuple(mpmath.diff(lambda x, d=d: _sum2(Y, x / h1, S.v)[d], 0, S.r) for d in range(3))
    scale = mpmath.factorial(S.m) / mpmath.factorial(S.m - S.r)
    ex = tuple(scale * (1 / h0) ** S.r * x for x in nm.bezier(
        [nt.tensor_difference(X, S.r, 0, S.m - S.r, q) for q in range(S.n + 1)], S.v))
    ey = tuple(scale * (1 / h1) ** S.r * x for x in nm.bezier(
        [nt.tensor_difference(Y, S.r, 0, 0, q) for q in range(S.n + 1)], S.v))
    return dx + dy, ex + ey


def _num_thm15(S):
    """A C^r composite built from (3.60)-type extrapolation of one global patch (subdivision
    at u = 1/(1 + h1/h0)... i.e. the global polynomial on [u_{I-1}, u_{I+1}]): its rows satisfy
    (3.61) for every k <= m."""
    h0, h1 = S.h0, S.h1
    net = _rnet(S, S.m, S.n)
    left, right = nt.tensor_subdivide_u(net, h0 / (h0 + h1))
    out_l, out_r = [], []
    for kk in range(S.m + 1):
        for q in range(S.n + 1):
            out_l += list(x / h0**kk for x in nt.tensor_difference(left, kk, 0, S.m - kk, q))
            out_r += list(x / h1**kk for x in nt.tensor_difference(right, kk, 0, 0, q))
    return tuple(out_l), tuple(out_r)


SM = {b: Points(3), m: Natural(0), n: Natural(0), r: IndexRange(0, m), v: Interval(0, 1),
      sp.Symbol("h0"): Positive(), sp.Symbol("h1"): Positive()}

# the chain rule for the affine change of parameter s = ga (u - gu) + gc of a patch: x is the left
# patch with ga = 1/Δu_{I-1}, gc = 1 (s = (u - u_{I-1})/Δu_{I-1}), y the right one with ga = 1/Δu_I,
# gc = 0, both with gu = u_I
GA, GU, GC = sp.symbols("ga gu gc", real=True)
ARG = GA * (u - GU) + GC
CH_D = sp.IndexedBase(r"\mathbf{d}")  # an arbitrary net; in the step it is Delta^{r-1,0} b
CHAIN_SL = GA ** (r - 1) * F(m) / F(m - r + 1) * sp.Sum(CH_D[i, j] * bern(i, m - r + 1, ARG)
                                                       * bern(j, n, v), (i, 0, m - r + 1), (j, 0, n))
CHAIN_SR = GA**r * F(m) / F(m - r) * sp.Sum((CH_D[i + 1, j] - CH_D[i, j]) * bern(i, m - r, ARG)
                                            * bern(j, n, v), (i, 0, m - r), (j, 0, n))
CHAIN_R = GA**r * EQ413_R.subs(u, ARG)
CH_SYMS = {GA: Positive(), GU: Interval(0, 1), GC: Interval(0, 1)}


def _chain_pairs(step: bool) -> PairCheck:
    """Exact on flint: with s = ga (u - gu) + gc, d/du of the step's left side is its right side
    (``step``), or d^r/du^r X(s, v) = ga^r m!/(m-r)! sum sum Delta^{r,0} b_ij B_i^{m-r}(s) B_j^n(v)
    for every r <= m (Delta by the printed recursion)."""

    def check(a: int, cc: int) -> tuple[bool, dict | None]:
        P, net = _ring(a + 1, cc, cont=("u", "v", "ga", "gu", "gc"))
        x, y, g, g0, g1 = (P.var(q) for q in ("u", "v", "ga", "gu", "gc"))
        arg = g * (x - g0) + g1
        if step:
            for rr in range(1, a + 1):
                left = g ** (rr - 1) * (factorial(a) // factorial(a - rr + 1)) * P.surface(
                    [row for row in net[:a - rr + 2]], arg, y)
                diffs = [[net[p + 1][q] - net[p][q] for q in range(cc + 1)] for p in range(a - rr + 1)]
                right = g**rr * (factorial(a) // factorial(a - rr)) * P.surface(diffs, arg, y)
                if P.diff(left, "u") != right:
                    return False, {"m": a, "n": cc, "r": rr}
            return True, None
        net = net[:a + 1]
        X = P.surface(net, arg, y)
        for rr in range(a + 1):
            diffs = [[delta_u(net, rr, p, q) for q in range(cc + 1)] for p in range(a - rr + 1)]
            if P.diff(X, "u", rr) != g**rr * (factorial(a) // factorial(a - rr)) * P.surface(
                    diffs, arg, y):
                return False, {"m": a, "n": cc, "r": rr}
        return True, None

    return PairCheck(check, "", cap=6)


def _num_chain_step(S):
    D = _rnet(S, S.m - S.r + 1, S.n, "D")
    diffs = [[tuple(nm.to_mpf(p) - nm.to_mpf(q) for p, q in zip(D[a + 1][c2], D[a][c2], strict=True))
              for c2 in range(S.n + 1)] for a in range(S.m - S.r + 1)]
    fm = mpmath.factorial(S.m)
    lhs = tuple(S.ga ** (S.r - 1) * fm / mpmath.factorial(S.m - S.r + 1) * mpmath.diff(
        lambda x, d=d: _sum2(D, S.ga * (x - S.gu) + S.gc, S.v)[d], S.u) for d in range(3))
    rhs = tuple(S.ga**S.r * fm / mpmath.factorial(S.m - S.r) * x
                for x in _sum2(diffs, S.ga * (S.u - S.gu) + S.gc, S.v))
    return lhs, rhs


def _num_chain(S):
    net = _rnet(S, S.m, S.n)
    lhs = tuple(mpmath.diff(lambda x, d=d: _sum2(net, S.ga * (x - S.gu) + S.gc, S.v)[d], S.u, S.r)
                for d in range(3))
    diffs = [[nt.tensor_difference(net, S.r, 0, p, q) for q in range(S.n + 1)]
             for p in range(S.m - S.r + 1)]
    scale = S.ga**S.r * mpmath.factorial(S.m) / mpmath.factorial(S.m - S.r)
    return lhs, tuple(scale * x for x in _sum2(diffs, S.ga * (S.u - S.gu) + S.gc, S.v))


CLAIMS: list[Claim] = [
    claim(label="eq4.17/chain-step",
          title="the chain rule for s = a (u - u_I) + c, step r-1 -> r: d/du of "
                "a^{r-1} m!/(m-r+1)! sum sum d_ij B_i^{m-r+1}(s) B_j^n(v) is a^r m!/(m-r)! sum sum "
                "(d_{i+1,j} - d_ij) B_i^{m-r}(s) B_j^n(v)", section=SEC7, printed="(4.17)",
          where="s pomocjo verizhnega pravila", statement=sp.Eq(sp.Derivative(CHAIN_SL, u), CHAIN_SR),
          symbols={**MNR1, **CH_SYMS},
          strategy=Argued(SumIdentity(sp.Derivative(CHAIN_SL, u), CHAIN_SR, (u, v, GA, GU, GC),
                                      params=(m, n, r), param_domain=D_MNR1),
                          _chain_pairs(step=True)), numeric=_num_chain_step, expect=Verdict.PROVED_GENERAL,
          note=DIFF_NOTE + " The net d is an arbitrary indexed family (Delta^{r-1,0} b in the "
               "induction)."),
    claim(label="eq4.17/chain",
          title="d^r/du^r b^{m,n}(a (u - u_I) + c, v) = a^r m!/(m-r)! sum sum "
                "Delta^{r,0} b_ij B_i^{m-r}(a (u - u_I) + c) B_j^n(v)", section=SEC7, printed="(4.17)",
          where="s pomocjo verizhnega pravila ... v globalne koordinate",
          statement=sp.Eq(sp.Derivative(S_MN.subs(u, ARG), (u, r)), CHAIN_R), symbols={**MNR, **CH_SYMS},
          strategy=Argued(Deduction((_id("eq4.13/base"), _id("eq4.17/chain-step")),
                                    "induction on r: base eq4.13/base (an identity in u, so also at u = "
                                    "a (u - u_I) + c), step eq4.17/chain-step with the net "
                                    "d = Delta^{r-1,0} b and Delta^{r,0} b_ij = d_{i+1,j} - d_ij (4.13)"),
                          _chain_pairs(step=False)), numeric=_num_chain, expect=Verdict.PROVED_GENERAL,
          uses=(_id("eq4.13/base"), _id("eq4.17/chain-step"))),
    claim(label="eq4.17",
          title="(4.16) <=> (4.17): by the chain rule both sides of (4.16) are m!/(m-r)! "
                "times the sides of (4.17)", section=SEC7, printed="(4.17)",
          where="s pomocjo verizhnega pravila ... v globalne "
                "koordinate", kind=Kind.EQUIVALENCE, statement=EQ417, symbols=SM,
          strategy=Argued(Deduction((_id("eq4.17/chain"), _id("eq4.15/u1-step"), _id("eq4.15/step")),
                                    "x(u, v) = X(a0 (u - u_I) + 1, v) with a0 = 1/Δu_{I-1} and y(u, v) = "
                                    "Y(a1 (u - u_I), v) with a1 = 1/Δu_I, Y the net b_{m+i,j}; by "
                                    "eq4.17/chain at u = u_I (where the parameter is c = 1, resp. 0) and "
                                    "the end values eq4.15/u1-step, eq4.15/step, d^r x(u_I, v) = m!/(m-r)! "
                                    "a0^r sum_j Delta^{r,0} b_{m-r,j} B_j^n(v) and d^r y(u_I, v) = "
                                    "m!/(m-r)! a1^r sum_j Delta^{r,0} b_{m,j} B_j^n(v); m!/(m-r)! != 0"),
                          PairCheck(_eq417_check, "", cap=6)), numeric=_num_417,
          expect=Verdict.PROVED_GENERAL,
          uses=(_id("eq4.17/chain"), _id("eq4.15/u1-step"), _id("eq4.15/step")),
          note="x and y are the patches in the global parameter (local s = (u - u_{I-1})/Δu_{I-1}, "
               "t = (u - u_I)/Δu_I). Formerly PROVED_FIXED (chain rule only by exact "
               "differentiation); the chain rule is now proved by induction (eq4.17/chain). "
               "Exact check: m, n <= 6, every r <= m, with a0, a1 polynomial variables."),
    claim(label="eq4.17/coefficients",
          title="the B_j^n(v) are linearly independent, so (4.17) holds iff "
                "(1/Δu_{I-1})^r Delta^{r,0} b_{m-r,j} = (1/Δu_I)^r Delta^{r,0} b_{m,j} for every j",
          section=SEC7, printed="(4.17)",
          where="Ker so B_j^n(v) linearno neodvisni, lahko primerjamo koeficiente",
          statement=sp.Ne(sp.Symbol(r"\det[\text{coefficient of }v^e\text{ in }B_j^n(v)]"), 0),
          symbols={n: Natural(0)},
          strategy=FixedCheck(_bernstein_independent, "no general proof attempted (the matrix is "
                              "triangular with diagonal binom(n, j), not machine-checked for symbolic n)"),
          numeric=_num_independent, expect=Verdict.PROVED_FIXED,
          note="PROVED_FIXED: the Bernstein-to-monomial matrix has nonzero determinant for "
               "every n <= max_n (exact). The numeric check is vacuous (no evaluator content)."),
    claim(label="thm15",
          title="Izrek 15: adjacent tensor patches are C^r across the common edge iff every "
                "row b_{0,j}, ..., b_{2m,j} is the polygon of a piecewise C^r Bézier curve (3.61)",
          section=SEC7, printed="Izrek 15",
          where="natanko takrat, ko so vse vrstice ... kontrolni poligoni odsekoma "
                "Bezierovih krivulj tipa C^r", kind=Kind.EQUIVALENCE,
          statement=sp.Equivalent(sp.Symbol(r"\partial_u^k\mathbf{x}(u_I,v)=\partial_u^k\mathbf{y}(u_I,v),"
                                            r"\ k\le r"),
                                  sp.Symbol(r"(1/\Delta u_{I-1})^k\Delta^k\mathbf{b}_{m-k,j}="
                                            r"(1/\Delta u_I)^k\Delta^k\mathbf{b}_{m,j},\ k\le r,\ \forall "
                                            r"j")),
          symbols=SM,
          strategy=PairCheck(_thm15(), "no general proof attempted: exact linear algebra for fixed "
                             "degrees", cap=6), numeric=_num_thm15, expect=Verdict.PROVED_FIXED,
          uses=(_id("eq4.17"), _id("eq4.17/coefficients"), _id("thm14")),
          note="Both directions, PROVED_FIXED for m, n <= 6 and every r <= m: for each order "
               "k the coefficients (of v^e) of d^k x - d^k y at u_I are T_k times the row "
               "conditions of (3.61), T_k = m!/(m-k)! times the Bernstein-to-monomial matrix, "
               "constant and invertible; so the surface conditions vanish iff the row "
               "conditions do, for all Δu_{I-1}, Δu_I > 0 and all control points (symbols). "
               "Numeric: the two halves of a subdivided patch satisfy the row conditions."),
    claim(label="thm15/r1",
          title="r = 1 (AS PRINTED): b_{m-1,j}, b_{m,j}, b_{m+1,j} collinear in the ratio "
                "Δu_I : Δu_{I+1}", section=SEC7, printed="Izrek 15",
          where="V primeru r = 1 ... v razmerju (ratio) Δu_I : Δu_{I+1}",
          statement=sp.Eq(sp.Symbol(r"\mathrm{ratio}(\mathbf{b}_{m-1,j},\mathbf{b}_{m,j},\mathbf{b}_{m+1,j})"),
                          sp.Symbol(r"\Delta u_I/\Delta u_{I+1}")), symbols={},
          strategy=ExactFacts(_r1_printed, "exact differentiation of an explicit C^1 pair of patches",
                              general=False), numeric=_num_r1_printed, expect=Verdict.REFUTED,
          corrected_by=_id("thm15/r1-corrected"),
          note="Index slip: with x on [u_{I-1}, u_I], y on [u_I, u_{I+1}] and Δu_I = u_{I+1} - "
               "u_I (the text's own notation in (4.17)), C^1 gives the ratio Δu_{I-1} : Δu_I (as "
               "(3.62) gives Δu_0 : Δu_1 for curves); Δu_{I+1} is not a parameter of the two "
               "patches at all. Counterexample: Δu = 1, 2, 3, a C^1 pair with ratio 1 : 2."),
    claim(label="thm15/r1-corrected",
          title="r = 1 corrected: C^1 iff Δu_I (b_{m,j} - b_{m-1,j}) = Δu_{I-1} "
                "(b_{m+1,j} - b_{m,j}) for all j (collinear, ratio Δu_{I-1} : Δu_I, the same for all j)",
          section=SEC7, printed="Izrek 15", where="corrects thm15/r1", kind=Kind.EQUIVALENCE,
          statement=sp.Equivalent(sp.Symbol(r"C^1"), sp.Symbol(
                        r"\Delta u_I(\mathbf{b}_{m,j}-\mathbf{b}_{m-1,j})=\Delta u_{I-1}"
                        r"(\mathbf{b}_{m+1,j}-\mathbf{b}_{m,j})")), symbols={**SM, m: Natural(1)},
          strategy=PairCheck(_thm15(1), "no general proof attempted: exact linear algebra for fixed "
                             "degrees", cap=6, lo=(1, 0)), numeric=lambda S: _num_thm15_r1(S),
          expect=Verdict.PROVED_FIXED, corrects=_id("thm15/r1"), uses=(_id("thm15"),),
          note="The r = 1 case of thm15 (k = 0, 1), multiplied by Δu_{I-1} Δu_I > 0."),
]


def _num_thm15_r1(S):
    h0, h1 = S.h0, S.h1
    net = _rnet(S, S.m, S.n)
    left, right = nt.tensor_subdivide_u(net, h0 / (h0 + h1))
    lhs, rhs = [], []
    for q in range(S.n + 1):
        bm1, bm, bp1 = left[S.m - 1][q], left[S.m][q], right[1][q]
        lhs += [h1 * (x - y) for x, y in zip(bm, bm1, strict=True)]
        rhs += [h0 * (x - y) for x, y in zip(bp1, bm, strict=True)]
    return tuple(lhs), tuple(rhs)


# claims whose argument the kernel cannot check yet: the verdict the kernel gives (an
# earlier prover's proof stays in the record as untrusted evidence)
CLAIMS = awaiting_kernel(CLAIMS, {
    "eq4.17/coefficients": (Verdict.NUMERIC_ONLY,
        "a determinant is nonzero (the Bernstein-to-monomial matrix); the kernel has no "
        "determinant certificate."),
})
