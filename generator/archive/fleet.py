"""Population statistics of one device type: each unit counted once, by its newest
calibration.

Per parameter: the mean and standard deviation (ddof = 1) of the whole
population, and for naming outliers a robust centre and scale that an outlier
cannot inflate to hide itself: start from the median and 1.4826·MAD, then
iterate the mean and standard deviation of the units within 3 scales (3σ
clipping, the standard deviation divided by 0.98658, its expectation for a
normal population truncated at ±3σ) until the inlier set stops changing.
Rule: a unit is an outlier in a parameter when |value − centre| > 3·scale.
With a normal population 0.27 % of unit-parameters pass that rule by chance;
the report prints how many to expect. At least MIN_UNITS units are needed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from strapcal.archive.records import CalibrationRecord

MAD_TO_SIGMA = 1.482602218505602  # 1/Φ⁻¹(3/4)
THRESHOLD = 3.0
TRUNCATED_SD = 0.98658  # sd of N(0,1) truncated to ±3: sqrt(1 − 6φ(3)/(2Φ(3) − 1))
CHANCE = 0.0026998  # P(|z| > 3) for a normal population
MIN_UNITS = 5
_ITERATIONS = 20


@dataclass(frozen=True)
class Outlier:
    """A unit far from its population in one parameter; `z` = (value − centre)/scale."""

    serial: str
    channel: str
    name: str
    value: float
    z: float


@dataclass(frozen=True)
class Population:
    """One parameter over the fleet, in `unit`; `values` in `serials` order;
    `centre` and `scale` the clipped estimates the outliers are judged by."""

    channel: str
    name: str
    unit: str
    serials: tuple[str, ...]
    values: tuple[float, ...]
    mean: float
    std: float
    centre: float
    scale: float
    outliers: tuple[Outlier, ...]


def robust_centre_scale(x: np.ndarray) -> tuple[float, float]:
    """Centre and scale of `x` by 3σ clipping from the median and MAD (see module)."""
    centre = float(np.median(x))
    scale = MAD_TO_SIGMA * float(np.median(np.abs(x - centre)))
    inliers = None
    for _ in range(_ITERATIONS):
        if scale <= 0:
            break
        keep = np.abs(x - centre) <= THRESHOLD * scale
        if inliers is not None and np.array_equal(keep, inliers):
            break
        inliers = keep
        if keep.sum() < 2:
            break
        centre = float(np.mean(x[keep]))
        scale = float(np.std(x[keep], ddof=1)) / TRUNCATED_SD
    return centre, scale


def populations(latest: list[CalibrationRecord]) -> list[Population]:
    """The population of every parameter over the units in `latest` (one record
    per unit), in the parameter order of the records."""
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
        centre, scale = robust_centre_scale(x)
        outliers: list[Outlier] = []
        if len(x) >= MIN_UNITS and scale > 0:
            z = (x - centre) / scale
            outliers = [
                Outlier(s, channel, name, float(v), float(zi))
                for s, v, zi in zip(serials, x, z)
                if abs(zi) > THRESHOLD
            ]
        std = float(np.std(x, ddof=1)) if len(x) > 1 else 0.0
        out.append(
            Population(
                channel, name, unit, tuple(serials), tuple(values), float(np.mean(x)), std,
                centre, scale, tuple(outliers),
            )
        )  # fmt: skip
    return out


def expected_by_chance(pops: list[Population]) -> float:
    """How many unit-parameters a normal population would flag by chance."""
    return CHANCE * sum(len(p.values) for p in pops if len(p.values) >= MIN_UNITS)
