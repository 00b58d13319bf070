"""The accumulator's chunk checks give the answers of the plain NumPy expressions."""

from __future__ import annotations

import numpy as np
import pytest
from strapcal.fit.chunk_checks import all_finite, is_constant


@pytest.mark.parametrize("seed", range(4))
def test_same_answers_as_numpy(seed: int) -> None:
    rng = np.random.default_rng(seed)
    for n in (1, 2, 3, 50):
        R = np.repeat(rng.normal(size=(1, 7)), n, axis=0)
        cases = [R.copy()]
        for value in (np.nan, np.inf, -np.inf, 1e308, 0.5):
            for where in ((0, 1), (n - 1, 6), (n // 2, 3)):
                bad = R.copy()
                bad[where] = value
                cases.append(bad)
        for a in cases:
            want_const = n > 1 and np.array_equal(a, np.broadcast_to(a[0], a.shape))
            assert is_constant(a) == want_const
            assert all_finite(a) == bool(np.all(np.isfinite(a)))


def test_finite_values_whose_sum_overflows_are_finite() -> None:
    a = np.full((4, 7), 1e308)
    assert all_finite(a)
    a[2, 3] = -np.inf
    assert not all_finite(a)
