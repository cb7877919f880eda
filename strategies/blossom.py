"""Strategies first written for jaklic2013 §3.5-3.10 (derivatives, blossoms, subdivision, degree elevation).

Strategies for the fixed-degree checks of this part (the general proofs use
:class:`~casteljau.strategies.core.SumIdentity`, whose sum algebra merges blocks):

* :class:`DerivativeFixed` -- ``d^r/dt^r lhs = rhs`` for each fixed ``n`` (and ``r``), by exact
  differentiation of the expanded python-flint polynomials.
* :class:`BlossomFixed` -- a statement about the blossom of a degree-``n`` curve for each fixed
  ``n`` in ``degrees``: the blossom is built by the generalized de Casteljau algorithm with
  independent symbolic control points and arguments, and the statement is a polynomial identity
  over Q checked by expansion (exact arithmetic).
"""

from __future__ import annotations

import random
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import sympy as sp

from casteljau.model.outcome import FAILED, NA, PROVED, REFUTED, NumericOutcome, Outcome
from casteljau.strategies import numcheck
from casteljau.symbolic.exact import Exact
from casteljau.symbolic.linear import LinearDomain
from casteljau.symbolic.terms import TermProof, prove_term_identity


def _term(x: sp.Expr, y: sp.Expr, dom: LinearDomain) -> TermProof:
    """The term prover; an input it cannot parse counts as not proved (never as proved)."""
    try:
        return prove_term_identity(x, y, dom, ())
    except (sp.PolynomialError, ValueError, TypeError) as exc:
        return TermProof(False, str(dom), failure=f"term prover rejected the input: {exc}")


@dataclass
class DerivativeFixed:
    """``d^r/dt^r lhs == rhs`` for each fixed degree (``grid`` gives the parameter values)."""

    lhs: sp.Expr
    rhs: sp.Expr
    t: sp.Symbol
    order: sp.Expr
    cont: tuple[sp.Symbol, ...]
    grid: Callable[[int], list[dict[sp.Symbol, int]]]

    def prove(self, claim: Any) -> Outcome:
        return Outcome(NA, "no general proof (derivative of a sum with symbolic degree)")

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        E = Exact(self.cont)
        pos = self.cont.index(self.t)
        envs = self.grid(max_n)
        for env in envs:
            a = E.evaluate(self.lhs, env)
            rr = int(sp.sympify(self.order).subs(env))
            parts = dict(a.parts)
            for _ in range(rr):
                parts = {key: p.derivative(pos) for key, p in parts.items()}
            bb = E.evaluate(self.rhs, env)
            zero = E.ctx.constant(0)
            for key in set(parts) | set(bb.parts):
                if parts.get(key, zero) != bb.parts.get(key, zero):
                    return Outcome(REFUTED, "exact differentiation over Q", f"differs at {env}",
                                   counterexample={**{str(k): v for k, v in env.items()},
                                                   "point": str(key)})
        return Outcome(PROVED, "exact differentiation of the expanded polynomials over Q",
                       f"equal at all {len(envs)} parameter points with n <= {max_n}",
                       checked=[str(e) for e in envs])

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        return numcheck.check(claim, digits, seed)


# -- blossoms for fixed degree ------------------------------------------------------------------


def pts(deg: int) -> list[sp.Symbol]:
    """Independent scalar control points (one symbol per point stands for every coordinate)."""
    return list(sp.symbols(f"b0:{deg + 1}"))


def casteljau_column(points: list[sp.Expr], args: list[sp.Expr]) -> list[sp.Expr]:
    """The column after the generalized de Casteljau steps with parameters ``args`` in turn."""
    col = list(points)
    for a in args:
        col = [sp.expand((1 - a) * col[q] + a * col[q + 1]) for q in range(len(col) - 1)]
    return col


def blossom(points: list[sp.Expr], args: list[sp.Expr]) -> sp.Expr:
    col = casteljau_column(points, args)
    assert len(col) == 1, "a blossom of degree n takes n arguments"
    return col[0]


def curve(points: list[sp.Expr], x: sp.Expr) -> sp.Expr:
    m = len(points) - 1
    return sp.expand(sum(p * sp.binomial(m, q) * x**q * (1 - x) ** (m - q)
                         for q, p in enumerate(points)))


@dataclass
class BlossomFixed:
    """For each degree in ``degrees``: ``check(deg)`` returns pairs ``(lhs, rhs)`` of polynomials
    (built from :func:`blossom`) that must expand to the same polynomial over Q."""

    check: Callable[[int], list[tuple[sp.Expr, sp.Expr, str]]]
    degrees: tuple[int, ...] = (1, 2, 3, 4)
    nonzero: tuple[sp.Expr, ...] = ()  # hypotheses the source states (a != b for [a, b])

    def prove(self, claim: Any) -> Outcome:
        return Outcome(NA, f"statement for fixed degrees {list(self.degrees)} only")

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        count = 0
        for deg in self.degrees:
            for lhs, rhs, where in self.check(deg):
                diff = sp.cancel(sp.together(sp.expand(lhs - rhs)))
                count += 1
                if diff != 0:
                    free = sorted(sp.sympify(lhs).free_symbols | sp.sympify(rhs).free_symbols,
                                  key=str)
                    pt = {s: sp.Rational(rng.randint(-9, 9), rng.randint(1, 7)) for s in free}
                    while diff.subs(pt) == 0:
                        pt = {s: sp.Rational(rng.randint(-9, 9), rng.randint(1, 7)) for s in free}
                    return Outcome(REFUTED, "exact polynomial expansion over Q",
                                   f"differs at degree {deg} ({where})", counterexample={
                                       "n": deg, "where": where,
                                       **{str(k): str(v) for k, v in pt.items()},
                                       "lhs": str(lhs.subs(pt)), "rhs": str(rhs.subs(pt))},
                                   checked=[deg])
        return Outcome(PROVED, "exact polynomial expansion over Q (generalized de Casteljau "
                       "with symbolic points and arguments)",
                       f"{count} identities for n in {list(self.degrees)}",
                       checked=list(self.degrees))

    def kernel_instances(self, claim: Any, max_n: int) -> tuple[str, list[tuple[dict, Any, Any]]]:
        """The instances the kernel checks: every pair ``check(deg)``."""
        return f"n in {list(self.degrees)}", [({"n": deg, "where": where}, lhs, rhs)
                                             for deg in self.degrees
                                             for lhs, rhs, where in self.check(deg)]

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        return numcheck.check(claim, digits, seed)


# -- numeric side (mpmath and casteljau.numeric only) -------------------------------------------


def num_points(S: Any, deg: int) -> list[tuple]:
    """``deg + 1`` sample points of R^3 taken from the sample's random net (row ``j + k = n``)."""
    net = S.b
    m = S.n
    out = [net[(q, m - q)] for q in range(m + 1)]
    while len(out) < deg + 1:
        out += [net[(q, 0)] for q in range(m + 1)]
    return out[:deg + 1]


def num_blossom(points: list[tuple], args: list[Any]) -> tuple:
    col = [tuple(points[q]) for q in range(len(points))]
    for a in args:
        col = [tuple((1 - a) * x + a * y for x, y in zip(col[q], col[q + 1], strict=True))
               for q in range(len(col) - 1)]
    return col[0]


# -- limits for fixed degree ---------------------------------------------------------------------

_x, _h = sp.symbols("x h", positive=True)


def falling_ratio(nn: int, jj: int, i: sp.Symbol, r: sp.Symbol) -> sp.Expr:
    """``binom(r, i-j)/binom(r+n, i)`` for fixed ``n, j`` as a finite product (on j <= i <= r+j):
    ``prod_{a<j} (i-a) * prod_{a<n-j} (r+n-i-a) / prod_{a=1..n} (r+a)``."""
    num = sp.Mul(*[i - a for a in range(jj)]) * sp.Mul(*[r + nn - i - a for a in range(nn - jj)])
    return num / sp.Mul(*[r + a for a in range(1, nn + 1)])


def limit_at_infinity(expr: sp.Expr, nn: int, i: sp.Symbol, r: sp.Symbol,
                      ) -> tuple[bool, sp.Expr, str]:
    """The limit of a rational function of ``(i, r)`` as ``r -> oo`` with ``i/(n+r) -> x``: with
    ``h = 1/(n+r)`` and ``i = x/h + e`` the function is a rational ``G(x, e h, h)``; its
    denominator at ``h = 0`` is checked nonzero for ``0 < x < 1`` (a constant times powers of
    ``x`` and ``1 - x``), so ``G`` is continuous there and the limit is ``G(x, 0)``.  The offset
    ``e = i - x (n + r)`` is only required to satisfy ``e h -> 0``; it enters as ``y = e h``."""
    y = sp.Symbol("y")
    g = sp.cancel(sp.together(expr.subs({i: (_x + y) / _h, r: 1 / _h - nn}, simultaneous=True)))
    num, den = sp.fraction(g)
    num0, den0 = sp.expand(num.subs({_h: 0, y: 0})), sp.expand(den.subs({_h: 0, y: 0}))
    c, facs = sp.factor_list(den0)
    ok_den = c != 0 and all(sp.expand(f - _x) == 0 or sp.expand(f - (1 - _x)) == 0
                            or sp.expand(f + (1 - _x)) == 0 for f, _ in facs)
    if not ok_den:
        return False, sp.nan, f"denominator at h = 0 is {sp.factor(den0)}"
    return True, sp.cancel(num0 / den0), f"G(x, 0) with denominator {sp.factor(den0)}"


@dataclass
class LimitFixed:
    """For each fixed ``n <= min(max_n, top)``: ``items(n)`` gives ``(printed, product, domain,
    target, label)``; ``printed == product`` is proved by the term prover on ``domain`` (symbolic
    ``i, r``), and ``limit_at_infinity(product) == target`` exactly."""

    items: Callable[[int], list[tuple[sp.Expr, sp.Expr, LinearDomain | None, sp.Expr, str]]]
    i: sp.Symbol
    r: sp.Symbol
    top: int = 12
    numeric_check: Callable[[int, int], NumericOutcome] | None = None

    def prove(self, claim: Any) -> Outcome:
        return Outcome(NA, "no general proof in n: the limit is computed for each fixed n")

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        done = []
        for nn in range(0, min(max_n, self.top) + 1):
            for printed, product, dom, target, label in self.items(nn):
                if dom is not None:
                    tp = _term(printed, product, dom)
                    if not tp.proved:
                        return Outcome(FAILED, "term prover", f"n = {nn}, {label}: {tp.failure}",
                                       tp.summary())
                ok, lim, why = limit_at_infinity(product, nn, self.i, self.r)
                if not ok:
                    return Outcome(FAILED, "limit of a rational function", f"n = {nn}, {label}: {why}")
                if sp.expand(lim - target.subs(sp.Symbol("t", real=True), _x)) != 0:
                    return Outcome(REFUTED, "exact limit of a rational function",
                                   f"n = {nn}, {label}: limit {lim}",
                                   counterexample={"n": nn, "where": label, "limit": str(lim),
                                                   "printed": str(target)}, checked=[nn])
            done.append(nn)
        return Outcome(PROVED, "finite product (term prover, symbolic i and r) and exact limit of a "
                       "rational function continuous at h = 1/(n+r) = 0",
                       f"every j for n = 0..{done[-1]}", checked=done)

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        assert self.numeric_check is not None
        return self.numeric_check(digits, seed)


@dataclass
class ExactCheck:
    """An exact check for fixed values (``check(max_n, rng) -> (ok, counterexample, text)``);
    nothing is proved in general.  ``numeric_check`` replaces the sampled numeric check."""

    check: Callable[[int, random.Random], tuple[bool, dict | None, str]]
    numeric_check: Callable[[int, int], NumericOutcome] | None = None

    def prove(self, claim: Any) -> Outcome:
        return Outcome(NA, "no general proof attempted")

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        if self.check is None:
            return Outcome(NA, "no exact method")
        ok, cex, text = self.check(max_n, rng)
        return Outcome(PROVED if ok else REFUTED, "exact arithmetic over Q at fixed values", text,
                       counterexample=cex)

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        if self.numeric_check is not None:
            return self.numeric_check(digits, seed)
        return numcheck.check(claim, digits, seed)
