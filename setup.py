"""The packages: every folder with an ``__init__.py`` under a root that ``pyproject.toml`` maps
(``[tool.setuptools] package-dir``), so a new document is one folder under ``proofs/``, and the
folders of package data (``[tool.setuptools.package-data]``, the report's templates)."""

import tomllib
from pathlib import Path

from setuptools import setup

HERE = Path(__file__).resolve().parent
CONF = tomllib.loads((HERE / "pyproject.toml").read_text())["tool"]["setuptools"]
ROOTS = CONF["package-dir"]
PACKAGES = sorted(".".join((name, *init.parent.relative_to(HERE / folder).parts))
                  for name, folder in ROOTS.items()
                  for init in (HERE / folder).rglob("__init__.py")
                  if "__pycache__" not in init.parts)
PACKAGES += sorted(set(CONF["package-data"]) - set(PACKAGES))

setup(packages=PACKAGES)
