"""``casteljau recheck RESULTS.json``: every certificate of a results file, re-checked by the
kernel alone (this module imports nothing but the kernel; the CLI runs it in a fresh process).

For each record whose verdict is PROVED_* or a kernel refutation, each kernel entry
(``record["kernel"]["general" | "exact"]``) is checked again from its statement and certificate;
a deduction's premises take their verdicts from the same file, and a premise whose own
certificate fails makes its dependents fail too.  The entry that decides the verdict (the general
one for PROVED_GENERAL, the exact one for PROVED_FIXED) must be there, with a certificate and a
level that gives that verdict.  One line per failing claim; exit 1 if any, 2 for an unreadable
file.  ``--jobs N`` (default: the number of CPUs) checks the certificates in N processes.
"""

from __future__ import annotations

import json
import os
import sys
from typing import Any

from .check import Statement, check
from .terms import Unsupported

PROVED = ("PROVED_GENERAL", "PROVED_FIXED")
#: the kernel levels of the entry that decides each PROVED verdict
DECIDES = {"general": ("general",), "exact": ("fixed", "general")}


def _entries(records: list[dict[str, Any]]) -> list[tuple[Any, str, Any, Any, dict[str, str]]]:
    """Every kernel entry with a certificate: (id, which, statement, certificate, premises with
    the verdicts the file gives them)."""
    by_id = {r.get("id"): r for r in records}
    out = []
    for rec in records:
        if rec.get("verdict") not in PROVED and rec.get("verdict") != "REFUTED":
            continue
        kern = rec.get("kernel") or {}
        for which in ("general", "exact"):
            entry = kern.get(which)
            if isinstance(entry, dict) and entry.get("cert") is not None:
                prem = {p: by_id.get(p, {}).get("verdict", "missing")
                        for p in (entry.get("premises") or {})}
                out.append((rec.get("id"), which, _statement(entry, kern), entry["cert"], prem))
    return out


def _statement(entry: dict[str, Any], kern: dict[str, Any]) -> Any:
    """An entry's statement: its own (``None``: the certificate proves its own statements),
    else the record's."""
    return entry["statement"] if "statement" in entry else kern.get("statement")


def _judge(job: tuple[Any, str, Any, Any, dict[str, str]]) -> tuple[str, str]:
    """The kernel's (level, detail) for one entry (in a worker process)."""
    _, _, sj, cert, prem = job
    try:
        st = Statement.from_json(sj) if sj is not None else None
    except Unsupported as exc:
        return "unreadable", str(exc)
    j = check(st, cert, prem)
    return j.level, j.detail


def recheck(records: list[dict[str, Any]], jobs: int = 1) -> tuple[list[str], int]:
    """(failure lines, entries re-checked); with ``jobs > 1`` the entries are checked in that
    many worker processes first (each with its premises' verdicts as the file gives them), and
    an entry whose premise fails its own re-check is checked again with that failure."""
    by_id = {r.get("id"): r for r in records}
    done: dict[tuple[Any, str], tuple[dict[str, str], tuple[str, str]]] = {}
    if jobs > 1:
        import multiprocessing as mp

        work = _entries(records)
        with mp.get_context("fork").Pool(jobs) as pool:
            for job, got in zip(work, pool.map(_judge, work, chunksize=4), strict=True):
                done[(job[0], job[1])] = (job[4], got)
    state: dict[str, bool] = {}
    counts = [0]
    lines: list[str] = []

    def ok(cid: str, depth: int = 0) -> bool:
        if cid in state:
            return state[cid]
        state[cid] = False  # cycles never pass
        rec = by_id.get(cid)
        good = rec is not None and depth < 200 and _record_ok(rec, lambda p: ok(p, depth + 1),
                                                             lines, counts, by_id, done)
        state[cid] = good
        return good

    for r in records:
        ok(r.get("id"))
    return lines, counts[0]


def _record_ok(rec: dict[str, Any], premise_ok: Any, lines: list[str], counts: list[int],
               by_id: dict[Any, dict[str, Any]], done: dict[tuple[Any, str], Any]) -> bool:
    verdict = rec.get("verdict")
    kern = rec.get("kernel") or {}
    cid = rec.get("id")
    if verdict not in PROVED and verdict != "REFUTED":
        return True
    need = {"PROVED_GENERAL": ("general",), "PROVED_FIXED": ("exact",)}.get(verdict, ())
    for which in ("general", "exact"):
        entry = kern.get(which)
        if not isinstance(entry, dict):
            if which in need:
                lines.append(f"{cid}: {verdict} without a kernel entry for the {which} check")
                return False
            continue
        cert = entry.get("cert")
        if which in need and (cert is None or entry.get("legacy")
                              or entry.get("level") not in DECIDES[which]):
            lines.append(f"{cid}: {verdict}, but its {which} entry is no kernel proof of it")
            return False
        if cert is None:
            continue
        counts[0] += 1
        prem = {}
        for p in (entry.get("premises") or {}):
            prem[p] = by_id.get(p, {}).get("verdict", "missing") if premise_ok(p) else "FAILED RECHECK"
        pre = done.get((cid, which))
        sj = _statement(entry, kern)
        level, detail = pre[1] if pre is not None and pre[0] == prem else \
            _judge((cid, which, sj, cert, prem))
        if level == "unreadable":
            lines.append(f"{cid}: {which}: unreadable statement: {detail}")
            return False
        if level != entry.get("level"):
            lines.append(f"{cid}: {which}: recorded {entry.get('level')}, the kernel now says {level}"
                         f" ({detail})")
            return False
    return True


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    jobs = os.cpu_count() or 1
    for k, a in enumerate(argv):
        if a == "--jobs" or a.startswith("--jobs="):
            value = a.split("=", 1)[1] if "=" in a else (argv[k + 1] if k + 1 < len(argv) else "")
            if not value.isdigit() or int(value) < 1:
                print(f"casteljau: error: recheck --jobs needs a positive integer, not {value!r}",
                      file=sys.stderr)
                return 2
            jobs = int(value)
            del argv[k:k + (1 if "=" in a else 2)]
            break
    if len(argv) != 1 or argv[0].startswith("-"):
        print("casteljau: error: usage: casteljau recheck RESULTS.json [--jobs N]", file=sys.stderr)
        return 2
    try:
        with open(argv[0], encoding="utf-8") as fh:
            data = json.load(fh)
        records = data["claims"] if isinstance(data, dict) else data
        if not isinstance(records, list):
            raise ValueError("no list of claims")
    except (OSError, ValueError, KeyError, TypeError) as exc:
        print(f"casteljau: error: cannot read {argv[0]}: {exc}", file=sys.stderr)
        return 2
    lines, n = recheck(records, jobs)
    for line in lines:
        print(line)
    print(f"recheck: {len(records)} records, {n} kernel certificate(s) re-checked, {len(lines)} "
          f"failed")
    return 1 if lines else 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
