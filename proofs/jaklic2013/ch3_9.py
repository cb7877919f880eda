"""jaklic2013 §3.9: matrix form, Izrek 8 (3.29)."""

from __future__ import annotations

from typing import Any

import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import (
    Claim,
    IndexRange,
    Interval,
    Kind,
    Natural,
    Verdict,
)
from casteljau.strategies.core import SumIdentity, TermIdentity
from casteljau.symbolic.functions import bern, binom
from casteljau.symbolic.linear import LinearDomain

from .ch3_blossom_common import S39, eq, grid_ni
from .common import claim, i, j, n, t

# ============================================================================================
# §3.9 matrix form: Izrek 8 (3.29)
# ============================================================================================

_kk = sp.Symbol("kk", integer=True)
M8 = [
    bern(i, n, t),
    binom(n, i) * t**i * sp.Sum(binom(n - i, _kk) * (-1) ** (n - i - _kk) * t ** (n - i - _kk),
                                (_kk, 0, n - i)),
    sp.Sum(binom(n, i) * binom(n - i, _kk) * (-1) ** (n - i - _kk) * t ** (n - _kk), (_kk, 0, n - i)),
    sp.Sum(binom(n, i) * binom(n - i, n - j) * (-1) ** (j - i) * t**j, (j, i, n)),
    sp.Sum(binom(n, j) * binom(j, i) * (-1) ** (j - i) * t**j, (j, i, n)),
    sp.Sum(binom(n, j) * binom(j, i) * (-1) ** (j - i) * t**j, (j, 0, n)),
]
SYM_M = {n: Natural(0), i: IndexRange(0, n), t: Interval(0, 1)}


def _m_num(q: int) -> Any:
    def val(S: Any) -> Any:
        nn, ii, x = S.n, S.i, S.t
        if q == 0:
            return nm.bernstein(ii, nn, x)
        if q in (1, 2):
            return sum(nm.binom(nn, ii) * nm.binom(nn - ii, e) * (-1) ** (nn - ii - e)
                       * x ** (nn - e) for e in range(nn - ii + 1))
        if q == 3:
            return sum(nm.binom(nn, ii) * nm.binom(nn - ii, nn - e) * (-1) ** (e - ii) * x**e
                       for e in range(ii, nn + 1))
        return sum(nm.binom(nn, e) * nm.binom(e, ii) * (-1) ** (e - ii) * x**e
                   for e in range(0, nn + 1))

    return val


#: why a line proved for all n by induction is
INDUCTION = ("Proved for all n >= i by the kernel's induction on n: the base n = i, and the step "
             "p f(n+1) = q f(n) (p, q from B_i^{n+1}/B_i^n) with the range split off and the summands "
             "telescoped by Gosper's certificate.")


def _mline(*, q: int, label: str, where: str, expect: Verdict, general: bool = False,
           note: str | None = None) -> Claim:
    """A line of the proof of Izrek 8; ``general``: the two sums agree summand by summand (the
    kernel compares point-free sums with symbolic bounds term by term, for all n, i); ``note``
    says why a line is proved otherwise."""
    return claim(label=label, title=f"proof of Izrek 8, line {q} = line {q + 1}", section=S39,
                 printed="proof of Izrek 8", where=where, kind=Kind.IDENTITY, statement=eq(M8[q - 1], M8[q]),
                 symbols=SYM_M,
                 strategy=SumIdentity(M8[q - 1], M8[q], (t,), params=(n, i), general=False,
                                    param_domain=LinearDomain((n, i), [n, i, n - i]), grid=grid_ni()),
                 numeric=lambda S, q=q: (_m_num(q - 1)(S), _m_num(q)(S)),
                 expect=expect,
                 note=note if note is not None else
                 "Summand by summand: proved for all n and i by the kernel." if general else
                      "A sum over monomials that does not agree summand by summand (a binomial "
                      "expansion, a reflection of the index) is outside the kernel's sum method; "
                      "exact for all n <= max_n and i <= n.")


MATRIX = [
    _mline(q=1, label="thm8/line2", where="binomial expansion of (1-t)^{n-i}",
           expect=Verdict.PROVED_GENERAL, note=INDUCTION),
    _mline(q=2, label="thm8/line3", where="t^i taken into the sum", general=True,
           expect=Verdict.PROVED_GENERAL),
    _mline(q=3, label="thm8/line4", where="re-indexed by j = n - k", expect=Verdict.PROVED_FIXED),
    claim(label="thm8/line5", title="C(n,i) C(n-i,n-j) = C(n,j) C(j,i)", section=S39,
          printed="proof of Izrek 8", where="line 4 = line 5 (the coefficients)", kind=Kind.IDENTITY,
          statement=eq(binom(n, i) * binom(n - i, n - j), binom(n, j) * binom(j, i)),
          symbols={n: Natural(0), i: IndexRange(0, n), j: IndexRange(i, n)},
          strategy=TermIdentity(binom(n, i) * binom(n - i, n - j), binom(n, j) * binom(j, i),
                                LinearDomain((n, i, j), [n, i, n - i, j - i, n - j])),
          numeric=lambda S: (nm.to_mpf(nm.binom(S.n, S.i) * nm.binom(S.n - S.i, S.n - S.j)),
                             nm.to_mpf(nm.binom(S.n, S.j) * nm.binom(S.j, S.i))),
          expect=Verdict.PROVED_GENERAL),
    _mline(q=4, label="thm8/line4-5", where="line 4 = line 5 as sums", general=True,
           expect=Verdict.PROVED_GENERAL),
    _mline(q=5, label="thm8/line6", where="the range extended to j = 0 (C(j, i) = 0 for j < i)", general=True,
           expect=Verdict.PROVED_GENERAL),
    claim(label="eq3.29", title="Izrek 8 (3.29): B_i^n(t) = sum_j (-1)^{j-i} C(n,j) C(j,i) t^j", section=S39,
          printed="Izrek 8, (3.28), (3.29)", where="m_ij = (-1)^{j-i} C(n,j) C(j,i)", kind=Kind.IDENTITY,
          statement=eq(M8[0], M8[5]), symbols=SYM_M,
          strategy=SumIdentity(M8[0], M8[5], (t,), params=(n, i), general=False,
                             param_domain=LinearDomain((n, i), [n, i, n - i]), grid=grid_ni()),
          numeric=lambda S: (_m_num(0)(S), _m_num(5)(S)), expect=Verdict.PROVED_GENERAL,
          uses=("jaklic2013:thm8/line5",), note=INDUCTION),
]


CLAIMS: list[Claim] = [*MATRIX]
