"""Samples as the readers deliver them, and the data-quality record.

A reader yields, per position, a stream of `SampleChunk`s; nothing holds a whole
position in memory unless the caller asks for it (`PositionSamples.load`).
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True)
class SampleChunk:
    """Consecutive samples of one position.

    `readings` (n, C) float64: the reading n of each channel in device order
    (LSB counts or tick ratios). `time` (n,) s from the position's first sample:
    logged where the data has a timestamp, else index / sample rate. `table_angle`
    (n,) rad, the logged inner-axis angle, or None. `temperature` (n,) K or None.
    `tick_step` (C,): a tick-ratio channel's mean reading step over the chunk, one
    measurement tick over the sample's time ticks (reading units; NaN for the
    other channels), None without tick-ratio channels.
    """

    readings: np.ndarray
    time: np.ndarray
    table_angle: np.ndarray | None = None
    temperature: np.ndarray | None = None
    tick_step: np.ndarray | None = None

    def __len__(self) -> int:
        return int(self.readings.shape[0])


@dataclass
class Quality:
    """Data-quality counts of one position. Every exclusion is counted here."""

    position: str
    source: str = ""  # file (and section) the samples came from
    frames: int = 0  # frames or records found
    bad_checksums: int = 0
    resyncs: int = 0
    counter_gaps: int = 0  # gaps found by the frame counter
    missing_frames: int = 0  # frames the gaps account for
    nonfinite: int = 0  # samples excluded for NaN / Inf
    malformed: int = 0  # text records that did not parse
    truncated_bytes: int = 0  # trailing bytes of an incomplete frame
    samples_kept: int = 0
    expected: int = 0  # samples the plan expects (dwell × sample rate); 0: not checked
    duplicates: int = 0  # samples whose time repeats the previous one
    backwards: int = 0  # samples whose timestamp runs back
    saturated: int = 0  # samples with a reading at a limit of its raw range


@dataclass
class PositionSamples:
    """The samples of one position: a re-iterable chunk stream and its quality.

    `chunks()` may be called more than once (each call re-reads the source);
    `quality` is complete after the first full iteration.
    """

    position: str
    quality: Quality
    _chunks: Callable[[], Iterator[SampleChunk]] = field(repr=False)

    def chunks(self) -> Iterator[SampleChunk]:
        """Iterate the position's samples in chunks of bounded size."""
        return self._chunks()

    def load(self) -> SampleChunk:
        """All samples at once (for small data and tests)."""
        parts = list(self.chunks())
        if not parts:
            return SampleChunk(np.empty((0, 0)), np.empty(0))

        def cat(name: str) -> np.ndarray | None:
            vals = [getattr(p, name) for p in parts]
            return None if vals[0] is None else np.concatenate(vals)

        return SampleChunk(
            readings=np.concatenate([p.readings for p in parts]),
            time=np.concatenate([p.time for p in parts]),
            table_angle=cat("table_angle"),
            temperature=cat("temperature"),
        )


@dataclass
class RawData:
    """All positions of a calibration run, in plan order, with file hashes."""

    directory: str
    positions: list[PositionSamples]
    file_sha256: dict[str, str]  # relative path -> SHA-256 hex

    def by_name(self, name: str) -> PositionSamples:
        """The samples of position `name`."""
        for p in self.positions:
            if p.position == name:
                return p
        raise KeyError(name)
