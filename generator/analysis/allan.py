"""Noise versus averaging time: overlapping Allan deviation and σ of the mean.

The paper's Fig. 1: for each channel, how the error of a position mean falls with
the averaging time; the error budget takes the median over positions at the
averaging time the service file names (paper: 50 s). Everything here works in
the units of the series given (LSB or tick ratio for readings); τ is in s.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from strapcal.errors import StrapcalError


def _octave_m(n: int) -> np.ndarray:
    """m = 1, 2, 4, … up to n/4 samples (at least m = 1)."""
    top = max(1, n // 4)
    return 2 ** np.arange(int(np.floor(np.log2(top))) + 1)


def _m_from_taus(taus: np.ndarray, rate: float) -> np.ndarray:
    """Averaging factors m = round(τ·f), unique, positive, sorted (allantools' rule)."""
    m = np.round(np.asarray(taus, dtype=float) * rate)
    return np.unique(m[m > 0]).astype(np.int64)


def _phase(y: np.ndarray) -> np.ndarray:
    """Integrated series S_k = Σ_{i<k} (y_i − ȳ), S_0 = 0 (in sample units).

    The mean is removed first so the cumulative sum keeps its precision when a
    large bias carries small fluctuations; it cancels in every difference below.
    """
    S = np.empty(y.shape[0] + 1)
    S[0] = 0.0
    np.cumsum(y - y.mean(), out=S[1:])
    return S


def _adev_from_phase(S: np.ndarray, m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """σ_A(m) and its number of terms from the integrated series S, NaN where < 2 terms."""
    n_phase = S.shape[0]
    adev = np.full(m.shape, np.nan)
    n_terms = np.maximum(n_phase - 2 * m, 0)
    for k, mk in enumerate(m):
        if n_terms[k] < 2:
            continue
        # second difference of the phase = m·(ȳ_next − ȳ_this) for adjacent m-blocks
        d = S[2 * mk :] - 2.0 * S[mk : n_phase - mk] + S[: n_phase - 2 * mk]
        adev[k] = np.sqrt(np.dot(d, d) / (2.0 * n_terms[k])) / mk
    return adev, n_terms


def overlapping_allan_deviation(
    y: np.ndarray,
    rate: float,
    taus: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Overlapping Allan deviation of a rate-like series (NIST SP 1065 eq. 11).

    `y` (N,) samples in any unit, `rate` the sample rate in Hz, `taus` averaging
    times in s (None: octave-spaced m = 1, 2, 4, … up to N/4 samples). Returns
    (taus in s, σ_A in the unit of y, number of terms) for the averaging times that
    have at least two terms; τ is rounded to whole samples as allantools does.
    O(N) per τ via the cumulative sum.
    """
    y = np.asarray(y, dtype=float)
    if y.ndim != 1 or y.shape[0] < 3:
        raise ValueError("overlapping_allan_deviation needs a 1-D series of at least 3 samples")
    m = _octave_m(y.shape[0]) if taus is None else _m_from_taus(taus, rate)
    adev, n_terms = _adev_from_phase(_phase(y), m)
    keep = np.isfinite(adev)
    return m[keep] / rate, adev[keep], n_terms[keep]


def _std_mean_at(y: np.ndarray, m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """σ of m-sample block means (ddof 1) and the block count, NaN where < 2 blocks."""
    S = _phase(y)
    sigma = np.full(m.shape, np.nan)
    blocks = y.shape[0] // m
    for k, mk in enumerate(m):
        if blocks[k] < 2:
            continue
        means = np.diff(S[: blocks[k] * mk + 1 : mk]) / mk  # block means of y − ȳ
        sigma[k] = np.std(means, ddof=1)
    return sigma, blocks


def std_of_mean(
    y: np.ndarray,
    rate: float,
    taus: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Standard deviation of the mean of non-overlapping blocks of length τ.

    `y` (N,) samples, `rate` Hz, `taus` s (None: the octave grid of
    `overlapping_allan_deviation`). Returns (taus in s, σ in the unit of y, number
    of blocks) for the τ with at least two whole blocks. For white noise this equals
    σ_A(τ) (canonical.md).
    """
    y = np.asarray(y, dtype=float)
    if y.ndim != 1 or y.shape[0] < 2:
        raise ValueError("std_of_mean needs a 1-D series of at least 2 samples")
    m = _octave_m(y.shape[0]) if taus is None else _m_from_taus(taus, rate)
    sigma, blocks = _std_mean_at(y, m)
    keep = np.isfinite(sigma)
    return m[keep] / rate, sigma[keep], blocks[keep]


def _loglog_at(taus: np.ndarray, values: np.ndarray, tau: float) -> tuple[float, bool]:
    """Value at `tau` interpolated in log-log; beyond the grid, a white-noise slope −1/2
    from the nearest valid point (returned flag True: extrapolated)."""
    ok = np.isfinite(values) & (values > 0)
    if not ok.any():
        return float("nan"), True
    t, v = np.log(taus[ok]), np.log(values[ok])
    x = np.log(tau)
    if t[0] <= x <= t[-1]:
        return float(np.exp(np.interp(x, t, v))), False
    edge = 0 if x < t[0] else -1
    return float(np.exp(v[edge] - 0.5 * (x - t[edge]))), True


@dataclass(frozen=True)
class NoiseCurve:
    """Noise versus averaging time, per channel, median over positions.

    `taus` (T,) s; `adev`, `std_mean` (T, C) in reading units, NaN where no position
    is long enough; `positions` (T,) how many positions gave a value at each τ.
    `averaging_time` s and the budget values at it, (C,): `adev_at`, `std_mean_at`;
    `extrapolated` (C,) True where that τ lay beyond the grid of the Allan curve.
    """

    taus: np.ndarray
    adev: np.ndarray
    std_mean: np.ndarray
    positions: np.ndarray
    averaging_time: float
    adev_at: np.ndarray
    std_mean_at: np.ndarray
    extrapolated: np.ndarray

    def at(self, tau: float, which: str = "adev") -> np.ndarray:
        """The median curve `which` ("adev" or "std_mean") at `tau` s, (C,), log-log."""
        curve = self.adev if which == "adev" else self.std_mean
        return np.array([_loglog_at(self.taus, curve[:, c], tau)[0] for c in range(curve.shape[1])])


def _position_curves(
    samples: np.ndarray,
    rate: float,
    m: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """Both curves of one position's (n, C) readings on the factors m, (T, C) each.

    All channels at once, one integrated series each (channel-major rows): every
    value is the one `_adev_from_phase` and `_std_mean_at` give for that channel
    alone (the same pairwise sums, the same dot product per row)."""
    T, (n, C) = m.shape[0], samples.shape
    adev, smean = np.full((T, C), np.nan), np.full((T, C), np.nan)
    if n < 3:
        return adev, smean
    Y = np.ascontiguousarray(samples.T)
    S = np.empty((C, n + 1))  # _phase of each channel
    S[:, 0] = 0.0
    np.cumsum(Y - Y.mean(axis=1, keepdims=True), axis=1, out=S[:, 1:])
    n_phase = n + 1
    n_terms = np.maximum(n_phase - 2 * m, 0)
    blocks = n // m
    for k, mk in enumerate(m):
        if n_terms[k] >= 2:  # Allan: second differences of the phase
            d = S[:, 2 * mk :] - 2.0 * S[:, mk : n_phase - mk] + S[:, : n_phase - 2 * mk]
            dots = np.array([np.dot(row, row) for row in d])
            adev[k] = np.sqrt(dots / (2.0 * n_terms[k])) / mk
        if blocks[k] >= 2:  # σ of the m-sample block means
            means = np.diff(S[:, : blocks[k] * mk + 1 : mk], axis=1) / mk
            smean[k] = np.std(means, axis=1, ddof=1)
    return adev, smean


def _nanmedian(stack: np.ndarray) -> np.ndarray:
    """Median over axis 0 ignoring NaN, NaN where every entry is NaN (no warning)."""
    out = np.full(stack.shape[1:], np.nan)
    has = np.isfinite(stack).any(axis=0)
    out[has] = np.nanmedian(stack[:, has], axis=0)
    return out


def noise_vs_averaging_time(
    positions: list[np.ndarray],
    rate: float,
    taus: np.ndarray | None = None,
    averaging_time: float = 50.0,
    source: str = "",
) -> NoiseCurve:
    """Per-channel median over positions of σ_A(τ) and σ of the mean(τ) (paper Fig. 1).

    `positions`: one (n_p, C) reading array per position (means removed inside, so
    static and dynamic positions both count); `rate` Hz; `taus` s (None: octave grid
    up to a quarter of the longest position); `averaging_time` s, the τ of the budget
    (service file, paper: 50 s), interpolated in log-log between grid points.
    """
    if not positions:
        raise StrapcalError(source, "noise analysis", "no positions with samples")
    if averaging_time < 1.0 / rate:
        raise StrapcalError(
            source,
            "model/averaging-time",
            f"averaging time {averaging_time} s is below one sample at {rate} Hz",
        )
    C = positions[0].shape[1]
    longest = max(p.shape[0] for p in positions)
    m = _octave_m(longest) if taus is None else _m_from_taus(taus, rate)
    stacks = [_position_curves(np.asarray(p, dtype=float), rate, m) for p in positions]
    adev = _nanmedian(np.stack([s[0] for s in stacks]))
    smean = _nanmedian(np.stack([s[1] for s in stacks]))
    counted = np.stack([np.isfinite(s[0][:, 0]) for s in stacks]).sum(axis=0)
    grid = m / rate
    at_a = [_loglog_at(grid, adev[:, c], averaging_time) for c in range(C)]
    at_s = [_loglog_at(grid, smean[:, c], averaging_time)[0] for c in range(C)]
    return NoiseCurve(
        taus=grid,
        adev=adev,
        std_mean=smean,
        positions=counted,
        averaging_time=float(averaging_time),
        adev_at=np.array([a[0] for a in at_a]),
        std_mean_at=np.array(at_s),
        extrapolated=np.array([a[1] for a in at_a]),
    )
