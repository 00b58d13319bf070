"""The samples' numbers k on the device's sample clock, from a position's time stamps.

Step by step, k_i = k_{i−1} + rint(Δs_i/b_nom): a dropped sample jumps by 2
(strapcal.fit.sample_clock). Where a step is off the grid by half a period or more
(jitter, a tick near the period, a late stamp) that count goes wrong; the records'
order numbers the samples instead where the position's stamps confirm it
(`in_order`).
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np
from strapcal.readers.samples import SampleChunk

# Stamps in each block whose medians confirm the records' order (`in_order`)
ORDER_BLOCK = 16


@dataclass
class Steps:
    """k of each stamp, chunk after chunk (module doc): the last stamp and its k."""

    nominal: float
    last: float | None = None
    k: int = -1

    def next(self, s: np.ndarray) -> np.ndarray:
        """k (int64) of the stamps s (s) following the ones seen."""
        prev = s[0] - self.nominal if self.last is None else self.last
        steps = np.rint(np.diff(s, prepend=prev) / self.nominal).astype(np.int64)
        k = self.k + np.cumsum(steps)
        self.last, self.k = float(s[-1]), int(k[-1])
        return k


def stamps(chunks: Iterable[SampleChunk], nominal: float) -> tuple[np.ndarray, np.ndarray]:
    """(k, s): the step-by-step k and the stamps (s) of a position's `chunks`, at the
    nominal period `nominal` (s)."""
    steps, ks, ss = Steps(nominal), [], []
    for chunk in chunks:
        if len(chunk):
            ks.append(steps.next(chunk.time))
            ss.append(chunk.time)
    if not ks:
        return np.zeros(0, np.int64), np.zeros(0)
    return np.concatenate(ks), np.concatenate(ss)


def in_order(s: np.ndarray, nominal: float) -> bool:
    """Whether the records' order numbers the samples of stamps `s` (s): the stamps less
    `nominal` (s) times the order have medians over consecutive blocks of ORDER_BLOCK
    samples (the last block takes the rest) that step by under half a period, where a
    lost record steps them by a whole one. Jitter or a tick near half a period
    miscounts single steps (two stamp errors each, and a step over a quarter period was
    the sample number in doubt); a block's median holds a tick up to a period, and the
    device clock's offset from the PC's moves neighbouring blocks by ~1e-4 of a period
    (50 ppm over a 2-minute static moves its end by 6 ms, more than half a 100 Hz
    period: the ends alone would not do)."""
    n = len(s)
    if n < 2:
        return False
    m = max(1, min(ORDER_BLOCK, n // 2))
    blocks = n // m
    with np.errstate(all="ignore"):
        r = s - nominal * np.arange(n)
        med = np.median(r[: (blocks - 1) * m].reshape(blocks - 1, m), axis=1)
        med = np.r_[med, np.median(r[(blocks - 1) * m :])]
        return bool(np.all(np.abs(np.diff(med)) < 0.5 * nominal))
