"""The ``casteljau`` command: ``run``/``list``/``show`` in process (``cli.main``) and once as a
subprocess, the JSON record format, and bad input (exit 2, one error line, nothing written)."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from casteljau.runner.cli import main
from casteljau.runner.registry import select

RUN = ["run", "--doc", "kms2007", "--claim", "kms2007:prop1/step*", "--max-n", "3"]
HEADER_KEYS = {"schema_version", "versions", "seed", "digits", "max_n"}
CLAIM_KEYS = {"id", "doc", "location", "kind", "statement_latex", "verdict", "expected_verdict",
              "method", "evidence", "counterexample", "numeric", "seconds"}
VERDICTS = {"PROVED_GENERAL", "PROVED_FIXED", "REFUTED", "NUMERIC_ONLY", "UNKNOWN", "CONFLICT",
            "TIMEOUT", "ERROR"}


@pytest.fixture(autouse=True)
def _keep_sigpipe():
    """``casteljau list`` resets SIGPIPE for `| head`; do not leak that into the test process."""
    old = signal.getsignal(signal.SIGPIPE)
    yield
    signal.signal(signal.SIGPIPE, old)


def _check_json(path: Path, expect_ids: list[str], max_n: int) -> dict:
    data = json.loads(path.read_text(encoding="utf-8"))
    head = data["header"]
    assert HEADER_KEYS <= set(head), set(head)
    assert head["schema_version"] == 1
    assert head["max_n"] == max_n and head["digits"] == 50 and head["seed"] == 20070310
    assert {"casteljau", "python", "sympy", "mpmath", "python-flint"} <= set(head["versions"])
    recs = data["claims"]
    assert [r["id"] for r in recs] == expect_ids
    for r in recs:
        assert CLAIM_KEYS <= set(r), CLAIM_KEYS - set(r)
        assert r["doc"] == "kms2007"
        assert r["verdict"] in VERDICTS and r["expected_verdict"] in VERDICTS
        assert r["verdict"] == r["expected_verdict"], (r["id"], r["verdict"], r["reason"])
        assert isinstance(r["location"], str) and r["location"].startswith("kms2007")
        assert isinstance(r["statement_latex"], str) and r["statement_latex"]
        assert isinstance(r["method"], str) and r["method"]
        assert {"general", "exact", "numeric", "errors"} <= set(r["evidence"])
        assert r["counterexample"] is None  # all of these are true
        num = r["numeric"]
        assert {"digits", "max_error", "points"} <= set(num)
        assert num["digits"] == 50 and num["points"] > 0
        assert isinstance(r["seconds"], (int, float)) and r["seconds"] >= 0
    return data


def _files(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir())


def test_run_writes_the_json(tmp_path, capsys):
    out = tmp_path / "out.json"
    rc = main([*RUN, "--json", str(out)])
    captured = capsys.readouterr()
    assert rc == 0, captured.err
    ids = [c.id for c in select(["kms2007"], ["kms2007:prop1/step*"])]
    assert ids and all(x.startswith("kms2007:prop1/step") for x in ids)
    _check_json(out, ids, 3)
    assert _files(tmp_path) == ["out.json"]  # no temporary file left behind
    assert "claims got their expected verdict" in captured.out


def test_run_as_a_subprocess(tmp_path):
    script = Path(sys.executable).with_name("casteljau")
    cmd = [str(script)] if script.exists() else [sys.executable, "-m", "casteljau.runner.cli"]
    out = tmp_path / "sub.json"
    proc = subprocess.run([*cmd, *RUN, "--json", str(out)], capture_output=True, text=True,
                          timeout=120, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    ids = [c.id for c in select(["kms2007"], ["kms2007:prop1/step*"])]
    data = _check_json(out, ids, 3)
    assert data["header"]["command"][1:] == [*RUN, "--json", str(out)]
    assert _files(tmp_path) == ["sub.json"]


def test_python_dash_m_bad_input_as_a_subprocess(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "casteljau.runner.cli", "run", "--jobs", "0",
                           "--json", str(tmp_path / "x.json")], capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode == 2
    lines = proc.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("casteljau: error:"), proc.stderr
    assert _files(tmp_path) == []


def test_list_prints_every_id(capsys):
    assert main(["list"]) == 0
    out = capsys.readouterr().out
    listed = [line.split()[0] for line in out.splitlines() if line.strip()]
    ids = [c.id for c in select()]
    assert listed == ids
    assert "kms2007:multinomial" in listed and "kms2007:prop3/step12" in listed


def test_list_with_a_filter(capsys):
    assert main(["list", "--claim", "kms2007:prop2*"]) == 0
    listed = [line.split()[0] for line in capsys.readouterr().out.splitlines() if line.strip()]
    assert listed and all(x.startswith("kms2007:prop2") for x in listed)


def test_show_prints_the_verdict(capsys):
    rc = main(["show", "kms2007:multinomial", "--max-n", "3", "--digits", "20"])
    out = capsys.readouterr().out
    assert rc == 0
    assert "kms2007:multinomial" in out
    assert "verdict:    PROVED_GENERAL (expected PROVED_GENERAL)" in out


BAD = {
    "unknown claim id": ["run", "--claim", "kms2007:no-such-claim"],
    "unknown claim glob": ["run", "--doc", "kms2007", "--claim", "kms2007:zzz*"],
    "unknown doc": ["run", "--doc", "nosuchdoc"],
    "--digits abc": ["run", "--claim", "kms2007:multinomial", "--digits", "abc"],
    "--digits too small": ["run", "--claim", "kms2007:multinomial", "--digits", "3"],
    "--max-n -1": ["run", "--claim", "kms2007:multinomial", "--max-n", "-1"],
    "--max-n=-1": ["run", "--claim", "kms2007:multinomial", "--max-n=-1"],
    "--jobs 0": ["run", "--claim", "kms2007:multinomial", "--jobs", "0"],
    "--timeout 0": ["run", "--claim", "kms2007:multinomial", "--timeout", "0"],
    "--digits without value": ["run", "--claim", "kms2007:multinomial", "--digits"],
    "unknown option": ["run", "--claim", "kms2007:multinomial", "--frobnicate"],
}


@pytest.mark.parametrize("name", list(BAD))
def test_bad_input_exit_2_one_line_nothing_written(name, tmp_path, capsys):
    target = tmp_path / "out.json"
    rc = main([*BAD[name], "--json", str(target)])
    captured = capsys.readouterr()
    assert rc == 2
    lines = captured.err.splitlines()
    assert len(lines) == 1, captured.err
    assert lines[0].startswith("casteljau: error:")
    assert not target.exists()
    assert _files(tmp_path) == []  # nor any temporary file


@pytest.mark.parametrize("argv", [["frobnicate"], ["frobnicate", "--json", "X"], [],
                                  ["show", "kms2007:no-such-claim"], ["show"],
                                  ["list", "--doc", "nosuchdoc"],
                                  ["show", "kms2007:multinomial", "--max-n", "-1"]])
def test_bad_subcommands_exit_2_one_line(argv, tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    rc = main(argv)
    captured = capsys.readouterr()
    assert rc == 2
    lines = captured.err.splitlines()
    assert len(lines) == 1 and lines[0].startswith("casteljau: error:"), captured.err
    assert captured.out == ""
    assert _files(tmp_path) == []


def test_json_into_a_missing_folder(tmp_path, capsys):
    target = tmp_path / "missing" / "out.json"
    rc = main(["run", "--claim", "kms2007:multinomial", "--max-n", "2", "--json", str(target)])
    captured = capsys.readouterr()
    assert rc == 2
    lines = captured.err.splitlines()
    assert len(lines) == 1 and lines[0].startswith("casteljau: error:"), captured.err
    assert "missing" in lines[0]
    assert not target.exists() and not target.parent.exists()
    assert _files(tmp_path) == []
    assert captured.out == ""  # refused before any claim ran


def test_json_into_a_missing_folder_as_a_subprocess(tmp_path):
    target = tmp_path / "missing" / "out.json"
    proc = subprocess.run([sys.executable, "-m", "casteljau.runner.cli", "run", "--claim",
                           "kms2007:multinomial", "--json", str(target)], capture_output=True,
                          text=True, timeout=120, env={**os.environ, "COLUMNS": "80"})
    assert proc.returncode == 2
    lines = proc.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("casteljau: error:"), proc.stderr
    assert _files(tmp_path) == []


def test_json_onto_an_existing_folder(tmp_path):
    target = tmp_path / "a-folder"
    target.mkdir()
    proc = subprocess.run([sys.executable, "-m", "casteljau.runner.cli", "run", "--claim",
                           "kms2007:multinomial", "--max-n", "2", "--json", str(target)],
                          capture_output=True, text=True, timeout=120)
    assert _files(tmp_path) == ["a-folder"] and _files(target) == []  # nothing written
    lines = proc.stderr.splitlines()
    assert proc.returncode == 2, proc.stderr
    assert len(lines) == 1 and lines[0].startswith("casteljau: error:"), proc.stderr


def test_json_with_an_empty_path(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    rc = main(["run", "--claim", "kms2007:multinomial", "--max-n", "2", "--json", ""])
    captured = capsys.readouterr()
    assert rc == 2
    lines = captured.err.splitlines()
    assert len(lines) == 1 and lines[0].startswith("casteljau: error:"), captured.err


def test_repeated_doc_lists_each_claim_once(capsys):
    assert main(["list", "--doc", "kms2007", "--doc", "kms2007"]) == 0
    listed = [line.split()[0] for line in capsys.readouterr().out.splitlines() if line.strip()]
    assert listed == [c.id for c in select(["kms2007"])]
