r"""Shared notation of gms2006 (Grigoriev, Malozemov, Sergeev, 19 December 2006).

The rational quadratic Bézier curve (1) with positive weights ``w0, w1, w2`` and control points
``P0, P1, P2`` (independent symbols: the identities are linear in the points, so one scalar
symbol per point stands for every coordinate),

.. math::
   \mathfrak{R}(u) = \frac{w_0(1-u)^2P_0 + 2w_1(1-u)uP_1 + w_2u^2P_2}{w},\quad
   w = w_0(1-u)^2 + 2w_1(1-u)u + w_2u^2,

its barycentric coordinates ``lam0, lam1, lam2`` (2) and ``mu = w1^2/(w0 w2)`` of (3).
Numeric encodings use :mod:`casteljau.numeric` and mpmath only.
"""

from __future__ import annotations

from functools import partial
from typing import Any

import sympy as sp

from casteljau.model.claim import Claim, Interval, Kind, Positive, Real, Source, Verdict
from casteljau.model.claim import claim as make_claim
from casteljau.strategies.core import PolyIdentity

KEY = "gms2006"
#: the one claim constructor, bound to this document (every argument by keyword)
claim = partial(make_claim, doc=KEY)
u, t, lam = sp.symbols("u t lambda", real=True)
w0, w1, w2 = sp.symbols("w0 w1 w2", positive=True)
P0, P1, P2 = sp.symbols("P0 P1 P2", real=True)
l0, l1, l2 = sp.symbols("lambda0 lambda1 lambda2", real=True)
W = w0 * (1 - u) ** 2 + 2 * w1 * (1 - u) * u + w2 * u**2
R = (w0 * (1 - u) ** 2 * P0 + 2 * w1 * (1 - u) * u * P1 + w2 * u**2 * P2) / W
LAM = (w0 * (1 - u) ** 2 / W, 2 * w1 * (1 - u) * u / W, w2 * u**2 / W)
MU = w1**2 / (w0 * w2)
WEIGHTS = (w0, w1, w2)
SYM = {u: Interval(0, 1), w0: Positive(), w1: Positive(), w2: Positive(), P0: Real(), P1: Real(),
       P2: Real()}
SYM_OPEN = {**SYM, u: Interval("1/97", "96/97")}


def src(section: str, label: str, where: str) -> Source:
    return Source(KEY, section, label, where)


def lam_num(S: Any) -> tuple[Any, Any, Any]:
    """(lam0, lam1, lam2) of (2), as the evaluator computes them."""
    from casteljau import numeric as nm

    return nm.barycentric_weights2(S.w0, S.w1, S.w2, S.u)


def identity(*, label: str, title: str, section: str, printed: str, where: str, lhs: sp.Expr,
             rhs: sp.Expr, numeric: Any, symbols: dict | None = None, cont: tuple = (u,),
             expect: Verdict, corrected_by: str | None = None,
             corrects: str | None = None, uses: tuple[str, ...] = (), note: str = "",
             **kw: Any) -> Claim:
    """An identity of rational functions (no indices): proved for all parameter values."""
    latex = sp.latex(sp.Eq(lhs, rhs, evaluate=False))
    for key, word in (("subs", "where"), ("relations", "on")):
        if kw.get(key):
            items = kw[key].items() if key == "subs" else ((r, 0) for r in kw[key])
            latex += rf"\quad\text{{{word} }} " + ",\\ ".join(
                f"{sp.latex(a)} = {sp.latex(b)}" for a, b in items)
    return claim(label=label, title=title, section=section, printed=printed, where=where, kind=Kind.IDENTITY,
                 statement=sp.Eq(lhs, rhs, evaluate=False), latex=latex, symbols=symbols or SYM,
                 strategy=PolyIdentity(lhs, rhs, cont, **kw), numeric=numeric, expect=expect,
                 corrected_by=corrected_by, corrects=corrects, uses=uses, note=note)
