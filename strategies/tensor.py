"""Strategies first written for jaklic2013 chapter 4 (tensor-product Bézier surfaces).

* :class:`Poly` -- exact polynomial arithmetic over Q (python-flint ``fmpq_mpoly``) with every
  control point ``b_{i,j}`` an independent generator: the exact method for fixed degrees.  The
  surface, its de Casteljau scheme (4.4), derivatives, substitutions u -> c s are polynomials,
  and two statements are equal iff the polynomials are equal.
* :class:`PairCheck` -- no general proof (``reason``); an exact check for every pair of degrees
  ``(m, n)`` with ``m, n <= min(max_n, cap)``; paired with a general proof (``SumIdentity``,
  ``Deduction``) by the core :class:`~casteljau.strategies.rational.Argued`.
* :class:`ExactFacts` -- a statement about fixed values (a counterexample, a witness) checked
  once by exact arithmetic.
"""

from __future__ import annotations

import random
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from math import comb
from typing import Any

import flint
import sympy as sp

from casteljau.kernel import Unsupported
from casteljau.model.outcome import FAILED, NA, PROVED, REFUTED, NumericOutcome, Outcome
from casteljau.strategies import numcheck, trace

CAP = 8  # fixed degrees m, n <= 8 (the brief's bound for exact checks)


# -- exact polynomials with the control points as generators ----------------------------------
class Poly:
    """A polynomial ring over Q in continuous variables and the points of nets.

    ``nets`` maps a base name to its shape ``(rows, cols)``; the generator of point ``(i, j)`` of
    net ``b`` is ``b_i_j``.
    """

    #: while true, new rings are traced (:mod:`casteljau.strategies.trace`): the check's polynomials
    #: become kernel terms and its comparisons the equations the kernel proves
    TRACED: list[bool] = [False]

    def __init__(self, cont: Sequence[str], nets: dict[str, tuple[int, int]]) -> None:
        names = list(cont)
        for base, (rows, cols) in nets.items():
            names += [f"{base}_{i}_{j}" for i in range(rows) for j in range(cols)]
        self.traced = Poly.TRACED[0]
        if self.traced:
            self.ctx = None
            self.g = {nm: trace.variable(nm) for nm in names}
        else:
            self.ctx = flint.fmpq_mpoly_ctx.get(tuple(names), "lex")
            self.g = dict(zip(names, self.ctx.gens(), strict=True))
        self.nets = nets

    def var(self, name: str) -> flint.fmpq_mpoly:
        return self.g[name]

    def net(self, base: str = "b") -> list[list[flint.fmpq_mpoly]]:
        rows, cols = self.nets[base]
        return [[self.g[f"{base}_{i}_{j}"] for j in range(cols)] for i in range(rows)]

    def const(self, c: Any) -> flint.fmpq_mpoly:
        c = sp.Rational(c)
        if self.traced:
            return trace.Traced.lift(c)
        return self.ctx.constant(flint.fmpq(int(c.p), int(c.q)))

    def bern(self, k: int, deg: int, x: flint.fmpq_mpoly) -> flint.fmpq_mpoly:
        if not 0 <= k <= deg:
            return self.const(0)
        return comb(deg, k) * x**k * (1 - x) ** (deg - k)

    def surface(self, net: list[list[Any]], x: Any, y: Any) -> Any:
        """sum_i sum_j net[i][j] B_i^m(x) B_j^n(y) (4.7)."""
        m, n = len(net) - 1, len(net[0]) - 1
        out = self.const(0)
        for i in range(m + 1):
            bi = self.bern(i, m, x)
            for j in range(n + 1):
                out += net[i][j] * bi * self.bern(j, n, y)
        return out

    def curve(self, pts: list[Any], x: Any) -> Any:
        out = self.const(0)
        for k, p in enumerate(pts):
            out += p * self.bern(k, len(pts) - 1, x)
        return out

    def casteljau(self, pts: list[Any], x: Any) -> list[list[Any]]:
        """The levels of the curve scheme (3.7)."""
        levels = [list(pts)]
        while len(levels[-1]) > 1:
            lev = levels[-1]
            levels.append([(1 - x) * p + x * q for p, q in zip(lev, lev[1:], strict=False)])
        return levels

    def diff(self, p: Any, name: str, order: int = 1) -> Any:
        for _ in range(order):
            p = p.derivative(name)
        return p

    def subs(self, p: Any, values: dict[str, Any]) -> Any:
        """Substitute polynomials for some generators (``compose``)."""
        if self.traced:
            return trace.Traced.lift(p).substitute(
                {k: trace.Traced.lift(v) for k, v in values.items()})
        return p.compose(*[values.get(nm, g) for nm, g in self.g.items()])

    def coefficient_of(self, p: Any, name: str) -> Any:
        """The coefficient of the (linear) generator ``name`` in ``p``."""
        return self.subs(p.derivative(name), {name: self.const(0)})


def delta_u(net: list[list[Any]], r: int, i: int, j: int) -> Any:
    """Δ^{r,0} b_{i,j} by the printed recursion of (4.13)."""
    if r == 0:
        return net[i][j]
    return delta_u(net, r - 1, i + 1, j) - delta_u(net, r - 1, i, j)


def delta_v(net: list[list[Any]], s: int, i: int, j: int) -> Any:
    """Δ^{0,s} b_{i,j} by the printed recursion of (4.13)."""
    if s == 0:
        return net[i][j]
    return delta_v(net, s - 1, i, j + 1) - delta_v(net, s - 1, i, j)


def delta_uv(net: list[list[Any]], r: int, s: int, i: int, j: int) -> Any:
    """Δ^{r,s} b_{i,j} = Δ^{r,0} applied to the net of Δ^{0,s} b."""
    m, n = len(net) - 1, len(net[0]) - 1
    dv = [[delta_v(net, s, a, c) for c in range(n - s + 1)] for a in range(m + 1)]
    return delta_u(dv, r, i, j)


# -- strategies -----------------------------------------------------------------------------
def pairs(max_n: int, cap: int = CAP, lo: tuple[int, int] = (0, 0)) -> list[tuple[int, int]]:
    top = min(max_n, cap)
    return [(a, c) for a in range(lo[0], top + 1) for c in range(lo[1], top + 1)]


@dataclass
class PairCheck:
    """No general proof (``reason``); ``check(m, n)`` exact for every ``m, n <= min(max_n, cap)``."""

    check: Callable[[int, int], tuple[bool, dict | None]]
    reason: str
    cap: int = CAP
    lo: tuple[int, int] = (0, 0)
    #: ``top -> (lhs, rhs, ints, cons)``: the statement on the box of :func:`pairs` with sides
    #: in the index symbols, when the check compares two sides (the kernel checks every point)
    family: Callable[[int], tuple[Any, Any, tuple, list]] | None = None

    def kernel_family(self, claim: Any, max_n: int) -> tuple[Any, Any, tuple, list] | None:
        return None if self.family is None else self.family(min(max_n, self.cap))

    def kernel_traced(self, claim: Any, max_n: int) -> tuple[str, list] | None:
        """The equations of every ``check(m, n)``, traced (for the kernel to prove)."""
        out = []
        for a, c in pairs(max_n, self.cap, self.lo):
            Poly.TRACED[0] = True
            try:
                eqs = trace.traced_equations(lambda a=a, c=c: self.check(a, c))
            except (Unsupported, TypeError, ArithmeticError):
                return None
            finally:
                Poly.TRACED[0] = False
            if eqs:  # (m, n) where the check compares nothing holds vacuously
                out.append(({"m": a, "n": c}, eqs))
        if not out:
            return None
        top = min(max_n, self.cap)
        return f"{self.lo[0]} <= m <= {top}, {self.lo[1]} <= n <= {top}", out

    def prove(self, claim: Any) -> Outcome:
        return Outcome(NA, self.reason)

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        done = []
        for a, c in pairs(max_n, self.cap, self.lo):
            ok, cex = self.check(a, c)
            if not ok:
                return Outcome(REFUTED, "exact expansion over Q (python-flint fmpq_mpoly)",
                               f"differs at (m, n) = ({a}, {c})", counterexample=cex,
                               checked=done + [f"({a}, {c})"])
            done.append(f"({a}, {c})")
        top = min(max_n, self.cap)
        return Outcome(PROVED, "exact expansion over Q (python-flint fmpq_mpoly), control points "
                       "independent symbols", f"equal for every (m, n) with {self.lo[0]} <= m <= "
                       f"{top}, {self.lo[1]} <= n <= {top}", checked=done)

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        return numcheck.check(claim, digits, seed)


@dataclass
class ExactFacts:
    """A statement checked by ``check()`` once (no degrees): exact polynomial arithmetic whose
    result is the proof (e.g. an explicit counterexample to projective invariance)."""

    check: Callable[[], tuple[bool, str, dict | None]]
    method: str
    general: bool = True
    cited: tuple[str, ...] = field(default_factory=tuple)

    def prove(self, claim: Any) -> Outcome:
        if not self.general:
            return Outcome(NA, "statement about fixed values only")
        ok, text, _ = self.check()
        return Outcome(PROVED if ok else FAILED, self.method, text)

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        ok, text, cex = self.check()
        return Outcome(PROVED if ok else REFUTED, self.method, text, counterexample=cex)

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        return numcheck.check(claim, digits, seed)


__all__ = ["CAP", "ExactFacts", "PairCheck", "Poly", "delta_u", "delta_uv", "delta_v", "pairs"]
