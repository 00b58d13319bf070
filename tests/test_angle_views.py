"""The paper's angles as the misalignment about the nominal axis (model/angle_views)."""

from __future__ import annotations

import numpy as np
import pytest
from strapcal.model.angle_views import deltas_from_paper
from strapcal.model.physical import k_row_from_physical, physical_values

DEG = np.pi / 180


@pytest.mark.parametrize("nominal", [(120 * DEG, 54.7 * DEG), (180 * DEG, 45.2 * DEG)])
def test_deltas_match_the_view_of_the_same_axis(nominal: tuple[float, float]) -> None:
    """δ1, δ2 from (α_X, α_Z) equal the view about the nominal of the K row they make,
    and their σ the spread of draws of (α_X, α_Z)."""
    ax, az = nominal[0] + 2e-3, nominal[1] - 3e-3
    k = k_row_from_physical("gyro", {"mu": 0.0, "beta": 1.0, "alpha_x": ax, "alpha_z": az})
    want = physical_values("gyro", k, nominal)[0][2:4]
    got, sig = deltas_from_paper(ax, az, nominal, (1e-4, 2e-4))
    np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-15)
    draws = np.random.default_rng(3).normal([ax, az], [1e-4, 2e-4], (4000, 2))
    spread = np.std([deltas_from_paper(x, z, nominal)[0] for x, z in draws], axis=0)
    assert sig is not None
    np.testing.assert_allclose(sig, spread, rtol=0.05)
