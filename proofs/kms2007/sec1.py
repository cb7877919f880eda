"""kms2007 §1°: the triangular Bézier patch (1).

Claims: ``kms2007:eq1`` (the definition of B0 as an affine combination of the poles).
"""

from __future__ import annotations

import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import Kind, Verdict
from casteljau.strategies.core import Definition

from . import patches as kp
from .common import B0, NET, TRI, P, claim, tri_net, vsum, x, y

__all__ = ["CLAIMS"]


def _eq1(S):
    lhs = vsum(S, lambda a, b: nm.tri_bernstein(a, b, S.n, S.x, S.y))
    return lhs, kp.B0_casteljau(S.P_exact, S.exact["x"], S.exact["y"])


CLAIMS = [
    claim(label="eq1", title="(1) defines the triangular Bézier patch B0 (weights sum to 1)", section="1°",
          printed="(1)", where="definition of B0(x, y) on the triangle", kind=Kind.DEFINITION, statement=B0,
          latex=r"B_0(x,y) = " + sp.latex(B0), symbols={**NET, **TRI},
          strategy=Definition(B0, (x, y), P, net=tri_net,
                              reference=lambda S: kp.B0_casteljau(S.P_exact, S.exact["x"], S.exact["y"])),
          numeric=_eq1, expect=Verdict.PROVED_FIXED,
          note="A definition has no truth value; checked: the weights sum to 1 for each n <= max_n "
               "exactly, and the sum (1) agrees with the triangular de Casteljau algorithm."),
]
