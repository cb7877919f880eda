"""The ``casteljau`` command: ``run``, ``list``, ``show``, ``report`` and ``check``.

Bad input (an unknown document or claim id, a bad option value) gets one error line
``casteljau: error: ...`` and exit status 2, and nothing is written.  ``check FILE...`` runs a
user's claim files (:mod:`casteljau.runner.lang.userclaims`); a file that cannot be read is one line
``FILE:LINE:COLUMN: what is wrong`` per file, exit status 2, and nothing is checked or written.
"""

from __future__ import annotations

import argparse
import datetime as _dt
import json
import os
import platform
import sys
import tempfile
from collections import Counter
from typing import Any

from casteljau.model.claim import Verdict
from casteljau.runner.engine import Config, run_claims
from casteljau.runner.registry import DOCUMENTS, UnknownClaim, by_id, select
from casteljau.runner.regression import SCHEMA_VERSION, BaselineError

from . import ENGINE_VERSION, __version__

SHOWN = (Verdict.REFUTED, Verdict.CONFLICT, Verdict.TIMEOUT, Verdict.ERROR)


class UsageError(Exception):
    pass


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # one line, exit 2
        raise UsageError(message)


def _positive_int(lo: int, hi: int):
    def conv(text: str) -> int:
        try:
            val = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected an integer, got {text!r}") from None
        if not lo <= val <= hi:
            raise argparse.ArgumentTypeError(f"expected {lo}..{hi}, got {val}")
        return val

    return conv


def _positive_float(text: str) -> float:
    try:
        val = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number of seconds, got {text!r}") from None
    if not val > 0:
        raise argparse.ArgumentTypeError(f"expected a positive number of seconds, got {text}")
    return val


def build_parser() -> argparse.ArgumentParser:
    p = _Parser(prog="casteljau", description="Verify every claim of the source documents.")
    p.add_argument("--version", action="version", version=f"casteljau {__version__}")
    sub = p.add_subparsers(dest="command", parser_class=_Parser)
    sub.required = True

    def filters(q: argparse.ArgumentParser) -> None:
        q.add_argument("--doc", action="append", metavar="KEY",
                       help=f"document key ({', '.join(DOCUMENTS)}); repeatable")
        q.add_argument("--claim", action="append", metavar="ID",
                       help="claim id or glob, e.g. 'kms2007:prop2*'; repeatable")

    def knobs(q: argparse.ArgumentParser) -> None:
        q.add_argument("--digits", type=_positive_int(15, 2000), default=50,
                       help="digits of the numeric cross-check (default 50)")
        q.add_argument("--max-n", type=_positive_int(0, 200), default=12, dest="max_n",
                       help="exact fixed-degree checks for n = 0..N (default 12)")
        q.add_argument("--seed", type=_positive_int(0, 2**63), default=20070310)
        q.add_argument("--timeout", type=_positive_float, default=600.0,
                       help="seconds per claim (default 600)")
        q.add_argument("--jobs", type=_positive_int(1, 256), default=min(os.cpu_count() or 1, 256),
                       help="worker processes (default: the number of CPUs)")
        q.add_argument("--cache", metavar="DIR", default=None,
                       help="proof cache directory (default $CASTELJAU_CACHE or "
                            "~/.cache/casteljau); reused records are marked cached")
        q.add_argument("--no-cache", action="store_true", dest="no_cache",
                       help="prove everything afresh and store nothing")
        q.add_argument("--certify", action="store_true",
                       help="also enclose lhs - rhs in arb balls (python-flint): a ball without "
                            "0 is a certified refutation")

    run = sub.add_parser("run", help="run the claims and print a summary")
    filters(run)
    knobs(run)
    run.add_argument("--json", metavar="PATH", help="write the results as JSON")
    run.add_argument("--baseline", metavar="FILE",
                     help="compare with a saved run; a weakened, flipped or missing verdict, or a "
                          "changed statement, is a regression (exit 1)")
    run.add_argument("--update-baseline", metavar="FILE", dest="update_baseline",
                     help="write this run as the new baseline (atomically)")
    run.add_argument("--quiet", action="store_true", help="no progress bar")

    rep = sub.add_parser("report", help="write the LaTeX report (and the PDF where latexmk exists)")
    filters(rep)
    knobs(rep)
    rep.add_argument("--out", metavar="DIR", default="build/report", help="default build/report")
    rep.add_argument("--no-pdf", action="store_true", dest="no_pdf", help="write the .tex only")
    rep.add_argument("--from-json", metavar="RESULTS", dest="from_json",
                     help="render a saved run (from run --json) without re-proving")
    rep.add_argument("--quiet", action="store_true", help="no progress bar")
    rep.add_argument("--claims", action="append", metavar="FILE",
                     help="report a claim file (*.claims.toml) instead of the project's claims; "
                          "repeatable")

    chk = sub.add_parser("check", help="check your own claim files (*.claims.toml)")
    chk.add_argument("files", nargs="+", metavar="FILE", help="TOML claim files")
    knobs(chk)
    chk.add_argument("--json", metavar="PATH", help="write the results as JSON")
    chk.add_argument("--quiet", action="store_true",
                     help="no progress bar; print only the claims that missed their expectation")

    lst = sub.add_parser("list", help="list claim ids, kinds and locations")
    filters(lst)

    st = sub.add_parser("selftest", add_help=False,
                        help="mutation self-test: mutants of every proved claim must be refuted "
                             "(casteljau selftest --help)")
    st.add_argument("rest", nargs=argparse.REMAINDER)

    sub.add_parser("recheck", add_help=False,
                   help="re-check every certificate of a results file with the kernel alone "
                        "(RESULTS.json [--jobs N], default: the number of CPUs)")
    show = sub.add_parser("show", help="run one claim and print its statement and evidence")
    show.add_argument("id", help="claim id")
    knobs(show)
    return p


def _versions() -> dict[str, str]:
    import flint
    import mpmath
    import numpy
    import sympy

    return {"casteljau": __version__, "engine": ENGINE_VERSION, "python": platform.python_version(),
            "sympy": sympy.__version__, "mpmath": mpmath.__version__,
            "python-flint": flint.__version__, "numpy": numpy.__version__}


def header(cfg: Config, argv: list[str]) -> dict[str, Any]:
    return {"schema_version": SCHEMA_VERSION, "versions": _versions(), "seed": cfg.seed,
            "digits": cfg.digits, "max_n": cfg.max_n, "certify": cfg.certify,
            "date": _dt.datetime.now(_dt.UTC).replace(microsecond=0).isoformat(),
            "command": ["casteljau", *argv]}


def check_output_path(path: str, option: str) -> None:
    """Reject an output path before any work is done (nothing is written on bad input)."""
    if not path.strip():
        raise UsageError(f"{option}: empty path")
    if os.path.isdir(path):
        raise UsageError(f"{option}: {path} is a folder, not a file")
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise UsageError(f"{option}: folder {folder} does not exist")
    if not os.access(folder, os.W_OK):
        raise UsageError(f"{option}: folder {folder} is not writable")


def dumps_results(data: Any) -> str:
    """The results as JSON, one claim record per line (certificates are deep trees: indenting
    them would multiply the file's size), everything else indented."""
    if not (isinstance(data, dict) and isinstance(data.get("claims"), list)):
        return json.dumps(data, indent=1, ensure_ascii=False) + "\n"
    head = {k: v for k, v in data.items() if k != "claims"}
    lines = [json.dumps(r, ensure_ascii=False, separators=(",", ":")) for r in data["claims"]]
    body = json.dumps(head, indent=1, ensure_ascii=False)[:-1].rstrip()
    return body + (',' if head else '') + '\n "claims": [\n' + ",\n".join(lines) + "\n ]\n}\n"


def write_json_atomic(path: str, data: Any) -> None:
    """Write to a temporary file in the target folder, then rename: never half a file."""
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise UsageError(f"--json: folder {folder} does not exist")
    fd, tmp = tempfile.mkstemp(prefix=".casteljau-", suffix=".json", dir=folder)
    umask = os.umask(0)
    os.umask(umask)
    os.fchmod(fd, 0o666 & ~umask)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(dumps_results(data))
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def summarize(records: list[dict[str, Any]]) -> dict[str, Any]:
    per_doc: dict[str, Counter] = {}
    seconds: Counter = Counter()
    for r in records:
        per_doc.setdefault(r["doc"], Counter())[r["verdict"]] += 1
        seconds[r["doc"]] += r["seconds"]
    return {"documents": {d: dict(c) for d, c in per_doc.items()},
            "seconds": {d: round(s, 3) for d, s in seconds.items()},
            "unexpected": [r["id"] for r in records if not r["ok"]],
            "total": len(records)}


def _print_summary(records: list[dict[str, Any]], lines: bool = True) -> None:
    from rich.console import Console
    from rich.table import Table

    console = Console(width=None if sys.stdout.isatty() else 120)
    table = Table(title="casteljau: verdicts per document (proved: general, fixed)")
    table.add_column("document")
    short = {"PROVED_GENERAL": "general", "PROVED_FIXED": "fixed", "NUMERIC_ONLY": "numeric"}
    for v in Verdict:
        table.add_column(short.get(v.value, v.value.lower()), justify="right")
    table.add_column("assumed", justify="right")
    table.add_column("untrusted", justify="right")
    table.add_column("s", justify="right")
    summ = summarize(records)
    for doc, counts in summ["documents"].items():
        mine = [r for r in records if r["doc"] == doc]
        assumed = sum(1 for r in mine if r.get("assumed"))
        legacy = sum(1 for r in mine if r.get("untrusted_verdict"))
        table.add_row(doc, *[str(counts.get(v.value, 0) or "") for v in Verdict],
                      str(assumed or ""), str(legacy or ""), f"{summ['seconds'][doc]:.1f}")
    console.print(table)
    console.print("assumed: PROVED claims resting on a step argued in words; untrusted: claims an "
                  "earlier prover proves and the kernel cannot check yet (evidence only: their "
                  "verdict is the kernel's)",
                  markup=False, highlight=False)
    if not lines:
        return
    for r in records:
        if r["verdict"] in {v.value for v in SHOWN} or not r["ok"]:
            mark = "" if r["ok"] else f"  (expected {r['expected_verdict']})"
            if r.get("assumed"):
                n_a = len(r["assumed"])
                mark += f"  [{n_a} assumed step{'s' if n_a > 1 else ''}]"
            why = r.get("reason") or ""
            if r["counterexample"]:
                why = "counterexample " + json.dumps(r["counterexample"], ensure_ascii=False)
            console.print(f"{r['verdict']:<14} {r['id']}: {why[:160]}{mark}", markup=False,
                          highlight=False)
    bad = summ["unexpected"]
    console.print(f"{len(records) - len(bad)} of {len(records)} claims got their expected "
                  f"verdict" + (f"; unexpected: {', '.join(bad)}" if bad else ""),
                  markup=False, highlight=False)


def _scope(args: argparse.Namespace, baseline: dict[str, Any], claims: list) -> set[str]:
    """Baseline ids this run covers: the selected claims and vanished ids of the same filter."""
    import fnmatch

    ids = {c.id for c in claims}
    docs = set(args.doc or DOCUMENTS)
    for old in baseline["claims"]:
        cid = old["id"]
        if cid.split(":", 1)[0] in docs and (not args.claim or any(
                cid == p or fnmatch.fnmatchcase(cid, p) for p in args.claim)):
            ids.add(cid)
    return ids


def _execute(args: argparse.Namespace, claims: list) -> list[dict[str, Any]]:
    cfg = _config(args)
    progress = None
    show_bar = not args.quiet and sys.stderr.isatty()
    if show_bar:
        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn

        bar = Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(),
                       transient=True)
        task = bar.add_task("proving", total=len(claims))
        bar.start()

        def progress(rec: dict[str, Any]) -> None:
            bar.update(task, advance=1, description=rec["id"][:40])
    try:
        return run_claims(claims, cfg, progress)
    finally:
        if show_bar:
            bar.stop()


def _config(args: argparse.Namespace) -> Config:
    from casteljau.runner.cache import default_dir

    cache = None
    if not getattr(args, "no_cache", True):
        cache = str(args.cache) if args.cache else str(default_dir())
    return Config(digits=args.digits, max_n=args.max_n, seed=args.seed, timeout=args.timeout,
                  jobs=args.jobs, cache=cache, certify=getattr(args, "certify", False))


def cmd_run(args: argparse.Namespace, argv: list[str]) -> int:
    from casteljau.runner.regression import baseline_of, compare, improvements, load_baseline

    claims = select(args.doc, args.claim)
    for path, opt in ((args.json, "--json"), (args.update_baseline, "--update-baseline")):
        if path is not None:
            check_output_path(path, opt)
    baseline = load_baseline(args.baseline) if args.baseline is not None else None
    records = _execute(args, claims)
    results = {"header": header(_config(args), argv), "summary": summarize(records),
               "claims": records}
    if args.json is not None:
        write_json_atomic(args.json, results)
    _print_summary(records)
    reused = sum(1 for r in records if r.get("cached"))
    if _config(args).cache is not None:
        print(f"proof cache {_config(args).cache}: {reused} of {len(records)} records reused")
    status = 0 if all(r["ok"] for r in records) else 1
    if baseline is not None:
        regs = compare(baseline, records, _scope(args, baseline, claims))
        for note in improvements(baseline, records):
            print(f"baseline: {note}")
        for reg in regs:
            print(f"REGRESSION {reg}")
        print(f"baseline {args.baseline}: {len(regs)} regression(s)")
        if regs:
            status = 1
    if args.update_baseline is not None:
        write_json_atomic(args.update_baseline, baseline_of(results))
        print(f"baseline written: {args.update_baseline}")
    return status


class ClaimFilesError(Exception):
    """One or more claim files cannot be read: one ``FILE:LINE:COLUMN: ...`` line each."""

    def __init__(self, lines: list[str]) -> None:
        super().__init__("\n".join(lines))
        self.lines = lines


def load_claim_files(paths: list[str]) -> list[Any]:
    """Load every claim file; raise :class:`ClaimFilesError` listing each bad file's error."""
    from casteljau.runner.lang.userclaims import ClaimFileError, load

    docs, errors, seen = [], [], {}
    for path in paths:
        try:
            doc = load(path)
        except ClaimFileError as exc:
            errors.append(str(exc))
            continue
        clash = [cid for cid in doc.claim_ids() if cid in seen]
        if clash:
            errors.append(f"{path}:1:1: claim id '{clash[0]}' is also in {seen[clash[0]]} "
                          "(use another [document] key)")
            continue
        seen.update(dict.fromkeys(doc.claim_ids(), path))
        docs.append(doc)
    if errors:
        raise ClaimFilesError(errors)
    return docs


def run_claim_files(args: argparse.Namespace, docs: list[Any]) -> list[dict[str, Any]]:
    from casteljau.runner.lang.userclaims import finish_record

    claims = [c for d in docs for c in d.claims]
    records = _execute(args, claims)
    return [finish_record(c, r) for c, r in zip(claims, records, strict=True)]


def cmd_check(args: argparse.Namespace, argv: list[str]) -> int:
    if args.json is not None:
        check_output_path(args.json, "--json")
    docs = load_claim_files(args.files)
    records = run_claim_files(args, docs)
    results = {"header": header(_config(args), argv), "summary": summarize(records),
               "documents": [{"file": d.path, "key": d.key, "title": d.title,
                              "claims": d.claim_ids(), "derivations": d.derivations}
                             for d in docs],
               "claims": records}
    if args.json is not None:
        write_json_atomic(args.json, results)
    _print_summary(records, lines=False)
    by_id = {r["id"]: r for r in records}
    for d in docs:
        print(f"{d.path}  ({d.key}: {d.title})")
        for cid in d.claim_ids():
            rec = by_id[cid]
            if args.quiet and rec["ok"]:
                continue
            print(f"  {'ok  ' if rec['ok'] else 'FAIL'} {rec['localized']}")
    bad = [r["id"] for r in records if not r["ok"]]
    print(f"{len(records) - len(bad)} of {len(records)} claims got their expected verdict"
          + (f"; unexpected: {', '.join(bad)}" if bad else ""))
    return 1 if bad else 0


def cmd_report(args: argparse.Namespace, argv: list[str]) -> int:
    from pathlib import Path

    from casteljau.report.build import build, load_results

    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise UsageError(f"--out: {out} is not a folder")
    if args.claims:
        if args.from_json is not None or args.doc or args.claim:
            raise UsageError("--claims excludes --from-json, --doc and --claim")
        docs = load_claim_files(args.claims)
        records = run_claim_files(args, docs)
        results = {"header": header(_config(args), argv), "summary": summarize(records),
                   "claims": records}
        tex_path, msg = build(results, out, pdf=not args.no_pdf,
                              titles={d.key: d.title for d in docs})
        print(msg)
        return 1 if msg.startswith("latexmk failed") else 0
    if args.from_json is not None:
        results = load_results(args.from_json)
        if args.doc or args.claim:
            keep = {c.id for c in select(args.doc, args.claim)}
            results = {**results, "claims": [r for r in results["claims"] if r["id"] in keep]}
            results["summary"] = summarize(results["claims"])
    else:
        claims = select(args.doc, args.claim)
        records = _execute(args, claims)
        results = {"header": header(_config(args), argv), "summary": summarize(records),
                   "claims": records}
    titles = {k: v[0] for k, v in DOCUMENTS.items()}
    tex_path, msg = build(results, out, pdf=not args.no_pdf, titles=titles)
    print(msg)
    return 1 if msg.startswith("latexmk failed") else 0


def cmd_list(args: argparse.Namespace) -> int:
    import signal

    signal.signal(signal.SIGPIPE, signal.SIG_DFL)  # `casteljau list | head` is fine
    for c in select(args.doc, args.claim):
        print(f"{c.id:<28} {c.kind.value:<22} {c.source.section} {c.source.label}: "
              f"{c.source.where}  [{c.title}]")
    return 0


def cmd_show(args: argparse.Namespace) -> int:
    claim = by_id(args.id)
    cfg = Config(digits=args.digits, max_n=args.max_n, seed=args.seed, timeout=args.timeout,
                 certify=args.certify)
    rec = run_claims([claim], cfg)[0]
    print(f"{claim.id}  [{claim.kind.value}]  {claim.title}")
    print(f"source:     {claim.source}")
    print(f"statement:  {rec['statement_latex']}")
    print("symbols:    " + "; ".join(f"{k}: {d}" for k, d in claim.symbols.items()))
    if claim.uses:
        print(f"uses:       {', '.join(claim.uses)}")
    print(f"verdict:    {rec['verdict']} (expected {rec['expected_verdict']})"
          + (f" -- {rec['reason']}" if rec["reason"] else ""))
    print(f"method:     {rec['method']}")
    if rec["certificate"]:
        print("certificate:\n  " + rec["certificate"].replace("\n", "\n  "))
    ev = rec["evidence"]
    for name in ("general", "exact"):
        if name in ev and ev[name]:
            e = ev[name]
            print(f"{name}: {e['status']} -- {e['method']}; {e['certificate']}")
            if e.get("detail"):
                print("  " + e["detail"].replace("\n", "\n  "))
    if rec["numeric"]:
        nmr = rec["numeric"]
        print(f"numeric:    max error {nmr['max_error']} at {nmr['digits']} digits over "
              f"{nmr['points']} points (tolerance {nmr['tolerance']})"
              + (f"; sampled Hausdorff distance {nmr['hausdorff']}" if nmr["hausdorff"] else ""))
    if rec["counterexample"]:
        print(f"counterexample: {json.dumps(rec['counterexample'], ensure_ascii=False)}")
    for err in ev.get("errors", []):
        print("error: " + err)
    if claim.note:
        print(f"note:       {claim.note}")
    return 0 if rec["ok"] else 1


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv[:1] == ["recheck"]:  # the kernel alone, in a fresh process (no prover imported)
        import subprocess

        return subprocess.call([sys.executable, "-m", "casteljau.kernel.recheck", *argv[1:]])
    if argv[:1] == ["selftest"]:  # its own options (argparse cannot pass them through)
        from casteljau.runner.selftest import main as selftest_main

        return selftest_main(argv[1:])
    try:
        args = build_parser().parse_args(argv)
        if args.command == "run":
            return cmd_run(args, argv)
        if args.command == "list":
            return cmd_list(args)
        if args.command == "report":
            return cmd_report(args, argv)
        if args.command == "check":
            return cmd_check(args, argv)
        return cmd_show(args)
    except ClaimFilesError as exc:
        for line in exc.lines:
            print(line, file=sys.stderr)
        return 2
    except (UsageError, UnknownClaim, BaselineError) as exc:
        msg = str(exc).strip().splitlines()[0] if str(exc).strip() else "bad usage"
        print(f"casteljau: error: {msg}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
