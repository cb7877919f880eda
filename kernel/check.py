"""Certificates and the kernel's verdict on them: the only code that can say PROVED.

A :class:`Statement` is ``lhs == rhs`` (kernel terms) on a declared domain: integer symbols with
affine bounds (in dependency order), real symbols with their domains, control-point families.
The kernel checks, with exact arithmetic only, a certificate of one of these kinds:

``{"kind": "exact"}``
    no index symbols: both sides are equal rational functions, defined on the whole domain;
    this is a proof for all values.
``{"kind": "fixed", "max_n": N}``
    every integer point of the domain with each unbounded integer ``<= N`` (the polytope, listed
    by the kernel itself, never a box or a sample): both sides defined and equal there.
``{"kind": "cover", "trees": {family: tree}, "virtual"?: {piece: [index, ...]}}``
    symbolic indices: for each point family (and ``""`` for the point-free terms) a split tree
    (``["leaf"]`` or ``["split", form, [below, above]]`` cutting on ``form <= -1`` / ``form >= 0``;
    the two halves cover every integer point) whose leaves each pass :mod:`.normal` /
    :mod:`.blocks`.
``{"kind": "ideal", "cofactors": [...]}``
    a statement under relations ``r_k = 0`` without index symbols: ``lhs - rhs = sum c_k r_k``
    as rational functions, every term defined on the whole domain.
``{"kind": "refute", "point": {...}}``
    a point of the domain where a side is undefined or the sides differ (REFUTED).
``{"kind": "deduction", "premises": [...], "assumed": [...]}``
    premises that are claims of the run (their verdicts are given to the kernel by the run's
    premise DAG) and the steps argued in words, listed as ``assumed`` (at least one).
``{"kind": "affine", "max_n": N, "net": [...], "definition": statement}``
    (``net``: ``[{"at": {...}, "points": [[base, [i, ...]], ...]}]``) the definition it carries,
    ``lhs`` (``rhs`` is 1, a marker): at every integer point with unbounded integers ``<= N``
    it is linear in the control points with no point-free part, its weights sum to 1, and the
    points it uses are exactly the listed net of that point (an index shift is refuted).
``{"kind": "peel", "ends": ["first" | "last" | "none", ...], "then": cert}``
    the sums (pre-order) with their first or last term split off (each certified nonempty).
``{"kind": "telescope", "G": term, "step": cert, "ends": cert}``
    ``sum_{v=lo}^{hi} body = rhs`` with ``hi >= lo - 1``: ``body = G(v) - G(v+1)`` on the range
    and ``G(lo) - G(hi+1) = rhs``; or, when ``lhs`` is not one sum, the sums of ``lhs - rhs`` over
    one range merged (:func:`merged`: coefficients defined everywhere) and ``G(lo) - G(hi+1) + rest
    = 0``.
``{"kind": "induction", "var": n, "from": a, "p"?: term, "q"?: term, "base": cert | [...], "step": cert}``
    with ``f = lhs - rhs``: ``f = 0`` at ``n = a`` (with ``m`` base certificates, at ``n = a,
    ..., a + m - 1``) and ``p f(n+1) = q f(n)`` for ``n >= a + m - 1``, where the domain is
    ``n >= a`` over the constraints without ``n``, ``p >= 1`` is affine and ``q`` defined where
    the step is taken (:func:`inducted`); every part proved for all values.
``{"kind": "all", "parts": [...]}``
    a conjunction: the weakest part decides.
``{"kind": "instances", "range": text, "parts": [{"at": {...}, "statement": ..., "cert"?}]}``
    a statement for fixed degrees given as its instances (each without index symbols, built by
    the claim's fixed-degree encoding); each must be an exact identity, or be proved for all
    values by its own ``cert`` (an ``ideal`` one for an implication of linear systems), or, marked
    ``"negated"``, have sides that differ at a point where both are defined: level ``fixed``.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

from . import polytope as P
from .blocks import Blocks
from .evaluate import RF, Evaluator, Excluded, RealDomain, sample_value
from .normal import LeafFail, NeedSplit, _has_point, affine, subst
from .terms import (
    Term,
    Undefined,
    Unsupported,
    add,
    free,
    from_json,
    mul,
    neg,
    num,
    show,
    sqrt_relation,
    to_json,
    validate,
)

GENERAL, FIXED, REFUTED, NONE = "general", "fixed", "refuted", "none"
_RANK = {GENERAL: 3, FIXED: 2, NONE: 0}
_SEAL = object()


@dataclass(frozen=True)
class Judgement:
    """The kernel's decision on one certificate (constructed only in this module)."""

    level: str
    detail: str
    assumed: tuple[str, ...] = ()
    checked: tuple[str, ...] = ()
    counterexample: dict[str, Any] | None = None
    max_n: int | None = None  #: the degree a fixed check reached
    seal: object = field(default=None, repr=False, compare=False)

    def __post_init__(self) -> None:
        if self.seal is not _SEAL:
            raise TypeError("only the kernel makes judgements")

    @property
    def proved(self) -> bool:
        return self.level in (GENERAL, FIXED)


def _j(level: str, detail: str, **kw: Any) -> Judgement:
    return Judgement(level, detail, seal=_SEAL, **kw)


def fail(detail: str) -> Judgement:
    return _j(NONE, detail)


@dataclass(frozen=True)
class Statement:
    """``lhs == rhs`` for all integer ``ints`` with every ``cons`` (affine terms) ``>= 0`` and all
    real symbols in their domains at which every ``hyps`` term (each defined on the whole domain)
    is nonzero and every ``rels`` term is 0 (then only an ``ideal`` certificate applies);
    ``("region",)`` marks a real symbol whose true domain is a region the kernel does not model
    (then no division by it is accepted and no point outside is used to refute);
    ``("weights",)`` marks a family ``w`` whose entries ``w[j]`` are positive reals."""

    lhs: Term
    rhs: Term
    ints: tuple[str, ...] = ()
    cons: tuple[Term, ...] = ()
    reals: tuple[tuple[str, RealDomain], ...] = ()
    hyps: tuple[Term, ...] = ()
    rels: tuple[Term, ...] = ()  # relations: the statement is claimed where every one is 0
    #: definitions ``(name, term)`` of shared subterms, each over the reals and earlier ones (a
    #: fixed-degree scheme unrolled); only in an exact identity
    lets: tuple[tuple[str, Term], ...] = ()

    def to_json(self) -> dict[str, Any]:
        return {"lhs": to_json(self.lhs), "rhs": to_json(self.rhs), "ints": list(self.ints),
                "cons": [to_json(c) for c in self.cons],
                "reals": [[n, to_json(d)] for n, d in self.reals],
                "hyps": [to_json(h) for h in self.hyps], "rels": [to_json(r) for r in self.rels],
                **({"lets": [[n, to_json(t)] for n, t in self.lets]} if self.lets else {})}

    @staticmethod
    def from_json(j: dict[str, Any]) -> Statement:
        try:
            return Statement(validate(from_json(j["lhs"])), validate(from_json(j["rhs"])),
                             tuple(map(str, j["ints"])),
                             tuple(validate(from_json(c)) for c in j["cons"]),
                             tuple((str(n), from_json(d)) for n, d in j["reals"]),
                             tuple(validate(from_json(h)) for h in j.get("hyps", [])),
                             tuple(validate(from_json(r)) for r in j.get("rels", [])),
                             tuple((str(n), validate(from_json(t))) for n, t in j.get("lets", [])))
        except (KeyError, TypeError, ValueError, AttributeError) as exc:
            raise Unsupported(f"malformed statement: {exc}") from exc

    def real_domains(self) -> dict[str, RealDomain]:
        for n, d in self.reals:
            rel = sqrt_relation(n)
            if rel is not None and (d != ("positive",) or rel not in self.rels):
                raise Unsupported(f"{n} is not pinned down (positive, with {n}**2 = k)")
            if d[:1] == ("triangle",) and (len(d) != 2 or d[1] == n or dict(self.reals).get(
                    d[1]) != ("triangle", n)):
                raise Unsupported(f"a triangle domain for {n} without its partner")
            if d[:1] == ("triangle",):
                continue
            if not (d in (("real",), ("positive",), ("region",), ("weights",)) or (
                    len(d) == 3 and d[0] == "interval" and isinstance(d[1], Fraction)
                    and isinstance(d[2], Fraction) and d[1] <= d[2])):
                raise Unsupported(f"bad domain for {n}: {d}")
            if d[0] == "interval" and d[1] == d[2] and self.hyps:
                raise Unsupported(f"a one-point interval for {n} beside hypotheses (a domain "
                                  "they may leave empty: never vacuous)")
        return dict(self.reals)

    def cell(self, max_n: int | None = None) -> P.Cell:
        """The index domain; with ``max_n``, every integer without an upper bound is ``<= max_n``."""
        ints = frozenset(self.ints)
        try:
            cons = [affine(c, ints) for c in self.cons]
        except LeafFail as exc:
            raise Unsupported("a domain constraint that is not affine in the indices") from exc
        if max_n is not None:
            cons += [P.lin({v: -1}, max_n) for v in self.unbounded(cons)]
        return P.Cell(self.ints, tuple(cons))

    def unbounded(self, cons: list[P.Lin] | None = None) -> list[str]:
        """The integers no constraint bounds above (``max_n`` bounds them in a fixed check)."""
        cons = list(self.cell().ineqs) if cons is None else cons
        return [v for v in self.ints if not any(c[0].get(v, 0) < 0 for c in cons)]


def _at(st: Statement, env: dict[str, int], ev: Evaluator) -> tuple[bool, dict[str, Any] | None]:
    """Both sides at one index point: (equal, counterexample); raises :class:`Excluded` where a
    hypothesis is 0.  Sides that differ as rational functions are a counterexample only with a
    point of the domain where they differ (a region the kernel does not model has none):
    without one, :class:`Unsupported`."""
    where: dict[str, Any] = dict(env)
    try:
        a, b = ev.values([st.lhs, st.rhs], env, st.lets)
    except Undefined as exc:
        return False, {**where, "undefined": str(exc)}
    if a == b:
        return True, None
    names = ev.names
    if any(d[0] == "region" for _, d in st.reals):
        raise Unsupported("the sides differ as rational functions; no point of an unmodelled "
                          "region is known where they differ")
    for k in range(60):  # a rational point where the two rational functions differ
        pt = {x: Fraction(((7 * k + 3 * j) % 23) + 1, 29 + k) for j, x in enumerate(names)}
        for j, (x, d) in enumerate(st.reals):
            if d[0] == "interval":  # two variables of one interval take different values
                pt[x] = d[1] + (d[2] - d[1]) * Fraction((5 * k + 7 * j + 2) % 17 + 1, 19)
            if d[0] == "triangle":  # each coordinate in (0, 1/2]: the pair is in the triangle
                pt[x] = Fraction((5 * k + 3 * len(x)) % 17 + 1, 36)
        va, vb = sample_value(a, names, pt), sample_value(b, names, pt)
        if ev.hyps_hold(pt) and va is not None and vb is not None and va != vb:
            shown = {x: str(v) for x, v in pt.items() if x in {n for n, _ in st.reals} or "[" in x}
            return False, {**where, **shown, "lhs": str(va), "rhs": str(vb)}
    raise Unsupported("the sides differ as rational functions, but no point of the domain where "
                      "they differ was found")


def check_exact(st: Statement) -> Judgement:
    if st.ints:
        return fail("an exact identity certificate needs a statement without index symbols")
    ev = Evaluator(st.real_domains(), st.hyps)
    try:
        ok, cex = _at(st, {}, ev)
    except Excluded:
        return fail("a nonzero hypothesis is identically 0 (never vacuous)")
    if ok:
        return _j(GENERAL, "equal rational functions over Q, defined on the whole domain",
                  checked=("all values",))
    return _j(REFUTED, "the sides differ" if "undefined" not in cex else "undefined",
              counterexample=cex)


def check_fixed(st: Statement, max_n: int, seconds: float | None = None) -> Judgement:
    """Exact at every point with unbounded integers ``<= max_n``.  With ``seconds``, the points
    are taken level by level (the largest unbounded integer) and the check stops after the first
    whole level past the budget: the judgement's ``max_n`` is the level reached."""
    ev = Evaluator(st.real_domains(), st.hyps)
    try:
        pts = list(st.cell(max_n).points())
    except P.Unbounded as exc:
        return fail(f"the domain with n <= {max_n} is unbounded: {exc}")
    if not pts:
        return fail(f"no integer point of the domain with n <= {max_n} (never vacuous)")
    free = st.unbounded()
    level = (lambda env: max(env[v] for v in free)) if free else (lambda env: max_n)
    pts.sort(key=level)
    out = n = 0
    reached = max_n
    t0 = time.monotonic()
    for k, env in enumerate(pts):
        if (seconds is not None and k and n and level(env) > level(pts[k - 1])
                and time.monotonic() - t0 > seconds):
            reached = level(pts[k - 1])
            break
        try:
            ok, cex = _at(st, env, ev)
        except Excluded:
            out += 1
            continue
        if not ok:
            return _j(REFUTED, "a point of the domain where the sides differ or are undefined",
                      counterexample=cex)
        n += 1
    if not n:
        return fail(f"a nonzero hypothesis is 0 at every point with n <= {max_n} (never vacuous)")
    names = ", ".join(st.ints)
    return _j(FIXED, f"exact at all {n} integer points ({names}) of the domain with unbounded "
                     f"integers <= {reached}" + (f" ({out} excluded by a hypothesis)" if out else "")
              + (f" (time budget; max_n = {max_n} asked)" if reached < max_n else ""),
              checked=(f"{n} points, max_n = {reached}",), max_n=reached)


def check_affine(st: Statement, cert: dict[str, Any]) -> Judgement:
    """A definition is an affine combination of exactly the points of its net (see the header)."""
    if st.rhs != num(1) or st.rels:
        return fail("an affine certificate needs the statement lhs == 1 without relations")
    nets = {tuple(sorted((str(k), int(v)) for k, v in dict(p["at"]).items())):
            {f"{b}[{','.join(str(int(i)) for i in ix)}]" for b, ix in p["points"]}
            for p in cert["net"]}
    ev = Evaluator(st.real_domains(), st.hyps)
    pts = list(st.cell(int(cert["max_n"])).points())
    if not pts:
        return fail("no integer point of the domain (never vacuous)")
    for env in pts:
        want = nets.get(tuple(sorted(env.items())))
        if want is None:
            return fail(f"no net given at {env}")
        try:
            (v,) = ev.values([st.lhs], env)
        except Undefined as exc:
            return _j(REFUTED, "undefined", counterexample={**env, "undefined": str(exc)})
        at = [k for k, x in enumerate(ev.names) if "[" in x]  # the control points
        if any(v.den.degrees()[k] for k in at):
            return _j(REFUTED, "a control point in a denominator", counterexample=dict(env))
        used, weights = set(), ev.ctx.constant(0)
        for exps, c in v.num.terms():
            deg = [k for k in at if exps[k]]
            if len(deg) != 1 or exps[deg[0]] != 1:
                return _j(REFUTED, "not an affine combination of the points (a term of degree "
                          f"{sum(exps[k] for k in at)} in them)", counterexample=dict(env))
            used.add(ev.names[deg[0]])
            weights += ev.ctx.from_dict({tuple(0 if k == deg[0] else e for k, e in enumerate(exps)): c})
        if weights != v.den:
            return _j(REFUTED, "the weights do not sum to 1", counterexample=dict(env))
        if used != want:
            return _j(REFUTED, "the points used are not the net", counterexample={
                **env, "not used": sorted(want - used), "outside the net": sorted(used - want)})
    return _j(FIXED, f"an affine combination of exactly the points of the net at all {len(pts)} "
                     f"integer points ({', '.join(st.ints)}) with unbounded integers <= "
                     f"{int(cert['max_n'])}", checked=(f"{len(pts)} points, max_n = {cert['max_n']}",),
              max_n=int(cert["max_n"]))


def reduced(st: Statement, cofactors: list[Term]) -> Statement:
    """``lhs - sum c_k r_k == rhs`` on the same domain, without the relations."""
    return Statement(add(st.lhs, *(neg(mul(c, r)) for c, r in zip(cofactors, st.rels, strict=True))),
                     st.rhs, st.ints, st.cons, st.reals, st.hyps)


def peeled(st: Statement, ends: Any) -> tuple[Statement, list[str]]:
    """``st`` with sums split off at an end: the k-th sum (pre-order, lhs then rhs, through
    sums, products and additions) becomes its first (``"first"``) or last (``"last"``) term plus
    the rest, or stays (``"none"``); ``ends`` is that list, or a function ``(var, body) -> end``
    (the search's choice).  Each split needs ``lo <= hi`` at every point of the domain and of the
    enclosing sums' ranges (a sum that may be empty has no first term)."""
    base = st.cell()
    used: list[str] = []
    if callable(ends):
        choose = ends
    else:
        given = iter(ends)

        def choose(v: str, body: Term) -> str:
            return next(given, "none")

    def go(t: Term, ctx: tuple[tuple[str, P.Lin, P.Lin], ...]) -> Term:
        if t[0] in ("add", "mul"):
            return (t[0], tuple(go(a, ctx) for a in t[1]))
        if t[0] != "sum":
            return t
        v, lo, hi = t[2], t[3], t[4]
        end = str(choose(v, t[1]))
        used.append(end)
        names = frozenset(st.ints) | {w for w, _, _ in ctx}
        if v in names:
            raise Unsupported(f"a summation variable '{v}' that shadows an index")
        try:
            lo_f, hi_f = affine(lo, names), affine(hi, names)
        except LeafFail as exc:
            raise Unsupported("a summation bound that is not affine") from exc
        body = go(t[1], (*ctx, (v, lo_f, hi_f)))
        if end == "none":
            return ("sum", body, v, lo, hi)
        if end not in ("first", "last"):
            raise Unsupported(f"a bad end {end!r}")
        cell = P.Cell(base.variables + tuple(w for w, _, _ in ctx), base.ineqs + tuple(
            g for w, a, b in ctx for g in (P.add(P.lin({w: 1}), P.scale(a, -1)),
                                          P.add(b, P.lin({w: -1})))))
        if any(c.denominator != 1 for f in (lo_f, hi_f) for c in (*f[0].values(), f[1])):
            raise Unsupported("a summation bound that is not integer-valued")
        if not cell.implies(P.add(hi_f, P.scale(lo_f, -1))):
            raise Unsupported(f"the sum over {v} may be empty: it has no {end} term")
        if bound(body) & (free(lo) | free(hi)):
            raise Unsupported("a bound that a summation inside would capture")
        at, one = (lo, num(1)) if end == "first" else (hi, num(-1))
        rest = ("sum", body, v, add(lo, one), hi) if end == "first" else \
            ("sum", body, v, lo, add(hi, one))
        return ("add", (subst(body, {v: at}), rest))

    out = Statement(go(st.lhs, ()), go(st.rhs, ()), st.ints, st.cons, st.reals, st.hyps, st.rels)
    return out, used


def _whole(f: Term, ints: frozenset[str]) -> P.Lin | None:
    """``f`` as an affine form with integer coefficients and constant (integer-valued at every
    integer point), else None; :class:`LeafFail` if it is not affine."""
    a = affine(f, ints)
    return a if all(c.denominator == 1 for c in (*a[0].values(), a[1])) else None


def _total(t: Term, cell: P.Cell) -> bool:
    """A term defined at every point of ``cell``: numbers, symbols, sums and products of such,
    powers to an integer-valued index form that the cell certifies ``>= 0`` or of a nonzero
    number, and binomials and Bernstein polynomials of integer-valued index forms (0 outside
    their range)."""
    ints = frozenset(cell.variables)

    def whole(f: Term) -> P.Lin | None:
        try:
            return _whole(f, ints)
        except LeafFail:
            return None

    tag = t[0]
    if tag in ("num", "sym"):
        return True
    if tag in ("add", "mul"):
        return all(_total(a, cell) for a in t[1])
    if tag == "pow":
        e = whole(t[2])
        if e is None:
            return False
        if t[1][0] == "num" and t[1][1] != 0:
            return True
        return cell.implies(e) and _total(t[1], cell)
    if tag == "binom":
        return whole(t[1]) is not None and whole(t[2]) is not None
    if tag == "bern":
        return whole(t[1]) is not None and whole(t[2]) is not None and _total(t[3], cell)
    return False


def merged(st: Statement) -> tuple[str, Term, Term, Term, Term]:
    """``lhs - rhs`` as ``sum_{v=lo}^{hi} body + rest``: every top-level sum over the bounds of the
    first one (equal as affine forms) merged summand by summand, each times its coefficient (a
    term outside the sum defined everywhere, :func:`_total`, naming no summation variable); the other
    sums and terms are the rest.  Returns ``(v, lo, hi, body, rest)``."""
    ints = frozenset(st.ints)
    parts: list[tuple[Term, Term]] = []

    def outer(u: Term) -> bool:  # a sum reached through additions and products
        return u[0] == "sum" or u[0] in ("add", "mul") and any(outer(a) for a in u[1])

    def split(t: Term, c: Term) -> None:
        if t[0] == "add":
            for a in t[1]:
                split(a, c)
            return
        at = [k for k, a in enumerate(t[1]) if outer(a)] if t[0] == "mul" else []
        if len(at) == 1:  # c * (other factors) * (a sum, or terms with sums: distributed)
            c = mul(c, *(a for k, a in enumerate(t[1]) if k != at[0]))
            if t[1][at[0]][0] in ("add", "mul"):
                split(t[1][at[0]], c)
            else:
                parts.append((c, t[1][at[0]]))
        else:
            parts.append((c, t))

    split(st.lhs, num(1))
    split(st.rhs, num(-1))
    cell = st.cell()
    first = next((t for c, t in parts if t[0] == "sum" and _total(c, cell)), None)
    if first is None:
        raise Unsupported("no sum to merge")
    v = first[2]
    try:
        span = (_whole(first[3], ints), _whole(first[4], ints))
    except LeafFail as exc:
        raise Unsupported("a summation bound that is not affine") from exc
    if None in span:
        raise Unsupported("a summation bound that is not integer-valued")
    body: list[Term] = []
    rest: list[Term] = []
    for c, t in parts:
        same = t[0] == "sum" and _total(c, cell) and not free(c) & {v, t[2]}
        if same:
            try:
                same = (affine(t[3], ints), affine(t[4], ints)) == span
            except LeafFail:
                same = False
        if same and t[2] != v and v in free(t[1]) | bound(t[1]):  # renaming must not capture
            same = False
        if same:
            body.append(mul(c, t[1] if t[2] == v else subst(t[1], {t[2]: ("sym", v)})))
        else:
            rest.append(mul(c, t))
    return v, first[3], first[4], add(*body), add(*rest)


def telescoped(st: Statement, G: Term) -> tuple[Statement, Statement]:
    """The two statements of ``sum_{v=lo}^{hi} body = rhs`` by telescoping with ``G``: the step
    ``body = G(v) - G(v+1)`` for ``lo <= v <= hi`` and the ends ``G(lo) - G(hi+1) = rhs``; the
    domain must give ``hi >= lo - 1`` (an empty sum is 0 = G(lo) - G(lo)).  When ``lhs`` is not
    one sum, the sums of ``lhs - rhs`` over one range are merged first (:func:`merged`): the step
    is then their merged summand, and the ends ``G(lo) - G(hi+1) + rest = 0``."""
    if st.rels or st.lets:
        raise Unsupported("a telescoping certificate needs a statement without relations")
    if st.lhs[0] == "sum":
        _, body, v, lo, hi = st.lhs
        rest, rhs = None, st.rhs
    else:
        v, lo, hi, body, rest = merged(st)
        rhs = num(0)
    if v in st.ints or v in dict(st.reals) or bound(G) & (free(lo) | free(hi) | {v}):
        raise Unsupported(f"the summation variable '{v}' clashes with a name of the statement")
    ints = frozenset(st.ints)
    try:
        lo_f, hi_f = _whole(lo, ints), _whole(hi, ints)
    except LeafFail as exc:
        raise Unsupported("a summation bound that is not affine") from exc
    if lo_f is None or hi_f is None:
        raise Unsupported("a summation bound that is not integer-valued")
    gap = P.add(P.add(hi_f, P.scale(lo_f, -1)), P.lin(const=1))
    if not st.cell().implies(gap):
        raise Unsupported("the domain does not give hi >= lo - 1")
    V = ("sym", v)
    step = Statement(body, add(G, neg(subst(G, {v: add(V, num(1))}))), (*st.ints, v),
                     (*st.cons, add(V, neg(lo)), add(hi, neg(V))), st.reals, st.hyps)
    ends = add(subst(G, {v: lo}), neg(subst(G, {v: add(hi, num(1))})))
    ends = Statement(ends if rest is None else add(ends, rest), rhs, st.ints, st.cons, st.reals,
                     st.hyps)
    return step, ends


def inducted(st: Statement, var: str, start: Term, p: Term = ("num", Fraction(1)),
             q: Term = ("num", Fraction(1)), bases: int = 1) -> tuple[list[Statement], Statement]:
    """The base and the step of an induction on the integer ``var`` from ``start`` (affine in the
    other integers, integer-valued): with ``f = lhs - rhs``, the base ``f = 0`` at ``var = start``
    and the step ``p f(var + 1) = q f(var)`` for ``var >= start``, written
    ``p lhs(var+1) + q rhs = p rhs(var+1) + q lhs``.  ``p`` is affine in the integers and ``>= 1``
    on the domain, ``q`` defined everywhere (:func:`_total`), so ``f(start) = 0`` gives
    ``f = 0`` for every ``var >= start``.  The domain must be ``var >= start`` over the
    constraints without ``var`` (each other constraint on ``var`` implied by these).  With
    ``bases = m``, the bases are ``var = start, ..., start + m - 1`` and the step (``p >= 1``)
    is needed from ``var >= start + m - 1`` on only (``n f(n+1) = 2 (n+1) f(n)`` from ``n = 1``,
    ``n = 0`` a base of its own)."""
    if st.rels or st.lets:
        raise Unsupported("an induction needs a statement without relations or definitions")
    ints = frozenset(st.ints)
    names = bound(st.lhs) | bound(st.rhs)
    if var not in ints or var in names or free(start) & names:
        raise Unsupported(f"'{var}' is not a free index of the statement (or would be captured)")
    if any(var in free(h) for h in st.hyps) or free(q) & names or free(p) & names:
        raise Unsupported("a hypothesis on the induction variable, or a bad multiplier")
    try:
        a = affine(start, ints - {var})
        pf = affine(p, ints)
    except LeafFail as exc:
        raise Unsupported("a start or a multiplier p that is not affine in the integers") from exc
    if any(c.denominator != 1 for c in (*a[0].values(), a[1])):
        raise Unsupported("a start that is not integer-valued")
    if isinstance(bases, bool) or not isinstance(bases, int) or not 1 <= bases <= 8:
        raise Unsupported("the number of bases is 1 to 8")
    cell = st.cell()
    low = P.add(P.lin({var: 1}), P.scale(a, -1))
    keep = [c for c, f in zip(st.cons, cell.ineqs, strict=True) if not f[0].get(var)]
    dom = P.Cell(st.ints, tuple(f for f in cell.ineqs if not f[0].get(var)) + (low,))
    if not cell.implies(low) or not all(dom.implies(f) for f in cell.ineqs):
        raise Unsupported(f"the domain is not {var} >= {show(start)} over the other constraints")
    last = add(start, num(bases - 1))  # the step is taken from here on
    on = P.Cell(st.ints, tuple(f for f in cell.ineqs if not f[0].get(var))
                + (P.add(low, P.lin(const=1 - bases)),))
    if not on.implies(P.add(pf, P.lin(const=-1))) or not _total(q, on):
        raise Unsupported("the multiplier p is not shown >= 1, or q defined, where the step is "
                          "taken")
    up = {var: add(("sym", var), num(1))}
    base = [Statement(subst(st.lhs, {var: add(start, num(j))}),
                      subst(st.rhs, {var: add(start, num(j))}),
                      tuple(x for x in st.ints if x != var), tuple(keep), st.reals, st.hyps)
            for j in range(bases)]
    step = Statement(add(mul(p, subst(st.lhs, up)), mul(q, st.rhs)),
                     add(mul(p, subst(st.rhs, up)), mul(q, st.lhs)), st.ints,
                     (*keep, add(("sym", var), neg(last))), st.reals, st.hyps)
    return base, step


def _real_binders(st: Statement) -> set[str]:
    """The real variables of the integrals, substitutions and derivatives of ``st``."""
    out: set[str] = set()

    def go(t: Any) -> None:
        if not isinstance(t, tuple) or not t or not isinstance(t[0], str):
            return
        if t[0] in ("int", "at", "diff"):
            out.add(t[2])
        for a in t[1:]:
            if isinstance(a, tuple):
                for b in (a if a and not isinstance(a[0], str) else (a,)):
                    go(b)

    for t in (st.lhs, st.rhs, *st.hyps, *st.rels, *(d for _, d in st.lets)):
        go(t)
    return out


def bound(t: Term) -> set[str]:
    """The names bound by sums and products inside ``t``."""
    if t[0] in ("sum", "prod"):
        return {t[2]} | bound(t[1]) | bound(t[3]) | bound(t[4])
    if t[0] in ("add", "mul"):
        return set().union(*(bound(a) for a in t[1])) if t[1] else set()
    return set().union(*(bound(a) for a in t[1:] if isinstance(a, tuple) and a
                         and isinstance(a[0], str)))


def check_ideal(st: Statement, cofactors: list[Any], then: Any = None) -> Judgement:
    """``lhs - rhs`` lies in the ideal of the relations: an explicit cofactor representation.
    With index symbols, ``lhs - sum c_k r_k == rhs`` is a statement without relations, and
    ``then`` its certificate (its level is the level of this one)."""
    if not st.rels:
        return fail("an ideal certificate needs relations")
    cs = [validate(from_json(c)) for c in cofactors]
    if len(cs) != len(st.rels):
        return fail("one cofactor per relation")
    if st.ints:
        if then is None:
            return fail("relations with index symbols: the reduced statement needs a certificate")
        j = check(reduced(st, cs), then)
        if not j.proved:
            return fail("the reduced statement lhs - sum c_k r_k = rhs: " + j.detail)
        return _j(j.level, f"lhs - rhs = sum of {len(cs)} cofactor(s) times the relations; the "
                  f"difference: {j.detail}", checked=j.checked, max_n=j.max_n, assumed=j.assumed)
    ev = Evaluator(st.real_domains(), st.hyps)
    try:
        L, R, *rest = ev.values([st.lhs, st.rhs, *st.rels, *cs], {})
    except Excluded:
        return fail("a nonzero hypothesis is identically 0 (never vacuous)")
    except Undefined as exc:
        return fail(f"a term is undefined somewhere on the domain: {exc}")
    rs, cv = rest[:len(cs)], rest[len(cs):]
    acc = RF(L.num * R.den - R.num * L.den, L.den * R.den)
    for r, c in zip(rs, cv, strict=True):
        acc = RF(acc.num * r.den * c.den - r.num * c.num * acc.den, acc.den * r.den * c.den)
    if not acc.num.is_zero():
        return fail("lhs - rhs - sum(c_k r_k) is not 0")
    return _j(GENERAL, f"lhs - rhs = sum of {len(cs)} cofactor(s) times the relations, exactly over Q",
              checked=("all values on the relations",))


def check_refute(st: Statement, point: dict[str, Any]) -> Judgement:
    try:
        env = {n: int(point[n]) for n in st.ints}
    except (KeyError, TypeError, ValueError):
        return fail("a refutation must give every index symbol an integer value")
    if not st.cell().contains(env):
        return fail(f"the point {env} is not in the domain")
    try:
        ok, cex = _at(st, env, Evaluator(st.real_domains(), st.hyps))
    except Excluded:
        return fail(f"a nonzero hypothesis is 0 at {env}")
    if ok:
        return fail(f"the sides are equal at {env}")
    return _j(REFUTED, "a point of the domain where the sides differ or are undefined",
              counterexample=cex)


def lin_from_json(j: Any) -> P.Lin:
    if not isinstance(j, dict) or set(j) != {"c", "k"} or not isinstance(j["c"], dict):
        raise Unsupported("malformed split form")
    return P.lin({str(v): Fraction(str(c)) for v, c in j["c"].items()}, Fraction(str(j["k"])))


def lin_to_json(f: P.Lin) -> dict[str, Any]:
    return {"c": {v: str(c) for v, c in sorted(f[0].items())}, "k": str(f[1])}


def walk_tree(tree: Any, cell: P.Cell, leaf: Any, depth: int = 0) -> int:
    """Check every leaf of a split tree; return the number of leaves (raises LeafFail)."""
    if depth > 60 or not isinstance(tree, list) or not tree:
        raise LeafFail("malformed split tree")
    if tree[0] == "leaf" and len(tree) == 1:
        try:
            leaf(cell)
        except NeedSplit as exc:
            raise LeafFail(f"a leaf needs a split on {P.show(exc.form)}: {exc.reason}") from None
        return 1
    if tree[0] != "split" or len(tree) != 3 or not isinstance(tree[2], list) or len(tree[2]) != 2:
        raise LeafFail("malformed split tree")
    f = P.integral(lin_from_json(tree[1]))  # integer-valued: f <= -1 | f >= 0 loses no point
    below = cell.meet(P.add(P.scale(f, -1), P.lin(const=-1)))
    above = cell.meet(f)
    return walk_tree(tree[2][0], below, leaf, depth + 1) + walk_tree(tree[2][1], above, leaf, depth + 1)


def _on_indices(st: Statement, h: Term) -> bool:
    return bool(free(h)) and free(h) <= set(st.ints) and not _has_point(h)


def real_hyps(st: Statement, reals: dict[str, RealDomain]) -> tuple:
    """The hypotheses in the real symbols as polynomials (those on indices: ``index_hyps``)."""
    rest = tuple(h for h in st.hyps if not _on_indices(st, h))
    if not rest:
        return ()
    if any(free(h) - set(reals) or _has_point(h) for h in rest):
        raise Unsupported("a cover with a hypothesis on indices and reals, or on points")
    ev = Evaluator(reals, rest)
    ev.values([], {})
    return ev.hyp_polys


def index_hyps(st: Statement) -> tuple[P.Lin, ...]:
    """The hypotheses on indices alone, ``h != 0`` with ``h`` affine (scaled to be
    integer-valued): the claim is made where each is nonzero."""
    ints = frozenset(st.ints)
    try:
        return tuple(P.integral(affine(h, ints)) for h in st.hyps if _on_indices(st, h))
    except LeafFail as exc:
        raise Unsupported("a hypothesis on indices that is not affine") from exc


def outside(excl: tuple[P.Lin, ...], leaf: Any) -> Any:
    """``leaf`` for every cell but one on which an index hypothesis is 0 (no point of the
    claim is there)."""
    def go(cell: P.Cell) -> Any:
        return None if any(cell.implies_eq(h) for h in excl) else leaf(cell)
    return go


def check_cover(st: Statement, trees: dict[str, Any], virtual: dict[str, Any] | None = None
                ) -> Judgement:
    reals = st.real_domains()
    base = st.cell()
    params = base.variables
    blocks = Blocks(st.lhs, st.rhs, params, {int(k): [str(x) for x in v]
                                             for k, v in (virtual or {}).items()})
    need = set(blocks.families) | ({""} if blocks.free_terms else set())
    if set(trees) != need and not need <= set(trees):
        return fail(f"the cover certificate has no tree for {sorted(need - set(trees))}")
    leaves = 0
    from .normal import terms_vanish

    hyps, excl = real_hyps(st, reals), index_hyps(st)
    for fam in sorted(need):
        if fam == "":
            leaves += walk_tree(trees[""], base, outside(excl, lambda c: terms_vanish(
                blocks.free_terms, c, reals, hyps)))
        else:
            cell = blocks.family_cell(fam, base)
            leaves += walk_tree(trees[fam], cell, outside(excl, lambda c, f=fam: blocks.leaf(
                f, c, reals, hyps)))
    return _j(GENERAL, f"for all integer points of the domain: {leaves} cell(s), each rewrite "
                       "certified by exact elimination, the remainder 0 over Q",
              checked=("all " + ", ".join(params) if params else "all values",))


def check(st: Statement | None, cert: dict[str, Any], premises: dict[str, str] | None = None,
          seconds: float | None = None) -> Judgement:
    """The kernel's judgement of ``cert`` for ``st``; ``premises`` maps claim ids to verdicts.
    ``seconds`` is the budget of a top-level fixed check (its judgement's ``max_n`` is reached).
    A statement whose index domain has no integer point is never proved (never vacuous)."""
    j = _check(st, cert, premises, seconds)
    if j.level == GENERAL and st is not None and (st.ints or st.cons):  # -1 >= 0: no point
        try:
            inhabited = _inhabited(st)
        except (Unsupported, LeafFail):
            inhabited = False
        if not inhabited:
            return fail("the index domain has no integer point: a claim about nothing is never "
                        "proved (never vacuous)")
    return j


def _inhabited(st: Statement) -> bool:
    """Whether the index domain has an integer point where every hypothesis on indices holds:
    one is searched in the box ``|each integer| <= 64 + sum |constants|`` (at most 10^5 points
    are looked at; none found: not shown inhabited)."""
    top = 64 + int(sum(abs(c[1]) for c in st.cell().ineqs))
    excl = index_hyps(st)
    box = [g for v in st.ints for g in (P.lin({v: -1}, top), P.lin({v: 1}, top))]
    for k, env in enumerate(st.cell().meet(*box).points()):  # |each integer| <= top
        if all(P.value(h, env) != 0 for h in excl):
            return True
        if k > 10**5:
            break
    return False


#: kinds whose certificate carries what it proves (a term, its parts' statements, premises):
#: for a given statement they would prove something else
_OWN = ("nonneg", "sign-product", "sign", "maps", "squares", "instances", "deduction",
        "affine")
#: the characters of the kernel's own names (fresh variables, product families, point atoms)
_RESERVED = frozenset("~*#[]")


def _names(t: Any, out: set[str]) -> set[str]:
    """Every name in ``t``: symbols, point families and bound variables."""
    if isinstance(t, tuple) and t and isinstance(t[0], str):
        if t[0] in ("sym", "pt") or t[0] in ("sum", "prod", "int", "at", "diff"):
            out.add(t[1] if t[0] in ("sym", "pt") else t[2])
        for a in t[1:]:
            _names(a, out)
    elif isinstance(t, tuple):
        for a in t:
            _names(a, out)
    return out


def _carried_names_wrong(cert: Any) -> bool:
    """Whether a certificate that carries its own terms names a variable with a reserved
    character (in a term, or as a region's, a parameter's or a sign's variable)."""
    def bad(x: Any) -> bool:
        return isinstance(x, str) and bool(_RESERVED & set(x))

    if isinstance(cert, dict):
        for k, v in cert.items():
            if k in ("var", "box", "simplex", "positive", "free", "vars") and (
                    bad(v) or isinstance(v, list) and any(bad(x) for x in v)):
                return True
            if k == "zero" and isinstance(v, dict) and any(bad(x) for x in v):
                return True
            if k not in ("definition", "statement") and _carried_names_wrong(v):
                return True
        return False
    if isinstance(cert, list):
        if len(cert) >= 2 and cert[0] in ("sym", "pt") and bad(cert[1]):
            return True
        if len(cert) >= 3 and cert[0] in ("sum", "prod", "int", "at", "diff") and bad(cert[2]):
            return True
        return any(_carried_names_wrong(x) for x in cert)
    return False


def _names_wrong(st: Statement) -> str | None:
    """Why the names of ``st`` could be confused, or None: a name with a character the kernel
    reserves, a real variable (of an integral, a substitution, a derivative) named like an index
    or a summation variable, a definition named like any variable."""
    terms = (st.lhs, st.rhs, *st.hyps, *st.rels, *(d for _, d in st.lets))
    names = set(st.ints) | {n for n, _ in st.reals} | {n for n, _ in st.lets}
    for t in terms:
        _names(t, names)
    if any(_RESERVED & set(n) for n in names if isinstance(n, str)):
        return "a name with a character the kernel reserves (~ * # [ ])"
    sums = set().union(*(bound(t) for t in terms))
    reals = _real_binders(st)
    if reals & (set(st.ints) | sums):
        return "an integral, substitution or derivative in a variable named like an index"
    if {n for n, _ in st.lets} & (reals | sums | set(st.ints) | {n for n, _ in st.reals}):
        return "a definition named like a variable"
    return None


def _check(st: Statement | None, cert: dict[str, Any], premises: dict[str, str] | None = None,
           seconds: float | None = None) -> Judgement:
    try:
        kind = cert.get("kind") if isinstance(cert, dict) else None
        if st is not None and kind in _OWN:
            return fail(f"a {kind} certificate proves what it carries, not a given statement")
        why = _names_wrong(st) if st is not None else None
        if why is not None:
            return fail(why)
        if st is not None and st.lets and kind != "exact":
            return fail("definitions (lets) only in an exact identity")
        if kind == "all":
            if st is not None and any(p.get("statement") is not None for p in cert["parts"]):
                return fail("a conjunction for a given statement whose parts bring their own")
            parts = [check(st if p.get("statement") is None else Statement.from_json(p["statement"]),
                           p["cert"], premises) for p in cert["parts"]]
            if not parts:
                return fail("an empty conjunction")
            bad = [p for p in parts if p.level == REFUTED]
            if bad:
                return bad[0]
            low = min(parts, key=lambda p: _RANK.get(p.level, 0))
            if not low.proved:
                return fail("a part is not proved: " + low.detail)
            return _j(low.level, f"{len(parts)} parts: " + "; ".join(p.detail for p in parts),
                      assumed=tuple(a for p in parts for a in p.assumed),
                      checked=low.checked)
        if kind == "deduction":
            prem = list(cert.get("premises", []))
            assumed = tuple(str(a) for a in cert.get("assumed", []))
            if not assumed:  # the step from the premises to the claim is argued, never implied
                return fail("a deduction without its assumed step (what the premises imply is "
                            "not checked here: it is an argument, and shown as one)")
            have = premises or {}
            missing = [p for p in prem if have.get(p) not in ("PROVED_GENERAL",)]
            if missing:
                weaker = [p for p in missing if have.get(p) == "PROVED_FIXED"]
                if weaker and len(weaker) == len(missing):
                    return fail("a premise is proved only for fixed values: " + ", ".join(weaker))
                return fail("premises not proved for all n: " + ", ".join(
                    f"{p} ({have.get(p, 'not in the run')})" for p in missing))
            return _j(GENERAL, f"from {len(prem)} premise(s) proved for all n"
                      + (f"; {len(assumed)} step(s) assumed" if assumed else ""), assumed=assumed,
                      checked=("all values",))
        if kind == "peel":
            if st is None or st.rels:
                return fail("a peel certificate needs a statement without relations")
            st2, _ = peeled(st, [str(e) for e in cert.get("ends", [])])
            j = check(st2, cert.get("then"), premises)
            return j if j.proved or j.level == REFUTED else fail("after peeling: " + j.detail)
        if kind == "telescope":
            if st is None:
                return fail("a telescoping certificate needs a statement")
            step, ends = telescoped(st, validate(from_json(cert.get("G"))))
            js = [check(step, cert.get("step"), premises), check(ends, cert.get("ends"), premises)]
            if not all(x.proved for x in js):
                return fail("telescoping: " + "; ".join(x.detail for x in js if not x.proved))
            low = min(js, key=lambda x: _RANK.get(x.level, 0))
            return _j(low.level, "telescoping: the step and the ends, each by its certificate",
                      checked=low.checked, assumed=tuple(a for x in js for a in x.assumed))
        if kind == "induction":
            if st is None:
                return fail("an induction certificate needs a statement")
            one = to_json(num(1))
            start = validate(from_json(cert["from"]))
            given = cert.get("base")
            bcerts = given if isinstance(given, list) else [given]
            bases, step = inducted(st, str(cert["var"]), start,
                                   validate(from_json(cert.get("p", one))),
                                   validate(from_json(cert.get("q", one))), len(bcerts))
            js = [*(check(b, c, premises) for b, c in zip(bases, bcerts, strict=True)),
                  check(step, cert.get("step"), premises)]
            names = [f"base {k}" for k in range(len(bases))] + ["step"]
            if not all(x.level == GENERAL for x in js):
                return fail("induction: " + "; ".join(f"{w}: {x.detail}" for w, x in zip(
                    names, js, strict=True) if x.level != GENERAL))
            return _j(GENERAL, f"induction on {cert['var']} from {show(start)}: the base"
                      f"{'s' if len(bases) > 1 else ''} and the step, each by its certificate",
                      checked=js[-1].checked,
                      assumed=tuple(a for x in js for a in x.assumed))
        if kind == "instances":
            parts = cert.get("parts") or []
            if not parts:
                return fail("no instances (never vacuous)")
            for p in parts:
                one = Statement.from_json(p["statement"])
                if p.get("negated"):  # the claim is that these sides differ: a point shows it
                    j = check(one, {"kind": "exact"})
                    cex = j.counterexample or {}
                    if j.level != REFUTED or "lhs" not in cex or "undefined" in cex or any(
                            d == ("region",) for _, d in one.reals):
                        return fail(f"the instance {p.get('at')} was to differ: {j.detail}")
                    continue
                j = check(one, {"kind": "exact"} if p.get("cert") is None else p["cert"])
                if j.level == REFUTED:
                    return _j(REFUTED, f"the instance {p.get('at')} fails: {j.detail}",
                              counterexample={**{str(k): str(v) for k, v in dict(p.get("at") or {}).items()},
                                              **(j.counterexample or {})})
                if j.level != GENERAL:
                    return fail(f"the instance {p.get('at')}: {j.detail}")
            return _j(FIXED, f"{len(parts)} instance(s) ({cert.get('range', '')}): each an exact "
                             "identity on the domain or proved by its certificate",
                      checked=(str(cert.get("range", "")),))
        if kind in _OWN and _carried_names_wrong(cert):
            return fail("a name with a character the kernel reserves (~ * # [ ])")
        if kind == "affine":  # the definition it carries: lhs (rhs 1) at every degree <= max_n
            defn = Statement.from_json(cert["definition"])
            why = _names_wrong(defn)
            return fail(why) if why is not None else check_affine(defn, cert)
        from .signs import check_maps, check_nonneg, check_sign, check_sign_product, check_squares

        if kind == "nonneg":
            return check_nonneg(cert)
        if kind == "sign-product":
            return check_sign_product(cert)
        if kind == "sign":
            return check_sign(cert)
        if kind == "maps":
            return check_maps(cert)
        if kind == "squares":
            return check_squares(cert)
        if st is None:
            return fail("no statement for this certificate")
        if kind == "ideal":
            return check_ideal(st, list(cert["cofactors"]), cert.get("then"))
        if st.rels:
            return fail("a statement under relations needs an ideal certificate")
        if kind == "exact":
            return check_exact(st)
        if kind == "fixed":
            return check_fixed(st, int(cert["max_n"]), seconds)
        if kind == "refute":
            return check_refute(st, dict(cert["point"]))
        if kind == "cover":
            return check_cover(st, dict(cert["trees"]), cert.get("virtual"))
        return fail(f"unknown certificate kind {kind!r}")
    except (LeafFail, Unsupported, Undefined, Excluded, KeyError, TypeError, ValueError) as exc:
        return fail(f"certificate rejected: {type(exc).__name__}: {exc}")


__all__ = ["Judgement", "Statement", "check", "inducted", "merged", "reduced", "GENERAL", "FIXED",
           "REFUTED", "NONE", "show"]
