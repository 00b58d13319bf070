"""The calibration results: the one hand-off to protocol, documentation and code.

Everything downstream reads these dataclasses (through `strapcal.results_read`)
and never recomputes a number, so every printed or emitted value lives here.
Values are SI (m/s^2, rad, rad/s, s, m, K) unless a field says "reading units"
(LSB or tick ratio). Optional sections are None when the run did not make them.
The XML form is fixed by `schema/results.xsd`; `strapcal.results_write` maps
fields to it by their type (scalars become attributes, the rest child elements).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Literal

from .apply_model import ApplyModel
from .samples import Quality
from .service import AxisRotation, ChannelKind, PositionKind, ReadingKind, StandAccuracy

FORMAT_VERSION = "1"
# Order of the per-stand-parameter vectors (names as in `StandAccuracy`): eq. (12).
STAND_PARAMETERS: tuple[str, ...] = (
    "g", "earth_rate", "rate", "latitude", "psi_i", "psi_m", "psi_o", "chi")
# Order of the per-channel-parameter vectors: eq. (13).
CHANNEL_PARAMETERS: tuple[str, ...] = (
    "mu", "beta", "tau", "rho", "epsilon", "alpha_x", "alpha_z")
# The canonical K row (degree 1), eq. (9).
CANONICAL_FEATURES: tuple[str, ...] = ("1", "a_x", "a_y", "a_z", "w_x", "w_y", "w_z")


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
    instantaneous M(t) from logged or timed table angles, or the full-turn average."""

    name: str
    latitude: float
    g: float
    earth_rate: float
    lever_arm: tuple[float, float, float]
    accuracy: StandAccuracy
    sequence: tuple[AxisRotation, ...]
    gravity_convention: Literal["gravity", "specific-force"] = "gravity"
    dynamic_kinematics: Literal["instantaneous", "full-turn-average"] = "instantaneous"


@dataclass(frozen=True)
class PlanPosition:
    """One plan position: angles rad, rate rad/s, total_angle rad, duration s,
    temperature K (None: not set)."""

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


# ---------------------------------------------------------------- quality
@dataclass(frozen=True)
class PositionQuality:
    """Data-quality counts of one position: the fields of `strapcal.samples.Quality`."""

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

    @classmethod
    def from_quality(cls, q: Quality) -> PositionQuality:
        """A frozen copy of a reader's `Quality` record."""
        return cls(**dataclasses.asdict(q))


# ---------------------------------------------------------------- regression fit
@dataclass(frozen=True)
class DegreeScore:
    """Cross-validation of one degree: rms in reading units (held-out None when
    it could not be computed, e.g. the degree is not identifiable)."""

    degree: int
    n_features: int
    rms_in_sample: float
    rms_held_out: float | None
    identifiable: bool


@dataclass(frozen=True)
class PositionResidual:
    """Residual N − K·φ(R) over one position's samples, reading units."""

    position: str
    samples: int
    mean: float
    rms: float
    flagged: bool


@dataclass(frozen=True)
class PhysicalParameter:
    """One physical parameter: value, 1σ and nominal in `unit` (SI: m/s^2, rad/s,
    rad, s^-1 ...); `tolerance` bounds |value − nominal|; `passed` None without one."""

    name: str
    value: float
    sigma: float
    unit: str
    nominal: float
    tolerance: float | None = None
    passed: bool | None = None


@dataclass(frozen=True)
class ChannelFit:
    """The regression row of one channel, eq. (5), (18).

    `coefficients[j]` multiplies feature `features[j]` (reading units per SI unit of
    the feature); `covariance` is their full LS covariance σ²(XᵀX)⁻¹. Nominal scale
    is SI per reading unit, angles rad. residual_sigma and noise_sigma are per sample,
    reading units. `degree_selection`: "fixed", "terms" or "cross-validation".
    """

    channel: str
    kind: ChannelKind
    reading: ReadingKind
    nominal_scale: float
    nominal_alpha_x: float
    nominal_alpha_z: float
    degree: int
    degree_selection: Literal["fixed", "terms", "cross-validation"]
    features: tuple[str, ...]
    coefficients: tuple[float, ...]
    covariance: tuple[tuple[float, ...], ...]
    residual_sigma: float
    noise_sigma: float
    condition_number: float
    rank: int
    n_samples: int
    dof: int
    degree_table: tuple[DegreeScore, ...]
    residuals: tuple[PositionResidual, ...]
    flagged_positions: tuple[str, ...]
    parameters: tuple[PhysicalParameter, ...]

    def parameter(self, name: str) -> PhysicalParameter:
        """The physical parameter `name` ("mu", "beta", "cross_w_1"...); KeyError if none."""
        for p in self.parameters:
            if p.name == name:
                return p
        raise KeyError(name)


# ---------------------------------------------------------------- canonical
@dataclass(frozen=True)
class CanonicalParameter:
    """A canonical parameter with its 1σ parts in `unit`: noise, stand, total, and
    `stand_contributions` per stand parameter in STAND_PARAMETERS order (eq. 16–17)."""

    name: str
    value: float
    sigma_noise: float
    sigma_stand: float
    sigma_total: float
    unit: str
    stand_contributions: tuple[float, ...]


@dataclass(frozen=True)
class CanonicalChannel:
    """One channel by the strict formulas: the degree-1 K row over
    CANONICAL_FEATURES (reading units per SI unit) and its physical parameters."""

    channel: str
    coefficients: tuple[float, ...]
    parameters: tuple[CanonicalParameter, ...]


@dataclass(frozen=True)
class CanonicalUsage:
    """Positions the formulas of one channel kind use: "`used` of `total`"."""

    kind: ChannelKind
    used: int
    total: int
    positions: tuple[str, ...]


@dataclass(frozen=True)
class CanonicalCheck:
    """A consistency check of the canonical method (e.g. the square-law term)."""

    name: str
    channel: str
    value: float
    unit: str


@dataclass(frozen=True)
class NormalisedError:
    """One cell of the paper's Table 1: the error normalised to the largest (0..1)."""

    channel: str
    parameter: str
    value: float


@dataclass(frozen=True)
class Canonical:
    """The canonical calibration on the same data (canonical.md)."""

    channels: tuple[CanonicalChannel, ...]
    usage: tuple[CanonicalUsage, ...]
    checks: tuple[CanonicalCheck, ...]
    table: tuple[NormalisedError, ...]


# ---------------------------------------------------------------- noise
@dataclass(frozen=True)
class NoiseChannel:
    """Noise versus averaging time (Fig. 1), reading units: medians over positions of
    the σ of the mean and the overlapping Allan deviation at `taus` (s); the budget
    uses `budget_value` at `averaging_time` (s)."""

    channel: str
    taus: tuple[float, ...]
    sigma_of_mean: tuple[float, ...]
    allan_deviation: tuple[float, ...]
    averaging_time: float
    budget_value: float


@dataclass(frozen=True)
class Noise:
    """The noise analysis of every channel."""

    channels: tuple[NoiseChannel, ...]


# ---------------------------------------------------------------- budget
@dataclass(frozen=True)
class BudgetEntry:
    """Error budget of one position and channel, 1σ in reading units (eq. 11–15):
    `stand` per STAND_PARAMETERS, `channel_parameters` per CHANNEL_PARAMETERS;
    total² = sigma_stand² + sigma_channel² + sigma_noise²."""

    position: str
    channel: str
    sigma_stand: float
    stand: tuple[float, ...]
    sigma_channel: float
    channel_parameters: tuple[float, ...]
    sigma_noise: float
    total: float


@dataclass(frozen=True)
class ParameterErrors:
    """1σ of one regression parameter in `unit`, by every route side by side: LS
    covariance (noise), propagated stand errors, the eq. (19) bound, the canonical
    σ (None: no canonical value) and the Monte Carlo spread (None: not run)."""

    channel: str
    parameter: str
    unit: str
    sigma_noise: float
    sigma_stand: float
    bound: float
    sigma_canonical: float | None = None
    sigma_monte_carlo: float | None = None


@dataclass(frozen=True)
class StandRequirement:
    """The largest admissible 1σ error of one stand parameter (SI as StandAccuracy)
    that keeps every tolerance, against the stand's `current` accuracy, and the
    channel parameter that limits it."""

    parameter: str
    admissible: float
    current: float
    limiting_channel: str
    limiting_parameter: str


@dataclass(frozen=True)
class Budget:
    """Method of variations (eq. 10–17, 19) and stand requirements."""

    entries: tuple[BudgetEntry, ...]
    parameters: tuple[ParameterErrors, ...]
    stand_requirements: tuple[StandRequirement, ...]
    monte_carlo_runs: int = 0
    monte_carlo_seed: int | None = None


# ---------------------------------------------------------------- verdict
@dataclass(frozen=True)
class ChannelVerdict:
    """Pass/fail of one channel against its tolerances."""

    channel: str
    passed: bool
    failed_parameters: tuple[str, ...] = ()


@dataclass(frozen=True)
class Verdict:
    """Overall pass/fail: passed iff every channel passed."""

    passed: bool
    channels: tuple[ChannelVerdict, ...]


# ---------------------------------------------------------------- the whole
@dataclass(frozen=True)
class Results:
    """A calibration run's results file."""

    header: Header
    quality: tuple[PositionQuality, ...]
    fits: tuple[ChannelFit, ...]
    apply_model: ApplyModel
    verdict: Verdict
    canonical: Canonical | None = None
    noise: Noise | None = None
    budget: Budget | None = None
    generated_code: tuple[FileHash, ...] | None = None

    def channel(self, channel_id: str) -> ChannelFit:
        """The regression fit of `channel_id`; KeyError if there is none."""
        for fit in self.fits:
            if fit.channel == channel_id:
                return fit
        raise KeyError(channel_id)

    def position_quality(self, position: str) -> PositionQuality:
        """The data-quality record of `position`; KeyError if there is none."""
        for q in self.quality:
            if q.position == position:
                return q
        raise KeyError(position)

    def budget_entry(self, position: str, channel_id: str) -> BudgetEntry:
        """The budget of one position and channel; KeyError if absent."""
        for e in self.budget.entries if self.budget else ():
            if e.position == position and e.channel == channel_id:
                return e
        raise KeyError((position, channel_id))
