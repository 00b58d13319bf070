"""The simulator: raw files in the device's own format from a known truth.

The same kinematics and channel model as the calibration, evaluated at the
truth (true channel parameters, true stand errors), plus noise and the device's
quantisation, written by `strapcal.readers.writers` so the readers are exercised end to
end. Same seed, same bytes: every position and channel draws from its own
generator seeded by (seed, position index, channel index).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
from strapcal.atomic import write_bytes
from strapcal.errors import StrapcalError
from strapcal.fit.channels import uses_temperature
from strapcal.model.kinematics import inner_angle, input_vectors
from strapcal.readers import SIMULATED_MARKER
from strapcal.readers.writers import Faults, write_raw
from strapcal.service import Channel, Field, Position, ServiceFile
from strapcal.simulate.forward import true_reading
from strapcal.simulate.pc_stamps import stamp_rng
from strapcal.simulate.temperature_error import true_temperature
from strapcal.simulate.truth import ChannelNoise, Truth


def _rng(seed: int, position: Position, channel: int) -> np.random.Generator:
    return np.random.default_rng([seed, position.index, channel])


def physical_noise(
    noise: ChannelNoise, n: int, rate: float, rng: np.random.Generator
) -> np.ndarray:
    """(n,) noise of the physical quantity (SI): white (σ = N·√f_s per sample),
    Gauss–Markov bias instability and random walk."""
    dt = 1.0 / rate
    out = noise.white * np.sqrt(rate) * rng.standard_normal(n)
    if noise.bias_instability > 0.0:
        phi = np.exp(-dt / noise.correlation_time)
        drive = noise.bias_instability * np.sqrt(1.0 - phi * phi) * rng.standard_normal(n)
        drive[0] = noise.bias_instability * rng.standard_normal()
        from scipy.signal import lfilter  # scipy.signal (and scipy.stats) only when used

        out += lfilter([1.0], [1.0, -phi], drive)
    if noise.random_walk > 0.0:
        out += np.cumsum(noise.random_walk * np.sqrt(dt) * rng.standard_normal(n))
    return out


def _raw(values: np.ndarray, fld: Field) -> np.ndarray:
    """Physical SI values → the raw field value (inverse of raw·scale + offset)."""
    raw = (values - fld.offset) / fld.scale
    return np.rint(raw) if fld.type.startswith(("int", "uint")) else raw


def _readings(ch: Channel, n_phys: np.ndarray, ticks: np.ndarray) -> np.ndarray:
    """Quantise readings as the device does: whole LSB, or whole measurement ticks
    over the sample's time ticks."""
    if ch.reading == "lsb":
        return np.rint(n_phys)
    return np.rint(n_phys * ticks) / ticks


@dataclass(frozen=True)
class SimulatedPosition:
    """One position's simulated samples: `time` s as logged (the sample instant, or
    a PC's stamp of it: `Truth.stamps`), `table_angle` rad as the encoder
    logs it, `ticks` time ticks per sample, `readings` (n, C) as the device gives
    them (whole LSB or tick ratios) or unquantised, `temperature` K as the
    temperature field logs it (the true one plus the truth's reading error)."""

    time: np.ndarray
    table_angle: np.ndarray
    ticks: np.ndarray
    readings: np.ndarray
    temperature: np.ndarray


def simulate_readings(
    service: ServiceFile,
    truth: Truth,
    position: Position,
    seed: int,
    noise: bool = True,
    quantise: bool = True,
) -> SimulatedPosition:
    """The samples of `position` from the truth: model, noise, quantisation.

    `noise` False leaves the noise out, `quantise` False gives the exact readings
    (for checks of the fit against the truth's K; no device writes those).
    """
    rate = service.interface.sample_rate
    n = max(int(round(position.duration * rate)), 1)
    t = np.arange(n) / rate
    stamp = t  # the log's time: the exact grid, or a PC's stamps of the true instants
    if truth.stamps is not None:
        t, stamp = truth.stamps.draw(t, stamp_rng(seed, position.index))
    # The log's clock runs 1 + e times true time: the samples' true instants (e ≠ 0 only)
    t = t / (1.0 + truth.time_base_error) if truth.time_base_error else t
    # The device sits at its true temperature; what is read (the log, else the set
    # point) is off it by the truth's reading error (strapcal.simulate.temperature_error).
    temperature = np.full(n, true_temperature(service, truth, position))
    T = temperature if uses_temperature(service) else None
    errors = truth.stand_at(position.name)
    R = input_vectors(service.stand, position, t, None, T, errors=errors)
    tick_rng = np.random.default_rng([seed, position.index, 10_000])
    # The time-tick count of a sample jitters by a tick as the clocks beat.
    ticks = round(truth.clock / rate) + tick_rng.integers(-1, 2, n)
    channels = service.device.channels
    readings = np.empty((n, len(channels)))
    for c, (ch, true, spec) in enumerate(zip(channels, truth.channels, truth.noise)):
        n_phys = true_reading(
            ch.kind, true, R, convention=service.stand.gravity_convention, temperature=temperature
        )
        if noise:
            n_phys = n_phys + physical_noise(spec, n, rate, _rng(seed, position, c)) / true.beta
        readings[:, c] = _readings(ch, n_phys, ticks) if quantise else n_phys
    # The encoder logs the angle it sees: the true rotation less its own zero offset.
    logged = inner_angle(position, t, None, 1.0 + errors.chi, rate_error=errors.rate)
    read = temperature + truth.temperature_error_at(position.name)  # + 0.0: the same bytes
    return SimulatedPosition(stamp, logged, ticks, readings, read)


def simulate_position(
    service: ServiceFile, truth: Truth, position: Position, seed: int
) -> dict[str, np.ndarray]:
    """The raw value of every interface field for the samples of `position`."""
    sim = simulate_readings(service, truth, position, seed)
    counts = {
        ch.id: sim.readings[:, c] * (sim.ticks if ch.reading == "tick-ratio" else 1)
        for c, ch in enumerate(service.device.channels)
    }
    return _field_values(service, sim.time, sim.ticks, counts, sim.table_angle, sim.temperature)


def _field_values(
    service: ServiceFile,
    t: np.ndarray,
    ticks: np.ndarray,
    readings: dict[str, np.ndarray],
    logged: np.ndarray,
    temperature: np.ndarray,
) -> dict[str, np.ndarray]:
    fmt = service.interface.binary or service.interface.text
    assert fmt is not None
    modulo = getattr(fmt, "counter_modulo", 0) or 2**16
    n = t.shape[0]
    by_role = {
        "timestamp": lambda f: _raw(t, f),
        "table-angle": lambda f: _raw(logged, f),
        "temperature": lambda f: _raw(temperature, f),
        "time-ticks": lambda f: ticks.astype(float),
        "counter": lambda f: (np.arange(n) % modulo).astype(float),
    }
    out: dict[str, np.ndarray] = {}
    for f in service.interface.reading_fields():
        if f.role == "reading":
            assert f.channel is not None  # the loader requires a reading field's channel
            out[f.name] = np.rint(readings[f.channel])
        elif f.role in by_role:
            out[f.name] = by_role[f.role](f)
        else:
            out[f.name] = np.zeros(n)
    return out


def simulate(
    service: ServiceFile,
    truth: Truth,
    out_dir: str | Path,
    seed: int,
    faults: Faults | None = None,
    force: bool = False,
) -> list[Path]:
    """Write the raw files of the whole plan to `out_dir`; returns the files written.

    Refuses (StrapcalError) a folder that is not empty unless `force`: measured data
    there must not be replaced by simulated ones without a word. Writes the
    SIMULATED marker last, so the calibration records the data as simulated.
    """
    out = Path(out_dir)
    if out.exists() and (not out.is_dir() or (any(out.iterdir()) and not force)):
        raise StrapcalError(
            str(out),
            "",
            "is not an empty folder: simulate would write over the files there "
            "(measured data?); --force allows it",
        )
    values = {p.name: simulate_position(service, truth, p, seed) for p in service.plan.positions}
    files = write_raw(service.interface, service.plan, out, values, faults)
    write_bytes(
        out / SIMULATED_MARKER,
        f"SIMULATED by strapcal simulate, seed {seed}: these are not measured data.\n".encode(),
    )
    return files
