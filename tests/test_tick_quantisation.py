"""Quantisation of tick-ratio channels (issue 11 leftover): the reading n = M/T
moves by one measurement tick over the time ticks, Δ = 1/T, and the noise
model's floor uses that effective LSB (`strapcal.fit.tick_steps`)."""

from __future__ import annotations

import dataclasses

import numpy as np
from fuzzkit import EXAMPLES
from strapcal.analysis.pipeline import calibrate
from strapcal.readers import read_data
from strapcal.simulate.files import simulate_readings
from strapcal.simulate.inmemory import simulated_raw
from strapcal.simulate.truth import ChannelNoise
from test_truth_recovery import example, reduced


def _step(service, truth) -> float:
    """Δ of the simulated bib: one tick over clock / sample rate time ticks."""
    return 1.0 / round(truth.clock / service.interface.sample_rate)


def test_the_reader_gives_a_tick_channels_step() -> None:
    """bib's accelerometers read ticks over T ≈ 1.6e6 time ticks: Δ ≈ 6.25e-7."""
    service, truth = example("bib")
    raw = read_data(service, EXAMPLES / "bib" / "data")
    chunk = next(raw.positions[0].chunks())
    assert chunk.tick_step is not None
    kinds = [c.reading for c in service.device.channels]
    for step, kind in zip(chunk.tick_step, kinds):
        if kind == "tick-ratio":
            assert abs(step / _step(service, truth) - 1.0) < 1e-5
        else:
            assert np.isnan(step)


def test_a_sub_lsb_tick_channel_calibrates_and_prints_its_floor() -> None:
    """The accelerometers noise-free: their readings are whole ticks over the
    (jittering) time ticks. The run calibrates (the spike check's σ floor is the
    tick step, not 0) and records the floor Δ/√12 of the effective LSB."""
    service, truth = example("bib")
    service = reduced(service)
    noise = [
        ChannelNoise() if c.reading == "tick-ratio" else n
        for c, n in zip(service.device.channels, truth.noise)
    ]
    quiet = dataclasses.replace(truth, noise=tuple(noise))
    results = calibrate(service, simulated_raw(service, quiet, 3), with_budget=False)
    floor = _step(service, truth) / np.sqrt(12.0)
    for fit in results.fits:
        if fit.reading == "tick-ratio":
            assert abs(fit.quantisation_floor / floor - 1.0) < 0.01, fit.quantisation_floor
            assert fit.bias_instability >= fit.quantisation_floor
            assert all(np.isfinite(p.sigma) and p.sigma > 0 for p in fit.parameters)
        else:
            assert fit.quantisation_floor < 1e-3  # LSB gyros, noise far above one count


def test_noise_above_the_step_dithers_the_floor_away() -> None:
    """With bib's own noise (≈ 3 effective LSB per sample) nothing of Δ/√12 stays."""
    service, truth = example("bib")
    service = reduced(service)
    results = calibrate(service, simulated_raw(service, truth, 3), with_budget=False)
    for fit in results.fits:
        if fit.reading == "tick-ratio":
            assert fit.quantisation_floor < 1e-6 * _step(service, truth)


def test_the_floor_covers_the_rounding_offsets_of_the_simulator() -> None:
    """The position means' actual rounding offsets (noise-free, quantised minus
    exact) over bib's static positions: their RMS lies below the printed Δ/√12
    (the floor is conservative: ≈ Δ/8 is left by three jittering tick counts)."""
    service, truth = example("bib")
    ticks = [i for i, c in enumerate(service.device.channels) if c.reading == "tick-ratio"]
    offsets = []
    for p in [p for p in service.plan.positions if p.kind == "static"][:40]:
        q = simulate_readings(service, truth, p, 1, noise=False, quantise=True)
        x = simulate_readings(service, truth, p, 1, noise=False, quantise=False)
        offsets.append((q.readings[:, ticks] - x.readings[:, ticks]).mean(axis=0))
    rms = float(np.sqrt(np.mean(np.square(offsets))))
    floor = _step(service, truth) / np.sqrt(12.0)
    assert 0.2 * floor < rms < floor, (rms, floor)
