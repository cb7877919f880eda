"""Helpers for jaklic2013 §3.5-3.10 (derivatives, blossoms, subdivision, degree elevation).

Strategies added here (nothing in ``symbolic/`` is changed; every step reuses its provers):

* :class:`MergedSum` -- a :class:`SumIdentity` whose general proof, where the engine's one-to-one
  block matching fails because one point occurs in several blocks over the same range, merges
  those blocks: for each subscript range the coefficient identity ``sum_k L_k = sum_m R_m`` is
  proved by writing every term as ``rho * T`` (``T`` the first right-hand term, ``rho`` a
  rational function found by ``combsimp`` and then *verified* by the term prover on the whole
  range, boundary cases split) and checking ``sum rho_L = sum rho_R`` by exact rational-function
  arithmetic.  Its exact check may run over a grid of several parameters (``grid``).
* :class:`TermSum` -- the same coefficient argument for a bare identity ``T_1 + T_2 = T_3``.
* :class:`DerivativeFixed` -- ``d^r/dt^r lhs = rhs`` for each fixed ``n`` (and ``r``), by exact
  differentiation of the expanded python-flint polynomials.
* :class:`BlossomFixed` -- a statement about the blossom of a degree-``n`` curve for each fixed
  ``n`` in ``degrees``: the blossom is built by the generalized de Casteljau algorithm with
  independent symbolic control points and arguments, and the statement is a polynomial identity
  over Q checked by expansion (exact arithmetic).
"""

from __future__ import annotations

import random
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import sympy as sp

from casteljau.proofs import numcheck
from casteljau.proofs.outcome import FAILED, NA, PROVED, REFUTED, NumericOutcome, Outcome
from casteljau.proofs.strategies import SumIdentity
from casteljau.symbolic.exact import Exact
from casteljau.symbolic.functions import Binomial, bern
from casteljau.symbolic.linear import LinearDomain
from casteljau.symbolic.sums import (
    Block,
    ParamSplit,
    SumShapeError,
    blocks_of,
    canonical,
    same_domain,
    specialize,
)
from casteljau.symbolic.terms import prove_term_identity


def _to_gamma(e: sp.Expr) -> sp.Expr:
    e = e.replace(lambda z: isinstance(z, bern), lambda z: z.unfold())
    return e.replace(lambda z: isinstance(z, Binomial), lambda z: z.to_factorials())


def _ratio(x: sp.Expr, ref: sp.Expr, dom: LinearDomain | None = None) -> sp.Expr:
    """A candidate ``rho`` with ``x = rho * ref`` (only a hint: the term prover verifies it)."""
    q = sp.combsimp(sp.powsimp(_to_gamma(x) / _to_gamma(ref), force=True))
    q = sp.expand_func(q)
    if q.has(sp.binomial, sp.factorial, sp.gamma, sp.RisingFactorial, sp.FallingFactorial):
        return None
    num, den = sp.fraction(sp.cancel(sp.expand_power_base(q, force=True)))
    return _signed_factor(num, dom) / _signed_factor(den, dom)


def _signed_factor(p: sp.Expr, dom: LinearDomain | None = None) -> sp.Expr:
    """``p`` as a product of factors with a positive constant (a sign is absorbed by a linear
    factor), the shape the term normalizer compares."""
    c, facs = sp.factor_list(sp.expand(p))
    facs = list(facs)
    if dom is not None:  # factors negative on the domain are written with the sign outside
        for q, (f, e) in enumerate(facs):
            try:
                neg = sp.Poly(f).total_degree() == 1 and dom.implies(sp.expand(-f - 1)) is not None
            except Exception:  # noqa: BLE001 - not a linear form in the indices: left as it is
                neg = False
            if neg:
                facs[q] = (sp.expand(-f), e)
                c = c * (-1) ** e
    if c < 0 and dom is None:
        for q, (f, e) in enumerate(facs):
            if e % 2 == 1:
                facs[q] = (sp.expand(-f), e)
                c = -c
                break
    return sp.Mul(c, *[f**e for f, e in facs])


def _zero_binomials(e: sp.Expr, dom: LinearDomain) -> sp.Expr:
    """Binomials whose lower index is shown (Farkas) < 0 or > the upper one are 0 (convention)."""
    def zero(z: sp.Expr) -> bool:
        if not isinstance(z, Binomial):
            return False
        m, kk = z.args
        return dom.implies(-kk - 1) is not None or dom.implies(sp.expand(kk - m - 1)) is not None

    return e.replace(zero, lambda z: sp.S.Zero)


def _pin(e: sp.Expr, dom: LinearDomain) -> sp.Expr:
    """``e`` with the variables fixed by the domain's equalities substituted (for the ratio hint)."""
    d = dom
    while d.eqs:
        h = d.eqs[0]
        if sp.expand(h) == 0:
            d = LinearDomain(d.variables, list(d.ineqs), list(d.eqs[1:]))
            continue
        v, val = d.solve_eq(h)
        e = e.subs(v, val)
        d = d.subs({v: val}, tuple(w for w in d.variables if w != v))
    return e


def _strip(x: sp.Expr, cont: tuple) -> sp.Expr:
    """``x`` without its factors that are plain polynomials in the continuous variables."""
    keep = [f for f in sp.Mul.make_args(sp.factor_terms(x))
            if not (f.free_symbols <= set(cont))]
    return sp.Mul(*keep)


def _pieces(dom: LinearDomain, splits: tuple[sp.Expr, ...]) -> list[tuple[str, LinearDomain]]:
    out = [("", dom)]
    for f in splits:
        nxt = []
        for label, d in out:
            for lab, piece in ((f"{f} >= 0", d.with_ineq(f)), (f"{f} <= -1", d.with_ineq(-f - 1))):
                if not piece.is_empty():
                    nxt.append(((label + "; " if label else "") + lab, piece))
        out = nxt
    return out


def prove_term_sum(left: list[sp.Expr], right: list[sp.Expr], dom: LinearDomain,
                   cont: tuple[sp.Symbol, ...], nonzero: frozenset, prefer: tuple = (),
                   splits: tuple[sp.Expr, ...] = ()) -> tuple[bool, list[str]]:
    """``sum(left) == sum(right)`` on ``dom``: on each piece of the domain cut by ``splits``,
    binomials shown zero are dropped, and every term is written as ``rho * T`` for one term
    ``T`` (``rho`` verified by the term prover); then ``sum rho_left = sum rho_right``."""
    lines: list[str] = []
    for label, piece in _pieces(dom, splits):
        L = [_zero_binomials(x, piece) for x in left]
        R = [_zero_binomials(x, piece) for x in right]
        lines.append(f"piece {label or 'whole domain'}")
        live = [x for x in L + R if x != 0]
        if not live:
            lines.append("  every term vanishes (zero convention)")
            continue
        done = _pairwise([x for x in L if x != 0], [x for x in R if x != 0], piece, cont, nonzero,
                         prefer, lines)
        cands = [x for x in R if x != 0] + [x for x in L if x != 0]
        cands += [_strip(x, cont) for x in cands]
        for ref in [] if done else cands:
            rhos = []
            for x in L + R:
                rho = sp.S.Zero if x == 0 else _ratio(_pin(x, piece), _pin(ref, piece), piece)
                rhos.append(rho)
            if any(rho is None for rho in rhos):
                continue
            if any(sp.fraction(sp.together(rho))[1].free_symbols & set(cont) for rho in rhos):
                continue
            sub, ok = [], True
            for pos, (x, rho) in enumerate(zip(L + R, rhos, strict=True)):
                if x == 0:
                    continue
                tp = _term(x, rho * ref, piece, cont, nonzero, prefer)
                sub.append(f"  term {pos}: = ({rho}) * T [{'ok' if tp.proved else 'FAIL'}, "
                           f"{tp.count_cases()} case(s)]")
                if not tp.proved:
                    sub.append(tp.summary(2))
                    ok = False
                    break
            if not ok:
                lines += sub
                continue
            diff = sp.cancel(sp.Add(*rhos[:len(L)]) - sp.Add(*rhos[len(L):]))
            sub.append(f"  T = {ref}; sum of left ratios - sum of right ratios = {diff}")
            lines += sub
            if diff == 0:
                done = True
                break
        if not done:
            return False, lines
    return True, lines


def _blocks(expr: sp.Expr, params: tuple, pdom: LinearDomain) -> list[Block]:
    """The engine's blocks, with each coefficient's denominator re-factored (``blocks_of``
    expands a denominator ``(n+k+1) binom(..)`` into a sum, which the term normalizer rejects)."""
    return [Block(c.bound, c.domain, c.base, c.point, sp.factor_terms(c.coeff))
            for c in blocks_of(expr, params, pdom)]


def _term(x: sp.Expr, y: sp.Expr, dom: LinearDomain, cont: tuple, nonzero: frozenset,
          prefer: tuple) -> Any:
    """The term prover; an input it cannot parse counts as not proved (never as proved)."""
    from casteljau.symbolic.terms import TermProof

    try:
        return prove_term_identity(x, y, dom, cont, nonzero, prefer=prefer)
    except (sp.PolynomialError, ValueError, TypeError) as exc:
        return TermProof(False, str(dom), failure=f"term prover rejected the input: {exc}")


def _pairwise(L: list, R: list, dom: LinearDomain, cont: tuple, nonzero: frozenset, prefer: tuple,
              lines: list[str]) -> bool:
    """Each left term equals a distinct right term (a matching, each pair by the term prover)."""
    if len(L) != len(R):
        return False
    free = list(range(len(R)))
    for pos, x in enumerate(L):
        for q in free:
            if _term(x, R[q], dom, cont, nonzero, prefer).proved:
                lines.append(f"  left term {pos} = right term {q} (term prover)")
                free.remove(q)
                break
        else:
            return False
    return True


def _cut(c: Any, cuts: tuple) -> list[Any]:
    """Cut a canonical block's range by the hyperplanes ``f = 0`` (pieces f <= -1, f = 0, f >= 1)."""
    out = [c]
    for f in cuts:
        if sp.expand(f).is_number:  # a constant form cuts nothing
            continue
        nxt = []
        for d in out:
            for dom in (d.domain.with_ineq(-f - 1), d.domain.with_eq(f), d.domain.with_ineq(f - 1)):
                if not dom.is_empty():
                    nxt.append(type(d)(d.zvars, dom, d.coeff, d.base))
        out = nxt
    return out


def _vanishes(c: Any) -> bool:
    """On its range (equalities substituted, binomials shown zero dropped) the coefficient is
    exactly 0."""
    return sp.cancel(_pin(_zero_binomials(c.coeff, c.domain), c.domain)) == 0


def merge_prove(lhs: sp.Expr, rhs: sp.Expr, params: tuple, pdom: LinearDomain,
                cont: tuple[sp.Symbol, ...], nonzero: frozenset, splits: tuple = (),
                cuts: tuple = (), depth: int = 0) -> tuple[bool, list[str]]:
    steps: list[str] = []
    try:
        lb = specialize(_blocks(lhs, params, pdom), params, cont, nonzero, True, steps)
        rb = specialize(_blocks(rhs, params, pdom), params, cont, nonzero, True, steps)
        lc = [canonical(c, params) for c in lb]
        rc = [canonical(c, params) for c in rb]
        lc = [p for c in lc for p in _cut(c, cuts)]
        rc = [p for c in rc for p in _cut(c, cuts)]
    except ParamSplit as ps:  # a split on the parameters alone: both cases, as the engine does
        if depth > 4:
            return False, steps + [f"too many parameter splits ({ps})"]
        sp_ = ps.split
        ok = True
        for label, dom in ((f"{sp_.form} = {sp_.value}", pdom.with_eq(sp_.form - sp_.value)),
                           (f"{sp_.form} >= {sp_.value + 1}",
                            pdom.with_ineq(sp_.form - sp_.value - 1))):
            if dom.is_empty():
                steps.append(f"case {label}: empty")
                continue
            if dom.eqs:
                v, val = dom.solve_eq(dom.eqs[0])
                sub_params = tuple(q for q in params if q != v)
                sub_dom = LinearDomain(sub_params, [sp.expand(g.subs(v, val)) for g in dom.ineqs],
                                       [sp.expand(h.subs(v, val)) for h in dom.eqs[1:]])
                good, sub = merge_prove(lhs.subs(v, val), rhs.subs(v, val), sub_params, sub_dom,
                                        cont, nonzero, tuple(f.subs(v, val) for f in splits),
                                        tuple(f.subs(v, val) for f in cuts), depth + 1)
            else:
                good, sub = merge_prove(lhs, rhs, params, dom, cont, nonzero, splits, cuts,
                                        depth + 1)
            steps.append(f"case {label}: {'ok' if good else 'FAIL'}")
            steps += ["    " + x for x in sub]
            ok = ok and good
        return ok, steps
    except SumShapeError as exc:
        return False, steps + [f"cannot bring to blocks: {exc}"]
    groups: list[tuple[Any, list, list]] = []
    for side, blocks in ((0, lc), (1, rc)):
        for c in blocks:
            for g in groups:
                if g[0].base == c.base and same_domain(g[0].domain, c.domain):
                    g[1 + side].append(c)
                    break
            else:
                groups.append((c, [c] if side == 0 else [], [c] if side == 1 else []))
    ok = True
    for ref, left, right in groups:
        steps.append(f"point {ref.base} over {ref.domain}: {len(left)} block(s) left, "
                     f"{len(right)} right, merged")
        if not left or not right:
            total = sp.Add(*[c.coeff.subs(dict(zip(c.zvars, ref.zvars, strict=True)))
                             for c in left + right])
            if _vanishes(type(ref)(ref.zvars, ref.domain, total, ref.base)):
                steps.append("  on one side only, and the coefficients there sum to exactly 0")
                continue
            steps.append("  a range occurs on one side only")
            return False, steps
        zs = ref.zvars
        L = [c.coeff.subs(dict(zip(c.zvars, zs, strict=True))) for c in left]
        R = [c.coeff.subs(dict(zip(c.zvars, zs, strict=True))) for c in right]
        good, lines = prove_term_sum(L, R, ref.domain, cont, nonzero, prefer=zs, splits=splits)
        steps += ["  " + s for s in lines]
        ok = ok and good
        if not ok:
            return False, steps
    return ok, steps


@dataclass
class MergedSum(SumIdentity):
    """:class:`SumIdentity` with merged blocks (see the module docstring) and a parameter grid."""

    grid: Callable[[int], list[dict[sp.Symbol, int]]] | None = None
    #: hyperplanes ``f = 0`` in the canonical subscripts ``z0, ...`` and the parameters cutting the
    #: block ranges before merging (boundary terms), each piece proved separately
    cuts: tuple[sp.Expr, ...] = ()
    #: linear forms in the canonical subscripts ``z0, ...`` and the parameters that cut the
    #: coefficient ranges into pieces (``f >= 0`` / ``f <= -1``)
    splits: tuple[sp.Expr, ...] = ()

    def prove(self, claim: Any) -> Outcome:
        try:
            first = super().prove(claim)
        except (sp.PolynomialError, ValueError, TypeError) as exc:  # the engine's normalizer
            first = Outcome(FAILED, "sum algebra", f"engine sum prover raised: {exc}")
        if first.status == PROVED or not self.general:
            return first
        ok, steps = merge_prove(self.lhs, self.rhs, self.params, self._pd(), self.cont,
                                frozenset(self.nonzero), self.splits, self.cuts)
        return Outcome(PROVED if ok else FAILED,
                       "sum algebra: re-index by subscripts, merge the blocks of each point over "
                       "the same range, coefficient identity as a sum of verified term ratios",
                       f"{len([s for s in steps if s.lstrip().startswith('point')])} merged range(s)",
                       "\n".join(steps), checked=[f"all {', '.join(map(str, self.params))} in "
                                                  "the domain"])

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        if self.grid is None:
            return super().exact(claim, max_n, rng)
        E = Exact(self.cont)
        envs = self.grid(max_n)
        for env in envs:
            a, bb = E.evaluate(self.lhs, env), E.evaluate(self.rhs, env)
            diff = E.difference(a, bb)
            if diff:
                key = sorted(diff, key=str)[0]
                return Outcome(REFUTED, "exact expansion (python-flint fmpq_mpoly)",
                               f"differs at {env}", counterexample={
                                   **{str(k): v for k, v in env.items()},
                                   "point": str(key), "difference": str(diff[key])},
                               checked=[str(env)])
        return Outcome(PROVED, "exact expansion over Q (python-flint fmpq_mpoly)",
                       f"equal at all {len(envs)} parameter points with n <= {max_n}",
                       checked=[str(e) for e in envs])


@dataclass
class TermSum:
    """``sum(left) == sum(right)`` between hypergeometric terms on an index domain."""

    left: tuple[sp.Expr, ...]
    right: tuple[sp.Expr, ...]
    domain: LinearDomain
    splits: tuple[sp.Expr, ...] = ()
    points: Callable[[int], list[dict[sp.Symbol, int]]] | None = None

    def prove(self, claim: Any) -> Outcome:
        ok, lines = prove_term_sum(list(self.left), list(self.right), self.domain, (),
                                   frozenset(), splits=self.splits)
        return Outcome(PROVED if ok else FAILED, "coefficient identity: each term a verified "
                       "rational multiple of one term, ratios summing exactly",
                       f"{len(self.left) + len(self.right)} term ratios", "\n".join(lines))

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        pts = self.points(max_n) if self.points else []
        for env in pts:
            a = sum((sp.sympify(x).subs(env) for x in self.left), sp.S.Zero)
            c = sum((sp.sympify(x).subs(env) for x in self.right), sp.S.Zero)
            if sp.nsimplify(a - c) != 0:
                return Outcome(REFUTED, "exact evaluation", f"differs at {env}",
                               counterexample={**{str(k): v for k, v in env.items()},
                                               "lhs": str(a), "rhs": str(c)})
        return Outcome(PROVED if pts else NA, "exact evaluation over Q",
                       f"equal at {len(pts)} index points", checked=[f"n <= {max_n}"])

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        return numcheck.check(claim, digits, seed)


@dataclass
class DerivativeFixed:
    """``d^r/dt^r lhs == rhs`` for each fixed degree (``grid`` gives the parameter values)."""

    lhs: sp.Expr
    rhs: sp.Expr
    t: sp.Symbol
    order: sp.Expr
    cont: tuple[sp.Symbol, ...]
    grid: Callable[[int], list[dict[sp.Symbol, int]]]

    def prove(self, claim: Any) -> Outcome:
        return Outcome(NA, "no general proof (derivative of a sum with symbolic degree)")

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        E = Exact(self.cont)
        pos = self.cont.index(self.t)
        envs = self.grid(max_n)
        for env in envs:
            a = E.evaluate(self.lhs, env)
            rr = int(sp.sympify(self.order).subs(env))
            parts = dict(a.parts)
            for _ in range(rr):
                parts = {key: p.derivative(pos) for key, p in parts.items()}
            bb = E.evaluate(self.rhs, env)
            zero = E.ctx.constant(0)
            for key in set(parts) | set(bb.parts):
                if parts.get(key, zero) != bb.parts.get(key, zero):
                    return Outcome(REFUTED, "exact differentiation over Q", f"differs at {env}",
                                   counterexample={**{str(k): v for k, v in env.items()},
                                                   "point": str(key)})
        return Outcome(PROVED, "exact differentiation of the expanded polynomials over Q",
                       f"equal at all {len(envs)} parameter points with n <= {max_n}",
                       checked=[str(e) for e in envs])

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        return numcheck.check(claim, digits, seed)


# -- blossoms for fixed degree ------------------------------------------------------------------


def pts(deg: int) -> list[sp.Symbol]:
    """Independent scalar control points (one symbol per point stands for every coordinate)."""
    return list(sp.symbols(f"b0:{deg + 1}"))


def casteljau_column(points: list[sp.Expr], args: list[sp.Expr]) -> list[sp.Expr]:
    """The column after the generalized de Casteljau steps with parameters ``args`` in turn."""
    col = list(points)
    for a in args:
        col = [sp.expand((1 - a) * col[q] + a * col[q + 1]) for q in range(len(col) - 1)]
    return col


def blossom(points: list[sp.Expr], args: list[sp.Expr]) -> sp.Expr:
    col = casteljau_column(points, args)
    assert len(col) == 1, "a blossom of degree n takes n arguments"
    return col[0]


def curve(points: list[sp.Expr], x: sp.Expr) -> sp.Expr:
    m = len(points) - 1
    return sp.expand(sum(p * sp.binomial(m, q) * x**q * (1 - x) ** (m - q)
                         for q, p in enumerate(points)))


@dataclass
class BlossomFixed:
    """For each degree in ``degrees``: ``check(deg)`` returns pairs ``(lhs, rhs)`` of polynomials
    (built from :func:`blossom`) that must expand to the same polynomial over Q."""

    check: Callable[[int], list[tuple[sp.Expr, sp.Expr, str]]]
    degrees: tuple[int, ...] = (1, 2, 3, 4)

    def prove(self, claim: Any) -> Outcome:
        return Outcome(NA, f"statement for fixed degrees {list(self.degrees)} only")

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        count = 0
        for deg in self.degrees:
            for lhs, rhs, where in self.check(deg):
                diff = sp.cancel(sp.together(sp.expand(lhs - rhs)))
                count += 1
                if diff != 0:
                    free = sorted(sp.sympify(lhs).free_symbols | sp.sympify(rhs).free_symbols,
                                  key=str)
                    pt = {s: sp.Rational(rng.randint(-9, 9), rng.randint(1, 7)) for s in free}
                    while diff.subs(pt) == 0:
                        pt = {s: sp.Rational(rng.randint(-9, 9), rng.randint(1, 7)) for s in free}
                    return Outcome(REFUTED, "exact polynomial expansion over Q",
                                   f"differs at degree {deg} ({where})", counterexample={
                                       "n": deg, "where": where,
                                       **{str(k): str(v) for k, v in pt.items()},
                                       "lhs": str(lhs.subs(pt)), "rhs": str(rhs.subs(pt))},
                                   checked=[deg])
        return Outcome(PROVED, "exact polynomial expansion over Q (generalized de Casteljau "
                       "with symbolic points and arguments)",
                       f"{count} identities for n in {list(self.degrees)}",
                       checked=list(self.degrees))

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        return numcheck.check(claim, digits, seed)


# -- numeric side (mpmath and casteljau.numeric only) -------------------------------------------


def num_points(S: Any, deg: int) -> list[tuple]:
    """``deg + 1`` sample points of R^3 taken from the sample's random net (row ``j + k = n``)."""
    net = S.b
    m = S.n
    out = [net[(q, m - q)] for q in range(m + 1)]
    while len(out) < deg + 1:
        out += [net[(q, 0)] for q in range(m + 1)]
    return out[:deg + 1]


def num_blossom(points: list[tuple], args: list[Any]) -> tuple:
    col = [tuple(points[q]) for q in range(len(points))]
    for a in args:
        col = [tuple((1 - a) * x + a * y for x, y in zip(col[q], col[q + 1], strict=True))
               for q in range(len(col) - 1)]
    return col[0]


# -- limits for fixed degree ---------------------------------------------------------------------

_x, _h = sp.symbols("x h", positive=True)


def falling_ratio(nn: int, jj: int, i: sp.Symbol, r: sp.Symbol) -> sp.Expr:
    """``binom(r, i-j)/binom(r+n, i)`` for fixed ``n, j`` as a finite product (on j <= i <= r+j):
    ``prod_{a<j} (i-a) * prod_{a<n-j} (r+n-i-a) / prod_{a=1..n} (r+a)``."""
    num = sp.Mul(*[i - a for a in range(jj)]) * sp.Mul(*[r + nn - i - a for a in range(nn - jj)])
    return num / sp.Mul(*[r + a for a in range(1, nn + 1)])


def limit_at_infinity(expr: sp.Expr, nn: int, i: sp.Symbol, r: sp.Symbol,
                      ) -> tuple[bool, sp.Expr, str]:
    """The limit of a rational function of ``(i, r)`` as ``r -> oo`` with ``i/(n+r) -> x``: with
    ``h = 1/(n+r)`` and ``i = x/h + e`` the function is a rational ``G(x, e h, h)``; its
    denominator at ``h = 0`` is checked nonzero for ``0 < x < 1`` (a constant times powers of
    ``x`` and ``1 - x``), so ``G`` is continuous there and the limit is ``G(x, 0)``.  The offset
    ``e = i - x (n + r)`` is only required to satisfy ``e h -> 0``; it enters as ``y = e h``."""
    y = sp.Symbol("y")
    g = sp.cancel(sp.together(expr.subs({i: (_x + y) / _h, r: 1 / _h - nn}, simultaneous=True)))
    num, den = sp.fraction(g)
    num0, den0 = sp.expand(num.subs({_h: 0, y: 0})), sp.expand(den.subs({_h: 0, y: 0}))
    c, facs = sp.factor_list(den0)
    ok_den = c != 0 and all(sp.expand(f - _x) == 0 or sp.expand(f - (1 - _x)) == 0
                            or sp.expand(f + (1 - _x)) == 0 for f, _ in facs)
    if not ok_den:
        return False, sp.nan, f"denominator at h = 0 is {sp.factor(den0)}"
    return True, sp.cancel(num0 / den0), f"G(x, 0) with denominator {sp.factor(den0)}"


@dataclass
class LimitFixed:
    """For each fixed ``n <= min(max_n, top)``: ``items(n)`` gives ``(printed, product, domain,
    target, label)``; ``printed == product`` is proved by the term prover on ``domain`` (symbolic
    ``i, r``), and ``limit_at_infinity(product) == target`` exactly."""

    items: Callable[[int], list[tuple[sp.Expr, sp.Expr, LinearDomain | None, sp.Expr, str]]]
    i: sp.Symbol
    r: sp.Symbol
    top: int = 12
    numeric_check: Callable[[int, int], NumericOutcome] | None = None

    def prove(self, claim: Any) -> Outcome:
        return Outcome(NA, "no general proof in n: the limit is computed for each fixed n")

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        done = []
        for nn in range(0, min(max_n, self.top) + 1):
            for printed, product, dom, target, label in self.items(nn):
                if dom is not None:
                    tp = _term(printed, product, dom, (), frozenset(), ())
                    if not tp.proved:
                        return Outcome(FAILED, "term prover", f"n = {nn}, {label}: {tp.failure}",
                                       tp.summary())
                ok, lim, why = limit_at_infinity(product, nn, self.i, self.r)
                if not ok:
                    return Outcome(FAILED, "limit of a rational function", f"n = {nn}, {label}: {why}")
                if sp.expand(lim - target.subs(sp.Symbol("t", real=True), _x)) != 0:
                    return Outcome(REFUTED, "exact limit of a rational function",
                                   f"n = {nn}, {label}: limit {lim}",
                                   counterexample={"n": nn, "where": label, "limit": str(lim),
                                                   "printed": str(target)}, checked=[nn])
            done.append(nn)
        return Outcome(PROVED, "finite product (term prover, symbolic i and r) and exact limit of a "
                       "rational function continuous at h = 1/(n+r) = 0",
                       f"every j for n = 0..{done[-1]}", checked=done)

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        assert self.numeric_check is not None
        return self.numeric_check(digits, seed)


@dataclass
class ExactCheck:
    """An exact check for fixed values (``check(max_n, rng) -> (ok, counterexample, text)``);
    nothing is proved in general.  ``numeric_check`` replaces the sampled numeric check."""

    check: Callable[[int, random.Random], tuple[bool, dict | None, str]]
    numeric_check: Callable[[int, int], NumericOutcome] | None = None

    def prove(self, claim: Any) -> Outcome:
        return Outcome(NA, "no general proof attempted")

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        if self.check is None:
            return Outcome(NA, "no exact method")
        ok, cex, text = self.check(max_n, rng)
        return Outcome(PROVED if ok else REFUTED, "exact arithmetic over Q at fixed values", text,
                       counterexample=cex)

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        if self.numeric_check is not None:
            return self.numeric_check(digits, seed)
        return numcheck.check(claim, digits, seed)
