"""Numeric cross-check of a claim with the independent mpmath evaluator (``casteljau.numeric``).

Each claim carries ``numeric(S) -> (lhs, rhs)``, a second encoding of its two sides written with
the evaluator's own functions.  :func:`samples` draws seeded exact rational points from the
claim's symbol domains (interior points and the boundary values of each interval), and
:func:`check` evaluates both sides at ``digits`` digits and reports the largest difference
relative to the size of the terms.

**Samples lie on the declared domain.**  Every value satisfies its symbol's constraint: a degree
``n >= lo`` is drawn from ``lo .. max(max_n, lo)`` (a few values above ``lo`` where ``lo`` exceeds
``max_n``), an index from ``lo .. hi`` with the bounds evaluated at the values already drawn (the
symbols are taken in an order where every bound's symbols come first; a fractional bound is
rounded inwards), a real from its interval.  A chained range that is empty at one sample (``r``
in ``1..n``, ``i`` in ``0..n-r`` at ``n = 0``) rejects that sample only; further samples are
drawn (up to ``4 * count`` attempts) until ``count`` are found.

**Tolerance relative to the magnitude of the terms.**  At each point the difference of the two
sides is divided by ``max(1, scale)``, where ``scale`` is the largest magnitude of the terms that
were summed to evaluate either side: an encoding with ``with_magnitude(S) -> ((lhs, M_lhs),
(rhs, M_rhs))`` (a user's claim: :func:`casteljau.numeric.expr.evaluate_with_magnitude`, the
formula evaluated with every addition replaced by an addition of absolute values) gives it
directly; for an encoding that is a plain Python callable it is the larger of ``|lhs|`` and
``|rhs|``.  The check agrees iff every such error is at most ``10^-(digits-10)``, i.e.
``|lhs - rhs| <= 10^-(digits-10) * max(1, scale)`` at every point: an exactly true identity with
large cancelling terms (the variance sum of the Bernstein basis at ``x = 187/3``) agrees, while a
false one whose difference is far above that bound still disagrees.

**Never vacuous.**  A check that evaluated no point at all (no sample lies on the domain, or the
encoding is undefined everywhere) is ``ok=False`` with the reason, never an agreement.
"""

from __future__ import annotations

import random
from fractions import Fraction
from types import SimpleNamespace
from typing import Any

import mpmath
import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import Derived, IndexRange, Interval, Natural, Points, Positive, Real, Triangle
from casteljau.model.outcome import NumericOutcome


def tolerance(digits: int) -> mpmath.mpf:
    return mpmath.mpf(10) ** (-(digits - 10))


class _Empty(Exception):
    """A bound refers to a symbol without a value at this sample (its range was empty)."""


def _int_bound(expr: Any, env: dict[str, Any], side: str = "lo") -> int:
    e = sp.sympify(expr)
    values = {}
    for s in e.free_symbols:
        v = env.get(str(s), _MISSING)
        if v is None:
            raise _Empty(str(s))
        if v is _MISSING:
            raise ValueError(f"the bound {expr} uses {s}, which has no sampled value")
        values[s] = v
    e = e.xreplace({s: sp.sympify(v) for s, v in values.items()}) if values else e
    if not e.is_Rational:
        raise ValueError(f"the bound {expr} is not a rational number at {values}")
    return int(sp.ceiling(e)) if side == "lo" else int(sp.floor(e))


_MISSING = object()


def _name(sym: Any) -> str:
    return sym if isinstance(sym, str) else (
        "(" + ",".join(map(str, sym)) + ")" if isinstance(sym, tuple) else str(sym))


def _order(symbols: dict[Any, Any]) -> list[tuple[int, Any, Any]]:
    """``(position, symbol, domain)`` in declaration order, except that an index comes after
    every symbol its bounds use (a stable topological order)."""
    items = list(enumerate(symbols.items()))
    names = {_name(sym) for sym, _ in symbols.items()}
    names |= {str(s) for sym, dom in symbols.items() if isinstance(dom, Triangle) for s in sym}

    def deps(dom: Any) -> set[str]:
        if not isinstance(dom, IndexRange):
            return set()
        return {str(s) for b in (dom.lo, dom.hi) if b is not None
                for s in sp.sympify(b).free_symbols} & names

    done: set[str] = set()
    out: list[tuple[int, Any, Any]] = []
    todo = list(items)
    while todo:
        # the first symbol whose bounds are known; on a cycle the declared order (the bound then
        # has no value: an error)
        k = next((k for k, (_, (_, dom)) in enumerate(todo) if deps(dom) <= done), 0)
        pos, (sym, dom) = todo.pop(k)
        out.append((pos, sym, dom))
        done.add(_name(sym))
        if isinstance(dom, Triangle):
            done |= {str(s) for s in sym}
    return out


def samples(symbols: dict[Any, Any], rng: random.Random, count: int, max_n: int = 8,
            conditions: Any = (), apart: Any = ()) -> list[dict[str, Any]]:
    """Exact sample points (ints and Fractions) for the declared symbols, boundary values first.

    Every point satisfies every declared domain and every condition (``({name: c}, c0)``:
    ``sum c * value + c0 >= 0``, a claim file's ``assume``; ``apart``: ``!= 0``); a point where
    a chained index range is empty, or a condition fails, is rejected and more points are drawn
    (see the module docstring).  Fewer than ``count`` points (possibly none) are returned only
    if ``4 * count`` attempts found no more."""
    out: list[dict[str, Any]] = []
    order = _order(symbols)
    k = 0
    while len(out) < count and k < max(count, 4 * count):
        env = _sample(order, rng, k, max_n)
        k += 1
        if env is None or any(v is None for v in env.values()) or not satisfies(conditions, env, apart):
            continue
        out.append(env)
    return out


def satisfies(conditions: Any, env: dict[str, Any], apart: Any = ()) -> bool:
    """Whether ``env`` meets every condition ``({name: c}, c0)``: ``sum c * env[name] + c0 >= 0``,
    and every ``apart`` one (coefficients as text): ``sum c * env[name] + c0 != 0`` (a name
    without a value fails)."""
    return all(all(isinstance(env.get(v), int) for v in cs)
               and sum(c * env[v] for v, c in cs.items()) + c0 >= 0 for cs, c0 in conditions) and \
        all(all(isinstance(env.get(v), int | Fraction) for v in cs)
            and sum(Fraction(c) * env[v] for v, c in cs.items()) + Fraction(c0) != 0
            for cs, c0 in apart)


def _sample(order: list[tuple[int, Any, Any]], rng: random.Random, k: int, max_n: int,
            ) -> dict[str, Any] | None:
    env: dict[str, Any] = {}
    for pos, sym, dom in order:
        # each interval symbol meets its endpoints at a different k (not all at once)
        kk = k + 3 * pos
        name = _name(sym)
        if isinstance(dom, Natural):
            # values in lo .. top, where top >= lo (a degree is never drawn below its minimum)
            top = max_n if dom.lo <= max_n else dom.lo + min(max_n, 4)
            env[name] = dom.lo + (k % (top - dom.lo + 1) if k < 2 * max_n else
                                  rng.randint(0, top - dom.lo))
        elif isinstance(dom, IndexRange):
            try:
                lo = _int_bound(dom.lo, env, "lo")  # no upper bound: a few values above lo
                hi = lo + max(4, max_n // 2) if dom.hi is None else _int_bound(dom.hi, env, "hi")
            except _Empty:
                env[name] = None  # a range it depends on is empty here: no value either
                continue
            if hi < lo:
                env[name] = None  # empty at this sample: the sample is rejected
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
    return env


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


def sides(encoding: Any, ns: SimpleNamespace) -> tuple[Any, Any, mpmath.mpf]:
    """``(lhs, rhs, scale)`` of a numeric encoding at one point: ``scale`` is the largest
    magnitude of the terms summed to evaluate either side (see the module docstring)."""
    with_magnitude = getattr(encoding, "with_magnitude", None)
    if callable(with_magnitude):
        (lhs, m_lhs), (rhs, m_rhs) = with_magnitude(ns)
        return lhs, rhs, max(mpmath.mpf(m_lhs), mpmath.mpf(m_rhs))
    lhs, rhs = encoding(ns)
    return lhs, rhs, mpmath.mpf(0)  # error() takes the larger |side| as the scale


def error(lhs: Any, rhs: Any, scale: Any = 0) -> mpmath.mpf:
    """``max_k |lhs_k - rhs_k| / max(1, scale, max_k |lhs_k|, max_k |rhs_k|)``: the difference
    relative to the magnitude of the terms (absolute near zero)."""
    diff = nm.rel_diff(lhs, rhs)  # relative to max(1, |lhs|, |rhs|)
    scale = mpmath.mpf(scale)
    if scale <= 1:
        return diff

    def flat(v: Any) -> list[Any]:
        return list(v) if hasattr(v, "__len__") and not isinstance(v, (str, bytes)) else [v]

    den = max([mpmath.mpf(1)] + [abs(nm.to_mpf(x)) for v in (lhs, rhs) for x in flat(v)])
    return diff if scale <= den else diff * den / scale


NO_POINTS = "no sample point was evaluated: no numeric evidence (never an agreement)"


def check(claim: Any, digits: int, seed: int, count: int = 40) -> NumericOutcome:
    """Evaluate ``claim.numeric`` at ``count`` seeded points; ``ok`` iff every difference is
    within the tolerance relative to the magnitude of the terms and at least one point was
    evaluated."""
    rng = random.Random(f"{seed}:{claim.id}")
    tol = tolerance(digits)
    worst, worst_at, points = mpmath.mpf(0), None, 0
    with mpmath.workdps(digits):
        for env in samples(claim.symbols, rng, count):
            ns = namespace(env, rng)
            lhs, rhs, scale = sides(claim.numeric, ns)
            err = error(lhs, rhs, scale)
            points += 1
            if err > worst or worst_at is None:
                worst, worst_at = err, {k: str(v) for k, v in env.items()
                                        if not isinstance(v, tuple)}
    out = NumericOutcome(ok=bool(worst <= tol) and points > 0, digits=digits, max_error=worst,
                         points=points, tolerance=tol, worst=worst_at)
    if points == 0:
        out.method, out.reason = f"mpmath: {NO_POINTS}", NO_POINTS
    return out
