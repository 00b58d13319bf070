"""Bursts of late stamps, a late last stamp and a stamp error across a read chunk's edge
(`strapcal.fit.stamp_bursts`, `strapcal.fit.late_stamps`, `strapcal.fit.stamp_chunks`):
repaired with a warning naming the samples, the samples left out of the fit exactly as
if their records were cut out, while a clock jump, a burst longer than MAX_BURST and a
stale angle are still refused, each with its own cause."""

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
from strapcal.fit.late_stamps import repair_chunk
from strapcal.fit.stamp_bursts import MAX_BURST
from strapcal.fit.stamp_limit import StepRef
from strapcal.readers import read_data
from test_angle_steps import BIB, TURN, _turn

LOST = 90  # a record lost in D33 (0-based): its stamps no longer confirm its order


def _check(t: np.ndarray, a: np.ndarray, chunk: int = 50) -> list:
    """The chunk-wise repair with the undecided samples carried, then the step check,
    as `collect` runs them; the (sample, LateStamp) repaired."""
    steps, late, prev, start = AngleSteps(), [], None, 0
    ref = StepRef(*resolutions(BIB))
    for end in [*range(chunk, len(t), chunk), len(t)]:
        ti, ai = t[start:end], a[start:end]
        ti, _, cut = repair_chunk(ti, ai, prev, start, late, ref, end == len(t))
        if cut:
            steps.add(ti[:cut], ai[:cut])
            prev, start = (float(ti[cut - 1]), float(ai[cut - 1])), start + cut
    steps.check(BIB, TURN, "bib_147.csv", ref)
    return late


@pytest.mark.parametrize("chunk", [50, 49, 48, 1000])  # 48–49: the burst across the edge
@pytest.mark.parametrize("ms", [(20, 15), (12, 30, 18), (25, 14, 30, 40)])  # ℓ ≈ 8 ms
def test_a_burst_of_late_stamps_is_repaired(chunk: int, ms: tuple) -> None:
    t, a = _turn()
    clean = t.copy()
    t[48 : 48 + len(ms)] += np.array(ms) * 1e-3
    late = _check(t, a, chunk)
    assert [k for k, _ in late] == list(range(49, 49 + len(ms))), late
    for k, s in late:
        assert abs(s.repaired - clean[k - 1]) < 2e-3 and s.burst == len(ms)


@pytest.mark.parametrize("chunk", [50, 1000])
def test_a_burst_longer_than_the_maximum_is_refused_naming_it(chunk: int) -> None:
    t, a = _turn()
    t[40 : 41 + MAX_BURST] += 0.02  # MAX_BURST + 1 stamps, 20 ms late
    with pytest.raises(StrapcalError) as err:
        _check(t, a, chunk)
    why = err.value.reason
    assert err.value.file == "bib_147.csv" and err.value.where == f"position {TURN.name}"
    assert why.startswith(f"samples 41–{41 + MAX_BURST} (t = 4.02"), why
    assert f"{MAX_BURST + 1} consecutive time stamps" in why and "residuals -0.5" in why, why
    assert f"longer than the {MAX_BURST} samples repaired" in why, why


@pytest.mark.parametrize("chunk", [50, 60, 1000])  # 60: the jump at a chunk edge
def test_a_clock_jump_is_refused_as_a_jump(chunk: int) -> None:
    with pytest.raises(StrapcalError, match="a time column that jumps") as err:
        _check(*_turn(jump_s=0.02), chunk=chunk)
    assert err.value.reason.startswith("sample 61 ")


@pytest.mark.parametrize("last", [1, 2, MAX_BURST])
def test_the_last_samples_off_are_left_out(last: int) -> None:
    """A late last stamp, or a clock 20 ms ahead from the last `last` samples on: the
    same to the data (no later step), left out either way."""
    t, a = _turn()
    t[-last:] += 0.02
    late = _check(t, a)
    assert [k for k, _ in late] == list(range(121 - last, 121)), late
    assert all(s.tail for _, s in late)


def test_a_jump_before_the_last_samples_is_refused() -> None:
    t, a = _turn()
    t[-MAX_BURST - 1 :] += 0.02
    with pytest.raises(StrapcalError, match="a time column that jumps"):
        _check(t, a)


def test_clean_jittered_turns_are_never_repaired() -> None:
    """Gaussian jitter of 0.5 ms between the two clocks, ms stamps: 40 turns."""
    for seed in range(40):
        rng = np.random.default_rng(seed)
        k = np.arange(120) / 10.0
        t = np.round((k + rng.normal(0, 5e-4, k.size)) * 1e3) / 1e3
        a = np.round(np.degrees(0.5236 * k) * 1e6) / 1e6 * np.pi / 180
        assert _check(t, a) == []


def _plant(tmp: Path, edit) -> Path:
    run = RunFiles.read(BIB, EXAMPLES / "bib" / "data")
    run.set_records("D33", edit(run, run.records("D33")))
    run.write(tmp / "data")
    return tmp / "data"


def _late(rows: dict[int, int], lost: int | None = None):
    """D33's records with row k's stamp rows[k] ms late, and record `lost` lost."""
    return lambda run, recs: [
        run.put(r, {0: run.get(r, 0) + rows[k]}) if k in rows else r
        for k, r in enumerate(recs)
        if k != lost
    ]


def _cut(rows: dict[int, int], lost: int | None = None):
    return lambda run, recs: [r for k, r in enumerate(recs) if k not in rows and k != lost]


@pytest.mark.parametrize(
    "rows, head",
    [
        ({60: 50, 61: 30, 62: 9}, "samples 61–63 (t = 6.05, 6.13, 6.209 s logged): a burst of 3"),
        ({118: 40, 119: 9}, "samples 118–119 (t = 11.84, 11.909 s logged), the position's last"),
        ({0: 50}, "sample 1 (t = 0 s logged), the position's first"),  # h86: a head
    ],
)
def test_bib_sums_equal_those_with_the_records_cut_out(tmp_path: Path, rows, head) -> None:
    """bib's D33 with a burst of late stamps, late last or first stamps, one of them
    stepping off the sample grid by more than a quarter period (25 ms), and record 91
    lost, so that the stamps do not confirm the records' order as the samples'
    numbers: the position keeps its stamps (`strapcal.fit.sample_clock`, warned) and is
    repaired as before, accepted with one repair warning naming the file, the position
    and the samples; the fit's sums (count, mean, M2) and the realised rate are those of
    the run with those records cut out."""
    raw = read_data(BIB, _plant(tmp_path / "late", _late(rows, LOST)))
    got = collect(BIB, raw, specs_from_service(BIB), quiet=True)
    assert len(raw.warnings) == 2, raw.warnings
    assert raw.warnings[0].startswith(f"bib_179.csv: position D33: {head}"), raw.warnings[0]
    assert "left out of the fit" in raw.warnings[0]
    assert "its time stamps are kept" in raw.warnings[1], raw.warnings[1]
    cut = read_data(BIB, _plant(tmp_path / "cut", _cut(rows, LOST)), allow_incomplete=True)
    ref = collect(BIB, cut, specs_from_service(BIB), quiet=True)
    a, b = got.accumulator.stats(), ref.accumulator.stats()
    assert a.count == b.count
    assert np.allclose(a.mean, b.mean, rtol=1e-12, atol=0) and np.allclose(a.M2, b.M2, rtol=1e-9)
    assert got.realised_rate["D33"] == pytest.approx(ref.realised_rate["D33"], rel=1e-12)


@pytest.mark.parametrize(
    "rows, chunk, steps, counted",
    [
        ({119: 7}, 65536, 1, True),
        ({69: 7, 70: 12, 71: 5}, 50, 4, True),
        ({0: 40, 1: 20}, 65536, 2, True),  # the first 40 ms late: its step to the next is 20 ms
        # over a quarter period, the order confirmed by the stamps: on the grid too
        ({60: 50, 61: 30, 62: 9}, 65536, 4, True),
        ({0: 50}, 65536, 1, False),  # a 50 ms step counts 0 samples: numbered by order
    ],
)
def test_bib_stamps_late_on_the_sample_grid_reach_nothing(
    tmp_path: Path, rows, chunk, steps, counted
) -> None:
    """bib's D33 with a late last stamp, a burst across a read chunk's edge (D33 in
    chunks of 50: 71 + 49 samples), or late first stamps, each stepping by under a
    quarter period, or by more where the stamps confirm the records' order as the
    samples' numbers (no record lost): the run's times are put on the device's sample grid
    (`strapcal.fit.sample_clock`), which the stamps' lateness does not reach: nothing
    repaired, one warning naming D33's steps, every sample fitted, the fit's sums and
    D33's rate those of the run on time. Where the step-by-step count of the samples
    missed one, a second warning says that D33 was numbered by its records' order."""
    raw = read_data(BIB, _plant(tmp_path, _late(rows)), chunk_samples=chunk)
    got = collect(BIB, raw, specs_from_service(BIB), quiet=True)
    assert len(raw.warnings) == 2 - counted, raw.warnings
    s = "s" if steps > 1 else ""
    assert f"D33 (bib_179.csv, {steps} step{s})" in raw.warnings[-1], raw.warnings
    assert "no step reaches a rate" in raw.warnings[-1]
    if not counted:
        assert "numbered by the records' order" in raw.warnings[0]
        assert "D33 (bib_179.csv)" in raw.warnings[0]
    assert got.clock is not None and not got.clock.kept
    clean = read_data(BIB, EXAMPLES / "bib" / "data", chunk_samples=chunk)
    ref = collect(BIB, clean, specs_from_service(BIB), quiet=True)
    a, b = got.accumulator.stats(), ref.accumulator.stats()
    assert a.count == b.count
    assert np.allclose(a.mean, b.mean, rtol=1e-9, atol=0) and np.allclose(a.M2, b.M2, rtol=1e-6)
    assert got.realised_rate["D33"] == pytest.approx(ref.realised_rate["D33"], rel=1e-9)


def test_a_ramp_of_late_last_stamps_is_one_tail() -> None:
    """The last four stamps late by a ramp whose steps are off under ℓ, then over it (ℓ
    ≈ 8 ms here; simulated bib at 3 ms mean latency, run 41's D05: 1, 2, 5, 9 ms at ℓ ≈
    3 ms): one tail, left out, not a soft cluster apart from a hard one (refused as a
    jump while clusters were split at every point no window crossed, the tail not
    counted as crossing)."""
    t, a = _turn()
    t[-4:] += np.array([2, 4, 11, 21]) * 1e-3
    late = _check(t, a)
    assert [k for k, _ in late] and all(s.tail for _, s in late), late
