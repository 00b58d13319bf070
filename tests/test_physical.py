"""Physical view of a K row (strapcal.model.physical) and the truth model
(strapcal.simulate.forward)."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest
from strapcal.errors import StrapcalError
from strapcal.model import symbolic as S
from strapcal.model.jacobians import PositionArrays, StandValues, model_jacobians
from strapcal.model.kinematics import input_vectors
from strapcal.model.physical import (
    NAMES,
    angle_deviation,
    k_row_from_physical,
    paper_angles,
    physical_values,
    physical_view,
    view_jacobian,
)
from strapcal.service import Position, Stand
from strapcal.service.features import evaluate, feature_set, linear_features
from strapcal.simulate.forward import TrueChannel, true_k_row, true_reading

AZ = math.radians(54.7356)
GYRO = {
    "mu": 3e-6,
    "beta": 1e-6,
    "alpha_x": math.radians(120),
    "alpha_z": AZ,
    "tau": 2e-6,
    "rho": -1e-6,
    "epsilon": 5e-7,
}
ACCEL = {
    "mu": -15.0,
    "beta": 30.0,
    "alpha_x": math.radians(-120),
    "alpha_z": AZ,
    "rate_cross_1": 1e-3,
    "rate_cross_2": 0.0,
    "rate_cross_3": -2e-3,
}


# Nominal (α_X0, α_Z0): body x, y, z, and skewed ones.
NOMINALS = [
    (0.0, 0.0),
    (0.7, math.pi),
    (math.pi, math.pi / 2),
    (math.pi / 2, math.pi / 2),
    (math.radians(120), AZ),
    (2.0, 2.8),
]


def _about_nominal(params: dict, d1: float, d2: float) -> dict:
    p = {k: v for k, v in params.items() if not k.startswith("alpha")}
    return {**p, "delta_1": d1, "delta_2": d2}


@pytest.mark.parametrize("kind,params", [("gyro", GYRO), ("accelerometer", ACCEL)])
@pytest.mark.parametrize("nominal", NOMINALS)
def test_view_inverts_k_row(kind: str, params: dict, nominal: tuple) -> None:
    for d1, d2 in ((0.0, 0.0), (2e-3, -1e-3), (-0.3, 0.5)):
        p = _about_nominal(params, d1, d2)
        view = physical_view(kind, k_row_from_physical(kind, p, nominal), nominal=nominal)
        assert view.names == NAMES[kind]
        for name in NAMES[kind]:
            assert math.isclose(view[name], p[name], rel_tol=1e-9, abs_tol=1e-15), name


@pytest.mark.parametrize("kind,params", [("gyro", GYRO), ("accelerometer", ACCEL)])
def test_paper_angles_where_defined(kind: str, params: dict) -> None:
    for ax in (0.0, 2.0, -3.0, math.pi - 1e-3):
        for az in (0.3, AZ, 2.8):
            p = {**params, "alpha_x": ax, "alpha_z": az}
            k = k_row_from_physical(kind, p)
            got = paper_angles(kind, k)
            assert got is not None
            assert math.isclose(angle_deviation(got[0][0], ax), 0.0, abs_tol=1e-12)
            assert math.isclose(got[0][1], az, rel_tol=1e-12)
            # At its own nominal the axis has no misalignment and the cross terms
            # are the paper's (the frames coincide).
            view = physical_view(kind, k, nominal=(ax, az))
            assert abs(view["delta_1"]) < 1e-12 and abs(view["delta_2"]) < 1e-12
            assert np.allclose(view.cross, [p[n] for n in NAMES[kind][4:]], rtol=1e-9)
    # Small paper-angle errors are, to first order, δ1 = Δα_Z and δ2 = sin α_Z·Δα_X.
    k = k_row_from_physical(kind, {**params, "alpha_x": 2.0 + 1e-6, "alpha_z": AZ - 2e-6})
    view = physical_view(kind, k, nominal=(2.0, AZ))
    assert math.isclose(view["delta_1"], -2e-6, rel_tol=1e-5)
    assert math.isclose(view["delta_2"], math.sin(AZ) * 1e-6, rel_tol=1e-5)
    # Along body x the paper angles are undefined.
    k = k_row_from_physical(kind, _about_nominal(params, 0.0, 0.0), (0.0, 0.0))
    assert paper_angles(kind, k) is None


def test_k_row_from_physical_equals_symbolic_eq9() -> None:
    for kind, params in (("gyro", GYRO), ("accelerometer", ACCEL)):
        names = NAMES[kind]
        cross = dict(zip((S.tau, S.rho, S.epsilon), (params[n] for n in names[4:])))
        subs = {
            S.mu: params["mu"],
            S.beta: params["beta"],
            S.alpha_X: params["alpha_x"],
            S.alpha_Z: params["alpha_z"],
            **cross,
        }
        sym = np.array([float(k.subs(subs)) for k in S.k_row(kind)])
        assert np.allclose(k_row_from_physical(kind, params), sym, rtol=1e-12, atol=1e-18)


@pytest.mark.parametrize("kind,params", [("gyro", GYRO), ("accelerometer", ACCEL)])
@pytest.mark.parametrize("nominal", [(0.0, 0.0), (math.radians(120), AZ)])
def test_view_jacobian_against_finite_differences(kind: str, params: dict, nominal) -> None:
    k0 = k_row_from_physical(kind, _about_nominal(params, 1e-3, -2e-3), nominal)
    Jm = view_jacobian(kind, k0, nominal)
    for j in range(7):
        h = 1e-6 * max(abs(k0[j]), np.abs(k0).max() * 1e-3)
        up, dn = k0.copy(), k0.copy()
        up[j] += h
        dn[j] -= h
        fd = (physical_values(kind, up, nominal)[0] - physical_values(kind, dn, nominal)[0]) / (
            2 * h
        )
        assert np.allclose(Jm[:, j], fd, rtol=1e-5, atol=1e-7 * np.abs(Jm).max(axis=1)), j


@pytest.mark.parametrize("kind,params", [("gyro", GYRO), ("accelerometer", ACCEL)])
def test_delta_method_sigma_against_monte_carlo(kind: str, params: dict) -> None:
    nominal = (0.0, 0.0)  # body x, where the paper's view is singular
    k0 = k_row_from_physical(kind, _about_nominal(params, 1e-3, 2e-3), nominal)
    rng = np.random.default_rng(20250601)
    A = rng.normal(size=(7, 7)) * (1e-4 * np.abs(k0).max())
    cov = A @ A.T * 1e-2 + np.diag((1e-4 * np.abs(k0)) ** 2)
    view = physical_view(kind, k0, cov, nominal=nominal)
    draws = rng.multivariate_normal(k0, cov, size=20000)
    mc = physical_values(kind, draws, nominal)
    assert view.sigmas is not None and view.cov is not None
    ratio = mc.std(axis=0) / np.array(view.sigmas)
    assert np.all(np.abs(ratio - 1) < 0.05), dict(zip(view.names, ratio))
    assert np.allclose(np.corrcoef(mc.T), view.cov / np.outer(view.sigmas, view.sigmas), atol=0.05)


def test_refusals_and_angle_wrap() -> None:
    X = (0.0, 0.0)
    with pytest.raises(StrapcalError, match="G1.*more than 90°"):
        physical_view("gyro", np.array([0, 0, 0, 0, -1e6, 0, 0.0]), nominal=X, channel="G1")
    with pytest.raises(StrapcalError, match="G2.*‖K‖ = 0"):
        physical_view("accelerometer", np.array([1, 0, 0, 0, 1, 1, 1.0]), nominal=X, channel="G2")
    with pytest.raises(StrapcalError, match="7 finite"):
        physical_view("gyro", np.array([1.0, np.nan, 0, 0, 1, 1, 1]), nominal=X)
    with pytest.raises(StrapcalError, match="7×7"):
        physical_view("gyro", k_row_from_physical("gyro", GYRO), np.eye(6), nominal=X)
    with pytest.raises(StrapcalError, match="temperature"):
        physical_view("temperature", np.ones(7), nominal=X)
    with pytest.raises(StrapcalError, match="nominal axis"):
        k_row_from_physical("gyro", _about_nominal(GYRO, 0.0, 0.0))
    view = physical_view("gyro", np.array([0, 0, 0, 0, 1e6, 0, 0.0]), nominal=X)
    assert view["delta_1"] == 0.0 and view["delta_2"] == 0.0
    got = paper_angles("accelerometer", k_row_from_physical("accelerometer", ACCEL))
    assert got is not None
    assert math.isclose(angle_deviation(got[0][0], math.radians(240)), 0, abs_tol=1e-9)
    assert math.isclose(angle_deviation(-1e-3, 2 * math.pi), -1e-3, rel_tol=1e-9)


def _random_R(n: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return np.hstack([np.ones((n, 1)), rng.normal(0, 10, (n, 3)), rng.normal(0, 2, (n, 3))])


TRUTHS = [
    (
        "gyro",
        TrueChannel(3e-6, 1e-6, 2.1, AZ, 2e-6, -1e-6, 5e-7, k2=1e-3, k3=2e-4),
        feature_set(3, ("w",)),
    ),
    (
        "accelerometer",
        TrueChannel(
            -15.0, 30.0, 4.2, AZ, lever_arm=(0.03, -0.01, 0.02), rate_cross=(1e-3, 0, 2e-3)
        ),
        feature_set(2, ("w",)),
    ),
    ("accelerometer", TrueChannel(-15.0, 30.0, 0.0, AZ, k2=1e-4, k3=1e-6), feature_set(3, ("a",))),
]


@pytest.mark.parametrize("kind,truth,feats", TRUTHS)
@pytest.mark.parametrize("convention", ["gravity", "specific-force"])
def test_true_k_row_reproduces_true_reading(
    kind: str, truth: TrueChannel, feats: tuple, convention: str
) -> None:
    R = _random_R(40, 5)
    k = true_k_row(kind, truth, feats, convention=convention)
    n = true_reading(kind, truth, R, convention=convention)
    assert np.allclose(evaluate(feats, R) @ k, n, rtol=1e-12, atol=1e-12 * np.abs(n).max())


def test_true_k_row_refuses_missing_terms_and_matches_view() -> None:
    kind, truth, _ = TRUTHS[1]
    with pytest.raises(ValueError, match="w_x\\^2|w_x\\*w_y"):
        true_k_row(kind, truth, linear_features())
    with pytest.raises(ValueError, match="more"):
        true_k_row(kind, dataclasses.replace(truth, k2=1e-3), feature_set(3, ("a", "w")))
    lin = dataclasses.replace(truth, lever_arm=(0.0, 0.0, 0.0))
    k = true_k_row(kind, lin, linear_features())
    view = physical_view(kind, k, nominal=(4.2, AZ))
    assert np.allclose(view.cross, lin.rate_cross, atol=1e-15)
    assert math.isclose(view["beta"], 30.0, rel_tol=1e-12)
    assert abs(view["delta_1"]) < 1e-12 and abs(view["delta_2"]) < 1e-12


def test_truth_agrees_with_the_symbolic_model(tmp_path: Path) -> None:
    stand = Stand("s", math.radians(55.7558), 9.81552, 7.292115e-5)
    plan = [
        Position(k, f"P{k}", "dynamic", 0.1 * k, 0.7 * k, -0.4 * k, 10.0, rate=0.3 * k - 1)
        for k in range(1, 6)
    ]
    R = np.vstack([input_vectors(stand, p, np.zeros(1), None) for p in plan])
    truth = TrueChannel(3e-6, 1e-6, 2.1, AZ, 2e-6, -1e-6, 5e-7)
    jac = model_jacobians(stand, "gyro", "instant", tmp_path)
    ch = [truth.mu, truth.beta, truth.tau, truth.rho, truth.epsilon, truth.alpha_x, truth.alpha_z]
    n = jac.reading(StandValues.from_stand(stand), ch, PositionArrays.from_positions(plan))
    assert np.allclose(n, true_reading("gyro", truth, R), rtol=1e-11)
