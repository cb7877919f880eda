"""The two evaluators stay independent: casteljau.numeric never imports casteljau.symbolic and
vice versa, and neither imports the engine (the contracts of [tool.importlinter] in
pyproject.toml).  Checked by parsing every source file with ``ast`` (absolute, relative and
dynamic imports) and, where available, by import-linter itself.

Found while writing this: ``lint-imports`` run from the project root fails with "Module
'casteljau.numeric' does not exist" -- grimp cannot walk the editable install (casteljau is a
namespace package served by setuptools' editable path hook, its subpackages live in ./numeric,
./symbolic, ...), and ``python -m importlinter`` does not exist (importlinter has no
``__main__``).  So import-linter is also run on a mirror of the package in the layout grimp
expects (a copy of the four folders under ``casteljau/``); the run from the root is skipped,
with that reason, when it cannot find the package.
"""

from __future__ import annotations

import ast
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
FOLDERS = {"numeric": "casteljau.numeric", "symbolic": "casteljau.symbolic",
           "proofs": "casteljau.proofs", "report": "casteljau.report", "kernel": "casteljau.kernel",
           "model": "casteljau.model", "strategies": "casteljau.strategies",
           "runner": "casteljau.runner"}
_ABOVE = ("casteljau.model", "casteljau.strategies", "casteljau.runner", "casteljau.proofs",
          "casteljau.report")
FORBIDDEN = {
    "numeric": ("casteljau.symbolic", *_ABOVE),
    "symbolic": ("casteljau.numeric", *_ABOVE),
    # the trusted kernel depends on nothing else of casteljau
    "kernel": ("casteljau.symbolic", "casteljau.numeric", *_ABOVE),
    # the claim model is the vocabulary of every layer above it
    "model": ("casteljau.strategies", "casteljau.runner", "casteljau.proofs", "casteljau.report"),
    # strategies search; the runner sets what they may read of the run (strategies.context)
    "strategies": ("casteljau.runner", "casteljau.proofs", "casteljau.report"),
}
# the folders as top-level names too (a sloppy `import symbolic` would also be a violation)
ALIASES = dict(FOLDERS)


def _module_name(path: Path, folder: str) -> str:
    rel = path.relative_to(ROOT / folder).with_suffix("")
    parts = [p for p in rel.parts if p != "__init__"]
    return ".".join([FOLDERS[folder], *parts])


def _is_package(path: Path) -> bool:
    return path.name == "__init__.py"


def imported_modules(path: Path, folder: str) -> set[str]:
    """Every module a file imports, resolved to an absolute dotted name."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    here = _module_name(path, folder)
    package = here if _is_package(path) else here.rpartition(".")[0]
    out: set[str] = set()

    def add(name: str) -> None:
        head, _, rest = name.partition(".")
        if head in ALIASES:
            name = ALIASES[head] + ("." + rest if rest else "")
        out.add(name)

    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                add(alias.name)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                if node.level - 1:
                    base = base[: len(base) - (node.level - 1)]
                prefix = ".".join(base)
                mod = f"{prefix}.{node.module}" if node.module else prefix
                out.add(mod)
                for alias in node.names:  # `from .. import symbolic` imports a submodule
                    out.add(f"{mod}.{alias.name}")
            else:
                add(node.module)
                for alias in node.names:
                    add(f"{node.module}.{alias.name}")
        elif isinstance(node, ast.Call):
            # importlib.import_module("...") / __import__("...") with a constant name
            fn = node.func
            name = fn.attr if isinstance(fn, ast.Attribute) else getattr(fn, "id", "")
            if name in ("import_module", "__import__") and node.args and isinstance(
                    node.args[0], ast.Constant) and isinstance(node.args[0].value, str):
                add(node.args[0].value)
    return out


def _violations(folder: str) -> list[str]:
    files = sorted((ROOT / folder).rglob("*.py"))
    assert files, f"no python files under {folder}/"
    bad = []
    for f in files:
        for mod in imported_modules(f, folder):
            for forbidden in FORBIDDEN[folder]:
                if mod == forbidden or mod.startswith(forbidden + "."):
                    bad.append(f"{f.relative_to(ROOT)} imports {mod}")
    return bad


def test_numeric_never_imports_symbolic_or_the_engine():
    assert not _violations("numeric")


def test_symbolic_never_imports_numeric_or_the_engine():
    assert not _violations("symbolic")


def test_the_claim_model_imports_no_layer_above_it():
    assert not _violations("model")


def test_the_strategies_never_import_the_runner_or_the_documents():
    assert not _violations("strategies")


def test_the_ast_scanner_sees_relative_and_absolute_imports(tmp_path, monkeypatch):
    """The scanner itself: each of these spellings of a forbidden import is caught."""
    fake_root = tmp_path
    (fake_root / "numeric").mkdir()
    samples = {
        "a.py": "from ..symbolic import functions\n",
        "b.py": "from .. import symbolic\n",
        "c.py": "import casteljau.symbolic.exact as e\n",
        "d.py": "from casteljau.symbolic.linear import LinearDomain\n",
        "e.py": "import importlib\nm = importlib.import_module('casteljau.symbolic')\n",
        "f.py": "def g():\n    from casteljau import symbolic\n",
        "g.py": "import symbolic.terms\n",
    }
    for name, src in samples.items():
        (fake_root / "numeric" / name).write_text(src)
    (fake_root / "numeric" / "ok.py").write_text("from .precision import to_mpf\nimport mpmath\n")
    monkeypatch.setattr(sys.modules[__name__], "ROOT", fake_root)
    bad = _violations("numeric")
    flagged = {line.split()[0].split("/")[-1] for line in bad}
    assert flagged == set(samples), bad


def _lint_imports() -> str | None:
    """The lint-imports of this interpreter (not a pyenv shim), else the one on PATH."""
    local = Path(sys.executable).with_name("lint-imports")
    return str(local) if local.exists() else shutil.which("lint-imports")


def test_lint_imports_from_the_project_root():
    exe = _lint_imports()
    if exe is None:
        pytest.skip("the lint-imports command is not installed")
    proc = subprocess.run([exe, "--no-cache"], cwd=ROOT, capture_output=True, text=True,
                          timeout=120)
    text = proc.stdout + proc.stderr
    if proc.returncode != 0 and "does not exist" in text:
        pytest.skip("lint-imports cannot find casteljau.* under the editable install (grimp "
                    "does not walk setuptools' editable path hook): "
                    + text.strip().splitlines()[-1]
                    + "; see test_lint_imports_on_a_mirror_of_the_package")
    assert proc.returncode == 0, text
    assert "0 broken" in text, text


def _mirror(dest: Path) -> Path:
    pkg = dest / "casteljau"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("")
    for folder in FOLDERS:
        shutil.copytree(ROOT / folder, pkg / folder,
                        ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    shutil.copy(ROOT / "pyproject.toml", dest / "pyproject.toml")
    return pkg


def _run_mirror(dest: Path, exe: str) -> subprocess.CompletedProcess:
    env = {"PATH": str(Path(sys.executable).parent) + ":/usr/bin:/bin", "PYTHONPATH": str(dest),
           "HOME": str(dest)}
    return subprocess.run([exe, "--no-cache", "--no-logo"], cwd=dest, capture_output=True,
                          text=True, timeout=120, env=env)


def test_lint_imports_on_a_mirror_of_the_package(tmp_path):
    exe = _lint_imports()
    if exe is None:
        pytest.skip("the lint-imports command is not installed")
    _mirror(tmp_path)
    proc = _run_mirror(tmp_path, exe)
    text = proc.stdout + proc.stderr
    assert proc.returncode == 0, text
    import tomllib

    count = len(tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["importlinter"]["contracts"])
    assert count >= 6 and f"{count} kept, 0 broken" in text, text


def test_lint_imports_mirror_detects_a_violation(tmp_path):
    """The mirror check is not vacuous: an added forbidden import breaks the contract."""
    exe = _lint_imports()
    if exe is None:
        pytest.skip("the lint-imports command is not installed")
    pkg = _mirror(tmp_path)
    target = pkg / "numeric" / "precision.py"
    target.write_text(target.read_text() + "\nfrom casteljau.symbolic import functions  # noqa\n")
    proc = _run_mirror(tmp_path, exe)
    assert proc.returncode != 0
    assert "BROKEN" in proc.stdout + proc.stderr
