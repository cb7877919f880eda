r"""jaklic2013 Poglavje 5: triangular Bézier patches (§5.1-§5.10, (5.1)-(5.30), Izrek 16-19).

This module holds the notation and builders every section shares; the claims are in ``ch5_1``
... ``ch5_10``, one module per section of the text.

Claims, in the order of the text:

§5.1 ``eq5.1`` (unique barycentric coordinates), ``eq5.1/sign`` (AS PRINTED: refuted at the
boundary), ``eq5.1/sign-corrected``, ``fig5.1``, ``eq5.2``, ``bary/affine/step1``,
``bary/affine/step2``, ``bary/affine/step3``, ``bary/affine``, ``eq5.3``, ``eq5.3/affine-map``;
§5.2 ``tri/scheme-n4``, ``tri/dimPn``, ``eq5.4``, ``tri/affine``, ``tri/param-affine``,
``tri/convex-hull``, ``tri/boundary-curves``, ``tri/boundary-curves/casteljau``;
§5.3 ``tri/blossom/symmetric``, ``tri/blossom/multiaffine``, ``tri/blossom/diagonal``,
``thm16``, ``thm16/step1``, ``eq5.6`` (AS PRINTED with ``e_2^<i>``: refuted),
``eq5.6-corrected``, ``eq5.7``;
§5.4 ``eq5.8``, ``thm17``, ``thm17/step1``, ``thm17/step2``, ``thm17/step3``, ``thm18/base``,
``thm18/step3``, ``thm18/step4``, ``thm18``, ``eq5.11``, ``eq5.12``;
§5.5 ``eq5.13``, ``tri/partial/line1``, ``tri/partial/line2``, ``tri/partial/line3``,
``tri/partial/v``, ``tri/partial/w``, ``eq5.14``, ``eq5.15``, ``eq5.16``, ``eq5.17``,
``eq5.18``, ``eq5.19/step``, ``eq5.19``, ``eq5.20/swap``, ``eq5.20``, ``eq5.20/r1``,
``tri/tangent-plane``, ``tri/tangent-plane/corner``, ``eq5.21/edge``, ``eq5.21``,
``eq5.21/rows``;
§5.6 ``eq5.22``, ``eq5.22/casteljau``, ``eq5.22/edge``, ``tri/extension/extrapolation``,
``tri/subdivision``, ``tri/subdivision/convex``, ``tri/subdivision/convergence`` (numeric);
§5.7 ``eq5.23/only-if``, ``eq5.23/if``, ``eq5.23/C0``, ``eq5.23/C1``, ``tri/C1/coplanar``,
``tri/C1/coplanar-insufficient``;
§5.8 ``eq5.24``, ``thm19/step``, ``thm19``, ``thm19/convex``, ``thm19/convergence`` (numeric);
§5.9 ``tri/linear-precision/step``, ``tri/linear-precision``, ``eq5.26``;
§5.10 ``eq5.27``, ``eq5.27/convex``, ``eq5.27/affine``, ``eq5.28``, ``eq5.28/levels``,
``tri/weight-points``, ``tri/n2/p-on-segments`` (AS PRINTED: refuted),
``tri/n2/p-on-segments-corrected``, ``tri/n2/arbitrary-q``, ``eq5.29``, ``eq5.30`` (AS PRINTED
without binomials: refuted), ``eq5.30-corrected``.

General proofs use sums over ``b[i, j, k]`` with ``k = n - i - j`` and the triangular Bernstein
polynomial ``B^n_{ijk} = binom(n, i) binom(n-i, j) u^i v^j w^k`` (the zero convention of (5.8):
a binomial with an out-of-range lower index is 0); ``u, v, w`` are independent (homogeneous
form), which is how (5.4) and (5.8) read, and ``u + v + w = 1`` enters only where the text uses
it (then as a relation, Groebner basis).  Fixed-degree claims build both sides with one scalar
symbol per control point.  The numeric encodings use only mpmath, fractions and
:mod:`casteljau.numeric` (``casteljau.numeric.triangular``).
"""

from __future__ import annotations

import random
from fractions import Fraction
from math import factorial
from typing import Any

import mpmath
import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import Claim, Natural, Triangle
from casteljau.model.outcome import NumericOutcome
from casteljau.numeric import triangular as tr
from casteljau.strategies.core import N
from casteljau.strategies.numcheck import tolerance
from casteljau.strategies.per_degree import numeric_pairs
from casteljau.symbolic.functions import binom
from casteljau.symbolic.linear import LinearDomain

from .common import b, i, j, n, u, v, w

S51, S52, S53, S54, S55 = "5.1", "5.2", "5.3", "5.4", "5.5"
S56, S57, S58, S59, S510 = "5.6", "5.7", "5.8", "5.9", "5.10"
d, e, f = sp.symbols("d e f", real=True)  # a direction d = (d, e, f)
l1, l2, s_ = sp.symbols("l1 l2 s", integer=True)
U3 = (u, v, w)
U1 = (u, v, 1 - u - v)  # on u + v + w = 1
TRI_UV = {(u, v): Triangle()}  # the instances' (u, v): a point of the triangle
DIR = (d, e, -d - e)  # a direction, d + e + f = 0
UNIT = ((1, 0, 0), (0, 1, 0), (0, 0, 1))
NAT = {n: Natural(0)}
HOM = (u, v, w)  # independent parameters (homogeneous form); nonzero where a power u^(i-1) occurs




def before(claims: list[Claim], label: str) -> int:
    """The position of a claim in ``claims`` (an insertion keeps the order of the text)."""
    return [c.label for c in claims].index(label)


def eq(a: Any, c: Any) -> sp.Eq:
    return sp.Eq(sp.sympify(a), sp.sympify(c), evaluate=False)


def sym(text: str) -> sp.Symbol:
    """A printed object as a symbol (for statements stated in words or with multi-indices)."""
    return sp.Symbol(text)


# -- general (symbolic n) building blocks ---------------------------------------------------


def tri_bern(m: Any, a: Any, c: Any, X: tuple = U3) -> sp.Expr:
    """B^m_{a, c, m-a-c}(X) with the zero convention."""
    return binom(m, a) * binom(m - a, c) * X[0] ** a * X[1] ** c * X[2] ** (m - a - c)


def tri_bern_times(q: int, m: Any, a: Any, c: Any, X: tuple = U3) -> sp.Expr:
    """X_q * B^m_{a, c, m-a-c}(X) with the factor X_q absorbed into its power (so that no
    negative power occurs where the zero convention kills the term)."""
    ex = [a, c, m - a - c]
    ex[q] = ex[q] + 1
    return binom(m, a) * binom(m - a, c) * X[0] ** ex[0] * X[1] ** ex[1] * X[2] ** ex[2]


def sum_tri(term: sp.Expr, m: Any, a: sp.Symbol = i, c: sp.Symbol = j) -> sp.Sum:
    """sum_{|(a, c, m-a-c)| = m} term."""
    return sp.Sum(sp.Sum(term, (c, 0, m - a)), (a, 0, m))


PATCH = sum_tri(b[i, j, n - i - j] * tri_bern(n, i, j), n)  # (5.11)
NPOS = LinearDomain((N,), [N - 1])  # n >= 1


# -- numeric helpers (mpmath, fractions and casteljau.numeric only) -------------------------


def fr(rng: random.Random, lo: int = -9, hi: int = 9, den: int = 13) -> Fraction:
    return Fraction(rng.randint(lo * den, hi * den), den)


def nnet(rng: random.Random, deg: int, dim: int = 3) -> dict:
    return {key: tuple(fr(rng) for _ in range(dim)) for key in tr.multi_indices(deg)}


def nbary(rng: random.Random, total: int = 1, spread: int = 1) -> tuple[Fraction, ...]:
    a, c = fr(rng, -spread, 1 + spread, 37), fr(rng, -spread, 1 + spread, 41)
    return (a, c, total - a - c)


def ninside(rng: random.Random) -> tuple[Fraction, ...]:
    a, c = Fraction(rng.randint(1, 40), 97), Fraction(rng.randint(1, 40), 97)
    return (a, c, 1 - a - c)


def nweights(rng: random.Random, deg: int) -> dict:
    return {key: Fraction(rng.randint(1, 60), rng.randint(1, 9)) for key in tr.multi_indices(deg)}


def mp(x: Any) -> mpmath.mpf:
    return nm.to_mpf(x)


def nsum(points: list, coeffs: list) -> tuple:
    dim = len(points[0])
    return tuple(
        mpmath.fsum(mp(c) * mp(p[q]) for c, p in zip(coeffs, points, strict=True)) for q in range(dim)
    )


def nbern_sum(net: dict, U: tuple) -> tuple:
    """sum b_i B_i(U) written out here with the printed multinomial (5.8)."""
    keys_ = list(net)
    return nsum(
        [net[key] for key in keys_],
        [
            mpmath.mpf(factorial(sum(key)))
            / (factorial(key[0]) * factorial(key[1]) * factorial(key[2]))
            * mp(U[0]) ** key[0]
            * mp(U[1]) ** key[1]
            * mp(U[2]) ** key[2]
            for key in keys_
        ],
    )


def along(U: tuple, D: tuple, x: Any) -> list:
    return [mp(a) + x * mp(c) for a, c in zip(U, D, strict=True)]


def ndiff_dir(net: dict, U: tuple, D: tuple, order: int) -> tuple:
    """d^order/dt^order b(U + t D) at t = 0 (mpmath.diff of the Bernstein sum; independent of
    the blossom formulas being checked)."""
    return tr.directional_derivative_taylor(net, U, D, order)


def flat(p: Any) -> list:
    return list(p) if isinstance(p, (tuple, list)) else [p]


def check_all(trials: Any, count: int = 12, method: str = "mpmath") -> Any:
    return numeric_pairs(trials, count=count, method=method)


def bool_check(trial: Any, count: int = 30, method: str = "mpmath") -> Any:
    """A numeric experiment ``trial(rng) -> message or ''`` (ok iff no message)."""

    def check(digits: int, seed: int) -> NumericOutcome:
        rng = random.Random(seed)
        bad: list[str] = []
        with mpmath.workdps(digits):
            for _ in range(count):
                msg = trial(rng)
                if msg:
                    bad.append(msg)
        return NumericOutcome(
            ok=not bad,
            digits=digits,
            max_error=mpmath.mpf(len(bad)),
            points=count,
            tolerance=tolerance(digits),
            method=method,
            worst={"violations": bad[:3]} if bad else None,
        )

    return check


def srng(S: Any) -> random.Random:
    """A generator seeded by a numeric sample (for the extra random data of a sample)."""
    return random.Random(repr(sorted((k, str(x)) for k, x in S.exact.items())))
