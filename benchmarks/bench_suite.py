"""Benchmark 1 of issue 9: the whole suite cold, cached and with --jobs 2, and a naive baseline.

Prints tables; nothing is asserted (these machines are shared and noisy).

    python benchmarks/bench_suite.py [--doc KEY ...] [--naive-max-n 4] [--naive-limit 5]

* ``casteljau run`` wall seconds: cold (``--no-cache``, one process at a time), cold with
  ``--jobs 2`` (filling a fresh cache), and the same command again (every record cached);
* the naive baseline on the same claims at fixed n: for every claim stated as ``lhs == rhs``
  (sum, term and rational identities), the sides are unrolled at each n = 0..N (all parameters
  equal to n, as the engine's default exact check does) and ``sympy.simplify(lhs - rhs) == 0``
  is asked, each claim capped at ``--naive-limit`` seconds.  It counts the claims "proved" for
  every n <= N, next to the engine's PROVED verdicts (for all n, or n <= 12) on the same claims.
"""

from __future__ import annotations

import argparse
import json
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import sympy as sp

from casteljau.runner.certify import _sides
from casteljau.runner.registry import select
from casteljau.symbolic.exact import evaluate_sympy


class _Late(Exception):
    pass


def _run(args: list[str]) -> tuple[float, dict]:
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "r.json"
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-m", "casteljau.runner.cli", "run", "--quiet",
                        "--json", str(out), *args], check=False, capture_output=True)
        return time.perf_counter() - t0, json.loads(out.read_text(encoding="utf-8"))


def naive(claim, max_n: int, limit: float) -> str:
    """'proved' if simplify(lhs - rhs) == 0 at every n <= max_n, 'no' if not, 'timeout'."""
    sides = _sides(claim.strategy)
    if sides is None:
        return "n/a"
    lhs, rhs = sides
    params = tuple(getattr(claim.strategy, "params", ())) or (sp.Symbol("n", integer=True),)
    if getattr(claim.strategy, "domain", None) is not None:
        params = tuple(claim.strategy.domain.variables)

    def alarm(*_):
        raise _Late

    old = signal.signal(signal.SIGALRM, alarm)
    signal.setitimer(signal.ITIMER_REAL, limit)
    try:
        for n in range(max_n + 1):
            env = {p: n for p in params}
            try:
                diff = evaluate_sympy(lhs, env) - evaluate_sympy(rhs, env)
            except Exception:  # noqa: BLE001 - a shape the unroller does not take
                return "n/a"
            if sp.simplify(diff) != 0:
                return "no"
        return "proved"
    except _Late:
        return "timeout"
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--doc", action="append", default=None)
    ap.add_argument("--naive-max-n", type=int, default=4, dest="naive_max_n")
    ap.add_argument("--naive-limit", type=float, default=5.0, dest="naive_limit")
    ap.add_argument("--skip-run", action="store_true", dest="skip_run")
    args = ap.parse_args()
    docs = [a for d in (args.doc or []) for a in ("--doc", d)]
    if not args.skip_run:
        with tempfile.TemporaryDirectory() as cache:
            rows = [("cold, --jobs 1", [*docs, "--no-cache"]),
                    ("cold, --jobs 2", [*docs, "--jobs", "2", "--cache", cache]),
                    ("cached, --jobs 2", [*docs, "--jobs", "2", "--cache", cache])]
            print(f"{'casteljau run':<20} {'wall s':>8} {'claims':>7} {'cached':>7}")
            for name, extra in rows:
                secs, data = _run(extra)
                cached = sum(1 for c in data["claims"] if c.get("cached"))
                print(f"{name:<20} {secs:8.1f} {len(data['claims']):7d} {cached:7d}")
        print()
    claims = select(args.doc)
    _, data = _run([*docs, "--jobs", "2", "--no-cache", "--max-n", str(args.naive_max_n)])
    verdict = {c["id"]: c["verdict"] for c in data["claims"]}
    counts: dict[str, int] = {}
    engine_proved = naive_proved = both = stated = 0
    t0 = time.perf_counter()
    for c in claims:
        res = naive(c, args.naive_max_n, args.naive_limit)
        counts[res] = counts.get(res, 0) + 1
        if res == "n/a":
            continue
        stated += 1
        e = verdict.get(c.id, "").startswith("PROVED")
        engine_proved += e
        naive_proved += res == "proved"
        both += e and res == "proved"
    secs = time.perf_counter() - t0
    print(f"naive baseline, simplify(lhs - rhs) == 0 for n <= {args.naive_max_n} "
          f"({args.naive_limit:g} s cap per claim): {secs:.1f} s")
    print(f"{'claims stated lhs == rhs':<34} {stated:6d}")
    print(f"{'proved by the engine':<34} {engine_proved:6d}")
    print(f"{'proved by the naive baseline':<34} {naive_proved:6d}")
    print(f"{'  of which the engine also proves':<34} {both:6d}")
    print("naive outcomes: " + ", ".join(f"{k} {v}" for k, v in sorted(counts.items())))


if __name__ == "__main__":
    main()
