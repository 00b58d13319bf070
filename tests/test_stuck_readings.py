"""The repeated-reading check (`strapcal.fit.stuck`): its bound, its bookkeeping across
chunks, and the planted faults it refuses (a channel stuck in one position, readings
clipped below the field's range) while the clean examples pass."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from conftest import EXAMPLES
from planted_edit import RunFiles
from strapcal.errors import StrapcalError
from strapcal.fit import stuck
from strapcal.fit.channels import specs_from_service
from strapcal.fit.collect import collect
from strapcal.fit.handheld.samples import gather
from strapcal.readers import read_data
from strapcal.service.loader import load_service_file


def _runs(x: np.ndarray, cuts: list[int], skip=None) -> stuck.Runs:
    r = stuck.Runs(skip or [(math.nan, math.nan)] * x.shape[1])
    t = np.arange(x.shape[0]) * 0.1
    for a, b in zip([0, *cuts], [*cuts, x.shape[0]]):
        r.add(x[a:b], t[a:b])
    return r


def test_runs_are_counted_across_chunk_boundaries() -> None:
    rng = np.random.default_rng(3)
    x = np.round(rng.normal(0.0, 2.0, (3000, 3)))
    x[1000:1040, 1] = 7.0  # a run of 40 across the cut at 1010
    whole, split = _runs(x, []), _runs(x, [1, 17, 1010, 1020, 2999])
    for f in ("length", "start", "start_time", "value", "diff_sq", "step"):
        assert np.array_equal(getattr(whole, f), getattr(split, f)), f
    assert split.length[1] >= 40 and split.start[1] <= 1000 and split.value[1] == 7.0
    assert split.n == 3000 and np.all(split.step == 1.0)


def test_runs_at_the_fields_limits_are_the_saturation_checks() -> None:
    x = np.zeros((200, 1))
    x[::2] = 1.0
    x[50:150, 0] = 32767.0
    assert _runs(x, [90], [(-32768.0, 32767.0)]).length[0] == 1
    assert _runs(x, [90]).length[0] == 100


@pytest.mark.parametrize("sigma", [0.3, 1.0, 4.4, 25.0])
def test_the_limit_is_the_least_run_within_the_bound(sigma: float) -> None:
    N, C = 50_000, 4
    L = stuck.run_limit(sigma, 1.0, N, C)
    p = math.erf(1.0 / (2 * math.sqrt(2) * stuck.MARGIN * sigma))
    assert L is not None and C * N * p ** (L - 1) <= stuck.ALPHA
    assert L == stuck.MIN_RUN or C * N * p ** (L - 2) > stuck.ALPHA
    assert stuck.run_limit(0.0, 1.0, N, C) is None  # no noise measured: no test
    assert stuck.run_limit(sigma, math.inf, N, C) is None  # a channel that never moves


@pytest.mark.parametrize("sigma", [0.4, 1.0, 2.0])
def test_the_bound_on_one_run_holds_for_quantised_white_noise(sigma: float) -> None:
    """Per sample, a run of L equal readings starts with probability ≤ p^(L−1),
    p = erf(q/(2√2σ)) at the full σ (MARGIN only widens it), whatever the mean."""
    rng = np.random.default_rng(11)
    n = 400_000
    mean = 0.37 + 0.5 * np.sin(np.arange(n) / 5000.0)  # a slow signal under the noise
    x = np.round(mean + rng.normal(0.0, sigma, n))
    p = math.erf(1.0 / (2 * math.sqrt(2) * sigma))
    same = x[1:] == x[:-1]
    for L in (2, 3, 4):
        window = np.lib.stride_tricks.sliding_window_view(same, L - 1).all(axis=1)
        rate = window.mean()
        assert rate <= p ** (L - 1) + 4 * math.sqrt(p ** (L - 1) / n), (L, rate, p ** (L - 1))


def _collect(folder: Path, sf) -> None:
    collect(sf, read_data(sf, folder), specs_from_service(sf), quiet=True)


def _edit(example: str, tmp: Path, edit) -> tuple[object, Path]:
    sf = load_service_file(str(EXAMPLES / example / "service.xml"))
    run = RunFiles.read(sf, EXAMPLES / example / "data")
    edit(run, sf)
    run.write(tmp / "data")
    return sf, tmp / "data"


def _stuck_in(position: str, channel: str):
    def edit(run: RunFiles, sf) -> None:
        i = run.column(channel)
        recs = run.records(position)
        v = run.get(recs[0], i)
        run.set_records(position, [run.put(r, {i: v}) for r in recs])

    return edit


def _clipped(channel: str, share: float):
    def edit(run: RunFiles, sf) -> None:
        i = run.column(channel)
        peak = max(abs(run.get(r, i)) for p in run.where for r in run.records(p))
        lim = round(share * peak)
        for p in run.where:
            recs = run.records(p)
            run.set_records(p, [run.put(r, {i: max(-lim, min(lim, run.get(r, i)))}) for r in recs])

    return edit


def test_bdus_v_clean_passes_and_a_channel_stuck_in_one_static_is_refused(tmp_path: Path) -> None:
    sf = load_service_file(str(EXAMPLES / "bdus-v" / "service.xml"))
    _collect(EXAMPLES / "bdus-v" / "data", sf)  # the clean example passes
    sf, data = _edit("bdus-v", tmp_path, _stuck_in("S09", "G1"))
    with pytest.raises(StrapcalError) as err:
        _collect(data, sf)
    text = str(err.value)
    assert err.value.file == "pos009.bin" and "position S09" in text
    assert "channel G1 repeats one reading" in text and "500 consecutive samples" in text


def test_bdus_v_gyro_clipped_below_its_field_is_refused(tmp_path: Path) -> None:
    sf, data = _edit("bdus-v", tmp_path, _clipped("G1", 0.97))
    with pytest.raises(StrapcalError) as err:
        _collect(data, sf)
    assert "channel G1 repeats one reading" in str(err.value)
    assert err.value.file.endswith(".bin") and "position D" in str(err.value)


def test_handheld_clean_passes_stuck_and_clipped_are_refused(tmp_path: Path) -> None:
    ex = EXAMPLES / "mpu6050-handheld"
    sf = load_service_file(str(ex / "service.xml"))
    gather(sf, read_data(sf, ex / "data"))  # clean: its saturated turns are not a run
    for k, edit in enumerate((_stuck_in("S5", "GX"), _clipped("GX", 0.6))):
        sf, data = _edit("mpu6050-handheld", tmp_path / str(k), edit)
        with pytest.raises(StrapcalError) as err:
            gather(sf, read_data(sf, data))
        text = str(err.value)
        assert err.value.file.startswith("example_data_calibration.csv records ")
        assert "channel GX repeats one reading" in text
        assert ("position S5" in text) if k == 0 else ("position T" in text)
