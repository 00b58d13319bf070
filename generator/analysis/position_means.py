"""Every position's mean features and sample count, the fit's position-level design:
what the hat matrix H_pq = φ̄_pᵀ·(XᵀX)⁻¹·n_q·φ̄_q of the bias and adequacy models is
built from (strapcal.analysis.bias_moments, bias_projection, bias_length, adequacy)."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from strapcal.fit.accumulate import Accumulator


def position_means(
    acc: Accumulator, cols: np.ndarray, rows: Sequence[str]
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(means (Q, F), counts (Q,), index (R,)): every accumulator position's mean of the
    feature columns `cols` in SI feature units and its sample count, in the
    accumulator's order, and where each of the positions `rows` is in that order."""
    names = list(acc.positions)
    scale = acc.feature_scale[cols]
    means = np.array([acc.position(p).mean[cols] * scale for p in names])
    counts = np.array([acc.position(p).count for p in names], dtype=float)
    where = {p: k for k, p in enumerate(names)}
    return means, counts, np.array([where[p] for p in rows], dtype=int)
