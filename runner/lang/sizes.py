"""What a claim file may spell while it loads: number formulas small enough to evaluate exactly
(a factorial, a binomial, a power of a number, sums and products with number bounds) and
formulas not nested deeper than the provers recurse.  Each limit is a file error, never a hang
of the file's loading (where no per-claim time limit applies) or an ERROR verdict."""

from __future__ import annotations

import math
from dataclasses import fields, is_dataclass
from fractions import Fraction
from typing import Any

from casteljau.runner.lang import exprparse as ep

__all__ = ["LIMIT", "TooLarge", "check_sizes"]


#: the largest exponent of a number, factorial argument or number of terms of a sum (or product)
#: with number bounds that a formula may spell: each is evaluated exactly while the file loads
LIMIT = 10_000


class TooLarge(Exception):
    def __init__(self, node: Any, why: str, size: bool = True) -> None:
        why += f": too large to evaluate exactly (at most {LIMIT:,})" if size else ""
        super().__init__(why)
        self.node, self.why = node, why


#: the deepest nesting of a formula (the provers and the kernel recurse once per level)
_DEPTH = 120


def _kids(x: Any) -> Any:
    """``(field, node)`` for each sub-formula of ``x``, each once."""
    for f in fields(x):
        kid = getattr(x, f.name)
        for y in (kid if isinstance(kid, tuple) else (kid,)):
            for z in (y if isinstance(y, tuple) else (y,)):
                if is_dataclass(z):
                    yield f.name, z


def _expansion(x: Any, depth: int = 0) -> int:
    """How many terms the sums and products with number bounds of ``x`` expand to (nested ones
    multiply), raising :class:`TooLarge` above ``LIMIT``, or where ``x`` nests deeper than
    ``_DEPTH``.  Each sub-formula is visited once."""
    if depth > _DEPTH:
        raise TooLarge(x, f"a formula nested more than {_DEPTH} levels deep (the provers "
                           "recurse once per level): write it with a Sum or split it", False)
    inner = body = 0
    for name, z in _kids(x):
        e = _expansion(z, depth + 1)
        body += e if name == "body" else 0
        inner += e
    if isinstance(x, ep.Sum | ep.Product):
        lo, hi = _constant(x.lo), _constant(x.hi)
        if lo is not None and hi is not None:
            inner += max(hi - lo + 1, 0) * max(body, 1) - body
    if inner > LIMIT:
        raise TooLarge(x, f"sums with number bounds of {inner} terms in all")
    return int(inner)


def _constant(x: Any) -> Fraction | None:
    """The value of ``x`` if it is a number formula (None otherwise), raising :class:`TooLarge`
    where a part of it is too large to evaluate while the file loads: a power of a number with an
    exponent, a factorial of a number or a binomial ``C(a, b)`` with ``min(b, a - b)`` above
    ``LIMIT`` (``factorial(10**7)``, ``2**(10**9)``; sums are :func:`_expansion`'s).  Every
    sub-formula is visited, once."""
    if isinstance(x, ep.Num):
        return x.value
    got: dict[str, list[Fraction | None]] = {}
    for name, z in _kids(x):
        got.setdefault(name, []).append(_constant(z))
    vals = [v for vs in got.values() for v in vs]
    if isinstance(x, ep.Neg):
        return None if vals[0] is None else -vals[0]
    if isinstance(x, ep.Add | ep.Mul) and None not in vals:
        out = Fraction(0 if isinstance(x, ep.Add) else 1)
        for v in vals:
            out = out + v if isinstance(x, ep.Add) else out * v
        return out
    if isinstance(x, ep.Div):
        a, b = got["num"][0], got["den"][0]
        return None if a is None or b is None or b == 0 else a / b
    if isinstance(x, ep.Pow):
        a, e = got["base"][0], got["exp"][0]
        if e is not None and e.denominator == 1 and abs(e) > LIMIT and (
                a is None or abs(a) != 1 and a != 0):
            if a is not None:
                raise TooLarge(x, f"a power of a number with the exponent {e}")
            return None
        if a is None or e is None or e.denominator != 1 or a == 0 and e < 0:
            return None
        if max(a.numerator.bit_length(), a.denominator.bit_length()) * abs(e) > 64 * LIMIT:
            raise TooLarge(x, f"a power of a number with {abs(e)} times its digits")
        return a ** int(e)
    if isinstance(x, ep.Call) and x.name in ("factorial", "binomial"):
        vals = got.get("args", [])
        if x.name == "factorial" and vals and vals[0] is not None and vals[0] > LIMIT:
            raise TooLarge(x, f"the factorial of {vals[0]}")
        if x.name == "binomial" and None not in vals[:2] and min(
                abs(vals[1]), abs(vals[0] - vals[1])) > LIMIT:
            raise TooLarge(x, f"the binomial coefficient C({vals[0]}, {vals[1]})")
        ints = [v for v in vals if v is not None and v.denominator == 1 and v >= 0]
        if x.name == "factorial" and len(ints) == 1:  # factorial(factorial(10)) is seen
            return Fraction(math.factorial(int(ints[0])))
        if x.name == "binomial" and len(ints) == 2 and ints[1] <= ints[0]:
            return Fraction(math.comb(int(ints[0]), int(ints[1])))
        return None
    return None


def check_sizes(ast: Any) -> None:
    """Raise :class:`TooLarge` (with the node) where ``ast`` is too large to load."""
    _expansion(ast)  # the depth first: nothing below recurses deeper
    _constant(ast)
