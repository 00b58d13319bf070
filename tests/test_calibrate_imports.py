"""A calibration's modules load without scipy.stats (≈0.6 s of CPU, 7× `import numpy`;
issue 16): the χ² tail comes from scipy.special, as in strapcal.analysis.uncertainty;
and a stand (rate-table) calibration loads no hand-held fitting code (the pipeline
imports strapcal.analysis.handheld only when a hand-held plan runs). Checked in a
fresh interpreter, the way `strapcal calibrate` starts."""

from __future__ import annotations

import json
import subprocess
import sys


def _loaded(modules: str) -> set[str]:
    """The modules a fresh interpreter holds after importing `modules` and the CLI."""
    code = (
        f"import {modules}\n"
        "from strapcal.cli.app import build_parser\nbuild_parser()\n"
        "import json, sys\nprint(json.dumps(sorted(sys.modules)))"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=120, check=True
    ).stdout
    return set(json.loads(out.splitlines()[-1]))


def test_calibration_modules_skip_scipy_stats() -> None:
    loaded = _loaded("strapcal.analysis.pipeline, strapcal.analysis.handheld, strapcal.cli.chain")
    assert "strapcal.analysis.handheld" in loaded
    assert not {m for m in loaded if m.startswith("scipy.stats")}
    assert "xml.sax.saxutils" not in loaded  # imported by `segment` only when it runs


def test_handheld_chi2_tail_is_scipy_stats_own() -> None:
    from scipy.special import chdtrc
    from scipy.stats import chi2

    for dof in (1, 9, 33, 200):
        for t in (0.5, dof * 0.8, dof * 1.0, dof * 3.0):
            assert chdtrc(dof, t) == chi2.sf(t, dof)


def test_stand_calibration_modules_skip_the_handheld_fit() -> None:
    loaded = _loaded("strapcal.analysis.pipeline, strapcal.cli.chain")
    assert "strapcal.analysis.pipeline" in loaded and "strapcal.fit.collect" in loaded
    assert "strapcal.analysis.handheld" not in loaded
    assert not {m for m in loaded if m.startswith("strapcal.fit.handheld")}
