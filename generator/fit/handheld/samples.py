"""The data of a hand-held run: static means with their white noise, and each
turn's samples.

A hand-held static position is not perfectly still: its mean up direction is the
one of its mean attitude. So a turn is integrated from the mean attitude of the
static before it to the mean attitude of the one after: the turn's own samples,
plus the static samples weighted by how much of the mean attitude they lie beyond
(first order in the static's small motion): sample i of n of the static before
by (i + 1)/n, of the static after by (n − 1 − i)/n. The weights scale each
sample's interval dt.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from strapcal.errors import StrapcalError
from strapcal.fit.stuck import Runs, check_stuck, field_limits
from strapcal.readers import ServiceRawData
from strapcal.readers.samples import Quality
from strapcal.service import ServiceFile


@dataclass(frozen=True)
class Static:
    """One static position: mean reading of every channel (reading units, device
    order) over `n` samples, and Σ(Δn)² and the count of first differences."""

    name: str
    n: int
    mean: np.ndarray
    diff_sq: np.ndarray
    diff_n: int
    readings: np.ndarray  # (n, C)
    dt: np.ndarray  # (n,) s


@dataclass(frozen=True)
class Turn:
    """One turn: the readings (n, C) integrated and each sample's (weighted) interval
    dt (s), from static `before` to static `after` (indices into
    `HandheldData.statics`); `samples` the turn's own count."""

    name: str
    readings: np.ndarray
    dt: np.ndarray
    before: int
    after: int
    samples: int


@dataclass(frozen=True)
class HandheldData:
    """A hand-held run: statics and turns in plan order, quality per position."""

    statics: tuple[Static, ...]
    turns: tuple[Turn, ...]
    quality: tuple[Quality, ...]

    def white_sigma(self) -> np.ndarray:
        """White-noise σ per sample of every channel (reading units), pooled over the
        static positions' first differences: √(Σ(Δn)² / (2·Σ(n − 1)))."""
        sq = sum(s.diff_sq for s in self.statics)
        count = sum(s.diff_n for s in self.statics)
        return np.sqrt(np.asarray(sq) / (2.0 * max(count, 1)))


def _dt(time: np.ndarray, fs: float) -> np.ndarray:
    """Each sample's interval: the time to the next sample (the last one the
    median step), or 1/fs without timestamps."""
    if time.shape[0] < 2:
        return np.full(time.shape, 1.0 / fs)
    step = np.diff(time)
    return np.append(step, np.median(step))


def gather(service: ServiceFile, raw: ServiceRawData) -> HandheldData:
    """Read every position of a hand-held plan once (quality checked as it goes)."""
    fs = service.interface.sample_rate
    statics: list[Static] = []
    turns: list[Turn] = []
    quality = []
    index = {p.name: p for p in service.plan.positions}
    pending: list[tuple[str, np.ndarray, np.ndarray]] = []
    skip, runs = field_limits(service), {}
    for samples in raw.positions:
        chunk = samples.load()
        raw.check(samples.quality)
        quality.append(samples.quality)
        pos = index[samples.position]
        N = np.asarray(chunk.readings, dtype=float)
        if N.shape[0] < 2:
            raise StrapcalError(
                samples.quality.source or service.path,
                f"position {pos.name}",
                f"{N.shape[0]} samples: a position needs at least 2",
            )
        dt = _dt(np.asarray(chunk.time, dtype=float), fs)
        runs[pos.name] = Runs(skip)
        runs[pos.name].add(N, np.asarray(chunk.time, dtype=float))
        if pos.kind == "static":
            d = np.diff(N, axis=0)
            statics.append(
                Static(pos.name, N.shape[0], N.mean(axis=0), (d**2).sum(axis=0), d.shape[0], N, dt)
            )
            for name, R, turn_dt in pending:
                turns.append(_turn(name, R, turn_dt, statics[-2], statics[-1], len(statics)))
            pending = []
        else:
            pending.append((pos.name, N, dt))
    sources = {q.position: q.source or service.path for q in quality}
    check_stuck(service, runs, sources, {s.name for s in statics})
    return HandheldData(tuple(statics), tuple(turns), tuple(quality))


def _turn(name: str, N: np.ndarray, dt: np.ndarray, before: Static, after: Static, count: int):
    """The turn from the mean attitude of `before` to that of `after` (module doc)."""
    i0, i1 = np.arange(before.n), np.arange(after.n)
    w0, w1 = (i0 + 1) / before.n, (after.n - 1 - i1) / after.n
    return Turn(
        name,
        np.vstack([before.readings, N, after.readings]),
        np.concatenate([before.dt * w0, dt, after.dt * w1]),
        count - 2,
        count - 1,
        N.shape[0],
    )
