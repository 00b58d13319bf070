"""Results file: the device's sample clock the turns' times were put on.

Present where the data's time stamps are not a uniform grid (a PC's stamps: rounded,
jittered, on a device clock off the PC's; strapcal.fit.sample_clock): every logged
turn's rate is then the logged angle's slope over the sample number divided by the
period fitted over the whole run, and that period's relative σ is a common error of
every such rate (the `rate` part of every σ, in place of the stand's rate accuracy).
"""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class SampleClock:
    """The fitted sample period `period` (s) against `nominal_period` (1/f_s, s), its
    relative 1σ `relative_sigma` (cluster-robust over the positions), the number of
    positions fitted, and the positions that kept their own stamps (a stamp a quarter
    period off its line, or two samples on one sample number: warned)."""

    period: float
    nominal_period: float
    relative_sigma: float
    positions: int
    kept_stamps: tuple[str, ...] = ()
    # (Σu²)²/Σu⁴ of the positions' scores about b̂: how many positions relative_sigma
    # effectively rests on (∞: every score 0); below 10 the run is warned
    effective_positions: float = math.inf
    # s: the stamps' resolution where coarser than their field's (a PC's tick), else None
    stamp_resolution: float | None = None
