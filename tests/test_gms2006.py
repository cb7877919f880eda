"""gms2006 end to end: every claim gets its expected verdict; the erratum is refuted exactly."""

from __future__ import annotations

from fractions import Fraction

from expected import verdict_tests

from casteljau.runner.engine import Config, run_claim
from casteljau.runner.registry import by_id, document_claims

CFG = Config(max_n=2, digits=30)


records, test_expected_verdict = verdict_tests(document_claims("gms2006"), CFG)


def test_delta_line1_is_refuted_with_a_separating_counterexample():
    rec = run_claim(by_id("gms2006:delta/line1"), CFG)
    assert rec["verdict"] == "REFUTED"
    cex = rec["counterexample"]
    mu, x1, x2, y2 = (Fraction(cex[k]) for k in ("mu", "x1", "x2", "y2"))
    delta = (-y2**2) * (-4 * mu * x1 * (x1 - x2) - x2**2) - (-2 * mu * x1 * y2 + x2 * y2) ** 2
    printed = y2**2 * (4 * mu * x1 * (x1 - x2) - x2**2) - (-2 * mu * x1 * y2 + x2 * y2) ** 2
    assert Fraction(cex["lhs"]) == delta and Fraction(cex["rhs"]) == printed and delta != printed
    fixed = run_claim(by_id(rec["corrected_by"]), CFG)
    assert fixed["verdict"] == "PROVED_GENERAL"


def test_prop3_shows_its_cited_dependency():
    rec = run_claim(by_id("gms2006:prop3"), CFG)
    assert rec["cited"] and "Privalov" in rec["cited"][0]
    assert "cited" in rec["reason"]
