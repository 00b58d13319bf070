"""The one streaming pass over the raw data that every analysis shares.

Each chunk is read once: its input vectors R go with its readings N into the
regression's accumulator, and the same pass keeps what the canonical method and
the noise analysis need (position means, realised table rates, a bounded copy
of each static position's series for the Allan deviation).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np
from strapcal.errors import StrapcalError
from strapcal.fit.accumulate import Accumulator, nominal_input_scale
from strapcal.fit.angle_steps import AngleSteps, resolutions
from strapcal.fit.channels import ChannelSpec, union_features
from strapcal.fit.late_stamps import LateStamp, repair_chunk, warnings_text
from strapcal.fit.rotation_integral import add_rotation
from strapcal.fit.sample_clock import SampleClock, sample_clock
from strapcal.fit.spikes import check_spikes
from strapcal.fit.stamp_chunks import Carry
from strapcal.fit.stamp_latency import TurnLine
from strapcal.fit.stamp_limit import StepRef
from strapcal.fit.stuck import Runs, check_stuck, field_limits
from strapcal.fit.temperature_log import TemperatureLog
from strapcal.fit.temperature_span import check_temperature_span
from strapcal.fit.turn_rate import realised_rate, turn_line
from strapcal.model.kinematics import input_vectors
from strapcal.progress import Progress
from strapcal.readers import ServiceRawData
from strapcal.readers.samples import Quality, SampleChunk
from strapcal.service import Position, ServiceFile

# Allan deviation needs the series; a static position longer than this keeps its head.
MAX_NOISE_SAMPLES = 1 << 20


@dataclass
class _Series:
    parts: list[np.ndarray] = field(default_factory=list)
    kept: int = 0

    def add(self, readings: np.ndarray) -> None:
        room = MAX_NOISE_SAMPLES - self.kept
        if room > 0:
            self.parts.append(readings[:room].copy())
            self.kept += min(room, readings.shape[0])


@dataclass
class Collected:
    """What the pass gathered. Means (C,) and series (n, C) in reading units;
    `realised_rate` rad/s from the logged table angle of turning positions."""

    accumulator: Accumulator
    quality: list[Quality]
    means: dict[str, np.ndarray]
    static_series: dict[str, np.ndarray]
    realised_rate: dict[str, float]
    has_table_angle: bool
    mean_temperature: dict[str, float] = field(default_factory=dict)
    # The temperature the data logs, over the whole run (the certificate's environment).
    logged_temperature: TemperatureLog = field(default_factory=TemperatureLog)
    # The mean nominal input vector R (7 or 8) of each position's samples, for the
    # plausibility check against the means (`strapcal.fit.plausibility`).
    mean_inputs: dict[str, np.ndarray] = field(default_factory=dict)
    # (C,) the mean reading step of each tick-ratio channel over every sample
    # (reading units; NaN for the other channels), None without tick-ratio channels.
    tick_step: np.ndarray | None = None
    # The device's sample clock the turns' times were put on (`sample_clock`); None
    # where the stamps were a uniform grid already (nothing changed).
    clock: SampleClock | None = None


def _max_rate(service: ServiceFile) -> float:
    rates = [abs(p.rate) for p in service.plan.positions]
    rates += [abs(p.total_angle) / p.duration for p in service.plan.positions if p.duration > 0]
    return max([r for r in rates if r > 0] or [service.stand.earth_rate])


def _max_temperature(service: ServiceFile) -> float:
    temps = [p.temperature for p in service.plan.positions if p.temperature is not None]
    return max(temps or [300.0])


def _temperature(service: ServiceFile, pos: Position, chunk: SampleChunk) -> np.ndarray:
    """T (K) of each sample: logged in the data, else the plan's set temperature."""
    if chunk.temperature is not None:
        return chunk.temperature
    if pos.temperature is not None:
        return np.full(len(chunk), pos.temperature)
    raise StrapcalError(
        service.path,
        f"line {pos.line}: position {pos.name}",
        "the model uses temperature, but the data logs none and the position sets none",
    )


def _position_pass(
    service: ServiceFile,
    pos: Position,
    samples,
    acc: Accumulator,
    noise: _Series | None,
    with_temperature: bool,
    steps: list[tuple[np.ndarray, int]],
    temps: TemperatureLog | None = None,
    runs: Runs | None = None,
    late: list[tuple[int, LateStamp]] | None = None,
    line: TurnLine | None = None,
    clock: SampleClock | None = None,
) -> tuple[np.ndarray, float | None, bool, float, np.ndarray]:
    total = np.zeros(len(service.device.channels))
    ids = [c.id for c in service.device.channels]
    lsb = np.array([1.0 if c.reading == "lsb" else 0.0 for c in service.device.channels])
    r_sum: np.ndarray | None = None
    count = 0
    first: tuple[float, float] | None = None
    last: tuple[float, float] | None = None
    raw_last = 0.0
    logged = False
    t_sum = 0.0
    turning = pos
    line = line or TurnLine()  # the realised rate's ends and the stamps' latency
    held: list[tuple[np.ndarray, np.ndarray, np.ndarray | None]] = []
    angle_steps = AngleSteps()  # the logged angle against the logged time
    chunks = samples.chunks() if clock is None else clock.chunks(pos.name, samples.chunks())
    carry = Carry(chunks, steps)  # a stamp error across a chunk edge waits
    ref = StepRef(*resolutions(service))  # ℓ shared by the repair and the step check
    for chunk, final in carry:
        if len(chunk) == 0:
            continue
        time, keep = chunk.time, None
        if chunk.table_angle is not None:
            logged = True
            # Unwrapped across chunks: a device that logs the angle modulo 360° must
            # not lose a turn at a chunk boundary.
            raw_angle = chunk.table_angle
            seq = raw_angle if last is None else np.r_[raw_last, raw_angle]
            unwrapped = np.unwrap(seq)
            if last is not None:
                unwrapped = unwrapped[1:] - unwrapped[0] + last[1]
            if pos.kind != "static" and late is not None:
                time, keep, cut = repair_chunk(time, unwrapped, last, count, late, ref, final)
                chunk, time, unwrapped, keep = carry.hold(chunk, cut, time, unwrapped, keep)
                if len(chunk) == 0:
                    continue
            raw_last = float(raw_angle[len(unwrapped) - 1])  # the last sample decided
            if first is None and (keep is None or keep.any()):  # the first sample kept
                i = 0 if keep is None else int(np.argmax(keep))
                first = (float(time[i]), float(unwrapped[i]))
            last = (float(time[-1]), float(unwrapped[-1]))
            if pos.kind != "static":
                angle_steps.add(time, unwrapped)
            if pos.kind != "static" and len(chunk) > 1:
                kept = np.arange(len(time)) if keep is None else np.flatnonzero(keep)
                rate, on = turn_line(time[kept], unwrapped[kept], ref.q_psi, ref.q_t)
                turning = replace(pos, kind="dynamic", rate=rate)
                line.add(chunk.time, time, unwrapped, kept[on], rate)
        if temps is not None and chunk.temperature is not None:
            temps.add(chunk.temperature)
        T = _temperature(service, pos, chunk) if with_temperature else None
        t_sum += 0.0 if T is None else float(T.sum())
        if pos.kind == "rotation" and chunk.table_angle is None:
            held.append((time, chunk.readings, T))  # the integral form, below
        else:
            # A turning table's rate is the logged angle's (chi = 1): the stand's
            # rate and turn-angle errors then do not reach the fit.
            R = input_vectors(service.stand, turning, time, chunk.table_angle, T)
            # A tick-ratio reading's σ floor is its step, as an LSB channel's is one count.
            floor = lsb if chunk.tick_step is None else np.fmax(chunk.tick_step, lsb)
            N, t_fit = chunk.readings, time
            # Every sample's inputs, as `total` sums every reading (plausibility's means)
            r_all = R.sum(axis=0)
            if keep is not None:  # a sample with an isolated stamp error: not fitted
                R, N, t_fit = R[keep], N[keep], t_fit[keep]
            check_spikes(N, R, t_fit, floor, ids, samples.quality.source, pos.name)
            acc.add(pos.name, R, N)
            r_sum = r_all if r_sum is None else r_sum + r_all
        total += chunk.readings.sum(axis=0)
        count += len(chunk)
        if runs is not None:
            runs.add(chunk.readings, time)
        if noise is not None:
            noise.add(chunk.readings)
    angle_steps.check(service, pos, samples.quality.source, ref)
    if held:
        add_rotation(service, pos, held, acc)
    mean_r = np.zeros(7) if r_sum is None else r_sum / max(count, 1)
    mean = total / max(count, 1)
    first, last = (line.first, line.last) if line.last is not None else (first, last)
    return mean, realised_rate(first, last), logged, t_sum / max(count, 1), mean_r


def collect(
    service: ServiceFile, raw: ServiceRawData, specs: list[ChannelSpec], quiet: bool = False
) -> Collected:
    """Read every position once; returns the filled accumulator and the side data.

    Raises StrapcalError when a position's data quality is beyond the service
    file's limits (after that position is read).
    """
    with_temperature = any(s.with_temperature for s in specs)
    scale = nominal_input_scale(service.stand.g, _max_rate(service), _max_temperature(service))
    acc = Accumulator(union_features(specs), len(specs), scale)
    bar = Progress("reading", len(raw.positions), quiet)
    out = Collected(acc, [], {}, {}, {}, False)
    # A first pass over the stamps: the turns' times on the device's own sample grid.
    out.clock = sample_clock(service, raw, resolutions(service)[1])
    steps: list[tuple[np.ndarray, int]] = []  # (tick steps, samples) of each chunk
    skip = field_limits(service)
    runs: dict[str, Runs] = {}  # repeated readings, checked once every position is read
    for pos, samples in zip(service.plan.positions, raw.positions):
        series = _Series() if pos.kind == "static" else None
        runs[pos.name] = Runs(skip)
        late: list[tuple[int, LateStamp]] = []  # isolated stamp errors, repaired
        line = TurnLine()  # a latency beyond the one the σ was shown to hold for: warned
        with np.errstate(all="ignore"):  # a wild value is named below, never warned about
            try:
                mean, rate, logged, temperature, mean_r = _position_pass(
                    service,
                    pos,
                    samples,
                    acc,
                    series,
                    with_temperature,
                    steps,
                    out.logged_temperature,
                    runs[pos.name],
                    late,
                    line,
                    out.clock,
                )
            except StrapcalError as err:
                if err.file:
                    raise
                # The accumulator knows the position, not its file: name the file.
                raise StrapcalError(samples.quality.source, err.where, err.reason) from None
        if with_temperature:
            out.mean_temperature[pos.name] = temperature
        raw.check(samples.quality)
        # accepted, and named in the results (`late_stamps`)
        raw.warnings += warnings_text(samples.quality.source, pos.name, late)
        raw.warnings += filter(None, [line.warning(samples.quality.source, pos.name)])
        if out.clock is not None:
            raw.warnings += filter(None, [out.clock.warning(pos.name, samples.quality.source)])
        if not (np.isfinite(mean).all() and np.isfinite(mean_r).all() and np.isfinite(temperature)):
            raise StrapcalError(
                samples.quality.source,
                f"position {pos.name}",
                "a logged time, table angle, temperature or reading is so large that the "
                "position's inputs overflow: a corrupted value",
            )
        out.quality.append(samples.quality)
        out.means[pos.name] = mean
        out.mean_inputs[pos.name] = mean_r
        if series is not None and series.parts:
            out.static_series[pos.name] = np.concatenate(series.parts)
        if rate is not None and pos.kind != "static":
            out.realised_rate[pos.name] = rate
        out.has_table_angle |= logged
        bar.step()
    statics = {p.name for p in service.plan.positions if p.kind == "static"}
    sources = {q.position: q.source for q in out.quality}
    if out.clock is not None:
        clock = out.clock
        raw.warnings += filter(
            None,
            [
                clock.resolution_warning(),
                clock.order_warning(sources),
                clock.steps_warning(sources),
                clock.few_warning(),
            ],
        )
    check_stuck(service, runs, sources, statics, out.means, out.mean_inputs)
    if with_temperature:
        check_temperature_span(service, out.mean_temperature, sources)
    if steps:
        weights = np.array([n for _, n in steps], dtype=float)
        out.tick_step = np.array([s for s, _ in steps]).T @ weights / weights.sum()
    return out
