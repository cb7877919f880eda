"""jaklic2013 §3.11: Izrek 11, variation diminishing."""

from __future__ import annotations

import random
from fractions import Fraction
from typing import Any

import mpmath
import sympy as sp

from casteljau.model.claim import (
    Claim,
    Kind,
    Natural,
    Verdict,
)
from casteljau.model.outcome import NumericOutcome
from casteljau.strategies.numcheck import tolerance
from casteljau.strategies.per_degree import (
    NumericOnly,
    curve_crossings,
    elevate,
    polygon_crossings,
)

from .ch3_rational_common import S311, rq
from .common import claim, n

# == 3.11: Izrek 11, variation diminishing ==================================================


def _count_check(trial: Any, count: int, method: str) -> Any:
    def check(digits: int, seed: int) -> NumericOutcome:
        rng = random.Random(seed)
        bad: list[str] = []
        for _ in range(count):
            msg = trial(rng)
            if msg:
                bad.append(msg)
        return NumericOutcome(ok=not bad, digits=digits, max_error=mpmath.mpf(len(bad)),
                              points=count, tolerance=tolerance(digits), method=method,
                              worst={"violations": bad[:3]} if bad else None)

    return check


def _plane_values(rng: random.Random, deg: int, dim: int) -> list[Fraction]:
    """Signed distances (up to a positive factor) of random control points from a random
    plane (line) through a random convex combination of them; exact Fractions."""
    P = [[rq(rng) for _ in range(dim)] for _ in range(deg + 1)]
    nrm = [rq(rng) for _ in range(dim)]
    lam = [Fraction(rng.randint(1, 9)) for _ in P]
    c = sum(lm * sum(a * x for a, x in zip(nrm, p, strict=True)) for lm, p in zip(lam, P, strict=True))
    c /= sum(lam)
    return [sum(a * x for a, x in zip(nrm, p, strict=True)) - c for p in P]


def _thm11_trial(rng: random.Random) -> str:
    vals = _plane_values(rng, rng.randint(1, 7), 3)
    cc, pc = curve_crossings(vals), polygon_crossings(vals)
    return "" if cc <= pc else f"curve meets the plane {cc} times, polygon {pc}"


def _elev_trial(rng: random.Random) -> str:
    vals = _plane_values(rng, rng.randint(1, 7), 3)
    before, after = polygon_crossings(vals), polygon_crossings(elevate(vals))
    return "" if after <= before else f"E P meets the plane {after} times, P {before}"


def _convex_trial(rng: random.Random) -> str:
    """Control points on the unit circle in angular order (a convex polygon), a random line."""
    deg = rng.randint(2, 7)
    ss = sorted({Fraction(rng.randint(-400, 400), 97) for _ in range(deg + 1)})
    P = [((1 - s_ * s_) / (1 + s_ * s_), 2 * s_ / (1 + s_ * s_)) for s_ in ss]
    nrm = (rq(rng), rq(rng))
    q = (rq(rng, -1, 1), rq(rng, -1, 1))
    vals = [nrm[0] * (p[0] - q[0]) + nrm[1] * (p[1] - q[1]) for p in P]
    if polygon_crossings(vals) > 2:
        return f"polygon not convex: {polygon_crossings(vals)} crossings"
    cc = curve_crossings(vals)
    return "" if cc <= 2 else f"curve meets a line {cc} times"


THM11_NOTE = ("The proof is a limit argument (degree elevation, (2.10), convergence (3.33)); here "
              "the statement is checked on seeded random polygons: the intersections are counted "
              "exactly (rational arithmetic, Sturm sequences for the curve's roots in [0, 1]).")

CLAIMS: list[Claim] = [
    claim(label="thm11", title="Izrek 11: a Bézier curve meets a plane at most as often as its polygon",
          section=S311, printed="Izrek 11", where="seka ravnino R v kvečjemu toliko točkah",
          kind=Kind.INEQUALITY,
          statement=sp.Symbol(r"\#(\mathcal{B}P\cap\mathcal{R})\le\#(P\cap\mathcal{R})"),
          symbols={n: Natural(0)},
          strategy=NumericOnly(THM11_NOTE, _count_check(_thm11_trial, 300, "exact crossing counts at "
                                                        "300 seeded random polygons and planes")),
          expect=Verdict.NUMERIC_ONLY, note=THM11_NOTE),
    claim(label="thm11/elevation-step",
          title="proof of Izrek 11: E^r P meets a plane at most as often as "
                "E^(r-1) P", section=S311, printed="Dokaz Izreka 11",
          where="kvečjemu toliko presečišč ... kot E^{r-1}P", kind=Kind.INEQUALITY,
          statement=sp.Symbol(r"\#(\mathcal{E}P\cap\mathcal{R})\le\#(P\cap\mathcal{R})"),
          symbols={n: Natural(0)},
          strategy=NumericOnly("rests on (2.10) (ch. 2)", _count_check(
                       _elev_trial, 300, "exact crossing counts before/after one elevation")),
          expect=Verdict.NUMERIC_ONLY, note=THM11_NOTE),
    claim(label="thm11/corollary", title="Posledica: a convex control polygon gives a convex Bézier curve",
          section=S311, printed="Posledica",
          where="Konveksni kontrolni poligon določa konveksno Bézierovo krivuljo", kind=Kind.INEQUALITY,
          statement=sp.Symbol(r"\#(\mathcal{B}P\cap\ell)\le 2"), symbols={n: Natural(0)},
          strategy=NumericOnly("a consequence of Izrek 11 in the plane", _count_check(
                       _convex_trial, 300, "exact crossing counts, convex polygons on the unit circle")),
          expect=Verdict.NUMERIC_ONLY, note=THM11_NOTE),
]
