"""Why bdus-d's regression σ read 10–18 % large in the Monte Carlo (issue 11), each
mechanism against a reference that is not the code which printed the σ.

1. δ₂ is carried by the stand's *common* ψ_O (and ψ_M) offset. A noise-free
   simulated calibration with that offset alone (the simulator and the pipeline,
   not linearised) moves δ₂ by exactly the σ the stand model's common part gives
   it: the model is right, and a Monte Carlo's δ₂ spread over R runs is the sample
   standard deviation of the R normals its seed drew for ψ_O — the same for every
   gyro and both methods (benchmarks/draw_conditioned.py).
2. The bias instability the simulator draws is a Gauss–Markov process (τ_c 100 s),
   which the long turns average. With no τ_c stated the σ keeps a position-constant
   offset: the exact covariance — the dense AR(1) sandwich on the per-sample design
   the pipeline accumulates — is 0.81× its variance on μ and 0.89× on δ₂. With τ_c
   stated the code's weighted model equals the exact one (bdus-d's turns run at a
   constant rate, so every regressor is constant within a position).
"""

from __future__ import annotations

import dataclasses
from collections import defaultdict
from functools import cache

import numpy as np
from strapcal.analysis.plan_design import plan_design
from strapcal.analysis.stand_covariance import stand_covariance
from strapcal.cli.demo import example_file
from strapcal.fit import accumulate as A
from strapcal.fit.assemble import physical_parameters
from strapcal.fit.bias_process import bias_weights, position_bias_covariance, position_variances
from strapcal.fit.channels import fit_channels, specs_from_service
from strapcal.fit.collect import collect
from strapcal.model.kinematics import StandErrors
from strapcal.model.physical import NAMES
from strapcal.service.features import parse_feature
from strapcal.service.loader import load_service_file
from strapcal.simulate.inmemory import fixed_degree, simulated_raw
from strapcal.simulate.truth import load_truth

TAU = 100.0  # s: the truth's correlation time (truth.xml's default)


@cache
def bdus_d():  # type: ignore[no-untyped-def]
    sf = load_service_file(str(example_file("bdus-d", "service.xml")))
    truth = load_truth(str(example_file("bdus-d", "truth.xml")), sf)
    specs = fixed_degree(specs_from_service(sf), [3] * len(sf.device.channels))
    return sf, truth, specs


def _run(stand: StandErrors, record: dict | None = None):  # type: ignore[no-untyped-def]
    """A noise-free simulated calibration of bdus-d: (fits, collected); `record`
    gets position → the input vectors R the pipeline accumulated."""
    sf, truth, specs = bdus_d()
    original = A.Accumulator.add

    def spy(self, position, R, N):  # type: ignore[no-untyped-def]
        record[position].append(np.array(R, dtype=float))  # type: ignore[index]
        return original(self, position, R, N)

    if record is not None:
        A.Accumulator.add = spy  # type: ignore[method-assign]
    try:
        t = dataclasses.replace(truth, stand=stand, position_stand={})
        data = collect(sf, simulated_raw(sf, t, 1, noise=False, quantise=False), specs, quiet=True)
    finally:
        A.Accumulator.add = original  # type: ignore[method-assign]
    static = [p.name for p in sf.plan.positions if p.kind == "static"]
    return fit_channels(data.accumulator, specs, 0, sf.path, static), data


@cache
def nominal():  # type: ignore[no-untyped-def]
    record: dict = defaultdict(list)
    fits, data = _run(StandErrors(), record)
    return fits, data, {p: np.vstack(r) for p, r in record.items()}


def _values(sf, fit, C=None):  # type: ignore[no-untyped-def]
    """(values, σ) NAMES order of `fit` (with covariance C)."""
    ch = sf.device.channel(fit.channel)
    f = fit if C is None else dataclasses.replace(fit, covariance=C)
    got = {p.name: (p.value, p.sigma) for p in physical_parameters(ch, f)}
    return np.array([[got[n][0], got[n][1]] for n in NAMES[fit.kind]]).T


def test_common_psi_offset_moves_delta_2_by_its_stand_sigma() -> None:
    sf, _, _ = bdus_d()
    fits0, data, _ = nominal()
    design = plan_design(sf, with_temperature=False, temperatures=data.mean_temperature)
    d2 = NAMES["gyro"].index("delta_2")
    for name in ("psi_o", "psi_m"):
        delta = float(getattr(sf.stand.accuracy, name))
        only = dataclasses.replace(
            sf.stand.accuracy,
            **{
                n: 0.0
                for n in ("g", "earth_rate", "rate", "latitude", "psi_i", "psi_m", "psi_o", "chi")
                if n != name
            },
        )
        sfo = dataclasses.replace(
            sf, stand=dataclasses.replace(sf.stand, accuracy=only, error_model="common")
        )
        fits, _ = _run(StandErrors(**{name: delta}))
        for fit, fit0 in zip(fits, fits0):
            feats = tuple(parse_feature(f) for f in fit0.features)
            common = stand_covariance(sfo, design, feats, fit0.coefficients).common
            moved = _values(sf, fit)[0][d2] - _values(sf, fit0)[0][d2]
            sigma = _values(sf, fit0, common)[1][d2]
            assert sigma > 1e-6  # 3″ of ψ moves δ₂ by ≥ 1 µrad on every gyro
            np.testing.assert_allclose(abs(moved), sigma, rtol=2e-3)


def _monomials(R: np.ndarray, features) -> np.ndarray:  # type: ignore[no-untyped-def]
    """(n, F) the features' monomials of the inputs R[:, 1:] (SI), sample by sample."""
    x = R[:, 1:]
    out = np.ones((len(R), len(features)))
    for j, f in enumerate(features):
        for k, e in enumerate(f.exponents):
            if e:
                out[:, j] *= x[:, k] ** e
    return out


def test_gauss_markov_bias_exact_covariance_against_the_position_models() -> None:
    sf, _, _ = bdus_d()
    fits, data, inputs = nominal()
    acc = data.accumulator
    fs = sf.interface.sample_rate
    lag = float(np.exp(-1.0 / (TAU * fs)))  # the simulator's AR(1) step
    fit = next(f for f in fits if f.channel == "G1")
    feats = [parse_feature(f) for f in fit.features]
    B = 1.0  # reading units: every covariance below is ∝ B²
    XtX = np.zeros((len(feats), len(feats)))
    middle = np.zeros_like(XtX)
    for p in acc.positions:
        X = _monomials(inputs[p], feats)
        XtX += X.T @ X
        i = np.arange(len(X))
        middle += X.T @ (lag ** np.abs(i[:, None] - i[None, :])) @ X
    inv = np.linalg.inv(XtX)
    np.testing.assert_allclose(inv, fit.inverse, rtol=1e-6, atol=1e-9 * abs(inv).max())
    exact = B**2 * inv @ middle @ inv
    cols = acc.columns(feats)
    unstated = position_bias_covariance(acc, cols, fit.inverse, B)
    w = bias_weights(acc, TAU * fs)
    stated = position_bias_covariance(acc, cols, fit.inverse, B, position_variances(B, 0.0, w))
    s_exact, s_un, s_st = (_values(sf, fit, C)[1] for C in (exact, unstated, stated))
    # stated: the code's weighted model is the exact covariance (continuous φ against
    # the sampled process: O(Δt/τ_c) = 5e-4)
    np.testing.assert_allclose(s_st, s_exact, rtol=1e-3)
    # unstated: the position-constant offset over-states the variance by 1/φ of the turns
    ratio = dict(zip(NAMES["gyro"], s_exact / s_un))
    for name in ("mu", "tau", "rho", "epsilon"):
        assert 0.88 < ratio[name] < 0.92, (name, ratio[name])
    for name in ("beta", "delta_1", "delta_2"):
        assert 0.93 < ratio[name] < 0.96, (name, ratio[name])
