"""Results file: the stand's common offsets estimated with K (nuisance parameters).

Present when the service file's <accuracy estimate="..."> asked for them
(strapcal.analysis.nuisance): each estimated offset with its combined 1σ, the
parameters left out and why, and the correlation of the estimates.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

# Why an offset was left out: it does not act on the data (the table angle is logged),
# the fit's own terms absorb it, it acts like another offset, or the plan determines
# it worse than its prior.
LeftOutKind = Literal["not-acting", "absorbed", "collinear", "weak"]


@dataclass(frozen=True)
class StandOffset:
    """One estimated common offset of the stand (`name` in STAND_PARAMETERS spelling):
    `value` and its combined 1σ `sigma` (noise ⊕ bias instability ⊕ the stand errors
    not estimated), `prior` the 1σ of the common part before the fit, in `unit`
    (rad for the table angles, 1 for χ and the rate, relative)."""

    name: str
    value: float
    sigma: float
    prior: float
    unit: str


@dataclass(frozen=True)
class StandLeftOut:
    """A requested offset the regression did not estimate: why (`kind`) and the
    reason in words, with its numbers."""

    name: str
    kind: LeftOutKind
    reason: str


@dataclass(frozen=True)
class StandEstimate:
    """The nuisance stand parameters of the regression. `correlation` (E, E) of the
    estimates in `offsets` order; `condition_number` of their normal matrix scaled
    by the priors (the observability check). Every K covariance of the file then
    holds the uncertainty of these estimates instead of their prior."""

    offsets: tuple[StandOffset, ...]
    left_out: tuple[StandLeftOut, ...]
    correlation: tuple[tuple[float, ...], ...]
    condition_number: float
