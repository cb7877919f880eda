"""Gosper's algorithm for a polynomial times a term whose ratio splits into linear factors.

For ``t_k = N(k) h_k`` with ``N`` a polynomial and ``h_{k+1}/h_k`` a product of factors linear in
``k`` (binomials, factorials, powers: every summand the documents and a lecture's identities
give), the Gosper form ``t_{k+1}/t_k = (a(k)/b(k)) (c(k+1)/c(k))`` with ``gcd(a(k), b(k+h)) = 1``
for ``h >= 0`` is found by matching roots that differ by a non-negative integer, and Gosper's
equation ``a(k) x(k+1) - b(k-1) x(k) = c(k)`` is one linear system over the field of the
parameters (Petkovšek, Wilf, Zeilberger, *A = B*, ch. 5, Theorem 5.2.1 and the degree bound of
Section 5.3).  SymPy's ``gosper_term`` decides the same question through resultants and its
general solver, which takes minutes with three parameters (Vandermonde's convolution).

``gosper_ratio(base, ratio, k)`` returns ``R`` with ``z_{k+1} - z_k = t_k`` for ``z = R t``, the
shape of SymPy's ``gosper_term``; ``None`` when Gosper's algorithm shows there is none;
:data:`NOT_LINEAR` when a factor is not linear in ``k`` (the caller may ask SymPy).

Nothing here is trusted: the kernel checks what a ``G`` built from ``R`` claims.

>>> import sympy as sp
>>> k, n = sp.symbols("k n", integer=True)
>>> sp.factor(gosper_ratio(sp.binomial(n, k), 1 - 2 * k / n, k))  # z = k/n binomial(n, k)
-k/(2*k - n)
"""

from __future__ import annotations

from typing import Any

import sympy as sp

#: the answer when the term ratio has a factor of degree > 1 in ``k``
NOT_LINEAR: Any = object()


def _roots(poly: sp.Expr, k: sp.Symbol) -> tuple[sp.Expr, list[sp.Expr]] | None:
    """``poly = Z * prod (k + alpha)``: the leading factor ``Z`` and the ``alpha``s (with
    multiplicity), or ``None`` if a factor is not linear in ``k``."""
    coeff, factors = sp.factor_list(sp.expand(poly), k)
    lead, alphas = sp.sympify(coeff), []
    for f, mult in factors:
        p = sp.Poly(f, k)
        if p.degree() > 1:
            return None
        if p.degree() == 0:
            lead *= f**mult
            continue
        c1, c0 = p.all_coeffs()
        lead *= c1**mult
        alphas += [sp.cancel(c0 / c1)] * mult
    return lead, alphas


def _shift(alpha: sp.Expr, beta: sp.Expr) -> int | None:
    """``alpha - beta`` if it is a non-negative integer."""
    d = sp.expand(alpha - beta)
    return int(d) if d.is_Integer and d >= 0 else None


def gosper_ratio(base: sp.Expr, ratio: sp.Expr, k: sp.Symbol) -> Any:
    """Gosper's rational certificate of ``t_k = base * ratio`` (``ratio`` rational in ``k``)."""
    hb = sp.combsimp(base.subs(k, k + 1) / base)
    if not hb.is_rational_function(k) or not ratio.is_rational_function(k):
        return NOT_LINEAR
    num, den = sp.fraction(sp.cancel(sp.together(ratio)))
    # t = num * h with h = base / den: h's ratio is hb * den(k) / den(k+1)
    top, bottom = sp.fraction(sp.cancel(sp.together(hb * den / den.subs(k, k + 1))))
    ra, rb = _roots(top, k), _roots(bottom, k)
    if ra is None or rb is None:
        return NOT_LINEAR
    Z = sp.cancel(ra[0] / rb[0])
    alphas, betas = list(ra[1]), list(rb[1])
    c = sp.expand(num)
    changed = True
    while changed:  # a root of a and one of b a non-negative integer apart: move it into c
        changed = False
        for i, al in enumerate(alphas):
            for j, be in enumerate(betas):
                h = _shift(al, be)
                if h is not None:
                    c = c * sp.Mul(*[k + be + s for s in range(h)])
                    del alphas[i], betas[j]
                    changed = True
                    break
            if changed:
                break
    a = Z * sp.Mul(*[k + al for al in alphas])
    b1 = sp.Mul(*[k - 1 + be for be in betas])  # b(k - 1)
    c = sp.expand(c)
    dc = sp.Poly(c, k).degree()
    da, db = len(alphas), len(betas)
    if da != db or sp.cancel(Z - 1) != 0:
        d = dc - max(da, db)
    else:
        d = dc - da + 1
        gap = sp.expand(sum(be - 1 for be in betas) - sum(alphas))
        if gap.is_Integer and gap > d:
            d = int(gap)
    if d < 0:
        return None
    xs = sp.symbols(f"_x0:{d + 1}")
    x = sum(xi * k**i for i, xi in enumerate(xs))
    eq = sp.Poly(sp.expand(a * x.subs(k, k + 1) - b1 * x - c), k)
    sol = sp.linsolve(eq.all_coeffs(), xs)
    if not sol:
        return None
    vals = next(iter(sol))
    free = set().union(*(v.free_symbols for v in vals)) & set(xs)
    xk = sp.expand(x.subs(dict(zip(xs, vals, strict=True))).subs({s: 0 for s in free}))
    if xk == 0:
        return None
    return sp.cancel(b1 * xk / c)
