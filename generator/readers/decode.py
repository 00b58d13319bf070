"""Raw field values → SampleChunk: channel readings, time, table angle, temperature.

Shared by the binary and the text readers: both hand over a column getter
(field name → raw values) and the sample index of each row.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from strapcal.errors import StrapcalError
from strapcal.readers.quality import Tally
from strapcal.readers.samples import SampleChunk
from strapcal.service import Device, Field, Interface

Getter = Callable[[str], np.ndarray]
Span = Callable[[str], tuple[float, float]]  # a field's raw minimum and maximum in a chunk


def _int_limits(f: Field) -> tuple[int | None, int | None]:
    """The smallest and largest raw value of an integer field (None for floats)."""
    if not f.type.startswith(("int", "uint")):
        return None, None
    info = np.iinfo(np.dtype(f.type))
    return int(info.min), int(info.max)


def _always_finite(f: Field, get: Getter) -> bool:
    """True if raw * scale + offset of field `f` cannot be NaN or Inf: its raw values
    are integers (not a text reader's NaN for a missing value, |raw| < 2^64) and the
    product cannot overflow. Its NaN/Inf check can then be skipped."""
    return get(f.name).dtype.kind in "iu" and abs(f.scale) < 1e280 and abs(f.offset) < 1e300


def _one(fields: tuple[Field, ...], role: str) -> Field | None:
    found = [f for f in fields if f.role == role]
    return found[0] if found else None


# No sensor of a working IMU is outside -100 … +200 °C (military parts: -55 … +125 °C).
# A logged temperature beyond is no temperature of the unit: a corrupted value, or one
# logged in another unit than the service file says (298 "°C" that are kelvin).
T_MIN, T_MAX = 173.15, 473.15  # K


def _plausible_temperature(temp: np.ndarray, place: Callable[[int], str], tally: Tally) -> None:
    """StrapcalError naming the first logged temperature (K) outside T_MIN … T_MAX."""
    bad = np.flatnonzero((temp < T_MIN) | (temp > T_MAX))
    if bad.size:
        t = float(temp[bad[0]])
        q = tally.quality
        raise StrapcalError(
            q.source,
            f"position {q.position}, {place(int(bad[0]))}",
            f"logged temperature {t - 273.15:.6g} °C ({t:.6g} K) is outside "
            f"{T_MIN - 273.15:g} … {T_MAX - 273.15:g} °C, where no IMU works: a temperature "
            "logged in another unit than the service file's, or a corrupted column?",
        )


class Decoder:
    """Turns raw columns into a SampleChunk in device channel order.

    A field's value is `raw * scale + offset`. An "lsb" channel's reading is the
    value of its reading field; a "tick-ratio" channel's is its reading field
    divided by its time-ticks field (the one naming the channel, else the shared
    one). Time is the timestamp relative to the position's first kept sample,
    else sample index / sample rate (s).
    """

    def __init__(self, device: Device, interface: Interface, service_path: str) -> None:
        fields = interface.reading_fields()
        self.rate = interface.sample_rate
        self.pairs: list[tuple[Field, Field | None]] = []
        for ch in device.channels:
            rf = [f for f in fields if f.role == "reading" and f.channel == ch.id]
            if len(rf) != 1:
                raise StrapcalError(
                    service_path,
                    "interface",
                    f"channel {ch.id} has {len(rf)} reading fields, needs one",
                )
            self.pairs.append((rf[0], self._ticks(fields, ch.id, ch.reading, service_path)))
        self.timestamp = _one(fields, "timestamp")
        self.angle = _one(fields, "table-angle")
        self.temperature = _one(fields, "temperature")
        # Readings at a limit of their field's integer range are saturated.
        self.limits: list[tuple[str, int, int]] = []
        for f in (f for pair in self.pairs for f in pair if f is not None):
            lo, hi = _int_limits(f)
            if lo is not None and hi is not None:
                self.limits.append((f.name, lo, hi))

    @staticmethod
    def _ticks(
        fields: tuple[Field, ...], channel: str, reading: str, service_path: str
    ) -> Field | None:
        if reading != "tick-ratio":
            return None
        own = [f for f in fields if f.role == "time-ticks" and f.channel == channel]
        shared = [f for f in fields if f.role == "time-ticks" and f.channel is None]
        if not own and not shared:
            raise StrapcalError(
                service_path, "interface", f"tick-ratio channel {channel} has no time-ticks field"
            )
        return (own or shared)[0]

    @staticmethod
    def _value(get: Getter, f: Field, out: np.ndarray | None = None) -> np.ndarray:
        """raw * scale + offset as float64, written into `out` if given (one pass: the
        cast is part of the product, bit for bit the value of astype then multiply)."""
        raw = get(f.name)
        if out is None:
            out = np.empty(raw.shape)
        if f.scale != 1.0:
            np.multiply(raw, f.scale, out=out)
        else:
            out[...] = raw
        if f.offset != 0.0:
            out += f.offset
        return out

    def _saturated(self, get: Getter, n: int, span: Span | None) -> np.ndarray | None:
        """Rows with a reading at a limit of its field's raw range, or None if no row
        is; a field whose chunk range (`span`, else its min and max) stays inside its
        limits needs no row-by-row pass."""
        sat = None
        for name, lo, hi in self.limits:
            raw = get(name)
            least, most = span(name) if span is not None else (raw.min(), raw.max())
            if least > lo and most < hi:
                continue
            sat = np.zeros(n, bool) if sat is None else sat
            sat |= (raw <= lo) | (raw >= hi)
        return sat

    def decode(
        self,
        get: Getter,
        index: np.ndarray,
        place: Callable[[int], str],
        tally: Tally,
        state: dict[str, float],
        span: Span | None = None,
    ) -> SampleChunk | None:
        """One chunk from raw columns; rows with NaN/Inf are dropped and counted.

        `index` is each row's sample index in the position (frame slot or record
        number), `place(i)` names row i for messages, `state` carries the first
        timestamp across the chunks of a position, `span(name)` gives a field's raw
        minimum and maximum over the chunk if the reader knows them. None if no row
        is kept.
        """
        n = index.shape[0]
        sat = self._saturated(get, n, span) if self.limits else None
        if sat is not None and sat.any():
            tally.quality.saturated += int(sat.sum())
            tally.note("saturated", place(int(np.flatnonzero(sat)[0])))
        rows = np.arange(n)  # each kept row's row in the chunk, for messages
        readings = np.empty((n, len(self.pairs)))
        # One measurement tick over the time ticks: a tick-ratio reading's step, for
        # the tick-ratio channels only (their column means are those of the full table).
        ticked = [c for c, (_, tf) in enumerate(self.pairs) if tf is not None]
        steps = np.empty((n, len(ticked)))
        ticks: dict[str, np.ndarray] = {}  # |ticks| per time-ticks field, shared by channels
        for c, (rf, tf) in enumerate(self.pairs):
            self._value(get, rf, readings[:, c])
            if tf is not None:
                with np.errstate(divide="ignore", invalid="ignore"):
                    if tf.name not in ticks:
                        ticks[tf.name] = self._value(get, tf)
                    readings[:, c] /= ticks[tf.name]
                    steps[:, ticked.index(c)] = abs(rf.scale) / np.abs(ticks[tf.name])
        stamp = None if self.timestamp is None else self._value(get, self.timestamp)
        angle = None if self.angle is None else self._value(get, self.angle)
        temp = None if self.temperature is None else self._value(get, self.temperature)
        # Every field is checked where its values are not integers (`_always_finite`): a
        # text log's NaN / Inf token in an integer column is read as a float (a device's
        # missing value) and counted here, not passed on (an MPU-6050 log's "-inf"
        # reached the hand-held fit as a static mean of −inf: fuzz.py seed 41).
        ok = np.ones(n, bool)
        for c, (rf, tf) in enumerate(self.pairs):
            if tf is not None or not _always_finite(rf, get):
                ok &= np.isfinite(readings[:, c])
        for extra, f in (
            (stamp, self.timestamp),
            (angle, self.angle),
            (temp, self.temperature),
        ):
            if extra is not None and f is not None and not _always_finite(f, get):
                ok &= np.isfinite(extra)
        bad = np.flatnonzero(~ok)
        if bad.size:
            tally.quality.nonfinite += int(bad.size)
            tally.note("nonfinite", place(int(bad[0])))
            readings, index, rows, steps = readings[ok], index[ok], rows[ok], steps[ok]
            stamp, angle, temp = (None if x is None else x[ok] for x in (stamp, angle, temp))
        if readings.shape[0] == 0:
            return None
        if temp is not None:
            _plausible_temperature(temp, lambda i: place(int(rows[i])), tally)
        tally.quality.samples_kept += readings.shape[0]
        time = self._time(stamp, index, state)
        self._monotonic(time, lambda i: place(int(rows[i])), tally, state)
        step = None
        if ticked:
            step = np.full(len(self.pairs), np.nan)
            step[ticked] = steps.mean(axis=0)
        return SampleChunk(readings, time, angle, temp, step)

    @staticmethod
    def _monotonic(
        time: np.ndarray, place: Callable[[int], str], tally: Tally, state: dict[str, float]
    ) -> None:
        """Count samples whose time repeats (a duplicated frame or record) or runs back
        (shuffled samples) against the one before, across chunks."""
        prev = state.get("last")
        step = np.diff(time, prepend=time[0] if prev is None else prev)
        if prev is None:
            step[0] = 1.0
        state["last"] = float(time[-1])
        for kind, bad in (("duplicates", step == 0.0), ("backwards", step < 0.0)):
            if bad.any():
                setattr(tally.quality, kind, getattr(tally.quality, kind) + int(bad.sum()))
                tally.note(kind, place(int(np.flatnonzero(bad)[0])))

    def _time(
        self, stamp: np.ndarray | None, index: np.ndarray, state: dict[str, float]
    ) -> np.ndarray:
        if stamp is None:
            return index / self.rate
        t0 = state.setdefault("t0", float(stamp[0]))
        return stamp - t0
