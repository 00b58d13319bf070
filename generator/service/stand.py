"""The stand (rate table and site) and the test plan, SI-valued."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Literal

from strapcal.service.temperature_accuracy import TemperatureAccuracy

PositionKind = Literal["static", "dynamic", "rotation", "turn"]
PlanKind = Literal["table", "hand-held"]


@dataclass(frozen=True)
class AxisRotation:
    """One elementary passive rotation of the table sequence: about body axis
    `axis` (1, 2, 3) by `sign` times table angle `angle` ("I", "M" or "O")."""

    axis: int
    angle: Literal["I", "M", "O"]
    sign: int = 1


DEFAULT_SEQUENCE = (AxisRotation(1, "O"), AxisRotation(2, "M"), AxisRotation(1, "I"))


@dataclass(frozen=True)
class StandParameters:
    """One number per stand parameter of eq. (12), SI (`rate` relative to Ω_c):
    g, Earth rate, table rate, latitude, the three table angles, χ."""

    g: float = 0.0
    earth_rate: float = 0.0
    rate: float = 0.0
    latitude: float = 0.0
    psi_i: float = 0.0
    psi_m: float = 0.0
    psi_o: float = 0.0
    chi: float = 0.0


@dataclass(frozen=True)
class StandAccuracy(StandParameters):
    """1σ accuracy of every stand parameter (SI; `rate` relative to Ω_c)."""


@dataclass(frozen=True)
class Stand:
    """The rate table and the site. `sequence` gives M = R(seq[0])·R(seq[1])·R(seq[2]).

    `gravity_convention`: "gravity" makes the accelerometric input at rest
    g·[-1, 0, 0] (the paper); "specific-force" makes it +g up.
    `lever_arm` is the sensing point relative to the rotation centre, body axes, m.
    """

    name: str
    latitude: float
    g: float
    earth_rate: float
    lever_arm: tuple[float, float, float] = (0.0, 0.0, 0.0)
    sequence: tuple[AxisRotation, ...] = DEFAULT_SEQUENCE
    gravity_convention: Literal["gravity", "specific-force"] = "gravity"
    accuracy: StandAccuracy = field(default_factory=StandAccuracy)
    # How the accuracies act: "common", "per-position" or "both" (strapcal.service.stand_model)
    error_model: str = "both"
    # Common offsets estimated with K in the regression (STAND_PARAMETERS spelling;
    # strapcal.service.stand_model.ESTIMABLE), () for none
    estimate: tuple[str, ...] = ()
    # 1σ of the temperature the fit reads (strapcal.service.temperature_accuracy)
    temperature_accuracy: TemperatureAccuracy = field(default_factory=TemperatureAccuracy)
    # Relative 1σ rate error of the clock the data's times are counted in (<time-base-
    # accuracy>; 0: exact): where the table angle is logged, of every turn's rate
    time_base_accuracy: float = 0.0
    # Not from the service file: the relative 1σ of every logged turn's rate where the
    # data's time stamps were put on the device's sample clock (strapcal.fit.sample_clock),
    # set by the pipeline (strapcal.analysis.plan_design.with_clock); 0 otherwise.
    clock_rate: float = 0.0
    # …and the degrees of freedom of that σ (strapcal.fit.sample_clock.SampleClock.dof):
    # it is a Type A estimate from the positions' stamps, not a stated accuracy
    clock_dof: float = math.inf


@dataclass(frozen=True)
class Position:
    """One table position of the plan (1-based `index`, unique `name`).

    static: the table holds (psi_i, psi_m, psi_o). dynamic: the inner axis turns
    about the local vertical at `rate` (rad/s, signed) from psi_i. rotation: the
    inner axis turns by `total_angle` (rad, signed) during the dwell. turn (hand-held
    plans): a rotation of unknown angle from the static position before to the one after.
    `duration` is the dwell in s; `temperature` the set temperature in K or None.
    """

    index: int
    name: str
    kind: PositionKind
    psi_i: float
    psi_m: float
    psi_o: float
    duration: float
    rate: float = 0.0
    total_angle: float = 0.0
    temperature: float | None = None
    line: int = 0


@dataclass(frozen=True)
class Plan:
    """The test plan: positions in the order the stand runs them."""

    positions: tuple[Position, ...]
    settle_time: float = 0.0  # s between positions, for the stand program
    # "hand-held": faces of unknown heading, turns of unknown angle (strapcal.fit.handheld)
    kind: PlanKind = "table"
    placement_error: float = 0.0  # rad, 1σ of a hand placement about its nominal face

    def position(self, name: str) -> Position:
        """The position called `name`; KeyError if there is none."""
        for p in self.positions:
            if p.name == name:
                return p
        raise KeyError(name)


InputName = Literal["a", "w", "T"]
