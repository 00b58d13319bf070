"""What the nominal channel model makes of a position's mean readings, and how far off
it may be: the shared ground of `strapcal.fit.plausibility` and
`strapcal.fit.unit_mixup`.

With the nominal model (eq. 7: e·u = μ + β·n, e the nominal sensing axis of α_X, α_Z;
μ, β the nominal bias and scale) a channel's mean reading n̄ over a position gives the
mean input along its axis, to be held against e·ū, ū the mean nominal input vector of
the position's samples (gravity in body axes, body rate). The allowance ℓ is what the
nominal model can explain: 10 % of |ū| (scale and misalignment far beyond any
tolerance) plus the channel's bias tolerance, plus 2 % of g or of the plan's largest
rate as a floor.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from strapcal.service import Channel, ServiceFile

SLICE = {"accelerometer": slice(1, 4), "gyro": slice(4, 7)}  # of an input vector R
RELATIVE = 0.10  # of |input|: nominal scale and axes are far better than this
FLOOR = 0.02  # of the kind's full input (g, or the plan's largest rate)
UNIT = {"accelerometer": "m/s^2", "gyro": "rad/s"}


def sensing_axis(ch: Channel) -> np.ndarray:
    """The nominal unit sensing axis e of a channel from α_X, α_Z (eq. 7):
    e = [cos α_Z, −sin α_Z cos α_X, sin α_Z sin α_X]."""
    sz = np.sin(ch.alpha_z)
    return np.array([np.cos(ch.alpha_z), -sz * np.cos(ch.alpha_x), sz * np.sin(ch.alpha_x)])


def _bias_tolerance(ch: Channel) -> float:
    return next((t.limit for t in ch.tolerances if t.parameter == "mu"), 0.0)


@dataclass(frozen=True)
class Nominal:
    """The nominal model of one kind's channels (device indices `idx`)."""

    kind: str
    idx: list[int]
    E: np.ndarray  # (k, 3) sensing axes
    mu: np.ndarray  # (k,) bias, SI
    beta: np.ndarray  # (k,) scale, SI per reading unit
    slack: np.ndarray  # (k,) bias tolerance + floor, SI

    def sensed(self, means: np.ndarray) -> np.ndarray:
        """μ + β·n̄ (SI) of a position's mean readings (C,) (reading units)."""
        return self.mu + self.beta * np.asarray(means)[self.idx]  # eq. 7

    def input(self, mean_input: np.ndarray) -> np.ndarray:
        """The kind's part ū (3,) of a mean input vector R (SI)."""
        return np.asarray(mean_input)[SLICE[self.kind]]

    def limit(self, u: np.ndarray) -> np.ndarray:
        """The allowance ℓ (k,) (SI) at the input ū (module doc)."""
        return self.slack + RELATIVE * float(np.linalg.norm(u))


def nominal(service: ServiceFile, kind: str) -> Nominal | None:
    """The nominal model of the device's channels of `kind`; None if it has none."""
    chans = service.device.channels
    idx = [i for i, c in enumerate(chans) if c.kind == kind]
    if not idx:
        return None
    full = {
        "accelerometer": service.stand.g,
        "gyro": max([abs(p.rate) for p in service.plan.positions] + [service.stand.earth_rate]),
    }[kind]
    return Nominal(
        kind,
        idx,
        np.array([sensing_axis(chans[i]) for i in idx]),
        np.array([chans[i].bias for i in idx]),
        np.array([chans[i].scale for i in idx]),
        np.array([_bias_tolerance(chans[i]) for i in idx]) + FLOOR * full,
    )
