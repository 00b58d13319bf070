"""The accumulator's feature rows: exact input scales and products of columns.

Each input k is divided by a power of two s_k (exact in binary floating point), so
a feature φ_j is stored as φ̃_j = φ_j / Π s_k^e_jk; every feature of degree ≥ 2 is
built as its parent (one factor fewer) times one scaled input, one multiply per row.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
from strapcal.service.features import INPUTS, Feature


def power_of_two(x: float) -> float:
    """The smallest power of two ≥ |x| (1 for 0 or non-finite): an exact scale."""
    if not np.isfinite(x) or x == 0.0:
        return 1.0
    return float(2.0 ** np.ceil(np.log2(abs(x))))


def nominal_input_scale(g: float, max_rate: float, temperature: float = 1.0) -> tuple[float, ...]:
    """Input scales from nominal magnitudes: g (m/s²) for a, `max_rate` (rad/s)
    for ω, `temperature` (K) for T, each rounded up to a power of two."""
    sa, sw, sT = power_of_two(g), power_of_two(max_rate), power_of_two(temperature)
    return (sa, sa, sa, sw, sw, sw, sT)


def feature_scale(input_scale: tuple[float, ...], features: tuple[Feature, ...]) -> np.ndarray:
    """Per feature, Π s_k^e_k: φ_j = φ̃_j · scale[j] (SI units of φ_j) for inputs scaled by
    `input_scale` (a_x..w_z, T; SI). A fresh array each call."""
    return _feature_scale(input_scale, features).copy()


@lru_cache(maxsize=16)  # asked for ~1000 times a calibration (each canonical term)
def _feature_scale(input_scale: tuple[float, ...], features: tuple[Feature, ...]) -> np.ndarray:
    s = np.asarray(input_scale)
    return np.array([np.prod(s ** np.asarray(f.exponents)) for f in features])


def parent(f: Feature) -> tuple[Feature, int]:
    """f without one factor of its last input, and that input's index."""
    k = max(i for i, e in enumerate(f.exponents) if e)
    e = list(f.exponents)
    e[k] -= 1
    return Feature(tuple(e)), k


def unit(k: int) -> Feature:
    """The degree-1 monomial of input k."""
    e = [0] * len(INPUTS)
    e[k] = 1
    return Feature(tuple(e))


class FeaturePlan:
    """How to build the union features of a block from products of columns.

    Every feature of degree ≥ 2 is its parent (one factor fewer) times one scaled
    input, so each row costs one multiply over the block; parents missing from the
    union become auxiliary rows after the features and the readings.
    """

    def __init__(self, features: tuple[Feature, ...], n_channels: int) -> None:
        needed = set(features)
        for f in features:
            while f.degree >= 2:
                f, k = parent(f)
                needed.update((f, unit(k)))
        rows = {f: j for j, f in enumerate(features)}
        n_main = len(features) + n_channels
        for i, f in enumerate(sorted(needed - set(features))):
            rows[f] = n_main + i
        self.n_rows = n_main + len(needed) - len(features)
        self.inputs = [(k, rows[unit(k)]) for k in range(len(INPUTS)) if unit(k) in needed]
        self.ones = [rows[f] for f in features if f.degree == 0]
        self.steps: list[tuple[int, int, int]] = []  # (row, parent row, input row)
        for f in sorted((f for f in needed if f.degree >= 2), key=lambda f: f.degree):
            up, k = parent(f)
            self.steps.append((rows[f], rows[up], rows[unit(k)]))

    def build(self, Z: np.ndarray, R: np.ndarray, inv_scale: np.ndarray) -> None:
        """Fill the feature rows of Z (rows, b) with φ̃ of R (b, 7|8)."""
        for k, row in self.inputs:
            np.multiply(R[:, 1 + k], inv_scale[k], out=Z[row])
        for row in self.ones:
            Z[row] = 1.0
        for dst, up, inp in self.steps:
            np.multiply(Z[up], Z[inp], out=Z[dst])
