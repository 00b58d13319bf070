"""The error of the temperature the fit reads, in the simulation.

A run's reading error (strapcal.service.temperature_accuracy) is the truth's
`temperature_error` (common to the run) plus `position_temperature_error` (each
position's own), K, read − true. Where the interface logs the temperature, the
device sits at the truth's temperature and the log reads it plus the error; where
it logs none, the fit reads the plan's set temperature, so the device sits at the
set temperature less the error. Either way the fit reads true + error.
"""

from __future__ import annotations

import dataclasses

import numpy as np
from strapcal.service import Position, ServiceFile
from strapcal.simulate.truth import Truth


def logs_temperature(service: ServiceFile) -> bool:
    """Whether the raw data carries a temperature field."""
    iface = service.interface
    if iface.binary is None and iface.text is None:
        return False  # an interface under construction (tests): nothing logged
    return any(f.role == "temperature" for f in iface.reading_fields())


def true_temperature(service: ServiceFile, truth: Truth, position: Position) -> float:
    """The device's true temperature at `position`, K (module doc)."""
    T = truth.temperature_at(position)
    return T if logs_temperature(service) else T - truth.temperature_error_at(position.name)


def draw_temperature_errors(
    service: ServiceFile, seq: int | np.random.SeedSequence
) -> tuple[float, dict[str, float]]:
    """One draw of the temperature-reading error under the service file's accuracy
    and split: the run's common offset N(0, f_c·σ²) and each plan position's own
    N(0, f_i·σ²), K ((0, {}) where the accuracy is 0: nothing is drawn)."""
    acc = service.stand.temperature_accuracy
    if acc.sigma == 0.0:
        return 0.0, {}
    sc, si = acc.parts()
    z = np.random.default_rng(seq).standard_normal(1 + len(service.plan.positions))
    own = {p.name: float(si * z[1 + k]) for k, p in enumerate(service.plan.positions)}
    return float(sc * z[0]), own


def with_temperature_errors(truth: Truth, draw: tuple[float, dict[str, float]]) -> Truth:
    """`truth` with the reading errors `draw` (of `draw_temperature_errors`)."""
    common, own = draw
    return dataclasses.replace(truth, temperature_error=common, position_temperature_error=own)


def temperature_seed(seq: np.random.SeedSequence) -> np.random.SeedSequence:
    """The seed of a run's temperature-reading draw beside its stand draw `seq`: a
    stream of its own, so the stand draws stay those of a run without it."""
    return np.random.SeedSequence(seq.entropy, spawn_key=(*seq.spawn_key, 9_001))
