"""A calibration's modules load without scipy.stats (≈0.6 s of CPU, 7× `import numpy`;
issue 16): the χ² tail comes from scipy.special, as in strapcal.analysis.uncertainty.
Checked in a fresh interpreter."""

from __future__ import annotations

import json
import subprocess
import sys


def test_calibration_modules_skip_scipy_stats() -> None:
    code = (
        "import strapcal.analysis.pipeline, strapcal.analysis.handheld, strapcal.cli.chain\n"
        "from strapcal.cli.app import build_parser\nbuild_parser()\n"
        "import json, sys\nprint(json.dumps(sorted(sys.modules)))"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=120, check=True
    ).stdout
    loaded = set(json.loads(out.splitlines()[-1]))
    assert "strapcal.analysis.handheld" in loaded
    assert not {m for m in loaded if m.startswith("scipy.stats")}
    assert "xml.sax.saxutils" not in loaded  # imported by `segment` only when it runs


def test_handheld_chi2_tail_is_scipy_stats_own() -> None:
    from scipy.special import chdtrc
    from scipy.stats import chi2

    for dof in (1, 9, 33, 200):
        for t in (0.5, dof * 0.8, dof * 1.0, dof * 3.0):
            assert chdtrc(dof, t) == chi2.sf(t, dof)
