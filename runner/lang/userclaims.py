r"""A lecturer's own claims: TOML claim files, validated, turned into engine claims, and checked.

A claim file (``*.claims.toml``) has a ``[document]`` (``key``, ``title``), the declared
``[symbols]``, any number of ``[[claim]]`` (``lhs``/``rhs`` in SymPy-like syntax or one LaTeX
equation ``latex``) and ``[[derivation]]`` (``steps``, each equal to the next); see
``examples/bernstein.claims.toml`` and the README ("Your own claims").

Symbols: ``{ type = "real", min = "0", max = "1" }`` (an interval; no bounds: any real),
``{ type = "positive" }`` (> 0), ``{ type = "integer", min = "0" }`` (a degree),
``{ type = "integer", min = "0", max = "n" }`` (an index; bounds affine in other integers),
``{ type = "points", dim = 3 }`` (independent control points ``b[j]``).  A claim or a derivation
may narrow a domain for itself with ``where = { n = { min = "1" } }``.

Each claim, and each consecutive pair of steps of a derivation (id ``key:deriv/step2->3``),
becomes a :class:`~casteljau.model.claim.Claim` run by the project's engine: sums over declared
points by :class:`~casteljau.strategies.core.SumIdentity`, index identities (integer symbols,
no points) by :class:`~casteljau.strategies.core.TermIdentity`, identities in continuous
symbols only by :class:`~casteljau.strategies.core.PolyIdentity`; the numeric cross-check is the
independent mpmath evaluator :mod:`casteljau.numeric.expr` on the same parsed formula.  A method
that cannot handle a formula reports "failed" (never "proved"), so the verdict falls to the
level the other methods support.

``expect = "proved"`` (default) is met by PROVED_GENERAL or PROVED_FIXED; ``"proved_general"``,
``"proved_fixed"``, ``"refuted"`` and ``"numeric_only"`` ask for that verdict exactly.

Errors in a file (invalid TOML, an unknown key, an undeclared symbol, an unparsable formula, a
bad domain) are a :class:`ClaimFileError`: one line ``FILE:LINE:COLUMN: what is wrong``.
"""

from __future__ import annotations

import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import sympy as sp

from casteljau.model.claim import (
    Claim,
    IndexRange,
    Interval,
    Kind,
    Natural,
    Points,
    Positive,
    Real,
    Source,
    Verdict,
    Weights,
)
from casteljau.runner.lang import exprparse as ep
from casteljau.runner.lang import vocabulary as voc
from casteljau.runner.lang.methods import (
    UserNonneg,
    UserNumericOnly,
    UserPolyIdentity,
    UserSign,
    UserSquares,
    UserSumIdentity,
    UserTermIdentity,
    _as_square,
    _doit_numeric_sums,
)
from casteljau.runner.lang.numeric_side import _Encoding
from casteljau.runner.lang.sizes import TooLarge, check_sizes
from casteljau.symbolic.functions import unfold
from casteljau.symbolic.linear import LinearDomain

__all__ = ["ClaimFileError", "Document", "load", "loads", "finish_record", "localize",
           "EXPECT"]

TOP_KEYS = ("document", "symbols", "claim", "derivation")
DOC_KEYS = ("key", "title", "source", "note")
SYMBOL_KEYS = ("type", "min", "max", "dim")
CLAIM_KEYS = ("id", "title", "source", "lhs", "rhs", "relation", "latex", "expect", "note",
              "where", "assume")
DERIV_KEYS = ("id", "title", "source", "steps", "expect", "note", "where", "assume")
#: the relation signs of an ``assume`` condition (a chain like ``0 < i < n`` is read pairwise)
_COND_SIGN = re.compile(r"<=|>=|!=|==|<|>|=|\\(?:leqslant|geqslant|leq|geq|le|ge|neq|ne|lt|gt)"
                        r"(?![A-Za-z])")
TYPES = ("real", "integer", "positive", "points", "weights")
EXPECT: dict[str, tuple[Verdict, tuple[str, ...]]] = {
    "proved": (Verdict.PROVED_GENERAL, ("PROVED_GENERAL", "PROVED_FIXED")),
    "proved_general": (Verdict.PROVED_GENERAL, ("PROVED_GENERAL",)),
    "proved_fixed": (Verdict.PROVED_FIXED, ("PROVED_FIXED",)),
    "refuted": (Verdict.REFUTED, ("REFUTED",)),
    "numeric_only": (Verdict.NUMERIC_ONLY, ("NUMERIC_ONLY",)),
}
_NAME = re.compile(r"[A-Za-z][A-Za-z0-9]*\Z")
#: the keys a counterexample has beside a point's coordinates: a symbol so named would be one
COUNTEREXAMPLE_KEYS = ("lhs", "rhs", "undefined", "difference", "value", "note")
_ID = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.\-]*\Z")


class ClaimFileError(ValueError):
    """A claim file that cannot be read; ``str()`` is ``FILE:LINE:COLUMN: message``."""

    def __init__(self, file: str, line: int, column: int, message: str) -> None:
        super().__init__(f"{file}:{line}:{column}: {message}")
        self.file, self.line, self.column, self.message = file, line, column, message


# -- where things are in the raw text -------------------------------------------------------------
class Locator:
    """Line and column of keys, values and string contents in the raw TOML text."""

    _HEADER2 = re.compile(r"\s*\[\[\s*([A-Za-z0-9_\-]+)\s*\]\]")
    _HEADER1 = re.compile(r"\s*\[\s*([A-Za-z0-9_\-]+)\s*\]")
    _KEY = re.compile(r"\s*([A-Za-z0-9_\-]+|\"[^\"]*\"|'[^']*')\s*=")
    _SUBKEY = re.compile(r"([A-Za-z0-9_\-]+)\s*=")

    def __init__(self, text: str) -> None:
        self.text = text
        self.keys: dict[tuple, int] = {}
        self.values: dict[tuple, int] = {}
        counts: dict[str, int] = {}
        path: tuple = ()
        offset = 0
        for line in text.splitlines(keepends=True):
            m2, m1 = self._HEADER2.match(line), self._HEADER1.match(line)
            if m2:
                name = m2.group(1)
                counts[name] = counts.get(name, 0) + 1
                path = (name, counts[name] - 1)
                self.keys.setdefault(path, offset + m2.start(1))
                self.keys.setdefault((name,), offset + m2.start(1))
            elif m1:
                path = (m1.group(1),)
                self.keys.setdefault(path, offset + m1.start(1))
            else:
                mk = self._KEY.match(line)
                if mk:
                    key = mk.group(1).strip("\"'")
                    kp = (*path, key)
                    self.keys.setdefault(kp, offset + mk.start(1))
                    self.values.setdefault(kp, offset + mk.end())
                    rest = line[mk.end():]
                    brace = rest.find("{")
                    if brace >= 0 and rest[:brace].strip() == "":
                        start = mk.end() + brace
                        for ms in self._SUBKEY.finditer(line, start):
                            sub = (*kp, ms.group(1))
                            self.keys.setdefault(sub, offset + ms.start(1))
                            self.values.setdefault(sub, offset + ms.end())
            offset += len(line)

    def linecol(self, off: int) -> tuple[int, int]:
        off = max(0, min(off, len(self.text)))
        line = self.text.count("\n", 0, off) + 1
        col = off - (self.text.rfind("\n", 0, off) + 1) + 1
        return line, col

    def key(self, *path: Any) -> tuple[int, int]:
        """Position of a key (or of the nearest enclosing key or table that is found)."""
        p = tuple(path)
        while p:
            if p in self.keys:
                return self.linecol(self.keys[p])
            p = p[:-1]
        return 1, 1

    def value(self, *path: Any) -> tuple[int, int]:
        if tuple(path) in self.values:
            off = self.values[tuple(path)]
            while off < len(self.text) and self.text[off] in " \t":
                off += 1
            return self.linecol(off)
        return self.key(*path)

    def string(self, path: tuple, k: int = 0, pos: int = 0) -> tuple[int, int]:
        """Position of character ``pos`` of the ``k``-th string of the value at ``path``."""
        if path not in self.values:
            return self.key(*path)
        text, i, found = self.text, self.values[path], -1
        while i < len(text):
            ch = text[i]
            if ch == "#":
                nl = text.find("\n", i)
                i = len(text) if nl < 0 else nl
                continue
            if ch in "'\"":
                q = ch * 3 if text.startswith(ch * 3, i) else ch
                start = i + len(q)
                if q == ch * 3 and text.startswith("\n", start):
                    start += 1
                end = start
                while end < len(text) and not text.startswith(q, end):
                    end += 2 if ch == '"' and text[end] == "\\" else 1
                found += 1
                if found == k:
                    return self.linecol(self._raw_offset(start, end, pos, ch == '"'))
                i = end + len(q)
                continue
            if ch in "\n]" and found >= 0 and ch == "]":
                break
            i += 1
        return self.value(*path)

    def _raw_offset(self, start: int, end: int, pos: int, basic: bool) -> int:
        if not basic:
            return start + pos
        i, decoded = start, 0
        while i < end and decoded < pos:
            if self.text[i] == "\\":
                nxt = self.text[i + 1:i + 2]
                i += {"u": 6, "U": 10}.get(nxt, 2)
            else:
                i += 1
            decoded += 1
        return i


# -- the parsed document --------------------------------------------------------------------------
@dataclass
class SymbolDecl:
    name: str
    type: str
    spec: dict[str, Any]
    obj: Any  # sp.Symbol or sp.IndexedBase


@dataclass
class Statement:
    """One user claim or one step pair of a derivation, parsed."""

    id: str
    label: str
    source: str
    lhs: Any
    rhs: Any
    lhs_text: str
    rhs_text: str
    expect: str
    note: str
    latex: str | None
    where: dict[str, dict[str, Any]]
    derivation: str | None = None
    step: tuple[int, int] | None = None
    title: str = ""
    line: int = 1
    rel: str = "="  #: the claim's relation: = <= < >= > !=
    #: ``assume``: (text, (g, ...), (h, ...)) per condition: each ``g >= 0`` affine in the
    #: integers, each ``h != 0`` affine (``i != j``, an open end of an interval, ``u != v``)
    assume: tuple[tuple[str, tuple[Any, ...], tuple[Any, ...]], ...] = ()


@dataclass
class Document:
    path: str
    key: str
    title: str
    symbols: dict[str, SymbolDecl]
    statements: list[Statement]
    derivations: dict[str, list[str]] = field(default_factory=dict)  # id -> claim ids in order
    claims: list[Claim] = field(default_factory=list)

    def claim_ids(self) -> list[str]:
        return [c.id for c in self.claims]


def load(path: str | Path) -> Document:
    """Read and validate one claim file; raises :class:`ClaimFileError`."""
    name = str(path)
    try:
        raw = Path(path).read_bytes()
    except OSError as exc:
        raise ClaimFileError(name, 1, 1, f"cannot read the file: {exc.strerror}") from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = raw.count(b"\n", 0, exc.start) + 1
        col = exc.start - (raw.rfind(b"\n", 0, exc.start) + 1) + 1
        raise ClaimFileError(name, line, col, "invalid TOML: not UTF-8") from None
    return loads(text, name)


def loads(text: str, file: str = "<claims>") -> Document:
    """Validate a claim file given as text (``file`` names it in messages)."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        msg = str(exc)
        m = re.search(r"\(at line (\d+), column (\d+)\)", msg)
        line, col = (int(m.group(1)), int(m.group(2))) if m else (1, 1)
        msg = re.sub(r"\s*\(at (line \d+, column \d+|end of document)\)", "", msg)
        if not m and "end of document" in str(exc):
            line, col = Locator(text).linecol(len(text))
        raise ClaimFileError(file, line, col, f"invalid TOML: {msg}") from None
    return _Builder(text, file, data).build()


class _Builder:
    def __init__(self, text: str, file: str, data: dict[str, Any]) -> None:
        self.text, self.file, self.data = text, file, data
        self.loc = Locator(text)

    def fail(self, where: tuple[int, int], message: str) -> ClaimFileError:
        return ClaimFileError(self.file, where[0], where[1], message)

    # -- structure ---------------------------------------------------------------------------
    def _known(self, table: dict[str, Any], allowed: tuple[str, ...], path: tuple, what: str) -> None:
        for k in table:
            if k not in allowed:
                raise self.fail(self.loc.key(*path, k),
                                f"unknown key '{k}' in {what} (expected one of: {', '.join(allowed)})")

    def _str(self, table: dict[str, Any], key: str, path: tuple, what: str,
             required: bool = True) -> str | None:
        if key not in table:
            if required:
                raise self.fail(self.loc.key(*path), f"missing '{key}' in {what}")
            return None
        val = table[key]
        if not isinstance(val, str):
            raise self.fail(self.loc.value(*path, key), f"'{key}' in {what} must be a string")
        return val

    def build(self) -> Document:
        d = self.data
        self._known(d, TOP_KEYS, (), "the file")
        if "document" not in d or not isinstance(d["document"], dict):
            raise self.fail((1, 1), "missing [document] table (with key = \"...\")")
        doc = d["document"]
        self._known(doc, DOC_KEYS, ("document",), "[document]")
        key = self._str(doc, "key", ("document",), "[document]")
        if not re.fullmatch(r"[A-Za-z][A-Za-z0-9_\-]*", key or ""):
            raise self.fail(self.loc.value("document", "key"),
                            f"bad document key {key!r} (letters, digits, _ and -)")
        title = self._str(doc, "title", ("document",), "[document]", required=False) or key
        symbols = self._symbols(d.get("symbols", {}))
        self.symbols = symbols
        statements: list[Statement] = []
        derivations: dict[str, list[str]] = {}
        seen: dict[str, tuple] = {}
        for kind in ("claim", "derivation"):
            items = d.get(kind, [])
            if not isinstance(items, list):
                raise self.fail(self.loc.key(kind), f"'{kind}' must be an array of tables "
                                                    f"([[{kind}]])")
            for idx, item in enumerate(items):
                path = (kind, idx)
                if not isinstance(item, dict):
                    raise self.fail(self.loc.key(*path), f"each [[{kind}]] must be a table")
                what = f"[[{kind}]] #{idx + 1}"
                self._known(item, CLAIM_KEYS if kind == "claim" else DERIV_KEYS, path, what)
                cid = self._str(item, "id", path, what)
                if not _ID.fullmatch(cid):
                    raise self.fail(self.loc.value(*path, "id"),
                                    f"bad id {cid!r} (letters, digits, _ . -)")
                if cid in seen:
                    raise self.fail(self.loc.value(*path, "id"), f"duplicate id '{cid}'")
                seen[cid] = path
                if kind == "claim":
                    statements.append(self._claim(key, item, path, what))
                else:
                    steps = self._derivation(key, item, path, what)
                    statements += steps
                    derivations[cid] = [s.id for s in steps]
        out = Document(self.file, key, title, symbols, statements, derivations)
        out.claims = [self._engine_claim(key, st) for st in statements]
        return out

    # -- symbols -----------------------------------------------------------------------------
    def _symbols(self, table: Any) -> dict[str, SymbolDecl]:
        if not isinstance(table, dict):
            raise self.fail(self.loc.key("symbols"), "[symbols] must be a table")
        out: dict[str, SymbolDecl] = {}
        for name, spec in table.items():
            path = ("symbols", name)
            if not _NAME.fullmatch(name) or name in ep.FUNCTIONS or name in ("Sum", "sum"):
                raise self.fail(self.loc.key(*path), f"bad symbol name '{name}' (a letter, then "
                                                     "letters or digits; not a function name)")
            if name in COUNTEREXAMPLE_KEYS:
                raise self.fail(self.loc.key(*path), f"bad symbol name '{name}': reserved, it "
                                                     "names a part of a counterexample ("
                                                     + ", ".join(COUNTEREXAMPLE_KEYS) + ")")
            if not isinstance(spec, dict):
                raise self.fail(self.loc.value(*path), f"symbol '{name}' must be an inline table "
                                                       "like { type = \"real\" }")
            self._known(spec, SYMBOL_KEYS, path, f"symbol '{name}'")
            typ = spec.get("type")
            if typ is None:
                raise self.fail(self.loc.key(*path), f"bad domain for '{name}': missing type "
                                                     f"({', '.join(TYPES)})")
            if typ not in TYPES:
                raise self.fail(self.loc.value(*path, "type"), f"bad domain for '{name}': unknown "
                                                               f"type {typ!r} ({', '.join(TYPES)})")
            if typ == "integer":
                obj: Any = sp.Symbol(name, integer=True)
            elif typ in ("points", "weights"):
                obj = sp.IndexedBase(name)
            elif typ == "positive":
                obj = sp.Symbol(name, positive=True)
            else:
                obj = sp.Symbol(name, real=True)
            out[name] = SymbolDecl(name, typ, dict(spec), obj)
        for decl in out.values():  # check every domain once, with all names known
            self._domain(decl, decl.spec, ("symbols", decl.name), out)
        return out

    def _bound(self, decl: SymbolDecl, key: str, spec: dict[str, Any], path: tuple,
               symbols: dict[str, SymbolDecl]) -> Any:
        val = spec[key]
        name = decl.name
        where = self.loc.value(*path, key)
        if isinstance(val, bool) or not isinstance(val, (str, int)):
            raise self.fail(where, f"bad domain for '{name}': {key} must be a string like \"0\"")
        text = str(val)
        try:
            ast = ep.parse_sympy_like(text)
        except ep.ParseError as exc:
            pos = self.loc.string(path + (key,), 0, exc.pos) if isinstance(val, str) else where
            raise self.fail(pos, f"bad domain for '{name}': unparsable {key}: {exc.message}") from None
        if decl.type in ("real", "positive"):
            if ep.free_names(ast) or any(isinstance(x, ep.Call | ep.Index | ep.Sum) for x in ep.walk(ast)):
                raise self.fail(where, f"bad domain for '{name}': {key} of a real symbol must be a "
                                       "rational number")
            value = ep.to_sympy(ast, {})
            if not value.is_Rational:  # 1/0, 0/0, 2**(1/2)
                raise self.fail(where, f"bad domain for '{name}': {key} of a real symbol must be a "
                                       f"rational number, not {value}")
            return value
        for s in ep.free_names(ast):
            other = symbols.get(s.name)
            if other is None:
                pos = self.loc.string(path + (key,), 0, s.pos) if isinstance(val, str) else where
                raise self.fail(pos, f"bad domain for '{name}': undeclared symbol '{s.name}' in {key}")
            if other.type != "integer" or other.name == name:
                pos = self.loc.string(path + (key,), 0, s.pos) if isinstance(val, str) else where
                raise self.fail(pos, f"bad domain for '{name}': {key} may use only other "
                                       f"integer symbols, not '{s.name}'")
        expr = ep.to_sympy(ast, {k: v.obj for k, v in symbols.items()})
        ints = sorted(expr.free_symbols, key=str)
        if ints:
            poly = sp.Poly(expr, *ints)
            if poly.total_degree() > 1 or any(not c.is_Integer for c in poly.coeffs()):
                raise self.fail(where, f"bad domain for '{name}': {key} must be affine with integer "
                                       "coefficients in the other integer symbols")
        elif not expr.is_Integer:
            raise self.fail(where, f"bad domain for '{name}': {key} of an integer must be an integer")
        return expr

    def _domain(self, decl: SymbolDecl, spec: dict[str, Any], path: tuple,
                symbols: dict[str, SymbolDecl]) -> Any:
        name, typ = decl.name, decl.type
        if typ == "weights":
            for k in ("min", "max", "dim"):
                if k in spec:
                    raise self.fail(self.loc.key(*path, k), f"bad domain for '{name}': weights "
                                                            "are positive reals, without bounds")
            return Weights()
        if typ == "points":
            for k in ("min", "max"):
                if k in spec:
                    raise self.fail(self.loc.key(*path, k), f"bad domain for '{name}': points take "
                                                            "only dim")
            dim = spec.get("dim", 3)
            if isinstance(dim, bool) or not isinstance(dim, int) or not 1 <= dim <= 16:
                raise self.fail(self.loc.value(*path, "dim"),
                                f"bad domain for '{name}': dim must be an integer 1..16")
            return Points(dim)
        if "dim" in spec:
            raise self.fail(self.loc.key(*path, "dim"), f"bad domain for '{name}': only points "
                                                        "have dim")
        lo = self._bound(decl, "min", spec, path, symbols) if "min" in spec else None
        hi = self._bound(decl, "max", spec, path, symbols) if "max" in spec else None
        if typ == "positive":
            if lo is not None or hi is not None:
                raise self.fail(self.loc.key(*path, "min" if lo is not None else "max"),
                                f"bad domain for '{name}': a positive symbol takes no bounds")
            return Positive()
        if typ == "real":
            if (lo is None) != (hi is None):
                raise self.fail(self.loc.key(*path), f"bad domain for '{name}': give both min and "
                                                     "max, or neither (type = \"positive\" for > 0)")
            if lo is None:
                return Real()
            if not lo < hi:
                raise self.fail(self.loc.value(*path, "max"),
                                f"bad domain for '{name}': empty interval [{lo}, {hi}]")
            return Interval(lo, hi)
        if lo is None:
            raise self.fail(self.loc.key(*path), f"bad domain for '{name}': an integer symbol needs "
                                                 "min")
        if hi is None:  # a degree n >= 0, or an integer above another: nu >= n + 1
            return Natural(int(lo)) if lo.is_Integer else IndexRange(lo, None)
        if lo.is_Integer and hi.is_Integer and lo > hi:
            raise self.fail(self.loc.value(*path, "max"),
                            f"bad domain for '{name}': empty range {lo}..{hi}")
        return IndexRange(lo, hi)

    def _where(self, item: dict[str, Any], path: tuple) -> dict[str, dict[str, Any]]:
        where = item.get("where", {})
        if not isinstance(where, dict):
            raise self.fail(self.loc.value(*path, "where"), "'where' must be a table like "
                                                           "{ n = { min = \"1\" } }")
        out = {}
        for name, spec in where.items():
            wpath = (*path, "where")
            if name not in self.symbols:
                raise self.fail(self.loc.key(*wpath, name), f"undeclared symbol '{name}' in where")
            if not isinstance(spec, dict):
                raise self.fail(self.loc.key(*wpath, name), f"where.{name} must be a table")
            for k in spec:
                if k not in ("min", "max"):
                    raise self.fail(self.loc.key(*wpath, name), f"unknown key '{k}' in where.{name} "
                                                                "(expected one of: min, max)")
            decl = self.symbols[name]
            merged = {**decl.spec, **spec}
            self._domain(decl, merged, wpath + (name,), self.symbols)
            out[name] = merged
        return out

    # -- statements --------------------------------------------------------------------------
    def _assume(self, item: dict[str, Any], path: tuple) -> tuple[tuple[str, tuple, tuple], ...]:
        """``assume = ["nu > n", "0 < i < n", '0 < t \\le 1', "u != v"]``: relations (SymPy-like
        or LaTeX, a chain read pairwise) between integer expressions, each an affine constraint
        ``g >= 0`` of the index domain (a strict ``a < b`` of integers is ``b - a - 1 >= 0``),
        except ``i != j``, or between real ones: an open end of a real symbol's interval
        (``0 < t``) or ``u != v``; ``!=`` and an open end are each a nonzero hypothesis ``h != 0``
        (the claim is made where every one holds).  An inner bound of a real interval and other
        real inequalities are file errors: a real domain is an interval."""
        conds = item.get("assume", [])
        apath = (*path, "assume")
        if isinstance(conds, str):
            conds = [conds]
        if not isinstance(conds, list) or not all(isinstance(c, str) for c in conds):
            raise self.fail(self.loc.value(*apath), "'assume' must be a list of conditions like "
                                                    "[\"nu > n\", \"0 < i < n\"]")
        table = {k: v.obj for k, v in self.symbols.items()}
        out = []
        for k, text in enumerate(conds):
            signs = list(_COND_SIGN.finditer(text))
            if not signs:
                raise self.fail(self.loc.string(apath, k), f"bad condition {text!r}: a relation "
                                                           "like 'nu > n' or '0 < i < n'")
            cuts = [0, *(x for m in signs for x in (m.start(), m.end())), len(text)]
            sides = []
            for a, b in zip(cuts[::2], cuts[1::2], strict=True):
                piece = " " * a + text[a:b]  # padded: positions stay those of the whole text
                if not piece.strip():
                    raise self.fail(self.loc.string(apath, k, a), f"bad condition {text!r}: a "
                                                                  "side is missing")
                ast = self._check_names(self._parse(piece, apath, k, None), apath, k)
                for x in ep.walk(ast):
                    if isinstance(x, ep.Sym) and self.symbols[x.name].type in ("points", "weights"):
                        raise self.fail(self.loc.string(apath, k, x.pos),
                                        f"condition {text!r}: '{x.name}' is {self.symbols[x.name].type}"
                                        "; a condition relates integer or real symbols")
                    if isinstance(x, ep.Call | ep.Index | ep.Sum):
                        raise self.fail(self.loc.string(apath, k, ep.first_pos(x)),
                                        f"condition {text!r}: integers, + - * and numbers only")
                sides.append(ep.to_sympy(ast, table))
            gs: list[Any] = []
            hs: list[Any] = []
            for m, left, right in zip(signs, sides, sides[1:], strict=False):
                rel = {**ep.RELATIONS, "\\lt": "<", "\\gt": ">"}[m.group(0)]
                d = sp.expand(right - left if rel in ("<=", "<", "=") else left - right)
                ints = sorted(d.free_symbols, key=str)
                if not ints:
                    raise self.fail(self.loc.string(apath, k, m.start()),
                                    f"condition {text!r}: no symbol on either side")
                where = self.loc.string(apath, k, m.start())
                kinds = {self.symbols[str(x)].type for x in ints}
                if kinds != {"integer"}:
                    if "integer" in kinds:
                        raise self.fail(where, f"condition {text!r}: it relates integer and real "
                                               "symbols (a condition relates one kind)")
                    h = self._real_condition(text, rel, d, item, path, where)
                    hs += [h] if h is not None else []
                    continue
                try:
                    poly = sp.Poly(d, *ints)
                except sp.PolynomialError:
                    raise self.fail(where, f"condition {text!r}: not affine in the integer "
                                           "symbols") from None
                if rel == "!=":  # a hypothesis: the claim is made where d != 0
                    if poly.total_degree() != 1:
                        raise self.fail(where, f"condition {text!r}: not affine in the integer "
                                               "symbols")
                    hs.append(d)
                    continue
                if poly.total_degree() > 1:
                    raise self.fail(self.loc.string(apath, k, m.start()),
                                    f"condition {text!r}: not affine in the integer symbols")
                d = sp.expand(d * sp.ilcm(1, 1, *(sp.fraction(c)[1] for c in poly.coeffs())))
                if rel in ("<", ">"):
                    d -= 1
                gs += [d, -d] if rel == "=" else [d]
            out.append((text, tuple(gs), tuple(hs)))
        return tuple(out)

    def _real_condition(self, text: str, rel: str, d: Any, item: dict[str, Any], path: tuple,
                        where: tuple[int, int]) -> Any:
        """The hypothesis ``h != 0`` of a condition on reals (``d REL 0`` with ``d`` the right
        side minus the left, or the left minus the right for ``>``), or None where the domain
        already says it (``0 <= t``)."""
        xs = sorted(d.free_symbols, key=str)
        try:
            degree = sp.Poly(d, *xs).total_degree()
        except sp.PolynomialError:
            degree = -1
        if degree != 1:
            raise self.fail(where, f"condition {text!r}: not affine in the real symbols")
        if rel == "!=":
            return d
        if rel == "=" or len(xs) != 1:
            raise self.fail(where, f"condition {text!r}: a real domain is an interval; only an "
                                   "open end ('0 < t') or '!=' is a condition on reals")
        x = xs[0]
        a = d.coeff(x)
        r = -d.subs(x, 0) / a
        decl = self.symbols[str(x)]
        dom = self._domain(decl, self._where(item, path).get(str(x), decl.spec),
                           ("symbols", str(x)), self.symbols)
        strict = rel in ("<", ">")
        if isinstance(dom, Positive) and a > 0 and r == 0:
            return None  # positive already
        if isinstance(dom, Interval) and (a > 0 and r == dom.lo or a < 0 and r == dom.hi):
            return x - r if strict else None
        raise self.fail(where, f"condition {text!r}: only an end of {x}'s interval can be "
                               f"opened; narrow the interval with min or max instead")

    def _parse(self, text: str, path: tuple, k: int, latex: bool | None) -> Any:
        try:
            if latex is None:
                return ep.parse_any(text)
            return ep.parse_latex(text) if latex else ep.parse_sympy_like(text)
        except ep.ParseError as exc:
            raise self.fail(self.loc.string(path, k, exc.pos),
                            f"unparsable expression: {exc.message}") from None

    def _expect(self, item: dict[str, Any], path: tuple, what: str) -> str:
        exp = self._str(item, "expect", path, what, required=False) or "proved"
        if exp not in EXPECT:
            raise self.fail(self.loc.value(*path, "expect"),
                            f"bad expect {exp!r} (one of: {', '.join(EXPECT)})")
        return exp

    def _claim(self, key: str, item: dict[str, Any], path: tuple, what: str) -> Statement:
        cid = item["id"]
        latex = self._str(item, "latex", path, what, required=False)
        has_lr = "lhs" in item or "rhs" in item
        if latex is not None and has_lr:
            raise self.fail(self.loc.key(*path, "latex"), f"{what}: give lhs and rhs, or latex, "
                                                          "not both")
        if latex is not None and "relation" in item:
            raise self.fail(self.loc.key(*path, "relation"), f"{what}: the relation of a latex "
                                                              "claim is written in it")
        rel = "="
        if latex is not None:
            try:
                lhs, rel, rhs, at, width = ep.parse_latex_relation(latex)
            except ep.ParseError as exc:
                raise self.fail(self.loc.string((*path, "latex"), 0, exc.pos),
                                f"unparsable expression: {exc.message}") from None
            ltext, rtext = latex[:at].strip(), latex[at + width:].strip()
            spans = [((*path, "latex"), 0, lhs), ((*path, "latex"), 0, rhs)]
        else:
            text = self._str(item, "relation", path, what, required=False)
            if text is not None:
                if text not in ep.RELATIONS:
                    raise self.fail(self.loc.value(*path, "relation"), f"bad relation {text!r} "
                                    f"(one of: {', '.join(ep.RELATIONS)})")
                rel = ep.RELATIONS[text]
            for k in ("lhs", "rhs"):
                self._str(item, k, path, what)
            ltext, rtext = item["lhs"], item["rhs"]
            lhs = self._parse(ltext, (*path, "lhs"), 0, False)
            rhs = self._parse(rtext, (*path, "rhs"), 0, False)
            spans = [((*path, "lhs"), 0, lhs), ((*path, "rhs"), 0, rhs)]
        lhs, rhs = (self._check_names(ast, p, k) for p, k, ast in spans)
        self._check_sides(lhs, rhs, self.loc.string(spans[1][0], 0, ep.first_pos(rhs)))
        return Statement(f"{key}:{cid}", cid, item.get("source", "") or "", lhs, rhs, ltext, rtext,
                         self._expect(item, path, what), item.get("note", "") or "", latex,
                         self._where(item, path), title=item.get("title", "") or "",
                         line=self.loc.key(*path, "id")[0], rel=rel,
                         assume=self._assume(item, path))

    def _derivation(self, key: str, item: dict[str, Any], path: tuple, what: str) -> list[Statement]:
        did = item["id"]
        steps = item.get("steps")
        if steps is None:
            raise self.fail(self.loc.key(*path), f"missing 'steps' in {what}")
        if not isinstance(steps, list) or len(steps) < 2 or not all(isinstance(s, str) for s in steps):
            raise self.fail(self.loc.value(*path, "steps"),
                            f"'steps' in {what} must be a list of at least two strings")
        asts = []
        for k, s in enumerate(steps):
            a = self._parse(s, (*path, "steps"), k, None)
            asts.append(self._check_names(a, (*path, "steps"), k))
            if k:
                self._check_sides(asts[k - 1], asts[k], self.loc.string((*path, "steps"), k))
        expect = self._expect(item, path, what)
        where = self._where(item, path)
        assume = self._assume(item, path)
        out = []
        for k in range(len(steps) - 1):
            label = f"{did}/step{k + 1}->{k + 2}"
            latex = None
            out.append(Statement(f"{key}:{label}", label, item.get("source", "") or "", asts[k],
                                 asts[k + 1], steps[k], steps[k + 1], expect,
                                 item.get("note", "") or "", latex, where, derivation=did,
                                 step=(k + 1, k + 2), title=item.get("title", "") or "",
                                 line=self.loc.string((*path, "steps"), k)[0], assume=assume))
        return out

    def _check_names(self, ast: Any, path: tuple, k: int) -> Any:
        """Every name declared and used as declared; returns the AST with its derivatives'
        orders decided (:func:`exprparse.resolve`)."""
        def at(node: ep.Sym) -> tuple[int, int]:
            return self.loc.string(path, k, node.pos)

        def kind(name: str) -> str | None:
            decl = self.symbols.get(name)
            return decl.type if decl is not None else None

        ast = voc.resolve(ast, lambda name: kind(name) == "integer", bernstein_b=kind("B") is None)
        for x in ep.walk(ast):
            if isinstance(x, ep.Call) and x.name == "blossom":
                self._check_blossom(x, path, k)
        try:
            ast = voc.expand_vocabulary(ast)
        except ep.ParseError as exc:
            raise self.fail(self.loc.string(path, k, exc.pos), exc.message) from None
        for x in ep.walk(ast):
            if isinstance(x, (ep.Diff, ep.Integral)) and x.dpos is not None and kind("d"):
                what = ("the derivative d/dt or the fraction d/(d*t)" if isinstance(x, ep.Diff)
                        else "the differential dt or the product d*t")
                raise self.fail(self.loc.string(path, k, x.dpos),
                                f"ambiguous 'd': with the symbol d declared ({kind('d')}) this "
                                f"reads as {what}; write \\mathrm{{d}} for the differential, "
                                "or rename the symbol d")
            for _, order in (x.wrt if isinstance(x, ep.Diff) else ()):
                if isinstance(order, ep.Num) and order.value < 0 or isinstance(
                        order, ep.Neg) and isinstance(order.arg, ep.Num) and order.arg.value > 0:
                    raise self.fail(self.loc.string(path, k, ep.first_pos(order)),
                                    f"a derivative of negative order {ep.show(order)}")
            pairs = ([(v, "a derivative") for v, _ in x.wrt] if isinstance(x, ep.Diff) else
                     [(x.var, "an integral")] if isinstance(x, ep.Integral) else
                     [(x.var, "a substitution")] if isinstance(x, ep.At) else [])
            for v, what in pairs:
                if kind(v.name) not in ("real", "positive"):
                    why = (f"declared {kind(v.name)}" if kind(v.name) else "not declared") if \
                        v.name not in {s.name for s in ep.sum_vars(ast)} else "a summation variable"
                    raise self.fail(at(v), f"{what} needs a real variable, "
                                           f"but '{v.name}' is {why}")
            if isinstance(x, ep.Integral):
                for bnd in (x.lo, x.hi):
                    if any(s.name == x.var.name for s in ep.free_names(bnd)):
                        raise self.fail(self.loc.string(path, k, ep.first_pos(bnd)),
                                        f"an integration bound uses the variable '{x.var.name}' "
                                        "of its own integral")

        bases = {id(x.base) for x in ep.walk(ast) if isinstance(x, ep.Index)}
        for var in ep.sum_vars(ast):
            decl = self.symbols.get(var.name)
            if decl is not None and decl.type != "integer":
                raise self.fail(at(var), f"summation variable '{var.name}' is declared "
                                         f"{decl.type}, not integer")
        for x in ep.walk(ast):
            if isinstance(x, ep.Index):
                decl = self.symbols.get(x.base.name)
                if decl is None:
                    raise self.fail(at(x.base), f"undeclared symbol '{x.base.name}'")
                if decl.type not in ("points", "weights"):
                    raise self.fail(at(x.base), f"'{x.base.name}' is {decl.type}, not points: it "
                                                "cannot be indexed")
        for s in ep.free_names(ast):
            if id(s) in bases:
                continue
            decl = self.symbols.get(s.name)
            if decl is None:
                raise self.fail(at(s), f"undeclared symbol '{s.name}' (declare it under [symbols])")
            if decl.type in ("points", "weights"):
                raise self.fail(at(s), f"'{s.name}' is a family of points: index it, {s.name}[j]")

        self._check_kinds(ast, path, k)
        try:
            check_sizes(ast)
        except TooLarge as exc:
            raise self.fail(self.loc.string(path, k, ep.first_pos(exc.node)), exc.why) from None

        # binomial/factorial arguments, B(i, n, t)'s index and degree, subscripts and summation
        # bounds must be integer expressions: a real symbol there is a file error, not an ERROR
        def is_integer(name: str) -> bool:
            decl = self.symbols.get(name)
            return decl is not None and decl.type == "integer"

        for what, node, bound in ep.integer_slots(ast):
            bad = ep.non_integer(node, is_integer, bound)
            if bad is None:
                continue
            if isinstance(bad, ep.Sym):
                decl = self.symbols.get(bad.name)
                why = f"'{bad.name}' is declared {decl.type if decl else 'nowhere'}"
            elif isinstance(bad, ep.Num):
                why = f"{bad.value} is not an integer"
            else:
                why = f"'{ep.show(bad)}' is not an integer expression"
            raise self.fail(self.loc.string(path, k, ep.first_pos(bad)),
                            f"{what} must be an integer (integer symbols, summation variables, "
                            f"integer numbers, + - * and powers), but {why}")
        return ast

    def _is_point(self, x: Any, min_dim: int = 1) -> bool:
        """Whether a sub-formula is point-valued (contains a control point of a points family
        of dimension ``>= min_dim``)."""
        return any(isinstance(y, ep.Index) and self.symbols.get(y.base.name) is not None
                   and self.symbols[y.base.name].type == "points"
                   and self.symbols[y.base.name].spec.get("dim", 3) >= min_dim
                   for y in ep.walk(x))

    def _dims(self, x: Any) -> int:
        """The dimension of a sum's term: its points' (0 for a number, and for a point of
        dimension 1, which multiplies as a number)."""
        fams = {self.symbols[y.base.name].spec.get("dim", 3) for y in ep.walk(x)
                if isinstance(y, ep.Index) and self.symbols.get(y.base.name) is not None
                and self.symbols[y.base.name].type == "points"} - {1}
        return max(fams, default=0)

    def _check_kinds(self, ast: Any, path: tuple, k: int) -> None:
        """Points are combined linearly: a product or quotient of two points, a power, a function
        or a condition of a point is a file error (never an ERROR at check time); points of
        dimension 1 multiply as numbers."""
        for x in ep.walk(ast):
            bad = None
            if isinstance(x, ep.Mul) and sum(self._is_point(f) for f in x.factors) > 1 and any(
                    self._is_point(f, 2) for f in x.factors):
                bad = "a product of two points"
            elif isinstance(x, ep.Div) and self._is_point(x.den):
                bad = "a division by a point"
            elif isinstance(x, ep.Pow) and (self._is_point(x.base) or self._is_point(x.exp)):
                bad = "a power of a point"
            elif isinstance(x, ep.Call) and x.name not in ("bernstein", "delta") and any(
                    self._is_point(a) for a in x.args):
                bad = f"a point inside {x.name}"
            elif isinstance(x, ep.Call) and x.name == "bernstein" and any(
                    self._is_point(a) for a in x.args):
                bad = "a point as an index or the variable of a Bernstein polynomial"
            elif isinstance(x, ep.Integral) and (self._is_point(x.lo) or self._is_point(x.hi)):
                bad = "a point as a bound of an integral"
            elif isinstance(x, ep.At) and self._is_point(x.value):
                bad = "a point as the value a real variable takes"
            elif isinstance(x, ep.Rel) and (self._is_point(x.lhs) or self._is_point(x.rhs)):
                bad = "a condition on a point"
            elif isinstance(x, ep.Add) and len({self._dims(a) for a in x.terms
                                                if not (isinstance(a, ep.Num) and a.value == 0)}) > 1:
                bad = "a sum of points of different dimensions, or of a point and a number"
            if bad:
                raise self.fail(self.loc.string(path, k, ep.first_pos(x)),
                                f"{bad}: control points combine linearly (sums of numbers times "
                                "points)")

    def _check_sides(self, st_lhs: Any, st_rhs: Any, where: tuple[int, int]) -> None:
        """An equation of a point and a number (other than 0), or of points of different
        dimensions, is a file error."""
        lp, rp = self._is_point(st_lhs), self._is_point(st_rhs)
        if lp and rp and self._dims(st_lhs) != self._dims(st_rhs):
            raise self.fail(where, f"the sides are points of different dimensions "
                                   f"({self._dims(st_lhs)} and {self._dims(st_rhs)})")
        other = st_rhs if lp else st_lhs
        if lp != rp and not (isinstance(other, ep.Num) and other.value == 0):
            raise self.fail(where, f"the {'left' if lp else 'right'} side is a point and the "
                                   f"{'right' if lp else 'left'} side a number")

    def _check_blossom(self, x: Any, path: tuple, k: int) -> None:
        """The multiplicities of a blossom's arguments add up to its degree (as affine forms)."""
        table = {n: d.obj for n, d in self.symbols.items() if d.type == "integer"}
        ks = x.args[3::2]
        try:
            with sp.evaluate(True):
                gap = sp.expand(sp.Add(*[ep.to_sympy(q, table) for q in ks])
                                - ep.to_sympy(x.args[1], table))
        except ep.ParseError as exc:
            raise self.fail(self.loc.string(path, k, ep.first_pos(x.args[1])),
                            f"blossom: degree and multiplicities must be integer expressions "
                            f"({exc.message})") from None
        if gap != 0:
            raise self.fail(self.loc.string(path, k, ep.first_pos(x.args[1])),
                            f"blossom(b, {ep.show(x.args[1])}, ...) takes arguments whose "
                            f"multiplicities add up to {ep.show(x.args[1])}, not "
                            f"{' + '.join(map(ep.show, ks))}")
        for q in (x.args[1], *ks):  # a number of arguments is never negative
            with sp.evaluate(True):
                v = ep.to_sympy(q, table)
            if v.is_Integer and v < 0:
                raise self.fail(self.loc.string(path, k, ep.first_pos(q)),
                                f"blossom: a negative degree or multiplicity {ep.show(q)}")

    # -- engine claims -----------------------------------------------------------------------
    def _engine_claim(self, key: str, st: Statement) -> Claim:
        table = {k: v.obj for k, v in self.symbols.items()}
        lhs, rhs = ep.to_sympy(st.lhs, table), ep.to_sympy(st.rhs, table)
        names = {s.name for s in ep.free_names(st.lhs) + ep.free_names(st.rhs)}
        names |= ep.index_names(st.lhs) | ep.index_names(st.rhs)
        conds = [g for _, gs, _ in st.assume for g in gs]
        hyps = tuple(h for _, _, hs in st.assume for h in hs)  # nonzero on the claim's domain
        names |= {str(x) for g in (*conds, *hyps) for x in g.free_symbols}
        specs = {n: st.where.get(n, self.symbols[n].spec) for n in self.symbols}
        # integer symbols used, with the ones their bounds use, in dependency order
        used_ints = self._close([n for n in names if self.symbols[n].type == "integer"], specs)
        domains: dict[Any, Any] = {}
        for n in used_ints:
            decl = self.symbols[n]
            domains[decl.obj] = self._domain(decl, specs[n], ("symbols", n), self.symbols)
        cont = tuple(self.symbols[n].obj for n in sorted(names)
                     if self.symbols[n].type in ("real", "positive"))
        for c in cont:
            decl = self.symbols[str(c)]
            domains[c] = self._domain(decl, specs[str(c)], ("symbols", str(c)), self.symbols)
        points = sorted(n for n in names if self.symbols[n].type in ("points", "weights"))
        for n in points:
            domains[self.symbols[n].obj] = (Weights() if self.symbols[n].type == "weights" else
                                            Points(self.symbols[n].spec.get("dim", 3)))
        ints = tuple(self.symbols[n].obj for n in used_ints)
        cons = []
        for s in ints:
            dom = domains[s]
            cons += [s - dom.lo] if isinstance(dom, Natural) or dom.hi is None else \
                [s - dom.lo, dom.hi - s]
        cons += conds
        lin = LinearDomain(ints, cons)
        dims = {n: 0 if self.symbols[n].type == "weights" else self.symbols[n].spec.get("dim", 3)
                for n in points}
        if st.rel != "=":
            if hyps:
                raise self.fail(self.loc.key("claim"), f"{st.label}: a condition '!=' or an open "
                                                       "end is not supported for a relation yet")
            return self._relation_claim(key, st, table, domains, lin, cont, points, dims)
        if points:
            strategy: Any = UserSumIdentity(lhs, rhs, cont, params=ints, param_domain=lin,
                                            nonzero=hyps)
        elif ints:
            strategy = UserTermIdentity(lhs, rhs, lin, cont, nonzero=hyps)
        else:
            strategy = UserPolyIdentity(_doit_numeric_sums(lhs), _doit_numeric_sums(rhs), cont,
                                        nonzero=hyps)
        # the kernel reads the formula as written: built without SymPy's evaluation, so that
        # nothing (a pole, an undefined value) is cancelled before the kernel sees it
        with sp.evaluate(False):
            strategy.kernel_sides = (ep.to_sympy(st.lhs, table), ep.to_sympy(st.rhs, table))
        statement = sp.Eq(lhs, rhs, evaluate=False)
        title = st.title or (f"{st.derivation}: step {st.step[0]} -> {st.step[1]}" if st.step
                             else st.label)
        verdict = EXPECT[st.expect][0]
        section = f"derivation {st.derivation}" if st.derivation else "claims"
        where = f"{Path(self.file).name}:{st.line}"
        claim = Claim(st.id, title, Source(key, section, st.source or st.label, where), Kind.IDENTITY,
                      statement, domains, strategy, _Encoding(st.lhs, st.rhs, dims), expect=verdict,
                      latex=st.latex or (_tex(st.lhs_text, st.lhs, table) + " = "
                                         + _tex(st.rhs_text, st.rhs, table)),
                      note=st.note,
                      extra={"expect": st.expect, "derivation": st.derivation, "step": st.step,
                             **_conditions(st),
                             "lhs_text": st.lhs_text, "rhs_text": st.rhs_text, "file": self.file})
        return claim

    def _relation_claim(self, key: str, st: Statement, table: dict[str, Any],
                        domains: dict[Any, Any], lin: LinearDomain, cont: tuple[Any, ...],
                        points: list[str], dims: dict[str, int]) -> Claim:
        """A claim ``lhs REL rhs``: ``d >= 0`` (``> 0``, ``!= 0``) for the difference ``d`` of
        the sides, written without SymPy's evaluation (nothing cancelled before the kernel sees
        it).  Proved by a Bernstein sign certificate (no indices; one real symbol in [0, 1], the
        others positive) or, with indices, as a product of factors each ``>= 0``; else numeric
        evidence only."""
        if any(self.symbols[p].type == "points" for p in points):  # weights are numbers
            raise self.fail(self.loc.key("claim"), f"{st.label}: a relation {st.rel} between "
                                                   "points is not a claim (compare numbers)")
        with sp.evaluate(False):
            lhs, rhs = ep.to_sympy(st.lhs, table), ep.to_sympy(st.rhs, table)
            big, small = (rhs, lhs) if st.rel in ("<=", "<") else (lhs, rhs)
            zero = isinstance(st.rhs if big is lhs else st.lhs, ep.Num) and (
                st.rhs if big is lhs else st.lhs).value == 0
            d = big if zero else sp.Add(big, sp.Mul(-1, small))
        strict = st.rel in ("<", ">", "!=")
        unit = [c for c in cont if domains[c] == Interval(0, 1)]
        others = [c for c in cont if c not in unit]
        strategy: Any
        if len(unit) == 1 and all(isinstance(domains[c], Positive) for c in others) and not \
                lin.variables:
            if st.rel == "!=":  # the sign the difference has at an inner point, if any
                probe = sp.sympify(d).subs({unit[0]: sp.Rational(1, 2),
                                            **{c: 1 for c in others}})
                try:
                    if probe.is_number and sp.nsimplify(probe) < 0:
                        d = sp.Mul(-1, d, evaluate=False)
                except TypeError:
                    pass
            square = None if strict or others else _as_square(d)
            strategy = (UserSquares(d, (square,), (), sign=1, strict=False) if square else
                        UserSign(d, unit[0], tuple(others), strict=strict))
        elif len(unit) == 1 and not others and not strict:
            strategy = UserNonneg(d, lin, unit[0])
        else:
            strategy = UserNumericOnly(d, strict, "no sign certificate applies: it needs one real symbol in "
                                       "[0, 1] (the others positive), and with indices a "
                                       "non-strict relation")
        strategy.sides, strategy.relation = (lhs, rhs), st.rel
        statement = {"<=": sp.Le, "<": sp.Lt, ">=": sp.Ge, ">": sp.Gt, "!=": sp.Ne}[st.rel](
            lhs, rhs, evaluate=False)
        title = st.title or st.label
        where = f"{Path(self.file).name}:{st.line}"
        return Claim(st.id, title, Source(key, "claims", st.source or st.label, where),
                     Kind.INEQUALITY, statement, domains, strategy,
                     _Encoding(st.lhs, st.rhs, dims, st.rel), expect=EXPECT[st.expect][0],
                     latex=st.latex or (_tex(st.lhs_text, st.lhs, table) + _TEX_REL[st.rel]
                                        + _tex(st.rhs_text, st.rhs, table)),
                     note=st.note,
                     extra={"expect": st.expect, "derivation": None, "step": None,
                            **_conditions(st),
                            "lhs_text": st.lhs_text, "rhs_text": st.rhs_text, "file": self.file,
                            "relation": st.rel})

    def _close(self, names: list[str], specs: dict[str, dict[str, Any]]) -> list[str]:
        deps: dict[str, set[str]] = {}
        todo, seen = list(names), set()
        while todo:
            n = todo.pop()
            if n in seen:
                continue
            seen.add(n)
            ds = set()
            for k in ("min", "max"):
                if k in specs[n]:
                    ds |= {s.name for s in ep.free_names(ep.parse_sympy_like(str(specs[n][k])))}
            deps[n] = ds
            todo += list(ds)
        order: list[str] = []
        state: dict[str, int] = {}

        def visit(n: str) -> None:
            if state.get(n) == 2:
                return
            if state.get(n) == 1:
                raise self.fail(self.loc.key("symbols", n), f"bad domain for '{n}': its bounds "
                                                            "depend on itself")
            state[n] = 1
            for d in sorted(deps[n]):
                visit(d)
            state[n] = 2
            order.append(n)

        for n in sorted(deps):
            visit(n)
        return order


def _conditions(st: Statement) -> dict[str, Any]:
    """A claim's ``assume`` for its record and its samplers: the texts, and each ``g >= 0`` as
    plain data ``({name: coefficient}, constant)`` (the numeric side reads no SymPy)."""
    if not st.assume:
        return {}
    def form(g: Any, kind: Any) -> tuple[dict[str, Any], Any]:
        return ({str(x): kind(g.coeff(x)) for x in sorted(g.free_symbols, key=str)},
                kind(g.subs({x: 0 for x in g.free_symbols})))

    return {"assume": [text for text, _, _ in st.assume],
            "conditions": [form(g, int) for _, gs, _ in st.assume for g in gs],
            "apart": [form(h, str) for _, _, hs in st.assume for h in hs]}


_TEX_REL = {"<=": r" \le ", "<": " < ", ">=": r" \ge ", ">": " > ", "!=": r" \neq "}


def _tex(text: str, ast: Any, table: dict[str, Any]) -> str:
    """The formula as printed: the user's LaTeX, or SymPy's LaTeX of the unfolded formula."""
    if ep.looks_like_latex(text):
        return text
    try:
        with sp.evaluate(False):
            return sp.latex(ep.to_sympy(ast, table, fold=False))
    except Exception:  # noqa: BLE001 - SymPy's printer fails on some unevaluated trees
        pass
    try:
        return sp.latex(ep.to_sympy(ast, table, fold=False))
    except Exception:  # noqa: BLE001 - then the text itself
        esc = {c: "\\" + c for c in "#$%&_{}"} | {"^": r"\^{}", "~": r"\~{}"}
        return r"\texttt{" + "".join(esc.get(c, c) for c in text) + "}"


# -- results ------------------------------------------------------------------------------------
def finish_record(claim: Claim, rec: dict[str, Any]) -> dict[str, Any]:
    """Apply the user's ``expect`` to an engine record and add the localization of a step."""
    expect = claim.extra.get("expect", "proved")
    accepted = EXPECT[expect][1]
    rec["ok"] = rec["verdict"] in accepted
    rec["expected_verdict"] = " or ".join(accepted)
    rec["expect"] = expect
    rec["file"] = claim.extra.get("file")
    if claim.extra.get("derivation"):
        rec["derivation"] = claim.extra["derivation"]
        rec["step"] = list(claim.extra["step"])
    if rec["verdict"] in ("REFUTED", "CONFLICT", "UNKNOWN"):
        # where a side is undefined, a difference of the sides means nothing
        undefined = "undefined" in (rec.get("counterexample") or {})
        rec["difference"] = None if undefined else difference(claim, rec.get("counterexample"))
    rec["localized"] = localize(claim, rec)
    return rec


def difference(claim: Claim, cex: dict[str, Any] | None) -> str | None:
    """``lhs - rhs`` where it is a simple term: symbolically, else at the counterexample's
    integer values (a display aid; it proves nothing)."""
    lhs, rhs = claim.statement.lhs, claim.statement.rhs

    def simple(e: sp.Expr) -> sp.Expr | None:
        if e.has(sp.Integral, sp.Piecewise, sp.Product):
            return None
        e = e.replace(lambda z: isinstance(z, (sp.Derivative, sp.Subs)), lambda z: z.doit())
        ex = sp.expand(unfold(e))
        cands = [ex, sp.factor(ex), ep.fold_bernstein(ex)]
        best = min(cands, key=sp.count_ops)
        return None if best.has(sp.Sum) or sp.count_ops(best) > 24 else best

    def agrees(e: sp.Expr) -> bool:  # SymPy's conventions (Karr's sums, its ff) may differ
        if not cex or not {"lhs", "rhs"} <= set(cex):
            return True  # nothing to contradict
        want = sp.Rational(str(cex["lhs"])) - sp.Rational(str(cex["rhs"]))
        got = e.subs({s: sp.Rational(str(cex[str(s)])) for s in e.free_symbols})
        return bool(got.is_Rational and got == want)

    try:
        d = simple(lhs - rhs)
        if d is not None:
            return sp.sstr(d) if d != 0 and agrees(d) else None  # 0: SymPy cancelled a pole
        if cex:
            env = {s: sp.Integer(cex[str(s)]) for s in (lhs - rhs).free_symbols
                   if s.is_integer and isinstance(cex.get(str(s)), int)}
            at = (lhs - rhs).subs(env)
            reversed_range = any(  # SymPy's Karr convention would give a sum over hi < lo - 1
                (lim[2] - lim[1]).is_number and lim[2] - lim[1] < -1
                for s in at.atoms(sp.Sum) for lim in s.limits)
            if env and not reversed_range:
                dd = simple(at.doit())
                if dd is not None and agrees(dd):
                    return sp.sstr(dd) + " at " + ", ".join(f"{k} = {v}" for k, v in env.items())
    except Exception:  # noqa: BLE001 - a display aid only
        return None
    return None


def domain_text(claim: Claim) -> str:
    """The domain a claim was checked on, as the lecturer declared (and narrowed) it:
    ``n >= 1, 1 <= i <= n - 1, t in [0, 1]``."""
    parts = []
    for sym, dom in claim.symbols.items():
        if isinstance(dom, Natural):
            parts.append(f"{sym} >= {dom.lo}")
        elif isinstance(dom, IndexRange):
            parts.append(f"{sym} >= {dom.lo}" if dom.hi is None else f"{dom.lo} <= {sym} <= {dom.hi}")
        elif isinstance(dom, Interval):
            parts.append(f"{sym} in [{dom.lo}, {dom.hi}]")
        elif isinstance(dom, Positive):
            parts.append(f"{sym} > 0")
        elif isinstance(dom, Real):
            parts.append(f"{sym} real")
    return ", ".join(parts + list(claim.extra.get("assume", ())))


def _first_clause(text: str) -> str:
    """``text`` up to its first ", " outside parentheses (a method's name without its details;
    an induction's "(the base: ...; the step: ...)" is kept whole)."""
    depth = 0
    for k, ch in enumerate(text):
        depth += {"(": 1, ")": -1}.get(ch, 0)
        if depth == 0 and text.startswith(", ", k):
            return text[:k]
    return text


def localize(claim: Claim, rec: dict[str, Any]) -> str:
    """One line: where (``unity: step 2 -> 3``), the verdict, and for a failure the
    counterexample with both sides' values and the difference."""
    if claim.extra.get("derivation"):
        a, b = claim.extra["step"]
        where = f"{claim.extra['derivation']}: step {a} -> {b}"
    else:
        where = claim.label
    text = f"{where}: {rec['verdict']}"
    if not rec["ok"]:
        text += f" (expected {rec['expected_verdict']})"
    if rec["verdict"] in ("PROVED_GENERAL", "PROVED_FIXED"):  # how, and on what domain
        rng = rec.get("fixed_range") if rec["verdict"] == "PROVED_FIXED" else None
        method = _first_clause(rec.get("method") or "proved").replace(" ( > 0)", "")
        text += f"; {method}" + (f" ({', '.join(rng)})" if rng else "")
        text += f"; on {domain_text(claim)}" if domain_text(claim) else ""
    cex = rec.get("counterexample")
    if cex:
        vals = ", ".join(f"{k} = {v}" for k, v in cex.items() if k not in ("lhs", "rhs"))
        text += f"; counterexample {vals}"
        if "lhs" in cex:
            text += f": left side {cex['lhs']}, right side {cex['rhs']}"
    if rec.get("difference"):
        text += f"; left - right = {rec['difference']}"
    if not cex and rec["verdict"] not in ("PROVED_GENERAL", "PROVED_FIXED") and rec.get("reason"):
        text += f"; {rec['reason'].splitlines()[0]}"
    return text
