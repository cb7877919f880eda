"""The lecturer's language: derivatives, integrals, cases, products, relations, substitution and
the CAGD vocabulary in a claim file, in both syntaxes; the five lecture files of ``examples/``.

Each construct is read into the AST by the grammar (never ``eval``), proved through the kernel
from its SymPy side and cross-checked by the independent mpmath evaluator; a false statement
written with it is never PROVED, and a misuse is one ``FILE:LINE:COLUMN`` line.
"""

from __future__ import annotations

from fractions import Fraction
from pathlib import Path

import mpmath
import pytest

from casteljau.numeric import expr as nexpr
from casteljau.runner.api import check_document
from casteljau.runner.engine import Config
from casteljau.runner.lang import exprparse as ep
from casteljau.runner.lang import userclaims as uc
from casteljau.runner.lang import vocabulary as voc

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"
CFG = Config(max_n=8, digits=30)
PROVED = ("PROVED_GENERAL", "PROVED_FIXED")

HEAD = """[document]
key = "m"
[symbols]
t = { type = "real", min = "0", max = "1" }
u = { type = "real" }
v = { type = "real" }
n = { type = "integer", min = "1" }
i = { type = "integer", min = "0", max = "n" }
j = { type = "integer", min = "0", max = "n" }
k = { type = "integer", min = "0" }
b = { type = "points", dim = 2 }
"""


def run(body: str, head: str = HEAD) -> dict[str, object]:
    doc = uc.loads(head + body, "x.claims.toml")
    return {r.id.split(":", 1)[1]: r for r in check_document(doc, CFG)}


def claim(cid: str, **fields: str) -> str:
    lines = [f'[[claim]]\nid = "{cid}"']
    for key, value in fields.items():
        lines.append(f"{key} = '{value}'")
    return "\n".join(lines) + "\n"


# -- the two syntaxes read the same ----------------------------------------------------------
SAME = [
    ("diff(t**2, t)", r"\frac{d}{dt} t^2"),
    ("diff(t**3, t, 2)", r"\frac{d^2}{dt^2} t^3"),
    ("diff(t**n, (t, k))", r"\frac{d^k}{dt^k} t^n"),
    ("diff(u**2*v, u, v)", r"\frac{\partial^2}{\partial u \, \partial v} u^2 v"),
    ("Integral(t**2, (t, 0, 1))", r"\int_0^1 t^2 \, dt"),
    ("Integral(B(i, n, t), (t, 0, 1))", r"\int_{0}^{1} B_i^n(t) \,\mathrm{d}t"),
    ("Product(j, (j, 1, n))", r"\prod_{j=1}^{n} j"),
    ("KroneckerDelta(i, j)", r"\delta_{ij}"),
    ("KroneckerDelta(i, j + 1)", r"\delta_{i,j+1}"),
    ("Piecewise((1, i == 0), (0, True))",
     r"\begin{cases} 1 & \text{if } i = 0 \\ 0 & \text{otherwise} \end{cases}"),
    ("subs(t**2, t, 0)", r"\left. t^2 \right|_{t=0}"),
    ("bezier(b, n, t)", r"\operatorname{bezier}(b, n, t)"),
    ("1/2", r"\frac12"),
    ("1/n", r"\frac1n"),
    # common notations of lecture notes
    ("binomial(n, i)*t**i", r"{n \choose i} t^i"),
    ("binomial(n, i)", r"\dbinom{n}{i}"),
    ("b[j] + b[j + 1]", r"\mathbf{b}_j + \vec{b}_{j+1}"),
    ("Sum(B(j, n, t), (j, 0, n))", r"\sum\limits_{j=0}^{n} \displaystyle B_{j,n}(t)"),
    ("(t + 1)*2", r"\Big( t + 1 \Big) \qquad 2"),
    ("Rational(1, 2)*t", r"\tfrac{1}{2} t"),
    ("B(i, n, t)", r"B^n_i(t)"),
    ("B(i, n, t)", r"\mathrm{B}_i^n(t)"),
    ("binomial(n, i)", r"\binom n i"),
    ("b[j] + b[0]", r"\mathbf b_j + \vec b_0"),
    ("diff(t**2, t)", r"\frac{\mathrm d}{\mathrm dt} t^2"),
    ("subs(diff(B(i, n, t), t), t, 0)", r"\frac{d}{dt} B_i^n(t)\Big|_{t=0}"),
    ("subs(t**2, t, 1)", r"\left. t^2 \right\vert_{t=1}"),
    ("Piecewise((1, i == 0), (0, True))",
     r"\begin{cases} 1, & i = 0, \\ 0, & \text{otherwise}. \end{cases}"),
    ("Piecewise((1, i == 0), (0, True))",
     r"\begin{cases} 1 & \text{for } i = 0 \\ 0 & \text{else} \end{cases}"),
]


@pytest.mark.parametrize(("sympy_like", "latex"), SAME)
def test_both_syntaxes_read_the_same(sympy_like: str, latex: str) -> None:
    def norm(text: str, latex: bool) -> str:
        ast = ep.parse_latex(text) if latex else ep.parse_sympy_like(text)
        return ep.show(voc.resolve(ast, lambda name: name in ("n", "i", "j", "k")))

    assert norm(sympy_like, False) == norm(latex, True)


def test_tex_reads_one_token_after_a_script() -> None:
    for text, shown in ((r"t^21", "'21' here reads as {2} followed by 1"),
                        (r"x_12", "'12' here reads as {1} followed by 2")):
        with pytest.raises(ep.ParseError) as info:
            ep.parse_latex(text)
        assert shown in info.value.message and "{" + text[2:] + "}" in info.value.message
    assert ep.parse_latex(r"t^{21}").show() == "t ** 21"
    assert ep.parse_latex(r"t^2 1").show() == "t ** 2 * 1"


# -- verdicts: every construct, a true statement and a false one ------------------------------
TRUE_AND_FALSE = [
    # (id, true claim fields, false claim fields)
    ("derivative", dict(latex=r"\frac{d}{dt} B_i^n(t) = n (B_{i-1}^{n-1}(t) - B_i^{n-1}(t))"),
     dict(latex=r"\frac{d}{dt} B_i^n(t) = n (B_{i-1}^{n-1}(t) + B_i^{n-1}(t))")),
    ("partial", dict(lhs="diff(u**2*v**3, u, v)", rhs="6*u*v**2"),
     dict(lhs="diff(u**2*v**3, u, v)", rhs="6*u*v**3")),
    ("hodograph", dict(lhs="diff(bezier(b, n, t), t)", rhs="hodograph(b, n, t)"),
     dict(lhs="diff(bezier(b, n, t), t)", rhs="(n - 1)*Sum((b[j+1] - b[j])*B(j, n-1, t), (j, 0, n-1))")),
    ("integral", dict(latex=r"\int_0^1 B_i^n(t) \, dt = \frac{1}{n+1}"),
     dict(latex=r"\int_0^1 B_i^n(t) \, dt = \frac{1}{n}")),
    ("integral-curve", dict(lhs="Integral(bezier(b, n, t), (t, 0, 1))",
                            rhs="Sum(b[j], (j, 0, n))/(n + 1)"),
     dict(lhs="Integral(bezier(b, n, t), (t, 0, 1))", rhs="Sum(b[j], (j, 0, n))/n")),
    ("beta", dict(lhs="Integral(t*B(i, n, t), (t, 0, 1))", rhs="(i + 1)/((n + 1)*(n + 2))"),
     dict(lhs="Integral(t*B(i, n, t), (t, 0, 1))", rhs="(i + 1)/((n + 1)**2)")),
    ("delta", dict(lhs="Sum(KroneckerDelta(i, j)*b[j], (j, 0, n))", rhs="b[i]"),
     dict(lhs="Sum(KroneckerDelta(i, j)*b[j], (j, 0, n))", rhs="b[n - i]")),
    ("cases", dict(lhs="Piecewise((1/i, i != 0), (0, True))*i", rhs="1 - KroneckerDelta(i, 0)"),
     dict(lhs="Piecewise((1/i, i != 0), (0, True))*i", rhs="1")),
    ("tangent", dict(lhs="subs(diff(bezier(b, n, t), t), t, 0)", rhs="n*(b[1] - b[0])"),
     dict(lhs="subs(diff(bezier(b, n, t), t), t, 0)", rhs="n*(b[1] - b[0]) + b[0]")),
    # k <= n: with k > n the blossom would have n - k < 0 arguments v, and is undefined
    ("blossom", dict(lhs="blossom(b, n, (u, k), (v, n - k))",
                     rhs="Sum(casteljau(b, k, j, u)*B(j, n - k, v), (j, 0, n - k))",
                     assume="k <= n"),
     dict(lhs="blossom(b, n, (u, k), (v, n - k))",
          rhs="Sum(casteljau(b, k, j, v)*B(j, n - k, u), (j, 0, n - k))", assume="k <= n")),
    ("relation", dict(latex=r"B_i^n(t) \ge 0"), dict(latex=r"B_i^n(t) > 0")),
    ("beta-product", dict(lhs="Integral(B(i, n, t)*B(j, n, t), (t, 0, 1))",
                          rhs="binomial(n, i)*binomial(n, j)/((2*n + 1)*binomial(2*n, i + j))"),
     dict(lhs="Integral(B(i, n, t)*B(j, n, t), (t, 0, 1))",
          rhs="binomial(n, i)*binomial(n, j)/((2*n)*binomial(2*n, i + j))")),
    ("relation-square", dict(latex=r"t (1 - t) \le \frac14"),
     dict(latex=r"(t - \frac{7}{23})^2 \ge \frac{1}{10^6}")),
    ("relation-unit", dict(lhs="t**2 + 1", relation="!=", rhs="0"),
     dict(lhs="t*(1 - t)", relation="<", rhs="1/4")),
    ("product", dict(lhs="Product(j, (j, 1, n))", rhs="factorial(n)"),
     dict(lhs="Product(j, (j, 1, n))", rhs="factorial(n + 1)")),
    ("rising", dict(lhs="rf(n, k)", rhs="factorial(n + k - 1)/factorial(n - 1)"),
     dict(lhs="rf(n, k)", rhs="factorial(n + k)/factorial(n)")),
]


@pytest.fixture(scope="module")
def verdicts() -> dict[str, object]:
    """Every true and every false claim of the table, checked once."""
    return run("".join(claim(f"{c}-true", **t) + claim(f"{c}-false", **f)
                       for c, t, f in TRUE_AND_FALSE))


@pytest.mark.parametrize("cid", [c[0] for c in TRUE_AND_FALSE])
def test_true_proved_false_refuted(cid: str, verdicts: dict) -> None:
    assert verdicts[f"{cid}-true"].verdict.value in PROVED, verdicts[f"{cid}-true"].message
    assert verdicts[f"{cid}-false"].verdict.value == "REFUTED", verdicts[f"{cid}-false"].message


INDEX_GENERAL = ["derivative", "partial", "hodograph", "integral", "integral-curve", "beta", "delta",
                 "cases", "tangent", "blossom", "relation", "beta-product", "relation-square"]


def test_index_general_constructs_are_proved_for_all_n(verdicts: dict) -> None:
    assert {c: verdicts[f"{c}-true"].verdict.value for c in INDEX_GENERAL} == dict.fromkeys(
        INDEX_GENERAL, "PROVED_GENERAL")


NEVER_PROVED = [
    # undefined at t = 0, i = 0 (0 * 0**-1): never 0
    dict(lhs="diff(t**i, t)", rhs="i*t**(i - 1)"),
    # a pole the evaluating constructor would cancel
    dict(latex=r"\frac{t}{t} \le 1"),
    # no case applies at i >= 0
    dict(lhs="Piecewise((1, i < 0))", rhs="0"),
    # the integral over [0, 2] is not 1/(n+1)
    dict(lhs="Integral(B(i, n, t), (t, 0, 2))", rhs="1/(n + 1)"),
    # a false derivative of symbolic order
    dict(lhs="diff(t**(k + 2), t, k)", rhs="factorial(k + 2)*t**2"),
    # strict where the sides touch (t = 1/2)
    dict(latex=r"t (1 - t) < \frac{1}{4}"),
]


def test_false_or_undefined_never_proved() -> None:
    res = run("".join(claim(f"c{k}", **fields) for k, fields in enumerate(NEVER_PROVED)))
    for r in res.values():
        assert r.verdict.value not in PROVED, r.message


def test_kernel_decides_the_new_constructs(verdicts: dict) -> None:
    """A PROVED verdict of each construct rests on a kernel judgement."""
    for c, _, _ in TRUE_AND_FALSE:
        assert verdicts[f"{c}-true"].record.get("kernel_checked"), c


def test_rational_curve_with_weights() -> None:
    """Weights are positive: the kernel may divide by sum w_j B_j^n(t) on [0, 1]."""
    head = HEAD + 'w = { type = "weights" }\n'
    rat = "Sum(w[j]*b[j]*B(j, n, t), (j, 0, n))/Sum(w[j]*B(j, n, t), (j, 0, n))"
    res = run(claim("start", lhs=f"subs({rat}, t, 0)", rhs="b[0]")
              + claim("wrong", lhs=f"subs({rat}, t, 0)", rhs="b[1]")
              + claim("unit", lhs=rat, rhs="bezier(b, n, t)")
              + claim("latex", latex=r"\left. \frac{\sum_{j=0}^{n} w_j b_j B_j^n(t)}{\sum_{j=0}^{n} "
                      r"w_j B_j^n(t)} \right|_{t=1} = b_n"), head)
    assert res["start"].verdict.value in PROVED and res["latex"].verdict.value in PROVED
    assert res["wrong"].verdict.value == res["unit"].verdict.value == "REFUTED"
    with pytest.raises(uc.ClaimFileError, match="weights are positive reals, without bounds"):
        uc.loads(HEAD + 'w = { type = "weights", min = "1" }\n', "x.claims.toml")


def test_certificates_recheck_from_json(verdicts: dict) -> None:
    """Each record's certificate (integrals, cases, substitutions ...), through JSON, is accepted
    by the kernel alone again; a tampered statement is not."""
    import json

    from casteljau.kernel.recheck import recheck

    records = [json.loads(json.dumps(r.record, default=str)) for r in verdicts.values()]
    lines, count = recheck(records)
    assert lines == [] and count >= len(TRUE_AND_FALSE)
    rec = json.loads(json.dumps(verdicts["integral-true"].record, default=str))
    rhs = rec["kernel"]["statement"]["rhs"]  # 1/(n+1) -> 1/(n+2)
    assert rhs[0] == "pow" and rhs[1][0] == "add"
    rhs[1][1][1] = ["num", {"q": "2"}]
    lines, _ = recheck([rec])
    assert len(lines) == 1 and "integral" in lines[0]


# -- the numeric back end on its own ------------------------------------------------------------
def test_numeric_derivative_and_integral() -> None:
    t = ep.Sym("t")
    cube = ep.Pow(t, ep.Num(Fraction(3)))
    with mpmath.workdps(30):
        d2 = nexpr.evaluate(ep.Diff(cube, ((t, ep.Num(Fraction(2))),)), {"t": mpmath.mpf("0.5")})
        assert abs(d2 - 3) < mpmath.mpf(10) ** -25
        q = nexpr.evaluate(ep.Integral(cube, t, ep.Num(Fraction(0)), ep.Num(Fraction(1))), {})
        assert abs(q - mpmath.mpf(1) / 4) < mpmath.mpf(10) ** -25
        pw = ep.Piecewise(((ep.Num(Fraction(1)), ep.Rel(t, "<", ep.Num(Fraction(1, 2)))),
                           (ep.Num(Fraction(2)), None)))
        assert nexpr.evaluate(pw, {"t": mpmath.mpf("0.75")}) == 2
        with pytest.raises(nexpr.Undefined):
            nexpr.evaluate(ep.Piecewise(((ep.Num(Fraction(1)), ep.Rel(t, "<", ep.Num(Fraction(0)))),)),
                           {"t": mpmath.mpf("0.75")})


# -- misuse: one FILE:LINE:COLUMN line -----------------------------------------------------------
ERRORS = [
    (claim("a", latex=r"\frac{d}{dt} t^2 = 2t"), 'd = { type = "real" }\n',
     "ambiguous 'd': with the symbol d declared (real) this reads as the derivative d/dt or the "
     "fraction d/(d*t)"),
    (claim("a", lhs="diff(t**2, n)", rhs="0"), "", "a derivative needs a real variable, but 'n' "
                                                   "is declared integer"),
    (claim("a", lhs="Integral(t, (x, 0, 1))", rhs="0"), "",
     "an integral needs a real variable, but 'x' is not declared"),
    (claim("a", lhs="Integral(t, (t, 0, t))", rhs="0"), "",
     "an integration bound uses the variable 't' of its own integral"),
    (claim("a", lhs="blossom(b, n, (u, k), (v, n))", rhs="b[0]"), "",
     "blossom(b, n, ...) takes arguments whose multiplicities add up to n, not k + n"),
    (claim("a", lhs="binomial(t, 2)", rhs="0"), "", "an argument of binomial must be an integer"),
    (claim("a", latex=r"t^21 = 1"), "", "'21' here reads as {2} followed by 1"),
    (claim("a", latex=r"\int_0^1 t^2 = 1"), "", "ends with its differential"),
    (claim("a", lhs="b[0]", relation="<=", rhs="b[1]"), "", "a relation <= between points"),
    (claim("a", lhs="Sum(t, (j, 0, n < 1))", rhs="0"), "", "a condition is only allowed in a case"),
    (claim("a", lhs="t", relation="=<", rhs="1"), "", "bad relation '=<'"),
    (claim("a", latex=r"\frac{d}{dt^2} t = 1"), "", "the orders of the derivative operator do not add up"),
    (claim("a", lhs="bezier(b, n, t)", rhs="1"), "", "the left side is a point and the right side a number"),
    (claim("a", lhs="b[0]*b[1]", rhs="b[1]*b[0]"), "", "a product of two points"),
    (claim("a", lhs="sqrt(b[0])", rhs="b[0]"), "", "a point inside sqrt"),
]


@pytest.mark.parametrize(("body", "extra", "message"), ERRORS, ids=[str(i) for i in range(len(ERRORS))])
def test_misuse_is_one_located_line(body: str, extra: str, message: str) -> None:
    with pytest.raises(uc.ClaimFileError) as info:
        uc.loads(HEAD + extra + body, "x.claims.toml")
    text = str(info.value)
    assert text.startswith("x.claims.toml:") and text.count(":") >= 3, text
    assert message in text, text
    assert "\n" not in text


# -- the lecture files ----------------------------------------------------------------------------
LECTURES = sorted(EXAMPLES.glob("[1-5]-*.claims.toml"))
#: the claims of the lecture files proved only for fixed degrees (the reason: a composition
#: B(j, n, c t); a trinomial sum, whose inner range grows with n too), or numeric only
FIXED = {"elevation-subdivision:subdivision-left", "elevation-subdivision:subdivision-right",
         "triangular-patches:unity"}
NUMERIC = {"triangular-patches:nonnegative"}


def test_five_lecture_files() -> None:
    assert [p.name.split("-", 1)[0] for p in LECTURES] == ["1", "2", "3", "4", "5"]
    for path in LECTURES:
        text = path.read_text()
        assert text.startswith("# Lecture "), path.name  # a short header
        doc = uc.load(path)
        for r in check_document(doc, CFG):
            want = ("NUMERIC_ONLY" if r.id in NUMERIC else "PROVED_FIXED" if r.id in FIXED
                    else "PROVED_GENERAL")
            assert (r.verdict.value, r.ok) == (want, True), (r.id, r.message)


@pytest.mark.parametrize("path", sorted((EXAMPLES / "broken").glob("*.claims.toml")),
                         ids=lambda p: p.name)
def test_broken_lecture_fails_exactly_its_step(path: Path) -> None:
    doc = uc.load(path)
    res = check_document(doc, CFG)
    bad = [r for r in res if not r.ok]
    assert len(bad) == 1, [(r.id, r.verdict.value) for r in res]
    (r,) = bad
    assert r.verdict.value == "REFUTED"
    a, b = r.record["step"]
    assert f"step {a} -> {b}: REFUTED" in r.message and "counterexample" in r.message
    assert f"step {a} -> {b}" in path.read_text().split("\n", 3)[2]  # the header names it
