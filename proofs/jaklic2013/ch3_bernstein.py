"""jaklic2013 Poglavje 3, §3.1-3.4: the Bernstein basis, Izrek 3-5, de Casteljau, symmetry,
derivatives ((3.16)-(3.20), with (3.17) by induction on r).

Claims, in the order of this module: ``eq3.1``, ``thm3``, ``thm3/line2``, ``thm3/line3``,
``thm4/base``, ``thm4/step``, ``thm4``, ``thm5/base``, ``thm5/step``, ``thm5``, ``eq3.12``,
``eq3.13``, ``eq3.14``, ``eq3.3``, ``thm4/nonneg``, ``bezier/convex-hull``,
``bezier/affine-invariance``, ``bezier/ends/0``, ``bezier/ends/1``, ``eq3.15/line2``, ``eq3.15``,
``dB/line1``, ``dB/line2``, ``dB/roots`` (as printed: refuted), ``dB/roots-ends``,
``dB/roots-corrected``, ``bezier/max/factor``, ``bezier/max``, ``dB34/line2``, ``dB34/line3``,
``dB34/line4``, ``eq3.16/line1``, ``eq3.16/step2``, ``eq3.16/step3``, ``eq3.16``, ``eq3.10/step``,
``eq3.10``, ``eq3.18``, ``eq3.17/base``, ``eq3.17/step``, ``eq3.17``, ``eq3.19``, ``eq3.20``.
"""

from __future__ import annotations

import mpmath
import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import Claim, IndexRange, Interval, Kind, Natural, Points, Real, Verdict
from casteljau.strategies.bernstein import (
    FixedCheck,
    Induction,
    NonnegProduct,
    casteljau_check,
)
from casteljau.strategies.core import SumIdentity, TermIdentity
from casteljau.strategies.rational import AllOf, Argued, Deduction
from casteljau.symbolic.exact import Exact
from casteljau.symbolic.functions import bern, binom, unfold
from casteljau.symbolic.linear import LinearDomain

from .common import KEY, b, claim, i, j, k, n, r, t

__all__ = ["CLAIMS"]

SEC = "3.1"
c = sp.IndexedBase("c")
alpha, beta = sp.symbols("alpha beta", real=True)
T01 = {t: Interval(0, 1)}
NI = {n: Natural(0), i: IndexRange(0, n), **T01}
NI1 = {n: Natural(1), i: IndexRange(0, n), **T01}
D_NI = LinearDomain((n, i), [n, i, n - i])
D_NI1 = LinearDomain((n, i), [n - 1, i, n - i])


def _id(label: str) -> str:
    return f"{KEY}:{label}"


def _bs(m: int, k: int, x) -> mpmath.mpf:
    return nm.bernstein(k, m, x)


def _curve(S, deg: int, x, shift: int = 0, base: str = "b") -> tuple:
    """sum_j b_{shift+j} B_j^deg(x) with the sample's random points (b_k stored at (k, 0))."""
    pts = getattr(S, base)
    acc = [mpmath.mpf(0)] * 3
    for jj in range(deg + 1):
        w = _bs(deg, jj, x)
        for q in range(3):
            acc[q] += w * pts[(shift + jj, 0)][q]
    return tuple(acc)


def _casteljau(S, rr: int, ii: int, x) -> tuple:
    """b_i^r(x) by the recursion (3.7), in mpmath."""
    level = [S.b[(q, 0)] for q in range(ii, ii + rr + 1)]
    for _ in range(rr):
        level = [tuple((1 - x) * p[q] + x * p2[q] for q in range(3))
                 for p, p2 in zip(level[:-1], level[1:], strict=True)]
    return level[0]




SUM_N = sp.Sum(bern(j, n, t), (j, 0, n))
SUM_N1 = sp.Sum(bern(j, n + 1, t), (j, 0, n + 1))
THM5_L = (1 - t) * sp.Sum(b[i + j] * bern(j, r - 1, t), (j, 0, r - 1)) + t * sp.Sum(
    b[i + 1 + j] * bern(j, r - 1, t), (j, 0, r - 1))
THM5_R = sp.Sum(b[i + j] * (1 - t) * bern(j, r - 1, t), (j, 0, r)) + sp.Sum(
    b[i + j] * t * bern(j - 1, r - 1, t), (j, 0, r))
BEZ = sp.Sum(b[j] * bern(j, n, t), (j, 0, n))
NET = {b: Points(3), n: Natural(0), **T01}


CLAIMS: list[Claim] = [
    claim(label="eq3.1", title="B_i^n(t) = binom(n, i) t^i (1-t)^(n-i)", section=SEC, printed="(3.1)",
          where="definition of B_i^n", kind=Kind.DEFINITION,
          statement=sp.Eq(bern(i, n, t), binom(n, i) * t**i * (1 - t) ** (n - i)), symbols=NI,
          strategy=TermIdentity(bern(i, n, t), binom(n, i) * t**i * (1 - t) ** (n - i), D_NI, (t,)),
          numeric=lambda S: (_bs(S.n, S.i, S.t), nm.binom(S.n, S.i) * S.t**S.i * (1 - S.t) ** (S.n - S.i)),
          expect=Verdict.PROVED_GENERAL,
          note="The definition as printed, with the zero convention (3.4) for the encoding."),
    claim(label="thm3", title="Izrek 3, (3.2): B_i^n = (1-t) B_i^{n-1} + t B_{i-1}^{n-1}", section=SEC,
          printed="Izrek 3, (3.2)", where="the recursion (3.2), with (3.3) and (3.4)",
          statement=sp.Eq(bern(i, n, t), (1 - t) * bern(i, n - 1, t) + t * bern(i - 1, n - 1, t)),
          symbols=NI1,
          strategy=TermIdentity(bern(i, n, t), (1 - t) * bern(i, n - 1, t) + t * bern(i - 1, n - 1, t), D_NI1,
                           (t,)),
          numeric=lambda S: (_bs(S.n, S.i, S.t), (1 - S.t) * _bs(S.n - 1, S.i, S.t)
                             + S.t * _bs(S.n - 1, S.i - 1, S.t)), expect=Verdict.PROVED_GENERAL,
          note="n >= 1 (for n = 0 only (3.3) is meant); the out-of-range terms are 0 by (3.4). "
               "(3.4) prints 'za j' where i is meant."),
    claim(label="thm3/line2", title="proof of Izrek 3: split of the binomial symbol", section=SEC,
          printed="proof of Izrek 3", where="second line",
          statement=sp.Eq(binom(n, i) * t**i * (1 - t) ** (n - i),
                          binom(n - 1, i) * t**i * (1 - t) ** (n - i)
                          + binom(n - 1, i - 1) * t**i * (1 - t) ** (n - i)), symbols=NI1,
          strategy=TermIdentity(binom(n, i) * t**i * (1 - t) ** (n - i),
                           binom(n - 1, i) * t**i * (1 - t) ** (n - i)
                           + binom(n - 1, i - 1) * t**i * (1 - t) ** (n - i), D_NI1, (t,)),
          numeric=lambda S: (nm.binom(S.n, S.i), nm.binom(S.n - 1, S.i) + nm.binom(S.n - 1, S.i - 1)),
          expect=Verdict.PROVED_GENERAL),
    claim(label="thm3/line3", title="proof of Izrek 3: the two terms are (1-t)B_i^{n-1} and tB_{i-1}^{n-1}",
          section=SEC, printed="proof of Izrek 3", where="third line",
          statement=sp.Eq(binom(n - 1, i) * t**i * (1 - t) ** (n - i)
                          + binom(n - 1, i - 1) * t**i * (1 - t) ** (n - i),
                          (1 - t) * bern(i, n - 1, t) + t * bern(i - 1, n - 1, t)), symbols=NI1,
          strategy=TermIdentity(binom(n - 1, i) * t**i * (1 - t) ** (n - i)
                           + binom(n - 1, i - 1) * t**i * (1 - t) ** (n - i),
                           (1 - t) * bern(i, n - 1, t) + t * bern(i - 1, n - 1, t), D_NI1, (t,)),
          numeric=lambda S: ((nm.binom(S.n - 1, S.i) + nm.binom(S.n - 1, S.i - 1)) * S.t**S.i
                             * (1 - S.t) ** (S.n - S.i),
                             (1 - S.t) * _bs(S.n - 1, S.i, S.t) + S.t * _bs(S.n - 1, S.i - 1, S.t)),
          expect=Verdict.PROVED_GENERAL),
    claim(label="thm4/base", title="Izrek 4, base n = 0: sum_{j=0}^0 B_j^0 = B_0^0 = 1 by (3.3)", section=SEC,
          printed="Izrek 4", where="induction base", statement=sp.Eq(bern(0, 0, t), 1), symbols=T01,
          strategy=TermIdentity(bern(0, 0, t), sp.S.One, LinearDomain((n,), [n, -n]), (t,)),
          numeric=lambda S: (_bs(0, 0, S.t), mpmath.mpf(1)), expect=Verdict.PROVED_GENERAL),
    claim(label="thm4/step", title="Izrek 4, step: B_j^{n+1} - B_j^n = G(j) - G(j+1), G(j) = t B_{j-1}^n",
          section=SEC, printed="Izrek 4", where="induction step n -> n+1 (telescoping certificate)",
          statement=sp.Eq(bern(j, n + 1, t) - bern(j, n, t), t * bern(j - 1, n, t) - t * bern(j, n, t)),
          symbols={n: Natural(0), **T01},
          strategy=TermIdentity(bern(j, n + 1, t) - bern(j, n, t), t * bern(j - 1, n, t) - t * bern(j, n, t),
                           LinearDomain((n, j), [n, j, n + 1 - j]), (t,)),
          numeric=lambda S: (sum(_bs(S.n + 1, q, S.t) for q in range(S.n + 2))
                             - sum(_bs(S.n, q, S.t) for q in range(S.n + 1)), mpmath.mpf(0)),
          expect=Verdict.PROVED_GENERAL, uses=(_id("thm3"),),
          note="Certificate for sum_{j=0}^{n+1} B_j^{n+1} = sum_{j=0}^{n} B_j^n: the summands' "
               "difference on 0 <= j <= n+1 (B_{n+1}^n = 0) telescopes to G(0) - G(n+2) = "
               "t B_{-1}^n - t B_{n+1}^n = 0 by (3.4). Not the printed binomial-theorem proof."),
    claim(label="thm4", title="Izrek 4, (3.5): sum_j B_j^n(t) = 1", section=SEC, printed="Izrek 4, (3.5)",
          where="partition of unity", statement=sp.Eq(SUM_N, 1), symbols={n: Natural(0), t: Real()},
          strategy=TermIdentity(SUM_N, sp.S.One, LinearDomain((n,), [n]), (t,)),
          numeric=lambda S: (sum(_bs(S.n, q, S.t) for q in range(S.n + 1)), mpmath.mpf(1)),
          expect=Verdict.PROVED_GENERAL, uses=(_id("thm4/base"), _id("thm4/step")),
          note="Proved for all n by the kernel's own induction on n (base n = 0; the step's "
               "summands telescoped by Gosper's G(j) = t B_{j-1}^n(t), as thm4/step states it). "
               "Not the printed binomial-theorem proof."),
    claim(label="thm5/base", title="Izrek 5, base r = 0: b_i^0 = sum_{j=0}^0 b_{i+j} B_j^0 = b_i",
          section="3.2", printed="proof of Izrek 5", where="Za r = 0 enacba (3.8) velja po definiciji",
          statement=sp.Eq(sp.Sum(b[i + j] * bern(j, 0, t), (j, 0, 0)), b[i]),
          symbols={b: Points(3), n: Natural(0), i: IndexRange(0, n), **T01},
          strategy=SumIdentity(sp.Sum(b[i + j] * bern(j, 0, t), (j, 0, 0)), b[i], (t,), params=(i,)),
          numeric=lambda S: (_curve(S, 0, S.t, S.i), S.b[(S.i, 0)]), expect=Verdict.PROVED_GENERAL),
    claim(label="thm5/step", title="Izrek 5, step: (3.7) applied to the hypothesis for r - 1 gives (3.8)",
          section="3.2", printed="proof of Izrek 5",
          where="the induction step (display), after (3.2) under the sum", statement=sp.Eq(THM5_L, THM5_R),
          symbols={b: Points(3), n: Natural(1), r: IndexRange(1, n), i: IndexRange(0, n - r), **T01},
          strategy=SumIdentity(THM5_L, THM5_R, (t,), params=(r, i),
                                    param_domain=LinearDomain((r, i), [r - 1, i]), grid="domain"),
          numeric=lambda S: (tuple((1 - S.t) * p + S.t * q for p, q in zip(
                      _curve(S, S.r - 1, S.t, S.i), _curve(S, S.r - 1, S.t, S.i + 1), strict=True)),
                      _curve(S, S.r, S.t, S.i)), expect=Verdict.PROVED_GENERAL, uses=(_id("thm3"),),
          note="Right side: sum_j b_{i+j}(1-t)B_j^{r-1} + sum_j b_{i+j}tB_{j-1}^{r-1} (j = 0..r), which is "
               "sum_j b_{i+j} B_j^r by Izrek 3 (thm3). The text cites (3.3) for extending the "
               "ranges; the zero convention is (3.4)."),
    claim(label="thm5", title="Izrek 5, (3.8): b_i^r(t) = sum_{j=0}^r b_{i+j} B_j^r(t)", section="3.2",
          printed="Izrek 5, (3.8)", where="intermediate de Casteljau points",
          statement=sp.Eq(sp.Symbol("b_i^r(t)"),
                          sp.Sum(b[i + j] * bern(j, r, t), (j, 0, r))),
          symbols={b: Points(3), n: Natural(0), r: IndexRange(0, n), i: IndexRange(0, n - r), **T01},
          strategy=Induction(premises=(_id("thm5/base"), _id("thm5/step"), _id("thm3")),
                             argument="induction on r: base thm5/base; step: (3.7) with the hypothesis "
                                      "for r - 1 (thm5/step) and Izrek 3 (thm3)",
                             exact_fixed=casteljau_check(
                                 b, t, lambda nn, rr, ii: sp.Sum(b[ii + j] * bern(j, rr, t), (j, 0, rr)))),
          numeric=lambda S: (_casteljau(S, S.r, S.i, S.t), _curve(S, S.r, S.t, S.i)),
          expect=Verdict.PROVED_GENERAL, uses=(_id("thm5/base"), _id("thm5/step"), _id("thm3"))),
    claim(label="eq3.12", title="(3.12) symmetry: sum b_j B_j^n(t) = sum b_{n-j} B_j^n(1-t)", section="3.3",
          printed="(3.12)", where="Simetrija",
          statement=sp.Eq(BEZ, sp.Sum(b[n - j] * bern(j, n, 1 - t), (j, 0, n))), symbols=NET,
          strategy=SumIdentity(BEZ, sp.Sum(b[n - j] * bern(j, n, 1 - t), (j, 0, n)), (t,)),
          numeric=lambda S: (_curve(S, S.n, S.t), tuple(
                      sum(_bs(S.n, q, 1 - S.t) * S.b[(S.n - q, 0)][k] for q in range(S.n + 1))
                      for k in range(3))), expect=Verdict.PROVED_GENERAL),
    claim(label="eq3.13", title="(3.13): B_i^n(t) = B_{n-i}^n(1-t)", section="3.3", printed="(3.13)",
          where="Simetrija", statement=sp.Eq(bern(i, n, t), bern(n - i, n, 1 - t)), symbols=NI,
          strategy=TermIdentity(bern(i, n, t), bern(n - i, n, 1 - t), D_NI, (t,)),
          numeric=lambda S: (_bs(S.n, S.i, S.t), _bs(S.n, S.n - S.i, 1 - S.t)),
          expect=Verdict.PROVED_GENERAL),
    claim(label="eq3.14", title="(3.14) barycentric combinations of control polygons", section="3.3",
          printed="(3.14)", where="Invariantnost za baricentricne kombinacije",
          statement=sp.Eq(sp.Sum((alpha * b[j] + beta * c[j]) * bern(j, n, t), (j, 0, n)),
                          alpha * BEZ + beta * sp.Sum(c[j] * bern(j, n, t), (j, 0, n))),
          symbols={**NET, c: Points(3), alpha: Real()},
          strategy=SumIdentity(sp.Sum((alpha * b[j] + beta * c[j]) * bern(j, n, t), (j, 0, n)),
                               alpha * BEZ + beta * sp.Sum(c[j] * bern(j, n, t), (j, 0, n)),
                               (t, alpha, beta)),
          numeric=lambda S: (tuple(sum(_bs(S.n, q, S.t) * (S.alpha * S.b[(q, 0)][k]
                                                          + (1 - S.alpha) * S.c[(q, 0)][k])
                                       for q in range(S.n + 1)) for k in range(3)),
                             tuple(S.alpha * p + (1 - S.alpha) * q for p, q in zip(
                                 _curve(S, S.n, S.t), _curve(S, S.n, S.t, base="c"), strict=True))),
          expect=Verdict.PROVED_GENERAL,
          note="Proved for all alpha, beta (the text's alpha + beta = 1 is not needed); the "
               "numeric check samples beta = 1 - alpha."),
]


# -- nonnegativity, endpoints, convex hull, affine invariance, linear precision ---------------
A_ = sp.symbols("a0:3", real=True)  # an affine map of the line x -> a1 x + a0 (coordinatewise)


def _fixed_sum(expr: sp.Expr, deg: int) -> sp.Expr:
    """The fixed-degree expansion of a sum (bern unfolded), for exact differentiation."""
    from casteljau.symbolic.exact import evaluate_sympy

    return evaluate_sympy(expr, {n: deg})


def _affine_exact(deg: int) -> tuple[bool, dict | None]:
    E = Exact((t, A_[0], A_[1]))
    lhs = A_[1] * BEZ + A_[0]
    rhs = sp.Sum((A_[1] * b[j] + A_[0]) * bern(j, n, t), (j, 0, n))
    return E.equal(E.evaluate(lhs, {n: deg}), E.evaluate(rhs, {n: deg})), {"n": deg}


def _deriv_exact(rhs: sp.Expr, order: sp.Expr = sp.S.One) -> object:
    """Exact check at degree n: the order-th derivative of sum b_j B_j^n (differentiated as a
    polynomial of that degree) equals ``rhs`` (for every order 0..n if order is the symbol r)."""

    def check(deg: int) -> tuple[bool, dict | None]:
        E = Exact((t,))
        poly = _fixed_sum(BEZ, deg)
        orders = range(deg + 1) if order == r else [int(order)]
        for rr in orders:
            if rr > deg and order != r:
                continue
            lhs = sp.expand(sp.diff(poly, t, rr))
            if not E.equal(E.evaluate(lhs, {}), E.evaluate(rhs, {n: deg, r: rr})):
                return False, {"n": deg, "r": rr}
        return True, None

    return check


def _num_diff(S, order: int, x) -> tuple:
    return tuple(mpmath.diff(lambda z, q=q: _curve(S, S.n, z)[q], x, order) for q in range(3))


def _delta(S, rr: int, jj: int) -> tuple:
    """Forward difference Delta^r b_j by the recursion of (3.18) (mpmath)."""
    if rr == 0:
        return S.b[(jj, 0)]
    return tuple(p - q for p, q in zip(_delta(S, rr - 1, jj + 1), _delta(S, rr - 1, jj), strict=True))


def dB(k: sp.Expr, m: sp.Expr) -> sp.Expr:
    """The exact derivative d/dt B_k^m(t) (product rule on the unfolded definition; powers of
    one base combined, t^k / t = t^(k-1))."""
    return sp.expand(sp.powsimp(sp.diff(unfold(bern(k, m, t)), t)), power_base=False,
                     power_exp=False)


def _cases(lhs: sp.Expr, rhs: sp.Expr) -> AllOf:
    """lhs == rhs for 0 <= i <= n, n >= 1: the interior 1 <= i <= n-1 and the ends i = 0, n
    apart (at an end the exact derivative's vanishing piece, e.g. 0 * t^(-1), is 0)."""
    return AllOf((TermIdentity(lhs, rhs, LinearDomain((n, i), [n - 2, i - 1, n - 1 - i]), (t,)),
                  TermIdentity(lhs.subs(i, 0), rhs.subs(i, 0), LinearDomain((n,), [n - 1]), (t,)),
                  TermIdentity(lhs.subs(i, n), rhs.subs(i, n), LinearDomain((n,), [n - 1]), (t,))))


DB1 = binom(n, i) * i * t ** (i - 1) * (1 - t) ** (n - i) + binom(n, i) * t**i * (n - i) * (
    1 - t) ** (n - i - 1) * (-1)
DB2 = binom(n, i) * t ** (i - 1) * (1 - t) ** (n - i - 1) * (i - n * t)
DB_A = (i * sp.factorial(n) / (sp.factorial(i) * sp.factorial(n - i)) * t ** (i - 1) * (1 - t) ** (n - i)
        - (n - i) * sp.factorial(n) / (sp.factorial(i) * sp.factorial(n - i)) * t**i
        * (1 - t) ** (n - i - 1))
DB_B = (n * sp.factorial(n - 1) / (sp.factorial(i - 1) * sp.factorial(n - i)) * t ** (i - 1)
        * (1 - t) ** (n - i) - n * sp.factorial(n - 1) / (sp.factorial(i) * sp.factorial(n - i - 1))
        * t**i * (1 - t) ** (n - i - 1))
DB_C = n * (bern(i - 1, n - 1, t) - bern(i, n - 1, t))
_INT = LinearDomain((n, i), [n - 2, i - 1, n - 1 - i])
NI_INT = {n: Natural(2), i: IndexRange(1, n - 1), **T01}


def _max_exact(rng) -> tuple[bool, dict | None, str]:
    """B_i^n(i/n) >= B_i^n(x) at x = q/24, exactly, for 1 <= n <= 6 (a check, not a proof)."""
    for nn in range(1, 7):
        for ii in range(nn + 1):
            top = unfold(bern(ii, nn, sp.Rational(ii, nn)))
            for q in range(25):
                val = unfold(bern(ii, nn, sp.Rational(q, 24)))
                if val > top:
                    return False, {"n": nn, "i": ii, "t": f"{q}/24"}, "exceeds the value at i/n"
    return True, None, "B_i^n(i/n) >= B_i^n(q/24) for n <= 6, q = 0..24"


def _deriv_poly(nn: int, ii: int) -> sp.Expr:
    return sp.diff(sp.expand(unfold(bern(ii, nn, t))), t)


def _roots_check(deg: int) -> tuple[bool, dict | None]:
    for ii in range(deg + 1):
        if deg == 0:
            continue
        d = _deriv_poly(deg, ii)
        for x0 in (sp.S.Zero, sp.S.One, sp.Rational(ii, deg)):
            val = d.subs(t, x0)
            if val != 0:
                return False, {"n": deg, "i": ii, "t": str(x0), "lhs": str(val), "rhs": "0"}
    return True, None


def _roots_corrected(deg: int) -> tuple[bool, dict | None]:
    for ii in range(deg + 1):
        d = _deriv_poly(deg, ii)
        pts = ([sp.Rational(ii, deg)] if 1 <= ii <= deg - 1 else []) + (
            [sp.S.Zero] if ii >= 2 else []) + ([sp.S.One] if ii <= deg - 2 else [])
        for x0 in pts:
            if d.subs(t, x0) != 0:
                return False, {"n": deg, "i": ii, "t": str(x0)}
    return True, None


def _dnum_at(S, x):
    return mpmath.diff(lambda z: _bs(S.n, S.i, z), x)


def _dnum(S):
    return mpmath.diff(lambda z: _bs(S.n, S.i, z), S.t)


D316_1 = n * sp.Sum((bern(j - 1, n - 1, t) - bern(j, n - 1, t)) * b[j], (j, 0, n))
D316_2 = n * sp.Sum(bern(j - 1, n - 1, t) * b[j], (j, 1, n)) - n * sp.Sum(
    bern(j, n - 1, t) * b[j], (j, 0, n - 1))
D316_3 = n * sp.Sum(bern(j, n - 1, t) * b[j + 1], (j, 0, n - 1)) - n * sp.Sum(
    bern(j, n - 1, t) * b[j], (j, 0, n - 1))
D316_4 = n * sp.Sum((b[j + 1] - b[j]) * bern(j, n - 1, t), (j, 0, n - 1))
DELTA_R = sp.Sum(binom(r, k) * (-1) ** (r - k) * b[j + k], (k, 0, r))
EQ317_R = sp.factorial(n) / sp.factorial(n - r) * sp.Sum(DELTA_R * bern(j, n - r, t), (j, 0, n - r))
d = sp.IndexedBase("d")  # arbitrary points standing for Delta^r b_j in the induction step
EQ317_STEP_L = sp.factorial(n) / sp.factorial(n - r) * sp.Sum(d[j] * bern(j, n - r, t), (j, 0, n - r))
EQ317_STEP_R = sp.factorial(n) / sp.factorial(n - r - 1) * sp.Sum(
    (d[j + 1] - d[j]) * bern(j, n - r - 1, t), (j, 0, n - r - 1))
EQ310_STEP_L = sp.Sum(((1 - t) * c[i] + t * c[i + 1]) * bern(i, r, t), (i, 0, r))
EQ310_STEP_R = sp.Sum(c[i] * bern(i, r + 1, t), (i, 0, r + 1))


def _n316(rhs_fn):
    return lambda S: (_num_diff(S, 1, S.t), rhs_fn(S))


def _diffsum(S, shift_fn) -> tuple:
    return tuple(S.n * sum(shift_fn(S, q, k) for q in range(S.n)) for k in range(3))


def _eq310(deg: int) -> tuple[bool, dict | None]:
    from casteljau.strategies.bernstein import casteljau_point

    E = Exact((t,))
    target = E.evaluate(BEZ, {n: deg})
    for rr in range(deg + 1):
        rhs = sp.Add(*[casteljau_point(b, deg - rr, q, t) * unfold(bern(q, rr, t))
                       for q in range(rr + 1)])
        if not E.equal(E.evaluate(sp.expand(rhs), {}), target):
            return False, {"n": deg, "r": rr}
    return True, None


def _deriv_at(x0: int) -> object:
    def check(deg: int) -> tuple[bool, dict | None]:
        E = Exact(())
        poly = _fixed_sum(BEZ, deg)
        for rr in range(deg + 1):
            lhs = sp.expand(sp.diff(poly, t, rr)).subs(t, x0)
            jj = 0 if x0 == 0 else deg - rr
            rhs = sp.factorial(deg) / sp.factorial(deg - rr) * DELTA_R.subs({r: rr, j: jj})
            if not E.equal(E.evaluate(lhs, {}), E.evaluate(rhs, {})):
                return False, {"n": deg, "r": rr}
        return True, None

    return check


NRT = {b: Points(3), n: Natural(0), r: IndexRange(0, n), **T01}
CLAIMS += [
    claim(label="eq3.3", title="(3.3): B_0^0(t) = 1", section=SEC, printed="(3.3)", where="Izrek 3",
          statement=sp.Eq(bern(0, 0, t), 1), symbols=T01,
          strategy=TermIdentity(bern(0, 0, t), sp.S.One, LinearDomain((n,), [n, -n]), (t,)),
          numeric=lambda S: (_bs(0, 0, S.t), mpmath.mpf(1)), expect=Verdict.PROVED_GENERAL),
    claim(label="thm4/nonneg", title="Izrek 4, (3.5): B_j^n(t) >= 0 on [0, 1]", section=SEC,
          printed="Izrek 4, (3.5)", where="Nenegativnost ... je ocitna", kind=Kind.INEQUALITY,
          statement=sp.Ge(bern(j, n, t), 0), symbols={n: Natural(0), j: IndexRange(0, n), **T01},
          strategy=NonnegProduct(bern(j, n, t), LinearDomain((n, j), [n, j, n - j]), t),
          numeric=lambda S: (min(_bs(S.n, S.j, S.t), 0), mpmath.mpf(0)), expect=Verdict.PROVED_GENERAL),
    claim(label="bezier/convex-hull",
          title="convex hull: the weights B_i^n(t) of b^n(t) are >= 0 and sum to 1", section="3.3",
          printed="Lastnost konveksne ovojnice", where="the curve lies in the convex hull of its polygon",
          kind=Kind.INEQUALITY,
          statement=sp.Symbol(r"\mathbf{b}^n(t)\in\operatorname{conv}\{\mathbf{b}_0,\dots,\mathbf{b}_n\}"),
          symbols={n: Natural(0), **T01},
          strategy=Deduction((_id("thm4/nonneg"), _id("thm4")),
                             "for t in [0, 1] the weights are >= 0 (thm4/nonneg) and sum to 1 (thm4)"),
          numeric=lambda S: (min(min(_bs(S.n, q, S.t) for q in range(S.n + 1)), 0)
                             + sum(_bs(S.n, q, S.t) for q in range(S.n + 1)), mpmath.mpf(1)),
          expect=Verdict.PROVED_GENERAL, uses=(_id("thm4/nonneg"), _id("thm4"))),
    claim(label="bezier/affine-invariance", title="affine invariance: Phi(b^n(t)) = sum Phi(b_j) B_j^n(t)",
          section="3.3", printed="Afina invarianca", where="follows from barycentric combinations and (3.5)",
          statement=sp.Eq(A_[1] * BEZ + A_[0], sp.Sum((A_[1] * b[j] + A_[0]) * bern(j, n, t), (j, 0, n))),
          symbols={**NET, A_[0]: Real(), A_[1]: Real()},
          strategy=Induction((_id("thm4"), _id("eq3.14")),
                             "a1 sum b_j B_j + a0 = sum (a1 b_j) B_j + a0 sum B_j (linearity, eq3.14) "
                             "and sum B_j = 1 (thm4)", exact_fixed=_affine_exact),
          numeric=lambda S: (tuple(S.a1 * p + S.a0 for p in _curve(S, S.n, S.t)), tuple(
                      sum(_bs(S.n, q, S.t) * (S.a1 * S.b[(q, 0)][k] + S.a0) for q in range(S.n + 1))
                      for k in range(3))), expect=Verdict.PROVED_GENERAL, uses=(_id("thm4"), _id("eq3.14")),
          note="Phi(x) = a1 x + a0 coordinatewise (a linear part acting on one coordinate "
               "symbol); the statement is linear in the points, so this is the general case "
               "per coordinate of a diagonal map; a full matrix acts the same way by linearity."),
    claim(label="bezier/ends/0", title="endpoint interpolation: b^n(0) = b_0 (B_i^n(0) = delta_{i0})",
          section="3.3", printed="Interpolacija v robnih tockah", where="b_0 = b^n(0)",
          statement=sp.Eq(BEZ.subs(t, 0), b[0]), symbols={b: Points(3), n: Natural(0)},
          strategy=SumIdentity(BEZ, b[0], (), subs={t: sp.Integer(0)}),
          numeric=lambda S: (_curve(S, S.n, 0), S.b[(0, 0)]), expect=Verdict.PROVED_GENERAL),
    claim(label="bezier/ends/1", title="endpoint interpolation: b^n(1) = b_n (B_i^n(1) = delta_{in})",
          section="3.3", printed="Interpolacija v robnih tockah", where="b_n = b^n(1)",
          statement=sp.Eq(BEZ.subs(t, 1), b[n]), symbols={b: Points(3), n: Natural(0)},
          strategy=SumIdentity(BEZ, b[n], (), subs={t: sp.Integer(1)}),
          numeric=lambda S: (_curve(S, S.n, 1), S.b[(S.n, 0)]), expect=Verdict.PROVED_GENERAL),
    claim(label="eq3.15/line2", title="proof of (3.15): (j/n) B_j^n(t) = t B_{j-1}^{n-1}(t) termwise",
          section="3.3", printed="proof of (3.15)", where="the middle equality, term by term",
          statement=sp.Eq(j / n * bern(j, n, t), t * bern(j - 1, n - 1, t)),
          symbols={n: Natural(1), j: IndexRange(0, n), **T01},
          strategy=TermIdentity(j / n * bern(j, n, t), t * bern(j - 1, n - 1, t),
                           LinearDomain((n, j), [n - 1, j, n - j]), (t,)),
          numeric=lambda S: (mpmath.mpf(S.j) / S.n * _bs(S.n, S.j, S.t), S.t * _bs(S.n - 1, S.j - 1, S.t)),
          expect=Verdict.PROVED_GENERAL),
    claim(label="eq3.15", title="(3.15) linear precision: sum (j/n) B_j^n(t) = t", section="3.3",
          printed="(3.15)", where="Ohranjanje premic",
          statement=sp.Eq(sp.Sum(j / n * bern(j, n, t), (j, 0, n)), t), symbols={n: Natural(1), **T01},
          strategy=TermIdentity(sp.Sum(j / n * bern(j, n, t), (j, 0, n)), t,
                                LinearDomain((n,), [n - 1]), (t,)),
          numeric=lambda S: (sum(mpmath.mpf(q) / S.n * _bs(S.n, q, S.t) for q in range(S.n + 1)), S.t),
          expect=Verdict.PROVED_GENERAL, uses=(_id("eq3.15/line2"), _id("thm4")),
          note="n >= 1 (j/n). Proved for all n by the kernel's own induction on n; the printed "
               "argument (termwise eq3.15/line2, the shift j -> j+1, thm4 at n - 1) is kept in "
               "`uses`."),
    claim(label="dB/line1",
          title="d/dt B_i^n = binom(n,i) i t^(i-1)(1-t)^(n-i) - binom(n,i) t^i (n-i) "
                "(1-t)^(n-i-1)", section="3.3", printed="Psevdo-lokalni nadzor",
          where="first line (product rule)", statement=sp.Eq(sp.Derivative(bern(i, n, t), t), DB1),
          symbols=NI1, strategy=_cases(dB(i, n), DB1),
          numeric=lambda S: (_dnum(S), _dnum(S)) if S.i in (0, S.n) else (
                      _dnum(S), nm.binom(S.n, S.i) * (S.i * S.t ** (S.i - 1) * (1 - S.t) ** (S.n - S.i)
                                                      - S.t**S.i * (S.n - S.i)
                                                      * (1 - S.t) ** (S.n - S.i - 1))),
          expect=Verdict.PROVED_GENERAL,
          note="At i = 0 (i = n) the printed term with factor i (n - i) is read as 0."),
    claim(label="dB/line2", title="= binom(n,i) t^(i-1)(1-t)^(n-i-1)(i - n t)", section="3.3",
          printed="Psevdo-lokalni nadzor", where="second line", statement=sp.Eq(DB1, DB2),
          symbols={**NI_INT, t: Interval("1/97", "96/97")}, strategy=TermIdentity(DB1, DB2, _INT, (t,)),
          numeric=lambda S: (_dnum(S), nm.binom(S.n, S.i) * S.t ** (S.i - 1) * (1 - S.t) ** (S.n - S.i - 1)
                             * (S.i - S.n * S.t)), expect=Verdict.PROVED_GENERAL,
          note="For 1 <= i <= n-1 (n >= 2); at i = 0 or i = n the printed factor t^(i-1) or "
               "(1-t)^(n-i-1) has exponent -1, an identity of rational functions for t in (0, 1)."),
    claim(label="dB/roots", title="the solutions of d/dt B_i^n(t) = 0 are t = 0, t = 1, t = i/n (as printed)",
          section="3.3", printed="Psevdo-lokalni nadzor",
          where="Resitve enacbe d/dt B_i^n(t) = 0 so t1 = 0, t2 = 1, t3 = i/n",
          statement=sp.Symbol(r"\frac{d}{dt}B_i^n(t_0) = 0,\ t_0 \in \{0, 1, i/n\}"), symbols=NI1,
          strategy=FixedCheck(_roots_check, "no general proof: the printed statement is false at the "
                                            "ends (see the counterexample)"),
          numeric=lambda S: (max(abs(_dnum_at(S, 0)), abs(_dnum_at(S, 1)),
                                 abs(_dnum_at(S, mpmath.mpf(S.i) / S.n))), mpmath.mpf(0)),
          expect=Verdict.REFUTED, corrected_by=_id("dB/roots-corrected"),
          note="False for i in {0, 1, n-1, n}: e.g. n = 1, i = 0, d/dt (1 - t) = -1 at t = 0 = i/n. "
               "B_0^n and B_n^n have their maximum at an end of [0, 1], not at a critical point; "
               "t = 0 is a root only for i >= 2, t = 1 only for i <= n - 2."),
    claim(label="dB/roots-ends",
          title="d/dt B_i^n(0) = 0 for 2 <= i <= n and d/dt B_i^n(1) = 0 for "
                "0 <= i <= n-2", section="3.3", printed="Psevdo-lokalni nadzor",
          where="corrected t1 = 0, t2 = 1",
          statement=sp.And(sp.Eq(DB1.subs(t, 0), 0), sp.Eq(DB1.subs(t, 1), 0)),
          symbols={n: Natural(2), i: IndexRange(2, n), **T01},
          strategy=AllOf((TermIdentity(DB1.subs(t, 0), sp.S.Zero, LinearDomain((n, i), [i - 2, n - i]), ()),
                          TermIdentity(DB1.subs(t, 1), sp.S.Zero, LinearDomain((n, i), [i, n - 2 - i]), ()))),
          numeric=lambda S: (abs(_dnum_at(S, 0)) if S.i >= 2 else mpmath.mpf(0), mpmath.mpf(0)),
          expect=Verdict.PROVED_GENERAL, uses=(_id("dB/line1"),)),
    claim(label="dB/roots-corrected",
          title="corrected: for n >= 2, 1 <= i <= n-1, d/dt B_i^n vanishes at "
                "t = i/n; at t = 0 iff i >= 2, at t = 1 iff i <= n - 2", section="3.3",
          printed="Psevdo-lokalni nadzor", where="corrects dB/roots",
          statement=sp.Symbol(r"\frac{d}{dt}B_i^n(i/n) = 0\ (1 \le i \le n-1),\ "
                              r"\frac{d}{dt}B_i^n(0) = 0\ (i \ge 2),\ "
                              r"\frac{d}{dt}B_i^n(1) = 0\ (i \le n-2)"), symbols=NI_INT,
          strategy=Induction((_id("dB/line2"), _id("dB/roots-ends")),
                             "at t = i/n the factor i - nt of dB/line2 (1 <= i <= n-1) is 0; the ends "
                             "by dB/roots-ends", exact_fixed=_roots_corrected),
          numeric=lambda S: (abs(_dnum_at(S, mpmath.mpf(S.i) / S.n)), mpmath.mpf(0)),
          expect=Verdict.PROVED_GENERAL, corrects=_id("dB/roots"),
          uses=(_id("dB/line2"), _id("dB/roots-ends"))),
    claim(label="bezier/max/factor", title="binom(n,i) t^(i-1) (1-t)^(n-i-1) >= 0 on [0, 1] (1 <= i <= n-1)",
          section="3.3", printed="Psevdo-lokalni nadzor",
          where="the sign of d/dt B_i^n is the sign of i - nt", kind=Kind.INEQUALITY,
          statement=sp.Ge(binom(n, i) * t ** (i - 1) * (1 - t) ** (n - i - 1), 0), symbols=NI_INT,
          strategy=NonnegProduct(binom(n, i) * t ** (i - 1) * (1 - t) ** (n - i - 1), _INT, t),
          numeric=lambda S: (min(nm.binom(S.n, S.i) * S.t ** (S.i - 1) * (1 - S.t) ** (S.n - S.i - 1), 0),
                             mpmath.mpf(0)), expect=Verdict.PROVED_GENERAL),
    claim(label="bezier/max", title="B_i^n attains its maximum on [0, 1] at t = i/n", section="3.3",
          printed="Psevdo-lokalni nadzor", where="doseze B_i^n(t) maksimum na [0,1] pri t = i/n",
          kind=Kind.INEQUALITY, statement=sp.Ge(bern(i, n, i / n), bern(i, n, t)), symbols=NI1,
          strategy=Deduction((_id("dB/line1"), _id("dB/line2"), _id("bezier/max/factor")),
                             "d/dt B_i^n = binom(n,i) t^(i-1)(1-t)^(n-i-1)(i - nt) (dB/line2): the first "
                             "factors are >= 0 on [0,1] and i - nt changes sign only at t = i/n, so B_i^n "
                             "increases on [0, i/n] and decreases on [i/n, 1]; ends i = 0, n: monotone "
                             "(dB/line1)", cited=("mean value theorem (f' >= 0 on an interval => f "
                                                  "nondecreasing)",
                                                  "the sign of i - nt on each side of t = i/n (argued in "
                                                  "words, not machine-checked)"), exact_check=_max_exact),
          numeric=lambda S: (min(_bs(S.n, S.i, mpmath.mpf(S.i) / S.n) - _bs(S.n, S.i, S.t), 0),
                             mpmath.mpf(0)), expect=Verdict.PROVED_GENERAL,
          uses=(_id("dB/line1"), _id("dB/line2"))),
    claim(label="dB34/line2",
          title="§3.4: d/dt binom(n,i) t^i (1-t)^(n-i) = i n!/(i!(n-i)!) t^(i-1)... - "
                "(n-i) n!/(i!(n-i)!) t^i (1-t)^(n-i-1)", section="3.4", printed="3.4", where="second line",
          statement=sp.Eq(
                    sp.Derivative(binom(n, i) * t**i * (1 - t) ** (n - i), t), DB_A), symbols=NI1,
          strategy=_cases(dB(i, n), DB_A), numeric=lambda S: (_dnum(S), _dnum(S)),
          expect=Verdict.PROVED_GENERAL, note="Ends i = 0, n: the term with factor i (n - i) is 0."),
    claim(label="dB34/line3",
          title="§3.4: = n(n-1)!/((i-1)!(n-i)!) t^(i-1)(1-t)^(n-i) - n(n-1)!/(i!(n-i-1)!)"
                " t^i (1-t)^(n-i-1)", section="3.4", printed="3.4", where="third line",
          statement=sp.Eq(DB_A, DB_B), symbols=NI_INT, strategy=TermIdentity(DB_A, DB_B, _INT, (t,)),
          numeric=lambda S: (_dnum(S), _dnum(S)), expect=Verdict.PROVED_GENERAL,
          note="For 1 <= i <= n-1: at i = 0 ((i-1)!) and i = n ((n-i-1)!) the printed line has a "
               "factorial of -1; read with the zero convention it is line 4."),
    claim(label="dB34/line4", title="§3.4: d/dt B_i^n = n [B_{i-1}^{n-1} - B_i^{n-1}]", section="3.4",
          printed="3.4", where="fourth line", statement=sp.Eq(sp.Derivative(bern(i, n, t), t), DB_C),
          symbols=NI1, strategy=_cases(dB(i, n), DB_C),
          numeric=lambda S: (_dnum(S), S.n * (_bs(S.n - 1, S.i - 1, S.t) - _bs(S.n - 1, S.i, S.t))),
          expect=Verdict.PROVED_GENERAL),
    claim(label="eq3.16/line1", title="d/dt b^n(t) = n sum_{j=0}^n [B_{j-1}^{n-1} - B_j^{n-1}] b_j",
          section="3.4", printed="3.4", where="Odvod Bezierove krivulje, first line",
          statement=sp.Eq(sp.Derivative(BEZ, t), D316_1), symbols={b: Points(3), n: Natural(1), **T01},
          strategy=Induction((_id("dB34/line4"),), "linearity of d/dt and dB34/line4 term by term",
                             exact_fixed=_deriv_exact(D316_1)),
          numeric=_n316(lambda S: tuple(S.n * sum((_bs(S.n - 1, q - 1, S.t) - _bs(S.n - 1, q, S.t))
                                                  * S.b[(q, 0)][k] for q in range(S.n + 1))
                                        for k in range(3))), expect=Verdict.PROVED_GENERAL,
          uses=(_id("dB34/line4"),)),
    claim(label="eq3.16/step2", title="= n sum_{j=1}^n B_{j-1}^{n-1} b_j - n sum_{j=0}^{n-1} B_j^{n-1} b_j",
          section="3.4", printed="3.4", where="second line", statement=sp.Eq(D316_1, D316_2),
          symbols={b: Points(3), n: Natural(1), **T01}, strategy=SumIdentity(D316_1, D316_2, (t,)),
          numeric=lambda S: (_diffsum(S, lambda S_, q, k: (_bs(S.n - 1, q - 1 + 1, S.t) * S.b[(q + 1, 0)][k]
                                                            - _bs(S.n - 1, q, S.t) * S.b[(q, 0)][k])),
                             _num_diff(S, 1, S.t)), expect=Verdict.PROVED_GENERAL),
    claim(label="eq3.16/step3", title="shift the index in the first sum", section="3.4", printed="3.4",
          where="V prvi vsoti premaknemo", statement=sp.Eq(D316_2, D316_3),
          symbols={b: Points(3), n: Natural(1), **T01}, strategy=SumIdentity(D316_2, D316_3, (t,)),
          numeric=lambda S: (_num_diff(S, 1, S.t), _diffsum(S, lambda S_, q, k: _bs(S.n - 1, q, S.t) * (
                      S.b[(q + 1, 0)][k] - S.b[(q, 0)][k]))), expect=Verdict.PROVED_GENERAL),
    claim(label="eq3.16", title="(3.16): d/dt b^n = n sum_{j=0}^{n-1} Delta b_j B_j^{n-1}", section="3.4",
          printed="(3.16)", where="= n sum (b_{j+1} - b_j) B_j^{n-1}", statement=sp.Eq(D316_3, D316_4),
          symbols={b: Points(3), n: Natural(1), **T01}, strategy=SumIdentity(D316_3, D316_4, (t,)),
          numeric=lambda S: (_num_diff(S, 1, S.t), _diffsum(S, lambda S_, q, k: _bs(S.n - 1, q, S.t) * (
                      _delta(S, 1, q)[k]))), expect=Verdict.PROVED_GENERAL,
          uses=(_id("eq3.16/line1"), _id("eq3.16/step2"), _id("eq3.16/step3"))),
    claim(label="eq3.10/step",
          title="(3.10), step r -> r + 1: sum_{i=0}^r ((1-t) c_i + t c_{i+1}) B_i^r = "
                "sum_{i=0}^{r+1} c_i B_i^{r+1}", section="3.2", printed="(3.10)",
          where="Opomba after Izrek 5: (3.7) inserted", statement=sp.Eq(EQ310_STEP_L, EQ310_STEP_R),
          symbols={c: Points(3), n: Natural(1), r: IndexRange(0, n - 1), **T01},
          strategy=SumIdentity(EQ310_STEP_L, EQ310_STEP_R, (t,), params=(r,),
                                    param_domain=LinearDomain((r,), [r]), grid="domain"),
          numeric=lambda S: (tuple(sum(_bs(S.r, q, S.t) * ((1 - S.t) * S.c[(q, 0)][k]
                                                           + S.t * S.c[(q + 1, 0)][k])
                                       for q in range(S.r + 1)) for k in range(3)),
                             _curve(S, S.r + 1, S.t, base="c")), expect=Verdict.PROVED_GENERAL,
          uses=(_id("thm3"),),
          note="c_i stands for the column b_i^{n-r-1}(t) of the de Casteljau scheme: the points "
               "are arbitrary, so the identity holds for that column in particular."),
    claim(label="eq3.10", title="(3.10): b^n(t) = sum_{i=0}^r b_i^{n-r}(t) B_i^r(t)", section="3.2",
          printed="(3.10)", where="Opomba after Izrek 5",
          statement=sp.Eq(BEZ, sp.Symbol(r"\sum_{i=0}^r b_i^{n-r}(t) B_i^r(t)")), symbols=NRT,
          strategy=Argued(Deduction((_id("thm5"), _id("eq3.10/step")),
                                    "induction on r: r = 0 is Izrek 5 at i = 0 (b_0^n = b^n, B_0^0 = 1); "
                                    "r -> r + 1: insert (3.7), b_i^{n-r} = (1-t) b_i^{n-r-1} + t "
                                    "b_{i+1}^{n-r-1}, and apply eq3.10/step to the points c_i = "
                                    "b_i^{n-r-1}(t)"),
                          FixedCheck(lambda deg: _eq310(deg), "exact for each n, every r")),
          numeric=lambda S: (_curve(S, S.n, S.t), tuple(sum(_casteljau(S, S.n - S.r, q, S.t)[k]
                                                            * _bs(S.r, q, S.t) for q in range(S.r + 1))
                                                        for k in range(3))), expect=Verdict.PROVED_GENERAL,
          uses=(_id("thm5"), _id("eq3.10/step"))),
    claim(label="eq3.18",
          title="(3.18): Delta^r b_j = Delta^{r-1} b_{j+1} - Delta^{r-1} b_j = sum binom(r,i)"
                " (-1)^(r-i) b_{j+i}", section="3.4", printed="(3.18)", where="forward differences",
          statement=sp.Eq(DELTA_R, DELTA_R.subs(r, r - 1).subs(j, j + 1) - DELTA_R.subs(r, r - 1)),
          symbols={b: Points(3), n: Natural(1), r: IndexRange(1, n), j: IndexRange(0, n - r)},
          strategy=SumIdentity(DELTA_R, DELTA_R.subs(r, r - 1).subs(j, j + 1) - DELTA_R.subs(r, r - 1),
                                    (), params=(r, j), param_domain=LinearDomain((r, j), [r - 1, j]),
                               grid="domain"),
          numeric=lambda S: (_delta(S, S.r, S.j), tuple(
                      sum(nm.binom(S.r, q) * (-1) ** (S.r - q) * S.b[(S.j + q, 0)][k] for q in range(S.r + 1))
                      for k in range(3))), expect=Verdict.PROVED_GENERAL,
          note="The closed form satisfies the recursion for all r >= 1, j >= 0 (the coefficient "
               "of b_{j+i} is Pascal's rule, merged blocks); with Delta^0 b_j = b_j it is the "
               "recursion's solution."),
    claim(label="eq3.17/base", title="(3.17) at r = 0: sum_{j=0}^n Delta^0 b_j B_j^n = b^n(t)", section="3.4",
          printed="(3.17)", where="induction base", statement=sp.Eq(EQ317_R.subs(r, 0), BEZ), symbols=NET,
          strategy=SumIdentity(EQ317_R.subs(r, 0), BEZ, (t,)),
          numeric=lambda S: (_curve(S, S.n, S.t), _curve(S, S.n, S.t)), expect=Verdict.PROVED_GENERAL),
    claim(label="eq3.17/step",
          title="(3.17), step r -> r + 1: d/dt [n!/(n-r)! sum_j d_j B_j^{n-r}] = "
                "n!/(n-r-1)! sum_j (d_{j+1} - d_j) B_j^{n-r-1}", section="3.4", printed="(3.17)",
          where="Z veckratno uporabo zgornjega postopka (3.16 for the points d_j = Delta^r b_j)",
          statement=sp.Eq(sp.Derivative(EQ317_STEP_L, t), EQ317_STEP_R),
          symbols={d: Points(3), n: Natural(1), r: IndexRange(0, n - 1), **T01},
          strategy=SumIdentity(sp.Derivative(EQ317_STEP_L, t), EQ317_STEP_R, (t,), params=(n, r),
                                    param_domain=LinearDomain((n, r), [r, n - 1 - r]), grid="domain"),
          numeric=lambda S: (tuple(mpmath.factorial(S.n) / mpmath.factorial(S.n - S.r) * mpmath.diff(
                      lambda z, q=q: _curve(S, S.n - S.r, z, base="d")[q], S.t) for q in range(3)),
                      tuple(mpmath.factorial(S.n) / mpmath.factorial(S.n - S.r - 1) * sum(
                          (S.d[(q + 1, 0)][k] - S.d[(q, 0)][k]) * _bs(S.n - S.r - 1, q, S.t)
                          for q in range(S.n - S.r)) for k in range(3))), expect=Verdict.PROVED_GENERAL,
          note="The derivative of the sum is taken summand by summand (exact product rule); the "
               "summand j * t^(j-1) ... at j = 0 vanishes by its index factor."),
    claim(label="eq3.17", title="(3.17): d^r/dt^r b^n = n!/(n-r)! sum Delta^r b_j B_j^{n-r}", section="3.4",
          printed="(3.17)", where="higher derivatives, with Delta^r by (3.18)",
          statement=sp.Eq(sp.Derivative(BEZ, (t, r)), EQ317_R), symbols=NRT,
          strategy=Argued(Deduction((_id("eq3.17/base"), _id("eq3.17/step"), _id("eq3.18")),
                                    "induction on r: r = 0 is eq3.17/base; r -> r + 1 (r <= n - 1): "
                                    "differentiate the hypothesis, eq3.17/step with d_j = Delta^r b_j "
                                    "(constant in t), and Delta^r b_{j+1} - Delta^r b_j = Delta^{r+1} b_j "
                                    "(eq3.18 at r + 1)"),
                          FixedCheck(_deriv_exact(EQ317_R, r), "exact differentiation at each n, r")),
          numeric=lambda S: (
                      _num_diff(S, S.r, S.t), tuple(mpmath.factorial(S.n) / mpmath.factorial(S.n - S.r)
                                                    * sum(_delta(S, S.r, q)[k] * _bs(S.n - S.r, q, S.t)
                                                          for q in range(S.n - S.r + 1))
                                                    for k in range(3))), expect=Verdict.PROVED_GENERAL,
          uses=(_id("eq3.17/base"), _id("eq3.17/step"), _id("eq3.18"))),
    claim(label="eq3.19", title="(3.19): d^r/dt^r b^n(0) = n!/(n-r)! Delta^r b_0", section="3.4",
          printed="(3.19)", where="t = 0",
          statement=sp.Eq(sp.Derivative(BEZ, (t, r)).subs(t, 0), sp.factorial(n) / sp.factorial(n - r)
                          * DELTA_R.subs(j, 0)),
          symbols={b: Points(3), n: Natural(0),
                   r: IndexRange(0, n)},
          strategy=Argued(Deduction((_id("eq3.17"), _id("bezier/ends/0")),
                                    "(3.17) at t = 0, and endpoint interpolation (bezier/ends/0) for the "
                                    "polygon Delta^r b_0, ..., Delta^r b_{n-r} of degree n - r"),
                          FixedCheck(_deriv_at(0), "exact at each n, r")),
          numeric=lambda S: (_num_diff(S, S.r, 0), tuple(mpmath.factorial(S.n) / mpmath.factorial(
                      S.n - S.r) * p for p in _delta(S, S.r, 0))), expect=Verdict.PROVED_GENERAL,
          uses=(_id("eq3.17"), _id("bezier/ends/0"))),
    claim(label="eq3.20", title="(3.20): d^r/dt^r b^n(1) = n!/(n-r)! Delta^r b_{n-r}", section="3.4",
          printed="(3.20)", where="t = 1",
          statement=sp.Eq(sp.Derivative(BEZ, (t, r)).subs(t, 1), sp.factorial(n) / sp.factorial(n - r)
                          * DELTA_R.subs(j, n - r)),
          symbols={b: Points(3), n: Natural(0),
                   r: IndexRange(0, n)},
          strategy=Argued(Deduction((_id("eq3.17"), _id("bezier/ends/1")),
                                    "(3.17) at t = 1, and endpoint interpolation (bezier/ends/1) for the "
                                    "polygon Delta^r b_0, ..., Delta^r b_{n-r} of degree n - r"),
                          FixedCheck(_deriv_at(1), "exact at each n, r")),
          numeric=lambda S: (_num_diff(S, S.r, 1), tuple(mpmath.factorial(S.n) / mpmath.factorial(
                      S.n - S.r) * p for p in _delta(S, S.r, S.n - S.r))), expect=Verdict.PROVED_GENERAL,
          uses=(_id("eq3.17"), _id("bezier/ends/1"))),
]
