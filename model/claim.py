"""The claim model: what a claim of a source document is, and the verdicts it can get.

A :class:`Claim` reads like the lecture: an id ``key:label``, its :class:`Source`, its
:class:`Kind`, the statement **as printed** (SymPy objects, rendered to LaTeX), the domains of its
symbols, the claims it uses, the strategy that proves it, an independent numeric encoding of
both sides (``numeric``), and the verdict it is expected to get.  A printed formula known to be
false is expected ``REFUTED`` and names the claim that corrects it.
"""

from __future__ import annotations

import enum
from collections.abc import Callable
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

import sympy as sp


class Kind(enum.StrEnum):
    IDENTITY = "identity"
    SET_EQUALITY = "set equality"
    INEQUALITY = "inequality"
    EQUIVALENCE = "equivalence"
    DEFINITION = "definition"
    LIMIT = "limit"
    CLASSIFICATION = "classification"
    ALGORITHM = "algorithm equivalence"


class Verdict(enum.StrEnum):
    """Verdicts, strongest first; ``rank`` orders the proved ones (never inflated)."""

    PROVED_GENERAL = "PROVED_GENERAL"
    PROVED_FIXED = "PROVED_FIXED"
    REFUTED = "REFUTED"
    NUMERIC_ONLY = "NUMERIC_ONLY"
    UNKNOWN = "UNKNOWN"
    CONFLICT = "CONFLICT"
    TIMEOUT = "TIMEOUT"
    ERROR = "ERROR"

    @property
    def rank(self) -> int:
        return {"PROVED_GENERAL": 4, "PROVED_FIXED": 3, "REFUTED": 3, "NUMERIC_ONLY": 2,
                "UNKNOWN": 1}.get(self.value, 0)


@dataclass(frozen=True)
class Source:
    """Where a claim stands: citation key, section, the printed label, a short location text."""

    key: str
    section: str
    label: str
    where: str

    def __str__(self) -> str:
        return f"{self.key} {self.section} {self.label}: {self.where}"


# -- symbol domains ------------------------------------------------------------------------


@dataclass(frozen=True)
class Natural:
    """A degree or count ``n >= lo`` (integers)."""

    lo: int = 0

    def __str__(self) -> str:
        return f"integer >= {self.lo}"


@dataclass(frozen=True)
class IndexRange:
    """An index ``lo <= i <= hi`` with bounds affine in other index symbols (``hi = None``: no
    upper bound, ``nu >= n + 1``)."""

    lo: Any
    hi: Any

    def __str__(self) -> str:
        return f"integer >= {self.lo}" if self.hi is None else f"integer in [{self.lo}, {self.hi}]"


@dataclass(frozen=True)
class Interval:
    """A real parameter in ``[lo, hi]``."""

    lo: Any = 0
    hi: Any = 1

    def __str__(self) -> str:
        return f"real in [{self.lo}, {self.hi}]"


@dataclass(frozen=True)
class Positive:
    """A real parameter ``> 0`` (a weight, a length)."""

    def __str__(self) -> str:
        return "real > 0"


@dataclass(frozen=True)
class Real:
    """Any real number."""

    def __str__(self) -> str:
        return "real"


@dataclass(frozen=True)
class Points:
    """Indexed control points: independent symbolic points of R^dim."""

    dim: int = 3

    def __str__(self) -> str:
        return f"independent points of R^{self.dim}"


@dataclass(frozen=True)
class Weights:
    """Indexed weights ``w[j]``: independent positive reals (of a rational curve)."""

    def __str__(self) -> str:
        return "independent positive reals"


@dataclass(frozen=True)
class Triangle:
    """A pair ``(x, y)`` with ``x, y >= 0, x + y <= 1`` (the domain Delta)."""

    def __str__(self) -> str:
        return "(x, y) in the triangle x, y >= 0, x + y <= 1"


@dataclass(frozen=True)
class Derived:
    """Parameters defined by relations from others (e.g. ``(s, t)`` by (6) from ``(u, v)``)."""

    text: str

    def __str__(self) -> str:
        return self.text


@dataclass
class Claim:
    id: str
    title: str
    source: Source
    kind: Kind
    statement: Any
    symbols: dict[Any, Any]
    strategy: Any
    numeric: Callable[..., Any] | None = None
    uses: tuple[str, ...] = ()
    expect: Verdict = Verdict.PROVED_GENERAL
    corrected_by: str | None = None
    corrects: str | None = None
    latex: str | None = None
    note: str = ""
    extra: dict[str, Any] = field(default_factory=dict)

    @property
    def doc(self) -> str:
        return self.id.split(":", 1)[0]

    @property
    def label(self) -> str:
        return self.id.split(":", 1)[1]

    def statement_latex(self) -> str:
        if self.latex:
            return self.latex
        st = self.statement
        if isinstance(st, (list, tuple)):
            return r",\quad ".join(sp.latex(s) for s in st)
        if hasattr(st, "latex"):
            return st.latex()
        return sp.latex(st)

    def canonical(self) -> str:
        """A canonical text of the statement and of what the strategy proves (regression key).

        SymPy objects are written with ``srepr`` and the strategy's callables (fixed-degree
        builders, nets, witnesses) by their source (:func:`canonical_text`); the numeric encoding
        is not part of it (it cross-checks what is proved, it is not proved).
        """
        return canonical_text(self.statement) + " || " + self.statement_latex() + " || " + canonical_text(
            self.strategy)


def canonical_text(obj: Any) -> str:
    """A text of ``obj`` that is the same in every process and run: SymPy objects by ``srepr``,
    dataclasses field by field, and callables (builders, nets, witnesses) by their source and
    the source of the casteljau functions they call, their defaults and captured values."""
    import dataclasses

    if isinstance(obj, sp.Basic):
        return sp.srepr(obj)
    if isinstance(obj, (list, tuple)):
        return "(" + ", ".join(canonical_text(o) for o in obj) + ")"
    if isinstance(obj, (set, frozenset)):
        return "{" + ", ".join(sorted(canonical_text(o) for o in obj)) + "}"
    if isinstance(obj, dict):
        return "{" + ", ".join(f"{canonical_text(k)}: {canonical_text(v)}" for k, v in sorted(
            obj.items(), key=lambda kv: str(kv[0]))) + "}"
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        parts = [f"{f.name}={canonical_text(getattr(obj, f.name))}" for f in dataclasses.fields(obj)]
        return f"{type(obj).__name__}(" + ", ".join(parts) + ")"
    if obj is None or isinstance(obj, (str, int, float, bool, Fraction)):
        return repr(obj)
    if isinstance(obj, enum.Enum):
        return f"{type(obj).__name__}.{obj.name}"
    if isinstance(obj, type):
        return f"<class {obj.__qualname__}>"
    if callable(obj):
        return _callable_text(obj)
    return f"<{type(obj).__name__}>"  # no addresses: the text is the same in every process


_FN_TEXT: dict[Any, str] = {}
_ACTIVE: set[int] = set()  # the functions being written now, whatever the path to them


def _callable_text(f: Any) -> str:
    """A function by its source (whitespace folded, so a re-indentation is no change), the
    casteljau functions it names (followed, once each), its defaults and its closure."""
    import functools
    import inspect
    import types

    if isinstance(f, functools.partial):
        return (f"partial({_callable_text(f.func)}, {canonical_text(f.args)}, "
                f"{canonical_text(f.keywords)})")
    if inspect.ismethod(f):
        return f"method({canonical_text(f.__self__)}, {_callable_text(f.__func__)})"
    if not isinstance(f, types.FunctionType):
        return f"<{type(f).__qualname__}>"
    try:
        return _FN_TEXT[f]
    except (KeyError, TypeError):
        pass
    if id(f) in _ACTIVE:  # a cycle (a recursive closure, mutually recursive helpers)
        return f"<recursive {f.__qualname__}>"
    _ACTIVE.add(id(f))
    try:
        return _function_text(f)
    finally:
        _ACTIVE.discard(id(f))


def _function_text(f: Any) -> str:
    import inspect
    import types

    try:
        src = " ".join(inspect.getsource(f).split())
    except (OSError, TypeError):
        src = f"<no source {f.__qualname__}>"

    def names(code: types.CodeType) -> set[str]:
        out = set(code.co_names)
        for c in code.co_consts:
            if isinstance(c, types.CodeType):
                out |= names(c)
        return out

    called = []
    for name in sorted(names(f.__code__)):
        g = f.__globals__.get(name)
        if isinstance(g, types.FunctionType) and g.__module__.startswith("casteljau.") and g is not f:
            called.append(f"{name}: {_callable_text(g)}")
        elif isinstance(g, (sp.Basic, str, int, Fraction)) and not isinstance(g, bool):
            called.append(f"{name} = {canonical_text(g)}")
    cells = [canonical_text(c.cell_contents) for c in (f.__closure__ or ()) if _filled(c)]
    text = (f"fn {f.__module__}.{f.__qualname__}: {src} | defaults {canonical_text(f.__defaults__)} "
            f"{canonical_text(f.__kwdefaults__)} | closure {cells} | uses [{'; '.join(called)}]")
    if "<recursive " not in text:  # a text cut at a cycle depends on where it was entered
        _FN_TEXT[f] = text
    return text


def _filled(cell: Any) -> bool:
    try:
        cell.cell_contents  # noqa: B018 - an empty cell raises
    except ValueError:
        return False
    return True


def claim(*, doc: str, label: str, title: str, section: str, printed: str, where: str,
          statement: Any, symbols: dict[Any, Any], strategy: Any, expect: Verdict,
          kind: Kind = Kind.IDENTITY, numeric: Callable[..., Any] | None = None,
          latex: str | None = None, uses: tuple[str, ...] = (), corrected_by: str | None = None,
          corrects: str | None = None, note: str = "", extra: dict[str, Any] | None = None) -> Claim:
    """The one constructor of a document's claim, every argument by keyword: the id is
    ``doc:label``, the source ``(section, printed label, where)``, and ``expect`` is always
    stated (a document binds ``doc`` once: ``claim = functools.partial(claim, doc=KEY)``).

    >>> c = claim(doc="notes", label="eq1", title="t", section="1", printed="(1)", where="w",
    ...           statement=sp.Eq(sp.Symbol("x"), sp.Symbol("x")), symbols={}, strategy=None,
    ...           expect=Verdict.PROVED_GENERAL)
    >>> c.id, str(c.source)
    ('notes:eq1', 'notes 1 (1): w')
    """
    return Claim(id=f"{doc}:{label}", title=title, source=Source(doc, section, printed, where),
                 kind=kind, statement=statement, symbols=symbols, strategy=strategy,
                 numeric=numeric, uses=tuple(uses), expect=expect, corrected_by=corrected_by,
                 corrects=corrects, latex=latex, note=note, extra=dict(extra or {}))


def awaiting_kernel(claims: list[Claim], pending: dict[str, tuple[Verdict, str]]) -> list[Claim]:
    """Claims whose argument the kernel cannot check yet (by label): the expected verdict is the
    one the kernel gives, and the note says what is missing.  An earlier prover's proof of such a
    claim is kept in its record as untrusted evidence, never as its verdict."""
    by = {c.label: c for c in claims}
    unknown = sorted(set(pending) - set(by))
    if unknown:
        raise ValueError(f"awaiting_kernel: no claim {unknown[0]!r} here")
    for label, (verdict, why) in pending.items():
        c = by[label]
        c.expect = verdict
        c.note = (c.note + " " if c.note else "") + "Not yet checked by the kernel: " + why
    return claims
