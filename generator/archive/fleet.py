"""Population statistics of one device type: each unit counted once, by its newest
calibration.

Per parameter: the mean and standard deviation (ddof = 1) of the population, and
for naming outliers the robust centre and scale, median and 1.4826·MAD (the MAD
scaled to σ for a normal population): an outlier inflates a plain standard
deviation and can hide itself, it barely moves the median and MAD. Rule: a unit
is an outlier in a parameter when |value − median| > 3 · 1.4826·MAD. At least
MIN_UNITS units are needed to judge.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from strapcal.archive.records import CalibrationRecord

MAD_TO_SIGMA = 1.482602218505602  # 1/Φ⁻¹(3/4)
THRESHOLD = 3.0
MIN_UNITS = 5


@dataclass(frozen=True)
class Outlier:
    """A unit far from its population in one parameter; `z` = (value − median)/scale."""

    serial: str
    channel: str
    name: str
    value: float
    z: float


@dataclass(frozen=True)
class Population:
    """One parameter over the fleet, in `unit`; `values` by `serials` order."""

    channel: str
    name: str
    unit: str
    serials: tuple[str, ...]
    values: tuple[float, ...]
    mean: float
    std: float
    median: float
    scale: float
    outliers: tuple[Outlier, ...]


def populations(latest: list[CalibrationRecord]) -> list[Population]:
    """The population of every parameter over the units in `latest` (one record
    per unit), in the parameter order of the first record."""
    if not latest:
        return []
    keys = list(dict.fromkeys((p.channel, p.name) for r in latest for p in r.parameters))
    out = []
    for channel, name in keys:
        serials, values, unit = [], [], ""
        for rec in latest:
            try:
                p = rec.parameter(channel, name)
            except KeyError:
                continue
            serials.append(rec.serial)
            values.append(p.value)
            unit = p.unit
        x = np.array(values)
        median = float(np.median(x))
        scale = MAD_TO_SIGMA * float(np.median(np.abs(x - median)))
        outliers: list[Outlier] = []
        if len(x) >= MIN_UNITS and scale > 0:
            z = (x - median) / scale
            outliers = [
                Outlier(s, channel, name, float(v), float(zi))
                for s, v, zi in zip(serials, x, z)
                if abs(zi) > THRESHOLD
            ]
        std = float(np.std(x, ddof=1)) if len(x) > 1 else 0.0
        out.append(
            Population(
                channel, name, unit, tuple(serials), tuple(values), float(np.mean(x)), std,
                median, scale, tuple(outliers),
            )
        )  # fmt: skip
    return out
