"""The proof cache: a finished claim record is reused when nothing it depends on has changed.

The key of a record is the SHA-256 of

* the claim id and its canonical form (statement, strategy data, domains: :meth:`Claim.canonical`);
* the run settings that shape the evidence (``digits``, ``max_n``, ``seed``, ``certify``);
* the **engine fingerprint**: the source of every module of ``casteljau.kernel``,
  ``casteljau.symbolic``, ``casteljau.numeric``, ``casteljau.model``, ``casteljau.strategies``
  and ``casteljau.runner`` (any change to the kernel, a prover, the evaluator or the engine
  invalidates every record);
* the **document fingerprint**: the source of the claim's document package
  (``casteljau.proofs.<key>``), which holds the claim's numeric encoding and its support
  strategies (a change there invalidates that document's records, and only those); for a claim
  of a user's claim file, the claim's own definition instead (its formula texts, declared
  symbols and domains, expectation, derivation step, point dimension): editing one claim of a
  file re-proves that claim only, and moving it to another line re-proves nothing.

Only definite verdicts are stored (not ``TIMEOUT`` or ``ERROR``, which depend on the machine).
Records are JSON files ``<dir>/<k[:2]>/<k>.json``, written atomically; an unreadable or
foreign file is ignored (a miss), never trusted.
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
from functools import cache
from pathlib import Path
from typing import Any

CACHE_VERSION = 2
_ROOT = Path(__file__).resolve().parent.parent  # the folder holding runner/, proofs/, symbolic/, ...
_UNCACHED = {"TIMEOUT", "ERROR"}


def default_dir() -> Path:
    """``$CASTELJAU_CACHE``, else ``$XDG_CACHE_HOME/casteljau``, else ``~/.cache/casteljau``."""
    if os.environ.get("CASTELJAU_CACHE"):
        return Path(os.environ["CASTELJAU_CACHE"])
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "casteljau"


def _hash_files(files: list[Path]) -> str:
    h = hashlib.sha256()
    for f in sorted(files):
        h.update(str(f.relative_to(_ROOT)).encode())
        h.update(f.read_bytes())
    return h.hexdigest()


def _package_dir(name: str) -> Path:
    import importlib

    mod = importlib.import_module(f"casteljau.{name}")
    return Path(next(iter(mod.__path__))).resolve()


@cache
def engine_fingerprint() -> str:
    files: list[Path] = []
    for pkg in ("symbolic", "numeric", "kernel", "model", "strategies", "runner"):
        files += _package_dir(pkg).rglob("*.py")
    return _hash_files(files)


@cache
def document_fingerprint(doc: str) -> str | None:
    folder = _package_dir("proofs") / doc
    if not folder.is_dir():
        return None  # not a project document (a user's claim file): not cached
    return _hash_files(list(folder.glob("*.py")))


def claim_fingerprint(claim: Any) -> str | None:
    """The document fingerprint of a project claim, or the definition of a claim-file claim
    (``None``: neither, never cached)."""
    doc_fp = document_fingerprint(claim.doc)
    if doc_fp is not None:
        return doc_fp
    extra = getattr(claim, "extra", None) or {}
    if "lhs_text" not in extra:
        return None
    from casteljau.model.claim import canonical_text

    own = canonical_text([claim.symbols, {k: v for k, v in extra.items() if k != "file"},
                          getattr(claim.numeric, "dim", None)])
    return hashlib.sha256(own.encode()).hexdigest()


def key(claim: Any, cfg: Any) -> str | None:
    doc_fp = claim_fingerprint(claim)
    if doc_fp is None:
        return None
    from casteljau.runner.engine import KNOWN, premises_of

    # a deduction's record depends on its premises' verdicts (decided earlier in the run)
    premises = [[p, KNOWN.get(p)] for p in premises_of(claim.strategy)]
    payload = json.dumps([CACHE_VERSION, claim.id, claim.canonical(), cfg.digits, cfg.max_n,
                          cfg.seed, bool(getattr(cfg, "certify", False)), engine_fingerprint(),
                          doc_fp, premises])
    return hashlib.sha256(payload.encode()).hexdigest()


class ProofCache:
    def __init__(self, directory: str | Path) -> None:
        self.dir = Path(directory)
        self.hits = 0
        self.misses = 0

    def _path(self, k: str) -> Path:
        return self.dir / k[:2] / f"{k}.json"

    def get(self, claim: Any, cfg: Any) -> dict[str, Any] | None:
        k = key(claim, cfg)
        if k is None:
            return None
        try:
            data = json.loads(self._path(k).read_text(encoding="utf-8"))
        except (OSError, ValueError):
            self.misses += 1
            return None
        if not isinstance(data, dict) or data.get("key") != k or data.get("id") != claim.id:
            self.misses += 1
            return None
        self.hits += 1
        rec = dict(data["record"])
        rec["cached"] = True
        return rec

    def put(self, claim: Any, cfg: Any, rec: dict[str, Any]) -> None:
        k = key(claim, cfg)
        if k is None or rec.get("verdict") in _UNCACHED:
            return
        path = self._path(k)
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(dir=path.parent, suffix=".tmp")
            with os.fdopen(fd, "w", encoding="utf-8") as fh:
                json.dump({"key": k, "id": claim.id, "record": rec}, fh)
            os.replace(tmp, path)
        except OSError:  # a read-only or full disk only costs speed
            return

    # -- how long each claim took (the runner starts the longest first) --------------------------
    def timings(self) -> dict[str, float]:
        """Seconds per claim id of the runs that used this cache (a damaged file is empty)."""
        try:
            data = json.loads((self.dir / "timings.json").read_text(encoding="utf-8"))
        except (OSError, ValueError):
            return {}
        return {str(k): float(v) for k, v in data.items()
                if isinstance(v, (int, float))} if isinstance(data, dict) else {}

    def record_timings(self, seconds: dict[str, float]) -> None:
        """Merge ``seconds`` into the timings, written atomically."""
        merged = {**self.timings(), **{k: round(float(v), 3) for k, v in seconds.items()}}
        try:
            self.dir.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(dir=self.dir, suffix=".tmp")
            with os.fdopen(fd, "w", encoding="utf-8") as fh:
                json.dump(merged, fh, sort_keys=True)
            os.replace(tmp, self.dir / "timings.json")
        except OSError:
            return

