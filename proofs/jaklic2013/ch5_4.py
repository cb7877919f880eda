"""jaklic2013 §5.4: Bernstein polynomials."""

from __future__ import annotations

import random
from math import factorial
from typing import Any

import mpmath
import sympy as sp

from casteljau.model.claim import Claim, IndexRange, Kind, Natural, Real, Verdict
from casteljau.numeric import triangular as tr
from casteljau.strategies.core import SumIdentity, TermIdentity
from casteljau.strategies.per_degree import PerDegree
from casteljau.strategies.rational import Argued, Deduction
from casteljau.strategies.triangular import (
    keys,
    sB,
    sbez,
    slevels,
    snet,
)
from casteljau.symbolic.linear import LinearDomain

from .ch5_common import (
    HOM,
    NAT,
    PATCH,
    S54,
    U3,
    check_all,
    eq,
    nbary,
    nbern_sum,
    nnet,
    sym,
    tri_bern,
    tri_bern_times,
)
from .common import KEY, b, claim, i, j, n, r, u, v, w

# == 5.4 Bernstein polynomials ==============================================================

TRI = LinearDomain((n, i, j), [i, j, n - i - j])
fa = sp.factorial
kk = n - i - j
BFACT = fa(n) / (fa(i) * fa(j) * fa(kk)) * u**i * v**j * w**kk  # (5.8) as printed
I1 = LinearDomain((n, i, j), [i - 1, j, n - i - j])
I111 = LinearDomain((n, i, j), [i - 1, j - 1, n - i - j - 1])
STEP2_L = (
    fa(n - 1) / (fa(i - 1) * fa(j) * fa(kk))
    + fa(n - 1) / (fa(i) * fa(j - 1) * fa(kk))
    + fa(n - 1) / (fa(i) * fa(j) * fa(kk - 1))
)

i1, i2, i3, j1, j2 = sp.symbols("i1 i2 i3 j1 j2", integer=True)
MPAR = (r, i1, i2, i3)
MDOM = LinearDomain(MPAR, list(MPAR))


def sum_j(term: sp.Expr, m: Any) -> sp.Sum:
    """sum over |j| = m, j = (j1, j2, m - j1 - j2)."""
    return sp.Sum(sp.Sum(term, (j2, 0, m - j1)), (j1, 0, m))


def b_shift(a: Any, c: Any, g: Any) -> sp.Indexed:
    """b_{i + (a, c, g)} for the multi-index i = (i1, i2, i3)."""
    return b[i1 + a, i2 + c, i3 + g]


TH18_L2 = (
    u * sum_j(b_shift(j1 + 1, j2, r - j1 - j2) * tri_bern(r, j1, j2), r)
    + v * sum_j(b_shift(j1, j2 + 1, r - j1 - j2) * tri_bern(r, j1, j2), r)
    + w * sum_j(b_shift(j1, j2, r - j1 - j2 + 1) * tri_bern(r, j1, j2), r)
)
_pt = b_shift(j1, j2, r + 1 - j1 - j2)
TH18_L3 = sum_j(_pt * tri_bern_times(0, r, j1 - 1, j2) + _pt * tri_bern_times(1, r, j1, j2 - 1)
                + _pt * tri_bern_times(2, r, j1, j2), r + 1)
TH18_L4 = sum_j(_pt * tri_bern(r + 1, j1, j2), r + 1)
TH18_BASE = SumIdentity(
    sum_j(b_shift(j1, j2, -j1 - j2) * tri_bern(0, j1, j2), 0),
    b[i1, i2, i3],
    HOM,
    params=(i1, i2, i3),
    param_domain=LinearDomain((i1, i2, i3), [i1, i2, i3]),
)
TH18_S3 = SumIdentity(TH18_L2, TH18_L3, HOM, params=MPAR, param_domain=MDOM, nonzero=HOM)
TH18_S4 = SumIdentity(TH18_L3, TH18_L4, HOM, params=MPAR, param_domain=MDOM, nonzero=HOM)
TRI1 = LinearDomain((n, i, j), [i, j, n - i - j, n - 1])
THM17 = TermIdentity(
    tri_bern(n, i, j),
    u * tri_bern(n - 1, i - 1, j) + v * tri_bern(n - 1, i, j - 1) + w * tri_bern(n - 1, i, j),
    TRI1,
    HOM,
    nonzero=HOM,
)
THM18_PREMISES = (f"{KEY}:thm18/base", f"{KEY}:thm18/step3", f"{KEY}:thm18/step4", f"{KEY}:thm17")
THM18_ARG = (
    "Induction on r. r = 0: b_i^0 = b_i (thm18/base). Step: by (5.4) b_i^{r+1} = u b^r_{i+e1} "
    "+ v b^r_{i+e2} + w b^r_{i+e3}; inserting the hypothesis gives line 2, which equals "
    "line 3 (thm18/step3: re-indexing, zero convention) and line 4 (thm18/step4, which is "
    "(5.9) coefficientwise). All identities hold for independent u, v, w."
)


def _b_thm18(deg: int) -> list:
    net = snet(deg)
    out = []
    for rr in range(deg + 1):
        lev = slevels(net, [U3] * rr)[rr]
        for key in keys(deg - rr):
            rhs = sp.Add(
                *[net[tuple(a + c for a, c in zip(key, jj, strict=True))] * sB(jj, U3) for jj in keys(rr)]
            )
            out.append((lev[key], sp.expand(rhs)))
    return out


def _n_thm18(rng: random.Random) -> list:
    deg = rng.randint(0, 6)
    net = nnet(rng, deg)
    uu = nbary(rng)
    levels = tr.tri_casteljau(net, uu, all_levels=True)
    out = []
    for rr in range(deg + 1):
        for key in tr.multi_indices(deg - rr):
            sub = {jj: net[tuple(a + c for a, c in zip(key, jj, strict=True))] for jj in tr.multi_indices(rr)}
            out.append((levels[rr][key], nbern_sum(sub, uu)))
    return out


def _b_511(deg: int) -> list:
    net = snet(deg)
    return [(slevels(net, [U3] * deg)[deg][(0, 0, 0)], sbez(net, U3))]


def _n_511(rng: random.Random) -> list:
    deg = rng.randint(0, 7)
    net = nnet(rng, deg)
    uu = nbary(rng)
    return [(tr.tri_casteljau(net, uu), nbern_sum(net, uu)), (tr.tri_bezier(net, uu), nbern_sum(net, uu))]


def _b_512(deg: int) -> list:
    net = snet(deg)
    out = []
    for rr in range(deg + 1):
        lev = slevels(net, [U3] * rr)[rr]
        out.append((sbez(net, U3), sp.expand(sp.Add(*[lev[key] * sB(key, U3) for key in keys(deg - rr)]))))
    return out


def _n_512(rng: random.Random) -> list:
    deg = rng.randint(0, 6)
    net = nnet(rng, deg)
    uu = nbary(rng)
    levels = tr.tri_casteljau(net, uu, all_levels=True)
    return [(nbern_sum(net, uu), nbern_sum(levels[rr], uu)) for rr in range(deg + 1)]


def _n_b(S: Any) -> tuple:
    return (
        tr.tri_bernstein3((S.i, S.j, S.n - S.i - S.j), (S.u, S.v, S.w)),
        mpmath.mpf(factorial(S.n))
        / (factorial(S.i) * factorial(S.j) * factorial(S.n - S.i - S.j))
        * S.u**S.i
        * S.v**S.j
        * S.w ** (S.n - S.i - S.j),
    )


def _TB_num(m: int, a: int, c: int, U: tuple) -> Any:
    return tr.tri_bernstein3((a, c, m - a - c), U)


IJ = {n: Natural(0), i: IndexRange(0, n), j: IndexRange(0, n - i), u: Real(), v: Real(), w: Real()}


def _n_thm17(S: Any) -> tuple:
    U = (S.u, S.v, S.w)
    return (
        _TB_num(S.n, S.i, S.j, U),
        S.u * _TB_num(S.n - 1, S.i - 1, S.j, U)
        + S.v * _TB_num(S.n - 1, S.i, S.j - 1, U)
        + S.w * _TB_num(S.n - 1, S.i, S.j, U),
    )


def _b_thm17(deg: int) -> list:
    return [
        (
            sB(key, U3),
            sp.expand(
                u * sB((key[0] - 1, key[1], key[2]), U3)
                + v * sB((key[0], key[1] - 1, key[2]), U3)
                + w * sB((key[0], key[1], key[2] - 1), U3)
            ),
        )
        for key in keys(deg)
    ]


def _nf(x: int) -> mpmath.mpf:
    return mpmath.mpf(factorial(x))


def _n_step1(S: Any) -> tuple:
    nn, a, c = S.n, S.i, S.j
    U = (S.u, S.v, S.w)
    if a < 1:
        return mpmath.mpf(0), mpmath.mpf(0)
    return (
        S.u * _TB_num(nn - 1, a - 1, c, U),
        _nf(nn - 1) / (_nf(a - 1) * _nf(c) * _nf(nn - a - c)) * S.u**a * S.v**c * S.w ** (nn - a - c),
    )


def _step2_val(nn: int, a: int, c: int) -> tuple:
    k_ = nn - a - c
    lhs = (
        _nf(nn - 1) / (_nf(a - 1) * _nf(c) * _nf(k_))
        + _nf(nn - 1) / (_nf(a) * _nf(c - 1) * _nf(k_))
        + _nf(nn - 1) / (_nf(a) * _nf(c) * _nf(k_ - 1))
    )
    return lhs, _nf(nn) / (_nf(a) * _nf(c) * _nf(k_))


IJ111 = {n: Natural(3), i: IndexRange(1, n - 2), j: IndexRange(1, n - i - 1)}


def _n_step2(S: Any) -> tuple:
    return _step2_val(S.n, S.i, S.j)


def _n_step3(S: Any) -> tuple:
    lhs, _ = _step2_val(S.n, S.i, S.j)
    return lhs * _nf(S.i) * _nf(S.j) * _nf(S.n - S.i - S.j) / _nf(S.n - 1), mpmath.mpf(S.n)


BPRINT = sym(r"B^n_{\mathbf{i}}(\mathbf{u})")
CLAIMS: list[Claim] = [
    claim(label="eq5.8",
          title="(5.8): B_i^n(u) = n!/(i! j! k!) u^i v^j w^k (encoded with binomials and the zero "
                "convention)",
          section=S54, printed="(5.8)", where="Bernstein polynomials of two variables", kind=Kind.DEFINITION,
          statement=eq(BFACT, tri_bern(n, i, j)), symbols=IJ,
          strategy=TermIdentity(BFACT, tri_bern(n, i, j), TRI, HOM), numeric=_n_b,
          expect=Verdict.PROVED_GENERAL,
          note="A definition: proved that the printed multinomial form equals the encoding "
               "binom(n, i) binom(n-i, j) u^i v^j w^(n-i-j) used by the general proofs on "
               "i, j, k >= 0; B := 0 for a negative index is the zero convention of binom."),
    claim(label="thm17",
          title="Izrek 17 (5.9): B_i^n = u B^{n-1}_{i-e1} + v B^{n-1}_{i-e2} + w B^{n-1}_{i-e3}", section=S54,
          printed="Izrek 17, (5.9)", where="recursion of the Bernstein polynomials",
          statement=eq(tri_bern(n, i, j),
                       u * tri_bern(n - 1, i - 1, j) + v * tri_bern(n - 1, i, j - 1) + w * tri_bern(n - 1, i,
                                                                                                    j)),
          symbols={**IJ, n: Natural(1)},
          strategy=Argued(THM17, PerDegree(_b_thm17, "every multi-index", lo=1)), numeric=_n_thm17,
          expect=Verdict.PROVED_GENERAL, uses=(f"{KEY}:eq5.8", f"{KEY}:thm17/step2"),
          note="For all n >= 1 (B^{n-1} needs n >= 1; at n = 0 the right side is 0) and i + j + k = n "
               "(k = n - i - j), boundary cases split; u, v, w "
               "independent and declared nonzero for the power rewrites -- both sides are "
               "polynomials, so the identity extends to u, v, w = 0."),
    claim(label="thm17/step1",
          title="Proof of Izrek 17: u B^{n-1}_{i-e1} = (n-1)!/((i-1)! j! k!) u^i v^j w^k", section=S54,
          printed="proof of Izrek 17", where="first display",
          statement=eq(u * tri_bern(n - 1, i - 1, j),
                       fa(n - 1) / (fa(i - 1) * fa(j) * fa(kk)) * u**i * v**j * w**kk),
          symbols={
                      n: Natural(1),
                      i: IndexRange(1, n),
                      j: IndexRange(0, n - i),
                      u: Real(),
                      v: Real(),
                      w: Real(),
                  },
          strategy=TermIdentity(
                       u * tri_bern(n - 1, i - 1, j),
                       fa(n - 1) / (fa(i - 1) * fa(j) * fa(kk)) * u**i * v**j * w**kk,
                       I1,
                       HOM,
                       nonzero=HOM,
                   ), numeric=_n_step1, expect=Verdict.PROVED_GENERAL,
          note="On i >= 1 (where (i-1)! is defined); for i = 0 the left side is 0 by (5.8)."),
    claim(label="thm17/step2",
          title="Proof of Izrek 17: (n-1)!/((i-1)!j!k!) + (n-1)!/(i!(j-1)!k!) + (n-1)!/(i!j!(k-1)!) = "
                "n!/(i!j!k!)",
          section=S54, printed="proof of Izrek 17", where="second display",
          statement=eq(STEP2_L, fa(n) / (fa(i) * fa(j) * fa(kk))), symbols=IJ111,
          strategy=TermIdentity(STEP2_L, fa(n) / (fa(i) * fa(j) * fa(kk)), I111), numeric=_n_step2,
          expect=Verdict.PROVED_GENERAL,
          note="On i, j, k >= 1 where every factorial is defined; an index 0 drops its term "
               "(zero convention), which thm17 covers with its boundary cases."),
    claim(label="thm17/step3",
          title="Proof of Izrek 17: multiplying by i! j! k!/(n-1)! and using i + j + k = n", section=S54,
          printed="proof of Izrek 17", where="Pomnožimo enačbo z i j k",
          statement=eq(STEP2_L * fa(i) * fa(j) * fa(kk) / fa(n - 1), n), symbols=IJ111,
          strategy=TermIdentity(STEP2_L * fa(i) * fa(j) * fa(kk) / fa(n - 1), n, I111), numeric=_n_step3,
          expect=Verdict.PROVED_GENERAL,
          note="The extraction prints the multiplier as 'i j k'; the factorial quotients cancel to "
               "i + j + k only with i! j! k!/(n-1)!, which is encoded (the step is an instruction, "
               "not a formula)."),
    claim(label="thm18/base", title="Proof of Izrek 18, r = 0: sum_{|j|=0} b_{i+j} B^0_j = b_i", section=S54,
          printed="proof of Izrek 18", where="induction base",
          statement=eq(sum_j(b_shift(j1, j2, -j1 - j2) * tri_bern(0, j1, j2), 0), b[i1, i2, i3]), symbols={},
          strategy=TH18_BASE, numeric=lambda S: (mpmath.mpf(1), mpmath.mpf(1)), expect=Verdict.PROVED_GENERAL,
          note="Trivial base case; numeric encoding: the one-term sum (nothing to evaluate)."),
    claim(label="thm18/step3",
          title="Proof of Izrek 18, line 2 = line 3: u sum_{|j|=r} b_{i+j+e1} B^r_j + ... = "
                "sum_{|j|=r+1} (u b_{i+j} B^r_{j-e1} + v b_{i+j} B^r_{j-e2} + w b_{i+j} B^r_{j-e3})",
          section=S54, printed="proof of Izrek 18", where="lines 2-3", statement=eq(TH18_L2, TH18_L3),
          symbols={}, strategy=TH18_S3, numeric=lambda S: (mpmath.mpf(1), mpmath.mpf(1)),
          expect=Verdict.PROVED_GENERAL,
          note="Index shifts j + e_m -> j; the terms with j_m = 0 vanish (zero convention). The "
               "numeric side of this step is covered by thm18."),
    claim(label="thm18/step4",
          title="Proof of Izrek 18, line 3 = line 4: = sum_{|j|=r+1} b_{i+j} B^{r+1}_j (by (5.9))",
          section=S54, printed="proof of Izrek 18", where="lines 3-4", statement=eq(TH18_L3, TH18_L4),
          symbols={}, strategy=TH18_S4, numeric=lambda S: (mpmath.mpf(1), mpmath.mpf(1)),
          expect=Verdict.PROVED_GENERAL, uses=(f"{KEY}:thm17",),
          note="Three blocks over the same point merged; the coefficient identity is (5.9)."),
    claim(label="thm18", title="Izrek 18 (5.10): b_i^r(u) = sum_{|j|=r} b_{i+j} B_j^r(u), |i| = n - r",
          section=S54, printed="Izrek 18, (5.10)", where="intermediate points in Bernstein form",
          statement=eq(
                        sym(r"\mathbf{b}^r_{\mathbf{i}}(\mathbf{u})"),
                        sym(
                            r"\sum_{|\mathbf{j}|=r}\mathbf{b}_{\mathbf{i}+"
                            r"\mathbf{j}}B^r_{\mathbf{j}}(\mathbf{u})"
                        ),
                    ), symbols=dict(NAT),
          strategy=Argued(Deduction(THM18_PREMISES, THM18_ARG), PerDegree(_b_thm18, "all r, i",
                                                                          check_all(_n_thm18))),
          expect=Verdict.PROVED_GENERAL,
          uses=(f"{KEY}:thm18/base", f"{KEY}:thm18/step3", f"{KEY}:thm18/step4", f"{KEY}:thm17")),
    claim(label="eq5.11", title="(5.11): b^n(u) = b_0^n(u) = sum_{|j|=n} b_j B_j^n(u)", section=S54,
          printed="(5.11)", where="r = n in Izrek 18",
          statement=eq(sym(r"\mathbf{b}^n_{\mathbf{0}}(\mathbf{u})"), PATCH), symbols=dict(NAT),
          strategy=Argued(
                       Deduction((f"{KEY}:thm18",), "Izrek 18 at r = n, i = 0."),
                       PerDegree(_b_511, "b_0^n against the Bernstein sum", check_all(_n_511)),
                   ), expect=Verdict.PROVED_GENERAL, uses=(f"{KEY}:thm18",)),
    claim(label="eq5.12", title="(5.12): b^n(u) = sum_{|j|=n-r} b_j^r(u) B_j^{n-r}(u), 0 <= r <= n",
          section=S54, printed="(5.12)", where="patch from the intermediate points",
          statement=eq(
                        sym(r"\mathbf{b}^n(\mathbf{u})"),
                        sym(
                            r"\sum_{|\mathbf{j}|=n-r}\mathbf{b}^r_{\mathbf{j}}(\mathbf{u})"
                            r"B^{n-r}_{\mathbf{j}}(\mathbf{u})"
                        ),
                    ), symbols=dict(NAT),
          strategy=Argued(
                       Deduction(
                           (f"{KEY}:thm18", f"{KEY}:eq5.11"),
                           "By (5.4) the levels r..n of the scheme of the net b are the levels "
                           "0..n-r of the scheme of the net {b_j^r(u)}; (5.11) (Izrek 18 at r = n) for that "
                           "net of degree n - r, proved for independent points and hence for any points, "
                           "gives the claim.",
                       ),
                       PerDegree(_b_512, "every r", check_all(_n_512)),
                   ), expect=Verdict.PROVED_GENERAL, uses=(f"{KEY}:thm18", f"{KEY}:eq5.11")),
]
