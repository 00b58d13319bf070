"""The simulator against the model it shares with the calibration, and the truth
file's loading."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from conftest import EXAMPLES
from strapcal.errors import StrapcalError
from strapcal.model.kinematics import input_vectors
from strapcal.readers import read_data
from strapcal.service.loader import load_service_file
from strapcal.simulate.files import simulate, simulate_readings
from strapcal.simulate.forward import true_reading
from strapcal.simulate.truth import ChannelNoise, load_truth


def _load(example: str):
    sf = load_service_file(str(EXAMPLES / example / "service.xml"))
    return sf, load_truth(str(EXAMPLES / example / "truth.xml"), sf)


def _quiet(truth):
    return dataclasses.replace(truth, noise=tuple(ChannelNoise() for _ in truth.noise))


@pytest.mark.parametrize("example", ["bib", "bdus-d", "bdus-v"])
def test_noise_free_files_equal_the_model(example, tmp_path):
    """Written, read back and compared with the model at the truth: equal to the
    device's quantisation (half an LSB, or half a tick over the time ticks)."""
    sf, truth = _load(example)
    truth = _quiet(truth)
    positions = sf.plan.positions[::17]
    plan = dataclasses.replace(sf.plan, positions=positions)
    sf = dataclasses.replace(sf, plan=plan)
    simulate(sf, truth, tmp_path, seed=5)
    raw = read_data(sf, tmp_path)
    for pos, samples in zip(positions, raw.positions):
        chunk = samples.load()
        R = input_vectors(sf.stand, pos, chunk.time, None, errors=truth.stand)
        for c, (ch, true) in enumerate(zip(sf.device.channels, truth.channels)):
            model = true_reading(ch.kind, true, R)
            step = (
                1.0 if ch.reading == "lsb" else 1.0 / (truth.clock / sf.interface.sample_rate - 1)
            )
            assert np.max(np.abs(chunk.readings[:, c] - model)) <= 0.5 * step + 1e-9, (
                pos.name,
                ch.id,
            )


def test_unquantised_readings_are_the_model_exactly():
    sf, truth = _load("bdus-v")
    pos = sf.plan.positions[40]
    sim = simulate_readings(sf, _quiet(truth), pos, seed=1, quantise=False)
    R = input_vectors(sf.stand, pos, sim.time, None, errors=truth.stand)
    for c, (ch, true) in enumerate(zip(sf.device.channels, truth.channels)):
        np.testing.assert_array_equal(sim.readings[:, c], true_reading(ch.kind, true, R))


def test_static_means_within_the_noise():
    """With the truth's noise, each static position's mean lies within 5σ of the model
    (σ of the mean from the white noise, bias instability and quantisation)."""
    sf, truth = _load("bib")
    rate = sf.interface.sample_rate
    for pos in [p for p in sf.plan.positions if p.kind == "static"][:40]:
        sim = simulate_readings(sf, truth, pos, seed=2)
        R = input_vectors(sf.stand, pos, sim.time, None, errors=truth.stand)
        n = sim.time.shape[0]
        for c, (ch, true, noise) in enumerate(zip(sf.device.channels, truth.channels, truth.noise)):
            model = true_reading(ch.kind, true, R).mean()
            white = noise.white * np.sqrt(rate) / np.sqrt(n)
            sigma = np.sqrt(white**2 + noise.bias_instability**2) / true.beta
            sigma = np.hypot(sigma, 1.0 / np.sqrt(12 * n))
            assert abs(sim.readings[:, c].mean() - model) < 5 * sigma, (pos.name, ch.id)


def test_same_seed_same_bytes(tmp_path):
    sf, truth = _load("bdus-d")
    a = simulate(sf, truth, tmp_path / "a", seed=7)
    b = simulate(sf, truth, tmp_path / "b", seed=7)
    c = simulate(sf, truth, tmp_path / "c", seed=8)
    assert [p.read_bytes() for p in a] == [p.read_bytes() for p in b]
    assert [p.read_bytes() for p in a] != [p.read_bytes() for p in c]


@pytest.mark.parametrize(
    "edit, message",
    [
        (lambda t: t.replace('device="bib"', 'device="other"'), "truth is for device 'other'"),
        (lambda t: t.replace('ref="A2"', 'ref="A9"'), "channel 'A9' is not in the service file"),
        (
            lambda t: t.replace('<bias unit="m/s^2">-15.00085</bias>', '<bias unit="deg">1</bias>'),
            "unit 'deg' is a unit of angle",
        ),
        (
            lambda t: t.replace('<g unit="m/s^2">1e-05</g>', '<gee unit="m/s^2">1e-05</gee>'),
            "schema violation",
        ),
        (lambda t: t.replace("<g unit", "<gee unit"), "not well-formed XML"),
        (lambda t: t.replace('ref="A3"', 'ref="A1"'), "channel 'A1' given twice"),
    ],
)
def test_truth_errors_name_file_and_line(tmp_path, edit, message):
    sf, _ = _load("bib")
    text = (EXAMPLES / "bib" / "truth.xml").read_text()
    bad = tmp_path / "truth.xml"
    bad.write_text(edit(text))
    with pytest.raises(StrapcalError) as exc:
        load_truth(str(bad), sf)
    assert message in str(exc.value) and "truth.xml" in str(exc.value)
    assert "line" in str(exc.value)
