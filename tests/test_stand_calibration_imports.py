"""A stand (rate-table) calibration loads no hand-held fitting code (issue 16): the
pipeline imports strapcal.analysis.handheld only when a hand-held plan runs. Checked
in a fresh interpreter, the way `strapcal calibrate` starts."""

from __future__ import annotations

import json
import subprocess
import sys


def test_stand_calibration_modules_skip_the_handheld_fit() -> None:
    code = (
        "import strapcal.analysis.pipeline, strapcal.cli.chain\n"
        "from strapcal.cli.app import build_parser\nbuild_parser()\n"
        "import json, sys\nprint(json.dumps(sorted(sys.modules)))"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=120, check=True
    ).stdout
    loaded = set(json.loads(out.splitlines()[-1]))
    assert "strapcal.analysis.pipeline" in loaded and "strapcal.fit.collect" in loaded
    assert "strapcal.analysis.handheld" not in loaded
    assert not {m for m in loaded if m.startswith("strapcal.fit.handheld")}
