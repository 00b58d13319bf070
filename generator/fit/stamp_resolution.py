"""The resolution the log's time stamps really have, which may be coarser than their field.

A PC often writes a coarser clock into a finer field: an OS tick of 10 or 15.625 ms into
a millisecond column. Its rounding then moves a stamp's step off the sample grid by a
whole tick, not by under one field quantum q_t, and the sample clock's step screen
(strapcal.fit.sample_clock) took every such flip for a late stamp or a clock step: it
split the positions there and fitted the period within the stretches, where the flips
that carry the clock's drift are gone. Measured on simulated bib, a 50 ppm device
clock, no jitter: a 4 or 10 ms tick in the 1 ms field gave b̂ = b_nom exactly with
δb/b ~1e-17 (gyro β 27σ off, one warning saying no step reached a rate); a 15.625 ms
tick gave b̂ 6 % short (β 282σ off).

**Rule.** The stamps' resolution q_e is the largest of

* q_t, the field's quantum;
* g·q_t, g the greatest common divisor, in field quanta, of every step's deviation off
  the sample grid (|Δs − b_nom·Δk − median| of strapcal.fit.sample_clock, the nonzero
  ones), where at least two positions have such steps: a tick that is a whole number
  of quanta (2, 4, 10 ms in a millisecond field) moves every step by whole ticks,
  which late stamps, jitter and a drifting device clock at the field's resolution do
  not (one event's size alone is no resolution);
* where more than PERVASIVE of all the run's steps are off the grid by more than the
  screen allows (late stamps and clock steps are events: the latency benchmarks held
  2 % of the samples late, in bursts), the median of those steps' sizes plus q_t (the
  tick's own rounding into the field): a tick that is no whole number of quanta
  (15.625 ms into a millisecond field: steps of 15 or 16 ms off a 100 ms grid).

Steps up to q_e are then its rounding, fitted with the period, and the cluster-robust
σ of b̂ holds what they leave; larger steps still split their position. A false q_e
(late stamps that happen to share a divisor) only leaves those steps in the fit, where
the σ sees them; a missed one removed the drift the period rests on.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

# Above this share of all steps, steps beyond the screen are the stamps' own rounding,
# not events (module doc)
PERVASIVE = 0.10


@dataclass
class StampResolution:
    """The run's stamp resolution (module doc), gathered position by position: `q_t` the
    field's quantum (s; 0 for a floating field, where only the pervasive rule applies)."""

    q_t: float
    divisor: int = 0  # gcd of the steps' deviations in quanta so far (0: none seen)
    positions: int = 0  # positions with a nonzero deviation
    steps: int = 0
    sizes: list[float] = field(default_factory=list)  # |steps| beyond the screen, s

    def add(self, dev: np.ndarray, screen: float) -> bool:
        """One position's steps off the grid `dev` (s) and the screen (s) at the
        field's quantum that a late stamp or a clock step exceeds; whether any does."""
        size = np.abs(dev)
        beyond = size[size > screen]
        self.steps += len(dev)
        self.sizes.extend(float(x) for x in beyond)
        if self.q_t > 0.0:
            quanta = np.rint(size / self.q_t)
            quanta = quanta[(quanta > 0) & (quanta < 2.0**52)].astype(np.int64)
            if quanta.size:
                self.positions += 1
                self.divisor = math.gcd(self.divisor, int(np.gcd.reduce(quanta)))
        return bool(beyond.size)

    def value(self) -> float:
        """q_e (s): the resolution the stamps have (module doc), ≥ q_t."""
        out = self.q_t * (self.divisor if self.positions >= 2 else 1)
        if self.steps and len(self.sizes) > PERVASIVE * self.steps:
            out = max(out, float(np.median(self.sizes)) + self.q_t)
        return out
