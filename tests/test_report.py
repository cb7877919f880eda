"""The LaTeX/PDF report: builds for one document and for all, errata, --from-json, bad input."""

from __future__ import annotations

import json
import shutil

import pytest

from casteljau.report.build import tex
from casteljau.runner.cli import main

HAVE_TEX = bool(shutil.which("latexmk") and shutil.which("pdflatex"))


#: every claim of kms2007 and gms2006, and of jaklic2013 a sample from each chapter with every
#: printed erratum (the full report of every claim is built and compiled by .ci/run)
CLAIMS = ["kms2007:*", "gms2006:*", "jaklic2013:eq2.1*", "jaklic2013:thm3*", "jaklic2013:eq3.4*",
          "jaklic2013:eq4.1*", "jaklic2013:eq5.1*", "jaklic2013:dB/roots*", "jaklic2013:cubic/*",
          "jaklic2013:eq3.55*", "jaklic2013:thm15/*", "jaklic2013:eq5.6*", "jaklic2013:eq5.30*",
          "jaklic2013:tri/n2/*"]


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    path = tmp_path_factory.mktemp("run") / "results.json"
    picks = [a for c in CLAIMS for a in ("--claim", c)]
    assert main(["run", *picks, "--max-n", "2", "--digits", "20", "--quiet", "--jobs", "2",
                 "--json", str(path)]) == 0
    return path


def test_text_is_escaped_by_pylatexenc():
    out = tex("50% of x_1 & {a} # ~ Учитывая")
    for raw in ("50%", "x_1", "& ", "{a}", "# "):
        assert raw not in out
    assert r"\foreignlanguage{russian}" in out


def test_report_for_one_document_tex_only(results, tmp_path, capsys):
    out = tmp_path / "one"
    assert main(["report", "--from-json", str(results), "--doc", "kms2007", "--no-pdf", "--out",
                 str(out)]) == 0
    text = (out / "casteljau-report.tex").read_text()
    body = text[text.index(r"\section"):]  # after the title page (whose run header names the
    data = json.loads(results.read_text())  # claim patterns of the command line)
    for c in data["claims"]:
        assert (c["id"] + "}" in body or c["id"] + " " in body) == (c["doc"] == "kms2007"), c["id"]
    assert r"\includegraphics" in text
    for f in (out / "figures").glob("*.pdf"):
        assert f.stat().st_size > 0


def test_errata_entry_for_the_refuted_claim(results, tmp_path):
    out = tmp_path / "errata"
    assert main(["report", "--from-json", str(results), "--doc", "gms2006", "--no-pdf", "--out",
                 str(out)]) == 0
    text = (out / "casteljau-report.tex").read_text()
    errata = text[text.index(r"\section{Errata}"):text.index(r"\section{", text.index(
        r"\section{Errata}") + 5)]
    assert "gms2006:delta/line1" in errata and "gms2006:delta/line1-corrected" in errata
    assert "Counterexample" in errata and "PROVED GENERAL" in errata


@pytest.mark.skipif(not HAVE_TEX, reason="latexmk/pdflatex not installed (CI installs TeX Live)")
def test_report_for_all_documents_compiles(results, tmp_path):
    out = tmp_path / "all"
    assert main(["report", "--from-json", str(results), "--out", str(out)]) == 0
    pdf = out / "casteljau-report.pdf"
    assert pdf.read_bytes()[:4] == b"%PDF"
    log = (out / "casteljau-report.log").read_text(errors="replace")
    assert "LaTeX Error" not in log and "Fatal error" not in log


def test_report_without_latexmk_says_how(results, tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(shutil, "which", lambda name: None)
    out = tmp_path / "nolatex"
    assert main(["report", "--from-json", str(results), "--doc", "kms2007", "--out", str(out)]) == 0
    assert "latexmk -pdf" in capsys.readouterr().out
    assert (out / "casteljau-report.tex").exists()


@pytest.mark.parametrize("content", ["{oops", '{"header": {"schema_version": 7}, "claims": []}'])
def test_bad_from_json(tmp_path, capsys, content):
    bad = tmp_path / "bad.json"
    bad.write_text(content)
    out = tmp_path / "never"
    assert main(["report", "--from-json", str(bad), "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("casteljau: error:")
    assert not out.exists()


def test_combining_accents_and_unknown_characters_never_break_latex():
    out = tex("b\u0302_(r,j,k) and \u2603")
    assert r"\^{b}" in out and "[U+2603]" in out and all(ord(c) < 128 for c in out)
