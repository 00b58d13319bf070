"""Stamps coarser than their field: a PC's tick written into a finer column.

`strapcal.fit.stamp_resolution`: a 4 or 10 ms OS tick in bib's millisecond field moves a
stamp's step off the sample grid by a whole tick, and the step screen took every such
rounding flip for a late stamp: b̂ came out as the nominal period exactly with δb/b
~1e-17 while the device clock was 50 ppm off (gyro β 27σ off, silently); a 15.625 ms
tick (no whole number of milliseconds) gave b̂ 6 % short. Independent reference: the
simulated device's true period in PC seconds, b_nom·(1 + clock) (strapcal.simulate.
pc_stamps).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from conftest import EXAMPLES
from strapcal.analysis.pipeline import calibrate
from strapcal.fit.stamp_resolution import PERVASIVE, StampResolution
from strapcal.results.read import results_from_bytes
from strapcal.results.write import results_to_bytes
from strapcal.service.loader import load_service_file
from strapcal.simulate.inmemory import simulated_raw
from strapcal.simulate.pc_stamps import PcStamps
from strapcal.simulate.truth import load_truth

MS = 1e-3
CLOCK = 50e-6


def test_a_tick_of_whole_quanta_is_their_common_divisor() -> None:
    res = StampResolution(MS)
    for shift in (3, 40, 97):  # three positions, each with one 10 ms rounding flip
        dev = np.zeros(120)
        dev[shift] = 10 * MS
        res.add(dev, 1.5 * MS)
    assert res.value() == pytest.approx(10 * MS)


@pytest.mark.parametrize(
    "steps",
    [
        [[20.0]],  # one clock step of 20 ms in one position: an event, not a resolution
        [[3.0, -3.0], [2.0, -2.0], [5.0, -5.0]],  # late stamps out and back
        [[0.0]],  # no step at all
    ],
)
def test_events_keep_the_fields_quantum(steps) -> None:
    res = StampResolution(MS)
    for position in steps:
        dev = np.zeros(200)
        dev[10 : 10 + len(position)] = np.array(position) * MS
        res.add(dev, 1.5 * MS)
    assert res.value() == MS


def test_a_pervasive_step_size_is_a_tick_of_no_whole_quanta() -> None:
    """15.625 ms into a ms field off a 100 ms grid: 6 ticks (93.75 ms) or 7 (109.375),
    so two steps in five are 15 or 16 ms off the median; late stamps are not that many."""
    res = StampResolution(MS)
    rng = np.random.default_rng(1)
    for _ in range(5):
        dev = np.where(rng.random(300) < 0.4, rng.choice([15.0, 16.0], 300), 0.0) * MS
        dev += rng.choice([0.0, 1.0], 300) * MS * (dev == 0)
        res.add(dev, 1.5 * MS)
    assert 16 * MS <= res.value() <= 17 * MS
    few = StampResolution(MS)  # the same sizes on 5 % of the steps: late events
    for _ in range(5):
        dev = np.zeros(300)
        dev[: int(0.5 * PERVASIVE * 300)] = 15 * MS
        dev[1 : int(0.5 * PERVASIVE * 300) : 2] = 7 * MS  # no common divisor either
        few.add(dev, 1.5 * MS)
    assert few.value() == MS


@pytest.fixture(scope="module")
def bib():
    sf = load_service_file(str(EXAMPLES / "bib" / "service.xml"))
    return sf, load_truth(str(EXAMPLES / "bib" / "truth.xml"), sf)


@pytest.mark.parametrize("tick", [4e-3, 10e-3, 15.625e-3])
def test_the_period_holds_the_device_clock_under_a_coarse_tick(bib, tick) -> None:
    sf, truth = bib
    raw = simulated_raw(sf, dataclasses.replace(truth, stamps=PcStamps(tick, 0.0, CLOCK)), 3)
    res = calibrate(sf, raw, quiet=True)
    clock = res.sample_clock
    true = clock.nominal_period * (1.0 + CLOCK)
    assert abs(clock.period / true - 1.0) < 3.0 * clock.relative_sigma, tick
    assert clock.relative_sigma > 1e-7  # the flips carry the drift: a real σ, not ~1e-17
    assert clock.stamp_resolution is not None and clock.stamp_resolution >= tick * 0.99
    (warned,) = [w for w in res.warnings if "resolution" in w]
    assert "coarser than their field's 1 ms" in warned
    back = results_from_bytes(results_to_bytes(res, "x.xml"), "x.xml")  # XSD-validated
    assert back.sample_clock == clock


def test_the_fields_own_quantum_is_not_recorded(bib) -> None:
    sf, truth = bib
    raw = simulated_raw(sf, dataclasses.replace(truth, stamps=PcStamps(MS, 0.0, CLOCK)), 3)
    res = calibrate(sf, raw, quiet=True)
    assert res.sample_clock.stamp_resolution is None
    assert not any("resolution" in w for w in res.warnings or ())


def test_jitter_across_a_tick_is_not_cut_one_way(bib) -> None:
    """A 15.625 ms tick with 5 ms jitter at 10 Hz: the steps are 6 or 7 ticks and the
    median is one of them, so about it the steps' σ was 0 and a jitter's extra tick was
    cut in one direction only: b̂ came out 4.1σ short on average over 20 seeds (1σ at
    3 ms). About their mean the σ is the tick's spread, and those steps stay in the fit.
    Independent reference: the simulated device's period b_nom·(1 + clock)."""
    from strapcal.fit.sample_clock import sample_clock

    sf, truth = bib
    stamps = dataclasses.replace(truth, stamps=PcStamps(15.625e-3, 5e-3, CLOCK))
    z = []
    for seed in range(4):
        clock = sample_clock(sf, simulated_raw(sf, stamps, seed), MS)
        assert clock is not None
        z.append((clock.period / (clock.nominal * (1.0 + CLOCK)) - 1.0) / clock.relative_sigma)
    assert abs(np.mean(z)) < 1.5, z  # 4 runs: the mean's σ is 0.5
