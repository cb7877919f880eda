"""The special functions of the sources as SymPy objects, with their conventions made explicit.

* ``binom(m, k)`` prints as :math:`\\binom{m}{k}`, ``C(m, k)`` as :math:`C_m^k` (kms2007, gms2006).
  Both follow the **zero convention**: for integers, ``binom(m, k) = m!/(k!(m-k)!)`` when
  ``0 <= k <= m`` and ``0`` otherwise (so ``binom(-1, 0) == 0``, unlike ``sympy.binomial``).
* ``bern(k, m, x)`` is the Bernstein polynomial :math:`b_k^m(x) = C_m^k x^k (1-x)^{m-k}`
  (kms2007 §2, jaklic2013 (3.1)); it is ``0`` for ``k < 0`` or ``k > m`` (jaklic2013 (3.4)).

>>> from sympy import Symbol
>>> binom(4, 2), binom(-1, 0), binom(3, 5)
(6, 0, 0)
>>> x = Symbol("x")
>>> bern(1, 2, x).unfold()
2*x*(1 - x)
"""

from __future__ import annotations

import math

import sympy as sp


def _power(tex: str, exp: str | None) -> str:
    """``tex`` raised to the printed power ``exp`` (SymPy passes it for ``f(x)**2``)."""
    return tex if exp is None else rf"\left({tex}\right)^{{{exp}}}"


class Binomial(sp.Function):
    """Binomial coefficient with the zero convention (see the module docstring)."""

    nargs = 2
    is_integer = True

    @classmethod
    def eval(cls, m, k):
        m, k = sp.sympify(m), sp.sympify(k)
        if k.is_Integer and k < 0:
            return sp.S.Zero
        d = sp.expand(m - k)
        if d.is_Integer and d < 0:
            return sp.S.Zero
        if m.is_Integer and k.is_Integer:
            return sp.Integer(math.comb(int(m), int(k))) if 0 <= k <= m else sp.S.Zero
        return None

    def to_factorials(self) -> sp.Expr:
        m, k = self.args
        return sp.factorial(m) / (sp.factorial(k) * sp.factorial(m - k))


class binom(Binomial):  # noqa: N801 - named as printed
    r"""Binomial coefficient printed :math:`\binom{m}{k}`."""

    def _latex(self, printer, exp=None):
        m, k = (printer._print(a) for a in self.args)
        return _power(rf"\binom{{{m}}}{{{k}}}", exp)


class C(Binomial):  # noqa: N801 - the Russian notation C_m^k
    r"""Binomial coefficient printed :math:`C_m^k` (the notation of kms2007 and gms2006)."""

    def _latex(self, printer, exp=None):
        m, k = (printer._print(a) for a in self.args)
        return _power(rf"C_{{{m}}}^{{{k}}}", exp)


class bern(sp.Function):  # noqa: N801 - named as printed
    r"""Bernstein polynomial :math:`b_k^m(x)`; zero outside ``0 <= k <= m``."""

    nargs = 3

    @classmethod
    def eval(cls, k, m, x):
        k, m = sp.sympify(k), sp.sympify(m)
        if k.is_Integer and k < 0:
            return sp.S.Zero
        d = sp.expand(m - k)
        if d.is_Integer and d < 0:
            return sp.S.Zero
        return None

    def unfold(self) -> sp.Expr:
        k, m, x = self.args
        return C(m, k) * x**k * (1 - x) ** (m - k)

    def _latex(self, printer, exp=None):
        k, m, x = (printer._print(a) for a in self.args)
        return _power(rf"b_{{{k}}}^{{{m}}}\left({x}\right)", exp)


def unfold(expr: sp.Expr) -> sp.Expr:
    """Replace every ``bern`` by its definition (a sound rewrite: it is the definition)."""
    return expr.replace(lambda e: isinstance(e, bern), lambda e: e.unfold())


def from_sympy_binomial(expr: sp.Expr) -> sp.Expr:
    """Replace ``sympy.binomial`` by :class:`binom` so that one convention holds everywhere."""
    return expr.replace(lambda e: isinstance(e, sp.binomial), lambda e: binom(*e.args))
