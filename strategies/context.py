"""What a strategy may read of the run it is part of.  The runner sets it (strategies never
import the runner): the run's ``max_n`` and how a premise's verdict is found (that claim's
verdict under the same settings, see :func:`casteljau.runner.engine.premise_verdict`)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass


def _no_run(claim_id: str) -> str:
    return "UNKNOWN"  # outside a run no premise is proved


@dataclass
class RunContext:
    max_n: int = 12
    premise_verdict: Callable[[str], str] = _no_run


#: the run in progress (set by :func:`casteljau.runner.engine.run_claim`)
RUN = RunContext()
