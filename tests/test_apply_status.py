"""What the apply statuses mean (strapcal.model.apply.solve, the reference the
generated C and Ada match): noise passes, a faulty channel is named, outputs
beyond the calibrated range and unconverged solves are refused, x is zero on
every status but OK."""

from __future__ import annotations

import numpy as np
import pytest
import vectors
from scipy.stats import chi2
from strapcal.model.apply import reference
from strapcal.model.apply.build import build_apply_model
from strapcal.model.apply.limits import FALSE_ALARM, RANGE_MARGIN, reading_limits
from strapcal.model.apply.reference import forward, row_parts
from strapcal.model.apply.solve import solve
from strapcal.model.apply.spec import (
    STATUS_BAD_MASK,
    STATUS_NOT_CONVERGED,
    STATUS_OK,
    STATUS_OUT_OF_RANGE,
    STATUS_RESIDUAL_TOO_LARGE,
    ApplyModel,
)
from vectors import random_inputs, rate4_cubic

SIGMA = 4.0  # LSB, every channel


def gyro5() -> ApplyModel:
    return vectors.gyro5().model


def _draw(n: int, scale: float, seed: int) -> np.ndarray:
    return np.random.default_rng(seed).uniform(-scale, scale, (n, 3))


def test_limits_follow_the_calibration() -> None:
    model = gyro5()
    lim = model.limits
    assert lim.output_range == (RANGE_MARGIN * 2.0,) * 3
    assert lim.chi2_threshold == pytest.approx([chi2.isf(FALSE_ALARM, d) for d in (1, 2)])
    assert lim.step_tolerance == pytest.approx(0.1 * SIGMA)


def test_noise_at_the_calibrated_sigma_is_ok() -> None:
    model = gyro5()
    x = _draw(5000, 3.0, 1)
    noise = np.random.default_rng(2).normal(0.0, SIGMA, (5000, 5))
    s = solve(model, forward(model, x) + noise)
    assert np.all(s.status == STATUS_OK)  # P(any false alarm) ~ 5e-3
    assert np.all(s.worst == -1)


@pytest.mark.parametrize("channel", range(5))
def test_a_faulty_channel_is_named_and_can_be_dropped(channel: int) -> None:
    model = gyro5()
    x = _draw(50, 3.0, 3)
    n = forward(model, x)
    n[:, channel] += 40 * SIGMA
    s = solve(model, n)
    assert np.all(s.status == STATUS_RESIDUAL_TOO_LARGE) and np.all(s.x == 0.0)
    assert np.all(s.worst == channel) and np.all(s.isolated)
    again = solve(model, n, 0b11111 & ~(1 << channel))
    assert np.all(again.status == STATUS_OK)
    np.testing.assert_allclose(again.x, x, rtol=1e-9)


def test_output_beyond_the_calibrated_range() -> None:
    model = gyro5()
    x = np.array([[4.5, 0.0, 0.0], [3.9, -3.9, 3.9]])  # range 4 rad/s per axis
    s = solve(model, forward(model, x))
    assert list(s.status) == [STATUS_OUT_OF_RANGE, STATUS_OK]
    limit = reading_limits(
        model.limits, [[(t.coefficient, t.exponents) for t in r] for r in row_parts(model).terms]
    )
    n = forward(model, np.zeros((1, 3)))
    n[0, 2] = 1.0001 * limit[2]  # beyond what any in-range output explains
    assert solve(model, n[0]).status == STATUS_OUT_OF_RANGE
    assert solve(model, n[0], 0b11011).status == STATUS_OK  # channel 3 unhealthy: unread


def test_too_few_gauss_newton_steps_is_not_converged() -> None:
    shape = rate4_cubic()
    x, aux = random_inputs(shape, 200, seed=4)
    x *= 1.5  # up to 2.25 rad/s: the cubic terms matter
    N = forward(shape.model, x, aux)
    one = build_apply_model(
        [(c, "gyro") for c in shape.model.channels],
        list(shape.model.rows),
        1,
        residual_sigma=shape.model.limits.residual_sigma,
        magnitude={"a": 10.0, "w": 1.5},
    )
    s1, s4 = solve(one, N, None, aux), solve(shape.model, N, None, aux)
    assert np.all(s4.status == STATUS_OK)
    assert np.mean(s1.status == STATUS_NOT_CONVERGED) > 0.5
    assert np.all(s1.x[s1.status != STATUS_OK] == 0.0)


def test_a_failed_cholesky_is_not_converged(monkeypatch) -> None:
    shape = rate4_cubic()
    x, aux = random_inputs(shape, 5, seed=6)
    N = forward(shape.model, x, aux)
    monkeypatch.setattr(reference, "PIVOT_MIN", 1e300)
    s = solve(shape.model, N, None, aux)
    assert np.all(s.status == STATUS_NOT_CONVERGED) and np.all(s.x == 0.0)


def test_bad_mask_and_zero_outputs() -> None:
    model = gyro5()
    n = forward(model, _draw(1, 1.0, 5))[0]
    for mask in (1 << 5, 0b111111, 1 << 31):
        s = solve(model, n, mask)
        assert s.status == STATUS_BAD_MASK and np.all(s.x == 0.0) and s.worst == -1
