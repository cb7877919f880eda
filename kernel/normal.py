"""Symbolic index identities on one cell: hypergeometric normal forms and sums of point blocks.

On a cell (an integer polytope of index values) every factor of a product term is rewritten only
where the cell certifies the rewrite (:mod:`.polytope`):

* ``factorial(a)`` needs ``a >= 0``; ``binom(a, b)`` is ``a!/(b!(a-b)!)`` when ``0 <= b <= a``
  and 0 when ``b <= -1`` or ``a - b <= -1``; ``B(k, m, x)`` likewise; ``delta(a, b)`` is 1 or 0;
* ``p**e`` with ``e`` affine in the indices needs ``e >= 0`` or ``p != 0`` on the real domain;
  ``0**e`` is 1 when ``e = 0`` and 0 when ``e >= 1``;
* a negative power of an index form needs the form certified ``>= 1`` or ``<= -1``.

Anything else raises :class:`NeedSplit` (a hyperplane on which the cell must be cut, the
certificate's business) or :class:`LeafFail`.  :func:`terms_vanish` then writes every term as a
common factor times a polynomial (factorials of one class differ by integer shifts, powers of one
base by integer exponents) and checks that the polynomials sum to 0 over Q.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from fractions import Fraction
from itertools import count

import flint

from . import polytope as P
from .evaluate import RealDomain, _ctx, _q, nonzero_on
from .terms import Term, Undefined, Unsupported, free


class LeafFail(ValueError):
    """The cell's check failed (not a refutation: a point must show that)."""


@dataclass
class NeedSplit(Exception):
    """Cut the cell on ``form >= 0`` / ``form <= -1``."""

    form: P.Lin
    reason: str


def affine(t: Term, ints: frozenset[str]) -> P.Lin:
    tag = t[0]
    if tag == "num":
        return P.lin(const=t[1])
    if tag == "sym" and t[1] in ints:
        return P.lin({t[1]: 1})
    if tag == "add":
        out = P.lin()
        for a in t[1]:
            out = P.add(out, affine(a, ints))
        return out
    if tag == "mul":
        out, var = Fraction(1), None
        for a in t[1]:
            f = affine(a, ints)
            if f[0]:
                if var is not None:
                    raise LeafFail("not affine")
                var = f
            else:
                out *= f[1]
        return P.scale(var, out) if var is not None else P.lin(const=out)
    raise LeafFail(f"not affine in the indices: {tag}")


def _key(f: P.Lin) -> tuple:
    return tuple(sorted(f[0].items()))


@dataclass
class Normal:
    coeff: Fraction = Fraction(1)
    parity: P.Lin = field(default_factory=P.lin)
    facts: list[tuple[P.Lin, int]] = field(default_factory=list)
    num: list[tuple[Term, int]] = field(default_factory=list)  # polynomial factors (ints, reals)
    den: list[tuple[P.Lin, int]] = field(default_factory=list)  # affine index forms, certified != 0
    powers: dict[tuple, tuple[Term, P.Lin]] = field(default_factory=dict)  # base key -> (base, exp)
    zero: bool = False


class Normalizer:
    """Normal forms on one cell; ``ints`` index symbols, ``reals`` the real symbols' domains."""

    def __init__(self, cell: P.Cell, reals: dict[str, RealDomain], hyps: tuple = ()) -> None:
        self.cell, self.reals, self.hyps = cell, reals, hyps  # hyps: nonzero, in the reals' ring
        self.ints = frozenset(cell.variables)
        names = tuple(sorted(self.ints)) + tuple(sorted(reals))
        self.names, self.ctx = names or ("_",), _ctx(names)

    # -- certified facts ------------------------------------------------------------------
    def ge0(self, f: P.Lin, why: str) -> None:
        if not self.cell.implies(f):
            if not f[0]:
                raise LeafFail(why)
            raise NeedSplit(f, why)

    def sign(self, f: P.Lin, why: str) -> int:
        """+1 if f >= 1 on the cell, -1 if f <= -1; else a split request."""
        if self.cell.implies(P.add(f, P.lin(const=-1))):
            return 1
        if self.cell.implies(P.add(P.scale(f, -1), P.lin(const=-1))):
            return -1
        if not f[0]:
            raise LeafFail(why)
        if not self.cell.implies(f):
            raise NeedSplit(f, why)
        raise NeedSplit(P.add(f, P.lin(const=-1)), why)

    def poly(self, t: Term) -> flint.fmpq_mpoly:
        """A polynomial term (indices and real symbols) as a flint polynomial."""
        tag = t[0]
        if tag == "num":
            return self.ctx.constant(_q(t[1]))
        if tag == "sym":
            if t[1] not in self.names:
                raise LeafFail(f"unknown symbol {t[1]}")
            return self.ctx.gens()[self.names.index(t[1])]
        if tag == "add":
            out = self.ctx.constant(0)
            for a in t[1]:
                out += self.poly(a)
            return out
        if tag == "mul":
            out = self.ctx.constant(1)
            for a in t[1]:
                out *= self.poly(a)
            return out
        if tag == "pow" and t[2][0] == "num" and t[2][1].denominator == 1 and t[2][1] >= 0:
            return self.poly(t[1]) ** int(t[2][1])
        raise LeafFail(f"not a polynomial: {tag}")

    def _term_of(self, g: flint.fmpq_mpoly) -> Term:
        """A polynomial of degree 1 as a term (its coefficients, exactly)."""
        out: list[Term] = []
        for expo, c in zip(g.monoms(), g.coeffs(), strict=True):
            q = ("num", Fraction(int(c.p), int(c.q)))
            k = next((k for k, x in enumerate(expo) if x), None)
            out.append(q if k is None else ("mul", (q, ("sym", self.names[k]))))
        return ("add", tuple(out))

    def _is_poly(self, t: Term) -> bool:
        try:
            self.poly(t)
            return True
        except LeafFail:
            return False

    def _real_base(self, t: Term) -> flint.fmpq_mpoly | None:
        """``t`` as a polynomial in the real symbols only (a power base), else None."""
        fs = free(t)
        if fs & self.ints or not fs or not fs <= set(self.reals) or not self._is_poly(t):
            return None
        return self.poly(t)

    def _real_fraction(self, t: Term) -> tuple[Term, Term] | None:
        """A rational function of the real symbols alone as (numerator, denominator) polynomial
        terms; its own divisions are checked by the evaluator (nonzero where the hypotheses
        hold), so it equals N/D wherever it is defined.  None if it is not one."""
        from .evaluate import Evaluator

        fs = free(t)
        if not fs or not fs <= set(self.reals) or _has_point(t):
            return None
        ev = Evaluator(self.reals)
        ev.values([], {})
        ev.hyp_polys = self.hyps
        try:
            v = ev.val(t, {})
        except (Undefined, Unsupported):
            return None
        if v.den.is_constant():
            return None
        return _poly_term(v.num, ev.names), _poly_term(v.den, ev.names)

    def _base_nonzero(self, p: flint.fmpq_mpoly) -> bool:
        reals = tuple(sorted(self.reals))
        rctx = _ctx(reals)
        # re-express in the real symbols' own ring
        d = {}
        offs = len(self.ints)
        for mon, c in p.to_dict().items():
            d[tuple(mon[offs:])] = c
        try:
            nonzero_on(rctx.from_dict(d), reals, self.reals, str(p), self.hyps)
            return True
        except (Undefined, Unsupported):
            return False

    # -- the walk ---------------------------------------------------------------------------
    def normal(self, t: Term) -> Normal:
        self.nt = Normal()
        self.walk(t, 1)
        return self.nt

    def walk(self, t: Term, m: int) -> None:
        # no early exit on a zero factor: every other factor must still be defined on the cell
        # (0 times an undefined value is undefined, never 0)
        nt = self.nt
        tag = t[0]
        if tag == "num":
            if t[1] == 0:
                self._vanishes(m, "division by 0")
            else:
                nt.coeff *= t[1] ** m
            return
        if tag == "mul":
            for a in t[1]:
                self.walk(a, m)
            return
        if tag == "pow":
            e = t[2]
            if e[0] == "num" and e[1].denominator == 1:
                # base^e is defined only where the base is (and, for e < 0, is nonzero): a
                # product of exponents that is >= 0 forgets that; e < 0 < m keeps it
                if e[1] == 0 or e[1] < 0 and m <= 0:
                    self._defined(t[1], -1 if e[1] < 0 else 1)
                self.walk(t[1], m * int(e[1]))
                return
            ef = affine(e, self.ints)
            if any(c.denominator != 1 for c in ef[0].values()) or ef[1].denominator != 1:
                # tested before an outer power multiplies it: (x^(1/2))^2 is not x
                raise LeafFail(f"an exponent {P.show(ef)} that is not integral")
            self._power(t[1], P.scale(ef, m))
            return
        if tag in ("sym", "add"):
            fs = free(t)
            if not fs and self._is_poly(t):  # a constant written as an expression
                c = self.poly(t)
                q = Fraction(0) if c.is_zero() else Fraction(int(c.leading_coefficient().p),
                                                             int(c.leading_coefficient().q))
                self.walk(("num", q), m)
                return
            if fs and fs <= self.ints and (tag == "sym" or self._is_poly(t)):
                try:
                    f = affine(t, self.ints)
                except LeafFail:
                    f = None
                if m >= 0:
                    nt.num.append((t, m))
                elif f is not None:
                    self.sign(f, f"the divisor {P.show(f)} must be nonzero")
                    nt.den.append((f, -m))
                else:  # a product of affine factors (exact factorisation over Q), each nonzero
                    c, facs = self.poly(t).factor()
                    if any(g.total_degree() != 1 for g, _ in facs):
                        raise LeafFail("a non-affine index polynomial in a denominator")
                    for g, e in facs:
                        self.walk(self._term_of(g), m * e)
                    self.walk(("num", Fraction(int(c.p), int(c.q))), m)
                return
            if self._real_base(t) is not None:
                self._power(t, P.lin(const=m))
                return
            if fs and self._is_poly(t) and m >= 0:
                nt.num.append((t, m))
                return
            if fs and fs <= set(self.reals) and self._real_fraction(t) is not None:
                self._power(t, P.lin(const=m))
                return
            raise LeafFail("a sum inside a product term (not distributed)")
        if tag == "fact":
            a = affine(t[1], self.ints)
            if not a[0]:
                if a[1] < 0 or a[1].denominator != 1:
                    raise LeafFail(f"factorial({a[1]}) is undefined")
                nt.coeff *= Fraction(math.factorial(int(a[1]))) ** m
                return
            _whole_form(a, "factorial")
            self.ge0(a, f"factorial({P.show(a)}) needs {P.show(a)} >= 0")
            nt.facts.append((a, m))
            return
        if tag in ("binom", "sbinom", "bern"):
            top, low = (t[2], t[1]) if tag == "bern" else (t[1], t[2])
            a, b = affine(top, self.ints), affine(low, self.ints)
            _whole_form(a, tag)
            _whole_form(b, tag)
            amb = P.add(a, P.scale(b, -1))
            below = P.add(P.scale(b, -1), P.lin(const=-1))  # b <= -1
            above = P.add(P.scale(amb, -1), P.lin(const=-1))  # a - b <= -1
            if self.cell.implies(b) and self.cell.implies(amb):
                for f, mm in ((a, m), (b, -m), (amb, -m)):
                    self.walk(("fact", _lin_term(f)), mm)
                if tag == "bern":
                    x = t[3]
                    self._power(x, P.scale(b, m))
                    self._power(("add", (("num", Fraction(1)), ("mul", (("num", Fraction(-1)), x)))),
                                P.scale(amb, m))
                return
            zero = self.cell.implies(below) or (self.cell.implies(above) and (
                tag != "sbinom" or self.cell.implies(a)))
            if zero:
                self._vanishes(m, "division by a binomial that is 0")
                return
            if not self.cell.implies(b) and not self.cell.implies(below):
                raise NeedSplit(b, f"{tag} lower index {P.show(b)} may be negative")
            if tag == "sbinom" and not self.cell.implies(a):
                raise NeedSplit(a, f"binomial upper index {P.show(a)} may be negative")
            raise NeedSplit(amb, f"{tag}: {P.show(amb)} may be negative")
        if tag == "dpow":  # the k-th derivative of x**e at x = base
            e, k = affine(t[2], self.ints), t[3]
            _whole_form(e, "a derivative of a power")
            if m != 1 or k[0] != "num" or k[1].denominator != 1 or k[1] < 0:
                raise LeafFail("a derivative power in a denominator, or of a symbolic order")
            kk = int(k[1])
            top = P.add(e, P.lin(const=-kk))
            if self.cell.implies(top) or self.cell.implies(P.add(P.scale(e, -1), P.lin(const=-1))):
                for j in range(kk):
                    nt.num.append((_lin_term(P.add(e, P.lin(const=-j))), 1))
                self._power(t[1], top)
                return
            if self.cell.implies(e) and self.cell.implies(P.add(P.scale(e, -1), P.lin(const=kk - 1))):
                nt.zero = True
                return
            if not self.cell.implies(top) and not self.cell.implies(P.add(P.scale(top, -1), P.lin(const=-1))):
                raise NeedSplit(top, "the order of a derivative against the exponent")
            raise NeedSplit(e, "a derivative of a power with an exponent of unknown sign")
        if tag == "if":  # the case the cell decides, else a cut on its condition
            self.walk(t[2] if self._holds(t[1]) else t[3], m)
            return
        if tag == "undef":
            raise LeafFail("no case of a case distinction applies")
        if tag == "ibern":  # int_0^1 x^a (1-x)^b B_k1^m1(x) ... dx (the Beta integral)
            a, b, *km = (affine(z, self.ints) for z in t[1:])
            for f in (a, b, *km):
                _whole_form(f, "the Beta integral")
            if m != 1:
                raise LeafFail("an integral in a denominator")
            pairs = [(k, P.add(mm, P.scale(k, -1)), mm) for k, mm in zip(km[0::2], km[1::2],
                                                                        strict=True)]
            # x^a (1-x)^b as written is defined on [0, 1] only for a, b >= 0 (0 to a negative
            # power is undefined, whatever the other factors)
            self.ge0(a, f"x^({P.show(a)}) on [0, 1] needs {P.show(a)} >= 0")
            self.ge0(b, f"(1-x)^({P.show(b)}) on [0, 1] needs {P.show(b)} >= 0")
            for k, mk, _ in pairs:  # B_k^m = 0 where k <= -1 or m - k <= -1: the integral is 0
                if self.cell.implies(P.add(P.scale(k, -1), P.lin(const=-1))) or self.cell.implies(
                        P.add(P.scale(mk, -1), P.lin(const=-1))):
                    nt.zero = True
                    return
            for k, mk, _ in pairs:
                if not (self.cell.implies(k) and self.cell.implies(mk)):
                    raise NeedSplit(k if not self.cell.implies(k) else mk, "the range of B_k^m")
            ka, mkb = a, b  # the exponents of x and 1 - x in the whole integrand
            for k, mk, _ in pairs:
                ka, mkb = P.add(ka, k), P.add(mkb, mk)
            self.ge0(ka, f"the integral of x^({P.show(ka)}) needs {P.show(ka)} >= 0")
            self.ge0(mkb, f"the integral of (1-x)^({P.show(mkb)}) needs {P.show(mkb)} >= 0")
            top = P.add(P.add(ka, mkb), P.lin(const=1))
            for k, mk, mm in pairs:  # the binomials binom(m, k) = m!/(k! (m-k)!)
                for f, e in ((mm, 1), (k, -1), (mk, -1)):
                    self.walk(("fact", _lin_term(f)), e)
            for f, e in ((ka, 1), (mkb, 1), (top, -1)):
                self.walk(("fact", _lin_term(f)), e)
            return
        if tag == "delta":
            d = affine(("add", (t[1], ("mul", (("num", Fraction(-1)), t[2])))), self.ints)
            if self.cell.implies_eq(d):
                return
            if self.cell.implies(P.add(d, P.lin(const=-1))) or self.cell.implies(
                    P.add(P.scale(d, -1), P.lin(const=-1))):
                self._vanishes(m, "division by a Kronecker delta that is 0")
                return
            self.sign(d, "Kronecker delta")  # raises a split request
        raise LeafFail(f"{tag} is not a factor of a hypergeometric term")

    def _defined(self, t: Term, m: int) -> None:
        """``t`` to the power ``m`` (1 or -1) is defined on the cell (or a split is asked for);
        its normal form is discarded."""
        keep = self.nt
        self.nt = Normal()
        try:
            self.walk(t, m)
        finally:
            self.nt = keep

    def _vanishes(self, m: int, why: str) -> None:
        """A factor whose value is 0, to the power ``m``: 0 for ``m >= 1``, 1 for ``m = 0``
        (``0^0 = 1``), undefined (a failure) for ``m < 0``."""
        if m < 0:
            raise LeafFail(why)
        if m > 0:
            self.nt.zero = True

    def _holds(self, c: Term) -> bool:
        """Whether a condition holds on the whole cell (False: fails on the whole cell); a
        condition the cell does not decide raises a split request on its form."""
        g = P.integral(affine(c[1], self.ints))  # integer-valued, the same sign
        if c[0] == "ge0":
            if self.cell.implies(g) or self.cell.implies(P.add(P.scale(g, -1), P.lin(const=-1))):
                return self.cell.implies(g)
            raise NeedSplit(g, "a case condition")
        if c[0] == "gt0":
            return self._holds(("ge0", _lin_term(P.add(g, P.lin(const=-1)))))
        if self.cell.implies_eq(g):
            return c[0] == "eq0"
        if self.sign(g, "a case condition"):  # a split request unless g >= 1 or g <= -1
            return c[0] == "ne0"
        raise LeafFail("a case condition")

    def _power(self, base: Term, e: P.Lin) -> None:
        nt = self.nt
        if any(c.denominator != 1 for c in e[0].values()) or e[1].denominator != 1:
            raise LeafFail(f"an exponent {P.show(e)} that is not integral")
        if base[0] != "num" and self._is_poly(base) and self.poly(base).is_constant():
            c = self.poly(base)  # a constant written as an expression, e.g. (1 - 0), t + (1 - t)
            base = ("num", Fraction(int(c.leading_coefficient().p), int(c.leading_coefficient().q))
                    if not c.is_zero() else Fraction(0))
        if base[0] == "num":
            q = base[1]
            if q == 0:
                if self.cell.implies_eq(e):
                    return
                if self.cell.implies(P.add(e, P.lin(const=-1))):
                    nt.zero = True
                    return
                if self.cell.implies(P.add(P.scale(e, -1), P.lin(const=-1))):
                    raise LeafFail("0 to a negative power")
                if not e[0]:
                    raise LeafFail("a power of 0")
                if not self.cell.implies(e):
                    raise NeedSplit(e, "a power of 0 whose exponent may be negative")
                raise NeedSplit(P.add(e, P.lin(const=-1)), "a power of 0: exponent 0 or >= 1")
            if q < 0:
                nt.parity = P.add(nt.parity, e)
                q = -q
            if q != 1:
                key = ("const", q)
                old = nt.powers.get(key, (base, P.lin()))[1]
                nt.powers[key] = (("num", q), P.add(old, e))
            return
        if base[0] == "mul":
            if not self.cell.implies(e):
                raise LeafFail("a product base with an exponent of unknown sign")
            for a in base[1]:
                self._power(a, e)
            return
        p = self._real_base(base)
        frac = self._real_fraction(base) if p is None else None
        if frac is not None:  # (N/D)^e = N^e D^(-e): the base is N/D wherever it is defined
            self._power(frac[0], e)
            self._power(frac[1], P.scale(e, -1))
            return
        if p is None:
            raise LeafFail("a power whose base is not a polynomial in the real symbols")
        nz = self._base_nonzero(p)
        if not nz:
            self.ge0(e, f"the exponent {P.show(e)} of a base that may vanish must be >= 0")
        # p = c * prod f_k^m_k over Q (flint's exact factorization), so p^e = c^e prod f_k^(m_k e)
        # for integer e (e >= 0, or p nonzero everywhere and so every f_k)
        c0, facs = p.factor()
        for f, mult in facs:
            lc = f.leading_coefficient()
            c0 *= lc ** int(mult)
            f0 = f / lc
            key = ("poly", str(f0))
            old = nt.powers.get(key, (None, P.lin()))[1]
            nt.powers[key] = (f0, P.add(old, P.scale(e, int(mult))))
        c = c0
        if c < 0:
            nt.parity = P.add(nt.parity, e)
            c = -c
        if c != 1:
            self._power(("num", Fraction(int(c.p), int(c.q))), e)


def _lin_term(f: P.Lin) -> Term:
    return ("add", (("num", f[1]), *(("mul", (("num", c), ("sym", v))) for v, c in sorted(f[0].items()))))


def _whole_form(f: P.Lin, what: str) -> None:
    """An index form with integer coefficients (integer-valued at every integer point): the
    rules for factorials, binomials and derivatives of powers hold only for integers."""
    if any(c.denominator != 1 for c in f[0].values()) or f[1].denominator != 1:
        raise LeafFail(f"{what} of {P.show(f)}, which is not integer-valued")


def _inside(t: Term, var: str, m: dict[str, Term]) -> dict[str, Term]:
    """The substitution under a binder of ``var`` (sum, product, integral, value at a point):
    ``var`` is not substituted there, and a value naming ``var`` would be captured (refused)."""
    inner = {k: v for k, v in m.items() if k != var and k in free(t)}
    if any(var in free(v) for v in inner.values()):
        raise Unsupported(f"a substitution that '{var}' would capture")
    return inner


def subst(t: Term, m: dict[str, Term]) -> Term:
    """Substitute terms for free symbols (bound variables are never substituted, and a value
    that a binder would capture is :class:`Unsupported`)."""
    tag = t[0]
    if tag == "sym":
        return m.get(t[1], t)
    if tag == "num":
        return t
    if tag == "pt":
        return ("pt", t[1], tuple(subst(i, m) for i in t[2]))
    if tag in ("add", "mul"):
        return (tag, tuple(subst(a, m) for a in t[1]))
    if tag in ("sum", "prod", "int"):
        return (tag, subst(t[1], _inside(t[1], t[2], m)), t[2], subst(t[3], m), subst(t[4], m))
    if tag == "at":  # f with the real symbol t[2] replaced by t[3]: t[2] is bound in f
        return (tag, subst(t[1], _inside(t[1], t[2], m)), t[2], subst(t[3], m))
    if tag == "diff":
        if t[2] in m:
            raise Unsupported(f"a substitution for the variable of a derivative, '{t[2]}'")
        return (tag, subst(t[1], m), t[2], t[3] if isinstance(t[3], int) else subst(t[3], m))
    return (tag, *(subst(a, m) for a in t[1:]))


def eliminate_equalities(terms: list[Term], cell: P.Cell) -> tuple[list[Term], P.Cell]:
    """Where the cell forces ``g = 0`` (``g >= 0`` and ``-g >= 0`` implied), solve ``g`` for a
    variable with a unit coefficient and substitute it into the terms and the cell."""
    changed = True
    while changed:
        changed = False
        for g in cell.ineqs:
            if not g[0] or not cell.implies(P.scale(g, -1)):
                continue
            v = next((v for v, c in sorted(g[0].items()) if abs(c) == 1), None)
            if v is None:
                continue
            c = g[0][v]
            sol = P.scale(({w: d for w, d in g[0].items() if w != v}, g[1]), -1 / c)
            terms = [subst(t, {v: _lin_term(sol)}) for t in terms]
            rows = tuple(P.subs(h, v, sol) for h in cell.ineqs)
            cell = P.Cell(tuple(w for w in cell.variables if w != v), tuple(h for h in rows if h[0]
                          or h[1] < 0))
            changed = True
            break
    return terms, cell


def terms_vanish(terms: list[Term], cell: P.Cell, reals: dict[str, RealDomain],
                 hyps: tuple = ()) -> str:
    """``sum(terms) == 0`` at every integer point of ``cell`` (raises LeafFail / NeedSplit);
    ``hyps``: polynomials in the real symbols that are nonzero by hypothesis."""
    if cell.empty():
        return "empty cell"
    terms, cell = eliminate_equalities(terms, cell)
    nz = Normalizer(cell, reals, hyps)
    nts = [nt for nt in (nz.normal(t) for t in terms) if not nt.zero]
    if not nts:
        return "every term is 0"
    # terms whose powers of a base differ by a non-constant exponent (t^0 beside t^(n+1)), or
    # whose factorials of one class have different net multiplicities, are not written over one
    # common factor: each such group must vanish alone (sufficient for the sum)
    groups: dict[tuple, list[Normal]] = {}
    keys = sorted(set().union(*(nt.powers.keys() for nt in nts)), key=repr)
    for nt in nts:
        exps = [nt.powers.get(key, (None, P.lin()))[1] for key in keys]
        net: dict[tuple, int] = {}
        for f, m in nt.facts:
            net[_key(f)] = net.get(_key(f), 0) + m
        sig = (tuple((tuple(sorted(e[0].items())), e[1] - math.floor(e[1])) for e in exps),
               tuple(sorted((c, m) for c, m in net.items() if m)))
        groups.setdefault(sig, []).append(nt)
    for group in groups.values():
        _vanish(nz, group)
    return f"{len(nts)} term(s) cancel" + (f" in {len(groups)} groups" if len(groups) > 1 else "")


def _vanish(nz: Normalizer, nts: list[Normal]) -> None:
    """The normal terms ``nts`` (powers of a base differing by integers) sum to 0 over Q."""
    ctx, gens = nz.ctx, dict(zip(nz.names, nz.ctx.gens(), strict=True))

    def linpoly(f: P.Lin) -> flint.fmpq_mpoly:
        out = ctx.constant(_q(f[1]))
        for v, c in f[0].items():
            out += _q(c) * gens[v]
        return out

    nums = [ctx.constant(_q(nt.coeff)) for nt in nts]
    dens = [ctx.constant(1) for _ in nts]
    for k, nt in enumerate(nts):
        for t, m in nt.num:
            nums[k] *= nz.poly(t) ** m
        for f, m in nt.den:
            dens[k] *= linpoly(f) ** m
    # factorials: one class per linear part, shifts relative to the smallest
    classes: dict[tuple, list[tuple[int, P.Lin, int]]] = {}
    for k, nt in enumerate(nts):
        for f, m in nt.facts:
            if any(c.denominator != 1 for c in f[0].values()) or f[1].denominator != 1:
                raise LeafFail("a factorial of a non-integral form")
            classes.setdefault(_key(f), []).append((k, f, m))
    for entries in classes.values():
        net = [sum(m for kk, _, m in entries if kk == k) for k in range(len(nts))]
        if len(set(net)) != 1:
            raise LeafFail("factorials of one class with different net multiplicities")
        k0 = min(int(f[1]) for _, f, _ in entries)
        for k, f, m in entries:
            for s in range(k0 + 1, int(f[1]) + 1):  # f! = (f0)! * prod (f0 + s)
                factor = linpoly((f[0], Fraction(s)))
                if m > 0:
                    nums[k] *= factor ** m
                else:
                    dens[k] *= factor ** (-m)  # >= 1 on the cell: f0 + s >= f0 + 1 >= 1
    # powers of one base: exponents differing by integers
    keys = set().union(*(nt.powers.keys() for nt in nts))
    for key in keys:
        exps = [nt.powers.get(key, (None, P.lin()))[1] for nt in nts]
        base = next(nt.powers[key][0] for nt in nts if key in nt.powers)
        diffs = []
        for e in exps:
            d = P.add(e, P.scale(exps[0], -1))
            if d[0] or d[1].denominator != 1:
                raise LeafFail(f"powers of {base} whose exponents do not differ by integers")
            diffs.append(int(d[1]))
        low = min(diffs)
        bp = ctx.constant(_q(base[1])) if key[0] == "const" else _lift(base, ctx, nz.names)
        for k, d in enumerate(diffs):
            nums[k] *= bp ** (d - low)
    # signs
    for k, nt in enumerate(nts):
        d = P.add(nt.parity, P.scale(nts[0].parity, -1))
        if any(c.denominator != 1 or int(c) % 2 for c in d[0].values()) or d[1].denominator != 1:
            raise LeafFail("signs (-1)^e that do not differ by a constant")
        if int(d[1]) % 2:
            nums[k] = -nums[k]
    total = ctx.constant(0)
    for k in range(len(nts)):
        prod = nums[k]
        for j in range(len(nts)):
            if j != k:
                prod *= dens[j]
        total += prod
    if not total.is_zero():
        raise LeafFail(f"the terms do not cancel: remainder {str(total)[:120]}")


def _has_point(t: object) -> bool:
    return isinstance(t, tuple) and (t[:1] == ("pt",) or any(_has_point(a) for a in t))


def _poly_term(p: flint.fmpq_mpoly, names: tuple[str, ...]) -> Term:
    """A polynomial as a kernel term (a sum of monomials)."""
    mons = []
    for mon, c in p.to_dict().items():
        fs: list[Term] = [("num", Fraction(int(c.p), int(c.q)))]
        fs += [("pow", ("sym", names[k]), ("num", Fraction(int(d)))) for k, d in enumerate(mon) if d]
        mons.append(("mul", tuple(fs)))
    return ("add", tuple(mons)) if mons else ("num", Fraction(0))


def _lift(p: flint.fmpq_mpoly, ctx: flint.fmpq_mpoly_ctx, names: tuple[str, ...]) -> flint.fmpq_mpoly:
    src = p.context().names() if hasattr(p, "context") else names
    if tuple(src) == tuple(names):
        return p
    d = {}
    for mon, c in p.to_dict().items():
        full = [0] * len(names)
        for v, e in zip(src, mon, strict=True):
            full[names.index(v)] = e
        d[tuple(full)] = c
    return ctx.from_dict(d)


_fresh = count()


def fresh(name: str) -> str:
    return f"{name}~{next(_fresh)}"
