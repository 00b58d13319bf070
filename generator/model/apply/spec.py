"""The apply model: what the on-board computer needs to turn readings into the
physical vector. Built from the fit, stored in the results file, read by
`strapcal.apply` (the Python reference) and by the C / Ada emitters.
"""

from __future__ import annotations

from dataclasses import dataclass

STATUS_OK = 0
STATUS_TOO_FEW_CHANNELS = 1
STATUS_NONFINITE_INPUT = 2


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
class ApplyModel:
    """Everything the apply step uses.

    `unknowns`: inputs solved for (of "a_x".."w_z", "T"), in this order in the
    output vector. `auxiliary`: inputs some row uses that no channel senses (the
    caller supplies them, e.g. acceleration for a rate-only unit). `masks`: every
    admissible mask, the all-healthy mask first. `redundant`: a health mask is an
    input of the generated API.
    """

    channels: tuple[str, ...]
    unknowns: tuple[str, ...]
    auxiliary: tuple[str, ...]
    rows: tuple[ApplyRow, ...]
    masks: tuple[MaskTable, ...]
    gauss_newton_steps: int
    redundant: bool
