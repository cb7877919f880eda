"""The engine: runs each claim's three methods and combines them into one honest verdict.

Combination (``combine``), never inflating a level:

========================  ===================  ===============  =====================
general proof             exact fixed values   numeric          verdict
========================  ===================  ===============  =====================
proved                    proved / n/a         agrees           PROVED_GENERAL
proved                    refuted              any              CONFLICT
proved                    any                  disagrees        CONFLICT
not proved                proved               agrees           PROVED_FIXED
not proved                proved at samples    agrees           NUMERIC_ONLY
not proved                proved               disagrees        CONFLICT
not proved                refuted              disagrees        REFUTED
not proved                refuted              agrees           CONFLICT
not proved                n/a / failed         agrees           NUMERIC_ONLY
not proved                n/a / failed         disagrees        UNKNOWN
========================  ===================  ===============  =====================

An exception in a method is that claim's ``ERROR``; a claim that runs past its time limit in its
worker process is ``TIMEOUT``.  Neither stops the run.
"""

from __future__ import annotations

import dataclasses
import hashlib
import multiprocessing as mp
import random
import time
import traceback
from dataclasses import dataclass
from typing import Any

import mpmath

from casteljau import kernel
from casteljau.model.claim import Claim, Verdict
from casteljau.model.outcome import FAILED, NA, PROVED, REFUTED, NumericOutcome, Outcome
from casteljau.strategies import kernel_bridge, trace
from casteljau.strategies.context import RUN


@dataclass
class Config:
    digits: int = 50
    max_n: int = 12
    seed: int = 20070310
    timeout: float = 600.0
    jobs: int = 1
    cache: str | None = None  # directory of the proof cache (casteljau.runner.cache); None: off
    certify: bool = False  # also enclose lhs - rhs in arb balls (casteljau.runner.certify)


def combine(general: Outcome, exact: Outcome, numeric: NumericOutcome | None) -> tuple[Verdict, str]:
    # a missing numeric encoding, or one that reached no point of the domain, neither agrees nor
    # disagrees: it only weakens the evidence (the record says so)
    if numeric is not None and not numeric.points:
        numeric = None
    num_ok = numeric is None or numeric.ok
    if general.status == PROVED:
        if exact.status == REFUTED:
            return Verdict.CONFLICT, "general proof succeeded but an exact check refutes"
        if not num_ok:
            return Verdict.CONFLICT, "general proof succeeded but the numeric check disagrees"
        return Verdict.PROVED_GENERAL, ""
    if exact.status == PROVED and not exact.sampled:
        if not num_ok:
            return Verdict.CONFLICT, "exact check passed but the numeric check disagrees"
        return Verdict.PROVED_FIXED, ""
    if exact.status == PROVED:  # exact arithmetic at sampled points: evidence, not a proof
        if not num_ok:
            return Verdict.CONFLICT, "exact check at sampled points passed but the numeric check " \
                                     "disagrees"
        return Verdict.NUMERIC_ONLY, "exact arithmetic at sampled points only (no proof)"
    if exact.status == REFUTED and exact.numeric_at is True and "undefined" not in (
            exact.counterexample or {}):
        return Verdict.CONFLICT, "the kernel's exact counterexample, but the numeric check agrees " \
                                 "at that very point"
    if exact.status == REFUTED and (exact.method.startswith("kernel:") or "undefined" in (
            exact.counterexample or {})):
        # the kernel's exact point of the domain (often past the numeric samples, or a point
        # where a side is undefined): numeric agreement elsewhere cannot contradict it
        return Verdict.REFUTED, "" if numeric is None or not numeric.ok else \
            "the kernel's exact counterexample (the numeric samples agree elsewhere)"
    if exact.status == REFUTED:
        if numeric is not None and numeric.ok:
            return Verdict.CONFLICT, "exact counterexample, but the numeric check agrees"
        return Verdict.REFUTED, "" if numeric is not None else "no numeric encoding"
    if num_ok and numeric is not None:
        return Verdict.NUMERIC_ONLY, "no exact method applies or succeeded"
    return Verdict.UNKNOWN, "no method succeeded"


def canonical_hash(claim: Claim) -> str:
    return hashlib.sha256(claim.canonical().encode()).hexdigest()[:16]


def _safe(fn, *args) -> tuple[Any, str | None]:
    try:
        return fn(*args), None
    except Exception as exc:  # noqa: BLE001 - a crash is the claim's ERROR, not the run's
        return None, f"{type(exc).__name__}: {exc}\n{traceback.format_exc(limit=6)}"


def numeric_at(claim: Claim, cex: dict[str, Any], cfg: Config) -> bool | None:
    """The numeric encoding at a kernel counterexample's point (its index and real values): True
    if the numeric values contradict the kernel's exact ones there, False if they confirm them,
    None if the point cannot be rebuilt numerically (control points are not)."""
    from fractions import Fraction

    from casteljau.strategies import numcheck

    if claim.numeric is None or "lhs" not in cex or "rhs" not in cex:
        return None
    if any("[" in str(k) for k in cex):  # control points: not rebuilt here (no comparison)
        return None
    rng = random.Random(f"{cfg.seed}:{claim.id}:at")
    base = numcheck.samples(claim.symbols, rng, 1)
    if not base:
        return None
    env = dict(base[0])
    try:
        for sym, dom in claim.symbols.items():
            name = str(sym)
            if isinstance(sym, tuple):
                continue
            if name not in cex:
                if type(dom).__name__ in ("Natural", "IndexRange", "Interval", "Real", "Positive"):
                    return None  # the point is not fully known
                continue
            val = Fraction(str(cex[name]))
            env[name] = int(val) if type(dom).__name__ in ("Natural", "IndexRange") else val
        want = (Fraction(str(cex["lhs"])), Fraction(str(cex["rhs"])))
    except (ValueError, ZeroDivisionError, TypeError):
        return None
    tol = numcheck.tolerance(cfg.digits)
    with mpmath.workdps(cfg.digits):
        ns = numcheck.namespace(env, rng)
        try:
            lhs, rhs, scale = numcheck.sides(claim.numeric, ns)
        except (ZeroDivisionError, ValueError, ArithmeticError):
            return None

        def first(v: Any) -> Any:
            return v[0] if hasattr(v, "__len__") and not isinstance(v, str) and len(v) else v

        got = [mpmath.mpf(first(lhs)), mpmath.mpf(first(rhs))]
        size = max([mpmath.mpf(1), mpmath.mpf(scale)] + [abs(x) for x in got])
        off = max(abs(g - mpmath.mpf(w.numerator) / w.denominator) for g, w in zip(got, want, strict=True))
    return bool(off > tol * size * 1000)


def premises_of(strat: Any) -> tuple[str, ...]:
    """The claim ids a strategy's deduction rests on (the edges of the premise DAG)."""
    out: list[str] = list(getattr(strat, "premises", ()) or ())
    for name in ("proof", "check"):
        sub = getattr(strat, name, None)
        if sub is not None and hasattr(sub, "prove"):
            out += premises_of(sub)
    for part in getattr(strat, "parts", ()) or ():
        out += premises_of(part)
    return tuple(dict.fromkeys(out))


def run_claim(claim: Claim, cfg: Config) -> dict[str, Any]:
    """Run the three methods of one claim in this process and return its JSON record.

    Only the kernel says PROVED: a statement the kernel reads is proved (for all n) and checked
    (for every point with n <= max_n) by the kernel itself from the certificates the search
    finds; any other strategy's PROVED stands only with a certificate the kernel accepts
    (:func:`attest`), else it counts as failed."""
    t0 = time.perf_counter()
    CURRENT[0] = cfg
    RUN.max_n, RUN.premise_verdict = cfg.max_n, premise_verdict
    rng = random.Random(f"{cfg.seed}:{claim.id}")
    strat = claim.strategy
    kernel_rec: dict[str, Any] = {}
    untrusted: dict[str, Any] = {}  # what a prover the kernel does not check found (evidence)
    phase: dict[str, float] = {}  # seconds per phase of this claim (the record's "timing")

    def timed(name: str, fn: Any, *args: Any) -> Any:
        t = time.perf_counter()
        try:
            return fn(*args)
        finally:
            phase[name] = phase.get(name, 0.0) + time.perf_counter() - t

    st, _ = timed("statement", _safe, kernel_bridge.statement, claim, strat)
    if st is not None:
        cof = getattr(strat, "kernel_cofactors", None)
        cof = _safe(cof, claim)[0] if callable(cof) else None
        res, err1 = timed("kernel", _safe, kernel_outcomes, st, cfg, kernel_rec, cof,
                          getattr(strat, "kernel_certificate", None))
        general, exact = res if res is not None else (None, None)
        err2 = None
        if general is None:
            general, exact = Outcome(FAILED, "kernel"), Outcome(FAILED, "kernel")
        if is_project_claim(claim) and REFUTED not in (exact.status,) and "refutation" not in \
                general.method:
            # a project document's claim the kernel cannot prove yet: the earlier (untrusted)
            # prover still runs, and what it finds is recorded as evidence that never decides
            if general.status != PROVED:
                old, _ = timed("untrusted", _safe, strat.prove, claim)
                if old is not None and old.status == PROVED:
                    untrusted["general"] = old.to_json()
            if exact.status != PROVED and not (general.status == PROVED and not st.ints):
                old, _ = timed("untrusted", _safe, strat.exact, claim, cfg.max_n, rng)
                if old is not None and old.status in (PROVED, REFUTED):
                    untrusted["exact"] = old.to_json()
    else:
        general, err1 = timed("search", _safe, strat.prove, claim)
        if general is not None:
            general = timed("kernel", attest, general, claim, strat, "general", cfg, kernel_rec, untrusted)
        exact, err2 = None, None
        if general is not None and general.status == PROVED:
            # proved for all n by the kernel: its own exact check is the cross-check (as for a
            # statement it reads); the earlier prover's exact search runs only without one
            exact, err2 = timed("kernel", _safe, kernel_exact, claim, strat, cfg, kernel_rec)
        if exact is None and err2 is None:
            exact, err2 = timed("search", _safe, strat.exact, claim, cfg.max_n, rng)
            if exact is not None:
                exact = timed("kernel", attest, exact, claim, strat, "exact", cfg, kernel_rec, untrusted)
    numeric, err3 = timed("numeric", _safe, strat.numeric, claim, cfg.digits, cfg.seed) \
        if claim.numeric or getattr(strat, "numeric_check", None) else (None, None)
    # a user's claim: its numeric encoding reads the same formula, so it can be evaluated at the
    # kernel's counterexample (same point, same control-point values) and must confirm it
    if exact is not None and exact.status == REFUTED and numeric is not None and claim.numeric \
            and st is not None and not is_project_claim(claim):
        exact.numeric_at, _ = _safe(numeric_at, claim, exact.counterexample or {}, cfg)
    errors = [e for e in (err1, err2, err3) if e]
    general = general or Outcome(FAILED, "error")
    exact = exact or Outcome(FAILED, "error")
    if errors:
        verdict, why = Verdict.ERROR, errors[0].splitlines()[0]
    else:
        verdict, why = combine(general, exact, numeric)
    certified = None
    counterexample = exact.counterexample if exact.status == REFUTED else None
    if cfg.certify and not errors:
        from casteljau.runner.certify import certify

        certified, err4 = timed("certify", _safe, certify, claim, cfg.digits, cfg.seed)
        if err4:
            certified = {"certified": False, "reason": err4.splitlines()[0]}
        elif certified.get("refutes"):
            if verdict in (Verdict.PROVED_GENERAL, Verdict.PROVED_FIXED):
                verdict, why = Verdict.CONFLICT, "a certified arb enclosure of lhs - rhs excludes 0"
            elif verdict in (Verdict.NUMERIC_ONLY, Verdict.UNKNOWN):
                verdict, why = Verdict.REFUTED, "certified refutation (arb enclosure excludes 0)"
                counterexample = {**certified["point"], "enclosure": certified["enclosure"]}
    if verdict in (Verdict.PROVED_GENERAL, Verdict.PROVED_FIXED) and not why and (
            numeric is None or not numeric.points):
        why = "no numeric cross-check reached a point of the domain" if numeric is not None \
            else "no numeric encoding"
    main = general if general.status == PROVED else exact
    if verdict is Verdict.REFUTED:
        main = exact
    cited = list(getattr(strat, "cited", ()) or ())
    if cited and verdict in (Verdict.PROVED_GENERAL, Verdict.PROVED_FIXED) and not why:
        why = "conditional on a cited theorem: " + "; ".join(cited)
    elif cited and "cited" not in why:  # the argument would rest on it too
        why = (why + "; " if why else "") + "the argument rests on a cited theorem: " + "; ".join(cited)
    beyond = untrusted_beyond(verdict, untrusted)
    if beyond:
        why = (why + "; " if why else "") + f"an untrusted prover says {beyond} (" + "; ".join(
            o["method"] for o in untrusted.values() if o["status"] == PROVED) + \
            "): evidence only, the kernel cannot check that argument yet"
    record = base_record(claim)
    record["cited"] = cited
    record["untrusted"] = untrusted
    record["untrusted_verdict"] = beyond
    record["kernel"] = kernel_rec
    assumed = [a for part in kernel_rec.values() if isinstance(part, dict)
               for a in part.get("assumed", [])]
    record["assumed"] = assumed if verdict in (Verdict.PROVED_GENERAL, Verdict.PROVED_FIXED) else []
    # the verdict rests on the part that decides it: the general proof for PROVED_GENERAL (an
    # exact check beside it is a cross-check that can only turn it into a CONFLICT), the exact
    # check for PROVED_FIXED; it is the kernel's when the kernel decided that part
    deciding = kernel_rec.get({Verdict.PROVED_GENERAL: "general",
                               Verdict.PROVED_FIXED: "exact"}.get(verdict, ""))
    record["kernel_checked"] = isinstance(deciding, dict) and not deciding.get("legacy") and \
        deciding.get("level") in (kernel.GENERAL, kernel.FIXED)
    record.update({
        "verdict": verdict.value,
        "ok": verdict.value == claim.expect.value,
        "method": main.method,
        "certificate": main.certificate,
        "reason": why,
        "evidence": {
            "general": general.to_json(),
            "exact": exact.to_json(),
            "numeric": numeric.to_json() if numeric else None,
            "errors": errors,
            **({"certified": certified} if certified is not None else {}),
        },
        "counterexample": counterexample,
        "fixed_range": [str(c) for c in exact.checked] if exact.status != NA else [],
        "numeric": {"digits": cfg.digits, "max_error": numeric.to_json()["max_error"],
                    "points": numeric.points, "tolerance": numeric.to_json()["tolerance"],
                    "hausdorff": numeric.to_json()["hausdorff"]} if numeric else None,
        "seconds": round(time.perf_counter() - t0, 4),
        "timing": {k: round(v, 4) for k, v in phase.items()},
    })
    return record


def untrusted_beyond(verdict: Verdict, untrusted: dict[str, Any]) -> str:
    """The PROVED verdict an untrusted prover's result would have given, when it is above the
    kernel's verdict (evidence for the record and the summary; it never decides)."""
    if verdict in (Verdict.PROVED_GENERAL, Verdict.REFUTED, Verdict.CONFLICT, Verdict.ERROR):
        return ""
    if untrusted.get("general", {}).get("status") == PROVED:
        return Verdict.PROVED_GENERAL.value
    ex = untrusted.get("exact", {})
    if verdict is not Verdict.PROVED_FIXED and ex.get("status") == PROVED and not ex.get("sampled"):
        return Verdict.PROVED_FIXED.value
    return ""


def base_record(claim: Claim) -> dict[str, Any]:
    return {
        "id": claim.id,
        "doc": claim.doc,
        "title": claim.title,
        "location": str(claim.source),
        "section": claim.source.section,
        "label": claim.source.label,
        "kind": claim.kind.value,
        "statement_latex": claim.statement_latex(),
        "statement_hash": canonical_hash(claim),
        "expected_verdict": claim.expect.value,
        "uses": list(claim.uses),
        "corrects": claim.corrects,
        "corrected_by": claim.corrected_by,
        "note": claim.note,
    }


def _failed_record(claim: Claim, verdict: Verdict, why: str, seconds: float) -> dict[str, Any]:
    rec = base_record(claim)
    rec.update({"verdict": verdict.value, "ok": verdict.value == claim.expect.value,
                "method": "", "certificate": "", "reason": why,
                "evidence": {"errors": [why]}, "counterexample": None, "fixed_range": [],
                "numeric": None, "seconds": round(seconds, 4)})
    return rec


def _worker(claim: Claim, cfg: Config, conn) -> None:  # pragma: no cover - runs in a child
    try:
        conn.send(run_claim(claim, cfg))
    except Exception as exc:  # noqa: BLE001
        conn.send({"__error__": f"{type(exc).__name__}: {exc}"})
    finally:
        conn.close()


#: verdicts of the claims finished in this run (the parent records them; workers forked later
#: inherit the table, so a deduction does not re-run a premise that is already decided)
KNOWN: dict[str, str] = {}


_ACTIVE: list[str] = []


def premise_verdict(claim_id: str, cfg: Config | None = None) -> str:
    """The verdict of a premise: that claim's verdict under the same settings (from this run, or
    by running it here with the run's settings: the same answer whatever ``--jobs``/``--claim``)."""
    from casteljau.runner.registry import by_id

    if claim_id not in KNOWN:
        if claim_id in _ACTIVE:
            return "ERROR"  # a cycle in the premise graph is never a proof
        _ACTIVE.append(claim_id)
        try:
            KNOWN[claim_id] = run_claim(by_id(claim_id), cfg or CURRENT[0])["verdict"]
        finally:
            _ACTIVE.remove(claim_id)
    return KNOWN[claim_id]


#: the settings of the run in progress (premises are decided under the same settings)
CURRENT: list[Config] = [Config()]


def _judgement_json(j: Any) -> dict[str, Any]:
    return {"level": j.level, "detail": j.detail, "assumed": list(j.assumed),
            "checked": list(j.checked), "counterexample": j.counterexample}


def fixed_budget(cfg: Config) -> float:
    """Seconds for one exact fixed check before it stops at the last whole degree."""
    return min(cfg.timeout / 10, 20.0)


def fixed_check(st: Any, cfg: Config, cofactors: list | None = None) -> tuple[dict[str, Any], Any]:
    """The kernel's fixed check within the budget, and its certificate: ``max_n`` as set, or the
    degree the check reached (what a re-check repeats).  Under relations with index symbols,
    the check of the difference with the ``cofactors`` (kernel terms in JSON)."""
    if st.rels and st.ints and cofactors is not None:
        inner, _ = fixed_check(kernel.reduced(st, [kernel.from_json(c) for c in cofactors]), cfg)
        cert = {"kind": "ideal", "cofactors": cofactors, "then": inner}
        return cert, kernel.check(st, cert)
    fj = kernel.check(st, {"kind": "fixed", "max_n": cfg.max_n}, seconds=fixed_budget(cfg))
    return {"kind": "fixed", "max_n": cfg.max_n if fj.max_n is None else fj.max_n}, fj


def _cofactors_json(st: Any, cofactors: list | None) -> list | None:
    """The strategy's cofactors as kernel terms, for a statement under relations with indices."""
    if not (st.rels and st.ints) or cofactors is None:
        return None
    return [kernel_bridge.to_json_term(c) for c in cofactors]


def _method_of(cert: Any) -> str:
    """The kernel's method for all n, named from the certificate's kind."""
    kind = cert.get("kind") if isinstance(cert, dict) else None
    if kind == "induction":
        base = cert.get("base")
        first = base[0] if isinstance(base, list) and base else base
        many = f"{len(base)} bases, the first" if isinstance(base, list) and len(base) > 1 else "the base"
        return (f"induction on {cert.get('var')} ({many}: {_method_of(first)}; the "
                f"step: {_method_of(cert.get('step'))})")
    if kind == "peel":
        return "end terms split off the sums, then " + _method_of(cert.get("then"))
    if kind == "telescope":
        return "telescoping sum (the summand and the ends by covers)"
    if kind == "ideal":
        return "cofactors of the relations, then " + _method_of(cert.get("then"))
    if kind == "exact":
        return "exact rational-function identity"
    return "cover of the index domain, normal forms, remainder 0 over Q"


def kernel_outcomes(st: Any, cfg: Config, rec: dict[str, Any], cofactors: list | None = None,
                    hint: Any = None) -> tuple[Outcome, Outcome]:
    """The kernel's general proof (or refutation) and its fixed check of one statement (under
    relations with index symbols: of the difference with the strategy's ``cofactors``)."""
    t0 = time.perf_counter()
    cert, gj = kernel_bridge.general(st, seconds=min(cfg.timeout / 4, 90), cofactors=cofactors,
                                     hint=hint)
    t1 = time.perf_counter()
    sj = st.to_json()
    rec["statement"] = sj
    rec["general"] = {"cert": cert, **_judgement_json(gj), "seconds": round(t1 - t0, 4)}
    fixed, fj = fixed_check(st, cfg, _cofactors_json(st, cofactors))
    rec["exact"] = {"cert": fixed, **_judgement_json(fj), "seconds": round(time.perf_counter() - t1, 4)}
    if gj.level == kernel.GENERAL:
        general = Outcome(PROVED, "kernel: " + (_method_of(cert) if st.ints else
                                                "exact rational-function identity"),
                          gj.detail, checked=list(gj.checked))
    elif gj.level == kernel.REFUTED:
        general = Outcome(FAILED, "kernel refutation", gj.detail)
    else:
        general = Outcome(FAILED, "kernel", gj.detail)
    if gj.level == kernel.REFUTED:  # a point of the domain, possibly past max_n
        exact = Outcome(REFUTED, "kernel: exact evaluation at a point of the domain", gj.detail,
                        counterexample=gj.counterexample)
    elif fj.level == kernel.FIXED:
        exact = Outcome(PROVED, "kernel: exact at every integer point of the domain", fj.detail,
                        checked=list(fj.checked))
    elif fj.level == kernel.REFUTED:
        exact = Outcome(REFUTED, "kernel: exact evaluation", fj.detail,
                        counterexample=fj.counterexample)
    elif gj.level == kernel.REFUTED:
        exact = Outcome(REFUTED, "kernel: exact evaluation at a point of the domain", gj.detail,
                        counterexample=gj.counterexample)
    elif not st.ints and gj.level == kernel.GENERAL:
        exact = Outcome(NA, "no index symbols: the general check is exact")
    else:
        exact = Outcome(NA if "no integer point" in fj.detail or "unbounded" in fj.detail else FAILED,
                        "kernel: exact check", fj.detail)
    if not st.ints and gj.level == kernel.REFUTED:
        exact = Outcome(REFUTED, "kernel: exact evaluation", gj.detail, counterexample=gj.counterexample)
    return general, exact


def is_project_claim(claim: Claim) -> bool:
    """A claim of one of the project's documents (not of a user's claim file)."""
    from casteljau.runner.cache import document_fingerprint

    try:
        return document_fingerprint(claim.doc) is not None
    except Exception:  # noqa: BLE001 - an unknown document is a user's
        return False


def _cert_for(claim: Claim, strat: Any, which: str, cfg: Config) -> tuple[Any, dict[str, Any]] | None:
    """(statement, certificate) for the kernel, for strategies built of checkable parts."""
    try:
        return _cert_search(claim, strat, which, cfg)
    except Exception:  # noqa: BLE001 - the search is untrusted: a failure is no certificate
        return None


def _cert_search(claim: Claim, strat: Any, which: str, cfg: Config) -> tuple[Any, dict[str, Any]] | None:
    from casteljau.strategies.rational import AllOf, Argued, Deduction

    st = kernel_bridge.statement(claim, strat) if strat is not claim.strategy else None
    if st is not None:
        cof = getattr(strat, "kernel_cofactors", None)
        cof = cof(claim) if callable(cof) else None
        if which == "general" or not st.ints:  # no indices: the general proof is exact
            cert, _ = kernel_bridge.general(st, seconds=min(cfg.timeout / 8, 45), cofactors=cof)
        else:
            cert = fixed_check(st, cfg, _cofactors_json(st, cof))[0]
        return (st, cert) if cert is not None else None
    from casteljau.strategies.core import Box, Nonnegative, Simplex

    own_cert = getattr(strat, "kernel_cert", None)
    if callable(own_cert):  # the strategy states its certificate (a statement inside it)
        return own_cert(claim, which)
    if isinstance(strat, Nonnegative):
        from casteljau.kernel.terms import to_json

        region = strat.region
        return None, {"kind": "nonneg", "terms": [to_json(kernel.from_sympy(e)) for e in strat.items()],
                      "box": [str(v) for v in region.variables] if isinstance(region, Box) else [],
                      "simplex": [str(region.x), str(region.y)] if isinstance(region, Simplex) else [],
                      "positive": []}
    from casteljau.strategies.core import Inclusion, MapsInto, SetEquality

    if isinstance(strat, MapsInto):  # no indices: one certificate for both methods
        return None, maps_certificate(strat.A, strat.B, strat.pieces)
    if isinstance(strat, SetEquality):
        # each inclusion: the pieces cover A and map it into B, and G(m(a)) = F(a) on each piece
        parts = []
        for inc in (strat.forward, strat.backward):
            if not isinstance(inc, Inclusion):
                return None
            parts.append({"statement": None, "cert": {**maps_certificate(inc.A, inc.B, inc.pieces),
                                                      "cover": True}})
            for piece in inc.pieces:
                sub = _cert_search(claim, inc.identity_on(piece), which, cfg)
                if sub is None:
                    return None
                parts.append({"statement": None if sub[0] is None else sub[0].to_json(),
                              "cert": sub[1]})
        return None, {"kind": "all", "parts": parts}
    from casteljau.strategies.rational import Sign, Squares

    # statements without indices: the certificate of the general proof covers every value
    if isinstance(strat, Sign):
        base = {"kind": "sign", "term": kernel_bridge.to_json_term(strat.expression()), "var": str(strat.var),
                "positive": [str(p) for p in strat.positive], "strict": strat.strict,
                "open": strat.open}
        for e in range(5):  # the search: the least degree elevation the kernel accepts
            cert = {**base, "elevate": e}
            if kernel.check(None, cert).proved:
                return None, cert
        return None, base
    if isinstance(strat, Squares):
        return None, {"kind": "squares", "term": kernel_bridge.to_json_term(strat.expr),
                      "squares": [[kernel_bridge.to_json_term(c), kernel_bridge.to_json_term(q)]
                                  for c, q in strat.terms],
                      "positive": [str(p) for p in strat.positive], "sign": strat.sign,
                      "strict": strat.strict}
    spans = getattr(strat, "kernel_spans", None)
    if callable(spans):  # implications of linear systems: cofactors of each implied form
        got = spans(claim, cfg.max_n)
        rng_text, cases = got if got is not None else (None, None)
        if cases is None or (rng_text is not None and which != "exact"):
            return None
        parts = kernel_bridge.span_parts(cases, claim.symbols)
        if parts is None:
            return None
        if rng_text is None:  # no degrees: the implications are the whole claim
            return None, {"kind": "all", "parts": [{"statement": p["statement"], "cert": p["cert"]}
                                                   for p in parts]}
        return None, {"kind": "instances", "range": rng_text, "parts": parts}
    fam = getattr(strat, "kernel_family", None)
    if callable(fam) and which == "exact":  # fixed degrees: one statement over a box of indices
        got = fam(claim, cfg.max_n)
        if got is not None:
            lhs, rhs, ints, cons = got
            st_f = kernel_bridge.make_statement(lhs, rhs, ints, cons, claim.symbols,
                                                tuple(getattr(strat, "nonzero", ()) or ()))
            return st_f, fixed_check(st_f, cfg)[0]
    traced = getattr(strat, "kernel_traced", None)
    if callable(traced) and which == "exact":  # a fixed-degree scheme run on kernel terms
        got = traced(claim, cfg.max_n)
        if got is None:
            return None
        return None, {"kind": "instances", "range": got[0], "parts": [
            {"at": at, "statement": trace.statement(eqs).to_json(), "cert": {"kind": "exact"}}
            for at, eqs in got[1]]}
    own = getattr(strat, "kernel_parts", None)
    if callable(own) and which == "exact":  # the strategy's own instance parts
        got = own(claim, cfg.max_n)
        if got is not None:
            return None, {"kind": "instances", "range": got[0], "parts": got[1]}
    inst = getattr(strat, "kernel_instances", None)
    if callable(inst) and which == "exact":
        got = inst(claim, cfg.max_n)
        if got is None:
            return None
        rng_text, items = got
        parts = []
        for at, lhs, rhs in items:
            st_i = kernel_bridge.make_statement(lhs, rhs, (), [], claim.symbols
                                                | getattr(strat, "kernel_domains", {}),
                                                tuple(getattr(strat, "nonzero", ()) or ()))
            parts.append({"at": at, "statement": st_i.to_json()})
        return None, {"kind": "instances", "range": rng_text, "parts": parts}
    if isinstance(strat, Deduction) and which == "general":
        return None, {"kind": "deduction", "premises": list(strat.premises),
                      "assumed": [f"the step argued in words: {strat.argument}"]}
    if isinstance(strat, Argued):
        if which == "general":
            return _cert_search(claim, strat.proof, which, cfg)
        # exact: the fixed-degree encoding, and the general proof's own statements checked at
        # every fixed point (two encodings of one claim must both hold)
        own = [strat.proof, *(getattr(strat.proof, "parts", ()) or ())]
        parts = []
        for p in own:
            st_p = kernel_bridge.statement(claim, p)
            if st_p is None:
                continue
            fixed, fj = fixed_check(st_p, cfg)
            if fj.level != kernel.NONE:
                parts.append({"statement": st_p.to_json(), "cert": fixed})
        sub = _cert_search(claim, strat.check, which, cfg)
        if sub is not None:
            parts.append({"statement": None if sub[0] is None else sub[0].to_json(), "cert": sub[1]})
        if not parts:
            return None
        return (None, parts[0]["cert"]) if len(parts) == 1 and parts[0]["statement"] is None else \
            (None, {"kind": "all", "parts": parts})
    if isinstance(strat, AllOf):
        parts = []
        for p in strat.parts:
            sub = _cert_search(claim, p, which, cfg)
            if sub is None:
                return None
            parts.append({"statement": None if sub[0] is None else sub[0].to_json(), "cert": sub[1]})
        return None, {"kind": "all", "parts": parts}
    return None


def maps_certificate(A: Any, B: Any, pieces: Any) -> dict[str, Any]:
    """The kernel's ``maps`` certificate of a piecewise map ``A -> B`` (see ``check_maps``)."""
    from casteljau.strategies.core import Box

    J = kernel_bridge.to_json_term

    def region(R: Any) -> dict[str, Any]:
        names = [str(v) for v in R.variables]
        return {"box": names} if isinstance(R, Box) else {"simplex": names}

    return {"kind": "maps", "region": region(A),
            "target": {"vars": [str(v) for v in B.variables],
                       "constraints": [J(g) for g in B.constraints()]},
            "pieces": [{"value": [J(x) for x in p.value],
                        "nonzero": None if p.nonzero is None else J(p.nonzero),
                        "zero": {str(k): J(v) for k, v in p.zero.items()},
                        "free": [str(v) for v in p.free]} for p in pieces]}


def attest(out: Outcome, claim: Claim, strat: Any, which: str, cfg: Config,
           rec: dict[str, Any], untrusted: dict[str, Any]) -> Outcome:
    """A strategy's PROVED stands only if the kernel accepts a certificate for it; without one it
    is recorded in ``untrusted`` (evidence, never a verdict)."""
    if out.status != PROVED:
        return out
    got = _cert_for(claim, strat, which, cfg)
    if got is None:
        rec[which] = {"cert": None, "level": kernel.NONE,
                      "detail": "no certificate the kernel checks for " + out.method}
        untrusted[which] = out.to_json()
        return Outcome(FAILED, out.method, out.certificate,
                       "not checked by the kernel (no certificate of a kind it checks): " + out.detail)
    st, cert = got
    prem = {p: premise_verdict(p, cfg) for p in premises_of(strat)}
    j = kernel.check(st, cert, prem)
    rec[which] = {"statement": None if st is None else st.to_json(), "cert": cert,
                  "premises": prem, **_judgement_json(j)}
    want = kernel.GENERAL if which == "general" else (kernel.FIXED, kernel.GENERAL)
    if j.level == want or j.level in want:  # the range is what the kernel checked
        return dataclasses.replace(out, checked=list(j.checked)) if j.checked else out
    if j.level == kernel.REFUTED:
        return Outcome(REFUTED, "kernel: exact evaluation at a point of the domain", j.detail,
                       counterexample=j.counterexample)
    untrusted[which] = out.to_json()
    return Outcome(FAILED, out.method, out.certificate, "the kernel rejected the certificate: " + j.detail)


def kernel_exact(claim: Claim, strat: Any, cfg: Config, rec: dict[str, Any]) -> Outcome | None:
    """The exact check of a claim whose general proof the kernel has checked: the kernel's own
    check at every point of the domain with ``n <= max_n`` from the strategy's certificate
    (as for a statement the kernel reads), without the earlier prover's exact search; ``None``
    when the kernel has no such certificate (then the strategy's exact check runs)."""
    got = _cert_for(claim, strat, "exact", cfg)
    if got is None:
        return None
    st, cert = got
    prem = {p: premise_verdict(p, cfg) for p in premises_of(strat)}
    j = kernel.check(st, cert, prem)
    if j.level == kernel.REFUTED:
        rec["exact"] = {"statement": None if st is None else st.to_json(), "cert": cert,
                        "premises": prem, **_judgement_json(j)}
        return Outcome(REFUTED, "kernel: exact evaluation at a point of the domain", j.detail,
                       counterexample=j.counterexample)
    if j.level not in (kernel.FIXED, kernel.GENERAL):
        return None
    rec["exact"] = {"statement": None if st is None else st.to_json(), "cert": cert,
                    "premises": prem, **_judgement_json(j)}
    return Outcome(PROVED, "kernel: exact check of the certificate", j.detail, checked=list(j.checked))


def run_claims(claims: list[Claim], cfg: Config, progress=None) -> list[dict[str, Any]]:
    """Run claims in worker processes (``cfg.jobs`` at a time, ``cfg.timeout`` seconds each)."""
    ctx = mp.get_context("fork")
    results: dict[str, dict[str, Any]] = {}
    store = None
    if cfg.cache is not None:
        from casteljau.runner.cache import ProofCache

        store = ProofCache(cfg.cache)
    CURRENT[0] = cfg
    in_run = {c.id for c in claims}
    deps = {c.id: [p for p in premises_of(c.strategy) if p in in_run] for c in claims}
    # the longest claims first (by the timings of earlier runs on this cache; unknown: 0, the
    # order of the text otherwise), so that no long claim is left alone at the end of the run
    took = store.timings() if store is not None else {}
    pending = sorted(claims, key=lambda c: -took.get(c.id, 0.0))
    running: dict[str, tuple[Any, Any, float, Claim]] = {}
    while pending or running:
        while pending and len(running) < max(cfg.jobs, 1):
            # premises first: a claim starts when every premise of the run has its verdict
            ready = next((k for k, c in enumerate(pending) if all(p in results for p in deps[c.id])),
                         None)
            if ready is None:
                if not running:  # a cycle: run the rest, each decides its premises itself
                    ready = 0
                else:
                    break
            c = pending.pop(ready)
            hit = store.get(c, cfg) if store is not None else None
            if hit is not None:
                hit.update(base_record(c))  # where the claim stands now (a file line may move)
                results[c.id] = hit
                KNOWN[c.id] = hit["verdict"]
                if progress is not None:
                    progress(hit)
                continue
            parent, child = ctx.Pipe(duplex=False)
            proc = ctx.Process(target=_worker, args=(c, cfg, child), daemon=True)
            proc.start()
            child.close()
            running[c.id] = (proc, parent, time.perf_counter(), c)
        done = []
        for cid, (proc, conn, t0, c) in running.items():
            elapsed = time.perf_counter() - t0
            if conn.poll():
                try:
                    rec = conn.recv()
                except EOFError:
                    rec = {"__error__": "worker exited without a result"}
                if "__error__" in rec:
                    rec = _failed_record(c, Verdict.ERROR, rec["__error__"], elapsed)
                results[cid] = rec
                KNOWN[cid] = rec["verdict"]
                if store is not None:
                    store.put(c, cfg, rec)
                done.append(cid)
            elif not proc.is_alive():
                if conn.poll(0.2):  # the result arrived just before the worker exited
                    continue
                results[cid] = _failed_record(c, Verdict.ERROR,
                                              f"worker died (exit code {proc.exitcode})", elapsed)
                done.append(cid)
            elif elapsed > cfg.timeout:
                proc.kill()
                results[cid] = _failed_record(c, Verdict.TIMEOUT,
                                              f"no verdict within {cfg.timeout:g} s", elapsed)
                done.append(cid)
        for cid in done:
            KNOWN[cid] = results[cid]["verdict"]  # a TIMEOUT/ERROR premise is decided too
            proc, conn, _, _ = running.pop(cid)
            proc.join(timeout=5)
            conn.close()
            if progress is not None:
                progress(results[cid])
        if not done:
            time.sleep(0.005)
    if store is not None:
        store.record_timings({cid: r["seconds"] for cid, r in results.items()
                              if not r.get("cached") and isinstance(r.get("seconds"), (int, float))})
    return [results[c.id] for c in claims]
