"""What several sections compute alike from one plan design, computed once.

A calibration's combined σ (strapcal.analysis.within_position,
strapcal.analysis.stand_covariance), its canonical stand correction and its
nuisance maps each ask, per channel, for the same position sums of the features
(`plan_design.position_sums`: the features, (XᵀWX)⁻¹ by QR, the position means)
and for the same response b_s = (∂X/∂s)·K of the row to each stand parameter
(`plan_design.feature_increment`). Both depend only on the design, the features,
the fixed terms and K, so they are kept beside the design: matched on the very
design object (`is`; a kept design is read-only, strapcal.analysis.design_memo)
and on the features, the fixed terms and K's bytes. The values are those the
functions return (the same computation, once), made read-only for every caller.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from strapcal.analysis.plan_design import (
    PlanDesign,
    PositionSums,
    feature_increment,
    position_sums,
)
from strapcal.service.features import Feature

KEEP = 96  # a run: ≈ 6 channels × 9 sources (responses) and their position sums
_KEPT: list[tuple[PlanDesign, tuple[Any, ...], Any]] = []


def _kept(design: PlanDesign, key: tuple[Any, ...]) -> Any:
    for kept_design, kept_key, value in _KEPT:
        if kept_design is design and kept_key == key:
            return value
    return None


def _keep(design: PlanDesign, key: tuple[Any, ...], value: Any) -> None:
    if design.R.flags.writeable:  # not a kept design: it could change under the entry
        return
    _KEPT.insert(0, (design, key, value))
    del _KEPT[KEEP:]


def shared_position_sums(
    design: PlanDesign, features: Sequence[Feature], where: str, fixed: Sequence[str] = ()
) -> PositionSums:
    """`plan_design.position_sums(design, features, where, fixed)`, once per design,
    features and fixed terms (`where` names the channel in an error: a failing
    call keeps nothing, so the next one fails with its own name)."""
    key = ("sums", tuple(features), tuple(fixed))
    found = _kept(design, key)
    if found is not None:
        return found
    ps = position_sums(design, features, where, fixed)
    for field in vars(ps).values():
        if isinstance(field, np.ndarray):
            field.setflags(write=False)
    _keep(design, key, ps)
    return ps


def stand_response(
    design: PlanDesign, features: Sequence[Feature], coefficients: Any, source: int | None
) -> np.ndarray:
    """b = (∂X/∂s)·K (m,), reading units per unit of stand parameter `source` (the
    index into design.dR, STAND_PARAMETERS order) or, for None, per K of a
    temperature-reading error (design.dT); K = `coefficients` (F,)."""
    K = np.asarray(coefficients, dtype=float)
    key = ("b", tuple(features), source, K.shape, K.tobytes())
    found = _kept(design, key)
    if found is not None:
        return found
    dR = design.dT if source is None else design.dR[source]
    if dR is None:
        raise ValueError("the design has no temperature increment")
    b = feature_increment(features, design.R, dR) @ K
    b.setflags(write=False)
    _keep(design, key, b)
    return b
