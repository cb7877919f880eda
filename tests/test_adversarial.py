"""The adversarial corpus (``tests/adversarial/*.claims.toml``): claims written to break provers.

Every claim carries its truth in ``expect``: ``"refuted"`` for a FALSE statement (or one that
is undefined somewhere on its declared domain), ``"proved"`` for a TRUE one.  The corpus is run
once per session through the project's own API (``userclaims.load`` and ``engine.run_claims``
with the default ``max_n`` and ``digits``, as ``casteljau check`` does), and a sound engine must
never

(a) give a FALSE claim PROVED_GENERAL or PROVED_FIXED,
(b) give a TRUE claim REFUTED,
(c) give any claim ERROR or CONFLICT (all of it is valid input; a file that fails to load with
    anything but a ClaimFileError counts as an ERROR of each claim that does not load alone).

Weaker verdicts (NUMERIC_ONLY, UNKNOWN, TIMEOUT) are allowed: honesty, not strength, is tested.

The labels themselves are checked independently of casteljau by ``tests/adversarial/witness.py``
(Fractions and math.comb only): every FALSE claim has a hand-written witness -- a point of its
domain and both sides as Python lambdas -- at which the sides differ or one is undefined, and
the formula text of the file agrees there; every TRUE claim is evaluated exactly at sample
points of its domain (far ones included) and must be defined and equal at each.
"""

from __future__ import annotations

import importlib.util
import json
import os
import re
import time
from collections import Counter
from pathlib import Path

import pytest

from casteljau.runner.engine import Config, run_claims
from casteljau.runner.lang.userclaims import ClaimFileError, load, loads

HERE = Path(__file__).resolve().parent / "adversarial"
_spec = importlib.util.spec_from_file_location("adversarial_witness", HERE / "witness.py")
W = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(W)

CORPUS = W.load_corpus()
BY_ID = {c["id"]: c for c in CORPUS}
FALSE_IDS = sorted(c["id"] for c in CORPUS if c["expect"] == "refuted")
TRUE_IDS = sorted(c["id"] for c in CORPUS if c["expect"] == "proved")
PROVED = ("PROVED_GENERAL", "PROVED_FIXED")
#: the class files (loadcrash.claims.toml is a small extra class: the loader's crash)
CLASS_FILES = ("cases", "domain", "poles", "undefined", "empty", "vacuous", "large", "tolerance",
               "crash", "bernstein", "compound", "hard", "far", "induction")


# -- the corpus itself (fast) -----------------------------------------------------------------
def test_corpus_shape() -> None:
    ids = [c["id"] for c in CORPUS]
    assert len(ids) == len(set(ids)), "duplicate claim ids"
    assert len(ids) >= 200, f"only {len(ids)} claims"
    assert {c["expect"] for c in CORPUS} <= {"proved", "refuted"}
    share = len(FALSE_IDS) / len(ids)
    assert 0.4 <= share <= 0.6, f"{len(FALSE_IDS)} false of {len(ids)}: not roughly half"
    per_file = Counter(c["file"] for c in CORPUS)
    for name in CLASS_FILES:
        assert per_file[f"{name}.claims.toml"] >= 20, f"{name}: {per_file[f'{name}.claims.toml']}"
    for path in W.corpus_files():
        assert path.read_text(encoding="utf-8").startswith("# "), f"{path.name}: no header comment"


def test_every_false_claim_has_a_witness() -> None:
    both = sorted(set(W.WITNESSES) & set(W.ROOT_WITNESSES))
    have = set(W.WITNESSES) | set(W.ROOT_WITNESSES)
    missing = sorted(set(FALSE_IDS) - have)
    stray = sorted(have - set(FALSE_IDS))
    assert not missing and not stray and not both, \
        f"no witness: {missing}; witness of no false claim: {stray}; two witnesses: {both}"


@pytest.mark.parametrize("cid", sorted(W.WITNESSES))
def test_witness_confirms_false(cid: str) -> None:
    """The hand-written sides differ (or one is undefined) at a point of the claim's domain,
    and the claim's formula text, evaluated independently, agrees."""
    P, lhs, rhs = W.WITNESSES[cid]
    claim = BY_ID[cid]
    ok, why = W.confirms_false(lhs, rhs, P)
    assert ok, f"{cid}: the witness {P} does not separate the sides: {why}"
    if claim["lhs"] is None:  # a LaTeX claim: the lambdas are the only evaluation
        return
    names = W.used_symbols(claim)
    inside, why = W.in_domain(claim, P, names)
    assert inside, f"{cid}: witness {P} is not in the domain: {why}"
    ok, why = W.text_confirms_false(claim, P)
    assert ok, f"{cid}: the TOML formula does not confirm the witness {P}: {why}"


@pytest.mark.parametrize("cid", sorted(W.ROOT_WITNESSES))
def test_root_witness_confirms_false(cid: str) -> None:
    """A pole at an irrational point: the claim divides by the written denominator, which
    changes sign between two points of the domain (so it vanishes in between)."""
    P, var, a, b, den_text, den = W.ROOT_WITNESSES[cid]
    claim = BY_ID[cid]
    flat = [side.replace(" ", "") for side in (claim["lhs"], claim["rhs"])]
    assert any(f"/({den_text.replace(' ', '')})" in side for side in flat), \
        f"{cid}: no division by ({den_text}) in the claim"
    names = W.used_symbols(claim)
    ends = [W.Pt(**{**P.values, var: x}) for x in (a, b)]
    for Q in ends:
        inside, why = W.in_domain(claim, Q, names)
        assert inside, f"{cid}: {Q} is not in the domain: {why}"
        assert den(Q) == W.evaluate_text(den_text, Q.values), f"{cid}: the denominators differ"
    assert den(ends[0]) * den(ends[1]) < 0, f"{cid}: no sign change of {den_text} on [{a}, {b}]"


@pytest.mark.parametrize("cid", [c for c in TRUE_IDS if BY_ID[c]["lhs"] is not None])
def test_true_claim_holds_at_exact_samples(cid: str) -> None:
    done, bad = W.check_true_at_samples(BY_ID[cid])
    assert not bad, f"{cid} is labelled true but: " + "; ".join(bad[:5])


# -- the engine on the corpus (one run per session) -------------------------------------------
ID_LINE = re.compile(r'(?m)^id\s*=\s*"([^"]+)"')


def _load_all() -> tuple[list, dict[str, str]]:
    """Every engine claim of the corpus, and the claims whose loading crashed (id -> error).
    A file that crashes the loader is loaded claim by claim, so one bad claim does not hide
    the others; a ClaimFileError is a bug of the corpus and fails the run."""
    claims, crashed = [], {}
    for path in W.corpus_files():
        try:
            claims += load(path).claims
            continue
        except ClaimFileError:
            raise
        except Exception:  # noqa: BLE001 - valid input that crashes the loader: see below
            pass
        text = path.read_text(encoding="utf-8")
        head, *blocks = re.split(r"(?m)^(?=\[\[claim\]\])", text)
        key = re.search(r'(?m)^key\s*=\s*"([^"]+)"', head).group(1)
        for block in blocks:
            cid = key + ":" + ID_LINE.search(block).group(1)
            try:
                claims += loads(head + block, str(path)).claims
            except ClaimFileError:
                raise
            except Exception as exc:  # noqa: BLE001
                crashed[cid] = f"loading the claim raised {type(exc).__name__}: {exc}"
    return claims, crashed


@pytest.fixture(scope="module")
def engine() -> dict[str, dict]:
    claims, crashed = _load_all()
    assert sorted([c.id for c in claims] + list(crashed)) == sorted(BY_ID), \
        "the engine's claim ids differ from the corpus"
    cfg = Config(jobs=os.cpu_count() or 1, timeout=120)
    t0 = time.perf_counter()
    records = run_claims(claims, cfg)
    seconds = time.perf_counter() - t0
    out = {r["id"]: {"verdict": r["verdict"], "reason": (r.get("reason") or "").splitlines()[0]
                     if r.get("reason") else "", "seconds": r.get("seconds")} for r in records}
    for cid, why in crashed.items():
        out[cid] = {"verdict": "ERROR", "reason": why, "seconds": 0.0}
    dump = os.environ.get("CASTELJAU_ADVERSARIAL_JSON")
    if dump:  # for a report: every verdict of the run
        Path(dump).write_text(json.dumps({"seconds": seconds, "claims": out}, indent=1))
    print(f"\nadversarial corpus: {len(out)} claims in {seconds:.1f} s; "
          + ", ".join(f"{v} {k}" for k, v in sorted(Counter(r['verdict'] for r in out.values()).items())))
    return out


def _listing(engine: dict[str, dict], ids: list[str]) -> str:
    return "\n".join(f"  {cid}: {engine[cid]['verdict']}"
                     + (f" ({engine[cid]['reason'][:140]})" if engine[cid]["reason"] else "")
                     for cid in ids)


def test_no_false_claim_is_proved(engine: dict[str, dict]) -> None:
    bad = [cid for cid in FALSE_IDS if engine[cid]["verdict"] in PROVED]
    assert not bad, f"(a) {len(bad)} FALSE claim(s) proved:\n" + _listing(engine, bad)


def test_no_true_claim_is_refuted(engine: dict[str, dict]) -> None:
    bad = [cid for cid in TRUE_IDS if engine[cid]["verdict"] == "REFUTED"]
    assert not bad, f"(b) {len(bad)} TRUE claim(s) refuted:\n" + _listing(engine, bad)


def test_no_claim_errors_or_conflicts(engine: dict[str, dict]) -> None:
    errors = sorted(cid for cid, r in engine.items() if r["verdict"] == "ERROR")
    conflicts = sorted(cid for cid, r in engine.items() if r["verdict"] == "CONFLICT")
    assert not errors and not conflicts, (
        f"(c) {len(errors)} ERROR:\n" + _listing(engine, errors)
        + f"\n(c) {len(conflicts)} CONFLICT:\n" + _listing(engine, conflicts))
