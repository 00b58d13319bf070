"""The apply model: what the on-board computer needs to turn readings into the
physical vector. Built from the fit, stored in the results file, read by
`strapcal.apply` (the Python reference) and by the C / Ada emitters.
"""

from __future__ import annotations

from dataclasses import dataclass

# The status of one apply call; the generated C and Ada number theirs alike.
STATUS_OK = 0
STATUS_TOO_FEW_CHANNELS = 1  # the healthy channels do not determine every unknown
STATUS_NONFINITE_INPUT = 2  # a healthy reading or an auxiliary input is NaN or infinite
STATUS_BAD_MASK = 3  # the mask has a bit at or above the channel count
STATUS_OUT_OF_RANGE = 4  # an input beyond its limit, or the output beyond output_range
STATUS_NOT_CONVERGED = 5  # Gauss-Newton: last step above tolerance, pivot, or divergence
STATUS_RESIDUAL_TOO_LARGE = 6  # chi^2 of the used channels above the threshold
STATUS_NAMES = (
    "OK",
    "TOO_FEW_CHANNELS",
    "NONFINITE_INPUT",
    "BAD_MASK",
    "OUT_OF_RANGE",
    "NOT_CONVERGED",
    "RESIDUAL_TOO_LARGE",
)


@dataclass(frozen=True)
class ApplyRow:
    """One channel's K row: reading = Σ coefficients[j] · feature_j(inputs).

    Feature names follow `strapcal.service.features` ("1", "a_x", "w_x^2*w_y").
    Coefficients are in reading units per SI unit of the feature.
    """

    channel: str
    features: tuple[str, ...]
    coefficients: tuple[float, ...]


@dataclass(frozen=True)
class MaskTable:
    """The linear solve for one admissible set of healthy channels.

    `mask` has bit c set when channel c (device order) is healthy. `pinv` is
    (len(unknowns) × len(channels)): the pseudo-inverse of the linear block of the
    healthy rows with respect to the unknowns, zero in the columns of unhealthy
    channels.
    """

    mask: int
    pinv: tuple[tuple[float, ...], ...]


@dataclass(frozen=True)
class ApplyLimits:
    """What makes a status OK mean something (derived in `strapcal.model.apply.limits`).

    `residual_sigma` (per channel, reading units): the fit's residual σ per sample,
    the calibration's noise. `output_range` (per unknown, SI): OK only when
    |x_u| <= output_range[u]. `auxiliary_range` (per auxiliary input, SI): larger
    inputs are OUT_OF_RANGE. `chi2_threshold[d - 1]`: the largest admissible
    Σ (r_c/σ_c)² over the used channels when they exceed the unknowns by d
    (upper quantile `false_alarm` of χ²_d). `step_tolerance` (reading units): the
    largest admissible scaled last Gauss–Newton step.
    """

    residual_sigma: tuple[float, ...]
    output_range: tuple[float, ...]
    auxiliary_range: tuple[float, ...]
    chi2_threshold: tuple[float, ...]
    step_tolerance: float
    false_alarm: float


@dataclass(frozen=True)
class ApplyModel:
    """Everything the apply step uses.

    `unknowns`: inputs solved for (of "a_x".."w_z", "T"), in this order in the
    output vector. `auxiliary`: inputs some row uses that no channel senses (the
    caller supplies them, e.g. acceleration for a rate-only unit). `masks`: every
    admissible mask, the all-healthy mask first. `redundant`: a health mask is an
    input of the generated API. `limits`: the status thresholds (None only in a
    results file written before they existed: such a model cannot be applied).
    """

    channels: tuple[str, ...]
    unknowns: tuple[str, ...]
    auxiliary: tuple[str, ...]
    rows: tuple[ApplyRow, ...]
    masks: tuple[MaskTable, ...]
    gauss_newton_steps: int
    redundant: bool
    limits: ApplyLimits | None = None
