"""kms2007 §3°: the form B2, Proposition 2 (5) and the relations (6).

Claims, in the order of the text:

* ``def-B2``; ``prop2`` Proposition 2: {B1(u, v) : Q} = {B2(s, t) : Q};
* ``prop2/step1`` u > 0 gives s < 1 (indeed 1 - s >= u); ``step2`` 1 - s = u + (1-u)(1-v),
  so t = u/(1-s) = u/(u + (1-u)(1-v)); ``step3`` that (s, t) lies in Q;
  ``step4`` u = 0: s = v, t = 0 satisfies (6); ``step5`` the symmetric direction maps Q into Q
  and ``step5b`` satisfies (6);
* ``step6``..``step8`` (1-u)(1-v) = 1-u-s = 1-s-(1-s)t = (1-s)(1-t) under (6);
  ``binom-swap`` C_n^i C_{n-i}^j = C_n^j C_{n-j}^i;
* ``step9`` (4) under (6); ``step10`` the Bernstein form; ``step11`` swapping the order of
  summation; ``step12`` renaming i <-> j gives B2(s, t).
"""

from __future__ import annotations

import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import Claim, Derived, IndexRange, Kind, Natural, Verdict, awaiting_kernel
from casteljau.strategies.core import (
    Box,
    Definition,
    MapsInto,
    Nonnegative,
    Piece,
    PolyIdentity,
    TermIdentity,
)
from casteljau.symbolic.linear import LinearDomain

from . import maps as km
from . import patches as kp
from .common import (
    B2,
    EQ4,
    NET,
    PARAM6,
    REL6,
    SQ_ST,
    SQ_UV,
    C,
    P,
    bern,
    claim,
    exact_on,
    i,
    j,
    n,
    on6,
    relation_sides,
    s,
    square_equality,
    sum_claim,
    t,
    tri_net,
    u,
    v,
    vsum,
)

__all__ = ["CLAIMS"]

SEC = "3°"
UV, ST = Box((u, v)), Box((s, t))
REL = {(s, t): Derived("(s, t) from (u, v) by (6)")}
T6 = u / (u + (1 - u) * (1 - v))
ALPHA6 = (Piece(((1 - u) * v, T6), nonzero=u, text="u > 0: s = (1-u)v, t = u/(1-s)"),
          Piece((v, sp.Integer(0)), zero={u: sp.Integer(0)}, text="u = 0: s = v, t = 0"))
V6 = s / (s + (1 - s) * (1 - t))
BETA6 = (Piece(((1 - s) * t, V6), nonzero=s, text="s > 0: u = (1-s)t, v = s/(1-u)"),
         Piece((t, sp.Integer(0)), zero={s: sp.Integer(0)}, text="s = 0: u = t, v = 0"))

PROP2 = square_equality(B2, kp.B2, ALPHA6, BETA6, km.map6, km.map6_inverse,
                        "B1(Q) in B2(Q) by (6), u = 0 apart",
                        "B2(Q) in B1(Q) by the symmetric direction of (6), s = 0 apart")
_on6_sides = relation_sides(on6)


EXACT6 = exact_on(km.map6)
SYM_ST = {**NET, **SQ_ST}
SYM_UV6 = {**NET, **SQ_UV, **REL}


def _step9(S):
    ss, tt = (nm.to_mpf(z) for z in on6(S))
    return (vsum(S, lambda a, b: nm.binom(S.n, a) * nm.binom(S.n - a, b) * S.u**a * ((1 - S.u) * S.v) ** b
                 * ((1 - S.u) * (1 - S.v)) ** (S.n - a - b)),
            vsum(S, lambda a, b: nm.binom(S.n, b) * nm.binom(S.n - b, a) * ((1 - ss) * tt) ** a * ss**b
                 * ((1 - ss) * (1 - tt)) ** (S.n - b - a)))


CLAIMS: list[Claim] = [
    claim(label="def-B2", title="B2(s, t) = sum sum P_ji b_i^n(s) b_j^{n-i}(t) (weights sum to 1)",
          section=SEC, printed="def. B2", where="another form of the Bernstein polynomial",
          kind=Kind.DEFINITION, statement=B2, latex=r"B_2(s,t) = " + sp.latex(B2), symbols=SYM_ST,
          strategy=Definition(B2, (s, t), P, net=tri_net,
                   reference=lambda S: kp.B2(S.P_exact, S.exact["s"], S.exact["t"])),
          numeric=lambda S: (vsum(S, lambda a, b: nm.bernstein(a, S.n, S.s) * nm.bernstein(b, S.n - a, S.t),
                                  lambda a, b: (b, a)), kp.B2(S.P_exact, S.exact["s"], S.exact["t"])),
          expect=Verdict.PROVED_FIXED,
          note="A definition: weights sum to 1 exactly for n <= max_n; agrees with the evaluator."),
    claim(label="prop2", title="Proposition 2: B1(Q) = B2(Q)", section=SEC, printed="Proposition 2, (5)",
          where="the set equality (5)", kind=Kind.SET_EQUALITY,
          statement=sp.Eq(sp.Symbol(r"\{B_1(u,v) \mid (u,v)\in Q\}"),
                          sp.Symbol(r"\{B_2(s,t) \mid (s,t)\in Q\}")),
          latex=r"\{B_1(u, v) \mid (u, v) \in Q\} = \{B_2(s, t) \mid (s, t) \in Q\}", symbols=NET,
          strategy=PROP2, expect=Verdict.PROVED_GENERAL,
          uses=("kms2007:prop2/step3", "kms2007:prop2/step5", "kms2007:prop2/step12")),
    claim(label="prop2/step1", title="u > 0 gives s = (1-u)v < 1 (indeed 1 - s >= u)", section=SEC,
          printed="proof of Prop. 2", where="Если u > 0, то соответствующее s меньше единицы",
          kind=Kind.INEQUALITY, statement=sp.Ge(1 - (1 - u) * v, u), symbols=SQ_UV,
          strategy=Nonnegative((1 - (1 - u) * v - u,), UV),
          numeric=lambda S: (min(0, 1 - (1 - S.u) * S.v - S.u), 0), expect=Verdict.PROVED_GENERAL),
    claim(label="prop2/step2", title="t = u/(1-s) = u/(u + (1-u)(1-v)) under s = (1-u)v", section=SEC,
          printed="proof of Prop. 2", where="the display for t", kind=Kind.IDENTITY,
          statement=sp.Eq(u / (1 - s), T6, evaluate=False), symbols=SQ_UV,
          strategy=PolyIdentity(1 - s, u + (1 - u) * (1 - v), (u, v), subs={s: (1 - u) * v}),
          numeric=lambda S: (1 - (1 - S.u) * S.v, S.u + (1 - S.u) * (1 - S.v)),
          expect=Verdict.PROVED_GENERAL),
    claim(label="prop2/step3", title="(6) sends Q into Q (t <= 1 for u > 0; s = v, t = 0 for u = 0)",
          section=SEC, printed="proof of Prop. 2",
          where="... <= 1; если u = 0, то s = v, и можно взять t = 0", kind=Kind.INEQUALITY,
          statement=sp.Le(T6, 1),
          latex=r"(u,v)\in Q \Rightarrow (s,t)\in Q,\quad t = "
                + sp.latex(T6) + r" \le 1", symbols=SQ_UV, strategy=MapsInto(UV, ST, ALPHA6),
          numeric=lambda S: (int(nm.in_square(*on6(S))), 1), expect=Verdict.PROVED_GENERAL),
    claim(label="prop2/step4", title="u = 0: s = v, t = 0 satisfy (6)", section=SEC,
          printed="proof of Prop. 2", where="Если u = 0, то s = v, и можно взять t = 0", kind=Kind.IDENTITY,
          statement=sp.Tuple(*REL6).subs({u: 0, s: v, t: 0}),
          latex=r"u = 0,\ s = v,\ t = 0:\quad s = (1-u)v,\ (1-s)t = u", symbols=SQ_UV,
          strategy=PolyIdentity(REL6[0] ** 2 + REL6[1] ** 2, sp.Integer(0), (v,),
                                subs={u: sp.Integer(0), s: v, t: sp.Integer(0)}),
          numeric=lambda S: (km.map6(0, S.exact["v"]), (S.v, 0)), expect=Verdict.PROVED_GENERAL),
    claim(label="prop2/step5", title="symmetric direction: (s, t) in Q gives (u, v) in Q", section=SEC,
          printed="proof of Prop. 2", where="Симметричным образом по (s, t) определяется (u, v)",
          kind=Kind.INEQUALITY, statement=sp.Le(V6, 1),
          latex=r"(s,t)\in Q \Rightarrow (u,v) = \left((1-s)t,\ "
                + sp.latex(V6) + r"\right) \in Q \ (s>0),\quad (t, 0)\ (s=0)", symbols=SQ_ST,
          strategy=MapsInto(ST, UV, BETA6),
          numeric=lambda S: (int(nm.in_square(*km.map6_inverse(S.exact["s"], S.exact["t"]))), 1),
          expect=Verdict.PROVED_GENERAL),
    claim(label="prop2/step5b", title="the symmetric direction satisfies (6)", section=SEC,
          printed="proof of Prop. 2", where="Симметричным образом ...", kind=Kind.IDENTITY,
          statement=sp.Tuple(*REL6).subs({u: (1 - s) * t, v: V6}, simultaneous=True),
          latex=r"s = (1-u)v,\ (1-s)t = u \text{ at } u = (1-s)t,\ v = " + sp.latex(V6), symbols=SQ_ST,
          strategy=PolyIdentity(REL6[0] ** 2 + REL6[1] ** 2, sp.Integer(0), (s, t),
                                subs={u: (1 - s) * t, v: V6}, nonzero=(sp.denom(V6),)),
          numeric=lambda S: (km.map6(*km.map6_inverse(S.exact["s"], S.exact["t"]))[0], S.s),
          expect=Verdict.PROVED_GENERAL),
    claim(label="prop2/step6", title="under (6): (1-u)(1-v) = 1 - u - s", section=SEC,
          printed="proof of Prop. 2", where="Учитывая, что (1-u)(1-v) = 1-u-s", kind=Kind.IDENTITY,
          statement=sp.Eq((1 - u) * (1 - v), 1 - u - s, evaluate=False), symbols={**SQ_UV, **REL},
          strategy=PolyIdentity((1 - u) * (1 - v), 1 - u - s, (u, v, s, t), relations=REL6,
                                exact_points=EXACT6),
          numeric=_on6_sides(lambda a, b, c, d: (1 - a) * (1 - b), lambda a, b, c, d: 1 - a - c),
          expect=Verdict.PROVED_GENERAL),
    claim(label="prop2/step7", title="under (6): 1 - u - s = 1 - s - (1-s)t", section=SEC,
          printed="proof of Prop. 2", where="= 1 - s - (1-s)t", kind=Kind.IDENTITY,
          statement=sp.Eq(1 - u - s, 1 - s - (1 - s) * t, evaluate=False), symbols={**SQ_UV, **REL},
          strategy=PolyIdentity(1 - u - s, 1 - s - (1 - s) * t, (u, v, s, t), relations=REL6,
                                exact_points=EXACT6),
          numeric=_on6_sides(lambda a, b, c, d: 1 - a - c, lambda a, b, c, d: 1 - c - (1 - c) * d),
          expect=Verdict.PROVED_GENERAL),
    claim(label="prop2/step8", title="1 - s - (1-s)t = (1-s)(1-t)", section=SEC, printed="proof of Prop. 2",
          where="= (1-s)(1-t)", kind=Kind.IDENTITY,
          statement=sp.Eq(1 - s - (1 - s) * t, (1 - s) * (1 - t), evaluate=False), symbols=SQ_ST,
          strategy=PolyIdentity(1 - s - (1 - s) * t, (1 - s) * (1 - t), (s, t)),
          numeric=lambda S: (1 - S.s - (1 - S.s) * S.t, (1 - S.s) * (1 - S.t)),
          expect=Verdict.PROVED_GENERAL),
    claim(label="binom-swap", title="C_n^i C_{n-i}^j = C_n^j C_{n-j}^i", section=SEC,
          printed="proof of Prop. 2", where="и C_n^i C_{n-i}^j = C_n^j C_{n-j}^i", kind=Kind.IDENTITY,
          statement=sp.Eq(C(n, i) * C(n - i, j), C(n, j) * C(n - j, i)),
          symbols={n: Natural(0), i: IndexRange(0, n), j: IndexRange(0, n - i)},
          strategy=TermIdentity(C(n, i) * C(n - i, j), C(n, j) * C(n - j, i),
                                LinearDomain((n, i, j), [n, i, n - i, j, n - i - j])),
          numeric=lambda S: (nm.to_mpf(nm.binom(S.n, S.i) * nm.binom(S.n - S.i, S.j)),
                             nm.to_mpf(nm.binom(S.n, S.j) * nm.binom(S.n - S.j, S.i))),
          expect=Verdict.PROVED_GENERAL),
    sum_claim(label="prop2/step9",
              title="(4) under (6): sum P_ij C_n^j C_{n-j}^i ((1-s)t)^i s^j ((1-s)(1-t))^{n-j-i}",
              section=SEC, printed="proof of Prop. 2", where="получаем P = ... (first line)", lhs=EQ4,
              rhs=sp.Sum(sp.Sum(P[i, j] * C(n, j) * C(n - j, i) * ((1 - s) * t) ** i * s**j
                                * ((1 - s) * (1 - t)) ** (n - j - i), (j, 0, n - i)), (i, 0, n)),
              cont=(u, v, s, t), numeric=_step9, symbols=SYM_UV6,
              uses=("kms2007:prop2/step6", "kms2007:prop2/step8", "kms2007:binom-swap"), relations=REL6,
              exact_points=EXACT6, expect=Verdict.PROVED_GENERAL, **PARAM6),
    sum_claim(label="prop2/step10", title="= sum sum P_ij b_j^n(s) b_i^{n-j}(t)", section=SEC,
              printed="proof of Prop. 2", where="second line, first equality",
              lhs=sp.Sum(sp.Sum(P[i, j] * C(n, j) * C(n - j, i) * ((1 - s) * t) ** i * s**j
                                * ((1 - s) * (1 - t)) ** (n - j - i), (j, 0, n - i)), (i, 0, n)),
              rhs=sp.Sum(sp.Sum(P[i, j] * bern(j, n, s) * bern(i, n - j, t), (j, 0, n - i)), (i, 0, n)),
              cont=(s, t),
              numeric=lambda S: (vsum(S, lambda a, b: nm.binom(S.n, b) * nm.binom(S.n - b,
                                                                                  a) * ((1 - S.s) * S.t) ** a
                                      * S.s**b * ((1 - S.s) * (1 - S.t)) ** (S.n - b - a)),
                                 vsum(S, lambda a, b: nm.bernstein(b, S.n, S.s) * nm.bernstein(a, S.n - b,
                                                                                               S.t))),
              symbols=SYM_ST, expect=Verdict.PROVED_GENERAL),
    sum_claim(label="prop2/step11", title="swap the order of summation", section=SEC,
              printed="proof of Prop. 2", where="second line, second equality",
              lhs=sp.Sum(sp.Sum(P[i, j] * bern(j, n, s) * bern(i, n - j, t), (j, 0, n - i)), (i, 0, n)),
              rhs=sp.Sum(sp.Sum(P[i, j] * bern(j, n, s) * bern(i, n - j, t), (i, 0, n - j)), (j, 0, n)),
              cont=(s, t),
              numeric=lambda S: (vsum(S, lambda a, b: nm.bernstein(b, S.n, S.s) * nm.bernstein(a, S.n - b,
                                                                                               S.t)),
                                 vsum(S, lambda b, a: nm.bernstein(b, S.n, S.s) * nm.bernstein(a, S.n - b,
                                                                                               S.t),
                                      lambda b, a: (a, b))), symbols=SYM_ST, expect=Verdict.PROVED_GENERAL),
    sum_claim(label="prop2/step12", title="rename i <-> j: = sum sum P_ji b_i^n(s) b_j^{n-i}(t) = B2(s, t)",
              section=SEC, printed="proof of Prop. 2", where="third line",
              lhs=sp.Sum(sp.Sum(P[i, j] * bern(j, n, s) * bern(i, n - j, t), (i, 0, n - j)), (j, 0, n)),
              rhs=B2, cont=(s, t),
              numeric=lambda S: (vsum(S, lambda b, a: nm.bernstein(b, S.n, S.s) * nm.bernstein(a, S.n - b,
                                                                                               S.t),
                                      lambda b, a: (a, b)), kp.B2(S.P_exact, S.exact["s"], S.exact["t"])),
              symbols=SYM_ST, expect=Verdict.PROVED_GENERAL),
]


# claims whose argument the kernel cannot check yet: the verdict the kernel gives (an
# earlier prover's proof stays in the record as untrusted evidence)
CLAIMS = awaiting_kernel(CLAIMS, {
    "prop2/step9": (Verdict.NUMERIC_ONLY,
        "an identity of double sums for all n under the relations (6), which are solved for (s, "
        "t) with the denominator 1 - v + uv; the kernel's ideal certificate with index symbols "
        "takes no such rational cofactors yet."),
})
