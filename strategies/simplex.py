r"""Exact machinery for jaklic2013 chapter 6 (blossoms in R^m, smoothness in blossom form).

* symbolic B-form on an m-simplex: barycentric coordinates as the printed volume ratios, the
  Bernstein polynomials ``|alpha|!/alpha! lambda^alpha``, the modified de Casteljau algorithm for
  blossom values, the elementary symmetric functions (6.2) and the blossom (6.3)-(6.4) of Izrek 20;
* :class:`Facts` -- a list of exactly decided statements per degree (predicates, injectivity,
  identities decided by expansion); a false one is a counterexample;
* :class:`SameSubspace` -- an "iff" (or "only if") between two families of linear conditions on
  the symbolic coefficients of piecewise polynomials, decided as the equality (inclusion) of row
  spaces over Q (ranks of exact rational matrices, python-flint); its numeric check builds exact
  random elements of each solution space and evaluates the *other* side with
  :mod:`casteljau.numeric.simplex` (blossoms and derivatives in mpmath).
"""

from __future__ import annotations

import random
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from functools import cache
from itertools import combinations_with_replacement, permutations, product
from math import factorial
from typing import Any

import flint
import mpmath
import sympy as sp

from casteljau.model.claim import Real
from casteljau.model.outcome import FAILED, NA, PROVED, REFUTED, NumericOutcome, Outcome
from casteljau.numeric import simplex as nsx
from casteljau.strategies.numcheck import tolerance

Index = tuple[int, ...]
multi_indices = nsx.multi_indices  # a pure combinatorial enumeration (no arithmetic)


# -- symbolic B-form and blossoms ----------------------------------------------------------------
def coords(name: str, m: int) -> tuple[sp.Symbol, ...]:
    return tuple(sp.Symbol(f"{name}{q + 1}", real=True) for q in range(m))


def net(name: str, n: int, k: int) -> dict[Index, sp.Symbol]:
    """Independent symbolic B-coefficients ``c_alpha``, ``|alpha| = n`` in ``Z_+^k``."""
    return {a: sp.Symbol(f"{name}_{'_'.join(map(str, a))}") for a in multi_indices(n, k)}


def svolume(vertices: Sequence[Sequence[Any]]) -> sp.Expr:
    """``det[1 v^(i)] / m!`` (§6.1, signed)."""
    m = len(vertices) - 1
    return sp.Matrix([[1, *v] for v in vertices]).det() / factorial(m)


@cache
def _bary_affine(vertices: tuple) -> list[tuple[sp.Expr, tuple[sp.Expr, ...]]]:
    """The volume ratios for a generic point, as affine forms ``(const, coefficients)``."""
    m = len(vertices) - 1
    gen = coords("g", m)
    vol = svolume(vertices)
    out = []
    for i in range(len(vertices)):
        lam = sp.Poly(sp.expand(svolume([*vertices[:i], gen, *vertices[i + 1:]]) / vol), *gen)
        out.append((lam.coeff_monomial(1), tuple(lam.coeff_monomial(g) for g in gen)))
    return out


def sbary(x: Sequence[Any], vertices: Sequence[Sequence[Any]]) -> list[sp.Expr]:
    """Barycentric coordinates as the printed volume ratios (affine in ``x``: the ratio is
    computed once per simplex for a generic point and then evaluated at ``x``)."""
    forms_ = _bary_affine(tuple(tuple(sp.sympify(c) for c in v) for v in vertices))
    return [c0 + sum((a * xi for a, xi in zip(cs, x, strict=True)), sp.S.Zero) for c0, cs in forms_]


def sbern(alpha: Index, lam: Sequence[Any]) -> sp.Expr:
    return sp.Integer(factorial(sum(alpha))) / sp.prod([factorial(a) for a in alpha]) * sp.prod(
        [sp.sympify(x) ** a for x, a in zip(lam, alpha, strict=True)])


def sbform(c: dict[Index, Any], lam: Sequence[Any]) -> sp.Expr:
    return sp.expand(sum((v * sbern(a, lam) for a, v in c.items()), sp.S.Zero))


def sblossom(c: dict[Index, Any], lams: Sequence[Sequence[Any]]) -> sp.Expr:
    """The modified de Casteljau algorithm of §6.1 (arguments by barycentric coordinates)."""
    k = len(next(iter(c)))
    n = sum(next(iter(c)))
    level = dict(c)
    for step, lam in enumerate(lams, start=1):
        level = {a: sp.expand(sum(lam[i] * level[a[:i] + (a[i] + 1,) + a[i + 1:]] for i in range(k)))
                 for a in multi_indices(n - step, k)}
    return level[(0,) * k] if len(lams) == n else level  # type: ignore[return-value]


def sblossom_at(c: dict[Index, Any], vertices: Sequence[Sequence[Any]],
                points: Sequence[Sequence[Any]]) -> sp.Expr:
    return sblossom(c, [sbary(x, vertices) for x in points])


def spoly(c: dict[Index, Any], vertices: Sequence[Sequence[Any]], X: Sequence[sp.Symbol]) -> sp.Expr:
    """``p_n(x) = sum c_alpha B_alpha(lambda(x))`` as a polynomial in ``X``."""
    return sbform(c, sbary(X, vertices))


@cache
def _sigma(gamma: Index, pts: tuple) -> sp.Expr:
    n = len(pts)
    if any(g < 0 for g in gamma) or sum(gamma) > n:
        return sp.S.Zero
    labels = [0] * (n - sum(gamma)) + [q + 1 for q in range(len(gamma)) for _ in range(gamma[q])]
    return sp.expand(sum((sp.prod([pts[k][lab - 1] for k, lab in enumerate(seq) if lab])
                          for seq in set(permutations(labels))), sp.S.Zero))


def sigma(gamma: Index, pts: Sequence[Sequence[Any]]) -> sp.Expr:
    """(6.2): sum over ``i_1..i_n in {0..m}`` with ``sum e^(i_k) = gamma`` of the products."""
    return _sigma(tuple(gamma), tuple(tuple(sp.sympify(c) for c in p_) for p_ in pts))


def binom_n(n: int, gamma: Index) -> int:
    return nsx.binom_n_alpha(n, gamma)


def monomial_blossom(gamma: Index, pts: Sequence[Sequence[Any]]) -> sp.Expr:
    """(6.4): ``binom(n, gamma)^(-1) sigma_gamma``."""
    return sigma(gamma, pts) / binom_n(len(pts), gamma)


def dpow(p: sp.Expr, X: Sequence[sp.Symbol], gamma: Index) -> sp.Expr:
    for x, g in zip(X, gamma, strict=True):
        if g:
            p = sp.diff(p, x, g)
    return p


def taylor_coeffs(p: sp.Expr, X: Sequence[sp.Symbol], n: int) -> dict[Index, sp.Expr]:
    """``D^gamma p(0) / gamma!`` for ``|gamma| <= n`` (the nonzero ones)."""
    zero = dict.fromkeys(X, 0)
    out = {}
    for d in range(n + 1):
        for g in multi_indices(d, len(X)):
            coef = sp.expand(dpow(p, X, g).subs(zero) / sp.prod([factorial(a) for a in g]))
            if coef != 0:
                out[g] = coef
    return out


def taylor_blossom(p: sp.Expr | dict, X: Sequence[sp.Symbol], pts: Sequence[Sequence[Any]]
                   ) -> sp.Expr:
    """The blossom of Izrek 20: ``sum 1/gamma! D^gamma p(0) binom(n, gamma)^(-1) sigma_gamma``
    (``p`` may be given by its :func:`taylor_coeffs`)."""
    coeffs = p if isinstance(p, dict) else taylor_coeffs(p, X, len(pts))
    return sp.expand(sum((c * monomial_blossom(g, tuple(map(tuple, pts)))
                          for g, c in coeffs.items()), sp.S.Zero))


def general_poly(name: str, X: Sequence[sp.Symbol], n: int) -> tuple[sp.Expr, list[sp.Symbol]]:
    """``sum_{|gamma| <= n} a_gamma x^gamma`` with independent symbolic coefficients."""
    terms, coeffs = [], []
    for d in range(n + 1):
        for g in multi_indices(d, len(X)):
            a = sp.Symbol(f"{name}_{'_'.join(map(str, g))}")
            coeffs.append(a)
            terms.append(a * sp.prod([x**e for x, e in zip(X, g, strict=True)]))
    return sp.Add(*terms), coeffs


# -- executable predicates (§6: affine, multi-affine, symmetric) ---------------------------------
#: while a :func:`recorded` run is on, every comparison :func:`same` makes is kept, so that the
#: kernel can decide each one again (the run's path then rests on the kernel's answers)
_SEEN: list[list[tuple[sp.Expr, sp.Expr, bool]]] = []


def same(lhs: sp.Expr, rhs: sp.Expr) -> bool:
    """``lhs == rhs`` as polynomials (expansion over Q); recorded during :func:`recorded`."""
    ok = sp.expand(lhs - rhs) == 0
    if _SEEN:
        _SEEN[-1].append((lhs, rhs, ok))
    return ok


def recorded(run: Callable[[], Any]) -> tuple[Any, list[tuple[sp.Expr, sp.Expr, bool]]]:
    """``run()`` and the comparisons it made through :func:`same` (with their answers)."""
    _SEEN.append([])
    try:
        return run(), _SEEN[-1]
    finally:
        _SEEN.pop()


def is_affine(f: sp.Expr, x: Sequence[sp.Symbol]) -> bool:
    """The printed definition on two-point affine combinations with symbolic points and weight:
    ``f(u a + (1-u) b) = u f(a) + (1-u) f(b)`` (for polynomials the general sum follows by
    induction on the number of points)."""
    uu = sp.Dummy("u")
    a = [sp.Dummy(f"a{q}") for q in range(len(x))]
    bb = [sp.Dummy(f"b{q}") for q in range(len(x))]
    comb = {xi: uu * ai + (1 - uu) * bi for xi, ai, bi in zip(x, a, bb, strict=True)}
    lhs = f.subs(comb, simultaneous=True)
    rhs = uu * f.subs(dict(zip(x, a, strict=True)), simultaneous=True) + (1 - uu) * f.subs(
        dict(zip(x, bb, strict=True)), simultaneous=True)
    return same(lhs, rhs)


def affine_degree(f: sp.Expr, x: Sequence[sp.Symbol]) -> bool:
    """Total degree <= 1 in the variables ``x`` (equivalent to :func:`is_affine` for polynomials)."""
    f = sp.expand(f)
    return f == 0 or sp.Poly(f, *x).total_degree() <= 1


def is_multiaffine(f: sp.Expr, args: Sequence[Sequence[sp.Symbol]], literal: bool = False) -> bool:
    """Affine in each argument: the printed two-point identity (``literal``, and always in a
    recorded run), else total degree <= 1 in each argument (equivalent for polynomials)."""
    test = is_affine if literal or _SEEN else affine_degree
    return all(test(f, a) for a in args)


def is_symmetric(f: sp.Expr, args: Sequence[Sequence[sp.Symbol]]) -> bool:
    """Invariant under the adjacent transpositions (they generate every permutation)."""
    f = sp.expand(f)
    for q in range(len(args) - 1):
        sw = {**dict(zip(args[q], args[q + 1], strict=True)),
              **dict(zip(args[q + 1], args[q], strict=True))}
        if not same(f.subs(sw, simultaneous=True), f):
            return False
    return True


def diagonal(f: sp.Expr, args: Sequence[Sequence[sp.Symbol]], X: Sequence[sp.Symbol]) -> sp.Expr:
    return sp.expand(f.subs({a: x for arg in args for a, x in zip(arg, X, strict=True)},
                            simultaneous=True))


def diagonal_injective(n: int, m: int) -> tuple[bool, str]:
    """Exact linear algebra for the uniqueness in Izrek 20: a multi-affine polynomial of ``n``
    arguments in R^m is ``sum_s c_s prod_k x^(k)_(s_k)`` over label tuples ``s in {0..m}^n``
    (``x_0 := 1``); symmetry is the linear system ``c_s = c_(s o tau)`` for the adjacent
    transpositions ``tau``, whose solutions are the functions constant on the classes (computed by
    union-find); the diagonal map sends class ``O`` to ``|O| x^(gamma(O))``.  Injective iff the
    classes have pairwise distinct ``gamma`` (each image a nonzero multiple of its own monomial)."""
    tuples = list(product(range(m + 1), repeat=n))
    parent = {s: s for s in tuples}

    def find(s: tuple) -> tuple:
        while parent[s] != s:
            parent[s] = parent[parent[s]]
            s = parent[s]
        return s

    for s in tuples:
        for q in range(n - 1):
            t = list(s)
            t[q], t[q + 1] = t[q + 1], t[q]
            ra, rb = find(s), find(tuple(t))
            if ra != rb:
                parent[ra] = rb
    classes: dict[tuple, list[tuple]] = {}
    for s in tuples:
        classes.setdefault(find(s), []).append(s)
    gammas = [tuple(sum(1 for lab in cls[0] if lab == q + 1) for q in range(m)) for cls in
              classes.values()]
    ok = len(set(gammas)) == len(gammas)
    dim = factorial(n + m) // (factorial(n) * factorial(m))
    return ok and len(classes) == dim, (f"n={n}, m={m}: {len(tuples)} multi-affine monomials, "
                                        f"{len(classes)} symmetry classes = dim Pi_n(R^m) = {dim}, "
                                        f"distinct diagonal monomials: {ok}")


# -- strategies ----------------------------------------------------------------------------------
FactList = list[tuple[str, bool, dict[str, str]]]


@dataclass
class Facts:
    """Exactly decided statements ``build(n)`` for ``n = lo..min(max_n, hi)``."""

    build: Callable[[int], FactList]
    text: str
    numeric_check: Callable[[int, int], NumericOutcome] | None = None
    lo: int = 0
    hi: int = 5
    #: every decision of ``build`` is a comparison through :func:`same`: the kernel decides each
    #: one again (equal ones as identities, unequal ones by a point where the sides differ)
    kernel: bool = False

    def kernel_parts(self, claim: Any, max_n: int) -> tuple[str, list[dict[str, Any]]] | None:
        if not self.kernel:
            return None
        from casteljau.strategies import kernel_bridge

        parts = []
        top = min(max_n, self.hi)
        for n in range(self.lo, top + 1):
            facts, seen = recorded(lambda n=n: self.build(n))
            if not all(ok for _, ok, _ in facts):
                return None
            for lhs, rhs, ok in seen:
                names = sp.sympify(lhs).free_symbols | sp.sympify(rhs).free_symbols
                st = kernel_bridge.make_statement(lhs, rhs, (), [], dict.fromkeys(names, Real()))
                parts.append({"at": {"n": n}, "statement": st.to_json(),
                              **({"cert": {"kind": "exact"}} if ok else {"negated": True})})
        return (f"n = {self.lo}..{top}", parts) if parts else None  # (n with nothing compared:
        # the facts hold vacuously there)

    def prove(self, claim: Any) -> Outcome:
        return Outcome(NA, "fixed degrees only: " + self.text)

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        checked, lines = [], []
        for n in range(self.lo, min(max_n, self.hi) + 1):
            for label, ok, info in self.build(n):
                lines.append(f"n={n} {label}: {ok}")
                if not ok:
                    return Outcome(REFUTED, "exact decision", f"fails at n = {n}: {label}",
                                   "\n".join(lines), counterexample={"n": n, "case": label, **info},
                                   checked=checked + [n])
            checked.append(n)
        return Outcome(PROVED, "exact decision (expansion over Q, exact linear algebra)",
                       f"{len(lines)} statements for n = {self.lo}..{min(max_n, self.hi)}",
                       self.text + "\n" + "\n".join(lines[:60]), checked=checked)

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome | None:
        return self.numeric_check(digits, seed) if self.numeric_check else None


def forms(exprs: Sequence[sp.Expr], params: Sequence[sp.Symbol]) -> list[sp.Expr]:
    """The coefficients of each expression as a polynomial in ``params`` ("for all params")."""
    out = []
    for e in exprs:
        e = sp.expand(e)
        if e == 0:
            continue
        if params:
            out += [c for c in sp.Poly(e, *params).coeffs() if c != 0]
        else:
            out.append(e)
    return out


def matrix(rows: Sequence[sp.Expr], unknowns: Sequence[sp.Symbol]) -> list[list[Fraction]]:
    out = []
    for e in rows:
        row = [Fraction(0)] * len(unknowns)
        for term, c in sp.Poly(e, *unknowns).terms():
            if sum(term) != 1:
                raise ValueError(f"condition {e} is not linear homogeneous in the coefficients")
            row[term.index(1)] = Fraction(int(c.p), int(c.q))
        out.append(row)
    return out


def rank(rows: list[list[Fraction]], ncols: int) -> int:
    if not rows:
        return 0
    M = flint.fmpq_mat(len(rows), ncols, [flint.fmpq(x.numerator, x.denominator) for r_ in rows
                                          for x in r_])
    return int(M.rref()[1])


def nullspace(rows: list[list[Fraction]], ncols: int) -> list[list[Fraction]]:
    """A basis of ``{z : rows z = 0}`` (exact Gauss-Jordan over Fractions)."""
    A = [list(r_) for r_ in rows]
    pivots, rr = [], 0
    for col in range(ncols):
        piv = next((q for q in range(rr, len(A)) if A[q][col] != 0), None)
        if piv is None:
            continue
        A[rr], A[piv] = A[piv], A[rr]
        pv = A[rr][col]
        A[rr] = [x / pv for x in A[rr]]
        for q in range(len(A)):
            if q != rr and A[q][col] != 0:
                f = A[q][col]
                A[q] = [x - f * y for x, y in zip(A[q], A[rr], strict=True)]
        pivots.append(col)
        rr += 1
    free = [c for c in range(ncols) if c not in pivots]
    basis = []
    for fc in free:
        z = [Fraction(0)] * ncols
        z[fc] = Fraction(1)
        for q, pc in enumerate(pivots):
            z[pc] = -A[q][fc]
        basis.append(z)
    return basis


@dataclass
class Piece:
    """A polynomial piece: its B-net (symbols) on a simplex."""

    name: str
    simplex: tuple[tuple[Any, ...], ...]
    net: dict[Index, sp.Symbol]


@dataclass
class Case:
    """One instance of an iff: pieces, the two condition families (linear forms), r, label."""

    label: str
    pieces: list[Piece]
    left: list[sp.Expr]
    right: list[sp.Expr]
    r: int
    face_pairs: list[tuple[int, int, list[tuple[Any, ...]]]] = field(default_factory=list)
    #: the right family as ``(fn(ops, params) -> differences, number of params)``, evaluated
    #: numerically with :class:`NumOps` by the numeric check
    right_spec: Any = None

    @property
    def unknowns(self) -> list[sp.Symbol]:
        return [s for pc in self.pieces for s in pc.net.values()]


_CASES: dict[tuple[int, int], list] = {}


def _cases(fn: Callable[[int], list], max_n: int) -> list:
    """The cases of a builder, built once per process (exact and numeric checks share them)."""
    key = (id(fn), max_n)
    if key not in _CASES:
        _CASES[key] = fn(max_n)
    return _CASES[key]


@dataclass
class SameSubspace:
    """``left`` and ``right`` cut out the same subspace (``iff``) or ``left``'s is contained in
    ``right``'s (``only-if``: every right form is in the row space of the left forms)."""

    cases: Callable[[int], list[Case]]
    direction: str
    text: str
    numeric_samples: int = 3

    def prove(self, claim: Any) -> Outcome:
        return Outcome(NA, "fixed instances only: " + self.text)

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        lines, checked = [], []
        for case in _cases(self.cases, max_n):
            unk = case.unknowns
            A, B = matrix(case.left, unk), matrix(case.right, unk)
            ra, rb, rab = rank(A, len(unk)), rank(B, len(unk)), rank(A + B, len(unk))
            ok = rab == ra and (self.direction == "only-if" or rab == rb)
            lines.append(f"{case.label}: {len(unk)} coefficients, rank(left) = {ra}, "
                         f"rank(right) = {rb}, rank(both) = {rab}")
            if not ok:
                src, dst, side = (A, case.right, "left") if rab != ra else (B, case.left, "right")
                for z in nullspace(src, len(unk)):
                    vals = {u: sp.Rational(x.numerator, x.denominator) for u, x in zip(unk, z,
                                                                                       strict=True)}
                    bad = next((e for e in dst if sp.expand(e.subs(vals)) != 0), None)
                    if bad is not None:
                        return Outcome(REFUTED, "exact linear algebra over Q (row spaces)",
                                       f"fails at {case.label}", "\n".join(lines), counterexample={
                                           "case": case.label, "holds": f"all {side} conditions",
                                           "lhs": "0", "rhs": str(sp.expand(bad.subs(vals))),
                                           "coefficients": {str(u): str(v) for u, v in vals.items()
                                                            if v != 0}}, checked=checked)
                return Outcome(FAILED, "exact linear algebra", "no witness", "\n".join(lines))
            checked.append(case.label)
        return Outcome(PROVED, "exact linear algebra over Q: equal row spaces (ranks of the two "
                       "families and of their union agree; python-flint fmpq_mat)" if
                       self.direction == "iff" else "exact linear algebra over Q: every right "
                       "form lies in the row space of the left forms",
                       f"{len(checked)} instances", self.text + "\n" + "\n".join(lines),
                       checked=checked)

    def kernel_spans(self, claim: Any, max_n: int) -> tuple[str, list]:
        """Each case as implications of linear systems (``left = 0 => right = 0``; ``iff``: and
        back), for the kernel's cofactor certificates."""
        from casteljau.strategies.kernel_bridge import directed

        cases = _cases(self.cases, max_n)
        out = [c for case in cases for c in directed(self.direction, {"case": case.label}, case.left,
                                                     case.right, case.unknowns)]
        return f"the {len(cases)} instances built for max_n = {max_n}", out

    @property
    def numeric_check(self) -> Callable[[int, int], NumericOutcome]:
        """The numeric check (its presence tells the engine to run it)."""
        return self._numeric

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        return self._numeric(digits, seed)

    def _numeric(self, digits: int, seed: int) -> NumericOutcome:
        """Exact random elements of each solution space, checked with the mpmath evaluator: the
        C^r side by blossoms at the face vertices (:func:`nsx.smoothness_defect_blossom`), the
        blossom side by derivatives at random face points."""
        rng = random.Random(seed)
        worst, points = mpmath.mpf(0), 0
        with mpmath.workdps(digits):
            for case in _cases(self.cases, 3):
                unk = case.unknowns
                for side, rows in (("left", case.left), ("right", case.right)):
                    if side == "right" and self.direction == "only-if":
                        continue
                    basis = nullspace(matrix(rows, unk), len(unk))
                    for _ in range(self.numeric_samples):
                        z = [Fraction(0)] * len(unk)
                        for vec in basis:
                            cf = Fraction(rng.randint(-9, 9), rng.randint(1, 5))
                            z = [a + cf * b for a, b in zip(z, vec, strict=True)]
                        val = dict(zip(unk, z, strict=True))
                        nets = [{a: val[s] for a, s in pc.net.items()} for pc in case.pieces]
                        if side == "left" and case.right_spec is not None:
                            fn, count = case.right_spec
                            ops = NumOps({pc.name: nt for pc, nt in zip(case.pieces, nets,
                                                                        strict=True)})
                            P = [Fraction(rng.randint(-9, 9), rng.randint(1, 7)) for _ in range(count)]
                            scale = max([mpmath.mpf(1)] + [abs(mpmath.mpf(x.numerator) / x.denominator)
                                                           for x in z])
                            vals = fn(ops, P)
                            worst = max([worst] + [abs(v_) / scale for v_ in vals])
                            points += len(vals)
                        for ia, ib, face in case.face_pairs:
                            pa, pb = case.pieces[ia], case.pieces[ib]
                            if side == "left":
                                err = nsx.smoothness_defect_blossom(nets[ia], pa.simplex, nets[ib],
                                                                    pb.simplex, face, case.r)
                            else:
                                pts = [_face_point(face, rng) for _ in range(2)]
                                err = nsx.smoothness_defect_derivatives(nets[ia], pa.simplex,
                                                                        nets[ib], pb.simplex, pts,
                                                                        case.r)
                            scale = max([mpmath.mpf(1)] + [abs(mpmath.mpf(x.numerator) / x.denominator)
                                                           for x in z])
                            worst = max(worst, err / scale)
                            points += 1
        tol = tolerance(digits)
        return NumericOutcome(ok=bool(worst <= tol and points > 0), digits=digits, max_error=worst,
                              points=points, tolerance=tol,
                              method="mpmath (casteljau.numeric.simplex): smoothness defects")


class NumOps:
    """Numeric evaluation of printed conditions with :mod:`casteljau.numeric.simplex`."""

    def __init__(self, nets: dict[str, dict]) -> None:
        self.nets = nets

    def bl(self, pc: Piece, pts: Sequence[Sequence[Any]]) -> mpmath.mpf:
        return nsx.blossom(self.nets[pc.name], pc.simplex, pts)

    bary = staticmethod(nsx.barycentric)
    bern = staticmethod(nsx.bernstein)


def _face_point(face: Sequence[Sequence[Any]], rng: random.Random) -> list[Fraction]:
    w = [Fraction(rng.randint(1, 9)) for _ in face]
    tot = sum(w)
    return [sum(wi / tot * Fraction(v[q]) for wi, v in zip(w, face, strict=True))
            for q in range(len(face[0]))]


def common_vertices(a: Sequence[Sequence[Any]], b: Sequence[Sequence[Any]]) -> list[tuple]:
    return [tuple(v) for v in a if tuple(v) in {tuple(w) for w in b}]


def multisets(items: Sequence[Any], size: int) -> list[tuple[Any, ...]]:
    return list(combinations_with_replacement(items, size))


__all__ = [
    "Case", "Facts", "Piece", "SameSubspace", "coords", "net", "svolume", "sbary", "sbern",
    "sbform", "sblossom", "sblossom_at", "spoly", "sigma", "monomial_blossom", "dpow",
    "taylor_blossom", "taylor_coeffs", "general_poly", "is_affine", "affine_degree", "is_multiaffine",
    "is_symmetric", "diagonal", "diagonal_injective", "forms", "matrix", "rank", "nullspace",
    "common_vertices", "multisets", "multi_indices", "binom_n",
]
