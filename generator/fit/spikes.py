"""Corrupted single readings before the fit: a bit flip or an extreme value that a
frame check cannot see (text has no checksum; a CRC may be recomputed).

Within one chunk of a position every channel's reading is, to far better than its
noise, an affine function of the position's own inputs (1, a, ω of the nominal
input vectors R at each sample, eq. 2-4): whatever the true K row is, a linear
fit of the readings on R over the chunk leaves noise, drift and the small
nonlinear terms. A reading that departs from that fit by more than `LIMIT`
robust standard deviations (1.4826 × the median absolute deviation, never less
than one reading unit for LSB channels) is corrupt; one such reading refuses the
position. Clean noise (Gaussian, drift, random walk) stays far below: its largest
sample in 10⁶ is about 5 σ.
"""

from __future__ import annotations

import numpy as np
from strapcal.errors import StrapcalError

LIMIT = 15.0  # robust σ
_MIN_SAMPLES = 16  # a shorter chunk has too few samples for a robust spread


def check_spikes(
    readings: np.ndarray,
    R: np.ndarray,
    time: np.ndarray,
    lsb: np.ndarray,
    channels: list[str],
    source: str,
    position: str,
) -> None:
    """Raise StrapcalError if a reading of (n, C) `readings` departs from the chunk's
    affine fit on the inputs `R` (n, 7+) by more than LIMIT robust σ. `lsb` (C,)
    is the floor of σ per channel (1 for LSB channels, 0 for tick ratios), `time`
    (n,) s names the sample."""
    n = readings.shape[0]
    if n < _MIN_SAMPLES:
        return
    X = R[:, :7]
    if not (np.isfinite(X).all() and np.isfinite(readings).all()):
        return  # non-finite inputs: `collect` names the position after its pass
    scale = np.maximum(np.abs(X).max(axis=0), 1e-300)
    with np.errstate(all="ignore"):
        coef, *_ = np.linalg.lstsq(X / scale, readings, rcond=1e-10)
        resid = readings - (X / scale) @ coef
    med = np.median(resid, axis=0)
    sigma = 1.4826 * np.median(np.abs(resid - med), axis=0)
    floor = np.maximum(lsb, 1e-12 * np.abs(readings).max(axis=0))
    sigma = np.maximum(sigma, floor)
    z = np.abs(resid - med) / sigma
    if not np.all(z <= LIMIT):  # NaN counts as a spike too
        z = np.where(np.isfinite(z), z, np.inf)
        i, c = np.unravel_index(int(np.argmax(z)), z.shape)
        count = int((z > LIMIT).sum())
        raise StrapcalError(
            source,
            f"position {position}",
            f"{count} reading(s) depart from the position's own trend by more than "
            f"{LIMIT:g} robust σ: channel {channels[c]} reads {float(readings[i, c])!r} at "
            f"t = {float(time[i]):.6g} s, {float(z[i, c]):.3g} σ from the trend "
            "(a corrupted sample: a bit flip or an extreme value?)",
        )
