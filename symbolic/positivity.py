"""Nonnegativity certificates on a box and on a triangle, by Bernstein coefficients.

* On the box ``[0, 1]^k`` a polynomial ``p = sum_a c_a prod_r B_{a_r}^{d_r}(x_r)``; the
  tensor Bernstein basis is nonnegative, so ``c_a >= 0`` for all ``a`` proves ``p >= 0``.
* On the triangle ``x, y >= 0, x + y <= 1`` the homogenization ``H(x, y, z)`` of degree ``d``
  with ``z = 1 - x - y`` has nonnegative coefficients => ``p >= 0`` (barycentric Bernstein).

Each certificate is re-verified by expanding it back to ``p`` exactly.  Coefficients may
depend on parameters declared positive (weights): such a coefficient is accepted when it is a
polynomial in those parameters with nonnegative coefficients (positive where strictness is
asked).  If the first degree fails, the coefficients are degree-elevated a few times.

>>> import sympy as sp
>>> u, v = sp.symbols("u v")
>>> nonneg_box((1 - u) * (1 - v), (u, v)).ok
True
>>> nonneg_box(u - v, (u, v)).ok
False
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import sympy as sp


@dataclass
class PositivityCertificate:
    ok: bool
    method: str
    degree: tuple[int, ...] = ()
    coefficients: int = 0
    min_coefficient: sp.Expr | None = None

    def __str__(self) -> str:
        if not self.ok:
            return f"no certificate ({self.method})"
        return (f"{self.method}: {self.coefficients} Bernstein coefficients of degree "
                f"{self.degree}, all >= 0 (least {self.min_coefficient})")


def coeff_ok(c: sp.Expr, positive: tuple[sp.Symbol, ...], strict: bool) -> bool:
    c = sp.expand(c)
    if c.is_Rational:
        return c > 0 if strict else c >= 0
    if not positive or c.free_symbols - set(positive):
        return False
    poly = sp.Poly(c, *positive)
    coeffs = poly.coeffs()
    return all(sp.Rational(a) >= 0 for a in coeffs) and (not strict or any(
        sp.Rational(a) > 0 for a in coeffs))


def nonneg_box(p: sp.Expr, xs: tuple[sp.Symbol, ...], positive: tuple[sp.Symbol, ...] = (),
               strict: bool = False, max_elevation: int = 4) -> PositivityCertificate:
    """Certify ``p >= 0`` (``> 0`` if strict) on ``[0, 1]^len(xs)``."""
    p = sp.expand(p)
    poly = sp.Poly(p, *xs)
    base_deg = [poly.degree(x) if poly.degree(x) > 0 else 0 for x in xs]
    for extra in range(max_elevation + 1):
        deg = tuple(d + extra for d in base_deg)
        coeffs = {}
        for alpha in itertools.product(*[range(d + 1) for d in deg]):
            c = sp.S.Zero
            for (beta, a) in poly.terms():
                if all(b <= al for b, al in zip(beta, alpha, strict=True)):
                    w = sp.S.One
                    for b, al, d in zip(beta, alpha, deg, strict=True):
                        w *= sp.binomial(al, b) / sp.binomial(d, b)
                    c += w * a
            coeffs[alpha] = sp.expand(c)
        if all(coeff_ok(c, positive, strict) for c in coeffs.values()):
            back = sp.S.Zero
            for alpha, c in coeffs.items():
                term = c
                for x, al, d in zip(xs, alpha, deg, strict=True):
                    term *= sp.binomial(d, al) * x**al * (1 - x) ** (d - al)
                back += term
            if sp.expand(back - p) != 0:
                return PositivityCertificate(False, "box Bernstein (verification failed)")
            least = min((c for c in coeffs.values() if c.is_Rational), default=None)
            return PositivityCertificate(True, f"tensor Bernstein coefficients on [0,1]^{len(xs)}",
                                         deg, len(coeffs), least)
    return PositivityCertificate(False, "box Bernstein coefficients not all >= 0")


def nonneg_triangle(p: sp.Expr, x: sp.Symbol, y: sp.Symbol, positive: tuple[sp.Symbol, ...] = (),
                    strict: bool = False, max_elevation: int = 4) -> PositivityCertificate:
    """Certify ``p >= 0`` on the triangle ``x, y >= 0, x + y <= 1`` (barycentric Bernstein)."""
    z = sp.Dummy("z")
    p = sp.expand(p)
    d0 = max(sp.Poly(p, x, y).total_degree(), 0)
    for extra in range(max_elevation + 1):
        d = d0 + extra
        H = sp.S.Zero
        for (a, b), c in sp.Poly(p, x, y).terms():
            H += c * x**a * y**b * (x + y + z) ** (d - a - b)
        Hp = sp.Poly(sp.expand(H), x, y, z)
        full = len(Hp.terms()) == (d + 1) * (d + 2) // 2
        if all(coeff_ok(c, positive, strict) for c in Hp.coeffs()) and Hp.terms() and (
                full or not strict):
            back = sp.expand(Hp.as_expr().subs(z, 1 - x - y))
            if sp.expand(back - p) != 0:
                return PositivityCertificate(False, "triangle Bernstein (verification failed)")
            least = min((c for c in Hp.coeffs() if sp.sympify(c).is_Rational), default=None)
            return PositivityCertificate(True, "barycentric Bernstein coefficients on the triangle",
                                         (d,), len(Hp.terms()), least)
        if p == 0:
            return PositivityCertificate(True, "zero polynomial", (0,), 0, sp.S.Zero)
    return PositivityCertificate(False, "triangle Bernstein coefficients not all >= 0")
