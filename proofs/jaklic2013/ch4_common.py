r"""jaklic2013 Poglavje 4: tensor-product Bézier surfaces ((4.1)-(4.17), Izrek 15, subdivision).

This module holds the notation and builders its sections share; the claims are in ``ch4_1_1``
... ``ch4_1_8``, one module per section of the text.
Claims, in the order of the text:
§4.1.1 ``eq4.1``, ``eq4.2``, ``eq4.1/paraboloid``, ``eq4.1/corners``, ``eq4.1/bilinear``, ``eq4.1/isolines``,
``eq4.3``, ``eq4.3/u-first``, ``eq4.3/biaffine``;
§4.1.2 ``eq4.4/base``, ``eq4.4/step``, ``eq4.4/intermediate``, ``eq4.4``, ``eq4.4/unequal``;
§4.1.3 ``eq4.5``, ``eq4.6``, ``eq4.7``, ``eq4.7/curve-v0``, ``tensor/iso/v``, ``tensor/iso/v/casteljau``,
``tensor/iso/u``, ``eq4.8``, ``eq4.8/product-weights``, ``eq4.8/not-product``;
§4.1.4 ``tensor/affine-invariance/linearity``, ``tensor/affine-invariance``, ``tensor/not-projective``,
``eq4.9/nonneg``, ``eq4.9/nested``, ``eq4.9``,
``tensor/convex-hull``, ``tensor/boundary-curves``, ``tensor/corners``;
§4.1.5 ``eq4.10``, ``eq4.11``, ``eq4.11/v``, ``eq4.12/stepwise``, ``eq4.12``,
``eq4.12/direct``;
§4.1.6 ``eq4.13/line1``, ``eq4.13/du``, ``eq4.13/dv``, ``eq4.13/base``, ``eq4.13/step``,
``eq4.13``, ``eq4.13/v-step``, ``eq4.13/v``, ``eq4.14/step``, ``eq4.14``, ``eq4.15/step``,
``eq4.15``, ``eq4.15/u1-step``, ``eq4.15/u1``, ``eq4.15/locality``;
§4.1.7 ``eq4.17/chain-step``, ``eq4.17/chain``, ``eq4.17``, ``eq4.17/coefficients``, ``thm15``,
``thm15/r1`` (AS PRINTED, ratio Δu_I : Δu_{I+1}: refuted), ``thm15/r1-corrected``;
§4.1.8 ``tensor/subdivision/u``, ``tensor/subdivision/v``, ``tensor/subdivision/four``,
``tensor/subdivision/smooth``.

Not encoded: the variation-diminishing remark (the text says the property is not defined for
surfaces) and the remark that the other three boundary curves could serve as the initial curve
(covered by ``tensor/iso/u`` and ``tensor/boundary-curves``).

A net is ``b[i, j]`` (``i = 0..m`` in u, ``j = 0..n`` in v), independent indexed points.  The
exact method for fixed degrees expands both sides on python-flint polynomials whose generators
are the control points (:class:`~casteljau.strategies.tensor.Poly`), for every ``m, n <= 8``
(fewer where noted).
The general proofs are the core strategies: ``SumIdentity`` (sums differentiated summand by
summand by :func:`casteljau.symbolic.sums.differentiate`) and ``Deduction`` from registered
premises, each paired with its exact fixed-degree check by ``Argued``.
The numeric encodings use only mpmath and :mod:`casteljau.numeric` (``numeric/tensor.py``), with
nets drawn from a generator seeded by the sample.
"""

from __future__ import annotations

import random
from fractions import Fraction

import mpmath
import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import (
    Interval,
    Natural,
    Points,
)
from casteljau.strategies.tensor import PairCheck, Poly
from casteljau.symbolic.exact import Exact
from casteljau.symbolic.functions import bern
from casteljau.symbolic.linear import LinearDomain

from .common import KEY, b, i, j, m, n, u, v

s, l = sp.symbols("s l", integer=True)  # noqa: E741 - the text's index names
vh, uh, c = sp.symbols(r"\hat{v} \hat{u} c", real=True)
UV = {u: Interval(0, 1), v: Interval(0, 1)}
MN = {b: Points(3), m: Natural(0), n: Natural(0), **UV}
D_MN = LinearDomain((m, n), [m, n])


def _id(label: str) -> str:
    return f"{KEY}:{label}"




# -- numeric helpers (mpmath and casteljau.numeric only) --------------------------------------
def _rng(S, tag: str) -> random.Random:
    key = sorted((kk, str(vv)) for kk, vv in S.exact.items() if not isinstance(vv, tuple))
    return random.Random(f"{tag}:{key}")


def _rnet(S, mm: int, nn: int, tag: str = "b", dim: int = 3) -> list[list[tuple]]:
    """A seeded random net of degree (mm, nn) (exact Fractions) for the sample S."""
    rng = _rng(S, tag)
    return [[tuple(Fraction(rng.randint(-400, 400), rng.randint(1, 97)) for _ in range(dim))
             for _ in range(nn + 1)] for _ in range(mm + 1)]


def _rweights(S, mm: int, nn: int, tag: str = "w") -> list[list[Fraction]]:
    rng = _rng(S, tag)
    return [[Fraction(rng.randint(1, 400), rng.randint(1, 97)) for _ in range(nn + 1)]
            for _ in range(mm + 1)]


def _bs(deg: int, kk: int, x) -> mpmath.mpf:
    return nm.bernstein(kk, deg, x) if 0 <= kk <= deg else mpmath.mpf(0)


def _sum2(net, x, y) -> tuple:
    """sum_i sum_j net[i][j] B_i^m(x) B_j^n(y), written out here (not the module's function)."""
    mm, nn = len(net) - 1, len(net[0]) - 1
    return tuple(mpmath.fsum(_bs(mm, a, x) * _bs(nn, q, y) * nm.to_mpf(net[a][q][d])
                             for a in range(mm + 1) for q in range(nn + 1))
                 for d in range(len(net[0][0])))


def _vec(p) -> tuple:
    return tuple(nm.to_mpf(x) for x in p)


def _lin(*terms) -> tuple:
    """sum of coefficient * point."""
    dim = len(terms[0][1])
    return tuple(mpmath.fsum(nm.to_mpf(cf) * nm.to_mpf(p[d]) for cf, p in terms) for d in range(dim))


# -- exact helpers ----------------------------------------------------------------------------
def _sum_pairs(lhs: sp.Expr, rhs: sp.Expr, cont: tuple, cap: int = 8, lo=(0, 0),
               extra: dict | None = None) -> PairCheck:
    """Exact check of a statement in m, n (SymPy sums) on flint, for every m, n <= cap."""

    def check(a: int, cc: int) -> tuple[bool, dict | None]:
        E = Exact(cont)
        env = {m: a, n: cc, **(extra or {})}
        ok = E.equal(E.evaluate(lhs, env), E.evaluate(rhs, env))
        return ok, None if ok else {"m": a, "n": cc}

    def family(top: int) -> tuple[sp.Expr, sp.Expr, tuple, list]:
        # the kernel evaluates the sides itself at each point (no SymPy substitution)
        fixed = dict(extra or {})
        cons = [m - lo[0], top - m, n - lo[1], top - n]
        cons += [g for sym, val in fixed.items() for g in (sym - val, val - sym)]
        return lhs, rhs, (m, n, *fixed), cons

    return PairCheck(check, "exact for fixed degrees only", cap, lo, family=family)


def _ring(a: int, cc: int, cont=("u", "v"), nets=None) -> tuple[Poly, list]:
    P = Poly(cont, nets or {"b": (a + 1, cc + 1)})
    return P, P.net("b")


S_MN = sp.Sum(b[i, j] * bern(i, m, u) * bern(j, n, v), (i, 0, m), (j, 0, n))
