"""The position-length dependence of the bias from the data (strapcal.analysis.
bias_length) on simulated mean residuals: a Gauss–Markov bias of τ_c 3 s and a random
walk each found (the best shape's variance per length unbiased within 15 % over 40
draws, the envelope never below the truth by more than the draws' spread), a constant
offset kept as today's model, the shapes refused where every position has one
length, and a stated τ_c still taking precedence in the regression."""

from __future__ import annotations

import math

import numpy as np
import pytest
from strapcal.analysis.bias_length import length_model
from strapcal.fit.bias_process import mean_share
from strapcal.threads import one_blas_thread

RATE = 10.0  # Hz
SIGMA_W = 0.05  # white noise per sample, reading units
B = 1.0  # process σ, reading units


def _plan(lengths: list[float]) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(means (Q, 2), counts (Q,), (XᵀX)⁻¹, O) of a fit of an offset and one
    feature alternating ±1 over positions of `lengths` (s): features constant within
    each position, so the position-level hat matrix is exact."""
    counts = np.array(lengths) * RATE
    sign = np.array([(-1.0) ** k for k in range(len(lengths))])
    means = np.column_stack(
        [np.ones(len(lengths)), sign * (1.0 + 0.3 * (np.arange(len(lengths)) % 3))]
    )
    inverse = np.linalg.inv((means * counts[:, None]).T @ means)
    other = SIGMA_W**2 * (np.diag(1.0 / counts) - means @ inverse @ means.T)
    return means, counts, inverse, other


def _draws(lengths, variance, draws, seed):  # type: ignore[no-untyped-def]
    """Mean residuals of `draws` runs: offsets N(0, variance(T)) ⊕ white means, fitted."""
    means, counts, inverse, other = _plan(lengths)
    T = np.array(lengths)
    H = (means @ inverse) @ (means * counts[:, None]).T
    rng = np.random.default_rng(seed)
    index = np.arange(len(lengths))
    for _ in range(draws):
        b = rng.standard_normal(len(T)) * np.sqrt(variance(T))
        e = rng.standard_normal(len(T)) * SIGMA_W / np.sqrt(counts)
        x = b + e
        with one_blas_thread():  # as strapcal runs (strapcal.threads): small eigh
            yield length_model(means, counts, index, inverse, other, x - H @ x, RATE)


LENGTHS = [30.0] * 24 + [8.0] * 28 + [24.0] * 28  # mems6: statics, ±90 and ±30 °/s turns


@pytest.mark.parametrize(
    "name, variance",
    [
        ("gauss-markov 3 s", lambda T: B**2 * mean_share(T / 3.0)),
        ("random walk", lambda T: B**2 * T / 30.0),
    ],
)
def test_the_length_dependence_is_found(name, variance) -> None:  # type: ignore[no-untyped-def]
    """The best shape's ŝ²·g(T) per length averages the true variance within 15 %
    (40 draws); the envelope is at least 0.95 of it at every length (conservative)
    and not more than 2× it; a constant offset is excluded in more than a quarter of
    the draws (τ_c 3 s against 8–30 s positions: the power of 80 positions)."""
    T = np.array(sorted(set(LENGTHS)))
    truth = variance(T)
    best, env, excluded = [], [], 0
    for model in _draws(LENGTHS, variance, 40, 7):
        assert model is not None
        pick = [LENGTHS.index(t) for t in T]
        best.append((model.best.scale2 * model.best.share)[pick])
        env.append(model.envelope()[pick])
        excluded += model.constant_excluded
    ratio_best = np.mean(best, axis=0) / truth
    ratio_env = np.mean(env, axis=0) / truth
    assert np.all(np.abs(ratio_best - 1.0) < 0.15), (name, ratio_best)
    assert np.all(ratio_env > 0.95) and np.all(ratio_env < 2.0), (name, ratio_env)
    assert excluded > 10, (name, excluded)


def test_a_constant_offset_keeps_todays_model() -> None:
    """A position-constant offset (τ_c = ∞): the constant shape stands in ≥ 95
    draws of 40 (excluded at the 1 % level), and no τ_c is then reported."""
    kept = 0
    for model in _draws(LENGTHS, lambda T: np.full_like(T, B**2), 40, 11):
        assert model is not None
        kept += not model.constant_excluded
        if not model.constant_excluded:
            assert math.isinf(model.tau)
    assert kept >= 38


def test_one_length_cannot_show_a_correlation_time() -> None:
    """Every position of one length (or within MIN_RATIO): no model, today's σ."""
    for lengths in ([30.0] * 40, [30.0] * 20 + [25.0] * 20):
        for model in _draws(lengths, lambda T: B**2 * mean_share(T / 3.0), 3, 1):
            assert model is None


def test_a_stated_correlation_time_takes_precedence() -> None:
    """bdus-d's shipped data with τ_c = 100 s stated on every channel: the results
    record 100 s from the datasheet, never the data's."""
    import dataclasses

    from conftest import EXAMPLES
    from strapcal.analysis.pipeline import calibrate
    from strapcal.fit.channels import specs_from_service
    from strapcal.readers import read_data
    from strapcal.service.loader import load_service_file

    folder = EXAMPLES / "bdus-d"
    service = load_service_file(str(folder / "service.xml"))
    rate = service.interface.sample_rate
    specs = [
        dataclasses.replace(s, correlation_samples=100.0 * rate)
        for s in specs_from_service(service)
    ]
    got = calibrate(service, read_data(service, str(folder / "data")), specs=specs)
    for fit in got.fits:
        if fit.bias_correlation_time is not None or fit.channel.startswith(("A", "G")):
            assert fit.bias_correlation_time == pytest.approx(100.0)
            assert fit.bias_correlation_source == "datasheet"
