"""One position's time stamps against the device's sample grid, split at their steps.

A step of the stamps off the grid, d_i − median (d_i = Δs_i − b_nom·Δk_i), beyond what
the stamps' rounding allows (their resolution q_e, strapcal.fit.stamp_resolution) and
5σ_Δ (the steps' robust σ: jitter) is a late stamp (a step out and one back) or a step
of the logging clock: the position is cut there, and each stretch between cuts keeps
its own offset, so no step tilts the period (strapcal.fit.sample_clock). Where the
samples' numbers are not their records' order confirmed by the position's stamps
(a lost record), a step over a quarter period puts the sample number itself in doubt,
and two samples on one number are no grid: such a position keeps its stamps.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

SCREEN_SIGMAS = 5.0  # a stamp's step: off the grid's by > q_e + 5σ_Δ (module doc)
OFF_GRID = 0.25  # of b_nom: a step this far off the grid puts the sample number in doubt


@dataclass(frozen=True)
class Line:
    """One position's sums: n, k̄, s̄ over its stamps, S_kk, S_ks centred in each stretch."""

    n: int
    k_mean: float
    s_mean: float
    skk: float
    sks: float


@dataclass(frozen=True)
class Stretches:
    """One position's stamps against the grid: n, k̄, s̄ of all its stamps (its offset
    a_p = s̄ − b̂·k̄) and S_kk, S_ks within the stretches between its steps; its steps
    off the grid and the largest (s), for the warning (None: none)."""

    line: Line
    steps: tuple[int, float] | None = None


@dataclass(frozen=True)
class Deviations:
    """A position's steps off the grid `dev` (s, one per step, about their median) and
    their robust σ (s), which the stamps' resolution reads; `cut_sigma` their robust σ
    about their mean within half a period (s), which the screen cuts at as well
    (`stretches`). Under a tick the steps take two sizes (a 15.625 ms tick at 10 Hz: 6
    and 7 ticks) and the median is one of them: about it the σ was 0, a jitter's extra
    tick was cut in one direction and not in the other, and b̂ came out 1σ short at 3 ms
    jitter, 4σ at 5 ms. About their mean (the grid's: the device clock's drift) the σ
    is the tick's spread, and jitter's extra ticks stay in the fit."""

    dev: np.ndarray
    sigma: float
    cut_sigma: float = 0.0

    def screen(self, q: float, cut: bool = False) -> float:
        """The size (s) a step must exceed, at resolution `q` (s): to count beyond the
        resolution, or (`cut`) to be cut, where the steps' σ about their mean counts too."""
        sigma = max(self.sigma, self.cut_sigma) if cut else self.sigma
        return q * (1.0 + 1e-6) + SCREEN_SIGMAS * sigma


def line(k: np.ndarray, s: np.ndarray) -> Line:
    """The sums of stamps `s` (s) on sample numbers `k` as one stretch."""
    km, sm = float(k.mean()), float(s.mean())
    dk = k - km
    return Line(len(k), km, sm, float(dk @ dk), float(dk @ (s - sm)))


def deviations(
    k: np.ndarray, s: np.ndarray, nominal: float, confirmed: bool = False
) -> Deviations | str:
    """The steps of stamps `s` (s) off the grid of period `nominal` (s) at sample numbers
    `k`, or why the position keeps its stamps (module doc); `confirmed`: `k` is the
    records' order, which the stamps confirm, so no step shorter than the position
    puts it in doubt."""
    if (np.diff(k) <= 0).any():
        return "two samples fall on one sample number of the device's clock"
    d = np.diff(s) - nominal * np.diff(k)
    dev = d - np.median(d) if len(d) else d
    sigma = 1.4826 * float(np.median(np.abs(dev))) if len(d) else 0.0
    # In doubt: the sample number beyond a quarter period, unless the order confirms it;
    # a stamp off by more than the position's length is a corrupted time even then.
    limit = len(k) * nominal if confirmed else OFF_GRID * nominal
    if len(dev) and np.abs(dev).max() > limit:
        j = int(np.argmax(np.abs(dev)))  # the step into sample j + 2 (1-based)
        return (
            f"sample {j + 2}'s stamp steps {_span(abs(float(dev[j])))} off the device's "
            f"grid (limit {_span(limit)}, {'the position' if confirmed else 'a quarter period'})"
        )
    near = np.abs(dev) <= 0.5 * nominal
    about_mean = d - (float(d[near].mean()) if near.any() else 0.0)
    cut_sigma = 1.4826 * float(np.median(np.abs(about_mean))) if len(d) else 0.0
    return Deviations(dev, sigma, cut_sigma)


def _span(t: float) -> str:
    """A time `t` (s) for a message: ms below a second (a corrupted stamp may be 1e308)."""
    return f"{t:.3g} s" if t >= 1.0 else f"{1e3 * t:.3g} ms"


def stretches(k: np.ndarray, s: np.ndarray, dev: Deviations, q: float) -> Stretches:
    """The position's sums, cut at its steps beyond the screen at resolution `q` (s)."""
    whole = line(k, s)
    if len(k) < 3:
        return Stretches(whole)
    size = np.abs(dev.dev)
    cuts = np.flatnonzero(size > dev.screen(q, cut=True)) + 1
    if not cuts.size:
        return Stretches(whole)
    skk = sks = 0.0
    for a, b in zip(np.r_[0, cuts], np.r_[cuts, len(k)], strict=True):
        part = line(k[a:b], s[a:b])
        skk, sks = skk + part.skk, sks + part.sks
    return Stretches(replace(whole, skk=skk, sks=sks), (cuts.size, float(size[cuts - 1].max())))
