"""``--certify``: the claim's two sides in python-flint's arb ball arithmetic (rigorous
enclosures) at seeded exact sample points.

The sides are the statement as encoded in the strategy (``lhs``/``rhs`` of a ``SumIdentity``,
``TermIdentity`` or ``PolyIdentity``, also inside ``Argued``), walked node by node into arb
operations -- no SymPy simplification is involved.  Control points get independent random
rational coordinates, exactly as the numeric check's nets.  For each point the enclosure of
``lhs - rhs`` is recorded:

* a ball that **excludes 0** is a *certified refutation* at that point (the engine uses it where
  the exact check is not available, and makes any proof that contradicts it a ``CONFLICT``);
* a ball around 0 of radius below ``10^-(digits-10)`` is *certified numeric consistency* -- an
  enclosure, never a proof.

Statements outside this class (derivatives, integrals, limits, sets) are reported as not
certified, with the reason.
"""

from __future__ import annotations

import math
import random
from fractions import Fraction
from typing import Any

import flint
import sympy as sp

from casteljau.strategies.numcheck import samples
from casteljau.symbolic.functions import Binomial, bern


class NotCertifiable(Exception):
    pass


class Undefined(ArithmeticError):
    """The expression has no value at this sample point (``(-1)!``): the point is skipped."""


def _sides(strategy: Any) -> tuple[sp.Expr, sp.Expr] | None:
    inner = getattr(strategy, "proof", None)
    if inner is not None and hasattr(strategy, "check"):  # Argued
        return _sides(inner) or _sides(strategy.check)
    lhs, rhs = getattr(strategy, "lhs", None), getattr(strategy, "rhs", None)
    if not isinstance(lhs, sp.Basic) or not isinstance(rhs, sp.Basic):
        return None
    subs = getattr(strategy, "subs", None)
    if subs:
        lhs = lhs.subs(subs, simultaneous=True)
    return lhs, rhs


def _arb(q: Fraction | int) -> flint.arb:
    q = Fraction(q)
    return flint.arb(q.numerator) / q.denominator


def _binom(m: int, k: int) -> int:
    return math.comb(m, k) if 0 <= k <= m else 0


class _Evaluator:
    def __init__(self, env: dict[str, Any], rng: random.Random) -> None:
        self.env = env
        self.rng = rng
        self.points: dict[tuple, flint.arb] = {}

    def integer(self, e: sp.Expr, bound: dict[str, int]) -> int:
        val = self.exact(e, bound)
        if val.denominator != 1:
            raise NotCertifiable(f"{e} is not an integer here")
        return int(val)

    def exact(self, e: sp.Expr, bound: dict[str, int]) -> Fraction:
        """An index expression (affine in integers), exactly."""
        if e.is_Integer or e.is_Rational:
            return Fraction(int(e.p), int(e.q))
        if e.is_Symbol:
            v = bound.get(e.name, self.env.get(e.name))
            if isinstance(v, (int, Fraction)):
                return Fraction(v)
            raise NotCertifiable(f"{e} has no exact value")
        if e.is_Add:
            return sum((self.exact(a, bound) for a in e.args), Fraction(0))
        if e.is_Mul:
            out = Fraction(1)
            for a in e.args:
                out *= self.exact(a, bound)
            return out
        raise NotCertifiable(f"index expression {e}")

    def __call__(self, e: sp.Expr, bound: dict[str, int] | None = None) -> flint.arb:
        bound = bound or {}
        if e.is_Integer or e.is_Rational:
            return _arb(Fraction(int(e.p), int(e.q)))
        if e.is_Symbol:
            v = bound.get(e.name, self.env.get(e.name))
            if isinstance(v, (int, Fraction)):
                return _arb(v)
            raise NotCertifiable(f"symbol {e} has no sample value")
        if isinstance(e, sp.Indexed):
            key = (str(e.base), *(self.integer(i, bound) for i in e.indices))
            if key not in self.points:
                self.points[key] = _arb(Fraction(self.rng.randint(-999, 999), self.rng.randint(1, 97)))
            return self.points[key]
        if e.is_Add:
            total = flint.arb(0)
            for a in e.args:
                total += self(a, bound)
            return total
        if e.is_Mul:
            total = flint.arb(1)
            for a in e.args:
                total *= self(a, bound)
            return total
        if e.is_Pow:
            base, ex = e.args
            try:
                q = self.exact(ex, bound)
            except NotCertifiable:
                q = None
            b = self(base, bound)
            if q is not None and q.denominator == 1:
                n = int(q)
                return b**n if n >= 0 else 1 / b ** (-n)
            if q == Fraction(1, 2):
                return b.sqrt()
            return b ** (self(ex, bound) if q is None else _arb(q))
        if isinstance(e, sp.Sum):
            return self._sum(e.function, list(e.limits), bound)
        if isinstance(e, bern):
            k, m, x = e.args
            kk, mm = self.integer(k, bound), self.integer(m, bound)
            if not 0 <= kk <= mm:
                return flint.arb(0)
            xv = self(x, bound)
            return _binom(mm, kk) * xv**kk * (1 - xv) ** (mm - kk)
        if isinstance(e, Binomial):
            m, k = e.args
            return flint.arb(_binom(self.integer(m, bound), self.integer(k, bound)))
        if isinstance(e, sp.factorial):
            k = self.integer(e.args[0], bound)
            if k < 0:
                raise Undefined(f"factorial of {k}")
            return flint.arb(math.factorial(k))
        # sqrt(x) is a Pow in SymPy (handled above); these are function classes.  arb gives a
        # non-finite ball outside the domain (log 0, log of a negative), which is never a
        # refutation: such a point is skipped
        for fn in (sp.sin, sp.cos, sp.exp, sp.log):
            if isinstance(e, fn):
                return getattr(self(e.args[0], bound), fn.__name__)()
        if e is sp.pi:
            return flint.arb.pi()
        if e is sp.E:
            return flint.arb(1).exp()
        raise NotCertifiable(f"{type(e).__name__} is outside the certified evaluator")

    def _sum(self, body: sp.Expr, limits: list, bound: dict[str, int]) -> flint.arb:
        if not limits:
            return self(body, bound)
        (v, lo, hi), rest = limits[-1], limits[:-1]  # sympy: the last limit is the outermost
        total = flint.arb(0)
        for val in range(self.integer(lo, bound), self.integer(hi, bound) + 1):
            total += self._sum(body, rest, {**bound, v.name: val})
        return total


def certify(claim: Any, digits: int, seed: int, count: int = 20) -> dict[str, Any]:
    """Ball enclosures of ``lhs - rhs`` at ``count`` seeded points (see the module docstring)."""
    sides = _sides(claim.strategy)
    if sides is None:
        return {"certified": False, "reason": "no lhs/rhs statement in the strategy"}
    lhs, rhs = sides
    if lhs.has(sp.Derivative, sp.Integral, sp.Limit):
        return {"certified": False, "reason": "derivatives, integrals and limits are not certified"}
    rng = random.Random(f"certify:{seed}:{claim.id}")
    old = flint.ctx.prec
    flint.ctx.prec = int((digits + 20) * 3.33)
    tol = Fraction(1, 10 ** (digits - 10))
    try:
        worst, refuted, used = 0.0, None, 0
        for env in samples(claim.symbols, rng, count):
            ev = _Evaluator(env, rng)
            try:
                d = ev(lhs) - ev(rhs)
            except NotCertifiable as exc:
                return {"certified": False, "reason": str(exc)}
            except (ZeroDivisionError, Undefined):
                continue
            if not d.is_finite():  # a side undefined here (1/0, log 0, sqrt(-1)): no enclosure
                continue
            used += 1
            if not d.contains(0):
                refuted = {"point": {k: str(v) for k, v in env.items() if not isinstance(v, tuple)},
                           "enclosure": d.str(20, radius=True), "radius": float(d.rad())}
                break
            worst = max(worst, float(d.rad()))
        if refuted is not None:
            return {"certified": True, "refutes": True, "points": used, **refuted}
        consistent = used > 0 and Fraction(worst) < tol
        return {"certified": True, "refutes": False, "points": used, "max_radius": worst,
                "consistent": consistent}
    finally:
        flint.ctx.prec = old
