r"""Strategies first written for jaklic2013 chapter 2 (affine combinations with a symbolic number of points).

* :class:`FiniteSumIdentity` -- ``lhs == rhs`` where both sides contain finite sums
  ``Sum(f(j), (j, 0 or 1, n))`` over points/weights indexed by ``j`` (``IndexedBase``), for all
  ``n >= min_n``; an affine relation such as ``sum_j alpha_j = 1`` enters as the substitution
  ``alpha_0 = 1 - sum_{j=1}^n alpha_j`` (``elim``).  The general proof uses only the linearity of
  finite sums: a sum from ``0`` is split into its ``j = 0`` term and the sum from ``1`` (valid for
  ``n >= 0``); the summand is expanded, factors free of ``j`` are pulled out, a constant summand
  gives ``n`` times itself, and each remaining sum ``sum_{j=1}^n h(j)`` of a monomial ``h`` in the
  ``j``-indexed symbols becomes one atom.  The two sides are then compared as rational functions
  of the atoms and the other symbols (numerator of the difference expands to 0).  Equality for
  independent atoms implies equality for their actual values, so the argument is sound.
* :class:`LinearSolveNZ` -- the printed solution of a square linear system is its unique
  solution, where the determinant is a product of numbers and of factors of polynomials
  declared nonzero (hypotheses of the text such as ``s != t``).
* mpmath vector helpers for the independent numeric encodings (no SymPy).
"""

from __future__ import annotations

import random
from dataclasses import dataclass, field
from typing import Any

import mpmath
import sympy as sp

from casteljau import numeric as nm
from casteljau.model.outcome import FAILED, NA, PROVED, REFUTED, NumericOutcome, Outcome
from casteljau.strategies import numcheck
from casteljau.strategies.rational import LinearSolve

_J0 = sp.Symbol("j_", integer=True)


class NotHandled(Exception):
    pass


def _parts(e: Any) -> list[sp.Expr]:
    if isinstance(e, sp.MatrixBase):
        return list(e)
    if isinstance(e, (tuple, list, sp.Tuple)):
        return list(e)
    return [sp.sympify(e)]


@dataclass
class _Atoms:
    n: sp.Symbol
    table: dict[str, sp.Symbol] = field(default_factory=dict)

    summands: dict[sp.Symbol, sp.Expr] = field(default_factory=dict)

    def atom(self, h: sp.Expr, j: sp.Symbol) -> sp.Symbol:
        key = sp.srepr(h.subs(j, _J0))
        if key not in self.table:
            self.table[key] = sp.Dummy(f"SUM[{h.subs(j, _J0)}]")
            self.summands[self.table[key]] = h.subs(j, _J0)
        return self.table[key]

    def back(self, e: sp.Expr) -> sp.Expr:
        """The atoms as the sums ``sum_{j=1}^n`` they stand for."""
        return e.xreplace({a: sp.Sum(h, (_J0, 1, self.n)) for a, h in self.summands.items()})

    def sum_from_one(self, f: sp.Expr, j: sp.Symbol) -> sp.Expr:
        out = sp.S.Zero
        for term in sp.Add.make_args(sp.expand(f)):
            dep = [x for x in sp.Mul.make_args(term) if j in x.free_symbols]
            rest = sp.Mul(*[x for x in sp.Mul.make_args(term) if j not in x.free_symbols])
            if not dep:
                out += self.n * rest
            else:
                out += rest * self.atom(sp.Mul(*dep), j)
        return out

    def norm(self, e: sp.Expr) -> sp.Expr:
        if isinstance(e, sp.Sum):
            if len(e.limits) != 1:
                raise NotHandled("only single sums")
            j, lo, hi = e.limits[0]
            if sp.expand(hi - self.n) != 0 or lo not in (0, 1):
                raise NotHandled(f"sum bounds {lo}..{hi} not 0..n or 1..n")
            f = self.norm(e.function)
            if lo == 0:
                return f.subs(j, 0) + self.sum_from_one(f, j)
            return self.sum_from_one(f, j)
        if not e.args or isinstance(e, sp.Indexed):
            return e
        return e.func(*[self.norm(a) for a in e.args])


def _eval_fixed(e: sp.Expr, n: sp.Symbol, value: int) -> sp.Expr:
    return sp.sympify(e).subs(n, value).doit()


@dataclass
class FiniteSumIdentity:
    """``lhs == rhs`` (scalars, tuples or matrices) with finite sums over ``j = 0..n``."""

    lhs: Any
    rhs: Any
    n: sp.Symbol
    elim: dict[sp.Expr, sp.Expr] = field(default_factory=dict)
    min_n: int = 0
    nonzero: tuple[sp.Expr, ...] = ()  #: hypotheses the claim states (e.g. the sum of the masses)

    def _folded(self) -> tuple[sp.Expr, sp.Expr]:
        """The sides as one scalar identity: ``sum_k y_k lhs_k = sum_k y_k rhs_k`` for all real
        ``y_k`` (equivalent to the componentwise identity)."""
        lhs, rhs = self._sides()
        if len(lhs) == 1:
            return lhs[0], rhs[0]
        ys = sp.symbols(f"y_0:{len(lhs)}", real=True)
        return (sp.Add(*[y * a for y, a in zip(ys, lhs, strict=True)]),
                sp.Add(*[y * b for y, b in zip(ys, rhs, strict=True)]))

    def kernel_statement(self, claim: Any) -> Any:
        """The identity for all ``n >= min_n``; each ``elim`` entry ``x: v`` a relation
        ``x - v = 0`` (e.g. ``sum_j alpha_j = 1``)."""
        from casteljau.strategies.kernel_bridge import make_statement

        lhs, rhs = self._folded()
        return make_statement(lhs, rhs, (self.n,), [self.n - self.min_n], claim.symbols,
                              self.nonzero, tuple(k - v for k, v in self.elim.items()))

    def kernel_cofactors(self, claim: Any) -> list[sp.Expr] | None:
        """The search: ``lhs - rhs = sum_k c_k (x_k - v_k)`` with ``c_k`` the derivative of the
        normalized difference in ``x_k`` (it is affine in them); the kernel checks the rest."""
        if not self.elim:
            return None
        lhs, rhs = self._folded()
        A = _Atoms(self.n)
        D = sp.expand(A.norm(lhs) - A.norm(rhs))
        keys = list(self.elim)
        cs = [sp.diff(D, k) for k in keys]
        if any(sp.diff(c, k) != 0 for c in cs for k in keys):
            return None
        return [A.back(c) for c in cs]

    def _sides(self) -> tuple[list[sp.Expr], list[sp.Expr]]:
        lhs, rhs = _parts(self.lhs), _parts(self.rhs)
        if len(lhs) != len(rhs):
            raise NotHandled("sides of different shape")
        return lhs, rhs

    def prove(self, claim: Any) -> Outcome:
        try:
            lhs, rhs = self._sides()
            A = _Atoms(self.n)
            elim = {k: A.norm(sp.sympify(v)) for k, v in self.elim.items()}
            nums = []
            for a, b in zip(lhs, rhs, strict=True):
                diff = (A.norm(a) - A.norm(b)).xreplace(elim)
                num, _ = sp.fraction(sp.together(diff))
                nums.append(sp.expand(num))
        except NotHandled as exc:
            return Outcome(FAILED, "linearity of finite sums", str(exc))
        ok = all(x == 0 for x in nums)
        return Outcome(PROVED if ok else FAILED,
                       "linearity of finite sums: split off j = 0, pull out factors free of j, "
                       "one atom per remaining sum; rational-function identity in the atoms",
                       f"{len(A.table)} sum atom(s): {', '.join(str(s) for s in A.table.values())}"
                       + ("" if ok else f"; numerators {nums}"),
                       checked=[f"all {self.n} >= {self.min_n}"])

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        lhs, rhs = self._sides()
        for nv in range(self.min_n, max_n + 1):
            elim = {k: _eval_fixed(v, self.n, nv) for k, v in self.elim.items()}
            for a, b in zip(lhs, rhs, strict=True):
                da = _eval_fixed(a, self.n, nv).xreplace(elim)
                db = _eval_fixed(b, self.n, nv).xreplace(elim)
                num, _ = sp.fraction(sp.together(da - db))
                if sp.expand(num) != 0:
                    free = sorted((x for x in da.free_symbols | db.free_symbols
                                   if isinstance(x, sp.Symbol)), key=str)
                    idx = sorted(da.atoms(sp.Indexed) | db.atoms(sp.Indexed), key=str)
                    pt = {x: sp.Rational(rng.randint(-96, 96), rng.randint(1, 13))
                          for x in [*free, *idx]}
                    lv, rv = sp.together(da.xreplace(pt)), sp.together(db.xreplace(pt))
                    return Outcome(REFUTED, "exact expansion for fixed n",
                                   f"differs at n = {nv}",
                                   counterexample={"n": nv, **{str(k): str(v) for k, v in pt.items()},
                                                   "lhs": str(lv), "rhs": str(rv)}, checked=[nv])
        return Outcome(PROVED, "exact expansion over Q for fixed n",
                       f"equal for n = {self.min_n}..{max_n}",
                       checked=list(range(self.min_n, max_n + 1)))

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        return numcheck.check(claim, digits, seed)


@dataclass
class LinearSolveNZ:
    """The printed ``solution`` is the unique solution of the square linear ``equations``
    whenever the polynomials ``nonzero`` do not vanish."""

    equations: tuple[sp.Expr, ...]
    unknowns: tuple[sp.Symbol, ...]
    solution: dict[sp.Symbol, sp.Expr]
    nonzero: tuple[sp.Expr, ...] = ()

    def _factors_ok(self, det: sp.Expr) -> bool:
        allowed = set()
        for p in self.nonzero:
            for f, _ in sp.factor_list(sp.expand(p))[1]:
                allowed |= {sp.expand(f), sp.expand(-f)}
        if det == 0:
            return False
        _, facs = sp.factor_list(sp.expand(det))
        return all(sp.expand(f) in allowed for f, _ in facs)

    def prove(self, claim: Any) -> Outcome:
        A, _ = sp.linear_eq_to_matrix([sp.expand(e) for e in self.equations], list(self.unknowns))
        det = sp.factor(A.det())
        residual = [sp.cancel(sp.sympify(e).subs(self.solution, simultaneous=True))
                    for e in self.equations]
        ok = self._factors_ok(det) and all(r == 0 for r in residual)
        return Outcome(PROVED if ok else FAILED,
                       "exact linear algebra: the determinant is a product of factors of the "
                       "hypotheses != 0, and the printed solution satisfies every equation",
                       f"det = {det}; nonzero: {list(self.nonzero)}; residuals {residual}")

    kernel_spans = LinearSolve.kernel_spans  # the same certificate: the kernel checks the cofactors

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        free = set().union(*[sp.sympify(e).free_symbols for e in self.equations]) - set(
            self.unknowns)
        done = 0
        for _ in range(40):
            pt = {x: sp.Rational(rng.randint(1, 96), 97) for x in sorted(free, key=str)}
            if any(sp.sympify(p).subs(pt) == 0 for p in self.nonzero):
                continue
            sol = sp.solve([sp.sympify(e).subs(pt) for e in self.equations], list(self.unknowns),
                           dict=True)
            want = {x: sp.sympify(v).subs(pt) for x, v in self.solution.items()}
            if len(sol) != 1 or any(sol[0].get(x) != want[x] for x in self.unknowns):
                return Outcome(REFUTED, "exact solve at rational parameters", counterexample={
                    **{str(a): str(b) for a, b in pt.items()}, "solutions": str(sol),
                    "printed": str(want)})
            done += 1
        return Outcome(PROVED, f"exact solve at {done} rational parameter points",
                       "unique, as printed", sampled=True)

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        return numcheck.check(claim, digits, seed)


@dataclass
class NumericOnly:
    """No exact method applies (e.g. the decomposition needs square roots): numeric evidence
    only, from the claim's independent encoding."""

    why: str

    def prove(self, claim: Any) -> Outcome:
        return Outcome(NA, "no symbolic proof attempted", self.why)

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        return Outcome(NA, "no exact check", self.why)

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        return numcheck.check(claim, digits, seed)


# -- mpmath helpers (numeric encodings only; no SymPy) ----------------------------------------


def mrng(S: Any) -> random.Random:
    """A generator seeded by the sampled values, for the random point families of a sample."""
    return random.Random(repr(sorted((k, str(v)) for k, v in S.exact.items())))


def mrand(rng: random.Random, lo: int = -3, hi: int = 3) -> mpmath.mpf:
    return nm.to_mpf(nm.random_rational(rng, lo, hi))


def vec(rng: random.Random, dim: int = 3) -> list[mpmath.mpf]:
    return [mrand(rng) for _ in range(dim)]


def add(*vs: list) -> list:
    return [sum(c) for c in zip(*vs, strict=True)]


def scale(c: Any, v: list) -> list:
    return [c * x for x in v]


def sub(p: list, q: list) -> list:
    return [a - b for a, b in zip(p, q, strict=True)]


def dot(p: list, q: list) -> Any:
    return sum(a * b for a, b in zip(p, q, strict=True))


def matvec(A: list, x: list) -> list:
    return [dot(row, x) for row in A]


def lerp(a: list, b: list, t: Any) -> list:
    return add(scale(1 - t, a), scale(t, b))


def sdist(p: list, q: list, direction: list) -> Any:
    """Signed Euclidean distance from p to q along the oriented line with this direction."""
    return dot(sub(q, p), direction) / mpmath.sqrt(dot(direction, direction))


def ratio(a: list, x: list, b: list) -> Any:
    d = sub(b, a)
    return sdist(a, x, d) / sdist(x, b, d)
