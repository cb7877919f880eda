r"""jaklic2013 Poglavje 3, §3.11 (end) - §3.18: variation diminishing (Izrek 11), degree

This module holds the notation and builders its sections share; the claims are in
``ch3_11`` ... ``ch3_11_converse``, one module per section of the text.
reduction ((3.35)-(3.37)), Bézier functions (3.38), integrals ((3.39)-(3.41), Izrek 12), the
barycentric and blossom forms ((3.42)-(3.47)), rational Bézier curves (Izrek 13, (3.48)-(3.57))
and composite curves ((3.58)-(3.62), Izrek 14, C^1, G^1).

Claims, in the order of this module: ``thm11``, ``thm11/elevation-step``, ``thm11/corollary``,
``eq3.35``, ``eq3.36``, ``eq3.37``, ``eq3.36/recovers``, ``eq3.38``, ``eq3.38/interval``,
``eq3.39``, ``thm12/line1``, ``thm12/line2``, ``thm12``, ``thm12/iterate``,
``eq3.41/telescoping``, ``eq3.41/antiderivative``, ``eq3.41/ends``, ``eq3.41``, ``eq3.40``,
``eq3.42`` (as printed: refuted), ``eq3.42-corrected``, ``eq3.42/classic``, ``eq3.43/base``,
``eq3.43/step``, ``eq3.43/point``, ``eq3.43``, ``eq3.43/vector-sum``, ``eq3.43/vector``,
``eq3.44``, ``eq3.46/partials``, ``eq3.46``, ``eq3.46/second``, ``eq3.46/blossom-last``,
``eq3.46/blossom``, ``eq3.47/blossom-form``, ``eq3.47``, ``eq3.47/order``, ``euler``, ``thm13``,
``eq3.49``, ``thm13/unit-weights``, ``eq3.50/lift``, ``eq3.50``, ``eq3.51``, ``eq3.53/q0``,
``cross-ratio``, ``eq3.54``, ``eq3.55`` (as printed: refuted), ``eq3.55-corrected``,
``eq3.56/product``, ``eq3.56``, ``leibniz``, ``eq3.57``, ``eq3.58``, ``eq3.59``,
``eq3.59/free-end``, ``thm14``, ``thm14/if``, ``thm14/only-if``, ``eq3.61/step``, ``eq3.61``,
``eq3.62``, ``eq3.62/ratio``, ``g1/from-c1``, ``g1/reparam``, ``thm11/converse/curvature``,
``thm11/converse/half-plane``, ``thm11/converse/polygon``, ``thm11/corollary-converse``.

Fixed-degree claims build both sides as explicit rational functions of independent scalar
control points ``b0, b1, ...`` (one symbol per point stands for every coordinate), positive
weights ``w0, w1, ...`` and the parameters; derivatives are carried out exactly.  The numeric
encodings use only mpmath, fractions and :mod:`casteljau.numeric`.
"""

from __future__ import annotations

import random
from fractions import Fraction
from typing import Any

import mpmath
import sympy as sp

from casteljau import numeric as nm

S311, S314, S315 = "3.11", "3.14", "3.15"
S316, S317, S3171, S318 = "3.16", "3.17", "3.17.1", "3.18"
h0, h1, alpha = sp.symbols("h0 h1 alpha", positive=True)  # Δu_0, Δu_1, the G^1 factor
l_ = sp.Symbol("l", integer=True)
x_ = sp.Symbol("x", real=True)
i_ = sp.Symbol("i", integer=True)
d1, d2 = sp.symbols("d1 d2", real=True)  # a direction vector d = (d1, d2)
POS = (h0, h1)


def B(k_: int, m_: int, x: Any) -> sp.Expr:
    """B_k^m(x) at fixed integers (zero outside 0..m)."""
    if k_ < 0 or k_ > m_:
        return sp.S.Zero
    return sp.binomial(m_, k_) * x**k_ * (1 - x) ** (m_ - k_)


def pts(count: int, name: str = "b") -> list[sp.Symbol]:
    return list(sp.symbols(f"{name}0:{count}", real=True))


def wts(count: int) -> list[sp.Symbol]:
    return list(sp.symbols(f"w0:{count}", positive=True))


def bez(cs: list[Any], x: Any) -> sp.Expr:
    m_ = len(cs) - 1
    return sp.Add(*[c * B(k_, m_, x) for k_, c in enumerate(cs)])


def hom(cs: list[Any], uu: Any, vv: Any) -> sp.Expr:
    """The barycentric form (3.42): sum_{i+j=m} m!/(i! j!) u^i v^j c_j."""
    m_ = len(cs) - 1
    return sp.Add(*[sp.factorial(m_) / (sp.factorial(m_ - jj) * sp.factorial(jj)) * uu ** (m_ - jj)
                    * vv**jj * c for jj, c in enumerate(cs)])


def casteljau_levels(cs: list[Any], steps: list[tuple[Any, Any]]) -> list[list[sp.Expr]]:
    """(3.43) with the argument ``steps[r-1] = (u_r, v_r)`` at level r."""
    levels = [list(cs)]
    for uu, vv in steps:
        prev = levels[-1]
        levels.append([uu * prev[k_] + vv * prev[k_ + 1] for k_ in range(len(prev) - 1)])
    return levels


def fwd(cs: list[Any], r_: int) -> list[Any]:
    """Forward differences Δ^r c_j."""
    out = list(cs)
    for _ in range(r_):
        out = [out[k_ + 1] - out[k_] for k_ in range(len(out) - 1)]
    return out




# -- numeric helpers (mpmath, Fractions, casteljau.numeric only) ------------------------------


def rq(rng: random.Random, lo: int = -5, hi: int = 5) -> Fraction:
    return nm.random_rational(rng, lo, hi, 97)


def mp(x: Any) -> mpmath.mpf:
    return nm.to_mpf(x)


def nbez(cs: list[Any], x: Any) -> Any:
    m_ = len(cs) - 1
    return mpmath.fsum(nm.bernstein(k_, m_, x) * c for k_, c in enumerate(cs))


def npoints(rng: random.Random, count: int) -> list[mpmath.mpf]:
    return [mp(rq(rng)) for _ in range(count)]


def nweights(rng: random.Random, count: int) -> list[mpmath.mpf]:
    return [mp(Fraction(rng.randint(1, 400), rng.randint(1, 97))) for _ in range(count)]


def npar(rng: random.Random) -> mpmath.mpf:
    return mp(Fraction(rng.randint(1, 96), 97))


def nrat(cs: list[Any], ws: list[Any], x: Any) -> Any:
    return nm.rational_bezier([(c,) for c in cs], ws, x)[0]


def ndiff(f: Any, x: Any, k_: int) -> Any:
    return f(x) if k_ == 0 else mpmath.diff(f, x, k_)


def nlevels(cs: list[Any], uu: Any, vv: Any, r_: int) -> list[Any]:
    lev = list(cs)
    for _ in range(r_):
        lev = [uu * lev[k_] + vv * lev[k_ + 1] for k_ in range(len(lev) - 1)]
    return lev
