"""``casteljau selftest``: mutation testing of the proofs (issue 9, "Rigour").

For every claim whose verdict is ``PROVED_GENERAL`` or ``PROVED_FIXED`` (the originals are run
first with the same small :class:`Config`), the statement **as encoded in its strategy** -- the
strategy dataclass fields holding SymPy expressions (``lhs``, ``rhs``, ``summand``, ``expr``,
``exprs``, ``forms``, ``F``, ``G`` of an inclusion, ``subs``, the sums' bounds ...), nested
strategies (``AllOf``, ``Argued``, ``SetEquality``, ``AtDegree``, ``MapsInto``) included -- is
mutated at one place, deterministically (seeded by the claim id):

========== ===============================================================================
``sign``   flip the sign of one term of a sum (or of the whole side)
``index``  shift one occurrence of an integer index / degree symbol by +1
``binom``  change one argument of a binomial coefficient (``C``, ``binom``) or ``bern`` by 1
``scale``  multiply one term (one coefficient) by 2
``bound``  move one summation bound by one (``lo + 1`` or ``hi - 1``)
``drop``   drop one term of a sum (e.g. a boundary term)
========== ===============================================================================

Each mutant is a copy of the claim with the mutated strategy (``dataclasses.replace``) and the
id ``<id>~m<k>``; it runs through the engine (:func:`casteljau.runner.engine.run_claims`, worker
processes, per-claim timeout) and is classified

* ``KILLED``: ``REFUTED`` or ``CONFLICT`` -- some method saw it false;
* ``SURVIVED``: still ``PROVED_GENERAL`` / ``PROVED_FIXED``;
* ``OTHER``: ``NUMERIC_ONLY``, ``UNKNOWN``, ``TIMEOUT``, ``ERROR`` -- not killed, counted apart.

**The numeric encoding is not mutated.**  ``claim.numeric`` is a Python callable written with
:mod:`casteljau.numeric`; it cannot be mutated like a SymPy tree, so a mutant's numeric check
still evaluates the ORIGINAL (true) formula and agrees.  A false mutant whose exact check finds a
counterexample therefore gets ``CONFLICT`` ("exact counterexample, but the numeric check
agrees"), which counts as killed; the numeric method itself is not exercised by this self-test.

Every survivor is decided: the mutated statement is evaluated **independently of the engine's
provers** -- plain SymPy expansion (:func:`casteljau.symbolic.exact.evaluate_sympy`, not
python-flint), at integer parameters up to ``check_n`` and seeded exact rational points other
than the engine's -- and, for an identity owned by the top-level strategy, the engine is asked to
prove ``field_original == field_mutant`` with the same strategy class.  A survivor that is true at
every fixed value is ``equivalent`` (for an inequality: "still true"); one that is false somewhere
is a **non-equivalent survivor: a soundness bug**, listed loudly with the counterexample; one that
neither check can decide is ``undecided``.  Kill rate = killed / (mutants - equivalent).

"Equivalent" is evidence, not a proof, unless the engine's own equivalence claim is proved (the
``engine`` entry of the JSON): the fixed-value checks are exact but finite (integer parameters up
to ``check_n``; sampled points for inequalities and maps, where "equivalent" means "the mutated
statement is still true"; vertex enumeration for a :class:`LinearFact` on a bounded region).
Claims whose statement lives only in Python callables (``PerDegree``, ``BlossomFixed``,
``PairCheck``, ``Deduction`` ...) have nothing to mutate and are counted as "not mutable".
``Claim.statement`` (what the report prints) is not mutated: only what the engine checks.
"""

from __future__ import annotations

import argparse
import dataclasses
import enum
import itertools
import json
import random
import sys
import time
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

import sympy as sp

from casteljau.model.claim import Claim, Verdict
from casteljau.runner.engine import Config, run_claims

PROVED = (Verdict.PROVED_GENERAL.value, Verdict.PROVED_FIXED.value)
KILLING = (Verdict.REFUTED.value, Verdict.CONFLICT.value)
OPS = ("sign", "index", "binom", "scale", "bound", "drop")


class Fate(enum.StrEnum):
    """What the engine made of a mutant."""

    KILLED = "KILLED"  # REFUTED or CONFLICT: some method saw it false
    SURVIVED = "SURVIVED"  # still PROVED_GENERAL / PROVED_FIXED
    OTHER = "OTHER"  # NUMERIC_ONLY, UNKNOWN, TIMEOUT, ERROR


class Equivalence(enum.StrEnum):
    """The independent decision on a survivor."""

    EQUIVALENT = "equivalent"
    NON_EQUIVALENT = "NON-EQUIVALENT"  # a soundness bug
    UNDECIDED = "undecided"

#: dataclass fields that hold the statement of a strategy (recursed into); the others are
#: proof hints, domains or knobs (``cont``, ``params``, ``domain``, ``relations`` ...), or
#: certificates (``Telescoping.G``, ``Squares.terms``, the maps of inclusion pieces), not mutated
STATEMENT_FIELDS: dict[str, tuple[str, ...]] = {
    "SumIdentity": ("lhs", "rhs", "subs"),
    "TermIdentity": ("lhs", "rhs"),
    "PolyIdentity": ("lhs", "rhs", "subs"),
    "Telescoping": ("summand", "lo", "hi", "rhs"),
    "Nonnegative": ("exprs", "subs"),
    "IndexInequality": ("forms",),
    "Sign": ("expr", "subs"),
    "Squares": ("expr",),
    "Definition": ("expr",),
    "LinearFact": ("hypotheses", "conclusions"),
    "LinearSolve": ("equations", "solution"),
    "MapsInto": ("pieces",),
    "Piece": ("value",),
    "Inclusion": ("F", "G"),
    "CurveInclusion": ("F", "G"),
    "SetEquality": ("forward", "backward"),
    "AtDegree": ("inclusions",),
    "AllOf": ("parts",),
    "Argued": ("proof", "check"),
    "Deduction": (),
}
#: dataclasses that are parts of a statement, decided with the strategy that holds them
PARTS = ("Piece",)
#: the lhs/rhs pairs whose survivors the engine itself can compare (``field_orig == field_mut``)
ENGINE_EQUIV = ("SumIdentity", "TermIdentity", "PolyIdentity")

Path = tuple[Any, ...]  # ("f", name) | ("t", index) | ("d", key) steps from the strategy


# -- slots: where a strategy holds SymPy expressions ------------------------------------------
def slots(obj: Any, path: Path = ()) -> Iterator[tuple[Path, sp.Basic]]:
    """Every SymPy expression of the statement fields of ``obj`` with its path."""
    if isinstance(obj, sp.Basic):
        yield path, obj
    elif dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        names = STATEMENT_FIELDS.get(type(obj).__name__)
        if names is None:  # an unknown strategy: its SymPy fields, minus the usual knobs
            names = tuple(f.name for f in dataclasses.fields(obj) if isinstance(
                getattr(obj, f.name), (sp.Basic, tuple, dict)) and f.name not in _KNOBS)
        for name in names:
            yield from slots(getattr(obj, name), (*path, ("f", name)))
    elif isinstance(obj, (tuple, list)):
        for k, item in enumerate(obj):
            yield from slots(item, (*path, ("t", k)))
    elif isinstance(obj, dict):
        for key, val in obj.items():
            yield from slots(val, (*path, ("d", key)))


_KNOBS = {"cont", "params", "param_domain", "domain", "nonzero", "relations", "param",
          "param_den", "degenerate", "positive", "variables", "constraints", "unknowns", "var"}


def get_at(obj: Any, path: Path) -> Any:
    for kind, key in path:
        obj = getattr(obj, key) if kind == "f" else obj[key]
    return obj


def set_at(obj: Any, path: Path, new: Any) -> Any:
    """A copy of ``obj`` with the value at ``path`` replaced (``dataclasses.replace`` on the way)."""
    if not path:
        return new
    (kind, key), rest = path[0], path[1:]
    if kind == "f":
        return dataclasses.replace(obj, **{key: set_at(getattr(obj, key), rest, new)})
    if kind == "t":
        items = list(obj)
        items[key] = set_at(items[key], rest, new)
        return type(obj)(items) if isinstance(obj, list) else tuple(items)
    out = dict(obj)
    out[key] = set_at(out[key], rest, new)
    return out


def path_text(path: Path) -> str:
    out = ""
    for kind, key in path:
        out += f".{key}" if kind == "f" else f"[{key}]" if kind == "t" else f"[{key}]"
    return out.lstrip(".")


def owner_of(strategy: Any, path: Path) -> tuple[Any, Path, str]:
    """The innermost dataclass on ``path``, its own path, and the field name below it."""
    best, best_path, fname = strategy, (), path[0][1] if path else ""
    obj = strategy
    for k, (kind, key) in enumerate(path):
        if dataclasses.is_dataclass(obj) and not isinstance(obj, type) and kind == "f" and (
                type(obj).__name__ not in PARTS):
            best, best_path, fname = obj, path[:k], key
        obj = getattr(obj, key) if kind == "f" else obj[key]
    return best, best_path, fname


# -- mutation operators on SymPy trees -------------------------------------------------------
@dataclass(frozen=True)
class Site:
    """One place in an expression: its path of ``args`` indices and the node there."""

    path: tuple[int, ...]
    node: sp.Basic
    in_limits: bool  # inside a summation's limits (variable, bounds)
    index_ctx: bool  # inside an exponent, a subscript, a binomial or factorial argument


def _is_binomial(e: sp.Basic) -> bool:
    from casteljau.symbolic.functions import Binomial

    return isinstance(e, (Binomial, sp.binomial))


def _is_bern(e: sp.Basic) -> bool:
    from casteljau.symbolic.functions import bern

    return isinstance(e, bern)


def sites(expr: sp.Basic) -> list[Site]:
    out: list[Site] = []

    def walk(e: sp.Basic, path: tuple[int, ...], lim: bool, idx: bool) -> None:
        out.append(Site(path, e, lim, idx))
        if isinstance(e, (sp.IndexedBase, sp.Symbol, sp.Number)):
            return
        for k, a in enumerate(e.args):
            a_lim = lim or (isinstance(e, (sp.Sum, sp.Product)) and k >= 1)
            a_idx = idx or (isinstance(e, sp.Pow) and k == 1) or isinstance(e, sp.Indexed) \
                or _is_binomial(e) or isinstance(e, sp.factorial) or (_is_bern(e) and k < 2)
            if isinstance(e, sp.Indexed) and k == 0:
                continue  # the base of P[i, j]
            walk(a, (*path, k), a_lim, a_idx)

    walk(sp.sympify(expr), (), False, False)
    return out


def replace_at(expr: sp.Basic, path: tuple[int, ...], new: sp.Basic) -> sp.Basic:
    if not path:
        return new
    args = list(expr.args)
    args[path[0]] = replace_at(args[path[0]], path[1:], new)
    return expr.func(*args)


def _is_index_symbol(e: sp.Basic) -> bool:
    return isinstance(e, sp.Symbol) and bool(e.is_integer)


def candidates(expr: sp.Basic, op: str) -> list[tuple[str, sp.Basic]]:
    """All mutants of ``expr`` by ``op``: ``(description, mutated expression)``."""
    expr = sp.sympify(expr)
    out: list[tuple[str, sp.Basic]] = []
    all_sites = sites(expr)
    if op in ("sign", "scale", "drop"):
        for st in all_sites:
            if st.in_limits or not isinstance(st.node, sp.Add):
                continue
            if op == "scale" and st.index_ctx:
                continue
            args = list(st.node.args)
            for k, a in enumerate(args):
                if op == "sign":
                    new_args = [*args[:k], -a, *args[k + 1:]]
                    what = f"flip the sign of the term {a} in {st.node}"
                elif op == "scale":
                    new_args = [*args[:k], 2 * a, *args[k + 1:]]
                    what = f"scale the term {a} of {st.node} by 2"
                else:
                    new_args = [*args[:k], *args[k + 1:]]
                    what = f"drop the term {a} of {st.node}"
                out.append((what, replace_at(expr, st.path, sp.Add(*new_args))))
        if op == "sign" and not isinstance(expr, sp.Add) and expr != 0:
            out.append((f"negate the whole expression {_short(expr, 60)}", -expr))
        if op == "scale" and not isinstance(expr, sp.Add) and expr != 0:
            out.append((f"scale the whole expression {_short(expr, 60)} by 2", 2 * expr))
    elif op == "index":
        for st in all_sites:
            if st.in_limits or not _is_index_symbol(st.node):
                continue
            out.append((f"shift {st.node} -> {st.node} + 1 at one occurrence (position "
                        f"{'.'.join(map(str, st.path)) or 'root'})",
                        replace_at(expr, st.path, st.node + 1)))
    elif op == "binom":
        for st in all_sites:
            if st.in_limits or not (_is_binomial(st.node) or _is_bern(st.node)):
                continue
            for k in (0, 1):
                for d in (1, -1):
                    arg = st.node.args[k]
                    new = st.node.func(*[*st.node.args[:k], arg + d, *st.node.args[k + 1:]])
                    out.append((f"argument {k + 1} of {st.node} -> {arg + d}",
                                replace_at(expr, st.path, new)))
    elif op == "bound":
        for st in all_sites:
            if not isinstance(st.node, sp.Sum):
                continue
            body, limits = st.node.function, list(st.node.limits)
            for k, (var, lo, hi) in enumerate(limits):
                for which, lim in (("lower", (var, lo + 1, hi)), ("upper", (var, lo, hi - 1))):
                    new_limits = [*limits[:k], lim, *limits[k + 1:]]
                    out.append((f"move the {which} bound of {var}: ({var}, {lo}, {hi}) -> "
                                f"({', '.join(map(str, lim))})",
                                replace_at(expr, st.path, sp.Sum(body, *new_limits))))
    return [(w, e) for w, e in out if e != expr]


def _short(e: Any, width: int = 90) -> str:
    s = str(e)
    return s if len(s) <= width else s[:width - 3] + "..."


# -- mutants of a claim ------------------------------------------------------------------------
@dataclass
class Mutant:
    claim: Claim
    original: Claim
    op: str
    path: Path
    what: str
    before: sp.Basic
    after: sp.Basic


def _telescoping_bounds(strategy: Any, path: Path, expr: sp.Basic) -> list[tuple[str, sp.Basic]]:
    """``bound`` on a Telescoping's ``lo`` / ``hi`` field (the sum is not a SymPy ``Sum``)."""
    owner, _, fname = owner_of(strategy, path)
    if type(owner).__name__ != "Telescoping" or fname not in ("lo", "hi"):
        return []
    new = expr + 1 if fname == "lo" else expr - 1
    return [(f"move the {'lower' if fname == 'lo' else 'upper'} bound {expr} -> {new}", new)]


def mutants(claim: Claim, per_claim: int = 6, seed: int = 20070310,
            ops: tuple[str, ...] = OPS) -> list[Mutant]:
    """Up to ``per_claim`` mutants of ``claim``, as many operator kinds as apply (seeded)."""
    rng = random.Random(f"{seed}:selftest:{claim.id}")
    strat = claim.strategy
    pool: dict[str, list[tuple[Path, str, sp.Basic, sp.Basic]]] = {op: [] for op in ops}
    for path, expr in slots(strat):
        owner, _, fname = owner_of(strat, path)
        for op in ops:
            if type(owner).__name__ == "Telescoping" and fname in ("lo", "hi"):
                cands = _telescoping_bounds(strat, path, expr) if op == "bound" else []
            else:
                cands = candidates(expr, op)
            pool[op] += [(path, w, expr, e) for w, e in cands]
    for op in ops:
        rng.shuffle(pool[op])
    chosen: list[tuple[str, Path, str, sp.Basic, sp.Basic]] = []
    seen: set[str] = set()
    while len(chosen) < per_claim and any(pool.values()):
        for op in ops:  # round robin over the kinds that apply
            if len(chosen) >= per_claim:
                break
            while pool[op]:
                path, what, before, after = pool[op].pop()
                new_strat = set_at(strat, path, after)
                key = _canon(new_strat)
                if key in seen or key == _canon(strat):
                    continue
                seen.add(key)
                chosen.append((op, path, what, before, after))
                break
    out = []
    for k, (op, path, what, before, after) in enumerate(chosen, 1):
        new_strat = set_at(strat, path, after)
        mc = dataclasses.replace(claim, id=f"{claim.id}~m{k}", strategy=new_strat,
                                 extra={**claim.extra, "mutation": {"op": op, "where": path_text(
                                     path), "what": what}})
        out.append(Mutant(mc, claim, op, path, what, before, after))
    return out


def _canon(strategy: Any) -> str:
    from casteljau.model.claim import canonical_text as canon

    return canon(strategy)


# -- independent fixed-value check of a survivor --------------------------------------------
def _rat(rng: random.Random, lo: int = 1, hi: int = 88, den: int = 89) -> sp.Rational:
    return sp.Rational(rng.randint(lo, hi), den)


def _expand(expr: Any, env: dict[sp.Symbol, int]) -> sp.Expr:
    """Plain SymPy expansion at integer parameters (sums unrolled, bern unfolded, d/dx done)."""
    from casteljau.symbolic.exact import evaluate_sympy
    from casteljau.symbolic.functions import unfold

    e = sp.sympify(expr)
    if e.has(sp.Derivative):
        e = unfold(e.xreplace({k: sp.Integer(v) for k, v in env.items()})).doit()
    return evaluate_sympy(e, env)


def _values(expr: sp.Expr, rng: random.Random, fixed: dict | None = None) -> dict:
    """Random exact values for the free symbols and indexed points of an expanded expression."""
    vals = dict(fixed or {})
    for a in sorted(expr.atoms(sp.Indexed), key=str):
        vals.setdefault(a, sp.Rational(rng.randint(-60, 60), rng.randint(1, 30)))
    for s in sorted(expr.free_symbols, key=str):
        if isinstance(s, sp.Symbol) and s not in vals:
            vals[s] = _rat(rng)
    return vals


def _equal_at(a: sp.Expr, b: sp.Expr, rng: random.Random, tries: int = 6,
              fixed: dict | None = None) -> tuple[bool | None, dict | None]:
    diff = sp.expand(a - b)
    if diff == 0:
        return True, None
    for _ in range(tries):
        vals = _values(diff, rng, fixed)
        val = sp.together(diff.xreplace(vals))
        if val.has(sp.zoo, sp.nan, sp.oo):
            continue
        if not val.is_Rational:
            val = sp.nsimplify(sp.radsimp(val))
            if not val.is_Rational:
                return None, None
        if val != 0:
            return False, {str(k): str(v) for k, v in vals.items() if not isinstance(k, sp.Indexed)}
    # a difference that expands to a nonzero polynomial is nonzero somewhere
    num = sp.expand(sp.fraction(sp.together(diff))[0])
    if num == 0:
        return True, None
    return False, {"note": "difference is a nonzero rational function"}


def _param_envs(owner: Any, check_n: int) -> list[dict[sp.Symbol, int]]:
    from casteljau.strategies.core import N, index_points, naturals

    grid = getattr(owner, "grid", None)
    params = getattr(owner, "params", (N,))
    if grid == "domain":
        return index_points(owner.param_domain or naturals(*params), check_n)
    if callable(grid):
        return grid(check_n)
    lo = getattr(owner, "min_n", 0)
    return [{p: nn for p in params} for nn in range(lo, check_n + 1)]


def truth_check(owner: Any, claim: Claim, rng: random.Random, check_n: int = 6
                ) -> tuple[str, str, dict | None]:
    """Is the statement encoded by ``owner`` (a strategy, possibly nested) true?

    Returns ``(status, how, counterexample)`` with status ``true`` (at every fixed value
    tried), ``false`` or ``undecided``; uses plain SymPy, none of the engine's provers.
    """
    from casteljau.strategies.core import index_points
    from casteljau.strategies.rational import exact_point

    name = type(owner).__name__
    try:
        if name == "SumIdentity":
            if owner.relations:
                if not owner.param:
                    return Equivalence.UNDECIDED, "identity under relations without a parametrization", None
                fixed = dict(owner.param)
            else:
                fixed = {}
            count = 0
            for env in _param_envs(owner, check_n):
                lhs = owner.lhs.subs(owner.subs, simultaneous=True) if owner.subs else owner.lhs
                rhs = owner.rhs.subs(owner.subs, simultaneous=True) if owner.subs else owner.rhs
                a, b = _expand(lhs, env), _expand(rhs, env)
                if fixed:
                    a, b = a.subs(fixed, simultaneous=True), b.subs(fixed, simultaneous=True)
                ok, cex = _equal_at(a, b, rng)
                count += 1
                if ok is False:
                    return "false", f"differs at {_env_text(env)}", {**_env_json(env), **(cex or {})}
                if ok is None:
                    return Equivalence.UNDECIDED, f"not comparable at {_env_text(env)}", None
            return "true", f"equal after plain SymPy expansion at {count} parameter points " \
                           f"(n <= {check_n})", None
        if name == "TermIdentity":
            pts = (owner.enumerate_indices(check_n) if owner.enumerate_indices
                   else index_points(owner.domain, check_n))
            for env in pts:
                ok, cex = _equal_at(_expand(owner.lhs, env), _expand(owner.rhs, env), rng)
                if ok is False:
                    return "false", f"differs at {_env_text(env)}", {**_env_json(env), **(cex or {})}
                if ok is None:
                    return Equivalence.UNDECIDED, f"not comparable at {_env_text(env)}", None
            return "true", f"equal at all {len(pts)} index points (coordinates <= {check_n + 1})", None
        if name == "PolyIdentity":
            if owner.relations and owner.exact_points is None:
                return Equivalence.UNDECIDED, "identity under relations without a sampler", None
            lhs, rhs = owner._derive(owner.lhs), owner._derive(owner.rhs)
            if owner.subs:
                lhs = lhs.subs(owner.subs, simultaneous=True)
                rhs = rhs.subs(owner.subs, simultaneous=True)
            free = lhs.free_symbols | rhs.free_symbols
            for _ in range(30):
                pt = owner.exact_points(rng) if owner.exact_points else {}
                pt.update(exact_point(claim.symbols, free - set(pt), rng))
                lv, rv = sp.together(lhs.xreplace(pt)), sp.together(rhs.xreplace(pt))
                if lv.has(sp.zoo, sp.nan):
                    continue
                d = sp.radsimp(lv - rv)
                if sp.expand(d) != 0:
                    return "false", "differs at a rational point", {
                        **{str(k): str(v) for k, v in pt.items()}, "lhs": str(lv), "rhs": str(rv)}
            return "true", "equal at 30 seeded rational points", None
        if name == "Telescoping":
            from casteljau.strategies.core import index_points as ip

            pts = ip(owner.domain, check_n)
            lhs = sp.Sum(owner.summand, (owner.var, owner.lo, owner.hi))
            for env in pts:
                ok, cex = _equal_at(_expand(lhs, env), _expand(owner.rhs, env), rng)
                if ok is False:
                    return "false", f"differs at {_env_text(env)}", {**_env_json(env), **(cex or {})}
            return "true", f"equal at all {len(pts)} index points", None
        if name == "IndexInequality":
            pts = index_points(owner.domain, check_n)
            for env in pts:
                for f in owner.forms:
                    val = sp.sympify(f).xreplace({k: sp.Integer(v) for k, v in env.items()})
                    if not val.is_Rational or val < 0:
                        return "false", f"{f} = {val} at {_env_text(env)}", {**_env_json(env),
                                                                             "value": str(val)}
            return "true", f"every form >= 0 at {len(pts)} index points", None
        if name == "Nonnegative":
            from casteljau.strategies.core import Simplex

            pts: list[dict] = []
            vs = owner.region.variables
            corners = ([(0, 0), (1, 0), (0, 1)] if isinstance(owner.region, Simplex)
                       else list(itertools.product((0, 1), repeat=len(vs))))
            pts += [dict(zip(vs, map(sp.Integer, c), strict=True)) for c in corners]
            for _ in range(200):
                p = [_rat(rng, 0, 89) for _ in vs]
                if isinstance(owner.region, Simplex) and sum(p) > 1:
                    continue
                pts.append(dict(zip(vs, p, strict=True)))
            for e in owner.items():
                for pt in pts:
                    val = e.xreplace(pt)
                    if val < 0:
                        return "false", f"{e} < 0", {**{str(k): str(v) for k, v in pt.items()},
                                                     "value": str(val)}
            return "true", f"every expression >= 0 at {len(pts)} exact points (sampled)", None
        if name == "Sign":
            e = owner.expression()
            for k in range(200):
                pt = exact_point(claim.symbols, e.free_symbols, rng)
                pt[owner.var] = sp.Rational(k % 89 + (0 if not owner.open else 1), 90 if owner.open
                                            else 88)
                val = sp.together(e.xreplace(pt))
                if val.has(sp.zoo, sp.nan):
                    continue
                if val < 0 or (owner.strict and val == 0):
                    return "false", "sign violated", {**{str(a): str(b) for a, b in pt.items()},
                                                      "value": str(val)}
            return "true", "sign holds at 200 exact points (sampled)", None
        if name == "Squares":
            e = sp.sympify(owner.expr)
            for _ in range(200):
                pt = exact_point(claim.symbols, e.free_symbols, rng)
                val = owner.sign * e.xreplace(pt)
                if val < 0 or (owner.strict and val == 0):
                    return "false", "sign violated", {**{str(a): str(b) for a, b in pt.items()},
                                                      "value": str(val)}
            return "true", "sign holds at 200 exact points (sampled)", None
        if name == "LinearFact":
            return _linear_fact_check(owner)
        if name == "MapsInto":
            return _maps_into_check(owner, rng)
    except Exception as exc:  # noqa: BLE001 - an evaluator failure leaves the survivor undecided
        return Equivalence.UNDECIDED, f"fixed-value check failed: {type(exc).__name__}: {exc}", None
    return Equivalence.UNDECIDED, f"no independent fixed-value check for {name}", None


def _linear_fact_check(owner: Any) -> tuple[str, str, dict | None]:
    """Vertex enumeration (plain SymPy linear solves) of ``constraints >= 0, hypotheses = 0``:
    on a bounded polytope an affine conclusion vanishes everywhere iff at every vertex (and an
    empty polytope makes the implication vacuous)."""
    import itertools

    from casteljau.symbolic.linear import LinearDomain

    vs = owner.variables
    box = LinearDomain(vs, list(owner.constraints))
    big = sp.Integer(10) ** 6
    if not all(box.implies(big - w) and box.implies(big + w) for w in vs):
        return Equivalence.UNDECIDED, "region not shown bounded", None
    rows = [*[(g, "ineq") for g in owner.constraints], *[(h, "eq") for h in owner.hypotheses]]
    vertices = []
    for combo in itertools.combinations(rows, len(vs)):
        sol = sp.solve([g for g, _ in combo], list(vs), dict=True)
        if len(sol) != 1 or any(w not in sol[0] for w in vs):
            continue
        pt = sol[0]
        if all(sp.sympify(g).xreplace(pt) >= 0 for g in owner.constraints) and all(
                sp.sympify(h).xreplace(pt) == 0 for h in owner.hypotheses):
            vertices.append(pt)
    if not vertices:
        return "true", "the hypotheses are infeasible on the region (vacuous)", None
    for pt in vertices:
        for c in owner.conclusions:
            if sp.sympify(c).xreplace(pt) != 0:
                return "false", f"{c} != 0 at a vertex", {str(k): str(v) for k, v in pt.items()}
    return "true", f"every conclusion vanishes at all {len(vertices)} vertices", None


def _maps_into_check(owner: Any, rng: random.Random) -> tuple[str, str, dict | None]:
    """Every piece sends a grid of ``A`` (step 1/12, boundary included) and 200 seeded points
    into ``B``: exact evaluation of ``B``'s constraints at the image (sampled, not a proof)."""
    import itertools

    from casteljau.strategies.core import Simplex

    A, B = owner.A, owner.B
    vs = A.variables
    grid = [sp.Rational(a, 12) for a in range(13)]
    base = [dict(zip(vs, p, strict=True)) for p in itertools.product(grid, repeat=len(vs))]
    base += [dict(zip(vs, [_rat(rng, 0, 89) for _ in vs], strict=True)) for _ in range(200)]
    if isinstance(A, Simplex):
        base = [p for p in base if sum(p.values()) <= 1]
    count = 0
    for piece in owner.pieces:
        for p in base:
            a = {**p, **{w: _rat(rng, 0, 89) for w in piece.free}, **piece.zero, **piece.forced}
            if isinstance(A, Simplex) and sum(a[w] for w in vs) > 1:
                continue
            if piece.nonzero is not None and sp.sympify(piece.nonzero).xreplace(a) == 0:
                continue
            img = [sp.together(sp.sympify(c).xreplace(a)) for c in piece.value]
            if any(z.has(sp.zoo, sp.nan) for z in img):
                return "false", "the map is undefined at a point of its piece", {
                    str(k): str(val) for k, val in a.items()}
            env = dict(zip(B.variables, img, strict=True))
            for g in B.constraints():
                if sp.sympify(g).xreplace(env) < 0:
                    return "false", f"image violates {g} >= 0", {
                        **{str(k): str(val) for k, val in a.items()}, "image": str(img)}
            count += 1
    return "true", f"every image in the target at {count} exact points (sampled)", None


def definition_check(orig: Any, mut: Any, rng: random.Random, check_n: int = 5
                     ) -> tuple[str, str, dict | None]:
    """A definition has no truth value: the mutant is equivalent iff it defines the same thing."""
    for nn in range(check_n + 1):
        env = {p: nn for p in orig.params}
        ok, cex = _equal_at(_expand(orig.expr, env), _expand(mut.expr, env), rng)
        if ok is False:
            return "false", f"defines another object at n = {nn}", {"n": nn, **(cex or {})}
        if ok is None:
            return Equivalence.UNDECIDED, f"not comparable at n = {nn}", None
    return "true", f"the same expression after expansion for n <= {check_n}", None


def _env_text(env: dict) -> str:
    return ", ".join(f"{k} = {v}" for k, v in env.items())


def _env_json(env: dict) -> dict:
    return {str(k): int(v) if isinstance(v, (int, sp.Integer)) else str(v) for k, v in env.items()}


def decide(m: Mutant, check_n: int, seed: int) -> tuple[str, str, dict | None]:
    """Independent decision on a survivor: ``equivalent`` / ``NON-EQUIVALENT`` / ``undecided``."""
    rng = random.Random(f"{seed}:decide:{m.claim.id}")
    owner_m, opath, _ = owner_of(m.claim.strategy, m.path)
    owner_o = get_at(m.original.strategy, opath)
    if type(owner_m).__name__ == "Definition":
        st, how, cex = definition_check(owner_o, owner_m, rng, min(check_n, 5))
    else:
        st, how, cex = truth_check(owner_m, m.claim, rng, check_n)
    return {"true": Equivalence.EQUIVALENT, "false": Equivalence.NON_EQUIVALENT,
            "undecided": Equivalence.UNDECIDED}[st], how, cex


def equivalence_claim(m: Mutant) -> Claim | None:
    """A claim whose strategy proves ``field_original == field_mutant`` (top-level identities)."""
    strat = m.original.strategy
    if type(strat).__name__ not in ENGINE_EQUIV or len(m.path) < 1 or m.path[0] not in (
            ("f", "lhs"), ("f", "rhs")):
        return None
    field_name = m.path[0][1]
    before, after = getattr(strat, field_name), getattr(m.claim.strategy, field_name)
    new = dataclasses.replace(strat, lhs=after, rhs=before)
    if field_name == "rhs" and hasattr(strat, "subs") and strat.subs:
        new = dataclasses.replace(new, subs={})
    return dataclasses.replace(m.original, id=f"{m.claim.id}~equiv", strategy=new, numeric=None,
                               extra={})


# -- the self-test ----------------------------------------------------------------------------
def classify(verdict: str) -> str:
    if verdict in KILLING:
        return Fate.KILLED
    if verdict in PROVED:
        return Fate.SURVIVED
    return Fate.OTHER


def selftest(claims: list[Claim], cfg: Config, per_claim: int = 6, check_n: int = 6,
             originals: dict[str, str] | None = None, progress=None) -> dict[str, Any]:
    """Mutate every proved claim of ``claims``, run the mutants, decide every survivor.

    ``originals`` maps claim ids to verdicts already known (else the claims are run first).
    Returns ``{"config", "claims", "mutants": [...], "summary": {...}, "bugs": [...]}``.
    """
    t0 = time.perf_counter()
    if originals is None:
        recs = run_claims(list(claims), cfg, progress)
        originals = {r["id"]: r["verdict"] for r in recs}
    proved = [c for c in claims if originals.get(c.id) in PROVED]
    by_claim = {c.id: mutants(c, per_claim, cfg.seed) for c in proved}
    muts = [m for c in proved for m in by_claim[c.id]]
    #: proved claims whose statement lives in Python callables only (nothing to mutate)
    unmutable = [c for c in proved if not by_claim[c.id]]
    records = run_claims([m.claim for m in muts], cfg, progress) if muts else []
    rows: list[dict[str, Any]] = []
    for m, rec in zip(muts, records, strict=True):
        rows.append({
            "id": m.claim.id, "claim": m.original.id, "doc": m.original.doc, "op": m.op,
            "where": path_text(m.path), "what": m.what, "before": _short(m.before, 300),
            "after": _short(m.after, 300), "original_verdict": originals[m.original.id],
            "verdict": rec["verdict"], "class": classify(rec["verdict"]),
            "reason": rec.get("reason", ""), "counterexample": rec.get("counterexample"),
            "seconds": rec.get("seconds"), "equivalence": None,
        })
    survivors = [(m, r) for m, r in zip(muts, rows, strict=True) if r["class"] == Fate.SURVIVED]
    eq_claims = {m.claim.id: c for m, _ in survivors if (c := equivalence_claim(m)) is not None}
    eq_recs = {r["id"]: r for r in run_claims(list(eq_claims.values()), cfg)} if eq_claims else {}
    for m, r in survivors:
        status, how, cex = decide(m, check_n, cfg.seed)
        eng = eq_recs.get(f"{m.claim.id}~equiv")
        eng_v = eng["verdict"] if eng else None
        if status == Equivalence.UNDECIDED and eng_v in PROVED:
            status, how = Equivalence.EQUIVALENT, f"the engine proves original == mutant ({eng_v})"
        r["equivalence"] = {"status": status, "how": how, "counterexample": cex,
                            "engine": eng_v}
    summary = summarize(rows, proved, unmutable)
    return {"config": dataclasses.asdict(cfg), "claims": [c.id for c in claims],
            "proved": [c.id for c in proved],
            "not_mutable": {c.id: type(c.strategy).__name__ for c in unmutable},
            "skipped": {c.id: originals.get(c.id) for c in claims if c not in proved},
            "mutants": rows, "summary": summary,
            "bugs": [r for r in rows if r["equivalence"] and r["equivalence"]["status"]
                     == Equivalence.NON_EQUIVALENT],
            "seconds": round(time.perf_counter() - t0, 2)}


def summarize(rows: list[dict[str, Any]], proved: list[Claim], unmutable: list[Claim] = ()
              ) -> dict[str, Any]:
    def count(rs: list[dict[str, Any]], ncl: int, nm: int = 0) -> dict[str, Any]:
        eq = sum(1 for r in rs if r["equivalence"] and r["equivalence"]["status"] == Equivalence.EQUIVALENT)
        bad = sum(1 for r in rs if r["equivalence"] and r["equivalence"]["status"]
                  == Equivalence.NON_EQUIVALENT)
        und = sum(1 for r in rs if r["equivalence"] and r["equivalence"]["status"] == Equivalence.UNDECIDED)
        killed = sum(1 for r in rs if r["class"] == Fate.KILLED)
        other = sum(1 for r in rs if r["class"] == Fate.OTHER)
        denom = len(rs) - eq
        return {"claims": ncl, "not_mutable": nm, "mutants": len(rs), "killed": killed, "equivalent": eq,
                "non_equivalent": bad, "undecided": und, "other": other,
                "kill_rate": round(killed / denom, 4) if denom else None}

    docs = list(dict.fromkeys(c.doc for c in proved))
    out = {d: count([r for r in rows if r["doc"] == d], sum(1 for c in proved if c.doc == d),
                    sum(1 for c in unmutable if c.doc == d)) for d in docs}
    out["overall"] = count(rows, len(proved), len(unmutable))
    by_op = {op: count([r for r in rows if r["op"] == op], 0) for op in OPS}
    return {"documents": out, "by_op": by_op}


def print_report(result: dict[str, Any], file: Any = None) -> None:
    from rich.console import Console
    from rich.table import Table

    console = Console(file=file or sys.stdout, width=None if (file or sys.stdout).isatty() else 130)
    table = Table(title="casteljau selftest: mutants of the proved claims")
    for col in ("document", "proved claims", "not mutable", "mutants", "killed", "survived: equivalent",
                "survived: NON-EQUIVALENT", "survived: undecided", "other", "kill rate"):
        table.add_column(col, justify="left" if col == "document" else "right")
    for doc, c in result["summary"]["documents"].items():
        rate = "-" if c["kill_rate"] is None else f"{100 * c['kill_rate']:.1f}%"
        table.add_row(doc, *(str(c[k]) for k in ("claims", "not_mutable", "mutants", "killed", "equivalent",
                                                 "non_equivalent", "undecided", "other")), rate,
                      style="bold" if doc == "overall" else None)
    console.print(table)
    ops = Table(title="by mutation operator")
    for col in ("operator", "mutants", "killed", "equivalent", "NON-EQUIVALENT", "undecided",
                "other", "kill rate"):
        ops.add_column(col, justify="left" if col == "operator" else "right")
    for op, c in result["summary"]["by_op"].items():
        if c["mutants"]:
            rate = "-" if c["kill_rate"] is None else f"{100 * c['kill_rate']:.1f}%"
            ops.add_row(op, *(str(c[k]) for k in ("mutants", "killed", "equivalent",
                                                  "non_equivalent", "undecided", "other")), rate)
    console.print(ops)
    for r in result["mutants"]:
        if r["class"] == Fate.SURVIVED:
            eq = r["equivalence"]
            tag = {"NON-EQUIVALENT": "SOUNDNESS BUG: NON-EQUIVALENT SURVIVOR",
                   "equivalent": "survivor, equivalent", "undecided": "survivor, UNDECIDED"}[
                       eq["status"]]
            console.print(f"{tag}: {r['id']} ({r['verdict']}) [{r['op']} at {r['where']}] "
                          f"{r['what']}; {eq['how']}"
                          + (f"; counterexample {json.dumps(eq['counterexample'])}"
                             if eq["counterexample"] else ""),
                          markup=False, highlight=False,
                          style="bold red" if eq["status"] == Equivalence.NON_EQUIVALENT else None)
    for r in result["mutants"]:
        if r["class"] == Fate.OTHER:
            console.print(f"not killed: {r['id']} {r['verdict']} [{r['op']} at {r['where']}] "
                          f"{_short(r['what'], 80)}: {_short(r['reason'], 100)}",
                          markup=False, highlight=False)
    if result["not_mutable"]:
        console.print(f"{len(result['not_mutable'])} proved claim(s) not mutable (the statement is "
                      "held in Python callables): " + ", ".join(
                          f"{k} ({v})" for k, v in list(result["not_mutable"].items())[:20])
                      + (" ..." if len(result["not_mutable"]) > 20 else ""),
                      markup=False, highlight=False)
    if result["skipped"]:
        console.print(f"{len(result['skipped'])} claim(s) not mutated (not proved): "
                      + ", ".join(f"{k} {v}" for k, v in result["skipped"].items()),
                      markup=False, highlight=False)
    bugs = result["bugs"]
    console.print(f"{len(bugs)} non-equivalent survivor(s)" + (
        ": " + ", ".join(b["id"] for b in bugs) if bugs else ""), markup=False, highlight=False,
        style="bold red" if bugs else None)


def _select(docs: list[str] | None, patterns: list[str] | None) -> list[Claim]:
    from casteljau.runner.registry import select

    return select(docs, patterns)


def main(argv: list[str] | None = None) -> int:
    """``casteljau selftest [--doc D] [--claim GLOB] [--jobs J] [--json OUT]``.

    Exit status 0 iff no survivor is shown non-equivalent (a soundness bug), 1 otherwise,
    2 for bad input.
    """
    p = argparse.ArgumentParser(prog="casteljau selftest", description=__doc__.splitlines()[0])
    p.add_argument("--doc", action="append", metavar="KEY")
    p.add_argument("--claim", action="append", metavar="GLOB")
    p.add_argument("--jobs", type=int, default=1)
    p.add_argument("--json", metavar="OUT")
    p.add_argument("--timeout", type=float, default=120.0, help="seconds per mutant (default 120)")
    p.add_argument("--max-n", type=int, default=4, dest="max_n")
    p.add_argument("--digits", type=int, default=30)
    p.add_argument("--per-claim", type=int, default=6, dest="per_claim")
    p.add_argument("--check-n", type=int, default=6, dest="check_n",
                   help="parameters up to N in the independent check of survivors")
    p.add_argument("--seed", type=int, default=20070310)
    p.add_argument("--sample", type=int, default=0, metavar="K",
                   help="mutate only K of the selected claims, drawn with --seed (0: all)")
    p.add_argument("--trust-expected", action="store_true",
                   help="mutate the claims expected PROVED_* without running the originals")
    try:
        args = p.parse_args(argv)
    except SystemExit as exc:
        return 0 if exc.code == 0 else 2
    if args.jobs < 1 or args.timeout <= 0 or args.max_n < 0 or args.per_claim < 1 or args.sample < 0:
        print("casteljau: error: --jobs, --per-claim must be >= 1, --timeout > 0, --max-n >= 0, "
              "--sample >= 0", file=sys.stderr)
        return 2
    from casteljau.runner.registry import UnknownClaim

    try:
        claims = _select(args.doc, args.claim)
    except UnknownClaim as exc:
        print(f"casteljau: error: {exc}", file=sys.stderr)
        return 2
    if args.sample and args.sample < len(claims):  # a seeded sample: the same claims every run
        import random

        keep = set(random.Random(args.seed).sample(range(len(claims)), args.sample))
        claims = [c for k, c in enumerate(claims) if k in keep]
    if args.json:
        import os

        folder = os.path.dirname(os.path.abspath(args.json))
        if not os.path.isdir(folder) or not os.access(folder, os.W_OK) or os.path.isdir(args.json):
            print(f"casteljau: error: cannot write --json {args.json}", file=sys.stderr)
            return 2
    cfg = Config(max_n=args.max_n, digits=args.digits, seed=args.seed, timeout=args.timeout,
                 jobs=args.jobs)
    originals = ({c.id: c.expect.value for c in claims} if args.trust_expected else None)
    result = selftest(claims, cfg, per_claim=args.per_claim, check_n=args.check_n,
                      originals=originals)
    print_report(result)
    if args.json:
        with open(args.json, "w", encoding="utf-8") as fh:
            json.dump(result, fh, indent=1, ensure_ascii=False, default=str)
    return 1 if result["bugs"] else 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
