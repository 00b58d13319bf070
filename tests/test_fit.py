"""The regression fit: exactness, covariance calibration, rank deficiency,
residual flags, noise estimate."""

from __future__ import annotations

import numpy as np
import pytest
from strapcal.errors import StrapcalError
from strapcal.fit.accumulate import Accumulator, nominal_input_scale
from strapcal.fit.channels import (
    ChannelSpec,
    fit_stream,
    specs_from_service,
    union_features,
)
from strapcal.fit.solve import solve_channel
from strapcal.service import (
    Channel,
    ChannelModel,
    Device,
    Interface,
    Layout,
    ModelSettings,
    Plan,
    ProtocolSettings,
    ServiceFile,
    Stand,
)
from strapcal.service.features import evaluate, feature_set

G = 9.80665
OMEGA_E = 7.292115e-5


def make_positions(
    rng: np.random.Generator,
    n_pos: int,
    n_per: int,
    spread: float = 0.0,
    rate: float = 2.0,
    jitter: float = 1e-3,
) -> list[tuple[str, np.ndarray]]:
    """Random orientations × g (radius varied per sample by `spread`), random
    rates constant per position (±`rate` rad/s) with a `jitter` (rad/s)."""
    out = []
    for p in range(n_pos):
        u = rng.normal(size=3)
        u /= np.linalg.norm(u)
        a = G * u * (1 + spread * rng.uniform(-1, 1, size=(n_per, 1)))
        w = rng.uniform(-rate, rate, size=3) + jitter * rng.normal(size=(n_per, 3))
        out.append((f"P{p + 1}", np.column_stack([np.ones(n_per), a, w])))
    return out


def statics(rng: np.random.Generator, n_pos: int, n_per: int) -> list[tuple[str, np.ndarray]]:
    """Static positions: gravity and Earth rate in random body orientations."""
    out = []
    for p in range(n_pos):
        Q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
        a = Q @ [-G, 0, 0]
        w = Q @ (OMEGA_E * np.array([np.sin(0.96), 0, np.cos(0.96)]))
        out.append((f"S{p + 1}", np.tile(np.r_[1.0, a, w], (n_per, 1))))
    return out


def truth(rng: np.random.Generator, feats, R: np.ndarray, C: int) -> np.ndarray:
    """A K (C × features) whose every term contributes ~10³ LSB, plus a 10⁶ offset."""
    typical = np.sqrt((evaluate(feats, R) ** 2).mean(axis=0))
    K = 1e3 * rng.uniform(0.5, 2, size=(C, len(feats))) * rng.choice([-1, 1], (C, len(feats)))
    K /= typical
    K[:, 0] += 1e6
    return K


def simulate(rng, positions, feats, K, sigma):
    for name, R in positions:
        yield name, R, evaluate(feats, R) @ K.T + sigma * rng.normal(size=(len(R), len(K)))


@pytest.mark.parametrize(
    "degree, nonlinear, spread, rtol",
    [
        (1, (), 0.0, 1e-9),
        (2, ("w",), 0.0, 1e-9),
        (3, ("w",), 0.0, 1e-9),
        (2, ("a", "w"), 0.4, 1e-9),
        # All 84 monomials of a and ω: the design's condition number is ~400, and the
        # normal equations square it (eps·cond² ≈ 2e-11 per unit of rounding in the sums).
        (3, ("a", "w"), 0.4, 1e-8),
    ],
)
def test_noise_free_recovers_truth(degree, nonlinear, spread, rtol):
    rng = np.random.default_rng(degree)
    positions = make_positions(rng, 40, 60, spread)
    feats = feature_set(degree, nonlinear)
    K = truth(rng, feats, positions[0][1], 2)
    spec = ChannelSpec("A1", "accelerometer", degree, degree, nonlinear)
    data = list(simulate(rng, positions, feats, K, 0.0))
    fits = fit_stream(data, [spec, spec])
    spread_N = np.std(np.vstack([N for _, _, N in data]), axis=0)
    for fit, k, s in zip(fits, K, spread_N):
        assert fit.features == tuple(f.name for f in feats)
        np.testing.assert_allclose(fit.coefficients, k, rtol=rtol, atol=0)
        assert fit.rank == len(feats) and fit.condition_number < 1e3
        # Moment sums resolve the residual to ~√eps of the within-position signal.
        assert fit.sigma < 1e-6 * s


def test_covariance_predicts_the_spread():
    rng = np.random.default_rng(2024)
    feats = feature_set(1)
    positions = make_positions(rng, 12, 30)
    K = truth(rng, feats, positions[0][1], 1)
    acc0 = Accumulator(feats, 1, nominal_input_scale(G, 2.0))
    cols = np.arange(len(feats))
    z, est = [], []
    for _ in range(200):
        acc = Accumulator(feats, 1, acc0._scale)
        for name, R, N in simulate(rng, positions, feats, K, 2.0):
            acc.add(name, R, N)
        r = solve_channel(acc.stats(), cols, feats, 0)
        s = np.sqrt(np.diag(r.covariance))
        z.append((r.coefficients - K[0]) / s)
        est.append(r.coefficients)
    z = np.array(z)
    assert np.mean(np.abs(z) <= 3) >= 0.99
    # The predicted σ (last run) against the empirical spread, per coefficient.
    ratio = np.std(est, axis=0, ddof=1) / s
    assert np.all((ratio > 0.8) & (ratio < 1.25)), ratio


def test_statics_cannot_determine_rate_squares():
    rng = np.random.default_rng(7)
    positions = statics(rng, 24, 20)
    spec = ChannelSpec("G2", "gyro", degree=2, max_degree=2, nonlinear=("w",))
    K = truth(rng, feature_set(1), positions[0][1], 1)
    data = simulate(rng, positions, feature_set(1), K, 1.0)
    with pytest.raises(StrapcalError) as err:
        fit_stream(data, [spec], source="unit.xml")
    msg = str(err.value)
    assert msg.startswith("unit.xml: channel G2: the plan cannot determine feature w_")
    assert "^2" in msg or "*w_" in msg
    assert "collinear with" in msg and "remove the term" in msg


def test_gravity_sphere_makes_a_squares_collinear_with_one():
    rng = np.random.default_rng(8)
    positions = make_positions(rng, 30, 20)  # |a| = g exactly
    feats = feature_set(2, ("a",))
    acc = Accumulator(feats, 1)
    for name, R in positions:
        acc.add(name, R, rng.normal(size=(len(R), 1)))
    with pytest.raises(StrapcalError, match=r"feature a_[xyz]\^2 \(collinear with [^)]*\b1\b"):
        solve_channel(acc.stats(), np.arange(len(feats)), feats, 0, "f.xml", "channel A1")


def test_cv_skips_a_degree_the_plan_cannot_determine():
    rng = np.random.default_rng(9)
    positions = make_positions(rng, 30, 20)
    K = truth(rng, feature_set(1), positions[0][1], 1)
    spec = ChannelSpec("A1", "accelerometer", None, 2, ("a",))
    (fit,) = fit_stream(simulate(rng, positions, feature_set(1), K, 1.0), [spec])
    assert fit.degree == 1 and fit.degree_source == "cross-validation"
    d2 = fit.degree_table[1]
    assert d2.degree == 2 and not d2.identifiable and "a_" in d2.note


def test_offset_position_is_flagged():
    rng = np.random.default_rng(10)
    feats = feature_set(1)
    positions = make_positions(rng, 40, 200)
    K = truth(rng, feats, positions[0][1], 1)
    data = list(simulate(rng, positions, feats, K, 1.0))
    name, R, N = data[17]
    data[17] = (name, R, N + 2.0)  # 2 LSB step: 28 σ of the mean
    (fit,) = fit_stream(data, [ChannelSpec("A1", "accelerometer", 1, 1)])
    assert fit.flagged == (name,)
    row = fit.positions[17]
    assert row.flagged and "mean residual" in row.reason and row.mean_residual > 1.5


def test_noisy_position_is_flagged_for_scatter():
    rng = np.random.default_rng(12)
    feats = feature_set(1)
    positions = make_positions(rng, 30, 300, jitter=0.0)
    K = truth(rng, feats, positions[0][1], 1)
    data = list(simulate(rng, positions, feats, K, 1.0))
    name, R, N = data[3]
    data[3] = (name, R, N + 8.0 * rng.normal(size=N.shape))  # a vibration burst
    (fit,) = fit_stream(data, [ChannelSpec("A1", "accelerometer", 1, 1)])
    assert name in fit.flagged and "RMS" in fit.positions[3].reason


def test_sigma_and_noise_estimates():
    rng = np.random.default_rng(13)
    feats = feature_set(2, ("w",))
    positions = make_positions(rng, 30, 400, jitter=0.0)
    K = truth(rng, feats, positions[0][1], 2)
    fits = fit_stream(
        simulate(rng, positions, feats, K, 3.0), [ChannelSpec("G1", "gyro", 2, 2, ("w",))] * 2
    )
    for fit in fits:
        assert abs(fit.sigma / 3.0 - 1) < 0.03
        assert abs(fit.noise_sigma / 3.0 - 1) < 0.03
        assert fit.dof == fit.n_samples - len(feats) == 30 * 400 - len(feats)
        assert fit.flagged == ()
        rms = np.array([r.rms_residual for r in fit.positions])
        assert np.all((rms > 0.85 * 3.0) & (rms < 1.15 * 3.0))


def test_channels_with_different_feature_sets():
    rng = np.random.default_rng(14)
    positions = make_positions(rng, 30, 50, spread=0.3)
    fa, fg = feature_set(1), feature_set(3, ("w",))
    Ka, Kg = truth(rng, fa, positions[0][1], 1)[0], truth(rng, fg, positions[0][1], 1)[0]
    data = [
        (n, R, np.column_stack([evaluate(fa, R) @ Ka, evaluate(fg, R) @ Kg])) for n, R in positions
    ]
    specs = [ChannelSpec("A1", "accelerometer", 1), ChannelSpec("G1", "gyro", 3, 3, ("w",))]
    assert len(union_features(specs)) == len(fg)
    fa_fit, fg_fit = fit_stream(data, specs)
    np.testing.assert_allclose(fa_fit.coefficients, Ka, rtol=1e-9)
    np.testing.assert_allclose(fg_fit.coefficients, Kg, rtol=1e-9)
    assert fg_fit.degree == 3 and fg_fit.degree_source == "service file"
    assert [s.degree for s in fg_fit.degree_table] == [1, 2, 3]


def test_specs_from_service():
    ch = [
        Channel("A1", "accelerometer", 0.0, 1.5, 1e-6, "lsb", 1e-5, 1e-5),
        Channel("G2", "gyro", 0.0, 1.5, 1e-9, "lsb", 1e-7, 1e-7),
    ]
    sf = ServiceFile(
        "dev.xml",
        "0" * 64,
        Device("d", "t", "m", "s", tuple(ch)),
        Interface(100.0, Layout("file-per-position", file_pattern="p{index}.bin")),
        Stand("st", 0.96, G, OMEGA_E),
        Plan(()),
        ModelSettings(
            (ChannelModel("G2", degree=None, max_degree=3, nonlinear=("w",)),),
            residual_flag_sigma=4.0,
        ),
        ProtocolSettings(),
    )
    a, g = specs_from_service(sf)
    assert (a.channel, a.degree, a.max_degree, a.nonlinear) == ("A1", None, 3, ())
    assert (g.channel, g.kind, g.nonlinear, g.residual_flag_sigma) == ("G2", "gyro", ("w",), 4.0)
    assert list(g.degrees()) == [1, 2, 3]
