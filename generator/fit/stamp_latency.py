"""A turning position's measured stamp latency, against the latency the printed σ was
shown to hold for.

The PC stamp latency of a table log reaches the fit only through the turn's rate and
the samples left out: stamps off the rate's line (`turn_rate`) stay out of the slope,
bursts over the step limit are repaired and left out of the fit (`late_stamps`), and
the realised rate's ends are stamps on the line (`TurnLine.first`, `last`). Shown on
simulated bib, 100 runs (40 at 5 ms) of the varied truth with stand errors drawn, late
events on 2 % of the samples, bursts of up to 4, 1/3/5 ms mean latency
(`benchmarks/pc_stamps_coverage.py`): every parameter of both methods inside the
χ² band of spread/σ, |bias|/σ and the U coverage floor, the same runs on time moved by
at most 0.04σ (regression) and 0σ (canonical). Those were late stamps on the sample
grid: the ±q_t/2 jitter the benchmark added then was rounded away. Stamps of a PC
clock — jittered, rounded, on a device clock off the PC's (strapcal.simulate.pc_stamps)
— reach this module only where a position keeps its stamps: elsewhere the times are
the device's sample grid (`strapcal.fit.sample_clock`), on which no stamp is off the
line (bib, 1 ms / 0.5 ms / 50 ppm and 10 ms / 0 / 50 ppm: 0 of 69 600 turn samples
screened out over 5 runs each, where the screen took a third of every turn before).

**Rule.** Per turning position: the share of its samples whose stamps are off the
rate's line (repaired or screened out), and their mean lateness |e| (e the logged time
less the line's time at the logged angle, about the on-line stamps' median). Where the
share passes SHOWN_SHARE (the largest of any position of those runs), the run is
accepted with a warning naming the file, the position and both figures: its σ is not
shown to cover it. The lateness is named, not tested: a stamp later than the repair's
limit is repaired and left out, one under it is screened out of the rate, so how late
does not reach the σ (one stamp 50 ms late costs a sample); how many does (the screen's
median and the samples left). The shipped examples (on time) have no stamp off the line.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# The largest share of the 3 × 40 × 64 turning positions of the first 40 runs at 1, 3
# and 5 ms (13.3 / 15.8 / 18.3 % at most, 2.9 / 4.0 / 4.3 % on average; their mean
# lateness at most 6.0 / 14.3 / 23.0 ms), rounded up.
SHOWN_SHARE = 0.185  # of a turning position's samples off the rate's line


@dataclass
class TurnLine:
    """One turning position's stamps against its chunks' rate lines (`turn_line`): the
    first and last samples (t s, ψ rad) on a line, the ends of its realised rate
    (`collect`), which the canonical formulas divide by; and the counts of the module
    doc (samples, samples off the line, the sum of their lateness in s). The realised
    rate's ends were the first and last logged samples: a last stamp late by less than
    the repair's limit (3 quanta; bib, 1 ms mean latency) moved it by L/T (8e-5 for 1 ms
    over 12 s) and the canonical gyro β and δ_1 by up to 12σ
    (`benchmarks/pc_stamps_coverage.py`). On clean data the ends are the first and last
    samples, as before."""

    first: tuple[float, float] | None = None
    last: tuple[float, float] | None = None
    samples: int = 0
    off: int = 0
    lateness: float = 0.0

    def add(
        self, logged: np.ndarray, time: np.ndarray, angle: np.ndarray, on: np.ndarray, rate: float
    ) -> None:
        """One chunk's logged and repaired times (s), unwrapped angle (rad), the indices
        `on` of its samples on the rate's line and that line's rate (rad/s)."""
        self.samples += len(logged)
        if not on.size:
            return
        i, j = int(on[0]), int(on[-1])
        self.first = self.first or (float(time[i]), float(angle[i]))
        self.last = (float(time[j]), float(angle[j]))
        if on.size == len(logged) or not (np.isfinite(rate) and rate != 0.0):
            return
        e = logged - angle / rate
        off = np.ones(len(logged), dtype=bool)
        off[on] = False
        self.off += int(off.sum())
        self.lateness += float(np.abs(e[off] - np.median(e[on])).sum())

    def warning(self, source: str, position: str) -> str | None:
        """The warning (module doc) when the measured latency is beyond the shown, else
        None."""
        if not self.off or not self.samples:
            return None
        share, mean = self.off / self.samples, self.lateness / self.off
        if share <= SHOWN_SHARE:
            return None
        return (
            f"{source}: position {position}: {self.off} of {self.samples} time stamps "
            f"({100 * share:.3g} %) are off the table angle's line, {1e3 * mean:.3g} ms on "
            f"average: the printed σ was shown to hold for PC stamp latency up to "
            f"{100 * SHOWN_SHARE:g} % of a turn's stamps off (benchmarks/pc_stamps_coverage"
            f".py); beyond that it is not shown to "
            f"cover (a busy logging PC: log the table's own time stamps?)"
        )
