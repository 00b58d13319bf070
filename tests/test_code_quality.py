"""Lint, format, types and layers as tests: ruff, mypy and import-linter.

mypy and import-linter see the package as it installs (`strapcal` from generator/,
`strapcal.codegen` from codegen/), so they run on a temporary copy laid out that
way. A missing tool fails the test with how to install it: nothing is skipped.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PYPROJECT = ROOT / "pyproject.toml"
LINTED = ["generator", "codegen", "tests", "benchmarks", "examples"]


def _tool(name: str) -> str:
    """The console script `name` beside this interpreter, else on PATH."""
    here = Path(sys.executable).parent / name
    found = str(here) if here.is_file() else shutil.which(name)
    if found is None:
        pytest.fail(f"{name} is not installed: pip install -e '.[test]' installs it", pytrace=False)
    return found


def _run(args: list[str], cwd: Path, env: dict[str, str] | None = None) -> None:
    """Run a checker; fail with its output unless it exits 0."""
    proc = subprocess.run(args, cwd=cwd, env=env, capture_output=True, text=True, timeout=300)
    if proc.returncode != 0:
        pytest.fail(
            f"{' '.join(args)} exited {proc.returncode}:\n{proc.stdout}\n{proc.stderr}",
            pytrace=False,
        )


def _lay_out(root: Path) -> Path:
    """`root`/strapcal laid out as installed (codegen inside it), file times kept."""
    shutil.rmtree(root, ignore_errors=True)
    skip = shutil.ignore_patterns("__pycache__", "*.pyc")
    shutil.copytree(ROOT / "generator", root / "strapcal", ignore=skip)
    shutil.copytree(ROOT / "codegen", root / "strapcal" / "codegen", ignore=skip)
    return root


@pytest.fixture(scope="module")
def package_copy(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return _lay_out(tmp_path_factory.mktemp("layout"))


def test_ruff_check() -> None:
    _run([_tool("ruff"), "check", "--no-cache", *LINTED], ROOT)


def test_ruff_format() -> None:
    _run([_tool("ruff"), "format", "--check", "--no-cache", *LINTED], ROOT)


def test_mypy() -> None:
    # A fixed place for the copy and mypy's cache (git ignores the folder by the
    # .gitignore mypy writes into it): with the same paths and file times a warm run
    # takes about a second instead of a minute.
    base = ROOT / ".mypy_cache"
    layout = _lay_out(base / "layout")
    cache = str(base / "cache")
    _run(
        [_tool("mypy"), "--config-file", str(PYPROJECT), "--cache-dir", cache, "strapcal"],
        layout,
    )


def test_import_layers(package_copy: Path) -> None:
    # The copy comes first on the path, ahead of the editable install's finder.
    env = {**os.environ, "PYTHONPATH": str(package_copy)}
    # The repository's config, positional (the --config option is deprecated).
    _run([_tool("lint-imports"), "--no-cache", str(PYPROJECT)], package_copy, env)
