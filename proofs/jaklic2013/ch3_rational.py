r"""jaklic2013 Poglavje 3, §3.11 (end) - §3.18: variation diminishing (Izrek 11), degree
reduction ((3.35)-(3.37)), Bézier functions (3.38), integrals ((3.39)-(3.41), Izrek 12), the
barycentric and blossom forms ((3.42)-(3.47)), rational Bézier curves (Izrek 13, (3.48)-(3.57))
and composite curves ((3.58)-(3.62), Izrek 14, C^1, G^1).

Claims, in the order of this module: ``thm11``, ``thm11/elevation-step``, ``thm11/corollary``,
``eq3.35``, ``eq3.36``, ``eq3.37``, ``eq3.36/recovers``, ``eq3.38``, ``eq3.38/interval``,
``eq3.39``, ``thm12/line1``, ``thm12/line2``, ``thm12``, ``thm12/iterate``,
``eq3.41/telescoping``, ``eq3.41/antiderivative``, ``eq3.41/ends``, ``eq3.41``, ``eq3.40``,
``eq3.42`` (as printed: refuted), ``eq3.42-corrected``, ``eq3.42/classic``, ``eq3.43/base``,
``eq3.43/step``, ``eq3.43/point``, ``eq3.43``, ``eq3.43/vector-sum``, ``eq3.43/vector``,
``eq3.44``, ``eq3.46/partials``, ``eq3.46``, ``eq3.46/second``, ``eq3.46/blossom-last``,
``eq3.46/blossom``, ``eq3.47/blossom-form``, ``eq3.47``, ``eq3.47/order``, ``euler``, ``thm13``,
``eq3.49``, ``thm13/unit-weights``, ``eq3.50/lift``, ``eq3.50``, ``eq3.51``, ``eq3.53/q0``,
``cross-ratio``, ``eq3.54``, ``eq3.55`` (as printed: refuted), ``eq3.55-corrected``,
``eq3.56/product``, ``eq3.56``, ``leibniz``, ``eq3.57``, ``eq3.58``, ``eq3.59``,
``eq3.59/free-end``, ``thm14``, ``thm14/if``, ``thm14/only-if``, ``eq3.61/step``, ``eq3.61``,
``eq3.62``, ``eq3.62/ratio``, ``g1/from-c1``, ``g1/reparam``, ``thm11/converse/curvature``,
``thm11/converse/half-plane``, ``thm11/converse/polygon``, ``thm11/corollary-converse``.

Fixed-degree claims build both sides as explicit rational functions of independent scalar
control points ``b0, b1, ...`` (one symbol per point stands for every coordinate), positive
weights ``w0, w1, ...`` and the parameters; derivatives are carried out exactly.  The numeric
encodings use only mpmath, fractions and :mod:`casteljau.numeric`.
"""

from __future__ import annotations

import random
from fractions import Fraction
from typing import Any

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
    Real,
    Verdict,
    awaiting_kernel,
)
from casteljau.model.outcome import NumericOutcome
from casteljau.strategies.core import IndexInequality, PolyIdentity, SumIdentity, Telescoping
from casteljau.strategies.numcheck import tolerance
from casteljau.strategies.per_degree import (
    NumericOnly,
    PerDegree,
    SolutionSetsEqual,
    curve_crossings,
    elevate,
    numeric_pairs,
    polygon_crossings,
)
from casteljau.strategies.rational import AllOf, Argued, Deduction
from casteljau.symbolic.functions import bern, binom
from casteljau.symbolic.linear import LinearDomain
from casteljau.symbolic.sums import differentiate

from .common import KEY, b, j, n, src, t, u, v

__all__ = ["CLAIMS"]

S311, S314, S315 = "3.11", "3.14", "3.15"
S316, S317, S3171, S318 = "3.16", "3.17", "3.17.1", "3.18"
h0, h1, alpha = sp.symbols("h0 h1 alpha", positive=True)  # Δu_0, Δu_1, the G^1 factor
l_ = sp.Symbol("l", integer=True)
x_ = sp.Symbol("x", real=True)
i_ = sp.Symbol("i", integer=True)
d1, d2 = sp.symbols("d1 d2", real=True)  # a direction vector d = (d1, d2)
POS = (h0, h1)


def B(k_: int, m_: int, x: Any) -> sp.Expr:
    """B_k^m(x) at fixed integers (zero outside 0..m)."""
    if k_ < 0 or k_ > m_:
        return sp.S.Zero
    return sp.binomial(m_, k_) * x**k_ * (1 - x) ** (m_ - k_)


def pts(count: int, name: str = "b") -> list[sp.Symbol]:
    return list(sp.symbols(f"{name}0:{count}", real=True))


def wts(count: int) -> list[sp.Symbol]:
    return list(sp.symbols(f"w0:{count}", positive=True))


def bez(cs: list[Any], x: Any) -> sp.Expr:
    m_ = len(cs) - 1
    return sp.Add(*[c * B(k_, m_, x) for k_, c in enumerate(cs)])


def hom(cs: list[Any], uu: Any, vv: Any) -> sp.Expr:
    """The barycentric form (3.42): sum_{i+j=m} m!/(i! j!) u^i v^j c_j."""
    m_ = len(cs) - 1
    return sp.Add(*[sp.factorial(m_) / (sp.factorial(m_ - jj) * sp.factorial(jj)) * uu ** (m_ - jj)
                    * vv**jj * c for jj, c in enumerate(cs)])


def casteljau_levels(cs: list[Any], steps: list[tuple[Any, Any]]) -> list[list[sp.Expr]]:
    """(3.43) with the argument ``steps[r-1] = (u_r, v_r)`` at level r."""
    levels = [list(cs)]
    for uu, vv in steps:
        prev = levels[-1]
        levels.append([uu * prev[k_] + vv * prev[k_ + 1] for k_ in range(len(prev) - 1)])
    return levels


def fwd(cs: list[Any], r_: int) -> list[Any]:
    """Forward differences Δ^r c_j."""
    out = list(cs)
    for _ in range(r_):
        out = [out[k_ + 1] - out[k_] for k_ in range(len(out) - 1)]
    return out


def claim(label: str, title: str, section: str, printed: str, where: str, statement: Any,
          strategy: Any, symbols: dict | None = None, numeric: Any = None,
          expect: Verdict = Verdict.PROVED_FIXED, kind: Kind = Kind.IDENTITY, **kw: Any) -> Claim:
    return Claim(id=f"{KEY}:{label}", title=title, source=src(section, printed, where), kind=kind,
                 statement=statement, symbols=symbols or {n: Natural(0)}, strategy=strategy,
                 numeric=numeric, expect=expect, **kw)


# -- numeric helpers (mpmath, Fractions, casteljau.numeric only) ------------------------------


def rq(rng: random.Random, lo: int = -5, hi: int = 5) -> Fraction:
    return nm.random_rational(rng, lo, hi, 97)


def mp(x: Any) -> mpmath.mpf:
    return nm.to_mpf(x)


def nbez(cs: list[Any], x: Any) -> Any:
    m_ = len(cs) - 1
    return mpmath.fsum(nm.bernstein(k_, m_, x) * c for k_, c in enumerate(cs))


def npoints(rng: random.Random, count: int) -> list[mpmath.mpf]:
    return [mp(rq(rng)) for _ in range(count)]


def nweights(rng: random.Random, count: int) -> list[mpmath.mpf]:
    return [mp(Fraction(rng.randint(1, 400), rng.randint(1, 97))) for _ in range(count)]


def npar(rng: random.Random) -> mpmath.mpf:
    return mp(Fraction(rng.randint(1, 96), 97))


def nrat(cs: list[Any], ws: list[Any], x: Any) -> Any:
    return nm.rational_bezier([(c,) for c in cs], ws, x)[0]


def ndiff(f: Any, x: Any, k_: int) -> Any:
    return f(x) if k_ == 0 else mpmath.diff(f, x, k_)


def nlevels(cs: list[Any], uu: Any, vv: Any, r_: int) -> list[Any]:
    lev = list(cs)
    for _ in range(r_):
        lev = [uu * lev[k_] + vv * lev[k_ + 1] for k_ in range(len(lev) - 1)]
    return lev


# == 3.11: Izrek 11, variation diminishing ==================================================


def _count_check(trial: Any, count: int, method: str) -> Any:
    def check(digits: int, seed: int) -> NumericOutcome:
        rng = random.Random(seed)
        bad: list[str] = []
        for _ in range(count):
            msg = trial(rng)
            if msg:
                bad.append(msg)
        return NumericOutcome(ok=not bad, digits=digits, max_error=mpmath.mpf(len(bad)),
                              points=count, tolerance=tolerance(digits), method=method,
                              worst={"violations": bad[:3]} if bad else None)

    return check


def _plane_values(rng: random.Random, deg: int, dim: int) -> list[Fraction]:
    """Signed distances (up to a positive factor) of random control points from a random
    plane (line) through a random convex combination of them; exact Fractions."""
    P = [[rq(rng) for _ in range(dim)] for _ in range(deg + 1)]
    nrm = [rq(rng) for _ in range(dim)]
    lam = [Fraction(rng.randint(1, 9)) for _ in P]
    c = sum(lm * sum(a * x for a, x in zip(nrm, p, strict=True)) for lm, p in zip(lam, P, strict=True))
    c /= sum(lam)
    return [sum(a * x for a, x in zip(nrm, p, strict=True)) - c for p in P]


def _thm11_trial(rng: random.Random) -> str:
    vals = _plane_values(rng, rng.randint(1, 7), 3)
    cc, pc = curve_crossings(vals), polygon_crossings(vals)
    return "" if cc <= pc else f"curve meets the plane {cc} times, polygon {pc}"


def _elev_trial(rng: random.Random) -> str:
    vals = _plane_values(rng, rng.randint(1, 7), 3)
    before, after = polygon_crossings(vals), polygon_crossings(elevate(vals))
    return "" if after <= before else f"E P meets the plane {after} times, P {before}"


def _convex_trial(rng: random.Random) -> str:
    """Control points on the unit circle in angular order (a convex polygon), a random line."""
    deg = rng.randint(2, 7)
    ss = sorted({Fraction(rng.randint(-400, 400), 97) for _ in range(deg + 1)})
    P = [((1 - s_ * s_) / (1 + s_ * s_), 2 * s_ / (1 + s_ * s_)) for s_ in ss]
    nrm = (rq(rng), rq(rng))
    q = (rq(rng, -1, 1), rq(rng, -1, 1))
    vals = [nrm[0] * (p[0] - q[0]) + nrm[1] * (p[1] - q[1]) for p in P]
    if polygon_crossings(vals) > 2:
        return f"polygon not convex: {polygon_crossings(vals)} crossings"
    cc = curve_crossings(vals)
    return "" if cc <= 2 else f"curve meets a line {cc} times"


THM11_NOTE = ("The proof is a limit argument (degree elevation, (2.10), convergence (3.33)); here "
              "the statement is checked on seeded random polygons: the intersections are counted "
              "exactly (rational arithmetic, Sturm sequences for the curve's roots in [0, 1]).")

CLAIMS: list[Claim] = [
    claim("thm11", "Izrek 11: a Bézier curve meets a plane at most as often as its polygon", S311,
          "Izrek 11", "seka ravnino R v kvečjemu toliko točkah",
          sp.Symbol(r"\#(\mathcal{B}P\cap\mathcal{R})\le\#(P\cap\mathcal{R})"),
          NumericOnly(THM11_NOTE, _count_check(_thm11_trial, 300, "exact crossing counts at "
                                               "300 seeded random polygons and planes")),
          kind=Kind.INEQUALITY, expect=Verdict.NUMERIC_ONLY, note=THM11_NOTE),
    claim("thm11/elevation-step", "proof of Izrek 11: E^r P meets a plane at most as often as "
          "E^(r-1) P", S311, "Dokaz Izreka 11", "kvečjemu toliko presečišč ... kot E^{r-1}P",
          sp.Symbol(r"\#(\mathcal{E}P\cap\mathcal{R})\le\#(P\cap\mathcal{R})"),
          NumericOnly("rests on (2.10) (ch. 2)", _count_check(
              _elev_trial, 300, "exact crossing counts before/after one elevation")),
          kind=Kind.INEQUALITY, expect=Verdict.NUMERIC_ONLY, note=THM11_NOTE),
    claim("thm11/corollary", "Posledica: a convex control polygon gives a convex Bézier curve",
          S311, "Posledica", "Konveksni kontrolni poligon določa konveksno Bézierovo krivuljo",
          sp.Symbol(r"\#(\mathcal{B}P\cap\ell)\le 2"),
          NumericOnly("a consequence of Izrek 11 in the plane", _count_check(
              _convex_trial, 300, "exact crossing counts, convex polygons on the unit circle")),
          kind=Kind.INEQUALITY, expect=Verdict.NUMERIC_ONLY, note=THM11_NOTE),
]


# == 3.12: degree reduction; 3.13: Bézier functions =============================================
cpt = sp.IndexedBase("c")  # the polygon of degree n - 1 of (3.35)-(3.37)
B335 = i_ / n * cpt[i_ - 1] + (n - i_) / n * cpt[i_]  # the right side of (3.35)
EQ335_L = sp.Sum((j / n * cpt[j - 1] + (n - j) / n * cpt[j]) * bern(j, n, t), (j, 0, n))
EQ335_R = sp.Sum(cpt[j] * bern(j, n - 1, t), (j, 0, n - 1))
C336 = (n * b[i_] - i_ * cpt[i_ - 1]) / (n - i_)  # (3.36)
C337 = (n * b[i_] - (n - i_) * cpt[i_]) / i_  # (3.37), the value of c_{i-1}
S312, S313 = "3.12", "3.13"
ia, ib = sp.symbols("a_int b_int", real=True)  # the interval [a, b] after (3.38)
D_RED = LinearDomain((n, i_), [n - 1, i_, n - 1 - i_])  # i = 0..n-1
D_RED37 = LinearDomain((n, i_), [n - 1, i_ - 1, n - i_])  # i = n..1


def _nred(S: Any) -> tuple[list, list]:
    """A random polygon c of degree n - 1 and its elevation b by (3.35) (first coordinates)."""
    cs = [S.c[(q, 0)][0] for q in range(S.n)]
    bs = [(mpmath.mpf(q) / S.n * (cs[q - 1] if q >= 1 else 0)
           + mpmath.mpf(S.n - q) / S.n * (cs[q] if q < S.n else 0)) for q in range(S.n + 1)]
    return cs, bs


def _reduce_exact(nn: int) -> list[tuple[Any, Any]]:
    """For symbolic c of degree n - 1 and b = E c by (3.35): (3.36) from i = 0 up and (3.37)
    from i = n down return c exactly."""
    cs = list(sp.symbols(f"c0:{nn}", real=True))
    bs = [sp.Rational(q, nn) * (cs[q - 1] if q >= 1 else 0)
          + sp.Rational(nn - q, nn) * (cs[q] if q < nn else 0) for q in range(nn + 1)]
    fw: list[Any] = []
    for q in range(nn):
        fw.append((nn * bs[q] - (q * fw[q - 1] if q >= 1 else 0)) / (nn - q))
    bw: list[Any] = [0] * nn
    for q in range(nn, 0, -1):
        bw[q - 1] = (nn * bs[q] - ((nn - q) * bw[q] if q < nn else 0)) / q
    return [(sp.expand(x), y) for x, y in zip(fw + bw, cs + cs, strict=True)]


def _num_recovers(rng: random.Random) -> list:
    cs = [(c_,) for c_ in npoints(rng, rng.randint(1, 8))]
    bs = nm.elevate(cs)
    return [(p[0], q[0]) for red in (nm.reduce_forward(bs), nm.reduce_backward(bs))
            for p, q in zip(red, cs, strict=True)]


CLAIMS += [
    claim("eq3.35", "(3.35): b_i = (i/n) c_{i-1} + ((n-i)/n) c_i describes the curve c^{n-1}",
          S312, "(3.35)", "Predpostavimo, da smo dobili b^n iz c^{n-1} z višanjem stopnje",
          sp.Eq(EQ335_L, EQ335_R, evaluate=False),
          SumIdentity(EQ335_L, EQ335_R, (t,), min_n=1, param_domain=LinearDomain((n,), [n - 1])),
          symbols={n: Natural(1), cpt: Points(1), t: Interval(0, 1)},
          numeric=lambda S: (mpmath.fsum(b_ * nm.bernstein(q, S.n, S.t)
                                         for q, b_ in enumerate(_nred(S)[1])),
                             mpmath.fsum(c_ * nm.bernstein(q, S.n - 1, S.t)
                                         for q, c_ in enumerate(_nred(S)[0]))),
          expect=Verdict.PROVED_GENERAL, uses=(f"{KEY}:eq3.31",),
          note="(3.31) at degree n - 1 (c_{-1} and c_n have coefficient 0); the polygon (3.35) of "
               "degree n describes the same curve as c, for all n >= 1."),
    claim("eq3.36", "(3.36): c_i = (n b_i - i c_{i-1})/(n - i), i = 0..n-1, is (3.35) solved for c_i",
          S312, "(3.36)", "Iz te enačbe lahko izrazimo dve rekurzivni formuli",
          sp.Eq(cpt[i_], C336, evaluate=False),
          AllOf((SumIdentity(C336.subs(b[i_], B335), cpt[i_], (), params=(n, i_),
                             param_domain=D_RED, grid="domain"),
                 SumIdentity(B335.subs(cpt[i_], C336), b[i_], (), params=(n, i_),
                             param_domain=D_RED, grid="domain"))),
          symbols={n: Natural(1), i_: IndexRange(0, n - 1), cpt: Points(1)},
          numeric=lambda S: (_nred(S)[0][S.i], (S.n * _nred(S)[1][S.i] - S.i * (
              _nred(S)[0][S.i - 1] if S.i else 0)) / (S.n - S.i)),
          expect=Verdict.PROVED_GENERAL,
          note="Both directions for every n >= 1 and 0 <= i <= n - 1: (3.35) at i gives (3.36), "
               "and (3.36) put into (3.35) gives b_i back (n - i >= 1, so the division is "
               "exact)."),
    claim("eq3.37", "(3.37): c_{i-1} = (n b_i - (n-i) c_i)/i, i = n..1, is (3.35) solved for "
          "c_{i-1}", S312, "(3.37)", "Iz te enačbe lahko izrazimo dve rekurzivni formuli",
          sp.Eq(cpt[i_ - 1], C337, evaluate=False),
          AllOf((SumIdentity(C337.subs(b[i_], B335), cpt[i_ - 1], (), params=(n, i_),
                             param_domain=D_RED37, grid="domain"),
                 SumIdentity(B335.subs(cpt[i_ - 1], C337), b[i_], (), params=(n, i_),
                             param_domain=D_RED37, grid="domain"))),
          symbols={n: Natural(1), i_: IndexRange(1, n), cpt: Points(1)},
          numeric=lambda S: (_nred(S)[0][S.i - 1], (S.n * _nred(S)[1][S.i] - (S.n - S.i) * (
              _nred(S)[0][S.i] if S.i < S.n else 0)) / S.i),
          expect=Verdict.PROVED_GENERAL,
          note="Both directions for every n >= 1 and 1 <= i <= n (i >= 1, so the division is "
               "exact)."),
    claim("eq3.36/recovers", "on an elevated polygon b = E c, (3.36) from i = 0 up and (3.37) from "
          "i = n down return c exactly", S312, "(3.36), (3.37)",
          "Enačba (3.36) je dobra aproksimacija v okolici b_0, (3.37) pa v okolici b_n",
          sp.Symbol(r"\mathcal{R}_{(3.36)}(\mathcal{E}\mathbf{c}) = \mathcal{R}_{(3.37)}"
                    r"(\mathcal{E}\mathbf{c}) = \mathbf{c}"),
          Argued(Deduction((f"{KEY}:eq3.36", f"{KEY}:eq3.37"),
                           "induction on i: if the recursion has returned c_{i-1} (c_{-1} has "
                           "coefficient i = 0), (3.35) at i holds for b = E c, and (3.36) is "
                           "(3.35) solved for c_i, so it returns c_i; (3.37) likewise from c_n "
                           "(coefficient n - i = 0) downwards"),
                 PerDegree(_reduce_exact, "both recursions on E c at each n, c symbolic",
                           numeric_pairs(_num_recovers), lo=1)),
          expect=Verdict.PROVED_GENERAL,
          note="The numeric side runs casteljau.numeric.reduce_forward / reduce_backward on "
               "elevated polygons. The text's remarks on numerical instability are not "
               "claims with a truth value here."),
    claim("eq3.38", "(3.38): the Bézier function f(t) = sum b_j B_j^n(t) is the curve [t, f(t)] "
          "with control points (j/n, b_j)", S313, "(3.38)", "lastnost ohranjanja premic (3.15)",
          sp.Eq(sp.Sum(j / n * bern(j, n, t), (j, 0, n)), t, evaluate=False),
          Argued(Deduction((f"{KEY}:eq3.15",),
                           "the second coordinate is f by definition; the first is sum (j/n) "
                           "B_j^n(t) = t, linear precision (3.15)"),
                 PerDegree(lambda nn: [(sp.Add(*[sp.Rational(q, nn) * B(q, nn, t)
                                                 for q in range(nn + 1)]), t)],
                           "sum (j/n) B_j^n(t) = t at each n", lo=1)),
          symbols={n: Natural(1), t: Interval(0, 1)},
          numeric=lambda S: (mpmath.fsum(mpmath.mpf(q) / S.n * nm.bernstein(q, S.n, S.t)
                                         for q in range(S.n + 1)), S.t),
          expect=Verdict.PROVED_GENERAL, uses=(f"{KEY}:eq3.15",)),
    claim("eq3.38/interval", "over [a, b] the abscissae of the control points are a + (i/n)(b - a)",
          S313, "after (3.38)", "abscise kontrolnih točk enake a + i/n (b - a)",
          sp.Eq(sp.Sum((ia + j / n * (ib - ia)) * bern(j, n, t), (j, 0, n)), ia + (ib - ia) * t,
                evaluate=False),
          Argued(Deduction((f"{KEY}:eq3.15", f"{KEY}:thm4"),
                           "sum (a + (j/n)(b - a)) B_j^n = a sum B_j^n + (b - a) sum (j/n) B_j^n = "
                           "a + (b - a) t (Izrek 4, (3.15)); at t = (x - a)/(b - a) this is x"),
                 PerDegree(lambda nn: [(sp.Add(*[(ia + sp.Rational(q, nn) * (ib - ia))
                                                 * B(q, nn, t) for q in range(nn + 1)]),
                                        ia + (ib - ia) * t)],
                           "exact at each n with symbolic a, b", lo=1)),
          symbols={n: Natural(1), t: Interval(0, 1), ia: Real(), ib: Real()},
          numeric=lambda S: (mpmath.fsum((S.a_int + mpmath.mpf(q) / S.n * (S.b_int - S.a_int))
                                         * nm.bernstein(q, S.n, S.t) for q in range(S.n + 1)),
                             S.a_int + (S.b_int - S.a_int) * S.t),
          expect=Verdict.PROVED_GENERAL, uses=(f"{KEY}:eq3.15", f"{KEY}:thm4")),
    claim("eq3.39", "(3.39): the area AP = (1/(n+1)) sum_j b_j is a Riemann sum: the node j/n lies "
          "in the j-th of n + 1 cells of width 1/(n+1)", S314, "(3.39)",
          "To je ena od delnih Riemannovih vsot za ploščino pod poligonom P",
          sp.And(sp.Le(j / (n + 1), j / n), sp.Le(j / n, (j + 1) / (n + 1))),
          IndexInequality((j / n - j / (n + 1), (j + 1) / (n + 1) - j / n),
                          LinearDomain((n, j), [n - 1, j, n - j])),
          symbols={n: Natural(1), j: IndexRange(0, n)},
          numeric=lambda S: (min(mpmath.mpf(S.j) / S.n - mpmath.mpf(S.j) / (S.n + 1),
                                 mpmath.mpf(S.j + 1) / (S.n + 1) - mpmath.mpf(S.j) / S.n, 0),
                             mpmath.mpf(0)),
          kind=Kind.INEQUALITY, expect=Verdict.PROVED_GENERAL,
          note="(3.39) itself is the definition of A P; the claim checked is the remark after it. "
               "Multiplied by n(n+1) > 0 the two inequalities are j >= 0 and n - j >= 0."),
]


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


def _num_int(rng: random.Random) -> list:
    cs = npoints(rng, rng.randint(1, 8))
    nn = len(cs) - 1
    return [(mpmath.quad(lambda z: nbez(cs, z), [0, 1]), mpmath.fsum(cs) / (nn + 1))]


def _num_int_basis(rng: random.Random) -> list:
    nn = rng.randint(0, 8)
    return [(mpmath.quad(lambda z, i_=i_: nm.bernstein(i_, nn, z), [0, 1]), mpmath.mpf(1) / (nn + 1))
            for i_ in range(nn + 1)]


AP = sp.Sum(b[j], (j, 0, n)) / (n + 1)
D_NI = LinearDomain((n, i_), [n, i_, n - i_])
ANTI = sp.Sum(bern(j, n + 1, x_), (j, i_ + 1, n + 1)) / (n + 1)  # an antiderivative of B_i^n
MID12 = sp.Sum((n + 2) / (n + 1) * b[j], (j, 0, n)) / (n + 2)
LINE12 = sp.Sum(j / (n + 1) * b[j - 1] + (1 - j / (n + 1)) * b[j], (j, 0, n + 1)) / (n + 2)
NET1 = {n: Natural(0), b: Points(1)}

CLAIMS += [
    claim("thm12/line1", "proof of Izrek 12, first step: AEP = (1/(n+2)) sum (n+2)/(n+1) b_j",
          S314, "Dokaz Izreka 12", "first equality", sp.Eq(LINE12, MID12, evaluate=False),
          Argued(SumIdentity(LINE12, MID12, ()),
                 PerDegree(_thm12_line1, "both sides expanded at each n", numeric_pairs(_num_line1))),
          expect=Verdict.PROVED_GENERAL,
          note="All n >= 0: the blocks of b_{j-1} and b_j are merged; the printed terms with "
               "b_{-1} (coefficient j/(n+1) = 0 at j = 0) and b_{n+1} (coefficient 0 at "
               "j = n + 1) vanish by their index factors."),
    claim("thm12/line2", "proof of Izrek 12, second step: (1/(n+2)) sum (n+2)/(n+1) b_j = AP",
          S314, "Dokaz Izreka 12", "second equality", sp.Eq(MID12, AP, evaluate=False),
          SumIdentity(MID12, AP, ()), symbols=NET1, expect=Verdict.PROVED_GENERAL,
          numeric=lambda S: (mpmath.fsum(nb(S, jj) for jj in range(S.n + 1)) / (S.n + 1),
                             mpmath.fsum(nb(S, jj) for jj in range(S.n + 1)) / (S.n + 1))),
    claim("thm12", "Izrek 12: A P = A E P (degree elevation keeps the polygon's area)", S314,
          "Izrek 12", "Aproksimaciji za ploščini ... sta enaki",
          sp.Eq(sp.Symbol(r"\mathcal{A}P"), sp.Symbol(r"\mathcal{A}\mathcal{E}P"), evaluate=False),
          Argued(Deduction((f"{KEY}:thm12/line1", f"{KEY}:thm12/line2"),
                           "A E P is (3.39) applied to the elevated polygon (3.31) of degree n + 1, "
                           "which is the left side of thm12/line1; thm12/line1 and thm12/line2"),
                 PerDegree(lambda nn: [(area(sym_elevate(pts(nn + 1))), area(pts(nn + 1)))],
                           "A(E P) with E by (3.31), (3.39) on both sides", numeric_pairs(_num_thm12))),
          expect=Verdict.PROVED_GENERAL, uses=(f"{KEY}:thm12/line1", f"{KEY}:thm12/line2")),
    claim("thm12/iterate", "A E^r P = A E P for every r", S314,
          "after Izrek 12", "Torej velja za vsak r",
          sp.Eq(sp.Symbol(r"\mathcal{A}\mathcal{E}^rP"), sp.Symbol(r"\mathcal{A}\mathcal{E}P"),
                evaluate=False),
          Argued(Deduction((f"{KEY}:thm12",),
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
    claim("eq3.41/telescoping", "sum_{j=i+1}^{n+1} (B_{j-1}^n(x) - B_j^n(x)) = B_i^n(x)", S314,
          "(3.41)", "the antiderivative of B_i^n (telescoping)",
          sp.Eq(sp.Sum(bern(j - 1, n, x_) - bern(j, n, x_), (j, i_ + 1, n + 1)), bern(i_, n, x_),
                evaluate=False),
          Telescoping(bern(j - 1, n, x_) - bern(j, n, x_), j, i_ + 1, n + 1, bern(i_, n, x_),
                      bern(j - 1, n, x_), D_NI, (x_,)),
          symbols={n: Natural(0), i_: IndexRange(0, n), x_: Interval(0, 1)},
          numeric=lambda S: (mpmath.fsum(nm.bernstein(jj - 1, S.n, S.x) - nm.bernstein(jj, S.n, S.x)
                                         for jj in range(S.i + 1, S.n + 2)),
                             nm.bernstein(S.i, S.n, S.x)),
          expect=Verdict.PROVED_GENERAL, note="G(j) = B_{j-1}^n; G(n+2) = B_{n+1}^n = 0 by (3.4)."),
    claim("eq3.41/antiderivative", "d/dx (1/(n+1)) sum_{j=i+1}^{n+1} B_j^{n+1}(x) = "
          "sum_{j=i+1}^{n+1} (B_{j-1}^n(x) - B_j^n(x))", S314, "(3.41)",
          "F(x) = (1/(n+1)) sum_{j>i} B_j^{n+1}(x) (derivative termwise, (3.16) for one B)",
          sp.Eq(sp.Derivative(ANTI, x_), sp.Sum(bern(j - 1, n, x_) - bern(j, n, x_),
                                                (j, i_ + 1, n + 1)), evaluate=False),
          SumIdentity(sp.Derivative(ANTI, x_), sp.Sum(bern(j - 1, n, x_) - bern(j, n, x_),
                                                      (j, i_ + 1, n + 1)), (x_,), params=(n, i_),
                      param_domain=D_NI, grid="domain"),
          symbols={n: Natural(0), i_: IndexRange(0, n), x_: Interval(0, 1)},
          numeric=lambda S: (mpmath.diff(lambda z: mpmath.fsum(nm.bernstein(jj, S.n + 1, z)
                                                               for jj in range(S.i + 1, S.n + 2))
                                         / (S.n + 1), S.x),
                             mpmath.fsum(nm.bernstein(jj - 1, S.n, S.x) - nm.bernstein(jj, S.n, S.x)
                                         for jj in range(S.i + 1, S.n + 2))),
          expect=Verdict.PROVED_GENERAL),
    claim("eq3.41/ends", "F(1) - F(0) = 1/(n+1) for F = (1/(n+1)) sum_{j=i+1}^{n+1} B_j^{n+1}",
          S314, "(3.41)", "B_j^{n+1}(1) = delta_{j,n+1}, B_j^{n+1}(0) = 0 for j >= 1",
          sp.Eq(ANTI.subs(x_, 1) - ANTI.subs(x_, 0), 1 / (n + 1), evaluate=False),
          SumIdentity(ANTI.subs(x_, 1) - ANTI.subs(x_, 0), 1 / (n + 1), (), params=(n, i_),
                      param_domain=D_NI, grid="domain"),
          symbols={n: Natural(0), i_: IndexRange(0, n)},
          numeric=lambda S: (mpmath.fsum(nm.bernstein(jj, S.n + 1, 1) - nm.bernstein(jj, S.n + 1, 0)
                                         for jj in range(S.i + 1, S.n + 2)) / (S.n + 1),
                             mpmath.mpf(1) / (S.n + 1)),
          expect=Verdict.PROVED_GENERAL),
    claim("eq3.41", "(3.41): int_0^1 B_i^n(x) dx = 1/(n+1)", S314, "(3.41)", "b_i = delta_ij",
          sp.Eq(sp.Integral(bern(i_, n, x_), (x_, 0, 1)), 1 / (n + 1), evaluate=False),
          Argued(Deduction((f"{KEY}:eq3.41/antiderivative", f"{KEY}:eq3.41/telescoping",
                            f"{KEY}:eq3.41/ends"),
                           "F(x) = (1/(n+1)) sum_{j=i+1}^{n+1} B_j^{n+1}(x) has F' = B_i^n "
                           "(eq3.41/antiderivative, eq3.41/telescoping), so int_0^1 B_i^n = "
                           "F(1) - F(0) = 1/(n+1) (eq3.41/ends)",
                           cited=("the fundamental theorem of calculus (for polynomials)",)),
                 PerDegree(lambda nn: [(sp.integrate(sp.expand(B(ii, nn, x_)), (x_, 0, 1)),
                                        sp.Rational(1, nn + 1)) for ii in range(nn + 1)],
                           "exact polynomial integration for every i = 0..n",
                           numeric_pairs(_num_int_basis))),
          expect=Verdict.PROVED_GENERAL,
          uses=(f"{KEY}:eq3.41/antiderivative", f"{KEY}:eq3.41/telescoping", f"{KEY}:eq3.41/ends"),
          note="Exact integration at each fixed n for every i as the independent check."),
    claim("eq3.40", "(3.40): lim A E^r P = int_0^1 sum b_j B_j^n = (1/(n+1)) sum b_j", S314, "(3.40)",
          "lim A E^r P = integral",
          sp.Eq(sp.Integral(sp.Sum(b[j] * bern(j, n, x_), (j, 0, n)), (x_, 0, 1)), AP,
                evaluate=False),
          Argued(Deduction((f"{KEY}:eq3.41", f"{KEY}:thm12/iterate", f"{KEY}:thm12/line2"),
                           "int_0^1 sum b_j B_j^n = sum b_j int_0^1 B_j^n (a finite sum) = "
                           "(1/(n+1)) sum b_j (eq3.41) = A P; the sequence A E^r P is constant, "
                           "equal to A E P = A P (thm12/iterate, Izrek 12), so its limit is A P",
                           cited=("the fundamental theorem of calculus (for polynomials), via "
                                  "eq3.41",)),
                 PerDegree(lambda nn: [(sp.integrate(sp.expand(bez(pts(nn + 1), x_)), (x_, 0, 1)),
                                        area(pts(nn + 1)))], "exact polynomial integration",
                           numeric_pairs(_num_int))),
          expect=Verdict.PROVED_GENERAL,
          uses=(f"{KEY}:eq3.41", f"{KEY}:thm12/iterate"),
          note="The limit needs no convergence theorem: A E^r P does not depend on r. The text "
               "orders (3.40) before (3.41) and derives (3.41) as a special case; here (3.41) is "
               "proved first (antiderivative) and (3.40) follows by linearity."),
]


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
CLAIMS += [
    claim("eq3.42", "(3.42) AS PRINTED: the sum over i + j = n, i, j > 0 equals sum B_ij^n b_ij",
          S315, "(3.42)", "b(u) := sum_{i+j=n, i,j>0} n!/(i!j!) u^i v^j b_ij",
          sp.Eq(BARY_PRINTED, BARY_B, evaluate=False),
          SumIdentity(BARY_PRINTED, BARY_B, (u, v)), symbols=NET_UV, expect=Verdict.REFUTED,
          corrected_by=f"{KEY}:eq3.42-corrected",
          numeric=lambda S: (_nsum(S, lambda jj: nm.binom(S.n, jj) * S.u ** (S.n - jj) * S.v**jj,
                                   1, S.n - 1),
                             _nsum(S, lambda jj: nm.binom(S.n, jj) * S.u ** (S.n - jj) * S.v**jj,
                                   0, S.n)),
          note="The printed range 'i, j > 0' drops the end points b_{n,0}, b_{0,n} (for n = 0 the "
               "sum is empty); the intended range is i, j >= 0 (possibly a lost '\\geq').  "
               "The two printed sums disagree, so the printed first sum is refuted."),
    claim("eq3.42-corrected", "(3.42) corrected: sum over i + j = n, i, j >= 0", S315, "(3.42)",
          "corrected range i, j >= 0", sp.Eq(BARY, BARY_B, evaluate=False),
          SumIdentity(BARY, BARY_B, (u, v)), symbols=NET_UV, expect=Verdict.PROVED_GENERAL,
          corrects=f"{KEY}:eq3.42",
          numeric=lambda S: (_nsum(S, lambda jj: mpmath.factorial(S.n) / (
              mpmath.factorial(S.n - jj) * mpmath.factorial(jj)) * S.u ** (S.n - jj) * S.v**jj,
              0, S.n), _nsum(S, lambda jj: nm.binom(S.n, jj) * S.u ** (S.n - jj) * S.v**jj,
                             0, S.n))),
    claim("eq3.42/classic", "(3.42) with t = v, u = 1 - t is the classical form sum b_j B_j^n(t)",
          S315, "after (3.42)", "Če vstavimo t = v ... v klasični obliki",
          sp.Eq(BARY, sp.Sum(b[j] * bern(j, n, t), (j, 0, n)), evaluate=False),
          SumIdentity(BARY, sp.Sum(b[j] * bern(j, n, t), (j, 0, n)), (t,), subs={u: 1 - t, v: t}),
          symbols=NET_T, expect=Verdict.PROVED_GENERAL,
          numeric=lambda S: (_nsum(S, lambda jj: nm.binom(S.n, jj) * (1 - S.t) ** (S.n - jj)
                                   * S.t**jj, 0, S.n),
                             _nsum(S, lambda jj: nm.bernstein(jj, S.n, S.t), 0, S.n))),
    claim("eq3.43/base", "(3.43) closed form at r = 0: sum_{l=0}^0 B^0 b_{i+l,j-l} = b_{i,j}", S315,
          "(3.43)", "the recursion starts at b^0_ij = b_ij", sp.Eq(CB(0, i_, j), bb[i_, j]),
          SumIdentity(CB(0, i_, j), bb[i_, j], (u, v), params=(i_, j),
                      param_domain=LinearDomain((i_, j), [i_, j]), grid="domain"),
          symbols={bb: Points(1), n: Natural(0), i_: IndexRange(0, n), j: IndexRange(0, n - i_),
                   u: Real(), v: Real()},
          numeric=lambda S: (ncb(S, 0, S.i, S.j), S.bb[(S.i, S.j)][0]), expect=Verdict.PROVED_GENERAL),
    claim("eq3.43/step", "(3.43) closed form: u C^{r-1}_{i+1,j} + v C^{r-1}_{i,j+1} = C^r_{i,j}, "
          "C^r_{i,j} = sum_{k+l=r} B^r_{k,l}(u) b_{i+k,j+l}", S315, "(3.43)",
          "b^r_ij = u b^{r-1}_{i+1,j} + v b^{r-1}_{i,j+1}",
          sp.Eq(u * CB(r_, i_ + 1, j, -1) + v * CB(r_, i_, j + 1, -1), CB(r_, i_, j)),
          SumIdentity(u * CB(r_, i_ + 1, j, -1) + v * CB(r_, i_, j + 1, -1), CB(r_, i_, j), (u, v),
                      params=(r_, i_, j), param_domain=LinearDomain((r_, i_, j), [r_ - 1, i_, j]),
                      grid="domain"),
          symbols={bb: Points(1), n: Natural(1), r_: IndexRange(1, n), i_: IndexRange(0, n - r_),
                   j: IndexRange(0, n - r_ - i_), u: Real(), v: Real()},
          numeric=lambda S: (S.u * ncb(S, S.r - 1, S.i + 1, S.j) + S.v * ncb(S, S.r - 1, S.i, S.j + 1),
                             ncb(S, S.r, S.i, S.j)), expect=Verdict.PROVED_GENERAL,
          note="u, v are free (u + v = 1 is not needed): the coefficient of b_{i+k,j+l} is the "
               "homogeneous Bernstein recursion, merged blocks."),
    claim("eq3.43/point", "C^n_{0,0}(u) with b_{i,j} = b_j (i + j = n) is the barycentric form "
          "sum B^n_{i,j}(u) b_{i,j} of (3.42)", S315, "(3.43)",
          "Iskana točka na krivulji je določena z b^n_00(u)", sp.Eq(CB_N00, BARY_B),
          SumIdentity(CB_N00, BARY_B, (u, v)), symbols=NET_UV,
          numeric=lambda S: (_nsum(S, lambda jj: nm.binom(S.n, jj) * S.u ** (S.n - jj) * S.v**jj,
                                   0, S.n),) * 2,
          expect=Verdict.PROVED_GENERAL,
          note="The re-indexing l -> n - l of the closed form at r = n, i = j = 0."),
    claim("eq3.43", "(3.43): barycentric de Casteljau; b_{0,0}^n(u) is the point b(u)", S315,
          "(3.43)", "b^r_ij = u b^{r-1}_{i+1,j} + v b^{r-1}_{i,j+1}",
          sp.Symbol(r"\mathbf{b}^r_{i,j}(\mathbf{u})=\sum_{k+l=r}B^r_{k,l}(\mathbf{u})"
                    r"\mathbf{b}_{i+k,j+l},\ \mathbf{b}^n_{0,0}(\mathbf{u})=\mathbf{b}(\mathbf{u})"),
          Argued(Deduction((f"{KEY}:eq3.43/base", f"{KEY}:eq3.43/step", f"{KEY}:eq3.43/point",
                            f"{KEY}:eq3.42-corrected"),
                           "induction on r: the recursion (3.43) started at b^0_ij = b_ij "
                           "(eq3.43/base) keeps b^r_ij = C^r_ij (eq3.43/step); at r = n, "
                           "i = j = 0 this is the barycentric form (eq3.43/point), the point b(u) "
                           "of (3.42) (eq3.42-corrected)"),
                 PerDegree(_b343, "every level r and index j of the recursion equals the "
                           "barycentric form of the sub-polygon; level n is b(u) (u, v free)",
                           numeric_pairs(_num_343))),
          expect=Verdict.PROVED_GENERAL,
          uses=(f"{KEY}:eq3.43/base", f"{KEY}:eq3.43/step", f"{KEY}:eq3.43/point")),
    claim("eq3.43/vector-sum", "C^r_{i,j}(-1, 1) with b_{i,j} = b_j is sum binom(r,k) (-1)^(r-k) "
          "b_{j+k}", S315, "after (3.45)", "Vektorski argumenti ... preme diference",
          sp.Eq(CB_D, DELTA_J),
          SumIdentity(CB_D, DELTA_J, (), params=(r_, j), param_domain=LinearDomain((r_, j), [r_, j]),
                      grid="domain"),
          symbols={b: Points(1), n: Natural(0), r_: IndexRange(0, n), j: IndexRange(0, n - r_)},
          numeric=lambda S: (mpmath.fsum(nm.binom(S.r, ll) * (-1) ** ll * nb(S, S.j + S.r - ll)
                                         for ll in range(S.r + 1)),
                             mpmath.fsum(nm.binom(S.r, kk) * (-1) ** (S.r - kk) * nb(S, S.j + kk)
                                         for kk in range(S.r + 1))),
          expect=Verdict.PROVED_GENERAL),
    claim("eq3.43/vector", "(3.43) at the vector d = (-1, 1) gives forward differences", S315,
          "after (3.45)", "b^r_ij(d) = Δ^r b_j",
          sp.Symbol(r"\mathbf{b}^r_{i,j}(\mathbf{d})=\triangle^r\mathbf{b}_j"),
          Argued(Deduction((f"{KEY}:eq3.43/base", f"{KEY}:eq3.43/step", f"{KEY}:eq3.43/vector-sum",
                            f"{KEY}:eq3.18"),
                           "the closed form of (3.43) holds for every (u, v) (eq3.43/base, "
                           "eq3.43/step), so at d = (-1, 1); there it is sum binom(r,k)(-1)^(r-k) "
                           "b_{j+k} (eq3.43/vector-sum), which is Delta^r b_j (eq3.18)"),
                 PerDegree(_b343d, "every level of (3.43) with (u, v) = (-1, 1)",
                           numeric_pairs(_num_343))),
          expect=Verdict.PROVED_GENERAL),
    claim("eq3.44", "(3.44): d/dt b(u(t)) = db/dv - db/du at u(t) = (1 - t, t) (with the chain "
          "rule line before it)", S315, "(3.44)", "du/dt = -1, dv/dt = 1",
          sp.Symbol(r"\frac{d}{dt}\mathbf{b}(\mathbf{u}(t))=\frac{\partial\mathbf{b}}{\partial v}"
                    r"-\frac{\partial\mathbf{b}}{\partial u}"),
          Argued(SumIdentity(differentiate(BARY.subs({u: 1 - t, v: t}), t),
                             (differentiate(BARY, v) - differentiate(BARY, u)).subs({u: 1 - t, v: t}),
                             (t,)),
                 PerDegree(_b344, "exact differentiation of the barycentric form",
                           numeric_pairs(_num_344))),
          expect=Verdict.PROVED_GENERAL,
          note="All n: both sides differentiated summand by summand (exact product and power "
               "rules), compared by the sum algebra. (3.45) defines D_d as this combination and is "
               "not a separate claim."),
    claim("eq3.46/partials", "the partial derivatives of (3.42), term by term", S315, "(3.46)",
          "used by (3.46)",
          sp.Eq(sp.Derivative(sp.Function("b")(u, v), u), D_U, evaluate=False),
          Argued(AllOf((SumIdentity(sp.Derivative(BARY, u), D_U, (u, v), min_n=1,
                                    param_domain=LinearDomain((n,), [n - 1])),
                        SumIdentity(sp.Derivative(BARY, v), D_V, (u, v), min_n=1,
                                    param_domain=LinearDomain((n,), [n - 1])))),
                 PerDegree(_b346p, "exact differentiation at each n", numeric_pairs(_num_346p), lo=1)),
          expect=Verdict.PROVED_GENERAL,
          note="Links eq3.46 (written with the term-by-term partial derivatives D_U, D_V) to the "
               "derivatives of (3.42), for all n >= 1."),
    claim("eq3.46", "(3.46) first equality: D_d b(u(t)) = n sum Δb_j B_j^{n-1}(t)", S315, "(3.46)",
          "D_d b(u(t)) = n sum Δb_j B_j^{n-1}(t)", sp.Eq(D_V - D_U, HODO, evaluate=False),
          SumIdentity(D_V - D_U, HODO, (t,), subs={u: 1 - t, v: t}, min_n=1,
                      param_domain=LinearDomain((n,), [n - 1])),
          symbols=NET_T1, expect=Verdict.PROVED_GENERAL, uses=(f"{KEY}:eq3.46/partials",),
          numeric=lambda S: (mpmath.diff(lambda z: _nsum(S, lambda jj: nm.bernstein(jj, S.n, z),
                                                         0, S.n), S.t),
                             S.n * mpmath.fsum((nb(S, jj + 1) - nb(S, jj))
                                               * nm.bernstein(jj, S.n - 1, S.t)
                                               for jj in range(S.n))),
          note="D_d b = db/dv - db/du (3.44)-(3.45) with the partial derivatives written term by "
               "term (d/du u^i = i u^{i-1}; eq3.46/partials checks this at fixed n); the numeric "
               "side differentiates the curve itself."),
    claim("eq3.46/second", "(3.46) second equality: = n sum_{i+j=n-1} b^1_ij(d) B_ij^{n-1}(u)",
          S315, "(3.46)", "n sum b^1_ij(d) B^{n-1}_ij(u)",
          sp.Eq(HODO, HODO_BARY, evaluate=False),
          SumIdentity(HODO_BARY, HODO, (t,), subs={u: 1 - t, v: t}, min_n=1,
                      param_domain=LinearDomain((n,), [n - 1])),
          symbols=NET_T1, expect=Verdict.PROVED_GENERAL,
          numeric=lambda S: (S.n * mpmath.fsum((nb(S, jj + 1) - nb(S, jj))
                                               * nm.bernstein(jj, S.n - 1, S.t)
                                               for jj in range(S.n)),
                             S.n * nblossom([nb(S, jj) for jj in range(S.n + 1)],
                                            [(-1, 1)] + [(1 - S.t, S.t)] * (S.n - 1))),
          note="b^1_ij(d) = -b_{i+1,j} + b_{i,j+1} = b_{j+1} - b_j (one step of (3.43) at d)."),
    claim("eq3.46/blossom-last", "n b[u^<n-1>, d] with the step at d last: n(-C^{n-1}_{1,0}(u) + "
          "C^{n-1}_{0,1}(u)) = n sum_{i+j=n-1} b^1_ij(d) B^{n-1}_ij(u)", S315, "after (3.46)",
          "D_d b[u^<n>] = n b[u^<n-1>, d]", sp.Eq(BLOSSOM_LAST, HODO_BARY),
          SumIdentity(BLOSSOM_LAST, HODO_BARY, (u, v), min_n=1, param_domain=LinearDomain((n,), [n - 1])),
          symbols={n: Natural(1), b: Points(1), u: Real(), v: Real()},
          numeric=lambda S: (S.n * nblossom([nb(S, jj) for jj in range(S.n + 1)],
                                            [(S.u, S.v)] * (S.n - 1) + [(-1, 1)]),
                             S.n * nblossom([nb(S, jj) for jj in range(S.n + 1)],
                                            [(-1, 1)] + [(S.u, S.v)] * (S.n - 1))),
          expect=Verdict.PROVED_GENERAL,
          note="n - 1 steps of (3.43) at u leave the two points C^{n-1}_{1,0}(u), C^{n-1}_{0,1}(u) "
               "(eq3.43); the last step at d = (-1, 1) takes their difference. The numeric side "
               "runs the algorithm with the d-step last and first."),
    claim("eq3.46/blossom", "D_d b(u) = n b[u^<n-1>, d]", S315, "after (3.46)",
          "D_d b[u^<n>] = n b[u^<n-1>, d]", sp.Symbol(r"D_{\mathbf{d}}\mathbf{b}(\mathbf{u})=n"
                                                       r"\mathbf{b}[\mathbf{u}^{<n-1>},\mathbf{d}]"),
          Argued(Deduction((f"{KEY}:eq3.46", f"{KEY}:eq3.46/second", f"{KEY}:eq3.43",
                            f"{KEY}:eq3.46/blossom-last"),
                           "D_d b(u(t)) = n sum Δb_j B_j^{n-1}(t) (eq3.46) = n sum_{i+j=n-1} "
                           "b^1_ij(d) B^{n-1}_ij(u) (eq3.46/second); b[u^<n-1>, d] by the "
                           "generalized de Casteljau algorithm (n - 1 steps at u, eq3.43, then one "
                           "at d) is the same sum (eq3.46/blossom-last)"),
                 PerDegree(_b346b, "blossom by de Casteljau with one step at d",
                           numeric_pairs(_num_347), lo=1)),
          expect=Verdict.PROVED_GENERAL),
    claim("eq3.47/blossom-form", "b[u^<n-r>, d^<r>] (u-steps first) at u = (1-t, t) is "
          "sum_j Delta^r b_j B_j^{n-r}(t)", S315, "(3.47)",
          "n - r steps of (3.43) at u, then r steps at d",
          sp.Eq(BLOSSOM_UD.subs({u: 1 - t, v: t}), DELTA_BERN),
          SumIdentity(BLOSSOM_UD.subs({u: 1 - t, v: t}), DELTA_BERN, (t,), params=(n, r_),
                      param_domain=LinearDomain((n, r_), [r_, n - r_]), grid="domain"),
          symbols={n: Natural(0), r_: IndexRange(0, n), b: Points(1), t: Interval(0, 1)},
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
    claim("eq3.47", "(3.47): D_d^r b(u) = n!/(n-r)! b[u^<n-r>, d^<r>]", S315, "(3.47)",
          "Z nadaljnim odvajanjem", sp.Symbol(r"D^r_{\mathbf{d}}\mathbf{b}(\mathbf{u})=\frac{n!}"
                                               r"{(n-r)!}\mathbf{b}[\mathbf{u}^{<n-r>},"
                                               r"\mathbf{d}^{<r>}]"),
          Argued(Deduction((f"{KEY}:eq3.44", f"{KEY}:eq3.17", f"{KEY}:eq3.43",
                            f"{KEY}:eq3.47/blossom-form"),
                           "along u(t) = (1-t, t), D_d = d/dt ((3.44)-(3.45), applied r times: each "
                           "D_d^k b is again a polynomial of the form (3.42)), so D_d^r b(u(t)) = "
                           "d^r/dt^r b(t) = n!/(n-r)! sum Delta^r b_j B_j^{n-r}(t) (3.17); "
                           "b[u^<n-r>, d^<r>] by the generalized de Casteljau algorithm (eq3.43 for "
                           "the u-steps and for the d-steps) is that sum (eq3.47/blossom-form)"),
                 PerDegree(_b347, "r = 0..n, u, v free; also d^r/dt^r b(t) on u = (1-t, t)",
                           numeric_pairs(_num_347))),
          expect=Verdict.PROVED_GENERAL,
          note="General on the line u + v = 1 (the text's setting u = u(t)); the exact check at "
               "each fixed n takes u, v free."),
    claim("eq3.47/order", "the order of the d-steps and u-steps does not matter", S315,
          "after (3.47)", "Vrstni red izvajanja korakov ni pomemben",
          sp.Symbol(r"\mathbf{b}[\mathbf{u}^{<n-r>},\mathbf{d}^{<r>}]\ \text{symmetric}"),
          PerDegree(_b347o, "d-steps first, last, interleaved", numeric_pairs(_num_347o))),
    claim("euler", "Euler's equation: D_u^r b(u) = n!/(n-r)! b[u^<n>]", S315, "after (3.47)",
          "Eulerjevo enačbo", sp.Symbol(r"D^r_{\mathbf{u}}\mathbf{b}(\mathbf{u})=\frac{n!}{(n-r)!}"
                                        r"\mathbf{b}[\mathbf{u}^{<n>}]"),
          PerDegree(_b_euler, "r-th derivative along a fixed d, then d = u", numeric_pairs(_num_euler)),
          note="D^r_d taken with d constant, then d := u (the text's 'formally insert d = u')."),
]


# == 3.16-3.17: rational Bézier curves ========================================================
def rat(cs: list[Any], ws: list[Any], x: Any) -> sp.Expr:
    """(3.48) at a fixed degree."""
    return bez([w_ * c for w_, c in zip(ws, cs, strict=True)], x) / bez(ws, x)


def rat_levels(cs: list[Any], ws: list[Any], x: Any) -> tuple[list[list], list[list]]:
    """Explicit W^r_i = sum_k w_{i+k} B^r_k, X^r_i = sum_k w_{i+k} b_{i+k} B^r_k / W^r_i."""
    nn = len(cs) - 1
    W = [[bez(ws[i_:i_ + r_ + 1], x) for i_ in range(nn - r_ + 1)] for r_ in range(nn + 1)]
    X = [[rat(cs[i_:i_ + r_ + 1], ws[i_:i_ + r_ + 1], x) for i_ in range(nn - r_ + 1)]
         for r_ in range(nn + 1)]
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
    for r_ in range(1, nn + 1):
        for i_ in range(nn - r_ + 1):
            out.append((X[r_][i_], (1 - t) * W[r_ - 1][i_] / W[r_][i_] * X[r_ - 1][i_]
                        + t * W[r_ - 1][i_ + 1] / W[r_][i_] * X[r_ - 1][i_ + 1]))
    return out


def _b_351(nn: int) -> list:
    ws = wts(nn + 1)
    W = [[bez(ws[i_:i_ + r_ + 1], t) for i_ in range(nn - r_ + 1)] for r_ in range(nn + 1)]
    return [(W[r_][i_], (1 - t) * W[r_ - 1][i_] + t * W[r_ - 1][i_ + 1])
            for r_ in range(1, nn + 1) for i_ in range(nn - r_ + 1)]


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
    for r_, lev in enumerate(levels):
        for i_, (p, w_) in enumerate(lev):
            xe, we = _n_explicit(cs, ws, tt, r_, i_)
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
    idx = [pick(nn, i_) for i_ in range(nn + 1)]
    return [X[r_][k_] for r_, k_ in idx], [W[r_][k_] for r_, k_ in idx]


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
        idx = [pick(nn, i_) for i_ in range(nn + 1)]
        nb_ = [levels[r_][k_][0][0] for r_, k_ in idx]
        nw_ = [levels[r_][k_][1] for r_, k_ in idx]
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
    return [(sp.diff(p, t, r_), sp.Add(*[sp.binomial(r_, jj) * sp.diff(w_, t, jj)
                                         * sp.diff(x, t, r_ - jj) for jj in range(r_ + 1)]))
            for r_ in range(R_MAX + 1)]


def _b_357(nn: int) -> list:
    p, w_, x = _pw(nn)
    return [(sp.diff(x, t, r_), (sp.diff(p, t, r_) - sp.Add(*[
        sp.binomial(r_, jj) * sp.diff(w_, t, jj) * sp.diff(x, t, r_ - jj)
        for jj in range(1, r_ + 1)])) / w_) for r_ in range(1, R_MAX + 1)]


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
    for r_ in range(R_MAX + 1):
        lhs = ndiff(pf, tt, r_)
        rhs = mpmath.fsum(nm.binom(r_, jj) * ndiff(wf, tt, jj) * ndiff(xf, tt, r_ - jj)
                          for jj in range(r_ + 1))
        out.append((lhs, rhs))
        if r_:
            out.append((ndiff(xf, tt, r_), (lhs - (rhs - wf(tt) * ndiff(xf, tt, r_))) / wf(tt)))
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

CLAIMS += [
    claim("thm13", "Izrek 13: the projection of the R^4 Bézier curve with points (w_i b_i, w_i) is "
          "(3.48)", S316, "Izrek 13, (3.48)", "x(t) = sum w_i b_i B_i / sum w_j B_j",
          sp.Eq(sp.Symbol(r"\mathbf{x}(t)"), sp.Sum(sp.Indexed("w", j) * b[j] * bern(j, n, t),
                                                     (j, 0, n))
                / sp.Sum(sp.Indexed("w", j) * bern(j, n, t), (j, 0, n)), evaluate=False),
          PerDegree(_b_thm13, "w(t) [x(t); 1] = sum [w_i b_i; w_i] B_i^n(t)",
                    numeric_pairs(_num_thm13), positive=()), symbols=SYM_W, note=FIXED_RAT),
    claim("eq3.49", "(3.49): sum p_i B_i = x(t) sum w_i B_i, x as displayed after it", S316,
          "(3.49)", "Iz prve komponente",
          sp.Eq(sp.Sum(sp.Indexed("p", j) * bern(j, n, t), (j, 0, n)),
                sp.Symbol(r"\mathbf{x}(t)") * sp.Sum(sp.Indexed("w", j) * bern(j, n, t), (j, 0, n)),
                evaluate=False),
          PerDegree(_b_349, "x = sum p_i B_i / sum w_i B_i", numeric_pairs(_num_thm13)),
          symbols=SYM_W, note=FIXED_RAT),
    claim("thm13/unit-weights", "all w_i = 1: the denominator of (3.48) is 1, a polynomial curve",
          S316, "after Izrek 13", "Če vzamemo vse uteži enake 1",
          sp.Eq(sp.Sum(bern(j, n, t), (j, 0, n)), 1, evaluate=False),
          PerDegree(_b_unit, "sum B_j^n = 1 and (3.48) = sum b_j B_j^n at w = 1",
                    numeric_pairs(_num_unit)), symbols=SYM_W,
          note="Partition of unity for symbolic n is not an identity between sums over points; "
               "checked per degree."),
    claim("eq3.50/lift", "the lifted points X_i^r = sum_k (w b)_{i+k} B_k^r satisfy X_i^r = "
          "(1-t) X_i^{r-1} + t X_{i+1}^{r-1}", S317, "(3.50)",
          "de Casteljau on the homogeneous points (w_i b_i, w_i)",
          sp.Eq(REC_X(r_, i_), (1 - t) * REC_X(r_ - 1, i_) + t * REC_X(r_ - 1, i_ + 1)),
          SumIdentity(REC_X(r_, i_), (1 - t) * REC_X(r_ - 1, i_) + t * REC_X(r_ - 1, i_ + 1), (t,),
                      params=(r_, i_), param_domain=LinearDomain((r_, i_), [r_ - 1, i_]),
                      grid="domain"),
          symbols={wb: Points(1), n: Natural(1), r_: IndexRange(1, n), i_: IndexRange(0, n - r_),
                   t: Interval(0, 1)},
          numeric=lambda S: (_nx(S, S.r, S.i), (1 - S.t) * _nx(S, S.r - 1, S.i)
                             + S.t * _nx(S, S.r - 1, S.i + 1)),
          expect=Verdict.PROVED_GENERAL,
          note="(w b)_k stands for the lifted point w_k b_k (independent points); the same "
               "identity with (w b) replaced by w is (3.51)."),
    claim("eq3.50", "(3.50): rational de Casteljau; b_0^n(t) = x(t)", S317, "(3.50)",
          "b_i^r = (1-t) w_i^{r-1}/w_i^r b_i^{r-1} + t w_{i+1}^{r-1}/w_i^r b_{i+1}^{r-1}",
          sp.Symbol(r"\mathbf{b}_i^r=(1-t)\frac{w_i^{r-1}}{w_i^r}\mathbf{b}_i^{r-1}+t\frac{w_{i+1}"
                    r"^{r-1}}{w_i^r}\mathbf{b}_{i+1}^{r-1}"),
          Argued(Deduction((f"{KEY}:eq3.50/lift", f"{KEY}:eq3.51"),
                           "with w_i^r = sum_k w_{i+k} B_k^r (eq3.51) and X_i^r = sum_k w_{i+k} "
                           "b_{i+k} B_k^r (eq3.50/lift) the recursion of X, divided by w_i^r > 0 "
                           "(positive weights, t in [0, 1]), is (3.50) for b_i^r = X_i^r / w_i^r; "
                           "at r = n, i = 0 this is (3.48)"),
                 PerDegree(_b_350, "explicit b_i^r = sum w_{i+k} b_{i+k} B_k^r / w_i^r satisfies "
                           "(3.50) at every level; level n is (3.48)", numeric_pairs(_num_350))),
          symbols=SYM_W, expect=Verdict.PROVED_GENERAL,
          uses=(f"{KEY}:eq3.50/lift", f"{KEY}:eq3.51")),
    claim("eq3.51", "(3.51): w_i^r = (1-t) w_i^{r-1} + t w_{i+1}^{r-1}", S317, "(3.51)",
          "weights by de Casteljau",
          sp.Symbol(r"w_i^r(t)=(1-t)w_i^{r-1}(t)+tw_{i+1}^{r-1}(t)"),
          Argued(SumIdentity(REC_W(r_, i_), (1 - t) * REC_W(r_ - 1, i_) + t * REC_W(r_ - 1, i_ + 1),
                             (t,), params=(r_, i_), param_domain=LinearDomain((r_, i_), [r_ - 1, i_]),
                             grid="domain"),
                 PerDegree(_b_351, "explicit w_i^r = sum w_{i+k} B_k^r at every level",
                           numeric_pairs(_num_350))),
          symbols=SYM_W, expect=Verdict.PROVED_GENERAL,
          note="All r >= 1, i >= 0 with w_i^r = sum_k w_{i+k} B_k^r(t) (Izrek 5 for the weights); "
               "the coefficient of each weight is Pascal's rule, merged blocks."),
    claim("eq3.53/q0", "at r = 0, (3.53) gives q_i = (w_i b_i + w_{i+1} b_{i+1})/(w_i + w_{i+1})",
          S317, "after (3.53)", "Pri r = 0 iz (3.53) sledi",
          sp.Eq((Q_ - A_) / (D_ - Q_), W1 / W0, evaluate=False),
          PolyIdentity((Q_ - A_) / (D_ - Q_), W1 / W0, (A_, D_, W0, W1), nonzero=(D_ - A_,)),
          symbols=SYM_CR,
          expect=Verdict.PROVED_GENERAL,
          numeric=lambda S: (_ratio(S.a, (S.W0 * S.a + S.W1 * S.d) / (S.W0 + S.W1), S.d),
                             S.W1 / S.W0),
          note="Points on the line as coordinates a = b_i, d = b_{i+1}; for positive weights q "
               "lies between them, so the signed ratio is the distance ratio of §2."),
    claim("cross-ratio", "cr(b_i^r, q_i^r, b_i^{r+1}, b_{i+1}^r) = (1-t)/t for all r, i", S317,
          "after (3.53)", "iz (3.52) z uporabo (3.53) in (3.50)",
          sp.Eq(((Q_ - A_) / (D_ - Q_)) / ((C_ - A_) / (D_ - C_)), (1 - t) / t, evaluate=False),
          PolyIdentity(((Q_ - A_) / (D_ - Q_)) / ((C_ - A_) / (D_ - C_)), (1 - t) / t,
                       (A_, D_, W0, W1, t), nonzero=(D_ - A_,)), symbols=SYM_CR,
          expect=Verdict.PROVED_GENERAL,
          numeric=lambda S: (_ratio(S.a, (S.W0 * S.a + S.W1 * S.d) / (S.W0 + S.W1), S.d)
                             / _ratio(S.a, ((1 - S.t) * S.W0 * S.a + S.t * S.W1 * S.d)
                                      / ((1 - S.t) * S.W0 + S.t * S.W1), S.d), (1 - S.t) / S.t),
          note="a = b_i^r, d = b_{i+1}^r, W0 = w_i^r, W1 = w_{i+1}^r (any r, i), b_i^{r+1} by "
               "(3.50)-(3.51), q_i^r by (3.53); t in (0, 1)."),
    claim("eq3.54", "(3.54): the control points and weights of [0, t] are b_0^i(t), w_0^i", S317,
          "(3.54)", "Kontrolne točke in uteži glede na interval [0, t]",
          sp.Symbol(r"\mathbf{b}_i=\mathbf{b}_0^i(t),\ w_i=w_0^i"),
          PerDegree(_b_split(PICK54, True), "the new rational curve at s equals x(t s)",
                    numeric_pairs(_num_split(PICK54, True)), hi=3),
          symbols={n: Natural(0), t: Interval(0, 1), S_: Interval(0, 1)},
          note=FIXED_RAT + " Degrees n <= 3 (cost of cancelling in t, s)."),
    claim("eq3.55", "(3.55) AS PRINTED: the control points of [t, 1] are b_{n-i}^i(t), w_{n-i}^i",
          S317, "(3.55)", "glede na [t, 1] pa",
          sp.Symbol(r"\mathbf{b}_i=\mathbf{b}_{n-i}^i(t),\ w_i=w_{n-i}^i"),
          PerDegree(_b_split(PICK55, False), "the new rational curve at s vs x(t + s(1-t))",
                    numeric_pairs(_num_split(PICK55, False)), hi=3),
          symbols={n: Natural(0), t: Interval(0, 1), S_: Interval(0, 1)}, expect=Verdict.REFUTED,
          corrected_by=f"{KEY}:eq3.55-corrected",
          note="As printed the polygon is listed in reverse: b_0 = b_n^0 = b_n is the end at "
               "parameter 1, b_n = b_0^n(t) = x(t); it is the polygon of [t, 1] traversed from 1 "
               "to t.  The sub-curve of [t, 1] in the increasing parameter has b_i = b_i^{n-i}(t), "
               "w_i = w_i^{n-i} (eq3.55-corrected).  (3.59) uses the same reversed indexing "
               "correctly, because there it describes the segment [1, t].  Counterexample n = 1."),
    claim("eq3.55-corrected", "(3.55) corrected: b_i = b_i^{n-i}(t), w_i = w_i^{n-i} on [t, 1]",
          S317, "(3.55)", "corrected order",
          sp.Symbol(r"\mathbf{b}_i=\mathbf{b}_i^{n-i}(t),\ w_i=w_i^{n-i}"),
          PerDegree(_b_split(PICK55C, False), "the new rational curve at s equals x(t + s(1-t))",
                    numeric_pairs(_num_split(PICK55C, False)), hi=3),
          symbols={n: Natural(0), t: Interval(0, 1), S_: Interval(0, 1)},
          corrects=f"{KEY}:eq3.55", note=FIXED_RAT + " Degrees n <= 3."),
    claim("eq3.56/product", "p'(t) = w'(t) x(t) + w(t) x'(t)", S3171, "before (3.56)",
          "Potem je", sp.Symbol(r"\dot{\mathbf{p}}=\dot{w}\mathbf{x}+w\dot{\mathbf{x}}"),
          PerDegree(_b_356p, "exact differentiation, p = w x of (3.49)", numeric_pairs(_num_356),
                    hi=3), symbols=SYM_W, note=FIXED_RAT + " Degrees n <= 3."),
    claim("eq3.56", "(3.56): x' = (p' - w' x) / w", S3171, "(3.56)", "Izrazimo x'",
          sp.Symbol(r"\dot{\mathbf{x}}=\frac{1}{w}[\dot{\mathbf{p}}-\dot{w}\mathbf{x}]"),
          PerDegree(_b_356, "exact differentiation", numeric_pairs(_num_356), hi=3),
          symbols=SYM_W, note=FIXED_RAT + " Degrees n <= 3."),
    claim("leibniz", "Leibniz: p^(r) = sum_j C(r,j) w^(j) x^(r-j)", S3171, "before (3.57)",
          "Leibnitzovo pravilo",
          sp.Symbol(r"\mathbf{p}^{(r)}=\sum_{j=0}^r\binom{r}{j}w^{(j)}\mathbf{x}^{(r-j)}"),
          PerDegree(_b_leib, f"r = 0..{R_MAX}", numeric_pairs(_num_leib), hi=2),
          symbols=SYM_W, note=FIXED_RAT + f" Degrees n <= 2, orders r <= {R_MAX} (cost)."),
    claim("eq3.57", "(3.57): x^(r) = (p^(r) - sum_{j>=1} C(r,j) w^(j) x^(r-j)) / w", S3171,
          "(3.57)", "rekurzivno formulo",
          sp.Symbol(r"\mathbf{x}^{(r)}=\frac{1}{w}[\mathbf{p}^{(r)}-\sum_{j=1}^r\binom{r}{j}w^{(j)}"
                    r"\mathbf{x}^{(r-j)}]"),
          PerDegree(_b_357, f"r = 1..{R_MAX}", numeric_pairs(_num_leib), hi=2),
          symbols=SYM_W, note=FIXED_RAT + f" Degrees n <= 2, orders r <= {R_MAX} (cost)."),
]


# == 3.18: composite curves, smoothness ======================================================
ui = sp.Symbol("u_i", real=True)
hh = sp.Symbol("h", positive=True)
TAU = sp.Symbol("tau", real=True)
T_GLOBAL = (h0 + h1) / h0  # t = (u2 - u0)/(u1 - u0), with Δu_0 = h0, Δu_1 = h1


def _b_358(nn: int) -> list:
    cs = pts(nn + 1)
    uu = sp.Symbol("u", real=True)
    lhs = sp.diff(bez(cs, (uu - ui) / hh), uu)
    return [(lhs, (sp.diff(bez(cs, t), t) / hh).subs(t, (uu - ui) / hh))]


def _num_358(rng: random.Random) -> list:
    cs = npoints(rng, rng.randint(1, 8))
    a, h_ = mp(rq(rng)), mp(Fraction(rng.randint(1, 50), 7))
    uu = a + h_ * npar(rng)
    return [(mpmath.diff(lambda z: nbez(cs, (z - a) / h_), uu),
             mpmath.diff(lambda z: nbez(cs, z), (uu - a) / h_) / h_)]


def _ext(cs: list[Any], tt: Any) -> list[Any]:
    """b_{n+i} = b_{n-i}^i(t), i = 0..n (classical de Casteljau at t, levels i)."""
    nn = len(cs) - 1
    lev = casteljau_levels(cs, [(1 - tt, tt)] * nn)
    return [lev[i_][nn - i_] for i_ in range(nn + 1)]


def _b_359(nn: int) -> list:
    cs = pts(nn + 1)
    return [(bez(_ext(cs, T_GLOBAL), TAU), bez(cs, (h0 + TAU * h1) / h0))]


def _n_ext(cs: list[Any], tt: Any) -> list[Any]:
    nn = len(cs) - 1
    return [nlevels(cs, 1 - tt, tt, i_)[nn - i_] for i_ in range(nn + 1)]


def _num_359(rng: random.Random) -> list:
    cs = npoints(rng, rng.randint(1, 8))
    g0, g1 = (mp(Fraction(rng.randint(1, 50), 7)) for _ in range(2))
    tau = npar(rng)
    return [(nbez(_n_ext(cs, (g0 + g1) / g0), tau), nbez(cs, (g0 + tau * g1) / g0))]


def _b_359f(nn: int) -> list:
    bs = pts(2 * nn + 1)
    s1 = bez(bs[nn:], TAU)
    out = []
    for r_ in range(nn):
        for k_ in range(nn - r_):
            out.append((sp.diff(sp.diff(s1, TAU, k_).subs(TAU, 0), bs[2 * nn - r_]), sp.S.Zero))
    return out


def _num_359f(rng: random.Random) -> list:
    cs = npoints(rng, rng.randint(1, 6))
    nn = len(cs) - 1
    r_ = rng.randint(0, nn - 1) if nn >= 1 else 0
    moved = list(cs)
    moved[nn - r_] += 1 + mp(rng.random())
    return [(ndiff(lambda z: nbez(cs, z), 0, k_), ndiff(lambda z: nbez(moved, z), 0, k_))
            for k_ in range(nn - r_)]


def cr_conditions(nn: int, r_: int) -> list[sp.Expr]:
    """s0 over [u0, u1], s1 over [u1, u2]: derivatives of order 0..r agree at u1 (chain rule)."""
    bs = pts(2 * nn + 1)
    s0, s1 = bez(bs[:nn + 1], t), bez(bs[nn:], t)
    return [sp.diff(s0, t, i_).subs(t, 1) / h0**i_ - sp.diff(s1, t, i_).subs(t, 0) / h1**i_
            for i_ in range(r_ + 1)]


def eq360(nn: int, r_: int) -> list[sp.Expr]:
    bs = pts(2 * nn + 1)
    ext = _ext(bs[:nn + 1], T_GLOBAL)
    return [bs[nn + i_] - ext[i_] for i_ in range(r_ + 1)]


def eq361(nn: int, r_: int) -> list[sp.Expr]:
    bs = pts(2 * nn + 1)
    return [fwd(bs, i_)[nn - i_] / h0**i_ - fwd(bs, i_)[nn] / h1**i_ for i_ in range(r_ + 1)]


def eq362(nn: int, r_: int) -> list[sp.Expr]:
    bs = pts(2 * nn + 1)
    return [(bs[nn] - bs[nn - 1]) / h0 - (bs[nn + 1] - bs[nn]) / h1]


def unknowns(nn: int, r_: int) -> list[sp.Symbol]:
    return pts(2 * nn + 1)[nn + 1:nn + r_ + 1]


def all_cases(max_n: int) -> list[tuple[int, int]]:
    """n = 1..min(max_n, 5), r = 0..n (capped: exact solving over Q(h0, h1) grows fast)."""
    return [(nn, r_) for nn in range(1, min(max_n, 5) + 1) for r_ in range(nn + 1)]


def _num_thm14(rng: random.Random) -> list:
    """b_{n+i} by (3.60) from a random first polygon: derivatives 0..n agree at u1 (in u)."""
    cs = npoints(rng, rng.randint(1, 5))
    nn = len(cs) - 1
    g0, g1 = (mp(Fraction(rng.randint(1, 50), 7)) for _ in range(2))
    second = _n_ext(cs, (g0 + g1) / g0)
    return [(ndiff(lambda z: nbez(cs, z), 1, i_) / g0**i_,
             ndiff(lambda z: nbez(second, z), 0, i_) / g1**i_) for i_ in range(nn + 1)]


def _num_361(rng: random.Random) -> list:
    cs = npoints(rng, rng.randint(1, 5))
    nn = len(cs) - 1
    out = []
    for i_ in range(nn + 1):
        c = mpmath.factorial(nn) / mpmath.factorial(nn - i_)
        out.append((ndiff(lambda z: nbez(cs, z), 1, i_), c * fwd(cs, i_)[nn - i_]))
        out.append((ndiff(lambda z: nbez(cs, z), 0, i_), c * fwd(cs, i_)[0]))
    return out


def _b_361s(nn: int) -> list:
    bs = pts(2 * nn + 1)
    s0, s1 = bez(bs[:nn + 1], t), bez(bs[nn:], t)
    out = []
    for i_ in range(nn + 1):
        c = sp.factorial(nn) / sp.factorial(nn - i_)
        out += [(sp.diff(s0, t, i_).subs(t, 1), c * fwd(bs, i_)[nn - i_]),
                (sp.diff(s1, t, i_).subs(t, 0), c * fwd(bs, i_)[nn])]
    return out


BM, BN, BP = sp.symbols("b_{n-1} b_n b_{n+1}", real=True)
SOLVED_BP = BN + h1 / h0 * (BN - BM)  # (3.62) solved for b_{n+1} (coefficient 1/h1 != 0)
SYM_C1 = {BM: Real(), BN: Real(), BP: Real(), h0: Positive(), h1: Positive(), alpha: Positive()}
THM14_NOTE = ("Exact linear algebra over Q(h0, h1), h0 = Δu_0, h1 = Δu_1 > 0, with independent "
              "control points b0..b_{2n}: each system is solved uniquely for b_{n+1}..b_{n+r} "
              "(determinant a nonzero monomial in h0, h1) and its general solution satisfies the "
              "other system identically; n = 1..max_n, r = 0..n.  No index-general proof.")


def _cr_claim(label: str, title: str, direction: str, printed: str) -> Claim:
    return claim(label, title, S318, printed, "r-krat zvezno odvedljivi ... natanko takrat",
                 sp.Symbol(r"C^r\text{ at }u_1\iff\mathbf{b}_{n+i}=\mathbf{b}^i_{n-i}(t),\ "
                           r"i=0..r"),
                 SolutionSetsEqual(cr_conditions, eq360, unknowns, all_cases, POS, direction,
                                   "C^r conditions vs (3.60)", numeric_pairs(_num_thm14)),
                 kind=Kind.EQUIVALENCE, symbols={n: Natural(1), h0: Positive(), h1: Positive()},
                 note=THM14_NOTE)


CLAIMS += [
    claim("eq3.58", "(3.58): ds/du = (1/Δu_i) ds_i/dt", S318, "(3.58)", "verižnega pravila",
          sp.Symbol(r"\frac{d\mathbf{s}(u)}{du}=\frac{1}{\triangle u_i}\frac{d\mathbf{s}_i(t)}{dt}"),
          PerDegree(_b_358, "exact differentiation of s_i((u - u_i)/h)", numeric_pairs(_num_358)),
          symbols={n: Natural(0), hh: Positive(), ui: Real()},
          note="Fixed-degree Bézier segments (the chain rule itself holds for any segment)."),
    claim("eq3.59", "(3.59): b_{n+i} = b^i_{n-i}(t) gives the same global polynomial", S318,
          "(3.59)", "rezultat postopka delitve",
          sp.Symbol(r"\mathbf{b}_{n+i}=\mathbf{b}^i_{n-i}(t),\ t=\frac{u_2-u_0}{u_1-u_0}"),
          PerDegree(_b_359, "s1(tau) = s0((h0 + tau h1)/h0), t = (h0 + h1)/h0",
                    numeric_pairs(_num_359)), symbols={n: Natural(0), h0: Positive(), h1: Positive()},
          note="Extrapolating de Casteljau at t = (u2 - u0)/(u1 - u0) > 1; both segments are "
               "arcs of one polynomial in the global parameter u."),
    claim("eq3.59/free-end", "b_{2n-r} has no influence on derivatives of order < n - r at u1",
          S318, "after (3.59)", "b_{2n} nima vpliva na odvode, redov manjših od n",
          sp.Symbol(r"\partial\,\mathbf{s}_1^{(k)}(0)/\partial\mathbf{b}_{2n-r}=0,\ k<n-r"),
          PerDegree(_b_359f, "coefficient of b_{2n-r} in s1^(k)(0), k = 0..n-r-1",
                    numeric_pairs(_num_359f))),
    _cr_claim("thm14", "Izrek 14 (C^r condition): C^r at u1 iff (3.60)", "iff", "Izrek 14, (3.60)"),
    _cr_claim("thm14/if", "Izrek 14, if: (3.60) implies C^r at u1", "if", "Izrek 14"),
    _cr_claim("thm14/only-if", "Izrek 14, only if: C^r at u1 implies (3.60)", "only-if",
              "Izrek 14"),
    claim("eq3.61/step", "by (3.17): d^i s0(1)/dt^i = n!/(n-i)! Δ^i b_{n-i}, "
          "d^i s1(0)/dt^i = n!/(n-i)! Δ^i b_n", S318, "before (3.61)", "Uporabimo enačbo (3.17)",
          sp.Symbol(r"\frac{d^i\mathbf{s}_0(1)}{dt^i}=\frac{n!}{(n-i)!}\triangle^i\mathbf{b}_{n-i}"),
          PerDegree(_b_361s, "exact differentiation, i = 0..n", numeric_pairs(_num_361))),
    claim("eq3.61", "(3.61): C^r at u1 iff (1/Δu0)^i Δ^i b_{n-i} = (1/Δu1)^i Δ^i b_n, i = 0..r",
          S318, "(3.61)", "poenostavimo, in dobimo rezultat",
          sp.Symbol(r"\left(\frac{1}{\Delta u_0}\right)^i\Delta^i\mathbf{b}_{n-i}=\left(\frac{1}"
                    r"{\Delta u_1}\right)^i\Delta^i\mathbf{b}_n"),
          SolutionSetsEqual(cr_conditions, eq361, unknowns, all_cases, POS, "iff",
                            "C^r conditions vs (3.61)", numeric_pairs(_num_thm14)),
          kind=Kind.EQUIVALENCE, symbols={n: Natural(1), h0: Positive(), h1: Positive()},
          note=THM14_NOTE),
    claim("eq3.62", "(3.62): C^1 iff (b_n - b_{n-1})/Δu0 = (b_{n+1} - b_n)/Δu1", S318, "(3.62)",
          "Pri C^1 gladkosti",
          sp.Eq((BN - BM) / h0, (BP - BN) / h1, evaluate=False),
          SolutionSetsEqual(cr_conditions, eq362, unknowns,
                            lambda max_n: [(nn, 1) for nn in range(1, min(max_n, 5) + 1)], POS, "iff",
                            "C^1 conditions vs (3.62)", numeric_pairs(_num_thm14)),
          kind=Kind.EQUIVALENCE, symbols={n: Natural(1), h0: Positive(), h1: Positive()},
          note=THM14_NOTE),
    claim("eq3.62/ratio", "(3.62): b_{n-1}, b_n, b_{n+1} collinear, ordered, in ratio Δu0 : Δu1",
          S318, "after (3.62)", "v razmerju Δu_0 : Δu_1",
          sp.Eq((BN - BM) / (BP - BN), h0 / h1, evaluate=False),
          PolyIdentity((BN - BM) / (BP - BN), h0 / h1, (BM, BN, h0, h1), subs={BP: SOLVED_BP},
                       nonzero=(BN - BM,)),
          symbols=SYM_C1, expect=Verdict.PROVED_GENERAL,
          numeric=lambda S: (_ratio(_bm(S), _bn(S), SOLVED_N(S)), S.h0 / S.h1),
          note="b_{n+1} from (3.62) (coefficient 1/Δu1 != 0): b_{n+1} - b_n = (h1/h0)(b_n - b_{n-1}),"
               " so the three points are collinear and the ratio h0/h1 > 0 puts b_n between them."),
    claim("g1/from-c1", "a C^1 joint is G^1: b_{n+1} - b_n = alpha (b_n - b_{n-1}), alpha = "
          "Δu1/Δu0 > 0", S318, "G^1", "pogoj za G^1 zveznost",
          sp.Eq(BP - BN, alpha * (BN - BM), evaluate=False),
          PolyIdentity(BP - BN, alpha * (BN - BM), (BM, BN, h0, h1),
                       subs={BP: SOLVED_BP, alpha: h1 / h0}),
          symbols=SYM_C1, expect=Verdict.PROVED_GENERAL,
          numeric=lambda S: (SOLVED_N(S) - _bn(S), S.h1 / S.h0 * (_bn(S) - _bm(S)))),
    claim("g1/reparam", "G^1 with alpha > 0 is C^1 for the parametrization Δu1 = alpha Δu0", S318,
          "G^1", "G^r natanko tedaj, ko je v neki parametrizaciji C^r (r = 1)",
          sp.Eq((BN - BM) / h0, (BP - BN) / h1, evaluate=False),
          PolyIdentity((BN - BM) / h0, (BP - BN) / h1, (BM, BN, h0, alpha),
                       subs={BP: BN + alpha * (BN - BM), h1: alpha * h0}),
          symbols=SYM_C1, expect=Verdict.PROVED_GENERAL,
          numeric=lambda S: ((_bn(S) - _bm(S)) / S.h0,
                             (_bn(S) + S.alpha * (_bn(S) - _bm(S)) - _bn(S)) / (S.alpha * S.h0)),
          note="The general statement 'G^r iff C^r in some parametrization' is checked for r = 1 "
               "only (the G^1 condition with ordering, alpha > 0); G^2 is only mentioned."),
]


def _bm(S: Any) -> Any:
    return getattr(S, "b_{n-1}")


def _bn(S: Any) -> Any:
    return S.b_n


def SOLVED_N(S: Any) -> Any:  # noqa: N802 - mirrors SOLVED_BP
    """b_{n+1} from (3.62), evaluated numerically."""
    return _bn(S) + S.h1 / S.h0 * (_bn(S) - _bm(S))


# == 3.11, Posledica, the converse: a convex curve with a non-convex polygon ==================
from casteljau.strategies.rational import AllOf, Deduction, Sign  # noqa: E402

EX_POLY = [(0, 0), (0, -4), (1, -1), (2, -2), (4, 1)]  # a degree-4 example (found by search)
EX_X = bez([sp.Integer(p[0]) for p in EX_POLY], t)
EX_Y = bez([sp.Integer(p[1]) for p in EX_POLY], t)
EX_CURV = sp.expand(sp.diff(EX_X, t) * sp.diff(EX_Y, t, 2) - sp.diff(EX_Y, t) * sp.diff(EX_X, t, 2))
EX_DIR = (8, -4)  # x'(0) + x'(1)
EX_HALF = sp.expand(EX_DIR[0] * sp.diff(EX_X, t) + EX_DIR[1] * sp.diff(EX_Y, t))
EX_LINE = sp.Rational(-3, 2)  # the line y = -3/2
EX_SIGNS = [(-1) ** k_ * (sp.Integer(p[1]) - EX_LINE) for k_, p in enumerate(EX_POLY)]
EX_CITED = ("a plane arc whose tangent turns one way (x' x x'' > 0) and stays in an open half "
            "plane of directions (d . x' > 0, total turn < pi) meets every line at most twice",)


def _ex_num_curve(deriv: int) -> Any:
    def f(z: Any) -> tuple[Any, Any]:
        xs = [mp(p[0]) for p in EX_POLY]
        ys = [mp(p[1]) for p in EX_POLY]
        return (ndiff(lambda q: nbez(xs, q), z, deriv), ndiff(lambda q: nbez(ys, q), z, deriv))

    return f


def _ex_curv_num(S: Any) -> tuple[Any, Any]:
    (x1_, y1_), (x2_, y2_) = _ex_num_curve(1)(S.t), _ex_num_curve(2)(S.t)
    return min(x1_ * y2_ - y1_ * x2_, 0), 0


def _ex_half_num(S: Any) -> tuple[Any, Any]:
    x1_, y1_ = _ex_num_curve(1)(S.t)
    return min(EX_DIR[0] * x1_ + EX_DIR[1] * y1_, 0), 0


def _ex_lines_num(S: Any) -> tuple[Any, Any]:
    """Exact crossing counts of the example's curve with 60 seeded lines: at most 2."""
    rng = random.Random(20130101)
    worst = 0
    for _ in range(60):
        a, c = rq(rng), rq(rng)
        q = (rq(rng, 0, 4), rq(rng, -3, 1))
        vals = [a * (Fraction(p[0]) - q[0]) + c * (Fraction(p[1]) - q[1]) for p in EX_POLY]
        if any(vals):
            worst = max(worst, curve_crossings(vals) - 2)
    return worst, 0


SYM_EX = {t: Interval(0, 1)}
CLAIMS += [
    claim("thm11/converse/curvature", "example: x' x x'' > 0 on [0, 1] for the polygon "
          f"{EX_POLY}", S311, "Posledica", "obstajajo konveksne Bézierove krivulje",
          sp.Gt(EX_CURV, 0), AllOf((Sign(EX_CURV, S_, strict=True, subs={t: S_ / 2}),
                                    Sign(EX_CURV, S_, strict=True, subs={t: (1 + S_) / 2}))),
          symbols={t: Interval(0, 1), S_: Interval(0, 1)}, numeric=_ex_curv_num,
          kind=Kind.INEQUALITY, expect=Verdict.PROVED_GENERAL,
          note="Bernstein certificates on the halves [0, 1/2], [1/2, 1] (t = s/2, t = (1+s)/2); on "
               "[0, 1] at once the certificate is inconclusive."),
    claim("thm11/converse/half-plane", "example: d . x'(t) > 0 on [0, 1], d = (8, -4)", S311,
          "Posledica", "obstajajo konveksne Bézierove krivulje", sp.Gt(EX_HALF, 0),
          Sign(EX_HALF, t, strict=True), symbols=SYM_EX, numeric=_ex_half_num,
          kind=Kind.INEQUALITY, expect=Verdict.PROVED_GENERAL),
    claim("thm11/converse/polygon", "example: the polygon meets the line y = -3/2 four times "
          "(the vertices' sides alternate)", S311, "Posledica", "z nekonveksnimi kontrolnimi "
          "poligoni", sp.And(*[sp.Gt(e, 0) for e in EX_SIGNS]),
          AllOf(tuple(Sign(e, t, strict=True) for e in EX_SIGNS)), symbols=SYM_EX,
          numeric=lambda S: (min(0, *[(-1) ** k_ * (p[1] + 1.5) for k_, p in enumerate(EX_POLY)]),
                             0), kind=Kind.INEQUALITY, expect=Verdict.PROVED_GENERAL),
    Claim(id=f"{KEY}:thm11/corollary-converse", title="Posledica, converse fails: a convex Bézier "
          "curve with a non-convex control polygon exists", source=src(
              S311, "Posledica", "Trditev v obratni smeri ne drži"), kind=Kind.INEQUALITY,
          statement=sp.Symbol(r"\exists\,P:\ \mathcal{B}P\text{ convex},\ P\text{ not convex}"),
          symbols=SYM_EX, strategy=Deduction(
              (f"{KEY}:thm11/converse/curvature", f"{KEY}:thm11/converse/half-plane",
               f"{KEY}:thm11/converse/polygon"),
              f"the degree-4 polygon {EX_POLY} meets y = -3/2 four times (not convex); its curve "
              "turns one way within a half plane of tangent directions, so it meets every line at "
              "most twice (convex)", cited=EX_CITED),
          numeric=_ex_lines_num, uses=(f"{KEY}:thm11/converse/curvature",
                                       f"{KEY}:thm11/converse/half-plane",
                                       f"{KEY}:thm11/converse/polygon"),
          expect=Verdict.PROVED_GENERAL,
          note="The example was found by a seeded search over small integer polygons; the "
               "step from the two sign certificates to 'at most two intersections' is the cited "
               "elementary lemma (not proved by the engine)."),
]


# claims whose argument the kernel cannot check yet: the verdict the kernel gives (an
# earlier prover's proof stays in the record as untrusted evidence)
CLAIMS = awaiting_kernel(CLAIMS, {
    "eq3.39": (Verdict.NUMERIC_ONLY,
        "an inequality between terms with symbolic indices; the kernel's sign certificates "
        "cover products of nonnegative factors only."),
})
