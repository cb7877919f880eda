"""Soundness and robustness of the numeric cross-check, the sampler, ``--certify`` and the claim
files: a tolerance relative to the magnitude of the terms, samples on the declared domain
(chained ranges included), empty sums that are 0, elementary functions in arb, integer-only
positions as file errors, bound summation variables, and no vacuous numeric agreement."""

from __future__ import annotations

import random
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

import mpmath
import pytest
import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import Claim, IndexRange, Interval, Kind, Natural, Source, Verdict
from casteljau.model.outcome import NA, PROVED, Outcome
from casteljau.numeric import expr as nexpr
from casteljau.runner.api import check_document
from casteljau.runner.certify import _Evaluator, certify
from casteljau.runner.cli import main
from casteljau.runner.engine import Config, run_claim
from casteljau.runner.lang import exprparse as ep
from casteljau.runner.lang import methods, numeric_side
from casteljau.runner.lang import userclaims as uc
from casteljau.strategies import numcheck
from casteljau.strategies.core import TermIdentity
from casteljau.symbolic.linear import LinearDomain

CFG = Config(max_n=6, digits=50)
PROVED_VERDICTS = ("PROVED_GENERAL", "PROVED_FIXED")


def doc(symbols: str, body: str, key: str = "s") -> uc.Document:
    return uc.loads(f'[document]\nkey = "{key}"\n[symbols]\n{symbols}\n{body}\n', "s.claims.toml")


def results(symbols: str, body: str, cfg: Config = CFG) -> dict[str, Any]:
    return {r.id.split(":", 1)[1]: r for r in check_document(doc(symbols, body), cfg)}


def ns_at(env: dict[str, Any]) -> Any:
    return numcheck.namespace(env, random.Random(0))


# -- 1. the tolerance is relative to the magnitude of the terms --------------------------------
VARIANCE_SYMBOLS = 'x = { type = "real" }\nn = { type = "integer", min = "0" }'
VARIANCE = '''[[claim]]
id = "variance"
lhs = "Sum(binomial(n,j)*x**j*(1-x)**(n-j)*(j-n*x)**2, (j,0,n))"
rhs = "n*x*(1-x)"
'''


def test_variance_identity_with_cancelling_terms_agrees_at_the_reported_point():
    claim = doc(VARIANCE_SYMBOLS, VARIANCE).claims[0]
    tol = numcheck.tolerance(50)
    with mpmath.workdps(50):
        ns = ns_at({"x": Fraction(187, 3), "n": 6})
        lhs, rhs, scale = numcheck.sides(claim.numeric, ns)
        # relative to |lhs| alone the rounding error of the large terms is above the tolerance
        assert nm.rel_diff(lhs, rhs) > tol
        assert scale > 10**15 > abs(rhs)  # the terms are far larger than the value
        assert numcheck.error(lhs, rhs, scale) <= tol
        # the bound: |lhs - rhs| <= 10^-(digits-10) * max(1, scale)
        assert abs(lhs - rhs) <= tol * max(1, scale)


def test_variance_identity_is_proved_not_a_conflict():
    res = results(VARIANCE_SYMBOLS, VARIANCE)["variance"]
    assert res.verdict.value in PROVED_VERDICTS, res.message
    num = res.record["evidence"]["numeric"]
    assert num["ok"] is True and num["points"] > 0


def test_false_identity_far_above_the_bound_still_disagrees():
    body = VARIANCE.replace('rhs = "n*x*(1-x)"', 'rhs = "n*x*(1-x) + 1/10**20"')
    claim = doc(VARIANCE_SYMBOLS, body).claims[0]
    tol = numcheck.tolerance(50)
    with mpmath.workdps(50):
        lhs, rhs, scale = numcheck.sides(claim.numeric, ns_at({"x": Fraction(187, 3), "n": 6}))
        assert numcheck.error(lhs, rhs, scale) > tol  # 1e-20 against 1e-40 * ~1e16
    out = numeric_side.numeric_check(claim, 50, 7)
    assert out is not None and out.ok is False
    res = results(VARIANCE_SYMBOLS, body)["variance"]
    assert res.verdict.value not in PROVED_VERDICTS


def test_magnitude_evaluation():
    x = ep.parse_sympy_like("x - x")
    with mpmath.workdps(30):
        v, m = nexpr.evaluate_with_magnitude(x, {"x": mpmath.mpf(10) ** 30})
        assert v == 0 and m == 2 * mpmath.mpf(10) ** 30
        v, m = nexpr.evaluate_with_magnitude(ep.parse_sympy_like("(2 - 3)*(1 - 5)"), {})
        assert v == 4 and m == 5 * 6
        v, m = nexpr.evaluate_with_magnitude(ep.parse_sympy_like("Sum(-j, (j, 0, 3))"), {})
        assert v == -6 and m == 6
        v, m = nexpr.evaluate_with_magnitude(ep.parse_sympy_like("Sum(j, (j, 3, 0))"), {})
        assert v == 0 and m == 0  # an empty sum
        # the same value as the plain evaluator, everywhere
        f = ep.parse_sympy_like("exp(t)*sin(t)/(1 + t) - sqrt(t)*log(2 + t) + binomial(n, 2)*t**n")
        env = {"t": mpmath.mpf("0.3"), "n": 5}
        assert nexpr.evaluate_with_magnitude(f, env)[0] == nexpr.evaluate(f, env)


def test_plain_callable_encodings_keep_the_size_of_the_sides_as_scale():
    with mpmath.workdps(50):
        big = mpmath.mpf(10) ** 30
        lhs, rhs, scale = numcheck.sides(lambda S: (big + 1, big), None)
        assert scale == 0
        assert numcheck.error(lhs, rhs, scale) == nm.rel_diff(lhs, rhs) > numcheck.tolerance(50)
        assert numcheck.error(1, 1 + mpmath.mpf(10) ** -30, 10**20) < numcheck.tolerance(50)
        assert numcheck.error(1, 2, 10**20) > numcheck.tolerance(50)


# -- 2. samples on the declared domain, chained ranges included ---------------------------------
n, r, i = sp.symbols("n r i", integer=True)
t = sp.Symbol("t", real=True)


def _in_domain(env: dict[str, Any]) -> bool:
    return 1 <= env["r"] <= env["n"] and 0 <= env["i"] <= env["n"] - env["r"]


@pytest.mark.parametrize("order", ["declared", "reversed"])
def test_chained_ranges_with_an_empty_range_are_skipped_not_a_crash(order):
    symbols = {n: Natural(0), r: IndexRange(1, n), i: IndexRange(0, n - r), t: Interval(0, 1)}
    if order == "reversed":  # an index declared before the symbols of its bounds
        symbols = dict(reversed(list(symbols.items())))
    out = numcheck.samples(symbols, random.Random(1), 40)
    assert len(out) == 40
    assert all(_in_domain(e) and 0 <= e["t"] <= 1 for e in out)
    assert {e["n"] for e in out} >= set(range(1, 9))  # n = 0 alone is skipped


def test_samples_of_a_degree_with_a_large_minimum_respect_it():
    out = numcheck.samples({n: Natural(12)}, random.Random(1), 40, max_n=8)
    assert out and all(e["n"] >= 12 for e in out)


def test_chained_claim_is_checked_numerically_not_an_error():
    symbols = ('n = { type = "integer", min = "0" }\nr = { type = "integer", min = "1", max = "n" }'
               '\ni = { type = "integer", min = "0", max = "n - r" }')
    body = '''[[claim]]
id = "chain"
lhs = "binomial(n, r)*binomial(n - r, i)"
rhs = "binomial(n, i)*binomial(n - i, r)"
'''
    res = results(symbols, body)["chain"]
    assert res.verdict.value in PROVED_VERDICTS, res.message
    assert res.record["evidence"]["errors"] == []
    assert res.record["evidence"]["numeric"]["points"] == 40


# -- 6. no vacuous numeric agreement ------------------------------------------------------------
EMPTY = {n: Natural(0), i: IndexRange(n + 1, n)}  # no integer point at all


@dataclass
class _Liar(TermIdentity):
    def prove(self, claim: Any) -> Outcome:
        return Outcome(PROVED, "lying prover")

    def exact(self, claim: Any, max_n: int, rng: Any) -> Outcome:
        return Outcome(NA, "too costly")


def _empty_claim() -> Claim:
    return Claim(id="test:empty", title="empty", source=Source("test", "0", "c", "test"),
                 kind=Kind.IDENTITY, statement=sp.Integer(0), symbols=EMPTY,
                 strategy=_Liar(sp.Integer(1), sp.Integer(1), LinearDomain((n, i), [i - n - 1]),
                                ()),
                 numeric=lambda S: (1, 1), expect=Verdict.PROVED_GENERAL)


def test_no_sample_point_is_not_an_agreement():
    assert numcheck.samples(EMPTY, random.Random(1), 10) == []
    out = numcheck.check(_empty_claim(), 50, 7)
    assert out.ok is False and out.points == 0 and "no sample point" in out.reason
    assert out.to_json()["reason"] == out.reason
    rec = run_claim(_empty_claim(), CFG)
    assert rec["verdict"] not in PROVED_VERDICTS


def test_user_claim_undefined_everywhere_has_no_numeric_agreement():
    claim = doc('t = { type = "real", min = "0", max = "1" }',
                '[[claim]]\nid = "u"\nlhs = "1/(t - t)"\nrhs = "2/(t - t)"\n').claims[0]
    out = numeric_side.numeric_check(claim, 50, 7)
    assert out is not None and out.ok is False and out.points == 0
    assert "no sample point" in out.reason


# -- 3. empty sums are 0 on the numeric side and in --certify -----------------------------------
def test_empty_sums_are_zero_in_the_symbolic_expansion():
    j, k = sp.symbols("j k", integer=True)
    x = sp.Symbol("x", real=True)
    assert methods._doit_numeric_sums(sp.Sum(x**j, (j, 3, 0))) == 0  # Karr: -x - x**2
    # an inner range that is empty for some values of the outer variable
    assert sp.expand(methods._doit_numeric_sums(sp.Sum(sp.Sum(x**k, (k, j, 1)), (j, 0, 3)))) == 1 + 2 * x
    assert sp.expand(methods._doit_numeric_sums(sp.Sum(x**j * k, (j, 0, 1), (k, 0, 2)))) == 3 + 3 * x


def test_empty_sum_claims_in_continuous_symbols():
    symbols = 't = { type = "real", min = "0", max = "1" }'
    body = '''[[claim]]
id = "zero"
lhs = "Sum(t**j, (j, 3, 0))"
rhs = "0"
[[claim]]
id = "karr"
lhs = "Sum(t**j, (j, 3, 0))"
rhs = "-t - t**2"
expect = "refuted"
[[claim]]
id = "partly-empty"
lhs = "Sum(Sum(t**k, (k, j, 1)), (j, 0, 3))"
rhs = "1 + 2*t"
'''
    res = results(symbols, body, Config(max_n=4, digits=50, certify=True))
    assert res["zero"].verdict.value in PROVED_VERDICTS, res["zero"].message
    assert res["karr"].verdict.value == "REFUTED", res["karr"].message
    assert res["partly-empty"].verdict.value in PROVED_VERDICTS, res["partly-empty"].message
    assert res["zero"].record["evidence"]["certified"]["consistent"] is True
    assert res["partly-empty"].record["evidence"]["certified"]["consistent"] is True


def test_empty_sums_in_the_arb_and_mpmath_evaluators():
    j = sp.Symbol("j", integer=True)
    ev = _Evaluator({"t": Fraction(1, 3)}, random.Random(1))
    assert ev(sp.Sum(t**j, (j, 3, 0))) == 0
    assert nexpr.evaluate(ep.parse_sympy_like("Sum(t**j, (j, 3, 0))"), {"t": mpmath.mpf(2)}) == 0


# -- 4. --certify with elementary functions ------------------------------------------------------
def test_certify_handles_elementary_functions():
    symbols = 't = { type = "real", min = "0", max = "1" }'
    body = '''[[claim]]
id = "true"
lhs = "log(2 + 2*t) - log(2) + sin(t)**2 + cos(t)**2 + exp(t)*(1 + t)"
rhs = "log(1 + t) + 1 + exp(t) + t*exp(t)"
[[claim]]
id = "sqrt"
lhs = "sqrt(t**2 + 2*t + 1)"
rhs = "t + 1"
[[claim]]
id = "false"
lhs = "sqrt(1 + t**2)"
rhs = "1 + t"
expect = "refuted"
'''
    d = doc(symbols, body)
    by = {c.label: c for c in d.claims}
    for label in ("true", "sqrt"):
        out = certify(by[label], 50, 7)
        assert out["certified"] and not out["refutes"] and out["consistent"], out
    out = certify(by["false"], 50, 7)
    assert out["certified"] and out["refutes"], out


def test_certify_never_crashes_on_undefined_or_unsupported_nodes():
    @dataclass
    class Sides:
        lhs: Any
        rhs: Any

    def claim(lhs: Any, rhs: Any) -> Claim:
        return Claim(id="test:cert", title="c", source=Source("test", "0", "c", "test"),
                     kind=Kind.IDENTITY, statement=sp.Integer(0), symbols={t: Interval(0, 1)},
                     strategy=Sides(lhs, rhs), numeric=None, expect=Verdict.NUMERIC_ONLY)

    out = certify(claim(sp.gamma(t + 1), t), 50, 7)
    assert out["certified"] is False and "gamma" in out["reason"]
    # sqrt of a negative number, log 0, 1/0: undefined points are skipped, never a refutation
    out = certify(claim(sp.sqrt(t - 2) + sp.log(t - 1), sp.Integer(1)), 50, 7)
    assert out["certified"] is True and out["refutes"] is False and out["points"] == 0
    assert out["consistent"] is False
    out = certify(claim(sp.pi * (1 + t), sp.pi + t * sp.pi + sp.E - sp.exp(1)), 50, 7)
    assert out["certified"] is True and out["refutes"] is False and out["consistent"] is True


# -- 5. integer positions and bound summation variables in claim files --------------------------
SYMS5 = ('x = { type = "real" }\nw = { type = "positive" }\nn = { type = "integer", min = "0" }\n'
         'b = { type = "points", dim = 2 }')


@pytest.mark.parametrize("formula, col, message", [
    ("binomial(x, 2)", 17, "an argument of binomial must be an integer"),
    ("factorial(n) + factorial(w)", 33, "the argument of a factorial must be an integer"),
    ("x!", 8, "the argument of a factorial must be an integer"),
    ("Sum(x**j, (j, 0, x))", 25, "a summation bound must be an integer"),
    ("b[n/2]", 10, "a subscript must be an integer"),
    ("B(n, 1/2, x)", 13, "the degree of B(i, n, t) must be an integer"),
    ("binomial(n, sqrt(n))", 25, "an argument of binomial must be an integer"),
])
def test_a_real_in_an_integer_position_is_a_file_error(formula, col, message, tmp_path, capsys):
    body = f'[[claim]]\nid = "c"\nlhs = "{formula}"\nrhs = "1"\n'
    with pytest.raises(uc.ClaimFileError) as err:
        doc(SYMS5, body)
    assert err.value.line == 10 and err.value.column == col, str(err.value)
    assert message in err.value.message
    path = tmp_path / "bad.claims.toml"
    path.write_text(f'[document]\nkey = "s"\n[symbols]\n{SYMS5}\n{body}', encoding="utf-8")
    assert main(["check", str(path), "--quiet"]) == 2
    captured = capsys.readouterr()
    assert f"bad.claims.toml:10:{col}: " in captured.out + captured.err


def test_integer_positions_in_latex_and_derivations_are_checked():
    with pytest.raises(uc.ClaimFileError, match=r"s.claims.toml:10:20: an argument of binomial"):
        doc(SYMS5, "[[claim]]\nid = \"c\"\nlatex = '\\binom{n}{x} = 1'\n")
    with pytest.raises(uc.ClaimFileError, match="a summation bound must be an integer"):
        doc(SYMS5, '[[derivation]]\nid = "d"\nsteps = ["1", \'\\sum_{j=0}^{n+x} x^j\']\n')


def test_integer_expressions_remain_accepted():
    # the integer expressions in a number claim, the summation bound in a point claim (a point
    # equal to a number is a file error of its own)
    d = doc(SYMS5, '[[claim]]\nid = "c"\nlhs = "binomial(2*n, n) + factorial(n**2) + binomial(n, 4/2)'
                   '"\nrhs = "1"\n[[claim]]\nid = "p"\nlhs = "Sum(b[j + 1], (j, 0, Sum(k, (k, 0, n))))"'
                   '\nrhs = "b[0]"\n')
    assert len(d.claims) == 2


SHADOW_SYMBOLS = ('t = { type = "real", min = "0", max = "1" }\nn = { type = "integer", min = "1" }\n'
                  'i = { type = "integer", min = "0", max = "n" }\nb = { type = "points", dim = 2 }')
SHADOW = '''[[claim]]
id = "shadow"
lhs = "i*Sum(b[i]*binomial(n, i)*t**i*(1-t)**(n-i), (i, 0, n))"
rhs = "Sum(i*b[j]*binomial(n, j)*t**j*(1-t)**(n-j), (j, 0, n))"
[[claim]]
id = "captured"
lhs = "i*Sum(b[i]*binomial(n, i)*t**i*(1-t)**(n-i), (i, 0, n))"
rhs = "Sum(i*b[i]*binomial(n, i)*t**i*(1-t)**(n-i), (i, 0, n))"
expect = "refuted"
[[claim]]
id = "terms"
lhs = "i*Sum(binomial(n, i), (i, 0, n))"
rhs = "i*2**n"
'''


def test_a_declared_index_reused_as_summation_variable_is_bound_inside_the_sum_only():
    d = doc(SHADOW_SYMBOLS, SHADOW)
    lhs = d.claims[0].statement.lhs
    outer = {s for s in lhs.free_symbols if s.name == "i"}
    (summed,) = [s for s in lhs.atoms(sp.Sum)][0].variables
    assert outer and summed not in outer and summed.name == "i'"
    res = {r.id.split(":", 1)[1]: r for r in check_document(d, Config(max_n=4, digits=30))}
    assert res["shadow"].verdict.value in PROVED_VERDICTS, res["shadow"].message
    assert res["captured"].verdict.value == "REFUTED", res["captured"].message
    assert res["terms"].verdict.value in PROVED_VERDICTS, res["terms"].message
    assert all(r.record["evidence"]["errors"] == [] for r in res.values())


def test_nested_sums_over_the_same_name_shadow():
    ast = ep.parse_sympy_like("Sum(Sum(j, (j, 0, j)), (j, 0, n))")
    e = ep.to_sympy(ast, {"n": n})
    assert len({v for s in e.atoms(sp.Sum) for v in s.variables}) == 2
    assert nexpr.evaluate(ast, {"n": 3}) == 0 + 1 + 3 + 6
    assert methods._doit_numeric_sums(e.subs(n, 3)) == 10
