"""The methods of a user's claim: the project's strategies, each reporting "failed" (never
"proved") where it cannot handle a formula, and the relations' own: a sign, a square or a
product of nonnegative factors for the kernel, an exact search for a point where the relation
fails.  The kernel decides; everything here searches."""

from __future__ import annotations

import random
from fractions import Fraction
from typing import Any

import sympy as sp

from casteljau.kernel import from_sympy
from casteljau.kernel.evaluate import Evaluator, Excluded, sample_value
from casteljau.kernel.terms import Undefined, Unsupported, free
from casteljau.model.claim import Interval, Weights
from casteljau.model.outcome import FAILED, PROVED, REFUTED, NumericOutcome, Outcome
from casteljau.runner.lang.numeric_side import numeric_check, simple_points
from casteljau.strategies import numcheck
from casteljau.strategies.bernstein import NonnegProduct
from casteljau.strategies.core import PolyIdentity, SumIdentity, TermIdentity, index_points
from casteljau.strategies.rational import Sign, Squares
from casteljau.symbolic.exact import NotExact
from casteljau.symbolic.functions import unfold

__all__ = ["UserTermIdentity", "UserPolyIdentity", "UserSumIdentity", "UserSign", "UserSquares",
           "UserNonneg", "UserNumericOnly"]


def _doit_numeric_sums(e: sp.Expr) -> sp.Expr:
    """Expand sums whose bounds are numbers (a finite exact expansion), term by term.

    A sum whose upper bound is below its lower bound is empty: ``0``.  SymPy's ``doit`` is never
    used (its Karr convention makes ``Sum(t**j, (j, 3, 0))`` equal to ``-t - t**2``); an inner
    sum whose bounds become numbers once the outer variable is substituted is expanded too."""

    def numeric(z: sp.Basic) -> bool:  # the outermost limit (SymPy: the last) has number bounds
        return isinstance(z, sp.Sum) and z.limits[-1][1].is_Integer and z.limits[-1][2].is_Integer

    def expand(z: sp.Sum) -> sp.Expr:
        limits = list(z.limits)
        (var, lo, hi), inner = limits[-1], limits[:-1]
        body = sp.Sum(z.function, *inner) if inner else z.function
        # the inner limits may use the outer variable: substituted, they become numbers too
        return sp.Add(*[_doit_numeric_sums(body.subs(var, k))  # an empty range: 0
                        for k in range(int(lo), int(hi) + 1)])

    return e.replace(numeric, expand)


# -- strategies: the project's, with a method that cannot handle a formula reporting "failed" ----
def _guard(fn, what: str, claim: Any = None) -> Outcome:
    """``fn()``'s outcome; a method that cannot handle a formula is "failed", and so is a
    refutation at a point the claim's ``assume`` excludes (or does not name)."""
    try:
        out = fn()
    except (NotExact, NotImplementedError, ValueError, TypeError, ZeroDivisionError, KeyError,
            AttributeError, IndexError, RecursionError, sp.PolynomialError) as exc:
        return Outcome(FAILED, what, "", f"not applicable: {type(exc).__name__}: {exc}")
    if claim is not None and out is not None and out.status == REFUTED and not _in_domain(
            claim, out.counterexample):
        return Outcome(FAILED, out.method, "", "its counterexample is not a point the claim's "
                                               "conditions allow: no refutation")
    return out


def _in_domain(claim: Any, cex: dict[str, Any] | None) -> bool:
    """Whether a counterexample meets the claim's ``assume`` conditions (True without any)."""
    conds, apart = claim.extra.get("conditions", ()), claim.extra.get("apart", ())
    if not conds and not apart:
        return True
    env: dict[str, Any] = {}
    for k, v in (cex or {}).items():
        try:
            q = Fraction(str(v))
        except (ValueError, ZeroDivisionError):
            continue
        env[k] = int(q) if q.denominator == 1 else q
    return numcheck.satisfies(conds, env, apart)


class _NumericMixin:
    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome | None:
        # a relation's exact counterexample (a point where it fails) is evaluated numerically
        # too: the mpmath evaluator must confirm the failure there, independently
        return numeric_check(claim, digits, seed, at=tuple(getattr(self, "refuting", ())))


class UserTermIdentity(_NumericMixin, TermIdentity):
    """:class:`TermIdentity` for a user's index identity (a failing method is "failed")."""

    def prove(self, claim: Any) -> Outcome:
        return _guard(lambda: TermIdentity.prove(self, claim), "hypergeometric term identity",
                      claim)

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        if not self._points(max_n):
            return Outcome(FAILED, "exact evaluation", "", f"no index point with n <= {max_n}")
        return _guard(lambda: TermIdentity.exact(self, claim, max_n, rng), "exact evaluation",
                      claim)


class UserPolyIdentity(_NumericMixin, PolyIdentity):
    """:class:`PolyIdentity` for a user's identity in continuous symbols."""

    def prove(self, claim: Any) -> Outcome:
        return _guard(lambda: PolyIdentity.prove(self, claim), "exact rational-function identity",
                      claim)

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        return _guard(lambda: PolyIdentity.exact(self, claim, max_n, rng), "exact evaluation",
                      claim)


def _near_minima(claim: Any, d: sp.Expr, env: dict[str, Any], zeros: bool = False
                 ) -> list[dict[str, Any]]:
    """Rational points near the interior minima of ``d`` in its one interval variable (the
    other symbols at ``env``): roots of the derivative, rounded to 2, 4, ... 16 digits; with
    ``zeros``, the roots of ``d`` itself (where ``!=`` fails)."""
    out: list[dict[str, Any]] = []
    boxes = {s: dom for s, dom in claim.symbols.items() if isinstance(dom, Interval)
             and s in sp.sympify(d).free_symbols}  # the interval variable of d, if one
    if len(boxes) != 1:
        return out
    (x, dom), = boxes.items()
    fixed = {s: sp.Rational(str(env[str(s)])) for s in sp.sympify(d).free_symbols
             if s != x and str(s) in env and not isinstance(env[str(s)], tuple)}
    try:
        num = sp.numer(sp.together(unfold(_doit_numeric_sums(sp.sympify(d).subs(fixed))).doit()))
        roots = sp.Poly(num if zeros else sp.diff(num, x), x).real_roots() if num.has(x) else []
    except (sp.PolynomialError, ValueError, TypeError, NotImplementedError):
        return out
    lo, hi = sp.Rational(str(dom.lo)), sp.Rational(str(dom.hi))
    if zeros and num.has(x):  # the rational zeros exactly
        out += [{**env, str(x): q} for q in sp.Poly(num, x).ground_roots() if lo <= q <= hi]
    for r in roots[:12]:
        for digits in (2, 4, 8, 16):
            q = sp.Rational(round(sp.Float(r.evalf(digits + 5)) * 10**digits), 10**digits)
            if lo <= q <= hi:
                out.append({**env, str(x): q})
    return out


def _exact_value(term: Any, env: dict[str, Any], weights: tuple[str, ...], rng: random.Random,
                 given: dict[str, str] | None = None
                 ) -> tuple[Fraction | Undefined, dict[str, str]] | None:
    """The kernel's exact value of ``term`` at ``env`` (integers and rationals; each real a
    one-point interval, so every divisor is checked there), with the project's conventions
    (an empty sum or product, ``ff``, ``rf``, binomials), and each weight ``w[j]`` a positive
    rational drawn from ``rng``; the kernel's :class:`Undefined` where it is undefined there,
    None where the kernel cannot read it.  Also the weights' values, for the counterexample."""
    ints = {k: v for k, v in env.items() if isinstance(v, int)}
    reals: dict[str, Any] = {k: ("interval", v, v) for k, v in env.items()
                             if isinstance(v, Fraction)}
    reals.update({w: ("weights",) for w in weights})
    ev = Evaluator(reals)
    try:
        (v,) = ev.values([term], ints)
    except Undefined as exc:  # undefined at the point: the relation does not hold there
        return exc, {}
    except (Unsupported, Excluded, ValueError, ZeroDivisionError, TypeError):
        return None
    given = given or {}  # the weights drawn for the difference, again for each side
    drawn = {a: Fraction(given[a]) if a in given else Fraction(rng.randint(1, 97),
                                                                rng.randint(1, 97))
             for a in ev.names if "[" in a}
    point = {**{k: v for k, v in env.items() if isinstance(v, Fraction)}, **drawn}
    val = sample_value(v, ev.names, point)
    return None if val is None else (val, {a: str(q) for a, q in drawn.items()})


def _relation_refuted(claim: Any, d: sp.Expr, strict: bool, seed: int,
                      sides: tuple[Any, Any] | None = None, nonzero: bool = False
                      ) -> Outcome | None:
    """REFUTED where the difference ``d`` of a relation's sides is exactly ``< 0`` (``<= 0``
    if strict; ``= 0`` for ``!=``, the ``nonzero`` relation) at a sample point (exact rationals:
    the simple fractions ``0, 1, 1/2, 1/3 ...`` of each interval first, then seeded samples,
    then points near the minima of ``d`` in the interval variable), else None.  Values are the
    kernel's (:func:`_exact_value`), never SymPy's evaluation.  The counterexample gives both
    sides' values."""
    rng = random.Random(f"{seed}:{claim.id}")
    envs = simple_points(claim, numcheck.samples(claim.symbols, rng, 40,
                                                 conditions=claim.extra.get("conditions", ())))
    envs += [p for env in envs[:3] for p in _near_minima(claim, d, env, zeros=nonzero)]
    try:
        term = from_sympy(sp.sympify(d))
        side_terms = tuple(from_sympy(sp.sympify(s)) for s in sides) if sides else ()
    except (Unsupported, ValueError, TypeError):
        return None
    names = free(term)
    weights = tuple(str(s) for s, dom in claim.symbols.items() if isinstance(dom, Weights))
    for env in envs:
        env = {k: (v if isinstance(v, int | Fraction) else Fraction(str(v)))
               for k, v in env.items() if k in names and not isinstance(v, tuple)}
        seed_w = repr(sorted((k, str(v)) for k, v in env.items()))
        got = _exact_value(term, env, weights, random.Random(seed_w))
        if got is None:
            continue
        val, drawn = got
        if isinstance(val, Undefined):  # never equal, never of a sign: the relation fails
            return Outcome(REFUTED, "exact evaluation at a sample point (the kernel's evaluator)",
                           "a side is undefined there", counterexample={
                               **{k: str(v) for k, v in env.items()}, "undefined": str(val)})
        if val == 0 if nonzero else (val < 0 or strict and val == 0):
            cex: dict[str, Any] = {**{k: str(v) for k, v in env.items()}, **drawn}
            ab = [_exact_value(s, env, weights, random.Random(seed_w), drawn)
                  for s in side_terms]
            if len(ab) == 2 and None not in ab and not any(isinstance(x[0], Undefined)
                                                           for x in ab):
                cex.update({"lhs": str(ab[0][0]), "rhs": str(ab[1][0])})
            else:
                cex["difference"] = str(val)
            return Outcome(REFUTED, "exact evaluation over Q at a sample point (the kernel's "
                           "evaluator)", "the relation fails there", counterexample=cex)
    return None


class _RelationMixin(_NumericMixin):
    """A relation's exact check: a sample point where it fails by the kernel's values refutes
    it; else the method's own check, which may support it but never refutes."""

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        d = self.expression() if hasattr(self, "expression") else self.expr
        nonzero = getattr(self, "relation", None) == "!="
        out = _guard(lambda: _relation_refuted(claim, d, getattr(self, "strict", False),
                                               rng.randrange(10**9), getattr(self, "sides", None),
                                               nonzero),
                     "exact evaluation", claim)
        if out is not None:
            if out.status == REFUTED:
                self.refuting = ({k: v for k, v in (out.counterexample or {}).items()
                                  if k not in ("lhs", "rhs", "difference")},)
            return out
        own = _guard(lambda: super(_RelationMixin, self).exact(claim, max_n, rng),
                     "exact evaluation", claim)
        if own.status == REFUTED:  # SymPy's values (its ff, rf, Karr products) refute nothing
            return Outcome(FAILED, own.method, "", "a point the method's own evaluation finds "
                           "is no refutation: only the kernel's values at a sample point refute a "
                           "relation, and they found none" + (" (for '!=': a zero of the "
                                                              "difference)" if nonzero else ""))
        return own


class UserSign(_RelationMixin, Sign):
    """:class:`Sign` for a user's relation without indices (the difference of its sides)."""

    def prove(self, claim: Any) -> Outcome:
        return _guard(lambda: Sign.prove(self, claim), "Bernstein sign certificate", claim)


class UserSquares(_RelationMixin, Squares):
    """:class:`Squares` for a user's relation whose difference is a constant times a square."""

    def prove(self, claim: Any) -> Outcome:
        return _guard(lambda: Squares.prove(self, claim), "sum of squares", claim)


def _as_square(d: sp.Expr) -> tuple[sp.Expr, sp.Expr] | None:
    """``(c, q)`` with ``d = c q^2``, ``c > 0`` a number and ``q`` a polynomial, else None (the
    search's guess; the kernel checks the identity)."""
    try:
        c, factors = sp.factor_list(sp.expand(unfold(d)))
    except (sp.PolynomialError, ValueError, TypeError):
        return None
    if not (c.is_Rational and c > 0 and factors and all(e % 2 == 0 for _, e in factors)):
        return None
    if not all(f.is_polynomial() for f, _ in factors):
        return None
    return c, sp.Mul(*[f ** (e // 2) for f, e in factors])


class UserNonneg(_RelationMixin, NonnegProduct):
    """:class:`NonnegProduct` for a user's relation ``expr >= 0`` with indices."""

    def prove(self, claim: Any) -> Outcome:
        return _guard(lambda: NonnegProduct.prove(self, claim), "product of nonnegative factors",
                      claim)


class _NoMethod:
    def __init__(self, why: str) -> None:
        self.why = why

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        return Outcome(FAILED, "no exact method", "", self.why)


class UserNumericOnly(_RelationMixin, _NoMethod):
    """No sign certificate applies to a user's relation: a failing sample point refutes it,
    else numeric evidence only."""

    def __init__(self, expr: Any, strict: bool, why: str) -> None:
        super().__init__(why)
        self.expr, self.strict = expr, strict

    def prove(self, claim: Any) -> Outcome:
        return Outcome(FAILED, "no sign certificate", "", self.why)


class UserSumIdentity(_NumericMixin, SumIdentity):
    """:class:`SumIdentity` for a user's sum over control points; the exact check runs over
    every integer point of the index domain with coordinates ``<= max_n`` (each index on its
    own, not all set to ``n``)."""

    def prove(self, claim: Any) -> Outcome:
        if not self.params:
            return Outcome(FAILED, "sum algebra", "", "no integer symbols: nothing index-general")
        return _guard(lambda: SumIdentity.prove(self, claim), "sum algebra", claim)

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        return _guard(lambda: self._exact(max_n, rng), "exact expansion", claim)

    def _exact(self, max_n: int, rng: random.Random) -> Outcome:
        envs = index_points(self._pd(), max_n) if self.params else [{}]
        checked = []
        for env in envs:
            if any(v > max_n for v in env.values()):
                continue
            one = SumIdentity(self.lhs.subs(env), self.rhs.subs(env), self.cont, params=())
            ok, cex = one._exact_at(0, rng)
            label = ", ".join(f"{k} = {v}" for k, v in env.items()) or "no indices"
            if not ok:
                cex = {k: v for k, v in (cex or {}).items() if k != "n"}
                return Outcome(REFUTED, "exact expansion (python-flint fmpq_mpoly)",
                               f"differs at {label}",
                               counterexample={**{str(k): v for k, v in env.items()}, **cex},
                               checked=checked + [label])
            checked.append(label)
        if not checked:
            return Outcome(FAILED, "exact expansion", "", f"no index point with indices <= {max_n}")
        return Outcome(PROVED, "exact expansion over Q (python-flint fmpq_mpoly)",
                       f"equal at all {len(checked)} index points with indices <= {max_n}",
                       checked=[f"indices <= {max_n}"])
