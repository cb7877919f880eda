"""The layout's rules, checked on the source (README "Architecture"): documents are data built
with one keyword-only claim constructor, strategies live in one place, no file is too long."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

from casteljau.runner.registry import DOCUMENTS

ROOT = Path(__file__).resolve().parents[1]
CODE = ("kernel", "model", "strategies", "runner", "proofs", "symbolic", "numeric", "report")
#: the document builders that return a claim (each keyword-only, ``expect`` explicit)
BUILDERS = {"claim", "identity", "sum_claim", "dclaim", "_cr_claim", "_mline"}


def _files(*folders: str) -> list[Path]:
    return sorted(f for d in folders for f in (ROOT / d).rglob("*.py"))


def _calls(tree: ast.AST, names: set[str]) -> list[ast.Call]:
    return [n for n in ast.walk(tree) if isinstance(n, ast.Call) and isinstance(n.func, ast.Name)
            and n.func.id in names]


def test_no_file_is_over_1200_lines():
    long = [(str(f.relative_to(ROOT)), n) for f in _files(*CODE)
            if (n := len(f.read_text(encoding="utf-8").splitlines())) > 1200]
    assert not long, long


def test_every_document_claim_is_built_by_keyword_with_an_explicit_expect():
    for f in _files("proofs"):
        tree = ast.parse(f.read_text(encoding="utf-8"))
        assert not _calls(tree, {"Claim"}), f"{f.name}: a Claim built directly"
        for call in _calls(tree, BUILDERS):
            where = f"{f.relative_to(ROOT)}:{call.lineno}"
            assert not call.args, f"{where}: positional arguments"
            keys = {k.arg for k in call.keywords}
            assert "expect" in keys or None in keys, f"{where}: no explicit expect"
        for fn in (n for n in tree.body if isinstance(n, ast.FunctionDef) and n.name in BUILDERS):
            assert not fn.args.args, f"{f.name}: {fn.name} takes positional arguments"
            assert not any(a.arg == "expect" for a, d in zip(
                fn.args.kwonlyargs, fn.args.kw_defaults, strict=True) if d is not None), fn.name


def test_no_strategy_class_in_a_document_folder():
    for f in _files("proofs"):
        for node in ast.walk(ast.parse(f.read_text(encoding="utf-8"))):
            if isinstance(node, ast.ClassDef):
                methods = {m.name for m in node.body if isinstance(m, ast.FunctionDef)}
                assert not methods & {"prove", "exact"}, f"{f.name}: strategy class {node.name}"


@pytest.mark.parametrize("key", sorted(DOCUMENTS))
def test_a_document_is_one_folder_discovered(key):
    title, parts = DOCUMENTS[key]
    folder = ROOT / "proofs" / key
    assert title and (folder / "__init__.py").exists()
    assert all((folder / f"{p}.py").exists() for p in parts)
    modules = {f.stem for f in folder.glob("*.py")}
    claimed = {f.stem for f in folder.glob("*.py") if "CLAIMS" in f.read_text(encoding="utf-8")
               and f.stem not in {"__init__", "common"} and not f.stem.endswith("_common")}
    assert claimed <= set(parts), claimed - set(parts)  # no module of claims left out of PARTS
    assert set(parts) <= modules
