"""The statistical claims of issue 5 on the bib example, white noise only.

* The regression's reported σ of every coefficient and physical parameter equals the
  Cramér–Rao bound of the linear model, σ_true²·(XᵀX)⁻¹ with the true per-sample
  noise σ_true = N·√f_s/β (reading units), to within 1 %: X is built here from the
  samples' input vectors directly, not from the accumulator, so the check covers the
  streaming statistics, the solver and the σ estimate. Quantisation is left out: it
  adds noise (≈ 1/12 LSB² against ≈ 1 LSB² of white noise for the gyros) that the
  truth's σ does not contain.
* Over seeded Monte Carlo runs (no stand errors), the regression's RMS error is no
  larger than the canonical method's for any parameter both estimate (Gauss–Markov).
"""

from __future__ import annotations

import dataclasses

import numpy as np
from strapcal.analysis.montecarlo.report import run_montecarlo
from strapcal.analysis.montecarlo.runs import linear_row
from strapcal.fit.channels import specs_from_service
from strapcal.model.kinematics import input_vectors
from strapcal.model.physical import physical_view, view_jacobian
from strapcal.service import ServiceFile, StandAccuracy
from strapcal.service.features import evaluate, parse_feature
from strapcal.simulate.files import simulate_readings
from strapcal.simulate.inmemory import (
    fit_in_memory,
    fixed_degree,
    white_noise_only,
    without_bias_instability,
)
from strapcal.simulate.truth import Truth
from test_truth_recovery import NO_STAND_ERRORS, example

DEGREES = [2, 2, 2, 1, 1, 1]


def design_inverse(
    service: ServiceFile, truth: Truth, features: tuple[str, ...], seed: int
) -> np.ndarray:
    """(XᵀX)⁻¹ over every sample of the plan, X = φ(R) with R from the simulated
    logged table angle, by QR of the column-scaled X."""
    feats = tuple(parse_feature(f) for f in features)
    blocks = []
    for p in service.plan.positions:
        sim = simulate_readings(service, truth, p, seed, noise=False, quantise=False)
        blocks.append(evaluate(feats, input_vectors(service.stand, p, sim.time, sim.table_angle)))
    X = np.vstack(blocks)
    scale = np.linalg.norm(X, axis=0)
    R = np.linalg.qr(X / scale, mode="r")
    Rinv = np.linalg.inv(R)
    return (Rinv @ Rinv.T) / np.outer(scale, scale)


def test_reported_sigma_is_the_cramer_rao_bound() -> None:
    service, truth = example("bib")
    service = without_bias_instability(service)
    truth = dataclasses.replace(white_noise_only(truth), stand=NO_STAND_ERRORS)
    specs = fixed_degree(specs_from_service(service), DEGREES)
    run = fit_in_memory(service, truth, 7, quantise=False, specs=specs)
    fs = service.interface.sample_rate
    for fit, noise, true in zip(run.fits, truth.noise, truth.channels):
        sigma_true = noise.white * np.sqrt(fs) / true.beta  # reading units
        crb = sigma_true**2 * design_inverse(service, truth, fit.features, 7)
        ratio = np.sqrt(np.diag(fit.covariance) / np.diag(crb))
        assert np.all(np.abs(ratio - 1.0) < 0.01), (fit.channel, ratio)
        K_lin, C_lin = linear_row(fit)
        lin = [fit.features.index(n) for n in ("1", "a_x", "a_y", "a_z", "w_x", "w_y", "w_z")]
        ch = service.device.channel(fit.channel)
        nominal = (ch.alpha_x, ch.alpha_z)
        J = view_jacobian(fit.kind, K_lin, nominal)
        crb_p = np.sqrt(np.diag(J @ crb[np.ix_(lin, lin)] @ J.T))
        reported = np.array(physical_view(fit.kind, K_lin, C_lin, nominal=nominal).sigmas)
        assert np.all(np.abs(reported / crb_p - 1.0) < 0.01), (fit.channel, reported / crb_p)


def test_regression_error_is_no_larger_than_the_canonical() -> None:
    """30 runs of the whole bib plan: per channel × parameter, RMS(regression error)
    ≤ RMS(canonical error). The regression's advantage is ≥ 1.6× everywhere (the
    closest: gyro β), far beyond the ≈ 18 % sampling error of an RMS ratio at 30 runs."""
    service, truth = example("bib")
    service = dataclasses.replace(
        service, stand=dataclasses.replace(service.stand, accuracy=StandAccuracy())
    )
    report = run_montecarlo(
        service,
        white_noise_only(truth),
        30,
        5,
        jobs=2,
        specs=fixed_degree(specs_from_service(service), DEGREES),
    )
    rms = {(r.method, r.channel, r.parameter): r.rms_error for r in report.rows}
    compared = 0
    for (method, channel, parameter), value in rms.items():
        if method != "canonical":
            continue
        regression = rms[("regression", channel, parameter)]
        assert regression <= value, (channel, parameter, regression, value)
        compared += 1
    assert compared == 3 * 4 + 3 * 7  # accelerometers: μ β α_X α_Z; gyros: all seven
