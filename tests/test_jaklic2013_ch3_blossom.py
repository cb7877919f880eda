"""jaklic2013 §3.5-3.10 (derivatives, blossoms, subdivision, polar, matrix form, degree
elevation): every claim gets its expected verdict; the misprinted cubic blossom line is refuted
with a separating counterexample and its corrected form is proved."""

from __future__ import annotations

from fractions import Fraction

from expected import chapter, verdict_tests

from casteljau.runner.engine import Config, run_claim
from casteljau.runner.registry import by_id

CFG = Config(max_n=4, digits=30)


#: §3.5-3.10, one module per section over ch3_blossom_common
CLAIMS = chapter("ch3_blossom_common", *(f"ch3_{k}" for k in range(5, 11))).CLAIMS
records, test_expected_verdict = verdict_tests(CLAIMS, CFG)


def test_cubic_line2_is_refuted_with_a_separating_counterexample():
    rec = run_claim(by_id("jaklic2013:cubic/line2"), CFG)
    assert rec["verdict"] == "REFUTED"
    cex = rec["counterexample"]
    val = {k: Fraction(v) for k, v in cex.items() if k not in ("n", "where", "lhs", "rhs")}
    t1, t2, t3 = (val.get(name, Fraction(0)) for name in ("t1", "t2", "t3"))
    b2, b3 = val.get("b2", Fraction(0)), val.get("b3", Fraction(0))
    lhs, rhs = Fraction(cex["lhs"]), Fraction(cex["rhs"])
    # line 1 minus the printed line 2 is t2 (t1 - 1) b[1, 1, t3], b[1, 1, t3] = (1-t3) b2 + t3 b3
    assert lhs - rhs == t2 * (t1 - 1) * ((1 - t3) * b2 + t3 * b3)
    assert lhs != rhs
    fixed = run_claim(by_id(rec["corrected_by"]), CFG)
    assert fixed["verdict"] == "PROVED_FIXED"


def test_index_general_elevation_claims_are_proved_for_all_degrees():
    for cid in ("jaklic2013:eq3.31", "jaklic2013:elevation", "jaklic2013:thm9/base",
                "jaklic2013:thm9/step", "jaklic2013:thm9"):
        assert run_claim(by_id(cid), CFG)["verdict"] == "PROVED_GENERAL", cid
