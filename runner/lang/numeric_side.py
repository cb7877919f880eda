"""The numeric side of a user's claim: both sides by the independent mpmath evaluator
(:mod:`casteljau.numeric.expr`) on the parsed formula, at seeded sample points of the declared
domain; for a relation, how far it fails at each point.  Nothing here reads the SymPy side."""

from __future__ import annotations

import random
from fractions import Fraction
from typing import Any

import mpmath

from casteljau import numeric as nm
from casteljau.model.claim import Interval, Natural
from casteljau.model.outcome import NumericOutcome
from casteljau.numeric import expr as nexpr
from casteljau.strategies import numcheck

__all__ = ["numeric_check", "simple_points"]


def simple_points(claim: Any, envs: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Sample points with the simple fractions ``1/2, 1/3, 2/3 ...`` of each interval first
    (where a relation is often tight), then ``envs``: the points both the exact search and the
    numeric check of a relation visit."""
    simple = (Fraction(1, 2), Fraction(1, 3), Fraction(2, 3), Fraction(1, 4), Fraction(3, 4),
              Fraction(1, 5), Fraction(4, 5))
    boxes = {str(s): dom for s, dom in claim.symbols.items() if isinstance(dom, Interval)}
    firsts = [{**env, **{x: Fraction(str(dom.lo)) + q * (Fraction(str(dom.hi)) - Fraction(
        str(dom.lo))) for x, dom in boxes.items()}} for env, q in zip(envs, simple, strict=False)]
    return firsts + envs


# -- the numeric encoding: the mpmath evaluator on the parsed formula ----------------------------
class _Encoding:
    """``claim.numeric``: both sides by the mpmath evaluator, points from a seeded family."""

    def __init__(self, lhs: Any, rhs: Any, dims: dict[str, int], rel: str = "=") -> None:
        self.asts, self.dim, self.rel = (lhs, rhs), max(dims.values(), default=3) or 3, rel
        self.dims = dims

    def _env(self, ns: Any) -> tuple[dict[str, Any], nexpr.PointFamily]:
        env = {k: (v if isinstance(v, int) else nm.to_mpf(v)) for k, v in ns.exact.items()
               if not isinstance(v, tuple)}
        seed = repr(sorted((k, str(v)) for k, v in ns.exact.items()))
        return env, nexpr.PointFamily(seed, self.dim, self.dims)

    def side(self, ns: Any, which: int) -> Any:
        env, points = self._env(ns)
        return nexpr.evaluate(self.asts[which], env, points)

    def __call__(self, ns: Any) -> tuple[Any, Any]:
        (a, _), (b, _) = self.with_magnitude(ns)
        return a, b

    def with_magnitude(self, ns: Any) -> tuple[tuple[Any, Any], tuple[Any, Any]]:
        """``((lhs, M_lhs), (rhs, M_rhs))``: both sides with the magnitude of their terms
        (:func:`casteljau.numeric.expr.evaluate_with_magnitude`), the scale of the tolerance."""
        env, points = self._env(ns)
        (a, ma), (b, mb) = (nexpr.evaluate_with_magnitude(x, env, points) for x in self.asts)
        a, b = self._pad(a, b)
        if self.rel == "=":
            return (a, ma), (b, mb)
        return (self._violation(a, b, max(mpmath.mpf(ma), mpmath.mpf(mb))), ma), (0, mb)

    def _violation(self, a: Any, b: Any, scale: Any) -> Any:
        """How far the relation fails at a point (0 where it holds): for ``<=`` the excess
        ``a - b``; a strict relation fails where the sides are within the rounding of the
        working precision (``tol * scale``); ``!=`` fails where they are that close."""
        if isinstance(a, tuple) or isinstance(b, tuple):
            raise TypeError("a relation between points")
        room = numcheck.tolerance(mpmath.mp.dps) * max(mpmath.mpf(1), scale)
        gap = nm.to_mpf(b) - nm.to_mpf(a) if self.rel in ("<=", "<") else \
            nm.to_mpf(a) - nm.to_mpf(b)
        if self.rel == "!=":
            return 0 if abs(gap) > room else 1
        if self.rel in ("<", ">"):
            return 0 if gap > room else max(mpmath.mpf(1), -gap)
        return 0 if gap >= 0 else -gap

    @staticmethod
    def _pad(a: Any, b: Any) -> tuple[Any, Any]:
        if isinstance(a, tuple) and not isinstance(b, tuple) and b == 0:
            b = tuple(mpmath.mpf(0) for _ in a)
        if isinstance(b, tuple) and not isinstance(a, tuple) and a == 0:
            a = tuple(mpmath.mpf(0) for _ in b)
        return a, b


def numeric_check(claim: Any, digits: int, seed: int, count: int = 40,
                  at: tuple[dict[str, Any], ...] = ()) -> NumericOutcome | None:
    """:func:`numcheck.check` for a user's claim: a sample point where both sides are undefined
    (``1/t`` at ``t = 0``) is skipped; one where only one side is undefined is a disagreement.
    Differences are relative to the magnitude of the terms (:func:`numcheck.error`); a check
    that evaluated no point is ``ok=False`` with the reason (never a vacuous agreement).  The
    points ``at`` (values by name, e.g. an exact search's counterexample) are evaluated too."""
    rng = random.Random(f"{seed}:{claim.id}")
    tol = numcheck.tolerance(digits)
    worst, worst_at, points, skipped, bad = mpmath.mpf(0), None, 0, 0, None
    with mpmath.workdps(digits):
        top = max([d.lo for d in claim.symbols.values() if isinstance(d, Natural)], default=0)
        envs = numcheck.samples(claim.symbols, rng, count, max_n=max(8, top + 8),
                                conditions=claim.extra.get("conditions", ()),
                                apart=claim.extra.get("apart", ()))
        if claim.extra.get("relation"):
            envs = simple_points(claim, envs)
        if at and envs:
            envs = [{**envs[0], **{k: int(v) if isinstance(envs[0].get(k), int) else Fraction(v)
                                   for k, v in p.items() if k in envs[0]}} for p in at] + envs
        for env in envs:
            ns = numcheck.namespace(env, rng)
            exact_env = {k: str(v) for k, v in env.items() if not isinstance(v, tuple)}
            try:
                lhs, rhs, scale = numcheck.sides(claim.numeric, ns)
            except nexpr.Undefined:
                sides = []
                for side in (0, 1):
                    try:
                        _side(claim, ns, side)
                        sides.append(True)
                    except nexpr.Undefined:
                        sides.append(False)
                if not any(sides):
                    skipped += 1
                    continue
                bad = bad or {**exact_env, "note": "one side is undefined here"}
                continue
            err = numcheck.error(lhs, rhs, scale)  # relative to the magnitude of the terms
            points += 1
            if err > worst or worst_at is None:
                worst, worst_at = err, exact_env
    ok = bool(worst <= tol) and bad is None and points > 0
    out = NumericOutcome(ok=ok, digits=digits, max_error=worst, points=points, tolerance=tol,
                         worst=bad or worst_at)
    if points == 0 and bad is None:  # no point evaluated: no evidence, never an agreement
        out.reason = numcheck.NO_POINTS
        out.method = f"mpmath: {numcheck.NO_POINTS}"
        if skipped:
            out.reason += f" ({skipped} sample point(s) where both sides are undefined)"
        return out
    if skipped:
        out.method = f"mpmath ({skipped} sample point(s) where both sides are undefined skipped)"
    return out


def _side(claim: Any, ns: Any, side: int) -> Any:
    return claim.numeric.side(ns, side)
