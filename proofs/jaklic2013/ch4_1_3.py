"""jaklic2013 §4.1.3: tensor product of Bézier curves."""

from __future__ import annotations

from fractions import Fraction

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
    Verdict,
    awaiting_kernel,
)
from casteljau.numeric import tensor as nt
from casteljau.strategies.core import Definition, SumIdentity
from casteljau.strategies.rational import Argued, Deduction
from casteljau.strategies.tensor import ExactFacts, PairCheck, Poly
from casteljau.symbolic.functions import bern

from .ch4_1_2 import _direct
from .ch4_common import S_MN, UV, _bs, _id, _ring, _rnet, _rng, _rweights, _sum2, _sum_pairs, _vec, uh, vh
from .common import b, claim, i, j, m, n, u, v

# =============================================================================================
# 4.1.3 Tensor product of Bézier curves
# =============================================================================================
SEC3 = "4.1.3"
CURVE_45 = sp.Sum(sp.IndexedBase("c")[i] * bern(i, m, u), (i, 0, m))
ROW_46 = sp.Sum(b[i, j] * bern(j, n, v), (j, 0, n))
S_NESTED = sp.Sum(ROW_46 * bern(i, m, u), (i, 0, m))
S_ISO_V = S_MN.subs(v, vh)
S_ISO_V_R = sp.Sum(sp.Sum(b[i, j] * bern(j, n, vh), (j, 0, n)) * bern(i, m, u), (i, 0, m))
S_ISO_U = S_MN.subs(u, uh)
S_ISO_U_R = sp.Sum(sp.Sum(b[i, j] * bern(i, m, uh), (i, 0, m)) * bern(j, n, v), (j, 0, n))


def _num_rows(S, x):
    net = _rnet(S, S.m, S.n)
    return [tuple(mpmath.fsum(_bs(S.n, q, x) * nm.to_mpf(net[a][q][d]) for q in range(S.n + 1))
                  for d in range(3)) for a in range(S.m + 1)]


def _curve_num(pts, x) -> tuple:
    deg = len(pts) - 1
    return tuple(mpmath.fsum(_bs(deg, a, x) * p[d] for a, p in enumerate(pts)) for d in range(3))


def _iso_casteljau_check(a: int, cc: int) -> tuple[bool, dict | None]:
    P, net = _ring(a, cc, cont=("u", "v"))
    y = P.var("v")
    for row in net:
        if P.casteljau(row, y)[-1][0] != P.curve(row, y):
            return False, {"m": a, "n": cc}
    return True, None


def _eq48_check(a: int, cc: int) -> tuple[bool, dict | None]:
    """The lifted net (w b, w) evaluated by the direct algorithm gives numerator and
    denominator of (4.8)."""
    P = Poly(("u", "v"), {"b": (a + 1, cc + 1), "w": (a + 1, cc + 1)})
    x, y = P.var("u"), P.var("v")
    B, W = P.net("b"), P.net("w")
    lifted_num = _direct(P, [[W[p][q] * B[p][q] for q in range(cc + 1)] for p in range(a + 1)], x, y)
    lifted_den = _direct(P, W, x, y)
    num = sum((W[p][q] * B[p][q] * P.bern(p, a, x) * P.bern(q, cc, y)
               for p in range(a + 1) for q in range(cc + 1)), P.const(0))
    den = sum((W[p][q] * P.bern(p, a, x) * P.bern(q, cc, y)
               for p in range(a + 1) for q in range(cc + 1)), P.const(0))
    ok = lifted_num == num and lifted_den == den
    return ok, None if ok else {"m": a, "n": cc}


def _product_weights_check(a: int, cc: int) -> tuple[bool, dict | None]:
    """w_ij = alpha_i beta_j: each rational basis function of (4.8) is R_i^m(u; alpha) R_j^n(v;
    beta), cross-multiplied: w_ij B_i B_j (sum alpha B)(sum beta B) = alpha_i B_i beta_j B_j W."""
    P = Poly(("u", "v"), {"al": (a + 1, 1), "be": (1, cc + 1)})
    x, y = P.var("u"), P.var("v")
    al, be = [row[0] for row in P.net("al")], P.net("be")[0]
    A = sum((al[p] * P.bern(p, a, x) for p in range(a + 1)), P.const(0))
    Bv = sum((be[q] * P.bern(q, cc, y) for q in range(cc + 1)), P.const(0))
    W = sum((al[p] * be[q] * P.bern(p, a, x) * P.bern(q, cc, y)
             for p in range(a + 1) for q in range(cc + 1)), P.const(0))
    for p in range(a + 1):
        for q in range(cc + 1):
            lhs = al[p] * be[q] * P.bern(p, a, x) * P.bern(q, cc, y) * A * Bv
            rhs = al[p] * P.bern(p, a, x) * be[q] * P.bern(q, cc, y) * W
            if lhs != rhs:
                return False, {"m": a, "n": cc, "i": p, "j": q}
    return True, None


def _not_product() -> tuple[bool, str, dict | None]:
    """w = [[1, 1], [1, 2]]: W(u,v) W(0,0) - W(u,0) W(0,v) = u v, not 0 (a product f(u) g(v)
    would give 0), so the weight function of (4.8) is not a tensor product."""
    U, V = sp.symbols("u v")
    W = sum(wt * bern(p, 1, U).unfold() * bern(q, 1, V).unfold()
            for (p, q), wt in {(0, 0): 1, (0, 1): 1, (1, 0): 1, (1, 1): 2}.items())
    diff = sp.expand(W * W.subs({U: 0, V: 0}) - W.subs(V, 0) * W.subs(U, 0))
    ok = diff == sp.expand(U * V)
    return ok, f"W = {sp.expand(W)}; W(u,v) W(0,0) - W(u,0) W(0,v) = {diff}", None


def _num_rational(S):
    net, ws = _rnet(S, S.m, S.n), _rweights(S, S.m, S.n)
    lifted = nt.tensor_lift(net, ws)
    X = nt.tensor_bezier(lifted, S.u, S.v)
    return nt.rational_tensor(net, ws, S.u, S.v), tuple(x / X[-1] for x in X[:-1])


def _num_product_weights(S):
    rng = _rng(S, "ab")
    al = [Fraction(rng.randint(1, 99), rng.randint(1, 9)) for _ in range(S.m + 1)]
    be = [Fraction(rng.randint(1, 99), rng.randint(1, 9)) for _ in range(S.n + 1)]
    net = _rnet(S, S.m, S.n)
    ws = [[x * y for y in be] for x in al]
    # a net whose point b_ij has coordinate k = (i-th u-curve coordinate) for the check
    rows = [[(Fraction(p), Fraction(q), Fraction(1)) for q in range(S.n + 1)] for p in range(S.m + 1)]
    del net
    lhs = nt.rational_tensor(rows, ws, S.u, S.v)
    ru = nm.rational_bezier([(Fraction(p),) for p in range(S.m + 1)], al, S.u)
    rv = nm.rational_bezier([(Fraction(q),) for q in range(S.n + 1)], be, S.v)
    return lhs, (ru[0], rv[0], mpmath.mpf(1))


def _num_not_product(S):
    """W(u,v) W(0,0) - W(u,0) W(0,v) for the weights [[1, 1], [1, 2]] (as 1-D points)."""
    W = [[(1,), (1,)], [(1,), (2,)]]

    def w(x, y):
        return nt.tensor_bezier(W, x, y)[0]

    return w(S.u, S.v) * w(0, 0) - w(S.u, 0) * w(0, S.v), S.u * S.v


IPTS = {b: Points(3), m: Natural(0), n: Natural(0), **UV}
CLAIMS: list[Claim] = [
    claim(label="eq4.5", title="(4.5) the moving curve b^m(u) = sum_i b_i B_i^m(u)", section=SEC3,
          printed="(4.5)", where="osnovna krivulja", kind=Kind.DEFINITION,
          statement=sp.Eq(sp.Symbol(r"\mathbf{b}^m(u)"), CURVE_45),
          symbols={m: Natural(0), u: Interval(0, 1)},
          strategy=Definition(CURVE_45, (u,), sp.IndexedBase("c"), params=(m,),
                              net=lambda m: {(k,) for k in range(m + 1)}),
          numeric=lambda S: (nm.bezier([p[0] for p in _rnet(S, S.m, 0)], S.u),
                             _curve_num([_vec(p[0]) for p in _rnet(S, S.m, 0)], S.u)),
          expect=Verdict.PROVED_FIXED,
          note="A definition: an affine combination (weights summing to 1 "
               "exactly) of exactly the points of its net."),
    claim(label="eq4.6",
          title="(4.6) each control point moves on a degree-n curve b_i(v) = sum_j b_ij B_j^n(v)",
          section=SEC3, printed="(4.6)", where="kontrolne tocke pa naj potujejo po Bezierovi krivulji",
          kind=Kind.DEFINITION, statement=sp.Eq(sp.Symbol(r"\mathbf{b}_i(v)"), ROW_46),
          symbols={n: Natural(0), i: Natural(0), v: Interval(0, 1)},
          strategy=Definition(ROW_46, (v,), b, params=(n, i),
                   net=lambda n, i: {(i, k) for k in range(n + 1)}),
          numeric=lambda S: (nm.bezier(_rnet(S, 0, S.n)[0], S.v),
                             _curve_num([_vec(p) for p in _rnet(S, 0, S.n)[0]], S.v)),
          expect=Verdict.PROVED_FIXED,
          note="A definition: an affine combination (weights summing to 1 "
               "exactly) of exactly the points of its net."),
    claim(label="eq4.7", title="(4.7): (4.6) substituted into (4.5) is sum_i sum_j b_ij B_i^m(u) B_j^n(v)",
          section=SEC3, printed="(4.7)", where="Enacbi zdruzimo", statement=sp.Eq(S_NESTED, S_MN),
          symbols=IPTS,
          strategy=Argued(SumIdentity(S_NESTED, S_MN, (u, v), params=(m, n)),
                             _sum_pairs(S_NESTED, S_MN, (u, v))),
          numeric=lambda S: (_curve_num(_num_rows(S, S.v), S.u), _sum2(_rnet(S, S.m, S.n), S.u, S.v)),
          expect=Verdict.PROVED_GENERAL, uses=(_id("eq4.5"), _id("eq4.6"))),
    claim(label="eq4.7/curve-v0",
          title="the original curve b^m(u) has the control points b_{i,0}: b_i(0) = "
                "b_{i,0}", section=SEC3, printed="(4.7)",
          where="V tej notaciji ima originalna ... kontrolne tocke b_{i,0}",
          statement=sp.Eq(ROW_46.subs(v, 0), b[i, 0]),
          symbols={b: Points(3), m: Natural(0), n: Natural(0), i: IndexRange(0, m)},
          strategy=SumIdentity(ROW_46, b[i, 0], (), params=(n, i), subs={v: sp.Integer(0)}),
          numeric=lambda S: (_num_rows(S, 0)[S.i], _vec(_rnet(S, S.m, S.n)[S.i][0])),
          expect=Verdict.PROVED_GENERAL),
    claim(label="tensor/iso/v",
          title="the isoparametric curve v = v^ is a degree-m curve in u with control points "
                "b^{0n}_{i,0}(v^) = sum_j b_ij B_j^n(v^)", section=SEC3, printed="4.1.3",
          where="Poljubna izoparametricna krivulja", statement=sp.Eq(S_ISO_V, S_ISO_V_R), symbols=IPTS,
          strategy=Argued(SumIdentity(S_ISO_V, S_ISO_V_R, (u, vh), params=(m, n)),
                             _sum_pairs(S_ISO_V, S_ISO_V_R, (u, vh))),
          numeric=lambda S: (_sum2(_rnet(S, S.m, S.n), S.u, S.v),
                             nm.bezier(nt.iso_v(_rnet(S, S.m, S.n), S.v), S.u)),
          expect=Verdict.PROVED_GENERAL),
    claim(label="tensor/iso/v/casteljau",
          title="the control points b^{0n}_{i,0}(v^) are given by m+1 curve de "
                "Casteljau runs (one per row)", section=SEC3, printed="4.1.3",
          where="z izvajanjem m+1 de Casteljauovih algoritmov",
          statement=sp.Eq(sp.Symbol(r"\mathbf{b}^{0,n}_{i,0}(\hat v)"), ROW_46.subs(v, vh)),
          symbols={b: Points(3), m: Natural(0), n: Natural(0), i: IndexRange(0, m), **UV},
          strategy=Argued(Deduction((_id("thm5"),), "Izrek 5 (3.8) with r = n, i = 0 on each row "
                                    "b_{i,0}, ..., b_{i,n}"),
                          PairCheck(_iso_casteljau_check, "")),
          numeric=lambda S: (nt.iso_v(_rnet(S, S.m, S.n), S.v)[S.i], _num_rows(S, S.v)[S.i]),
          expect=Verdict.PROVED_GENERAL, uses=(_id("thm5"),)),
    claim(label="tensor/iso/u",
          title="likewise u = u^: a degree-n curve in v with control points sum_i b_ij "
                "B_i^m(u^)", section=SEC3, printed="4.1.3",
          where="Na enak nacin ... izoparametricne krivulje u = konst", statement=sp.Eq(S_ISO_U, S_ISO_U_R),
          symbols=IPTS,
          strategy=Argued(SumIdentity(S_ISO_U, S_ISO_U_R, (uh, v), params=(m, n)),
                             _sum_pairs(S_ISO_U, S_ISO_U_R, (uh, v))),
          numeric=lambda S: (_sum2(_rnet(S, S.m, S.n), S.u, S.v),
                             nm.bezier(nt.iso_u(_rnet(S, S.m, S.n), S.u), S.v)),
          expect=Verdict.PROVED_GENERAL),
    claim(label="eq4.8",
          title="(4.8) rational tensor surfaces are the projections of tensor surfaces of R^4 "
                "with the control points (w_ij b_ij, w_ij)", section=SEC3, printed="(4.8)",
          where="Dobimo jih kot projekcijo tenzorskih Bezierovih ploskev iz R^4",
          statement=sp.Eq(sp.Symbol(r"\pi(\mathbf{B}^{m,n}(u,v))"),
                          sp.Sum(sp.IndexedBase("w")[i, j] * b[i, j] * bern(i, m, u) * bern(j, n, v),
                                 (i, 0, m), (j, 0, n))
                          / sp.Sum(sp.IndexedBase("w")[i, j] * bern(i, m, u) * bern(j, n, v),
                                   (i, 0, m), (j, 0, n))), symbols={**IPTS, sp.IndexedBase("w"): Positive()},
          strategy=PairCheck(_eq48_check, "no general proof attempted: the statement is a product of "
                             "two indexed families (w_ij b_ij), outside the linear block algebra", cap=5),
          numeric=_num_rational, expect=Verdict.PROVED_FIXED,
          note="PROVED_FIXED for m, n <= 5: the lifted net evaluated by the direct de Casteljau "
               "algorithm has the numerator and denominator of (4.8), with b_ij and w_ij as "
               "independent generators."),
    claim(label="eq4.8/product-weights",
          title="if w_ij = alpha_i beta_j, the rational basis functions of "
                "(4.8) are products R_i^m(u; alpha) R_j^n(v; beta) (a tensor product)", section=SEC3,
          printed="(4.8)",
          where="Racionalne tenzorske ploskve ... vecinoma nimajo lastnosti ... tenzorskega produkta",
          statement=sp.Symbol(r"w_{ij} = \alpha_i\beta_j \Rightarrow R_{ij}(u,v) = R_i^m(u)R_j^n(v)"),
          symbols={m: Natural(0), n: Natural(0), **UV},
          strategy=PairCheck(_product_weights_check, "no general proof attempted (products of indexed "
                             "families)", cap=5), numeric=_num_product_weights, expect=Verdict.PROVED_FIXED,
          note="The case where the tensor-product property survives; PROVED_FIXED, m, n <= 5."),
    claim(label="eq4.8/not-product",
          title="in general it does not: for w = [[1, 1], [1, 2]] the weight "
                "function W = sum w_ij B_i^1 B_j^1 = 1 + uv is not a product f(u) g(v)", section=SEC3,
          printed="(4.8)", where="vecinoma nimajo lastnosti ploskev, nastalih iz tenzorskega produkta",
          kind=Kind.CLASSIFICATION, statement=sp.Ne(sp.Symbol("W(u,v)W(0,0) - W(u,0)W(0,v)"), 0), symbols=UV,
          strategy=ExactFacts(_not_product, "exact polynomial arithmetic: W(u,v)W(0,0) - W(u,0)W(0,v) = "
                              "uv, which would vanish for W = f(u) g(v)"), numeric=_num_not_product,
          expect=Verdict.PROVED_GENERAL,
          note="The text's 'vecinoma' (mostly) is not a precise statement; encoded as: the "
               "tensor-product structure holds for rank-one weights (eq4.8/product-weights) and "
               "fails for this explicit rank-two weight matrix."),
]


# claims whose argument the kernel cannot check yet: the verdict the kernel gives (an
# earlier prover's proof stays in the record as untrusted evidence)
CLAIMS = awaiting_kernel(CLAIMS, {
    "eq4.8/not-product": (Verdict.NUMERIC_ONLY,
        "a counterexample net computed exactly outside the kernel; it hands the kernel no "
        "statement yet."),
})
