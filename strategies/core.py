"""Proof strategies: each says how a kind of statement is proved, checked exactly, and sampled.

Every strategy has three methods, run by the engine independently of each other:

* ``prove(claim)`` -- the symbolic argument (for symbolic ``n`` where the claim is
  index-general), built from :mod:`casteljau.symbolic`;
* ``exact(claim, max_n, rng)`` -- exact arithmetic for each fixed degree ``n <= max_n`` (or at
  exact rational points for a claim without indices), returning a counterexample if one exists;
* ``numeric(claim, digits, seed)`` -- the independent mpmath encoding of the claim.
"""

from __future__ import annotations

import itertools
import random
from collections.abc import Callable
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

import flint
import mpmath
import sympy as sp

from casteljau import numeric as nm
from casteljau.model.outcome import FAILED, NA, PROVED, REFUTED, NumericOutcome, Outcome
from casteljau.strategies import numcheck
from casteljau.symbolic.exact import Affine, Exact, NotExact
from casteljau.symbolic.linear import LinearDomain
from casteljau.symbolic.positivity import nonneg_box, nonneg_triangle
from casteljau.symbolic.sums import differentiate, prove_sum_identity
from casteljau.symbolic.terms import prove_term_identity, prove_term_sum

N = sp.Symbol("n", integer=True)


def naturals(*params: sp.Symbol) -> LinearDomain:
    return LinearDomain(tuple(params), list(params))


def _fr(x: Any) -> sp.Rational:
    return sp.Rational(str(x)) if not isinstance(x, Fraction) else sp.Rational(x.numerator,
                                                                               x.denominator)


def _rand_point(cont: tuple[sp.Symbol, ...], rng: random.Random) -> dict[sp.Symbol, sp.Rational]:
    return {c: sp.Rational(rng.randint(1, 96), 97) for c in cont}


def _split_rational(expr: sp.Expr, den: sp.Expr | None) -> tuple[sp.Expr, tuple[int, ...]]:
    """``expr = num / den^k`` exactly; returns ``(num, (k,))`` (or ``(expr, ())`` without den)."""
    num, d = sp.fraction(sp.together(expr))
    if den is None:
        if d.free_symbols:
            raise NotExact(f"{expr} is not polynomial")
        return sp.expand(num / d), ()
    for k in range(0, 8):
        c = sp.cancel(d / den**k)
        if c.is_Rational:
            return sp.expand(num / c), (k,)
    raise NotExact(f"denominator of {expr} is not a power of {den}")


def _eval_affine(E: Exact, a: Affine, key: Any, point: dict[sp.Symbol, sp.Rational]) -> sp.Rational:
    poly = a.parts.get(key)
    if poly is None:
        return sp.S.Zero
    args = [flint.fmpq(int(point[c].p), int(point[c].q)) for c in E.cont] if E.cont else []
    val = poly(*args) if E.cont else poly.leading_coefficient() if not poly.is_zero() else 0
    out = sp.Rational(str(val))
    for d, e in zip(E.dens, a.dexp, strict=True):
        dv = sp.Rational(str(d(*args)))
        out /= dv**e
    return out


def _fmt_key(key: Any) -> str:
    if key is None:
        return "the point-free part"
    return f"{key[0]}[{', '.join(map(str, key[1:]))}]"


def expand_derivatives(e: sp.Expr) -> sp.Expr:
    """A printed ``Derivative`` of finite sums, carried out summand by summand (for the legacy
    sum algebra; the kernel reads the ``Derivative`` itself)."""
    e = sp.sympify(e)
    if not e.has(sp.Derivative):
        return e

    def one(d: sp.Derivative) -> sp.Expr:
        out = d.expr
        for var, count in d.variable_count:
            for _ in range(int(count)):
                out = differentiate(out, var)
        return out

    return e.replace(lambda z: isinstance(z, sp.Derivative), one)


# ---------------------------------------------------------------------------------------------
@dataclass
class SumIdentity:
    """``lhs == rhs`` for sums over independent indexed points, for all ``n`` in ``params``.

    ``subs`` substitutes a (possibly rational, with denominator ``den``) map into ``lhs``;
    ``relations`` are polynomial relations among ``cont`` under which the identity is claimed
    (ideal membership, Groebner basis); ``nonzero`` lists polynomials known nonzero.
    """

    lhs: sp.Expr
    rhs: sp.Expr
    cont: tuple[sp.Symbol, ...]
    params: tuple[sp.Symbol, ...] = (N,)
    param_domain: LinearDomain | None = None
    subs: dict[sp.Symbol, sp.Expr] = field(default_factory=dict)
    den: sp.Expr | None = None
    nonzero: tuple[sp.Expr, ...] = ()
    relations: tuple[sp.Expr, ...] = ()
    exact_points: Callable[[random.Random], dict[sp.Symbol, sp.Rational]] | None = None
    min_n: int = 0
    general: bool = True
    #: for a fixed-n check under ``relations``: the relations solved on their generic part
    #: (``{s: ..., t: ...}`` in the other variables, with one denominator ``param_den``) and the
    #: points of the relations where ``param_den`` vanishes (each verified before use)
    param: dict[sp.Symbol, sp.Expr] = field(default_factory=dict)
    param_den: sp.Expr | None = None
    degenerate: tuple[dict[sp.Symbol, sp.Expr], ...] = ()
    #: parameter points of the exact check: ``None``, every parameter equal to ``n`` for
    #: ``n = min_n .. max_n``; ``"domain"``, every integer point of the parameter domain with
    #: coordinates up to ``max_n + 1``; or a function ``max_n -> [{param: value}, ...]``
    grid: Callable[[int], list[dict[sp.Symbol, int]]] | str | None = None

    def _pd(self) -> LinearDomain:
        return self.param_domain or naturals(*self.params)

    def _ideal(self) -> sp.GroebnerBasis | None:
        if not self.relations:
            return None
        return sp.groebner([sp.expand(r) for r in self.relations], *self.cont, order="grevlex")

    def prove(self, claim: Any) -> Outcome:
        if not self.general:
            return Outcome(NA, "no general proof attempted")
        lhs, rhs = expand_derivatives(self.lhs), expand_derivatives(self.rhs)
        lhs = lhs.subs(self.subs, simultaneous=True) if self.subs else lhs
        nonzero = set()
        for p in self.nonzero:
            _, factors = sp.factor_list(sp.Poly(p, *self.cont))
            nonzero |= {f.as_expr() for f, _ in factors}
        proof = prove_sum_identity(lhs, rhs, self.params, self._pd(), self.cont,
                                   frozenset(nonzero), self._ideal())
        method = "sum algebra: re-index by subscripts, compare ranges, term identities"
        if self.relations:
            method += " modulo the relations (Groebner basis)"
        cert = (f"{len(proof.terms)} coefficient identities, "
                f"{proof.boundary_cases()} boundary case(s), "
                f"{len(proof.cases)} parameter case(s)")
        return Outcome(PROVED if proof.proved else FAILED, method, cert, proof.summary(),
                       checked=[f"all {', '.join(map(str, self.params))} >= 0"])

    def _check_param(self) -> None:
        """The parametrization satisfies the relations, and the relations with
        ``param_den = 0`` force one of the degenerate points (ideal membership)."""
        for r in self.relations:
            if sp.cancel(sp.sympify(r).subs(self.param, simultaneous=True)) != 0:
                raise NotExact(f"parametrization does not satisfy {r} = 0")
        den = self.param_den
        gb = sp.groebner([*self.relations, den], *self.cont, order="grevlex")
        for piece in self.degenerate:
            for var, val in piece.items():
                if sp.expand(gb.reduce(sp.expand(var - val))[1]) != 0:
                    raise NotExact(f"degenerate piece {piece} does not cover {den} = 0")
        if not self.degenerate and not gb.exprs == [1]:
            raise NotExact(f"{den} = 0 on the relations is not covered")

    def _exact_param(self, n: int) -> tuple[bool, dict | None]:
        env = {p: n for p in self.params}
        free = tuple(c for c in self.cont if c not in self.param)
        values = {sym: _split_rational(val, self.param_den) for sym, val in self.param.items()}
        E = Exact(free, values, (self.param_den,))
        if not E.equal(E.evaluate(self.lhs, env), E.evaluate(self.rhs, env)):
            return False, {"n": n, "note": "differs on the generic part of the relations"}
        for piece in self.degenerate:
            rest = tuple(c for c in self.cont if c not in piece)
            E2 = Exact(rest)
            lhs, rhs = self.lhs.subs(piece), self.rhs.subs(piece)
            if not E2.equal(E2.evaluate(lhs, env), E2.evaluate(rhs, env)):
                return False, {"n": n, **{str(k): str(v) for k, v in piece.items()},
                               "note": "differs on a degenerate point of the relations"}
        return True, None

    def _exact_at(self, n: int | dict[sp.Symbol, int], rng: random.Random
                  ) -> tuple[bool, dict | None]:
        env = dict(n) if isinstance(n, dict) else {p: n for p in self.params}
        where = {str(k): v for k, v in env.items()} if isinstance(n, dict) else {"n": n}
        if self.relations and self.param:
            if isinstance(n, dict):
                raise NotExact("a parameter grid is not supported under relations")
            return self._exact_param(n)
        values = {}
        dens: tuple[sp.Expr, ...] = ()
        if self.subs:
            dens = (self.den,) if self.den is not None else ()
            for sym, val in self.subs.items():
                values[sym] = _split_rational(val, self.den)
        E = Exact(self.cont, values, dens)
        a = E.evaluate(expand_derivatives(self.lhs), env)
        b = E.evaluate(expand_derivatives(self.rhs), env)
        diff = E.difference(a, b)
        if not diff:
            return True, None
        if self.relations:
            G = self._ideal()
            gens = tuple(sp.Symbol(s) for s in E.ctx.names())
            bad = {}
            for key, poly in diff.items():
                expr = sp.Add(*[sp.Rational(str(c)) * sp.Mul(*[g**m for g, m in zip(gens, mon,
                                                                                 strict=True)])
                                for mon, c in poly.to_dict().items()])
                expr = expr.subs(dict(zip(gens, self.cont, strict=True)))
                _, rem = G.reduce(sp.expand(expr))
                if sp.expand(rem) != 0:
                    bad[key] = poly
            if not bad:
                return True, None
            diff = bad
        key = sorted(diff, key=str)[0]
        for _ in range(50):
            pt = self.exact_points(rng) if self.exact_points else _rand_point(self.cont, rng)
            lv, rv = _eval_affine(E, a, key, pt), _eval_affine(E, b, key, pt)
            if lv != rv:
                return False, {**where, **{str(k): str(v) for k, v in pt.items()},
                               "points": f"{_fmt_key(key)} = 1, every other point 0",
                               "lhs": str(lv), "rhs": str(rv)}
        return False, {**where, "points": _fmt_key(key),
                       "note": "difference nonzero as a polynomial"}

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        checked = []
        if self.relations and self.param:
            self._check_param()
        if self.grid is not None:
            envs = index_points(self._pd(), max_n) if self.grid == "domain" else self.grid(max_n)
            for env in envs:
                ok, cex = self._exact_at(env, rng)
                if not ok:
                    return Outcome(REFUTED, "exact expansion (python-flint fmpq_mpoly)",
                                   f"differs at {env}", counterexample=cex, checked=[str(env)])
            return Outcome(PROVED, "exact expansion over Q (python-flint fmpq_mpoly)",
                           f"equal at all {len(envs)} parameter points (max_n = {max_n})",
                           checked=[f"{len(envs)} parameter points"])
        pd = self.param_domain
        for n in range(self.min_n, max_n + 1):
            env = {p: n for p in self.params}
            if pd is not None and not (all(sp.sympify(g).subs(env) >= 0 for g in pd.ineqs) and all(
                    sp.sympify(h).subs(env) == 0 for h in pd.eqs)):
                continue  # outside the domain the identity is claimed on
            ok, cex = self._exact_at(n, rng)
            if not ok:
                return Outcome(REFUTED, "exact expansion (python-flint fmpq_mpoly)",
                               f"differs at n = {n}", counterexample=cex, checked=checked + [n])
            checked.append(n)
        if not checked:  # never vacuous: no parameter point was tested
            return Outcome(NA, "exact expansion", "no point with every parameter equal to n lies "
                           "in the parameter domain (a grid is needed)")
        return Outcome(PROVED, "exact expansion over Q (python-flint fmpq_mpoly)",
                       f"equal for n in {checked[0]}..{checked[-1]}", checked=checked)

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        return numcheck.check(claim, digits, seed)


# ---------------------------------------------------------------------------------------------
def index_points(domain: LinearDomain, max_n: int) -> list[dict[sp.Symbol, int]]:
    """Every integer point of ``domain`` with coordinates in ``-1 .. max_n + 1``."""
    vs = domain.variables
    out: list[dict[sp.Symbol, int]] = []
    for vals in itertools.product(range(-1, max_n + 2), repeat=len(vs)):
        env = dict(zip(vs, vals, strict=True))
        if all(sp.sympify(g).subs(env) >= 0 for g in domain.ineqs) and all(
                sp.sympify(h).subs(env) == 0 for h in domain.eqs):
            out.append(env)
    return out


def summands(expr: sp.Expr) -> list[sp.Expr]:
    """The terms of a sum of products, products distributed but powers left as they are."""
    e = sp.expand(sp.sympify(expr), deep=False, power_base=False, power_exp=False, mul=True,
                  multinomial=False, log=False)
    return [a for a in sp.Add.make_args(e) if a != 0]


@dataclass
class TermIdentity:
    """``lhs == rhs`` between hypergeometric terms, or sums of them, on an integer index domain."""

    lhs: sp.Expr
    rhs: sp.Expr
    domain: LinearDomain
    cont: tuple[sp.Symbol, ...] = ()
    nonzero: tuple[sp.Expr, ...] = ()
    enumerate_indices: Callable[[int], list[dict[sp.Symbol, int]]] | None = None

    def prove(self, claim: Any) -> Outcome:
        left, right = summands(self.lhs), summands(self.rhs)
        if len(left) > 1 or len(right) > 1:  # a sum of terms (Pascal's rule): common factor
            terms = [*left, *(-x for x in right)]
            proof = prove_term_sum(terms, self.domain, self.cont, frozenset(self.nonzero))
            return Outcome(PROVED if proof.proved else FAILED,
                           "sum of hypergeometric terms: normal forms, common factor, the rest "
                           "exactly 0, with boundary cases",
                           f"{len(terms)} terms; {proof.count_cases()} case(s)", proof.summary(),
                           checked=[str(self.domain)])
        proof = prove_term_identity(self.lhs, self.rhs, self.domain, self.cont,
                                    frozenset(self.nonzero))
        return Outcome(PROVED if proof.proved else FAILED,
                       "hypergeometric term quotient with boundary cases",
                       f"{proof.count_cases()} case(s); quotient exactly 1 in each",
                       proof.summary(), checked=[str(self.domain)])

    def _points(self, max_n: int) -> list[dict[sp.Symbol, int]]:
        if self.enumerate_indices:
            return self.enumerate_indices(max_n)
        return index_points(self.domain, max_n)

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        E = Exact(self.cont)
        pts = self._points(max_n)
        for env in pts:
            a, b = E.evaluate(self.lhs, env), E.evaluate(self.rhs, env)
            if not E.equal(a, b):
                pt = _rand_point(self.cont, rng)
                return Outcome(REFUTED, "exact evaluation", f"differs at {env}",
                               counterexample={**{str(k): v for k, v in env.items()},
                                               **{str(k): str(v) for k, v in pt.items()},
                                               "lhs": str(_eval_affine(E, a, None, pt)),
                                               "rhs": str(_eval_affine(E, b, None, pt))},
                               checked=[str(env)])
        return Outcome(PROVED, "exact evaluation over Q",
                       f"equal at all {len(pts)} index points with n <= {max_n}",
                       checked=[f"n <= {max_n}"])

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        return numcheck.check(claim, digits, seed)


# ---------------------------------------------------------------------------------------------
@dataclass
class PolyIdentity:
    """``lhs == rhs`` as rational functions of continuous variables (no indices), possibly after
    a substitution ``subs`` or under polynomial ``relations``, where every ``nonzero`` is."""

    lhs: sp.Expr
    rhs: sp.Expr
    cont: tuple[sp.Symbol, ...]
    subs: dict[sp.Symbol, sp.Expr] = field(default_factory=dict)
    relations: tuple[sp.Expr, ...] = ()
    exact_points: Callable[[random.Random], dict[sp.Symbol, sp.Rational]] | None = None
    #: hypotheses the source states (``x < 1`` in a triangle as ``1 - x``): nonzero expressions
    nonzero: tuple[sp.Expr, ...] = ()

    @staticmethod
    def _derive(e: sp.Expr) -> sp.Expr:
        """Carry out printed derivatives (differentiation of rational functions is exact)."""
        return sp.sympify(e).replace(lambda z: isinstance(z, sp.Derivative), lambda z: z.doit())

    def _diff(self) -> sp.Expr:
        d = self._derive(self.lhs) - self._derive(self.rhs)
        return d.subs(self.subs, simultaneous=True) if self.subs else d

    def prove(self, claim: Any) -> Outcome:
        num, _ = sp.fraction(sp.together(self._diff()))
        num = sp.expand(num)
        if self.relations:
            G = sp.groebner([sp.expand(r) for r in self.relations], *self.cont, order="grevlex")
            _, rem = G.reduce(num)
            ok = sp.expand(rem) == 0
            return Outcome(PROVED if ok else FAILED,
                           "ideal membership: numerator of lhs - rhs reduces to 0 modulo a "
                           "Groebner basis of the relations",
                           f"basis {list(G.exprs)}", f"remainder {rem}")
        ok = num == 0
        return Outcome(PROVED if ok else FAILED,
                       "exact rational-function identity (numerator of lhs - rhs expands to 0)",
                       "numerator = 0" if ok else f"numerator = {sp.factor(num)}")

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        from casteljau.strategies.rational import exact_point

        if self.relations and self.exact_points is None:
            return Outcome(NA, "no exact sampler of points satisfying the relations")
        l0, r0 = self._derive(self.lhs), self._derive(self.rhs)
        if self.subs:
            l0, r0 = l0.subs(self.subs, simultaneous=True), r0.subs(self.subs, simultaneous=True)
        free = l0.free_symbols | r0.free_symbols
        doms = claim.symbols if claim is not None else {}
        for k in range(24):
            pt = self.exact_points(rng) if self.exact_points else {}
            pt.update(exact_point(doms, free - set(pt), rng))
            l_, r_ = l0, r0
            lv, rv = sp.together(l_.subs(pt)), sp.together(r_.subs(pt))
            if not (lv.is_Rational and rv.is_Rational):
                if sp.expand(sp.radsimp(lv - rv)) == 0:
                    continue  # exactly equal in an algebraic extension
                return Outcome(FAILED, "exact evaluation at rational points",
                               f"values {lv}, {rv} are not rational; not compared")
            if lv != rv:
                return Outcome(REFUTED, "exact evaluation at rational points",
                               counterexample={**{str(a): str(b) for a, b in pt.items()},
                                               "lhs": str(lv), "rhs": str(rv)}, checked=[k])
        return Outcome(PROVED, "exact evaluation at 24 rational points", "equal at every point",
                       checked=["24 points"], sampled=True)

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        return numcheck.check(claim, digits, seed)


# ---------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Box:
    """The box ``[0, 1]^k`` in the given variables."""

    variables: tuple[sp.Symbol, ...]

    def constraints(self) -> list[sp.Expr]:
        return [g for v in self.variables for g in (v, 1 - v)]

    def certify(self, p: sp.Expr, positive: tuple = ()) -> Any:
        return nonneg_box(p, self.variables, positive)

    def __str__(self) -> str:
        return f"[0,1]^{len(self.variables)} in ({', '.join(map(str, self.variables))})"


@dataclass(frozen=True)
class Simplex:
    """The triangle ``x, y >= 0, x + y <= 1``."""

    x: sp.Symbol
    y: sp.Symbol

    @property
    def variables(self) -> tuple[sp.Symbol, ...]:
        return (self.x, self.y)

    def constraints(self) -> list[sp.Expr]:
        return [self.x, self.y, 1 - self.x - self.y]

    def certify(self, p: sp.Expr, positive: tuple = ()) -> Any:
        return nonneg_triangle(p, self.x, self.y, positive)

    def __str__(self) -> str:
        return f"the triangle {self.x}, {self.y} >= 0, {self.x} + {self.y} <= 1"


@dataclass
class Nonnegative:
    """Every expression in ``exprs`` is ``>= 0`` on ``region`` (after ``subs``)."""

    exprs: tuple[sp.Expr, ...]
    region: Box | Simplex
    subs: dict[sp.Symbol, sp.Expr] = field(default_factory=dict)

    def items(self) -> list[sp.Expr]:
        return [sp.expand(e.subs(self.subs, simultaneous=True)) for e in self.exprs]

    def prove(self, claim: Any) -> Outcome:
        certs = [self.region.certify(e) for e in self.items()]
        ok = all(c.ok for c in certs)
        return Outcome(PROVED if ok else FAILED, f"Bernstein-coefficient certificate on {self.region}",
                       "; ".join(str(c) for c in certs))

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        pts = []
        for _ in range(40):
            if isinstance(self.region, Simplex):
                x, y = nm.random_point_triangle(rng)
                pts.append({self.region.x: _fr(x), self.region.y: _fr(y)})
            else:
                pts.append({v: _fr(nm.random_rational(rng)) for v in self.region.variables})
        for pt in pts:
            for e in self.items():
                val = e.subs(pt)
                if val < 0:
                    return Outcome(REFUTED, "exact evaluation", counterexample={
                        **{str(a): str(b) for a, b in pt.items()}, "value": str(val)})
        return Outcome(PROVED, "exact evaluation at 40 rational points", "all >= 0", sampled=True)

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        return numcheck.check(claim, digits, seed)


# ---------------------------------------------------------------------------------------------
@dataclass
class Piece:
    """One piece of a piecewise map ``A -> B``.

    ``nonzero``: the piece where this polynomial (>= 0 on the region) does not vanish;
    ``zero``: the piece where the substitution ``zero`` holds (e.g. ``{u: 0}``), with values
    ``forced`` by the region's linear constraints; ``free`` symbols range over ``[0, 1]``
    (the text's "any v").
    """

    value: tuple[sp.Expr, ...]
    nonzero: sp.Expr | None = None
    zero: dict[sp.Symbol, sp.Expr] = field(default_factory=dict)
    forced: dict[sp.Symbol, sp.Expr] = field(default_factory=dict)
    free: tuple[sp.Symbol, ...] = ()
    text: str = ""

    def describe(self) -> str:
        if self.zero:
            cond = ", ".join(f"{k} = {v}" for k, v in {**self.zero, **self.forced}.items())
            extra = f", any {', '.join(map(str, self.free))} in [0,1]" if self.free else ""
            return f"on {cond}{extra}: {self.value}"
        if self.nonzero is not None:
            return f"where {self.nonzero} != 0: {self.value}"
        return f"everywhere: {self.value}"


@dataclass
class Inclusion:
    """``{F(a) : a in A} subset {G(b) : b in B}`` by a piecewise map ``m : A -> B`` with
    ``m(A) subset B`` and ``G(m(a)) = F(a)`` on every piece (for all ``n``)."""

    F: sp.Expr
    A: Box | Simplex
    G: sp.Expr
    B: Box | Simplex
    pieces: tuple[Piece, ...]
    text: str = ""

    def _den(self, piece: Piece) -> sp.Expr | None:
        dens = set()
        for val in piece.value:
            _, d = sp.fraction(sp.together(val))
            if d.free_symbols:
                dens.add(sp.expand(d))
        if len(dens) > 1:
            raise NotExact("more than one denominator in a piece")
        return dens.pop() if dens else None

    def identity_on(self, piece: Piece) -> SumIdentity:
        Bv = self.B.variables
        if piece.zero:
            fix = {**piece.zero, **piece.forced}
            cont = tuple(v for v in self.A.variables if v not in fix) + tuple(piece.free)
            value = tuple(sp.sympify(c).subs(fix) for c in piece.value)
            return SumIdentity(self.G, self.F.subs(fix), cont,
                               subs=dict(zip(Bv, value, strict=True)))
        den = self._den(piece)
        return SumIdentity(self.G, self.F, self.A.variables,
                           subs=dict(zip(Bv, piece.value, strict=True)), den=den,
                           nonzero=(den,) if den is not None else ())

    def _maps_into(self, piece: Piece) -> tuple[bool, list[str]]:
        notes: list[str] = []
        if piece.zero:
            fix = {**piece.zero, **piece.forced}
            if piece.forced:
                lin = LinearDomain(self.A.variables, self.A.constraints())
                for var, val in piece.zero.items():
                    lin = lin.with_eq(var - val)
                for var, val in piece.forced.items():
                    if not lin.implies_eq(var - val):
                        return False, [f"{var} = {val} is not forced on the piece"]
                    notes.append(f"{var} = {val} is forced by the constraints (Farkas)")
            rest = tuple(v for v in self.A.variables if v not in fix) + tuple(piece.free)
            region = Box(rest)
            for g in self.B.constraints():
                val = sp.expand(g.subs(dict(zip(self.B.variables, piece.value, strict=True)),
                                       simultaneous=True).subs(fix))
                if rest:
                    cert = region.certify(val)
                    ok = cert.ok
                else:
                    ok, cert = val.is_Rational and val >= 0, f"value {val}"
                if not ok:
                    return False, notes + [f"{g} >= 0 fails: {cert}"]
                notes.append(f"{g} >= 0: {cert}")
            return True, notes
        den = self._den(piece)
        if den is not None:
            g = piece.nonzero
            if g is None:
                return False, ["a rational piece needs a nonvanishing condition"]
            c1 = self.A.certify(g)
            c2 = self.A.certify(sp.expand(den - g))
            if not (c1.ok and c2.ok):
                return False, [f"cannot show {den} > 0 where {g} != 0"]
            notes.append(f"{den} >= {g} > 0 on the piece ({c2})")
        for g in self.B.constraints():
            val = sp.together(g.subs(dict(zip(self.B.variables, piece.value, strict=True)),
                                     simultaneous=True))
            num, d = sp.fraction(val)
            if d.free_symbols and den is not None:
                k = sp.degree(sp.Poly(d, *self.A.variables)) // max(
                    sp.degree(sp.Poly(den, *self.A.variables)), 1)
                ratio = sp.cancel(d / den**k)
                if not (ratio.is_Rational and ratio > 0):
                    return False, [f"denominator {d} of a constraint has unknown sign"]
            elif not d.is_Rational or d < 0:
                num = -num if d.is_Rational and d < 0 else num
            cert = self.A.certify(sp.expand(num))
            if not cert.ok:
                return False, notes + [f"{g} >= 0 fails: {cert}"]
            notes.append(f"{g} >= 0: {cert}")
        return True, notes

    def prove(self) -> tuple[bool, list[str], list[str]]:
        ok, lines, details = True, [], []
        for piece in self.pieces:
            inside, notes = self._maps_into(piece)
            ok = ok and inside
            lines.append(f"map {piece.describe()} sends into {self.B}: "
                         f"{'yes' if inside else 'NOT SHOWN'}")
            details += notes
            out = self.identity_on(piece).prove(None)
            ok = ok and out.status == PROVED
            lines.append(f"  G(m(a)) = F(a) for all n: {out.status} ({out.certificate})")
            details.append(out.detail)
        return ok, lines, details

    def exact(self, max_n: int, rng: random.Random) -> tuple[bool, dict | None, list[str]]:
        lines = []
        for piece in self.pieces:
            ident = self.identity_on(piece)
            out = ident.exact(None, max_n, rng)
            lines.append(f"{piece.describe()}: {out.certificate}")
            if out.status != PROVED:
                return False, out.counterexample, lines
        return True, None, lines


@dataclass
class SetEquality:
    """``{F(a) : a in A} = {G(b) : b in B}`` by two :class:`Inclusion` s, as the text proves it."""

    forward: Inclusion
    backward: Inclusion
    numeric_check: Callable[[int, int], NumericOutcome] | None = None

    def prove(self, claim: Any) -> Outcome:
        ok1, l1, d1 = self.forward.prove()
        ok2, l2, d2 = self.backward.prove()
        ok = ok1 and ok2
        cert = ["(subset) " + self.forward.text, *l1, "(superset) " + self.backward.text, *l2]
        return Outcome(PROVED if ok else FAILED,
                       "set equality: two piecewise maps into the other domain (Bernstein "
                       "certificates) and the sum identity G(m(a)) = F(a) on every piece",
                       "\n".join(cert), "\n".join(d1 + d2))

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        lines = []
        for inc in (self.forward, self.backward):
            ok, cex, ls = inc.exact(max_n, rng)
            lines += ls
            if not ok:
                return Outcome(REFUTED, "exact expansion", "\n".join(lines), counterexample=cex)
        return Outcome(PROVED, "exact expansion over Q (python-flint) on every piece",
                       f"G(m(a)) = F(a) for n = 0..{max_n}", "\n".join(lines),
                       checked=list(range(max_n + 1)))

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome | None:
        if self.numeric_check is None:
            return numcheck.check(claim, digits, seed) if claim.numeric else None
        return self.numeric_check(digits, seed)


# ---------------------------------------------------------------------------------------------
@dataclass
class Definition:
    """A definition has no truth value: what is checked is its encoding.  For each fixed degree
    the kernel checks that it is an affine combination (weights summing to 1, exactly) of
    exactly the points of its declared ``net`` (an index shift or a dropped point is refuted);
    with ``reference`` its exact value on sampled nets must also agree with the evaluator's
    independent implementation (a check of the encoding by the strategy, not by the kernel)."""

    expr: sp.Expr
    cont: tuple[sp.Symbol, ...]
    base: sp.IndexedBase
    #: the subscripts the definition uses, given the values of ``params`` (in that order), e.g.
    #: ``lambda n: {(i,) for i in range(n + 1)}``: stated apart from ``expr``, never read from it
    net: Callable[..., set[tuple[int, ...]]]
    params: tuple[sp.Symbol, ...] = (N,)
    #: the evaluator's value at a numeric sample ``S`` (a tuple of coordinates), e.g.
    #: ``lambda S: B2(S.P_exact, S.exact["s"], S.exact["t"])`` (kms2007): the definition, evaluated
    #: exactly on the same net and values, must agree with it
    reference: Callable[[Any], Any] | None = None

    def prove(self, claim: Any) -> Outcome:
        return Outcome(NA, "definition: nothing to prove for symbolic n")

    def kernel_cert(self, claim: Any, which: str) -> tuple[Any, dict[str, Any]] | None:
        """The kernel's ``affine`` certificate: the definition (lhs, rhs 1) at every degree
        ``<= max_n`` of the run, with the declared net at each point."""
        if which != "exact":
            return None
        from .context import RUN

        return self._affine(claim, RUN.max_n)

    def _affine(self, claim: Any, max_n: int) -> tuple[Any, dict[str, Any]]:
        from casteljau.strategies import kernel_bridge

        st = kernel_bridge.make_statement(self.expr, sp.S.One, tuple(self.params),
                                          list(self.params), claim.symbols)
        net = []
        for env in st.cell(max_n).points():
            pts = self.net(*(env[str(p)] for p in self.params))
            net.append({"at": dict(env), "points": [[str(self.base), list(ix)] for ix in sorted(pts)]})
        # the certificate carries its definition: "lhs == 1" is no statement of the claim
        return None, {"kind": "affine", "max_n": max_n, "net": net, "definition": st.to_json()}

    def _agrees(self, claim: Any, rng: random.Random) -> dict | None:
        """The symbolic definition, evaluated exactly at sampled values and nets, against the
        evaluator's value (the second side of the claim's numeric encoding); a disagreement."""
        if self.reference is None or claim is None:
            return None
        from casteljau.symbolic.exact import evaluate_sympy

        with mpmath.workdps(40):
            for env in numcheck.samples(claim.symbols, rng, 8, max_n=5):
                ns = numcheck.namespace(env, rng)
                want = self.reference(ns)
                want = want if isinstance(want, tuple) else (want,)
                pts = getattr(ns, str(self.base) + "_exact")
                values = {sym: Fraction(val) for sym, val in env.items()
                          if isinstance(val, (int, Fraction))}
                base = evaluate_sympy(self.expr, {p: env[str(p)] for p in self.params
                                                  if str(p) in env})
                for coord, target in enumerate(want):
                    outside = [x for x in base.atoms(sp.Indexed) if x.base == self.base
                               and tuple(int(a) for a in x.indices) not in pts]
                    if outside:
                        return {**{k: str(v) for k, v in env.items() if not isinstance(v, tuple)},
                                "outside the net": str(outside[0])}
                    point = {x: sp.Rational(pts[tuple(int(a) for a in x.indices)][coord])
                             for x in base.atoms(sp.Indexed) if x.base == self.base}
                    e = base.xreplace(point)
                    e = e.subs({s: sp.Rational(values[str(s)]) for s in e.free_symbols
                                if str(s) in values})
                    if not e.is_Rational:
                        return None
                    if abs(mpmath.mpf(e.p) / e.q - target) > mpmath.mpf(10) ** -25 * (
                            1 + abs(target)):
                        return {**{k: str(v) for k, v in env.items() if not isinstance(v, tuple)},
                                "coordinate": coord, "lhs": str(e), "rhs": mpmath.nstr(target, 20)}
        return None

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        """The kernel's affine check first (its refutation of a shifted point decides), then the
        encoding against the evaluator (the engine has the kernel's certificate checked again
        before a PROVED here counts)."""
        from casteljau import kernel

        st, cert = self._affine(claim, max_n)
        j = kernel.check(st, cert)
        if j.level == kernel.REFUTED:
            return Outcome(REFUTED, "kernel: affine combination of the net", j.detail,
                           counterexample=j.counterexample)
        if not j.proved:
            return Outcome(FAILED, "kernel: affine combination of the net", j.detail)
        bad = self._agrees(claim, rng)
        if bad is not None:
            return Outcome(REFUTED, "exact value against the evaluator", "the definition's "
                           "encoding differs from the evaluator", counterexample=bad)
        return Outcome(PROVED, "kernel: affine combination of exactly the net", j.detail
                       + ("; exact values agree with the evaluator on sampled nets"
                          if self.reference else ""), checked=list(j.checked))

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        return numcheck.check(claim, digits, seed)


def mp_points(points: list[tuple[Any, ...]]) -> list[tuple[mpmath.mpf, ...]]:
    return [tuple(nm.to_mpf(c) for c in p) for p in points]


# ---------------------------------------------------------------------------------------------
@dataclass
class MapsInto:
    """A piecewise map sends region ``A`` into region ``B`` (each piece as in :class:`Piece`)."""

    A: Box | Simplex
    B: Box | Simplex
    pieces: tuple[Piece, ...]

    def prove(self, claim: Any) -> Outcome:
        inc = Inclusion(sp.S.Zero, self.A, sp.S.Zero, self.B, self.pieces)
        lines, ok = [], True
        for piece in self.pieces:
            inside, notes = inc._maps_into(piece)
            ok = ok and inside
            lines.append(f"{piece.describe()}: " + "; ".join(notes))
        return Outcome(PROVED if ok else FAILED,
                       "the region's constraints at the map are >= 0: Bernstein certificates "
                       "(rational pieces: numerator >= 0, denominator > 0 on the piece)",
                       "\n".join(lines))

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        count = 0
        for piece in self.pieces:
            for _ in range(30):
                if isinstance(self.A, Simplex):
                    a = dict(zip(self.A.variables, map(_fr, nm.random_point_triangle(rng)),
                                 strict=True))
                else:
                    a = {w: _fr(nm.random_rational(rng)) for w in self.A.variables}
                a.update({w: _fr(nm.random_rational(rng)) for w in piece.free})
                a.update(piece.zero)
                a.update(piece.forced)
                if isinstance(self.A, Simplex) and sum(a[w] for w in self.A.variables) > 1:
                    continue
                if piece.nonzero is not None and piece.nonzero.subs(a) == 0:
                    continue
                b = [sp.sympify(c).subs(a) for c in piece.value]
                env = dict(zip(self.B.variables, b, strict=True))
                for g in self.B.constraints():
                    if g.subs(env) < 0:
                        return Outcome(REFUTED, "exact evaluation", counterexample={
                            **{str(kk): str(vv) for kk, vv in a.items()},
                            "image": str(b), "violated": f"{g} >= 0"})
                count += 1
        return Outcome(PROVED, f"exact evaluation at {count} rational points",
                       "every image satisfies the target's constraints", sampled=True)

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        return numcheck.check(claim, digits, seed)


@dataclass
class LinearFact:
    """On the polytope ``constraints >= 0`` (real variables), the hypotheses ``== 0`` imply the
    conclusions ``== 0`` -- a verified Farkas certificate for each direction."""

    variables: tuple[sp.Symbol, ...]
    constraints: tuple[sp.Expr, ...]
    hypotheses: tuple[sp.Expr, ...]
    conclusions: tuple[sp.Expr, ...]

    def prove(self, claim: Any) -> Outcome:
        dom = LinearDomain(self.variables, list(self.constraints), list(self.hypotheses))
        certs = []
        for c in self.conclusions:
            c1, c2 = dom.implies(c), dom.implies(-c)
            if c1 is None or c2 is None:
                return Outcome(FAILED, "Farkas certificate", f"cannot show {c} = 0")
            certs += [str(c1), str(c2)]
        return Outcome(PROVED, "linear implication by verified Farkas certificates",
                       "; ".join(certs))

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        hits = 0
        for _ in range(400):
            pt = {w: sp.Rational(rng.randint(-4, 8), 4) for w in self.variables}
            if all(h.subs(pt) == 0 for h in self.hypotheses) and all(
                    g.subs(pt) >= 0 for g in self.constraints):
                hits += 1
                for c in self.conclusions:
                    if c.subs(pt) != 0:
                        return Outcome(REFUTED, "exact enumeration", counterexample={
                            str(kk): str(vv) for kk, vv in pt.items()})
        return Outcome(PROVED, "exact enumeration of a rational grid",
                       f"{hits} grid points satisfy the hypotheses, all satisfy the conclusion",
                       sampled=True)

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        return numcheck.check(claim, digits, seed)


@dataclass
class AtDegree:
    """A statement about one fixed degree (e.g. the n = 3 net of a figure): the inclusions are
    checked exactly at that degree only; there is nothing index-general to prove."""

    inclusions: tuple[Inclusion, ...]
    degree: int
    numeric_check: Callable[[int, int], NumericOutcome] | None = None

    def prove(self, claim: Any) -> Outcome:
        return Outcome(NA, f"a statement about n = {self.degree} only")

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        lines = []
        for inc in self.inclusions:
            for piece in inc.pieces:
                ok, cex = inc.identity_on(piece)._exact_at(self.degree, rng)
                lines.append(f"{inc.text}; {piece.describe()}: {'equal' if ok else 'DIFFERENT'}")
                if not ok:
                    return Outcome(REFUTED, "exact expansion", "\n".join(lines),
                                   counterexample=cex, checked=[self.degree])
        return Outcome(PROVED, "exact expansion over Q (python-flint)",
                       f"every inclusion piece exact at n = {self.degree}", "\n".join(lines),
                       checked=[self.degree])

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        if self.numeric_check is None:
            return numcheck.check(claim, digits, seed)
        return self.numeric_check(digits, seed)


@dataclass
class Telescoping:
    """``sum_{var=lo}^{hi} summand == rhs`` by a telescoping certificate ``G``:
    ``summand(v) = G(v) - G(v + 1)`` for ``lo <= v <= hi`` (a sum of terms, proved by the term
    prover with boundary cases) and ``G(lo) - G(hi + 1) == rhs`` (likewise), both for all
    parameters of ``domain``.  The certificate is the author's (or Gosper's) hint; both identities
    are checked, so a wrong hint can only fail, never prove."""

    summand: sp.Expr
    var: sp.Symbol
    lo: sp.Expr
    hi: sp.Expr
    rhs: sp.Expr
    G: sp.Expr
    domain: LinearDomain
    cont: tuple[sp.Symbol, ...] = ()

    def prove(self, claim: Any) -> Outcome:
        v = self.var
        inner = LinearDomain((v, *self.domain.variables),
                             [*self.domain.ineqs, v - self.lo, self.hi - v], list(self.domain.eqs))
        step = prove_term_sum([*summands(self.summand), -self.G, self.G.subs(v, v + 1)], inner,
                              self.cont)
        ends = prove_term_sum([*summands(self.G.subs(v, self.lo)),
                               *(-x for x in summands(self.G.subs(v, self.hi + 1))),
                               *(-x for x in summands(self.rhs))], self.domain, self.cont)
        ok = step.proved and ends.proved
        return Outcome(PROVED if ok else FAILED, "telescoping certificate G, each identity by the "
                       "term prover with boundary cases",
                       f"summand = G({v}) - G({v}+1) with G = {self.G}; G({self.lo}) - "
                       f"G({self.hi}+1) = rhs",
                       "summand step:\n" + step.summary() + "\nends:\n" + ends.summary(),
                       checked=[str(self.domain)])

    def kernel_statement(self, claim: Any) -> Any:
        """``sum_{var=lo}^{hi} summand == rhs`` on the domain, for the kernel."""
        from casteljau.strategies import kernel_bridge

        d = self.domain
        return kernel_bridge.make_statement(sp.Sum(self.summand, (self.var, self.lo, self.hi)),
                                            self.rhs, tuple(d.variables),
                                            [*d.ineqs, *d.eqs, *(-h for h in d.eqs)],
                                            claim.symbols)

    def kernel_certificate(self, st: Any, seconds: float) -> dict[str, Any] | None:
        """The kernel's telescoping certificate from ``G`` (the search; the kernel checks it)."""
        from casteljau.strategies import kernel_bridge

        return kernel_bridge.telescope_certificate(st, self.G, seconds)

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        """The sum itself (not the certificate) at every index point, exactly."""
        lhs = sp.Sum(self.summand, (self.var, self.lo, self.hi))
        return TermIdentity(lhs, self.rhs, self.domain, self.cont).exact(claim, max_n, rng)

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        return numcheck.check(claim, digits, seed)


@dataclass
class IndexInequality:
    """``f >= 0`` at every integer point of ``domain`` for rational functions ``f`` of the indices:
    ``f = P / Q`` with ``Q`` a product of affine factors each certified ``>= 1`` or ``<= -1`` on the
    domain (so of known sign) and ``P`` affine, whose sign is then certified by Farkas."""

    forms: tuple[sp.Expr, ...]
    domain: LinearDomain

    def prove(self, claim: Any) -> Outcome:
        certs = []
        for f in self.forms:
            num, den = sp.fraction(sp.factor(sp.together(f)))
            sign = 1
            for fac, mult in sp.factor_list(den)[1]:
                if self.domain.implies(fac - 1) is not None:
                    continue
                if self.domain.implies(-fac - 1) is not None:
                    sign *= (-1) ** mult
                    continue
                return Outcome(FAILED, "sign of a denominator", f"cannot show {fac} != 0 of one sign")
            sign *= 1 if sp.factor_list(den)[0] > 0 else -1
            cert = self.domain.implies(sp.expand(sign * num))
            if cert is None:
                return Outcome(FAILED, "Farkas certificate", f"cannot show {f} >= 0")
            certs.append(f"{f} = ({num})/({den}): {cert}")
        return Outcome(PROVED, "denominators of certified sign, numerators by verified Farkas "
                       "certificates", "; ".join(certs), checked=[str(self.domain)])

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        pts = index_points(self.domain, max_n)
        for env in pts:
            for f in self.forms:
                val = sp.sympify(f).subs(env)
                if not val.is_Rational or val < 0:
                    return Outcome(REFUTED, "exact evaluation over Q", f"{f} = {val} at {env}",
                                   counterexample={**{str(k): v for k, v in env.items()},
                                                   "lhs": str(val), "rhs": "0"})
        return Outcome(PROVED, "exact evaluation over Q",
                       f"{len(pts)} index points with coordinates <= {max_n + 1}")

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        return numcheck.check(claim, digits, seed)
