"""Kernel terms: the statement language the kernel checks, read from SymPy trees structurally.

A term is a nested tuple, JSON-serialisable as nested lists::

    ("num", Fraction)            ("sym", name)             ("pt", base, (index, ...))
    ("add", (t, ...))            ("mul", (t, ...))         ("pow", base, exponent)
    ("fact", a)                  ("binom", a, b)           ("sbinom", a, b)
    ("bern", k, m, x)            ("delta", a, b)           ("diff", f, var, order)
    ("sum", body, var, lo, hi)   ("prod", body, var, lo, hi)
    ("at", f, var, value)        ``f`` with the real symbol ``var`` replaced by ``value``
    ("int", f, var, a, b)        the definite integral of ``f`` over ``var`` from ``a`` to ``b``
    ("ibern", a, b, k1, m1, ...) ``int_0^1 x^a (1-x)^b B_k1^m1(x) ... dx`` (made by the kernel only)
    ("if", c, a, b)              ``a`` where the condition ``c`` holds, else ``b``; a condition is
                                 ("ge0", f), ("gt0", f), ("eq0", f), ("ne0", f): ``f >= 0``,
                                 ``f > 0``, ``f = 0``, ``f != 0``
    ("undef",)                   no value (a case distinction none of whose cases applies)
    ("dpow", base, e, k)         the k-th derivative of ``x**e`` at ``x = base``:
                                 ``e (e-1) ... (e-k+1) base**(e-k)``, and 0 when ``0 <= e < k``

``binom`` is the project's zero convention (``a!/(b!(a-b)!)`` for ``0 <= b <= a``, else 0);
``sbinom`` is ``sympy.binomial`` (a negative upper index is not 0).  :func:`from_sympy` walks a
SymPy tree through ``.func``/``.args`` only: it never evaluates, simplifies or rebuilds SymPy
objects, and a node it does not know (``zoo``, ``nan``, ``Piecewise``, ``sin``...) is
:class:`Unsupported`, never guessed.
"""

from __future__ import annotations

from fractions import Fraction
from typing import Any

Term = tuple


class Unsupported(ValueError):
    """A construct outside the kernel's language: the kernel cannot decide, it never guesses."""


class Undefined(ArithmeticError):
    """A value that is undefined at a point (a pole, ``factorial(-1)``, ``0**-1``)."""


ZERO: Term = ("num", Fraction(0))
ONE: Term = ("num", Fraction(1))


def num(q: Fraction | int) -> Term:
    return ("num", Fraction(q))


def sym(name: str) -> Term:
    return ("sym", name)


def add(*ts: Term) -> Term:
    return ("add", tuple(ts))


def mul(*ts: Term) -> Term:
    return ("mul", tuple(ts))


def neg(t: Term) -> Term:
    return ("mul", (num(-1), t))


def sub(a: Term, b: Term) -> Term:
    return add(a, neg(b))


# -- SymPy trees, read structurally ----------------------------------------------------------
_BINOM_CLASSES = {"Binomial", "binom", "C"}


def from_sympy(e: Any) -> Term:
    """The kernel term of a SymPy expression tree (structure only; nothing is evaluated).  Two
    distinct SymPy symbols of one name (``x`` and ``x`` real, a Dummy beside a Symbol) are
    :class:`Unsupported`: read by name they would be one variable."""
    distinct_names(e)
    return _read(e)


def distinct_names(*es: Any) -> None:
    """Every name of the symbols in ``es`` belongs to one SymPy symbol."""
    import sympy as sp

    seen: dict[str, Any] = {}
    for e in es:
        for x in (e.atoms(sp.Symbol) if isinstance(e, sp.Basic) else ()):
            if seen.setdefault(_name(x), x) != x:
                raise Unsupported(f"two different symbols named '{_name(x)}'")


def _name(x: Any) -> str:
    import sympy as sp

    return f"_{x.name}" if isinstance(x, sp.Dummy) else x.name


def _read(e: Any) -> Term:
    import sympy as sp

    if isinstance(e, (int, Fraction)):
        return num(e)
    if not isinstance(e, sp.Basic):
        raise Unsupported(f"not an expression: {type(e).__name__}")
    if e.is_Integer or e.is_Rational and not isinstance(e, sp.Float):
        if e is sp.S.ComplexInfinity or e is sp.S.NaN:
            raise Unsupported(f"undefined constant {e}")
        return num(Fraction(int(e.p), int(e.q)))
    name = type(e).__name__
    if e.is_Symbol:
        return sym(_name(e))
    if isinstance(e, sp.Indexed):
        return ("pt", str(e.base), tuple(_read(i) for i in e.indices))
    if isinstance(e, sp.Add):
        return ("add", tuple(_read(a) for a in e.args))
    if isinstance(e, sp.Mul):
        return ("mul", tuple(_read(a) for a in e.args))
    if isinstance(e, sp.Pow) and e.args[0].is_Integer and e.args[0] > 1 and e.args[1] == sp.S.Half:
        return sym(f"sqrt({e.args[0]})")  # a real the statement must pin down (see SQRT)
    if isinstance(e, sp.Pow):
        return ("pow", _read(e.args[0]), _read(e.args[1]))
    if isinstance(e, sp.factorial):
        return ("fact", _read(e.args[0]))
    if name in _BINOM_CLASSES:
        return ("binom", _read(e.args[0]), _read(e.args[1]))
    if isinstance(e, sp.binomial):
        return ("sbinom", _read(e.args[0]), _read(e.args[1]))
    if name == "bern":
        return ("bern", *(_read(a) for a in e.args))
    if isinstance(e, sp.KroneckerDelta):
        return ("delta", _read(e.args[0]), _read(e.args[1]))
    if isinstance(e, (sp.Sum, sp.Product)):
        body = _read(e.function)
        tag = "sum" if isinstance(e, sp.Sum) else "prod"
        for lim in e.limits:  # the first limit is the innermost
            if len(lim) != 3:
                raise Unsupported(f"a {tag} without bounds")
            body = (tag, body, str(lim[0]), _read(lim[1]), _read(lim[2]))
        return body
    if isinstance(e, sp.Derivative):
        out = _read(e.expr)
        for var, count in e.variable_count:  # a symbolic order is a term
            k = int(count) if isinstance(count, (int, sp.Integer)) else _read(count)
            out = ("diff", out, str(var), k)
        return out
    if isinstance(e, sp.Subs):  # f with a real symbol replaced by a value
        (var,), (value,) = e.args[1], e.args[2]
        return ("at", _read(e.args[0]), str(var), _read(value))
    if isinstance(e, sp.Piecewise):  # (value, condition) pairs, the first that holds
        out: Term = ("undef",)
        for value, cond in reversed(e.args):
            if cond is sp.true:
                out = _read(value)
                continue
            inner = _read(value)  # a conjunction: every condition in turn, else the rest
            for c in reversed(cond.args if isinstance(cond, sp.And) else (cond,)):
                inner = ("if", _condition(c), inner, out)
            out = inner
        return out
    if isinstance(e, sp.Integral):
        if len(e.limits) != 1 or len(e.limits[0]) != 3:
            raise Unsupported("an integral that is not definite in one variable")
        var, lo, hi = e.limits[0]
        return ("int", _read(e.function), str(var), _read(lo), _read(hi))
    raise Unsupported(f"the kernel does not read {name} ({e})")


def _condition(c: Any) -> Term:
    """A case's condition as ``f >= 0``, ``f > 0``, ``f = 0`` or ``f != 0``."""
    import sympy as sp

    d = {sp.GreaterThan: ("ge0", 1), sp.StrictGreaterThan: ("gt0", 1), sp.LessThan: ("ge0", -1),
         sp.StrictLessThan: ("gt0", -1), sp.Equality: ("eq0", 1)}
    if type(c) in d:
        tag, sign = d[type(c)]
        f = add(_read(c.args[0]), neg(_read(c.args[1])))
        return (tag, f if sign == 1 else neg(f))
    if isinstance(c, sp.Unequality):
        return ("ne0", add(_read(c.args[0]), neg(_read(c.args[1]))))
    raise Unsupported(f"a condition the kernel does not read: {c}")


def sqrt_relation(name: str) -> Term | None:
    """For the real ``sqrt(k)``: the relation ``sqrt(k)**2 - k`` a statement must carry (with the
    domain positive) for the name to mean the positive square root of ``k``; else None."""
    if not (name.startswith("sqrt(") and name.endswith(")") and name[5:-1].isdigit()):
        return None
    return ("add", (("pow", sym(name), num(2)), num(-int(name[5:-1]))))


# -- JSON ----------------------------------------------------------------------------------
def to_json(t: Any) -> Any:
    if isinstance(t, Fraction):
        return {"q": str(t)}
    if isinstance(t, tuple):
        return [to_json(x) for x in t]
    return t


def from_json(j: Any) -> Any:
    if isinstance(j, dict):
        if set(j) != {"q"}:
            raise Unsupported("bad rational in a certificate")
        return Fraction(j["q"])
    if isinstance(j, list):
        return tuple(from_json(x) for x in j)
    if isinstance(j, (str, int)) and not isinstance(j, bool):
        return j
    raise Unsupported(f"bad certificate value {j!r}")


_ARITY = {"num": 1, "sym": 1, "pt": 2, "add": 1, "mul": 1, "pow": 2, "fact": 1, "binom": 2,
          "sbinom": 2, "bern": 3, "delta": 2, "diff": 3, "sum": 4, "prod": 4, "dpow": 3,
          "at": 3, "int": 4, "ibern": -1, "if": 3, "ge0": 1, "gt0": 1, "eq0": 1, "ne0": 1,
          "undef": 0}


def validate(t: Any) -> Term:
    """``t`` is a well-formed term (certificates from a file are checked before use)."""
    if not isinstance(t, tuple) or not t or t[0] not in _ARITY or (
            len(t) != _ARITY[t[0]] + 1 if _ARITY[t[0]] >= 0 else len(t) < 3 or len(t) % 2 == 0):
        raise Unsupported(f"malformed term {t!r:.80}")
    tag = t[0]
    if tag == "num":
        if not isinstance(t[1], Fraction):
            raise Unsupported("malformed number")
    elif tag == "sym":
        if not isinstance(t[1], str):
            raise Unsupported("malformed symbol")
    elif tag == "pt":
        if not isinstance(t[1], str) or not isinstance(t[2], tuple):
            raise Unsupported("malformed point")
        for i in t[2]:
            validate(i)
    elif tag in ("add", "mul"):
        if not isinstance(t[1], tuple):
            raise Unsupported("malformed sum/product")
        for a in t[1]:
            validate(a)
    elif tag in ("sum", "prod"):
        if not isinstance(t[2], str):
            raise Unsupported("malformed bound variable")
        for a in (t[1], t[3], t[4]):
            validate(a)
    elif tag == "diff":
        if not isinstance(t[2], str) or not (isinstance(t[3], int) and t[3] >= 0
                                             or isinstance(t[3], tuple) and validate(t[3])):
            raise Unsupported("malformed derivative")
        validate(t[1])
    elif tag == "int":
        if not isinstance(t[2], str):
            raise Unsupported("malformed integral")
        for a in (t[1], t[3], t[4]):
            validate(a)
    elif tag == "at":
        if not isinstance(t[2], str):
            raise Unsupported("malformed substitution")
        validate(t[1])
        validate(t[3])
    else:
        for a in t[1:]:
            validate(a)
    return t


def free(t: Term, bound: frozenset[str] = frozenset()) -> set[str]:
    """Free symbol names (bound summation variables excluded)."""
    tag = t[0]
    if tag == "sym":
        return set() if t[1] in bound else {t[1]}
    if tag == "num":
        return set()
    if tag == "pt":
        return set().union(*(free(i, bound) for i in t[2])) if t[2] else set()
    if tag in ("add", "mul"):
        return set().union(*(free(a, bound) for a in t[1])) if t[1] else set()
    if tag in ("sum", "prod"):
        return free(t[1], bound | {t[2]}) | free(t[3], bound) | free(t[4], bound)
    if tag == "diff":
        return free(t[1], bound) | {t[2]} | (free(t[3], bound) if isinstance(t[3], tuple) else set())
    if tag == "int":
        return free(t[1], bound | {t[2]}) | free(t[3], bound) | free(t[4], bound)
    if tag == "at":
        return free(t[1], bound) | {t[2]} | free(t[3], bound)
    return set().union(*(free(a, bound) for a in t[1:]))


def show(t: Term) -> str:
    tag = t[0]
    if tag == "num":
        return str(t[1])
    if tag == "sym":
        return t[1]
    if tag == "pt":
        return f"{t[1]}[{', '.join(map(show, t[2]))}]"
    if tag == "add":
        return "(" + " + ".join(map(show, t[1])) + ")"
    if tag == "mul":
        return "*".join(map(show, t[1]))
    if tag == "pow":
        return f"{show(t[1])}^({show(t[2])})"
    if tag in ("sum", "prod"):
        return f"{tag}({show(t[1])}, {t[2]} = {show(t[3])}..{show(t[4])})"
    if tag == "diff":
        k = t[3] if isinstance(t[3], int) else f"({show(t[3])})"
        return f"d^{k}/d{t[2]}^{k}({show(t[1])})"
    if tag == "int":
        return f"int({show(t[1])}, {t[2]} = {show(t[3])}..{show(t[4])})"
    if tag == "at":
        return f"({show(t[1])})|{t[2]}={show(t[3])}"
    return f"{tag}({', '.join(map(show, t[1:]))})"
