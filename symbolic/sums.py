"""Finite sums with symbolic bounds over indexed control points, compared coefficient by coefficient.

A side of an identity is a sum of **blocks** ``sum_{z in K} P[a(z)] * T(z)``: ``K`` an integer
polytope in the summation indices (the limits of nested ``Sum`` objects, inner limits may depend
on outer indices), ``a`` affine subscripts of the indexed points, ``T`` a hypergeometric term.
Since the points ``P`` are independent, two sides are equal iff for every subscript the
coefficients agree.  :func:`prove_sum_identity` makes this sound and mechanical:

1. **zero convention / boundary terms**: a block whose term has a zero base ``0^e`` (after a
   substitution such as ``u = 1``) is split on ``e = 0`` / ``e >= 1``; the second part vanishes;
2. **re-indexing**: each block is re-indexed by its subscripts (an affine map with unimodular
   matrix, hence a bijection of the integer points); surplus subscripts become equalities;
   this is the "shift an index", "rename i <-> j" and "k = n - i - j" of the sources;
3. **summation order**: the two polytopes are compared by mutual implication of their
   constraints (verified Farkas certificates) -- swapping two summations is an instance;
4. **coefficients**: the terms are proved equal on the common polytope by
   :func:`~casteljau.symbolic.terms.prove_term_identity`, boundary cases split explicitly.

A split on the parameters alone (``n = 0``) is lifted to a case split of the whole identity.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from .linear import LinearDomain, NotLinear, affine
from .terms import CannotNormalize, Split, TermProof, normalize, prove_term_identity


class SumShapeError(ValueError):
    """A side is not a sum of blocks linear in the indexed points."""


@dataclass
class Block:
    bound: tuple[sp.Symbol, ...]
    domain: LinearDomain  # over bound + params
    base: sp.IndexedBase
    point: tuple[sp.Expr, ...]
    coeff: sp.Expr

    def __str__(self) -> str:
        b = ",".join(map(str, self.bound)) or "-"
        return f"sum[{b} | {self.domain}] {self.base}[{', '.join(map(str, self.point))}] * ({self.coeff})"


@dataclass
class SumProof:
    proved: bool
    steps: list[str] = field(default_factory=list)
    terms: list[TermProof] = field(default_factory=list)
    cases: list[tuple[str, SumProof]] = field(default_factory=list)
    failure: str = ""

    def summary(self, indent: int = 0) -> str:
        pad = "  " * indent
        out = [f"{pad}[{'ok' if self.proved else 'FAIL'}] sum identity"]
        out += [f"{pad}  - {s}" for s in self.steps]
        if self.failure:
            out.append(f"{pad}  ! {self.failure}")
        for t in self.terms:
            out.append(t.summary(indent + 1))
        for label, c in self.cases:
            out.append(f"{pad}  case {label}:")
            out.append(c.summary(indent + 2))
        return "\n".join(out)

    def boundary_cases(self) -> int:
        n = sum(t.count_cases() for t in self.terms)
        return n + sum(c.boundary_cases() for _, c in self.cases)


def _split_indexed(term: sp.Expr, base: sp.IndexedBase | None) -> tuple[sp.Indexed, sp.Expr]:
    factors = sp.Mul.make_args(term)
    idx = [f for f in factors if isinstance(f, sp.Indexed) and (base is None or f.base == base)]
    if len(idx) != 1:
        raise SumShapeError(f"term {term} must contain exactly one indexed point")
    rest = sp.Mul(*[f for f in factors if f is not idx[0]])
    if rest.has(sp.Indexed):
        raise SumShapeError(f"term {term} is not linear in the indexed points")
    return idx[0], rest


def blocks_of(expr: sp.Expr, params: tuple[sp.Symbol, ...], param_domain: LinearDomain,
              base: sp.IndexedBase | None = None) -> list[Block]:
    """The blocks of one side (an ``Add`` of nested ``Sum`` objects and single terms)."""
    out: list[Block] = []
    for term in sp.Add.make_args(expr):
        if term == 0:
            continue
        limits: list[tuple[sp.Symbol, sp.Expr, sp.Expr]] = []
        scale = sp.S.One
        body = term
        while True:
            if isinstance(body, sp.Sum):
                limits = [*limits, *body.limits]
                body = body.function
                continue
            if body.is_Mul:
                sums = [f for f in body.args if isinstance(f, sp.Sum)]
                if len(sums) == 1:
                    scale *= sp.Mul(*[f for f in body.args if f is not sums[0]])
                    body = sums[0]
                    continue
            break
        bound = tuple(v for v, _, _ in limits)
        variables = (*bound, *params)
        ineqs = list(param_domain.ineqs)
        for v, lo, hi in limits:
            ineqs += [v - lo, hi - v]
        dom = LinearDomain(variables, ineqs, list(param_domain.eqs))
        for piece in sp.Add.make_args(sp.expand(scale * body, deep=False, power_base=False,
                                                power_exp=False, mul=True, multinomial=False)):
            ind, coeff = _split_indexed(piece, base)
            out.append(Block(bound, dom, ind.base, tuple(ind.indices), coeff))
    return out


class ParamSplit(Exception):
    def __init__(self, split: Split) -> None:
        super().__init__(str(split))
        self.split = split


def _eliminate(block: Block, h: sp.Expr) -> Block:
    v, val = block.domain.solve_eq(h, prefer=block.bound)
    if v not in block.bound:
        raise ParamSplit(Split(h, 0, "equality on the parameters"))
    bound = tuple(b for b in block.bound if b != v)
    dom = LinearDomain(tuple(x for x in block.domain.variables if x != v),
                       [sp.expand(g.subs(v, val)) for g in block.domain.ineqs],
                       [sp.expand(e.subs(v, val)) for e in block.domain.eqs if sp.expand(e - h) != 0])
    return Block(bound, dom, block.base, tuple(sp.expand(p.subs(v, val)) for p in block.point),
                 block.coeff.subs(v, val))


def specialize(blocks: list[Block], params: tuple[sp.Symbol, ...], cont: tuple[sp.Symbol, ...],
               nonzero: frozenset, factor: bool, steps: list[str]) -> list[Block]:
    """Apply the zero convention: split off the boundary terms and drop vanishing blocks."""
    todo = list(blocks)
    out: list[Block] = []
    guard = 0
    while todo:
        guard += 1
        if guard > 200:
            raise SumShapeError("too many boundary splits")
        b = todo.pop()
        if b.domain.eqs:
            b = _eliminate(b, b.domain.eqs[0])
            todo.append(b)
            continue
        if b.domain.is_empty():
            steps.append(f"empty range dropped: {b}")
            continue
        try:
            nt = normalize(b.coeff, b.domain, cont, nonzero, factor)
        except Split as s:
            if not (s.form.free_symbols & set(b.bound)):
                raise ParamSplit(s) from None
            steps.append(f"boundary split of a block: {s}")
            todo.append(Block(b.bound, b.domain.with_eq(s.form - s.value), b.base, b.point, b.coeff))
            todo.append(Block(b.bound, b.domain.with_ineq(s.form - s.value - 1), b.base, b.point,
                              b.coeff))
            continue
        except CannotNormalize:
            out.append(b)
            continue
        if nt.zero:
            steps.append(f"vanishing block dropped ({'; '.join(nt.conditions[-1:])}): {b}")
            continue
        out.append(b)
    return out


@dataclass
class Canon:
    zvars: tuple[sp.Symbol, ...]
    domain: LinearDomain
    coeff: sp.Expr
    base: sp.IndexedBase


def canonical(block: Block, params: tuple[sp.Symbol, ...]) -> Canon:
    """Re-index a block by its subscripts ``z = point(bound)`` (unimodular, so bijective)."""
    d, k = len(block.point), len(block.bound)
    zvars = tuple(sp.Symbol(f"z{r}", integer=True) for r in range(d))
    try:
        rows = [affine(p, (*block.bound, *params)) for p in block.point]
    except NotLinear as exc:
        raise SumShapeError(f"subscript not affine: {exc}") from exc
    M = sp.Matrix([[row.get(b, 0) for b in block.bound] for row in rows])
    chosen = None
    from itertools import combinations

    for sel in combinations(range(d), k):
        sub = M.extract(list(sel), list(range(k))) if k else sp.Matrix(0, 0, [])
        if k == 0 or sub.det() in (1, -1):
            chosen = sel
            break
    if chosen is None:
        raise SumShapeError(f"subscripts {block.point} are not a unimodular re-indexing")
    sol: dict[sp.Symbol, sp.Expr] = {}
    if k:
        unknowns = list(block.bound)
        eqs = [sp.Eq(zvars[r], block.point[r]) for r in chosen]
        res = sp.solve(eqs, unknowns, dict=True)
        if len(res) != 1:
            raise SumShapeError("re-indexing is not solvable")
        sol = {v: sp.expand(res[0][v]) for v in unknowns}
    extra_eqs = [sp.expand(zvars[r] - block.point[r].subs(sol)) for r in range(d) if r not in chosen]
    dom = LinearDomain((*zvars, *params),
                       [sp.expand(g.subs(sol, simultaneous=True)) for g in block.domain.ineqs],
                       [sp.expand(h.subs(sol, simultaneous=True)) for h in block.domain.eqs]
                       + extra_eqs)
    return Canon(zvars, dom, block.coeff.subs(sol, simultaneous=True), block.base)


def same_domain(a: LinearDomain, b: LinearDomain) -> bool:
    return all(a.implies(g) is not None for g in b.ineqs) and all(
        a.implies_eq(h) for h in b.eqs) and all(b.implies(g) is not None for g in a.ineqs) and all(
        b.implies_eq(h) for h in a.eqs)


def prove_sum_identity(lhs: sp.Expr, rhs: sp.Expr, params: tuple[sp.Symbol, ...],
                       param_domain: LinearDomain, cont: tuple[sp.Symbol, ...],
                       nonzero: frozenset = frozenset(), ideal: sp.GroebnerBasis | None = None,
                       depth: int = 0) -> SumProof:
    """Prove ``lhs == rhs`` (sums of blocks over independent points) for all parameter values."""
    proof = SumProof(False)
    if param_domain.is_empty():
        proof.proved = True
        proof.steps.append("parameter domain empty")
        return proof
    factor = ideal is None
    try:
        lb = specialize(blocks_of(lhs, params, param_domain), params, cont, nonzero, factor,
                        proof.steps)
        rb = specialize(blocks_of(rhs, params, param_domain), params, cont, nonzero, factor,
                        proof.steps)
        lc = [canonical(b, params) for b in lb]
        rc = [canonical(b, params) for b in rb]
    except ParamSplit as ps:
        if depth > 4:
            proof.failure = f"too many parameter splits ({ps})"
            return proof
        s = ps.split
        ok = True
        for label, dom in ((f"{s.form} = {s.value}", param_domain.with_eq(s.form - s.value)),
                           (f"{s.form} >= {s.value + 1}",
                            param_domain.with_ineq(s.form - s.value - 1))):
            if dom.eqs:
                v, val = dom.solve_eq(dom.eqs[0])
                sub_params = tuple(p for p in params if p != v)
                sub_dom = LinearDomain(sub_params, [sp.expand(g.subs(v, val)) for g in dom.ineqs],
                                       [sp.expand(h.subs(v, val)) for h in dom.eqs[1:]])
                sub = prove_sum_identity(lhs.subs(v, val), rhs.subs(v, val), sub_params, sub_dom,
                                         cont, nonzero, ideal, depth + 1)
            else:
                sub = prove_sum_identity(lhs, rhs, params, dom, cont, nonzero, ideal, depth + 1)
            proof.cases.append((label, sub))
            ok = ok and sub.proved
        proof.proved = ok
        return proof
    except (SumShapeError, NotLinear) as exc:
        proof.failure = str(exc)
        return proof
    proof.steps.append(f"{len(lc)} block(s) on the left, {len(rc)} on the right, re-indexed by "
                       "their subscripts")
    unmatched = list(rc)
    for c in lc:
        match = None
        for r in unmatched:
            if r.base == c.base and same_domain(c.domain, r.domain):
                match = r
                break
        if match is None:
            proof.failure = f"no block on the right over the same subscripts as {c.domain}"
            return proof
        unmatched.remove(match)
        proof.steps.append(f"subscript ranges agree: {c.domain}")
        tp = prove_term_identity(c.coeff, match.coeff, c.domain, cont, nonzero, ideal,
                                 prefer=c.zvars)
        proof.terms.append(tp)
        if not tp.proved:
            proof.failure = "coefficients differ or could not be compared"
            return proof
    if unmatched:
        proof.failure = f"{len(unmatched)} block(s) on the right have no counterpart"
        return proof
    proof.proved = True
    return proof
