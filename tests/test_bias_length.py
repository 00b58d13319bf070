"""The position-length dependence of the bias from the data (strapcal.analysis.
bias_length) on simulated mean residuals: one variance per length group by REML,
unbiased within 12 % over 40 draws for a Gauss–Markov bias of τ_c 3 s, a random walk
and a constant offset, with dof that match the draws' spread; small groups merged;
no model where every position has one length; a stated τ_c still taking precedence
in the regression."""

from __future__ import annotations

import numpy as np
import pytest
from strapcal.analysis.bias_length import MIN_GROUP, grouped_variances, length_groups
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
    slope = sign * (1.0 + 0.3 * (np.arange(len(lengths)) % 3))
    means = np.column_stack([np.ones(len(lengths)), slope])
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
        with one_blas_thread():  # as strapcal runs (strapcal.threads): small products
            yield grouped_variances(means, counts, index, inverse, other, x - H @ x, RATE)


LENGTHS = [30.0] * 24 + [8.0] * 20 + [24.0] * 20  # mems6: statics, ±90 and ±30 °/s turns


@pytest.mark.parametrize(
    "name, variance",
    [
        ("gauss-markov 3 s", lambda T: B**2 * mean_share(T / 3.0)),
        ("random walk", lambda T: B**2 * T / 30.0),
        ("constant", lambda T: np.full_like(T, B**2)),
    ],
)
def test_each_length_keeps_its_own_variance(name, variance) -> None:  # type: ignore[no-untyped-def]
    """Three groups (8, 24, 30 s); each ŝ_j² averages the true variance within 12 %
    over 40 draws (REML: no first-order bias from the fitted coefficients), and the
    draws' spread of ŝ_j² is the one its ν_j predicts (2s⁴/ν) within 40 %."""
    est, dof = [], []
    for found in _draws(LENGTHS, variance, 40, 7):
        assert found is not None
        assert [round(a) for a, _ in found.lengths] == [8, 24, 30]
        est.append(found.variance)
        dof.append(found.dof)
    truth = variance(np.array([8.0, 24.0, 30.0]))
    ratio = np.mean(est, axis=0) / truth
    assert np.all(np.abs(ratio - 1.0) < 0.12), (name, ratio)
    predicted = np.sqrt(2.0 / np.median(dof, axis=0))
    seen = np.std(np.array(est) / truth, axis=0)
    assert np.all(np.abs(seen / predicted - 1.0) < 0.4), (name, seen, predicted)


def test_groups_by_length() -> None:
    """Lengths within 20 % share a group, a group under MIN_GROUP joins its nearer
    neighbour, one group is no model."""
    g = length_groups(np.array([10.0] * 10 + [11.0] * 3 + [30.0] * 10))
    assert g is not None and list(g) == [0] * 13 + [1] * 10
    few = length_groups(np.array([10.0] * 10 + [20.0] * (MIN_GROUP - 1) + [60.0] * 10))
    assert few is not None and len(set(few[10:17])) == 1 and few[10] == few[0]
    assert length_groups(np.array([30.0] * 40)) is None
    assert length_groups(np.array([30.0] * 20 + [26.0] * 20)) is None
    assert length_groups(np.array([30.0] * 40 + [8.0] * (MIN_GROUP - 1))) is None


def test_one_length_cannot_show_a_correlation_time() -> None:
    """Every position of one length (or within GROUP_RATIO): no model, today's σ."""
    for lengths in ([30.0] * 40, [30.0] * 20 + [26.0] * 20):
        for found in _draws(lengths, lambda T: B**2 * mean_share(T / 3.0), 3, 1):
            assert found is None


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
