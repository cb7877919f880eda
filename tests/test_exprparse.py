"""The formula parser of user claim files: two grammars, one AST, two independent backends."""

from __future__ import annotations

import random
from fractions import Fraction

import mpmath
import pytest
import sympy as sp

from casteljau.numeric import expr as nexpr
from casteljau.runner.lang import exprparse as ep
from casteljau.symbolic.functions import bern, binom

n, i, j = sp.symbols("n i j", integer=True)
t = sp.Symbol("t", real=True)
b = sp.IndexedBase("b")
TABLE = {"n": n, "i": i, "t": t, "b": b}


def sym(text: str) -> sp.Expr:
    return ep.to_sympy(ep.parse_sympy_like(text), TABLE)


def tex(text: str) -> sp.Expr:
    return ep.to_sympy(ep.parse_latex(text), TABLE)


@pytest.mark.parametrize("text, expected", [
    ("1 + 2*3", sp.Integer(7)),
    ("2**3**2", sp.Integer(512)),          # right associative
    ("-t**2", -t**2),                      # unary minus binds weaker than **
    ("t^2", t**2),                         # ^ is a power too
    ("1/2*t", t / 2),
    ("0.25", sp.Rational(1, 4)),
    ("binomial(n, i)", binom(n, i)),
    ("factorial(n)/factorial(i)", sp.factorial(n) / sp.factorial(i)),
    ("n!", sp.factorial(n)),
    ("sqrt(t) + sin(t) + cos(t) + exp(t) + log(t)",
     sp.sqrt(t) + sp.sin(t) + sp.cos(t) + sp.exp(t) + sp.log(t)),
    ("B(i, n, t)", bern(i, n, t)),
    ("b[i] + b[i, n]", b[i] + b[i, n]),
    ("Sum(b[j]*t**j, (j, 0, n))", sp.Sum(b[j] * t**j, (j, 0, n))),
    ("sum(t**j, j, 0, n)", sp.Sum(t**j, (j, 0, n))),
])
def test_sympy_like(text: str, expected: sp.Expr) -> None:
    assert sym(text) == expected


@pytest.mark.parametrize("text, expected", [
    (r"\frac{1}{2} t^{2}", t**2 / 2),
    (r"\binom{n}{i} t^i", binom(n, i) * t**i),
    (r"2 \cdot t \times 3", 6 * t),
    (r"\sqrt{t} + \sin(t) + \cos{t} + \exp\left(t\right) + \ln(t)",
     sp.sqrt(t) + sp.sin(t) + sp.cos(t) + sp.exp(t) + sp.log(t)),
    (r"b_{i+1} + b_0 + b_{i,n}", b[i + 1] + b[0] + b[i, n]),
    (r"\sum_{j=0}^{n} b_j t^j + 1", sp.Sum(b[j] * t**j, (j, 0, n)) + 1),
    (r"-t^2", -t**2),
    (r"\left(1 - t\right)^{n}", (1 - t) ** n),
    (r"n!", sp.factorial(n)),
    (r"2 \sum_{j=0}^{n} t^j", 2 * sp.Sum(t**j, (j, 0, n))),
    (r"\dfrac{1}{n} \sum_{j=0}^{n} t^j b_j + 1", sp.Sum(t**j * b[j], (j, 0, n)) / n + 1),
    (r"-\sum_{j=0}^{n} \sum_{k=0}^{j} t^k", -sp.Sum(sp.Sum(t**sp.Symbol("k", integer=True),
                                                              (sp.Symbol("k", integer=True), 0, j)),
                                                       (j, 0, n))),
    (r"\left[ t \right]^2", t**2),
])
def test_latex(text: str, expected: sp.Expr) -> None:
    assert tex(text) == expected


def test_both_syntaxes_same_formula() -> None:
    a = sym("Sum(binomial(n, j)*t**j*(1-t)**(n-j), (j, 0, n))")
    c = tex(r"\sum_{j=0}^{n} \binom{n}{j} t^j (1-t)^{n-j}")
    assert a == c == sp.Sum(bern(j, n, t), (j, 0, n))
    lhs, rhs = ep.parse_latex_equation(r"\binom{n}{i} = \binom{n-1}{i} + \binom{n-1}{i-1}")
    assert ep.to_sympy(lhs, TABLE) == sym("binomial(n, i)")
    assert ep.to_sympy(rhs, TABLE) == sym("binomial(n-1, i) + binomial(n-1, i-1)")


def test_bernstein_folding() -> None:
    """binom(m, k) x^k (1-x)^(m-k) is read as b_k^m(x) (the zero convention (3.4))."""
    assert sym("binomial(n, i)*t**i*(1-t)**(n-i)") == bern(i, n, t)
    assert sym("t*binomial(n-1, i-1)*t**(i-1)*(1-t)**(n-i)") == t * bern(i - 1, n - 1, t)
    # not a Bernstein polynomial: the exponents do not match, nothing is folded
    assert not sym("binomial(n, i)*t**(i+1)*(1-t)**(n-i)").has(bern)
    assert ep.to_sympy(ep.parse_sympy_like("binomial(n, i)*t**i*(1-t)**(n-i)"), TABLE,
                       fold=False).has(binom)


@pytest.mark.parametrize("text, pos, words", [
    ("__import__('os').system('ls')", 11, "a string"),
    ("t.__class__", 1, "attribute access"),
    ("(lambda: 1)()", 7, "lambda"),
    ("lambda x: x", 7, "unexpected"),
    ("eval('1')", 5, "a string"),
    ("eval(t)", 0, "unknown function 'eval'"),
    ("exec(t)", 0, "unknown function 'exec'"),
    ("getattr(t, n)", 0, "unknown function 'getattr'"),
    ("_t + 1", 0, "not allowed"),
    ("t__x", 0, "not allowed"),
    ("t +", 3, "unexpected end"),
    ("(t", 2, "unexpected end"),
    ("1, 2", 1, "unexpected"),
    ("t; 1", 1, "a statement"),
    ("x = 1", 2, "assignment"),
    ("sin(t, t)", 0, "takes 1 argument"),
    ("Sum(t, j)", 0, "Sum takes"),
])
def test_rejected_sympy_like(text: str, pos: int, words: str) -> None:
    with pytest.raises(ep.ParseError) as info:
        ep.parse_sympy_like(text)
    assert words in info.value.message
    assert info.value.pos == pos


@pytest.mark.parametrize("text", [r"\input{/etc/passwd}", r"\def\x{1}", r"t^", r"\frac{1}",
                                  r"\sum_{j=0} t", "t.real", "'a'"])
def test_rejected_latex(text: str) -> None:
    with pytest.raises(ep.ParseError):
        ep.parse_latex(text)


def test_no_eval_no_sympify(monkeypatch: pytest.MonkeyPatch) -> None:
    """Parsing and translating never hands the text to SymPy's string parser or eval."""
    import builtins

    import sympy.parsing.sympy_parser as spp

    def boom(*a, **k):
        raise AssertionError("the text reached eval / parse_expr")

    monkeypatch.setattr(spp, "parse_expr", boom)
    monkeypatch.setattr(builtins, "eval", boom)
    monkeypatch.setattr(builtins, "exec", boom)
    assert sym("binomial(n, i)*t**i + b[0]") == binom(n, i) * t**i + b[0]
    assert tex(r"\frac{t}{2}") == t / 2


def test_free_names_and_sum_variables() -> None:
    ast = ep.parse_latex(r"\sum_{j=0}^{n} b_{i+j} t^j")
    assert [s.name for s in ep.free_names(ast)] == ["n", "b", "i", "t"]
    assert [s.name for s in ep.sum_vars(ast)] == ["j"]
    assert ep.index_names(ast) == {"b"}
    with pytest.raises(ep.ParseError, match="undeclared symbol 'x'"):
        ep.to_sympy(ep.parse_sympy_like("t + x"), TABLE)


# -- the numeric backend ----------------------------------------------------------------------
FORMULAS = [
    "binomial(n, i)*t**i*(1-t)**(n-i)",
    "(1-t)*binomial(n-1, i)*t**i*(1-t)**(n-1-i) + t*binomial(n-1, i-1)*t**(i-1)*(1-t)**(n-i)",
    "Sum(binomial(n, j)*t**j*(1-t)**(n-j), (j, 0, n))",
    "factorial(n)/(factorial(i)*factorial(n-i)) + sqrt(t)*exp(t) - 3/7*t**2",
    "B(i, n, t) + sin(t)*cos(t) + log(1 + t)",
]


@pytest.mark.parametrize("text", FORMULAS)
def test_backends_agree(text: str) -> None:
    """The SymPy translation and the mpmath evaluator (independent code) give the same values."""
    from casteljau.symbolic.functions import unfold

    ast = ep.parse_sympy_like(text)
    expr = ep.to_sympy(ast, TABLE)
    rng = random.Random(7)
    with mpmath.workdps(30):
        for _ in range(12):
            nv = rng.randint(1, 6)
            iv = rng.randint(0, nv)
            tv = Fraction(rng.randint(1, 96), 97)
            num = nexpr.evaluate(ast, {"n": nv, "i": iv, "t": mpmath.mpf(tv.numerator) / tv.denominator})
            exact = unfold(expr.subs({n: nv, i: iv}).doit()).subs(t, sp.Rational(tv.numerator,
                                                                                 tv.denominator))
            assert abs(num - sp.N(exact, 30)) < mpmath.mpf(10) ** -25


def test_numeric_convention_and_points() -> None:
    """An exact zero binomial annihilates an undefined factor; 0**(-1) alone is undefined."""
    ast = ep.parse_sympy_like("t*binomial(n-1, i-1)*t**(i-1)")
    assert nexpr.evaluate(ast, {"n": 1, "i": 0, "t": mpmath.mpf(0)}) == 0
    with pytest.raises(nexpr.Undefined):
        nexpr.evaluate(ep.parse_sympy_like("t**(i-1)"), {"i": 0, "t": mpmath.mpf(0)})
    fam = nexpr.PointFamily("seed", 2)
    val = nexpr.evaluate(ep.parse_sympy_like("2*b[0] - b[0] + 0*b[1]"), {}, fam)
    assert val == fam("b", (0,))
    with pytest.raises(TypeError):
        nexpr.evaluate(ep.parse_sympy_like("b[0]*b[1]"), {}, fam)
