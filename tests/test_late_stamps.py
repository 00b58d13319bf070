"""One time stamp late or early, the next on time again (`strapcal.fit.late_stamps`):
repaired with a warning, the sample left out of the fit, while a clock jump and a
restamped repeat are still refused (bursts, tails, chunk edges: test_stamp_bursts)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from conftest import EXAMPLES
from planted_edit import RunFiles
from strapcal.errors import StrapcalError
from strapcal.fit.angle_steps import AngleSteps, resolutions
from strapcal.fit.channels import specs_from_service
from strapcal.fit.collect import collect
from strapcal.fit.late_stamps import LateStamp, repair_chunk
from strapcal.fit.stamp_limit import StepRef
from strapcal.readers import read_data
from test_angle_steps import BIB, TURN, _turn


def _repaired_check(t: np.ndarray, a: np.ndarray, chunk: int = 50) -> list:
    """The step check after the chunk-wise repair, as `collect` runs them."""
    steps, late, prev, start = AngleSteps(), [], None, 0
    ref = StepRef(*resolutions(BIB))
    for end in [*range(chunk, len(t), chunk), len(t)]:
        ti, ai = t[start:end], a[start:end]  # the carried samples ahead of the chunk read
        ti, _, cut = repair_chunk(ti, ai, prev, start, late, ref, end == len(t))
        if cut:
            steps.add(ti[:cut], ai[:cut])
            prev, start = (float(ti[cut - 1]), float(ai[cut - 1])), start + cut
    steps.check(BIB, TURN, "bib_147.csv", ref)
    return late


@pytest.mark.parametrize("chunk", [50, 60, 1000])  # 60: the sample first in its chunk
@pytest.mark.parametrize("shift", [0.05, -0.03, 0.5])  # s: late, early, 5 periods late
def test_one_late_or_early_stamp_is_repaired(chunk: int, shift: float) -> None:
    t, a = _turn()
    clean = t[60]
    t[60] += shift
    late = _repaired_check(t, a, chunk)
    assert len(late) == 1, late
    k, s = late[0]
    assert k == 61 and isinstance(s, LateStamp) and s.logged == t[60]
    assert abs(s.repaired - clean) < 2e-3  # the neighbours' mean: within the jitter


def test_a_clock_jump_is_still_refused() -> None:
    with pytest.raises(StrapcalError, match="a time column that jumps"):
        _repaired_check(*_turn(jump_s=0.12))


def _plant(tmp: Path, position: str, edit) -> Path:
    run = RunFiles.read(BIB, EXAMPLES / "bib" / "data")
    recs = run.records(position)
    run.set_records(position, edit(run, recs))
    run.write(tmp / "data")
    return tmp / "data"


def _collect(data: Path):
    raw = read_data(BIB, data)
    return raw, collect(BIB, raw, specs_from_service(BIB), quiet=True)


def test_bib_with_one_late_stamp_is_accepted_and_the_sample_left_out(tmp_path: Path) -> None:
    """bib's D33, sample 61 stamped 50 ms late (50 time resolutions): accepted with a
    warning naming the file, the position and the sample; the fit's sums are those of
    the run with that record cut out (a lost frame), so its wrong time reaches nothing.
    D33 has lost its record 91 as well, so its stamps do not confirm the records'
    order as the samples' numbers, and 50 ms off the sample grid is over a quarter
    period: the position keeps its stamps (this repair) and a second warning says so
    (`strapcal.fit.sample_clock`; with the order confirmed the stamp goes on the grid,
    test_stamp_bursts)."""
    late = _plant(
        tmp_path / "late",
        "D33",
        lambda run, recs: [
            run.put(r, {0: run.get(r, 0) + 50}) if k == 60 else r
            for k, r in enumerate(recs)
            if k != 90
        ],
    )
    cut = _plant(tmp_path / "cut", "D33", lambda run, recs: recs[:60] + recs[61:90] + recs[91:])
    raw, got = _collect(late)
    assert len(raw.warnings) == 2, raw.warnings
    assert raw.warnings[1].startswith("bib_179.csv: position D33: sample 61's stamp steps 50 ms")
    assert "its time stamps are kept" in raw.warnings[1]
    text = raw.warnings[0]
    assert text.startswith("bib_179.csv: position D33: sample 61 (t = 6.05 s logged)"), text
    assert "0.05 s late" in text and "left out of the fit" in text, text
    _, ref = _collect(cut)
    a, b = got.accumulator.stats(), ref.accumulator.stats()
    assert a.count == b.count
    assert np.allclose(a.mean, b.mean, rtol=1e-12, atol=0) and np.allclose(a.M2, b.M2, rtol=1e-9)
    assert got.realised_rate["D33"] == pytest.approx(ref.realised_rate["D33"], rel=1e-12)


def test_bib_with_a_restamped_repeat_is_still_refused(tmp_path: Path) -> None:
    def repeat(run: RunFiles, recs: list) -> list:
        new = recs[:60] + recs[57:60] + recs[60:]
        t0, dt = run.get(recs[0], 0), run.get(recs[1], 0) - run.get(recs[0], 0)
        return [run.put(r, {0: t0 + k * dt}) for k, r in enumerate(new)]

    with pytest.raises(StrapcalError, match="a time column that jumps"):
        _collect(_plant(tmp_path, "D33", repeat))
