"""The in-memory service file: typed, SI-valued, free of XML.

Everything downstream of `strapcal.loader` sees only these dataclasses. All
quantities are in SI (m/s^2, rad, rad/s, s, m, K, Hz) unless a field says
otherwise; the loader converts units exactly once.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

ChannelKind = Literal["accelerometer", "gyro", "temperature"]
ReadingKind = Literal["lsb", "tick-ratio"]
FieldType = Literal[
    "int8", "uint8", "int16", "uint16", "int32", "uint32", "int64", "uint64",
    "float32", "float64",
]
FieldRole = Literal[
    "reading",             # a channel's LSB count, or its measurement ticks
    "time-ticks",          # the time ticks a tick-ratio channel divides by
    "counter",             # frame counter (gap detection)
    "timestamp",           # sample time, scaled to s by Field.scale
    "table-angle",         # logged inner-axis table angle, scaled to rad by Field.scale
    "temperature",         # logged temperature, scaled to K by Field.scale (+ offset)
    "status",              # device status word, kept for the record only
    "ignore",
]
Checksum = Literal["none", "crc16-ccitt", "crc32", "sum8", "xor8"]
PositionKind = Literal["static", "dynamic", "rotation"]


@dataclass(frozen=True)
class Tolerance:
    """An acceptance limit on one physical parameter of a channel.

    `parameter` is one of mu, beta, tau, rho, epsilon, alpha_x, alpha_z;
    `limit` is SI (beta: relative, dimensionless) and bounds |estimate - nominal|
    (for mu, tau, rho, epsilon: |estimate|, nominal 0).
    """

    parameter: str
    limit: float


@dataclass(frozen=True)
class Channel:
    """One measuring channel of the device.

    `scale` is the nominal β: physical SI units (m/s^2, rad/s or K) per reading
    unit (one LSB, or one unit of tick ratio). `alpha_x`, `alpha_z` are the nominal
    axis angles of eq. (7) in rad. Noise figures are SI: white noise density in
    SI/√Hz of the physical quantity, bias instability in SI.
    """

    id: str
    kind: ChannelKind
    alpha_x: float
    alpha_z: float
    scale: float
    reading: ReadingKind
    noise_density: float
    bias_instability: float
    tolerances: tuple[Tolerance, ...] = ()
    description: str = ""
    line: int = 0          # source line in the service file, for messages
    bias: float = 0.0      # nominal μ (SI, as scale); tolerances on mu bound |μ - bias|


@dataclass(frozen=True)
class Device:
    """The device under calibration. `id` is the identifier stem for generated code."""

    id: str
    type: str
    model: str
    serial: str
    channels: tuple[Channel, ...]
    description: str = ""

    def channel(self, channel_id: str) -> Channel:
        """The channel with `channel_id`; KeyError if there is none."""
        for ch in self.channels:
            if ch.id == channel_id:
                return ch
        raise KeyError(channel_id)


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
    marker_template: str = ""           # how the device writes a marker line
    blocks: BlockPattern | None = None


@dataclass(frozen=True)
class QualityLimits:
    """What data quality is tolerable per position (fractions of frames/records)."""

    max_bad_checksum_fraction: float = 0.01
    max_counter_gaps: int = 10
    max_nonfinite_fraction: float = 0.0
    min_samples_kept_fraction: float = 0.95
    max_malformed_fraction: float = 0.0  # text records that do not parse


@dataclass(frozen=True)
class Interface:
    """How raw data is laid out. Exactly one of `binary`, `text` is set."""

    sample_rate: float                  # Hz
    layout: Layout
    binary: BinaryFormat | None = None
    text: TextFormat | None = None
    quality: QualityLimits = field(default_factory=QualityLimits)

    def reading_fields(self) -> tuple[Field, ...]:
        """The fields or columns in file order, whichever format is set."""
        fmt = self.binary if self.binary is not None else self.text
        assert fmt is not None
        return fmt.columns if isinstance(fmt, TextFormat) else fmt.fields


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


@dataclass(frozen=True)
class Position:
    """One table position of the plan (1-based `index`, unique `name`).

    static: the table holds (psi_i, psi_m, psi_o). dynamic: the inner axis turns
    about the local vertical at `rate` (rad/s, signed) from psi_i. rotation: the
    inner axis turns by `total_angle` (rad, signed) during the dwell.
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
    settle_time: float = 0.0            # s between positions, for the stand program

    def position(self, name: str) -> Position:
        """The position called `name`; KeyError if there is none."""
        for p in self.positions:
            if p.name == name:
                return p
        raise KeyError(name)


InputName = Literal["a", "w", "T"]


@dataclass(frozen=True)
class ChannelModel:
    """Regression features of one channel.

    Every channel has the linear terms of R (1, a_x..a_z, w_x..w_z, and T where
    the plan has temperature). `degree` None means: choose 1..`max_degree` by
    cross-validation. Degree d adds all monomials of degree 2..d of the inputs in
    `nonlinear` ("a", "w", "T"), unless `terms` names the extra monomials
    explicitly (e.g. ("w_x^2", "w_x*w_y", "w_z^3")).
    """

    channel: str
    degree: int | None = None
    max_degree: int = 3
    nonlinear: tuple[InputName, ...] = ()
    terms: tuple[str, ...] | None = None


@dataclass(frozen=True)
class ModelSettings:
    """Model and analysis settings. Times in s."""

    channels: tuple[ChannelModel, ...]
    averaging_time: float = 50.0
    gauss_newton_steps: int = 3
    residual_flag_sigma: float = 5.0
    cv_folds: int = 0                    # 0: leave one position out

    def for_channel(self, channel_id: str) -> ChannelModel:
        """The settings of `channel_id` (defaults if the file names none)."""
        for cm in self.channels:
            if cm.channel == channel_id:
                return cm
        return ChannelModel(channel=channel_id)


@dataclass(frozen=True)
class ProtocolSettings:
    """Protocol rendering settings."""

    language: Literal["ru", "en"] = "en"
    operator: str = ""
    organisation: str = ""
    approvers: tuple[tuple[str, str], ...] = ()   # (role, name)


@dataclass(frozen=True)
class ServiceFile:
    """A loaded, validated service file. `sha256` is of the file's bytes."""

    path: str
    sha256: str
    device: Device
    interface: Interface
    stand: Stand
    plan: Plan
    model: ModelSettings
    protocol: ProtocolSettings
