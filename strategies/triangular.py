"""Strategies first written for jaklic2013 Poglavje 5 (triangular Bézier patches).

Strategies added here (nothing elsewhere is changed; general proofs, deductions and the
combination of a general proof with a fixed-degree check use the core strategies --
``SumIdentity``, ``TermIdentity``, ``Deduction``, ``Argued`` -- and
``casteljau.symbolic.sums.differentiate``):

* :class:`RowSpaces` -- an exact linear-algebra statement for fixed degrees: two families of
  linear forms in independent unknowns define the same solution set (``iff``) or one solution
  set contains the other (``if`` / ``only-if``), by ranks of exact rational matrices.
* :class:`Witness` -- a statement shown true (or a universal one refuted) by one concrete exact
  configuration.

Fixed-degree sympy builders (``snet``, ``sB``, ``sbez``, ``slevels``, ``sblossom``) build the
patches of (5.4), (5.8), (5.11) with one scalar symbol per control point (it stands for every
coordinate; the identities are linear in the points).
"""

from __future__ import annotations

import random
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import sympy as sp

from casteljau.model.outcome import NA, PROVED, REFUTED, NumericOutcome, Outcome

Key = tuple[int, int, int]


# -- fixed-degree builders (sympy, exact) ----------------------------------------------------


def keys(n: int) -> list[Key]:
    """Multi-indices (i, j, k), i + j + k = n, in the order of the text's rows."""
    return [(i, j, n - i - j) for j in range(n + 1) for i in range(n - j + 1)] if n >= 0 else []


def snet(n: int, name: str = "b") -> dict[Key, sp.Symbol]:
    """Independent scalar control points ``b_ijk`` of a degree-n net."""
    return {key: sp.Symbol(f"{name}_{key[0]}{key[1]}{key[2]}", real=True) for key in keys(n)}


def sB(key: Key, U: Sequence[Any]) -> sp.Expr:
    """B_ijk^n(U) = n!/(i! j! k!) U_1^i U_2^j U_3^k (5.8); 0 if an index is negative."""
    i, j, k = key
    if min(key) < 0:
        return sp.S.Zero
    c = sp.factorial(i + j + k) / (sp.factorial(i) * sp.factorial(j) * sp.factorial(k))
    return c * U[0] ** i * U[1] ** j * U[2] ** k


def sbez(net: dict[Key, Any], U: Sequence[Any]) -> sp.Expr:
    """sum_{|i|=n} b_i B_i^n(U) (5.11)."""
    return sp.expand(sp.Add(*[p * sB(key, U) for key, p in net.items()]))


def sstep(level: dict[Key, Any], U: Sequence[Any]) -> dict[Key, sp.Expr]:
    """One step of (5.4) with the argument U."""
    m = sum(next(iter(level))) - 1
    return {
        (i, j, k): sp.expand(
            U[0] * level[(i + 1, j, k)] + U[1] * level[(i, j + 1, k)] + U[2] * level[(i, j, k + 1)]
        )
        for i, j, k in keys(m)
    }


def slevels(net: dict[Key, Any], args: Sequence[Sequence[Any]]) -> list[dict[Key, sp.Expr]]:
    """The levels of de Casteljau (5.4) with argument ``args[r-1]`` at step r."""
    out = [dict(net)]
    for a in args:
        out.append(sstep(out[-1], a))
    return out


def sblossom(net: dict[Key, Any], args: Sequence[Sequence[Any]]) -> sp.Expr:
    n = sum(next(iter(net)))
    assert len(args) == n, "a degree-n blossom takes n arguments"
    return slevels(net, args)[-1][(0, 0, 0)]


def coeffs_in(expr: sp.Expr, net: dict[Key, sp.Symbol]) -> dict[Key, sp.Expr]:
    """The coefficient of each control point in an expression linear in the points."""
    e = sp.expand(expr)
    return {key: e.coeff(p) for key, p in net.items()}


@dataclass
class RowSpaces:
    """For each case ``(n, s)`` of ``cases(max_n)``: the linear forms ``left(n, s)`` and
    ``right(n, s)`` in ``unknowns(n, s)`` (with exact rational coefficients; any other symbol is
    a free parameter that ``instantiate`` replaces by rationals) have nested row spaces:
    ``only-if`` means left = 0 implies right = 0 (rowspace(right) in rowspace(left)), ``if`` the
    converse, ``iff`` both.  Ranks of exact matrices over Q."""

    left: Callable[[int, int], list[sp.Expr]]
    right: Callable[[int, int], list[sp.Expr]]
    unknowns: Callable[[int, int], list[sp.Symbol]]
    cases: Callable[[int], list[tuple[int, int]]]
    direction: str
    text: str
    numeric_check: Callable[[int, int], NumericOutcome]
    instantiate: Callable[[random.Random], dict[sp.Symbol, sp.Rational]] | None = None
    identically: bool = False

    def prove(self, claim: Any) -> Outcome:
        return Outcome(NA, "fixed degrees only: " + self.text)

    def kernel_spans(self, claim: Any, max_n: int) -> tuple[str, list] | None:
        """Each ``(n, s)`` as implications of linear systems for the kernel's cofactors (not with
        sampled parameters: those are no proof for all values)."""
        if self.instantiate is not None:
            return None
        from casteljau.strategies.kernel_bridge import directed

        cases = self.cases(max_n)
        out = [c for n, s in cases for c in directed(self.direction, {"n": n, "s": s}, self.left(n, s),
                                                     self.right(n, s), self.unknowns(n, s))]
        return f"{len(cases)} (n, s) cases, n <= {max_n}", out

    @staticmethod
    def _matrix(forms: list[sp.Expr], unk: list[sp.Symbol]) -> sp.Matrix:
        forms = [sp.expand(f) for f in forms]
        if not forms:
            return sp.zeros(0, len(unk))
        A, rest = sp.linear_eq_to_matrix(forms, unk)
        if any(x != 0 for x in rest):
            raise ValueError("forms are not homogeneous linear in the unknowns")
        return A

    def _contained(self, small: list[sp.Expr], big: list[sp.Expr], unk: list[sp.Symbol]) -> bool:
        """rowspace(small) inside rowspace(big): rank(big) == rank(big stacked with small)."""
        A, S = self._matrix(big, unk), self._matrix(small, unk)
        if S.rows == 0:
            return True
        if A.rows == 0:
            return S.is_zero_matrix
        return A.rank() == A.col_join(S).rank()

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        lines, checked = [], []
        for n, s in self.cases(max_n):
            pt = self.instantiate(rng) if self.instantiate else {}
            L = [sp.sympify(f).subs(pt) for f in self.left(n, s)]
            R = [sp.sympify(f).subs(pt) for f in self.right(n, s)]
            unk = self.unknowns(n, s)
            tests = {"only-if": [("=>", R, L)], "if": [("<=", L, R)], "iff": [("=>", R, L), ("<=", L, R)]}[
                self.direction
            ]
            for arrow, small, big in tests:
                ok = self._contained(small, big, unk)
                lines.append(f"n={n}, s={s} {arrow}: {'ok' if ok else 'FAILS'}")
                if not ok:
                    return Outcome(
                        REFUTED,
                        "exact linear algebra over Q (ranks)",
                        f"fails at n = {n}, s = {s} ({arrow})",
                        "\n".join(lines),
                        counterexample={
                            "n": n,
                            "s": s,
                            "direction": arrow,
                            **{str(a): str(c) for a, c in pt.items()},
                        },
                        checked=checked,
                    )
            checked.append(f"n={n}, s={s}")
        return Outcome(
            PROVED,
            "exact linear algebra over Q: nested row spaces by exact ranks",
            f"{len(checked)} (n, s) cases, n <= {max_n}",
            "\n".join(lines),
            checked=checked,
        )

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        return self.numeric_check(digits, seed)


@dataclass
class Witness:
    """A statement shown true (or false) by one concrete exact configuration:
    ``check() -> (holds, details)``; ``expect_true`` says which outcome the text asserts.  When
    the text asserts a universal statement that the configuration violates, the verdict is
    REFUTED with the configuration as the counterexample."""

    check: Callable[[], tuple[bool, dict[str, Any]]]
    text: str
    numeric_check: Callable[[int, int], NumericOutcome]
    universal: bool = False

    def prove(self, claim: Any) -> Outcome:
        return Outcome(NA, "a concrete configuration: " + self.text)

    def exact(self, claim: Any, max_n: int, rng: random.Random) -> Outcome:
        holds, details = self.check()
        if self.universal and not holds:
            return Outcome(
                REFUTED,
                "exact arithmetic over Q on a concrete configuration",
                self.text,
                counterexample=details,
                checked=["one configuration"],
            )
        return Outcome(
            PROVED if holds else REFUTED,
            "exact arithmetic over Q on a concrete configuration",
            self.text,
            detail=str(details),
            counterexample=None if holds else details,
            checked=["one configuration"],
        )

    def numeric(self, claim: Any, digits: int, seed: int) -> NumericOutcome:
        return self.numeric_check(digits, seed)


__all__ = [
    "RowSpaces",
    "Witness",
    "coeffs_in",
    "keys",
    "sB",
    "sbez",
    "sblossom",
    "slevels",
    "snet",
    "sstep",
]
