"""PC stamps that step by half a sample period or more: the samples numbered by order.

At 50 Hz a PC's 3 ms jitter (σ), or its 15.625 ms tick, moves single steps of the stamps
by half the 20 ms period or more. Each such step counted its samples wrong (rint of the
step over the period), and a step over a quarter period kept the position's stamps: at 3
ms every position kept them, the sample clock was dropped without a word, and every
turn's rate was the slope over jittered stamps. Measured before
(`benchmarks/pc_stamps_coverage.py run <bib at 50 Hz> --runs 40 --means 0,1:3:50`): gyro
β spread/printed σ 2.5–3.7 (regression) and up to 34 (canonical), U coverage down to 0
%, no warning; the tick was refused as late stamps. Now (`stamp_numbers.in_order`) a
position whose stamps confirm the records' order (block medians stepping by under half a
period) is numbered by it. Independent reference: the simulated device's true period in
PC seconds, b_nom·(1 + clock) (strapcal.simulate.pc_stamps), and the truth's gyro scale
factors. At 100 Hz, Windows' 15.625 ms tick (longer than the period) gave canonical gyro
β 80–135σ off, accepted.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from conftest import EXAMPLES
from strapcal.analysis.pipeline import calibrate
from strapcal.errors import StrapcalError
from strapcal.fit.sample_clock import sample_clock
from strapcal.fit.stamp_numbers import in_order
from strapcal.service.loader import load_service_file
from strapcal.simulate.inmemory import simulated_raw
from strapcal.simulate.pc_stamps import PcStamps
from strapcal.simulate.truth import load_truth

CLOCK = 50e-6
B = 0.02  # s: 50 Hz


def _bib_at(rate: int, folder):  # type: ignore[no-untyped-def]
    """bib sampled at `rate` Hz (its noise is a density: the same unit, more data)."""
    text = (EXAMPLES / "bib" / "service.xml").read_text(encoding="utf-8")
    old = '<sample-rate unit="Hz">10</sample-rate>'
    assert old in text
    path = folder / "service.xml"
    path.write_text(text.replace(old, f'<sample-rate unit="Hz">{rate}</sample-rate>'), "utf-8")
    sf = load_service_file(str(path))
    return sf, load_truth(str(EXAMPLES / "bib" / "truth.xml"), sf)


@pytest.fixture(scope="module")
def bib50(tmp_path_factory):  # type: ignore[no-untyped-def]
    return _bib_at(50, tmp_path_factory.mktemp("bib50"))


def test_the_order_is_confirmed_by_the_end_stamps_not_by_each_step() -> None:
    rng = np.random.default_rng(3)
    n = 600
    true = 0.004 + B * (1 + CLOCK) * np.arange(n)
    jittered = true + rng.normal(0.0, 3e-3, n)
    steps = np.rint(np.diff(jittered) / B)
    assert (steps != 1).any()  # the step-by-step count misses samples here
    assert in_order(jittered, B)
    assert in_order(np.floor(true / 15.625e-3) * 15.625e-3, B)  # a tick near the period
    lost = np.r_[true[:300], true[301:]]  # record 301 lost: the end is a period later
    assert not in_order(lost, B)
    tail = jittered.copy()
    tail[-4:] += 0.05  # a burst of late last stamps does not move the last block's median
    assert in_order(tail, B)


def test_the_order_holds_a_drifting_clock_over_a_long_position() -> None:
    """A 2-minute static at 100 Hz under Windows' tick, on a device clock 50 ppm off the
    PC's: its end is 6 ms later than the nominal period puts it, more than half a
    period, while neighbouring blocks move by 8 µs; a lost record is still found."""
    b = 0.01
    long = np.floor((0.002 + b * (1 + CLOCK) * np.arange(12_000)) / 15.625e-3) * 15.625e-3
    assert abs((long[-1] - long[0]) - b * 11_999) > 0.5 * b  # the ends alone would not do
    assert in_order(long, b)
    assert not in_order(np.r_[long[:6000], long[6001:]], b)
    assert not in_order(np.r_[long[:6008], long[6009:]], b)  # inside a block


@pytest.mark.parametrize(
    ("rate", "tick", "jitter"),
    # 100 Hz with Windows' tick: before, canonical gyro β 135σ off, not refused
    [(50, 1e-3, 3e-3), (50, 15.625e-3, 0.0), (100, 15.625e-3, 0.0)],
)
def test_jitter_or_a_tick_near_the_period_keeps_the_sample_clock(
    tmp_path, rate, tick, jitter
) -> None:
    sf, truth = _bib_at(rate, tmp_path)
    raw = simulated_raw(sf, dataclasses.replace(truth, stamps=PcStamps(tick, jitter, CLOCK)), 2)
    res = calibrate(sf, raw, quiet=True)
    clock = res.sample_clock
    assert clock is not None and not clock.kept_stamps
    true = clock.nominal_period * (1.0 + CLOCK)
    assert abs(clock.period / true - 1.0) < 3.0 * clock.relative_sigma
    assert any("numbered by the records' order" in w for w in res.warnings or ())
    # every gyro's scale factor (input per reading, K = e/β) within 4 printed σ, both
    # methods: with the rates from jittered stamps the canonical β was 34σ off
    chans = zip(sf.device.channels, truth.channels)
    want = {c.id: t.beta for c, t in chans if c.kind == "gyro"}
    for fit in res.fits:
        if fit.channel in want:
            (beta,) = [p for p in fit.parameters if p.name == "beta"]
            assert abs(beta.value - want[fit.channel]) < 4.0 * beta.sigma, fit.channel
    for ch in res.canonical.channels:
        if ch.channel in want:
            (beta,) = [p for p in ch.parameters if p.name == "beta"]
            assert abs(beta.value - want[ch.channel]) < 4.0 * beta.sigma_total, ch.channel


def test_every_position_off_the_grid_is_refused_not_dropped(bib50) -> None:
    """Where no position's numbers can be told (each lost a record and steps over a
    quarter period), the sample clock cannot be fitted: refused, naming the file and
    the position, where the clock was dropped without a word."""
    sf, truth = bib50
    raw = simulated_raw(sf, dataclasses.replace(truth, stamps=PcStamps(1e-3, 3e-3, CLOCK)), 2)
    for k, pos in enumerate(raw.positions):
        raw.positions[k] = _first_lost(pos)
    with pytest.raises(StrapcalError, match="no sample clock can be fitted") as err:
        sample_clock(sf, raw, 1e-3)
    assert err.value.file and "position " in err.value.where


def _first_lost(samples):  # type: ignore[no-untyped-def]
    from strapcal.readers.samples import PositionSamples

    def chunks():  # type: ignore[no-untyped-def]
        for j, c in enumerate(samples.chunks()):
            if j == 0 and len(c) > 20:
                c = dataclasses.replace(
                    c,
                    **{
                        f.name: np.delete(getattr(c, f.name), len(c) // 2, axis=0)
                        for f in dataclasses.fields(c)
                        if getattr(c, f.name) is not None and f.name != "tick_step"
                    },
                )
            yield c

    return PositionSamples(samples.position, samples.quality, chunks)
