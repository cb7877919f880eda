"""What each method of the engine reports: a general proof, an exact check, a numeric check."""

from __future__ import annotations

import enum
from dataclasses import dataclass, field
from typing import Any


class Status(enum.StrEnum):
    """The status of one method's outcome (its JSON value is the string)."""

    PROVED = "proved"
    REFUTED = "refuted"
    FAILED = "failed"
    NA = "n/a"


PROVED, REFUTED, FAILED, NA = Status.PROVED, Status.REFUTED, Status.FAILED, Status.NA


@dataclass
class Outcome:
    """Result of one method: ``status`` is proved / refuted / failed / n/a."""

    status: Status
    method: str
    certificate: str = ""
    detail: str = ""
    counterexample: dict[str, Any] | None = None
    checked: list[Any] = field(default_factory=list)
    #: an exact check at sampled points (not every value of the claim): it can refute, but a pass
    #: is evidence, not a proof for fixed values -- such a claim is at most NUMERIC_ONLY
    sampled: bool = False
    #: for a refutation: does the numeric encoding, evaluated at the counterexample's point,
    #: agree (True: the two methods disagree), disagree (False), or could it not be evaluated
    numeric_at: bool | None = None

    def to_json(self) -> dict[str, Any]:
        return {"status": self.status, "method": self.method, "certificate": self.certificate,
                "detail": self.detail, "counterexample": self.counterexample,
                "checked": [str(c) for c in self.checked], "sampled": self.sampled}


@dataclass
class NumericOutcome:
    ok: bool
    digits: int
    max_error: Any
    points: int
    tolerance: Any
    method: str = "mpmath"
    hausdorff: Any = None
    worst: dict[str, Any] | None = None
    #: why the check is not an agreement although no difference was seen (no point evaluated)
    reason: str = ""

    def to_json(self) -> dict[str, Any]:
        out = {"ok": self.ok, "digits": self.digits, "max_error": _num(self.max_error),
               "points": self.points, "tolerance": _num(self.tolerance), "method": self.method,
               "hausdorff": None if self.hausdorff is None else _num(self.hausdorff),
               "worst": self.worst}
        if self.reason:
            out["reason"] = self.reason
        return out


def _num(x: Any) -> str:
    try:
        import mpmath

        return mpmath.nstr(x, 6) if not isinstance(x, str) else x
    except Exception:  # noqa: BLE001
        return str(x)
