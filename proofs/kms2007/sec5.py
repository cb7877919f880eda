"""kms2007 §5°: Figures 1-4, one n = 3 net drawn by the four representations.

Claim ``kms2007:sec5``: for the n = 3 array of poles the four polynomials B0 (on Delta),
B1, B2, B3 (on Q) define the same surface.  Proved exactly at n = 3 from the inclusions of
Propositions 1-3; numerically, the surfaces are sampled "с постоянным шагом по каждому
параметру" (a constant step in each parameter) and their Hausdorff distances reported.
"""

from __future__ import annotations

import random

import mpmath
import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import Kind, Points, Verdict, awaiting_kernel
from casteljau.model.outcome import NumericOutcome
from casteljau.strategies.core import AtDegree
from casteljau.strategies.numcheck import tolerance

from . import maps as km
from . import patches as kp
from .common import P, claim
from .sec2 import PROP1
from .sec3 import PROP2
from .sec4 import PROP3

__all__ = ["CLAIMS", "figure_net"]


def figure_net(seed: int = 3) -> dict:
    """The n = 3 net used for the figures (the source's own net is not printed)."""
    return nm.random_net(random.Random(seed), 3)


def _numeric(digits: int, seed: int) -> NumericOutcome:
    net = figure_net()
    m = 24
    with mpmath.workdps(digits):
        img = {
            "B0": [kp.B0(net, *p) for p in nm.grid_triangle(m)],
            "B1": [kp.B1(net, *p) for p in nm.grid_square(m)],
            "B2": [kp.B2(net, *p) for p in nm.grid_square(m)],
            "B3": [kp.B3(net, *p) for p in nm.grid_square(m)],
        }
        h = max(nm.hausdorff(img["B0"], img[b]) for b in ("B1", "B2", "B3"))
        # pointwise: each square representation at a grid point equals B0 at its image
        worst = mpmath.mpf(0)
        for p in nm.grid_square(8):
            b1 = kp.B1(net, *p)
            worst = max(worst, nm.rel_diff(kp.B0(net, *km.map3(*p)), b1))
            worst = max(worst, nm.rel_diff(kp.B2(net, *km.map6(*p)), b1))
            worst = max(worst, nm.rel_diff(kp.B3(net, *km.map8(*p)), b1))
    tol = tolerance(digits)
    return NumericOutcome(ok=bool(worst <= tol), digits=digits, max_error=worst, points=3 * 81,
                          tolerance=tol, method="mpmath on the n = 3 figure net", hausdorff=h)


CLAIMS = [
    claim(label="sec5", title="Figures 1-4: B0, B1, B2, B3 of one n = 3 net give one surface", section="5°",
          printed="Figures 1-4",
          where="По доказанному все четыре полинома ... одну и ту же "
                "поверхность", kind=Kind.SET_EQUALITY,
          statement=sp.Eq(sp.Symbol(r"B_0(\Delta)"), sp.Symbol(r"B_1(Q) = B_2(Q) = B_3(Q)")),
          latex=r"n = 3:\quad B_0(\Delta) = B_1(Q) = B_2(Q) = B_3(Q)", symbols={P: Points(3)},
          strategy=AtDegree((PROP1.forward, PROP1.backward, PROP2.forward, PROP2.backward,
                             PROP3.forward, PROP3.backward), 3, _numeric), expect=Verdict.PROVED_FIXED,
          uses=("kms2007:prop1", "kms2007:prop2", "kms2007:prop3"),
          note="The printed figures are missing from the extracted text; the net is a seeded "
               "rational one (figure_net)."),
]


# claims whose argument the kernel cannot check yet: the verdict the kernel gives (an
# earlier prover's proof stays in the record as untrusted evidence)
CLAIMS = awaiting_kernel(CLAIMS, {
    "sec5": (Verdict.NUMERIC_ONLY,
        "an expansion at one fixed degree by an exact check outside the kernel (python-flint) "
        "that hands the kernel no statement yet."),
})
