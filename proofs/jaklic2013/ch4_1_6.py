"""jaklic2013 §4.1.6: derivatives (4.13)-(4.15)."""

from __future__ import annotations

from math import factorial

import mpmath
import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import (
    Claim,
    IndexRange,
    Natural,
    Points,
    Verdict,
)
from casteljau.numeric import tensor as nt
from casteljau.strategies.core import SumIdentity
from casteljau.strategies.rational import Argued, Deduction
from casteljau.strategies.tensor import PairCheck, delta_u, delta_uv
from casteljau.symbolic.functions import bern
from casteljau.symbolic.linear import LinearDomain
from casteljau.symbolic.sums import differentiate

from .ch4_1_3 import IPTS, _curve_num
from .ch4_common import S_MN, UV, _bs, _id, _ring, _rnet, _sum2, _vec, s
from .common import b, claim, i, j, m, n, r, u, v

# =============================================================================================
# 4.1.6 Derivatives (4.13)-(4.15)
# =============================================================================================
SEC6 = "4.1.6"
DL_R = sp.IndexedBase(r"\Delta^{r-1,0}\mathbf{b}")  # any net; in the step it is Delta^{r-1,0} b
DL = sp.IndexedBase(r"\Delta^{r,0}\mathbf{b}")
DLV_S = sp.IndexedBase(r"\Delta^{0,s-1}\mathbf{b}")
DLV = sp.IndexedBase(r"\Delta^{0,s}\mathbf{b}")
DLM_S = sp.IndexedBase(r"\Delta^{r,s-1}\mathbf{b}")
DLM = sp.IndexedBase(r"\Delta^{r,s}\mathbf{b}")
F = sp.factorial
DU1 = m * sp.Sum((b[i + 1, j] - b[i, j]) * bern(i, m - 1, u) * bern(j, n, v), (i, 0, m - 1), (j, 0, n))
DV1 = n * sp.Sum((b[i, j + 1] - b[i, j]) * bern(j, n - 1, v) * bern(i, m, u), (i, 0, m), (j, 0, n - 1))
# sum_j [d/du sum_i b_ij B_i^m(u)] B_j^n(v): the bracket differentiated summand by summand, the
# outer sum written over each of its sums (the bracket is an Add of sums over different ranges)
LINE1_R = sp.Add(*[sp.Sum(p.function * bern(j, n, v), *p.limits, (j, 0, n)) for p in sp.Add.make_args(
    differentiate(sp.Sum(b[i, j] * bern(i, m, u), (i, 0, m)), u))])
STEP_RL = F(m) / F(m - r + 1) * sp.Sum(DL_R[i, j] * bern(i, m - r + 1, u) * bern(j, n, v),
                                       (i, 0, m - r + 1), (j, 0, n))
STEP_RR = F(m) / F(m - r) * sp.Sum((DL_R[i + 1, j] - DL_R[i, j]) * bern(i, m - r, u) * bern(j, n, v),
                                   (i, 0, m - r), (j, 0, n))
EQ413_R = F(m) / F(m - r) * sp.Sum(DL[i, j] * bern(i, m - r, u) * bern(j, n, v), (i, 0, m - r),
                                   (j, 0, n))
STEP_SL = F(n) / F(n - s + 1) * sp.Sum(DLV_S[i, j] * bern(j, n - s + 1, v) * bern(i, m, u),
                                       (i, 0, m), (j, 0, n - s + 1))
STEP_SR = F(n) / F(n - s) * sp.Sum((DLV_S[i, j + 1] - DLV_S[i, j]) * bern(j, n - s, v)
                                   * bern(i, m, u), (i, 0, m), (j, 0, n - s))
EQ413_V = F(n) / F(n - s) * sp.Sum(DLV[i, j] * bern(j, n - s, v) * bern(i, m, u), (i, 0, m),
                                   (j, 0, n - s))
CMIX = F(m) * F(n) / (F(m - r) * F(n - s))
MIX_L = F(m) * F(n) / (F(m - r) * F(n - s + 1)) * sp.Sum(
    DLM_S[i, j] * bern(i, m - r, u) * bern(j, n - s + 1, v), (i, 0, m - r), (j, 0, n - s + 1))
MIX_R = CMIX * sp.Sum((DLM_S[i, j + 1] - DLM_S[i, j]) * bern(i, m - r, u) * bern(j, n - s, v),
                      (i, 0, m - r), (j, 0, n - s))
EQ414_R = CMIX * sp.Sum(DLM[i, j] * bern(i, m - r, u) * bern(j, n - s, v), (i, 0, m - r), (j, 0, n - s))
EQ415_R = F(m) / F(m - r) * sp.Sum(DL[0, j] * bern(j, n, v), (j, 0, n))
EQ415_1 = F(m) / F(m - r) * sp.Sum(DL[m - r, j] * bern(j, n, v), (j, 0, n))
D_MNR = LinearDomain((m, n, r), [r, m - r, n])
D_MNR1 = LinearDomain((m, n, r), [r - 1, m - r, n])
D_MNS1 = LinearDomain((m, n, s), [m, s - 1, n - s])
D_MIX = LinearDomain((m, n, r, s), [r, m - r, s - 1, n - s])


def _deriv_pairs(kind: str, cap: int = 6) -> PairCheck:
    """Exact: the polynomial of the net differentiated on flint equals the printed formula, for
    every order (kind 'u': r = 0..m; 'v': s = 0..n; 'uv': all r, s; 'u0'/'u1': at u = 0 / 1)."""

    def check(a: int, cc: int) -> tuple[bool, dict | None]:
        P, net = _ring(a, cc)
        x, y = P.var("u"), P.var("v")
        X = P.surface(net, x, y)
        orders = {"u": [(q, 0) for q in range(a + 1)], "v": [(0, q) for q in range(cc + 1)],
                  "uv": [(p, q) for p in range(a + 1) for q in range(cc + 1)],
                  "u0": [(q, 0) for q in range(a + 1)], "u1": [(q, 0) for q in range(a + 1)]}[kind]
        for rr, ss in orders:
            lhs = P.diff(P.diff(X, "u", rr), "v", ss)
            scale = (factorial(a) // factorial(a - rr)) * (factorial(cc) // factorial(cc - ss))
            if kind in ("u0", "u1"):
                lhs = P.subs(lhs, {"u": P.const(0 if kind == "u0" else 1)})
                i0 = 0 if kind == "u0" else a - rr
                rhs = scale * P.curve([delta_u(net, rr, i0, q) for q in range(cc + 1)], y)
            else:
                diffs = [[delta_uv(net, rr, ss, p, q) for q in range(cc - ss + 1)]
                         for p in range(a - rr + 1)]
                rhs = scale * P.surface(diffs, x, y)
            if lhs != rhs:
                return False, {"m": a, "n": cc, "r": rr, "s": ss}
        return True, None

    return PairCheck(check, "", cap)


def _first_pairs(which: str) -> PairCheck:
    def check(a: int, cc: int) -> tuple[bool, dict | None]:
        P, net = _ring(a, cc)
        x, y = P.var("u"), P.var("v")
        X = P.surface(net, x, y)
        if which == "u":
            rhs = a * P.surface([[net[p + 1][q] - net[p][q] for q in range(cc + 1)]
                                 for p in range(a)], x, y)
            ok = P.diff(X, "u") == rhs
        else:
            rhs = cc * P.surface([[net[p][q + 1] - net[p][q] for q in range(cc)]
                                  for p in range(a + 1)], x, y)
            ok = P.diff(X, "v") == rhs
        return ok, None if ok else {"m": a, "n": cc}

    return PairCheck(check, "", lo=(1, 0) if which == "u" else (0, 1))


def _num_partial(S, rr: int, ss: int, net=None):
    """The partial derivative of the Bernstein sum, each B_i^m differentiated by mpmath.diff
    (numerical differentiation, independent of the differences of the module)."""
    net = net or _rnet(S, S.m, S.n)
    mm, nn = len(net) - 1, len(net[0]) - 1
    du = [mpmath.diff(lambda z, a=a: _bs(mm, a, z), S.u, rr) for a in range(mm + 1)]
    dv = [mpmath.diff(lambda z, q=q: _bs(nn, q, z), S.v, ss) for q in range(nn + 1)]
    return tuple(mpmath.fsum(du[a] * dv[q] * nm.to_mpf(net[a][q][d]) for a in range(mm + 1)
                             for q in range(nn + 1)) for d in range(3))


def _num_formula(S, rr: int, ss: int, net=None):
    net = net or _rnet(S, S.m, S.n)
    return nt.tensor_partial(net, S.u, S.v, rr, ss)


def _num_step_u(S):
    """The step identity for an arbitrary net D of degree (m - r + 1, n)."""
    D = _rnet(S, S.m - S.r + 1, S.n, "D")
    scale = mpmath.factorial(S.m) / mpmath.factorial(S.m - S.r + 1)
    lhs = tuple(scale * x for x in _num_partial(S, 1, 0, D))
    diffs = [[tuple(nm.to_mpf(p) - nm.to_mpf(q) for p, q in zip(D[a + 1][c2], D[a][c2], strict=True))
              for c2 in range(S.n + 1)] for a in range(S.m - S.r + 1)]
    rhs = tuple(mpmath.factorial(S.m) / mpmath.factorial(S.m - S.r) * x
                for x in _sum2(diffs, S.u, S.v))
    return lhs, rhs


def _num_step_v(S):
    D = _rnet(S, S.m, S.n - S.s + 1, "D")
    scale = mpmath.factorial(S.n) / mpmath.factorial(S.n - S.s + 1)
    lhs = tuple(scale * x for x in _num_partial(S, 0, 1, D))
    diffs = [[tuple(nm.to_mpf(p) - nm.to_mpf(q) for p, q in zip(D[a][c2 + 1], D[a][c2], strict=True))
              for c2 in range(S.n - S.s + 1)] for a in range(S.m + 1)]
    rhs = tuple(mpmath.factorial(S.n) / mpmath.factorial(S.n - S.s) * x
                for x in _sum2(diffs, S.u, S.v))
    return lhs, rhs


def _num_step_mix(S):
    D = _rnet(S, S.m - S.r, S.n - S.s + 1, "D")
    c0 = mpmath.factorial(S.m) * mpmath.factorial(S.n) / mpmath.factorial(S.m - S.r)
    lhs = tuple(c0 / mpmath.factorial(S.n - S.s + 1) * x for x in _num_partial(S, 0, 1, D))
    diffs = [[tuple(nm.to_mpf(p) - nm.to_mpf(q) for p, q in zip(D[a][c2 + 1], D[a][c2], strict=True))
              for c2 in range(S.n - S.s + 1)] for a in range(S.m - S.r + 1)]
    rhs = tuple(c0 / mpmath.factorial(S.n - S.s) * x for x in _sum2(diffs, S.u, S.v))
    return lhs, rhs


def _num_edge(S, at: int):
    net = _rnet(S, S.m, S.n)
    lhs = tuple(mpmath.diff(lambda x, d=d: _sum2(net, x, S.v)[d], at, S.r) for d in range(3))
    i0 = 0 if at == 0 else S.m - S.r
    pts = [nt.tensor_difference(net, S.r, 0, i0, q) for q in range(S.n + 1)]
    scale = mpmath.factorial(S.m) / mpmath.factorial(S.m - S.r)
    return lhs, tuple(scale * x for x in nm.bezier(pts, S.v))


def _num_edge_step(S, at: int):
    D = _rnet(S, S.m - S.r, S.n, "D")
    scale = mpmath.factorial(S.m) / mpmath.factorial(S.m - S.r)
    lhs = tuple(scale * x for x in _sum2(D, at, S.v))
    row = D[0] if at == 0 else D[S.m - S.r]
    return lhs, tuple(scale * x for x in nm.bezier(row, S.v))


def _locality_check(a: int, cc: int) -> tuple[bool, dict | None]:
    """The r-th u-derivative at u = 0 has coefficient 0 at every b_{i,j} with i > r."""
    P, net = _ring(a, cc)
    X = P.surface(net, P.var("u"), P.var("v"))
    for rr in range(a + 1):
        edge = P.subs(P.diff(X, "u", rr), {"u": P.const(0)})
        for p in range(rr + 1, a + 1):
            for q in range(cc + 1):
                if not P.coefficient_of(edge, f"b_{p}_{q}").is_zero():
                    return False, {"m": a, "n": cc, "r": rr, "i": p, "j": q}
    return True, None


def _num_locality(S):
    """Changing the columns i > r does not change the r-th derivative at u = 0."""
    net = _rnet(S, S.m, S.n)
    other = [row if p <= S.r else [tuple(x + 1 for x in pt) for pt in row]
             for p, row in enumerate(net)]
    return (tuple(mpmath.diff(lambda x, d=d: _sum2(net, x, S.v)[d], 0, S.r) for d in range(3)),
            tuple(mpmath.diff(lambda x, d=d: _sum2(other, x, S.v)[d], 0, S.r) for d in range(3)))


MNR = {b: Points(3), m: Natural(0), n: Natural(0), r: IndexRange(0, m), **UV}
MNR1 = {b: Points(3), m: Natural(1), n: Natural(0), r: IndexRange(1, m), **UV}
MNS = {b: Points(3), m: Natural(0), n: Natural(0), s: IndexRange(0, n), **UV}
MNS1 = {b: Points(3), m: Natural(0), n: Natural(1), s: IndexRange(1, n), **UV}
MIX = {b: Points(3), m: Natural(0), n: Natural(0), r: IndexRange(0, m), s: IndexRange(0, n), **UV}
MIX1 = {b: Points(3), m: Natural(0), n: Natural(1), r: IndexRange(0, m), s: IndexRange(1, n), **UV}
DIFF_NOTE = ("The finite sum is differentiated summand by summand (casteljau.symbolic.sums."
             "differentiate: product and power rules on B_i^M unfolded, end terms that vanish "
             "identically dropped), then compared by the sum algebra.")

CLAIMS: list[Claim] = [
    claim(label="eq4.13/line1", title="d/du b^{m,n} = sum_j [d/du sum_i b_ij B_i^m(u)] B_j^n(v)",
          section=SEC6, printed="4.1.6",
          where="Parcialni odvod je tangentni vektor na izoparametricno krivuljo",
          statement=sp.Eq(sp.Derivative(S_MN, u), sp.Symbol(
                        r"\sum_{j=0}^n\left[\frac{\partial}{\partial u}\sum_{i=0}^m \mathbf{b}_{i,j}"
                        r"B_i^m(u)\right]B_j^n(v)")),
          symbols={b: Points(3), m: Natural(1), n: Natural(0), **UV},
          strategy=Argued(SumIdentity(sp.Derivative(S_MN, u), LINE1_R, (u, v), params=(m, n),
                                      param_domain=LinearDomain((m, n), [m - 1, n])),
                          _first_pairs("u")),
          numeric=lambda S: (_num_partial(S, 1, 0), tuple(mpmath.fsum(
                      _bs(S.n, q, S.v) * mpmath.diff(lambda x, q=q, d=d: _curve_num(
                          [_vec(row[q]) for row in _rnet(S, S.m, S.n)], x)[d], S.u)
                      for q in range(S.n + 1)) for d in range(3))), expect=Verdict.PROVED_GENERAL,
          note=DIFF_NOTE + " The bracket of the right side is differentiated the same way, and the "
               "outer sum is written over each of its two sums (different ranges of i). m >= 1 "
               "(for m = 0 both sides are 0)."),
    claim(label="eq4.13/du",
          title="d/du b^{m,n} = m sum_j sum_{i=0}^{m-1} Delta^{1,0} b_ij B_i^{m-1}(u) "
                "B_j^n(v) (by (3.16))", section=SEC6, printed="4.1.6",
          where="uporabimo enacbo za odvod Bezierove krivulje (3.16)",
          statement=sp.Eq(sp.Derivative(S_MN, u), DU1),
          symbols={b: Points(3), m: Natural(1), n: Natural(0), **UV},
          strategy=Argued(SumIdentity(sp.Derivative(S_MN, u), DU1, (u, v), params=(m, n),
                                      param_domain=LinearDomain((m, n), [m - 1, n])),
                          _first_pairs("u")),
          numeric=lambda S: (_num_partial(S, 1, 0), _num_formula(S, 1, 0)), expect=Verdict.PROVED_GENERAL,
          uses=(_id("eq3.16"),), note=DIFF_NOTE),
    claim(label="eq4.13/dv",
          title="d/dv b^{m,n} = n sum_i sum_{j=0}^{n-1} Delta^{0,1} b_ij B_j^{n-1}(v) "
                "B_i^m(u)", section=SEC6, printed="4.1.6",
          where="Podobno dobimo tudi parcialni odvod ... na v", statement=sp.Eq(sp.Derivative(S_MN, v), DV1),
          symbols={b: Points(3), m: Natural(0), n: Natural(1), **UV},
          strategy=Argued(SumIdentity(sp.Derivative(S_MN, v), DV1, (u, v), params=(m, n),
                                      param_domain=LinearDomain((m, n), [m, n - 1])),
                          _first_pairs("v")),
          numeric=lambda S: (_num_partial(S, 0, 1), _num_formula(S, 0, 1)), expect=Verdict.PROVED_GENERAL,
          note=DIFF_NOTE),
    claim(label="eq4.13/base", title="(4.13) at r = 0: Delta^{0,0} b = b and m!/m! = 1", section=SEC6,
          printed="(4.13)", where="induction base", statement=sp.Eq(S_MN, EQ413_R.subs(r, 0).subs(DL, b)),
          symbols=IPTS, strategy=SumIdentity(S_MN, EQ413_R.subs(r, 0).subs(DL, b), (u, v), params=(m, n)),
          numeric=lambda S: (_sum2(_rnet(S, S.m, S.n), S.u, S.v), _num_formula(S, 0, 0)),
          expect=Verdict.PROVED_GENERAL),
    claim(label="eq4.13/step",
          title="(4.13) step r-1 -> r: d/du of m!/(m-r+1)! sum sum Delta^{r-1,0} b_ij "
                "B_i^{m-r+1} B_j^n is m!/(m-r)! sum sum Delta^{r,0} b_ij B_i^{m-r} B_j^n", section=SEC6,
          printed="(4.13)",
          where="Z nadaljevanjem postopka ...; Delta^{r,0} b_ij = Delta^{r-1,0} b_{i+1,j} - "
                "Delta^{r-1,0} b_ij", statement=sp.Eq(sp.Derivative(STEP_RL, u), STEP_RR), symbols=MNR1,
          strategy=Argued(SumIdentity(sp.Derivative(STEP_RL, u), STEP_RR, (u, v),
                                      params=(m, n, r), param_domain=D_MNR1),
                          _deriv_pairs("u")), numeric=_num_step_u, expect=Verdict.PROVED_GENERAL,
          note=DIFF_NOTE + " The net Delta^{r-1,0} b is an arbitrary indexed family here; the "
               "printed recursion turns its first difference into Delta^{r,0} b."),
    claim(label="eq4.13",
          title="(4.13): d^r/du^r b^{m,n} = m!/(m-r)! sum_j sum_{i=0}^{m-r} Delta^{r,0} b_ij "
                "B_i^{m-r}(u) B_j^n(v)", section=SEC6, printed="(4.13)",
          where="parcialni odvodi visjih redov", statement=sp.Eq(sp.Derivative(S_MN, (u, r)), EQ413_R),
          symbols=MNR,
          strategy=Argued(Deduction((_id("eq4.13/base"), _id("eq4.13/step")),
                                    "induction on r: base eq4.13/base, step eq4.13/step with the net "
                                    "Delta^{r-1,0} b"),
                          _deriv_pairs("u")),
          numeric=lambda S: (_num_partial(S, S.r, 0), _num_formula(S, S.r, 0)), expect=Verdict.PROVED_GENERAL,
          uses=(_id("eq4.13/base"), _id("eq4.13/step")),
          note="Exact check on flint: the net's polynomial differentiated r times, every r <= m, "
               "m, n <= 6, with Delta^{r,0} by the printed recursion."),
    claim(label="eq4.13/v-step", title="(4.13), v-part, step s-1 -> s", section=SEC6, printed="(4.13)",
          where="Delta^{0,s} b_ij = Delta^{0,s-1} b_{i,j+1} - Delta^{0,s-1} b_ij",
          statement=sp.Eq(sp.Derivative(STEP_SL, v), STEP_SR), symbols=MNS1,
          strategy=Argued(SumIdentity(sp.Derivative(STEP_SL, v), STEP_SR, (u, v),
                                      params=(m, n, s), param_domain=D_MNS1),
                          _deriv_pairs("v")), numeric=_num_step_v, expect=Verdict.PROVED_GENERAL,
          note=DIFF_NOTE),
    claim(label="eq4.13/v",
          title="(4.13): d^s/dv^s b^{m,n} = n!/(n-s)! sum_i sum_{j=0}^{n-s} Delta^{0,s} b_ij "
                "B_j^{n-s}(v) B_i^m(u)", section=SEC6, printed="(4.13)", where="second line",
          statement=sp.Eq(sp.Derivative(S_MN, (v, s)), EQ413_V), symbols=MNS,
          strategy=Argued(Deduction((_id("eq4.13/base"), _id("eq4.13/v-step")),
                                    "induction on s: base eq4.13/base (s = 0), step eq4.13/v-step"),
                          _deriv_pairs("v")),
          numeric=lambda S: (_num_partial(S, 0, S.s), _num_formula(S, 0, S.s)), expect=Verdict.PROVED_GENERAL,
          uses=(_id("eq4.13/base"), _id("eq4.13/v-step"))),
    claim(label="eq4.14/step", title="(4.14) step s-1 -> s for the mixed derivative", section=SEC6,
          printed="(4.14)", where="Enostavno izracunamo tudi mesane odvode",
          statement=sp.Eq(sp.Derivative(MIX_L, v), MIX_R), symbols=MIX1,
          strategy=Argued(SumIdentity(sp.Derivative(MIX_L, v), MIX_R, (u, v),
                                      params=(m, n, r, s), param_domain=D_MIX),
                          _deriv_pairs("uv", cap=5)), numeric=_num_step_mix, expect=Verdict.PROVED_GENERAL,
          note=DIFF_NOTE + " Delta^{r,s} is not defined in the text; read as Delta^{r,0} applied "
               "to Delta^{0,s} b (they commute), so Delta^{r,s} b_ij = Delta^{r,s-1} b_{i,j+1} - "
               "Delta^{r,s-1} b_ij."),
    claim(label="eq4.14",
          title="(4.14): d^{r+s}/du^r dv^s b^{m,n} = m! n!/((m-r)!(n-s)!) sum sum Delta^{r,s} "
                "b_ij B_i^{m-r}(u) B_j^{n-s}(v)", section=SEC6, printed="(4.14)", where="mesani odvodi",
          statement=sp.Eq(sp.Derivative(S_MN, (u, r), (v, s)), EQ414_R), symbols=MIX,
          strategy=Argued(Deduction((_id("eq4.13"), _id("eq4.14/step")),
                                    "induction on s: base s = 0 is (4.13) (eq4.13), step eq4.14/step"),
                          _deriv_pairs("uv", cap=5)),
          numeric=lambda S: (_num_partial(S, S.r, S.s), _num_formula(S, S.r, S.s)),
          expect=Verdict.PROVED_GENERAL, uses=(_id("eq4.13"), _id("eq4.14/step")),
          note="Exact check m, n <= 5, all r, s."),
    claim(label="eq4.15/step",
          title="(4.13) at u = 0: sum_i Delta^{r,0} b_ij B_i^{m-r}(0) = Delta^{r,0} b_0j", section=SEC6,
          printed="(4.15)", where="Zapisimo enacbo (4.13) pri u = 0",
          statement=sp.Eq(EQ413_R.subs(u, 0), EQ415_R), symbols=MNR,
          strategy=SumIdentity(EQ413_R, EQ415_R, (v,), params=(m, n, r), param_domain=D_MNR,
                               subs={u: sp.Integer(0)}), numeric=lambda S: _num_edge_step(S, 0),
          expect=Verdict.PROVED_GENERAL),
    claim(label="eq4.15", title="(4.15): d^r/du^r b^{m,n}(0, v) = m!/(m-r)! sum_j Delta^{r,0} b_0j B_j^n(v)",
          section=SEC6, printed="(4.15)", where="parcialni odvod preko roba u = 0",
          statement=sp.Eq(sp.Derivative(S_MN, (u, r)).subs(u, 0), EQ415_R), symbols=MNR,
          strategy=Argued(Deduction((_id("eq4.13"), _id("eq4.15/step")), "(4.13) at u = 0 (eq4.15/step)"),
                          _deriv_pairs("u0")), numeric=lambda S: _num_edge(S, 0),
          expect=Verdict.PROVED_GENERAL, uses=(_id("eq4.13"), _id("eq4.15/step"))),
    claim(label="eq4.15/u1-step", title="(4.13) at u = 1: the sum reduces to Delta^{r,0} b_{m-r,j}",
          section=SEC6, printed="(4.15)", where="Podobno velja tudi za odvode preko preostalih robov",
          statement=sp.Eq(EQ413_R.subs(u, 1), EQ415_1), symbols=MNR,
          strategy=SumIdentity(EQ413_R, EQ415_1, (v,), params=(m, n, r), param_domain=D_MNR,
                               subs={u: sp.Integer(1)}), numeric=lambda S: _num_edge_step(S, 1),
          expect=Verdict.PROVED_GENERAL),
    claim(label="eq4.15/u1",
          title="across u = 1: d^r/du^r b^{m,n}(1, v) = m!/(m-r)! sum_j Delta^{r,0} "
                "b_{m-r,j} B_j^n(v)", section=SEC6, printed="(4.15)",
          where="Podobno velja ... preostalih robov",
          statement=sp.Eq(sp.Derivative(S_MN, (u, r)).subs(u, 1), EQ415_1), symbols=MNR,
          strategy=Argued(Deduction((_id("eq4.13"), _id("eq4.15/u1-step")), "(4.13) at u = 1"),
                          _deriv_pairs("u1")), numeric=lambda S: _num_edge(S, 1),
          expect=Verdict.PROVED_GENERAL, uses=(_id("eq4.13"), _id("eq4.15/u1-step"))),
    claim(label="eq4.15/locality",
          title="the r-th derivative across u = 0 depends only on the r+1 columns "
                "b_{0..r, j} next to the edge", section=SEC6, printed="(4.15)",
          where="odvisen samo od r+1 stolpcev",
          statement=sp.Symbol(r"\partial b_{i,j}\text{-coefficient of }\partial_u^r\mathbf{b}(0,v) = 0,\ i "
                              r"> r"),
          symbols=MNR,
          strategy=PairCheck(_locality_check, "no general proof attempted: Delta^{r,0} b_0j = sum_k "
                             "binom(r,k) (-1)^(r-k) b_{k,j} (3.18) involves only k <= r", cap=6),
          numeric=_num_locality, expect=Verdict.PROVED_FIXED, uses=(_id("eq4.15"),),
          note="PROVED_FIXED for m, n <= 6: every coefficient of b_{i,j}, i > r, in the "
               "expanded r-th derivative at u = 0 is the zero polynomial."),
]
