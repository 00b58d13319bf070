"""The canonical method's model correction (strapcal.analysis.canonical.correction):
on a noise-free cubic truth the corrected canonical β is the truth, while the strict
formulas on the raw means carry the cubic term's bias k₃(e·Ω)²."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from conftest import EXAMPLES
from strapcal.analysis.canonical.positions import find_canonical
from strapcal.analysis.pipeline import calibrate
from strapcal.fit.channels import specs_from_service
from strapcal.model.kinematics import StandErrors
from strapcal.service.loader import load_service_file
from strapcal.simulate.inmemory import fixed_degree, simulated_raw
from strapcal.simulate.truth import load_truth

K3 = 2e-3  # 1/(rad/s)², the cubic scale nonlinearity of every gyro


@pytest.fixture(scope="module")
def cubic():
    """bdus-d calibrated on noise-free data of a truth with k₃ on every gyro, no stand
    errors; the truth and the canonical turning rate Ω_c (rad/s)."""
    sf = load_service_file(str(EXAMPLES / "bdus-d" / "service.xml"))
    truth = load_truth(str(EXAMPLES / "bdus-d" / "truth.xml"), sf)
    chans = tuple(dataclasses.replace(t, k3=K3) for t in truth.channels)
    truth = dataclasses.replace(truth, channels=chans, stand=StandErrors(), position_stand={})
    raw = simulated_raw(sf, truth, 1, noise=False, quantise=False)
    specs = fixed_degree(specs_from_service(sf), [3] * len(sf.device.channels))
    results = calibrate(sf, raw, True, [], specs, with_budget=False)
    omega = find_canonical(sf.plan, sf.stand, require_turning=True).omega_c
    return sf, truth, results, omega


def _beta(results, channel: str):
    ch = next(c for c in results.canonical.channels if c.channel == channel)
    return next(p for p in ch.parameters if p.name == "beta")


def test_corrected_beta_is_the_truth_formula_value_is_biased(cubic) -> None:
    sf, truth, results, omega = cubic
    for ch, t in zip(sf.device.channels, truth.channels):
        p = _beta(results, ch.id)
        assert p.formula_value is not None  # the classical value is kept beside it
        assert abs(p.value - t.beta) <= 1e-9 * abs(t.beta), (ch.id, p.value, t.beta)
        off = (p.formula_value - t.beta) / t.beta
        if ch.alpha_z == pytest.approx(np.pi / 2):
            # an axis along z: only the ±z turn at Ω_c enters, e·Ω = Ω_c, and the
            # slope (D+ − D−)/(2Ω_c) is (1 + k₃Ω_c²)/β
            assert off == pytest.approx(-K3 * omega**2 / (1 + K3 * omega**2), rel=1e-3)
        else:
            assert abs(off) > 0.1 * K3 * omega**2  # biased too, by its (e·Ω)² mix


def test_correction_sigma_enters_the_total(cubic) -> None:
    _, _, results, _ = cubic
    for ch in results.canonical.channels:
        for p in ch.parameters:
            if not np.isfinite(p.sigma_total):
                continue
            rss = p.sigma_noise**2 + p.sigma_stand**2 + p.sigma_model**2
            # GUM 5.2.2: the correction's covariance with the means' noise is bounded by
            # Cauchy–Schwarz, |2·cov| ≤ 2·u_noise·u(correction)
            bound = 2.0 * p.sigma_noise * p.sigma_model * (1 + 1e-9) + 1e-12 * rss
            assert abs(p.sigma_total**2 - rss) <= bound
        assert _beta(results, ch.channel).sigma_model > 0.0
