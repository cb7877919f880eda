"""Render a run's results as a LaTeX document (jinja2) and compile it to PDF (latexmk).

Text goes through pylatexenc (:func:`tex`); formulas come from SymPy's LaTeX printer (the
``statement_latex`` of each claim) and are marked :class:`Tex` so that they pass unescaped.
The template uses LaTeX-safe delimiters ``((* ... *))``, ``((( ... )))``, ``((= ... =))``.
"""

from __future__ import annotations

import json
import logging
import os
import re
import shutil
import subprocess
import tempfile
import unicodedata
from collections.abc import Iterable
from pathlib import Path
from typing import Any

import jinja2
from pylatexenc.latexencode import UnicodeToLatexEncoder

from casteljau.model.claim import Verdict

logging.getLogger("pylatexenc").setLevel(logging.ERROR)  # unknown characters are handled below
_ENCODER = UnicodeToLatexEncoder(non_ascii_only=False, unknown_char_policy="keep",
                                 replacement_latex_protection="braces-all")

BADGE_COLOR = {"PROVED_GENERAL": "vgeneral", "PROVED_FIXED": "vfixed", "REFUTED": "vrefuted",
               "NUMERIC_ONLY": "vnumeric", "UNKNOWN": "vunknown", "CONFLICT": "vconflict",
               "TIMEOUT": "verror", "ERROR": "verror"}
LEGEND = {
    "PROVED_GENERAL": "for all degrees and indices (or all values)",
    "PROVED_FIXED": "exactly, for each listed fixed value",
    "REFUTED": "a concrete counterexample",
    "NUMERIC_ONLY": "numeric evidence only",
    "UNKNOWN": "no method succeeded",
    "CONFLICT": "two methods disagree",
    "TIMEOUT": "ran out of time",
    "ERROR": "a method raised",
}


class Tex(str):
    """A string that is already LaTeX (a formula from SymPy's printer, a badge)."""


_CYRILLIC = re.compile(r"[\u0400-\u04ff]+(?:[\s,.;:!?()«»\-–—]+[\u0400-\u04ff]+)*")


#: combining accents (a base letter followed by the mark) and their LaTeX text accents
_COMBINING = {"\u0300": "`", "\u0301": "'", "\u0302": "^", "\u0303": "~", "\u0304": "=",
              "\u0307": ".", "\u0308": '"', "\u030c": "v"}


def _latin(text: str) -> str:
    """pylatexenc's conversion, with combining accents set as accent commands on their base and
    any character it cannot represent shown as ``[U+XXXX]`` (never a LaTeX error)."""
    text = unicodedata.normalize("NFC", text)
    whole = _ENCODER.unicode_to_latex(text)
    if all(ord(c) < 128 for c in whole):  # the common case: one call
        return whole
    out: list[str] = []
    for ch in text:
        if ch in _COMBINING and out:
            out[-1] = "\\" + _COMBINING[ch] + "{" + out[-1] + "}"
            continue
        piece = _ENCODER.unicode_to_latex(ch)
        if any(ord(c) > 127 for c in piece):
            piece = r"\texttt{[U+" + f"{ord(ch):04X}" + "]}"
        out.append(piece)
    return "".join(out)


def tex(text: Any) -> Tex:
    """Plain text to LaTeX (pylatexenc: specials, accents, Cyrillic, math symbols); runs of
    Cyrillic are set in Russian (``\\foreignlanguage``, T2A font encoding)."""
    text = str(text)
    out, pos = [], 0
    for m in _CYRILLIC.finditer(text):
        out.append(_latin(text[pos:m.start()]))
        out.append(r"\foreignlanguage{russian}{" + _ENCODER.unicode_to_latex(m.group()) + "}")
        pos = m.end()
    out.append(_latin(text[pos:]))
    return Tex("".join(out))


def _finalize(value: Any) -> str:
    if isinstance(value, Tex):
        return value
    if value is None:
        return ""
    return tex(value)


def environment() -> jinja2.Environment:
    return jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(Path(__file__).parent / "templates")),
        block_start_string="((*", block_end_string="*))",
        variable_start_string="(((", variable_end_string=")))",
        comment_start_string="((=", comment_end_string="=))",
        trim_blocks=True, lstrip_blocks=True, autoescape=False, finalize=_finalize,
        undefined=jinja2.StrictUndefined, keep_trailing_newline=True)


def badge(verdict: str) -> Tex:
    color = BADGE_COLOR.get(verdict, "verror")
    return Tex(rf"\badge{{{color}}}{{{tex(verdict.replace('_', ' '))}}}")


def _short(text: str, lines: int = 6, width: int = 400) -> str:
    parts = [p for p in str(text).splitlines() if p.strip()]
    out = "; ".join(parts[:lines])
    if len(parts) > lines:
        out += f"; ... ({len(parts) - lines} more lines)"
    return out[:width] + (" ..." if len(out) > width else "")


def _cex(cex: dict | None) -> str:
    if not cex:
        return ""
    return ", ".join(f"{k} = {v}" for k, v in cex.items())


def _numeric(num: dict | None) -> str:
    if not num:
        return ""
    text = f"max error {num['max_error']} at {num['digits']} digits over {num['points']} points"
    if num.get("hausdorff"):
        text += f"; sampled Hausdorff distance {num['hausdorff']}"
    return text


def _trust(rec: dict[str, Any]) -> str:
    """What a verdict rests on: the kernel's check, assumed steps; an untrusted prover's result."""
    n = len(rec.get("assumed") or [])
    parts = []
    if rec.get("verdict") in ("PROVED_GENERAL", "PROVED_FIXED"):
        parts.append("checked by the kernel")
        if n:
            parts.append(f"{n} assumed step{'s' if n > 1 else ''} (argued in words)")
    if rec.get("untrusted_verdict"):
        parts.append(f"an untrusted prover says {rec['untrusted_verdict']}, the kernel cannot "
                     "check it yet")
    return "[" + "; ".join(parts) + "] " if parts else ""


def _claim_view(rec: dict[str, Any], by_id: dict[str, dict[str, Any]]) -> dict[str, Any]:
    corrected = by_id.get(rec.get("corrected_by") or "")
    ev = rec.get("evidence") or {}
    exact = ev.get("exact") or {}
    general = ev.get("general") or {}
    exact_text = ""
    if exact.get("status") in ("proved", "refuted"):
        exact_text = f"{exact.get('status')} by {exact.get('method')}"
        if exact.get("certificate"):
            exact_text += f" ({_short(exact['certificate'], 2, 160)})"
    difference = general.get("certificate", "") if rec["verdict"] == "REFUTED" else ""
    return {
        "id": rec["id"], "title": rec["title"], "location": rec["location"],
        "statement": Tex(rec["statement_latex"]), "badge": badge(rec["verdict"]),
        "method": _trust(rec) + (rec.get("method") or ""),
        "certificate": _short(rec.get("certificate") or ""),
        "exact": exact_text, "numeric": _numeric(rec.get("numeric")),
        "reason": rec.get("reason") or "", "counterexample": _cex(rec.get("counterexample")),
        "difference": _short(difference, 1, 200),
        "corrected": None if corrected is None else {
            "id": corrected["id"], "statement": Tex(corrected["statement_latex"]),
            "badge": badge(corrected["verdict"])},
    }


def render(results: dict[str, Any], figures: Iterable[Any] = (), titles: dict[str, str] | None
           = None, figure_dir: str = "figures") -> str:
    """The LaTeX source for a results dictionary (the ``--json`` format)."""
    records = results["claims"]
    by_id = {r["id"]: r for r in records}
    titles = titles or {}
    docs: list[dict[str, Any]] = []
    figs = list(figures)
    for key in dict.fromkeys(r["doc"] for r in records):
        mine = [r for r in records if r["doc"] == key]
        sections: dict[str, list] = {}
        for r in mine:
            sections.setdefault(r["section"], []).append(_claim_view(r, by_id))
        docs.append({
            "key": key, "title": titles.get(key, key), "count": len(mine),
            "sections": [{"name": name, "claims": cs} for name, cs in sections.items()],
            "figures": [{"file": f"{figure_dir}/{Path(f.path).name}", "caption": f.caption,
                         "label": f.label} for f in figs if f.doc == key],
        })
    errata = []
    for r in records:
        if r["verdict"] == Verdict.REFUTED.value:
            view = _claim_view(r, by_id)
            errata.append({"id": r["id"], "title": r["title"], "location": r["location"],
                           "printed": view["statement"], "corrected": view["corrected"],
                           "counterexample": view["counterexample"],
                           "difference": view["difference"]})
    header = results["header"]
    summ = results.get("summary", {})
    verdicts = [v.value for v in Verdict]
    summary = [{"doc": d, "counts": [c.get(v, 0) for v in verdicts],
                "seconds": f"{summ.get('seconds', {}).get(d, 0):.1f}"}
               for d, c in summ.get("documents", {}).items()]
    legend = Tex("; ".join(rf"{badge(v)} {tex(text)}" for v, text in LEGEND.items()) + ".")
    versions = ", ".join(f"{k} {v}" for k, v in header.get("versions", {}).items())
    title = ", ".join(d["key"] for d in docs)
    return environment().get_template("report.tex.j2").render(
        header=header, command=" ".join(header.get("command", [])), versions=versions,
        verdicts=[v.replace("_", " ").lower() for v in verdicts], summary=summary,
        legend=legend, errata=errata, documents=docs, title=title)


def write_atomic(path: Path, text: str) -> None:
    fd, tmp = tempfile.mkstemp(prefix=".casteljau-", dir=str(path.parent))
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def compile_pdf(tex_path: Path) -> tuple[bool, str]:
    """latexmk -pdf in the report folder; returns (ok, message)."""
    if not (shutil.which("latexmk") and shutil.which("pdflatex")):
        return False, (f"latexmk/pdflatex not found; compile with: cd {tex_path.parent} && "
                       f"latexmk -pdf {tex_path.name}  (Debian: apt-get install "
                       "texlive-latex-base texlive-latex-recommended texlive-fonts-recommended "
                       "texlive-lang-cyrillic latexmk)")
    proc = subprocess.run(["latexmk", "-pdf", "-interaction=nonstopmode", "-halt-on-error",
                           tex_path.name], cwd=tex_path.parent, capture_output=True, text=True,
                          timeout=600)
    if proc.returncode != 0:
        log = tex_path.with_suffix(".log")
        return False, f"latexmk failed (exit {proc.returncode}); see {log}"
    return True, str(tex_path.with_suffix(".pdf"))


def build(results: dict[str, Any], out: Path, pdf: bool = True, titles: dict | None = None
          ) -> tuple[Path, str]:
    """Write figures and the .tex into ``out``; compile if asked. Returns (tex path, message)."""
    from . import figures as figmod

    out.mkdir(parents=True, exist_ok=True)
    figdir = out / "figures"
    figdir.mkdir(exist_ok=True)
    docs = list(dict.fromkeys(r["doc"] for r in results["claims"]))
    figs = figmod.all_figures(figdir, docs)
    tex_path = out / "casteljau-report.tex"
    write_atomic(tex_path, render(results, figs, titles))
    if not pdf:
        return tex_path, f"wrote {tex_path} (PDF not requested)"
    ok, msg = compile_pdf(tex_path)
    return tex_path, (f"wrote {msg}" if ok else msg) if ok else msg


def load_results(path: str) -> dict[str, Any]:
    from casteljau.runner.regression import load_baseline

    data = load_baseline(path)  # same checks: readable, JSON, schema version
    for rec in data["claims"]:
        for key in ("doc", "section", "title", "location", "statement_latex"):
            if key not in rec:
                from casteljau.runner.regression import BaselineError

                raise BaselineError(f"{path}: claim {rec.get('id')} lacks {key!r}")
    return data


__all__ = ["build", "render", "tex", "Tex", "load_results", "json"]
