"""jaklic2013 §4.1.5: degree elevation."""

from __future__ import annotations

from fractions import Fraction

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
from casteljau.numeric import tensor as nt
from casteljau.strategies.core import SumIdentity
from casteljau.strategies.rational import AllOf, Argued, Deduction
from casteljau.symbolic.functions import bern
from casteljau.symbolic.linear import LinearDomain

from .ch4_1_3 import IPTS
from .ch4_common import S_MN, _id, _lin, _rnet, _sum2, _sum_pairs, _vec
from .common import b, claim, i, j, m, n, u, v

# =============================================================================================
# 4.1.5 Degree elevation
# =============================================================================================
SEC5 = "4.1.5"
E10 = (1 - i / (m + 1)) * b[i, j] + i / (m + 1) * b[i - 1, j]  # (4.11)
E01 = (1 - j / (n + 1)) * b[i, j] + j / (n + 1) * b[i, j - 1]
E11 = (sp.Matrix([[i / (m + 1), 1 - i / (m + 1)]]) * sp.Matrix(
    [[b[i - 1, j - 1], b[i - 1, j]], [b[i, j - 1], b[i, j]]]) * sp.Matrix(
    [j / (n + 1), 1 - j / (n + 1)]))[0]  # (4.12)
ROW_EL_L = sp.Sum(b[i, j] * bern(i, m, u), (i, 0, m))
ROW_EL_R = sp.Sum(E10 * bern(i, m + 1, u), (i, 0, m + 1))
S_E10 = sp.Sum(sp.Sum(E10 * bern(i, m + 1, u), (i, 0, m + 1)) * bern(j, n, v), (j, 0, n))
S_E01 = sp.Sum(E01 * bern(i, m, u) * bern(j, n + 1, v), (i, 0, m), (j, 0, n + 1))
S_E11 = sp.Sum(E11 * bern(i, m + 1, u) * bern(j, n + 1, v), (i, 0, m + 1), (j, 0, n + 1))
S_E11X = sp.Sum(sp.expand(E11) * bern(i, m + 1, u) * bern(j, n + 1, v), (i, 0, m + 1),
                (j, 0, n + 1))  # the matrix product of (4.12) multiplied out
# stepwise: v-elevation of the u-elevated net, and u-elevation of the v-elevated net
UV_STEP = (1 - j / (n + 1)) * E10 + j / (n + 1) * E10.subs(j, j - 1)
VU_STEP = (1 - i / (m + 1)) * E01 + i / (m + 1) * E01.subs(i, i - 1)


def _num_elev(S, which: str):
    net = _rnet(S, S.m, S.n)
    if which == "u":
        return _sum2(net, S.u, S.v), _sum2(nt.tensor_elevate_u(net), S.u, S.v)
    if which == "v":
        return _sum2(net, S.u, S.v), _sum2(nt.tensor_elevate_v(net), S.u, S.v)
    return _sum2(net, S.u, S.v), _sum2(nt.tensor_elevate_onestep(net), S.u, S.v)


def _num_e11_formula(S):
    """(4.12) written out here with the weights of the printed matrix product."""
    net = _rnet(S, S.m, S.n)

    def at(p, q):
        return _vec(net[p][q]) if 0 <= p <= S.m and 0 <= q <= S.n else (mpmath.mpf(0),) * 3

    ii, jj = S.i, S.j
    al, be = Fraction(ii, S.m + 1), Fraction(jj, S.n + 1)
    lhs = _lin((al * be, at(ii - 1, jj - 1)), (al * (1 - be), at(ii - 1, jj)),
               ((1 - al) * be, at(ii, jj - 1)), ((1 - al) * (1 - be), at(ii, jj)))
    return lhs, nt.tensor_elevate_v(nt.tensor_elevate_u(net))[ii][jj]


def _row_elev_num(S):
    net = _rnet(S, S.m, S.n)
    col = [row[S.j] for row in net]
    return nm.bezier(col, S.u), nm.bezier([row[S.j] for row in nt.tensor_elevate_u(net)], S.u)


D_ELEV = LinearDomain((m, n, i, j), [m, n, i, m + 1 - i, j, n + 1 - j])

CLAIMS: list[Claim] = [
    claim(label="eq4.10",
          title="(4.10)/(3.31): each bracket is a curve elevation, sum_{i=0}^{m+1} "
                "b^{(1,0)}_{ij} B_i^{m+1}(u) = sum_{i=0}^m b_ij B_i^m(u) for every j", section=SEC5,
          printed="(4.10)", where="Cleni v oklepaju predstavljajo natanko n+1 primerov visanja stopnje",
          statement=sp.Eq(ROW_EL_L, ROW_EL_R),
          symbols={b: Points(3), m: Natural(0), n: Natural(0), j: IndexRange(0, n),
                   u: Interval(0, 1)},
          strategy=Argued(SumIdentity(ROW_EL_L, ROW_EL_R, (u,), params=(m, j)),
                             _sum_pairs(ROW_EL_L, ROW_EL_R, (u,), extra={j: 0})), numeric=_row_elev_num,
          expect=Verdict.PROVED_GENERAL, uses=(_id("eq3.31"),)),
    claim(label="eq4.11",
          title="(4.11) u-elevation: b^{m,n} = sum_j [sum_i b^{(1,0)}_ij B_i^{m+1}(u)] B_j^n(v) "
                "with b^{(1,0)}_ij = (1 - i/(m+1)) b_ij + i/(m+1) b_{i-1,j}", section=SEC5, printed="(4.11)",
          where="Enacbe resimo z uporabo (3.31)", statement=sp.Eq(S_MN, S_E10), symbols=IPTS,
          strategy=Argued(SumIdentity(S_MN, S_E10, (u, v), params=(m, n)),
                             _sum_pairs(S_MN, S_E10, (u, v))), numeric=lambda S: _num_elev(S, "u"),
          expect=Verdict.PROVED_GENERAL, uses=(_id("eq4.10"),),
          note="The two blocks b_{i,j} and b_{i-1,j} of the right side have one subscript range "
               "and are merged by the block algebra."),
    claim(label="eq4.11/v",
          title="elevation in v 'runs analogously': b^{(0,1)}_ij = (1 - j/(n+1)) b_ij + "
                "j/(n+1) b_{i,j-1}", section=SEC5, printed="4.1.5",
          where="Visanje stopnje v v-smeri tece povsem analogno", statement=sp.Eq(S_MN, S_E01), symbols=IPTS,
          strategy=Argued(SumIdentity(S_MN, S_E01, (u, v), params=(m, n)),
                             _sum_pairs(S_MN, S_E01, (u, v))), numeric=lambda S: _num_elev(S, "v"),
          expect=Verdict.PROVED_GENERAL),
    claim(label="eq4.12/stepwise",
          title="(4.12) is u-elevation followed by v-elevation, and v- followed by "
                "u-elevation (either order)", section=SEC5, printed="(4.12)",
          where="postopoma, recimo najprej v u, nato ... ali "
                "pa obratno", statement=sp.And(sp.Eq(E11, UV_STEP), sp.Eq(E11, VU_STEP)),
          symbols={b: Points(3), m: Natural(0), n: Natural(0),
                   i: IndexRange(0, m + 1), j: IndexRange(0, n + 1)},
          strategy=AllOf((SumIdentity(E11, UV_STEP, (), params=(m, n, i, j), param_domain=D_ELEV),
                          SumIdentity(E11, VU_STEP, (), params=(m, n, i, j), param_domain=D_ELEV))),
          numeric=_num_e11_formula, expect=Verdict.PROVED_GENERAL, uses=(_id("eq4.11"), _id("eq4.11/v"))),
    claim(label="eq4.12",
          title="(4.12) one-step elevation: b^{m,n} = sum sum b^{(1,1)}_ij B_i^{m+1}(u) "
                "B_j^{n+1}(v)", section=SEC5, printed="(4.12)",
          where="Novo kontrolno mrezo lahko najdemo tudi v enem koraku", statement=sp.Eq(S_MN, S_E11),
          symbols=IPTS,
          strategy=Argued(Deduction((_id("eq4.11"), _id("eq4.11/v"), _id("eq4.12/stepwise")),
                                    "b^{(1,1)} is the v-elevation of the u-elevated net (eq4.12/stepwise); "
                                    "u-elevation keeps the surface (eq4.11), and v-elevation keeps it for "
                                    "every net, in particular for b^{(1,0)} of degree (m+1, n) (eq4.11/v)"),
                          _sum_pairs(S_MN, S_E11, (u, v), cap=6)), numeric=lambda S: _num_elev(S, "uv"),
          expect=Verdict.PROVED_GENERAL, uses=(_id("eq4.11"), _id("eq4.11/v"), _id("eq4.12/stepwise")),
          note="Exact check m, n <= 6."),
    claim(label="eq4.12/direct", title="(4.12) directly: the four blocks of the one-step net merged",
          section=SEC5, printed="(4.12)",
          where="Novo kontrolno mrezo dobimo iz stare z odsekoma bilinearno interpolacijo",
          statement=sp.Eq(S_MN, S_E11), symbols=IPTS,
          strategy=Argued(SumIdentity(S_MN, S_E11X, (u, v), params=(m, n)),
                             _sum_pairs(S_MN, S_E11, (u, v), cap=6)), numeric=lambda S: _num_elev(S, "uv"),
          expect=Verdict.PROVED_GENERAL,
          note="A direct proof by block merging (b_{i-1,j-1}, b_{i-1,j}, b_{i,j-1}, b_{i,j} "
               "merged cell by cell); eq4.12 is proved independently by deduction."),
]
