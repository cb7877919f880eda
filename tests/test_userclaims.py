"""A lecturer's own claim files: verdicts, localization of a wrong step, errors, the command."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from casteljau.runner.api import Notes, check_document
from casteljau.runner.cli import main
from casteljau.runner.engine import Config
from casteljau.runner.lang import userclaims as uc

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = ROOT / "examples" / "bernstein.claims.toml"
CFG = Config(max_n=8, digits=30)

# the example of issue 7, verbatim
ISSUE = r"""[document]
key = "mynotes"                       # ids become mynotes:<id>
title = "Lecture 3: Bernstein polynomials"

[symbols]                              # every symbol used must be declared
t = { type = "real", min = "0", max = "1" }
n = { type = "integer", min = "0" }
i = { type = "integer", min = "0", max = "n" }
b = { type = "points", dim = 3 }       # indexed control points b[j]

[[claim]]
id = "recursion"
source = "(3.2)"
lhs = "binomial(n, i)*t**i*(1-t)**(n-i)"           # SymPy-like syntax ...
rhs = "(1-t)*binomial(n-1, i)*t**i*(1-t)**(n-1-i) + t*binomial(n-1, i-1)*t**(i-1)*(1-t)**(n-i)"
# latex = '...'                                    # ... or one LaTeX equation instead of lhs/rhs
expect = "proved"                                  # or "refuted" (a known erratum); default "proved"

[[derivation]]
id = "unity"
source = "proof of Izrek 4"
steps = ['1', '(t + (1 - t))^n', '\sum_{j=0}^{n} \binom{n}{j} t^j (1-t)^{n-j}']   # LaTeX or SymPy-like, each step equal to the next
"""  # noqa: E501 - verbatim

HEAD = """[document]
key = "m"
[symbols]
t = { type = "real", min = "0", max = "1" }
n = { type = "integer", min = "0" }
i = { type = "integer", min = "0", max = "n" }
b = { type = "points", dim = 2 }
"""


def check(text: str) -> dict[str, dict]:
    doc = uc.loads(text, "x.claims.toml")
    return {r.id: r for r in check_document(doc, CFG)}


def test_example_file() -> None:
    res = {r.id: r for r in check_document(uc.load(EXAMPLE), CFG)}
    assert res["mynotes:recursion"].verdict.value == "PROVED_GENERAL"
    assert res["mynotes:recursion-latex"].verdict.value == "PROVED_GENERAL"
    assert res["mynotes:recursion-n0"].verdict.value == "REFUTED"
    assert res["mynotes:curve-endpoint"].verdict.value == "PROVED_GENERAL"
    assert res["mynotes:unity/step1->2"].verdict.value == "PROVED_GENERAL"
    # the binomial theorem with symbolic n: by the kernel's induction on n (a telescoping step)
    assert res["mynotes:unity/step2->3"].verdict.value == "PROVED_GENERAL"
    assert all(r.ok for r in res.values())


def test_issue_example_verbatim() -> None:
    """As written in the issue (n >= 0) the recursion is false at n = 0 (binomial(-1, 0) = 0)."""
    res = check(ISSUE)
    rec = res["mynotes:recursion"]
    assert rec.verdict.value == "REFUTED" and not rec.ok
    assert rec.counterexample["n"] == 0 and rec.counterexample["i"] == 0
    assert (rec.counterexample["lhs"], rec.counterexample["rhs"]) == ("1", "0")
    assert "recursion: REFUTED" in rec.message and "left side 1, right side 0" in rec.message
    assert res["mynotes:unity/step1->2"].ok and res["mynotes:unity/step2->3"].ok


def test_one_flipped_sign_fails_exactly_that_step() -> None:
    text = EXAMPLE.read_text().replace("(1-t)^{n-j}", "(1+t)^{n-j}")
    res = check(text)
    bad = [cid for cid, r in res.items() if not r.ok]
    assert bad == ["mynotes:unity/step2->3"]
    rec = res["mynotes:unity/step2->3"]
    assert rec.verdict.value == "REFUTED"
    assert rec.message.startswith("unity: step 2 -> 3: REFUTED")
    assert "counterexample n = 1" in rec.message and "left side 1, right side" in rec.message
    assert "left - right = -2*t at n = 1" in rec.message
    # the same flip in the recursion: only the recursion fails
    text = EXAMPLE.read_text().replace("rhs = \"(1-t)*binomial(n-1, i)", "rhs = \"(1+t)*binomial(n-1, i)", 1)
    res = check(text)
    assert [cid for cid, r in res.items() if not r.ok] == ["mynotes:recursion"]


def test_long_derivation_wrong_in_the_middle() -> None:
    steps = [
        "(1-t)*binomial(n-1, i)*t**i*(1-t)**(n-1-i) + t*binomial(n-1, i-1)*t**(i-1)*(1-t)**(n-i)",
        "binomial(n-1, i)*t**i*(1-t)**(n-i) + binomial(n-1, i-1)*t**i*(1-t)**(n-i)",
        "(binomial(n-1, i) + binomial(n-1, i-1))*t**i*(1-t)**(n-i)",
        "binomial(n-1, i)*t**i*(1-t)**(n-i) - binomial(n-1, i-1)*t**i*(1-t)**(n-i)",
        "(binomial(n-1, i) - binomial(n-1, i-1))*t**i*(1-t)**(n-i)",
        r"\binom{n-1}{i} t^i (1-t)^{n-i} - \binom{n-1}{i-1} t^i (1-t)^{n-i}",
    ]
    text = HEAD + "[[derivation]]\nid = \"pascal\"\nwhere = { n = { min = \"1\" } }\nsteps = [\n" + \
        ",\n".join(f"  '{s}'" for s in steps) + "]\n"
    res = check(text)
    assert len(res) == 5
    verdicts = {cid.split("/")[1]: r.verdict.value for cid, r in res.items()}
    assert verdicts["step3->4"] == "REFUTED"
    assert [k for k, r in res.items() if not r.ok] == ["m:pascal/step3->4"]
    msg = res["m:pascal/step3->4"].message
    assert msg.startswith("pascal: step 3 -> 4: REFUTED")
    assert "left - right = 2*" in msg and "binom(n - 1, i - 1)" in msg
    assert all(v == "PROVED_GENERAL" for k, v in verdicts.items() if k != "step3->4")


def test_same_claim_in_latex_and_sympy_syntax() -> None:
    text = HEAD + r"""
[[claim]]
id = "s"
lhs = "Sum(b[j]*binomial(n, j)*t**j*(1-t)**(n-j), (j, 0, n))"
rhs = "Sum(b[n-j]*binomial(n, j)*(1-t)**j*t**(n-j), (j, 0, n))"
[[claim]]
id = "l"
latex = '\sum_{j=0}^{n} b_j \binom{n}{j} t^j (1-t)^{n-j} = \sum_{j=0}^{n} b_{n-j} \binom{n}{j} (1-t)^j t^{n-j}'
"""  # noqa: E501
    res = check(text)
    assert res["m:s"].verdict.value == res["m:l"].verdict.value == "PROVED_GENERAL"
    doc = uc.loads(text)
    a, c = doc.claims
    assert a.statement == c.statement


def test_false_claims_refuted_with_counterexample() -> None:
    text = HEAD + """
[[claim]]
id = "poly"
lhs = "(1 + t)**2"
rhs = "1 + t**2"
[[claim]]
id = "erratum"
lhs = "Sum(b[j], (j, 0, n))"
rhs = "(n + 1)*b[0]"
expect = "refuted"
[[claim]]
id = "pascal-wrong"
lhs = "binomial(n, i)"
rhs = "binomial(n-1, i) + binomial(n-1, i+1)"
where = { n = { min = "1" } }
"""
    res = check(text)
    assert res["m:poly"].verdict.value == "REFUTED" and not res["m:poly"].ok
    assert "left - right = 2*t" in res["m:poly"].message
    assert res["m:erratum"].verdict.value == "REFUTED" and res["m:erratum"].ok
    assert res["m:pascal-wrong"].verdict.value == "REFUTED"
    cex = res["m:pascal-wrong"].counterexample
    assert cex["lhs"] != cex["rhs"]


def test_expectations() -> None:
    text = HEAD + """
[[claim]]
id = "a"
lhs = "t*(1 - t)"
rhs = "t - t**2"
expect = "proved_general"
[[claim]]
id = "c"
lhs = "Sum(binomial(n, j)*binomial(n, i - j), (j, 0, n))"
rhs = "binomial(2*n, i)"
expect = "proved_general"
"""
    res = check(text)
    assert res["m:a"].ok
    assert res["m:c"].verdict.value == "PROVED_FIXED" and not res["m:c"].ok
    assert "(expected PROVED_GENERAL)" in res["m:c"].message


# -- errors: one line FILE:LINE:COLUMN: message -------------------------------------------------
ERRORS = [
    ("[document\nkey = 'm'\n", "x.claims.toml:1:10: invalid TOML: Expected ']' at the end of a table "
                               "declaration"),
    (HEAD + "colour = 1\n", None),  # a key of [symbols]: a bad domain, see below
    ("[document]\nkey = \"m\"\nauthor = \"me\"\n",
     "x.claims.toml:3:1: unknown key 'author' in [document] (expected one of: key, title, source, "
     "note)"),
    (HEAD + "[[claim]]\nid = \"a\"\nlhs = \"t\"\nrhs = \"t\"\nproof = \"obvious\"\n",
     "x.claims.toml:12:1: unknown key 'proof' in [[claim]] #1 (expected one of: id, title, source, "
     "lhs, rhs, relation, latex, expect, note, where, assume)"),
    ("[document]\nkey = \"m\"\n[lemma]\n",
     "x.claims.toml:3:2: unknown key 'lemma' in the file (expected one of: document, symbols, claim, "
     "derivation)"),
    (HEAD + "[[claim]]\nid = \"a\"\nlhs = \"t + x\"\nrhs = \"1\"\n",
     "x.claims.toml:10:12: undeclared symbol 'x' (declare it under [symbols])"),
    (HEAD + "[[derivation]]\nid = \"d\"\nsteps = ['t',\n   '\\frac{1}{2} + y']\n",
     "x.claims.toml:11:19: undeclared symbol 'y' (declare it under [symbols])"),
    (HEAD + "[[claim]]\nid = \"a\"\nlhs = \"t +* 1\"\nrhs = \"1\"\n",
     "x.claims.toml:10:11: unparsable expression: unexpected '*'"),
    (HEAD + "[[claim]]\nid = \"a\"\nlatex = '\\frac{1}{2 = t'\n",
     "x.claims.toml:10:21: unparsable expression: unexpected '='"),
    (HEAD + "x = { type = \"real\", min = \"1\", max = \"0\" }\n",
     "x.claims.toml:8:39: bad domain for 'x': empty interval [1, 0]"),
    (HEAD + "x = { type = \"complex\" }\n",
     "x.claims.toml:8:14: bad domain for 'x': unknown type 'complex' (real, integer, positive, points, "
     "weights)"),
    (HEAD + "k = { type = \"integer\", min = \"0\", max = \"m\" }\n",
     "x.claims.toml:8:43: bad domain for 'k': undeclared symbol 'm' in max"),
    (HEAD + "k = { type = \"integer\", min = \"0\", max = \"n*n\" }\n",
     "x.claims.toml:8:42: bad domain for 'k': max must be affine with integer coefficients in the "
     "other integer symbols"),
    (HEAD + "k = { type = \"integer\", min = \"0\", max = \"t\" }\n",
     "x.claims.toml:8:43: bad domain for 'k': max may use only other integer symbols, not 't'"),
    (HEAD + "x = { type = \"real\", min = \"0\" }\n",
     "x.claims.toml:8:1: bad domain for 'x': give both min and max, or neither (type = \"positive\" "
     "for > 0)"),
    (HEAD + "k = { type = \"integer\" }\n",
     "x.claims.toml:8:1: bad domain for 'k': an integer symbol needs min"),
    (HEAD + "k = { type = \"integer\", min = \"0\", step = \"2\" }\n",
     "x.claims.toml:8:36: unknown key 'step' in symbol 'k' (expected one of: type, min, max, dim)"),
    (HEAD + "[[claim]]\nid = \"a\"\nlhs = \"t\"\nrhs = \"t\"\nwhere = { q = { min = \"1\" } }\n",
     "x.claims.toml:12:11: undeclared symbol 'q' in where"),
    (HEAD + "[[claim]]\nid = \"a\"\nlhs = \"b\"\nrhs = \"1\"\n",
     "x.claims.toml:10:8: 'b' is a family of points: index it, b[j]"),
    (HEAD + "[[claim]]\nid = \"a\"\nlhs = \"t[0]\"\nrhs = \"1\"\n",
     "x.claims.toml:10:8: 't' is real, not points: it cannot be indexed"),
    (HEAD + "[[claim]]\nid = \"a\"\nlhs = \"t\"\n",
     "x.claims.toml:8:3: missing 'rhs' in [[claim]] #1"),
    (HEAD + "[[claim]]\nid = \"a\"\nlhs = \"t\"\nrhs = \"t\"\nexpect = \"true\"\n",
     "x.claims.toml:12:10: bad expect 'true' (one of: proved, proved_general, proved_fixed, refuted, "
     "numeric_only)"),
    (HEAD + "[[claim]]\nid = \"a\"\nlhs = \"t\"\nrhs = \"t\"\n[[claim]]\nid = \"a\"\nlhs = \"t\"\n"
            "rhs = \"t\"\n", "x.claims.toml:13:6: duplicate id 'a'"),
    (HEAD + "[[derivation]]\nid = \"d\"\nsteps = ['t']\n",
     "x.claims.toml:10:9: 'steps' in [[derivation]] #1 must be a list of at least two strings"),
]


@pytest.mark.parametrize("text, message", [e for e in ERRORS if e[1] is not None],
                         ids=lambda v: v.split(": ", 1)[1][:40] if v.startswith("x.claims") else "")
def test_errors(text: str, message: str) -> None:
    with pytest.raises(uc.ClaimFileError) as info:
        uc.loads(text, "x.claims.toml")
    assert str(info.value) == message
    assert "\n" not in str(info.value)


def test_symbol_must_be_a_table() -> None:
    with pytest.raises(uc.ClaimFileError, match=r"^x.claims.toml:8:10: symbol 'colour' must be"):
        uc.loads(ERRORS[1][0], "x.claims.toml")


@pytest.mark.parametrize("formula", [
    "__import__('os').system('touch PWNED')",
    "().__class__.__bases__[0].__subclasses__()",
    "(lambda: __import__('os'))()",
    "open('PWNED', 'w')",
    "exec('import os')",
    "t if t else t",
])
def test_injection_rejected(formula: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                            capsys: pytest.CaptureFixture) -> None:
    monkeypatch.chdir(tmp_path)
    f = tmp_path / "evil.claims.toml"
    f.write_text(HEAD + f'[[claim]]\nid = "a"\nlhs = "{formula}"\nrhs = "1"\n', encoding="utf-8")
    assert main(["check", str(f), "--json", str(tmp_path / "out.json")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"{f}:10:")
    assert "unparsable expression" in err[0] or "unknown function" in err[0]
    assert not (tmp_path / "PWNED").exists() and not (tmp_path / "out.json").exists()


# -- the command ----------------------------------------------------------------------------------
def test_cli_check(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    out = tmp_path / "r.json"
    assert main(["check", str(EXAMPLE), "--json", str(out), "--max-n", "6", "--digits", "30",
                 "--quiet"]) == 0
    data = json.loads(out.read_text())
    assert data["header"]["schema_version"] == 1
    assert data["documents"][0]["derivations"] == {
        "unity": ["mynotes:unity/step1->2", "mynotes:unity/step2->3"]}
    recs = {r["id"]: r for r in data["claims"]}
    assert recs["mynotes:recursion"]["verdict"] == "PROVED_GENERAL"
    assert recs["mynotes:unity/step2->3"]["step"] == [2, 3]
    assert "6 of 6 claims got their expected verdict" in capsys.readouterr().out

    bad = tmp_path / "bad.claims.toml"
    bad.write_text(EXAMPLE.read_text().replace("(1-t)^{n-j}", "(1+t)^{n-j}"))
    assert main(["check", str(bad), "--max-n", "6", "--digits", "30"]) == 1
    text = capsys.readouterr().out
    assert "FAIL unity: step 2 -> 3: REFUTED" in text and "ok   unity: step 1 -> 2" in text


def test_cli_errors_nothing_checked(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    bad = tmp_path / "bad.claims.toml"
    bad.write_text(HEAD + "[[claim]]\nid = \"a\"\nlhs = \"t + x\"\nrhs = \"1\"\n")
    out = tmp_path / "r.json"
    assert main(["check", str(EXAMPLE), str(bad), "--json", str(out)]) == 2
    cap = capsys.readouterr()
    assert cap.err.strip() == f"{bad}:10:12: undeclared symbol 'x' (declare it under [symbols])"
    assert cap.out == "" and not out.exists()
    assert main(["check", str(tmp_path / "missing.claims.toml")]) == 2
    assert "missing.claims.toml:1:1: cannot read the file" in capsys.readouterr().err


def test_report_claims(tmp_path: Path) -> None:
    out = tmp_path / "rep"
    assert main(["report", "--claims", str(EXAMPLE), "--out", str(out), "--no-pdf", "--max-n", "4",
                 "--digits", "20", "--quiet"]) == 0
    tex = (out / "casteljau-report.tex").read_text()
    assert r"\section{Lecture 3: Bernstein polynomials}" in tex
    assert "mynotes:recursion" in tex and "unity" in tex


def test_python_api() -> None:
    notes = Notes("api")
    notes.real("t", 0, 1)
    notes.integer("n")
    notes.integer("i", 0, "n")
    notes.points("b", dim=2)
    notes.claim("pascal", "binomial(n, i)", "binomial(n-1, i) + binomial(n-1, i-1)",
                where={"n": {"min": 1}})
    notes.claim("sym", latex=r"\sum_{j=0}^{n} b_j \binom{n}{j} = \sum_{j=0}^{n} b_{n-j} \binom{n}{j}")
    notes.derivation("d", ["t*(1-t)", "t - t**2", "t - t^3"])
    res = {r.id: r for r in notes.check(max_n=6, digits=30)}
    assert res["api:pascal"].verdict.value == "PROVED_GENERAL"
    assert res["api:sym"].verdict.value == "PROVED_GENERAL"
    assert res["api:d/step1->2"].ok and not res["api:d/step2->3"].ok
    assert str(res["api:d/step2->3"]).startswith("d: step 2 -> 3: REFUTED")
    bad = Notes("api")
    bad.real("t", 0, 1)
    bad.claim("x", "t", "s")
    with pytest.raises(uc.ClaimFileError, match="undeclared symbol 's'"):
        bad.document()


def test_api_docstring_example() -> None:
    import doctest

    import casteljau.runner.api as api

    result = doctest.testmod(api)
    assert result.attempted > 0 and result.failed == 0


ASSUME = HEAD + """nu = { type = "integer", min = "0" }
m = { type = "integer", min = "n + 1" }
[[claim]]
id = "above"
lhs = "binomial(n, nu)"
rhs = "0"
assume = ["nu > n"]
expect = "proved_general"
[[claim]]
id = "above-min"
lhs = "B(m, n, t)"
rhs = "0"
expect = "proved_general"
[[claim]]
id = "at-n"
lhs = "binomial(n, nu)"
rhs = "0"
assume = ["nu >= n"]
expect = "refuted"
[[claim]]
id = "pole"
lhs = "(n - i)/(n - i)"
rhs = "1"
assume = ['0 \\le i < n']
expect = "proved_general"
[[claim]]
id = "pole-at-n"
lhs = "(n - i)/(n - i)"
rhs = "1"
assume = ["i <= n"]
expect = "refuted"
[[derivation]]
id = "long-sum"
steps = ["Sum(B(j, n, t), (j, 0, nu))", "1"]
assume = ["nu >= n"]
expect = "proved"
"""


def test_assumed_conditions_narrow_the_index_domain() -> None:
    """``assume``: relations of integers (strict ones as ``b - a - 1 >= 0``) in the domain of
    every check (kernel, exact, samples): a condition never hides a point it does not exclude."""
    res = check(ASSUME)
    for cid, r in res.items():
        assert r.ok, (cid, r.verdict, r.message)
    assert res["m:above"].verdict.value == "PROVED_GENERAL"
    assert "nu = 0" in res["m:at-n"].message and "n = 0" in res["m:at-n"].message
    assert "nu > n" in res["m:above"].message  # the domain shown names the condition


def test_samples_meet_the_conditions() -> None:
    import random

    import sympy as sp

    from casteljau.model.claim import IndexRange, Natural
    from casteljau.strategies import numcheck

    n, nu, k = sp.symbols("n nu k", integer=True)
    symbols = {n: Natural(0), nu: Natural(0), k: IndexRange(n + 1, None)}
    conds = [({"n": -1, "nu": 1}, -1)]  # nu - n - 1 >= 0
    pts = numcheck.samples(symbols, random.Random(1), 30, conditions=conds)
    assert len(pts) == 30 and all(p["nu"] > p["n"] and p["k"] >= p["n"] + 1 for p in pts)


ASSUME_ERRORS = [
    ('assume = ["nu*n != 1"]', "not affine in the integer symbols"),
    ('assume = ["t < 1/2"]', "only an end of t's interval can be opened"),
    ('assume = ["t > n"]', "it relates integer and real symbols"),
    ('assume = ["t*t != 1"]', "not affine in the real symbols"),
    ('assume = ["t + t < 1"]', "only an end of t's interval can be opened"),
    ('assume = ["nu"]', "bad condition 'nu': a relation like"),
    ('assume = ["nu > "]', "a side is missing"),
    ('assume = ["n*nu > 1"]', "not affine in the integer symbols"),
    ('assume = ["2 < 3"]', "no symbol on either side"),
    ('assume = [3]', "'assume' must be a list of conditions"),
    ('assume = ["q > n"]', "undeclared symbol 'q'"),
]


@pytest.mark.parametrize("line, message", ASSUME_ERRORS)
def test_assume_errors(line: str, message: str) -> None:
    text = (HEAD + 'nu = { type = "integer", min = "0" }\n[[claim]]\nid = "a"\nlhs = "n"\n'
            f'rhs = "n"\n{line}\n')
    with pytest.raises(uc.ClaimFileError) as info:
        uc.loads(text, "x.claims.toml")
    assert message in str(info.value) and str(info.value).startswith("x.claims.toml:13:")


def test_a_value_at_a_point_is_defined_there_and_only_there() -> None:
    """``subs(f, t, a)`` is ``f`` as written at ``a``: a common factor that cancels elsewhere
    never hides a 0/0 at ``a`` (and a pole elsewhere in ``t``'s domain does not matter)."""
    text = HEAD + """x = { type = "real" }
[[claim]]
id = "removable-at-x"
lhs = "subs((t-2)/(t-2), t, x)"
rhs = "1"
expect = "refuted"
[[claim]]
id = "removable-at-2"
lhs = "subs((t**2-4)/(t-2), t, 2)"
rhs = "4"
expect = "refuted"
[[claim]]
id = "derivative-at-2"
lhs = "subs(diff((t**2-4)/(t-2), t), t, 2)"
rhs = "1"
expect = "refuted"
[[claim]]
id = "pole-elsewhere"
lhs = "subs((2*t-1)/(2*t-1), t, 0)"
rhs = "1"
expect = "proved_general"
[[claim]]
id = "zero-at-the-top"
lhs = "1 - t"
rhs = "0"
relation = ">"
expect = "refuted"
[[claim]]
id = "printable"
lhs = "Piecewise((t, t >= 0), (-t, True))**2"
rhs = "t**2"
expect = "proved"
"""
    res = check(text)
    for cid in ("removable-at-x", "removable-at-2", "derivative-at-2", "pole-elsewhere",
                "zero-at-the-top"):
        assert res[f"m:{cid}"].ok, (cid, res[f"m:{cid}"].message)
    assert res["m:printable"].verdict.value != "ERROR"


OPEN = HEAD + """u = { type = "real", min = "0", max = "1" }
x = { type = "real" }
[[claim]]
id = "open-left"
lhs = "t/t"
rhs = "1"
assume = ["0 < t"]
expect = "proved_general"
[[claim]]
id = "closed-left"
lhs = "t/t"
rhs = "1"
expect = "refuted"
[[claim]]
id = "power-rule"
lhs = "diff(t**i, t)"
rhs = "i*t**(i-1)"
assume = ['0 < t \\le 1']
expect = "proved_general"
[[claim]]
id = "apart"
lhs = "(t - u)/(t - u)"
rhs = "1"
assume = ["t != u"]
expect = "proved_general"
[[claim]]
id = "curve-times-one"
lhs = "Sum(b[j]*B(j, n, t), (j, 0, n))*(1-t)/(1-t)"
rhs = "Sum(b[j]*B(j, n, t), (j, 0, n))"
assume = ["t < 1"]
expect = "proved_general"
[[claim]]
id = "open-but-false"
lhs = "t/t"
rhs = "2"
assume = ["0 < t < 1"]
expect = "refuted"
[[claim]]
id = "removable"
lhs = "(x**2 - 4)/(x - 2)"
rhs = "x + 2"
assume = ["x != 2"]
expect = "proved_general"
[[claim]]
id = "apart-indices"
lhs = "(i - n)/(i - n)"
rhs = "1"
assume = ["i != n"]
expect = "proved_general"
[[claim]]
id = "apart-indices-false"
lhs = "(i - n)/(i - n) + KroneckerDelta(i, 0)"
rhs = "1"
assume = ["i != n"]
expect = "refuted"
[[claim]]
id = "empty-domain"
lhs = "1"
rhs = "2"
assume = ["n < 0"]
expect = "refuted"
[[claim]]
id = "bound-is-not-free"
lhs = "subs(t/t, t, 0)"
rhs = "1"
assume = ["0 < t"]
expect = "refuted"
[[claim]]
id = "integrand-on-its-range"
lhs = "Integral((t**2 - 4)/(t - 2), (t, 0, 1))"
rhs = "5/2"
expect = "proved_general"
"""


def test_open_ends_and_inequations_are_hypotheses() -> None:
    """A condition ``i != j``, ``u != v`` or an open end of an interval (``0 < t``) is a nonzero
    hypothesis the kernel reads, and no sample or counterexample of any check is taken where it
    fails."""
    res = check(OPEN)
    for cid, r in res.items():
        assert r.ok or cid == "m:empty-domain", (cid, r.verdict, r.message)
    # a condition that leaves no point: a claim about nothing is never proved (nor refuted)
    assert res["m:empty-domain"].verdict.value not in ("PROVED_GENERAL", "PROVED_FIXED", "REFUTED")
    assert "t = 0" not in res["m:open-but-false"].message


READINGS = HEAD + """c = { type = "points", dim = 3 }
w = { type = "weights" }
[[claim]]
id = "square-of-b"
latex = '\\sum_{j=0}^{n} B_j^n(t)^2 = 1'
expect = "refuted"
[[claim]]
id = "square-is-not-argument"
latex = 'B_i^n(t)^2 = B_i^n(t^2)'
expect = "refuted"
[[claim]]
id = "square-of-b01"
latex = 'B_0^1(t)^2 = (1-t)^2'
expect = "proved_general"
[[claim]]
id = "argument-squared"
latex = 'B_0^1(t^2) = 1 - t^2'
expect = "proved_general"
[[claim]]
id = "btri-negative-index"
lhs = "Btri(-1, 0, 1, 0, t, 1 - t)"
rhs = "0"
expect = "proved_general"
[[claim]]
id = "mutual-bounds"
lhs = "binomial(n, i)"
rhs = "1"
assume = ["i >= n"]
expect = "proved_general"
[[claim]]
id = "weights-positive"
lhs = "Sum(w[j]*B(j, n, t), (j, 0, n))"
rhs = "0"
relation = ">="
expect = "numeric_only"
"""


def test_readings_a_lecturer_means() -> None:
    """``B_i^n(t)^2`` squares the Bernstein polynomial (the argument is ``t``), ``Btri`` with a
    negative index is 0 as ``B`` is, a condition may bound a degree through an index, and a
    relation may compare sums of weights (numbers, not points)."""
    res = check(READINGS)
    for cid, r in res.items():
        assert r.ok, (cid, r.verdict, r.message)


@pytest.mark.parametrize("claim, message", [
    ('lhs = "b[0] + c[0]"\nrhs = "c[0] + b[0]"', "a sum of points of different dimensions"),
    ('lhs = "b[0] + 1"\nrhs = "b[0] + 1"', "or of a point and a number"),
    ('lhs = "blossom(b, 0, (t, 1), (t, -1))"\nrhs = "0"', "a negative degree or multiplicity"),
    ('lhs = "n"\nrhs = "n"\nassume = ["2**n > i"]', "not affine in the integer symbols"),
    # a seventh review: misplaced points, bad orders and bounds, what cannot load
    ('lhs = "B(0, 1, b[0])"\nrhs = "0"', "the variable of a Bernstein polynomial"),
    ('lhs = "Integral(1, (t, 0, b[0]))"\nrhs = "b[0]"', "a point as a bound of an integral"),
    ('lhs = "subs(t**2, t, b[0])"\nrhs = "0"', "a point as the value a real variable takes"),
    ('lhs = "b[0] - b[0]"\nrhs = "c[0] - c[0]"', "points of different dimensions"),
    ('lhs = "diff(t, t, -1)"\nrhs = "0"', "a derivative of negative order"),
    ("latex = '\\frac{d^{-1}}{dt^{-1}} t = 0'", "a derivative of negative order"),
    ('lhs = "' + "+".join(["t"] * 600) + '"\nrhs = "600*t"', "nested too deeply"),
    ('lhs = "Sum(t**j, (j, 0, 10**7))"\nrhs = "0"', "sums with number bounds of 10000001 terms"),
    ('lhs = "factorial(10**7)"\nrhs = "0"', "the factorial of 10000000"),
    ('lhs = "factorial(factorial(10))"\nrhs = "0"', "the factorial of 3628800"),
    ('lhs = "2**(10**9)"\nrhs = "0"', "the exponent 1000000000"),
    ('lhs = "binomial(10**7, 10**6)"\nrhs = "0"', "the binomial coefficient"),
    ("latex = 't = t = t'", "a chain a = b = c is a derivation"),
    ('lhs = "Sum(Sum(1, (l, 1, 5000)), (j, 1, 5000))"\nrhs = "25000000"', "25000000 terms in all"),
    ('lhs = "' + "(1+" * 250 + "t" + ")" * 250 + '"\nrhs = "250 + t"', "nested more than 120"),
])
def test_more_misuses_are_file_errors(claim: str, message: str) -> None:
    text = HEAD + 'c = { type = "points", dim = 3 }\n[[claim]]\nid = "a"\n' + claim + "\n"
    with pytest.raises(uc.ClaimFileError) as info:
        uc.loads(text, "x.claims.toml")
    assert message in str(info.value) and str(info.value).startswith("x.claims.toml:")


@pytest.mark.parametrize("decl, message", [
    ('undefined = { type = "real", min = "0", max = "1" }', "reserved, it names a part of a counterexample"),
    ('lhs = { type = "integer", min = "0" }', "reserved"),
    ('x = { type = "real", min = "0", max = "1/0" }', "must be a rational number"),
])
def test_bad_declarations_of_a_seventh_review(decl: str, message: str) -> None:
    text = HEAD + decl + '\n[[claim]]\nid = "a"\nlhs = "t"\nrhs = "t"\n'
    with pytest.raises(uc.ClaimFileError) as info:
        uc.loads(text, "x.claims.toml")
    assert message in str(info.value)


SEVENTH = HEAD + """u = { type = "real", min = "0", max = "1" }
v = { type = "real", min = "0", max = "1" }
w = { type = "weights" }
k = { type = "integer", min = "n + 1", max = "n + 1" }
[[claim]]
id = "ne-tiny"
lhs = "0"
rhs = "(n + 1)/10**60"
relation = "!="
[[claim]]
id = "ne-one"
latex = '-1 \\neq 0'
[[claim]]
id = "ne-two-reals"
lhs = "u - v"
rhs = "2"
relation = "!="
[[claim]]
id = "ne-sign-changes"
lhs = "t - 1/3"
rhs = "1/2"
relation = "!="
expect = "refuted"
[[claim]]
id = "ne-holds"
lhs = "(t - 1/3)**2"
rhs = "-1/2"
relation = "!="
expect = "proved_general"
[[claim]]
id = "ne-zero"
lhs = "t - 1/3"
rhs = "0"
relation = "!="
expect = "refuted"
[[claim]]
id = "ff-project"
lhs = "ff(t, -1) + 10**(-60)"
rhs = "1"
relation = ">"
[[claim]]
id = "empty-product"
lhs = "Product(2, (j, i+3, i))*t + 10**(-60)"
rhs = "t"
relation = ">"
[[claim]]
id = "weights-positive"
lhs = "w[0]*t"
rhs = "0"
relation = ">="
[[claim]]
id = "weights-refuted"
lhs = "w[0]*t - 1"
rhs = "0"
relation = ">="
expect = "refuted"
[[claim]]
id = "blossom-negative-multiplicity"
lhs = "blossom(b, n, (u, k), (v, n - k))"
rhs = "0"
expect = "refuted"
[[claim]]
id = "undefined-relation"
lhs = "B(i, n, t) + factorial(i - 1)"
rhs = "factorial(i - 1)"
relation = ">="
expect = "refuted"
[[claim]]
id = "undefined-relation-power"
lhs = "B(i, n, t) + 0**(i - 1)"
rhs = "0**(i - 1)"
relation = ">="
expect = "refuted"
[[claim]]
id = "two-reals-of-one-interval"
lhs = "u*(1 - v)"
rhs = "v*(1 - u)"
expect = "refuted"
"""


def test_relations_and_definitions_of_a_seventh_review() -> None:
    """``!=`` fails only where the sides are equal, never where their difference is negative;
    a relation's counterexample is evaluated by the kernel (the project's ``ff``, the empty
    product, weights > 0), never by SymPy; a blossom with a multiplicity that is negative on
    the domain is undefined, not an empty sum; two reals of one interval are refuted at
    different values; a relation undefined at a point of its domain is refuted there (its
    certificate carries the difference as written, nothing cancelled).  The verdicts below are
    the honest ones: the true relations that no certificate reaches stay unproved, never
    refuted."""
    res = check(SEVENTH)
    true_unproved = ("ne-tiny", "ne-one", "ne-two-reals", "ff-project", "empty-product",
                     "weights-positive")
    for cid in true_unproved:  # true: never refuted (nor a conflict)
        assert res[f"m:{cid}"].verdict.value in ("UNKNOWN", "NUMERIC_ONLY"), (
            cid, res[f"m:{cid}"].verdict, res[f"m:{cid}"].message)
    for cid, r in res.items():
        if cid.split(":")[1] not in true_unproved:
            assert r.ok, (cid, r.verdict, r.message)


def test_a_leading_minus_before_a_bernstein_polynomial() -> None:
    """``-B_i^n(t)`` is minus the Bernstein polynomial (it was an undeclared ``B``)."""
    text = HEAD + """[[claim]]
id = "minus"
latex = '-B_i^n(t) = -\\binom{n}{i} t^i (1-t)^{n-i}'
[[claim]]
id = "minus-wrong"
latex = '-B_i^n(t) = \\binom{n}{i} t^i (1-t)^{n-i}'
expect = "refuted"
"""
    res = check(text)
    assert res["m:minus"].verdict.value == "PROVED_GENERAL", res["m:minus"].message
    assert res["m:minus-wrong"].ok, res["m:minus-wrong"].message
