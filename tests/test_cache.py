"""The proof cache (issue 9): a second unchanged run reuses every record; a change to a claim,
to the engine or to the claim's document invalidates exactly those records; machine-dependent
verdicts are never stored; a damaged cache file is a miss, never trusted."""

from __future__ import annotations

import dataclasses
import json

import pytest
import sympy as sp

from casteljau.runner import cache as cache_mod
from casteljau.runner.cli import main
from casteljau.runner.engine import Config, run_claims
from casteljau.runner.registry import select

CLAIMS = select(["kms2007"], ["kms2007:prop1/step*"])[:3] + select(["gms2006"])[:2]


def _cfg(tmp_path) -> Config:
    return Config(max_n=3, digits=30, jobs=2, cache=str(tmp_path / "cache"))


def _strip(rec: dict) -> dict:
    return {k: v for k, v in rec.items() if k not in ("cached", "seconds")}


def test_second_run_reuses_every_record(tmp_path):
    cold = run_claims(CLAIMS, _cfg(tmp_path))
    warm = run_claims(CLAIMS, _cfg(tmp_path))
    assert not any(r.get("cached") for r in cold)
    assert all(r.get("cached") for r in warm)
    assert [_strip(r) for r in warm] == [json.loads(json.dumps(_strip(r))) for r in cold]


def test_a_changed_claim_is_proved_again(tmp_path):
    run_claims(CLAIMS, _cfg(tmp_path))
    changed = dataclasses.replace(CLAIMS[0], statement=sp.Eq(sp.Symbol("x"), sp.Symbol("x")))
    recs = run_claims([changed, *CLAIMS[1:]], _cfg(tmp_path))
    assert not recs[0].get("cached") and all(r.get("cached") for r in recs[1:])


def test_settings_are_part_of_the_key(tmp_path):
    run_claims(CLAIMS[:1], _cfg(tmp_path))
    other = dataclasses.replace(_cfg(tmp_path), max_n=4)
    assert not run_claims(CLAIMS[:1], other)[0].get("cached")


def test_engine_and_document_changes_invalidate_what_they_should(tmp_path, monkeypatch):
    run_claims(CLAIMS, _cfg(tmp_path))
    real = cache_mod.document_fingerprint

    def doc_changed(doc: str):  # gms2006's sources changed, kms2007's did not
        return "changed" if doc == "gms2006" else real(doc)

    monkeypatch.setattr(cache_mod, "document_fingerprint", doc_changed)
    recs = run_claims(CLAIMS, _cfg(tmp_path))
    assert [bool(r.get("cached")) for r in recs] == [c.doc == "kms2007" for c in CLAIMS]
    monkeypatch.setattr(cache_mod, "engine_fingerprint", lambda: "another engine")
    assert not any(r.get("cached") for r in run_claims(CLAIMS, _cfg(tmp_path)))


def test_timeouts_are_not_stored_and_damaged_files_are_misses(tmp_path):
    store = cache_mod.ProofCache(tmp_path / "c")
    claim, cfg = CLAIMS[0], Config(max_n=3, digits=30, seed=1)
    store.put(claim, cfg, {"id": claim.id, "verdict": "TIMEOUT"})
    assert store.get(claim, cfg) is None
    store.put(claim, cfg, {"id": claim.id, "verdict": "PROVED_GENERAL"})
    assert store.get(claim, cfg)["verdict"] == "PROVED_GENERAL"
    assert store.get(claim, dataclasses.replace(cfg, certify=True)) is None
    k = cache_mod.key(claim, cfg)
    path = tmp_path / "c" / k[:2] / f"{k}.json"
    path.write_text("{not json", encoding="utf-8")
    assert store.get(claim, cfg) is None
    path.write_text(json.dumps({"key": k, "id": "another:id", "record": {}}), encoding="utf-8")
    assert store.get(claim, cfg) is None


@pytest.mark.parametrize("flag", [[], ["--no-cache"]])
def test_cli_reports_reuse(tmp_path, capsys, flag):
    args = ["run", "--doc", "kms2007", "--claim", "kms2007:prop1/step1", "--max-n", "3",
            "--quiet", "--cache", str(tmp_path / "cli-cache"), *flag]
    assert main(args) == 0
    first = capsys.readouterr().out
    assert main(args) == 0
    second = capsys.readouterr().out
    if flag:
        assert "proof cache" not in first + second
    else:
        assert "0 of 1 records reused" in first and "1 of 1 records reused" in second
