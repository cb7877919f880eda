"""kms2007 §2°: the square form B1, Proposition 1 (2) and the substitution (3).

Claims, in the order of the text:

* ``def-B1`` the polynomial B1 with the Bernstein basis b_k^m;
* ``prop1`` Proposition 1: {B0(x, y) : (x, y) in Delta} = {B1(u, v) : (u, v) in Q};
* ``prop1/step1``..``step3`` the chain x + y = 1 - (1-u) + (1-u)v = 1 - (1-u)(1-v) <= 1;
* ``prop1/step4`` (3) sends Q into Delta; ``step5`` x = 1 forces y = 0 on Delta;
  ``step6`` (1, v) satisfies (3) for every v; ``step7``/``step8`` for x < 1 the pair
  u = x, v = y/(1-x) satisfies (3) and lies in Q;
* ``eq4/line1``, ``eq4/line2`` the two lines of (4); ``prop1/step9`` (1-u)(1-v) = 1-x-y;
  ``multinomial`` C_n^i C_{n-i}^j = n!/(i!j!(n-i-j)!); ``prop1/step10`` the substituted sum is B0;
* ``B1-edge``, ``B1-edge/unit``, ``B1-edge/B0``: B1(1, v) = P_{n0} b_0^0(v) = P_{n0} = B0(1, 0).
"""

from __future__ import annotations

import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import Claim, IndexRange, Interval, Kind, Natural, Verdict, awaiting_kernel
from casteljau.strategies.core import (
    Box,
    Definition,
    Inclusion,
    LinearFact,
    MapsInto,
    Nonnegative,
    Piece,
    PolyIdentity,
    SetEquality,
    Simplex,
    TermIdentity,
)
from casteljau.symbolic.linear import LinearDomain

from . import maps as km
from . import patches as kp
from .common import (
    B0,
    B1,
    EQ4,
    MAP3,
    NET,
    SQ_UV,
    TRI,
    C,
    P,
    bern,
    claim,
    dsum,
    i,
    inclusion_numeric,
    j,
    multinomial,
    n,
    set_numeric,
    square_sample,
    sum_claim,
    tri_net,
    triangle_sample,
    u,
    v,
    vsum,
    x,
    y,
)

__all__ = ["CLAIMS"]

w = sp.Symbol("w", real=True)  # the text's "any v" on the collapsed edge
SEC = "2°"
SQ, TR = Box((u, v)), Simplex(x, y)


def _b1(S):
    return (vsum(S, lambda a, b: nm.binom(S.n, a) * S.u**a * (1 - S.u) ** (S.n - a) * nm.binom(S.n - a, b)
                 * S.v**b * (1 - S.v) ** (S.n - a - b)), kp.B1(S.P_exact, S.exact["u"], S.exact["v"]))


# Proposition 1 as a set equality: both inclusions, as the text proves them.
PROP1 = SetEquality(
    forward=Inclusion(B1, SQ, B0, TR, (Piece((u, (1 - u) * v), text="(3)"),),
                      text="B1(Q) in B0(Delta) by (3): x = u, y = (1-u)v"),
    backward=Inclusion(B0, TR, B1, SQ, (
        Piece((x, y / (1 - x)), nonzero=1 - x, text="x < 1: u = x, v = y/(1-x)"),
        Piece((sp.Integer(1), w), zero={x: sp.Integer(1)}, forced={y: sp.Integer(0)}, free=(w,),
              text="x = 1: u = 1, any v"),
    ), text="B0(Delta) in B1(Q) by the inverse of (3), x = 1 treated apart"),
    numeric_check=set_numeric(
        inclusion_numeric(kp.B1, kp.B0, lambda r, a, b: km.map3(a, b), square_sample,
                          nm.in_triangle),
        inclusion_numeric(kp.B0, kp.B1,
                          lambda r, a, b: km.map3_inverse(a, b, nm.random_rational(r)),
                          triangle_sample, nm.in_square),
        lambda net, m: [kp.B0(net, *p) for p in nm.grid_triangle(m)],
        lambda net, m: [kp.B1(net, *p) for p in nm.grid_square(m)],
    ),
)

_edge_syms = {**NET, v: Interval(0, 1)}

CLAIMS: list[Claim] = [
    claim(label="def-B1", title="B1(u, v) with the Bernstein basis b_k^m (weights sum to 1)", section=SEC,
          printed="def. B1", where="B1(u,v) = sum sum P_ij b_i^n(u) b_j^{n-i}(v)", kind=Kind.DEFINITION,
          statement=B1, latex=r"B_1(u,v) = " + sp.latex(B1), symbols={**NET, **SQ_UV},
          strategy=Definition(B1, (u, v), P, net=tri_net,
                   reference=lambda S: kp.B1(S.P_exact, S.exact["u"], S.exact["v"])), numeric=_b1,
          expect=Verdict.PROVED_FIXED,
          note="A definition: checked that the weights sum to 1 exactly for each n <= max_n, and "
               "that the printed basis agrees with the evaluator."),
    claim(label="prop1", title="Proposition 1: B0(Delta) = B1(Q)", section=SEC, printed="Proposition 1, (2)",
          where="the set equality (2)", kind=Kind.SET_EQUALITY,
          statement=sp.Eq(sp.Symbol(r"\{B_0(x,y) \mid (x,y)\in\Delta\}"),
                          sp.Symbol(r"\{B_1(u,v) \mid (u,v)\in Q\}")),
          latex=r"\{B_0(x, y) \mid (x, y) \in \Delta\} = \{B_1(u, v) \mid (u, v) \in Q\}", symbols={**NET},
          strategy=PROP1, numeric=None, expect=Verdict.PROVED_GENERAL,
          uses=("kms2007:prop1/step4", "kms2007:prop1/step8", "kms2007:prop1/step10",
                "kms2007:B1-edge")),
    claim(label="prop1/step1", title="under (3): x + y = 1 - (1-u) + (1-u)v", section=SEC,
          printed="proof of Prop. 1", where="first equality after (3)", kind=Kind.IDENTITY,
          statement=sp.Eq(x + y, 1 - (1 - u) + (1 - u) * v, evaluate=False), symbols=SQ_UV,
          strategy=PolyIdentity(x + y, 1 - (1 - u) + (1 - u) * v, (u, v), subs=MAP3),
          numeric=lambda S: (sum(km.map3(S.u, S.v)), 1 - (1 - S.u) + (1 - S.u) * S.v),
          expect=Verdict.PROVED_GENERAL),
    claim(label="prop1/step2", title="1 - (1-u) + (1-u)v = 1 - (1-u)(1-v)", section=SEC,
          printed="proof of Prop. 1", where="second equality after (3)", kind=Kind.IDENTITY,
          statement=sp.Eq(1 - (1 - u) + (1 - u) * v, 1 - (1 - u) * (1 - v), evaluate=False), symbols=SQ_UV,
          strategy=PolyIdentity(1 - (1 - u) + (1 - u) * v, 1 - (1 - u) * (1 - v), (u, v)),
          numeric=lambda S: (1 - (1 - S.u) + (1 - S.u) * S.v, 1 - (1 - S.u) * (1 - S.v)),
          expect=Verdict.PROVED_GENERAL),
    claim(label="prop1/step3", title="1 - (1-u)(1-v) <= 1 on Q", section=SEC, printed="proof of Prop. 1",
          where="the inequality x + y <= 1", kind=Kind.INEQUALITY, statement=sp.Le(1 - (1 - u) * (1 - v), 1),
          symbols=SQ_UV, strategy=Nonnegative((sp.Integer(1) - (1 - (1 - u) * (1 - v)),), SQ),
          numeric=lambda S: (min(0, (1 - S.u) * (1 - S.v)), 0), expect=Verdict.PROVED_GENERAL),
    claim(label="prop1/step4", title="(3) sends Q into Delta", section=SEC, printed="proof of Prop. 1",
          where="(3) maps (u,v) in Q to (x,y) in Delta", kind=Kind.INEQUALITY,
          statement=sp.And(sp.Ge(u, 0), sp.Ge((1 - u) * v, 0), sp.Le(u + (1 - u) * v, 1)),
          latex=r"(u,v)\in Q \Rightarrow x = u \ge 0,\ y = (1-u)v \ge 0,\ x + y \le 1", symbols=SQ_UV,
          strategy=MapsInto(SQ, TR, (Piece((u, (1 - u) * v)),)),
          numeric=lambda S: (int(nm.in_triangle(*km.map3(S.exact["u"], S.exact["v"]))), 1),
          expect=Verdict.PROVED_GENERAL),
    claim(label="prop1/step5", title="on Delta, x = 1 forces y = 0", section=SEC, printed="proof of Prop. 1",
          where="при x = 1 имеем y = 0", kind=Kind.IDENTITY, statement=sp.Implies(sp.Eq(x, 1), sp.Eq(y, 0)),
          latex=r"(x,y)\in\Delta,\ x = 1 \Rightarrow y = 0", symbols={y: Interval(0, 0)},
          strategy=LinearFact((x, y), (x, y, 1 - x - y), (x - 1,), (y,)),
          numeric=lambda S: (nm.to_mpf(0) if nm.in_triangle(1, S.exact["y"]) else 1, 0),
          expect=Verdict.PROVED_GENERAL),
    claim(label="prop1/step6", title="u = 1 with any v in [0,1] satisfies (3) for (x,y) = (1,0)", section=SEC,
          printed="proof of Prop. 1", where="пара u = 1 и любым v", kind=Kind.IDENTITY,
          statement=sp.Eq(sp.Tuple(u, (1 - u) * v).subs(u, 1), sp.Tuple(1, 0)),
          latex=r"x = u = 1,\ y = (1-u)v = 0 \quad (v \in [0,1])", symbols=SQ_UV,
          strategy=PolyIdentity((1 - u) * v, sp.Integer(0), (v,), subs={u: sp.Integer(1)}),
          numeric=lambda S: (km.map3(1, S.v), (1, 0)), expect=Verdict.PROVED_GENERAL),
    claim(label="prop1/step7", title="x < 1: u = x, v = y/(1-x) satisfies (3)", section=SEC,
          printed="proof of Prop. 1", where="при x < 1 ... u = x, v = y/(1-x)", kind=Kind.IDENTITY,
          statement=sp.Eq((1 - u) * v, y).subs({u: x, v: y / (1 - x)}, simultaneous=True),
          latex=r"x < 1:\ (u, (1-u)v)\big|_{u=x,\ v=y/(1-x)} = (x, y)", symbols=TRI,
          strategy=PolyIdentity((1 - u) * v, y, (x, y), subs={u: x, v: y / (1 - x)}, nonzero=(1 - x,),
                                exact_points=lambda r: {x: sp.Rational(r.randint(0, 90), 97),
                                                        y: sp.Rational(r.randint(0, 5), 97)}),
          numeric=lambda S: ((km.map3(*km.map3_inverse(S.x, S.y)) if S.exact["x"] != 1
                              else (S.x, S.y)), (S.x, S.y)), expect=Verdict.PROVED_GENERAL),
    claim(label="prop1/step8", title="x < 1: v = y/(1-x) <= 1, so (u, v) lies in Q", section=SEC,
          printed="proof of Prop. 1", where="с v <= 1", kind=Kind.INEQUALITY, statement=sp.Le(y / (1 - x), 1),
          latex=r"(x,y)\in\Delta,\ x<1 \Rightarrow (x, y/(1-x)) \in Q", symbols=TRI,
          strategy=MapsInto(TR, SQ, (Piece((x, y / (1 - x)), nonzero=1 - x),)),
          numeric=lambda S: (int(nm.in_square(*km.map3_inverse(S.exact["x"], S.exact["y"]))), 1),
          expect=Verdict.PROVED_GENERAL),
    sum_claim(label="eq4/line1", title="(4), line 1: P = B1(u,v) written out", section=SEC, printed="(4)",
              where="first line of (4)", lhs=B1,
              rhs=dsum(P[i, j] * C(n, i) * u**i * (1 - u) ** (n - i) * C(n - i, j) * v**j
                       * (1 - v) ** (n - i - j)), cont=(u, v),
              numeric=lambda S: (kp.B1(S.P_exact, S.exact["u"], S.exact["v"]),
                                 vsum(S, lambda a, b: nm.binom(S.n, a) * S.u**a * (1 - S.u) ** (S.n - a)
                                      * nm.binom(S.n - a, b) * S.v**b * (1 - S.v) ** (S.n - a - b))),
              symbols={**NET, **SQ_UV}, expect=Verdict.PROVED_GENERAL),
    sum_claim(label="eq4/line2", title="(4), line 2: regrouped in u, (1-u)v, (1-u)(1-v)", section=SEC,
              printed="(4)", where="second line of (4)",
              lhs=dsum(P[i, j] * C(n, i) * u**i * (1 - u) ** (n - i) * C(n - i, j) * v**j
                       * (1 - v) ** (n - i - j)), rhs=EQ4, cont=(u, v),
              numeric=lambda S: (vsum(S, lambda a, b: nm.binom(S.n, a) * S.u**a * (1 - S.u) ** (S.n - a)
                                      * nm.binom(S.n - a, b) * S.v**b * (1 - S.v) ** (S.n - a - b)),
                                 vsum(S, lambda a, b: nm.binom(S.n, a) * nm.binom(S.n - a, b) * S.u**a
                                      * ((1 - S.u) * S.v) ** b * ((1 - S.u) * (1 - S.v)) ** (S.n - a - b))),
              symbols={**NET, **SQ_UV}, expect=Verdict.PROVED_GENERAL),
    claim(label="prop1/step9", title="under (3): (1-u)(1-v) = 1 - x - y", section=SEC,
          printed="proof of Prop. 1", where="Учитывая, что (1-u)(1-v) = 1-x-y", kind=Kind.IDENTITY,
          statement=sp.Eq((1 - u) * (1 - v), 1 - x - y, evaluate=False), symbols=SQ_UV,
          strategy=PolyIdentity(1 - x - y, (1 - u) * (1 - v), (u, v), subs=MAP3),
          numeric=lambda S: ((1 - S.u) * (1 - S.v), 1 - sum(km.map3(S.u, S.v))),
          expect=Verdict.PROVED_GENERAL),
    claim(label="multinomial", title="C_n^i C_{n-i}^j = n!/(i! j! (n-i-j)!)", section=SEC,
          printed="proof of Prop. 1", where="the binomial identity before the last display",
          kind=Kind.IDENTITY, statement=sp.Eq(C(n, i) * C(n - i, j), multinomial(i, j)),
          symbols={n: Natural(0), i: IndexRange(0, n), j: IndexRange(0, n - i)},
          strategy=TermIdentity(C(n, i) * C(n - i, j), multinomial(i, j),
                                LinearDomain((n, i, j), [n, i, n - i, j, n - i - j])),
          numeric=lambda S: (nm.to_mpf(nm.binom(S.n, S.i) * nm.binom(S.n - S.i, S.j)),
                             nm.to_mpf(nm.multinomial(S.n, S.i, S.j))), expect=Verdict.PROVED_GENERAL),
    sum_claim(label="prop1/step10", title="(4) under (3) is B0(x, y)", section=SEC,
              printed="proof of Prop. 1",
              where="получаем P = sum sum P_ij n!/(i!j!(n-i-j)!) x^i y^j (1-x-y)^{n-i-j}", lhs=B0, rhs=EQ4,
              cont=(u, v),
              numeric=lambda S: (kp.B0(S.P_exact, *km.map3(S.exact["u"], S.exact["v"])),
                                 vsum(S, lambda a, b: nm.binom(S.n, a) * nm.binom(S.n - a, b) * S.u**a
                                      * ((1 - S.u) * S.v) ** b * ((1 - S.u) * (1 - S.v)) ** (S.n - a - b))),
              symbols={**NET, **SQ_UV}, uses=("kms2007:prop1/step9", "kms2007:multinomial"), subs=MAP3,
              expect=Verdict.PROVED_GENERAL),
    sum_claim(label="B1-edge", title="B1(1, v) = P_{n0} b_0^0(v)", section=SEC,
              printed="remark after Prop. 1", where="B1(1, v) = P_{n0} b_0^0(v)", lhs=B1,
              rhs=P[n, 0] * bern(0, 0, v), cont=(v,),
              numeric=lambda S: (kp.B1(S.P_exact, 1, S.exact["v"]),
                                 tuple(c * nm.bernstein(0, 0, S.v) for c in S.P[(S.n, 0)])),
              symbols=_edge_syms, subs={u: sp.Integer(1)}, expect=Verdict.PROVED_GENERAL),
    sum_claim(label="B1-edge/unit", title="P_{n0} b_0^0(v) = P_{n0} for all v", section=SEC,
              printed="remark after Prop. 1", where="P_{n0} b_0^0(v) ≡ P_{n0}", lhs=P[n, 0] * bern(0, 0, v),
              rhs=P[n, 0], cont=(v,),
              numeric=lambda S: (tuple(c * nm.bernstein(0, 0, S.v) for c in S.P[(S.n, 0)]), S.P[(S.n, 0)]),
              symbols=_edge_syms, expect=Verdict.PROVED_GENERAL),
    sum_claim(label="B1-edge/B0", title="P_{n0} = B0(1, 0)", section=SEC, printed="remark after Prop. 1",
              where="P_{n0} = B0(1, 0)", lhs=B0, rhs=P[n, 0], cont=(),
              numeric=lambda S: (kp.B0(S.P_exact, 1, 0), S.P[(S.n, 0)]), symbols=NET,
              subs={x: sp.Integer(1), y: sp.Integer(0)}, expect=Verdict.PROVED_GENERAL),
]


# claims whose argument the kernel cannot check yet: the verdict the kernel gives (an
# earlier prover's proof stays in the record as untrusted evidence)
CLAIMS = awaiting_kernel(CLAIMS, {
    "prop1/step5": (Verdict.NUMERIC_ONLY,
        "a linear implication between inequalities ((x, y) in the triangle, x = 1 => y = 0), "
        "proved by Farkas certificates outside the kernel; the kernel has no certificate for "
        "real linear implications yet."),
})
