"""The budget and the Monte Carlo of a channel with temperature features, at T_ref.

The results state μ, β and the angles of a row with T features at T_ref
(strapcal.model.reference_row, strapcal.fit.reference_temperature). The budget's σ
parts, the planning budget (`strapcal budget`) and the Monte Carlo's truth must be
taken at the same T_ref, not at 0 K. Test unit: tests/data/thermal (bdus-v's FOGs
over 15, 25 and 35 °C, gyro rows with T and T·ω terms).
"""

from __future__ import annotations

import dataclasses
from functools import cache

import numpy as np
import pytest
from strapcal.analysis.montecarlo.report import true_values
from strapcal.analysis.pipeline import calibrate
from strapcal.analysis.plan_design import inverse_normal, plan_design
from strapcal.analysis.regression_errors import channel_errors
from strapcal.analysis.stand_requirements import nominal_analyses
from strapcal.cli.budget import budget_text
from strapcal.fit.channels import specs_from_service
from strapcal.model.kinematics import StandErrors
from strapcal.model.physical import k_row_from_physical
from strapcal.service.features import evaluate
from strapcal.service.loader import load_service_file
from strapcal.simulate.inmemory import simulated_raw
from strapcal.simulate.truth import load_truth
from test_reference_temperature import DATA, _truth_at


@cache
def unit():
    sf = load_service_file(str(DATA / "service.xml"))
    return sf, load_truth(str(DATA / "truth.xml"), sf)


def _plan_mean(sf) -> float:
    temps = [p.temperature for p in sf.plan.positions]
    return sum(temps) / len(temps)


def _shifted(sf, by: float):
    """`sf` with every set temperature moved by `by` K: a row with T features is then
    the same model with T − by in place of T (a reparameterisation of the fit)."""
    plan = dataclasses.replace(
        sf.plan,
        positions=tuple(
            dataclasses.replace(p, temperature=p.temperature + by) for p in sf.plan.positions
        ),
    )
    return dataclasses.replace(sf, plan=plan)


def test_planning_budget_states_the_parameters_at_the_plan_mean_temperature() -> None:
    sf, _ = unit()
    t_ref = _plan_mean(sf)
    at_ref = nominal_analyses(sf)
    # Independent: the same plan with T measured from T_ref. Its T = 0 row is the
    # original's T_ref row, with no fold; the σ must agree.
    centred = nominal_analyses(_shifted(sf, -t_ref))
    assert len(at_ref) == 4
    for a, c in zip(at_ref, centred):
        assert a.parameters == c.parameters
        np.testing.assert_allclose(a.sigma_noise, c.sigma_noise, rtol=1e-6)
        np.testing.assert_allclose(a.sensitivity, c.sensitivity, rtol=1e-5, atol=1e-12)
        np.testing.assert_allclose(a.values, c.values, rtol=1e-12)


def test_budget_at_zero_kelvin_differs_so_the_check_can_fail() -> None:
    sf, _ = unit()
    t_ref = _plan_mean(sf)
    design = plan_design(sf, with_temperature=True)
    spec = specs_from_service(sf)[0]
    spec_feats = tuple(f.name for f in spec.features(spec.degree or spec.max_degree))
    assert any("T" in n for n in spec_feats)
    ch = sf.device.channels[0]
    nominal = {"mu": ch.bias, "beta": ch.scale, "alpha_x": ch.alpha_x, "alpha_z": ch.alpha_z}
    K = np.zeros(len(spec_feats))
    for n, v in zip(
        ("1", "a_x", "a_y", "a_z", "w_x", "w_y", "w_z"), k_row_from_physical("gyro", nominal)
    ):
        K[spec_feats.index(n)] = v
    # the LS covariance (XᵀX)⁻¹ over the plan: K1 and K_T are strongly correlated
    cov = inverse_normal(
        evaluate(spec.features(spec.degree or spec.max_degree), design.R), design.weight, "G1"
    )
    hot = channel_errors(sf, design, "G1", spec_feats, K, cov, 1.0, t_ref=t_ref)
    cold = channel_errors(sf, design, "G1", spec_feats, K, cov, 1.0)
    mu = hot.parameters.index("mu")
    assert cold.sigma_noise[mu] > 10 * hot.sigma_noise[mu]


def test_strapcal_budget_runs_on_a_thermal_service_file() -> None:
    sf, _ = unit()
    text = budget_text(sf)  # raised IndexError before: no T in the planning design
    assert "Tolerances with the stand as given" in text


def test_budget_section_parts_add_up_to_the_printed_sigma_at_t_ref() -> None:
    sf, truth = unit()
    raw = simulated_raw(sf, dataclasses.replace(truth, stand=StandErrors()), 3)
    results = calibrate(sf, raw, True, [])
    assert results.header.parameters_temperature is not None
    printed = {(f.channel, p.name): (p.sigma, p.value) for f in results.fits for p in f.parameters}
    assert results.budget is not None
    checked = 0
    for e in results.budget.parameters:
        sigma, value = printed[(e.channel, e.parameter)]
        if e.parameter == "beta":
            sigma /= abs(value)
        # sigma_total is, by its definition, what the fits section prints
        assert e.sigma_total == pytest.approx(sigma, rel=1e-9), (e.channel, e.parameter)
        parts = np.sqrt(e.sigma_noise**2 + e.sigma_stand**2 + e.sigma_bias_instability**2)
        assert parts == pytest.approx(e.sigma_total, rel=1e-6), (e.channel, e.parameter)
        checked += 1
    assert checked == 4 * 9


def test_monte_carlo_truth_at_t_ref_is_the_hand_computed_one() -> None:
    sf, truth = unit()
    t_ref = 298.15
    for ch, p in zip(sf.device.channels, truth.channels):
        nominal = (ch.alpha_x, ch.alpha_z)
        for t in (t_ref, t_ref + 7.0):
            mu, beta = _truth_at(p, t)
            v = true_values(ch.kind, p, nominal, t)
            assert v[0] == pytest.approx(mu, rel=1e-9, abs=1e-15), ch.id
            assert v[1] == pytest.approx(beta, rel=1e-9), ch.id
    # G4 has a T·ω k-term: its truth at T_ref is not the truth file's base values
    g4 = sf.device.channels[3]
    base = true_values("gyro", truth.channels[3], (g4.alpha_x, g4.alpha_z))
    at = true_values("gyro", truth.channels[3], (g4.alpha_x, g4.alpha_z), t_ref)
    assert abs(at[2] - base[2]) > 1e-6  # δ1 moves by 6.9e-6 rad
