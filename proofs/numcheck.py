"""Numeric cross-check of a claim with the independent mpmath evaluator (``casteljau.numeric``).

Each claim carries ``numeric(S) -> (lhs, rhs)``, a second encoding of its two sides written with
the evaluator's own functions.  :func:`samples` draws seeded exact rational points from the
claim's symbol domains (interior points and the boundary values of each interval), and
:func:`check` evaluates both sides at ``digits`` digits and reports the largest difference
relative to the size of the terms.
"""

from __future__ import annotations

import random
from fractions import Fraction
from types import SimpleNamespace
from typing import Any

import mpmath
import sympy as sp

from casteljau import numeric as nm

from .claim import Derived, IndexRange, Interval, Natural, Points, Positive, Real, Triangle
from .outcome import NumericOutcome


def tolerance(digits: int) -> mpmath.mpf:
    return mpmath.mpf(10) ** (-(digits - 10))


def _int_bound(expr: Any, env: dict[str, Any]) -> int:
    e = sp.sympify(expr).subs({sp.Symbol(k, integer=True): v for k, v in env.items()
                               if isinstance(v, int)})
    e = e.subs({s: env[str(s)] for s in e.free_symbols if str(s) in env})
    return int(e)


def samples(symbols: dict[Any, Any], rng: random.Random, count: int, max_n: int = 8,
            ) -> list[dict[str, Any]]:
    """Exact sample points (ints and Fractions) for the declared symbols, boundary values first."""
    out: list[dict[str, Any]] = []
    for k in range(count):
        env: dict[str, Any] = {}
        for pos, (sym, dom) in enumerate(symbols.items()):
            # each interval symbol meets its endpoints at a different k (not all at once)
            kk = k + 3 * pos
            name = sym if isinstance(sym, str) else (
                "(" + ",".join(map(str, sym)) + ")" if isinstance(sym, tuple) else str(sym))
            if isinstance(dom, Natural):
                env[name] = dom.lo + (k % (max_n - dom.lo + 1) if k < 2 * max_n else
                                      rng.randint(0, max_n - dom.lo))
            elif isinstance(dom, IndexRange):
                lo, hi = _int_bound(dom.lo, env), _int_bound(dom.hi, env)
                if hi < lo:
                    env[name] = None
                    continue
                env[name] = [lo, hi][k % 2] if k % 5 == 0 else rng.randint(lo, hi)
            elif isinstance(dom, Interval):
                lo, hi = Fraction(str(dom.lo)), Fraction(str(dom.hi))
                if kk % 7 == 1:
                    env[name] = lo
                elif kk % 7 == 3:
                    env[name] = hi
                else:
                    env[name] = lo + (hi - lo) * nm.random_rational(rng)
            elif isinstance(dom, Triangle):
                pts = nm.boundary_points_triangle()
                pt = pts[k % len(pts)] if k % 3 == 0 else nm.random_point_triangle(rng)
                for s, val in zip(sym, pt, strict=True):
                    env[str(s)] = val
            elif isinstance(dom, Positive):
                env[name] = Fraction(rng.randint(1, 400), rng.randint(1, 97))
            elif isinstance(dom, Real):
                env[name] = Fraction(rng.randint(-400, 400), rng.randint(1, 97))
            elif isinstance(dom, Points):
                env[name] = ("points", dom.dim)
            elif isinstance(dom, Derived):
                continue
        if any(v is None for v in env.values()):
            continue
        out.append(env)
    return out


def namespace(env: dict[str, Any], rng: random.Random, n_key: str = "n") -> SimpleNamespace:
    """mpf values for the sampled symbols; a random net for each declared point family."""
    ns = SimpleNamespace()
    for k, v in env.items():
        if isinstance(v, tuple) and v and v[0] == "points":
            degree = env.get(n_key, 3)
            net = nm.random_net(rng, max(int(degree), 0), dim=v[1])
            setattr(ns, k, {key: tuple(nm.to_mpf(c) for c in p) for key, p in net.items()})
            setattr(ns, k + "_exact", net)
        elif isinstance(v, Fraction):
            setattr(ns, k, nm.to_mpf(v))
        else:
            setattr(ns, k, v)
    ns.exact = dict(env)
    return ns


def check(claim: Any, digits: int, seed: int, count: int = 40) -> NumericOutcome:
    """Evaluate ``claim.numeric`` at ``count`` seeded points; ``ok`` iff every difference is tiny."""
    rng = random.Random(f"{seed}:{claim.id}")
    tol = tolerance(digits)
    worst, worst_at, points = mpmath.mpf(0), None, 0
    with mpmath.workdps(digits):
        for env in samples(claim.symbols, rng, count):
            ns = namespace(env, rng)
            lhs, rhs = claim.numeric(ns)
            err = nm.rel_diff(lhs, rhs)
            points += 1
            if err > worst or worst_at is None:
                worst, worst_at = err, {k: str(v) for k, v in env.items()
                                        if not isinstance(v, tuple)}
    return NumericOutcome(ok=bool(worst <= tol), digits=digits, max_error=worst, points=points,
                          tolerance=tol, worst=worst_at)
