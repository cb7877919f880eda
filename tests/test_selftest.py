"""``casteljau selftest`` (runner/selftest.py): mutants of proved claims are killed, survivors decided."""

from __future__ import annotations

import dataclasses
import math

import pytest
import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import Claim, IndexRange, Interval, Kind, Natural, Source, Verdict
from casteljau.runner import selftest as st
from casteljau.runner.engine import Config, run_claim
from casteljau.runner.registry import by_id
from casteljau.strategies.core import PolyIdentity, TermIdentity
from casteljau.symbolic.functions import C
from casteljau.symbolic.linear import LinearDomain

n, k = sp.symbols("n k", integer=True)
u, v = sp.symbols("u v", real=True)
CFG = Config(max_n=4, digits=30, timeout=60, jobs=1)
SRC = Source("selftest", "-", "synthetic", "a test claim")


def pascal() -> Claim:
    """Pascal's rule C(n, k) = C(n-1, k-1) + C(n-1, k) for n >= 1, 0 <= k <= n."""
    return Claim(
        id="selftest:pascal", title="Pascal's rule", source=SRC, kind=Kind.IDENTITY,
        statement=sp.Eq(C(n, k), C(n - 1, k - 1) + C(n - 1, k)),
        symbols={n: Natural(1), k: IndexRange(0, n)},
        strategy=TermIdentity(C(n, k), C(n - 1, k - 1) + C(n - 1, k),
                              LinearDomain((n, k), [n - 1, k, n - k])),
        numeric=lambda S: (nm.to_mpf(math.comb(S.n, S.k)),
                           nm.to_mpf((math.comb(S.n - 1, S.k - 1) if S.k >= 1 else 0)
                                     + math.comb(S.n - 1, S.k))))


def square() -> Claim:
    """(u - v)^2 = u^2 - 2uv + v^2."""
    return Claim(
        id="selftest:square", title="binomial square", source=SRC, kind=Kind.IDENTITY,
        statement=sp.Eq((u - v) ** 2, u**2 - 2 * u * v + v**2, evaluate=False),
        symbols={u: Interval(0, 1), v: Interval(0, 1)},
        strategy=PolyIdentity((u - v) ** 2, u**2 - 2 * u * v + v**2, (u, v)),
        numeric=lambda S: ((S.u - S.v) ** 2, S.u**2 - 2 * S.u * S.v + S.v**2))


def test_originals_proved() -> None:
    assert run_claim(pascal(), CFG)["verdict"] == "PROVED_GENERAL"
    assert run_claim(square(), CFG)["verdict"] == "PROVED_GENERAL"


def test_mutants_deterministic_and_distinct() -> None:
    c = by_id("kms2007:multinomial")
    a, b = st.mutants(c, 6), st.mutants(c, 6)
    assert [m.claim.id for m in a] == [f"kms2007:multinomial~m{j}" for j in range(1, 7)]
    assert [m.what for m in a] == [m.what for m in b]
    canons = {st._canon(m.claim.strategy) for m in a}
    assert len(canons) == 6 and st._canon(c.strategy) not in canons
    assert len({m.op for m in a}) >= 4  # as many kinds as apply
    assert c.strategy.lhs == C(n, sp.Symbol("i", integer=True)) * C(
        n - sp.Symbol("i", integer=True), sp.Symbol("j", integer=True))  # original untouched


def test_operators() -> None:
    i = sp.Symbol("i", integer=True)
    e = sp.Sum(C(n, i) * u**i * (1 - u) ** (n - i), (i, 0, n))
    ops = {op: st.candidates(e, op) for op in st.OPS}
    assert all(ops[op] for op in st.OPS)
    bounds = [m for _, m in ops["bound"]]
    assert sp.Sum(C(n, i) * u**i * (1 - u) ** (n - i), (i, 1, n)) in bounds
    assert sp.Sum(C(n, i) * u**i * (1 - u) ** (n - i), (i, 0, n - 1)) in bounds
    assert any(m == sp.Sum(C(n + 1, i) * u**i * (1 - u) ** (n - i), (i, 0, n))
               for _, m in ops["binom"])
    # the summation variable in the limits is never shifted
    assert all(m.limits[0][0] == i for _, m in ops["index"])


def test_pascal_and_kms_mutants_killed() -> None:
    claims = [pascal(), by_id("kms2007:multinomial"), by_id("kms2007:prop1/step1")]
    res = st.selftest(claims, CFG, per_claim=4, originals={c.id: "PROVED_GENERAL" for c in claims})
    rows = res["mutants"]
    assert len(rows) == 12
    assert res["bugs"] == []
    killed = [r for r in rows if r["class"] == "KILLED"]
    assert len(killed) >= 10
    # the numeric check still evaluates the original formula: a killed mutant is a CONFLICT
    # (exact counterexample, numeric agrees) unless it had no numeric encoding
    assert all(r["verdict"] in ("REFUTED", "CONFLICT") for r in killed)
    pas = [r for r in rows if r["claim"] == "selftest:pascal"]
    assert all(r["class"] == "KILLED" for r in pas)
    s = res["summary"]["documents"]["overall"]
    assert s["mutants"] == 12 and s["killed"] == len(killed)


def _mutant(c: Claim, path, after, op: str = "sign") -> st.Mutant:
    new = st.set_at(c.strategy, path, after)
    mc = dataclasses.replace(c, id=c.id + "~m1", strategy=new)
    return st.Mutant(mc, c, op, path, "hand-made", st.get_at(c.strategy, path), after)


def test_equivalent_survivor_recognized() -> None:
    c = square()
    m = _mutant(c, (("f", "lhs"),), (v - u) ** 2)  # the sign of the whole base flipped
    assert run_claim(m.claim, CFG)["verdict"] == "PROVED_GENERAL"  # it survives ...
    status, how, cex = st.decide(m, 6, 1)
    assert status == "equivalent" and cex is None  # ... and is shown equivalent
    eq = st.equivalence_claim(m)
    assert eq is not None and run_claim(eq, CFG)["verdict"] == "PROVED_GENERAL"


def test_non_equivalent_detected() -> None:
    c = square()
    m = _mutant(c, (("f", "lhs"),), (u + v) ** 2)
    status, _, cex = st.decide(m, 6, 1)
    assert status == "NON-EQUIVALENT" and cex
    p = pascal()
    m2 = _mutant(p, (("f", "rhs"),), C(n - 1, k - 1) + 2 * C(n - 1, k), "scale")
    assert st.decide(m2, 5, 1)[0] == "NON-EQUIVALENT"


def test_main_bad_input(tmp_path) -> None:
    assert st.main(["--claim", "nope:*"]) == 2
    assert st.main(["--sample", "-1"]) == 2
    assert st.main(["--claim", "kms2007:eq1", "--json", str(tmp_path / "no" / "x.json")]) == 2


@pytest.mark.parametrize("cid", ["kms2007:prop1/step5"])
def test_vacuous_linear_fact_is_equivalent(cid: str) -> None:
    c = by_id(cid)
    x = sp.Symbol("x", real=True)
    m = _mutant(c, (("f", "hypotheses"), ("t", 0)), x + 1)  # x = -1: no point of the triangle
    assert st.decide(m, 4, 1)[0] == "equivalent"
    m2 = _mutant(c, (("f", "hypotheses"), ("t", 0)), x)  # x = 0 does not force y = 0
    assert st.decide(m2, 4, 1)[0] == "NON-EQUIVALENT"
    assert Verdict.PROVED_GENERAL.value in st.PROVED


def test_definition_index_mutant_is_not_equivalent() -> None:
    """A mutant that moves a point's subscript keeps the weights summing to 1: the independent
    check calls it NON-EQUIVALENT, and the kernel's ``affine`` certificate (the points used are
    the declared net) refutes it, so it never survives."""
    c = by_id("kms2007:def-B2")
    i, j = sp.symbols("i j", integer=True)
    P = sp.IndexedBase("P")
    after = c.strategy.expr.xreplace({P[j, i]: P[j, i + 1]})
    assert after != c.strategy.expr
    m = _mutant(c, (("f", "expr"),), after, "index")
    status, _, cex = st.decide(m, 3, 1)
    assert status == "NON-EQUIVALENT" and cex
    rec = run_claim(m.claim, Config(max_n=4))
    assert rec["verdict"] == Verdict.REFUTED.value, rec["reason"]


def test_maps_into_survivors_decided() -> None:
    c = by_id("kms2007:prop1/step8")  # (x, y) -> (x, y/(1-x)) sends the triangle into [0,1]^2
    x, y = sp.symbols("x y", real=True)
    path = (("f", "pieces"), ("t", 0), ("f", "value"), ("t", 1))
    assert st.decide(_mutant(c, path, y / (2 - x), "scale"), 4, 1)[0] == "equivalent"
    assert st.decide(_mutant(c, path, 2 * y / (1 - x), "scale"), 4, 1)[0] == "NON-EQUIVALENT"


def test_sign_and_nonnegative_survivors_are_decided() -> None:
    """A mutant of a Sign or a Nonnegative claim gets an independent decision (the strategy's
    expression is read through its public accessor), never "undecided" by an error."""
    c = by_id("gms2006:phi-at-0")  # 4 lam2 mu (1 - lam2) > 0 on (0, 1)
    lam2 = c.strategy.var
    still = _mutant(c, (("f", "expr"),), 8 * lam2 * c.strategy.positive[0] * (1 - lam2), "scale")
    status, how, _ = st.decide(still, 4, 1)
    assert status == "equivalent", how
    c2 = by_id("kms2007:prop1/step3")
    e0 = c2.strategy.exprs[0]
    status2, how2, _ = st.decide(_mutant(c2, (("f", "exprs"), ("t", 0)), 2 * e0, "scale"), 4, 1)
    assert status2 != "undecided" and "Error" not in how2, how2
