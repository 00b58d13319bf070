"""The noise curve's per-position curves are computed for all channels at once (issue
16: 7 % of a calibration's CPU as a loop over channels and τ). Each channel's values
must equal, to the bit, the single-channel functions the Allan deviation and the σ of
the mean are defined by (`_adev_from_phase`, `_std_mean_at`), on any layout, length
and grid, including a position too short for any τ."""

from __future__ import annotations

import numpy as np
import pytest
from strapcal.analysis import allan


def _one_channel(samples: np.ndarray, m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    T, C = m.shape[0], samples.shape[1]
    adev, smean = np.full((T, C), np.nan), np.full((T, C), np.nan)
    for c in range(C):
        y = samples[:, c]
        if y.shape[0] >= 3:
            adev[:, c] = allan._adev_from_phase(allan._phase(y), m)[0]
            smean[:, c] = allan._std_mean_at(y, m)[0]
    return adev, smean


@pytest.mark.parametrize("seed", range(40))
def test_position_curves_equal_the_channel_by_channel_values(seed: int) -> None:
    rng = np.random.default_rng(seed)
    n, C = int(rng.integers(1, 2500)), int(rng.integers(1, 8))
    x = rng.normal(size=(n, C)) * 10 ** rng.uniform(-3, 3) + rng.normal(size=C) * 1e4
    if seed % 4 == 0:
        x = np.round(x)  # LSB readings
    if seed % 3 == 0:
        x = np.asfortranarray(x)
    if seed % 2:
        m = allan._octave_m(n)
    else:
        m = allan._m_from_taus(np.array([0.01, 0.05, 0.3, 1.0, 7.0, 50.0]), 100.0)
    got = allan._position_curves(x, 100.0, m)
    want = _one_channel(x, m)
    for g, w in zip(got, want):
        assert g.shape == w.shape
        assert g.tobytes() == w.tobytes()
    if n >= 12:
        assert np.isfinite(got[0][0]).all()  # m = 1 has terms: a real value compared
