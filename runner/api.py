r"""A small Python API for a user's own claims: the claim files of ``casteljau check``, from code.

Declare the symbols, state claims and derivations (formulas as text, SymPy-like or LaTeX, parsed
without ``eval`` exactly as in a claim file), check them with the project's engine, and get one
:class:`Result` per claim and per derivation step:

>>> from casteljau.runner.api import Notes
>>> notes = Notes("mynotes", "Lecture 3: Bernstein polynomials")
>>> notes.real("t", 0, 1); notes.integer("n", min=0); notes.integer("i", 0, "n")
>>> notes.claim("pascal", "binomial(n, i)",
...             "binomial(n-1, i) + binomial(n-1, i-1)", where={"n": {"min": 1}})
>>> notes.derivation("unity", ["1", "(t + (1 - t))^n",
...                            r"\sum_{j=0}^{n} \binom{n}{j} t^j (1-t)^{n-j}"])
>>> for r in notes.check(max_n=6):
...     print(r.id, r.verdict.value, r.ok)
mynotes:pascal PROVED_GENERAL True
mynotes:unity/step1->2 PROVED_GENERAL True
mynotes:unity/step2->3 PROVED_GENERAL True

A mistake is a :class:`~casteljau.runner.lang.userclaims.ClaimFileError` when the claims are built
(by :meth:`Notes.document` or :meth:`Notes.check`); a false step is a result with
``verdict == Verdict.REFUTED`` whose ``message`` names the step, the counterexample and the
difference of the two sides.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from casteljau.model.claim import Verdict
from casteljau.runner.engine import Config, run_claims
from casteljau.runner.lang.userclaims import Document, _Builder, finish_record

__all__ = ["Notes", "Result", "check_document", "Verdict"]


@dataclass
class Result:
    """The verdict of one claim or one derivation step."""

    id: str
    verdict: Verdict
    expected: str
    ok: bool
    message: str
    counterexample: dict[str, Any] | None
    record: dict[str, Any]

    def __str__(self) -> str:
        return self.message


def _bound(x: Any) -> str:
    return str(x)


class Notes:
    """A document of claims built in Python (the same contract as a ``*.claims.toml`` file)."""

    def __init__(self, key: str, title: str = "") -> None:
        self.data: dict[str, Any] = {"document": {"key": key, "title": title or key},
                                     "symbols": {}, "claim": [], "derivation": []}

    # -- symbols -------------------------------------------------------------------------------
    def real(self, name: str, min: Any = None, max: Any = None) -> None:  # noqa: A002
        """A real symbol, in ``[min, max]`` if both are given."""
        spec: dict[str, Any] = {"type": "real"}
        if min is not None:
            spec["min"] = _bound(min)
        if max is not None:
            spec["max"] = _bound(max)
        self.data["symbols"][name] = spec

    def positive(self, name: str) -> None:
        self.data["symbols"][name] = {"type": "positive"}

    def integer(self, name: str, min: Any = 0, max: Any = None) -> None:  # noqa: A002
        """An integer ``>= min`` (a degree), or ``min <= name <= max`` (an index; bounds may use
        other integer symbols, e.g. ``max="n"``)."""
        spec: dict[str, Any] = {"type": "integer", "min": _bound(min)}
        if max is not None:
            spec["max"] = _bound(max)
        self.data["symbols"][name] = spec

    def points(self, name: str, dim: int = 3) -> None:
        """Independent control points ``name[j]`` of ``R^dim``."""
        self.data["symbols"][name] = {"type": "points", "dim": dim}

    # -- statements ----------------------------------------------------------------------------
    def claim(self, id: str, lhs: str | None = None, rhs: str | None = None, *,  # noqa: A002
              latex: str | None = None, expect: str = "proved", source: str = "",
              note: str = "", where: dict[str, dict[str, Any]] | None = None,
              relation: str | None = None) -> None:
        """``lhs == rhs`` (SymPy-like syntax; ``relation``: ``<=``, ``<``, ``>=``, ``>`` or
        ``!=`` instead of ``==``), or one LaTeX equation or relation ``latex``."""
        item: dict[str, Any] = {"id": id, "expect": expect}
        if relation is not None:
            item["relation"] = relation
        if latex is not None:
            item["latex"] = latex
        if lhs is not None:
            item["lhs"] = lhs
        if rhs is not None:
            item["rhs"] = rhs
        item.update({k: v for k, v in (("source", source), ("note", note)) if v})
        if where:
            item["where"] = {k: {kk: _bound(vv) for kk, vv in v.items()} for k, v in where.items()}
        self.data["claim"].append(item)

    def derivation(self, id: str, steps: list[str], *, expect: str = "proved",  # noqa: A002
                   source: str = "", note: str = "",
                   where: dict[str, dict[str, Any]] | None = None) -> None:
        """A chain of formulas, each equal to the next (LaTeX or SymPy-like per step)."""
        item: dict[str, Any] = {"id": id, "steps": list(steps), "expect": expect}
        item.update({k: v for k, v in (("source", source), ("note", note)) if v})
        if where:
            item["where"] = {k: {kk: _bound(vv) for kk, vv in v.items()} for k, v in where.items()}
        self.data["derivation"].append(item)

    def document(self) -> Document:
        """Validate and build the engine claims (raises ``ClaimFileError``)."""
        data = {k: v for k, v in self.data.items() if v or k == "document"}
        return _Builder("", f"<{self.data['document']['key']}>", data).build()

    def check(self, max_n: int = 12, digits: int = 50, seed: int = 20070310,
              timeout: float = 600.0) -> list[Result]:
        """Run every claim and derivation step; one :class:`Result` each, in order."""
        return check_document(self.document(), Config(digits=digits, max_n=max_n, seed=seed,
                                                      timeout=timeout))


def check_document(doc: Document, cfg: Config | None = None) -> list[Result]:
    """Run a loaded document (from :func:`casteljau.runner.lang.userclaims.load` or :class:`Notes`)."""
    cfg = cfg or Config()
    out = []
    for claim, rec in zip(doc.claims, run_claims(doc.claims, cfg), strict=True):
        rec = finish_record(claim, rec)
        out.append(Result(rec["id"], Verdict(rec["verdict"]), rec["expected_verdict"], rec["ok"],
                          rec["localized"], rec.get("counterexample"), rec))
    return out
