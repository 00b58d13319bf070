"""A turning position's rate from its logged angle and time, robust to late stamps.

The rate that reaches the fit's gyro inputs is the least-squares slope of the logged
table angle against the logged time over a chunk (`collect`). A PC's stamp latency that
the step check lets pass (below its limit, 3 quanta: `angle_steps`) still tilts that
slope: on simulated bib runs with 2 % of the stamps late by 0.5 ms on average (bursts of
up to four), the gyro coefficients moved by up to 52σ against the same runs stamped on
time, and by 84σ at 3 ms with the bursts repaired (`benchmarks/pc_stamps.py --fit`, 6
runs each; the slope taken on the true times, 0.06σ: the slope is the path).

**Rule.** Fit the line; a sample whose time lies off it by more than the rounding allows
(e = t − t̂(ψ), |e − median e| > q_t/2 + q_ψ/(2|ω̂|) + 5·σ_e, σ_e the robust σ of e) has
a stamp that is off: refit without those samples (twice at most, never below half the
samples). Clean data (every stamp within its rounding) lose no sample, so their slope
is the plain least-squares slope, bit for bit; a symmetric jitter loses samples on both
sides alike (no bias).

**The first residuals** are taken about a robust rate, not the least-squares slope:
the median of the slopes between the samples i and i + n/2 (each from two
stamps only, so a late stamp spoils a few of them; the median takes none). About the
tilted least-squares slope, e carries a trend of (δω/ω)·T/2 that swells σ_e: on
simulated bib at 1 ms mean latency (`benchmarks/pc_stamps_coverage.py`), a turn with
eleven stamps 1–2 ms late kept nine of them (σ_e 0.15 ms, limit 1.26 ms), its rate
2.2e-5 off and G1 τ 0.76σ off against the same run on time.
"""

from __future__ import annotations

import numpy as np

PASSES = 2


def _ls(t: np.ndarray, angle: np.ndarray) -> float:
    dt = t - t.mean()
    return float(dt @ (angle - angle.mean()) / (dt @ dt))


def _median_slope(t: np.ndarray, angle: np.ndarray) -> float:
    """The median slope (rad/s) between samples i and i + n/2 (module doc); NaN when no
    such pair has a positive time step."""
    h = max(len(t) // 2, 1)
    dt = t[h:] - t[:-h]
    ok = dt > 0.0
    if not ok.any():
        return float("nan")
    return float(np.median((angle[h:] - angle[:-h])[ok] / dt[ok]))


def turn_rate(t: np.ndarray, angle: np.ndarray, q_psi: float, q_t: float) -> float:
    """The rate (rad/s) of a logged angle (rad) over logged times (s), the raw field
    resolutions q_psi (rad) and q_t (s) (0 for a floating field): module doc."""
    return turn_line(t, angle, q_psi, q_t)[0]


def turn_line(
    t: np.ndarray, angle: np.ndarray, q_psi: float, q_t: float
) -> tuple[float, np.ndarray]:
    """`turn_rate` (rad/s) and the mask of the samples on its line (those its slope
    takes): the realised rate's ends are chosen among them (`collect`)."""
    rate = _ls(t, angle)
    start = _median_slope(t, angle)
    about = start if np.isfinite(start) and start * rate > 0.0 else rate
    keep = np.ones(len(t), dtype=bool)
    for _ in range(PASSES):
        if not (np.isfinite(rate) and rate != 0.0):
            return rate, keep
        e = t - (angle - angle[keep].mean()) / about
        e = e - np.median(e[keep])
        sigma = 1.4826 * float(np.median(np.abs(e[keep])))
        limit = 0.5 * q_t + 0.5 * q_psi / abs(about) + 5.0 * sigma
        now = np.abs(e) <= limit
        if (now == keep).all() or now.sum() < max(3, len(t) // 2):
            return rate, keep
        keep = now
        rate = about = _ls(t[keep], angle[keep])
    return rate, keep


def realised_rate(
    first: tuple[float, float] | None, last: tuple[float, float] | None
) -> float | None:
    """(ψ_last − ψ_first)/(t_last − t_first) (rad/s) between two (t s, ψ rad) samples;
    None without two distinct times."""
    if first is None or last is None or last[0] <= first[0]:
        return None
    return (last[1] - first[1]) / (last[0] - first[0])
