"""Results file: the header (device, stand, plan, protocol, hashes) and data quality."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import TYPE_CHECKING, Literal

from strapcal.results.certificate import CertificateRecord
from strapcal.service import AxisRotation, PositionKind, StandAccuracy

if TYPE_CHECKING:  # an annotation only: the results load without the readers
    from strapcal.readers.samples import Quality


# ---------------------------------------------------------------- header
@dataclass(frozen=True)
class FileHash:
    """A file and the SHA-256 (hex) of its bytes; `path` relative where it can be."""

    path: str
    sha256: str


@dataclass(frozen=True)
class DeviceInfo:
    """The device under calibration, as the service file names it."""

    id: str
    type: str
    model: str
    serial: str
    description: str = ""


@dataclass(frozen=True)
class StandInfo:
    """The stand and site. latitude rad, g m/s^2, earth_rate rad/s, lever_arm m
    (body axes). `dynamic_kinematics` says how dynamic positions were modelled:
    instantaneous M(t) from logged or timed table angles, or the full-turn average.
    `stand_error_model`: how the accuracies acted in every σ of the file.
    `placement_error` (rad, 1σ): a hand-held session's placement error of each face;
    None for a rate table. `temperature_accuracy` (K, 1σ) and its model: the
    temperature-reading error every σ of the file holds (None: none given);
    `time_base_accuracy` (relative 1σ) that of the clock the times are counted in."""

    name: str
    latitude: float
    g: float
    earth_rate: float
    lever_arm: tuple[float, float, float]
    accuracy: StandAccuracy
    sequence: tuple[AxisRotation, ...]
    gravity_convention: Literal["gravity", "specific-force"] = "gravity"
    dynamic_kinematics: Literal["instantaneous", "full-turn-average"] = "instantaneous"
    # How the accuracies act on the run (strapcal.service.stand_model)
    stand_error_model: Literal["common", "per-position", "both"] = "both"
    # rad, 1σ of each hand placement; set only for a hand-held plan (no rate table)
    placement_error: float | None = None
    # K, 1σ of the temperature the fit read (strapcal.service.temperature_accuracy) and
    # how it acted; None: the service file gives none (exact)
    temperature_accuracy: float | None = None
    temperature_accuracy_model: Literal["common", "per-position", "both"] | None = None
    # relative 1σ of the clock the data's times are counted in (the service file's
    # time-base-accuracy), one common error of every logged turn's rate; None: exact
    time_base_accuracy: float | None = None


@dataclass(frozen=True)
class PlanPosition:
    """One plan position: angles rad, rate rad/s, total_angle rad, duration s,
    temperature K (None: not set), settle time s before it (the stand program's)."""

    index: int
    name: str
    kind: PositionKind
    psi_i: float
    psi_m: float
    psi_o: float
    rate: float
    total_angle: float
    duration: float
    temperature: float | None = None
    settle_time: float = 0.0


@dataclass(frozen=True)
class Approver:
    """One line of the protocol's approval block."""

    role: str
    name: str


@dataclass(frozen=True)
class ProtocolInfo:
    """Protocol settings copied from the service file."""

    language: Literal["ru", "en"]
    operator: str = ""
    organisation: str = ""
    approvers: tuple[Approver, ...] = ()


@dataclass(frozen=True)
class LoggedTemperature:
    """The temperature logged in the raw data over the whole run, K: lowest, mean and
    highest of the `samples` finite values read (the unit's own sensor)."""

    minimum: float
    mean: float
    maximum: float
    samples: int


@dataclass(frozen=True)
class ReferenceTemperature:
    """The temperature, K, at which the physical parameters of every channel with
    temperature features are stated (strapcal.model.reference_row). `source`: the
    mean logged temperature of the run, or (nothing logged) the mean of the
    positions' temperatures."""

    value: float
    source: Literal["logged-mean", "plan-mean"]


@dataclass(frozen=True)
class Header:
    """Provenance. `created_from` is given by the caller (SOURCE_DATE_EPOCH or the
    data's date), never the wall clock; `test_date` is the date found in the data."""

    format_version: str
    tool_version: str
    created_from: str
    service_file: FileHash
    model_hash: str
    raw_files: tuple[FileHash, ...]
    device: DeviceInfo
    stand: StandInfo
    plan: tuple[PlanPosition, ...]
    protocol: ProtocolInfo
    test_date: str | None = None
    certificate: CertificateRecord | None = None  # the service file's <certificate>
    # Measured environment: the temperature the data logs (None: none logged).
    logged_temperature: LoggedTemperature | None = None
    # T_ref of the physical parameters (None: no channel has temperature features).
    parameters_temperature: ReferenceTemperature | None = None


# ---------------------------------------------------------------- quality
@dataclass(frozen=True)
class PositionQuality:
    """Data-quality counts of one position: the fields of `strapcal.readers.samples.Quality`."""

    position: str
    source: str
    frames: int
    bad_checksums: int
    resyncs: int
    counter_gaps: int
    missing_frames: int
    nonfinite: int
    malformed: int
    truncated_bytes: int
    samples_kept: int
    expected: int = 0
    duplicates: int = 0
    backwards: int = 0
    saturated: int = 0

    @classmethod
    def from_quality(cls, q: Quality) -> PositionQuality:
        """A frozen copy of a reader's `Quality` record."""
        # Every field is a str or an int: a field-by-field copy is asdict's, without
        # its deep copy (210 positions a calibration).
        return cls(**{f.name: getattr(q, f.name) for f in dataclasses.fields(q)})
