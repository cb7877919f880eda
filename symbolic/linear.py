"""Integer index domains cut out by linear constraints, and verified Farkas certificates.

A :class:`LinearDomain` is ``{z in Z^d : g_k(z) >= 0, h_l(z) = 0}`` for affine forms with
integer coefficients.  ``implies(f)`` proves ``f >= 0`` on the domain by a **Farkas certificate**
``f = c + sum lambda_k g_k + sum mu_l h_l`` with ``lambda >= 0`` and ``c >= 0``: the multipliers
come from exact Fourier-Motzkin elimination, and the identity is then re-checked by expansion, so the LP is
only a search procedure and never part of the proof.  The real relaxation is used, which is
sound (every integer point is a real point) though not complete.

>>> from sympy import symbols
>>> n, i, j = symbols("n i j", integer=True)
>>> D = LinearDomain((n, i, j), [n, i, n - i, j, n - i - j])
>>> D.implies(n - j) is not None, D.implies(j - 1) is None
(True, True)
"""

from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction

import sympy as sp


class NotLinear(ValueError):
    """An expression that should be an affine form with integer coefficients is not."""


def affine(expr: sp.Expr, variables: tuple[sp.Symbol, ...]) -> dict[sp.Symbol | int, sp.Integer]:
    """Coefficients of an affine form (key ``1`` is the constant); raises :class:`NotLinear`."""
    expr = sp.expand(sp.sympify(expr))
    extra = expr.free_symbols - set(variables)
    if extra:
        raise NotLinear(f"{expr} involves {sorted(map(str, extra))}")
    poly = sp.Poly(expr, *variables) if variables else sp.Poly(expr, sp.Dummy())
    if poly.total_degree() > 1:
        raise NotLinear(f"{expr} is not affine")
    out: dict[sp.Symbol | int, sp.Integer] = {}
    for v in variables:
        c = poly.coeff_monomial(v)
        if c:
            out[v] = sp.Integer(c) if sp.Rational(c).q == 1 else sp.Rational(c)
    c0 = expr.subs({v: 0 for v in variables})
    if c0:
        out[1] = sp.Rational(c0)
    return out


@dataclass(frozen=True)
class Certificate:
    """``f = const + sum(mult * g)``: a checked proof that ``f >= 0`` on a domain."""

    form: sp.Expr
    const: sp.Rational
    multipliers: tuple[tuple[sp.Expr, sp.Rational], ...]
    vacuous: bool = False  # the domain is empty: sum(mult * g) is a negative constant

    def __str__(self) -> str:
        if self.vacuous:
            return "domain empty: " + " + ".join(f"{m}*({g})" for g, m in self.multipliers if m)
        parts = [f"{m}*({g})" for g, m in self.multipliers if m]
        return f"{self.form} = {self.const} + " + (" + ".join(parts) if parts else "0")


@dataclass
class LinearDomain:
    """A conjunction of affine constraints ``ineqs >= 0`` and ``eqs == 0`` over integer variables."""

    variables: tuple[sp.Symbol, ...]
    ineqs: list[sp.Expr] = field(default_factory=list)
    eqs: list[sp.Expr] = field(default_factory=list)

    def __post_init__(self) -> None:
        self.ineqs = [sp.expand(g) for g in self.ineqs]
        self.eqs = [sp.expand(h) for h in self.eqs]
        self._cache: dict[sp.Expr, Certificate | None] = {}

    # -- construction ---------------------------------------------------------------------
    def with_ineq(self, g: sp.Expr) -> LinearDomain:
        return LinearDomain(self.variables, [*self.ineqs, g], list(self.eqs))

    def with_eq(self, h: sp.Expr) -> LinearDomain:
        return LinearDomain(self.variables, list(self.ineqs), [*self.eqs, h])

    def subs(self, mapping: dict, variables: tuple[sp.Symbol, ...] | None = None) -> LinearDomain:
        vs = self.variables if variables is None else variables
        return LinearDomain(
            vs,
            [sp.expand(sp.sympify(g).subs(mapping, simultaneous=True)) for g in self.ineqs],
            [sp.expand(sp.sympify(h).subs(mapping, simultaneous=True)) for h in self.eqs],
        )

    # -- reasoning ------------------------------------------------------------------------
    def implies(self, f: sp.Expr) -> Certificate | None:
        """A verified certificate that ``f >= 0`` on the domain, or ``None`` if none is found."""
        f = sp.expand(sp.sympify(f))
        if f in self._cache:
            return self._cache[f]
        cert = self._farkas(f)
        self._cache[f] = cert
        return cert

    def implies_eq(self, f: sp.Expr) -> bool:
        return self.implies(f) is not None and self.implies(-f) is not None

    def is_empty(self) -> bool:
        """True when the real relaxation is infeasible (then every claim on it holds vacuously)."""
        return self.implies(sp.Integer(-1)) is not None

    def _farkas(self, f: sp.Expr) -> Certificate | None:
        """Search multipliers by Fourier-Motzkin elimination on ``{g >= 0, -f > 0}``.

        (sympy's simplex was tried first and returned infeasible "optima" on small
        equality-constrained problems with sympy 1.14; exact elimination is simple and small.)
        A contradiction row ``sum lam_k g_k - mu f = c`` with ``mu > 0`` and ``c < 0`` (or
        ``c <= 0``, the row being strict) gives ``f = -c/mu + sum (lam_k/mu) g_k``.
        """
        gs = list(self.ineqs) + list(self.eqs) + [-h for h in self.eqs]
        m = len(gs)
        rows: list[tuple[dict, Fraction, bool, tuple[Fraction, ...]]] = []
        for k, g in enumerate(gs + [-f]):
            a = affine(g, self.variables)
            coeffs = {v: Fraction(int(sp.numer(c)), int(sp.denom(c)))
                      for v, c in a.items() if v != 1}
            c0 = a.get(1, 0)
            const = Fraction(int(sp.numer(c0)), int(sp.denom(c0)))
            mult = tuple(Fraction(int(k == r)) for r in range(m + 1))
            rows.append((coeffs, const, k == m, mult))
        for v in self.variables:
            pos = [r for r in rows if r[0].get(v, 0) > 0]
            neg = [r for r in rows if r[0].get(v, 0) < 0]
            rows = [r for r in rows if r[0].get(v, 0) == 0]
            for p in pos:
                for q in neg:
                    a, b = -q[0][v], p[0][v]
                    coeffs = {}
                    for w in set(p[0]) | set(q[0]):
                        c = a * p[0].get(w, 0) + b * q[0].get(w, 0)
                        if c and w != v:
                            coeffs[w] = c
                    mult = tuple(a * x + b * y for x, y in zip(p[3], q[3], strict=True))
                    rows.append((coeffs, a * p[1] + b * q[1], p[2] or q[2], mult))
            if len(rows) > 4000:
                return None
        for coeffs, const, strict, mult in rows:
            if not coeffs and mult[m] == 0 and const < 0:
                # the domain itself is infeasible: sum lam_k g_k = const < 0
                lam = [sp.Rational(x.numerator, x.denominator) for x in mult[:m]]
                total = sp.expand(sum((x * g for x, g in zip(lam, gs, strict=True)), sp.S.Zero))
                if total.is_Rational and total < 0:
                    return Certificate(f, sp.S.Zero, tuple(zip(gs, lam, strict=True)), True)
            if coeffs or mult[m] <= 0:
                continue
            if const < 0 or (strict and const == 0):
                mu = mult[m]
                lam = [sp.Rational(x.numerator, x.denominator) / sp.Rational(mu.numerator,
                       mu.denominator) for x in mult[:m]]
                return self._verified(f, gs, lam)
        return None

    @staticmethod
    def _verified(f: sp.Expr, gs: list[sp.Expr], mult: list[sp.Rational]) -> Certificate | None:
        rest = sp.expand(f - sum((m * g for m, g in zip(mult, gs, strict=True)), sp.S.Zero))
        if not rest.is_Rational or rest < 0:
            return None
        return Certificate(f, sp.Rational(rest), tuple(zip(gs, mult, strict=True)))

    # -- elimination ----------------------------------------------------------------------
    def solve_eq(self, h: sp.Expr, prefer: tuple[sp.Symbol, ...] = ()) -> tuple[sp.Symbol, sp.Expr]:
        """Solve ``h = 0`` for a variable with coefficient +-1 (preferring ``prefer``)."""
        a = affine(h, self.variables)
        order = [v for v in prefer if v in a] + [v for v in self.variables if v not in prefer]
        for v in order:
            if a.get(v) in (1, -1):
                return v, sp.expand(v - h / a[v])
        raise NotLinear(f"cannot solve {h} = 0 for a variable with unit coefficient")

    def __str__(self) -> str:
        parts = [f"{g} >= 0" for g in self.ineqs] + [f"{h} = 0" for h in self.eqs]
        return " & ".join(parts) if parts else "true"
