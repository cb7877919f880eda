"""jaklic2013 §3.15: the barycentric form and blossoms."""

from __future__ import annotations

import random
from typing import Any

import mpmath
import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import (
    Claim,
    IndexRange,
    Interval,
    Natural,
    Points,
    Real,
    Verdict,
)
from casteljau.strategies.core import SumIdentity
from casteljau.strategies.per_degree import (
    PerDegree,
    numeric_pairs,
)
from casteljau.strategies.rational import AllOf, Argued, Deduction
from casteljau.symbolic.functions import bern, binom
from casteljau.symbolic.linear import LinearDomain
from casteljau.symbolic.sums import differentiate

from .ch3_14 import nb
from .ch3_rational_common import (
    S315,
    bez,
    casteljau_levels,
    d1,
    d2,
    fwd,
    hom,
    i_,
    mp,
    nbez,
    nlevels,
    npar,
    npoints,
    pts,
    rq,
)
from .common import KEY, b, claim, j, n, t, u, v

# == 3.15: the barycentric form and blossoms ===================================================
U_, V_ = sp.symbols("U V", real=True)  # free barycentric coordinates for partial derivatives
FACT = sp.factorial(n) / (sp.factorial(n - j) * sp.factorial(j))
BARY_PRINTED = sp.Sum(FACT * u ** (n - j) * v**j * b[j], (j, 1, n - 1))  # i, j > 0 as printed
BARY = sp.Sum(FACT * u ** (n - j) * v**j * b[j], (j, 0, n))
BARY_B = sp.Sum(binom(n, j) * u ** (n - j) * v**j * b[j], (j, 0, n))  # sum B_{i,j}^n(u) b_{i,j}
D_U = sp.Sum(n * binom(n - 1, j) * u ** (n - 1 - j) * v**j * b[j], (j, 0, n - 1))
D_V = sp.Sum(n * binom(n - 1, j - 1) * u ** (n - j) * v ** (j - 1) * b[j], (j, 1, n))
HODO = n * sp.Sum((b[j + 1] - b[j]) * bern(j, n - 1, t), (j, 0, n - 1))
HODO_BARY = n * sp.Sum((b[j + 1] - b[j]) * sp.factorial(n - 1) / (sp.factorial(n - 1 - j)
                       * sp.factorial(j)) * u ** (n - 1 - j) * v**j, (j, 0, n - 1))
NET_UV = {n: Natural(0), b: Points(1), u: Real(), v: Real()}
r_, l_2 = sp.Symbol("r", integer=True), sp.Symbol("l", integer=True)
bb = sp.IndexedBase("bb")  # the net b_{i,j} of (3.42)-(3.43), two subscripts


def CB(rr: Any, ii: Any, jj: Any, shift: int = 0) -> sp.Expr:
    """C^{rr+shift}_{ii,jj}(u) = sum_{k+l=r} B^r_{k,l}(u) b_{i+k,j+l}: the closed form of (3.43)."""
    m = rr + shift
    return sp.Sum(bb[ii + l_2, jj + m - l_2] * binom(m, l_2) * u**l_2 * v ** (m - l_2), (l_2, 0, m))


def ncb(S: Any, rr: int, ii: int, jj: int) -> Any:
    """The closed form of (3.43) in mpmath (the sample's two-index net)."""
    return mpmath.fsum(nm.binom(rr, ll) * S.u**ll * S.v ** (rr - ll) * S.bb[(ii + ll, jj + rr - ll)][0]
                       for ll in range(rr + 1))


CB_N00 = sp.Sum(b[n - l_2] * binom(n, l_2) * u**l_2 * v ** (n - l_2), (l_2, 0, n))  # b_{l,n-l} = b_{n-l}
CB_D = sp.Sum(b[j + r_ - l_2] * binom(r_, l_2) * (-1) ** l_2, (l_2, 0, r_))  # C^r_{i,j}(-1, 1)
DELTA_J = sp.Sum(binom(r_, l_2) * (-1) ** (r_ - l_2) * b[j + l_2], (l_2, 0, r_))
m_2 = sp.Symbol("m", integer=True)
BLOSSOM_UD = sp.Sum(sp.Sum(binom(r_, l_2) * (-1) ** l_2 * binom(n - r_, m_2) * u**m_2
                           * v ** (n - r_ - m_2) * b[n - l_2 - m_2], (m_2, 0, n - r_)), (l_2, 0, r_))
DELTA_BERN = sp.Sum(sp.Sum(binom(r_, l_2) * (-1) ** (r_ - l_2) * b[j + l_2], (l_2, 0, r_))
                    * bern(j, n - r_, t), (j, 0, n - r_))
BLOSSOM_LAST = n * sp.Sum((b[n - l_2] - b[n - 1 - l_2]) * binom(n - 1, l_2) * u**l_2
                          * v ** (n - 1 - l_2), (l_2, 0, n - 1))
NET_T = {n: Natural(0), b: Points(1), t: Interval(0, 1)}
NET_T1 = {n: Natural(1), b: Points(1), t: Interval(0, 1)}


def nhom(cs: list[Any], uu: Any, vv: Any) -> Any:
    m_ = len(cs) - 1
    return mpmath.fsum(nm.binom(m_, jj) * uu ** (m_ - jj) * vv**jj * c for jj, c in enumerate(cs))


def nblossom(cs: list[Any], steps: list[tuple[Any, Any]]) -> Any:
    lev = list(cs)
    for uu, vv in steps:
        lev = [uu * lev[k_] + vv * lev[k_ + 1] for k_ in range(len(lev) - 1)]
    return lev[0]


def ndir(cs: list[Any], uu: Any, vv: Any, dd: tuple[Any, Any], r_: int) -> Any:
    """r-th directional derivative along dd of the homogeneous form, by mpmath.diff."""
    f = lambda a, c: nhom(cs, a, c)  # noqa: E731
    return mpmath.fsum(nm.binom(r_, k_) * dd[0] ** (r_ - k_) * dd[1] ** k_
                       * mpmath.diff(f, (uu, vv), (r_ - k_, k_)) for k_ in range(r_ + 1))


def sdir(F: sp.Expr, dd: tuple[Any, Any], r_: int) -> sp.Expr:
    out = F
    for _ in range(r_):
        out = dd[0] * sp.diff(out, U_) + dd[1] * sp.diff(out, V_)
    return out


def _num_343(rng: random.Random) -> list:
    cs = npoints(rng, rng.randint(1, 8))
    nn = len(cs) - 1
    uu, vv = mp(rq(rng)), mp(rq(rng))
    return [(nlevels(cs, uu, vv, nn)[0], nhom(cs, uu, vv)),
            (nlevels(cs, -1, 1, nn)[0], mpmath.fsum((-1) ** (nn - k_) * nm.binom(nn, k_) * cs[k_]
                                                    for k_ in range(nn + 1)))]


def _b343(nn: int) -> list:
    cs = pts(nn + 1)
    lev = casteljau_levels(cs, [(u, v)] * nn)
    out = [(lev[nn][0], hom(cs, u, v))]
    for r_ in range(nn + 1):
        for jj in range(nn - r_ + 1):
            out.append((lev[r_][jj], hom(cs[jj:jj + r_ + 1], u, v)))
    return out


def _b343d(nn: int) -> list:
    cs = pts(nn + 1)
    lev = casteljau_levels(cs, [(-1, 1)] * nn)
    return [(lev[r_][jj], fwd(cs, r_)[jj]) for r_ in range(nn + 1) for jj in range(nn - r_ + 1)]


def _b344(nn: int) -> list:
    cs = pts(nn + 1)
    F = hom(cs, U_, V_)
    at = {U_: 1 - t, V_: t}
    lhs = sp.diff(F.subs(at), t)
    chain = (sp.diff(F, U_) * sp.diff(1 - t, t) + sp.diff(F, V_) * sp.diff(t, t)).subs(at)
    return [(lhs, chain), (lhs, (sp.diff(F, V_) - sp.diff(F, U_)).subs(at)),
            (lhs, sp.diff(bez(cs, t), t))]


def _num_344(rng: random.Random) -> list:
    cs = npoints(rng, rng.randint(1, 8))
    tt = npar(rng)
    lhs = mpmath.diff(lambda z: nbez(cs, z), tt)
    return [(lhs, ndir(cs, 1 - tt, tt, (-1, 1), 1))]


def _b346p(nn: int) -> list:
    cs = pts(nn + 1)
    F = hom(cs, u, v)
    dU = sp.Add(*[nn * sp.binomial(nn - 1, jj) * u ** (nn - 1 - jj) * v**jj * cs[jj]
                  for jj in range(nn)])
    dV = sp.Add(*[nn * sp.binomial(nn - 1, jj - 1) * u ** (nn - jj) * v ** (jj - 1) * cs[jj]
                  for jj in range(1, nn + 1)])
    return [(sp.diff(F, u), dU), (sp.diff(F, v), dV)]


def _num_346p(rng: random.Random) -> list:
    cs = npoints(rng, rng.randint(1, 8))
    nn = len(cs) - 1
    uu, vv = mp(rq(rng)), mp(rq(rng))
    dU = mpmath.fsum(nn * nm.binom(nn - 1, jj) * uu ** (nn - 1 - jj) * vv**jj * cs[jj]
                     for jj in range(nn))
    dV = mpmath.fsum(nn * nm.binom(nn - 1, jj - 1) * uu ** (nn - jj) * vv ** (jj - 1) * cs[jj]
                     for jj in range(1, nn + 1))
    f = lambda a, c: nhom(cs, a, c)  # noqa: E731
    return [(mpmath.diff(f, (uu, vv), (1, 0)), dU), (mpmath.diff(f, (uu, vv), (0, 1)), dV)]


def _b346b(nn: int) -> list:
    cs = pts(nn + 1)
    F = hom(cs, U_, V_)
    lhs = sdir(F, (-1, 1), 1).subs({U_: u, V_: v})
    return [(lhs, nn * casteljau_levels(cs, [(-1, 1)] + [(u, v)] * (nn - 1))[nn][0])]


def _b347(nn: int) -> list:
    cs = pts(nn + 1)
    F = hom(cs, U_, V_)
    out = []
    for r_ in range(nn + 1):
        lhs = sdir(F, (-1, 1), r_).subs({U_: u, V_: v})
        blossom = casteljau_levels(cs, [(-1, 1)] * r_ + [(u, v)] * (nn - r_))[nn][0]
        out.append((lhs, sp.factorial(nn) / sp.factorial(nn - r_) * blossom))
        out.append((sp.diff(bez(cs, t), t, r_),
                    (sp.factorial(nn) / sp.factorial(nn - r_) * blossom).subs({u: 1 - t, v: t})))
    return out


def _b347o(nn: int) -> list:
    cs = pts(nn + 1)
    out = []
    for r_ in range(nn + 1):
        a = casteljau_levels(cs, [(-1, 1)] * r_ + [(u, v)] * (nn - r_))[nn][0]
        c = casteljau_levels(cs, [(u, v)] * (nn - r_) + [(-1, 1)] * r_)[nn][0]
        steps = [(u, v), (-1, 1)] * nn
        mixed = [(-1, 1)] * r_ + [(u, v)] * (nn - r_)
        mixed = sorted(mixed, key=lambda st: steps.index(st))  # interleave differently
        out += [(a, c), (a, casteljau_levels(cs, mixed)[nn][0])]
    return out


def _b_euler(nn: int) -> list:
    cs = pts(nn + 1)
    F = hom(cs, U_, V_)
    out = []
    for r_ in range(nn + 1):
        lhs = sdir(F, (d1, d2), r_).subs({U_: u, V_: v}).subs({d1: u, d2: v})
        out.append((lhs, sp.factorial(nn) / sp.factorial(nn - r_) * hom(cs, u, v)))
    return out


def _num_347(rng: random.Random) -> list:
    cs = npoints(rng, rng.randint(1, 6))
    nn = len(cs) - 1
    uu, vv = mp(rq(rng)), mp(rq(rng))
    out = []
    for r_ in range(nn + 1):
        c = mpmath.factorial(nn) / mpmath.factorial(nn - r_)
        out.append((ndir(cs, uu, vv, (-1, 1), r_),
                    c * nblossom(cs, [(-1, 1)] * r_ + [(uu, vv)] * (nn - r_))))
    return out


def _num_347o(rng: random.Random) -> list:
    cs = npoints(rng, rng.randint(1, 6))
    nn = len(cs) - 1
    uu, vv = mp(rq(rng)), mp(rq(rng))
    r_ = rng.randint(0, nn)
    return [(nblossom(cs, [(-1, 1)] * r_ + [(uu, vv)] * (nn - r_)),
             nblossom(cs, [(uu, vv)] * (nn - r_) + [(-1, 1)] * r_))]


def _num_euler(rng: random.Random) -> list:
    cs = npoints(rng, rng.randint(1, 6))
    nn = len(cs) - 1
    uu, vv = mp(rq(rng)), mp(rq(rng))
    return [(ndir(cs, uu, vv, (uu, vv), r_),
             mpmath.factorial(nn) / mpmath.factorial(nn - r_) * nhom(cs, uu, vv))
            for r_ in range(nn + 1)]


def _nsum(S: Any, f: Any, lo: int, hi: int) -> Any:
    return mpmath.fsum(f(jj) * nb(S, jj) for jj in range(lo, hi + 1))


DD = sp.Symbol(r"D_{\mathbf{d}}")
CLAIMS: list[Claim] = [
    claim(label="eq3.42", title="(3.42) AS PRINTED: the sum over i + j = n, i, j > 0 equals sum B_ij^n b_ij",
          section=S315, printed="(3.42)", where="b(u) := sum_{i+j=n, i,j>0} n!/(i!j!) u^i v^j b_ij",
          statement=sp.Eq(BARY_PRINTED, BARY_B, evaluate=False), symbols=NET_UV,
          strategy=SumIdentity(BARY_PRINTED, BARY_B, (u, v)),
          numeric=lambda S: (_nsum(S, lambda jj: nm.binom(S.n, jj) * S.u ** (S.n - jj) * S.v**jj,
                                   1, S.n - 1),
                             _nsum(S, lambda jj: nm.binom(S.n, jj) * S.u ** (S.n - jj) * S.v**jj,
                                   0, S.n)), expect=Verdict.REFUTED, corrected_by=f"{KEY}:eq3.42-corrected",
          note="The printed range 'i, j > 0' drops the end points b_{n,0}, b_{0,n} (for n = 0 the "
               "sum is empty); the intended range is i, j >= 0 (possibly a lost '\\geq').  "
               "The two printed sums disagree, so the printed first sum is refuted."),
    claim(label="eq3.42-corrected", title="(3.42) corrected: sum over i + j = n, i, j >= 0", section=S315,
          printed="(3.42)", where="corrected range i, j >= 0", statement=sp.Eq(BARY, BARY_B, evaluate=False),
          symbols=NET_UV, strategy=SumIdentity(BARY, BARY_B, (u, v)),
          numeric=lambda S: (_nsum(S, lambda jj: mpmath.factorial(S.n) / (
                  mpmath.factorial(S.n - jj) * mpmath.factorial(jj)) * S.u ** (S.n - jj) * S.v**jj,
                  0, S.n), _nsum(S, lambda jj: nm.binom(S.n, jj) * S.u ** (S.n - jj) * S.v**jj,
                                 0, S.n)), expect=Verdict.PROVED_GENERAL, corrects=f"{KEY}:eq3.42"),
    claim(label="eq3.42/classic", title="(3.42) with t = v, u = 1 - t is the classical form sum b_j B_j^n(t)",
          section=S315, printed="after (3.42)", where="Če vstavimo t = v ... v klasični obliki",
          statement=sp.Eq(BARY, sp.Sum(b[j] * bern(j, n, t), (j, 0, n)), evaluate=False), symbols=NET_T,
          strategy=SumIdentity(BARY, sp.Sum(b[j] * bern(j, n, t), (j, 0, n)), (t,), subs={u: 1 - t, v: t}),
          numeric=lambda S: (_nsum(S, lambda jj: nm.binom(S.n, jj) * (1 - S.t) ** (S.n - jj)
                                   * S.t**jj, 0, S.n),
                             _nsum(S, lambda jj: nm.bernstein(jj, S.n, S.t), 0, S.n)),
          expect=Verdict.PROVED_GENERAL),
    claim(label="eq3.43/base", title="(3.43) closed form at r = 0: sum_{l=0}^0 B^0 b_{i+l,j-l} = b_{i,j}",
          section=S315, printed="(3.43)", where="the recursion starts at b^0_ij = b_ij",
          statement=sp.Eq(CB(0, i_, j), bb[i_, j]),
          symbols={bb: Points(1), n: Natural(0), i_: IndexRange(0, n), j: IndexRange(0, n - i_),
                   u: Real(), v: Real()},
          strategy=SumIdentity(CB(0, i_, j), bb[i_, j], (u, v), params=(i_, j),
                               param_domain=LinearDomain((i_, j), [i_, j]), grid="domain"),
          numeric=lambda S: (ncb(S, 0, S.i, S.j), S.bb[(S.i, S.j)][0]), expect=Verdict.PROVED_GENERAL),
    claim(label="eq3.43/step",
          title="(3.43) closed form: u C^{r-1}_{i+1,j} + v C^{r-1}_{i,j+1} = C^r_{i,j}, "
                "C^r_{i,j} = sum_{k+l=r} B^r_{k,l}(u) b_{i+k,j+l}", section=S315, printed="(3.43)",
          where="b^r_ij = u b^{r-1}_{i+1,j} + v b^{r-1}_{i,j+1}",
          statement=sp.Eq(u * CB(r_, i_ + 1, j, -1) + v * CB(r_, i_, j + 1, -1), CB(r_, i_, j)),
          symbols={bb: Points(1), n: Natural(1), r_: IndexRange(1, n), i_: IndexRange(0, n - r_),
                   j: IndexRange(0, n - r_ - i_), u: Real(), v: Real()},
          strategy=SumIdentity(u * CB(r_, i_ + 1, j, -1) + v * CB(r_, i_, j + 1, -1), CB(r_, i_, j), (u, v),
                               params=(r_, i_, j), param_domain=LinearDomain((r_, i_, j), [r_ - 1, i_, j]),
                               grid="domain"),
          numeric=lambda S: (S.u * ncb(S, S.r - 1, S.i + 1, S.j) + S.v * ncb(S, S.r - 1, S.i, S.j + 1),
                             ncb(S, S.r, S.i, S.j)), expect=Verdict.PROVED_GENERAL,
          note="u, v are free (u + v = 1 is not needed): the coefficient of b_{i+k,j+l} is the "
               "homogeneous Bernstein recursion, merged blocks."),
    claim(label="eq3.43/point",
          title="C^n_{0,0}(u) with b_{i,j} = b_j (i + j = n) is the barycentric form "
                "sum B^n_{i,j}(u) b_{i,j} of (3.42)", section=S315, printed="(3.43)",
          where="Iskana točka na krivulji je določena z b^n_00(u)", statement=sp.Eq(CB_N00, BARY_B),
          symbols=NET_UV, strategy=SumIdentity(CB_N00, BARY_B, (u, v)),
          numeric=lambda S: (_nsum(S, lambda jj: nm.binom(S.n, jj) * S.u ** (S.n - jj) * S.v**jj,
                                   0, S.n),) * 2, expect=Verdict.PROVED_GENERAL,
          note="The re-indexing l -> n - l of the closed form at r = n, i = j = 0."),
    claim(label="eq3.43", title="(3.43): barycentric de Casteljau; b_{0,0}^n(u) is the point b(u)",
          section=S315, printed="(3.43)", where="b^r_ij = u b^{r-1}_{i+1,j} + v b^{r-1}_{i,j+1}",
          statement=sp.Symbol(r"\mathbf{b}^r_{i,j}(\mathbf{u})=\sum_{k+l=r}B^r_{k,l}(\mathbf{u})"
                              r"\mathbf{b}_{i+k,j+l},\ "
                              r"\mathbf{b}^n_{0,0}(\mathbf{u})=\mathbf{b}(\mathbf{u})"),
          symbols={n: Natural(0)},
          strategy=Argued(Deduction((f"{KEY}:eq3.43/base", f"{KEY}:eq3.43/step", f"{KEY}:eq3.43/point",
                                     f"{KEY}:eq3.42-corrected"),
                                    "induction on r: the recursion (3.43) started at b^0_ij = b_ij "
                                    "(eq3.43/base) keeps b^r_ij = C^r_ij (eq3.43/step); at r = n, "
                                    "i = j = 0 this is the barycentric form (eq3.43/point), the point b(u) "
                                    "of (3.42) (eq3.42-corrected)"),
                          PerDegree(_b343, "every level r and index j of the recursion equals the "
                                    "barycentric form of the sub-polygon; level n is b(u) (u, v free)",
                                    numeric_pairs(_num_343))), expect=Verdict.PROVED_GENERAL,
          uses=(f"{KEY}:eq3.43/base", f"{KEY}:eq3.43/step", f"{KEY}:eq3.43/point")),
    claim(label="eq3.43/vector-sum",
          title="C^r_{i,j}(-1, 1) with b_{i,j} = b_j is sum binom(r,k) (-1)^(r-k) "
                "b_{j+k}", section=S315, printed="after (3.45)",
          where="Vektorski argumenti ... preme diference", statement=sp.Eq(CB_D, DELTA_J),
          symbols={b: Points(1), n: Natural(0), r_: IndexRange(0, n), j: IndexRange(0, n - r_)},
          strategy=SumIdentity(CB_D, DELTA_J, (), params=(r_, j), param_domain=LinearDomain((r_, j), [r_, j]),
                               grid="domain"),
          numeric=lambda S: (mpmath.fsum(nm.binom(S.r, ll) * (-1) ** ll * nb(S, S.j + S.r - ll)
                                         for ll in range(S.r + 1)),
                             mpmath.fsum(nm.binom(S.r, kk) * (-1) ** (S.r - kk) * nb(S, S.j + kk)
                                         for kk in range(S.r + 1))), expect=Verdict.PROVED_GENERAL),
    claim(label="eq3.43/vector", title="(3.43) at the vector d = (-1, 1) gives forward differences",
          section=S315, printed="after (3.45)", where="b^r_ij(d) = Δ^r b_j",
          statement=sp.Symbol(r"\mathbf{b}^r_{i,j}(\mathbf{d})=\triangle^r\mathbf{b}_j"),
          symbols={n: Natural(0)},
          strategy=Argued(Deduction((f"{KEY}:eq3.43/base", f"{KEY}:eq3.43/step", f"{KEY}:eq3.43/vector-sum",
                                     f"{KEY}:eq3.18"),
                                    "the closed form of (3.43) holds for every (u, v) (eq3.43/base, "
                                    "eq3.43/step), so at d = (-1, 1); there it is sum binom(r,k)(-1)^(r-k) "
                                    "b_{j+k} (eq3.43/vector-sum), which is Delta^r b_j (eq3.18)"),
                          PerDegree(_b343d, "every level of (3.43) with (u, v) = (-1, 1)",
                                    numeric_pairs(_num_343))), expect=Verdict.PROVED_GENERAL),
    claim(label="eq3.44",
          title="(3.44): d/dt b(u(t)) = db/dv - db/du at u(t) = (1 - t, t) (with the chain "
                "rule line before it)", section=S315, printed="(3.44)", where="du/dt = -1, dv/dt = 1",
          statement=sp.Symbol(r"\frac{d}{dt}\mathbf{b}(\mathbf{u}(t))=\frac{\partial\mathbf{b}}{\partial v}"
                              r"-\frac{\partial\mathbf{b}}{\partial u}"), symbols={n: Natural(0)},
          strategy=Argued(SumIdentity(differentiate(BARY.subs({u: 1 - t, v: t}), t),
                                      (differentiate(BARY, v) - differentiate(BARY, u)).subs({u: 1 - t,
                                                                                              v: t}),
                                      (t,)),
                          PerDegree(_b344, "exact differentiation of the barycentric form",
                                    numeric_pairs(_num_344))), expect=Verdict.PROVED_GENERAL,
          note="All n: both sides differentiated summand by summand (exact product and power "
               "rules), compared by the sum algebra. (3.45) defines D_d as this combination and is "
               "not a separate claim."),
    claim(label="eq3.46/partials", title="the partial derivatives of (3.42), term by term", section=S315,
          printed="(3.46)", where="used by (3.46)",
          statement=sp.Eq(sp.Derivative(sp.Function("b")(u, v), u), D_U, evaluate=False),
          symbols={n: Natural(0)},
          strategy=Argued(AllOf((SumIdentity(sp.Derivative(BARY, u), D_U, (u, v), min_n=1,
                                             param_domain=LinearDomain((n,), [n - 1])),
                                 SumIdentity(sp.Derivative(BARY, v), D_V, (u, v), min_n=1,
                                             param_domain=LinearDomain((n,), [n - 1])))),
                          PerDegree(_b346p, "exact differentiation at each n", numeric_pairs(_num_346p),
                                    lo=1)),
          expect=Verdict.PROVED_GENERAL,
          note="Links eq3.46 (written with the term-by-term partial derivatives D_U, D_V) to the "
               "derivatives of (3.42), for all n >= 1."),
    claim(label="eq3.46", title="(3.46) first equality: D_d b(u(t)) = n sum Δb_j B_j^{n-1}(t)", section=S315,
          printed="(3.46)", where="D_d b(u(t)) = n sum Δb_j B_j^{n-1}(t)",
          statement=sp.Eq(D_V - D_U, HODO, evaluate=False), symbols=NET_T1,
          strategy=SumIdentity(D_V - D_U, HODO, (t,), subs={u: 1 - t, v: t}, min_n=1,
                               param_domain=LinearDomain((n,), [n - 1])),
          numeric=lambda S: (mpmath.diff(lambda z: _nsum(S, lambda jj: nm.bernstein(jj, S.n, z),
                                                         0, S.n), S.t),
                             S.n * mpmath.fsum((nb(S, jj + 1) - nb(S, jj))
                                               * nm.bernstein(jj, S.n - 1, S.t)
                                               for jj in range(S.n))), expect=Verdict.PROVED_GENERAL,
          uses=(f"{KEY}:eq3.46/partials",),
          note="D_d b = db/dv - db/du (3.44)-(3.45) with the partial derivatives written term by "
               "term (d/du u^i = i u^{i-1}; eq3.46/partials checks this at fixed n); the numeric "
               "side differentiates the curve itself."),
    claim(label="eq3.46/second", title="(3.46) second equality: = n sum_{i+j=n-1} b^1_ij(d) B_ij^{n-1}(u)",
          section=S315, printed="(3.46)", where="n sum b^1_ij(d) B^{n-1}_ij(u)",
          statement=sp.Eq(HODO, HODO_BARY, evaluate=False), symbols=NET_T1,
          strategy=SumIdentity(HODO_BARY, HODO, (t,), subs={u: 1 - t, v: t}, min_n=1,
                               param_domain=LinearDomain((n,), [n - 1])),
          numeric=lambda S: (S.n * mpmath.fsum((nb(S, jj + 1) - nb(S, jj))
                                               * nm.bernstein(jj, S.n - 1, S.t)
                                               for jj in range(S.n)),
                             S.n * nblossom([nb(S, jj) for jj in range(S.n + 1)],
                                            [(-1, 1)] + [(1 - S.t, S.t)] * (S.n - 1))),
          expect=Verdict.PROVED_GENERAL,
          note="b^1_ij(d) = -b_{i+1,j} + b_{i,j+1} = b_{j+1} - b_j (one step of (3.43) at d)."),
    claim(label="eq3.46/blossom-last",
          title="n b[u^<n-1>, d] with the step at d last: n(-C^{n-1}_{1,0}(u) + "
                "C^{n-1}_{0,1}(u)) = n sum_{i+j=n-1} b^1_ij(d) B^{n-1}_ij(u)", section=S315,
          printed="after (3.46)", where="D_d b[u^<n>] = n b[u^<n-1>, d]",
          statement=sp.Eq(BLOSSOM_LAST, HODO_BARY),
          symbols={n: Natural(1), b: Points(1), u: Real(), v: Real()},
          strategy=SumIdentity(BLOSSOM_LAST, HODO_BARY, (u, v), min_n=1, param_domain=LinearDomain((n,),
                                                                                                   [n - 1])),
          numeric=lambda S: (S.n * nblossom([nb(S, jj) for jj in range(S.n + 1)],
                                            [(S.u, S.v)] * (S.n - 1) + [(-1, 1)]),
                             S.n * nblossom([nb(S, jj) for jj in range(S.n + 1)],
                                            [(-1, 1)] + [(S.u, S.v)] * (S.n - 1))),
          expect=Verdict.PROVED_GENERAL,
          note="n - 1 steps of (3.43) at u leave the two points C^{n-1}_{1,0}(u), C^{n-1}_{0,1}(u) "
               "(eq3.43); the last step at d = (-1, 1) takes their difference. The numeric side "
               "runs the algorithm with the d-step last and first."),
    claim(label="eq3.46/blossom", title="D_d b(u) = n b[u^<n-1>, d]", section=S315, printed="after (3.46)",
          where="D_d b[u^<n>] = n b[u^<n-1>, d]",
          statement=sp.Symbol(r"D_{\mathbf{d}}\mathbf{b}(\mathbf{u})=n"
                               r"\mathbf{b}[\mathbf{u}^{<n-1>},\mathbf{d}]"), symbols={n: Natural(0)},
          strategy=Argued(Deduction((f"{KEY}:eq3.46", f"{KEY}:eq3.46/second", f"{KEY}:eq3.43",
                                     f"{KEY}:eq3.46/blossom-last"),
                                    "D_d b(u(t)) = n sum Δb_j B_j^{n-1}(t) (eq3.46) = n sum_{i+j=n-1} "
                                    "b^1_ij(d) B^{n-1}_ij(u) (eq3.46/second); b[u^<n-1>, d] by the "
                                    "generalized de Casteljau algorithm (n - 1 steps at u, eq3.43, then one "
                                    "at d) is the same sum (eq3.46/blossom-last)"),
                          PerDegree(_b346b, "blossom by de Casteljau with one step at d",
                                    numeric_pairs(_num_347), lo=1)), expect=Verdict.PROVED_GENERAL),
    claim(label="eq3.47/blossom-form",
          title="b[u^<n-r>, d^<r>] (u-steps first) at u = (1-t, t) is "
                "sum_j Delta^r b_j B_j^{n-r}(t)", section=S315, printed="(3.47)",
          where="n - r steps of (3.43) at u, then r steps at d",
          statement=sp.Eq(BLOSSOM_UD.subs({u: 1 - t, v: t}), DELTA_BERN),
          symbols={n: Natural(0), r_: IndexRange(0, n), b: Points(1), t: Interval(0, 1)},
          strategy=SumIdentity(BLOSSOM_UD.subs({u: 1 - t, v: t}), DELTA_BERN, (t,), params=(n, r_),
                               param_domain=LinearDomain((n, r_), [r_, n - r_]), grid="domain"),
          numeric=lambda S: (nblossom([nb(S, jj) for jj in range(S.n + 1)],
                                      [(1 - S.t, S.t)] * (S.n - S.r) + [(-1, 1)] * S.r),
                             mpmath.fsum(nm.binom(S.r, kk) * (-1) ** (S.r - kk) * nb(S, jj + kk)
                                         * nm.bernstein(jj, S.n - S.r, S.t)
                                         for jj in range(S.n - S.r + 1) for kk in range(S.r + 1))),
          expect=Verdict.PROVED_GENERAL,
          note="Left: the closed form of (3.43) for the u-steps, C^{n-r}_{k,r-k}(u), and again for "
               "the d-steps on those points, sum_l binom(r,l)(-1)^l C^{n-r}_{l,r-l}(u), with "
               "b_{i,j} = b_j; the two double sums are matched whole (inner index reflected, "
               "l = r - k)."),
    claim(label="eq3.47", title="(3.47): D_d^r b(u) = n!/(n-r)! b[u^<n-r>, d^<r>]", section=S315,
          printed="(3.47)", where="Z nadaljnim odvajanjem",
          statement=sp.Symbol(r"D^r_{\mathbf{d}}\mathbf{b}(\mathbf{u})=\frac{n!}"
                               r"{(n-r)!}\mathbf{b}[\mathbf{u}^{<n-r>},"
                               r"\mathbf{d}^{<r>}]"), symbols={n: Natural(0)},
          strategy=Argued(Deduction((f"{KEY}:eq3.44", f"{KEY}:eq3.17", f"{KEY}:eq3.43",
                                     f"{KEY}:eq3.47/blossom-form"),
                                    "along u(t) = (1-t, t), D_d = d/dt ((3.44)-(3.45), applied r times: each "
                                    "D_d^k b is again a polynomial of the form (3.42)), so D_d^r b(u(t)) = "
                                    "d^r/dt^r b(t) = n!/(n-r)! sum Delta^r b_j B_j^{n-r}(t) (3.17); "
                                    "b[u^<n-r>, d^<r>] by the generalized de Casteljau algorithm (eq3.43 for "
                                    "the u-steps and for the d-steps) is that sum (eq3.47/blossom-form)"),
                          PerDegree(_b347, "r = 0..n, u, v free; also d^r/dt^r b(t) on u = (1-t, t)",
                                    numeric_pairs(_num_347))), expect=Verdict.PROVED_GENERAL,
          note="General on the line u + v = 1 (the text's setting u = u(t)); the exact check at "
               "each fixed n takes u, v free."),
    claim(label="eq3.47/order", title="the order of the d-steps and u-steps does not matter", section=S315,
          printed="after (3.47)", where="Vrstni red izvajanja korakov ni pomemben",
          statement=sp.Symbol(r"\mathbf{b}[\mathbf{u}^{<n-r>},\mathbf{d}^{<r>}]\ \text{symmetric}"),
          symbols={n: Natural(0)},
          strategy=PerDegree(_b347o, "d-steps first, last, interleaved", numeric_pairs(_num_347o)),
          expect=Verdict.PROVED_FIXED),
    claim(label="euler", title="Euler's equation: D_u^r b(u) = n!/(n-r)! b[u^<n>]", section=S315,
          printed="after (3.47)", where="Eulerjevo enačbo",
          statement=sp.Symbol(r"D^r_{\mathbf{u}}\mathbf{b}(\mathbf{u})=\frac{n!}{(n-r)!}"
                              r"\mathbf{b}[\mathbf{u}^{<n>}]"), symbols={n: Natural(0)},
          strategy=PerDegree(_b_euler, "r-th derivative along a fixed d, then d = u",
                             numeric_pairs(_num_euler)),
          expect=Verdict.PROVED_FIXED,
          note="D^r_d taken with d constant, then d := u (the text's 'formally insert d = u')."),
]
