"""Benchmark: the kms2007 run, and the exact fixed-n check of Propositions 1-3.

Prints a table; nothing here is asserted (these machines are shared and noisy).

    python benchmarks/bench_kms2007.py [--n 10 20 30 40] [--sympy-limit 120]

For each n, the exact check G(m(a)) = F(a) on every piece of both inclusions of
Propositions 1-3 is timed with the python-flint backend (the engine's) and with plain SymPy
expressions (``expand`` of the unrolled sums) each capped at ``--sympy-limit`` seconds.
"""

from __future__ import annotations

import argparse
import random
import subprocess
import sys
import time

import sympy as sp

from casteljau.proofs.kms2007.sec2 import PROP1
from casteljau.proofs.kms2007.sec3 import PROP2
from casteljau.proofs.kms2007.sec4 import PROP3
from casteljau.symbolic.exact import evaluate_sympy


def flint_seconds(prop, n: int) -> float:
    t0 = time.perf_counter()
    for inc in (prop.forward, prop.backward):
        for piece in inc.pieces:
            ok, _ = inc.identity_on(piece)._exact_at(n, random.Random(0))
            assert ok
    return time.perf_counter() - t0


class _Late(Exception):
    pass


def sympy_seconds(prop, n: int, limit: float) -> str:
    """Plain SymPy: unroll, ``expand`` (polynomial pieces) or ``cancel`` (rational pieces)."""
    import signal

    def alarm(*_):
        raise _Late

    old = signal.signal(signal.SIGALRM, alarm)
    signal.setitimer(signal.ITIMER_REAL, limit)
    t0 = time.perf_counter()
    try:
        for inc in (prop.forward, prop.backward):
            for piece in inc.pieces:
                ident = inc.identity_on(piece)
                lhs = ident.lhs.subs(ident.subs, simultaneous=True) if ident.subs else ident.lhs
                nn = sp.Symbol("n", integer=True)
                diff = evaluate_sympy(lhs, {nn: n}) - evaluate_sympy(ident.rhs, {nn: n})
                ok = (sp.expand(diff) if ident.den is None else sp.cancel(diff)) == 0
                assert ok
        return f"{time.perf_counter() - t0:10.2f}"
    except _Late:
        return f"{f'> {limit:g}':>10}"
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, nargs="*", default=[10, 20, 30, 40])
    ap.add_argument("--sympy-limit", type=float, default=120.0,
                    help="seconds allowed to each plain-SymPy measurement")
    ap.add_argument("--skip-run", action="store_true")
    args = ap.parse_args()
    if not args.skip_run:
        for extra in ([], ["--jobs", "2"], ["--max-n", "20"]):
            t0 = time.perf_counter()
            subprocess.run([sys.executable, "-m", "casteljau.runner.cli", "run", "--doc",
                            "kms2007", "--quiet", "--no-cache", *extra], check=True,
                           capture_output=True)
            print(f"casteljau run --doc kms2007 {' '.join(extra):<12} "
                  f"{time.perf_counter() - t0:8.1f} s wall")
    print()
    print(f"{'proposition':<12} {'n':>4} {'flint s':>10} {'sympy s':>10}")
    for name, prop in (("Prop. 1", PROP1), ("Prop. 2", PROP2), ("Prop. 3", PROP3)):
        for n in args.n:
            f = flint_seconds(prop, n)
            s = sympy_seconds(prop, n, args.sympy_limit)
            print(f"{name:<12} {n:>4} {f:10.3f} {s}")


if __name__ == "__main__":
    main()
