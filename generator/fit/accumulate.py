"""Streaming sufficient statistics of the regression N = K·φ(R) + δN (eq. 5, 18).

One pass over all samples of all positions keeps, per position, the count, the
mean and the centred co-moment matrix of z = [φ̃(R), N] (φ̃: the union feature set,
column-scaled) and the sum of squared first differences of N. Memory is
O(positions × (features + channels)²), independent of the number of samples.

Why centred moments rather than raw sums Σφφᵀ, ΣφNᵀ, ΣN²: readings carry large
offsets and signals (10⁶ LSB against 1 LSB of noise), and ΣN² − 2KᵀΣφN + KᵀΣφφᵀK
would cancel away every digit of the residual. Chunks are merged with the pairwise
update of Chan, Golub & LeVeque (1979), which is exact in exact arithmetic and loses
no digits to the offset (strapcal.fit.moments); the raw scaled sums are recovered as
M2 + n·z̄z̄ᵀ.

Column scaling: each input k is divided by a power of two s_k (exact in binary
floating point), so a feature φ_j is stored as φ̃_j = φ_j / Π s_k^e_jk
(strapcal.fit.feature_plan).

Three passes give the same moments at different costs per sample. A chunk or block
whose input vectors are all one (a static position) has constant features: only
its readings' moments need a pass (Σφφᵀ = n·φφᵀ). A block whose inputs vary takes
the shifted pass (strapcal.fit.shifted_block): monomials of the centred inputs that
vary, the features' moments from theirs by the binomial theorem. The general pass
(every feature built and centred per sample) is their reference (`reference=True`).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from strapcal.errors import StrapcalError
from strapcal.fit.chunk_checks import all_finite, is_constant
from strapcal.fit.feature_plan import FeaturePlan, feature_scale, nominal_input_scale, power_of_two
from strapcal.fit.moments import NormalStats, PositionStats, combine
from strapcal.fit.readings_block import ReadingsBlock, boundary_differences, row_dots
from strapcal.fit.shifted_block import ShiftedPlan
from strapcal.service.features import INPUTS, Feature

# A set of samples' count, mean and centred co-moment, to be merged.
_Moments = tuple[int, np.ndarray, np.ndarray]

__all__ = ["BLOCK", "Accumulator", "nominal_input_scale", "power_of_two"]

BLOCK = 8192  # samples per inner block: z (≈100 rows) stays in cache
STATIC_BLOCK = BLOCK  # a static position's block: its C readings (in cache)


class Accumulator:
    """Streaming sufficient statistics of the union feature set, per position.

    `features`: the union of all channels' features at their maximum degree;
    `n_channels`: the columns of N. `input_scale` (7 values, SI: a_x..w_z, T) divides
    each input before the products; None takes it from the first chunk (the largest
    |a|, |ω|, |T| seen, rounded up to a power of two). Use `nominal_input_scale`
    when the first chunk is not representative (e.g. a static position first).
    `reference`: every chunk through the general per-block pass (features built
    and centred per sample), the check of the fast passes; the same moments.
    """

    def __init__(
        self,
        features: Sequence[Feature],
        n_channels: int,
        input_scale: Sequence[float] | None = None,
        reference: bool = False,
    ) -> None:
        self.features: tuple[Feature, ...] = tuple(features)
        if not self.features or len(set(self.features)) != len(self.features):
            raise ValueError("the union feature set must be non-empty and unique")
        self.n_channels = int(n_channels)
        self._plan = FeaturePlan(self.features, self.n_channels)
        self._shifted = ShiftedPlan(self.features, self.n_channels)
        self._m = len(self.features) + self.n_channels
        self._needs_T = any(f.exponents[6] for f in self.features)
        self._scale = None if input_scale is None else self._check_scale(input_scale)
        self._reference = bool(reference)
        self._parts: dict[str, PositionStats] = {}
        self._Z = np.empty((max(self._plan.n_rows, self._shifted.n_rows), BLOCK))
        self._W = np.empty((self._m, BLOCK))
        self._ones = np.ones(BLOCK)
        self._D = np.empty(self.n_channels * BLOCK)
        self._readings = ReadingsBlock(self.n_channels, STATIC_BLOCK)

    @staticmethod
    def _check_scale(scale: Sequence[float]) -> np.ndarray:
        s = np.asarray(scale, dtype=float)
        if s.shape != (len(INPUTS),) or not np.all(np.isfinite(s)) or np.any(s <= 0):
            raise ValueError(f"input_scale needs {len(INPUTS)} positive values")
        return s

    @property
    def input_scale(self) -> tuple[float, ...]:
        """The scale of each input (a_x..w_z, T; SI), fixed at the first chunk."""
        if self._scale is None:
            raise ValueError("no samples yet: the input scale is not fixed")
        return tuple(float(x) for x in self._scale)

    @property
    def feature_scale(self) -> np.ndarray:
        """Per union feature: φ_j = φ̃_j · feature_scale[j] (SI units of φ_j)."""
        return feature_scale(self.input_scale, self.features)

    @property
    def positions(self) -> tuple[str, ...]:
        """Position names in the order they were first added."""
        return tuple(self._parts)

    def position(self, name: str) -> PositionStats:
        """The statistics of position `name` (KeyError if it has no samples)."""
        return self._parts[name]

    def columns(self, features: Sequence[Feature]) -> np.ndarray:
        """Indices of `features` in the union; ValueError if one is missing."""
        index = {f: j for j, f in enumerate(self.features)}
        missing = [f.name for f in features if f not in index]
        if missing:
            raise ValueError(f"features not in the union set: {', '.join(missing)}")
        return np.array([index[f] for f in features], dtype=int)

    @property
    def n_samples(self) -> int:
        """Samples added so far, over all positions."""
        return sum(p.count for p in self._parts.values())

    def add(self, position: str, R: np.ndarray, N: np.ndarray) -> None:
        """Add consecutive samples of `position`: R (n, 7|8) input vectors (SI, leading
        1), N (n, C) readings (reading units). Chunks of a position arrive in order."""
        R = np.asarray(R, dtype=float)
        N = np.asarray(N, dtype=float)
        self._check_shapes(R, N)
        if R.shape[0] == 0:
            return
        # A static position: one input vector (a NaN in R compares unequal).
        constant = not self._reference and is_constant(R)
        if constant or self._reference:  # the shifted pass checks its own blocks
            self._check_finite(position, R[:1] if constant else R, None if constant else N)
        scale = self._scale_from(R) if self._scale is None else self._scale
        if constant:
            moments, dd = self._constant_blocks(position, scale, R[0], N)
        elif not self._reference:
            moments, dd = self._moving_blocks(position, scale, R, N)
        # Nothing is kept from a chunk until every one of its blocks is checked.
        self._scale = scale
        part = self._parts.get(position)
        if part is None:
            m = self._m
            part = self._parts[position] = PositionStats(
                position, 0, np.zeros(m), np.zeros((m, m)), np.zeros(self.n_channels)
            )
        if self._reference:
            for start in range(0, R.shape[0], BLOCK):
                self._add_block(part, R[start : start + BLOCK], N[start : start + BLOCK])
            return
        for b, mean, M2 in moments:
            self._merge(part, b, mean, M2)
        self._add_sample_differences(part, N, N.shape[0] - 1, dd)

    def _moving_blocks(
        self, position: str, scale: np.ndarray, R: np.ndarray, N: np.ndarray
    ) -> tuple[list[_Moments], np.ndarray]:
        """The moments of a chunk whose input vectors vary, unmerged, and its Σ(ΔN)²:
        the shifted pass over its blocks, but the readings-only pass for a block of
        one input vector (a dwell)."""
        moments: list[_Moments] = []
        starts = range(0, R.shape[0], BLOCK)
        dd = boundary_differences(N, BLOCK)
        moving = []
        for start in starts:
            Rb = R[start : start + BLOCK]
            if is_constant(Rb):  # a dwell within a moving chunk: exact, like the chunk's
                self._check_finite(position, Rb[:1], None)
                m, d = self._constant_blocks(position, scale, Rb[0], N[start : start + BLOCK])
                moments += m
                dd += d
            else:
                moving.append(start)
        if moving:
            count, mean, M2, d, finite = self._shifted.chunk(
                self._Z, R, N, moving, BLOCK, 1.0 / scale, self._ones
            )
            if not finite:  # a NaN or ±inf, or finite values whose moments overflow
                self._check_finite(position, R, N)
            moments.append((count, mean, M2))
            dd += d
        return moments, dd

    def _check_shapes(self, R: np.ndarray, N: np.ndarray) -> None:
        width = 8 if self._needs_T else 7
        if R.ndim != 2 or R.shape[1] not in (7, 8) or R.shape[1] < width:
            raise ValueError(f"R must be (n, {width}) or wider, got {R.shape}")
        if N.shape != (R.shape[0], self.n_channels):
            raise ValueError(f"N must be ({R.shape[0]}, {self.n_channels}), got {N.shape}")

    @staticmethod
    def _check_finite(position: str, R: np.ndarray, N: np.ndarray | None) -> None:
        if not (all_finite(R) and (N is None or all_finite(N))):
            raise StrapcalError(
                "", f"position {position}", "non-finite input vector or reading among the samples"
            )

    @staticmethod
    def _scale_from(R: np.ndarray) -> np.ndarray:
        X = np.abs(R[:, 1:])
        top = [X[:, 0:3].max(), X[:, 3:6].max(), X[:, 6].max() if X.shape[1] > 6 else 1.0]
        sa, sw, sT = (power_of_two(float(t)) for t in top)
        return np.array([sa, sa, sa, sw, sw, sw, sT])

    def _add_block(self, part: PositionStats, R: np.ndarray, N: np.ndarray) -> None:
        assert self._scale is not None  # add() sets it before the first block
        b = R.shape[0]
        Z = self._Z[:, :b]
        self._plan.build(Z, R, 1.0 / self._scale)
        p = len(self.features)
        Nt = Z[p : self._m]
        Nt[:] = N.T
        # First differences cancel slow drift, so Σ(ΔN)²/2 estimates the white noise.
        d = self._D[: Nt.size - Nt.shape[0]].reshape(Nt.shape[0], b - 1)
        np.subtract(Nt[:, 1:], Nt[:, :-1], out=d)
        self._add_sample_differences(part, N, b - 1, row_dots(d))
        Zm = Z[: self._m]
        mean = (Zm @ self._ones[:b]) / b
        W = self._W[:, :b]
        np.subtract(Zm, mean[:, None], out=W)
        self._merge(part, b, mean, W @ W.T)

    @staticmethod
    def _add_sample_differences(
        part: PositionStats, N: np.ndarray, n_new: int, dd: np.ndarray
    ) -> None:
        """Fold Σ(ΔN)² `dd` over the `n_new` differences within the readings N (b, C)
        and the step from the position's previous sample into the position."""
        if part.last is not None:
            part.diff_sq += (N[0] - part.last) ** 2
            part.n_diff += 1
        part.diff_sq += dd
        part.n_diff += n_new
        part.last = N[-1].copy()

    def _constant_blocks(
        self, position: str, scale: np.ndarray, r: np.ndarray, N: np.ndarray
    ) -> tuple[list[_Moments], np.ndarray]:
        """Samples N that share one input vector r: φ̃ is constant, so its centred
        moments and its co-moments with N vanish (Σφφᵀ = n·φφᵀ); only the readings'
        mean, co-moment and first differences need a pass, block by block, each
        centred on its mean (two passes). Raises unless every reading is finite."""
        p, m = len(self.features), self._m
        Z = np.empty((self._plan.n_rows, 1))
        self._plan.build(Z, r[None, :], 1.0 / scale)
        moments = []
        dd = boundary_differences(N, STATIC_BLOCK)
        for start in range(0, N.shape[0], STATIC_BLOCK):
            Nb = N[start : start + STATIC_BLOCK]
            mu, M2_N, d = self._readings.moments(Nb)
            self._check_finite(position, mu, None)
            mean = np.empty(m)
            mean[:p] = Z[:p, 0]
            mean[p:] = mu
            M2 = np.zeros((m, m))
            M2[p:, p:] = M2_N
            moments.append((Nb.shape[0], mean, M2))
            dd += d
        return moments, dd

    @staticmethod
    def _merge(part: PositionStats, b: int, mean: np.ndarray, M2: np.ndarray) -> None:
        """Fold b samples' mean and centred co-moment into the position's."""
        if part.count == 0:
            part.count, part.mean, part.M2 = b, mean, M2
            return
        n = part.count + b
        delta = mean - part.mean
        part.M2 += M2
        part.M2 += np.outer(delta, delta) * (part.count * b / n)  # Chan et al.
        part.mean += delta * (b / n)
        part.count = n

    def integrate(self, position: str, white: np.ndarray) -> None:
        """Keep only the section mean of `position` (the integral formulation of a
        rotation by a known angle): its features enter through their means over the
        section, so the rate profile within it does not. Its readings' scatter about
        their mean (which holds the profile) is replaced by its white-noise part,
        (n − 1)·σ² per channel, `white` (C,) = σ² in reading units², so the residual
        variance and its n − 1 degrees of freedom stay consistent; the first-difference
        sums are set to the same σ²."""
        part = self._parts[position]
        p = len(self.features)
        white = np.asarray(white, dtype=float)
        part.M2[:] = 0.0
        part.M2[p:, p:] = np.diag(white * max(part.count - 1, 0))
        part.diff_sq = 2.0 * white * part.n_diff

    def stats(self, position_subset: Sequence[str] | None = None) -> NormalStats:
        """The moments summed over `position_subset` (names; None: every position)."""
        names = self.positions if position_subset is None else tuple(position_subset)
        unknown = [n for n in names if n not in self._parts]
        if unknown:
            raise ValueError(f"positions without samples: {', '.join(unknown)}")
        return combine([self._parts[n] for n in names], len(self.features), self.feature_scale)
