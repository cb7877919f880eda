"""Where the time of a run goes: a table from a results file (``casteljau run --json``).

    python benchmarks/profile_run.py RESULTS.json [--top 20]

Prints the claim seconds per phase (the records' ``timing``: reading the statement for the
kernel, the kernel's certificate search and checks, the earlier provers' search, the untrusted
evidence, the numeric cross-check, arb certification), per document, the claims over 5 s and the
slowest claims with their phases.  Nothing is asserted (these machines are shared and noisy).
"""

from __future__ import annotations

import argparse
import json
from collections import defaultdict


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results")
    ap.add_argument("--top", type=int, default=20)
    args = ap.parse_args(argv)
    with open(args.results, encoding="utf-8") as fh:
        recs = json.load(fh)["claims"]
    total = sum(r.get("seconds", 0) for r in recs)
    phases: dict[str, float] = defaultdict(float)
    docs: dict[str, float] = defaultdict(float)
    kparts: dict[str, float] = defaultdict(float)
    for r in recs:
        docs[r["doc"]] += r.get("seconds", 0)
        for k, v in (r.get("timing") or {}).items():
            phases[k] += v
        for part in ("general", "exact"):  # the kernel's time on a statement it reads
            kparts[part] += float(((r.get("kernel") or {}).get(part) or {}).get("seconds") or 0)
    print(f"{len(recs)} claims, {total:.1f} s of claim time")
    print("\nphase          seconds   share")
    for k, v in sorted(phases.items(), key=lambda kv: -kv[1]):
        print(f"{k:<12} {v:9.1f}  {100 * v / max(total, 1e-9):5.1f} %")
    rest = total - sum(phases.values())
    print(f"{'(other)':<12} {rest:9.1f}  {100 * rest / max(total, 1e-9):5.1f} %")
    if any(kparts.values()):
        print(f"  of kernel: general proofs (certificate search and check) {kparts['general']:.1f} s, "
              f"fixed checks {kparts['exact']:.1f} s (statements the kernel reads)")
    print("\ndocument       seconds")
    for k, v in sorted(docs.items(), key=lambda kv: -kv[1]):
        print(f"{k:<12} {v:9.1f}")
    slow = sorted(recs, key=lambda r: -r.get("seconds", 0))
    print(f"\n{sum(1 for r in recs if r.get('seconds', 0) > 5)} claims over 5 s; "
          f"the {min(args.top, len(recs))} slowest:")
    for r in slow[:args.top]:
        t = r.get("timing") or {}
        parts = ", ".join(f"{k} {v:.1f}" for k, v in sorted(t.items(), key=lambda kv: -kv[1]) if v >= 0.05)
        print(f"{r.get('seconds', 0):8.1f} s  {r['id']:<44} {r['verdict']:<15} {parts}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
