r"""Parsing a user's formulas without ``eval``: two lark grammars, a neutral AST, a SymPy backend.

A user's claim file (:mod:`casteljau.runner.lang.userclaims`) holds formulas as text, in a
SymPy-like syntax (``binomial(n, i)*t**i*(1-t)**(n-i)``, ``Sum(b[j]*t**j, (j, 0, n))``) or in a
LaTeX subset (``\binom{n}{j} t^j (1-t)^{n-j}``, ``\sum_{j=0}^{n}``, ``\frac``, ``\cdot``,
``\sqrt``, ``b_{i+j}``).  The text is never given to ``eval``, ``exec``, ``sympify`` or
``parse_expr``: a grammar (lark, LALR) builds the small AST below, and function names come
from an allow-list.  Anything else -- strings, attribute access, lambdas, dunder names,
unknown functions -- is a :class:`ParseError` with the offset of the offending character.

Two independent backends read the AST: :func:`to_sympy` here (for the symbolic proof and the
exact check; control points become ``IndexedBase`` entries, sums ``sp.Sum``, binomials the
project's zero-convention :class:`~casteljau.symbolic.functions.binom`), and the mpmath
evaluator :mod:`casteljau.numeric.expr` (the numeric cross-check), which shares no code with
this module.

Convention (jaklic2013 (3.4)): a product ``binom(m, k) * x**k * (1 - x)**(m - k)`` is read as the
Bernstein polynomial ``bern(k, m, x)`` (:func:`fold_bernstein`): equal to the product where
``0 <= k <= m``, and ``0`` outside (where the product is ``0`` times a power that may have a
negative exponent at ``x = 0`` or ``x = 1``).  The numeric evaluator implements the same
convention independently (an exact zero binomial annihilates its product).

>>> parse_sympy_like("binomial(n, i)*t**i").show()
'binomial(n, i) * t ** i'
>>> parse_latex(r"\sum_{j=0}^{n} \binom{n}{j} t^j").show()
'Sum(binomial(n, j) * t ** j, j, 0, n)'
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from fractions import Fraction
from functools import cache
from typing import Any

import lark
import sympy as sp

from casteljau.symbolic.functions import bern, binom

__all__ = [
    "ParseError", "Num", "Sym", "Add", "Mul", "Div", "Neg", "Pow", "Call", "Index", "Sum",
    "Product", "Diff", "Integral", "Rel", "Piecewise", "At", "rebuild", "flat_mul",
    "FUNCTIONS", "parse_sympy_like", "parse_latex", "parse_latex_equation", "parse_any",
    "free_names", "index_names", "to_sympy", "fold_bernstein", "integer_slots", "non_integer",
]

#: the allow-list: name in the text -> (canonical name, number of arguments)
FUNCTIONS: dict[str, tuple[str, int]] = {
    "binomial": ("binomial", 2), "binom": ("binomial", 2), "factorial": ("factorial", 1),
    "sqrt": ("sqrt", 1), "sin": ("sin", 1), "cos": ("cos", 1), "exp": ("exp", 1),
    "log": ("log", 1), "ln": ("log", 1), "B": ("bernstein", 3),
    "KroneckerDelta": ("delta", 2), "delta": ("delta", 2), "rf": ("rf", 2),
    "RisingFactorial": ("rf", 2), "ff": ("ff", 2), "FallingFactorial": ("ff", 2),
    # the CAGD vocabulary (:func:`expand_vocabulary`): b a family of points
    "bezier": ("bezier", 3), "casteljau": ("casteljau", 4), "hodograph": ("hodograph", 3),
    "elevate": ("elevate", 3), "Btri": ("Btri", 6),
}
#: calls with a bound variable or a variable list, read by their own rules
SPECIAL = {"Sum": "Sum", "sum": "Sum", "Product": "Product", "product": "Product",
           "diff": "diff", "Derivative": "diff", "Integral": "Integral",
           "integrate": "Integral", "blossom": "blossom", "subs": "subs", "Subs": "subs"}
GREEK = ("alpha", "beta", "gamma", "delta", "lambda", "mu", "nu", "xi", "rho", "sigma", "tau",
         "phi", "psi", "omega", "theta", "eta", "zeta", "kappa", "epsilon")


class ParseError(ValueError):
    """An unparsable formula; ``pos`` is the 0-based offset in the text."""

    def __init__(self, message: str, pos: int = 0) -> None:
        super().__init__(message)
        self.message = message
        self.pos = pos


# -- the neutral AST -------------------------------------------------------------------------
@dataclass(frozen=True)
class Num:
    value: Fraction
    pos: int = field(default=0, compare=False)


@dataclass(frozen=True)
class Sym:
    name: str
    pos: int = field(default=0, compare=False)


@dataclass(frozen=True)
class Add:
    terms: tuple[Any, ...]


@dataclass(frozen=True)
class Mul:
    factors: tuple[Any, ...]


@dataclass(frozen=True)
class Div:
    num: Any
    den: Any


@dataclass(frozen=True)
class Neg:
    arg: Any


@dataclass(frozen=True)
class Pow:
    base: Any
    exp: Any
    #: LaTeX ``(x)^e``: the base written in parentheses (``B_i^n(t)^2`` is ``(B_i^n(t))^2``)
    paren: bool = field(default=False, compare=False)


@dataclass(frozen=True)
class Call:
    name: str
    args: tuple[Any, ...]


@dataclass(frozen=True)
class Index:
    base: Sym
    subscripts: tuple[Any, ...]


@dataclass(frozen=True)
class Sum:
    body: Any
    var: Sym
    lo: Any
    hi: Any


@dataclass(frozen=True)
class Product:
    """``prod_{var = lo}^{hi} body`` (an empty product is 1)."""

    body: Any
    var: Sym
    lo: Any
    hi: Any


@dataclass(frozen=True)
class At:
    """``body`` with the real symbol ``var`` replaced by ``value`` (``f(t)|_{t=a}``)."""

    body: Any
    var: Sym
    value: Any


@dataclass(frozen=True)
class Rel:
    """A condition ``lhs op rhs`` (``op`` one of ``= != <= < >= >``)."""

    lhs: Any
    op: str
    rhs: Any


@dataclass(frozen=True)
class Piecewise:
    """Cases ``(value, condition)``, the first whose condition holds; ``None``: otherwise.
    Where no case applies the value is undefined."""

    cases: tuple[tuple[Any, Any], ...]


@dataclass(frozen=True)
class Diff:
    """A derivative of ``body``: ``wrt`` holds ``(variable, order)`` pairs, outermost last.
    Before :func:`resolve` an order may be ``None`` (``diff(f, u, v)``: ``v`` is a second
    variable or the order of ``u``, which the declarations decide); ``dpos`` is the offset of a
    plain ``d`` of a LaTeX ``\\frac{d}{dt}`` (ambiguous where ``d`` is a declared symbol)."""

    body: Any
    wrt: tuple[tuple[Any, Any], ...]
    dpos: int | None = field(default=None, compare=False)


@dataclass(frozen=True)
class Integral:
    """``int_{lo}^{hi} body d var`` (a definite integral over a declared real symbol)."""

    body: Any
    var: Sym
    lo: Any
    hi: Any
    dpos: int | None = field(default=None, compare=False)


def show(node: Any) -> str:
    """A plain text of the AST (SymPy-like, for messages and tests)."""
    match node:
        case Num(value=v):
            return str(v)
        case Sym(name=s):
            return s
        case Add(terms=ts):
            return "(" + " + ".join(map(show, ts)) + ")" if len(ts) > 1 else show(ts[0])
        case Mul(factors=fs):
            return " * ".join(_paren(f) for f in fs)
        case Div(num=a, den=b):
            return f"{_paren(a)} / {_paren(b)}"
        case Neg(arg=a):
            return f"-{_paren(a)}"
        case Pow(base=a, exp=e):
            return f"{_paren(a)} ** {_paren(e)}"
        case Call(name=f, args=args):
            return f"{f}(" + ", ".join(map(show, args)) + ")"
        case Index(base=b, subscripts=ss):
            return f"{b.name}[" + ", ".join(map(show, ss)) + "]"
        case Sum(body=body, var=v, lo=lo, hi=hi):
            return f"Sum({show(body)}, {v.name}, {show(lo)}, {show(hi)})"
        case Product(body=body, var=v, lo=lo, hi=hi):
            return f"Product({show(body)}, {v.name}, {show(lo)}, {show(hi)})"
        case Diff(body=body, wrt=wrt):
            return "diff(" + ", ".join([show(body), *(
                show(v) if o is None or o == Num(Fraction(1)) else f"({show(v)}, {show(o)})"
                for v, o in wrt)]) + ")"
        case Integral(body=body, var=v, lo=lo, hi=hi):
            return f"Integral({show(body)}, ({v.name}, {show(lo)}, {show(hi)}))"
        case Rel(lhs=a, op=op, rhs=b):
            return f"{show(a)} {'==' if op == '=' else op} {show(b)}"
        case At(body=body, var=v, value=a):
            return f"subs({show(body)}, {v.name}, {show(a)})"
        case Piecewise(cases=cs):
            return "Piecewise(" + ", ".join(f"({show(v)}, {'True' if c is None else show(c)})"
                                            for v, c in cs) + ")"
    raise TypeError(f"not an AST node: {node!r}")


def _paren(node: Any) -> str:
    text = show(node)
    return f"({text})" if isinstance(node, (Add, Neg, Div)) and not text.startswith("(") else text


for _cls in (Num, Sym, Add, Mul, Div, Neg, Pow, Call, Index, Sum, Product, Diff, Integral, Rel,
             Piecewise, At):
    _cls.show = show  # type: ignore[attr-defined]


# -- grammars ---------------------------------------------------------------------------------
SYMPY_GRAMMAR = r"""
?start: expr
?expr: term
     | expr "+" term            -> add
     | expr "-" term            -> sub
?term: unary
     | term "*" unary           -> mul
     | term "/" unary           -> div
?unary: power
      | "-" unary               -> neg
      | "+" unary
?power: postfix
      | postfix POWOP unary     -> pow
?postfix: atom
        | postfix "[" expr ("," expr)* "]"   -> index
        | postfix "!"           -> fact
?atom: NUMBER                   -> num
     | NAME                     -> sym
     | NAME "(" arglist ")"     -> call
     | "(" expr ")"
     | "(" titem ("," titem)+ ")" -> tuple
?titem: expr
      | expr RELOP expr         -> rel
arglist: expr ("," expr)*
POWOP: "**" | "^"
RELOP: "==" | "!=" | "<=" | ">=" | "<" | ">"
NAME: /[A-Za-z_][A-Za-z0-9_]*/
NUMBER: /[0-9]+(\.[0-9]+)?/
%ignore /[ \t\r\n]+/
"""

#: ``\frac{d}{dt}``, ``\frac{d^2}{dt^2}``, ``\frac{\partial^2}{\partial u \partial v}``, with
#: ``d``, ``\mathrm{d}`` or ``\partial``: one token, read by :func:`_derivative_operator`
_D = r"(?:\\mathrm\s*\{d\}|\\mathrm\s*d|\\partial|d)"
_ORD = r"(?:\^\s*(?:\{[^{}]*\}|[0-9A-Za-z]))"
DOP_RE = (r"\\[dt]?frac\s*\{\s*" + _D + r"\s*" + _ORD + r"?\s*\}\s*\{\s*(?:" + _D
          + r"\s*[A-Za-z]\s*" + _ORD + r"?(?:\s|\\[,;!])*)+\}")

#: spacing and sizing commands, read as nothing
_IGNORE = (r"[ \t\r\n]+|\\[,;! ]|\\(?:quad|qquad|limits|nolimits|displaystyle|textstyle"
           r"|[bB]igg?[lr]?)(?![A-Za-z])")

LATEX_GRAMMAR = r"""
?start: expr
equation: expr REL expr
?expr: term
     | expr "+" term            -> add
     | expr "-" term            -> sub
     | expr BAR "_" "{" LETTER "=" expr "}" -> at_post
?term: signed
     | term MULOP signed        -> mul
     | term "/" signed          -> div
     | term factor              -> mul
     | term bigsum              -> mul
     | term bigprod             -> mul
     | term bigint              -> mul
     | term dop                 -> mul
?signed: factor
       | "-" signed             -> neg
       | "+" signed
       | bigsum
       | bigprod
       | bigint
       | dop
bigsum: SUM "_" "{" LETTER "=" expr "}" "^" script term
bigprod: PROD "_" "{" LETTER "=" expr "}" "^" script term
bigint: INT "_" script "^" script term
dop: DOP term
?factor: base
       | base "^" script        -> pow
       | base "!"               -> fact
       | LETTER "_" script      -> index
       | LETTER "_" script "^" script -> index_pow
       | base "^" script "_" script -> pow_index
       | GREEK "_" script       -> greek_index
?base: NUMBER                   -> num
     | MATHRMD                  -> dmark
     | LEFTDOT expr RIGHTBAR "_" "{" LETTER "=" expr "}" -> at
     | BEGINCASES caserow (ROWSEP caserow)* ROWSEP? ENDCASES -> cases
     | LETTER                   -> sym
     | GREEK                    -> greek
     | "(" expr ")"
     | "\\left(" expr "\\right)"
     | "[" expr "]"
     | "\\left[" expr "\\right]"
     | "{" expr "}"
     | "{" expr CHOOSE expr "}" -> choose
     | FRAC farg farg           -> frac
     | FRAC2                    -> frac2
     | BINOM farg farg          -> binom
     | "\\sqrt" "{" expr "}"    -> sqrt
     | FUNC "(" expr ")"        -> func
     | OPNAME "(" titem ("," titem)* ")" -> opcall
     | FUNC "\\left(" expr "\\right)" -> func
     | FUNC "{" expr "}"        -> func
?script: "{" expr ("," expr)* "}" -> group
       | LETTER                 -> sym
       | NUMBER                 -> script_num
?titem: expr
      | "(" expr "," expr ")"   -> pair
caserow: expr ","? "&" IFTEXT? expr REL expr ","? "."?
       | expr ","? "&" OTHERWISE "."? -> otherwise_row
?farg: "{" expr "}"
     | LETTER                   -> sym
     | NUMBER                   -> script_num
MULOP: "*" | "\\cdot" | "\\times"
REL: /<=|>=|!=|<|>|=|\\(?:leqslant|geqslant|leq|le|geq|ge|neq|ne)(?![A-Za-z])/
FRAC: "\\frac" | "\\dfrac" | "\\tfrac"
BINOM: "\\binom" | "\\dbinom" | "\\tbinom"
CHOOSE: "\\choose"
FRAC2.2: /\\[dt]?frac\s*[0-9A-Za-z]\s*[0-9A-Za-z]/
DOP.3: /@DOP@/
MATHRMD.3: /\\mathrm\s*(?:\{\s*d\s*\}|d(?![A-Za-z]))/
OPNAME.2: /\\(?:operatorname|mathrm|text)\s*\{[A-Za-z][A-Za-z]+\}/
LEFTDOT.2: "\\left."
RIGHTBAR.2: /\\right\s*(?:\||\\vert(?![A-Za-z]))/
BAR: /\||\\vert(?![A-Za-z])|\\rvert(?![A-Za-z])/
BEGINCASES: /\\begin\s*\{cases\}/
ENDCASES: /\\end\s*\{cases\}/
ROWSEP: "\\\\"
OTHERWISE.3: /\\(?:text|mathrm)\s*\{\s*(?:otherwise|else)\s*\}/
IFTEXT.3: /\\(?:text|mathrm)\s*\{\s*(?:if|for|when)\s*\}/
SUM: "\\sum"
PROD: "\\prod"
INT: "\\int"
FUNC: "\\sin" | "\\cos" | "\\exp" | "\\log" | "\\ln"
GREEK: /\\(@GREEK@)(?![A-Za-z])/
LETTER: /\\(?:mathbf|boldsymbol|bm|vec|mathit|mathrm)\s*(?:\{\s*[A-Za-z]\s*\}|[A-Za-z](?![A-Za-z]))|[A-Za-z]/
NUMBER: /[0-9]+(\.[0-9]+)?/
%ignore /@IGNORE@/
""".replace("@GREEK@", "|".join(GREEK)).replace("@DOP@", DOP_RE).replace("@IGNORE@", _IGNORE)


@cache
def _parser(which: str) -> lark.Lark:
    if which == "sympy":
        return lark.Lark(SYMPY_GRAMMAR, parser="lalr", propagate_positions=True,
                         maybe_placeholders=False)
    return lark.Lark(LATEX_GRAMMAR, parser="lalr", propagate_positions=True,
                     maybe_placeholders=False, start=["start", "equation"])


def _pos(tree_or_token: Any) -> int:
    if isinstance(tree_or_token, lark.Token):
        return tree_or_token.start_pos or 0
    meta = getattr(tree_or_token, "meta", None)
    return getattr(meta, "start_pos", 0) or 0 if meta is not None and not meta.empty else 0


def _check_name(tok: lark.Token) -> str:
    name = str(tok)
    if name.startswith("_") or name.endswith("_") or "__" in name:
        raise ParseError(f"name {name!r} is not allowed", _pos(tok))
    return name


def _number(tok: lark.Token) -> Num:
    return Num(Fraction(str(tok)), _pos(tok))


def _split_tuple(node: Any) -> tuple[Any, ...] | None:
    return node[1] if isinstance(node, tuple) and node and node[0] == "tuple" else None


class _SympyLike(lark.Transformer):
    def num(self, a):
        return _number(a[0])

    def rel(self, a):
        return Rel(a[0], RELATIONS[str(a[1])], a[2])

    def sym(self, a):
        return Sym(_check_name(a[0]), _pos(a[0]))

    def add(self, a):
        return Add((a[0], a[1]))

    def sub(self, a):
        return Add((a[0], Neg(a[1])))

    def mul(self, a):
        return Mul((a[0], a[1]))

    def div(self, a):
        return Div(a[0], a[1])

    def neg(self, a):
        return Neg(a[0])

    def pow(self, a):
        return Pow(a[0], a[2])

    def fact(self, a):
        return Call("factorial", (a[0],))

    def index(self, a):
        if not isinstance(a[0], Sym):
            raise ParseError("only a symbol can be indexed", 0)
        return Index(a[0], tuple(a[1:]))

    def tuple(self, a):
        return ("tuple", tuple(a))

    def arglist(self, a):
        return list(a)

    def call(self, a):
        tok, args = a[0], a[1]
        name = _check_name(tok)
        if name != "Piecewise" and (any(isinstance(x, Rel) for x in args) or any(
                isinstance(y, Rel) for x in args for y in (_split_tuple(x) or ()))):
            raise ParseError("a condition is only allowed in a case of Piecewise", _pos(tok))
        if SPECIAL.get(name) in ("Sum", "Product"):
            return _make_sum(args, _pos(tok), Product if SPECIAL[name] == "Product" else Sum)
        if SPECIAL.get(name) == "diff":
            return _make_diff(args, _pos(tok))
        if SPECIAL.get(name) == "Integral":
            return _make_integral(args, _pos(tok))
        if name == "Piecewise":
            return _make_piecewise(args, _pos(tok))
        if SPECIAL.get(name) == "blossom":
            return _make_blossom(args, _pos(tok))
        if name == "Rational" and len(args) == 2:
            return Div(args[0], args[1])
        if SPECIAL.get(name) == "subs":
            if len(args) != 3 or not isinstance(args[1], Sym):
                raise ParseError("subs takes (f, t, value)", _pos(tok))
            return At(args[0], args[1], args[2])
        if name not in FUNCTIONS:
            raise ParseError(f"unknown function {name!r} (allowed: "
                             f"{', '.join(sorted({*FUNCTIONS, *SPECIAL}))})", _pos(tok))
        canon, arity = FUNCTIONS[name]
        if len(args) != arity or any(_split_tuple(x) is not None for x in args):
            raise ParseError(f"{name} takes {arity} argument(s)", _pos(tok))
        return Call(canon, tuple(args))


def _make_sum(args: list[Any], pos: int, cls: type = Sum) -> Any:
    if len(args) == 2 and _split_tuple(args[1]) is not None:
        limits = _split_tuple(args[1])
        args = [args[0], *limits]
    if len(args) != 4 or not isinstance(args[1], Sym) or any(_split_tuple(x) is not None
                                                             for x in args):
        raise ParseError(f"{cls.__name__} takes (body, (var, lo, hi)) or (body, var, lo, hi)",
                         pos)
    return cls(args[0], args[1], args[2], args[3])


def _make_diff(args: list[Any], pos: int) -> Diff:
    """``diff(f, t)``, ``diff(f, t, k)``, ``diff(f, u, v)``, ``diff(f, (t, k))``: a variable
    followed by an integer is its order (as in SymPy); a symbol after a variable is decided by
    :func:`resolve` (a real symbol is a second variable, an integer one an order)."""
    if len(args) < 2:
        raise ParseError("diff takes (f, t), (f, t, k), (f, u, v) or (f, (t, k))", pos)
    wrt: list[tuple[Any, Any]] = []
    for a in args[1:]:
        pair = _split_tuple(a)
        if pair is not None:
            if len(pair) != 2 or not isinstance(pair[0], Sym):
                raise ParseError("a derivative's (variable, order) pair", pos)
            wrt.append((pair[0], pair[1]))
        elif isinstance(a, Sym):
            wrt.append((a, None))
        elif wrt and wrt[-1][1] is None:
            wrt[-1] = (wrt[-1][0], a)
        else:
            raise ParseError("in diff(f, ...) an order must follow a variable", pos)
    return Diff(args[0], tuple(wrt))


def _make_blossom(args: list[Any], pos: int) -> Call:
    """``blossom(b, n, t1, (t2, k), ...)``: the arguments, each with its multiplicity (1 if not
    given), as ``Call("blossom", (b, n, t1, 1, t2, k, ...))``."""
    if len(args) < 3 or not isinstance(args[0], Sym):
        raise ParseError("blossom takes (b, n, t1, (t2, k), ...): the points, the degree and "
                         "the arguments, each with its multiplicity", pos)
    flat: list[Any] = [args[0], args[1]]
    for a in args[2:]:
        pair = _split_tuple(a)
        if pair is not None and len(pair) != 2:
            raise ParseError("a blossom argument with a multiplicity is (t, k)", pos)
        flat += list(pair) if pair is not None else [a, Num(Fraction(1), pos)]
    return Call("blossom", tuple(flat))


def _make_piecewise(args: list[Any], pos: int) -> Piecewise:
    """``Piecewise((value, condition), ..., (value, True))``."""
    cases = []
    for a in args:
        pair = _split_tuple(a)
        if pair is None or len(pair) != 2:
            raise ParseError("Piecewise takes (value, condition) pairs", pos)
        value, cond = pair
        if isinstance(cond, Sym) and cond.name == "True":
            cond = None
        elif not isinstance(cond, Rel):
            raise ParseError("a case's condition is a relation (i == j, i < n, ...) or True", pos)
        if isinstance(value, Rel):
            raise ParseError("a case's value cannot be a relation", pos)
        cases.append((value, cond))
    if not cases:
        raise ParseError("Piecewise needs at least one case", pos)
    return Piecewise(tuple(cases))


def _make_integral(args: list[Any], pos: int) -> Integral:
    lim = _split_tuple(args[1]) if len(args) == 2 else None
    if lim is None or len(lim) != 3 or not isinstance(lim[0], Sym):
        raise ParseError("Integral takes (f, (t, a, b)): a definite integral", pos)
    return Integral(args[0], lim[0], lim[1], lim[2])


class _Latex(lark.Transformer):
    def __init__(self, text: str = "") -> None:
        super().__init__()
        self.text = text
    def LETTER(self, tok):  # noqa: N802 - the terminal's name: \mathbf{b} is the symbol b
        return tok.update(value=[c for c in str(tok) if c.isalpha()][-1]) if len(tok) > 1 else tok

    def num(self, a):
        return _number(a[0])

    def choose(self, a):
        return Call("binomial", (a[0], a[-1]))

    def sym(self, a):
        return Sym(str(a[0]), _pos(a[0]))

    def greek(self, a):
        return Sym(str(a[0])[1:], _pos(a[0]))

    def add(self, a):
        return Add((a[0], a[1]))

    def sub(self, a):
        return Add((a[0], Neg(a[1])))

    def mul(self, a):
        return Mul((a[0], a[-1]))

    def div(self, a):
        return Div(a[0], a[1])

    def frac(self, a):
        return Div(a[-2], a[-1])

    def neg(self, a):
        return Neg(a[0])

    @lark.v_args(meta=True)
    def pow(self, meta, a):  # a base that opens with a parenthesis is all in parentheses
        head = self.text[meta.start_pos:meta.start_pos + 6] if not meta.empty else ""
        return Pow(a[0], _one(a[1]), head.startswith(("(", "\\left(")))

    def fact(self, a):
        return Call("factorial", (a[0],))

    def group(self, a):
        return ("group", tuple(a))

    def index(self, a):
        return Index(Sym(str(a[0]), _pos(a[0])), _subs(a[1]))

    def index_pow(self, a):
        return Pow(Index(Sym(str(a[0]), _pos(a[0])), _subs(a[1])), _one(a[2]))

    def pow_index(self, a):  # B^n_i typesets as B_i^n
        if not isinstance(a[0], Sym):
            raise ParseError("only a letter takes a subscript", 0)
        return Pow(Index(a[0], _subs(a[2])), _one(a[1]))

    def binom(self, a):
        return Call("binomial", (a[-2], a[-1]))

    def sqrt(self, a):
        return Call("sqrt", (a[0],))

    def func(self, a):
        name = str(a[0])[1:]
        return Call(FUNCTIONS[name][0], (a[1],))

    def bigsum(self, a):
        _, var, lo, hi, body = a
        return Sum(body, Sym(str(var), _pos(var)), lo, _one(hi))

    def bigprod(self, a):
        _, var, lo, hi, body = a
        return Product(body, Sym(str(var), _pos(var)), lo, _one(hi))

    def bigint(self, a):
        tok, lo, hi, body = a
        factors = flat_mul(body)
        if len(factors) < 2 or not isinstance(factors[-1], Sym) or not (
                factors[-2] == Sym("d") or factors[-2] == Sym("\\mathrm{d}")):
            raise ParseError("an integral \\int_a^b ... ends with its differential: "
                             "\\,dt or \\,\\mathrm{d}t", _pos(tok))
        rest = factors[:-2]
        body = rest[0] if len(rest) == 1 else Mul(tuple(rest)) if rest else Num(Fraction(1))
        dpos = factors[-2].pos if factors[-2].name == "d" else None
        return Integral(body, factors[-1], _one(lo), _one(hi), dpos)

    def dop(self, a):
        tok, body = a
        wrt, dpos = _derivative_operator(str(tok), _pos(tok))
        return Diff(body, wrt, dpos)

    def at(self, a):
        _, body, _, var, value = a
        return At(body, Sym(str(var), _pos(var)), value)

    def pair(self, a):
        return ("tuple", (a[0], a[1]))

    def opcall(self, a):
        tok, args = a[0], list(a[1:])
        name = str(tok).split("{", 1)[1].rstrip("}").strip()
        if name == "blossom":
            return _make_blossom(args, _pos(tok))
        if name not in FUNCTIONS:
            raise ParseError(f"unknown function {name!r}", _pos(tok))
        canon, arity = FUNCTIONS[name]
        if len(args) != arity or any(_split_tuple(x) is not None for x in args):
            raise ParseError(f"{name} takes {arity} argument(s)", _pos(tok))
        return Call(canon, tuple(args))

    def caserow(self, a):
        a = [x for x in a if not (isinstance(x, lark.Token) and x.type == "IFTEXT")]
        return (a[0], Rel(a[1], RELATIONS[str(a[2])], a[3]))

    def at_post(self, a):
        body, _, var, value = a
        return At(body, Sym(str(var), _pos(var)), value)

    def otherwise_row(self, a):
        return (a[0], None)

    def cases(self, a):
        return Piecewise(tuple(x for x in a if isinstance(x, tuple)))

    def dmark(self, a):
        return Sym("\\mathrm{d}", _pos(a[0]))

    def frac2(self, a):
        tok = a[0]
        x, y = str(tok).split("frac", 1)[1].split()  if " " in str(tok).split("frac", 1)[1].strip() \
            else tuple(str(tok).split("frac", 1)[1].strip())
        return Div(*(Num(Fraction(c), _pos(tok)) if c.isdigit() else Sym(c, _pos(tok))
                     for c in (x, y)))

    def script_num(self, a):
        tok = a[0]
        text = str(tok)
        if len(text) > 1:
            raise ParseError(f"TeX gives a script or \\frac argument without braces one token, so "
                             f"'{text}' here reads as {{{text[0]}}} followed by {text[1:]}, "
                             f"surely not {{{text}}}: write {{{text}}} if that is meant, or "
                             f"{{{text[0]}}} {text[1:]}", _pos(tok))
        return _number(tok)

    def greek_index(self, a):
        name = str(a[0])[1:]
        subs = _subs(a[1])
        if name != "delta":
            return Index(Sym(name, _pos(a[0])), subs)
        if len(subs) == 1 and isinstance(subs[0], Mul) and len(flat_mul(subs[0])) == 2:
            subs = tuple(flat_mul(subs[0]))  # \delta_{ij}
        if len(subs) != 2:
            raise ParseError("the Kronecker delta takes two indices: \\delta_{ij} or "
                             "\\delta_{i,j}", _pos(a[0]))
        return Call("delta", subs)

    def equation(self, a):
        return ("equation", a[0], a[2], a[1])


def flat_mul(x: Any) -> list[Any]:
    """The factors of a product, nested products flattened (in text order)."""
    return [g for f in x.factors for g in flat_mul(f)] if isinstance(x, Mul) else [x]


def _derivative_operator(text: str, pos: int) -> tuple[tuple[tuple[Any, Any], ...], int | None]:
    """The ``(variable, order)`` pairs of a LaTeX derivative operator (the token ``DOP``) and
    the offset of a plain ``d`` in it (None for ``\\partial`` and ``\\mathrm{d}``)."""
    d, order = r"(\\mathrm\s*\{d\}|\\mathrm\s*d|\\partial|d)", r"(?:\^\s*(\{[^{}]*\}|[0-9A-Za-z]))?"
    head = re.match(r"\\[dt]?frac\s*\{\s*" + d + r"\s*" + order + r"\s*\}\s*\{(.*)\}$", text, re.S)
    if head is None:
        raise ParseError("cannot read the derivative operator", pos)

    def read_order(o: str | None) -> Any:
        if o is None:
            return Num(Fraction(1), pos)
        inner = o[1:-1] if o.startswith("{") else o
        try:
            return parse_latex(inner)
        except ParseError:
            raise ParseError(f"cannot read the order {inner!r} of a derivative", pos) from None

    plain = head.group(1) == "d"
    total = read_order(head.group(2))
    wrt = []
    for m in re.finditer(d + r"\s*([A-Za-z])\s*" + order, head.group(3)):
        plain = plain or m.group(1) == "d"
        wrt.append((Sym(m.group(2), pos), read_order(m.group(3))))
    orders = [o for _, o in wrt]
    if all(isinstance(o, Num) for o in (total, *orders)):
        ok = total.value == sum(o.value for o in orders)
    else:
        ok = len(orders) == 1 and show(orders[0]) == show(total)
    if not ok:
        raise ParseError(f"the orders of the derivative operator do not add up: "
                         f"{show(total)} on top, {' + '.join(map(show, orders))} below", pos)
    return tuple(wrt), (pos if plain else None)


def _subs(x: Any) -> tuple[Any, ...]:
    if isinstance(x, tuple) and x and x[0] == "group":
        return x[1]
    return (x,)


def _one(x: Any) -> Any:
    parts = _subs(x)
    if len(parts) != 1:
        raise ParseError("a comma list is only allowed in a subscript", 0)
    return parts[0]


def _run(which: str, text: str, start: str = "start") -> Any:
    if not isinstance(text, str):
        raise ParseError("a formula must be a string", 0)
    try:
        tree = _parser(which).parse(text, start=start) if which == "latex" else _parser(
            which).parse(text)
        out = (_SympyLike() if which == "sympy" else _Latex(text)).transform(tree)
    except lark.exceptions.VisitError as exc:
        if isinstance(exc.orig_exc, ParseError):
            err = exc.orig_exc
            if err.pos == 0 and exc.obj is not None:
                err.pos = _pos(exc.obj)
            raise err from None
        raise ParseError(f"cannot read the formula: {exc.orig_exc}", 0) from None
    except lark.exceptions.UnexpectedCharacters as exc:
        ch = text[exc.pos_in_stream]
        what = {"'": "a string", '"': "a string", ".": "attribute access", ":": "a lambda or slice",
                "=": "an assignment or comparison", ";": "a statement"}.get(ch)
        msg = f"unexpected character {ch!r}" + (f" ({what} is not allowed in a formula)"
                                                  if what else "")
        raise ParseError(msg, exc.pos_in_stream) from None
    except lark.exceptions.UnexpectedEOF:
        raise ParseError("unexpected end of the formula", len(text)) from None
    except RecursionError:  # lark's transformer recurses once per operator of a chain
        raise ParseError("the formula is nested too deeply to read (a chain of some hundred "
                         "operators): write it with a Sum or split it", 0) from None
    except lark.exceptions.UnexpectedToken as exc:
        tok = exc.token
        if tok.type == "$END":
            raise ParseError("unexpected end of the formula", len(text)) from None
        raise ParseError(f"unexpected {str(tok)!r}", tok.start_pos or 0) from None
    if isinstance(out, tuple) and out and out[0] in ("tuple", "group"):
        raise ParseError("a tuple is only allowed as the limits of a Sum", 0)
    return out


def parse_sympy_like(text: str) -> Any:
    """Parse SymPy-like syntax (``**`` or ``^`` for powers) into the AST."""
    return _run("sympy", text)


def parse_latex(text: str) -> Any:
    """Parse one LaTeX expression into the AST."""
    return _run("latex", text)


#: the relations of a claim, as written in LaTeX or SymPy-like text -> their canonical form
RELATIONS = {"=": "=", "==": "=", "<=": "<=", "\\le": "<=", "\\leq": "<=", ">=": ">=",
             "\\ge": ">=", "\\geq": ">=", "<": "<", ">": ">", "!=": "!=", "\\ne": "!=",
             "\\neq": "!=", "\\leqslant": "<=", "\\geqslant": ">="}


def parse_latex_relation(text: str) -> tuple[Any, str, Any, int, int]:
    """Parse a LaTeX claim ``lhs REL rhs`` (``=``, ``\\le``, ``<``, ``\\neq`` ...): both sides, the
    canonical relation (:data:`RELATIONS`), and the offset and length of the relation sign."""
    try:
        out = _run("latex", text, start="equation")
    except ParseError as exc:
        if exc.message == "unexpected '='" and text.count("=") > 1:  # a = b = c: a chain
            raise ParseError("a chain a = b = c is a derivation: write it as a [[derivation]] "
                             "with steps = ['a', 'b', 'c']", exc.pos) from None
        raise
    tok = out[3]
    return out[1], RELATIONS[str(tok)], out[2], tok.start_pos or 0, len(str(tok))


def parse_latex_equation(text: str) -> tuple[Any, Any]:
    """Parse a LaTeX equation ``lhs = rhs``; returns both sides."""
    lhs, rel, rhs, pos, _ = parse_latex_relation(text)
    if rel != "=":
        raise ParseError(f"an equation is expected here, not a relation {rel}", pos)
    return lhs, rhs


def looks_like_latex(text: str) -> bool:
    return "\\" in text or "{" in text or "_" in text and "[" not in text


def parse_any(text: str) -> Any:
    """A derivation step: LaTeX if it looks like LaTeX (backslash, braces), else SymPy-like,
    and LaTeX where SymPy-like syntax cannot read it (``2t(1-t)``: implicit products)."""
    if looks_like_latex(text):
        return parse_latex(text)
    try:
        return parse_sympy_like(text)
    except ParseError as exc:
        try:
            return parse_latex(text)
        except ParseError:
            raise exc from None


# -- walking the AST ----------------------------------------------------------------------------
def rebuild(node: Any, fn: Any) -> Any:
    """``node`` with ``fn`` applied bottom-up to every sub-formula."""
    match node:
        case Add(terms=ts):
            return fn(Add(tuple(rebuild(a, fn) for a in ts)))
        case Mul(factors=fs):
            return fn(Mul(tuple(rebuild(a, fn) for a in fs)))
        case Div(num=a, den=b):
            return fn(Div(rebuild(a, fn), rebuild(b, fn)))
        case Pow(base=a, exp=b):
            return fn(Pow(rebuild(a, fn), rebuild(b, fn), node.paren))
        case Neg(arg=a):
            return fn(Neg(rebuild(a, fn)))
        case Call(name=f, args=args):
            return fn(Call(f, tuple(rebuild(a, fn) for a in args)))
        case Index(base=b, subscripts=ss):
            return fn(Index(b, tuple(rebuild(a, fn) for a in ss)))
        case Sum() | Product() | Integral():
            return fn(type(node)(*(rebuild(getattr(node, k), fn) if k != "var" else node.var
                                   for k in ("body", "var", "lo", "hi")),
                                 **({"dpos": node.dpos} if isinstance(node, Integral) else {})))
        case Diff(body=body, wrt=wrt, dpos=dpos):
            return fn(Diff(rebuild(body, fn), tuple((v, None if o is None else rebuild(o, fn))
                                                    for v, o in wrt), dpos))
        case Rel(lhs=a, op=op, rhs=b):
            return fn(Rel(rebuild(a, fn), op, rebuild(b, fn)))
        case At(body=body, var=v, value=a):
            return fn(At(rebuild(body, fn), v, rebuild(a, fn)))
        case Piecewise(cases=cs):
            return fn(Piecewise(tuple((rebuild(v, fn), None if c is None else rebuild(c, fn))
                                      for v, c in cs)))
    return fn(node)


def children(node: Any) -> tuple[Any, ...]:
    match node:
        case Add(terms=ts):
            return ts
        case Mul(factors=fs):
            return fs
        case Div(num=a, den=b) | Pow(base=a, exp=b):
            return (a, b)
        case Neg(arg=a):
            return (a,)
        case Call(args=args):
            return args
        case Index(base=b, subscripts=ss):
            return (b, *ss)
        case Sum(body=body, var=v, lo=lo, hi=hi) | Product(body=body, var=v, lo=lo, hi=hi):
            return (body, v, lo, hi)
        case Integral(body=body, var=v, lo=lo, hi=hi):
            return (body, v, lo, hi)
        case Diff(body=body, wrt=wrt):
            return (body, *(x for pair in wrt for x in pair if x is not None))
        case Rel(lhs=a, rhs=b):
            return (a, b)
        case At(body=body, var=v, value=a):
            return (body, v, a)
        case Piecewise(cases=cs):
            return tuple(x for pair in cs for x in pair if x is not None)
    return ()


def walk(node: Any):
    yield node
    for c in children(node):
        yield from walk(c)


def free_names(node: Any, bound: frozenset[str] = frozenset()) -> list[Sym]:
    """Every free symbol occurrence (bound summation variables excluded), in text order."""
    match node:
        case Sym(name=s):
            return [] if s in bound else [node]
        case Sum(body=body, var=v, lo=lo, hi=hi) | Product(body=body, var=v, lo=lo, hi=hi):
            return (free_names(lo, bound) + free_names(hi, bound)
                    + free_names(body, bound | {v.name}))
        case Integral(body=body, var=v, lo=lo, hi=hi):  # the variable is a declared real
            return [v, *free_names(lo, bound), *free_names(hi, bound), *free_names(body, bound)]
    out: list[Sym] = []
    for c in children(node):
        out += free_names(c, bound)
    return out


def index_names(node: Any) -> set[str]:
    """Names used as indexed point families (``b`` in ``b[j]``)."""
    return {n.base.name for n in walk(node) if isinstance(n, Index)}


def sum_vars(node: Any) -> list[Sym]:
    """The bound index variables (of sums and products)."""
    return [n.var for n in walk(node) if isinstance(n, (Sum, Product))]


def first_pos(node: Any) -> int:
    """The offset of the first symbol or number of a sub-formula (for messages)."""
    for x in walk(node):
        if isinstance(x, (Sym, Num)):
            return x.pos
    return 0


def integer_slots(node: Any, bound: frozenset[str] = frozenset()):
    """Every sub-formula that must be an integer: ``(what, formula, bound names)`` for the
    arguments of ``binomial``, of a factorial, the index and degree of ``B(i, n, t)``, a
    subscript and a summation bound (``bound``: the summation variables in scope there)."""
    match node:
        case Call(name="binomial", args=args):
            for a in args:
                yield "an argument of binomial", a, bound
        case Call(name="factorial", args=args):
            for a in args:
                yield "the argument of a factorial", a, bound
        case Call(name="bernstein", args=(k, m, _)):
            yield "the index of B(i, n, t)", k, bound
            yield "the degree of B(i, n, t)", m, bound
        case Call(name="delta", args=args):
            for a in args:
                yield "an argument of KroneckerDelta", a, bound
        case Call(name="rf" | "ff", args=(_, k)):
            yield "the number of factors of rf/ff", k, bound
        case Diff(wrt=wrt):
            for _, o in wrt:
                if o is not None:
                    yield "the order of a derivative", o, bound
        case Index(subscripts=ss):
            for x in ss:
                yield "a subscript", x, bound
        case Sum(body=body, var=v, lo=lo, hi=hi) | Product(body=body, var=v, lo=lo, hi=hi):
            yield "a summation bound", lo, bound
            yield "a summation bound", hi, bound
            yield from integer_slots(lo, bound)
            yield from integer_slots(hi, bound)
            yield from integer_slots(body, bound | {v.name})
            return
    for c in children(node):
        yield from integer_slots(c, bound)


def non_integer(node: Any, is_integer: Any, bound: frozenset[str] = frozenset()) -> Any | None:
    """The first part of ``node`` that keeps it from being an integer expression (integer
    numbers, integer symbols -- ``is_integer(name)`` -- and the summation variables ``bound``,
    combined by ``+``, ``-``, ``*``, powers, ``binomial``, factorials and sums), or ``None``."""
    match node:
        case Num(value=v):
            return None if v.denominator == 1 else node
        case Sym(name=s):
            return None if s in bound or is_integer(s) else node
        case Add(terms=xs) | Mul(factors=xs):
            for x in xs:
                bad = non_integer(x, is_integer, bound)
                if bad is not None:
                    return bad
            return None
        case Neg(arg=a):
            return non_integer(a, is_integer, bound)
        case Pow(base=a, exp=e):
            if isinstance(e, Neg) or isinstance(e, Num) and e.value < 0:
                return node  # a negative power of an integer is a fraction
            return non_integer(a, is_integer, bound) or non_integer(e, is_integer, bound)
        case Div(num=Num(value=a), den=Num(value=b)) if b != 0 and (a / b).denominator == 1:
            return None
        case Div(num=a, den=b):
            return non_integer(a, is_integer, bound) or non_integer(b, is_integer, bound) or node
        case Call(name="binomial" | "factorial" | "delta"):
            return None  # an integer; its arguments are integer slots of their own
        case Call(name="rf" | "ff", args=(x, _)):
            return non_integer(x, is_integer, bound)
        case Sum(body=body, var=v) | Product(body=body, var=v):
            return non_integer(body, is_integer, bound | {v.name})
    return node  # a point, sqrt/sin/cos/exp/log, B(i, n, t)


# -- the SymPy backend --------------------------------------------------------------------------
_SP_FUNCS = {"factorial": sp.factorial, "sqrt": sp.sqrt, "sin": sp.sin, "cos": sp.cos,
             "exp": sp.exp, "log": sp.log}


def to_sympy(node: Any, table: dict[str, Any], bound: dict[str, sp.Symbol] | None = None,
             fold: bool = True) -> sp.Expr:
    """The SymPy object of an AST; ``table`` maps declared names to Symbols / IndexedBases.

    Summation variables become integer symbols, bound inside their sum only: one whose name is
    declared in ``table`` or bound by an enclosing sum is renamed (``i'``, see
    :func:`_bound_name`).  Binomials are the project's :class:`binom` (zero convention),
    ``B(i, n, t)`` is :class:`bern`.
    """
    bound = bound or {}

    def rec(x: Any) -> Any:
        match x:
            case Num(value=v):
                return sp.Rational(v.numerator, v.denominator)
            case Sym(name=s):
                if s in bound:
                    return bound[s]
                if s not in table:
                    raise ParseError(f"undeclared symbol {s!r}", x.pos)
                return table[s]
            case Add(terms=ts):
                return sp.Add(*[rec(a) for a in ts])
            case Mul(factors=fs):
                return sp.Mul(*[rec(a) for a in fs])
            case Div(num=a, den=b):
                return rec(a) / rec(b)
            case Neg(arg=a):
                return -rec(a)
            case Pow(base=a, exp=e):
                return sp.Pow(rec(a), rec(e))
            case Call(name="binomial", args=(a, b)):
                return binom(rec(a), rec(b))
            case Call(name="bernstein", args=(k, m, u)):
                return bern(rec(k), rec(m), rec(u))
            case Call(name=f, args=(a,)) if f in _SP_FUNCS:
                return _SP_FUNCS[f](rec(a))
            case Index(base=b, subscripts=ss):
                base = table.get(b.name)
                if not isinstance(base, sp.IndexedBase):
                    raise ParseError(f"{b.name!r} is not a family of points", b.pos)
                return base[tuple(rec(s) for s in ss)] if len(ss) > 1 else base[rec(ss[0])]
            case Sum(body=body, var=v, lo=lo, hi=hi) | Product(body=body, var=v, lo=lo, hi=hi):
                var = sp.Symbol(_bound_name(v.name, table, bound), integer=True)
                inner = to_sympy(body, table, {**bound, v.name: var}, fold=False)
                return (sp.Sum if isinstance(x, Sum) else sp.Product)(inner, (var, rec(lo),
                                                                             rec(hi)))
            case Call(name="delta", args=(a, b)):
                return sp.KroneckerDelta(rec(a), rec(b))
            case Call(name="rf" | "ff", args=(a, k)):  # x (x +- 1) ... (x +- (k - 1)); 1 if k <= 0
                j = sp.Symbol(_bound_name("j", table, bound), integer=True)
                return sp.Product(rec(a) + (j if x.name == "rf" else -j), (j, 0, rec(k) - 1))
            case Diff(body=body, wrt=wrt):  # unevaluated: the kernel differentiates
                if any(o is None for _, o in wrt):
                    raise ParseError("a derivative whose orders are not resolved", 0)
                return sp.Derivative(to_sympy(body, table, bound),
                                     *[(rec(v), rec(o)) for v, o in wrt])
            case Integral(body=body, var=v, lo=lo, hi=hi):
                return sp.Integral(to_sympy(body, table, bound), (rec(v), rec(lo), rec(hi)))
            case Rel(lhs=a, op=op, rhs=b):
                return _SP_RELATIONS[op](rec(a), rec(b))
            case At(body=body, var=v, value=a):
                return sp.Subs(to_sympy(body, table, bound), rec(v), rec(a))
            case Piecewise(cases=cs):
                return sp.Piecewise(*[(to_sympy(v, table, bound), sp.true if c is None else rec(c))
                                      for v, c in cs])
        raise ParseError(f"cannot translate {x!r}", 0)

    out = rec(node)
    return fold_bernstein(out) if fold else out


_SP_RELATIONS = {"=": sp.Eq, "!=": sp.Ne, "<=": sp.Le, "<": sp.Lt, ">=": sp.Ge, ">": sp.Gt}


def _bound_name(name: str, table: dict[str, Any], bound: dict[str, sp.Symbol]) -> str:
    """The SymPy name of a summation variable.  It is bound (shadows) inside its sum only: a
    name that is also declared (``i`` an index of the claim) or already bound by an enclosing
    sum gets primes (``i'``, a name no formula can spell), so the bound variable is never the
    free symbol of the same name and the outer occurrences keep their meaning."""
    taken = set(table) | set(bound) | {str(s) for s in bound.values()}
    if name not in taken:
        return name
    fresh = name + "'"
    while fresh in taken:
        fresh += "'"
    return fresh


def _is_one_minus(base: sp.Expr, x: sp.Symbol) -> bool:
    return sp.expand(base - (1 - x)) == 0


def fold_bernstein(expr: sp.Expr) -> sp.Expr:
    """Read ``binom(m, k) x^k (1-x)^(m-k)`` inside a product as ``bern(k, m, x)`` (see above)."""

    def fold_mul(e: sp.Expr) -> sp.Expr:
        factors = list(sp.Mul.make_args(e))
        changed = True
        while changed:
            changed = False
            for f in factors:
                if not isinstance(f, binom):
                    continue
                m, k = f.args
                hit = _match(factors, f, m, k)
                if hit is not None:
                    used, x = hit
                    rest = list(factors)
                    for u in used:
                        rest.remove(u)
                    factors = [*rest, bern(k, m, x)]
                    changed = True
                    break
        return sp.Mul(*factors)

    def _match(factors, f, m, k):
        for x in sorted({s for g in factors for s in g.free_symbols if not s.is_integer}, key=str):
            used = [f]
            ok = True
            for base_test, want in ((lambda b, x=x: b == x, k),
                                    (lambda b, x=x: _is_one_minus(b, x), m - k)):
                found = None
                for g in factors:
                    if g in used:
                        continue
                    b, e = g.as_base_exp()
                    if base_test(b) and sp.expand(e - want) == 0:
                        found = g
                        break
                if found is not None:
                    used.append(found)
                elif sp.expand(want) != 0:
                    ok = False
                    break
            if ok and len(used) > 1:
                return used, x
        return None

    return expr.replace(lambda e: isinstance(e, sp.Mul) and any(isinstance(a, binom) for a in
                                                                e.args), fold_mul)
