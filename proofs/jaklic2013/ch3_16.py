"""jaklic2013 §3.16-3.17: rational Bézier curves."""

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
    Positive,
    Real,
    Verdict,
)
from casteljau.strategies.core import PolyIdentity, SumIdentity
from casteljau.strategies.per_degree import (
    PerDegree,
    numeric_pairs,
)
from casteljau.strategies.rational import Argued, Deduction
from casteljau.symbolic.functions import bern
from casteljau.symbolic.linear import LinearDomain

from .ch3_15 import l_2, r_
from .ch3_rational_common import (
    S316,
    S317,
    S3171,
    bez,
    i_,
    nbez,
    ndiff,
    npar,
    npoints,
    nrat,
    nweights,
    pts,
    wts,
)
from .common import KEY, b, claim, j, n, t


# == 3.16-3.17: rational Bézier curves ========================================================
def rat(cs: list[Any], ws: list[Any], x: Any) -> sp.Expr:
    """(3.48) at a fixed degree."""
    return bez([w_ * c for w_, c in zip(ws, cs, strict=True)], x) / bez(ws, x)


def rat_levels(cs: list[Any], ws: list[Any], x: Any) -> tuple[list[list], list[list]]:
    """Explicit W^r_i = sum_k w_{i+k} B^r_k, X^r_i = sum_k w_{i+k} b_{i+k} B^r_k / W^r_i."""
    nn = len(cs) - 1
    W = [[bez(ws[ii:ii + rr + 1], x) for ii in range(nn - rr + 1)] for rr in range(nn + 1)]
    X = [[rat(cs[ii:ii + rr + 1], ws[ii:ii + rr + 1], x) for ii in range(nn - rr + 1)]
         for rr in range(nn + 1)]
    return X, W


def _b_thm13(nn: int) -> list:
    cs, ws = pts(nn + 1), wts(nn + 1)
    x = rat(cs, ws, t)
    wt = bez(ws, t)
    return [(wt * x, bez([w_ * c for w_, c in zip(ws, cs, strict=True)], t)), (wt * 1, bez(ws, t))]


def _b_349(nn: int) -> list:
    ps, ws = pts(nn + 1, "p"), wts(nn + 1)
    x = bez(ps, t) / bez(ws, t)
    return [(bez(ps, t), x * bez(ws, t))]


def _b_unit(nn: int) -> list:
    cs = pts(nn + 1)
    ones = [sp.S.One] * (nn + 1)
    return [(bez(ones, t), sp.S.One), (rat(cs, ones, t), bez(cs, t))]


def _b_350(nn: int) -> list:
    cs, ws = pts(nn + 1), wts(nn + 1)
    X, W = rat_levels(cs, ws, t)
    out = [(X[nn][0], rat(cs, ws, t))]
    for rr in range(1, nn + 1):
        for ii in range(nn - rr + 1):
            out.append((X[rr][ii], (1 - t) * W[rr - 1][ii] / W[rr][ii] * X[rr - 1][ii]
                        + t * W[rr - 1][ii + 1] / W[rr][ii] * X[rr - 1][ii + 1]))
    return out


def _b_351(nn: int) -> list:
    ws = wts(nn + 1)
    W = [[bez(ws[ii:ii + rr + 1], t) for ii in range(nn - rr + 1)] for rr in range(nn + 1)]
    return [(W[rr][ii], (1 - t) * W[rr - 1][ii] + t * W[rr - 1][ii + 1])
            for rr in range(1, nn + 1) for ii in range(nn - rr + 1)]


def _rand_curve(rng: random.Random, lo: int = 1, hi: int = 6) -> tuple[list, list]:
    m_ = rng.randint(lo, hi)
    return npoints(rng, m_ + 1), nweights(rng, m_ + 1)


def _num_thm13(rng: random.Random) -> list:
    cs, ws = _rand_curve(rng, 0)
    tt = npar(rng)
    lifted = nm.homogeneous_lift([(c,) for c in cs], ws)
    X = [nbez([q[k_] for q in lifted], tt) for k_ in range(2)]
    return [(nrat(cs, ws, tt), nm.project(X)[0]), (X[1], nbez(ws, tt))]


def _num_unit(rng: random.Random) -> list:
    cs = npoints(rng, rng.randint(1, 8))
    tt = npar(rng)
    return [(nrat(cs, [1] * len(cs), tt), nbez(cs, tt)),
            (mpmath.fsum(nm.bernstein_basis(len(cs) - 1, tt)), 1)]


def _n_explicit(cs: list, ws: list, tt: Any, r_: int, i_: int) -> tuple[Any, Any]:
    Wv = mpmath.fsum(ws[i_ + k_] * nm.bernstein(k_, r_, tt) for k_ in range(r_ + 1))
    Pv = mpmath.fsum(ws[i_ + k_] * cs[i_ + k_] * nm.bernstein(k_, r_, tt) for k_ in range(r_ + 1))
    return Pv / Wv, Wv


def _num_350(rng: random.Random) -> list:
    cs, ws = _rand_curve(rng)
    tt = npar(rng)
    levels = nm.rational_casteljau([(c,) for c in cs], ws, tt, all_levels=True)
    out = [(levels[-1][0][0][0], nrat(cs, ws, tt))]
    for rr, lev in enumerate(levels):
        for ii, (p, w_) in enumerate(lev):
            xe, we = _n_explicit(cs, ws, tt, rr, ii)
            out += [(p[0], xe), (w_, we)]
    return out


def _ratio(a: Any, x: Any, c: Any) -> Any:
    """ratio(a, x, c) = dist(a, x) / dist(x, c) (the text's definition, §2)."""
    return abs(x - a) / abs(c - x)


A_, D_ = sp.symbols("a d", real=True)
W0, W1 = sp.symbols("W0 W1", positive=True)
Q_ = (W0 * A_ + W1 * D_) / (W0 + W1)
C_ = ((1 - t) * W0 * A_ + t * W1 * D_) / ((1 - t) * W0 + t * W1)
SYM_CR = {A_: Real(), D_: Real(), W0: Positive(), W1: Positive(), t: Interval("1/97", "96/97")}


def _sub(cs: list, ws: list, x: Any, pick: Any) -> tuple[list, list]:
    X, W = rat_levels(cs, ws, x)
    nn = len(cs) - 1
    idx = [pick(nn, ii) for ii in range(nn + 1)]
    return [X[rr][k_] for rr, k_ in idx], [W[rr][k_] for rr, k_ in idx]


S_ = sp.Symbol("s", real=True)


def _b_split(pick: Any, left: bool) -> Any:
    def build(nn: int) -> list:
        cs, ws = pts(nn + 1), wts(nn + 1)
        nb_, nw_ = _sub(cs, ws, t, pick)
        target = t * S_ if left else t + S_ * (1 - t)
        return [(rat(nb_, nw_, S_), rat(cs, ws, target))]

    return build


def _num_split(pick: Any, left: bool) -> Any:
    def f(rng: random.Random) -> list:
        cs, ws = _rand_curve(rng)
        nn = len(cs) - 1
        tt, ss = npar(rng), npar(rng)
        levels = nm.rational_casteljau([(c,) for c in cs], ws, tt, all_levels=True)
        idx = [pick(nn, ii) for ii in range(nn + 1)]
        nb_ = [levels[rr][k_][0][0] for rr, k_ in idx]
        nw_ = [levels[rr][k_][1] for rr, k_ in idx]
        target = tt * ss if left else tt + ss * (1 - tt)
        return [(nrat(nb_, nw_, ss), nrat(cs, ws, target))]

    return f


PICK54 = lambda nn, i_: (i_, 0)  # noqa: E731  b_i = b_0^i, w_i = w_0^i
PICK55 = lambda nn, i_: (i_, nn - i_)  # noqa: E731  as printed: b_i = b_{n-i}^i
PICK55C = lambda nn, i_: (nn - i_, i_)  # noqa: E731  corrected: b_i = b_i^{n-i}


def _pw(nn: int) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    cs, ws = pts(nn + 1), wts(nn + 1)
    p = bez([w_ * c for w_, c in zip(ws, cs, strict=True)], t)
    w_ = bez(ws, t)
    return p, w_, p / w_


def _b_356p(nn: int) -> list:
    p, w_, x = _pw(nn)
    return [(sp.diff(p, t), sp.diff(w_, t) * x + w_ * sp.diff(x, t))]


def _b_356(nn: int) -> list:
    p, w_, x = _pw(nn)
    return [(sp.diff(x, t), (sp.diff(p, t) - sp.diff(w_, t) * x) / w_)]


R_MAX = 3


def _b_leib(nn: int) -> list:
    p, w_, x = _pw(nn)
    return [(sp.diff(p, t, rr), sp.Add(*[sp.binomial(rr, jj) * sp.diff(w_, t, jj)
                                         * sp.diff(x, t, rr - jj) for jj in range(rr + 1)]))
            for rr in range(R_MAX + 1)]


def _b_357(nn: int) -> list:
    p, w_, x = _pw(nn)
    return [(sp.diff(x, t, rr), (sp.diff(p, t, rr) - sp.Add(*[
        sp.binomial(rr, jj) * sp.diff(w_, t, jj) * sp.diff(x, t, rr - jj)
        for jj in range(1, rr + 1)])) / w_) for rr in range(1, R_MAX + 1)]


def _nfuncs(rng: random.Random) -> tuple[Any, Any, Any, Any]:
    cs, ws = _rand_curve(rng, 1, 4)
    pf = lambda z: nbez([w_ * c for w_, c in zip(ws, cs, strict=True)], z)  # noqa: E731
    wf = lambda z: nbez(ws, z)  # noqa: E731
    xf = lambda z: nrat(cs, ws, z)  # noqa: E731
    return pf, wf, xf, (cs, ws)


def _num_356(rng: random.Random) -> list:
    pf, wf, xf, (cs, ws) = _nfuncs(rng)
    tt = npar(rng)
    xd = nm.rational_derivative([(c,) for c in cs], ws, tt)[0]
    return [(mpmath.diff(pf, tt), mpmath.diff(wf, tt) * xf(tt) + wf(tt) * xd),
            (xd, (mpmath.diff(pf, tt) - mpmath.diff(wf, tt) * xf(tt)) / wf(tt))]


def _num_leib(rng: random.Random) -> list:
    pf, wf, xf, _ = _nfuncs(rng)
    tt = npar(rng)
    out = []
    for rr in range(R_MAX + 1):
        lhs = ndiff(pf, tt, rr)
        rhs = mpmath.fsum(nm.binom(rr, jj) * ndiff(wf, tt, jj) * ndiff(xf, tt, rr - jj)
                          for jj in range(rr + 1))
        out.append((lhs, rhs))
        if rr:
            out.append((ndiff(xf, tt, rr), (lhs - (rhs - wf(tt) * ndiff(xf, tt, rr))) / wf(tt)))
    return out


SYM_W = {n: Natural(0), t: Interval(0, 1)}
wb, wpt = sp.IndexedBase("wb"), sp.IndexedBase("w")  # lifted points w_k b_k; weights w_k


def REC_X(rr: Any, ii: Any) -> sp.Expr:
    """X_i^r = sum_k (w b)_{i+k} B_k^r(t), the de Casteljau point of the lifted polygon."""
    return sp.Sum(wb[ii + l_2] * bern(l_2, rr, t), (l_2, 0, rr))


def REC_W(rr: Any, ii: Any) -> sp.Expr:
    """w_i^r = sum_k w_{i+k} B_k^r(t)."""
    return sp.Sum(wpt[ii + l_2] * bern(l_2, rr, t), (l_2, 0, rr))


def _nx(S: Any, rr: int, ii: int) -> Any:
    return mpmath.fsum(S.wb[(ii + q, 0)][0] * nm.bernstein(q, rr, S.t) for q in range(rr + 1))
FIXED_RAT = ("PROVED_FIXED: the rational curve is built explicitly for each fixed n (weights "
             "positive symbols) and the identity is exact rational-function arithmetic.")

CLAIMS: list[Claim] = [
    claim(label="thm13",
          title="Izrek 13: the projection of the R^4 Bézier curve with points (w_i b_i, w_i) is "
                "(3.48)", section=S316, printed="Izrek 13, (3.48)",
          where="x(t) = sum w_i b_i B_i / sum w_j B_j",
          statement=sp.Eq(sp.Symbol(r"\mathbf{x}(t)"), sp.Sum(sp.Indexed("w", j) * b[j] * bern(j, n, t),
                                                               (j, 0, n))
                          / sp.Sum(sp.Indexed("w", j) * bern(j, n, t), (j, 0, n)), evaluate=False),
          symbols=SYM_W,
          strategy=PerDegree(_b_thm13, "w(t) [x(t); 1] = sum [w_i b_i; w_i] B_i^n(t)",
                             numeric_pairs(_num_thm13), positive=()), expect=Verdict.PROVED_FIXED,
          note=FIXED_RAT),
    claim(label="eq3.49", title="(3.49): sum p_i B_i = x(t) sum w_i B_i, x as displayed after it",
          section=S316, printed="(3.49)", where="Iz prve komponente",
          statement=sp.Eq(sp.Sum(sp.Indexed("p", j) * bern(j, n, t), (j, 0, n)),
                          sp.Symbol(r"\mathbf{x}(t)") * sp.Sum(sp.Indexed("w", j) * bern(j, n, t), (j, 0, n)),
                          evaluate=False), symbols=SYM_W,
          strategy=PerDegree(_b_349, "x = sum p_i B_i / sum w_i B_i", numeric_pairs(_num_thm13)),
          expect=Verdict.PROVED_FIXED, note=FIXED_RAT),
    claim(label="thm13/unit-weights", title="all w_i = 1: the denominator of (3.48) is 1, a polynomial curve",
          section=S316, printed="after Izrek 13", where="Če vzamemo vse uteži enake 1",
          statement=sp.Eq(sp.Sum(bern(j, n, t), (j, 0, n)), 1, evaluate=False), symbols=SYM_W,
          strategy=PerDegree(_b_unit, "sum B_j^n = 1 and (3.48) = sum b_j B_j^n at w = 1",
                             numeric_pairs(_num_unit)), expect=Verdict.PROVED_FIXED,
          note="Partition of unity for symbolic n is not an identity between sums over points; "
               "checked per degree."),
    claim(label="eq3.50/lift",
          title="the lifted points X_i^r = sum_k (w b)_{i+k} B_k^r satisfy X_i^r = "
                "(1-t) X_i^{r-1} + t X_{i+1}^{r-1}", section=S317, printed="(3.50)",
          where="de Casteljau on the homogeneous points (w_i b_i, w_i)",
          statement=sp.Eq(REC_X(r_, i_), (1 - t) * REC_X(r_ - 1, i_) + t * REC_X(r_ - 1, i_ + 1)),
          symbols={wb: Points(1), n: Natural(1), r_: IndexRange(1, n), i_: IndexRange(0, n - r_),
                   t: Interval(0, 1)},
          strategy=SumIdentity(REC_X(r_, i_), (1 - t) * REC_X(r_ - 1, i_) + t * REC_X(r_ - 1, i_ + 1), (t,),
                               params=(r_, i_), param_domain=LinearDomain((r_, i_), [r_ - 1, i_]),
                               grid="domain"),
          numeric=lambda S: (_nx(S, S.r, S.i), (1 - S.t) * _nx(S, S.r - 1, S.i)
                             + S.t * _nx(S, S.r - 1, S.i + 1)), expect=Verdict.PROVED_GENERAL,
          note="(w b)_k stands for the lifted point w_k b_k (independent points); the same "
               "identity with (w b) replaced by w is (3.51)."),
    claim(label="eq3.50", title="(3.50): rational de Casteljau; b_0^n(t) = x(t)", section=S317,
          printed="(3.50)",
          where="b_i^r = (1-t) w_i^{r-1}/w_i^r b_i^{r-1} + t w_{i+1}^{r-1}/w_i^r b_{i+1}^{r-1}",
          statement=sp.Symbol(r"\mathbf{b}_i^r=(1-t)\frac{w_i^{r-1}}{w_i^r}\mathbf{b}_i^{r-1}+t\frac{w_{i+1}"
                              r"^{r-1}}{w_i^r}\mathbf{b}_{i+1}^{r-1}"), symbols=SYM_W,
          strategy=Argued(Deduction((f"{KEY}:eq3.50/lift", f"{KEY}:eq3.51"),
                                    "with w_i^r = sum_k w_{i+k} B_k^r (eq3.51) and X_i^r = sum_k w_{i+k} "
                                    "b_{i+k} B_k^r (eq3.50/lift) the recursion of X, divided by w_i^r > 0 "
                                    "(positive weights, t in [0, 1]), is (3.50) for b_i^r = X_i^r / w_i^r; "
                                    "at r = n, i = 0 this is (3.48)"),
                          PerDegree(_b_350, "explicit b_i^r = sum w_{i+k} b_{i+k} B_k^r / w_i^r satisfies "
                                    "(3.50) at every level; level n is (3.48)", numeric_pairs(_num_350))),
          expect=Verdict.PROVED_GENERAL, uses=(f"{KEY}:eq3.50/lift", f"{KEY}:eq3.51")),
    claim(label="eq3.51", title="(3.51): w_i^r = (1-t) w_i^{r-1} + t w_{i+1}^{r-1}", section=S317,
          printed="(3.51)", where="weights by de Casteljau",
          statement=sp.Symbol(r"w_i^r(t)=(1-t)w_i^{r-1}(t)+tw_{i+1}^{r-1}(t)"), symbols=SYM_W,
          strategy=Argued(SumIdentity(REC_W(r_, i_), (1 - t) * REC_W(r_ - 1, i_) + t * REC_W(r_ - 1, i_ + 1),
                                      (t,), params=(r_, i_), param_domain=LinearDomain((r_, i_), [r_ - 1,
                                                                                                  i_]),
                                      grid="domain"),
                          PerDegree(_b_351, "explicit w_i^r = sum w_{i+k} B_k^r at every level",
                                    numeric_pairs(_num_350))), expect=Verdict.PROVED_GENERAL,
          note="All r >= 1, i >= 0 with w_i^r = sum_k w_{i+k} B_k^r(t) (Izrek 5 for the weights); "
               "the coefficient of each weight is Pascal's rule, merged blocks."),
    claim(label="eq3.53/q0", title="at r = 0, (3.53) gives q_i = (w_i b_i + w_{i+1} b_{i+1})/(w_i + w_{i+1})",
          section=S317, printed="after (3.53)", where="Pri r = 0 iz (3.53) sledi",
          statement=sp.Eq((Q_ - A_) / (D_ - Q_), W1 / W0, evaluate=False), symbols=SYM_CR,
          strategy=PolyIdentity((Q_ - A_) / (D_ - Q_), W1 / W0, (A_, D_, W0, W1), nonzero=(D_ - A_,)),
          numeric=lambda S: (_ratio(S.a, (S.W0 * S.a + S.W1 * S.d) / (S.W0 + S.W1), S.d),
                             S.W1 / S.W0), expect=Verdict.PROVED_GENERAL,
          note="Points on the line as coordinates a = b_i, d = b_{i+1}; for positive weights q "
               "lies between them, so the signed ratio is the distance ratio of §2."),
    claim(label="cross-ratio", title="cr(b_i^r, q_i^r, b_i^{r+1}, b_{i+1}^r) = (1-t)/t for all r, i",
          section=S317, printed="after (3.53)", where="iz (3.52) z uporabo (3.53) in (3.50)",
          statement=sp.Eq(((Q_ - A_) / (D_ - Q_)) / ((C_ - A_) / (D_ - C_)), (1 - t) / t, evaluate=False),
          symbols=SYM_CR,
          strategy=PolyIdentity(((Q_ - A_) / (D_ - Q_)) / ((C_ - A_) / (D_ - C_)), (1 - t) / t,
                                (A_, D_, W0, W1, t), nonzero=(D_ - A_,)),
          numeric=lambda S: (_ratio(S.a, (S.W0 * S.a + S.W1 * S.d) / (S.W0 + S.W1), S.d)
                             / _ratio(S.a, ((1 - S.t) * S.W0 * S.a + S.t * S.W1 * S.d)
                                      / ((1 - S.t) * S.W0 + S.t * S.W1), S.d), (1 - S.t) / S.t),
          expect=Verdict.PROVED_GENERAL,
          note="a = b_i^r, d = b_{i+1}^r, W0 = w_i^r, W1 = w_{i+1}^r (any r, i), b_i^{r+1} by "
               "(3.50)-(3.51), q_i^r by (3.53); t in (0, 1)."),
    claim(label="eq3.54", title="(3.54): the control points and weights of [0, t] are b_0^i(t), w_0^i",
          section=S317, printed="(3.54)", where="Kontrolne točke in uteži glede na interval [0, t]",
          statement=sp.Symbol(r"\mathbf{b}_i=\mathbf{b}_0^i(t),\ w_i=w_0^i"),
          symbols={n: Natural(0), t: Interval(0, 1), S_: Interval(0, 1)},
          strategy=PerDegree(_b_split(PICK54, True), "the new rational curve at s equals x(t s)",
                             numeric_pairs(_num_split(PICK54, True)), hi=3), expect=Verdict.PROVED_FIXED,
          note=FIXED_RAT + " Degrees n <= 3 (cost of cancelling in t, s)."),
    claim(label="eq3.55", title="(3.55) AS PRINTED: the control points of [t, 1] are b_{n-i}^i(t), w_{n-i}^i",
          section=S317, printed="(3.55)", where="glede na [t, 1] pa",
          statement=sp.Symbol(r"\mathbf{b}_i=\mathbf{b}_{n-i}^i(t),\ w_i=w_{n-i}^i"),
          symbols={n: Natural(0), t: Interval(0, 1), S_: Interval(0, 1)},
          strategy=PerDegree(_b_split(PICK55, False), "the new rational curve at s vs x(t + s(1-t))",
                             numeric_pairs(_num_split(PICK55, False)), hi=3), expect=Verdict.REFUTED,
          corrected_by=f"{KEY}:eq3.55-corrected",
          note="As printed the polygon is listed in reverse: b_0 = b_n^0 = b_n is the end at "
               "parameter 1, b_n = b_0^n(t) = x(t); it is the polygon of [t, 1] traversed from 1 "
               "to t.  The sub-curve of [t, 1] in the increasing parameter has b_i = b_i^{n-i}(t), "
               "w_i = w_i^{n-i} (eq3.55-corrected).  (3.59) uses the same reversed indexing "
               "correctly, because there it describes the segment [1, t].  Counterexample n = 1."),
    claim(label="eq3.55-corrected", title="(3.55) corrected: b_i = b_i^{n-i}(t), w_i = w_i^{n-i} on [t, 1]",
          section=S317, printed="(3.55)", where="corrected order",
          statement=sp.Symbol(r"\mathbf{b}_i=\mathbf{b}_i^{n-i}(t),\ w_i=w_i^{n-i}"),
          symbols={n: Natural(0), t: Interval(0, 1), S_: Interval(0, 1)},
          strategy=PerDegree(_b_split(PICK55C, False), "the new rational curve at s equals x(t + s(1-t))",
                             numeric_pairs(_num_split(PICK55C, False)), hi=3), expect=Verdict.PROVED_FIXED,
          corrects=f"{KEY}:eq3.55", note=FIXED_RAT + " Degrees n <= 3."),
    claim(label="eq3.56/product", title="p'(t) = w'(t) x(t) + w(t) x'(t)", section=S3171,
          printed="before (3.56)", where="Potem je",
          statement=sp.Symbol(r"\dot{\mathbf{p}}=\dot{w}\mathbf{x}+w\dot{\mathbf{x}}"), symbols=SYM_W,
          strategy=PerDegree(_b_356p, "exact differentiation, p = w x of (3.49)", numeric_pairs(_num_356),
                             hi=3), expect=Verdict.PROVED_FIXED, note=FIXED_RAT + " Degrees n <= 3."),
    claim(label="eq3.56", title="(3.56): x' = (p' - w' x) / w", section=S3171, printed="(3.56)",
          where="Izrazimo x'",
          statement=sp.Symbol(r"\dot{\mathbf{x}}=\frac{1}{w}[\dot{\mathbf{p}}-\dot{w}\mathbf{x}]"),
          symbols=SYM_W, strategy=PerDegree(_b_356, "exact differentiation", numeric_pairs(_num_356), hi=3),
          expect=Verdict.PROVED_FIXED, note=FIXED_RAT + " Degrees n <= 3."),
    claim(label="leibniz", title="Leibniz: p^(r) = sum_j C(r,j) w^(j) x^(r-j)", section=S3171,
          printed="before (3.57)", where="Leibnitzovo pravilo",
          statement=sp.Symbol(r"\mathbf{p}^{(r)}=\sum_{j=0}^r\binom{r}{j}w^{(j)}\mathbf{x}^{(r-j)}"),
          symbols=SYM_W, strategy=PerDegree(_b_leib, f"r = 0..{R_MAX}", numeric_pairs(_num_leib), hi=2),
          expect=Verdict.PROVED_FIXED, note=FIXED_RAT + f" Degrees n <= 2, orders r <= {R_MAX} (cost)."),
    claim(label="eq3.57", title="(3.57): x^(r) = (p^(r) - sum_{j>=1} C(r,j) w^(j) x^(r-j)) / w",
          section=S3171, printed="(3.57)", where="rekurzivno formulo",
          statement=sp.Symbol(r"\mathbf{x}^{(r)}=\frac{1}{w}[\mathbf{p}^{(r)}-\sum_{j=1}^r\binom{r}{j}w^{(j)}"
                              r"\mathbf{x}^{(r-j)}]"), symbols=SYM_W,
          strategy=PerDegree(_b_357, f"r = 1..{R_MAX}", numeric_pairs(_num_leib), hi=2),
          expect=Verdict.PROVED_FIXED, note=FIXED_RAT + f" Degrees n <= 2, orders r <= {R_MAX} (cost)."),
]
