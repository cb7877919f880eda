"""kms2007 §4°: the form B3, Proposition 3 (7) and the relations (8).

Claims, in the order of the text:

* ``def-B3``; ``prop3`` Proposition 3: {B1(u, v) : Q} = {B3(s, t) : Q};
* ``prop3/step1`` with v' = 1 - v, (8) becomes (6); ``step2``/``step3`` hence (8) sends Q into
  Q and back (``step2b``, ``step3b``: the relations hold on each piece);
* ``step4``..``step6`` (1-u)v = 1-u-s = 1-s-(1-s)t = (1-s)(1-t) under (8);
  ``binom-C3`` C_n^i C_{n-i}^j = C_{i+j}^i C_n^{i+j};
* ``step7`` (4) under (8); ``step8`` regrouped; ``step9`` re-indexed by k = n - i - j;
  ``step10`` Bernstein form; ``step11`` summation order swapped; ``step12`` renamed: B3(s, t).
"""

from __future__ import annotations

import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import Claim, Derived, IndexRange, Kind, Natural, Verdict, awaiting_kernel
from casteljau.strategies.core import (
    Box,
    Definition,
    MapsInto,
    Piece,
    PolyIdentity,
    TermIdentity,
)
from casteljau.symbolic.linear import LinearDomain

from . import maps as km
from . import patches as kp
from .common import (
    B3,
    EQ4,
    NET,
    PARAM8,
    REL6,
    REL8,
    SQ_ST,
    SQ_UV,
    C,
    P,
    bern,
    claim,
    exact_on,
    i,
    j,
    k,
    n,
    on8,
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

SEC = "4°"
UV, ST = Box((u, v)), Box((s, t))
REL = {(s, t): Derived("(s, t) from (u, v) by (8)")}
vp = sp.Symbol("v'", real=True)
T8 = u / (u + (1 - u) * v)
ALPHA8 = (Piece(((1 - u) * (1 - v), T8), nonzero=u, text="u > 0: s = (1-u)(1-v), t = u/(1-s)"),
          Piece((1 - v, sp.Integer(0)), zero={u: sp.Integer(0)}, text="u = 0: s = 1-v, t = 0"))
V8 = (1 - s) * (1 - t) / (s + (1 - s) * (1 - t))
BETA8 = (Piece(((1 - s) * t, V8), nonzero=s, text="s > 0: u = (1-s)t, v = 1 - s/(1-u)"),
         Piece((t, sp.Integer(1)), zero={s: sp.Integer(0)}, text="s = 0: u = t, v = 1"))

PROP3 = square_equality(B3, kp.B3, ALPHA8, BETA8, km.map8, km.map8_inverse,
                        "B1(Q) in B3(Q) by (8), u = 0 apart",
                        "B3(Q) in B1(Q) by the other direction of (8), s = 0 apart")
_on8_sides = relation_sides(on8)


EXACT8 = exact_on(km.map8)
SYM_ST = {**NET, **SQ_ST}
SYM_UV8 = {**NET, **SQ_UV, **REL}
STEP7 = sp.Sum(sp.Sum(P[i, j] * C(i + j, i) * C(n, i + j) * ((1 - s) * t) ** i
                      * ((1 - s) * (1 - t)) ** j * s ** (n - i - j), (j, 0, n - i)), (i, 0, n))
STEP8 = sp.Sum(sp.Sum(P[i, j] * C(n, i + j) * s ** (n - i - j) * (1 - s) ** (i + j) * C(i + j, i)
                      * t**i * (1 - t) ** j, (j, 0, n - i)), (i, 0, n))
STEP9 = sp.Sum(sp.Sum(P[i, n - i - k] * C(n, k) * s**k * (1 - s) ** (n - k) * C(n - k, i) * t**i
                      * (1 - t) ** (n - i - k), (k, 0, n - i)), (i, 0, n))
STEP10 = sp.Sum(sp.Sum(P[i, n - i - k] * bern(k, n, s) * bern(i, n - k, t), (k, 0, n - i)),
                (i, 0, n))
STEP11 = sp.Sum(sp.Sum(P[i, n - k - i] * bern(k, n, s) * bern(i, n - k, t), (i, 0, n - k)),
                (k, 0, n))


def _w7(S, ss, tt):
    return lambda a, b: (nm.binom(a + b, a) * nm.binom(S.n, a + b) * ((1 - ss) * tt) ** a
                         * ((1 - ss) * (1 - tt)) ** b * ss ** (S.n - a - b))


def _step7(S):
    ss, tt = (nm.to_mpf(z) for z in on8(S))
    return (vsum(S, lambda a, b: nm.binom(S.n, a) * nm.binom(S.n - a, b) * S.u**a * ((1 - S.u) * S.v) ** b
                 * ((1 - S.u) * (1 - S.v)) ** (S.n - a - b)), vsum(S, _w7(S, ss, tt)))


def _w8(S):
    return lambda a, b: (nm.binom(S.n, a + b) * S.s ** (S.n - a - b) * (1 - S.s) ** (a + b)
                         * nm.binom(a + b, a) * S.t**a * (1 - S.t) ** b)


def _w9(S):
    return lambda a, kk: (nm.binom(S.n, kk) * S.s**kk * (1 - S.s) ** (S.n - kk) * nm.binom(S.n - kk, a)
                          * S.t**a * (1 - S.t) ** (S.n - a - kk))


def _w10(S):
    return lambda a, kk: nm.bernstein(kk, S.n, S.s) * nm.bernstein(a, S.n - kk, S.t)


def _idx9(S):
    return lambda a, kk: (a, S.n - a - kk)


CLAIMS: list[Claim] = [
    claim(label="def-B3", title="B3(s, t) = sum sum P_{j,n-i-j} b_i^n(s) b_j^{n-i}(t) (weights sum to 1)",
          section=SEC, printed="def. B3", where="the form on the right-to-left slanted rows",
          kind=Kind.DEFINITION, statement=B3, latex=r"B_3(s,t) = " + sp.latex(B3), symbols=SYM_ST,
          strategy=Definition(B3, (s, t), P, net=tri_net,
                   reference=lambda S: kp.B3(S.P_exact, S.exact["s"], S.exact["t"])),
          numeric=lambda S: (vsum(S, lambda a, b: nm.bernstein(a, S.n, S.s) * nm.bernstein(b, S.n - a, S.t),
                                  lambda a, b: (b, S.n - a - b)),
                             kp.B3(S.P_exact, S.exact["s"], S.exact["t"])), expect=Verdict.PROVED_FIXED,
          note="A definition: weights sum to 1 exactly for n <= max_n; agrees with the evaluator."),
    claim(label="prop3", title="Proposition 3: B1(Q) = B3(Q)", section=SEC, printed="Proposition 3, (7)",
          where="the set equality (7)", kind=Kind.SET_EQUALITY,
          statement=sp.Eq(sp.Symbol(r"\{B_1(u,v) \mid (u,v)\in Q\}"),
                          sp.Symbol(r"\{B_3(s,t) \mid (s,t)\in Q\}")),
          latex=r"\{B_1(u, v) \mid (u, v) \in Q\} = \{B_3(s, t) \mid (s, t) \in Q\}", symbols=NET,
          strategy=PROP3, expect=Verdict.PROVED_GENERAL,
          uses=("kms2007:prop3/step2", "kms2007:prop3/step3", "kms2007:prop3/step12")),
    claim(label="prop3/step1", title="with v' = 1 - v, (8) becomes (6)", section=SEC,
          printed="proof of Prop. 3", where="Если обозначить v' = 1 - v, то (8) и (6) идентичны",
          kind=Kind.IDENTITY, statement=sp.Eq(REL8[0].subs(v, 1 - vp), REL6[0].subs(v, vp), evaluate=False),
          latex=r"v' = 1 - v:\quad s = (1-u)(1-v) = (1-u)v'\ \text{ turns (8) into (6)}",
          symbols={u: SQ_UV[u], vp: SQ_UV[v], s: SQ_ST[s]},
          strategy=PolyIdentity(REL8[0].subs(v, 1 - vp), REL6[0].subs(v, vp), (u, vp, s)),
          numeric=lambda S: (S.s - (1 - S.u) * (1 - (1 - getattr(S, "v'"))),
                             S.s - (1 - S.u) * getattr(S, "v'")), expect=Verdict.PROVED_GENERAL),
    claim(label="prop3/step2", title="(8) sends Q into Q (u = 0: s = 1 - v, t = 0)", section=SEC,
          printed="proof of Prop. 3", where="каждой паре (u, v) ... пару (s, t)", kind=Kind.INEQUALITY,
          statement=sp.Le(T8, 1),
          latex=r"(u,v)\in Q \Rightarrow (s,t) = \left((1-u)(1-v),\ "
                + sp.latex(T8) + r"\right) \in Q", symbols=SQ_UV, strategy=MapsInto(UV, ST, ALPHA8),
          numeric=lambda S: (int(nm.in_square(*on8(S))), 1), expect=Verdict.PROVED_GENERAL),
    claim(label="prop3/step2b", title="the pieces of (8) satisfy (8): 1 - s = u + (1-u)v", section=SEC,
          printed="proof of Prop. 3", where="... такую, что выполняются соотношения (8)", kind=Kind.IDENTITY,
          statement=sp.Eq(1 - s, u + (1 - u) * v).subs(s, (1 - u) * (1 - v)), symbols=SQ_UV,
          strategy=PolyIdentity(1 - s, u + (1 - u) * v, (u, v), subs={s: (1 - u) * (1 - v)}),
          numeric=lambda S: (1 - on8(S)[0], S.u + (1 - S.u) * S.v), expect=Verdict.PROVED_GENERAL),
    claim(label="prop3/step3", title="and back: (s, t) in Q gives (u, v) in Q (s = 0: u = t, v = 1)",
          section=SEC, printed="proof of Prop. 3", where="... и наоборот", kind=Kind.INEQUALITY,
          statement=sp.Le(V8, 1),
          latex=r"(s,t)\in Q \Rightarrow (u,v) = \left((1-s)t,\ " + sp.latex(V8)
                + r"\right) \in Q", symbols=SQ_ST, strategy=MapsInto(ST, UV, BETA8),
          numeric=lambda S: (int(nm.in_square(*km.map8_inverse(S.exact["s"], S.exact["t"]))), 1),
          expect=Verdict.PROVED_GENERAL),
    claim(label="prop3/step3b", title="the backward direction satisfies (8)", section=SEC,
          printed="proof of Prop. 3", where="... и наоборот", kind=Kind.IDENTITY,
          statement=sp.Tuple(*REL8).subs({u: (1 - s) * t, v: V8}, simultaneous=True),
          latex=r"s = (1-u)(1-v),\ (1-s)t = u \text{ at } u = (1-s)t,\ v = " + sp.latex(V8), symbols=SQ_ST,
          strategy=PolyIdentity(REL8[0] ** 2 + REL8[1] ** 2, sp.Integer(0), (s, t),
                                subs={u: (1 - s) * t, v: V8}, nonzero=(sp.denom(V8),)),
          numeric=lambda S: (km.map8(*km.map8_inverse(S.exact["s"], S.exact["t"]))[0], S.s),
          expect=Verdict.PROVED_GENERAL),
    claim(label="prop3/step4", title="under (8): (1-u)v = 1 - u - s", section=SEC, printed="proof of Prop. 3",
          where="Учитывая, что (1-u)v = 1-u-s", kind=Kind.IDENTITY,
          statement=sp.Eq((1 - u) * v, 1 - u - s, evaluate=False), symbols={**SQ_UV, **REL},
          strategy=PolyIdentity((1 - u) * v, 1 - u - s, (u, v, s, t), relations=REL8,
                                exact_points=EXACT8),
          numeric=_on8_sides(lambda a, b, c, d: (1 - a) * b, lambda a, b, c, d: 1 - a - c),
          expect=Verdict.PROVED_GENERAL),
    claim(label="prop3/step5", title="under (8): 1 - u - s = 1 - s - (1-s)t", section=SEC,
          printed="proof of Prop. 3", where="= 1 - s - (1-s)t", kind=Kind.IDENTITY,
          statement=sp.Eq(1 - u - s, 1 - s - (1 - s) * t, evaluate=False), symbols={**SQ_UV, **REL},
          strategy=PolyIdentity(1 - u - s, 1 - s - (1 - s) * t, (u, v, s, t), relations=REL8,
                                exact_points=EXACT8),
          numeric=_on8_sides(lambda a, b, c, d: 1 - a - c, lambda a, b, c, d: 1 - c - (1 - c) * d),
          expect=Verdict.PROVED_GENERAL),
    claim(label="prop3/step6", title="1 - s - (1-s)t = (1-s)(1-t) (again)", section=SEC,
          printed="proof of Prop. 3", where="= (1-s)(1-t)", kind=Kind.IDENTITY,
          statement=sp.Eq(1 - s - (1 - s) * t, (1 - s) * (1 - t), evaluate=False), symbols=SQ_ST,
          strategy=PolyIdentity(1 - s - (1 - s) * t, (1 - s) * (1 - t), (s, t)),
          numeric=lambda S: (1 - S.s - (1 - S.s) * S.t, (1 - S.s) * (1 - S.t)),
          expect=Verdict.PROVED_GENERAL),
    claim(label="binom-C3", title="C_n^i C_{n-i}^j = C_{i+j}^i C_n^{i+j}", section=SEC,
          printed="proof of Prop. 3", where="и C_n^i C_{n-i}^j = C_{i+j}^i C_n^{i+j}", kind=Kind.IDENTITY,
          statement=sp.Eq(C(n, i) * C(n - i, j), C(i + j, i) * C(n, i + j)),
          symbols={n: Natural(0), i: IndexRange(0, n), j: IndexRange(0, n - i)},
          strategy=TermIdentity(C(n, i) * C(n - i, j), C(i + j, i) * C(n, i + j),
                                LinearDomain((n, i, j), [n, i, n - i, j, n - i - j])),
          numeric=lambda S: (nm.to_mpf(nm.binom(S.n, S.i) * nm.binom(S.n - S.i, S.j)),
                             nm.to_mpf(nm.binom(S.i + S.j, S.i) * nm.binom(S.n, S.i + S.j))),
          expect=Verdict.PROVED_GENERAL),
    sum_claim(label="prop3/step7", title="(4) under (8)", section=SEC, printed="proof of Prop. 3",
              where="получаем P = ... (first line)", lhs=EQ4, rhs=STEP7, cont=(u, v, s, t), numeric=_step7,
              symbols=SYM_UV8, uses=("kms2007:prop3/step4", "kms2007:prop3/step6", "kms2007:binom-C3"),
              relations=REL8, exact_points=EXACT8, expect=Verdict.PROVED_GENERAL, **PARAM8),
    sum_claim(label="prop3/step8", title="regrouped: C_n^{i+j} s^{n-i-j} (1-s)^{i+j} C_{i+j}^i t^i (1-t)^j",
              section=SEC, printed="proof of Prop. 3", where="second line", lhs=STEP7, rhs=STEP8, cont=(s, t),
              numeric=lambda S: (vsum(S, _w7(S, S.s, S.t)), vsum(S, _w8(S))), symbols=SYM_ST,
              expect=Verdict.PROVED_GENERAL),
    sum_claim(label="prop3/step9", title="re-indexed by k = n - i - j", section=SEC,
              printed="proof of Prop. 3", where="После замены индекса j на k = n - i - j", lhs=STEP8,
              rhs=STEP9, cont=(s, t), numeric=lambda S: (vsum(S, _w8(S)), vsum(S, _w9(S), _idx9(S))),
              symbols=SYM_ST, expect=Verdict.PROVED_GENERAL),
    sum_claim(label="prop3/step10", title="= sum sum P_{i,n-i-k} b_k^n(s) b_i^{n-k}(t)", section=SEC,
              printed="proof of Prop. 3", where="fourth line, first equality", lhs=STEP9, rhs=STEP10,
              cont=(s, t), numeric=lambda S: (vsum(S, _w9(S), _idx9(S)), vsum(S, _w10(S), _idx9(S))),
              symbols=SYM_ST, expect=Verdict.PROVED_GENERAL),
    sum_claim(label="prop3/step11", title="swap the order of summation", section=SEC,
              printed="proof of Prop. 3", where="fourth line, second equality", lhs=STEP10, rhs=STEP11,
              cont=(s, t),
              numeric=lambda S: (vsum(S, _w10(S), _idx9(S)),
                                 vsum(S, lambda kk, a: nm.bernstein(kk, S.n, S.s) * nm.bernstein(a, S.n - kk,
                                                                                                 S.t),
                                      lambda kk, a: (a, S.n - kk - a))), symbols=SYM_ST,
              expect=Verdict.PROVED_GENERAL),
    sum_claim(label="prop3/step12", title="renamed: = sum sum P_{j,n-i-j} b_i^n(s) b_j^{n-i}(t) = B3(s, t)",
              section=SEC, printed="proof of Prop. 3", where="last line", lhs=STEP11, rhs=B3, cont=(s, t),
              numeric=lambda S: (vsum(S, lambda kk, a: nm.bernstein(kk, S.n, S.s) * nm.bernstein(a, S.n - kk,
                                                                                                 S.t),
                                      lambda kk, a: (a, S.n - kk - a)),
                                 kp.B3(S.P_exact, S.exact["s"], S.exact["t"])), symbols=SYM_ST,
              expect=Verdict.PROVED_GENERAL),
]


# claims whose argument the kernel cannot check yet: the verdict the kernel gives (an
# earlier prover's proof stays in the record as untrusted evidence)
CLAIMS = awaiting_kernel(CLAIMS, {
    "prop3/step7": (Verdict.NUMERIC_ONLY,
        "an identity of double sums for all n under the relations (8), which are solved for (s, "
        "t) with the denominator u + v - uv; the kernel's ideal certificate with index symbols "
        "takes no such rational cofactors yet."),
})
