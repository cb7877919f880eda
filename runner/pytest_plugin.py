"""pytest plugin (entry point ``pytest11``: ``casteljau``): formula regression from plain ``pytest``.

Every ``*.claims.toml`` file pytest meets (under its ``testpaths`` or the paths given) is
collected: one test item per ``[[claim]]`` and one per ``[[derivation]]`` (all its steps).  An
item passes iff every claim in it gets its expected verdict; a failing item's report is the
localized message of ``casteljau check`` (``unity: step 2 -> 3: REFUTED ...; counterexample ...;
left - right = ...``).  A file that cannot be read is one failing item with the one-line
``FILE:LINE:COLUMN: ...`` message.

Options: ``--claims-max-n N`` (exact checks for n = 0..N, default 12), ``--claims-digits D``
(numeric cross-check digits, default 50), ``--claims-timeout S`` (seconds per claim).
"""

from __future__ import annotations

from typing import Any

import pytest

SUFFIX = ".claims.toml"


def pytest_addoption(parser: pytest.Parser) -> None:
    group = parser.getgroup("casteljau", "casteljau claim files (*.claims.toml)")
    group.addoption("--claims-max-n", type=int, default=12, dest="claims_max_n",
                    help="exact fixed-degree checks for n = 0..N (default 12)")
    group.addoption("--claims-digits", type=int, default=50, dest="claims_digits",
                    help="digits of the numeric cross-check (default 50)")
    group.addoption("--claims-timeout", type=float, default=600.0, dest="claims_timeout",
                    help="seconds per claim (default 600)")


def pytest_collect_file(file_path: Any, parent: pytest.Collector) -> pytest.Collector | None:
    if file_path.name.endswith(SUFFIX):
        return ClaimsFile.from_parent(parent, path=file_path)
    return None


class ClaimFailure(Exception):
    """A claim or a derivation step did not get its expected verdict."""


class ClaimsFile(pytest.File):
    def collect(self):
        from casteljau.runner.lang.userclaims import ClaimFileError, load

        try:
            doc = load(self.path)
        except ClaimFileError as exc:
            yield FileErrorItem.from_parent(self, name="<file>", message=str(exc))
            return
        groups: dict[str, list[Any]] = {}
        for claim in doc.claims:
            name = claim.extra.get("derivation") or claim.label
            groups.setdefault(name, []).append(claim)
        for name, claims in groups.items():
            yield ClaimItem.from_parent(self, name=name, claims=claims)


class FileErrorItem(pytest.Item):
    def __init__(self, *, message: str, **kwargs: Any) -> None:
        super().__init__(**kwargs)
        self.message = message

    def runtest(self) -> None:
        raise ClaimFailure(self.message)

    def repr_failure(self, excinfo: Any, style: Any = None) -> str:
        return str(excinfo.value)

    def reportinfo(self) -> tuple[Any, int, str]:
        return self.path, 0, "claim file"


class ClaimItem(pytest.Item):
    def __init__(self, *, claims: list[Any], **kwargs: Any) -> None:
        super().__init__(**kwargs)
        self.claims = claims

    def runtest(self) -> None:
        from casteljau.runner.engine import Config, run_claims
        from casteljau.runner.lang.userclaims import finish_record

        opt = self.config.option
        cfg = Config(digits=getattr(opt, "claims_digits", 50), max_n=getattr(opt, "claims_max_n", 12),
                     timeout=getattr(opt, "claims_timeout", 600.0))
        records = [finish_record(c, r) for c, r in zip(self.claims, run_claims(self.claims, cfg),
                                                         strict=True)]
        self.user_properties += [(r["id"], r["verdict"]) for r in records]
        if not all(r["ok"] for r in records):
            failed = [r["localized"] for r in records if not r["ok"]]
            steps = [("ok    " if r["ok"] else "FAIL  ") + r["localized"] for r in records]
            raise ClaimFailure("\n".join(failed + (["every step:", *steps] if len(records) > 1
                                                   else [])))

    def repr_failure(self, excinfo: Any, style: Any = None) -> Any:
        if isinstance(excinfo.value, ClaimFailure):
            return str(excinfo.value)
        return super().repr_failure(excinfo)

    def reportinfo(self) -> tuple[Any, int, str]:
        return self.path, 0, f"claims {', '.join(c.id for c in self.claims)}"
