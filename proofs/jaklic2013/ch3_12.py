"""jaklic2013 §3.12: degree reduction; §3.13: Bézier functions."""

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
    Kind,
    Natural,
    Points,
    Real,
    Verdict,
    awaiting_kernel,
)
from casteljau.strategies.core import IndexInequality, SumIdentity, TermIdentity
from casteljau.strategies.per_degree import (
    PerDegree,
    numeric_pairs,
)
from casteljau.strategies.rational import AllOf, Argued, Deduction
from casteljau.symbolic.functions import bern
from casteljau.symbolic.linear import LinearDomain

from .ch3_rational_common import S314, B, i_, npoints
from .common import KEY, b, claim, j, n, t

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


CLAIMS: list[Claim] = [
    claim(label="eq3.35", title="(3.35): b_i = (i/n) c_{i-1} + ((n-i)/n) c_i describes the curve c^{n-1}",
          section=S312, printed="(3.35)",
          where="Predpostavimo, da smo dobili b^n iz c^{n-1} z višanjem stopnje",
          statement=sp.Eq(EQ335_L, EQ335_R, evaluate=False),
          symbols={n: Natural(1), cpt: Points(1), t: Interval(0, 1)},
          strategy=SumIdentity(EQ335_L, EQ335_R, (t,), min_n=1, param_domain=LinearDomain((n,), [n - 1])),
          numeric=lambda S: (mpmath.fsum(b_ * nm.bernstein(q, S.n, S.t)
                                         for q, b_ in enumerate(_nred(S)[1])),
                             mpmath.fsum(c_ * nm.bernstein(q, S.n - 1, S.t)
                                         for q, c_ in enumerate(_nred(S)[0]))), expect=Verdict.PROVED_GENERAL,
          uses=(f"{KEY}:eq3.31",),
          note="(3.31) at degree n - 1 (c_{-1} and c_n have coefficient 0); the polygon (3.35) of "
               "degree n describes the same curve as c, for all n >= 1."),
    claim(label="eq3.36",
          title="(3.36): c_i = (n b_i - i c_{i-1})/(n - i), i = 0..n-1, is (3.35) solved for c_i",
          section=S312, printed="(3.36)", where="Iz te enačbe lahko izrazimo dve rekurzivni formuli",
          statement=sp.Eq(cpt[i_], C336, evaluate=False),
          symbols={n: Natural(1), i_: IndexRange(0, n - 1), cpt: Points(1)},
          strategy=AllOf((SumIdentity(C336.subs(b[i_], B335), cpt[i_], (), params=(n, i_),
                                      param_domain=D_RED, grid="domain"),
                          SumIdentity(B335.subs(cpt[i_], C336), b[i_], (), params=(n, i_),
                                      param_domain=D_RED, grid="domain"))),
          numeric=lambda S: (_nred(S)[0][S.i], (S.n * _nred(S)[1][S.i] - S.i * (
                  _nred(S)[0][S.i - 1] if S.i else 0)) / (S.n - S.i)), expect=Verdict.PROVED_GENERAL,
          note="Both directions for every n >= 1 and 0 <= i <= n - 1: (3.35) at i gives (3.36), "
               "and (3.36) put into (3.35) gives b_i back (n - i >= 1, so the division is "
               "exact)."),
    claim(label="eq3.37",
          title="(3.37): c_{i-1} = (n b_i - (n-i) c_i)/i, i = n..1, is (3.35) solved for "
                "c_{i-1}", section=S312, printed="(3.37)",
          where="Iz te enačbe lahko izrazimo dve rekurzivni formuli",
          statement=sp.Eq(cpt[i_ - 1], C337, evaluate=False),
          symbols={n: Natural(1), i_: IndexRange(1, n), cpt: Points(1)},
          strategy=AllOf((SumIdentity(C337.subs(b[i_], B335), cpt[i_ - 1], (), params=(n, i_),
                                      param_domain=D_RED37, grid="domain"),
                          SumIdentity(B335.subs(cpt[i_ - 1], C337), b[i_], (), params=(n, i_),
                                      param_domain=D_RED37, grid="domain"))),
          numeric=lambda S: (_nred(S)[0][S.i - 1], (S.n * _nred(S)[1][S.i] - (S.n - S.i) * (
                  _nred(S)[0][S.i] if S.i < S.n else 0)) / S.i), expect=Verdict.PROVED_GENERAL,
          note="Both directions for every n >= 1 and 1 <= i <= n (i >= 1, so the division is "
               "exact)."),
    claim(label="eq3.36/recovers",
          title="on an elevated polygon b = E c, (3.36) from i = 0 up and (3.37) from "
                "i = n down return c exactly", section=S312, printed="(3.36), (3.37)",
          where="Enačba (3.36) je dobra aproksimacija v okolici b_0, (3.37) pa v okolici b_n",
          statement=sp.Symbol(r"\mathcal{R}_{(3.36)}(\mathcal{E}\mathbf{c}) = \mathcal{R}_{(3.37)}"
                              r"(\mathcal{E}\mathbf{c}) = \mathbf{c}"), symbols={n: Natural(0)},
          strategy=Argued(Deduction((f"{KEY}:eq3.36", f"{KEY}:eq3.37"),
                                    "induction on i: if the recursion has returned c_{i-1} (c_{-1} has "
                                    "coefficient i = 0), (3.35) at i holds for b = E c, and (3.36) is "
                                    "(3.35) solved for c_i, so it returns c_i; (3.37) likewise from c_n "
                                    "(coefficient n - i = 0) downwards"),
                          PerDegree(_reduce_exact, "both recursions on E c at each n, c symbolic",
                                    numeric_pairs(_num_recovers), lo=1)), expect=Verdict.PROVED_GENERAL,
          note="The numeric side runs casteljau.numeric.reduce_forward / reduce_backward on "
               "elevated polygons. The text's remarks on numerical instability are not "
               "claims with a truth value here."),
    claim(label="eq3.38",
          title="(3.38): the Bézier function f(t) = sum b_j B_j^n(t) is the curve [t, f(t)] "
                "with control points (j/n, b_j)", section=S313, printed="(3.38)",
          where="lastnost ohranjanja premic (3.15)",
          statement=sp.Eq(sp.Sum(j / n * bern(j, n, t), (j, 0, n)), t, evaluate=False),
          symbols={n: Natural(1), t: Interval(0, 1)},
          strategy=TermIdentity(sp.Sum(j / n * bern(j, n, t), (j, 0, n)), t, LinearDomain((n,), [n - 1]),
                                (t,)),
          numeric=lambda S: (mpmath.fsum(mpmath.mpf(q) / S.n * nm.bernstein(q, S.n, S.t)
                                         for q in range(S.n + 1)), S.t), expect=Verdict.PROVED_GENERAL,
          uses=(f"{KEY}:eq3.15",),
          note="The second coordinate is f by definition; the first, sum (j/n) B_j^n(t) = t (linear "
               "precision, (3.15)), is proved for all n by the kernel's induction on n."),
    claim(label="eq3.38/interval",
          title="over [a, b] the abscissae of the control points are a + (i/n)(b - a)", section=S313,
          printed="after (3.38)", where="abscise kontrolnih točk enake a + i/n (b - a)",
          statement=sp.Eq(sp.Sum((ia + j / n * (ib - ia)) * bern(j, n, t), (j, 0, n)), ia + (ib - ia) * t,
                          evaluate=False), symbols={n: Natural(1), t: Interval(0, 1), ia: Real(), ib: Real()},
          strategy=Argued(Deduction((f"{KEY}:eq3.15", f"{KEY}:thm4"),
                                    "sum (a + (j/n)(b - a)) B_j^n = a sum B_j^n + (b - a) sum (j/n) B_j^n = "
                                    "a + (b - a) t (Izrek 4, (3.15)); at t = (x - a)/(b - a) this is x"),
                          PerDegree(lambda nn: [(sp.Add(*[(ia + sp.Rational(q, nn) * (ib - ia))
                                                          * B(q, nn, t) for q in range(nn + 1)]),
                                                 ia + (ib - ia) * t)],
                                    "exact at each n with symbolic a, b", lo=1)),
          numeric=lambda S: (mpmath.fsum((S.a_int + mpmath.mpf(q) / S.n * (S.b_int - S.a_int))
                                         * nm.bernstein(q, S.n, S.t) for q in range(S.n + 1)),
                             S.a_int + (S.b_int - S.a_int) * S.t), expect=Verdict.PROVED_GENERAL,
          uses=(f"{KEY}:eq3.15", f"{KEY}:thm4")),
    claim(label="eq3.39",
          title="(3.39): the area AP = (1/(n+1)) sum_j b_j is a Riemann sum: the node j/n lies "
                "in the j-th of n + 1 cells of width 1/(n+1)", section=S314, printed="(3.39)",
          where="To je ena od delnih Riemannovih vsot za ploščino pod poligonom P", kind=Kind.INEQUALITY,
          statement=sp.And(sp.Le(j / (n + 1), j / n), sp.Le(j / n, (j + 1) / (n + 1))),
          symbols={n: Natural(1), j: IndexRange(0, n)},
          strategy=IndexInequality((j / n - j / (n + 1), (j + 1) / (n + 1) - j / n),
                                   LinearDomain((n, j), [n - 1, j, n - j])),
          numeric=lambda S: (min(mpmath.mpf(S.j) / S.n - mpmath.mpf(S.j) / (S.n + 1),
                                 mpmath.mpf(S.j + 1) / (S.n + 1) - mpmath.mpf(S.j) / S.n, 0),
                             mpmath.mpf(0)), expect=Verdict.PROVED_GENERAL,
          note="(3.39) itself is the definition of A P; the claim checked is the remark after it. "
               "Multiplied by n(n+1) > 0 the two inequalities are j >= 0 and n - j >= 0."),
]


# claims whose argument the kernel cannot check yet: the verdict the kernel gives (an
# earlier prover's proof stays in the record as untrusted evidence)
CLAIMS = awaiting_kernel(CLAIMS, {
    "eq3.39": (Verdict.NUMERIC_ONLY,
        "an inequality between terms with symbolic indices; the kernel's sign certificates "
        "cover products of nonnegative factors only."),
})
