"""jaklic2013 §3.11, Posledica, the converse: a convex curve with a non-convex polygon."""

from __future__ import annotations

import random
from fractions import Fraction
from typing import Any

import sympy as sp

from casteljau.model.claim import (
    Claim,
    Interval,
    Kind,
    Verdict,
)
from casteljau.strategies.per_degree import (
    curve_crossings,
)

# == 3.11, Posledica, the converse: a convex curve with a non-convex polygon ==================
from casteljau.strategies.rational import (
    AllOf,
    Deduction,
    Sign,
)

from .ch3_16 import S_
from .ch3_rational_common import S311, bez, mp, nbez, ndiff, rq
from .common import KEY, claim, t

EX_POLY = [(0, 0), (0, -4), (1, -1), (2, -2), (4, 1)]  # a degree-4 example (found by search)
EX_X = bez([sp.Integer(p[0]) for p in EX_POLY], t)
EX_Y = bez([sp.Integer(p[1]) for p in EX_POLY], t)
EX_CURV = sp.expand(sp.diff(EX_X, t) * sp.diff(EX_Y, t, 2) - sp.diff(EX_Y, t) * sp.diff(EX_X, t, 2))
EX_DIR = (8, -4)  # x'(0) + x'(1)
EX_HALF = sp.expand(EX_DIR[0] * sp.diff(EX_X, t) + EX_DIR[1] * sp.diff(EX_Y, t))
EX_LINE = sp.Rational(-3, 2)  # the line y = -3/2
EX_SIGNS = [(-1) ** k_ * (sp.Integer(p[1]) - EX_LINE) for k_, p in enumerate(EX_POLY)]
EX_CITED = ("a plane arc whose tangent turns one way (x' x x'' > 0) and stays in an open half "
            "plane of directions (d . x' > 0, total turn < pi) meets every line at most twice",)


def _ex_num_curve(deriv: int) -> Any:
    def f(z: Any) -> tuple[Any, Any]:
        xs = [mp(p[0]) for p in EX_POLY]
        ys = [mp(p[1]) for p in EX_POLY]
        return (ndiff(lambda q: nbez(xs, q), z, deriv), ndiff(lambda q: nbez(ys, q), z, deriv))

    return f


def _ex_curv_num(S: Any) -> tuple[Any, Any]:
    (x1_, y1_), (x2_, y2_) = _ex_num_curve(1)(S.t), _ex_num_curve(2)(S.t)
    return min(x1_ * y2_ - y1_ * x2_, 0), 0


def _ex_half_num(S: Any) -> tuple[Any, Any]:
    x1_, y1_ = _ex_num_curve(1)(S.t)
    return min(EX_DIR[0] * x1_ + EX_DIR[1] * y1_, 0), 0


def _ex_lines_num(S: Any) -> tuple[Any, Any]:
    """Exact crossing counts of the example's curve with 60 seeded lines: at most 2."""
    rng = random.Random(20130101)
    worst = 0
    for _ in range(60):
        a, c = rq(rng), rq(rng)
        q = (rq(rng, 0, 4), rq(rng, -3, 1))
        vals = [a * (Fraction(p[0]) - q[0]) + c * (Fraction(p[1]) - q[1]) for p in EX_POLY]
        if any(vals):
            worst = max(worst, curve_crossings(vals) - 2)
    return worst, 0


SYM_EX = {t: Interval(0, 1)}
CLAIMS: list[Claim] = [
    claim(label="thm11/converse/curvature",
          title="example: x' x x'' > 0 on [0, 1] for the polygon "
                f"{EX_POLY}", section=S311, printed="Posledica",
          where="obstajajo konveksne Bézierove krivulje", kind=Kind.INEQUALITY, statement=sp.Gt(EX_CURV, 0),
          symbols={t: Interval(0, 1), S_: Interval(0, 1)},
          strategy=AllOf((Sign(EX_CURV, S_, strict=True, subs={t: S_ / 2}),
                          Sign(EX_CURV, S_, strict=True, subs={t: (1 + S_) / 2}))), numeric=_ex_curv_num,
          expect=Verdict.PROVED_GENERAL,
          note="Bernstein certificates on the halves [0, 1/2], [1/2, 1] (t = s/2, t = (1+s)/2); on "
               "[0, 1] at once the certificate is inconclusive."),
    claim(label="thm11/converse/half-plane", title="example: d . x'(t) > 0 on [0, 1], d = (8, -4)",
          section=S311, printed="Posledica", where="obstajajo konveksne Bézierove krivulje",
          kind=Kind.INEQUALITY, statement=sp.Gt(EX_HALF, 0), symbols=SYM_EX,
          strategy=Sign(EX_HALF, t, strict=True), numeric=_ex_half_num, expect=Verdict.PROVED_GENERAL),
    claim(label="thm11/converse/polygon",
          title="example: the polygon meets the line y = -3/2 four times "
                "(the vertices' sides alternate)", section=S311, printed="Posledica",
          where="z nekonveksnimi kontrolnimi "
                "poligoni", kind=Kind.INEQUALITY, statement=sp.And(*[sp.Gt(e, 0) for e in EX_SIGNS]),
          symbols=SYM_EX, strategy=AllOf(tuple(Sign(e, t, strict=True) for e in EX_SIGNS)),
          numeric=lambda S: (min(0, *[(-1) ** k_ * (p[1] + 1.5) for k_, p in enumerate(EX_POLY)]),
                             0), expect=Verdict.PROVED_GENERAL),
    claim(label="thm11/corollary-converse",
          title="Posledica, converse fails: a convex Bézier "
                "curve with a non-convex control polygon exists", section=S311, printed="Posledica",
          where="Trditev v obratni smeri ne drži", kind=Kind.INEQUALITY,
          statement=sp.Symbol(r"\exists\,P:\ \mathcal{B}P\text{ convex},\ P\text{ not convex}"),
          symbols=SYM_EX,
          strategy=Deduction(
                   (f"{KEY}:thm11/converse/curvature", f"{KEY}:thm11/converse/half-plane",
                    f"{KEY}:thm11/converse/polygon"),
                   f"the degree-4 polygon {EX_POLY} meets y = -3/2 four times (not convex); its curve "
                   "turns one way within a half plane of tangent directions, so it meets every line at "
                   "most twice (convex)", cited=EX_CITED), numeric=_ex_lines_num,
          expect=Verdict.PROVED_GENERAL,
          uses=(f"{KEY}:thm11/converse/curvature",
                f"{KEY}:thm11/converse/half-plane",
                f"{KEY}:thm11/converse/polygon"),
          note="The example was found by a seeded search over small integer polygons; the "
               "step from the two sign certificates to 'at most two intersections' is the cited "
               "elementary lemma (not proved by the engine)."),
]
