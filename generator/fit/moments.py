"""Moments of z = [φ̃(R), N] per position and over sets of positions (eq. 18).

A position keeps its count, mean and centred co-moment matrix M2 (not raw sums:
readings carry large offsets, and raw sums would cancel away the residual's
digits); sets of positions are merged with the pairwise update of Chan, Golub &
LeVeque (1979) and held-out folds removed by its inverse. The raw scaled sums are
recovered as M2 + n·z̄z̄ᵀ.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np


@dataclass
class PositionStats:
    """Moments of one position: `mean` (m,) and centred `M2` (m, m) of z = [φ̃, N],
    `diff_sq` (C,) Σ(ΔN)² within the position (reading units²), `n_diff` its count."""

    name: str
    count: int
    mean: np.ndarray
    M2: np.ndarray
    diff_sq: np.ndarray
    n_diff: int = 0
    last: np.ndarray | None = field(default=None, repr=False)


@dataclass(frozen=True)
class NormalStats:
    """Moments of z = [φ̃, N] summed over a set of positions (`parts`, plan order).

    The first `n_features` entries of z are the scaled union features, the rest are
    the channels' readings. `feature_scale[j]` converts: φ_j = φ̃_j · feature_scale[j].
    """

    count: int
    mean: np.ndarray
    M2: np.ndarray
    n_features: int
    feature_scale: np.ndarray
    parts: tuple[PositionStats, ...]

    def normal_matrix(self, cols: np.ndarray) -> np.ndarray:
        """Σφ̃φ̃ᵀ over the selected union columns (scaled units)."""
        mu = self.mean[cols]
        return self.M2[np.ix_(cols, cols)] + self.count * np.outer(mu, mu)

    def reading_index(self, channel: int) -> int:
        """The index of channel `channel` in z."""
        return self.n_features + channel


def merge(
    a: NormalStats | PositionStats, b: NormalStats | PositionStats
) -> tuple[int, np.ndarray, np.ndarray]:
    """Count, mean and M2 of the union of two disjoint sample sets (Chan et al.)."""
    n = a.count + b.count
    delta = b.mean - a.mean
    mean = a.mean + delta * (b.count / n)
    M2 = a.M2 + b.M2 + np.outer(delta, delta) * (a.count * b.count / n)
    return n, mean, M2


def remove(total: NormalStats, held: NormalStats) -> NormalStats:
    """`total` without the samples of `held` (a subset of its parts): the inverse of
    `merge`, used for cross-validation folds. Raises ValueError if nothing is left."""
    n = total.count - held.count
    if n <= 0:
        raise ValueError("a fold holds out every sample")
    mean = (total.count * total.mean - held.count * held.mean) / n
    delta = held.mean - mean
    M2 = total.M2 - held.M2 - np.outer(delta, delta) * (held.count * n / total.count)
    names = {p.name for p in held.parts}
    parts = tuple(p for p in total.parts if p.name not in names)
    return NormalStats(n, mean, M2, total.n_features, total.feature_scale, parts)


def combine(
    parts: Sequence[PositionStats], n_features: int, feature_scale: np.ndarray
) -> NormalStats:
    """The moments of several positions together (pairwise merges, plan order)."""
    if not parts:
        raise ValueError("no positions to combine")
    acc = NormalStats(
        parts[0].count,
        parts[0].mean.copy(),
        parts[0].M2.copy(),
        n_features,
        feature_scale,
        (parts[0],),
    )
    for p in parts[1:]:
        n, mean, M2 = merge(acc, p)
        acc = NormalStats(n, mean, M2, n_features, feature_scale, acc.parts + (p,))
    return acc
