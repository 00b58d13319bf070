"""The device's sample clock reconstructed from PC time stamps (`strapcal.fit.sample_clock`).

A PC's stamps of a device clock 50 ppm off its own, rounded to 1 ms, tilt a 12 s turn's
slope by ~q_t/T (5e-5: REPORT-hE); on the device's grid t̂_k = a_p + b̂·k, b̂ pooled over
the run's 210 positions, the turn's rate is good to ~δb/b (~1e-6).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from conftest import EXAMPLES
from strapcal.fit.channels import specs_from_service
from strapcal.fit.collect import collect
from strapcal.fit.sample_clock import sample_clock
from strapcal.fit.stamp_stretches import OFF_GRID
from strapcal.fit.turn_rate import turn_line
from strapcal.readers.samples import PositionSamples
from strapcal.service.loader import load_service_file
from strapcal.simulate.inmemory import simulated_raw
from strapcal.simulate.pc_stamps import PcStamps
from strapcal.simulate.truth import load_truth

Q_T = 1e-3  # bib's millisecond time field
Q_PSI = np.radians(1e-6)  # bib's µdeg table angle
CLOCK = 50e-6


@pytest.fixture(scope="module")
def bib():
    sf = load_service_file(str(EXAMPLES / "bib" / "service.xml"))
    return sf, load_truth(str(EXAMPLES / "bib" / "truth.xml"), sf)


def _rates(sf, truth, stamps: PcStamps | None, seed: int = 3):
    raw = simulated_raw(sf, dataclasses.replace(truth, stamps=stamps), seed)
    data = collect(sf, raw, specs_from_service(sf), quiet=True)
    return data, raw


def test_turn_rates_on_the_device_grid_hold_a_drifting_rounded_clock(bib) -> None:
    sf, truth = bib
    exact, _ = _rates(sf, truth, None)  # the angle on the sample grid: the true rates
    data, raw = _rates(sf, truth, PcStamps(Q_T, 0.0, CLOCK))
    assert data.clock is not None and not data.clock.kept
    assert abs(data.clock.period * sf.interface.sample_rate - 1.0 - CLOCK) < 5e-6
    assert 0.0 < data.clock.relative_sigma < 5e-6
    err = np.array([data.realised_rate[n] / r - 1.0 for n, r in exact.realised_rate.items()])
    # every turn's rate within 3·δb/b ⊕ its own angle quantisation (the clock's error is
    # common): the stamps' own slope missed by up to ~q_t/T = 8e-5 (old code below)
    assert np.abs(err - np.median(err)).max() < 2e-7
    assert np.abs(err).max() < 3.0 * data.clock.relative_sigma + 2e-7
    # the old path: each turn's slope on its own stamps
    at = [k for k, p in enumerate(sf.plan.positions) if p.kind != "static"]
    old = []
    for k in at[:16]:
        c = raw.positions[k].load()
        rate, _ = turn_line(c.time, np.unwrap(c.table_angle), Q_PSI, Q_T)
        old.append(rate / exact.realised_rate[sf.plan.positions[k].name] - 1.0)
    assert np.abs(old).max() > 2e-5


def test_jittered_clean_stamps_lose_no_sample_to_the_screen(bib) -> None:
    sf, truth = bib
    st = dataclasses.replace(truth, stamps=PcStamps(Q_T, 0.5e-3, CLOCK))
    at = next(k for k, p in enumerate(sf.plan.positions) if p.kind != "static")
    name = sf.plan.positions[at].name
    for seed in range(3):
        raw = simulated_raw(sf, st, seed)
        clock = sample_clock(sf, raw, Q_T)
        assert clock is not None and name not in clock.kept
        chunk = next(clock.chunks(name, raw.positions[at].chunks()))
        _, on = turn_line(chunk.time, np.unwrap(chunk.table_angle), Q_PSI, Q_T)
        assert on.all()  # the old screen dropped a third of them (REPORT-hE)


def _late(samples: PositionSamples, at: int, by: float) -> PositionSamples:
    def chunks():  # type: ignore[no-untyped-def]
        for c in samples.chunks():
            t = c.time.copy()
            t[at] += by
            yield dataclasses.replace(c, time=t)

    return PositionSamples(samples.position, samples.quality, chunks)


def _lost(samples: PositionSamples, at: int) -> PositionSamples:
    """`samples` without sample `at` of the first chunk (a record lost)."""

    def chunks():  # type: ignore[no-untyped-def]
        for j, c in enumerate(samples.chunks()):
            if j:
                yield c
                continue
            cut = {
                f.name: np.delete(getattr(c, f.name), at, axis=0)
                for f in dataclasses.fields(c)
                if getattr(c, f.name) is not None and f.name != "tick_step"
            }
            yield dataclasses.replace(c, **cut)

    return PositionSamples(samples.position, samples.quality, chunks)


def test_a_stamp_off_its_grid_keeps_the_position_s_stamps_with_a_warning(bib) -> None:
    sf, truth = bib
    raw = simulated_raw(sf, dataclasses.replace(truth, stamps=PcStamps(Q_T, 0.0, CLOCK)), 5)
    at = next(k for k, p in enumerate(sf.plan.positions) if p.kind != "static")
    name = sf.plan.positions[at].name
    late = 0.3 / sf.interface.sample_rate  # 30 ms at 10 Hz: beyond a quarter period
    assert late > OFF_GRID / sf.interface.sample_rate
    # a record lost after it: the stamps do not confirm the records' order
    raw.positions[at] = _late(_lost(raw.positions[at], 80), 40, late)
    data = collect(sf, raw, specs_from_service(sf), quiet=True)
    assert data.clock is not None and list(data.clock.kept) == [name]
    said = [w for w in raw.warnings if f"position {name}:" in w and "stamps are kept" in w]
    assert len(said) == 1 and "sample 41" in said[0]
    # the others are on the grid; this one keeps its stamps (repaired as before)
    chunk = next(data.clock.chunks(name, raw.positions[at].chunks()))
    assert chunk.time[40] == pytest.approx(next(raw.positions[at].chunks()).time[40])


def test_stamps_on_the_sample_grid_change_nothing(bib) -> None:
    sf, truth = bib
    raw = simulated_raw(sf, truth, 1)
    assert sample_clock(sf, raw, Q_T) is None  # the shipped example's exact grid
    data = collect(sf, raw, specs_from_service(sf), quiet=True)
    assert data.clock is None


def test_a_uniform_grid_is_told_from_a_drifting_one() -> None:
    from strapcal.fit.stamp_numbers import Steps as _Steps
    from strapcal.fit.stamp_stretches import deviations, stretches

    def _position(k, s, q, b):  # type: ignore[no-untyped-def]
        dev = deviations(k, s, b)
        return dev if isinstance(dev, str) else stretches(k, s, dev, q)

    b = 0.1
    k = np.arange(200)
    steps = _Steps(b)
    s = np.rint((0.3e-3 + k * b * (1 + CLOCK)) / Q_T) * Q_T
    got = np.concatenate([steps.next(s[:70]), steps.next(s[70:])])  # across chunks
    assert np.array_equal(got, k)
    fit = _position(got, s, Q_T, b)
    assert not isinstance(fit, str) and fit.steps is None  # rounding flips are no steps
    assert abs(fit.line.sks / fit.line.skk / b - 1.0 - CLOCK) < 3e-5
    dropped = np.delete(s, 50)  # a dropped sample: k jumps by 2, still on the grid
    assert np.array_equal(_Steps(b).next(dropped), np.delete(k, 50))
    twice = np.insert(s, 50, s[50])  # a repeated stamp: two samples on one k
    assert isinstance(_position(_Steps(b).next(twice), twice, Q_T, b), str)
