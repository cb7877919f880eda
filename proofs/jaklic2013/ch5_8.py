"""jaklic2013 §5.8: degree elevation."""

from __future__ import annotations

import random
from fractions import Fraction
from typing import Any

import mpmath
import sympy as sp

from casteljau.model.claim import Claim, IndexRange, Kind, Natural, Verdict
from casteljau.model.outcome import NumericOutcome
from casteljau.numeric import triangular as tr
from casteljau.strategies.core import SumIdentity, TermIdentity
from casteljau.strategies.numcheck import tolerance
from casteljau.strategies.per_degree import NumericOnly, PerDegree
from casteljau.strategies.rational import Argued, Deduction
from casteljau.strategies.triangular import (
    keys,
    sB,
    sbez,
    snet,
)
from casteljau.symbolic.linear import LinearDomain

from .ch5_common import HOM, NAT, PATCH, S58, U1, U3, check_all, eq, nbary, nnet, sum_tri, sym, tri_bern
from .common import KEY, b, claim, i, j, n, u, v, w

# == 5.8 degree elevation ===================================================================

ELEV = sum_tri(
    (i * b[i - 1, j, n + 1 - i - j] + j * b[i, j - 1, n + 1 - i - j] + (n + 1 - i - j) * b[i, j, n - i - j])
    / (n + 1)
    * tri_bern(n + 1, i, j),
    n + 1,
)
EQ524 = SumIdentity(PATCH, ELEV, HOM, relations=(u + v + w - 1,), nonzero=HOM)
TH19_STEP = SumIdentity((u + v + w) * PATCH, ELEV, HOM, nonzero=HOM)


def _elev_net(net: dict) -> dict:
    deg = sum(next(iter(net)))
    out = {}
    for a, c, k_ in keys(deg + 1):
        acc = sp.S.Zero
        for coef, key in ((a, (a - 1, c, k_)), (c, (a, c - 1, k_)), (k_, (a, c, k_ - 1))):
            if coef:
                acc += sp.Rational(coef, deg + 1) * net[key]
        out[(a, c, k_)] = acc
    return out


def _b_thm19(deg: int) -> list:
    net = snet(deg)
    up = _elev_net(net)
    out = [(sbez(net, U1), sbez(up, U1))]
    # uniqueness: the B^{n+1}_i restricted to u + v + w = 1 are linearly independent
    polys = [sp.Poly(sp.expand(sB(key, U1)), u, v) for key in keys(deg + 1)]
    mons = sorted({m for p in polys for m in p.as_dict()})
    M = sp.Matrix([[p.as_dict().get(m, 0) for m in mons] for p in polys])
    out.append((sp.Integer(M.rank()), sp.Integer(len(polys))))
    return out


def _n_elev(rng: random.Random) -> list:
    deg = rng.randint(0, 6)
    net = nnet(rng, deg)
    uu = nbary(rng)
    return [(tr.tri_bezier(net, uu), tr.tri_bezier(tr.elevate3(net), uu))]


def _elev_conv(digits: int, seed: int) -> NumericOutcome:
    rng = random.Random(seed)
    errs = []
    with mpmath.workdps(digits):
        net = nnet(rng, 3)
        for m in (1, 2, 4, 8, 16):
            up = tr.elevate3(net, m)
            nn = 3 + m
            errs.append(
                max(
                    max(
                        abs(x - y)
                        for x, y in zip(
                            p, tr.tri_bezier(net, tuple(Fraction(c, nn) for c in key)), strict=True
                        )
                    )
                    for key, p in up.items()
                )
            )
    ok = all(errs[q + 1] < errs[q] for q in range(len(errs) - 1)) and errs[-1] < errs[0] / 4
    return NumericOutcome(
        ok=ok,
        digits=digits,
        max_error=errs[-1],
        points=len(errs),
        tolerance=tolerance(digits),
        method="mpmath, repeated elevation (5.25)",
        worst={"errors": [mpmath.nstr(x, 5) for x in errs]},
    )


def _n_convex19(S: Any) -> tuple:
    nn, a, c = S.n, S.i, S.j
    return (
        mpmath.mpf(a) / (nn + 1) + mpmath.mpf(c) / (nn + 1) + mpmath.mpf(nn + 1 - a - c) / (nn + 1),
        mpmath.mpf(1),
    )


CLAIMS: list[Claim] = [
    claim(label="eq5.24",
          title="(5.24) holds for the points (5.25): sum_{|i|=n} b_i B_i^n = sum_{|i|=n+1} b_i^(1) "
                "B_i^{n+1} on u + v + w = 1", section=S58, printed="(5.24)", where="degree elevation",
          statement=eq(PATCH, ELEV), symbols=dict(NAT),
          strategy=Argued(EQ524, PerDegree(lambda deg: _b_thm19(deg)[:1], "w = 1 - u - v",
                                           check_all(_n_elev))),
          expect=Verdict.PROVED_GENERAL, uses=(f"{KEY}:thm19/step",)),
    claim(label="thm19/step",
          title="Proof of Izrek 19: (u + v + w) sum b_i B_i^n = sum b_i^(1) B_i^{n+1} "
                "(multiply by u + v + w = 1 and compare coefficients)", section=S58,
          printed="proof of Izrek 19", where="Dokaz", statement=eq((u + v + w) * PATCH, ELEV),
          symbols=dict(NAT),
          strategy=Argued(
                       TH19_STEP,
                       PerDegree(
                           lambda deg: [(sp.expand((u + v + w) * sbez(snet(deg), U3)),
                                         sbez(_elev_net(snet(deg)), U3))],
                           "homogeneous",
                           check_all(_n_elev),
                       ),
                   ), expect=Verdict.PROVED_GENERAL),
    claim(label="thm19",
          title="Izrek 19 (5.25): the elevated points are b_i^(1) = (i b_{i-e1} + j b_{i-e2} + k "
                "b_{i-e3})/(n+1)",
          section=S58, printed="Izrek 19, (5.25)", where="degree elevation",
          statement=eq(
                        sym(r"\mathbf{b}^{(1)}_{\mathbf{i}}"),
                        sym(
                            r"\frac{1}{n+1}[i\mathbf{b}_{\mathbf{i}-\mathbf{e}_1}+j\mathbf{b}_"
                            r"{\mathbf{i}-\mathbf{e}_2}+k\mathbf{b}_{\mathbf{i}-\mathbf{e}_3}]"
                        ),
                    ), symbols=dict(NAT),
          strategy=Argued(
                       Deduction(
                           (f"{KEY}:eq5.24", f"{KEY}:thm19/step"),
                           "(5.25) satisfies (5.24) (eq5.24, thm19/step); the points are unique: on u + v "
                           "+ w = 1 "
                           "a degree n+1 form is determined by its values (homogeneity), and the B_i^{n+1} "
                           "are "
                           "distinct monomials times nonzero constants, hence linearly independent (checked "
                           "exactly per degree as a rank).",
                       ),
                       PerDegree(
                           _b_thm19, "(5.25) satisfies (5.24); rank of the B^{n+1} = their number",
                                 check_all(_n_elev)
                       ),
                   ), expect=Verdict.PROVED_GENERAL, uses=(f"{KEY}:eq5.24", f"{KEY}:thm19/step")),
    claim(label="thm19/convex",
          title="Elevation is piecewise linear interpolation: the weights i/(n+1), j/(n+1), "
                "k/(n+1) are >= 0 and sum to 1 (the new net lies in the convex hull)", section=S58,
          printed="after Izrek 19", where="konveksni ovojnici", kind=Kind.IDENTITY,
          statement=eq(i / (n + 1) + j / (n + 1) + (n + 1 - i - j) / (n + 1), 1),
          symbols={n: Natural(0), i: IndexRange(0, n + 1), j: IndexRange(0, n + 1 - i)},
          strategy=TermIdentity(
                       i / (n + 1) + j / (n + 1) + (n + 1 - i - j) / (n + 1),
                       sp.S.One,
                       LinearDomain((n, i, j), [n, i, j, n + 1 - i - j]),
                   ), numeric=_n_convex19, expect=Verdict.PROVED_GENERAL,
          note="Nonnegativity is that of the indices i, j, k >= 0 over n + 1 > 0."),
    claim(label="thm19/convergence",
          title="Repeated degree elevation gives control nets converging to the surface", section=S58,
          printed="after Izrek 19", where="S ponavljanjem postopka višanja stopnje ... konvergira",
          kind=Kind.LIMIT,
          statement=sym(r"\max_{\mathbf{i}}|\mathbf{b}^{(m)}_{\mathbf{i}}-\mathbf{b}(\mathbf{i}/(n+m))|\to0"),
          symbols={}, strategy=NumericOnly("a limit statement; measured for m = 1..16", _elev_conv),
          expect=Verdict.NUMERIC_ONLY,
          note="Numeric experiment (cubic net): the distance between the m-times elevated net and the "
               "patch at the points i/(n+m) decreases monotonically (about like 1/m)."),
]
