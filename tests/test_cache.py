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


FILE = '''[document]
key = "notes"
[symbols]
t = { type = "real", min = "0", max = "1" }
n = { type = "integer", min = "0" }
[[claim]]
id = "a"
lhs = "(1-t)**2 + 2*t*(1-t) + t**2"
rhs = "1"
[[claim]]
id = "b"
lhs = "Sum(binomial(n, k)*t**k*(1-t)**(n-k), (k, 0, n))"
rhs = "1"
[[claim]]
id = "c"
lhs = "t*(1-t)"
rhs = "t - t**2"
'''


def _check(tmp_path, text, name):
    f = tmp_path / "lecture.claims.toml"
    f.write_text(text)
    out = tmp_path / f"{name}.json"
    code = main(["check", str(f), "--cache", str(tmp_path / "cache"), "--max-n", "3", "--digits", "30",
                 "--jobs", "2", "--quiet", "--json", str(out)])
    assert code == 0
    return {r["id"]: r for r in json.loads(out.read_text())["claims"]}


def test_check_uses_the_cache_and_an_edit_reproves_only_that_claim(tmp_path, capsys):
    cold = _check(tmp_path, FILE, "cold")
    assert not any(r.get("cached") for r in cold.values())
    warm = _check(tmp_path, FILE, "warm")
    assert all(r.get("cached") for r in warm.values())
    assert {k: r["verdict"] for k, r in warm.items()} == {k: r["verdict"] for k, r in cold.items()}
    # claim c edited, and every claim moved two lines down: only c is proved again, and the
    # reused records say where the claims stand now
    edited = "# lecture 4\n\n" + FILE.replace('rhs = "t - t**2"', 'rhs = "-(t**2) + t"')
    again = _check(tmp_path, edited, "edited")
    assert again["notes:a"].get("cached") and again["notes:b"].get("cached")
    assert not again["notes:c"].get("cached") and again["notes:c"]["verdict"] == cold["notes:c"]["verdict"]
    assert again["notes:a"]["location"] != cold["notes:a"]["location"]


def test_two_concurrent_runs_share_one_cache(tmp_path):
    """Two runs at once on one cache directory (as on a shared file system): records are written
    atomically, both runs get every verdict, and a third run reuses them all."""
    import multiprocessing as mp

    ctx = mp.get_context("fork")
    cfg = _cfg(tmp_path)
    queue = ctx.Queue()

    def one_run(tag):
        queue.put((tag, [r["verdict"] for r in run_claims(CLAIMS, cfg)]))

    runs = [ctx.Process(target=one_run, args=(k,)) for k in range(2)]
    for p in runs:
        p.start()
    got = dict(queue.get(timeout=600) for _ in runs)
    for p in runs:
        p.join(timeout=60)
    a, b = got[0], got[1]
    assert a == b
    third = run_claims(CLAIMS, cfg)
    assert all(r.get("cached") for r in third)
    assert [r["verdict"] for r in third] == a
    leftovers = [p for p in (tmp_path / "cache").rglob("*.tmp")]
    assert not leftovers


def test_runs_record_how_long_each_claim_took(tmp_path):
    run_claims(CLAIMS, _cfg(tmp_path))
    store = cache_mod.ProofCache(tmp_path / "cache")
    took = store.timings()
    assert set(took) == {c.id for c in CLAIMS} and all(v >= 0 for v in took.values())
    (tmp_path / "cache" / "timings.json").write_text("{damaged")
    assert store.timings() == {}  # a damaged file only loses the order, never a verdict
    assert [r["verdict"] for r in run_claims(CLAIMS, _cfg(tmp_path))]
