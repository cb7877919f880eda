"""Exact evaluation of kernel terms at integer index values (python-flint, no SymPy).

At an environment ``env`` of integer values for the index symbols, a term evaluates to a
rational function over Q of the real symbols and of the control-point atoms ``b[i, j]`` (each
coordinate an independent symbol).  Every partial operation is checked where it happens:

* ``factorial(a)`` needs an integer ``a >= 0``; ``0**e`` with ``e < 0`` is undefined; a power
  needs an integer exponent;
* a division by ``N/D`` needs ``N != 0`` on the **whole** declared domain of the real symbols
  (:func:`nonzero_on`: exact root isolation by Sturm sequences for one variable, sign of the
  coefficients for positive variables) once the irreducible factors of the statement's nonzero
  hypotheses are divided out; a zero in the domain is :class:`Undefined` with the point;
* an empty sum is 0 and an empty product 1 (never Karr's convention);
* ``binom`` is 0 outside ``0 <= b <= a``; ``sbinom`` is SymPy's ``binomial`` for integers.

Nothing here cancels before it checks: ``(2t - 1)/(2t - 1)`` is undefined at ``t = 1/2``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from functools import lru_cache
from typing import Any

import flint

from .terms import Term, Undefined, Unsupported, free

#: declared domain of a real symbol: ("interval", lo, hi) | ("real",) | ("positive",)
RealDomain = tuple


@lru_cache(maxsize=256)
def _ctx(names: tuple[str, ...]) -> flint.fmpq_mpoly_ctx:
    return flint.fmpq_mpoly_ctx.get(names or ("_",), "lex")


def _q(x: Fraction) -> flint.fmpq:
    return flint.fmpq(x.numerator, x.denominator)


def _fr(x: flint.fmpq) -> Fraction:
    return Fraction(int(x.p), int(x.q))


# -- integer (index-level) values ----------------------------------------------------------
def ival(t: Term, env: dict[str, int]) -> Fraction:
    """The rational value of an index-level term (no real symbols, no points)."""
    tag = t[0]
    if tag == "num":
        return t[1]
    if tag == "sym":
        if t[1] not in env:
            raise Unsupported(f"'{t[1]}' is not an integer symbol with a value here")
        return Fraction(env[t[1]])
    if tag == "add":
        return sum((ival(a, env) for a in t[1]), Fraction(0))
    if tag == "mul":
        out = Fraction(1)
        for a in t[1]:
            out *= ival(a, env)
        return out
    if tag == "pow":
        b, e = ival(t[1], env), ival(t[2], env)
        if e.denominator != 1:
            raise Unsupported(f"a non-integer exponent {e}")
        if b == 0 and e < 0:
            raise Undefined(f"0 to the power {e}")
        return b ** int(e)
    if tag == "fact":
        return Fraction(math.factorial(_nat(ival(t[1], env), "factorial")))
    if tag in ("binom", "sbinom"):
        a, b = _int(ival(t[1], env), "binomial"), _int(ival(t[2], env), "binomial")
        return Fraction(binom_value(a, b, tag == "sbinom"))
    if tag == "delta":
        return Fraction(int(ival(t[1], env) == ival(t[2], env)))
    if tag in ("sum", "prod"):
        lo, hi = _int(ival(t[3], env), "a bound"), _int(ival(t[4], env), "a bound")
        out = Fraction(0) if tag == "sum" else Fraction(1)
        for k in range(lo, hi + 1):
            v = ival(t[1], {**env, t[2]: k})
            out = out + v if tag == "sum" else out * v
        return out
    raise Unsupported(f"{tag} is not an index-level term")


def holds(c: Term, env: dict[str, int]) -> bool:
    """A condition ``("ge0" | "gt0" | "eq0" | "ne0", f)`` at an index point."""
    v = ival(c[1], env)
    return {"ge0": v >= 0, "gt0": v > 0, "eq0": v == 0, "ne0": v != 0}[c[0]]


def _int(x: Fraction, what: str) -> int:
    if x.denominator != 1:
        raise Undefined(f"{what} of the non-integer {x}")
    return int(x)


def _nat(x: Fraction, what: str) -> int:
    k = _int(x, what)
    if k < 0:
        raise Undefined(f"{what}({k})")
    return k


def binom_value(a: int, b: int, sympy_convention: bool = False) -> int:
    if 0 <= b <= a:
        return math.comb(a, b)
    if sympy_convention and a < 0 <= b:  # binomial(-m, k) = (-1)^k binomial(m + k - 1, k)
        return (-1) ** b * math.comb(-a + b - 1, b)
    return 0


# -- real symbols: nonzero on the domain ---------------------------------------------------
def _sturm_count(p: flint.fmpq_poly, a: Fraction | None, b: Fraction | None) -> int:
    """Distinct real roots of ``p`` in ``(a, b]`` (``None``: -oo / +oo)."""
    seq = [p, p.derivative()]
    while seq[-1].degree() > 0:
        r = seq[-2] % seq[-1]
        if r == 0:
            break
        seq.append(-r)

    def changes(x: Fraction | None, sign_at_inf: int) -> int:
        signs = []
        for q in seq:
            if q == 0:
                continue
            if x is None:
                lc = q.coeffs()[-1]
                s = (1 if lc > 0 else -1) * (sign_at_inf ** q.degree())
            else:
                v = q(_q(x))
                s = 0 if v == 0 else (1 if v > 0 else -1)
            if s:
                signs.append(s)
        return sum(1 for u, v in zip(signs, signs[1:], strict=False) if u != v)

    return changes(a, -1) - changes(b, 1)


def _root_in(p: flint.fmpq_poly, dom: RealDomain) -> str | None:
    """A description of a root of ``p`` in the domain, or None when it has none there."""
    g = p.gcd(p.derivative()) if p.degree() > 0 else p
    sq = p / g if g.degree() > 0 else p  # square-free part: Sturm counts distinct roots
    lo = hi = None
    if dom[0] == "region":
        return "somewhere (the region is not modelled: not shown nonzero)"
    if dom[0] == "interval":
        lo, hi = dom[1], dom[2]
    elif dom[0] == "positive":
        lo = Fraction(0)
    for r, _ in p.roots():
        r = _fr(r)
        if (lo is None or r >= lo) and (hi is None or r <= hi) and not (dom[0] == "positive" and r == 0):
            return f"= {r}"
    if dom[0] == "interval" and sq(_q(lo)) == 0:
        return f"= {lo}"
    if _sturm_count(sq, lo, hi) > 0:
        a, b = lo if lo is not None else "-oo", hi if hi is not None else "oo"
        return f"at an irrational root of {p} in ({a}, {b})"
    return None


class Excluded(Exception):
    """The point is outside the statement's domain: a nonzero hypothesis is 0 there."""


def _hyp_free(poly: flint.fmpq_mpoly, hyps: tuple[flint.fmpq_mpoly, ...]) -> flint.fmpq_mpoly:
    """``poly`` without its irreducible factors that divide a hypothesis (nonzero by hypothesis)."""
    if not hyps or poly.is_constant():
        return poly
    known = {str(f / f.leading_coefficient()) for h in hyps for f, _ in h.factor()[1]}
    c, facs = poly.factor()
    out = poly.context().constant(c)
    for f, e in facs:
        if str(f / f.leading_coefficient()) not in known:
            out *= f ** e
    return out


def nonzero_on(poly: flint.fmpq_mpoly, names: tuple[str, ...], reals: dict[str, RealDomain],
               what: str, hyps: tuple[flint.fmpq_mpoly, ...] = ()) -> None:
    """Raise :class:`Undefined` if ``poly`` vanishes somewhere on the domain,
    :class:`Unsupported` if that cannot be decided; return if it is nonzero everywhere.
    ``hyps`` (polynomials of the same ring) are nonzero by hypothesis, and so is every
    irreducible factor of theirs."""
    if poly.is_zero():
        raise Undefined(f"division by {what} = 0")
    poly = _hyp_free(poly, hyps)
    degs = poly.degrees()
    used = [names[k] for k, d in enumerate(degs) if d > 0]
    if not used:
        return
    point = {v: reals[v][1] for v in used if v in reals and reals[v][0] == "interval"
             and reals[v][1] == reals[v][2]}
    if point:  # a variable with a one-point domain (a value at a point) is that number
        args = [poly.context().constant(_q(point[v])) if v in point else g
                for v, g in zip(names, poly.context().gens(), strict=True)]
        at = poly.compose(*args)
        if at.is_zero():
            raise Undefined(f"division by {what}, which is 0 at " + ", ".join(
                f"{v} = {c}" for v, c in point.items()))
        return nonzero_on(at, names, reals, what, tuple(
            g for g in (h.compose(*args) for h in hyps) if not g.is_zero()))
    pairs = sorted({tuple(sorted((v, reals[v][1]))) for v in used if v in reals
                    and reals[v][0] == "triangle"})
    if pairs:  # (x, y) in the triangle is (x, (1 - x) s) with (x, s) in the box: onto
        gens = dict(zip(names, poly.context().gens(), strict=True))
        for x, y in pairs:
            gens[y] = (1 - gens[x]) * gens[y]
        args = [gens[v] for v in names]
        box = {**reals, **{v: ("interval", Fraction(0), Fraction(1)) for pr in pairs for v in pr}}
        return nonzero_on(poly.compose(*args), names, box, what, tuple(h.compose(*args)
                                                                       for h in hyps))
    atoms = [v for v in used if v not in reals]
    if atoms:
        for k, v in enumerate(names):
            if v in atoms and degs[k] == 1:
                raise Undefined(f"division by {what}, which vanishes for some value of {v}")
        raise Unsupported(f"cannot show {what} nonzero for every point")
    if any(reals[v][0] == "region" for v in used):
        raise Unsupported(f"cannot show {what} nonzero on a region the kernel does not model")
    if len(used) == 1:
        v = used[0]
        k = names.index(v)
        coeffs: dict[int, flint.fmpq] = {}
        for mon, c in poly.to_dict().items():
            coeffs[int(mon[k])] = c
        p = flint.fmpq_poly([coeffs.get(e, 0) for e in range(max(coeffs) + 1)])
        root = _root_in(p, reals[v])
        if root is not None:
            raise Undefined(f"division by {what}, which is 0 at {v} {root}")
        return
    if all(reals[v][0] in ("positive", "interval") for v in used):
        if _bernstein_sign(poly, names, reals, used):
            return
        # domination: h >= 0 and +-poly - h >= 0 on the domain, so +-poly >= h > 0 where h != 0
        for h in hyps:
            hu = [names[k] for k, d in enumerate(h.degrees()) if d > 0]
            if set(hu) <= set(reals) and all(reals[v][0] in ("positive", "interval") for v in hu):
                every = sorted(set(hu) | set(used), key=names.index)
                for s in (poly, -poly):
                    if _bernstein_sign(h, names, reals, every, False) and _bernstein_sign(
                            s - h, names, reals, every, False):
                        return
    raise Unsupported(f"cannot show {what} nonzero on the domain of {', '.join(used)}")


def _bernstein_sign(poly: flint.fmpq_mpoly, names: tuple[str, ...], reals: dict[str, RealDomain],
                    used: list[str], strict: bool = True, elevate: int = 0) -> bool:
    """``poly`` has one strict sign on the box of its interval variables times the open orthant
    of its positive ones: every coefficient of its tensor Bernstein form (interval variables
    mapped to [0, 1]) is a nonzero polynomial in the positive variables whose coefficients all
    have that sign.  (A sum of nonnegative multiples of Bernstein polynomials, each multiple
    positive: positive.)"""
    box = [v for v in used if reals[v][0] == "interval"]
    if any(reals[v][1] == reals[v][2] for v in box):
        return False
    idx = {v: names.index(v) for v in used}
    # coefficient dict: (exponents of the box variables, exponents of the positive ones) -> q
    poly_d: dict[tuple, Fraction] = {}
    for mon, c in poly.to_dict().items():
        key = tuple(int(mon[idx[v]]) for v in box) + tuple(int(mon[idx[v]]) for v in used if v not in box)
        poly_d[key] = poly_d.get(key, Fraction(0)) + _fr(c)
    degs = []  # the Bernstein degree of each box variable (a zero coefficient keeps its place)
    for pos, v in enumerate(box):
        lo, w = reals[v][1], reals[v][2] - reals[v][1]
        deg = max(k[pos] for k in poly_d) + elevate  # degree elevation: the same polynomial
        degs.append(deg)
        # x = lo + w s, then the power basis in s to the Bernstein basis of degree deg
        shifted: dict[tuple, Fraction] = {}
        for k, c in poly_d.items():
            e = k[pos]
            for j in range(e + 1):
                kk = k[:pos] + (j,) + k[pos + 1:]
                shifted[kk] = shifted.get(kk, Fraction(0)) + c * math.comb(e, j) * lo ** (e - j) * w ** j
        bern: dict[tuple, Fraction] = {}
        for k, c in shifted.items():
            a = k[pos]
            for j in range(a, deg + 1):
                kk = k[:pos] + (j,) + k[pos + 1:]
                bern[kk] = bern.get(kk, Fraction(0)) + c * Fraction(math.comb(j, a), math.comb(deg, a))
        poly_d = {k: c for k, c in bern.items() if c}
    nb = len(box)
    groups: dict[tuple, list[Fraction]] = {}
    import itertools

    for k in itertools.product(*[range(d + 1) for d in degs]):
        groups[k] = []
    for k, c in poly_d.items():
        groups.setdefault(k[:nb], []).append(c)
    if not strict:  # >= 0: every coefficient of every Bernstein coefficient nonnegative
        return all(c >= 0 for cs in groups.values() for c in cs)
    signs = {c > 0 for cs in groups.values() for c in cs}
    return all(groups.values()) and len(signs) == 1


# -- values: rational functions --------------------------------------------------------------
@dataclass
class RF:
    num: flint.fmpq_mpoly
    den: flint.fmpq_mpoly

    def __eq__(self, other: object) -> bool:
        return isinstance(other, RF) and self.num * other.den == other.num * self.den


class Evaluator:
    """Evaluates terms of one statement; ``reals`` are the declared real symbols."""

    def __init__(self, reals: dict[str, RealDomain], hyps: tuple[Term, ...] = ()) -> None:
        # a family of positive weights is not a symbol: its entries are atoms, each > 0
        self.weights = {n for n, d in reals.items() if d == ("weights",)}
        self.reals = {n: d for n, d in reals.items() if n not in self.weights}
        self.hyps = hyps
        self.domains: dict[str, RealDomain] = dict(self.reals)
        self.hyp_polys: tuple[flint.fmpq_mpoly, ...] = ()
        self.defined: dict[str, RF] = {}
        self.lets: tuple[tuple[str, Term], ...] = ()
        self.ivars: set[str] = set()  # the variables of integrals

    def atoms(self, t: Term, env: dict[str, int], out: set[str]) -> set[str]:
        tag = t[0]
        if tag == "pt":
            out.add(self._atom(t, env))
        elif tag in ("sum", "prod"):
            lo, hi = _int(ival(t[3], env), "a bound"), _int(ival(t[4], env), "a bound")
            for k in range(lo, hi + 1):
                self.atoms(t[1], {**env, t[2]: k}, out)
        elif tag in ("add", "mul"):
            for a in t[1]:
                self.atoms(a, env, out)
        elif tag in ("pow", "diff", "dpow"):
            self.atoms(t[1], env, out)
        elif tag == "if":
            self.atoms(t[2], env, out)
            self.atoms(t[3], env, out)
        elif tag == "int":  # its variable is bound: a generator of the ring, not a symbol
            self.ivars.add(t[2])
            for a in (t[1], t[3], t[4]):
                self.atoms(a, env, out)
        elif tag == "at":
            self.atoms(t[1], env, out)
            self.atoms(t[3], env, out)
        elif tag == "bern":
            self.atoms(t[3], env, out)
        return out

    def _atom(self, t: Term, env: dict[str, int]) -> str:
        return f"{t[1]}[{','.join(str(_int(ival(i, env), 'a subscript')) for i in t[2])}]"

    def values(self, terms: list[Term], env: dict[str, int],
               lets: tuple[tuple[str, Term], ...] = ()) -> list[RF]:
        """Each term's value at ``env`` (all in one polynomial ring), after the definitions
        ``lets`` in order (a name is defined once, never a declared symbol, and is used only
        after its definition)."""
        atoms: set[str] = set()
        self.ivars = set()
        for t in (*terms, *self.hyps, *(d for _, d in lets)):
            self.atoms(t, env, atoms)
        self.defined: dict[str, RF] = {}
        self.lets = tuple(lets)  # their terms too: a substitution reaches inside them
        names = (tuple(sorted(self.reals)) + tuple(sorted(self.ivars - set(self.reals)))
                 + tuple(sorted(atoms))) or ("_",)
        self.names, self.ctx = names, _ctx(names)
        self.domains = {**self.reals, **{a: ("positive",) for a in atoms
                                         if a.split("[", 1)[0] in self.weights}}
        self.gens = dict(zip(names, self.ctx.gens(), strict=True))
        self.hyp_polys = ()
        hv = [self.val(h, env) for h in self.hyps]  # each defined on the whole domain
        if any(v.num.is_zero() for v in hv):
            raise Excluded("a nonzero hypothesis is 0 here")
        self.hyp_polys = tuple(v.num for v in hv)
        for name, d in lets:
            if name in self.reals or name in self.defined or name in env:
                raise Unsupported(f"'{name}' defined twice")
            self.defined[name] = self.val(d, env)
        return [self.val(t, env) for t in terms]

    def hyps_hold(self, point: dict[str, Fraction]) -> bool:
        """Every hypothesis is nonzero at a rational point (of the ring of the last values)."""
        args = [_q(point.get(x, Fraction(0))) for x in self.names]
        return all(h(*args) != 0 for h in self.hyp_polys)

    def const(self, q: Fraction) -> RF:
        return RF(self.ctx.constant(_q(q)), self.ctx.constant(1))

    def _div(self, a: RF, b: RF, what: str) -> RF:
        nonzero_on(b.num, self.names, self.domains, what, self.hyp_polys)
        return RF(a.num * b.den, a.den * b.num)

    def val(self, t: Term, env: dict[str, int]) -> RF:
        tag = t[0]
        if tag == "num":
            return self.const(t[1])
        if tag == "sym":
            if t[1] in env:
                return self.const(Fraction(env[t[1]]))
            if t[1] in self.defined:
                return self.defined[t[1]]
            if t[1] not in self.reals and t[1] not in self.ivars:
                raise Unsupported(f"undeclared symbol '{t[1]}'")
            return RF(self.gens[t[1]], self.const(Fraction(1)).den)
        if tag == "pt":
            return RF(self.gens[self._atom(t, env)], self.const(Fraction(1)).den)
        if tag == "add":
            out = self.const(Fraction(0))
            for a in t[1]:
                v = self.val(a, env)
                out = RF(out.num * v.den + v.num * out.den, out.den * v.den) if out.den != v.den \
                    else RF(out.num + v.num, out.den)
            return out
        if tag == "mul":
            out = self.const(Fraction(1))
            for a in t[1]:
                v = self.val(a, env)
                out = RF(out.num * v.num, out.den * v.den)
            return self._reduce(out)
        if tag == "pow":
            e = ival(t[2], env)
            if e.denominator != 1:
                raise Unsupported(f"a non-integer exponent {e}")
            b = self.val(t[1], env)
            if e >= 0:
                return RF(b.num ** int(e), b.den ** int(e))
            if b.num.is_zero():
                raise Undefined(f"0 to the power {e}")
            inv = self._div(self.const(Fraction(1)), b, f"the base of a negative power ({b.num})")
            return RF(inv.num ** int(-e), inv.den ** int(-e))
        if tag in ("fact", "binom", "sbinom", "delta"):
            return self.const(ival(t, env))
        if tag == "dpow":
            ex, k = _int(ival(t[2], env), "an exponent"), _nat(ival(t[3], env), "a derivative order")
            if 0 <= ex < k:
                return self.const(Fraction(0))
            c = Fraction(math.prod(ex - j for j in range(k)))
            b = self.val(("pow", t[1], ("num", Fraction(ex - k))), env)
            return RF(_q(c) * b.num, b.den)
        if tag == "bern":
            k, m = _int(ival(t[1], env), "B"), _int(ival(t[2], env), "B")
            if not 0 <= k <= m:
                return self.const(Fraction(0))
            x = self.val(t[3], env)
            one_minus = RF(x.den - x.num, x.den)
            c = Fraction(math.comb(m, k))
            return RF(_q(c) * x.num ** k * one_minus.num ** (m - k), x.den ** m)
        if tag in ("sum", "prod"):
            lo, hi = _int(ival(t[3], env), "a bound"), _int(ival(t[4], env), "a bound")
            out = self.const(Fraction(0 if tag == "sum" else 1))
            for k in range(lo, hi + 1):
                v = self.val(t[1], {**env, t[2]: k})
                out = RF(out.num * v.den + v.num * out.den, out.den * v.den) if tag == "sum" \
                    else RF(out.num * v.num, out.den * v.den)
                out = self._reduce(out)
            return out
        if tag == "diff":
            if t[2] in env:
                raise Unsupported(f"a derivative in '{t[2]}', the name of an index")
            v = self.val(t[1], env)
            var = t[2]
            if var not in self.reals:
                raise Unsupported(f"a derivative with respect to '{var}', not a real symbol")
            order = t[3] if isinstance(t[3], int) else _nat(ival(t[3], env), "a derivative order")
            for _ in range(order):
                v = RF(v.num.derivative(var) * v.den - v.num * v.den.derivative(var), v.den * v.den)
                v = self._reduce(v)
            return v
        if tag == "if":
            return self.val(t[2] if holds(t[1], env) else t[3], env)
        if tag == "undef":
            raise Undefined("no case of a case distinction applies")
        if tag == "int":  # a polynomial in var, integrated exactly, between two polynomials
            if t[2] in env:
                raise Unsupported(f"an integral over '{t[2]}', the name of an index")
            a, b = self.val(t[3], env), self.val(t[4], env)
            var = t[2]
            ends_q = [_fr(w.num.leading_coefficient()) / _fr(w.den.leading_coefficient())
                      if not w.num.is_zero() else Fraction(0) for w in (a, b)] if all(
                w.num.is_constant() and w.den.is_constant() for w in (a, b)) else None
            # the integrand on [a, b] (its divisors checked there), never on a declared domain
            f = self._as_bound(t[1], var, ("interval", min(ends_q), max(ends_q))
                               if ends_q else None, env)
            if var not in self.gens or self.names.index(var) in {
                    i for i, d in enumerate(f.den.degrees()) if d}:
                raise Unsupported(f"an integral over '{var}' of a function that is not a "
                                  "polynomial in it")
            if not (a.den.is_constant() and b.den.is_constant()) or var in free(t[3]) | free(t[4]):
                raise Unsupported("integration bounds that are not polynomials without the variable")
            g = f.num.integral(var)
            ends = [[w.num / w.den if x == var else self.gens[x] for x in self.names] for w in (a, b)]
            return self._reduce(RF(g.compose(*ends[1]) - g.compose(*ends[0]), f.den))
        if tag == "at":  # the rational function f, then var := value (a polynomial)
            if t[2] in env:
                raise Unsupported(f"a substitution for '{t[2]}', the name of an index")
            from .normal import subst  # (normal imports this module)

            # f as written is defined at the value itself, not on the variable's domain, and
            # before any common factor cancels (its definitions written out)
            if t[2] not in self.reals:
                raise Unsupported(f"a substitution for '{t[2]}', not a real symbol")
            body = _written_out(t[1], dict(self.lets))
            w = self.val(t[3], env)
            if not w.den.is_constant():
                raise Unsupported(f"a substitution for '{t[2]}' (a real symbol, by a polynomial)")
            if w.num.is_constant():  # every divisor of f is checked at the value itself
                c = Fraction(0) if w.num.is_zero() else _fr(w.num.leading_coefficient()) / _fr(
                    w.den.leading_coefficient())
                f = self._as_bound(body, t[2], ("interval", c, c), env)
            else:  # f at the value, as a term (derivatives in the variable left out: defined at
                # a point, a rational function is defined near it); then f itself, whose pole
                # elsewhere is no refutation
                there = self.val(subst(_undiff(body, t[2]), {t[2]: t[3]}), env)
                if _undiff(body, t[2]) == body:
                    return there
                f = self._as_bound(body, t[2], None, env)
            args = [w.num / w.den if x == t[2] else self.gens[x] for x in self.names]
            num_, den_ = f.num.compose(*args), f.den.compose(*args)
            if den_.is_zero():
                raise Undefined(f"a pole at {t[2]} = {w.num / w.den}")
            if not den_.is_constant():
                nonzero_on(den_, self.names, self.domains, "a denominator after substitution",
                           self.hyp_polys)
            return self._reduce(RF(num_, den_))
        raise Unsupported(f"cannot evaluate {tag}")

    def _as_bound(self, body: Term, var: str, dom: RealDomain | None, env: dict[str, int]) -> RF:
        """``body`` with ``var`` bound (by an integral or a value at a point): ``var`` ranges
        over ``dom`` and no hypothesis on the free ``var`` applies; with ``dom`` None (a range
        not known), a divisor that may vanish is Unsupported, never a refutation."""
        keep_d, keep_h = self.domains.get(var), self.hyp_polys
        k = self.names.index(var) if var in self.names else None
        self.hyp_polys = tuple(h for h in keep_h if k is None or not h.degrees()[k])
        if dom is not None:
            self.domains[var] = dom
        try:
            return self.val(body, env)
        except Undefined as exc:
            if dom is None:
                raise Unsupported(f"a divisor may vanish somewhere in '{var}': {exc}") from exc
            raise
        finally:
            self.hyp_polys = keep_h
            if keep_d is None:
                self.domains.pop(var, None)
            else:
                self.domains[var] = keep_d

    def _reduce(self, v: RF) -> RF:
        if v.den.is_constant():
            return v
        g = v.num.gcd(v.den)
        if g.total_degree() > 0:
            return RF(v.num / g, v.den / g)
        return v


def _written_out(t: Any, lets: dict[str, Term]) -> Any:
    """``t`` with every defined name replaced by its definition, written out (a definition's
    free variables are those of the place it is used, as in its value: no name of a definition
    is ever bound)."""
    if not lets or not isinstance(t, tuple) or not t:
        return t
    if t[0] == "sym" and t[1] in lets:
        return _written_out(lets[t[1]], lets)
    if t[0] in ("num", "sym"):
        return t
    return tuple(_written_out(a, lets) if isinstance(a, tuple) else a for a in t)


def _undiff(t: Term, var: str) -> Term:
    """``t`` with every derivative in ``var`` replaced by the function it differentiates."""
    if not isinstance(t, tuple) or not t or not isinstance(t[0], str):
        return t
    if t[0] == "diff" and t[2] == var:
        return _undiff(t[1], var)
    if t[0] in ("add", "mul"):
        return (t[0], tuple(_undiff(a, var) for a in t[1]))
    if t[0] in ("num", "sym", "pt") or t[0] in ("at", "int") and t[2] == var:
        return t  # a value in var (bound there) stays as it is
    return (t[0], *(_undiff(a, var) if isinstance(a, tuple) else a for a in t[1:]))


def sample_value(v: RF, names: tuple[str, ...], point: dict[str, Fraction]) -> Fraction | None:
    """The value of ``v`` at a rational point (None where its denominator vanishes)."""
    args = [_q(point.get(x, Fraction(0))) for x in names]
    d = v.den(*args)
    if d == 0:
        return None
    return _fr(v.num(*args) / d)
