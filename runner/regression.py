"""Regression against a saved run: a claim whose verdict weakened, flipped or disappeared, or
whose statement changed under the same id, is a regression.

>>> old = {"header": {"schema_version": 1}, "claims": [{"id": "a:1", "verdict": "PROVED_GENERAL",
...        "statement_hash": "h"}]}
>>> new = [{"id": "a:1", "verdict": "PROVED_FIXED", "statement_hash": "h", "doc": "a"}]
>>> [str(r.kind) for r in compare(old, new, {"a:1"})]
['weakened']
"""

from __future__ import annotations

import enum
import json
from dataclasses import dataclass
from typing import Any

from casteljau.model.claim import Verdict

SCHEMA_VERSION = 1


class BaselineError(ValueError):
    """The baseline cannot be used: unreadable, not JSON, wrong schema version."""


class Change(enum.StrEnum):
    """What happened to a claim of the baseline."""

    WEAKENED = "weakened"
    FLIPPED = "flipped"
    DISAPPEARED = "disappeared"
    STATEMENT_CHANGED = "statement changed"


@dataclass(frozen=True)
class Regression:
    id: str
    kind: Change
    old: str
    new: str

    def __str__(self) -> str:
        return f"{self.kind.value:<18} {self.id}: {self.old} -> {self.new}"


def load_baseline(path: str) -> dict[str, Any]:
    try:
        with open(path, encoding="utf-8") as fh:
            data = json.load(fh)
    except OSError as exc:
        raise BaselineError(f"baseline {path}: cannot read ({exc.strerror})") from None
    except json.JSONDecodeError as exc:
        raise BaselineError(f"baseline {path}:{exc.lineno}:{exc.colno}: not valid JSON") from None
    if not isinstance(data, dict) or not isinstance(data.get("header"), dict) or not isinstance(
            data.get("claims"), list):
        raise BaselineError(f"baseline {path}: not a casteljau results file (no header/claims)")
    version = data["header"].get("schema_version")
    if version != SCHEMA_VERSION:
        raise BaselineError(f"baseline {path}: schema version {version!r}, expected {SCHEMA_VERSION}")
    for k, c in enumerate(data["claims"]):
        if not isinstance(c, dict) or not {"id", "verdict", "statement_hash"} <= set(c):
            raise BaselineError(f"baseline {path}: claim #{k} lacks id/verdict/statement_hash")
    return data


#: what a baseline keeps of each record (a regression compares verdicts and statements)
BASELINE_FIELDS = ("id", "doc", "verdict", "expected_verdict", "statement_hash", "kernel_checked",
                   "untrusted_verdict")


def baseline_of(results: dict[str, Any]) -> dict[str, Any]:
    """The baseline of a results file: its header and, per claim, :data:`BASELINE_FIELDS` with
    the number of assumed steps (certificates and evidence stay in the results file)."""
    return {"header": results["header"], "summary": results.get("summary"),
            "claims": [{**{k: r.get(k) for k in BASELINE_FIELDS},
                        "assumed": len(r.get("assumed") or [])} for r in results["claims"]]}


def _rank(verdict: str) -> int:
    try:
        return Verdict(verdict).rank
    except ValueError:
        return -1


def compare(baseline: dict[str, Any], records: list[dict[str, Any]], scope: set[str]
            ) -> list[Regression]:
    """Regressions of ``records`` against ``baseline``, for baseline claims in ``scope`` (the ids
    this run was asked to cover, including ids that no longer exist)."""
    now = {r["id"]: r for r in records}
    out: list[Regression] = []
    for old in baseline["claims"]:
        cid = old["id"]
        if cid not in scope:
            continue
        new = now.get(cid)
        if new is None:
            out.append(Regression(cid, Change.DISAPPEARED, old["verdict"], "-"))
            continue
        if new["statement_hash"] != old["statement_hash"]:
            out.append(Regression(cid, Change.STATEMENT_CHANGED, old["statement_hash"],
                                  new["statement_hash"]))
        ov, nv = old["verdict"], new["verdict"]
        if ov == nv:
            continue
        refuted = {ov, nv} & {Verdict.REFUTED.value}
        if refuted:
            out.append(Regression(cid, Change.FLIPPED, ov, nv))
        elif _rank(nv) < _rank(ov):
            out.append(Regression(cid, Change.WEAKENED, ov, nv))
    return out


def improvements(baseline: dict[str, Any], records: list[dict[str, Any]]) -> list[str]:
    old = {c["id"]: c for c in baseline["claims"]}
    notes = []
    for r in records:
        o = old.get(r["id"])
        if o is None:
            notes.append(f"new claim {r['id']}: {r['verdict']}")
        elif o["verdict"] != r["verdict"] and _rank(r["verdict"]) > _rank(o["verdict"]) and (
                Verdict.REFUTED.value not in (o["verdict"], r["verdict"])):
            notes.append(f"stronger {r['id']}: {o['verdict']} -> {r['verdict']}")
    return notes
