"""Regression parameter errors (strapcal.analysis.regression_errors): noise, stand, eq. (19)."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from strapcal.analysis import regression_errors as RE
from strapcal.analysis.plan_design import PlanDesign, plan_design
from strapcal.errors import StrapcalError
from strapcal.model.kinematics import StandErrors, input_vectors
from strapcal.model.physical import (
    angle_deviation,
    k_row_from_physical,
    paper_angles,
    physical_values,
    view_jacobian,
)
from strapcal.results import STAND_PARAMETERS
from strapcal.service import (
    Channel,
    Device,
    Interface,
    Layout,
    ModelSettings,
    Plan,
    Position,
    ProtocolSettings,
    ServiceFile,
    Stand,
    StandAccuracy,
    Tolerance,
)
from strapcal.service.features import evaluate, feature_set

DEG = math.radians(1.0)
ARCSEC = DEG / 3600.0
FS = 10.0
ACCURACY = StandAccuracy(
    g=2e-5,
    earth_rate=1e-10,
    rate=1e-5,
    latitude=ARCSEC,
    psi_i=3 * ARCSEC,
    psi_m=3 * ARCSEC,
    psi_o=3 * ARCSEC,
    chi=1e-6,
)
# Body direction up → (ψM, ψO): faces and the three positive edges (canonical.md).
UP = {
    "+x": (0, 0),
    "-x": (180, 0),
    "+y": (90, 90),
    "-y": (90, -90),
    "+z": (90, 0),
    "-z": (90, 180),
    "+xy": (45, 90),
    "+xz": (45, 0),
    "+yz": (90, 45),
}
TOLERANCES = {
    "accelerometer": (
        Tolerance("mu", 0.01),
        Tolerance("beta", 1e-4),
        Tolerance("alpha_x", 2e-4),
        Tolerance("alpha_z", 2e-4),
    ),
    "gyro": (
        Tolerance("mu", 1e-7),
        Tolerance("beta", 1e-4),
        Tolerance("alpha_x", 2e-4),
        Tolerance("alpha_z", 2e-4),
        Tolerance("tau", 1e-7),
        Tolerance("rho", 1e-7),
        Tolerance("epsilon", 1e-7),
    ),
}


def make_plan() -> tuple[Position, ...]:
    """6 faces × 4 headings static, then 6 orientations at ±60°/s and ±20°/s, whole turns."""
    out = []
    for face in ("+x", "-x", "+y", "-y", "+z", "-z"):
        for heading in (0, 90, 180, 270):
            m, o = UP[face]
            out.append(("static", heading * DEG, m * DEG, o * DEG, 10.0, 0.0))
    for face in ("+x", "+y", "+z", "+xy", "+xz", "+yz"):
        for rate in (60, -60, 20, -20):
            m, o = UP[face]
            out.append(("dynamic", 0.0, m * DEG, o * DEG, 360.0 / abs(rate), rate * DEG))
    return tuple(
        Position(k + 1, f"P{k + 1}", kind, i, m, o, dur, rate=r, line=100 + k)
        for k, (kind, i, m, o, dur, r) in enumerate(out)
    )


def make_service(
    channels: tuple[Channel, ...] | None = None, accuracy: StandAccuracy = ACCURACY
) -> ServiceFile:
    chans = channels or (
        Channel(
            "A1",
            "accelerometer",
            120 * DEG,
            54.7356 * DEG,
            30.0,
            "tick-ratio",
            2e-5,
            0.0,
            TOLERANCES["accelerometer"],
            line=3,
            bias=-15.0,
        ),
        Channel(
            "G1", "gyro", 180 * DEG, 45 * DEG, 1e-6, "lsb", 3e-7, 0.0, TOLERANCES["gyro"], line=4
        ),
    )
    stand = Stand("table", math.radians(55.7558), 9.81552, 7.292115e-5, accuracy=accuracy)
    return ServiceFile(
        "test.xml",
        "0" * 64,
        Device("dev", "bib", "m", "1", chans),
        Interface(FS, Layout("file-per-position", file_pattern="p{index}.csv")),
        stand,
        Plan(make_plan()),
        ModelSettings(()),
        ProtocolSettings(),
    )


FEATURES = {"A1": feature_set(1), "G1": feature_set(2, ("w",))}
PHYSICAL = {
    "A1": {
        "mu": -15.02,
        "beta": 30.1,
        "alpha_x": 120.1 * DEG,
        "alpha_z": 54.7 * DEG,
        "rate_cross_1": 1e-3,
    },
    "G1": {
        "mu": 2e-6,
        "beta": 1.01e-6,
        "alpha_x": 180 * DEG,
        "alpha_z": 45.2 * DEG,
        "tau": 2e-6,
        "rho": -1e-6,
        "epsilon": 3e-6,
    },
}


def true_row(service: ServiceFile, channel: str) -> np.ndarray:
    """A K row: the physical parameters' linear row plus seeded quadratic rate terms."""
    kind = service.device.channel(channel).kind
    K = np.zeros(len(FEATURES[channel]))
    K[:7] = k_row_from_physical(kind, PHYSICAL[channel])
    K[7:] = (
        np.random.default_rng(7).uniform(-1, 1, K.shape[0] - 7) * 1e-3 / PHYSICAL[channel]["beta"]
    )
    return K


def covariance(n: int, seed: int, scale: float) -> np.ndarray:
    A = np.random.default_rng(seed).normal(size=(n, n))
    return scale**2 * (A @ A.T / n + np.eye(n))


@pytest.fixture(scope="module")
def service() -> ServiceFile:
    return make_service()


@pytest.fixture(scope="module")
def design(service: ServiceFile) -> PlanDesign:
    return plan_design(service)


def analyse(
    service: ServiceFile, design: PlanDesign, channel: str, cov_scale: float = 1e-3
) -> RE.ChannelErrors:
    feats = FEATURES[channel]
    K = true_row(service, channel)
    return RE.channel_errors(
        service,
        design,
        channel,
        tuple(f.name for f in feats),
        K,
        covariance(len(feats), 3, cov_scale * abs(K[1:7]).max()),
        1e-3,
    )


def every_sample(service: ServiceFile, errors: StandErrors | None) -> np.ndarray:
    """R of every sample of the plan, each position on its own clock k/f_s."""
    return np.vstack(
        [
            input_vectors(
                service.stand, p, np.arange(round(p.duration * FS)) / FS, None, errors=errors
            )
            for p in service.plan.positions
        ]
    )


@pytest.mark.parametrize("channel", ["A1", "G1"])
@pytest.mark.parametrize(
    "name, delta",
    [
        ("g", 1e-3),
        ("earth_rate", 1e-8),
        ("rate", 1e-5),
        ("latitude", 1e-5),
        ("psi_i", 1e-5),
        ("psi_m", 1e-5),
        ("psi_o", 1e-5),
        ("chi", 1e-5),
    ],
)
def test_stand_propagation_equals_a_direct_experiment(
    service: ServiceFile, design: PlanDesign, channel: str, name: str, delta: float
) -> None:
    """Noise-free data from a stand off by δs (not linearised), fitted by plain LS with
    the nominal X. LS is linear in the data, so K̂ − K is fitted to N − X·K, formed as
    (X_true − X)·K: the same estimate, without losing effects of 1e-14 of the reading
    to cancellation."""
    feats, K = FEATURES[channel], true_row(service, channel)
    X = evaluate(feats, every_sample(service, None))
    X_true = evaluate(feats, every_sample(service, StandErrors(**{name: delta})))
    dK = np.linalg.lstsq(X, (X_true - X) @ K, rcond=None)[0]
    analysis = analyse(service, design, channel)
    s = STAND_PARAMETERS.index(name)
    predicted = analysis.coefficient_sensitivity[:, s] * delta
    assert np.any(predicted)
    np.testing.assert_allclose(dK, predicted, rtol=1e-3, atol=1e-3 * abs(predicted).max())
    K_hat = K + dK
    ch = service.device.channel(channel)
    kind, nominal = ch.kind, (ch.alpha_x, ch.alpha_z)
    p_hat, p_0 = physical_values(kind, np.vstack([K_hat[:7], K[:7]]), nominal)
    dp = p_hat - p_0
    dp[1] /= p_0[1]  # β relative
    dp[2] = angle_deviation(p_hat[2], p_0[2])  # α_X across ±π
    want = analysis.sensitivity[:7, s] * delta  # the view about the nominal (then α_X, α_Z)
    # Differencing two physical values resolves nothing below their round-off.
    J = np.abs(view_jacobian(kind, K[:7], nominal)) @ np.abs(K[:7])
    J[1] /= p_0[1]
    floor = 16 * np.finfo(float).eps * (np.abs(np.where(np.arange(7) == 1, 1.0, p_0)) + J)
    assert np.all(np.abs(dp - want) <= 1e-3 * (np.abs(want) + abs(want).max()) + floor)
    # The paper's (α_X, α_Z) rows, where the axis defines them.
    assert analysis.parameters[7:] == ("alpha_x", "alpha_z")
    (ax_hat, az_hat), _ = paper_angles(kind, K_hat[:7])
    (ax_0, az_0), _ = paper_angles(kind, K[:7])
    d_paper = np.array([angle_deviation(ax_hat, ax_0), az_hat - az_0])
    want_paper = analysis.sensitivity[7:, s] * delta
    # acos and atan2 resolve nothing below a few ulps of their angle (~1e-16 rad).
    tol = 1e-3 * (np.abs(want_paper) + abs(want_paper).max()) + 32 * np.finfo(float).eps
    assert np.all(np.abs(d_paper - want_paper) <= tol), (d_paper, want_paper)


def test_noise_part_matches_sampled_rows(service: ServiceFile, design: PlanDesign) -> None:
    """σ_noise by the delta method against the spread of rows drawn from N(K, C)."""
    for channel in ("A1", "G1"):
        a = analyse(service, design, channel, cov_scale=1e-5)
        feats = FEATURES[channel]
        K = true_row(service, channel)
        C = covariance(len(feats), 3, 1e-5 * abs(K[1:7]).max())
        draws = np.random.default_rng(11).multivariate_normal(K, C, 20000)[:, :7]
        ch = service.device.channel(channel)
        p = physical_values(a.kind, draws, (ch.alpha_x, ch.alpha_z))
        p[:, 2] = (p[:, 2] - a.values[2] + np.pi) % (2 * np.pi) - np.pi
        spread = p.std(axis=0)
        spread[1] /= a.values[1]
        np.testing.assert_allclose(a.sigma_noise[:7], spread, rtol=0.03)


def test_exact_stand_has_no_stand_part(service: ServiceFile, design: PlanDesign) -> None:
    a = analyse(service, design, "G1")
    assert not np.any(a.sigma_stand(StandAccuracy()))
    errs = RE.parameter_errors(a, ACCURACY, {"beta": 1e-5})
    assert [e.parameter for e in errs] == list(a.parameters)
    assert all(e.sigma_stand > 0 and e.sigma_noise > 0 for e in errs)
    assert errs[1].sigma_canonical == 1e-5 and errs[0].sigma_canonical is None
    assert errs[1].unit == "1" and errs[0].unit == "rad/s"


def test_eq19_shares_the_residual(service: ServiceFile, design: PlanDesign) -> None:
    """|δK_j·R_j| < w_j·Δ: the reduced bounds add up to Δ and follow |K_j·R_j|."""
    a = analyse(service, design, "G1")
    K = true_row(service, "G1")
    R_rms = np.sqrt((evaluate(FEATURES["G1"], every_sample(service, None)) ** 2).mean(axis=0))
    np.testing.assert_allclose(a.feature_rms, R_rms, rtol=1e-9)
    reduced = a.coefficient_bound * R_rms
    assert reduced.sum() == pytest.approx(1e-3, rel=1e-9)
    np.testing.assert_allclose(
        reduced / reduced.sum(), np.abs(K * R_rms) / np.abs(K * R_rms).sum(), rtol=1e-9
    )
    assert np.all(a.bound >= 0) and a.bound[1] > 0


def test_alpha_x_at_180_degrees_is_regular() -> None:
    nominal = (180 * DEG, 45.2 * DEG)
    at = RE.physical_jacobian("gyro", k_row_from_physical("gyro", PHYSICAL["G1"]), nominal)[1]
    near = RE.physical_jacobian(
        "gyro",
        k_row_from_physical("gyro", {**PHYSICAL["G1"], "alpha_x": 179.99 * DEG}),
        nominal,
    )[1]
    assert np.all(np.isfinite(at))
    np.testing.assert_allclose(at, near, rtol=1e-3, atol=1e-3 * abs(at).max())


@pytest.mark.parametrize(
    "mutate, needle",
    [
        (lambda f, K, C: (f[7:], K[7:], C[7:, 7:]), "no linear terms"),
        (lambda f, K, C: (f, K[:-1], C), "coefficients"),
        (lambda f, K, C: (f[:-1] + ("w_q^2",), K, C), "malformed"),
        (lambda f, K, C: (f, K * np.nan, C), "finite"),
    ],
)
def test_bad_rows_are_user_errors(
    service: ServiceFile, design: PlanDesign, mutate, needle: str
) -> None:  # type: ignore[no-untyped-def]
    feats = tuple(f.name for f in FEATURES["G1"])
    K = true_row(service, "G1")
    f, K2, C = mutate(feats, K, np.eye(len(feats)))
    with pytest.raises(StrapcalError, match=needle) as err:
        RE.channel_errors(service, design, "G1", f, K2, C, 1e-3)
    assert err.value.file == "test.xml" and "G1" in err.value.where


def test_unidentifiable_and_unknown_channels(service: ServiceFile) -> None:
    statics = dataclasses.replace(service, plan=Plan(service.plan.positions[:24]))
    design = plan_design(statics)
    feats = tuple(f.name for f in FEATURES["G1"])
    with pytest.raises(StrapcalError, match="line 4: channel G1"):
        RE.channel_errors(
            statics, design, "G1", feats, true_row(service, "G1"), np.eye(len(feats)), 1e-3
        )
    with pytest.raises(StrapcalError, match="no such channel"):
        RE.channel_errors(
            statics, design, "G9", feats, true_row(service, "G1"), np.eye(len(feats)), 1e-3
        )


def test_temperature_terms_need_a_design_with_t(service: ServiceFile, design: PlanDesign) -> None:
    feats = tuple(f.name for f in FEATURES["A1"]) + ("T",)
    K = np.append(true_row(service, "A1"), 1e-3)
    with pytest.raises(StrapcalError, match="temperature terms"):
        RE.channel_errors(service, design, "A1", feats, K, np.eye(len(feats)), 1e-3)
    with pytest.raises(StrapcalError, match="sets none"):
        plan_design(service, with_temperature=True)
