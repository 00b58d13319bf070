"""A turning position's logged table angle must advance with its logged time
(strapcal.fit.angle_steps): a clock that jumps with no frame lost is refused, naming
the file, the position and the sample; frames lost (angle and time jump together), the
rounding of millisecond timestamps and micro-degree angles are not."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from clifuzz_run import run
from conftest import EXAMPLES
from planted_edit import RunFiles
from strapcal.errors import StrapcalError
from strapcal.fit.angle_steps import AngleSteps
from strapcal.service.loader import load_service_file

BIB = load_service_file(str(EXAMPLES / "bib" / "service.xml"))
TURN = next(p for p in BIB.plan.positions if p.kind == "dynamic")
RATE = np.radians(30.0)  # rad/s


def _turn(n: int = 120, jump_s: float = 0.0, lost: int = 0, seed: int = 1):
    """(time s, angle rad) of a 10 Hz turn logged as bib logs it (ms, µdeg), with the
    time jumping by `jump_s` (no frame lost) or `lost` frames missing, mid-turn."""
    rng = np.random.default_rng(seed)
    k = np.arange(n, dtype=float)
    k = np.r_[k[: n // 2], k[n // 2 + lost :]]
    t = k / 10.0 + rng.uniform(-4e-4, 4e-4, k.size)  # the two clocks' jitter
    a = RATE * t
    t = np.round(np.where(k >= n // 2, t + jump_s, t) * 1e3) / 1e3
    return t, np.round(np.degrees(a) * 1e6) / 1e6 * np.pi / 180


def _check(t: np.ndarray, a: np.ndarray, chunk: int = 50) -> None:
    steps = AngleSteps()
    for i in range(0, len(t), chunk):
        steps.add(t[i : i + chunk], a[i : i + chunk])
    steps.check(BIB, TURN, "bib_147.csv")


@pytest.mark.parametrize("lost", [0, 1, 5])
def test_rounding_jitter_and_lost_frames_pass(lost: int) -> None:
    _check(*_turn(lost=lost))


@pytest.mark.parametrize("chunk", [50, 60, 1000])  # 60: the jump at a chunk boundary
def test_a_time_jump_is_refused_naming_the_sample(chunk: int) -> None:
    with pytest.raises(StrapcalError) as err:
        _check(*_turn(jump_s=0.12), chunk=chunk)
    assert err.value.file == "bib_147.csv" and err.value.where == f"position {TURN.name}"
    assert err.value.reason.startswith("sample 61 (t = 6.1")
    assert "a time column that jumps" in err.value.reason and "1 such step)" in err.value.reason


def test_calibrate_refuses_bib_with_a_time_jump(tmp_path: Path) -> None:
    """bib's D33 with its clock 0.12 s ahead from the middle on: accepted before at
    330σ off (G3 τ), now refused naming the file."""
    run_files = RunFiles.read(BIB, EXAMPLES / "bib" / "data")
    recs = run_files.records("D33")
    col = 0  # t_ms
    n = len(recs)
    late = [run_files.put(r, {col: run_files.get(r, col) + 120}) for r in recs[n // 2 :]]
    run_files.set_records("D33", recs[: n // 2] + late)
    run_files.write(tmp_path / "data")
    service, data, out = EXAMPLES / "bib" / "service.xml", tmp_path / "data", tmp_path / "out"
    argv = ["calibrate", str(service), "--data", str(data), "--out", str(out), "--quiet"]
    o = run(argv, tmp_path)
    assert o.code == 1, o.stderr
    # the stamps are off the uniform grid: the times named are the device's sample grid
    # (`strapcal.fit.sample_clock`), where the 0.12 s jump reads as a lost sample (a 0.2 s
    # step) whose angle advanced by one period's
    assert f"{tmp_path / 'data' / 'bib_179.csv'}: position D33: sample 61 (t = 6.11 s)" in o.stderr
    assert "in a time step of 0.2 s" in o.stderr
    assert not (tmp_path / "out" / "results.xml").exists()


@pytest.mark.parametrize("sign, factor", [(-1.0, 1.0), (1.0, 2.0), (1.0, 0.85)])
def test_a_realised_rate_off_the_plan_is_refused(sign: float, factor: float) -> None:
    """The file of the position with the opposite rate (or another line's rate)."""
    t, a = _turn()
    planned = np.degrees(TURN.rate)
    with pytest.raises(StrapcalError) as err:
        _check(t, sign * factor * a * TURN.rate / RATE)
    assert err.value.where == f"position {TURN.name}"
    assert f"where the plan gives {planned:+.6g} deg/s" in err.value.reason
    assert "the file of another position" in err.value.reason


def test_the_plan_rate_within_ten_percent_passes() -> None:
    t, a = _turn()
    _check(t, 0.95 * a * TURN.rate / RATE)
