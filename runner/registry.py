"""The documents and their claims, in the source's order."""

from __future__ import annotations

import fnmatch
import importlib
from functools import cache

from casteljau.model.claim import Claim


def _discover() -> dict[str, tuple[str, tuple[str, ...]]]:
    """Every package under :mod:`casteljau.proofs` is a document: its ``TITLE`` and ``PARTS``
    (the modules holding ``CLAIMS``, in the order of the text).  A new document is one folder."""
    import pkgutil

    import casteljau.proofs as root

    out = {}
    for info in sorted(pkgutil.iter_modules(root.__path__), key=lambda m: m.name):
        if not info.ispkg:
            continue
        pkg = importlib.import_module(f"casteljau.proofs.{info.name}")
        title, parts = getattr(pkg, "TITLE", None), getattr(pkg, "PARTS", None)
        if not isinstance(title, str) or not parts:
            raise ValueError(f"document package casteljau.proofs.{info.name} lacks TITLE or PARTS")
        out[info.name] = (title, tuple(parts))
    return out


#: citation key -> (title, modules holding ``CLAIMS`` in the order of the text), discovered
DOCUMENTS: dict[str, tuple[str, tuple[str, ...]]] = _discover()


class UnknownClaim(LookupError):
    pass


@cache
def document_claims(key: str) -> tuple[Claim, ...]:
    if key not in DOCUMENTS:
        raise UnknownClaim(f"unknown document {key!r} (known: {', '.join(DOCUMENTS)})")
    out: list[Claim] = []
    for mod in DOCUMENTS[key][1]:
        out += importlib.import_module(f"casteljau.proofs.{key}.{mod}").CLAIMS
    ids = [c.id for c in out]
    dup = {x for x in ids if ids.count(x) > 1}
    if dup:
        raise ValueError(f"duplicate claim ids in {key}: {sorted(dup)}")
    return tuple(out)


def all_claims() -> list[Claim]:
    return [c for key in DOCUMENTS for c in document_claims(key)]


def select(docs: list[str] | None = None, patterns: list[str] | None = None) -> list[Claim]:
    """Claims of the given documents whose id matches one of the patterns (exact id or glob)."""
    keys = list(dict.fromkeys(docs or list(DOCUMENTS)))  # a repeated --doc counts once
    pool = [c for key in keys for c in document_claims(key)]
    if not patterns:
        return pool
    chosen: list[Claim] = []
    for pat in patterns:
        hits = [c for c in pool if c.id == pat or fnmatch.fnmatchcase(c.id, pat)]
        if not hits:
            raise UnknownClaim(f"no claim matches {pat!r}")
        chosen += [c for c in hits if c not in chosen]
    return [c for c in pool if c in chosen]


def by_id(claim_id: str) -> Claim:
    for c in all_claims():
        if c.id == claim_id:
            return c
    raise UnknownClaim(f"unknown claim id {claim_id!r}")
