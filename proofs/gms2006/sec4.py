"""gms2006 §4°: the conic (11), its invariants and Proposition 3 (classification by mu).

Frame: P0(0, 0), P1(x1, 0), P2(x2, y2) with x1 > 0, y2 > 0.  Claims: ``frame/bary`` (the
barycentric formulas), ``frame/substituted`` ((3) times (x1 y2)^2), ``eq11`` (the printed
coefficients), ``Delta``, ``delta/line1`` (AS PRINTED: refuted, a sign slip),
``delta/line1-corrected``, ``delta/line2``, ``delta/value``, ``eps/line1``, ``eps/line2``,
``Delta-positive``, ``ellipse-signs`` (mu < 1: delta > 0, eps < 0), ``parabola-signs``,
``hyperbola-signs``, ``prop3`` and the cited classification theorem ``cite/privalov``.
"""

from __future__ import annotations

import random

import mpmath
import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import Claim, Kind, Positive, Real, Verdict, awaiting_kernel
from casteljau.strategies.core import PolyIdentity
from casteljau.strategies.rational import AllOf, Cited, Deduction, LinearSolve, Squares

from .common import claim, l0, l1, l2

__all__ = ["CLAIMS"]

SEC = "4°"
x, y, x2 = sp.symbols("x y x2", real=True)
x1, y2, m, nu, kappa = sp.symbols("x1 y2 mu nu kappa", positive=True)
BARY = {l2: y / y2, l1: (x * y2 - y * x2) / (x1 * y2),
        l0: (-x * y2 - y * (x1 - x2) + x1 * y2) / (x1 * y2)}
SUBST = 4 * m * y * x1 * (-x * y2 - y * (x1 - x2) + x1 * y2) - (x * y2 - y * x2) ** 2
a11, a22 = -y2**2, -4 * m * x1 * (x1 - x2) - x2**2
a12, a1, a2, a0 = -2 * m * x1 * y2 + x2 * y2, sp.Integer(0), 2 * m * x1**2 * y2, sp.Integer(0)
Q11 = a11 * x**2 + 2 * a12 * x * y + a22 * y**2 + 2 * a1 * x + 2 * a2 * y + a0
M3 = sp.Matrix([[a11, a12, a1], [a12, a22, a2], [a1, a2, a0]])
DELTA3 = M3.det()
DELTA2 = a11 * a22 - a12**2
EPS = a11 + a22
D_LINE1 = y2**2 * (4 * m * x1 * (x1 - x2) - x2**2) - (-2 * m * x1 * y2 + x2 * y2) ** 2  # printed
D_LINE1_FIX = y2**2 * (4 * m * x1 * (x1 - x2) + x2**2) - (-2 * m * x1 * y2 + x2 * y2) ** 2
D_LINE2 = 4 * m * x1 * (x1 - x2) * y2**2 - 4 * m**2 * x1**2 * y2**2 + 4 * m * x1 * x2 * y2**2
D_VALUE = 4 * m * x1**2 * y2**2 * (1 - m)
E_LINE1 = -(y2**2 + (x2**2 - 4 * m * x1 * x2 + 4 * m * x1**2))
E_LINE2 = -(y2**2 + (x2 - 2 * m * x1) ** 2 + 4 * m * x1**2 * (1 - m))
SYM4 = {x: Real(), y: Real(), x2: Real(), x1: Positive(), y2: Positive(), m: Positive()}


def _inv(S):
    """(Delta, delta, eps) of the printed coefficients, evaluated by the evaluator."""
    c = (-S.y2**2, -2 * S.mu * S.x1 * S.y2 + S.x2 * S.y2,
         -4 * S.mu * S.x1 * (S.x1 - S.x2) - S.x2**2, 0, 2 * S.mu * S.x1**2 * S.y2, 0)
    return nm.conic_invariants(c)


CLASSES = ("ellipse", "parabola", "hyperbola")


def _prop3_numeric(S):
    """Frame-free: random non-collinear points and weights; fit the conic through 12 curve points,
    classify it by its own invariants, compare with the mu rule (mu = 1 exactly included)."""
    rng = random.Random(str(S.exact))
    pts = [(mpmath.mpf(rng.randint(-50, 50)) / 7, mpmath.mpf(rng.randint(-50, 50)) / 7)
           for _ in range(3)]
    while abs((pts[1][0] - pts[0][0]) * (pts[2][1] - pts[0][1])
              - (pts[1][1] - pts[0][1]) * (pts[2][0] - pts[0][0])) < 1:
        pts[2] = (pts[2][0] + 1, pts[2][1] - 2)
    wa, wc = mpmath.mpf(rng.randint(1, 40)) / 9, mpmath.mpf(rng.randint(1, 40)) / 9
    kind = rng.randint(0, 2)
    wb = mpmath.sqrt(wa * wc) * [mpmath.mpf(1) / 2, 1, 2][kind]
    curve = [nm.rational_bezier(pts, (wa, wb, wc), mpmath.mpf(k) / 11) for k in range(12)]
    fitted = nm.classify_conic(nm.fit_conic(curve), mpmath.mpf(10) ** (-(mpmath.mp.dps // 2)))
    # mu = 1/4, 1, 4 exactly by construction (w1 = c sqrt(w0 w2)); the rule of Proposition 3:
    rule = ("ellipse", "parabola", "hyperbola")[kind]
    return CLASSES.index(fitted) if fitted in CLASSES else -1, CLASSES.index(rule)


def _privalov_numeric(S):
    """Conics built geometrically (centre, axes, rotation; parabola by focus data), classified by
    the invariants: the class of the construction and the class of the rule agree."""
    rng = random.Random(str(S.exact))
    kind = rng.randint(0, 2)
    th = mpmath.mpf(rng.randint(0, 628)) / 100
    cx, cy = mpmath.mpf(rng.randint(-9, 9)), mpmath.mpf(rng.randint(-9, 9))
    a, b = mpmath.mpf(rng.randint(1, 9)), mpmath.mpf(rng.randint(1, 9))
    pts = []
    for k in range(12):
        s = mpmath.mpf(k) / 3 - 2
        if kind == 0:
            p = (a * mpmath.cos(s), b * mpmath.sin(s))
        elif kind == 1:
            p = (s, a * s * s)
        else:
            p = (a * mpmath.cosh(s), b * mpmath.sinh(s))
        pts.append((cx + p[0] * mpmath.cos(th) - p[1] * mpmath.sin(th),
                    cy + p[0] * mpmath.sin(th) + p[1] * mpmath.cos(th)))
    got = nm.classify_conic(nm.fit_conic(pts), mpmath.mpf(10) ** (-(mpmath.mp.dps // 2)))
    return (CLASSES.index(got) if got in CLASSES else -1), kind


CLAIMS: list[Claim] = [
    claim(label="frame/bary", title="lam2 = y/y2, lam1 = (x y2 - y x2)/(x1 y2), lam0 = ...", section=SEC,
          printed="frame", where="Приходим к системе ... Отсюда следует", kind=Kind.IDENTITY,
          statement=sp.And(*[sp.Eq(k, v) for k, v in BARY.items()]), symbols=SYM4,
          strategy=LinearSolve((l0 + l1 + l2 - 1, l1 * x1 + l2 * x2 - x, l2 * y2 - y),
                               (l0, l1, l2), BARY, nonzero=(x1, y2)),
          numeric=lambda S: (tuple(mpmath.lu_solve(
                  mpmath.matrix([[1, 1, 1], [0, S.x1, S.x2], [0, 0, S.y2]]),
                  mpmath.matrix([1, S.x, S.y]))),
                  ((-S.x * S.y2 - S.y * (S.x1 - S.x2) + S.x1 * S.y2) / (S.x1 * S.y2),
                   (S.x * S.y2 - S.y * S.x2) / (S.x1 * S.y2), S.y / S.y2)), expect=Verdict.PROVED_GENERAL),
    claim(label="frame/substituted", title="(3) with these lam, times (x1 y2)^2", section=SEC,
          printed="frame", where="Подставив это в (3) и умножив на (x1 y2)²", kind=Kind.IDENTITY,
          statement=sp.Eq(SUBST, 0), symbols=SYM4,
          strategy=PolyIdentity((x1 * y2) ** 2 * (4 * m * l0 * l2 - l1**2), SUBST, (x, y),
                                subs=BARY),
          numeric=lambda S: (_bary_eq(S), 4 * S.mu * S.y * S.x1 * (
                  -S.x * S.y2 - S.y * (S.x1 - S.x2) + S.x1 * S.y2) - (S.x * S.y2 - S.y * S.x2) ** 2),
          expect=Verdict.PROVED_GENERAL),
    claim(label="eq11", title="(11) with the printed a11, a12, a22, a1, a2, a", section=SEC, printed="(11)",
          where="Данное уравнение преобразуется к виду (11), где ...", kind=Kind.IDENTITY,
          statement=sp.Eq(SUBST, Q11), symbols=SYM4, strategy=PolyIdentity(SUBST, Q11, (x, y)),
          numeric=lambda S: (4 * S.mu * S.y * S.x1 * (-S.x * S.y2 - S.y * (S.x1 - S.x2)
                                                      + S.x1 * S.y2) - (S.x * S.y2 - S.y * S.x2)
                             ** 2, _q11(S)), expect=Verdict.PROVED_GENERAL),
    claim(label="Delta", title="Delta = 4 mu^2 x1^4 y2^4", section=SEC, printed="invariants",
          where="Δ = ... = 4μ²x1⁴y2⁴", kind=Kind.IDENTITY,
          statement=sp.Eq(sp.Symbol(r"\Delta"), 4 * m**2 * x1**4 * y2**4),
          latex=r"\Delta = " + sp.latex(M3) + r" = 4\mu^2x_1^4y_2^4", symbols=SYM4,
          strategy=PolyIdentity(DELTA3, 4 * m**2 * x1**4 * y2**4, (x2,)),
          numeric=lambda S: (_inv(S)[0], 4 * S.mu**2 * S.x1**4 * S.y2**4), expect=Verdict.PROVED_GENERAL),
    claim(label="delta/line1",
          title="delta = y2^2[4 mu x1(x1 - x2) - x2^2] - (...)^2 "
                "(as printed)", section=SEC, printed="invariants", where="first line of δ",
          kind=Kind.IDENTITY, statement=sp.Eq(sp.Symbol(r"\delta"), D_LINE1), symbols=SYM4,
          strategy=PolyIdentity(DELTA2, D_LINE1, (x2,)),
          numeric=lambda S: (_inv(S)[1], S.y2**2 * (4 * S.mu * S.x1 * (S.x1 - S.x2) - S.x2**2)
                             - (-2 * S.mu * S.x1 * S.y2 + S.x2 * S.y2) ** 2), expect=Verdict.REFUTED,
          corrected_by="gms2006:delta/line1-corrected",
          note="Printed with -x2^2 inside the bracket; a11 a22 = (-y2^2)(-4 mu x1 (x1-x2) - x2^2) "
               "gives +x2^2. The next printed line is correct."),
    claim(label="delta/line1-corrected", title="delta = y2^2[4 mu x1(x1 - x2) + x2^2] - (...)^2", section=SEC,
          printed="invariants", where="first line of δ, corrected", kind=Kind.IDENTITY,
          statement=sp.Eq(sp.Symbol(r"\delta"), D_LINE1_FIX), symbols=SYM4,
          strategy=PolyIdentity(DELTA2, D_LINE1_FIX, (x2,)),
          numeric=lambda S: (_inv(S)[1], S.y2**2 * (4 * S.mu * S.x1 * (S.x1 - S.x2) + S.x2**2)
                             - (-2 * S.mu * S.x1 * S.y2 + S.x2 * S.y2) ** 2), expect=Verdict.PROVED_GENERAL,
          corrects="gms2006:delta/line1"),
    claim(label="delta/line2", title="delta = 4mu x1(x1-x2)y2^2 - 4mu^2x1^2y2^2 + 4mu x1x2y2^2", section=SEC,
          printed="invariants", where="second line of δ", kind=Kind.IDENTITY,
          statement=sp.Eq(sp.Symbol(r"\delta"), D_LINE2), symbols=SYM4,
          strategy=PolyIdentity(DELTA2, D_LINE2, (x2,)),
          numeric=lambda S: (_inv(S)[1], 4 * S.mu * S.x1 * (S.x1 - S.x2) * S.y2**2
                             - 4 * S.mu**2 * S.x1**2 * S.y2**2 + 4 * S.mu * S.x1 * S.x2 * S.y2**2),
          expect=Verdict.PROVED_GENERAL),
    claim(label="delta/value", title="= 4 mu x1^2 y2^2 (1 - mu)", section=SEC, printed="invariants",
          where="value of δ", kind=Kind.IDENTITY, statement=sp.Eq(D_LINE2, D_VALUE), symbols=SYM4,
          strategy=PolyIdentity(D_LINE2, D_VALUE, (x2,)),
          numeric=lambda S: (_inv(S)[1], 4 * S.mu * S.x1**2 * S.y2**2 * (1 - S.mu)),
          expect=Verdict.PROVED_GENERAL),
    claim(label="eps/line1", title="eps = -[y2^2 + (x2^2 - 4 mu x1 x2 + 4 mu x1^2)]", section=SEC,
          printed="invariants", where="first line of ε", kind=Kind.IDENTITY,
          statement=sp.Eq(sp.Symbol(r"\varepsilon"), E_LINE1), symbols=SYM4,
          strategy=PolyIdentity(EPS, E_LINE1, (x2,)),
          numeric=lambda S: (_inv(S)[2], -(S.y2**2 + S.x2**2 - 4 * S.mu * S.x1 * S.x2
                                           + 4 * S.mu * S.x1**2)), expect=Verdict.PROVED_GENERAL),
    claim(label="eps/line2", title="= -[y2^2 + (x2 - 2 mu x1)^2 + 4 mu x1^2 (1 - mu)]", section=SEC,
          printed="invariants", where="completed square of ε", kind=Kind.IDENTITY,
          statement=sp.Eq(E_LINE1, E_LINE2), symbols=SYM4, strategy=PolyIdentity(E_LINE1, E_LINE2, (x2,)),
          numeric=lambda S: (_inv(S)[2], -(S.y2**2 + (S.x2 - 2 * S.mu * S.x1) ** 2
                                           + 4 * S.mu * S.x1**2 * (1 - S.mu))),
          expect=Verdict.PROVED_GENERAL),
    claim(label="Delta-positive", title="Delta > 0", section=SEC, printed="invariants",
          where="Отметим, что Δ > 0", kind=Kind.INEQUALITY, statement=sp.Symbol(r"\Delta > 0"),
          latex=r"\Delta = 4\mu^2x_1^4y_2^4 > 0", symbols=SYM4,
          strategy=Squares(4 * m**2 * x1**4 * y2**4, ((sp.Integer(4), m * x1**2 * y2**2),),
                           (m, x1, y2)), numeric=lambda S: (min(0, _inv(S)[0]), 0),
          expect=Verdict.PROVED_GENERAL),
    claim(label="ellipse-signs", title="mu < 1: delta > 0 and eps < 0", section=SEC, printed="invariants",
          where="При μ < 1 выполняются неравенства δ > 0 и ε < 0", kind=Kind.INEQUALITY,
          statement=sp.Implies(sp.Lt(m, 1), sp.And(sp.Gt(D_VALUE, 0),
                                                   sp.Lt(E_LINE2, 0))),
          latex=r"0<\mu<1 \Rightarrow \delta = 4\mu x_1^2y_2^2\nu > 0,\ \varepsilon = -[y_2^2 + "
                r"(x_2-2\mu x_1)^2 + 4\mu x_1^2\nu] < 0\quad(\nu = 1-\mu > 0)",
          symbols={**SYM4, m: Positive(), nu: Positive()},
          strategy=AllOf((Squares(D_VALUE.subs(1 - m, nu), ((4 * m * nu, x1 * y2),), (m, nu, x1, y2)),
                          Squares(E_LINE2.subs(1 - m, nu), ((sp.Integer(1), y2),
                                                           (sp.Integer(1), x2 - 2 * m * x1),
                                                           (4 * m * nu, x1)), (m, nu, x1, y2),
                                  sign=-1))),
          numeric=lambda S: (min(0, 4 * S.mu * S.x1**2 * S.y2**2 * S.nu), 0), expect=Verdict.PROVED_GENERAL,
          uses=("gms2006:delta/value", "gms2006:eps/line2")),
    claim(label="parabola-signs", title="mu = 1: delta = 0, Delta > 0", section=SEC, printed="Proposition 3",
          where="(the sign conditions for μ = 1)", kind=Kind.INEQUALITY,
          statement=sp.Tuple(DELTA2.subs(m, 1), DELTA3.subs(m, 1)),
          latex=r"\mu = 1:\quad \delta = 0,\quad \Delta = 4x_1^4y_2^4 > 0", symbols=SYM4,
          strategy=AllOf((PolyIdentity(DELTA2.subs(m, 1), sp.Integer(0), (x2,)),
                          Squares(DELTA3.subs(m, 1), ((sp.Integer(4), x1**2 * y2**2),), (x1, y2)))),
          numeric=lambda S: (_inv_at(S, 1)[1], 0), expect=Verdict.PROVED_GENERAL),
    claim(label="hyperbola-signs", title="mu > 1: delta < 0, Delta > 0", section=SEC, printed="Proposition 3",
          where="(the sign conditions for μ > 1)", kind=Kind.INEQUALITY,
          statement=sp.Implies(sp.Gt(m, 1), sp.Lt(D_VALUE, 0)), symbols={**SYM4, kappa: Positive()},
          strategy=Squares(D_VALUE.subs(m, 1 + kappa),
                           ((4 * (1 + kappa) * kappa, x1 * y2),), (kappa, x1, y2), sign=-1),
          numeric=lambda S: (max(0, _inv_at(S, 1 + S.kappa)[1]), 0), expect=Verdict.PROVED_GENERAL),
    claim(label="cite/privalov",
          title="classification of real conics by Delta, delta, eps "
                "(cited [2])", section=SEC, printed="[2]",
          where="На основании результатов о классификации [2]", kind=Kind.CLASSIFICATION,
          statement=sp.Symbol(r"\text{Privalov: ellipse / parabola / hyperbola}"),
          latex=r"\Delta\ne0:\ \delta>0,\ \Delta\varepsilon<0 \Rightarrow \text{ellipse};\ "
                r"\delta=0 \Rightarrow \text{parabola};\ \delta<0 \Rightarrow \text{hyperbola}",
          symbols={x1: Positive()}, strategy=Cited("Privalov, Analytic Geometry [2]"),
          numeric=_privalov_numeric, expect=Verdict.NUMERIC_ONLY,
          note="A cited textbook theorem: not proved here; its rule is checked numerically on "
               "conics built geometrically."),
    claim(label="prop3",
          title="Proposition 3: parabola (mu = 1), hyperbola (mu > 1), "
                "ellipse (0 < mu < 1)", section=SEC, printed="Proposition 3",
          where="является дугой параболы при "
                "μ = 1, гиперболы при μ > 1 и эллипса при μ ∈ (0, 1)", kind=Kind.CLASSIFICATION,
          statement=sp.Symbol(r"\mu=1:\text{parabola},\ \mu>1:\text{hyperbola},\ "
                              r"\mu<1:\text{ellipse}"), symbols={x1: Positive()},
          strategy=Deduction(("gms2006:eq11", "gms2006:Delta-positive", "gms2006:ellipse-signs",
                              "gms2006:parabola-signs", "gms2006:hyperbola-signs",
                              "gms2006:prop2", "gms2006:prop1"),
                             "by Prop. 2 and Prop. 1 the curve lies on the conic (11) in this "
                             "frame; the signs of Delta, delta, eps are proved",
                             cited=("classification of conics by their invariants "
                                    "(gms2006:cite/privalov, Privalov [2])",)), numeric=_prop3_numeric,
          expect=Verdict.PROVED_GENERAL,
          uses=("gms2006:Delta-positive", "gms2006:ellipse-signs", "gms2006:parabola-signs",
                "gms2006:hyperbola-signs", "gms2006:cite/privalov")),
]


def _bary_eq(S):
    la2 = S.y / S.y2
    la1 = (S.x * S.y2 - S.y * S.x2) / (S.x1 * S.y2)
    la0 = 1 - la1 - la2
    return (S.x1 * S.y2) ** 2 * (4 * S.mu * la0 * la2 - la1**2)


def _q11(S):
    c11, c12 = -S.y2**2, -2 * S.mu * S.x1 * S.y2 + S.x2 * S.y2
    c22, c2 = -4 * S.mu * S.x1 * (S.x1 - S.x2) - S.x2**2, 2 * S.mu * S.x1**2 * S.y2
    return c11 * S.x**2 + 2 * c12 * S.x * S.y + c22 * S.y**2 + 2 * c2 * S.y


def _inv_at(S, mu_):
    c = (-S.y2**2, -2 * mu_ * S.x1 * S.y2 + S.x2 * S.y2,
         -4 * mu_ * S.x1 * (S.x1 - S.x2) - S.x2**2, 0, 2 * mu_ * S.x1**2 * S.y2, 0)
    return nm.conic_invariants(c)


# claims whose argument the kernel cannot check yet: the verdict the kernel gives (an
# earlier prover's proof stays in the record as untrusted evidence)
CLAIMS = awaiting_kernel(CLAIMS, {
    "prop3": (Verdict.NUMERIC_ONLY,
        "a deduction whose premise gms2006:prop2 is not proved by the kernel."),
})
