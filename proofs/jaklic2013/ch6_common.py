r"""jaklic2013 Poglavje 6: blossoms of polynomials in R^m and smoothness in blossom form

This module holds the notation and builders its sections share; the claims are in
``ch6_0`` ... ``ch6_2``, one module per section of the text.
((6.1)-(6.9), Izrek 20-23, Lema 1-3).

Claims, in the order of the text:

§6 ``def/affine``, ``def/multiaffine``, ``def/symmetric``, ``ex/p2-blossom``, ``quadform``;
§6.1 ``multiindex``, ``simplex/volume``, ``eq6.1`` (barycentric coordinates as volume ratios),
``bform/bernstein`` (AS PRINTED ``n/alpha!``: refuted), ``bform/bernstein-corrected``,
``bform/basis``, ``lemma1``, ``lemma1/step2``, ``lemma1/step3``, ``lemma1/final``,
``thm20/m1-sigma``, ``thm20/m1-taylor``, ``thm20/m1-blossom``, ``eq6.2``, ``eq6.3``, ``eq6.4``,
``thm20``, ``sigma/diagonal``, ``sigma/homogeneous``, ``sigma/split`` (AS PRINTED with
``beta < alpha``: refuted), ``sigma/split-corrected``, ``alg/modified-casteljau``,
``alg/standard``;
§6.2 ``dirderiv``, ``eq6.5``, ``eq6.6/step``, ``eq6.6`` (Lema 2), ``eq6.6/m1-general``,
``eq6.6/m2-general``, ``lemma3``, ``eq6.7``,
``lemma3/step1``, ``lemma3/step2``, ``lemma3/step3``, ``eq6.8``, ``eq6.8/pbar``, ``thm21``,
``thm21/k0``, ``thm21/k=m-1``, ``eq6.9/step1``, ``eq6.9/step2``, ``eq6.9/step3``, ``eq6.9``,
``eq6.9/iff``, ``thm22``, ``thm23/rings``, ``thm23``, ``ex/m1-spline``, ``ex/type1-S42``.

Everything here is for fixed dimensions m and degrees n (PROVED_FIXED at most): polynomials are
built with independent symbolic coefficients (power form or B-form on concrete rational
simplices) and every identity is decided by exact expansion over Q; the "iff" statements
(Izrek 21-23, (6.8), (6.9)) are equalities of linear subspaces of the coefficients of the pieces
(:class:`~casteljau.strategies.simplex.SameSubspace`: ranks of exact rational matrices).
Numeric cross-checks use
:mod:`casteljau.numeric.simplex` (mpmath).
"""

from __future__ import annotations

import random
from collections.abc import Sequence
from fractions import Fraction
from typing import Any

import mpmath
import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import Natural, Verdict
from casteljau.strategies.simplex import (
    coords,
    multi_indices,
)

S6, S61, S62 = "6", "6.1", "6.2"
NAT = {sp.Symbol("n", integer=True): Natural(0)}
FIXED = Verdict.PROVED_FIXED
#: concrete rational m-simplices (vertices v^(1), ..., v^(m+1)) for fixed-degree identities
SIMPLEX = {1: ((-1,), (2,)), 2: ((0, 0), (3, 1), (1, 2)), 3: ((0, 0, 0), (2, 0, 1), (1, 3, 0),
                                                             (0, 1, 2))}
#: degree caps per dimension so that a default run stays fast
CAP = {1: 5, 2: 4, 3: 3}




def _x(build: Any) -> Any:
    """Both sides expanded first (all sides here are polynomials over Q; PerDegree then cancels
    their difference, which is immediate on expanded forms)."""
    def run(n: int) -> list:
        return [(sp.expand(a), sp.expand(c)) for a, c in build(n)]
    run.__name__ = getattr(build, "__name__", "build")
    return run


def _ms(n: int) -> list[int]:
    return [m for m in (1, 2, 3) if n <= CAP[m]]


def _args(n: int, m: int, name: str = "y") -> list[tuple[sp.Symbol, ...]]:
    return [coords(f"{name}{k + 1}_", m) for k in range(n)]


def _rand_pt(rng: random.Random, m: int) -> tuple[Fraction, ...]:
    return tuple(nm.random_rational(rng, -2, 2) for _ in range(m))


def _rand_power(rng: random.Random, m: int, n: int) -> dict[tuple[int, ...], Fraction]:
    return {g: nm.random_rational(rng, -3, 3) for d in range(n + 1) for g in multi_indices(d, m)}


def _rand_net(rng: random.Random, n: int, k: int) -> dict[tuple[int, ...], Fraction]:
    return {a: nm.random_rational(rng, -3, 3) for a in multi_indices(n, k)}


def _power_eval(a: dict, x: Sequence[Any]) -> mpmath.mpf:
    return mpmath.fsum(nm.to_mpf(c) * mpmath.fprod([nm.to_mpf(xi) ** e for xi, e in zip(x, g,
                                                                                        strict=True)])
                       for g, c in a.items())


# ------------------------------------------------------------------------------------------------
