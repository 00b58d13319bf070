"""The Python reference apply step: apply(forward(x)) == x, masks, statuses."""

from __future__ import annotations

import numpy as np
import pytest
from strapcal.errors import StrapcalError
from strapcal.model.apply.build import build_apply_model
from strapcal.model.apply.reference import cholesky_solve, forward, jacobian
from strapcal.model.apply.solve import apply
from strapcal.model.apply.spec import (
    STATUS_BAD_MASK,
    STATUS_NONFINITE_INPUT,
    STATUS_OK,
    STATUS_TOO_FEW_CHANNELS,
    ApplyRow,
)
from vectors import SHAPES, gyro4_masks, imu6, random_inputs, rate4_cubic

LIMITS = {"residual_sigma": [4.0] * 4, "magnitude": {"a": 10.0, "w": 1.5}}
ONE = {"residual_sigma": [4.0], "magnitude": {"w": 1.0}}


def _aux(a: np.ndarray) -> np.ndarray | None:
    return a if a.size else None


@pytest.mark.parametrize("make", SHAPES, ids=lambda f: f.__name__)
def test_apply_inverts_forward_for_every_admissible_mask(make) -> None:
    shape = make()
    model = shape.model
    x, aux = random_inputs(shape, 40, seed=11)
    N = forward(model, x, _aux(aux))
    for table in model.masks:
        n = N.copy()
        n[:, [c for c in range(len(model.channels)) if not table.mask >> c & 1]] = np.nan
        got, status = apply(model, n, table.mask, _aux(aux))
        assert np.all(status == STATUS_OK)
        np.testing.assert_allclose(got, x, rtol=1e-12, atol=0)


def test_single_sample_matches_vectorised() -> None:
    shape = rate4_cubic()
    x, aux = random_inputs(shape, 3, seed=5)
    N = forward(shape.model, x, aux)
    many, _ = apply(shape.model, N, None, aux)
    one, status = apply(shape.model, N[1], None, aux[1])
    assert status == STATUS_OK and isinstance(status, int)
    np.testing.assert_array_equal(one, many[1])


def test_gauss_newton_steps_do_the_nonlinear_work() -> None:
    shape = rate4_cubic()
    x, aux = random_inputs(shape, 20, seed=3)
    N = forward(shape.model, x, aux)
    linear_only = build_apply_model(
        [(c, "gyro") for c in shape.model.channels],
        list(shape.model.rows),
        gauss_newton_steps=0,
        **LIMITS,
    )
    x0, _ = apply(linear_only, N, None, aux)
    x4, _ = apply(shape.model, N, None, aux)
    assert np.max(np.abs(x0 - x) / np.abs(x)) > 1e-4  # cubic terms ~1e-3 of scale
    assert np.max(np.abs(x4 - x) / np.abs(x)) < 1e-12


def test_admissible_masks_of_the_parallel_gyro_unit() -> None:
    model = gyro4_masks().model
    assert [t.mask for t in model.masks] == [0b1111, 0b0111, 0b1110]
    assert model.redundant and model.unknowns == ("w_x", "w_y", "w_z") and model.auxiliary == ()
    P = np.array(model.masks[1].pinv)
    assert np.all(P[:, 3] == 0.0)  # unhealthy column embedded as zeros


def test_unknowns_and_auxiliary_inputs() -> None:
    m6, m4 = imu6().model, rate4_cubic().model
    assert m6.unknowns == ("a_x", "a_y", "a_z", "w_x", "w_y", "w_z") and not m6.redundant
    assert m4.auxiliary == ("a_x", "a_y", "a_z") and m4.redundant
    assert [t.mask for t in m4.masks] == [0xF, 0x7, 0xB, 0xD, 0xE]


def test_statuses_and_zero_output() -> None:
    shape = rate4_cubic()
    x, aux = random_inputs(shape, 1, seed=2)
    n = forward(shape.model, x, aux)[0]
    bad = n.copy()
    bad[3] = np.inf
    got, status = apply(shape.model, bad, 0xF, aux[0])
    assert status == STATUS_NONFINITE_INPUT and np.all(got == 0.0)
    got, status = apply(shape.model, bad, 0x7, aux[0])  # channel 4 unhealthy: ignored
    assert status == STATUS_OK and np.allclose(got, x[0], rtol=1e-12)
    got, status = apply(shape.model, n, 0x3, aux[0])
    assert status == STATUS_TOO_FEW_CHANNELS and np.all(got == 0.0)
    a = aux[0].copy()
    a[2] = np.nan
    assert apply(shape.model, n, None, a)[1] == STATUS_NONFINITE_INPUT
    assert apply(shape.model, n, 0xF | 0x30, aux[0])[1] == STATUS_BAD_MASK  # bits above C


def test_jacobian_matches_finite_differences() -> None:
    shape = rate4_cubic()
    x, aux = random_inputs(shape, 2, seed=9)
    J = jacobian(shape.model, x, aux)
    h = 1e-6
    for u in range(3):
        dx = np.zeros_like(x)
        dx[:, u] = h
        fd = (forward(shape.model, x + dx, aux) - forward(shape.model, x - dx, aux)) / (2 * h)
        np.testing.assert_allclose(J[:, :, u], fd, rtol=1e-6)


def test_cholesky_solve_matches_numpy_and_flags_indefinite() -> None:
    rng = np.random.default_rng(0)
    M = rng.normal(size=(4, 4))
    A = M @ M.T + 4 * np.eye(4)
    b = rng.normal(size=4)
    delta, ok = cholesky_solve(
        [[np.array([A[i, j]]) for j in range(4)] for i in range(4)], [np.array([v]) for v in b]
    )
    assert ok.all()
    np.testing.assert_allclose(np.concatenate(delta), np.linalg.solve(A, b), rtol=1e-13)
    _, ok = cholesky_solve([[np.array([-1.0])]], [np.array([1.0])])
    assert not ok.any()


def test_build_rejects_bad_rows() -> None:
    row = ApplyRow("g1", ("1", "w_x"), (0.0, 1e6))
    with pytest.raises(StrapcalError, match="g2: the channel has no K row"):
        build_apply_model(
            [("g1", "gyro"), ("g2", "gyro")], [row], 2, residual_sigma=[1.0] * 2, magnitude={}
        )
    with pytest.raises(StrapcalError, match="rank deficient"):
        build_apply_model([("g1", "gyro")], [row], 2, **ONE)
    with pytest.raises(StrapcalError, match="malformed feature"):
        build_apply_model([("g1", "gyro")], [ApplyRow("g1", ("w_q",), (1.0,))], 2, **ONE)
    with pytest.raises(StrapcalError, match="not finite"):
        build_apply_model([("g1", "gyro")], [ApplyRow("g1", ("w_x",), (np.nan,))], 2, **ONE)
