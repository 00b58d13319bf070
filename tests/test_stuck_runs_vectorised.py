"""`Runs.add` (strapcal.fit.stuck) takes all channels at once (issue 16: it was 4 % of a
calibration's CPU as a per-channel loop). Its state after any feed must equal, to the
bit, that of the per-channel loop it replaced (kept here as the reference): the same
Σ(Δn)², grid step, longest run, its start, time and value, and the run carried over a
chunk boundary; NaN, ±inf and the skipped limit values included."""

from __future__ import annotations

import math

import numpy as np
import pytest
from strapcal.fit import stuck


class _LoopRuns(stuck.Runs):
    """The per-channel loop of cbc0ff2 (its np.diff under collect's errstate)."""

    def add(self, readings: np.ndarray, time: np.ndarray) -> None:
        n = readings.shape[0]
        if n == 0:
            return
        for c in range(self.channels):
            x = readings[:, c]
            with np.errstate(all="ignore"):  # as collect runs it
                d = np.diff(x) if self._last is None else np.diff(np.r_[self._last[c], x])
                self.diff_sq[c] += float((d**2).sum())
                moved = np.abs(d[d != 0])
            if moved.size:
                self.step[c] = min(self.step[c], float(moved.min()))
            cut = np.flatnonzero(x[1:] != x[:-1]) + 1
            starts = np.r_[0, cut]
            lens = np.diff(np.r_[starts, n])
            first, first_t = self.n + starts, time[starts].astype(float)
            if self._last is not None and x[0] == self._last[c]:
                lens[0] += self._cur[c]
                first[0], first_t[0] = self._cur_start[c], self._cur_time[c]
            counted = np.where(np.isin(x[starts], self.skip[c]), 0, lens)
            k = int(np.argmax(counted))
            if counted[k] > self.length[c]:
                self.length[c], self.start[c] = counted[k], first[k]
                self.start_time[c], self.value[c] = first_t[k], x[starts[k]]
            self._cur[c], self._cur_start[c], self._cur_time[c] = lens[-1], first[-1], first_t[-1]
        self._last = readings[-1].copy()
        self.n += n


STATE = ("n", "length", "start", "start_time", "value", "diff_sq", "step")
STATE += ("_cur", "_cur_start", "_cur_time", "_last")


def _same(a: stuck.Runs, b: stuck.Runs) -> None:
    for name in STATE:
        x, y = np.asarray(getattr(a, name)), np.asarray(getattr(b, name))
        assert x.dtype.kind == y.dtype.kind and x.shape == y.shape, name
        nan = np.isnan(x) if x.dtype.kind == "f" else np.zeros(x.shape, bool)
        assert np.array_equal(nan, np.isnan(y) if y.dtype.kind == "f" else nan), name
        # To the bit (the sign of zero too) where not NaN; a NaN's sign bit is the
        # FPU's choice and means nothing here (σ NaN: no test).
        assert x[~nan].tobytes() == y[~nan].tobytes(), name


def _readings(rng: np.random.Generator, n: int, wild: bool) -> np.ndarray:
    """Quantised noise with stuck stretches, a channel at its limit, and (wild) NaN/inf."""
    x = np.round(rng.normal(0.0, 1.5, (n, 4)) + np.array([0.0, 3.0, -7.0, 100.0]))
    for c in range(4):
        a = int(rng.integers(0, n))
        x[a : a + int(rng.integers(1, 40)), c] = x[a, c]
    x[rng.random(n) < 0.05, 2] = 32767.0  # the field's limit: runs not counted
    x[:, 3] *= 0.1  # a non-integer grid
    if wild:
        for value in (math.nan, math.inf, -math.inf, -0.0):
            x[rng.random((n, 4)) < 0.02] = value
    return x


@pytest.mark.parametrize("seed", range(12))
def test_runs_add_equals_the_channel_loop(seed: int) -> None:
    rng = np.random.default_rng(seed)
    wild = seed % 3 == 0
    total = int(rng.integers(1, 900))
    x = _readings(rng, total, wild)
    t = 0.01 * np.arange(total) + 3.0
    skip = [(math.nan, math.nan), (-32768.0, 32767.0), (-32768.0, 32767.0), (math.nan, math.nan)]
    new, old = stuck.Runs(skip), _LoopRuns(skip)
    cuts = np.sort(rng.integers(0, total, int(rng.integers(0, 8))))
    for part_x, part_t in zip(np.split(x, cuts), np.split(t, cuts)):
        new.add(part_x, part_t)
        old.add(part_x, part_t)
        _same(new, old)
    assert new.n == total


def test_runs_add_single_samples_and_whole_stuck() -> None:
    skip = [(math.nan, math.nan)] * 3
    new, old = stuck.Runs(skip), _LoopRuns(skip)
    x = np.array([[1.0, 2.0, 5.0]] * 30 + [[1.0, 3.0, math.nan]] * 5)
    for k in range(len(x)):  # one sample a chunk: every run crosses a boundary
        new.add(x[k : k + 1], np.array([0.1 * k]))
        old.add(x[k : k + 1], np.array([0.1 * k]))
        _same(new, old)
    assert new.length.tolist() == [35, 30, 30]
