"""Regression against a baseline: weakened, flipped, disappeared, changed statement; bad files."""

from __future__ import annotations

import copy
import json

import pytest

from casteljau.runner.cli import main
from casteljau.runner.regression import BaselineError, compare, load_baseline

CLAIM = "kms2007:prop1/step2"


@pytest.fixture(scope="module")
def saved(tmp_path_factory):
    path = tmp_path_factory.mktemp("base") / "base.json"
    assert main(["run", "--claim", CLAIM, "--claim", "kms2007:multinomial", "--max-n", "2",
                 "--digits", "20", "--quiet", "--update-baseline", str(path)]) == 0
    return path


def _edit(saved, tmp_path, fn):
    data = json.loads(saved.read_text())
    fn(data)
    out = tmp_path / "edited.json"
    out.write_text(json.dumps(data))
    return out


def _rc(path, *claims):
    args = ["run", "--max-n", "2", "--digits", "20", "--quiet", "--baseline", str(path)]
    for c in claims or (CLAIM, "kms2007:multinomial"):
        args += ["--claim", c]
    return main(args)


def test_unchanged_run_passes(saved):
    assert _rc(saved) == 0


def test_weakened_verdict_is_a_regression(saved, tmp_path, capsys):
    def strengthen(d):  # the baseline said more than this run can show
        for c in d["claims"]:
            if c["id"] == "kms2007:multinomial":
                c["verdict"] = "PROVED_GENERAL"
        for c in d["claims"]:
            if c["id"] == CLAIM:
                c["verdict"] = "PROVED_GENERAL"
    base = _edit(saved, tmp_path, strengthen)
    data = load_baseline(str(base))
    weak = copy.deepcopy(data["claims"])
    for c in weak:
        c["verdict"] = "NUMERIC_ONLY"
    regs = compare(data, weak, {c["id"] for c in weak})
    assert {r.kind for r in regs} == {"weakened"} and len(regs) == 2


def test_changed_statement_is_a_regression(saved, tmp_path, capsys):
    def change(d):
        d["claims"][0]["statement_hash"] = "0" * 16
    assert _rc(_edit(saved, tmp_path, change)) == 1
    assert "statement changed" in capsys.readouterr().out


def test_flipped_and_disappeared(saved, tmp_path, capsys):
    def flip(d):
        d["claims"][0]["verdict"] = "REFUTED"
        extra = dict(d["claims"][0], id="kms2007:gone")
        d["claims"].append(extra)
    assert _rc(_edit(saved, tmp_path, flip), CLAIM, "kms2007:multinomial", "kms2007:gone*") in (1, 2)
    data = load_baseline(str(_edit(saved, tmp_path, flip)))
    now = [dict(c) for c in data["claims"] if c["id"] != "kms2007:gone"]
    now[0]["verdict"] = "PROVED_GENERAL"
    kinds = {r.kind for r in compare(data, now, {c["id"] for c in data["claims"]})}
    assert kinds == {"flipped", "disappeared"}


@pytest.mark.parametrize("content, needle", [
    ("{not json", "not valid JSON"),
    ('{"header": {"schema_version": 99}, "claims": []}', "schema version 99"),
    ('{"claims": []}', "not a casteljau results file"),
])
def test_bad_baseline_exit_2_one_line(tmp_path, capsys, content, needle):
    bad = tmp_path / "bad.json"
    bad.write_text(content)
    assert main(["run", "--claim", CLAIM, "--baseline", str(bad)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("casteljau: error:") and needle in err[0]


def test_missing_baseline_file(tmp_path, capsys):
    assert main(["run", "--claim", CLAIM, "--baseline", str(tmp_path / "nope.json")]) == 2
    with pytest.raises(BaselineError):
        load_baseline(str(tmp_path / "nope.json"))


def test_update_baseline_is_atomic_and_readable(saved):
    data = load_baseline(str(saved))
    assert {c["id"] for c in data["claims"]} == {CLAIM, "kms2007:multinomial"}
    assert not list(saved.parent.glob(".casteljau-*"))


def _helper_square(k):
    return k * k


def test_the_canonical_form_sees_a_changed_builder():
    """Builders, nets and witnesses are part of what is proved: a claim whose fixed-degree
    builder (or a casteljau function it calls) changes has a changed statement hash."""
    import sympy as sp

    from casteljau.model.claim import Verdict, claim
    from casteljau.runner.engine import canonical_hash
    from casteljau.strategies.per_degree import PerDegree

    x = sp.Symbol("x")

    def make(build):
        return claim(doc="t", label="c", title="t", section="1", printed="(1)", where="w",
                     statement=sp.Eq(x, x), symbols={}, strategy=PerDegree(build, "b"),
                     expect=Verdict.PROVED_FIXED)

    def first():
        return make(lambda n: [(x**n, x**n)])

    a, same = first(), first()  # two function objects of one source
    b = make(lambda n: [(x**n, x**(n + 1))])
    assert canonical_hash(a) != canonical_hash(b)
    assert canonical_hash(a) == canonical_hash(same)  # the text, not the object's address

    def via_helper(n):
        return [(x ** _helper_square(n), x ** _helper_square(n))]

    before = canonical_hash(make(via_helper))
    from casteljau.model import claim as claim_mod

    claim_mod._FN_TEXT.clear()
    globals()["_helper_square"] = lambda k: k * k * k  # a called helper changes (not casteljau's)
    try:
        assert canonical_hash(make(via_helper)) == before  # only casteljau functions are followed
    finally:
        globals()["_helper_square"] = _helper_square_orig
        claim_mod._FN_TEXT.clear()


_helper_square_orig = _helper_square


def test_a_recursive_builder_has_a_finite_canonical_form():
    from casteljau.model.claim import canonical_text

    def outer():
        def rec(k):  # its closure holds rec itself
            return 1 if k <= 0 else k * rec(k - 1)
        return rec

    text = canonical_text(outer())
    assert "<recursive " in text and text == canonical_text(outer())
