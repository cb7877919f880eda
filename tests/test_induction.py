"""Induction on the degree with a telescoping step: the kernel's ``induction``, ``telescope`` (of
merged sums) and ``peel`` certificates, the search for them, and the ways they must fail."""

from __future__ import annotations

from fractions import Fraction
from math import comb

import sympy as sp

from casteljau.kernel import GENERAL, REFUTED, Statement, check, inducted, merged
from casteljau.kernel.terms import Unsupported, from_json, to_json
from casteljau.model.claim import IndexRange, Interval, Natural, Real
from casteljau.strategies import kernel_bridge as kb
from casteljau.strategies.induction import induction_certificate
from casteljau.symbolic.functions import bern, binom

n, k, i = sp.symbols("n k i", integer=True)
t, x, y = sp.symbols("t x y")
NAT = {n: Natural(0)}


def st_of(lhs, rhs, ints=(n,), symbols=None, cons=()):
    return kb.make_statement(lhs, rhs, ints, list(cons), {**NAT, **(symbols or {})})


def proved(st: Statement) -> tuple[dict | None, str]:
    cert, j = kb.general(st, seconds=40)
    return cert, j.level


UNITY = st_of(sp.Sum(bern(k, n, t), (k, 0, n)), 1, symbols={t: Interval(0, 1)})
TWO = st_of(sp.Sum(binom(n, k), (k, 0, n)), 2**n)


def test_partition_of_unity_by_induction_rechecked_from_json():
    cert, level = proved(UNITY)
    assert level == GENERAL and cert["kind"] == "induction" and cert["var"] == "n"
    again = Statement.from_json(UNITY.to_json())
    assert check(again, cert).level == GENERAL


def test_the_binomial_theorem_and_its_multiplier():
    st = st_of(sp.Sum(binom(n, k) * x**k * y ** (n - k), (k, 0, n)), (x + y) ** n,
               symbols={x: Real(), y: Real()})
    cert, level = proved(st)
    assert level == GENERAL and cert["kind"] == "induction"
    # the step f(n+1) = (x + y) f(n); with another multiplier it is not a proof
    bad = {**cert, "q": to_json(("num", Fraction(2)))}
    assert check(st, bad).level != GENERAL


def test_a_multiplier_p_in_the_degree_and_a_start_past_zero():
    # sum_k k binom(n, k) = n 2^(n-1) for n >= 1: n f(n+1) = 2 (n+1) f(n)
    st = kb.make_statement(sp.Sum(k * binom(n, k), (k, 0, n)), n * 2 ** (n - 1), (n,), [],
                           {n: Natural(1)})
    cert, level = proved(st)
    assert level == GENERAL and cert["kind"] == "induction"
    assert check(st, {**cert, "from": to_json(("num", Fraction(0)))}).level != GENERAL
    # p = n is not >= 1 from n = 0 on: refused, never a division by 0
    st0 = st_of(sp.Sum(binom(n, k), (k, 0, n)), 2**n)
    try:
        inducted(st0, "n", ("num", Fraction(0)), ("sym", "n"), ("num", Fraction(2)))
        raise AssertionError("p = n accepted at n = 0")
    except Unsupported:
        pass


def test_upper_summation_from_a_lower_bound_that_is_an_index():
    # sum_{k=i}^{n} binom(k, i) = binom(n+1, i+1) for 0 <= i <= n: induction on n from i
    st = kb.make_statement(sp.Sum(binom(k, i), (k, i, n)), binom(n + 1, i + 1), (n, i), [],
                           {n: Natural(0), i: IndexRange(0, n)})
    cert, level = proved(st)
    assert level == GENERAL, cert
    # from 0 the domain is not n >= 0 over 0 <= i: the other constraint n >= i is lost
    wrong = {**cert, "from": to_json(("num", Fraction(0)))}
    assert check(st, wrong).level != GENERAL


def _fraction_sum(f, lo, hi):
    return sum((f(v) for v in range(lo, hi + 1)), Fraction(0))


def test_false_variants_are_never_proved():
    cert, level = proved(TWO)
    assert level == GENERAL
    variants = {
        # a wrong initial value: the step holds (ratio 2), the base does not
        "initial": (sp.Sum(binom(n, k), (k, 0, n)), 2 ** (n + 1),
                    lambda m: (_fraction_sum(lambda v: comb(m, v), 0, m), 2 ** (m + 1))),
        # an off-by-one in the range
        "range": (sp.Sum(binom(n, k), (k, 0, n - 1)), 2**n,
                  lambda m: (_fraction_sum(lambda v: comb(m, v), 0, m - 1), 2**m)),
        # a wrong closed form that agrees at n = 0 (and 1)
        "closed": (sp.Sum(binom(n, k), (k, 0, n)), n**2 + 1,
                   lambda m: (_fraction_sum(lambda v: comb(m, v), 0, m), m**2 + 1)),
    }
    for name, (lhs, rhs, exact) in variants.items():
        st = st_of(lhs, rhs)
        assert any(a != b for a, b in (exact(m) for m in range(6))), name  # false, by Fractions
        assert check(st, cert).level != GENERAL, name
        got, level = proved(st)
        assert level != GENERAL, (name, got)


def test_a_telescoping_certificate_with_a_pole_in_the_range_fails():
    cert, level = proved(UNITY)
    step = cert["step"]
    while step["kind"] == "peel":
        step = step["then"]
    assert step["kind"] == "telescope"
    from casteljau.kernel import from_sympy

    poled = from_sympy(sp.binomial(n, k - 1) * t**k * (1 - t) ** (n + 1 - k) / (k - 1))
    forged = {**cert, "step": {**cert["step"], "then": {**step, "G": to_json(poled)}}}
    assert check(UNITY, forged).level != GENERAL


def test_merging_never_captures_a_name():
    # the coefficient k outside a sum over k is another k: it is not pulled inside
    st = kb.make_statement(k * sp.Sum(binom(n, k), (k, 0, n)) - sp.Sum(k * binom(n, k), (k, 0, n)), 0,
                           (n, k), [], {n: Natural(0), k: IndexRange(0, n)})
    v, lo, hi, body, rest = merged(st)
    assert rest != ("add", ())  # the sum times the outer k stays apart
    assert proved(st)[1] != GENERAL  # false: k 2^n != n 2^(n-1) at n = 1, k = 0
    j = check(st, {"kind": "refute", "point": {"n": 1, "k": 0}})
    assert j.level == REFUTED


def test_the_induction_search_skips_what_it_cannot_do():
    # no sum grows with an unbounded integer: nothing to induct on
    st = st_of(binom(n, 0), 1)
    assert induction_certificate(st, 5) is None


def test_merging_renames_a_summation_variable_without_capture():
    # lhs = sum_j j + sum_l sum_{j<=l} l, rhs = sum_j j + sum_l sum_{j<=l} j: false for n >= 1;
    # renaming l to j inside sum_{j<=l} l would capture it and make the two double sums one
    from casteljau.kernel import telescoped

    def s(body, v, lo, hi):
        return ("sum", body, v, lo, hi)

    zero, N, J, L = ("num", Fraction(0)), ("sym", "n"), ("sym", "j"), ("sym", "l")
    lhs = ("add", (s(J, "j", zero, N), s(s(L, "j", zero, L), "l", zero, N)))
    rhs = ("add", (s(J, "j", zero, N), s(s(J, "j", zero, L), "l", zero, N)))
    st = Statement(lhs, rhs, ("n",), (N,))
    assert check(st, {"kind": "fixed", "max_n": 3}).level == REFUTED
    step, ends = telescoped(st, zero)
    certs = [kb.search_cover(part, 20)[0] for part in (step, ends)]
    if all(c is not None for c in certs):
        cert = {"kind": "telescope", "G": to_json(zero), "step": certs[0], "ends": certs[1]}
        assert check(st, cert).level != GENERAL
    assert proved(st)[1] != GENERAL


def test_the_gosper_timer_keeps_a_callers_timer():
    """``_limited`` bounds SymPy's Gosper with a timer signal; a caller's own timer (a benchmark's
    limit around a claim) survives it with what remains of its time."""
    import signal
    import time

    from casteljau.strategies.induction import _limited

    fired: list[bool] = []
    old = signal.signal(signal.SIGALRM, lambda *_: fired.append(True))
    try:
        signal.setitimer(signal.ITIMER_REAL, 5.0)
        assert _limited(lambda: 7, 1.0) == 7
        left, _ = signal.getitimer(signal.ITIMER_REAL)
        assert 3.0 < left <= 5.0 and not fired
        signal.setitimer(signal.ITIMER_REAL, 0.2)
        try:
            _limited(lambda: time.sleep(2), 1.0)  # the caller's 0.2 s come first
        except Exception:  # noqa: BLE001 - the inner timer's own stop
            pass
        time.sleep(0.05)
        assert fired
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


def test_gosper_on_linear_factors_agrees_with_its_defining_equation():
    """``gosper_ratio``'s ``R`` gives ``z = R t`` with ``z(k+1) - z(k) = t(k)`` (checked by exact
    values at integer points, not by simplification); ``None`` where Gosper's algorithm proves
    there is no hypergeometric antidifference; SymPy agrees on which terms have one."""
    from sympy.concrete.gosper import gosper_term

    from casteljau.strategies.gosper import NOT_LINEAR, gosper_ratio

    m = sp.Symbol("m", integer=True)
    cases = [(sp.binomial(n, k), 1 - 2 * k / n), (sp.factorial(k), k), (2**k, k), (sp.binomial(n, k), 1),
             ((-1) ** k * sp.binomial(n, k), 1), (sp.binomial(n, k) ** 2, n + 1 - 2 * k),
             (sp.binomial(m, k) * sp.binomial(n, 1 + n - k), (k - 1) * (m + 1) / (m + n + 1))]
    for base, ratio in cases:
        R = gosper_ratio(base, sp.sympify(ratio), k)
        assert R is not NOT_LINEAR
        sym = gosper_term(base * ratio, k)
        assert (R is None) == (sym is None), (base, ratio)
        if R is None:
            continue
        z = sp.cancel(R * ratio) * base  # the removable 0/0 of R (a pole of 1/t) cancelled
        for mm, nn, kk in [(3, 5, 1), (4, 6, 2), (2, 7, 3)]:
            at = {m: mm, n: nn}
            lhs = (z.subs(k, kk + 1) - z.subs(k, kk)).subs(at)
            assert sp.nsimplify(lhs - (base * ratio).subs(at).subs(k, kk)) == 0, (base, ratio)
    assert gosper_ratio(sp.binomial(n, k), k**2 + 1, k) is not NOT_LINEAR  # a polynomial factor is c's
    assert gosper_ratio(sp.Integer(1) / (k**2 + 1), sp.Integer(1), k) is NOT_LINEAR


def test_vandermonde_and_the_sum_of_squares_by_induction():
    """Vandermonde's convolution and ``sum binom(n,k)^2 = binom(2n, n)``: a first-order step with
    multipliers from the closed form, telescoped by Gosper's algorithm (SymPy's takes minutes on
    the three parameters); false variants never proved."""
    m, r = sp.symbols("m r", integer=True)
    syms = {m: Natural(0), n: Natural(0), r: Natural(0)}

    def vm(lhs, rhs):
        return kb.make_statement(lhs, rhs, (m, n, r), [], syms)

    van = vm(sp.Sum(binom(m, k) * binom(n, r - k), (k, 0, r)), binom(m + n, r))
    cert, level = proved(van)
    assert level == GENERAL and cert["kind"] == "induction"
    sq = st_of(sp.Sum(binom(n, k) ** 2, (k, 0, n)), binom(2 * n, n))
    assert proved(sq)[1] == GENERAL
    wrong = {  # an off-by-one in the range, a shifted index, a wrong closed form
        "range": (sp.Sum(binom(m, k) * binom(n, r - k), (k, 0, r - 1)), binom(m + n, r),
                  lambda a, b, c: (sum(comb(a, v) * comb(b, c - v) for v in range(c)), comb(a + b, c))),
        "shift": (sp.Sum(binom(m, k) * binom(n, r + 1 - k), (k, 0, r)), binom(m + n, r),
                  lambda a, b, c: (sum(comb(a, v) * comb(b, c + 1 - v) for v in range(c + 1)),
                                   comb(a + b, c))),
        "closed": (sp.Sum(binom(m, k) * binom(n, r - k), (k, 0, r)), binom(m + n + 1, r),
                   lambda a, b, c: (sum(comb(a, v) * comb(b, c - v) for v in range(c + 1)),
                                    comb(a + b + 1, c))),
    }
    for name, (lhs, rhs, exact) in wrong.items():
        assert any(x != y for x, y in (exact(a, b, c) for a in range(3) for b in range(3)
                                       for c in range(3))), name  # false, by exact integers
        st = vm(lhs, rhs)
        assert check(st, cert).level != GENERAL, name
        assert proved(st)[1] != GENERAL, name


def test_two_bases_where_the_multiplier_is_zero_at_the_start():
    """``sum_k k C(n, k) = n 2^(n-1)`` for every ``n >= 0``: ``n f(n+1) = 2 (n+1) f(n)`` says
    nothing at ``n = 0``, so ``n = 0`` and ``n = 1`` are bases and the step starts at 1.  One base
    is not enough (``f(1)`` is not implied), nor is a false value at ``n = 0``."""
    st = st_of(sp.Sum(k * binom(n, k), (k, 0, n)), n * 2 ** (n - 1))
    cert, level = proved(st)
    assert level == GENERAL and cert["kind"] == "induction" and len(cert["base"]) == 2
    assert check(st, {**cert, "base": cert["base"][0]}).level != GENERAL
    bases, step = inducted(st, "n", ("num", Fraction(0)), ("sym", "n"),
                           from_json(cert["q"]), 2)
    assert len(bases) == 2 and step.cons[-1] == ("add", (("sym", "n"), ("mul", (
        ("num", Fraction(-1)), ("add", (("num", Fraction(0)), ("num", Fraction(1))))))))
    # n 2^(n-1) + 0^n differs at n = 0 only: the same multipliers, never proved
    bad = st_of(sp.Sum(k * binom(n, k), (k, 0, n)), n * 2 ** (n - 1) + 0**n)
    assert check(bad, cert).level != GENERAL
    assert proved(bad)[1] != GENERAL
