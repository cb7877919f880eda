"""The check every document's test module shares: each claim gets its expected verdict, and a
refuted printed formula carries a separating counterexample and is linked to its correction.

The claims of a module are run once, in the order of the text, through the engine's
``run_claims`` (one worker process at a time), as ``casteljau run`` runs them: a deduction finds
the verdicts of premises decided earlier in the run (``engine.KNOWN``).

With ``CASTELJAU_TEST_RECORDS`` set to the JSON of a ``casteljau run`` of the same commit (CI runs
the whole suite once, then the tests), a claim whose record there has the claim's own statement
hash is not proved again: its record is checked.  Every other claim is run here."""

from __future__ import annotations

import importlib
import json
import os
import types
from typing import Any

from casteljau.runner.engine import KNOWN, Config, canonical_hash, run_claims
from casteljau.runner.registry import by_id


def chapter(common: str, *parts: str) -> types.SimpleNamespace:
    """A chapter of jaklic2013 written as one module per section over a ``common`` module: one
    namespace of every module's names, ``CLAIMS`` of the sections in order, the common docstring."""
    mods = [importlib.import_module(f"casteljau.proofs.jaklic2013.{m}") for m in (common, *parts)]
    ns = types.SimpleNamespace(**{k: v for m in mods for k, v in vars(m).items() if not k.startswith("__")})
    ns.CLAIMS = [c for m in mods[1:] for c in m.CLAIMS]
    ns.__doc__ = mods[0].__doc__
    return ns


def recorded(claims: list[Any]) -> dict[str, dict[str, Any]]:
    """The records of ``claims`` in ``$CASTELJAU_TEST_RECORDS`` with the claims' statement hashes."""
    path = os.environ.get("CASTELJAU_TEST_RECORDS")
    if not path:
        return {}
    with open(path, encoding="utf-8") as fh:
        by = {r["id"]: r for r in json.load(fh)["claims"]}
    out = {c.id: by[c.id] for c in claims
           if c.id in by and by[c.id].get("statement_hash") == canonical_hash(c)}
    for rec in out.values():  # premises decided in that run
        KNOWN[rec["id"]] = rec["verdict"]
    return out


def run_once(claims: list[Any], cfg: Config) -> dict[str, dict[str, Any]]:
    out = recorded(claims)
    todo = [c for c in claims if c.id not in out]
    return {**out, **{rec["id"]: rec for rec in run_claims(todo, cfg)}}


def assert_expected(claim: Any, rec: dict[str, Any]) -> None:
    assert rec["verdict"] == claim.expect.value, (rec["reason"], rec["evidence"])
    if claim.expect.value != "REFUTED":
        return
    cex = rec["counterexample"]
    assert cex, rec
    if "lhs" in cex and "rhs" in cex:
        assert cex["lhs"] != cex["rhs"], cex
    if claim.corrected_by is not None:
        assert by_id(claim.corrected_by).corrects == claim.id


def verdict_tests(claims: list[Any], cfg: Config) -> tuple[Any, Any]:
    """A module's ``records`` fixture and its ``test_expected_verdict`` test, one item per claim:
    ``records, test_expected_verdict = verdict_tests(mod.CLAIMS, CFG)``."""
    import pytest

    @pytest.fixture(scope="module")
    def records() -> dict[str, dict[str, Any]]:
        return run_once(claims, cfg)

    @pytest.mark.parametrize("claim", list(claims), ids=lambda c: c.id)
    def test_expected_verdict(claim: Any, records: dict[str, dict[str, Any]]) -> None:
        assert_expected(claim, records[claim.id])

    return records, test_expected_verdict
