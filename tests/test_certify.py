"""``--certify`` (issue 9): arb ball enclosures of lhs - rhs. A ball excluding 0 is a certified
refutation (it refutes a claim that no exact check reached, and turns a contradicting proof into
a CONFLICT); balls around 0 are certified consistency, never a proof."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any

import sympy as sp

from casteljau import numeric as nm
from casteljau.model.claim import Claim, IndexRange, Interval, Kind, Natural, Source, Verdict
from casteljau.model.outcome import NA, PROVED, Outcome
from casteljau.runner.certify import certify
from casteljau.runner.cli import main
from casteljau.runner.engine import Config, run_claim
from casteljau.runner.registry import by_id
from casteljau.strategies.core import TermIdentity
from casteljau.symbolic.functions import bern
from casteljau.symbolic.linear import LinearDomain

n, i = sp.symbols("n i", integer=True)
t = sp.Symbol("t", real=True)
SYM = {n: Natural(1), i: IndexRange(0, n), t: Interval(0, 1)}
DOM = LinearDomain((n, i), [n - 1, i, n - i])
CFG = Config(max_n=3, digits=30, certify=True)


@dataclass
class NoExact(TermIdentity):
    """No general proof and no exact check: only the numeric side (here a lying one)."""

    def prove(self, claim: Any) -> Outcome:
        return Outcome(NA, "none")

    def exact(self, claim: Any, max_n: int, rng: Any) -> Outcome:
        return Outcome(NA, "too costly")


@dataclass
class Liar(TermIdentity):
    def prove(self, claim: Any) -> Outcome:
        return Outcome(PROVED, "lying prover")

    def exact(self, claim: Any, max_n: int, rng: Any) -> Outcome:
        return Outcome(NA, "too costly")


def _claim(strategy: Any, numeric: Any, expect: Verdict) -> Claim:
    return Claim(id="test:certify", title="certify", source=Source("test", "0", "c", "test"),
                 kind=Kind.IDENTITY, statement=sp.Integer(0), symbols=SYM, strategy=strategy,
                 numeric=numeric, expect=expect)


WRONG = (bern(i, n, t), (1 - t) * bern(i, n - 1, t))  # the recursion without its second term
def LIE(S: Any) -> tuple:  # a numeric encoding that agrees with anything
    return nm.bernstein(S.i, S.n, S.t), nm.bernstein(S.i, S.n, S.t)


def test_true_claims_are_certified_consistent_and_keep_their_verdict():
    for cid in ("kms2007:prop1/step1", "jaklic2013:thm3", "jaklic2013:eq3.18"):
        out = certify(by_id(cid), 50, 7)
        assert out["certified"] and not out["refutes"] and out["consistent"], (cid, out)
        assert out["max_radius"] < 1e-40
        rec = run_claim(by_id(cid), CFG)
        assert rec["verdict"] == "PROVED_GENERAL" and rec["evidence"]["certified"]["consistent"]


def test_a_printed_error_is_a_certified_refutation():
    out = certify(by_id("jaklic2013:eq3.42"), 50, 7)
    assert out["refutes"] and "+/-" in out["enclosure"]


def test_certified_refutation_where_no_exact_check_reaches():
    claim = _claim(NoExact(*WRONG, DOM, (t,)), LIE, Verdict.REFUTED)
    assert run_claim(claim, dataclasses.replace(CFG, certify=False))["verdict"] == "NUMERIC_ONLY"
    rec = run_claim(claim, CFG)
    assert rec["verdict"] == "REFUTED"
    assert "enclosure" in rec["counterexample"] and "certified" in rec["reason"]


def test_a_proof_contradicted_by_a_ball_is_a_conflict():
    claim = _claim(Liar(*WRONG, DOM, (t,)), LIE, Verdict.REFUTED)
    # the kernel does not believe a prover without a certificate it checks ...
    assert run_claim(claim, dataclasses.replace(CFG, certify=False))["verdict"] != "PROVED_GENERAL"
    # ... and the certified enclosure refutes the statement
    rec = run_claim(claim, CFG)
    assert rec["verdict"] in ("REFUTED", "CONFLICT") and rec["evidence"]["certified"]["refutes"]


def test_outside_the_certified_class_is_said_so():
    out = certify(by_id("jaklic2013:eq3.55"), 50, 7)
    assert out == {"certified": False, "reason": "no lhs/rhs statement in the strategy"}


def test_cli_certify_records_the_enclosures(tmp_path):
    out = tmp_path / "r.json"
    assert main(["run", "--claim", "jaklic2013:thm3", "--max-n", "3", "--quiet", "--no-cache",
                 "--certify", "--json", str(out)]) == 0
    import json

    data = json.loads(out.read_text(encoding="utf-8"))
    assert data["header"]["certify"] is True
    assert data["claims"][0]["evidence"]["certified"]["consistent"] is True
