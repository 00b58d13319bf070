"""Results file: the regression fit of each channel."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from strapcal.service import ChannelKind, ReadingKind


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
    """One physical parameter: value, combined 1σ (noise ⊕ bias instability ⊕ stand,
    GUM) and nominal in `unit` (SI: m/s^2, rad/s,
    rad, s^-1 ...); `tolerance` bounds |value − nominal|; `passed` None without one."""

    name: str
    value: float
    sigma: float
    unit: str
    nominal: float
    tolerance: float | None = None
    passed: bool | None = None
    # U = coverage_factor·sigma (strapcal.results.coverage: k = t_95.45(ν_eff),
    # Welch–Satterthwaite over the parts of sigma); effective_dof None: k = 2 (ν_eff
    # infinite or ≥ 502, every uncertain part Type B or resting on many samples)
    coverage_factor: float = 2.0
    effective_dof: float | None = None


@dataclass(frozen=True)
class FixedTerm:
    """A K-row term the service file holds at a given value (<fix>), not fitted:
    `value` in `unit`, reading units per SI unit of `feature`. Its σ is 0: its
    covariance row and column are 0, and it takes no degree of freedom."""

    feature: str
    value: float
    unit: str


@dataclass(frozen=True)
class BiasLengthGroup:
    """One group of positions of similar length that carried its own mean-offset
    variance (no τ_c stated, strapcal.analysis.bias_length): `shortest`/`longest`
    position length (s), `positions` how many, `sigma` the 1σ offset used (the larger
    of the data's and the datasheet's, quantisation floor excluded) and `sigma_data`
    the data's REML estimate (reading units), `dof` ν of that estimate (inf: 0)."""

    shortest: float
    longest: float
    positions: int
    sigma: float
    sigma_data: float
    dof: float


@dataclass(frozen=True)
class ChannelFit:
    """The regression row of one channel, eq. (5), (18).

    `coefficients[j]` multiplies feature `features[j]` (reading units per SI unit of
    the feature); `covariance` is their combined covariance (GUM): white noise
    σ_w²(XᵀX)⁻¹ (σ_w from first differences) ⊕ position-constant offset (bias
    instability, quantisation) ⊕ stand errors under the stand-error model. Nominal scale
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
    # What the combined covariance holds beside the white noise (reading units):
    # σ of the position-constant offset used (bias instability, the larger of data and
    # datasheet), the one the data show, and the quantisation floor Δ/√12 part.
    bias_instability: float = 0.0
    bias_instability_data: float = 0.0
    quantisation_floor: float = 0.0
    # τ_c of the bias instability's Gauss–Markov process behind the per-position shares
    # of bias_instability (s; strapcal.fit.bias_process) and where it came from; None:
    # none known, the offset taken as constant within every position (τ_c = ∞).
    bias_correlation_time: float | None = None
    bias_correlation_source: Literal["datasheet", "data"] | None = None
    # Model adequacy: the mean residuals' quadratic form in the inverse of the covariance
    # the error model predicts for them, against χ² at `adequacy_dof`
    # (strapcal.analysis.adequacy; with the stand offsets estimated, the joint fit's own).
    adequacy_chi2: float | None = None
    adequacy_dof: int | None = None
    adequacy_p: float | None = None
    adequate: bool | None = None
    # The terms held at a given value (absent: none); also in features/coefficients.
    fixed_terms: tuple[FixedTerm, ...] | None = None
    # k per coefficient (features order) for U = k·√covariance[j][j] (95.45 %,
    # strapcal.results.coverage); None: 2 for every coefficient
    coverage_factors: tuple[float, ...] | None = None
    # ν_eff per coefficient (features order) behind each of coverage_factors (GUM G.2b,
    # strapcal.fit.parameter_dof); ∞ where that k is 2 exactly; None with coverage_factors
    effective_dofs: tuple[float, ...] | None = None
    # the length groups whose own offset variances the σ rest on (no τ_c stated and
    # the plan's positions differ in length); None: not used, bias_instability stands
    bias_length_groups: tuple[BiasLengthGroup, ...] | None = None

    def parameter(self, name: str) -> PhysicalParameter:
        """The physical parameter `name` ("mu", "beta", "cross_w_1"...); KeyError if none."""
        for p in self.parameters:
            if p.name == name:
                return p
        raise KeyError(name)
