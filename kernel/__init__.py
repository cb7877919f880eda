"""The trusted kernel: the only code that can make a claim PROVED.

Provers and strategies search; they hand the kernel a :class:`~.check.Statement` (both sides as
kernel terms, read structurally from SymPy by :func:`~.terms.from_sympy`, never evaluated) and a
certificate (plain JSON).  :func:`~.check.check` decides with exact arithmetic (python-flint,
Fractions, exact elimination over Q), treats every undefined value as failure or refutation, and
returns a :class:`~.check.Judgement`, which no other module can construct.  The kernel imports
nothing from the rest of casteljau (an import-linter contract and a test enforce it).

Layers, each testable alone: :mod:`.terms` (the language), :mod:`.polytope` (integer cells),
:mod:`.evaluate` (exact values at index points), :mod:`.normal` (hypergeometric normal forms on a
cell), :mod:`.blocks` (sums over control points), :mod:`.check` (certificates).
"""

from .check import (
    FIXED,
    GENERAL,
    NONE,
    REFUTED,
    Judgement,
    Statement,
    check,
    inducted,
    merged,
    peeled,
    reduced,
    telescoped,
)
from .terms import Undefined, Unsupported, from_json, from_sympy

__all__ = ["check", "inducted", "merged", "peeled", "reduced", "telescoped", "Judgement",
           "Statement", "from_json", "from_sympy", "Undefined", "Unsupported", "GENERAL", "FIXED",
           "REFUTED", "NONE"]
