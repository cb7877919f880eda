"""An mpmath evaluator for the formula trees of a user's claim file (the numeric cross-check).

The tree is the neutral AST of ``casteljau.runner.lang.exprparse`` (nodes ``Num``, ``Sym``, ``Add``,
``Mul``, ``Div``, ``Neg``, ``Pow``, ``Call``, ``Index``, ``Sum``).  This module does not import
it (numeric never imports the engine or the symbolic side): nodes are read by their class name
and fields, and evaluated with mpmath and this package's own :func:`binom` and
:func:`bernstein`.  Integers stay exact Python integers (indices, degrees, binomials), so sum
bounds and subscripts are exact; everything else is an ``mpf`` at the working precision.
Control points are tuples of ``mpf`` from a caller-supplied ``point(name, index)``.

Convention (jaklic2013 (3.4)): a product with an exact zero factor (an out-of-range binomial
coefficient) is ``0`` even where another factor is undefined (``0**(-1)`` at ``t = 0``).  A sum
whose upper bound is below its lower bound is empty, ``0`` (never SymPy's Karr convention,
under which ``Sum(t**j, (j, 3, 0))`` would be ``-t - t**2``).

:func:`evaluate_with_magnitude` also returns the *magnitude* of the value (the formula evaluated
with absolute values in every addition): the scale of its rounding error, against which the
numeric cross-check compares the two sides of an identity.

>>> class Sym:
...     def __init__(self, name): self.name = name
>>> class Pow:
...     def __init__(self, base, exp): self.base, self.exp = base, exp
>>> print(evaluate(Pow(Sym("t"), Sym("n")), {"t": mpmath.mpf("0.5"), "n": 2}))
0.25
"""

from __future__ import annotations

import math
import random
from collections.abc import Callable
from fractions import Fraction
from typing import Any

import mpmath

from .bernstein import bernstein, binom
from .precision import to_mpf

__all__ = ["Undefined", "evaluate", "evaluate_with_magnitude", "PointFamily"]

Value = Any  # int | Fraction | mpf | tuple[mpf, ...]


class Undefined(ArithmeticError):
    """The formula has no value at this point (division by zero, ``0**(-1)``, ``(-1)!``)."""


def _is_vec(v: Value) -> bool:
    return isinstance(v, tuple)


def _exact(v: Value) -> bool:
    return isinstance(v, (int, Fraction)) and not isinstance(v, bool)


def _add(a: Value, b: Value) -> Value:
    if _is_vec(a) and _is_vec(b):
        if len(a) != len(b):
            raise ValueError("points of different dimensions")
        return tuple(x + y for x, y in zip(a, b, strict=True))
    if _is_vec(a) or _is_vec(b):
        vec, other = (a, b) if _is_vec(a) else (b, a)
        if _exact(other) and other == 0:
            return vec
        raise TypeError("a point plus a number")
    if _exact(a) and _exact(b):
        return a + b
    return to_mpf(a) + to_mpf(b)


def _mul(a: Value, b: Value) -> Value:
    if _is_vec(a) and _is_vec(b):
        if len(a) == len(b) == 1:  # one-dimensional points (weights): a product of numbers
            return (to_mpf(a[0]) * to_mpf(b[0]),)
        raise TypeError("a product of two points")
    if _is_vec(a) or _is_vec(b):
        vec, s = (a, b) if _is_vec(a) else (b, a)
        if _exact(s) and s == 0:
            return 0
        return tuple(to_mpf(s) * x for x in vec)
    if _exact(a) and _exact(b):
        return a * b
    return to_mpf(a) * to_mpf(b)


def _neg(a: Value) -> Value:
    return tuple(-x for x in a) if _is_vec(a) else -a


def _div(a: Value, b: Value) -> Value:
    if _is_vec(b):
        raise TypeError("division by a point")
    if b == 0:
        raise Undefined("division by zero")
    if _exact(b):
        inv = Fraction(1) / Fraction(b)
        return _mul(a, inv if inv.denominator != 1 else int(inv))
    return _mul(a, 1 / to_mpf(b))


def _int(v: Value, what: str) -> int:
    if isinstance(v, int):
        return v
    if isinstance(v, Fraction) and v.denominator == 1:
        return int(v)
    if isinstance(v, mpmath.mpf) and v == int(v):
        return int(v)
    raise TypeError(f"{what} must be an integer, got {v}")


def _pow(a: Value, e: Value) -> Value:
    if _is_vec(a) or _is_vec(e):
        raise TypeError("a power of a point")
    if _exact(e) and Fraction(e).denominator == 1:
        k = int(e)
        if a == 0 and k < 0:
            raise Undefined("0 to a negative power")
        if _exact(a):
            return Fraction(a) ** k if k < 0 else a**k
        return to_mpf(a) ** k  # 0**0 == 1
    x = to_mpf(a)
    if x < 0:
        raise Undefined("a negative number to a non-integer power")
    if x == 0:
        if to_mpf(e) > 0:
            return mpmath.mpf(0)
        raise Undefined("0 to a non-positive power")
    return x ** to_mpf(e)


_REAL = {"sqrt": mpmath.sqrt, "sin": mpmath.sin, "cos": mpmath.cos, "exp": mpmath.exp,
         "log": mpmath.log}


class PointFamily:
    """Independent random points ``name[index]`` of ``R^dim``, the same for the same index; a
    family whose dimension in ``dims`` is 0 is a family of weights: positive numbers."""

    def __init__(self, seed: str, dim: int, dims: dict[str, int] | None = None) -> None:
        self.seed, self.dim, self.dims = seed, dim, dims or {}
        self._cache: dict[tuple[str, tuple[int, ...]], Any] = {}

    def __call__(self, name: str, index: tuple[int, ...]) -> Any:
        key = (name, index)
        if key not in self._cache:
            rng = random.Random(f"{self.seed}:{name}:{index}")
            dim = self.dims.get(name, self.dim)
            if dim == 0:
                self._cache[key] = to_mpf(Fraction(rng.randint(1, 999), rng.randint(1, 97)))
            else:
                self._cache[key] = tuple(to_mpf(Fraction(rng.randint(-999, 999),
                                                         rng.randint(1, 97))) for _ in range(dim))
        return self._cache[key]


def evaluate(node: Any, env: dict[str, Value],
             point: Callable[[str, tuple[int, ...]], tuple[Any, ...]] | None = None) -> Value:
    """The value of an AST at the symbol values ``env`` (ints, Fractions or mpf)."""
    return _eval(node, env, point, False)[0]


def evaluate_with_magnitude(node: Any, env: dict[str, Value],
                            point: Callable[[str, tuple[int, ...]], tuple[Any, ...]] | None = None,
                            ) -> tuple[Value, mpmath.mpf]:
    """The value of an AST and its *magnitude*: the same formula evaluated with every addition
    replaced by an addition of absolute values (``|a| + |b|`` for ``a + b`` and ``a - b``, a sum
    of the magnitudes of its terms, a product of the magnitudes of its factors), extended to the
    other operations by first-order error propagation (``a/b``: ``(M(a) + |a/b| M(b)) / |b|``;
    ``sin``, ``cos``: ``|f(x)| + M(x)``; ``exp``: ``exp(x) (1 + M(x))``; ``log``:
    ``|log x| + M(x)/x``; ``sqrt``: ``sqrt(x) + M(x)/(2 sqrt(x))``; ``x**y``:
    ``|x**y| (1 + |y| M(x)/|x| + |log x| M(y))``).  Exact integers and fractions have their
    absolute value as magnitude; a point has the largest absolute coordinate.

    The rounding error of the value is of the order of the working precision times the
    magnitude (not times the value): an identity with large cancelling terms (a variance sum)
    is compared against this scale by the numeric cross-check.

    >>> class Sym:
    ...     def __init__(self, name): self.name = name
    >>> class Add:
    ...     def __init__(self, *terms): self.terms = terms
    >>> class Neg:
    ...     def __init__(self, arg): self.arg = arg
    >>> v, m = evaluate_with_magnitude(Add(Sym("x"), Neg(Sym("x"))), {"x": 10**30})
    >>> v, m
    (0, mpf('2.0e+30'))
    """
    value, mag = _eval(node, env, point, True)
    return value, mag


def _holds(cond: Any, env: dict[str, Value], point: Any) -> bool:
    a = _eval(cond.lhs, env, point, False)[0]
    b = _eval(cond.rhs, env, point, False)[0]
    if _is_vec(a) or _is_vec(b):
        raise TypeError("a condition on points")
    d = a - b if _exact(a) and _exact(b) else to_mpf(a) - to_mpf(b)
    return {"=": d == 0, "!=": d != 0, "<=": d <= 0, "<": d < 0, ">=": d >= 0, ">": d > 0}[cond.op]


def _coords(node: Any, env: dict[str, Value], point: Any) -> int | None:
    """The dimension of a point-valued formula at ``env``, or None for a number."""
    v = _eval(node, env, point, False)[0]
    return len(v) if _is_vec(v) else None


def _derivative(node: Any, env: dict[str, Value], point: Any, track: bool) -> tuple[Value, Any]:
    """A derivative by mpmath's numerical differentiation (at raised working precision) of the
    formula, coordinate by coordinate for a point; orders of one variable add up."""
    orders: dict[str, int] = {}
    for var, order in node.wrt:
        k = _int(_eval(order, env, point, False)[0], "the order of a derivative")
        if k < 0:
            raise Undefined("a derivative of negative order")
        orders[var.name] = orders.get(var.name, 0) + k
    names = [x for x, k in orders.items() if k]
    if not names:
        return _eval(node.body, env, point, track)
    dim = _coords(node.body, env, point)

    def at(c: int | None) -> Callable[..., Any]:
        def f(*xs: Any) -> Any:
            v = _eval(node.body, {**env, **dict(zip(names, xs, strict=True))}, point, False)[0]
            return to_mpf(v[c] if c is not None else v)
        return f

    x0 = [to_mpf(env[x]) for x in names]
    ns = [orders[x] for x in names]

    def d(c: int | None) -> mpmath.mpf:
        if len(names) == 1:
            return mpmath.diff(at(c), x0[0], ns[0])
        return mpmath.diff(at(c), tuple(x0), tuple(ns))

    out: Value = tuple(d(c) for c in range(dim)) if dim is not None else d(None)
    if not track:
        return out, None
    _, mb = _eval(node.body, env, point, True)
    return out, _abs(out) + mb * (1 + sum(ns))


def _integral(node: Any, env: dict[str, Value], point: Any, track: bool) -> tuple[Value, Any]:
    """A definite integral by mpmath's quadrature (tanh-sinh), coordinate by coordinate."""
    lo = to_mpf(_eval(node.lo, env, point, False)[0])
    hi = to_mpf(_eval(node.hi, env, point, False)[0])
    name = node.var.name
    dim = _coords(node.body, {**env, name: (lo + hi) / 2}, point)

    def at(c: int | None) -> Callable[[Any], Any]:
        def f(x: Any) -> Any:
            v = _eval(node.body, {**env, name: x}, point, False)[0]
            return to_mpf(v[c] if c is not None else v)
        return f

    out: Value = (tuple(mpmath.quad(at(c), [lo, hi]) for c in range(dim)) if dim is not None
                  else mpmath.quad(at(None), [lo, hi]))
    if not track:
        return out, None
    nodes = [lo + (hi - lo) * mpmath.mpf(k) / 4 for k in range(5)]
    mb = max(_eval(node.body, {**env, name: x}, point, True)[1] for x in nodes)
    return out, _abs(out) + abs(hi - lo) * mb


def _abs(v: Value) -> mpmath.mpf:
    """|v| as an mpf; a point: its largest absolute coordinate."""
    if _is_vec(v):
        return max((abs(to_mpf(x)) for x in v), default=mpmath.mpf(0))
    return abs(to_mpf(v))


def _pow_mag(a: Value, e: Value, val: Value, ma: Any, me: Any) -> mpmath.mpf:
    if _exact(e) and Fraction(e).denominator == 1:
        k = int(e)
        if _exact(a):
            return _abs(val)
        if k >= 0:
            return ma ** k if k else mpmath.mpf(1)
        x = abs(to_mpf(a))
        return x ** k * (1 + (-k) * ma / x)
    x, y = to_mpf(a), to_mpf(e)
    if x == 0:
        return _abs(val) + ma  # 0**y with y > 0 is 0
    return abs(to_mpf(val)) * (1 + abs(y) * ma / x + abs(mpmath.log(x)) * me)


def _eval(node: Any, env: dict[str, Value],
          point: Callable[[str, tuple[int, ...]], tuple[Any, ...]] | None,
          track: bool) -> tuple[Value, Any]:
    """``(value, magnitude)``; the magnitude is ``None`` unless ``track``."""
    kind = type(node).__name__
    if kind == "Num":
        v = Fraction(node.value)
        v = int(v) if v.denominator == 1 else v
        return v, (_abs(v) if track else None)
    if kind == "Sym":
        if node.name not in env:
            raise KeyError(f"no value for {node.name}")
        v = env[node.name]
        return v, (_abs(v) if track else None)
    if kind == "Add":
        out: Value = 0
        mag = mpmath.mpf(0) if track else None
        for term in node.terms:
            v, m = _eval(term, env, point, track)
            out = _add(out, v)
            if track:
                mag += m
        return out, mag
    if kind == "Mul":
        vals, mags, undefined = [], [], None
        for f in node.factors:
            try:
                v, m = _eval(f, env, point, track)
                vals.append(v)
                mags.append(m)
            except Undefined as exc:
                undefined = exc
        if any(_exact(v) and v == 0 for v in vals):
            # an exact zero factor (an out-of-range binomial) annihilates the product
            return 0, (mpmath.mpf(0) if track else None)
        if undefined is not None:
            raise undefined
        out = 1
        for v in vals:
            out = _mul(out, v)
        mag = None
        if track:
            mag = mpmath.mpf(1)
            for m in mags:
                mag *= m
        return out, mag
    if kind == "Div":
        num, mn = _eval(node.num, env, point, track)
        den, md = _eval(node.den, env, point, track)
        out = _div(num, den)
        if not track:
            return out, None
        d = _abs(den)
        return out, (mn + _abs(out) * md) / d
    if kind == "Neg":
        v, m = _eval(node.arg, env, point, track)
        return _neg(v), m
    if kind == "Pow":
        a, ma = _eval(node.base, env, point, track)
        e, me = _eval(node.exp, env, point, track)
        out = _pow(a, e)
        return out, (_pow_mag(a, e, out, ma, me) if track else None)
    if kind == "Call":
        pairs = [_eval(a, env, point, track) for a in node.args]
        args = [p[0] for p in pairs]
        if node.name == "binomial":
            out = binom(_int(args[0], "binomial"), _int(args[1], "binomial"))
            return out, (_abs(out) if track else None)
        if node.name == "factorial":
            k = _int(args[0], "factorial")
            if k < 0:
                raise Undefined("factorial of a negative integer")
            out = math.factorial(k)
            return out, (_abs(out) if track else None)
        if node.name == "delta":
            out = int(_int(args[0], "KroneckerDelta") == _int(args[1], "KroneckerDelta"))
            return out, (_abs(out) if track else None)
        if node.name in ("rf", "ff"):  # x (x +- 1) ... (x +- (k - 1)); the empty product 1
            k, sign = _int(args[1], "the number of factors"), 1 if node.name == "rf" else -1
            out, mag = 1, mpmath.mpf(1)
            for j in range(k):
                out = _mul(out, _add(args[0], sign * j))
                if track:
                    mag *= pairs[0][1] + j
            return out, (mag if track else None)
        if node.name == "bernstein":
            k, m = _int(args[0], "Bernstein index"), _int(args[1], "Bernstein degree")
            out = bernstein(k, m, to_mpf(args[2]))
            if not track:
                return out, None
            c = binom(m, k)
            if c == 0:
                return out, mpmath.mpf(0)
            mx = pairs[2][1]  # C_m^k x^k (1 - x)^(m - k), with |x| + 1 for |1 - x|
            return out, c * (mx ** k if k else 1) * ((1 + mx) ** (m - k) if m - k else 1)
        if node.name in _REAL:
            x = to_mpf(args[0])
            if node.name in ("sqrt", "log") and (x < 0 or node.name == "log" and x == 0):
                raise Undefined(f"{node.name} of {x}")
            out = _REAL[node.name](x)
            if not track:
                return out, None
            mx = pairs[0][1]
            if node.name in ("sin", "cos"):
                mag = abs(out) + mx
            elif node.name == "exp":
                mag = out * (1 + mx)
            elif node.name == "log":
                mag = abs(out) + mx / x
            else:  # sqrt; at 0 the square root is not differentiable: sqrt of the magnitude
                mag = out + mx / (2 * out) if x > 0 else mpmath.sqrt(mx)
            return out, mag
        raise ValueError(f"unknown function {node.name}")
    if kind == "Index":
        if point is None:
            raise TypeError("no control points given")
        idx = tuple(_int(_eval(s, env, point, False)[0], "a subscript") for s in node.subscripts)
        out = point(node.base.name, idx)
        return out, (_abs(out) if track else None)
    if kind in ("Sum", "Product"):
        lo = _int(_eval(node.lo, env, point, False)[0], "a summation bound")
        hi = _int(_eval(node.hi, env, point, False)[0], "a summation bound")
        # an empty sum (hi < lo) is 0 and an empty product 1, never SymPy's Karr convention
        total: Value = 0 if kind == "Sum" else 1
        mag = mpmath.mpf(0 if kind == "Sum" else 1) if track else None
        for k in range(lo, hi + 1):
            v, m = _eval(node.body, {**env, node.var.name: k}, point, track)
            total = _add(total, v) if kind == "Sum" else _mul(total, v)
            if track:
                mag = mag + m if kind == "Sum" else mag * m
        return total, mag
    if kind == "Diff":
        return _derivative(node, env, point, track)
    if kind == "At":
        value = _eval(node.value, env, point, False)[0]
        return _eval(node.body, {**env, node.var.name: value}, point, track)
    if kind == "Piecewise":  # the first case whose condition holds; none: undefined
        for value, cond in node.cases:
            if cond is None or _holds(cond, env, point):
                return _eval(value, env, point, track)
        raise Undefined("no case of a case distinction applies")
    if kind == "Integral":
        return _integral(node, env, point, track)
    raise TypeError(f"not a formula node: {kind}")
