"""jaklic2013 Poglavje 5 (triangular Bézier patches): every claim gets its expected verdict; the
printed errata ((5.6), (5.30), the boundary of the sign statement after (5.1), the n = 2
segments) are refuted by concrete counterexamples and corrected; the exact helpers and the core
strategies used for the general proofs (sum swap, deduction, termwise derivative) are not
vacuous."""

from __future__ import annotations

import random
import re
from dataclasses import replace

import sympy as sp
from expected import chapter, verdict_tests

from casteljau.model.outcome import FAILED, PROVED, REFUTED
from casteljau.runner.engine import Config
from casteljau.strategies import triangular as sup
from casteljau.strategies.per_degree import PerDegree
from casteljau.strategies.rational import Argued, Deduction

CFG = Config(max_n=3, digits=30, jobs=1)
#: Poglavje 5 is one module per section (ch5_1 ... ch5_10) over ch5_common: one namespace here
mod = chapter("ch5_common", *(f"ch5_{k}" for k in range(1, 11)))
BY_ID = {c.id: c for c in mod.CLAIMS}


records, test_expected_verdict = verdict_tests(mod.CLAIMS, CFG)


def test_ids_unique_documented_and_in_order_of_sections():
    ids = [c.label for c in mod.CLAIMS]
    assert len(ids) == len(set(ids))
    documented = set(re.findall(r"``([^`]+)``", mod.__doc__))
    assert set(ids) <= documented, set(ids) - documented
    sections = [tuple(int(x) for x in c.source.section.split(".")) for c in mod.CLAIMS]
    assert sections == sorted(sections)
    for c in mod.CLAIMS:
        for used in c.uses:
            assert used in BY_ID, (c.id, used)


def test_required_general_claims_are_general():
    general = {"thm17", "thm18", "eq5.11", "eq5.12", "eq5.14", "eq5.15", "eq5.16", "eq5.17", "eq5.18",
               "eq5.19", "eq5.20", "thm19", "eq5.20/swap", "tri/linear-precision/step",
               "tri/linear-precision", "eq5.26"}
    for label in general:
        assert BY_ID[f"jaklic2013:{label}"].expect.value == "PROVED_GENERAL", label


def test_eq530_printed_right_at_r1_wrong_at_r2():
    pairs = mod._b_530(1)
    (l1, r1), (l2, r2) = pairs
    assert sp.cancel(sp.together(l1 - r1)) == 0
    assert sp.cancel(sp.together(l2 - r2)) != 0
    # the corrected formula (binomial 2 at r = 2) is exact on the same patch
    Nn, Ww = mod._line_rat(1)
    X = Nn / Ww
    t = mod.t
    corrected = ((sp.diff(Nn, t, 2) - 2 * sp.diff(Ww, t) * sp.diff(X, t) - sp.diff(Ww, t, 2) * X)
                 / Ww).subs(t, 0)
    assert sp.cancel(sp.together(sp.diff(X, t, 2).subs(t, 0) - corrected)) == 0


def test_eq56_printed_is_malformed_and_corrected_is_exact():
    holds, cex = mod._eq56_witness()
    assert not holds and "2 arguments" in cex["rhs"]
    out = mod._n_eq56(30, 1)
    assert not out.ok and out.worst["malformed"]
    assert all(sp.expand(a - b) == 0 for a, b in mod._b_56c(3))


def test_segments_refuted_but_ceva_segments_hold():
    holds, info = mod._segments_witness()
    assert not holds and all("does not contain" in info[k] for k in info if k.startswith("q("))
    for opp in mod._IN:
        assert sp.cancel(sp.together(mod.P_N2 - mod._ceva(opp))) == 0


def test_arbitrary_q_not_vacuous():
    holds, info = mod._arbitrary_q()
    assert holds and info["nullspace dimension"] == 0
    # weight points computed from actual weights: the same system has the weights in its kernel
    net, _ = mod._n2_config()
    net2 = {k: p[:2] for k, p in net.items()}
    wt = {k: sp.Integer(q + 1) for q, k in enumerate(sup.keys(2))}
    rows = []
    for qi in sup.keys(1):
        ks = [tuple(a + c for a, c in zip(qi, em, strict=True)) for em in mod.UNIT]
        s3 = sum(wt[x] for x in ks)
        q = tuple(sum(wt[x] * net2[x][c] for x in ks) / s3 for c in range(2))
        for c in range(2):
            rows.append([(net2[k][c] - q[c]) if k in ks else 0 for k in sup.keys(2)])
    M = sp.Matrix(rows)
    assert M * sp.Matrix([wt[k] for k in sup.keys(2)]) == sp.zeros(6, 1) and M.nullspace()


def test_coplanar_insufficient_not_vacuous():
    holds, info = mod._insufficient()
    assert holds and info["coplanarity determinants"] == "[0, 0]"


def test_swap_is_proved_by_the_sum_algebra_and_a_wrong_order_is_not():
    # the finite Fubini step (5.19) = (5.20) by SumIdentity; the roles of u and d not exchanged
    # (the same degrees, the Bernstein factors of the wrong arguments) is not an identity
    assert mod.SWAP.prove(None).status == PROVED
    n, r, i, j, l1, l2 = mod.n, mod.r, mod.i, mod.j, mod.l1, mod.l2
    dd = mod.DIR[:2] + (mod.f,)
    wrong = mod.S4(mod.b[i + l1, j + l2, n - i - j - l1 - l2] * mod.tri_bern(n - r, l1, l2, dd)
                   * mod.tri_bern(r, i, j),
                   r, n - r)
    bad = replace(mod.SWAP, rhs=wrong)
    assert bad.prove(None).status == FAILED
    assert bad.exact(None, 3, random.Random(0)).status == REFUTED


def test_rowspaces_detects_a_false_implication():
    # derivatives up to order s - 1 do not force the row s to vanish
    weak = sup.RowSpaces(lambda nn, ss: mod._edge_forms(nn, ss - 1), mod._rows_forms,
                         lambda nn, ss: list(mod._delta(nn).values()), lambda m: [(2, 1)], "only-if", "weak",
                         lambda d, s: None)
    assert weak.exact(None, 3, random.Random(0)).status == REFUTED
    strong = sup.RowSpaces(mod._edge_forms, mod._rows_forms, lambda nn, ss: list(mod._delta(nn).values()),
                           lambda m: [(2, 1), (3, 2)], "iff", "iff", lambda d, s: None)
    assert strong.exact(None, 3, random.Random(0)).status == PROVED


def test_deduction_fails_when_a_premise_is_not_general():
    # eq5.6 (as printed) is REFUTED: a deduction from it must not prove anything
    bad = Argued(Deduction(("jaklic2013:eq5.6",), "nothing"), PerDegree(lambda deg: [], "none"))
    assert bad.prove(None).status == FAILED
    assert Deduction((), "no premise").prove(None).status == FAILED


def test_differentiate_is_the_termwise_derivative():
    net = {k: sp.Symbol(f"b_{k[0]}{k[1]}{k[2]}") for k in sup.keys(2)}
    for x in mod.U3:
        e = mod.differentiate(mod.PATCH, x)
        assert isinstance(e, sp.Sum) and [lim[0] for lim in e.limits] == [mod.j, mod.i]
        total = sp.S.Zero
        for a in range(3):
            for c in range(3 - a):
                term = e.function.subs({mod.n: 2, mod.i: a, mod.j: c})
                total += term.replace(lambda z: isinstance(z, sp.Indexed),
                                      lambda z: net[tuple(int(y) for y in z.indices)])
        direct = sp.diff(sup.sbez(net, mod.U3), x)
        assert sp.expand(sp.nsimplify(total) - direct) == 0
