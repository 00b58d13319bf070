"""`codegen` of a linear apply model on a warm cache loads no SymPy (issue 16): the
constant tables' literals are printed by strapcal.codegen.literals, not through the SymPy printers,
which load only for nonlinear rows not printed before. Checked in a fresh interpreter."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

from conftest import EXAMPLES


def test_linear_codegen_imports_no_sympy(tmp_path: Path) -> None:
    results = EXAMPLES / "bib" / "results.xml"
    code = (
        "from strapcal.cli.app import main\n"
        f"assert main(['codegen', {str(results)!r}, '--lang', 'c', '--out', "
        f"{str(tmp_path / 'c')!r}]) == 0\n"
        f"assert main(['codegen', {str(results)!r}, '--lang', 'ada', '--out', "
        f"{str(tmp_path / 'ada')!r}]) == 0\n"
        "import json, sys\nprint(json.dumps(sorted(sys.modules)))"
    )
    env = {**os.environ, "STRAPCAL_CACHE_DIR": str(tmp_path / "cache")}
    # the first run fills the cache (the results check's physical view is derived)
    subprocess.run(
        [sys.executable, "-c", code], capture_output=True, timeout=180, check=True, env=env
    )
    out = subprocess.run(
        [sys.executable, "-c", code],
        capture_output=True,
        text=True,
        timeout=180,
        check=True,
        env=env,
    ).stdout
    loaded = set(json.loads(out.splitlines()[-1]))
    assert "strapcal.codegen.c.emit" in loaded and "strapcal.codegen.ada.emit" in loaded
    assert not {m for m in loaded if m == "sympy" or m.startswith("sympy.")}
    for lang in ("c", "ada"):  # the same files as the shipped ones
        for shipped in (EXAMPLES / "bib" / "generated" / lang).iterdir():
            assert (tmp_path / lang / shipped.name).read_bytes() == shipped.read_bytes()
