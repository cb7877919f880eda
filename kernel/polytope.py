"""Integer polytopes: affine forms over Q, implication by Fourier-Motzkin, integer enumeration.

A :class:`Cell` is a conjunction of constraints ``g >= 0`` (affine forms with rational
coefficients) in integer variables.  ``implies(f)`` decides ``f >= 0`` on the cell's integer points
soundly: after scaling ``f`` to integer coefficients, ``f < 0`` means ``f <= -1`` at integer
points, and the cell with ``f <= -1`` is shown infeasible over Q by exact elimination.  A
``False`` answer only means "not shown".  :meth:`Cell.points` lists every integer point of a
bounded cell (the polytope itself, never a box around it).
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass
from fractions import Fraction

#: an affine form: ``({var: coeff}, const)``
Lin = tuple[dict[str, Fraction], Fraction]
MAX_ROWS = 6000


class Unbounded(ValueError):
    """The cell has infinitely many integer points (or a bound could not be derived)."""


def lin(coeffs: dict[str, Fraction | int] | None = None, const: Fraction | int = 0) -> Lin:
    return ({v: Fraction(c) for v, c in (coeffs or {}).items() if c}, Fraction(const))


def add(a: Lin, b: Lin, k: Fraction | int = 1) -> Lin:
    out = dict(a[0])
    for v, c in b[0].items():
        out[v] = out.get(v, 0) + k * c
        if not out[v]:
            del out[v]
    return out, a[1] + k * b[1]


def scale(a: Lin, k: Fraction | int) -> Lin:
    return ({v: k * c for v, c in a[0].items() if k * c}, k * a[1])


def value(a: Lin, env: dict[str, int]) -> Fraction:
    return a[1] + sum((c * env[v] for v, c in a[0].items()), Fraction(0))


def subs(a: Lin, v: str, x: Lin) -> Lin:
    c = a[0].get(v)
    if not c:
        return a
    rest = ({w: d for w, d in a[0].items() if w != v}, a[1])
    return add(rest, x, c)


def integral(a: Lin) -> Lin:
    """``a`` scaled to coprime integer coefficients and constant (same sign)."""
    dens = [c.denominator for c in a[0].values()] + [a[1].denominator]
    m = math.lcm(*dens)
    b = scale(a, m)
    g = math.gcd(*[int(c) for c in b[0].values()], int(b[1]))
    return scale(b, Fraction(1, g)) if g > 1 else b


def show(a: Lin) -> str:
    parts = [f"{'' if c == 1 else '-' if c == -1 else str(c) + '*'}{v}" for v, c in sorted(a[0].items())]
    if a[1] or not parts:
        parts.append(str(a[1]))
    return " + ".join(parts).replace("+ -", "- ")


def eliminate(rows: list[Lin], v: str) -> list[Lin] | None:
    pos = [r for r in rows if r[0].get(v, 0) > 0]
    neg = [r for r in rows if r[0].get(v, 0) < 0]
    out = [r for r in rows if not r[0].get(v, 0)]
    for p in pos:
        for q in neg:
            out.append(add(scale(p, -q[0][v]), q, p[0][v]))
            if len(out) > MAX_ROWS:
                return None
    return _dedup(out)


def _dedup(rows: list[Lin]) -> list[Lin]:
    seen, out = set(), []
    for r in rows:
        r = integral(r) if r[0] else r
        key = (tuple(sorted(r[0].items())), r[1])
        if key not in seen:
            seen.add(key)
            out.append(r)
    return out


@dataclass(frozen=True)
class Cell:
    """Integer points satisfying every ``g >= 0`` of ``ineqs`` (variables ``variables``)."""

    variables: tuple[str, ...]
    ineqs: tuple[Lin, ...] = ()

    def meet(self, *gs: Lin) -> Cell:
        return Cell(self.variables, self.ineqs + tuple(gs))

    def with_eq(self, h: Lin) -> Cell:
        return self.meet(h, scale(h, -1))

    def infeasible(self, extra: tuple[Lin, ...] = ()) -> bool:
        """True only if no rational point satisfies the constraints (exact elimination)."""
        rows: list[Lin] | None = _dedup([*self.ineqs, *extra])
        for v in self.variables:
            rows = eliminate(rows, v)
            if rows is None:
                return False
        return any(not r[0] and r[1] < 0 for r in rows)

    def implies(self, f: Lin) -> bool:
        """``f >= 0`` at every integer point of the cell (sound; ``False``: not shown)."""
        g = integral(f)  # integer-valued at integer points
        return self.infeasible((add(scale(g, -1), lin(const=-1)),))

    def implies_eq(self, f: Lin) -> bool:
        return self.implies(f) and self.implies(scale(f, -1))

    def empty(self) -> bool:
        return self.infeasible()

    def contains(self, env: dict[str, int]) -> bool:
        return all(value(g, env) >= 0 for g in self.ineqs)

    def bounds(self, v: str, rows: list[Lin]) -> tuple[int, int]:
        cur: list[Lin] | None = rows
        for w in self.variables:
            if w != v and cur is not None:
                cur = eliminate(cur, w)
        if cur is None:
            raise Unbounded(f"too many constraints to bound {v}")
        lo = hi = None
        for coeffs, c in cur:
            a = coeffs.get(v, 0)
            if a > 0:
                b = math.ceil(-c / a)
                lo = b if lo is None else max(lo, b)
            elif a < 0:
                b = math.floor(c / -a)
                hi = b if hi is None else min(hi, b)
            elif c < 0:
                return 1, 0
        if lo is None or hi is None:
            raise Unbounded(f"{v} is unbounded on the cell")
        return lo, hi

    def points(self) -> Iterator[dict[str, int]]:
        """Every integer point (raises :class:`Unbounded` for an unbounded cell)."""
        yield from self._points(list(self.ineqs), list(self.variables), {})

    def _points(self, rows: list[Lin], todo: list[str], env: dict[str, int]) -> Iterator[dict[str, int]]:
        if not todo:
            if all(r[1] >= 0 for r in rows):
                yield dict(env)
            return
        v = todo[0]
        sub = Cell(tuple(todo), ())
        lo, hi = sub.bounds(v, _dedup(rows))
        for x in range(lo, hi + 1):
            nxt = [subs(r, v, lin(const=x)) for r in rows]
            if any(not r[0] and r[1] < 0 for r in nxt):
                continue
            env[v] = x
            yield from self._points(nxt, todo[1:], env)
            del env[v]

    def show(self) -> str:
        return " & ".join(f"{show(g)} >= 0" for g in self.ineqs) or "true"
