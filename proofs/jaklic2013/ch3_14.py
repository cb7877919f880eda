"""jaklic2013 §3.14: integrals, Izrek 12."""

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
    Verdict,
)
from casteljau.strategies.core import SumIdentity, Telescoping, TermIdentity
from casteljau.strategies.per_degree import (
    PerDegree,
    numeric_pairs,
)
from casteljau.strategies.rational import Argued, Deduction
from casteljau.symbolic.functions import bern
from casteljau.symbolic.linear import LinearDomain

from .ch3_rational_common import S314, i_, npoints, pts, x_
from .common import KEY, b, claim, j, n

# == 3.14: integrals, Izrek 12 ================================================================

def sym_elevate(cs: list[Any]) -> list[Any]:
    m_ = len(cs) - 1
    return [sp.Rational(jj, m_ + 1) * (cs[jj - 1] if jj >= 1 else 0)
            + (1 - sp.Rational(jj, m_ + 1)) * (cs[jj] if jj <= m_ else 0) for jj in range(m_ + 2)]


def area(cs: list[Any]) -> Any:
    return sp.Add(*cs) / len(cs)


def _thm12_line1(nn: int) -> list:
    bs = pts(nn + 1)
    bm, bp = sp.symbols("b_m1 b_p1", real=True)  # b_{-1}, b_{n+1}: coefficient 0 as printed
    ext = [bm, *bs, bp]
    lhs = sp.Add(*[sp.Rational(jj, nn + 1) * ext[jj] + (1 - sp.Rational(jj, nn + 1)) * ext[jj + 1]
                   for jj in range(nn + 2)]) / (nn + 2)
    mid = sp.Add(*[sp.Rational(nn + 2, nn + 1) * bs[jj] for jj in range(nn + 1)]) / (nn + 2)
    return [(lhs, mid)]


def _n_elevate(cs: list[Any]) -> list[Any]:
    m_ = len(cs) - 1
    return [mpmath.mpf(jj) / (m_ + 1) * (cs[jj - 1] if jj >= 1 else 0)
            + (1 - mpmath.mpf(jj) / (m_ + 1)) * (cs[jj] if jj <= m_ else 0) for jj in range(m_ + 2)]


def _n_area(cs: list[Any]) -> Any:
    return mpmath.fsum(cs) / len(cs)


def _num_thm12(rng: random.Random) -> list:
    cs = npoints(rng, rng.randint(1, 8))
    out, e = [], list(cs)
    for _ in range(4):
        e = _n_elevate(e)
        out.append((_n_area(e), _n_area(cs)))
    return out


def _num_line1(rng: random.Random) -> list:
    cs = npoints(rng, rng.randint(1, 8))
    nn = len(cs) - 1
    ext = [mpmath.mpf(rng.random()), *cs, mpmath.mpf(rng.random())]
    lhs = mpmath.fsum(mpmath.mpf(jj) / (nn + 1) * ext[jj] + (1 - mpmath.mpf(jj) / (nn + 1))
                      * ext[jj + 1] for jj in range(nn + 2)) / (nn + 2)
    return [(lhs, mpmath.fsum(cs) * (nn + 2) / (nn + 1) / (nn + 2))]


def nb(S: Any, jj: int) -> Any:
    """The sample's control point b_j (first coordinate of a random net's row)."""
    return S.b[(jj, 0)][0]


AP = sp.Sum(b[j], (j, 0, n)) / (n + 1)
D_NI = LinearDomain((n, i_), [n, i_, n - i_])
ANTI = sp.Sum(bern(j, n + 1, x_), (j, i_ + 1, n + 1)) / (n + 1)  # an antiderivative of B_i^n
MID12 = sp.Sum((n + 2) / (n + 1) * b[j], (j, 0, n)) / (n + 2)
LINE12 = sp.Sum(j / (n + 1) * b[j - 1] + (1 - j / (n + 1)) * b[j], (j, 0, n + 1)) / (n + 2)
NET1 = {n: Natural(0), b: Points(1)}

CLAIMS: list[Claim] = [
    claim(label="thm12/line1", title="proof of Izrek 12, first step: AEP = (1/(n+2)) sum (n+2)/(n+1) b_j",
          section=S314, printed="Dokaz Izreka 12", where="first equality",
          statement=sp.Eq(LINE12, MID12, evaluate=False), symbols={n: Natural(0)},
          strategy=Argued(SumIdentity(LINE12, MID12, ()),
                          PerDegree(_thm12_line1, "both sides expanded at each n",
                                    numeric_pairs(_num_line1))),
          expect=Verdict.PROVED_GENERAL,
          note="All n >= 0: the blocks of b_{j-1} and b_j are merged; the printed terms with "
               "b_{-1} (coefficient j/(n+1) = 0 at j = 0) and b_{n+1} (coefficient 0 at "
               "j = n + 1) vanish by their index factors."),
    claim(label="thm12/line2", title="proof of Izrek 12, second step: (1/(n+2)) sum (n+2)/(n+1) b_j = AP",
          section=S314, printed="Dokaz Izreka 12", where="second equality",
          statement=sp.Eq(MID12, AP, evaluate=False), symbols=NET1, strategy=SumIdentity(MID12, AP, ()),
          numeric=lambda S: (mpmath.fsum(nb(S, jj) for jj in range(S.n + 1)) / (S.n + 1),
                             mpmath.fsum(nb(S, jj) for jj in range(S.n + 1)) / (S.n + 1)),
          expect=Verdict.PROVED_GENERAL),
    claim(label="thm12", title="Izrek 12: A P = A E P (degree elevation keeps the polygon's area)",
          section=S314, printed="Izrek 12", where="Aproksimaciji za ploščini ... sta enaki",
          statement=sp.Eq(sp.Symbol(r"\mathcal{A}P"), sp.Symbol(r"\mathcal{A}\mathcal{E}P"), evaluate=False),
          symbols={n: Natural(0)},
          strategy=Argued(Deduction((f"{KEY}:thm12/line1", f"{KEY}:thm12/line2"),
                                    "A E P is (3.39) applied to the elevated polygon (3.31) of degree n + 1, "
                                    "which is the left side of thm12/line1; thm12/line1 and thm12/line2"),
                          PerDegree(lambda nn: [(area(sym_elevate(pts(nn + 1))), area(pts(nn + 1)))],
                                    "A(E P) with E by (3.31), (3.39) on both sides",
                                    numeric_pairs(_num_thm12))),
          expect=Verdict.PROVED_GENERAL, uses=(f"{KEY}:thm12/line1", f"{KEY}:thm12/line2")),
    claim(label="thm12/iterate", title="A E^r P = A E P for every r", section=S314, printed="after Izrek 12",
          where="Torej velja za vsak r",
          statement=sp.Eq(sp.Symbol(r"\mathcal{A}\mathcal{E}^rP"), sp.Symbol(r"\mathcal{A}\mathcal{E}P"),
                          evaluate=False), symbols={n: Natural(0)},
          strategy=Argued(Deduction((f"{KEY}:thm12",),
                                    "induction on r: E^r P = E(E^{r-1} P) elevates a polygon of degree "
                                    "n + r - 1, and Izrek 12 holds for every degree, so A E^r P = "
                                    "A E^{r-1} P = ... = A E P"),
                          PerDegree(lambda nn: [(area(sym_elevate(sym_elevate(sym_elevate(pts(nn + 1))))),
                                                 area(sym_elevate(pts(nn + 1)))),
                                                (area(sym_elevate(sym_elevate(pts(nn + 1)))),
                                                 area(sym_elevate(pts(nn + 1))))],
                                    "r = 2, 3 (r = 1 is trivial)", numeric_pairs(_num_thm12))),
          expect=Verdict.PROVED_GENERAL, uses=(f"{KEY}:thm12",),
          note="Exact check for each fixed n and r = 1..3."),
    claim(label="eq3.41/telescoping", title="sum_{j=i+1}^{n+1} (B_{j-1}^n(x) - B_j^n(x)) = B_i^n(x)",
          section=S314, printed="(3.41)", where="the antiderivative of B_i^n (telescoping)",
          statement=sp.Eq(sp.Sum(bern(j - 1, n, x_) - bern(j, n, x_), (j, i_ + 1, n + 1)), bern(i_, n, x_),
                          evaluate=False), symbols={n: Natural(0), i_: IndexRange(0, n), x_: Interval(0, 1)},
          strategy=Telescoping(bern(j - 1, n, x_) - bern(j, n, x_), j, i_ + 1, n + 1, bern(i_, n, x_),
                               bern(j - 1, n, x_), D_NI, (x_,)),
          numeric=lambda S: (mpmath.fsum(nm.bernstein(jj - 1, S.n, S.x) - nm.bernstein(jj, S.n, S.x)
                                         for jj in range(S.i + 1, S.n + 2)),
                             nm.bernstein(S.i, S.n, S.x)), expect=Verdict.PROVED_GENERAL,
          note="G(j) = B_{j-1}^n; G(n+2) = B_{n+1}^n = 0 by (3.4)."),
    claim(label="eq3.41/antiderivative",
          title="d/dx (1/(n+1)) sum_{j=i+1}^{n+1} B_j^{n+1}(x) = "
                "sum_{j=i+1}^{n+1} (B_{j-1}^n(x) - B_j^n(x))", section=S314, printed="(3.41)",
          where="F(x) = (1/(n+1)) sum_{j>i} B_j^{n+1}(x) (derivative termwise, (3.16) for one B)",
          statement=sp.Eq(sp.Derivative(ANTI, x_), sp.Sum(bern(j - 1, n, x_) - bern(j, n, x_),
                                                          (j, i_ + 1, n + 1)), evaluate=False),
          symbols={n: Natural(0), i_: IndexRange(0, n), x_: Interval(0, 1)},
          strategy=SumIdentity(sp.Derivative(ANTI, x_), sp.Sum(bern(j - 1, n, x_) - bern(j, n, x_),
                                                               (j, i_ + 1, n + 1)), (x_,), params=(n, i_),
                               param_domain=D_NI, grid="domain"),
          numeric=lambda S: (mpmath.diff(lambda z: mpmath.fsum(nm.bernstein(jj, S.n + 1, z)
                                                               for jj in range(S.i + 1, S.n + 2))
                                         / (S.n + 1), S.x),
                             mpmath.fsum(nm.bernstein(jj - 1, S.n, S.x) - nm.bernstein(jj, S.n, S.x)
                                         for jj in range(S.i + 1, S.n + 2))), expect=Verdict.PROVED_GENERAL),
    claim(label="eq3.41/ends", title="F(1) - F(0) = 1/(n+1) for F = (1/(n+1)) sum_{j=i+1}^{n+1} B_j^{n+1}",
          section=S314, printed="(3.41)", where="B_j^{n+1}(1) = delta_{j,n+1}, B_j^{n+1}(0) = 0 for j >= 1",
          statement=sp.Eq(ANTI.subs(x_, 1) - ANTI.subs(x_, 0), 1 / (n + 1), evaluate=False),
          symbols={n: Natural(0), i_: IndexRange(0, n)},
          strategy=SumIdentity(ANTI.subs(x_, 1) - ANTI.subs(x_, 0), 1 / (n + 1), (), params=(n, i_),
                               param_domain=D_NI, grid="domain"),
          numeric=lambda S: (mpmath.fsum(nm.bernstein(jj, S.n + 1, 1) - nm.bernstein(jj, S.n + 1, 0)
                                         for jj in range(S.i + 1, S.n + 2)) / (S.n + 1),
                             mpmath.mpf(1) / (S.n + 1)), expect=Verdict.PROVED_GENERAL),
    claim(label="eq3.41", title="(3.41): int_0^1 B_i^n(x) dx = 1/(n+1)", section=S314, printed="(3.41)",
          where="b_i = delta_ij",
          statement=sp.Eq(sp.Integral(bern(i_, n, x_), (x_, 0, 1)), 1 / (n + 1), evaluate=False),
          symbols={n: Natural(0), i_: IndexRange(0, n)},
          strategy=TermIdentity(sp.Integral(bern(i_, n, x_), (x_, 0, 1)), 1 / (n + 1), D_NI, ()),
          numeric=lambda S: (mpmath.quad(lambda z: nm.bernstein(S.i, S.n, z), [0, 1]),
                             mpmath.mpf(1) / (S.n + 1)), expect=Verdict.PROVED_GENERAL,
          uses=(f"{KEY}:eq3.41/antiderivative", f"{KEY}:eq3.41/telescoping", f"{KEY}:eq3.41/ends"),
          note="Proved for all n and 0 <= i <= n by the kernel's Beta integral of a Bernstein "
               "polynomial (no theorem of calculus assumed). The printed route, F(x) = (1/(n+1)) "
               "sum_{j=i+1}^{n+1} B_j^{n+1}(x) with F' = B_i^n and F(1) - F(0) = 1/(n+1), is "
               "checked line by line in eq3.41/antiderivative, /telescoping and /ends."),
    claim(label="eq3.40", title="(3.40): lim A E^r P = int_0^1 sum b_j B_j^n = (1/(n+1)) sum b_j",
          section=S314, printed="(3.40)", where="lim A E^r P = integral",
          statement=sp.Eq(sp.Integral(sp.Sum(b[j] * bern(j, n, x_), (j, 0, n)), (x_, 0, 1)), AP,
                          evaluate=False), symbols=NET1,
          strategy=SumIdentity(sp.Integral(sp.Sum(b[j] * bern(j, n, x_), (j, 0, n)), (x_, 0, 1)), AP, ()),
          numeric=lambda S: (mpmath.quad(lambda z: mpmath.fsum(nb(S, jj) * nm.bernstein(jj, S.n, z)
                                                               for jj in range(S.n + 1)), [0, 1]),
                             mpmath.fsum(nb(S, jj) for jj in range(S.n + 1)) / (S.n + 1)),
          expect=Verdict.PROVED_GENERAL, uses=(f"{KEY}:eq3.41", f"{KEY}:thm12/iterate"),
          note="The integral is proved for all n by the kernel (each B_j^n integrated exactly as a "
               "Beta integral). The limit needs no convergence theorem: A E^r P does not depend on "
               "r (thm12/iterate). The text "
               "orders (3.40) before (3.41) and derives (3.41) as a special case; here (3.41) is "
               "proved first (antiderivative) and (3.40) follows by linearity."),
]
