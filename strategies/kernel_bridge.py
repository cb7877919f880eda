"""Between strategies and the trusted kernel: statements, certificate search, judgements.

Nothing here is trusted.  :func:`statement` reads a claim's strategy into a kernel
:class:`~casteljau.kernel.Statement` (the sides as SymPy trees, read structurally by the
kernel); :func:`search_cover` grows the split tree the kernel asks for (the kernel's own leaf
checks say where to cut) and :func:`search_refutation` looks for a point of a failing cell where
the sides differ.  Whatever these find, only :func:`casteljau.kernel.check` decides.
"""

from __future__ import annotations

import dataclasses
import time
from fractions import Fraction
from typing import Any

import sympy as sp

from casteljau.kernel import Statement, Unsupported, check, from_sympy
from casteljau.kernel import polytope as P
from casteljau.kernel.blocks import Blocks
from casteljau.kernel.check import lin_to_json
from casteljau.kernel.normal import LeafFail, NeedSplit, terms_vanish
from casteljau.kernel.terms import distinct_names
from casteljau.model.claim import IndexRange, Interval, Natural, Positive, Real, Triangle, Weights

MAX_LEAVES = 256
MAX_DEPTH = 16


def _real_domain(dom: Any) -> tuple:
    if isinstance(dom, Interval):
        try:
            lo, hi = sp.Rational(dom.lo), sp.Rational(dom.hi)
        except (TypeError, ValueError):
            return ("region",)
        if lo.is_Rational and hi.is_Rational:
            return ("interval", Fraction(int(lo.p), int(lo.q)), Fraction(int(hi.p), int(hi.q)))
        return ("region",)
    if isinstance(dom, Positive):
        return ("positive",)
    if isinstance(dom, Real):
        return ("real",)
    if isinstance(dom, Weights):
        return ("weights",)
    if isinstance(dom, tuple) and dom[:1] == ("triangle",):
        return dom
    return ("region",)


def _domains_by_name(symbols: dict[Any, Any]) -> dict[str, Any]:
    """Each declared symbol's domain by name; a symbol of a joint region (a tuple key) has the
    region (never its SymPy assumptions alone)."""
    out: dict[str, Any] = {}
    for k, v in symbols.items():
        if isinstance(k, tuple) and len(k) == 2 and isinstance(v, Triangle):
            out.setdefault(str(k[0]), ("triangle", str(k[1])))
            out.setdefault(str(k[1]), ("triangle", str(k[0])))
            continue
        for x in (k if isinstance(k, tuple) else (k,)):
            out.setdefault(str(x), v if not isinstance(k, tuple) else "a joint region")
    return out


def _assumed_domain(sym: Any) -> tuple:
    """A real symbol's domain from its SymPy assumptions (``positive=True``, ``real=True``)."""
    if getattr(sym, "is_positive", None) is True:
        return ("positive",)
    if getattr(sym, "is_real", None) is True:
        return ("real",)
    return ("region",)


def _families(*ts: Any) -> set[str]:
    """The names of the point families a term indexes (``b`` of ``b[j]``)."""
    out: set[str] = set()
    for t in ts:
        if t[0] == "pt":
            out.add(t[1])
        elif t[0] in ("add", "mul"):
            out |= _families(*t[1])
        else:
            out |= _families(*(a for a in t[1:] if isinstance(a, tuple) and a
                               and isinstance(a[0], str)))
    return out


def make_statement(lhs: Any, rhs: Any, ints: tuple, cons: list, symbols: dict[Any, Any],
                   nonzero: tuple = (), relations: tuple = ()) -> Statement:
    """The kernel statement ``lhs == rhs`` for integers ``ints`` with ``cons >= 0`` where every
    ``nonzero`` expression (a hypothesis the claim states) is nonzero and every relation 0."""
    lhs, rhs = sp.sympify(lhs), sp.sympify(rhs)
    distinct_names(lhs, rhs, *map(sp.sympify, (*nonzero, *relations)))
    L, R = from_sympy(lhs), from_sympy(rhs)
    H = tuple(from_sympy(sp.sympify(h)) for h in nonzero)
    Rel = tuple(from_sympy(sp.sympify(r)) for r in relations)
    names = {str(s) for s in ints}
    ints, cons, ranged = tuple(ints), list(cons), set()
    while True:
        # the claim's declared ranges of the statement's integers are part of its statement
        for sym, dom in symbols.items():
            if isinstance(sym, tuple) or str(sym) not in names or str(sym) in ranged:
                continue
            ranged.add(str(sym))
            if isinstance(dom, Natural):
                cons.append(sym - dom.lo)
            elif isinstance(dom, IndexRange):
                cons += [sym - sp.sympify(dom.lo)] + ([] if dom.hi is None else
                                                      [sp.sympify(dom.hi) - sym])
        # an integer symbol a bound mentions is an index of the statement (n in 0 <= i <= n)
        extra = sorted({x for c in cons for x in sp.sympify(c).free_symbols
                        if x.is_integer and str(x) not in names}, key=str)
        if not extra:
            break
        ints = (*extra, *ints)
        names |= {str(x) for x in extra}
    from casteljau.kernel.terms import free

    reals = []
    by_name = _domains_by_name(symbols)
    syms = {str(x): x for e in (lhs, rhs, *map(sp.sympify, (*nonzero, *relations)))
            for x in e.free_symbols}
    for name in sorted(set().union(free(L), free(R), *map(free, H), *map(free, Rel)) - names):
        reals.append((name, _real_domain(by_name[name]) if name in by_name
                      else _assumed_domain(syms.get(name))))
    families = {n for n, d in by_name.items() if isinstance(d, Weights)}
    reals += [(n, ("weights",)) for n in sorted(families & _families(L, R, *H, *Rel))]
    return _pinned(Statement(L, R, tuple(str(s) for s in ints),
                             tuple(from_sympy(sp.sympify(c)) for c in cons), tuple(reals), H, Rel))


def _pinned(st: Statement) -> Statement:
    """``sqrt(k)`` in a statement: a positive real with the relation ``sqrt(k)**2 = k``."""
    from casteljau.kernel.terms import sqrt_relation

    rels = [sqrt_relation(n) for n, _ in st.reals if sqrt_relation(n) is not None]
    if not rels:
        return st
    reals = tuple((n, ("positive",) if sqrt_relation(n) is not None else d) for n, d in st.reals)
    return Statement(st.lhs, st.rhs, st.ints, st.cons, reals, st.hyps,
                     (*st.rels, *(r for r in rels if r not in st.rels)))


def _flat_mul(t: Any) -> list:
    return [g for f in t[1] for g in (_flat_mul(f) if f[0] == "mul" else [f])]


def _same_affine(a: Any, b: Any, ints: frozenset[str]) -> bool:
    from casteljau.kernel import polytope as PP
    from casteljau.kernel.normal import LeafFail, affine

    try:
        d = PP.add(affine(a, ints), PP.scale(affine(b, ints), -1))
    except LeafFail:
        return False
    return not d[0] and d[1] == 0


def _one_minus(base: Any, x: str) -> bool:
    from casteljau.kernel.terms import free

    if free(base) != {x}:
        return False
    from casteljau.kernel.normal import Normalizer

    nz = Normalizer(P.Cell((), ()), {x: ("real",)})
    try:
        p = nz.poly(base)
    except Exception:  # noqa: BLE001 - not a polynomial
        return False
    g = dict(zip(nz.names, nz.ctx.gens(), strict=True))[x]
    return p == 1 - g


def fold_bernstein(t: Any, ints: frozenset[str]) -> Any:
    """The claim language's reading (jaklic2013 (3.4)): ``binomial(m, k) x^k (1-x)^(m-k)`` in a
    product is the Bernstein polynomial ``B(k, m, x)`` (0 outside ``0 <= k <= m``), on kernel
    terms, without evaluating anything."""
    tag = t[0]
    if tag in ("num", "sym"):
        return t
    if tag == "pt":
        return t
    if tag == "add":
        return ("add", tuple(fold_bernstein(a, ints) for a in t[1]))
    if tag in ("sum", "prod"):
        return (tag, fold_bernstein(t[1], ints | {t[2]}), t[2], t[3], t[4])
    if tag == "mul":
        fs = [fold_bernstein(f, ints) for f in _flat_mul(t)]
        changed = True
        while changed:
            changed = False
            for f in fs:
                if f[0] != "binom":
                    continue
                m, k = f[1], f[2]
                mk = ("add", (m, ("mul", (("num", Fraction(-1)), k))))
                for x in sorted({g[1][1] for g in fs if g[0] == "pow" and g[1][0] == "sym"} | {
                        g[1] for g in fs if g[0] == "sym"}):
                    if x in ints:
                        continue
                    used = [f]
                    ok = True
                    for test, want in ((lambda base, x=x: base == ("sym", x), k),
                                       (lambda base, x=x: _one_minus(base, x), mk)):
                        hit = None
                        for g in fs:
                            if any(g is u for u in used):
                                continue
                            base, e = (g[1], g[2]) if g[0] == "pow" else (g, ("num", Fraction(1)))
                            if test(base) and _same_affine(e, want, ints):
                                hit = g
                                break
                        if hit is not None:
                            used.append(hit)
                        elif not _same_affine(want, ("num", Fraction(0)), ints):
                            ok = False
                            break
                    if ok and len(used) > 1:
                        fs = [g for g in fs if not any(g is u for u in used)] + [("bern", k, m, ("sym", x))]
                        changed = True
                        break
                if changed:
                    break
        return ("mul", tuple(fs))
    if tag == "pow":
        return ("pow", fold_bernstein(t[1], ints), t[2])
    if tag == "diff":
        return ("diff", fold_bernstein(t[1], ints), t[2], t[3])
    return t


def statement(claim: Any, strat: Any) -> Statement | None:
    """The kernel statement of a claim whose strategy is an identity the kernel reads."""
    own = getattr(strat, "kernel_statement", None)
    if callable(own):
        return own(claim)
    st = _statement(claim, strat)
    if st is not None and getattr(strat, "kernel_sides", None) is not None:  # a user's claim file
        ints = frozenset(st.ints)
        st = dataclasses.replace(st, lhs=fold_bernstein(st.lhs, ints),
                                 rhs=fold_bernstein(st.rhs, ints))  # hypotheses and all
    return st


def _statement(claim: Any, strat: Any) -> Statement | None:
    from casteljau.strategies.core import PolyIdentity, SumIdentity, TermIdentity

    symbols = getattr(claim, "symbols", {}) or {}
    sides = getattr(strat, "kernel_sides", None)
    try:
        if isinstance(strat, SumIdentity) and type(strat).__name__ in ("SumIdentity", "UserSumIdentity"):
            if strat.relations and (strat.subs or len(strat.relations) != 1):
                return None
            pd = strat._pd()
            hyps = (*strat.nonzero, *((strat.den,) if strat.den is not None else ()))
            st = make_statement(*(sides or (strat.lhs, strat.rhs)), tuple(pd.variables),
                                [*pd.ineqs, *pd.eqs, *(-h for h in pd.eqs)], symbols, hyps,
                                tuple(strat.relations))
            return _substituted(st, strat.subs, symbols) if strat.subs else st
        if isinstance(strat, TermIdentity) and type(strat).__name__ in ("TermIdentity", "UserTermIdentity"):
            if strat.enumerate_indices is not None:
                return None
            d = strat.domain
            return make_statement(*(sides or (strat.lhs, strat.rhs)), tuple(d.variables),
                                  [*d.ineqs, *d.eqs, *(-h for h in d.eqs)], symbols, strat.nonzero)
        if isinstance(strat, PolyIdentity) and type(strat).__name__ in ("PolyIdentity", "UserPolyIdentity"):
            if strat.relations and strat.subs:
                return None
            st = make_statement(*(sides or (strat.lhs, strat.rhs)), (), [], symbols, strat.nonzero,
                                tuple(strat.relations))
            return _substituted(st, strat.subs, symbols) if strat.subs else st
    except (Unsupported, sp.SympifyError, TypeError, ValueError):
        return None
    return None


def _substituted(st: Statement, subs: dict, symbols: dict, left_only: bool = False) -> Statement:
    """The statement with the strategy's substitution carried out on kernel terms (no SymPy)."""
    from casteljau.kernel.normal import subst
    from casteljau.kernel.terms import free

    m = {str(k): from_sympy(sp.sympify(v)) for k, v in subs.items()}
    L = subst(st.lhs, m)
    R = st.rhs if left_only else subst(st.rhs, m)
    H = tuple(subst(h, m) for h in st.hyps)
    names = set(st.ints)
    by_name = _domains_by_name(symbols)
    syms = {str(x): x for v in subs.values() for x in sp.sympify(v).free_symbols}
    old = dict(st.reals)

    def dom(n: str) -> tuple:
        if n in by_name:
            return _real_domain(by_name[n])
        return old[n] if n in old else _assumed_domain(syms.get(n))

    reals = tuple((n, dom(n)) for n in sorted(set().union(free(L), free(R), *map(free, H)) - names))
    return _pinned(Statement(L, R, st.ints, st.cons, reals, H))


# -- search (untrusted) ----------------------------------------------------------------------
class _Budget:
    def __init__(self, seconds: float) -> None:
        self.leaves, self.end = 0, time.perf_counter() + seconds


def _grow(cell: P.Cell, leaf: Any, budget: _Budget, failed: list[P.Cell], depth: int = 0) -> Any:
    if budget.leaves > MAX_LEAVES or time.perf_counter() > budget.end:
        failed.append(cell)
        return None
    try:
        leaf(cell)
        budget.leaves += 1
        return ["leaf"]
    except NeedSplit as s:
        if depth >= MAX_DEPTH:
            failed.append(cell)
            return None
        f = s.form
        below = _grow(cell.meet(P.add(P.scale(f, -1), P.lin(const=-1))), leaf, budget, failed, depth + 1)
        above = _grow(cell.meet(f), leaf, budget, failed, depth + 1)
        if below is None or above is None:
            return None
        return ["split", lin_to_json(f), [below, above]]
    except (LeafFail, Unsupported, ArithmeticError):
        failed.append(cell)
        return None


def search_cover(st: Statement, seconds: float = 60.0) -> tuple[dict[str, Any] | None, list[P.Cell]]:
    """A cover certificate for ``st`` and the cells where none was found: the default virtual
    subscripts first, then, piece by piece, the other orders of its summation indices (a sum
    whose indices are exchanged on the other side)."""
    t0 = time.monotonic()
    blocks = Blocks(st.lhs, st.rhs, st.cell().variables)  # Unsupported: no block structure
    cert, failed = _search_cover(st, seconds, None)
    if cert is not None:
        return cert, failed
    from itertools import permutations, product

    for piece, (names, count) in sorted(blocks.open.items()):
        signed = [["-" * s + x for s, x in zip(signs, c, strict=True)]
                  for c in permutations(names, count) for signs in product((0, 1), repeat=count)]
        for choice in sorted(signed, key=lambda c: sum(x.startswith("-") for x in c)):
            left = seconds - (time.monotonic() - t0)
            if left <= 0:
                return None, failed
            try:
                got, _ = _search_cover(st, min(left, seconds / 4), {piece: list(choice)})
            except (Unsupported, LeafFail):
                continue
            if got is not None:
                return got, []
    return None, failed


def _search_cover(st: Statement, seconds: float, virtual: dict[int, list[str]] | None
                  ) -> tuple[dict[str, Any] | None, list[P.Cell]]:
    from casteljau.kernel.check import index_hyps, outside, real_hyps

    reals = st.real_domains()
    hyps = real_hyps(st, reals)  # the statement's nonzero hypotheses, as the kernel reads them
    excl = index_hyps(st)  # and those on indices: no leaf where one is 0
    base = st.cell()
    blocks = Blocks(st.lhs, st.rhs, base.variables, virtual)
    budget, failed = _Budget(seconds), []
    trees: dict[str, Any] = {}
    for fam in sorted(blocks.families):
        tree = _grow(blocks.family_cell(fam, base),
                     outside(excl, lambda c, f=fam: blocks.leaf(f, c, reals, hyps)), budget, failed)
        if tree is None:
            return None, failed
        trees[fam] = tree
    if blocks.free_terms:
        tree = _grow(base, outside(excl, lambda c: terms_vanish(blocks.free_terms, c, reals, hyps)),
                     budget, failed)
        if tree is None:
            return None, failed
        trees[""] = tree
    return {"kind": "cover", "trees": trees,
            **({"virtual": {str(k): v for k, v in virtual.items()}} if virtual else {})}, []


def search_refutation(st: Statement, cells: list[P.Cell], radius: int = 40, tries: int = 60,
                      seconds: float = 30.0) -> dict[str, Any] | None:
    """A point of one of ``cells`` (restricted to the statement's indices) refuting ``st``."""
    end = time.perf_counter() + seconds
    seen: set[tuple] = set()
    params = st.ints

    def attempt(env: dict[str, int]) -> dict[str, Any] | None:
        key = tuple(env.get(v) for v in params)
        if key in seen or None in key:
            return None
        seen.add(key)
        cert = {"kind": "refute", "point": {v: env[v] for v in params}}
        return cert if check(st, cert).level == "refuted" else None

    for cell in [*cells, st.cell()]:
        box = _window(_project(cell, params), radius)
        if box is None:
            continue
        try:
            for _, env in zip(range(tries), box.points(), strict=False):
                found = attempt(env)
                if found is not None:
                    return found
                if time.perf_counter() > end:
                    return None
        except (P.Unbounded, ArithmeticError, Unsupported):
            continue
    # the statement's own constants (a factor 0**((n - 1000)**2) is 1 at n = 1000 only)
    consts = sorted({s * c + d for c in _constants(st.lhs) | _constants(st.rhs) for s in (1, -1)
                     for d in (-1, 0, 1)},
                    key=abs)[:40]
    base = st.cell()
    import itertools

    for values in itertools.islice(itertools.product(consts, repeat=len(params)), 2000):
        env = dict(zip(params, values, strict=True))
        if base.contains(env):
            found = attempt(env)
            if found is not None:
                return found
        if time.perf_counter() > end:
            break
    return None


def _project(cell: P.Cell, keep: tuple[str, ...]) -> P.Cell:
    """The cell's shadow on the variables ``keep`` (exact elimination of the others)."""
    rows: list | None = list(cell.ineqs)
    for v in cell.variables:
        if v not in keep and rows is not None:
            rows = P.eliminate(rows, v)
    if rows is None:
        return P.Cell(tuple(keep), ())
    return P.Cell(tuple(keep), tuple(rows))


def _constants(t: Any) -> set[int]:
    """The integers written in a term (candidate index values for a refutation)."""
    out: set[int] = set()
    if t[0] == "num":
        if t[1].denominator == 1 and abs(t[1]) <= 10**6:
            out.add(int(t[1]))
        return out
    for a in t[1:]:
        if isinstance(a, tuple) and a and isinstance(a[0], str):
            out |= _constants(a)
        elif isinstance(a, tuple):
            for x in a:
                if isinstance(x, tuple) and x and isinstance(x[0], str):
                    out |= _constants(x)
    return out


def _window(cell: P.Cell, radius: int) -> P.Cell | None:
    """The cell cut to a window of ``radius`` points per variable, placed at the cell's own
    bounds (``n >= 200`` is searched from 200 on, not around 0)."""
    box = cell
    for v in cell.variables:
        try:
            lo, hi = box.bounds(v, list(box.ineqs))
        except P.Unbounded:
            lo = hi = None
            try:  # one side may still be bounded
                lo = box.meet(P.lin({v: -1}, 10**9)).bounds(v, list(box.ineqs) + [P.lin({v: -1}, 10**9)])[0]
            except P.Unbounded:
                pass
            try:
                hi = box.meet(P.lin({v: 1}, 10**9)).bounds(v, list(box.ineqs) + [P.lin({v: 1}, 10**9)])[1]
            except P.Unbounded:
                pass
            if lo is not None and lo <= -10**9:
                lo = None
            if hi is not None and hi >= 10**9:
                hi = None
        if lo is not None and hi is not None and lo > hi:
            return None
        if lo is None and hi is None:
            lo, hi = -radius, radius
        elif lo is None:
            lo = hi - 2 * radius
        elif hi is None or hi > lo + 2 * radius:
            hi = lo + 2 * radius
        box = box.meet(P.lin({v: 1}, -lo), P.lin({v: -1}, hi))
    return box


def to_json_term(e: Any) -> Any:
    """A SymPy expression as a kernel term in JSON (for certificates built by the search)."""
    from casteljau.kernel.terms import to_json

    return to_json(from_sympy(sp.sympify(e)))


def search_ideal(st: Statement) -> dict[str, Any] | None:
    """Cofactors ``c_k`` with ``lhs - rhs = sum c_k r_k`` (division of the numerator by the
    relations' numerators, SymPy's ``reduced`` in a few monomial orders); None if not found."""
    from casteljau.kernel.evaluate import Evaluator
    from casteljau.kernel.terms import to_json

    ev = Evaluator(st.real_domains(), st.hyps)
    L, R, *rs = ev.values([st.lhs, st.rhs, *st.rels], {})
    if any("[" in x for x in ev.names):
        return None
    gens = sp.symbols(ev.names)

    def expr(p: Any) -> sp.Expr:
        return sp.Poly.from_dict({tuple(int(e) for e in m): sp.Rational(int(c.p), int(c.q))
                                  for m, c in p.to_dict().items()}, *gens).as_expr()

    N, D = expr(L.num * R.den - R.num * L.den), expr(L.den * R.den)
    rn = [expr(r.num) for r in rs]
    found = None
    for order in ("grevlex", "lex", "grlex"):
        q, rem = sp.reduced(N, rn, *gens, order=order)
        if rem == 0:
            found = q
            break
    if found is None:
        found = _cofactors_by_degree(N, rn, gens)
    if found is None:
        return None
    return {"kind": "ideal", "cofactors": [to_json(from_sympy(sp.Mul(
        qk * expr(r.den), sp.Pow(D, -1, evaluate=False), evaluate=False)))
        for qk, r in zip(found, rs, strict=True)]}


def _cofactors_by_degree(N: sp.Expr, rels: list[sp.Expr], gens: tuple, slack: int = 2,
                         max_unknowns: int = 600) -> list[sp.Expr] | None:
    """``N = sum c_k r_k`` with unknown polynomial cofactors of bounded degree: linear algebra
    over Q on the coefficients (the search; the kernel checks the result)."""
    from itertools import combinations_with_replacement

    dN = sp.Poly(N, *gens).total_degree()
    for extra in range(slack + 1):
        unknowns, cofs = [], []
        for k, r in enumerate(rels):
            d = max(dN - sp.Poly(r, *gens).total_degree(), 0) + extra
            mons = [sp.Mul(*c) for deg in range(d + 1) for c in combinations_with_replacement(gens, deg)]
            cs = sp.symbols(f"c{k}_0:{len(mons)}")
            unknowns += cs
            cofs.append(sum((c * m for c, m in zip(cs, mons, strict=True)), sp.Integer(0)))
        if len(unknowns) > max_unknowns:
            return None
        eqs = sp.Poly(sp.expand(sum((c * r for c, r in zip(cofs, rels, strict=True)),
                                    sp.Integer(0)) - N), *gens).coeffs()
        sol = sp.linsolve(eqs, unknowns)
        if sol:
            (vals,) = sol
            zero = dict.fromkeys(unknowns, 0)
            sub = {u: v.subs(zero) for u, v in zip(unknowns, vals, strict=True)}
            return [sp.expand(c.subs(sub)) for c in cofs]
    return None


def general(st: Statement, seconds: float = 60.0, cofactors: list | None = None,
            hint: Any = None, induct: int = 0) -> tuple[dict[str, Any] | None, Any]:
    """(certificate, judgement) of the kernel's general route for ``st``; relations with index
    symbols need the ``cofactors`` (SymPy, from the strategy's search): the difference is then
    proved like any statement.  ``hint(st, seconds)`` is a strategy's own certificate search
    (e.g. a telescoping one from the author's ``G``), tried first.  Where no cover is found, an
    induction on the degree (:mod:`.induction`; ``induct`` is the depth of nested ones)."""
    if hint is not None:
        try:
            cert = hint(st, seconds)
        except (Unsupported, LeafFail):
            cert = None
        if cert is not None:
            j = check(st, cert)
            if j.proved:
                return cert, j
    if st.rels and st.ints:
        from casteljau.kernel.check import fail, reduced

        if cofactors is None and len(st.rels) == 1:
            # one relation r = s - 1 (u + v + w = 1): a side times s is the other side; the
            # cofactor is -lhs (lhs s = rhs) or rhs (lhs = rhs s)
            for c in (("mul", (("num", Fraction(-1)), st.lhs)), st.rhs):
                then, _ = general(reduced(st, [c]), seconds / 2)
                if then is not None:
                    from casteljau.kernel.terms import to_json

                    cert = {"kind": "ideal", "cofactors": [to_json(c)], "then": then}
                    return cert, check(st, cert)
            return None, fail("relations with index symbols: no cofactor found")
        if cofactors is None:
            return None, fail("relations with index symbols and no cofactors")
        cs = [from_sympy(sp.sympify(c)) for c in cofactors]
        then, _ = general(reduced(st, cs), seconds)
        if then is None:
            return None, fail("no certificate for lhs - sum c_k r_k = rhs")
        from casteljau.kernel.terms import to_json

        cert = {"kind": "ideal", "cofactors": [to_json(c) for c in cs], "then": then}
        return cert, check(st, cert)
    if st.rels:
        from casteljau.kernel.check import fail

        try:
            cert = search_ideal(st)
        except Exception as exc:  # noqa: BLE001 - a failed search is no certificate
            return None, fail(f"no ideal certificate found: {type(exc).__name__}: {exc}")
        if cert is None:
            return None, fail("no cofactor representation found")
        return cert, check(st, cert)
    if not st.ints:
        cert = {"kind": "exact"}
        return cert, check(st, cert)
    try:
        cert, failed = search_cover(st, seconds)
    except (Unsupported, LeafFail) as exc:
        cert, failed = None, []
        why = str(exc)
    else:
        why = "no cover certificate found"
    if cert is not None:
        j = check(st, cert)
        if j.proved:
            return cert, j
        why = j.detail
    else:
        got = _peeled_cover(st, seconds)
        if got is not None:
            return got
        from casteljau.strategies.induction import induction_certificate

        ind = induction_certificate(st, min(seconds / 2, 30.0), induct)
        if ind is not None:
            return ind, check(st, ind)
    try:
        cells = failed or [st.cell()]
        ref = search_refutation(st, cells)
    except (Unsupported, LeafFail):
        ref = None
    if ref is not None:
        return ref, check(st, ref)
    from casteljau.kernel.check import fail

    return None, fail(why)


def _end_at(var: str, body: Any) -> str:
    """Which end of a sum over ``var`` to split off: where a Bernstein polynomial of the index is
    taken at 0 only its first term can be nonzero, at 1 only its last."""
    from casteljau.kernel.terms import free

    found: list[str] = []

    def walk(t: Any) -> None:
        if t[0] == "bern" and t[3] in (("num", Fraction(0)), ("num", Fraction(1))) and \
                var in free(t[1]):
            found.append("first" if t[3][1] == 0 else "last")
        kids = t[1] if t[0] in ("add", "mul") else t[2] if t[0] == "pt" else \
            [a for a in t[1:] if isinstance(a, tuple) and a and isinstance(a[0], str)]
        for a in kids:
            walk(a)

    walk(body)
    return found[0] if len(set(found)) == 1 else "none"


def telescope_certificate(st: Statement, G: Any, seconds: float) -> dict[str, Any] | None:
    """A telescoping certificate from the hint ``G`` (SymPy): covers of its two statements."""
    from casteljau.kernel import telescoped

    g = from_sympy(sp.sympify(G))
    certs = []
    for part in telescoped(st, g):
        cover, _ = search_cover(part, seconds / 2)
        if cover is None:
            return None
        certs.append(cover)
    from casteljau.kernel.terms import to_json

    return {"kind": "telescope", "G": to_json(g), "step": certs[0], "ends": certs[1]}


def _peeled_cover(st: Statement, seconds: float, choose: Any = _end_at
                  ) -> tuple[dict[str, Any], Any] | None:
    """A cover of ``st`` with sums split at an end: by default those of Bernstein polynomials at
    0 or 1 at that end; ``choose`` is a list of ends (pre-order) or a function of a sum."""
    from casteljau.kernel import peeled

    try:
        st2, ends = peeled(st, choose)
        if set(ends) <= {"none"}:
            return None
        cover, _ = search_cover(st2, seconds)
    except (Unsupported, LeafFail):
        return None
    if cover is None:
        return None
    cert = {"kind": "peel", "ends": ends, "then": cover}
    j = check(st, cert)
    return (cert, j) if j.proved else None


# -- implications of linear systems: explicit cofactors (the search; the kernel checks them) ------
def linear_cofactors(left: list, right: list, unknowns: list) -> list[list[sp.Expr]] | None:
    """For each form ``R_k`` of ``right``, coefficients ``c_l`` free of the unknowns (rational
    functions of the other symbols) with ``R_k = sum_l c_l L_l`` identically; None if some
    ``R_k`` is not in the span.  Forms are affine in ``unknowns`` (each ``== 0``)."""
    from sympy.polys.matrices import DomainMatrix

    forms = [sp.expand(f) for f in (*left, *right)]
    A, b = sp.linear_eq_to_matrix(forms, list(unknowns))  # raises for a nonlinear form
    rows = A.row_join(-b)
    M = DomainMatrix.from_Matrix(rows.T).to_field()  # columns: the left forms, then the right
    red, pivots = M.rref()
    nl = len(left)
    if any(p >= nl for p in pivots):
        return None
    red = red.to_Matrix()
    out = []
    for k in range(len(right)):
        c = [sp.S.Zero] * nl
        for row, col in enumerate(pivots):
            c[col] = sp.factor(red[row, nl + k])
        out.append(c)
    return out


def directed(direction: str, at: dict[str, Any], left: list, right: list, unknowns: list,
             hyps: tuple = ()) -> list[tuple]:
    """The cases of :func:`span_parts` for ``left => right`` (``only-if``), ``right => left``
    (``if``) or both (``iff``)."""
    out = []
    if direction in ("only-if", "iff"):
        out.append((at, left, right, unknowns, hyps))
    if direction in ("if", "iff"):
        out.append(({**at, "direction": "<="}, right, left, unknowns, hyps))
    return out


def span_parts(cases: list, symbols: dict[Any, Any]) -> list[dict[str, Any]] | None:
    """Kernel parts (statement, certificate) for implications of linear systems: each case is
    ``(at, L, R, unknowns, hyps)`` with ``L = 0 => R = 0`` claimed, stated as ``sum_k y_k R_k = 0``
    for all real ``y_k`` (equivalent: every ``R_k = 0``) under the relations ``L``, with the
    cofactors ``sum_k y_k c_kl`` (an ``ideal`` certificate), or as an exact identity when ``L`` is
    empty.  None if a cofactor is not found."""
    parts = []
    for at, L, R, unk, hyps in cases:  # every form as given: the kernel judges its definedness
        if not R:
            continue
        cof = linear_cofactors(L, R, unk) if L else [[] for _ in R]
        if cof is None:
            return None
        taken = {str(x) for e in (*L, *R, *hyps) for x in sp.sympify(e).free_symbols}
        ys = [sp.Symbol(f"y{k}", real=True) for k in range(len(R) + len(taken))
              if f"y{k}" not in taken][:len(R)]
        lhs = sp.Add(*[y * r for y, r in zip(ys, R, strict=True)])
        st = make_statement(lhs, sp.S.Zero, (), [], symbols, tuple(hyps), tuple(L))
        cert = {"kind": "ideal", "cofactors": [to_json_term(sp.Add(*[y * c[l] for y, c in zip(
            ys, cof, strict=True)])) for l in range(len(L))]} if L else {"kind": "exact"}
        parts.append({"at": at, "statement": st.to_json(), "cert": cert})
    return parts or None
