"""Strategies for statements about rational functions with positive parameters (weights).

* :class:`Sign` -- ``expr >= 0`` (or ``> 0``) for ``u`` in ``[0, 1]`` (or ``(0, 1)``) and all
  positive parameters: numerator and denominator by Bernstein certificates whose coefficients are
  polynomials in the parameters with nonnegative coefficients;
* :class:`LinearSolve` -- a printed solution of a linear system is its unique solution;
* :class:`Squares` -- ``expr`` is a sum of (positive coefficient) x (square) terms, re-expanded;
* :class:`Deduction` -- a claim that follows from other claims (re-run here) and, where the text
  does, from a cited theorem that is shown as such in the evidence;
* :class:`CurveInclusion` -- ``{F(a)} subset {G(b)}`` for curves, by a parameter map ``b = m(a)``
  of ``[0, 1]`` into ``[0, 1]`` with ``G(m(a)) = F(a)``; two of them make a set equality.
"""

from __future__ import annotations

import random
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import sympy as sp

from casteljau.model.claim import Interval, Positive, Real, Weights
from casteljau.model.outcome import FAILED, NA, PROVED, REFUTED, NumericOutcome, Outcome
from casteljau.strategies import numcheck
from casteljau.symbolic.positivity import coeff_ok, nonneg_box


def _domain_value(dom: Any, rng: random.Random) -> sp.Rational:
    if isinstance(dom, Positive | Weights):
        return sp.Rational(rng.randint(1, 400), rng.randint(1, 97))
    if isinstance(dom, Interval):
        lo, hi = sp.Rational(str(dom.lo)), sp.Rational(str(dom.hi))
        return lo + (hi - lo) * sp.Rational(rng.randint(0, 96), 96)
    if isinstance(dom, Real):
        return sp.Rational(rng.randint(-400, 400), rng.randint(1, 97))
    return sp.Rational(rng.randint(-96, 96), 97)


def exact_point(symbols: dict[Any, Any], free: set[sp.Symbol], rng: random.Random
                ) -> dict[sp.Symbol, sp.Rational]:
    """Exact rational values for ``free`` symbols, drawn from their declared domains."""
    doms = {k: d for k, d in symbols.items() if isinstance(k, sp.Symbol)}
    return {s: _domain_value(doms.get(s), rng) for s in sorted(free, key=str)}


def _strip_ends(num: sp.Poly, u: sp.Symbol) -> tuple[sp.Poly, int, int]:
    """``num = u^a (1-u)^b rest``; the factors u and 1 - u are positive on (0, 1)."""
    a = b = 0
    one_minus = sp.Poly(1 - u, *num.gens)
    uu = sp.Poly(u, *num.gens)
    while not num.is_zero:
        q, r = sp.div(num, uu)
        if not r.is_zero:
            break
        num, a = q, a + 1
    while not num.is_zero:
        q, r = sp.div(num, one_minus)
        if not r.is_zero:
            break
        num, b = q, b + 1
    return num, a, b


@dataclass
class Sign:
    """``expr >= 0`` (``> 0`` if ``strict``) for ``var`` in ``[0, 1]`` (``(0, 1)`` if ``open``)
    and every value of the ``positive`` parameters (after ``subs``)."""

    expr: sp.Expr
    var: sp.Symbol
    positive: tuple[sp.Symbol, ...] = ()
    strict: bool = False
    open: bool = False
    subs: dict[sp.Symbol, sp.Expr] = field(default_factory=dict)

    def expression(self) -> sp.Expr:
        return sp.sympify(self.expr).subs(self.subs, simultaneous=True) if self.subs else self.expr

    def prove(self, claim: Any) -> Outcome:
        num, den = sp.fraction(sp.together(self.expression()))
        gens = (self.var, *self.positive)
        lines = []
        cd = nonneg_box(sp.expand(den), (self.var,), self.positive, strict=True)
        if not cd.ok:
            cd_neg = nonneg_box(sp.expand(-den), (self.var,), self.positive, strict=True)
            if not cd_neg.ok:
                return Outcome(FAILED, "sign certificate", f"denominator {den}: {cd}")
            num, den = -num, -den
            cd = cd_neg
        lines.append(f"denominator {sp.factor(den)} > 0: {cd}")
        pn = sp.Poly(sp.expand(num), *gens)
        rest, a, b = _strip_ends(pn, self.var) if self.open else (pn, 0, 0)
        if a or b:
            lines.append(f"numerator = {self.var}^{a} (1-{self.var})^{b} * ({rest.as_expr()}), the "
                         f"first factors > 0 on the open interval")
        cn = nonneg_box(rest.as_expr(), (self.var,), self.positive, strict=self.strict)
        if not cn.ok:
            return Outcome(FAILED, "sign certificate", "\n".join(lines + [f"numerator: {cn}"]))
        lines.append(f"numerator factor {'>' if self.strict else '>='} 0: {cn}")
        where = f"({self.var} in {'(0, 1)' if self.open else '[0, 1]'}, "
        where += f"{', '.join(map(str, self.positive))} > 0)" if self.positive else ")"
        return Outcome(PROVED, "Bernstein certificates with coefficients polynomial in positive "
                       "parameters " + where, "\n".join(lines))

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        e = self.expression()
        for k in range(40):
            pt = exact_point(claim.symbols, e.free_symbols, rng)
            if self.open and pt.get(self.var) in (0, 1):
                pt[self.var] = sp.Rational(1, 3)
            elif not self.open and k < 2 and self.var in e.free_symbols:
                pt[self.var] = sp.Integer(k)  # the ends of the closed interval first
            val = sp.together(e.subs(pt))
            if not val.is_Rational:
                return Outcome(FAILED, "exact evaluation", f"value {val} not rational")
            if val < 0 or (self.strict and val == 0):
                return Outcome(REFUTED, "exact evaluation", counterexample={
                    **{str(a): str(b) for a, b in pt.items()}, "value": str(val)}, checked=[k])
        return Outcome(PROVED, "exact evaluation at 40 rational points", "sign holds at each",
                       sampled=True)

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        return numcheck.check(claim, digits, seed)


@dataclass
class LinearSolve:
    """The printed ``solution`` is the unique solution of the linear ``equations``."""

    equations: tuple[sp.Expr, ...]  # each == 0
    unknowns: tuple[sp.Symbol, ...]
    solution: dict[sp.Symbol, sp.Expr]
    nonzero: tuple[sp.Symbol, ...] = ()  # parameters known nonzero (positive)

    def prove(self, claim: Any) -> Outcome:
        A, b = sp.linear_eq_to_matrix([sp.expand(e) for e in self.equations], list(self.unknowns))
        det = sp.factor(A.det())
        det_ok = det != 0 and all(f.is_number or f in self.nonzero or (
            f.is_Pow and f.base in self.nonzero) for f in sp.Mul.make_args(det))
        residual = [sp.cancel(e.subs(self.solution, simultaneous=True)) for e in self.equations]
        ok = det_ok and all(r == 0 for r in residual)
        return Outcome(PROVED if ok else FAILED,
                       "exact linear algebra: the determinant is nonzero and the printed solution "
                       "satisfies every equation", f"det = {det}; residuals {residual}")

    def kernel_spans(self, claim: Any, max_n: int) -> tuple[None, list]:
        """The equations and ``unknown = printed value`` imply each other (where the nonzero
        parameters are nonzero): the solution set is exactly the printed point."""
        from casteljau.strategies.kernel_bridge import directed

        at = [x - self.solution[x] for x in self.unknowns]
        return None, directed("iff", {}, list(self.equations), at, list(self.unknowns),
                              tuple(self.nonzero))

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        free = set().union(*[sp.sympify(e).free_symbols for e in self.equations]) - set(
            self.unknowns)
        for k in range(12):
            pt = exact_point(claim.symbols, free, rng)
            eqs = [sp.sympify(e).subs(pt) for e in self.equations]
            sol = sp.solve(eqs, list(self.unknowns), dict=True)
            want = {x: sp.sympify(v).subs(pt) for x, v in self.solution.items()}
            if len(sol) != 1 or any(sp.nsimplify(sol[0][x] - want[x]) != 0 for x in self.unknowns):
                return Outcome(REFUTED, "exact solve at rational parameters", counterexample={
                    **{str(a): str(b) for a, b in pt.items()}, "solutions": str(sol),
                    "printed": str(want)}, checked=[k])
        return Outcome(PROVED, "exact solve at 12 rational parameter points", "unique, as printed",
                       sampled=True)

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        return numcheck.check(claim, digits, seed)


@dataclass
class Squares:
    """``expr`` (claimed ``> 0`` / ``< 0`` with ``sign``) equals ``sign * sum c_k q_k^2`` with
    ``c_k`` polynomials in positive parameters with nonnegative coefficients."""

    expr: sp.Expr
    terms: tuple[tuple[sp.Expr, sp.Expr], ...]
    positive: tuple[sp.Symbol, ...]
    sign: int = 1
    strict: bool = True

    def prove(self, claim: Any) -> Outcome:
        total = sum((c * q**2 for c, q in self.terms), sp.S.Zero)
        if sp.expand(self.sign * self.expr - total) != 0:
            return Outcome(FAILED, "sum of squares", "the decomposition does not expand back")
        if not all(coeff_ok(c, self.positive, False) for c, _ in self.terms):
            return Outcome(FAILED, "sum of squares", "a coefficient is not nonnegative")
        def positive_monomial(q: sp.Expr) -> bool:
            if q.is_number:
                return q != 0
            if not self.positive or q.free_symbols - set(self.positive):
                return False
            poly = sp.Poly(q, *self.positive)
            return len(poly.terms()) == 1 and poly.LC() != 0

        strict_term = any(coeff_ok(c, self.positive, True) and positive_monomial(q)
                          for c, q in self.terms)
        if self.strict and not strict_term:
            return Outcome(FAILED, "sum of squares", "no term is strictly positive")
        shown = " + ".join(f"({c})*({q})^2" for c, q in self.terms)
        return Outcome(PROVED, "sum of squares with coefficients positive in the parameters "
                       f"({', '.join(map(str, self.positive))} > 0)",
                       f"{'' if self.sign > 0 else '-'}({self.expr}) = {shown}")

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        for k in range(30):
            pt = exact_point(claim.symbols, sp.sympify(self.expr).free_symbols, rng)
            val = sp.Rational(self.sign) * sp.sympify(self.expr).subs(pt)
            if val < 0 or (self.strict and val == 0):
                return Outcome(REFUTED, "exact evaluation", counterexample={
                    **{str(a): str(b) for a, b in pt.items()}, "value": str(val)}, checked=[k])
        return Outcome(PROVED, "exact evaluation at 30 rational points", "sign holds at each",
                       sampled=True)

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        return numcheck.check(claim, digits, seed)


@dataclass
class Cited:
    """A theorem the text cites and this project does not prove: no proof, no exact check, the
    claim's numeric encoding only (at most NUMERIC_ONLY)."""

    theorem: str

    def prove(self, claim: Any) -> Outcome:
        return Outcome(NA, f"cited theorem ({self.theorem}); not proved here")

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        return Outcome(NA, "cited theorem; no exact check")

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome | None:
        return numcheck.check(claim, digits, seed)


@dataclass
class Deduction:
    """Follows from the ``premises`` (claim ids, each re-run here and required PROVED_GENERAL)
    and from ``cited`` theorems that the text cites and this project does not prove."""

    premises: tuple[str, ...]
    argument: str
    cited: tuple[str, ...] = ()
    exact_check: Callable[[random.Random], tuple[bool, dict | None, str]] | None = None

    def prove(self, claim: Any) -> Outcome:
        from .context import RUN

        premise_verdict = RUN.premise_verdict
        if not self.premises:
            return Outcome(FAILED, "deduction", "a deduction needs at least one premise")
        verdicts = {pid: premise_verdict(pid) for pid in self.premises}
        ok = all(v == "PROVED_GENERAL" for v in verdicts.values())
        cert = "; ".join(f"{p}: {v}" for p, v in verdicts.items())
        if self.cited:
            cert += "; CITED (not proved here): " + "; ".join(self.cited)
        return Outcome(PROVED if ok else FAILED, "deduction from proved claims"
                       + (" and a cited theorem" if self.cited else ""), cert, self.argument)

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        if self.exact_check is None:
            return Outcome(NA, "no exact check for a deduction")
        ok, cex, text = self.exact_check(rng)
        return Outcome(PROVED if ok else REFUTED, "exact check at rational parameters", text,
                       counterexample=cex, sampled=True)

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome | None:
        return numcheck.check(claim, digits, seed) if claim.numeric else None


@dataclass
class Argued:
    """The general proof of ``proof`` (typically a :class:`Deduction` by induction) with the
    exact fixed-degree check and the numeric check of ``check``: the three stay independent."""

    proof: Any
    check: Any

    @property
    def cited(self) -> tuple[str, ...]:
        return tuple(getattr(self.proof, "cited", ()) or ())

    @property
    def numeric_check(self) -> Any:
        """The check's own numeric encoding, if it has one (else the claim's is used)."""
        return getattr(self.check, "numeric_check", None)

    def prove(self, claim: Any) -> Outcome:
        return self.proof.prove(claim)

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        """The check's exact test; where the general proof is itself a statement with an exact
        test (not a deduction), that encoding is tested too: the two encodings of the printed
        formula must agree, and a refutation of either is kept (then the engine reports the
        disagreement with the numeric side as a CONFLICT, never a proof)."""
        out = self.check.exact(claim, max_n, rng)
        if out.status == REFUTED or isinstance(self.proof, Deduction) or not hasattr(
                self.proof, "exact"):
            return out
        try:
            own = self.proof.exact(claim, max_n, rng)
        except Exception:  # noqa: BLE001 - an encoding the exact evaluator does not take: no test
            return out
        if own.status == REFUTED:
            return Outcome(REFUTED, "exact check of the general proof's encoding: " + own.method,
                           own.certificate + " (the fixed-degree check passed: the two encodings "
                           "of the statement disagree)", own.detail,
                           counterexample=own.counterexample, checked=own.checked)
        return out

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome | None:
        return self.check.numeric(claim, digits, seed)


@dataclass
class CurveInclusion:
    """``{F(a) : a in [0,1]} subset {G(b) : b in [0,1]}`` by ``b = m(a)``."""

    F: sp.Expr
    a: sp.Symbol
    G: sp.Expr
    b: sp.Symbol
    m: sp.Expr
    positive: tuple[sp.Symbol, ...]
    text: str = ""
    symbols: dict[Any, Any] = field(default_factory=dict)

    def prove(self) -> tuple[bool, list[str], list[str]]:
        lo = Sign(self.m, self.a, self.positive).prove(None)
        hi = Sign(1 - self.m, self.a, self.positive).prove(None)
        diff = sp.together(self.G.subs(self.b, self.m) - self.F)
        num = sp.expand(sp.fraction(diff)[0])
        ok = lo.status == PROVED and hi.status == PROVED and num == 0
        lines = [f"m({self.a}) = {self.m} lies in [0, 1]: {lo.status}, {hi.status}",
                 f"G(m({self.a})) = F({self.a}): {'numerator expands to 0' if num == 0 else 'NO'}"]
        return ok, lines, [lo.detail, hi.detail]

    def exact(self, max_n: int, rng: random.Random) -> tuple[bool, dict | None, list[str]]:
        free = (self.F.free_symbols | self.G.free_symbols | self.m.free_symbols) - {self.b}
        for _ in range(12):
            pt = exact_point(self.symbols, free, rng)
            mv = sp.together(self.m.subs(pt))
            lhs, rhs = sp.together(self.G.subs(self.b, mv).subs(pt)), sp.together(self.F.subs(pt))
            if not (0 <= mv <= 1) or sp.expand(lhs - rhs) != 0:
                return False, {**{str(k): str(v) for k, v in pt.items()}, "m": str(mv),
                               "lhs": str(lhs), "rhs": str(rhs)}, [self.text]
        return True, None, [f"{self.text}: exact at 12 rational points"]


@dataclass
class AllOf:
    """A conjunction: every part is proved (and checked exactly) on its own."""

    parts: tuple[Any, ...]

    def prove(self, claim: Any) -> Outcome:
        outs = [p.prove(claim) for p in self.parts]
        ok = all(o.status == PROVED for o in outs)
        return Outcome(PROVED if ok else FAILED, "conjunction: " + "; ".join(
            dict.fromkeys(o.method for o in outs)), " | ".join(o.certificate for o in outs))

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        outs = [p.exact(claim, max_n, rng) for p in self.parts]
        for o in outs:
            if o.status == REFUTED:
                return o
        ok = all(o.status == PROVED for o in outs)
        return Outcome(PROVED if ok else FAILED, "conjunction of exact checks",
                       " | ".join(o.certificate for o in outs))

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        return numcheck.check(claim, digits, seed)
