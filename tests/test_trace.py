"""Traced fixed-degree checks: the encoding's code run on kernel terms, its comparisons the
equations the kernel proves (``casteljau.strategies.trace``)."""

from __future__ import annotations

import pytest

from casteljau.kernel import GENERAL, REFUTED, Unsupported, check
from casteljau.strategies import trace
from casteljau.strategies.tensor import Poly


def _traced(run):
    Poly.TRACED[0] = True
    try:
        return trace.traced_equations(run)
    finally:
        Poly.TRACED[0] = False


def _judge(eqs):
    return check(trace.statement(eqs), {"kind": "exact"})


def _casteljau_check(shift: int):
    def run():
        P = Poly(("t",), {"b": (4, 1)})
        pts = [row[0] for row in P.net("b")]
        top = P.casteljau(pts, P.var("t"))[-1][0]
        return top == P.curve(pts, P.var("t")) + shift, None
    return run


def test_a_traced_scheme_is_proved_by_the_kernel():
    eqs = _traced(_casteljau_check(0))
    assert len(eqs) == 1 and _judge(eqs).level == GENERAL
    st = trace.statement(eqs)
    assert st.lets  # the shared levels of the scheme are definitions, not copies


def test_a_wrong_traced_scheme_is_refuted():
    assert _judge(_traced(_casteljau_check(1))).level == REFUTED


def test_a_traced_run_that_asks_a_truth_value_or_fails_is_not_a_check():
    def asks():
        P = Poly(("t",), {})
        return bool(P.var("t")), None

    with pytest.raises(Unsupported):
        _traced(asks)

    def fails():
        P = Poly(("t",), {})
        return P.var("t") != P.var("t") + 1, None  # answered "equal": the run reports failure

    with pytest.raises(Unsupported):
        _traced(fails)


def test_substitution_is_simultaneous_and_respects_derivatives():
    x, y = trace.variable("x"), trace.variable("y")
    swapped = (x - 2 * y).substitute({"x": y, "y": x})
    with trace.recording() as eqs:
        assert swapped == y - 2 * x
        # d/dx (x^2 y) at x = 3 is 6y; under d/dx, a replacement that mentions x is refused
        assert (x * x * y).derivative("x").substitute({"x": trace.Traced.lift(3)}) == 6 * y
    assert _judge(eqs).level == GENERAL
    with pytest.raises(Unsupported):
        (x * y).derivative("x").substitute({"y": x})
