"""The calibration chain end to end on the three examples: simulate → read →
fit → results file, and what the paper expects of each unit."""

from __future__ import annotations

import hashlib

import numpy as np
import pytest
import strapcal
from conftest import EXAMPLES
from strapcal.results.write import results_to_bytes

EXPECTED_DEGREE = {
    "bib": {"A1": 2, "A2": 2, "A3": 2},  # lever arms: quadratic rate terms
    "bdus-d": {"G1": 3, "G2": 3, "G3": 3, "G4": 3},
    "bdus-v": {"G1": 3, "G2": 3, "G3": 3, "G4": 3},
}


@pytest.fixture(scope="module")
def calibrated(simulated):
    cache = {}

    def get(example: str):
        if example not in cache:
            service = strapcal.load_service_file(EXAMPLES / example / "service.xml")
            cache[example] = (service, strapcal.calibrate(service, simulated(example)))
        return cache[example]

    return get


@pytest.mark.parametrize("example", sorted(EXPECTED_DEGREE))
def test_degree_chosen_matches_the_truth(calibrated, example):
    _, results = calibrated(example)
    for channel, degree in EXPECTED_DEGREE[example].items():
        fit = results.channel(channel)
        assert fit.degree == degree, (channel, fit.degree_table)
        assert fit.degree_selection == "cross-validation"


@pytest.mark.parametrize("example", sorted(EXPECTED_DEGREE))
def test_results_pass_and_roundtrip(calibrated, example, tmp_path):
    service, results = calibrated(example)
    assert results.verdict.passed
    path = tmp_path / "results.xml"
    digest = strapcal.write_results(results, path)
    assert digest == hashlib.sha256(path.read_bytes()).hexdigest()
    again = strapcal.load_results(path)
    assert again == results
    assert again.header.service_file.sha256 == service.sha256
    assert len(again.header.raw_files) >= 1
    assert len(again.quality) == len(service.plan.positions)


def test_same_inputs_same_bytes(simulated, calibrated):
    service, results = calibrated("bdus-v")
    again = strapcal.calibrate(service, simulated("bdus-v"))
    assert results_to_bytes(again) == results_to_bytes(results)


def test_estimates_near_truth(calibrated):
    """The physical view of the fit is close to the truth the data came from."""
    from strapcal.simulate.truth import load_truth

    service, results = calibrated("bdus-d")
    truth = load_truth(str(EXAMPLES / "bdus-d" / "truth.xml"), service)
    for ch, true in zip(service.device.channels, truth.channels):
        fit = results.channel(ch.id)
        beta = fit.parameter("beta")
        assert abs(beta.value / true.beta - 1) < 1e-4
        mu = fit.parameter("mu")
        assert abs(mu.value - true.mu) < 5 * mu.sigma + 1e-7  # rad/s; 1e-7: stand errors


def test_canonical_uses_a_subset(calibrated):
    _, results = calibrated("bib")
    usage = {u.kind: u for u in results.canonical.usage}
    assert usage["accelerometer"].used == 24 and usage["accelerometer"].total == 210
    assert usage["gyro"].used == 36
    # regression and canonical agree on the scale factor to a few of their sigmas
    for fit, canon in zip(results.fits, results.canonical.channels):
        b_reg = fit.parameter("beta")
        b_can = next(p for p in canon.parameters if p.name == "beta")
        assert abs(b_reg.value - b_can.value) < 5 * b_can.sigma_total + 5 * b_reg.sigma


def test_apply_recovers_a_static_input(calibrated):
    """Readings predicted by the fitted rows at a known input come back as it."""
    from strapcal.model.apply.reference import forward

    _, results = calibrated("bib")
    model = results.apply_model
    x_true = np.array([-5.0, 3.0, 7.5, 0.3, -0.2, 0.1])
    readings = forward(model, x_true[None, :])[0]
    x, status = strapcal.apply(results, readings)
    assert status == 0
    np.testing.assert_allclose(x, x_true, rtol=1e-9, atol=1e-12)


def test_redundant_masks(calibrated):
    _, results = calibrated("bdus-d")
    masks = [m.mask for m in results.apply_model.masks]
    # G2 and G4 share the z axis: dropping G1 or G3 leaves x-y undetermined
    assert masks == [0b1111, 0b0111, 0b1101]
    assert results.apply_model.auxiliary == ("a_x", "a_y", "a_z")


def test_date_of_test_comes_from_the_data(calibrated):
    """bdus-d's block headers carry a Date line: it is the results' date of test."""
    _, results = calibrated("bdus-d")
    assert results.header.test_date == "2026-11-20"
    _, bib = calibrated("bib")
    assert bib.header.test_date is None  # CSV files without a date


def test_plan_without_canonical_positions_still_calibrates(simulated):
    """The regression needs no canonical subset: the section is left out, and the
    note says which positions are missing."""
    import dataclasses

    from strapcal.readers import read_data

    service = strapcal.load_service_file(EXAMPLES / "bdus-v" / "service.xml")
    keep = tuple(p for p in service.plan.positions if p.name != "S01")
    short = dataclasses.replace(service, plan=dataclasses.replace(service.plan, positions=keep))
    raw = read_data(service, simulated("bdus-v"))
    raw.positions = [p for p in raw.positions if p.position != "S01"]
    notes: list[str] = []
    from strapcal.analysis.pipeline import calibrate

    results = calibrate(short, raw, notes=notes)
    assert results.canonical is None and results.fits
    assert len(notes) == 1 and "S1 (face +x up, heading 0°)" in notes[0]
    assert all(p.sigma_canonical is None for p in results.budget.parameters)
