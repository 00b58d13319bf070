"""What a command start and the protocol path import (issue 16, item 3): the CLI
parser loads no numerical package, and reading, checking and laying out a results
file loads neither SciPy nor SymPy nor the raw-data readers (each costs a large part
of the protocol's time for a new results file). Checked in a fresh interpreter."""

from __future__ import annotations

import json
import subprocess
import sys

from conftest import EXAMPLES


def _modules(code: str) -> set[str]:
    out = subprocess.run(
        [sys.executable, "-c", code + "\nimport json, sys\nprint(json.dumps(sorted(sys.modules)))"],
        capture_output=True,
        text=True,
        timeout=120,
        check=True,
    ).stdout
    return set(json.loads(out.splitlines()[-1]))


def _top(modules: set[str]) -> set[str]:
    return {m.split(".")[0] for m in modules}


def test_parser_imports_no_numerics() -> None:
    loaded = _modules("from strapcal.cli.app import build_parser\nbuild_parser()")
    assert "strapcal.cli.app" in loaded
    assert not _top(loaded) & {"numpy", "scipy", "sympy", "matplotlib", "lxml"}
    assert not {m for m in loaded if m.startswith("strapcal.readers")}


def test_results_check_and_protocol_modules_skip_scipy_and_readers() -> None:
    results = EXAMPLES / "bib" / "results.xml"
    loaded = _modules(
        "from pathlib import Path\n"
        "from strapcal.results.trust import checked_results\n"
        f"r = checked_results(Path({str(results)!r}).read_bytes(), 'results.xml')\n"
        "assert r.apply_model is not None and r.fits\n"
        "import strapcal.cli.render, strapcal.render.protocol.document\n"
    )
    assert "strapcal.model.apply.build" in loaded  # the apply model was checked
    assert not _top(loaded) & {"scipy", "sympy"}
    assert not {m for m in loaded if m.startswith(("strapcal.readers", "strapcal.fit"))}


def test_signing_loads_no_http_client() -> None:
    """Signing without a timestamp authority needs no HTTP client: a fresh install
    without `requests` once failed every `demo` at this import."""
    loaded = _modules("import strapcal.render.signing.pades, strapcal.cli.demo_render")
    assert "strapcal.render.signing.pades" in loaded
    assert "requests" not in _top(loaded)


def test_cached_figures_load_no_matplotlib(tmp_path, monkeypatch) -> None:
    """A protocol whose figures are all in the figure cache (a re-print, the other
    run of the demo) reads their bytes without loading matplotlib."""
    monkeypatch.setenv("STRAPCAL_CACHE_DIR", str(tmp_path))
    monkeypatch.delenv("STRAPCAL_NO_FIGURE_CACHE", raising=False)
    code = (
        "from pathlib import Path\n"
        "from strapcal.results.trust import checked_results\n"
        "from strapcal.render.protocol.context import _figures\n"
        f"r = checked_results(Path({str(EXAMPLES / 'bib' / 'results.xml')!r}).read_bytes(), 'r')\n"
        "listed, files = _figures(r, str, str)\n"
        "assert len(files) >= 8 and all(svg.startswith(b'<?xml') for svg in files.values())\n"
    )
    assert "matplotlib" in _top(_modules(code))  # the first run draws them
    assert "matplotlib" not in _top(_modules(code))
