"""`solve.position_residuals` selects its M2 blocks by direct indexing (issue 16: np.ix_
ran 6 700 times a calibration). The residual means and sums must equal, to the bit,
the np.ix_ form it replaced, for integer column sets in any order, as arrays or a list."""

from __future__ import annotations

import numpy as np
import pytest
from strapcal.fit.moments import PositionStats
from strapcal.fit.solve import position_residuals


def _reference(part, cols, n_features, channels, K):
    ch = n_features + np.asarray(channels, dtype=int)
    K = K.reshape(len(cols), len(ch))
    mean_res = part.mean[ch] - part.mean[cols] @ K
    Mcc = part.M2[np.ix_(cols, cols)]
    within = (
        part.M2[ch, ch]
        - 2.0 * np.sum(K * part.M2[np.ix_(cols, ch)], axis=0)
        + np.sum(K * (Mcc @ K), axis=0)
    )
    return mean_res, np.maximum(within, 0.0) + part.count * mean_res**2


@pytest.mark.parametrize("seed", range(10))
def test_position_residuals_equal_the_ix_form(seed: int) -> None:
    rng = np.random.default_rng(seed)
    F, C = int(rng.integers(2, 14)), int(rng.integers(1, 4))
    z = rng.normal(size=(50, F + C))
    M2 = (z - z.mean(0)).T @ (z - z.mean(0))
    part = PositionStats("p", 50, z.mean(0), M2, np.zeros(C))
    channels = list(rng.permutation(C)[: int(rng.integers(1, C + 1))])
    k = int(rng.integers(1, F + 1))
    for cols in (rng.permutation(F)[:k], np.sort(rng.permutation(F)[:k]).astype(np.int32)):
        K = rng.normal(size=(len(cols), len(channels)))
        got = position_residuals(part, cols, F, channels, K)
        want = _reference(part, cols, F, channels, K)
        assert all(g.tobytes() == w.tobytes() for g, w in zip(got, want))
    cols = [int(j) for j in rng.permutation(F)[:k]]  # a plain list, as np.ix_ took
    K = rng.normal(size=(k, len(channels)))
    got = position_residuals(part, cols, F, channels, K)  # type: ignore[arg-type]
    want = _reference(part, np.asarray(cols), F, channels, K)
    assert all(g.tobytes() == w.tobytes() for g, w in zip(got, want))
