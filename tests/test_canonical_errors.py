"""Errors of the canonical parameters (eq. 16) against seeded Monte Carlo."""

from __future__ import annotations

import numpy as np
import pytest
from strapcal.analysis.allan import noise_vs_averaging_time
from strapcal.analysis.canonical.derivatives import canonical_formulas, mean_sensitivities
from strapcal.analysis.canonical.errors import canonical_errors, mean_sigmas
from strapcal.analysis.canonical.formulas import (
    K_ROW_NAMES,
    PHYSICAL_NAMES,
    STAND_NAMES,
    accelerometer_row,
    gyro_row,
    physical_view,
)
from strapcal.analysis.canonical.method import canonical_calibration
from strapcal.analysis.canonical.positions import find_canonical
from strapcal.model.kinematics import StandErrors, full_turn_average_inputs, input_vectors
from strapcal.results import STAND_PARAMETERS
from strapcal.service import Stand, StandAccuracy
from test_canonical import DEVICE, OMEGA_E, PHI, G, canonical_plan, synthetic_means, true_rows

ACC = StandAccuracy(
    g=1e-3, earth_rate=1e-8, rate=1e-3, latitude=1e-3, psi_i=2e-4, psi_m=2e-4, psi_o=2e-4, chi=1e-3
)
STAND = Stand("test", PHI, G, OMEGA_E, accuracy=ACC)
PLAN = canonical_plan(STAND)
SUB = find_canonical(PLAN, STAND)
K_TRUE = true_rows()
MEANS = synthetic_means(STAND, PLAN, K_TRUE)
RESULT = canonical_calibration(DEVICE, STAND, SUB, MEANS)
CANON = (*SUB.static, *SUB.dynamic)
NAME = {p.label: p.position for p in CANON}
# σ of each position's mean, per channel (LSB): varied so the weights matter
SIGMA = {
    p.name: np.array([0.4, 0.6, 2.0, 3.0, 0.1]) * (1.0 + 0.05 * (p.index % 7))
    for p in PLAN.positions
}


def _estimates(y: dict[str, np.ndarray], s: dict[str, float]) -> np.ndarray:
    """(channels, 14, draws): K row then physical view, vectorised over draws."""
    out = []
    for c, ch in enumerate(RESULT.channels):
        yc = {label: v[c] for label, v in y.items()}
        K = (
            accelerometer_row(yc, s, RESULT.inputs)
            if ch.kind == "accelerometer"
            else gyro_row(yc, s, RESULT.inputs)
        )
        K = [np.broadcast_to(np.asarray(k, dtype=float), yc["S1"].shape) for k in K]
        phys = physical_view(K, ch.kind)
        out.append(np.vstack([*K, *(np.broadcast_to(phys[n], K[0].shape) for n in PHYSICAL_NAMES)]))
    return np.stack(out)


def _predicted(errors, part: str) -> np.ndarray:
    return np.array(
        [[getattr(p, part) for p in (*ch.k_row, *ch.physical)] for ch in errors.channels]
    )


def _compare(spread: np.ndarray, predicted: np.ndarray, values: np.ndarray) -> None:
    """MC spread against prediction within 10 %, where the prediction is not nil."""
    big = predicted > 1e-9 * np.maximum(np.abs(values), 1e-30)
    assert big.sum() >= 30
    ratio = spread[big] / predicted[big]
    assert np.all(np.abs(ratio - 1.0) < 0.10), ratio
    assert np.all(spread[~big] <= 1e-6 * np.abs(values[~big]) + 1e-30)


def test_symbolic_formulas_reproduce_the_k_rows() -> None:
    s = np.array([RESULT.stand[n] for n in STAND_NAMES])
    for c, ch in enumerate(RESULT.channels):
        f = canonical_formulas(ch.kind, SUB, RESULT.inputs)
        y = np.array([MEANS[NAME[label]][c] for label in f.labels])
        K = np.asarray(f.k_row(y, s), dtype=float).ravel()
        np.testing.assert_allclose(K, K_TRUE[c], rtol=0, atol=1e-12 * np.abs(K_TRUE[c]).max())


def test_through_means_equals_minus_explicit_dependence() -> None:
    """f(Ȳ(s), s) ≡ K: H·∂Ȳ/∂s = −∂f/∂s for every stand value the formulas use."""
    s = np.array([RESULT.stand[n] for n in STAND_NAMES])
    for c, ch in enumerate(RESULT.channels):
        f = canonical_formulas(ch.kind, SUB, RESULT.inputs)
        H = np.asarray(f.dk_dy(np.zeros(len(f.labels)), s), dtype=float)
        pos = tuple(p for label in f.labels for p in CANON if p.label == label)
        Gm = mean_sensitivities(STAND, pos, K_TRUE[c], {})
        y = np.array([MEANS[NAME[label]][c] for label in f.labels])
        explicit = np.asarray(f.dk_ds(y, s), dtype=float)  # depends on the means
        for k, name in enumerate(STAND_NAMES):
            # the formulas' stand values (STAND_NAMES) name Ω_c "omega_c"; its error is "rate"
            column = STAND_PARAMETERS.index("rate" if name == "omega_c" else name)
            through = H @ Gm[:, column]
            if name == "omega_c":  # that column is per relative error
                through = through / s[k]
            scale = np.abs(explicit[:, k]).max() + 1e-300
            np.testing.assert_allclose(through, -explicit[:, k], rtol=0, atol=1e-7 * scale)


def test_noise_budget_matches_monte_carlo() -> None:
    rng = np.random.default_rng(2025)
    draws = 4000
    y = {
        label: MEANS[NAME[label]][:, None]
        + SIGMA[NAME[label]][:, None] * rng.standard_normal((5, draws))
        for label in NAME
    }
    est = _estimates(y, RESULT.stand)
    errors = canonical_errors(DEVICE, STAND, SUB, RESULT, SIGMA)
    values = np.array(
        [[*ch.k_row, *(ch.physical[n] for n in PHYSICAL_NAMES)] for ch in RESULT.channels]
    )
    _compare(est.std(axis=2, ddof=1), _predicted(errors, "sigma_noise"), values)


def _true_means(errs: list[StandErrors]) -> dict[str, np.ndarray]:
    """Means of the canonical positions on a stand with the given true errors."""
    out = {}
    for p, e in zip(CANON, errs):
        src = p.source
        R = (
            input_vectors(STAND, src, np.zeros(1), None, errors=e)
            if src.kind == "static"
            else full_turn_average_inputs(STAND, src, 1, errors=e)
        )[0]
        out[p.label] = K_TRUE @ R
    return out


def test_stand_budget_matches_monte_carlo() -> None:
    rng = np.random.default_rng(7)
    draws = 500
    samples = {label: np.empty((5, draws)) for label in NAME}
    for d in range(draws):
        # The "per-position" stand model: the site's errors are one for the run, the
        # table's (rate, angles, χ) independent at every position.
        glob = dict(
            zip(
                ("g", "earth_rate", "latitude"),
                rng.standard_normal(3) * [ACC.g, ACC.earth_rate, ACC.latitude],
            )
        )
        table = ("rate", "chi", "psi_i", "psi_m", "psi_o")
        acc = [ACC.rate, ACC.chi, ACC.psi_i, ACC.psi_i, ACC.psi_i]
        errs = [
            StandErrors(**glob, **dict(zip(table, rng.standard_normal(5) * acc))) for _ in CANON
        ]
        for label, v in _true_means(errs).items():
            samples[label][:, d] = v
    est = _estimates(samples, RESULT.stand)
    errors = canonical_errors(DEVICE, STAND, SUB, RESULT, SIGMA)
    values = np.array(
        [[*ch.k_row, *(ch.physical[n] for n in PHYSICAL_NAMES)] for ch in RESULT.channels]
    )
    _compare(est.std(axis=2, ddof=1), _predicted(errors, "sigma_stand"), values)


def test_common_angle_offsets_cancel_more() -> None:
    per = canonical_errors(DEVICE, STAND, SUB, RESULT, SIGMA)
    com = canonical_errors(DEVICE, STAND, SUB, RESULT, SIGMA, angle_errors="common")
    g1p, g1c = per.channels[2].parameter("K_a_y"), com.channels[2].parameter("K_a_y")
    # the horizontal Earth rate a heading error exposes cancels over four headings
    assert g1c.sigma_by_stand["psi_i"] < 1e-3 * g1p.sigma_by_stand["psi_i"]
    assert g1p.sigma_by_stand["g"] == g1c.sigma_by_stand["g"]


def test_table_is_normalised_and_totals_add() -> None:
    errors = canonical_errors(DEVICE, STAND, SUB, RESULT, SIGMA)
    table = np.array([row for _, row in errors.table])
    assert [name for name, _ in errors.table] == ["A1", "A2", "G1", "G2"]
    assert np.nanmax(table) == 1.0 and table.shape == (4, 7)
    assert np.all(table[:2, 2:5] == 0.0)  # accelerometers have no τ, ρ, ε
    for ch in errors.channels:
        for p in (*ch.k_row, *ch.physical):
            assert p.sigma_total == pytest.approx(np.hypot(p.sigma_noise, p.sigma_stand))
            by = np.array(list(p.sigma_by_stand.values()))
            assert p.sigma_stand == pytest.approx(np.sqrt((by**2).sum()))
    assert [p.name for p in errors.channels[0].k_row] == list(K_ROW_NAMES)


def test_mean_sigmas_read_the_curve_at_each_dwell() -> None:
    rng = np.random.default_rng(5)
    curve = noise_vs_averaging_time([rng.normal(0, 1, (20000, 5))], 100.0, averaging_time=50.0)
    sig = mean_sigmas(curve, SUB)
    static, turning = SUB.static[0], SUB.dynamic[0]
    assert set(sig) == {p.position for p in CANON}
    np.testing.assert_allclose(sig[static.position], curve.at(static.source.duration))
    assert sig[turning.position][0] == pytest.approx(curve.at(turning.source.duration)[0])
