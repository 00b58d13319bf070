"""The raw-data interface: fields and columns, binary and text formats, file layout.

SI values; the loader converts units exactly once."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

FieldType = Literal[
    "int8",
    "uint8",
    "int16",
    "uint16",
    "int32",
    "uint32",
    "int64",
    "uint64",
    "float32",
    "float64",
]
FieldRole = Literal[
    "reading",  # a channel's LSB count, or its measurement ticks
    "time-ticks",  # the time ticks a tick-ratio channel divides by
    "counter",  # frame counter (gap detection)
    "timestamp",  # sample time, scaled to s by Field.scale
    "table-angle",  # logged inner-axis table angle, scaled to rad by Field.scale
    "temperature",  # logged temperature, scaled to K by Field.scale (+ offset)
    "status",  # device status word, kept for the record only
    "ignore",
]
Checksum = Literal["none", "crc16-ccitt", "crc32", "sum8", "xor8"]


@dataclass(frozen=True)
class Field:
    """One field of a binary frame or one column of a text record.

    A value is read as `raw * scale + offset` (timestamps to s, angles to rad,
    temperatures to K). `channel` names the channel a reading field belongs to,
    or the channel whose time ticks a time-ticks field holds (None: shared by all
    tick-ratio channels).
    """

    name: str
    type: FieldType
    role: FieldRole
    channel: str | None = None
    scale: float = 1.0
    offset: float = 0.0


@dataclass(frozen=True)
class BinaryFormat:
    """Binary frames: sync word, fixed fields, optional checksum.

    The checksum is computed over the frame bytes from `checksum_from` (offset in
    the frame, 0 = the first sync byte) up to the checksum itself, which follows
    the last field. `counter_modulo` is the wrap of the frame counter (2^bits).
    """

    sync: bytes
    byte_order: Literal["little", "big"]
    fields: tuple[Field, ...]
    checksum: Checksum = "none"
    checksum_from: int = 0
    counter_modulo: int = 0


@dataclass(frozen=True)
class TextFormat:
    """Delimited text records. `delimiter` None means any run of whitespace.

    `columns` are in file order; `header_lines` are skipped at the start of each
    file (or of each section / block); lines starting with `comment` are skipped.
    """

    delimiter: str | None
    columns: tuple[Field, ...]
    header_lines: int = 0
    comment: str | None = None
    decimal: str = "."


@dataclass(frozen=True)
class BlockPattern:
    """Semi-structured text: a header block per position.

    `start` is a regular expression matching the first line of a block; it must
    have a named group `position` (the position name or index as the plan gives
    it). `fields` maps header keys to regexes, recorded for the results (operator,
    date, temperature...). Data lines follow the header and are parsed by the
    format's TextFormat; `data_start`, if given, marks the first data line.
    """

    start: str
    data_start: str | None = None
    fields: tuple[tuple[str, str], ...] = ()
    # How the device writes a header, for the simulator: lines formatted with
    # {index}, {name}, {psi_i_deg}, {psi_m_deg}, {psi_o_deg}, {rate_dps},
    # {duration_s}, {kind}.
    template: tuple[str, ...] = ()


@dataclass(frozen=True)
class Layout:
    """Where each position's samples are.

    kind "file-per-position": `file_pattern` is a Python format string with
    `{index}` (1-based) and/or `{name}`, e.g. "pos_{index:03d}.bin".
    kind "sections": one file `file`, positions as sample ranges (`ranges`:
    (position name, first sample, sample count)) or as marker lines (`marker`:
    regex with named group `position`).
    kind "blocks": one semi-structured text file `file`, see BlockPattern.
    """

    kind: Literal["file-per-position", "sections", "blocks"]
    file_pattern: str = ""
    file: str = ""
    ranges: tuple[tuple[str, int, int], ...] = ()
    marker: str | None = None
    marker_template: str = ""  # how the device writes a marker line
    blocks: BlockPattern | None = None


@dataclass(frozen=True)
class QualityLimits:
    """What data quality is tolerable per position (fractions of frames/records)."""

    max_bad_checksum_fraction: float = 0.01
    max_counter_gaps: int = 10
    max_nonfinite_fraction: float = 0.0
    min_samples_kept_fraction: float = 0.95
    max_malformed_fraction: float = 0.0  # text records that do not parse
    # A position's sample count may differ from its planned dwell × sample rate by
    # this fraction (and a turning position's span from its planned turns).
    sample_count_tolerance: float = 0.02
    max_saturated_fraction: float = 0.0  # readings at the limit of their raw range


@dataclass(frozen=True)
class Interface:
    """How raw data is laid out. Exactly one of `binary`, `text` is set."""

    sample_rate: float  # Hz
    layout: Layout
    binary: BinaryFormat | None = None
    text: TextFormat | None = None
    quality: QualityLimits = field(default_factory=QualityLimits)

    def reading_fields(self) -> tuple[Field, ...]:
        """The fields or columns in file order, whichever format is set."""
        fmt = self.binary if self.binary is not None else self.text
        assert fmt is not None
        return fmt.columns if isinstance(fmt, TextFormat) else fmt.fields
