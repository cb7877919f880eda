"""jaklic2013 §5.9: non-parametric patches."""

from __future__ import annotations

import random
from fractions import Fraction

import mpmath
import sympy as sp

from casteljau.model.claim import Claim, Natural, Verdict
from casteljau.numeric import triangular as tr
from casteljau.strategies.core import SumIdentity
from casteljau.strategies.per_degree import PerDegree
from casteljau.strategies.rational import AllOf, Argued, Deduction
from casteljau.strategies.triangular import (
    keys,
    sB,
    sbez,
    snet,
)

from .ch5_5 import k1
from .ch5_common import (
    HOM,
    NAT,
    NPOS,
    S59,
    U1,
    U3,
    check_all,
    eq,
    fr,
    mp,
    nbary,
    nnet,
    sum_tri,
    sym,
    tri_bern,
)
from .common import KEY, b, claim, i, j, n, u, v, w

# == 5.9 non-parametric patches =============================================================


def _b_lin(deg: int) -> list:
    if deg == 0:
        return []
    return [
        (sp.expand(sp.Add(*[sp.Rational(key[q], deg) * sB(key, U1) for key in keys(deg)])), sp.expand(U1[q]))
        for q in range(3)
    ]


def _n_lin(rng: random.Random) -> list:
    deg = rng.randint(1, 8)
    uu = nbary(rng)
    return [
        (
            mpmath.fsum(
                mpmath.mpf(key[q]) / deg * tr.tri_bernstein3(key, uu) for key in tr.multi_indices(deg)
            ),
            mp(uu[q]),
        )
        for q in range(3)
    ]


def _b_linstep(deg: int) -> list:
    net = snet(deg)
    out = []
    for q in range(3):
        up = {key: tuple(a + (m == q) for m, a in enumerate(key)) for key in keys(deg - 1)}
        out.append((
            sp.expand(sp.Add(*[sp.Rational(key[q], deg) * net[key] * sB(key, U3) for key in keys(deg)])),
            sp.expand(U3[q] * sp.Add(*[net[up[key]] * sB(key, U3) for key in keys(deg - 1)])),
        ))
    return out


def _n_linstep(rng: random.Random) -> list:
    deg = rng.randint(1, 7)
    net = nnet(rng, deg, 1)
    uu = nbary(rng, total=rng.randint(-3, 3))  # homogeneous: u + v + w arbitrary
    out = []
    for q in range(3):
        lhs = mpmath.fsum(mpmath.mpf(key[q]) / deg * mp(net[key][0]) * tr.tri_bernstein3(key, uu)
                          for key in tr.multi_indices(deg))
        rhs = mp(uu[q]) * mpmath.fsum(
            mp(net[tuple(a + (m == q) for m, a in enumerate(key))][0]) * tr.tri_bernstein3(key, uu)
            for key in tr.multi_indices(deg - 1))
        out.append((lhs, rhs))
    return out


#: sum_{|i|=n} (i_q/n) b_i B_i^n = u_q sum_{|i|=n-1} b_{i+e_q} B_i^{n-1} (independent u, v, w, any net)
LIN_STEP = AllOf(tuple(
    SumIdentity(sum_tri(c / n * b[i, j, n - i - j] * tri_bern(n, i, j), n),
                X * sum_tri(p * tri_bern(n - 1, i, j), n - 1), HOM,
                nonzero=HOM, param_domain=NPOS)
    for c, X, p in ((i, u, b[i + 1, j, k1]), (j, v, b[i, j + 1, k1]), (n - i - j, w, b[i, j, k1 + 1]))
))


def _b_526(deg: int) -> list:
    if deg == 0:
        return []
    net = snet(deg)
    return _b_lin(deg) + [(sbez(net, U1), sp.expand(sp.Add(*[net[key] * sB(key, U1) for key in keys(deg)])))]


def _n_526(rng: random.Random) -> list:
    deg = rng.randint(1, 7)
    zs = {key: (fr(rng),) for key in tr.multi_indices(deg)}
    lifted = {
        key: (Fraction(key[0], deg), Fraction(key[1], deg), Fraction(key[2], deg), zs[key][0]) for key in zs
    }
    uu = nbary(rng)
    surf = tr.tri_bezier(lifted, uu)
    return [(surf, (mp(uu[0]), mp(uu[1]), mp(uu[2]), tr.tri_bezier(zs, uu)[0]))]


CLAIMS: list[Claim] = [
    claim(label="tri/linear-precision/step",
          title="Linear precision, the step: sum_{|i|=n} (i/n) b_i B_i^n(u) = u sum_{|i|=n-1} b_{i+e1} "
                "B_i^{n-1}(u) (likewise j/n with v, e2 and k/n with w, e3), n >= 1, any net", section=S59,
          printed="§5.9", where="ohranjanja premic (index shift)",
          statement=eq(sum_tri(i / n * b[i, j, n - i - j] * tri_bern(n, i, j), n),
                       u * sum_tri(b[i + 1, j, k1] * tri_bern(n - 1, i, j), n - 1)), symbols={n: Natural(1)},
          strategy=Argued(LIN_STEP, PerDegree(_b_linstep, "the three coordinates, independent u, v, w",
                                              check_all(_n_linstep), lo=1)), expect=Verdict.PROVED_GENERAL,
          note="Not printed: the index shift behind linear precision, for independent u, v, w and "
               "independent points (i/n binom(n, i) = binom(n-1, i-1); the terms i = 0 vanish)."),
    claim(label="tri/linear-precision",
          title="Linear precision: u = sum_{|i|=n} (i/n) B_i^n(u) (and likewise v, w) on u + v + w = 1",
          section=S59, printed="§5.9", where="ohranjanja premic",
          statement=eq(u, sym(r"\sum_{|\mathbf{i}|=n}\frac{i}{n}B^n_{\mathbf{i}}(\mathbf{u})")),
          symbols=dict(NAT),
          strategy=Argued(
                       Deduction(
                           (f"{KEY}:tri/linear-precision/step", f"{KEY}:eq5.24"),
                           "tri/linear-precision/step with every b_i = 1 (an identity for independent points "
                           "holds for any values) gives sum (i/n) B_i^n = u sum_{|i|=n-1} B_i^{n-1}. (5.24) "
                           "with every b_i = 1, whose elevated points (5.25) are (i + j + k)/(m + 1) = 1, "
                           "gives "
                           "sum_{|i|=m} B_i^m = sum_{|i|=m+1} B_i^{m+1} on u + v + w = 1, so by induction "
                           "on m "
                           "sum_{|i|=n-1} B_i^{n-1} = B_0^0 = 1. Likewise for v, w.",
                       ),
                       PerDegree(_b_lin, "w = 1 - u - v, the three coordinates", check_all(_n_lin), lo=1,
                                 hi=8),
                   ), expect=Verdict.PROVED_GENERAL,
          uses=(f"{KEY}:tri/linear-precision/step", f"{KEY}:eq5.24"),
          note="General for n >= 1: the index shift (step) and the partition of unity on u + v + w = 1, "
               "which is (5.24) for the constant net (induction on the degree); exact check n = 1..8."),
    claim(label="eq5.26",
          title="(5.26): the function z = sum b_i B_i^n is the surface [u, v, w, z] = sum [i/n, j/n, k/n, "
                "b_i] B_i^n",
          section=S59, printed="(5.26)", where="non-parametric patch",
          statement=eq(
                        sym(r"[u,v,w,z]^T"),
                        sym(r"\sum_{|\mathbf{i}|=n}[i/n,j/n,k/n,b_{\mathbf{i}}]^TB^n_{\mathbf{i}}(\mathbf{u})"),
                    ), symbols=dict(NAT),
          strategy=Argued(
                       Deduction(
                           (f"{KEY}:tri/linear-precision",),
                           "The first three coordinates are linear precision (u, v and w on u + v + w = 1); "
                           "the fourth is the definition of z.",
                       ),
                       PerDegree(_b_526, "the four coordinates", check_all(_n_526), lo=1, hi=8),
                   ), expect=Verdict.PROVED_GENERAL, uses=(f"{KEY}:tri/linear-precision",)),
]
