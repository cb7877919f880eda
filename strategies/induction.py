"""Induction on the degree with a telescoping step: the search for the kernel's certificates.

For ``lhs(n) = rhs(n)`` with sums whose ranges grow with ``n``, the kernel's ``induction``
certificate asks for a base (``n = start``) and a step ``p f(n+1) = q f(n)`` with
``f = lhs - rhs`` (:func:`casteljau.kernel.inducted`).  The step is a difference of sums over
ranges that differ by a term or two: the search splits those terms off (the kernel's ``peel``),
merges the sums over one range (:func:`casteljau.kernel.merged`) and asks Gosper's algorithm
(:mod:`.gosper`, or SymPy's ``gosper_term`` where a factor is not linear in the summation
variable; Petkovsek, Wilf, Zeilberger, *A = B*, ch. 5) for a ``G`` with
``summand(k) = G(k) - G(k+1)``, which is then the kernel's ``telescope`` certificate.  When the
right side is a hypergeometric term in ``n`` its ratio ``rhs(n+1)/rhs(n) = q/p`` gives the
multipliers (the binomial theorem: ``q = x + y``).  This is the first-order case of Zeilberger's
creative telescoping with the recurrence read off the closed form, the WZ method of *A = B*,
ch. 7.

Nothing here is trusted: a wrong ``G``, start or multiplier only fails in the kernel.
"""

from __future__ import annotations

import signal
import threading
import time
from fractions import Fraction
from typing import Any

import sympy as sp
from sympy.concrete.gosper import gosper_term

from casteljau.kernel import Statement, Unsupported, check, inducted, merged, peeled
from casteljau.kernel import polytope as P
from casteljau.kernel.normal import LeafFail, affine
from casteljau.kernel.terms import free, to_json
from casteljau.strategies.gosper import NOT_LINEAR, gosper_ratio

_ONE = ("num", Fraction(1))


def to_sympy(t: Any, ints: frozenset[str]) -> sp.Expr:
    """A kernel term as a SymPy expression (integers as integer symbols), for the search only;
    Bernstein polynomials are written out, control points and other constructs are refused."""
    tag = t[0]
    if tag == "num":
        return sp.Rational(t[1].numerator, t[1].denominator)
    if tag == "sym":
        return sp.Symbol(t[1], integer=True) if t[1] in ints else sp.Symbol(t[1])
    if tag in ("add", "mul"):
        args = [to_sympy(a, ints) for a in t[1]]
        return sp.Add(*args) if tag == "add" else sp.Mul(*args)
    if tag == "pow":
        return sp.Pow(to_sympy(t[1], ints), to_sympy(t[2], ints))
    if tag == "fact":
        return sp.factorial(to_sympy(t[1], ints))
    if tag in ("binom", "sbinom"):
        return sp.binomial(to_sympy(t[1], ints), to_sympy(t[2], ints))
    if tag == "bern":
        k, m, x = (to_sympy(a, ints) for a in t[1:])
        return sp.binomial(m, k) * x**k * (1 - x) ** (m - k)
    raise Unsupported(f"no SymPy form for {tag}")


def _binom_zero_convention(e: sp.Expr) -> sp.Expr:
    """SymPy binomials as the project's (zero outside ``0 <= k <= m``; the same for ``m >= 0``):
    the kernel's normal forms read either, the project's splits on fewer cases."""
    from casteljau.symbolic.functions import binom

    return e.replace(sp.binomial, lambda m, k: binom(m, k))


def _top_sums(t: Any) -> list[Any]:
    """The sums of ``t`` in the order :func:`casteljau.kernel.peeled` visits them (pre-order,
    through additions and products), each with its nesting depth."""
    out: list[Any] = []

    def go(u: Any, depth: int) -> None:
        if u[0] in ("add", "mul"):
            for a in u[1]:
                go(a, depth)
        elif u[0] == "sum":
            out.append((u, depth))
            go(u[1], depth + 1)

    go(t, 0)
    return out


def aligned(st: Statement, rounds: int = 3) -> tuple[Statement, list[list[str]]]:
    """``st`` with terms split off the top-level sums until they run over one range (the
    narrowest: the largest lower and the smallest upper bound where the differences are
    constants); the ``peel`` ends of each round."""
    ints = frozenset(st.ints)
    done: list[list[str]] = []
    for _ in range(rounds):
        sums = _top_sums(st.lhs) + _top_sums(st.rhs)
        spans = []
        for s, depth in sums:
            if depth == 0:
                try:
                    spans.append((affine(s[3], ints), affine(s[4], ints)))
                except LeafFail:
                    return st, done
        if len(spans) < 2:
            return st, done
        lo = max((f for f, _ in spans), key=lambda f: f[1])
        hi = min((g for _, g in spans), key=lambda g: g[1])
        ends, change = [], False
        for s, depth in sums:
            end = "none"
            if depth == 0:
                f, g = affine(s[3], ints), affine(s[4], ints)
                dl, dh = P.add(f, P.scale(lo, -1)), P.add(g, P.scale(hi, -1))
                if dl[0] or dh[0]:
                    return st, done  # ranges that differ by more than a constant
                end = "first" if dl[1] < 0 else "last" if dh[1] > 0 else "none"
            change |= end != "none"
            ends.append(end)
        if not change:
            return st, done
        st, _ = peeled(st, ends)
        done.append(ends)
    return st, done


def telescoping_step(st: Statement, seconds: float) -> dict[str, Any] | None:
    """A certificate for ``st`` (a difference of sums over ranges that differ by a few terms):
    ``peel`` to one range, then ``telescope`` the merged summand with Gosper's ``G``."""
    from casteljau.strategies.kernel_bridge import search_cover

    t0 = time.monotonic()
    try:
        st2, rounds = aligned(st)
        v, lo, hi, body, rest = merged(st2)
        ints = frozenset(st2.ints) | {v}
        D = to_sympy(body, ints)
    except (Unsupported, LeafFail):
        return None
    k = sp.Symbol(v, integer=True)
    terms = sp.Add.make_args(D)
    if D == 0:  # the merged summands cancel: G = 0, and the split-off terms are the step
        candidates = [sp.S.Zero]
    else:
        try:
            base = terms[0]
            ratio = sp.factor(sp.combsimp(sp.Add(*(sp.combsimp(a / base) for a in terms))))
            if not ratio.is_rational_function(k):
                return None
            R = gosper_ratio(base, ratio, k)
            if R is NOT_LINEAR:
                R = _limited(lambda: gosper_term(base * ratio, k), seconds / 2)
        except Exception:  # noqa: BLE001 - SymPy's search failing (or out of time): no certificate
            return None
        if R is None:
            return None
        candidates = _candidates(-R * base * ratio, k, terms)
    from casteljau.kernel import from_sympy, telescoped

    for G in candidates:
        left = seconds - (time.monotonic() - t0)
        if left <= 0:
            return None
        try:
            g = from_sympy(G)
            parts = telescoped(st2, g)
        except (Unsupported, LeafFail, ValueError):
            continue
        certs = []
        for part in parts:
            try:
                cover, _ = search_cover(part, left / 2)
            except (Unsupported, LeafFail):
                cover = None
            if cover is None:
                break
            certs.append(cover)
        else:
            cert: dict[str, Any] = {"kind": "telescope", "G": to_json(g), "step": certs[0],
                                    "ends": certs[1]}
            for ends in reversed(rounds):
                cert = {"kind": "peel", "ends": ends, "then": cert}
            if check(st, cert).proved:
                return cert
    return None


class _OutOfTime(Exception):
    pass


def _limited(fn: Any, seconds: float) -> Any:
    """``fn()`` stopped after ``seconds`` (by a timer signal, in the main thread only; SymPy's
    Gosper can take minutes on a summand with several parameters)."""
    if threading.current_thread() is not threading.main_thread() or seconds <= 0:
        return fn()

    def stop(*_: Any) -> None:
        raise _OutOfTime

    outer, _ = signal.getitimer(signal.ITIMER_REAL)  # a caller's timer (a benchmark's) is kept
    start = time.monotonic()
    old = signal.signal(signal.SIGALRM, stop)
    signal.setitimer(signal.ITIMER_REAL, min(seconds, outer) if outer > 0 else seconds)
    try:
        return fn()
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)
        if outer > 0:  # what remains of the caller's timer; past due, it fires at once
            signal.setitimer(signal.ITIMER_REAL, max(outer - (time.monotonic() - start), 1e-6))


def _candidates(G: sp.Expr, k: sp.Symbol, terms: tuple[sp.Expr, ...]) -> list[sp.Expr]:
    """Forms of Gosper's ``G`` without a removable pole: SymPy's simplification, and ``G`` as a
    polynomial in ``k`` (over a denominator free of ``k``) times a shift of one of the summand's
    terms (``(n+1)!/((k-2)! (n+1-k)!)`` is ``k (k-1) binom(n+1, k)``, defined at ``k = 0, 1``)."""
    out = []
    for term in terms:
        for b in (0, -1, 1, -2, 2):
            shifted = term.subs(k, k + b)
            c = sp.factor(sp.combsimp(G / shifted))
            num, den = sp.fraction(c)
            if k not in den.free_symbols and num.is_polynomial(k):
                out.append(_binom_zero_convention(sp.expand(num) / den * shifted))
    for e in (sp.simplify(G), sp.combsimp(G)):
        out.append(_binom_zero_convention(e))
    seen, uniq = set(), []
    for e in out:
        if e not in seen:
            seen.add(e)
            uniq.append(e)
    return uniq


def _multipliers(st: Statement, var: str) -> list[tuple[Any, Any]]:
    """``(p, q)`` to try: 1 and 1, then ``c(var+1)/c(var) = q/p`` where ``c``, one side, is a
    term without sums (``p`` the denominator, affine in the integers; ``q`` the numerator)."""
    from casteljau.kernel import from_sympy

    out = [(_ONE, _ONE)]
    closed = [side for side in (st.rhs, st.lhs) if not _top_sums(side)]
    if len(closed) != 1:
        return out
    ints = frozenset(st.ints)
    try:
        r = to_sympy(closed[0], ints)
        n = sp.Symbol(var, integer=True)
        ratio = sp.factor(sp.combsimp(r.subs(n, n + 1) / r))
    except Exception:  # noqa: BLE001 - no ratio, no multiplier
        return out
    num, den = sp.fraction(ratio)
    if ratio == 1 or not num.is_polynomial() or not den.is_polynomial():
        return out
    for sign in (1, -1):  # p >= 1 is wanted: the sign SymPy's factor gave may be the other
        try:
            out.append((from_sympy(sp.expand(sign * den)), from_sympy(sp.expand(sign * num))))
        except Unsupported:
            pass
    return out


def _starts(st: Statement, var: str) -> list[Any]:
    """The lower bounds ``var >= a`` the domain states (``a`` free of ``var``)."""
    from casteljau.kernel.normal import _lin_term

    out = []
    for f in st.cell().ineqs:
        if f[0].get(var) == 1:
            a = P.scale(P.add(f, P.lin({var: 1}), -1), -1)
            out.append(_lin_term(a))
    return out


def _singletons_peeled(st: Statement, seconds: float) -> dict[str, Any] | None:
    """A cover of ``st`` with each sum of one term (equal bounds, as the base ``n = i`` makes
    them) split into that term and an empty rest."""
    from casteljau.strategies.kernel_bridge import _peeled_cover

    ints = frozenset(st.ints)
    ends = []
    for s, depth in _top_sums(st.lhs) + _top_sums(st.rhs):
        try:
            one = depth == 0 and affine(s[3], ints) == affine(s[4], ints)
        except LeafFail:
            one = False
        ends.append("first" if one else "none")
    got = _peeled_cover(st, seconds, ends)
    return got[0] if got is not None else None


def induction_certificate(st: Statement, seconds: float, depth: int = 0) -> dict[str, Any] | None:
    """An ``induction`` certificate for ``st``: on an integer without an upper bound that a
    summation bound mentions, from a lower bound the domain states, with a telescoping step."""
    from casteljau.strategies.kernel_bridge import general

    if st.rels or st.lets or depth > 1:
        return None
    t0 = time.monotonic()
    sums = _top_sums(st.lhs) + _top_sums(st.rhs)
    grows = set().union(*(free(s[3]) | free(s[4]) for s, _ in sums)) if sums else set()
    for var in [v for v in st.unbounded() if v in grows]:
        for start in _starts(st, var):
            for p, q in _multipliers(st, var):
                left = seconds - (time.monotonic() - t0)
                if left <= 0:
                    return None
                for m in (1, 2, 3):  # m bases where p >= 1 only from start + m - 1 (p = n)
                    try:
                        bases, step = inducted(st, var, start, p, q, m)
                        break
                    except (Unsupported, LeafFail):
                        continue
                else:
                    continue
                step_cert = telescoping_step(step, left / 2)
                if step_cert is None:
                    continue
                base_certs = []
                for base in bases:
                    base_cert, j = general(base, max(left / (2 * m), 1.0), induct=depth + 1)
                    if base_cert is None or not j.proved:
                        base_cert = _singletons_peeled(base, max(left / (2 * m), 1.0))
                    if base_cert is None:
                        break
                    base_certs.append(base_cert)
                else:
                    cert = {"kind": "induction", "var": var, "from": to_json(start),
                            "p": to_json(p), "q": to_json(q),
                            "base": base_certs[0] if m == 1 else base_certs, "step": step_cert}
                    if check(st, cert).proved:
                        return cert
    return None
