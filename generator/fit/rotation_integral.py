"""A rotation by a known angle without a logged table angle, in the integral form
(`collect`: the samples of such a position are held and added here at its end)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from strapcal.errors import StrapcalError
from strapcal.fit.accumulate import Accumulator
from strapcal.model.kinematics import input_vectors
from strapcal.service import Position, ServiceFile


def add_rotation(
    service: ServiceFile,
    pos: Position,
    held: list[tuple[np.ndarray, np.ndarray, np.ndarray | None]],
    acc: Accumulator,
) -> None:
    """A rotation by a known angle without a logged table angle, in the integral
    (Ferraris) form: the mean reading over the section against the mean input,
    Σ n_k/f_s over the section = K·∫R dt, where ∫ω dt carries the known angle
    whatever the rate profile. The section is n samples, T = n/f_s; the inputs are
    evaluated at the constant rate angle/T, whose integral is the known angle (the
    profile enters only the Earth rate's and gravity's turning parts, which average
    over the turn). The section and the plan's dwell must agree to 1.5 samples."""
    fs = service.interface.sample_rate
    n = sum(len(t) for t, _, _ in held)
    section = n / fs
    if abs(section - pos.duration) > 1.5 / fs:
        raise StrapcalError(
            service.path,
            f"line {pos.line}: position {pos.name}",
            f"the rotation's data section is {n} samples = {section:g} s at {fs:g} Hz but "
            f"the plan's dwell is {pos.duration:g} s: make the dwell the section's length",
        )
    turning = replace(pos, duration=section)
    for time, readings, T in held:
        acc.add(pos.name, input_vectors(service.stand, turning, time, None, T), readings)
    acc.integrate(pos.name, white_variance(np.concatenate([r for _, r, _ in held])))


def white_variance(readings: np.ndarray) -> np.ndarray:
    """σ² (C,) of the white noise of readings (n, C) whose signal changes smoothly
    (a turn's rate profile): third differences, Var(Δ³N) = 20·σ² for white noise,
    cancel a signal up to a quadratic in time; fewer than 4 samples give 0."""
    if readings.shape[0] < 4:
        return np.zeros(readings.shape[1])
    d3 = np.diff(readings, n=3, axis=0)
    return (d3**2).mean(axis=0) / 20.0
