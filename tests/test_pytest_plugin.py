"""The pytest plugin: a user's repository with *.claims.toml files gets formula regression."""

from __future__ import annotations

from importlib.metadata import entry_points
from pathlib import Path

import pytest

# import the engine (numpy, flint) before pytester's in-process runs, which snapshot and restore
# sys.modules: numpy cannot be loaded twice in one process
import casteljau.runner.api  # noqa: F401
import casteljau.runner.cli  # noqa: F401

pytest_plugins = ["pytester"]

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "bernstein.claims.toml"
INSTALLED = any(ep.value == "casteljau.runner.pytest_plugin"
                for ep in entry_points(group="pytest11"))
ARGS = ([] if INSTALLED else ["-p", "casteljau.runner.pytest_plugin"]) + [
    "-p", "no:cacheprovider", "--claims-max-n", "6", "--claims-digits", "30"]


def test_entry_point_declared() -> None:
    text = (Path(__file__).resolve().parents[1] / "pyproject.toml").read_text()
    assert '[project.entry-points.pytest11]\ncasteljau = "casteljau.runner.pytest_plugin"' in text


def test_collects_one_item_per_claim_and_derivation(pytester: pytest.Pytester) -> None:
    pytester.makefile(".claims.toml", notes=EXAMPLE.read_text())
    res = pytester.runpytest(*ARGS, "--collect-only", "-q")
    out = res.stdout.str()
    for name in ("recursion", "recursion-n0", "recursion-latex", "curve-endpoint", "unity"):
        assert f"notes.claims.toml::{name}\n" in out + "\n"
    assert "unity/step" not in out  # one item per derivation, not per step
    res = pytester.runpytest(*ARGS)
    res.assert_outcomes(passed=5)


def test_wrong_step_fails_with_localized_message(pytester: pytest.Pytester) -> None:
    pytester.makefile(".claims.toml",
                      notes=EXAMPLE.read_text().replace("(1-t)^{n-j}", "(1+t)^{n-j}"))
    res = pytester.runpytest(*ARGS)
    res.assert_outcomes(passed=4, failed=1)
    out = res.stdout.str()
    assert "FAILED notes.claims.toml::unity - unity: step 2 -> 3: REFUTED" in out
    assert "counterexample n = 1" in out and "left - right = -2*t at n = 1" in out
    assert "ok    unity: step 1 -> 2: PROVED_GENERAL" in out


def test_unreadable_file_is_one_failing_item(pytester: pytest.Pytester) -> None:
    pytester.makefile(".claims.toml", bad='[document]\nkey = "m"\n[[claim]]\nid = "a"\n'
                                          'lhs = "__import__(\'os\')"\nrhs = "1"\n')
    pytester.makefile(".toml", other="[not] = 'a claim file'\n")  # not collected
    res = pytester.runpytest(*ARGS)
    res.assert_outcomes(failed=1)
    res.stdout.fnmatch_lines(["*bad.claims.toml:5:19: unparsable expression: unexpected "
                              "character \"'\" (a string is not allowed in a formula)*"])


def test_items_run_under_xdist(pytester: pytest.Pytester) -> None:
    """A user's claim collection can be spread over processes with ``pytest -n``."""
    pytest.importorskip("xdist")
    pytester.makefile(".claims.toml", notes=EXAMPLE.read_text())
    res = pytester.runpytest_subprocess(*ARGS, "-n", "2")
    res.assert_outcomes(passed=5)
