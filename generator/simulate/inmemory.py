"""An in-memory calibration run: simulated samples straight into the one streaming pass.

No raw files: `simulate_readings` gives each position's samples as the device would
record them, they are wrapped in the readers' own containers (`ServiceRawData`,
`PositionSamples`, `SampleChunk`) and handed to `strapcal.fit.collect.collect` and
`strapcal.fit.channels.fit_channels` — the very functions
`strapcal.analysis.pipeline.calibrate` runs on data read from disk. So a Monte Carlo
run or a test exercises the real chain, minus parsing. What a reader would add is
reproduced here: the logged table angle, timestamp and temperature are rounded to
their field's resolution (an integer field of scale s holds whole multiples of s),
and only the fields the interface has are given (no table angle where the device logs none).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator, Sequence
from typing import NamedTuple

import numpy as np
from strapcal.fit.channels import ChannelFit, ChannelSpec, fit_channels, specs_from_service
from strapcal.fit.collect import Collected, collect
from strapcal.fit.tick_steps import with_tick_steps
from strapcal.model.kinematics import StandErrors
from strapcal.readers import ServiceRawData
from strapcal.readers.samples import PositionSamples, Quality, SampleChunk
from strapcal.service import Field, Position, ServiceFile
from strapcal.simulate.files import SimulatedPosition, simulate_readings
from strapcal.simulate.truth import ChannelNoise, Truth


class InMemoryRun(NamedTuple):
    """One simulated calibration: `fits` per channel (device order), `means` position
    name → (C,) mean reading (reading units), `realised_rate` position → rad/s from the
    logged table angle (turning positions of devices that log it), `collected` all the
    pass gathered (accumulator, static series for the noise analysis)."""

    fits: list[ChannelFit]
    means: dict[str, np.ndarray]
    realised_rate: dict[str, float]
    collected: Collected


def _field(service: ServiceFile, role: str) -> Field | None:
    found = [f for f in service.interface.reading_fields() if f.role == role]
    return found[0] if found else None


def as_logged(values: np.ndarray, fld: Field | None, quantise: bool) -> np.ndarray | None:
    """What a reader decodes from field `fld` for physical `values` (SI): None if the
    interface has no such field; an integer field rounds to whole steps of its scale."""
    if fld is None:
        return None
    if not quantise or not fld.type.startswith(("int", "uint")):
        return np.asarray(values, dtype=float)
    return np.rint((values - fld.offset) / fld.scale) * fld.scale + fld.offset


def _chunk(service: ServiceFile, sim: SimulatedPosition, quantise: bool) -> SampleChunk:
    stamp = _field(service, "timestamp")
    time = sim.time if stamp is None else as_logged(sim.time, stamp, quantise)
    assert time is not None
    ticks = [c.reading == "tick-ratio" for c in service.device.channels]
    step = float(np.mean(1.0 / sim.ticks)) if quantise else 0.0  # one tick over the time ticks
    return SampleChunk(
        readings=sim.readings,
        time=time - time[0],
        table_angle=as_logged(sim.table_angle, _field(service, "table-angle"), quantise),
        temperature=as_logged(sim.temperature, _field(service, "temperature"), quantise),
        tick_step=np.where(ticks, step, np.nan) if any(ticks) else None,
    )


def _position_samples(
    service: ServiceFile, truth: Truth, position: Position, seed: int, noise: bool, quantise: bool
) -> PositionSamples:
    n = max(int(round(position.duration * service.interface.sample_rate)), 1)
    quality = Quality(position.name, source="in-memory simulation", frames=n, samples_kept=n)

    def chunks() -> Iterator[SampleChunk]:
        # Simulated on demand, like a reader re-reading its file: nothing is kept.
        sim = simulate_readings(service, truth, position, seed, noise, quantise)
        yield _chunk(service, sim, quantise)

    return PositionSamples(position.name, quality, chunks)


def simulated_raw(
    service: ServiceFile, truth: Truth, seed: int, *, noise: bool = True, quantise: bool = True
) -> ServiceRawData:
    """The run's samples as a reader would deliver them (no files, no hashes).
    Same seed, same samples as `strapcal.simulate.files.simulate` writes."""
    return ServiceRawData(
        directory="",
        file_sha256={},
        limits=service.interface.quality,
        positions=[
            _position_samples(service, truth, p, seed, noise, quantise)
            for p in service.plan.positions
        ],
    )


def fit_in_memory(
    service: ServiceFile,
    truth: Truth,
    seed: int,
    *,
    noise: bool = True,
    quantise: bool = True,
    stand_errors: StandErrors | None = None,
    specs: Sequence[ChannelSpec] | None = None,
) -> InMemoryRun:
    """Simulate the plan from `truth` and calibrate it as the pipeline does.

    `noise` / `quantise` False leave the truth's noise / the device's rounding out;
    `stand_errors` replaces the truth file's stand errors (SI, rate relative);
    `specs` (device order) replaces the service file's model settings, e.g. to fix
    the degree. Raises StrapcalError as the pipeline would (e.g. a rank-deficient plan).
    """
    if stand_errors is not None:
        truth = dataclasses.replace(truth, stand=stand_errors)
    specs = list(specs) if specs is not None else specs_from_service(service)
    raw = simulated_raw(service, truth, seed, noise=noise, quantise=quantise)
    data = collect(service, raw, specs, quiet=True)
    specs = with_tick_steps(specs, data)
    static = [p.name for p in service.plan.positions if p.kind == "static"]
    fits = fit_channels(data.accumulator, specs, service.model.cv_folds, service.path, static)
    return InMemoryRun(fits, data.means, data.realised_rate, data)


def white_noise_only(truth: Truth) -> Truth:
    """`truth` with each channel's noise reduced to its white part (no bias
    instability, no random walk): the noise σ²(XᵀX)⁻¹ alone assumes."""
    return dataclasses.replace(truth, noise=tuple(ChannelNoise(white=n.white) for n in truth.noise))


def without_bias_instability(service: ServiceFile) -> ServiceFile:
    """`service` whose channels declare no bias instability: the fit then reports
    the white-noise covariance alone (to pair with `white_noise_only`)."""
    chans = tuple(dataclasses.replace(c, bias_instability=0.0) for c in service.device.channels)
    return dataclasses.replace(service, device=dataclasses.replace(service.device, channels=chans))


def fixed_degree(specs: Sequence[ChannelSpec], degrees: Sequence[int]) -> list[ChannelSpec]:
    """`specs` with each channel's degree fixed (cross-validation then only scores
    degrees up to it)."""
    return [dataclasses.replace(s, degree=d, max_degree=d) for s, d in zip(specs, degrees)]
