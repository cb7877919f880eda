"""Strategies first written for jaklic2013 §3.1-3.4 (Bernstein basis, de Casteljau, derivatives).

* :class:`Induction` -- a deduction from a base and a step claim, with an exact check for each
  fixed degree.
* :class:`MultiSumIdentity` -- :class:`SumIdentity` whose exact check enumerates every tuple of
  the parameters in their domain (not only all parameters equal to ``n``).
* :func:`casteljau_point` -- the intermediate points ``b_i^r`` of (3.7) for fixed ``r, i``
  (exact, linear in the points).
"""

from __future__ import annotations

import random
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import sympy as sp

from casteljau.model.outcome import FAILED, NA, PROVED, REFUTED, NumericOutcome, Outcome
from casteljau.strategies import numcheck
from casteljau.strategies.core import SumIdentity, index_points
from casteljau.strategies.rational import Deduction
from casteljau.symbolic.exact import Exact
from casteljau.symbolic.functions import bern, unfold
from casteljau.symbolic.linear import LinearDomain


@dataclass
class Induction(Deduction):
    """A deduction (base and step re-run, PROVED_GENERAL) with an exact check per degree."""

    exact_fixed: Callable[[int], tuple[bool, dict | None]] | None = None

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        if self.exact_fixed is None:
            return Outcome(NA, "no exact check")
        for deg in range(max_n + 1):
            ok, cex = self.exact_fixed(deg)
            if not ok:
                return Outcome(REFUTED, "exact expansion", f"differs at degree {deg}",
                               counterexample=cex, checked=list(range(deg + 1)))
        return Outcome(PROVED, "exact expansion over Q (python-flint)",
                       f"equal for every degree 0..{max_n}", checked=list(range(max_n + 1)))


@dataclass
class MultiSumIdentity(SumIdentity):
    """A :class:`SumIdentity` whose exact check runs every parameter tuple of the domain."""

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        pts = index_points(self._pd(), max_n)
        E = Exact(self.cont)
        for env in pts:
            if not E.equal(E.evaluate(self.lhs, env), E.evaluate(self.rhs, env)):
                return Outcome(REFUTED, "exact expansion (python-flint fmpq_mpoly)",
                               f"differs at {env}", counterexample={str(k): v for k, v in env.items()})
        return Outcome(PROVED, "exact expansion over Q (python-flint fmpq_mpoly)",
                       f"equal at all {len(pts)} parameter points <= {max_n + 1}")


def casteljau_point(base: sp.IndexedBase, r: int, i: int, x: sp.Expr) -> sp.Expr:
    """``b_i^r(x)`` by the recursion (3.7) from ``b_i^0 = b_i`` (expanded; r, i fixed)."""
    level = {q: base[q] for q in range(i, i + r + 1)}
    for _ in range(r):
        level = {q: sp.expand((1 - x) * level[q] + x * level[q + 1]) for q in list(level)[:-1]}
    return level[i]


def casteljau_check(base: sp.IndexedBase, x: sp.Symbol, rhs: Callable[[int, int, int], sp.Expr],
                    all_ri: bool = True) -> Callable[[int], tuple[bool, dict | None]]:
    """Exact check at degree n: ``b_i^r(x)`` by (3.7) equals ``rhs(n, r, i)`` for all r, i."""

    def check(n: int) -> tuple[bool, dict | None]:
        E = Exact((x,))
        pairs = [(r, i) for r in range(n + 1) for i in range(n - r + 1)] if all_ri else [(n, 0)]
        for r, i in pairs:
            if not E.equal(E.evaluate(casteljau_point(base, r, i, x), {}),
                           E.evaluate(rhs(n, r, i), {})):
                return False, {"n": n, "r": r, "i": i}
        return True, None

    return check


__all__ = ["Induction", "MultiSumIdentity", "bern", "casteljau_check", "casteljau_point"]


@dataclass
class FixedCheck:
    """No general proof (``reason``); an exact check for each fixed degree ``0..max_n``."""

    check: Callable[[int], tuple[bool, dict | None]]
    reason: str

    def prove(self, claim: Any) -> Outcome:
        return Outcome(NA, self.reason)

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        return Induction((), "", exact_fixed=self.check).exact(claim, max_n, rng)

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        return numcheck.check(claim, digits, seed)


@dataclass
class NonnegProduct:
    """``expr >= 0`` for ``var`` in [0, 1] on an index domain: after unfolding, ``expr`` is a
    product of binomials (>= 0 by definition), positive rationals, index factors shown ``>= 0``
    (Farkas) and powers ``p^e`` with ``p >= 0`` on [0, 1] (Bernstein certificate) and ``e``
    an integer ``>= 0`` on the domain (Farkas)."""

    expr: sp.Expr
    domain: LinearDomain
    var: sp.Symbol

    def prove(self, claim: Any) -> Outcome:
        from casteljau.symbolic.positivity import nonneg_box

        lines = []
        for f in sp.Mul.make_args(unfold(self.expr)):
            if isinstance(f, sp.Function) and f.func.__name__ in ("binom", "C", "Binomial"):
                lines.append(f"{f} >= 0 (binomial with the zero convention)")
                continue
            if f.is_Rational and f > 0:
                continue
            if f.is_Pow and not (f.base.free_symbols & set(self.domain.variables)):
                cert = nonneg_box(sp.expand(f.base), (self.var,))
                e = sp.expand(f.exp)
                if not cert.ok or self.domain.implies(e) is None:
                    return Outcome(FAILED, "product of nonnegative factors", f"factor {f}")
                lines.append(f"{f.base} >= 0 on [0, 1] ({cert}); {e} >= 0 on the domain")
                continue
            if f.free_symbols <= set(self.domain.variables) and self.domain.implies(f) is not None:
                lines.append(f"{f} >= 0 on the domain")
                continue
            if f == self.var or f == 1 - self.var:
                lines.append(f"{f} >= 0 on [0, 1]")
                continue
            return Outcome(FAILED, "product of nonnegative factors", f"factor {f} not shown >= 0")
        return Outcome(PROVED, "product of nonnegative factors (Farkas and Bernstein "
                       "certificates)", "; ".join(lines))

    def kernel_cert(self, claim: Any, which: str) -> tuple[None, dict[str, Any]]:
        """The kernel's certificate: the product as the claim writes it, factor by factor (for
        both methods; never rewritten first, so nothing the claim writes is cancelled away)."""
        from casteljau.kernel import from_sympy
        from casteljau.kernel.terms import to_json

        d = self.domain
        return None, {"kind": "sign-product", "var": str(self.var),
                      "expr": to_json(from_sympy(sp.sympify(self.expr))),
                      "ints": [str(v) for v in d.variables],
                      "cons": [to_json(from_sympy(sp.sympify(c)))
                               for c in (*d.ineqs, *d.eqs, *(-e for e in d.eqs))]}

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        E = Exact(())
        pts = index_points(self.domain, max_n)
        for env in pts:
            for q in range(0, 13):
                x = sp.Rational(q, 12)
                val = E.evaluate(self.expr.subs(self.var, x), env).parts.get(None)
                v = sp.Rational(str(val.leading_coefficient())) if val is not None and not \
                    val.is_zero() else 0
                if v < 0:
                    return Outcome(REFUTED, "exact evaluation", counterexample={
                        **{str(k): w for k, w in env.items()}, str(self.var): str(x), "value": str(v)})
        return Outcome(PROVED, "exact evaluation over Q at sampled points",
                       f"{len(pts)} index points x 13 values of {self.var}", sampled=True)

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        return numcheck.check(claim, digits, seed)


__all__ += ["FixedCheck", "NonnegProduct"]
