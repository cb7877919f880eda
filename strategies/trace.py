"""Exact checks of fixed-degree encodings, recorded as kernel statements (untrusted).

A document's fixed-degree encoding (a de Casteljau scheme, a subdivision, a difference net) is
Python code that builds polynomials and compares them.  Run with :class:`Traced` values in place
of python-flint polynomials, the same code does no arithmetic: every ``+``, ``-``, ``*``, ``**``,
derivative and substitution builds a kernel term, and every comparison ``p == q`` / ``p != q``
is recorded as an equation the run assumes (``==`` answers True, ``!=`` False).  The kernel then
proves the recorded equations with its own exact arithmetic.

Why that is the check: if every recorded equation holds, a real run compares the same values
and takes the same path, so it returns what the traced run returned; the traced run must
return success.  Anything else the code asks of a value (its truth, a hash, a coefficient, a
degree) raises :class:`~casteljau.kernel.Unsupported`: there is no guessing.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager
from fractions import Fraction
from typing import Any

from casteljau.kernel import Statement, Unsupported
from casteljau.kernel.terms import Term, num, sym

#: the equations recorded by the innermost :func:`recording`
_LOG: list[list[tuple[Term, Term]]] = []


class Traced:
    """A polynomial of an encoding, kept as the kernel term that builds it."""

    __slots__ = ("t",)

    def __init__(self, t: Term) -> None:
        self.t = t

    @staticmethod
    def lift(x: Any) -> Traced:
        if isinstance(x, Traced):
            return x
        if isinstance(x, (int, Fraction)) and not isinstance(x, bool):
            return Traced(_one(num(x)))
        name = type(x).__name__
        if name == "fmpz":
            return Traced(_one(num(int(x))))
        if name in ("fmpq", "Rational", "Integer", "One", "Zero", "NegativeOne", "Half"):
            return Traced(_one(num(Fraction(int(x.p), int(x.q)))))
        raise Unsupported(f"a traced polynomial met a {type(x).__name__}")

    def __add__(self, o: Any) -> Traced:
        return Traced(_add(self.t, Traced.lift(o).t))

    def __radd__(self, o: Any) -> Traced:
        return Traced(_add(Traced.lift(o).t, self.t))

    def __neg__(self) -> Traced:
        return Traced(_mul(_one(num(-1)), self.t))

    def __sub__(self, o: Any) -> Traced:
        return self + (-Traced.lift(o))

    def __rsub__(self, o: Any) -> Traced:
        return Traced.lift(o) + (-self)

    def __mul__(self, o: Any) -> Traced:
        return Traced(_mul(self.t, Traced.lift(o).t))

    def __rmul__(self, o: Any) -> Traced:
        return Traced(_mul(Traced.lift(o).t, self.t))

    def __pow__(self, k: Any) -> Traced:
        if not isinstance(k, int) or isinstance(k, bool) or k < 0:
            raise Unsupported(f"a traced power with exponent {k!r}")
        return Traced(_one(num(1)) if k == 0 else self.t if k == 1 else _one(("pow", self.t, num(k))))

    def derivative(self, name: str) -> Traced:
        return Traced(_one(("diff", self.t, str(name), 1)))

    def substitute(self, values: dict[str, Traced]) -> Traced:
        """The term with the symbols ``values`` names replaced at once (structurally, nothing is
        evaluated).  Under a derivative or substitution in ``x``, replacing ``x`` becomes an
        ``at`` node outside it, and the other replacements go inside only if free of ``x``."""
        mentions = {k: _names(v.t) for k, v in values.items()}
        done: dict[tuple[int, tuple[str, ...]], Term] = {}

        def go(t: Term, sigma: tuple[str, ...]) -> Term:
            key = (id(t), sigma)
            if key in done:
                return done[key]
            tag = t[0]
            if tag == "sym":
                out = values[t[1]].t if t[1] in sigma else t
            elif tag in ("add", "mul"):
                out = _one((tag, tuple(go(a, sigma) for a in t[1])))
            elif tag == "pow":
                out = _one(("pow", go(t[1], sigma), t[2]))
            elif tag in ("diff", "at"):
                x = t[2]
                rest = tuple(k for k in sigma if k != x)
                if any(x in mentions[k] for k in rest):
                    raise Unsupported(f"a substitution that mentions '{x}' under d/d{x}")
                inner = _one((tag, go(t[1], rest), x, t[3] if tag == "diff" else go(t[3], sigma)))
                out = _one(("at", inner, x, values[x].t)) if tag == "diff" and x in sigma else inner
            else:
                out = t
            done[key] = out
            return out

        return Traced(go(self.t, tuple(sorted(values))))

    def is_zero(self) -> bool:
        """Recorded as the equation ``self == 0`` (answered True)."""
        return self == 0

    def _record(self, o: Any) -> None:
        if not _LOG:
            raise Unsupported("a traced comparison outside a recording")
        _LOG[-1].append((self.t, Traced.lift(o).t))

    def __eq__(self, o: object) -> bool:  # type: ignore[override]
        self._record(o)
        return True

    def __ne__(self, o: object) -> bool:  # type: ignore[override]
        self._record(o)
        return False

    def __bool__(self) -> bool:
        raise Unsupported("the truth value of a traced polynomial")

    __hash__ = None  # type: ignore[assignment]


#: one object per term (children compared by identity): equal subterms are shared, so the
#: statement's definitions stay few (cleared by each :func:`recording`)
_TABLE: dict[tuple, Term] = {}


def _one(t: Term) -> Term:
    """The shared object of ``t`` (its children already shared)."""
    if t[0] in ("add", "mul"):
        key: tuple = (t[0], tuple(map(id, t[1])))
    elif t[0] == "pow":
        key = ("pow", id(t[1]), t[2][1])
    elif t[0] == "diff":
        key = ("diff", id(t[1]), t[2], t[3])
    elif t[0] == "at":
        key = ("at", id(t[1]), t[2], id(t[3]))
    else:
        key = (t[0], t[1])
    return _TABLE.setdefault(key, t)


def _add(a: Term, b: Term) -> Term:
    """``a + b``, with ``0 + x = x`` (the terms stay small; the kernel checks what is built:
    every traced term is a polynomial, defined everywhere)."""
    if a[0] == "num" and b[0] == "num":
        return _one(num(a[1] + b[1]))
    if a == ("num", 0):
        return b
    return a if b == ("num", 0) else _one(("add", (a, b)))


def _mul(a: Term, b: Term) -> Term:
    """``a * b``, with ``1 * x = x``, ``0 * x = 0`` and products of numbers done."""
    if a[0] == "num" and b[0] == "num":
        return _one(num(a[1] * b[1]))
    if a == ("num", 0) or b == ("num", 0):
        return _one(num(0))
    if a == ("num", 1):
        return b
    return a if b == ("num", 1) else _one(("mul", (a, b)))


def variable(name: str) -> Traced:
    return Traced(_one(sym(name)))


@contextmanager
def recording() -> Iterator[list[tuple[Term, Term]]]:
    """The equations a traced run compares, in order."""
    _LOG.append([])
    try:
        yield _LOG[-1]
    finally:
        _LOG.pop()
        if not _LOG:
            _TABLE.clear()


def traced_equations(run: Callable[[], Any]) -> list[tuple[Term, Term]]:
    """The equations of one traced run of an exact check ``run() -> (ok, counterexample)`` (none
    where the check has nothing to compare); the run must report success (else Unsupported: its
    path is not the one the equations describe)."""
    with recording() as eqs:
        ok = run()
    if not (isinstance(ok, tuple) and ok and ok[0] is True) and ok is not True:
        raise Unsupported("the traced run did not report success")
    return eqs


def statement(eqs: list[tuple[Term, Term]]) -> Statement:
    """One kernel statement for the equations of a traced run: ``sum_k y_k l_k = sum_k y_k r_k``
    for all real ``y_k`` (fresh names; equivalent to every ``l_k = r_k``), every symbol a real
    (a polynomial identity is one over the reals), subterms used more than once as ``lets``."""
    uses: dict[int, int] = {}
    names: set[str] = set()

    def count(t: Term) -> None:
        uses[id(t)] = uses.get(id(t), 0) + 1
        if uses[id(t)] > 1:
            return
        if t[0] == "sym":
            names.add(t[1])
        for a in _children(t):
            count(a)

    for a, b in eqs:
        count(a)
        count(b)
    fresh = (f"{p}{k}" for p in ("y", "s") for k in range(10**9) if f"{p}{k}" not in names)
    ys = [next(fresh) for _ in eqs]
    lets: list[tuple[str, Term]] = []
    named: dict[int, Term] = {}
    taken = names | set(ys)  # no definition reuses a symbol's or another definition's name

    def share(t: Term) -> Term:
        if id(t) in named:
            return named[id(t)]
        kids = _children(t)
        out = t
        if kids:
            new = tuple(share(a) for a in kids)
            out = (t[0], new) if t[0] in ("add", "mul") else ("at", new[0], t[2], new[1]) \
                if t[0] == "at" else (t[0], new[0], *t[2:])
        if kids and uses[id(t)] > 1:
            name = next(f"s{k}" for k in range(len(lets), 10**9) if f"s{k}" not in taken)
            taken.add(name)
            lets.append((name, out))
            out = sym(name)
        named[id(t)] = out
        return out

    lhs = ("add", tuple(("mul", (sym(y), share(a))) for y, (a, _) in zip(ys, eqs, strict=True)))
    rhs = ("add", tuple(("mul", (sym(y), share(b))) for y, (_, b) in zip(ys, eqs, strict=True)))
    reals = tuple((x, ("real",)) for x in sorted(names | set(ys)))
    return Statement(lhs, rhs, reals=reals, lets=tuple(lets))


def _children(t: Term) -> tuple[Term, ...]:
    if t[0] in ("add", "mul"):
        return tuple(t[1])
    if t[0] in ("pow", "diff"):
        return (t[1],)
    if t[0] == "at":
        return (t[1], t[3])
    return ()


def _names(t: Term) -> set[str]:
    out: set[str] = set()
    seen: set[int] = set()

    def go(u: Term) -> None:
        if id(u) not in seen:
            seen.add(id(u))
            if u[0] == "sym":
                out.add(u[1])
            if u[0] in ("diff", "at"):
                out.add(u[2])
            for a in _children(u):
                go(a)

    go(t)
    return out


__all__ = ["Traced", "recording", "statement", "traced_equations", "variable"]
