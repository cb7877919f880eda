r"""Strategies for jaklic2013 §3.11-3.18 that the shared strategies do not cover.

* :class:`PerDegree` -- identities checked exactly for each fixed degree ``n`` (and each fixed
  order ``r`` of derivative or de Casteljau level the builder lists): both sides are built as
  explicit rational functions of symbolic control points, weights and parameters, printed
  derivatives are carried out exactly, and ``lhs - rhs`` must cancel to 0.  There is nothing
  index-general: the verdict can be at most ``PROVED_FIXED``.
* :class:`SolutionSetsEqual` -- an "iff" between two systems of linear conditions on symbolic
  control points, for fixed degree and order: both systems are solved exactly for the same
  unknowns (the determinant is shown nonzero: a monomial in positive parameters times a nonzero
  rational), and the general solution of each satisfies the other identically (both
  inclusions of the solution sets).
* :class:`NumericOnly` -- a statement with no exact method here (a limit argument): the check is
  a seeded numeric experiment whose counts are exact (rational arithmetic, Sturm sequences).

Numeric checks use only mpmath, :mod:`fractions` and :mod:`casteljau.numeric`.
"""

from __future__ import annotations

import random
from collections.abc import Callable
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

import mpmath
import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import Positive
from casteljau.model.outcome import FAILED, NA, PROVED, REFUTED, NumericOutcome, Outcome
from casteljau.strategies import numcheck
from casteljau.strategies.numcheck import tolerance

Pairs = list[tuple[sp.Expr, sp.Expr]]


def _derive(e: Any) -> sp.Expr:
    return sp.sympify(e).replace(lambda z: isinstance(z, sp.Derivative), lambda z: z.doit())


def _rand_value(sym: sp.Symbol, rng: random.Random, positive: set[sp.Symbol]) -> sp.Rational:
    if sym in positive or sym.is_positive:
        return sp.Rational(rng.randint(1, 60), rng.randint(1, 13))
    return sp.Rational(rng.randint(-60, 60), rng.randint(1, 13))


def numeric_pairs(fn: Callable[[random.Random], list[tuple[Any, Any]]], count: int = 30,
                  method: str = "mpmath") -> Callable[[int, int], NumericOutcome]:
    """A numeric check from ``fn(rng) -> [(lhs, rhs), ...]`` evaluated at ``count`` draws."""

    def check(digits: int, seed: int) -> NumericOutcome:
        rng = random.Random(seed)
        worst, points = mpmath.mpf(0), 0
        with mpmath.workdps(digits):
            for _ in range(count):
                for a, b_ in fn(rng):
                    worst = max(worst, nm.rel_diff(a, b_))
                    points += 1
        tol = tolerance(digits)
        return NumericOutcome(ok=bool(worst <= tol), digits=digits, max_error=worst, points=points,
                              tolerance=tol, method=method)

    return check


@dataclass
class PerDegree:
    """``lhs == rhs`` for every pair ``build(n)`` returns, for each ``n`` in ``lo..max_n``
    (exact rational-function arithmetic; ``positive`` symbols are sampled > 0 for a
    counterexample).  ``hi`` caps the degree (default 6) so that a default run stays fast."""

    build: Callable[[int], Pairs]
    text: str
    numeric_check: Callable[[int, int], NumericOutcome] | None = None  # None: the claim's own
    lo: int = 0
    hi: int | None = 6
    positive: tuple[sp.Symbol, ...] = ()
    #: further domains of the instances' symbols (e.g. ``{(u, v): Triangle()}``)
    domains: dict[Any, Any] = field(default_factory=dict)

    def prove(self, claim: Any) -> Outcome:
        return Outcome(NA, "fixed degrees only: " + self.text)

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        top = max_n if self.hi is None else min(max_n, self.hi)
        checked, count = [], 0
        for n in range(self.lo, top + 1):
            for lhs, rhs in self.build(n):
                l0, r0 = _derive(lhs), _derive(rhs)
                d = sp.cancel(sp.together(l0 - r0))
                count += 1
                if d == 0:
                    continue
                free = sorted(l0.free_symbols | r0.free_symbols, key=str)
                for _ in range(50):
                    pt = {s: _rand_value(s, rng, set(self.positive)) for s in free}
                    try:
                        lv, rv = sp.cancel(l0.subs(pt)), sp.cancel(r0.subs(pt))
                    except ZeroDivisionError:  # pragma: no cover - a pole was hit
                        continue
                    if lv.is_finite and rv.is_finite and lv != rv:
                        return Outcome(REFUTED, "exact rational-function arithmetic",
                                       f"differs at n = {n}", counterexample={
                                           "n": n, **{str(a): str(c) for a, c in pt.items()},
                                           "lhs": str(lv), "rhs": str(rv)}, checked=checked + [n])
                return Outcome(FAILED, "exact rational-function arithmetic",
                               f"difference {d} nonzero, no rational witness found")
            checked.append(n)
        return Outcome(PROVED, "exact rational-function arithmetic over Q (sympy cancel)",
                       f"{count} identities equal for n = {self.lo}..{top}", self.text,
                       checked=checked)

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        if self.numeric_check is None:
            return numcheck.check(claim, digits, seed)
        return self.numeric_check(digits, seed)

    @property
    def kernel_domains(self) -> dict[Any, Any]:
        return {**{s: Positive() for s in self.positive}, **self.domains}

    def kernel_instances(self, claim: Any, max_n: int) -> tuple[str, list[tuple[dict, Any, Any]]]:
        """The instances the kernel checks: every pair ``build(n)``, ``n = lo..top``."""
        top = max_n if self.hi is None else min(max_n, self.hi)
        return f"n = {self.lo}..{top}", [({"n": n}, lhs, rhs) for n in range(self.lo, top + 1)
                                        for lhs, rhs in self.build(n)]


# ---------------------------------------------------------------------------------------------
def _solve(conds: list[sp.Expr], unknowns: list[sp.Symbol], positive: tuple[sp.Symbol, ...]
           ) -> tuple[dict[sp.Symbol, sp.Expr] | None, str]:
    """The unique solution of the linear ``conds == 0`` in ``unknowns`` (others free), if the
    coefficient matrix is square with a determinant that is a nonzero rational times a monomial
    in the ``positive`` parameters."""
    conds = [c for c in (sp.expand(sp.cancel(sp.together(c))) for c in conds) if c != 0]
    if not unknowns:
        return ({}, "no unknowns") if not conds else (None, f"conditions {conds} without unknowns")
    A, _ = sp.linear_eq_to_matrix(conds, unknowns)
    if A.shape[0] != A.shape[1]:
        return None, f"matrix {A.shape} not square"
    det = sp.factor(A.det())
    for f in sp.Mul.make_args(det):
        base = f.base if f.is_Pow else f
        if not (f.is_number and f != 0) and base not in positive:
            return None, f"determinant {det} not shown nonzero"
    sol = sp.solve(conds, unknowns, dict=True)
    if len(sol) != 1:
        return None, f"solutions {sol}"
    return sol[0], f"det = {det}"


@dataclass
class SolutionSetsEqual:
    """For each ``(n, r)`` of ``cases(max_n)``: the solution set of ``left(n, r) == 0`` is
    contained in (``direction='only-if'``), contains (``'if'``), or equals (``'iff'``) that of
    ``right(n, r) == 0``, as linear systems in ``unknowns(n, r)`` with the other symbols free,
    for all values of the ``positive`` parameters."""

    left: Callable[[int, int], list[sp.Expr]]
    right: Callable[[int, int], list[sp.Expr]]
    unknowns: Callable[[int, int], list[sp.Symbol]]
    cases: Callable[[int], list[tuple[int, int]]]
    positive: tuple[sp.Symbol, ...]
    direction: str
    text: str
    numeric_check: Callable[[int, int], NumericOutcome]

    def prove(self, claim: Any) -> Outcome:
        return Outcome(NA, "fixed degrees and orders only: " + self.text)

    def _implies(self, src: list[sp.Expr], dst: list[sp.Expr], unk: list[sp.Symbol]
                 ) -> tuple[bool, str]:
        sol, why = _solve(src, unk, self.positive)
        if sol is None:
            return False, why
        res = [sp.cancel(sp.together(sp.sympify(c).subs(sol, simultaneous=True))) for c in dst]
        bad = [x for x in res if x != 0]
        return (not bad), why + ("" if not bad else f"; residuals {bad[:2]}")

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        lines, checked = [], []
        for n, r in self.cases(max_n):
            L, R, unk = self.left(n, r), self.right(n, r), self.unknowns(n, r)
            dirs = {"only-if": [(L, R, "=>")], "if": [(R, L, "<=")],
                    "iff": [(L, R, "=>"), (R, L, "<=")]}[self.direction]
            for src, dst, arrow in dirs:
                ok, why = self._implies(src, dst, unk)
                lines.append(f"n={n}, r={r} {arrow}: {why}")
                if not ok:
                    cex = self._witness(src, dst, unk, rng, n, r)
                    status = REFUTED if cex else FAILED
                    return Outcome(status, "exact linear algebra over Q(parameters)",
                                   f"fails at n = {n}, r = {r} ({arrow})", "\n".join(lines),
                                   counterexample=cex, checked=checked)
            checked.append(f"n={n}, r={r}")
        return Outcome(PROVED, "exact linear algebra over Q(parameters): unique solution of each "
                       "system (determinant a nonzero monomial) satisfies the other identically",
                       f"{len(checked)} (n, r) cases, n <= {max_n}", "\n".join(lines),
                       checked=checked)

    def kernel_spans(self, claim: Any, max_n: int) -> tuple[str, list]:
        """Each ``(n, r)`` as implications of linear systems for the kernel's cofactors."""
        from casteljau.strategies.kernel_bridge import directed

        cases = self.cases(max_n)
        out = [c for n, r in cases for c in directed(self.direction, {"n": n, "r": r}, self.left(n, r),
                                                     self.right(n, r), self.unknowns(n, r))]
        return f"{len(cases)} (n, r) cases, n <= {max_n}", out

    def _witness(self, src: list[sp.Expr], dst: list[sp.Expr], unk: list[sp.Symbol],
                 rng: random.Random, n: int, r: int) -> dict | None:
        free = sorted(set().union(*[sp.sympify(c).free_symbols for c in src + dst]) - set(unk),
                      key=str)
        for _ in range(30):
            pt = {s: _rand_value(s, rng, set(self.positive)) for s in free}
            s2 = [sp.sympify(c).subs(pt) for c in src]
            sol = sp.solve(s2, unk, dict=True)
            if len(sol) != 1:
                continue
            vals = [sp.sympify(c).subs(pt).subs(sol[0]) for c in dst]
            if any(x != 0 for x in vals):
                return {"n": n, "r": r, **{str(a): str(c) for a, c in pt.items()},
                        **{str(a): str(c) for a, c in sol[0].items()},
                        "violated": str(vals)}
        return None

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        if self.numeric_check is None:
            return numcheck.check(claim, digits, seed)
        return self.numeric_check(digits, seed)


@dataclass
class NumericOnly:
    """No exact method: a seeded numeric experiment (``numeric_check(digits, seed)``)."""

    text: str
    numeric_check: Callable[[int, int], NumericOutcome]

    def prove(self, claim: Any) -> Outcome:
        return Outcome(NA, "no general proof here: " + self.text)

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        return Outcome(NA, "no exact method for the statement itself")

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        if self.numeric_check is None:
            return numcheck.check(claim, digits, seed)
        return self.numeric_check(digits, seed)


# -- exact root counting over Q (Fractions only) for crossing counts -------------------------


def _trim(p: list[Fraction]) -> list[Fraction]:
    while p and p[-1] == 0:
        p = p[:-1]
    return p


def _peval(p: list[Fraction], x: Fraction) -> Fraction:
    acc = Fraction(0)
    for c in reversed(p):
        acc = acc * x + c
    return acc


def _prem(a: list[Fraction], b: list[Fraction]) -> list[Fraction]:
    a = list(a)
    while len(a) >= len(b) and a:
        q = a[-1] / b[-1]
        shift = len(a) - len(b)
        for k, c in enumerate(b):
            a[k + shift] -= q * c
        a = _trim(a)
    return a


def _deriv(p: list[Fraction]) -> list[Fraction]:
    return [k * c for k, c in enumerate(p)][1:]


def _gcd(a: list[Fraction], b: list[Fraction]) -> list[Fraction]:
    while b:
        a, b = b, _prem(a, b)
    return a


def _div(a: list[Fraction], b: list[Fraction]) -> list[Fraction]:
    a = list(a)
    q = [Fraction(0)] * max(len(a) - len(b) + 1, 1)
    while len(a) >= len(b) and a:
        c = a[-1] / b[-1]
        shift = len(a) - len(b)
        q[shift] = c
        for k, bc in enumerate(b):
            a[k + shift] -= c * bc
        a = _trim(a)
    return _trim(q)


def distinct_roots(p: list[Fraction], lo: Fraction, hi: Fraction) -> int:
    """Number of distinct real roots of the power-basis polynomial ``p`` in ``(lo, hi]``
    (Sturm's theorem on the square-free part, exact over Q)."""
    p = _trim(p)
    if len(p) <= 1:
        return 0
    g = _gcd(p, _deriv(p))
    if len(g) > 1:
        p = _div(p, g)
    seq = [p, _deriv(p)]
    while len(seq[-1]) > 1:
        r_ = _prem(seq[-2], seq[-1])
        if not r_:
            break
        seq.append([-c for c in r_])

    def changes(x: Fraction) -> int:
        vals = [v for v in (_peval(q, x) for q in seq) if v != 0]
        return sum(1 for a, b_ in zip(vals, vals[1:], strict=False) if (a > 0) != (b_ > 0))

    return changes(lo) - changes(hi)


def bezier_power(coeffs: list[Fraction]) -> list[Fraction]:
    """Power-basis coefficients of ``sum_j c_j B_j^n(t)`` (exact)."""
    n = len(coeffs) - 1
    out = [Fraction(0)] * (n + 1)
    for j, c in enumerate(coeffs):
        # C(n,j) t^j (1-t)^(n-j) = C(n,j) sum_k C(n-j,k) (-1)^k t^(j+k)
        for kk in range(n - j + 1):
            out[j + kk] += c * nm.binom(n, j) * nm.binom(n - j, kk) * (-1) ** kk
    return out


def curve_crossings(values: list[Fraction]) -> int:
    """Points t in [0, 1] where the Bézier function with coefficients ``values`` vanishes."""
    p = bezier_power(values)
    if not _trim(p):
        raise ValueError("identically zero")
    return distinct_roots(p, Fraction(0), Fraction(1)) + (1 if _peval(p, Fraction(0)) == 0 else 0)


def polygon_crossings(values: list[Fraction]) -> int:
    """Points where the polygon with signed distances ``values`` meets the plane (vertices on it
    count once; an edge lying in the plane would be infinitely many and is not drawn)."""
    count = sum(1 for v in values if v == 0)
    for a, c in zip(values, values[1:], strict=False):
        if a != 0 and c != 0 and (a > 0) != (c > 0):
            count += 1
    return count


def elevate(points: list[Fraction]) -> list[Fraction]:
    """One degree elevation (3.31): b_j' = j/(n+1) b_(j-1) + (1 - j/(n+1)) b_j (exact)."""
    n = len(points) - 1
    out = []
    for jj in range(n + 2):
        a = points[jj - 1] if jj >= 1 else Fraction(0)
        c = points[jj] if jj <= n else Fraction(0)
        out.append(Fraction(jj, n + 1) * a + (1 - Fraction(jj, n + 1)) * c)
    return out
