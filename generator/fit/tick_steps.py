"""The quantisation step of tick-ratio channels, from the data (issue 11).

A tick-ratio reading is n = M/T, M the whole measurement ticks counted over the
sample and T its time ticks: one step of M moves n by 1/T (times the reading
field's scale). So the effective LSB of such a channel is Δ = mean(s_M/T) over
the samples (`strapcal.readers.decode`), and the quantisation floor Δ/√12 of the
noise model (`strapcal.fit.channels.quantisation_offset`) uses it, as an LSB
channel's uses one count. The time ticks jitter by a tick or so, which moves the
rounding error from sample to sample: noise-free readings show Δ²/12 in their first
differences, yet their mean over a dwell keeps an offset of the few rounding errors
of those few tick counts. So only the noise beyond that Δ²/12 counts as dither
(conservative: the offset left is Δ/√12 at most, ≈ Δ/6 for three tick counts).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence

import numpy as np
from strapcal.fit.channels import ChannelSpec
from strapcal.fit.collect import Collected


def with_tick_steps(specs: Sequence[ChannelSpec], data: Collected) -> list[ChannelSpec]:
    """`specs` (device order) with each tick-ratio channel's resolution the mean
    reading step the pass saw (reading units); other channels, and a run without
    tick-ratio channels or without quantised readings, unchanged."""
    if data.tick_step is None:
        return list(specs)
    out = []
    for spec, step in zip(specs, data.tick_step):
        ok = np.isfinite(step) and step > 0.0 and spec.resolution == 0.0
        # Noise-free readings already show Δ²/12 in their first differences (the
        # jitter of the time ticks moves the rounding error): not a dither.
        out.append(
            dataclasses.replace(spec, resolution=float(step), rounding_variance=step**2 / 12.0)
            if ok
            else spec
        )
    return out
