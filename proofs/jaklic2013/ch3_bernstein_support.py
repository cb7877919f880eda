"""Helpers for jaklic2013 §3.1-3.4 (Bernstein basis, de Casteljau, derivatives).

* :func:`prove_term_sum` / :class:`TermSum` -- ``sum_k T_k == 0`` for hypergeometric terms
  ``T_k`` on an integer index domain (Pascal's rule, Izrek 3, the derivative of B_i^n): each
  term is brought to the normal form of :mod:`casteljau.symbolic.terms` (boundary cases split
  as there); then a common factor is taken out -- for each class of factorials ``(L + c)!`` the
  smallest argument ``(L + m)!`` (itself an argument certified ``>= 0``, so the quotients are
  products of factors ``>= 1``), for each power base the smallest exponent (the exponents must
  differ by integer constants; each is ``>= 0`` or its base is nonzero), the sign ``(-1)^s``
  (parities must differ by integers) -- and the remaining rational function of the indices and
  the continuous variables is expanded to ``0`` over Q.
* :func:`diff_sum` -- the exact derivative of a sum of Bernstein terms: the summand is
  unfolded and differentiated (product rule, exact), and a piece whose coefficient vanishes at
  an end of the range (``j t^(j-1)`` at ``j = 0``) has that end dropped (zero convention).
* :class:`Induction` -- a deduction from a base and a step claim, with an exact check for each
  fixed degree.
* :class:`MultiSumIdentity` -- :class:`SumIdentity` whose exact check enumerates every tuple of
  the parameters in their domain (not only all parameters equal to ``n``).
* :func:`casteljau_point` -- the intermediate points ``b_i^r`` of (3.7) for fixed ``r, i``
  (exact, linear in the points).
"""

from __future__ import annotations

import itertools
import random
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import sympy as sp

from casteljau.symbolic.exact import Exact
from casteljau.symbolic.functions import bern, unfold
from casteljau.symbolic.linear import LinearDomain, NotLinear, affine
from casteljau.symbolic.terms import CannotNormalize, Split, normalize

from .. import numcheck
from ..outcome import FAILED, NA, PROVED, REFUTED, NumericOutcome, Outcome
from ..strategies import SumIdentity
from ..strategies_rational import Deduction


def _const_diff(a: sp.Expr, b: sp.Expr, index: tuple[sp.Symbol, ...]) -> int | None:
    d = sp.expand(a - b)
    if d.is_Integer:
        return int(d)
    return None


def _combine(nts: list[Any], index: tuple[sp.Symbol, ...]) -> tuple[bool, str]:
    """Take the common factor out of normalized terms; check the remaining sum is 0."""
    if not nts:
        return True, "every term vanishes"
    ref = nts[0]
    # signs
    signs = []
    for nt in nts:
        d = sp.expand(nt.parity - ref.parity)
        try:
            a = affine(d, index)
        except NotLinear:
            return False, f"sign exponent {d} not affine"
        if any(sp.Rational(c) % 2 != 0 for key, c in a.items() if key != 1):
            return False, f"signs differ by (-1)^({d})"
        signs.append((-1) ** int(sp.Rational(a.get(1, 0))))
    # factorial classes
    facts: list[dict[sp.Expr, list[tuple[int, int]]]] = []
    for nt in nts:
        cls: dict[sp.Expr, list[tuple[int, int]]] = {}
        for arg, s in nt.factorials:
            arg = sp.expand(arg)
            c = arg.as_coeff_Add()[0] if arg.as_coeff_Add()[0].is_Integer else sp.S.Zero
            key = sp.expand(arg - c)
            cls.setdefault(key, []).append((int(c), s))
        facts.append(cls)
    keys = set().union(*facts)
    rest = [sp.S.One] * len(nts)
    for key in keys:
        m = min(c for cls in facts for c, _ in cls.get(key, []))
        sigma = None
        for k, cls in enumerate(facts):
            tot = sum(s for _, s in cls.get(key, []))
            if sigma is None:
                sigma = tot
            elif tot != sigma:
                return False, f"factorials of {key} + const do not cancel to a common factor"
            for c, s in cls.get(key, []):
                prod = sp.Mul(*[key + q for q in range(m + 1, c + 1)])
                rest[k] *= prod**s
    # powers
    bases = set().union(*(set(nt.powers) for nt in nts))
    for base in bases:
        exps = [nt.exponent(base) for nt in nts]
        diffs = [_const_diff(e, exps[0], index) for e in exps]
        if any(d is None for d in diffs):
            return False, f"exponents of {base} do not differ by constants: {exps}"
        lo = min(diffs)
        for k, d in enumerate(diffs):
            rest[k] *= base ** (d - lo)
    total = sp.Add(*[nt.coeff * sg * nt.index_rational * r
                     for nt, sg, r in zip(nts, signs, rest, strict=True)])
    num, _ = sp.fraction(sp.together(total))
    num = sp.expand(num)
    if num != 0:
        return False, f"remaining sum is {sp.factor(total)}, not 0"
    return True, f"{len(nts)} term(s); common factor taken out, the rest expands to 0"


def prove_term_sum(terms: list[sp.Expr], domain: LinearDomain, cont: tuple[sp.Symbol, ...],
                   depth: int = 0) -> tuple[bool, list[str]]:
    """``sum(terms) == 0`` at every integer point of ``domain`` (boundary cases split)."""
    pad = "  " * depth
    if domain.eqs:
        v, val = domain.solve_eq(domain.eqs[0])
        rest = LinearDomain(tuple(x for x in domain.variables if x != v),
                            [sp.expand(g.subs(v, val)) for g in domain.ineqs],
                            [sp.expand(e.subs(v, val)) for e in domain.eqs[1:]])
        ok, lines = prove_term_sum([sp.sympify(te).subs(v, val) for te in terms], rest, cont,
                                   depth + 1)
        return ok, [f"{pad}substitute {v} = {val}", *lines]
    if domain.is_empty():
        return True, [f"{pad}empty domain"]
    for g in domain.ineqs:
        if g.free_symbols and domain.implies(-g) is not None:
            return prove_term_sum(terms, domain.with_eq(g), cont, depth)
    try:
        nts = [normalize(sp.sympify(te), domain, cont) for te in terms]
    except Split as s:
        if depth > 10:
            return False, [f"{pad}too many splits"]
        ok1, l1 = prove_term_sum(terms, domain.with_eq(s.form - s.value), cont, depth + 1)
        ok2, l2 = prove_term_sum(terms, domain.with_ineq(s.form - s.value - 1), cont, depth + 1)
        return ok1 and ok2, [f"{pad}case split {s}", *l1, *l2]
    except CannotNormalize as exc:
        return False, [f"{pad}cannot normalize: {exc}"]
    nts = [nt for nt in nts if not nt.zero]
    ok, why = _combine(nts, tuple(domain.variables))
    return ok, [f"{pad}on {domain}: {why}"]


def _index_points(domain: LinearDomain, max_n: int) -> list[dict[sp.Symbol, int]]:
    out = []
    vs = domain.variables
    for vals in itertools.product(range(-1, max_n + 2), repeat=len(vs)):
        env = dict(zip(vs, vals, strict=True))
        if all(sp.sympify(g).subs(env) >= 0 for g in domain.ineqs) and all(
                sp.sympify(h).subs(env) == 0 for h in domain.eqs):
            out.append(env)
    return out


@dataclass
class TermSum:
    """``lhs == rhs`` where both sides are sums of hypergeometric terms (no points)."""

    lhs: sp.Expr
    rhs: sp.Expr
    domain: LinearDomain
    cont: tuple[sp.Symbol, ...] = ()

    def _terms(self) -> list[sp.Expr]:
        lhs = sp.expand(self.lhs, power_base=False, power_exp=False, multinomial=False)
        rhs = sp.expand(self.rhs, power_base=False, power_exp=False, multinomial=False)
        return [*sp.Add.make_args(lhs), *(-a for a in sp.Add.make_args(rhs))]

    def prove(self, claim: Any) -> Outcome:
        ok, lines = prove_term_sum(self._terms(), self.domain, self.cont)
        return Outcome(PROVED if ok else FAILED,
                       "sum of hypergeometric terms: normal forms, common factor, rest expands to 0",
                       f"{len(lines)} step(s)", "\n".join(lines), checked=[str(self.domain)])

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        E = Exact(self.cont)
        pts = _index_points(self.domain, max_n)
        for env in pts:
            if not E.equal(E.evaluate(self.lhs, env), E.evaluate(self.rhs, env)):
                return Outcome(REFUTED, "exact evaluation over Q", f"differs at {env}",
                               counterexample={str(k): v for k, v in env.items()})
        return Outcome(PROVED, "exact evaluation over Q",
                       f"equal at all {len(pts)} index points with indices <= {max_n + 1}")

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        return numcheck.check(claim, digits, seed)


def diff_sum(expr: sp.Expr, x: sp.Symbol) -> sp.Expr:
    """The exact derivative in ``x`` of an ``Add`` of (nested) sums of Bernstein terms."""
    out = sp.S.Zero
    for term in sp.Add.make_args(sp.sympify(expr)):
        scale, body, limits = sp.S.One, term, []
        if body.is_Mul and any(isinstance(f, sp.Sum) for f in body.args):
            sums = [f for f in body.args if isinstance(f, sp.Sum)]
            scale = sp.Mul(*[f for f in body.args if f is not sums[0]])
            body = sums[0]
        while isinstance(body, sp.Sum):
            limits = [*limits, *body.limits]
            body = body.function
        d = sp.expand(sp.diff(scale * unfold(body), x), power_base=False, power_exp=False)
        for piece in sp.Add.make_args(d):
            lims = list(limits)
            if lims:
                v, lo, hi = lims[0]
                if sp.expand(piece.subs(v, lo)) == 0:
                    lo = lo + 1
                if sp.expand(piece.subs(v, hi)) == 0:
                    hi = hi - 1
                lims[0] = (v, lo, hi)
                out += sp.Sum(piece, *lims)
            else:
                out += piece
    return out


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
        pts = _index_points(self._pd(), max_n)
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


__all__ = ["Induction", "MultiSumIdentity", "TermSum", "bern", "casteljau_check",
           "casteljau_point", "diff_sum", "prove_term_sum"]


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

        from ..strategies import Box  # noqa: F401 - the region named in the certificate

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

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        E = Exact(())
        pts = _index_points(self.domain, max_n)
        for env in pts:
            for q in range(0, 13):
                x = sp.Rational(q, 12)
                val = E.evaluate(self.expr.subs(self.var, x), env).parts.get(None)
                v = sp.Rational(str(val.leading_coefficient())) if val is not None and not \
                    val.is_zero() else 0
                if v < 0:
                    return Outcome(REFUTED, "exact evaluation", counterexample={
                        **{str(k): w for k, w in env.items()}, str(self.var): str(x), "value": str(v)})
        return Outcome(PROVED, "exact evaluation over Q", f"{len(pts)} index points x 13 values")

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        return numcheck.check(claim, digits, seed)


__all__ += ["FixedCheck", "NonnegProduct"]
