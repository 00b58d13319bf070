"""The features' partial derivatives on a plan's inputs, evaluated once per design.

`strapcal.analysis.plan_design.feature_increment` forms dX = Σ_k ∂φ/∂x_k·dx_k for
each stand parameter's ∂R/∂s in turn (8 of them, in four sections of a
calibration), always on the same R of the same design: the monomials ∂φ/∂x_k
(e·x^(e−1)) do not depend on dR, so they are evaluated once for a design's R and
kept beside it. R is a design's read-only array (strapcal.analysis.design_memo),
held here by reference and compared with `is`, so a kept entry is never matched
by another array that reuses its id.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from strapcal.service.features import Feature, evaluate

KEEP = 8  # (R, features) pairs kept: a run uses a few designs × feature sets
# (R, features, [(j, k, e·∂-monomial (m,))]) most recent first
_KEPT: list[tuple[np.ndarray, tuple[Feature, ...], list[tuple[int, int, np.ndarray]]]] = []


def partials(features: Sequence[Feature], R: np.ndarray) -> list[tuple[int, int, np.ndarray]]:
    """(j, k, e·x^(e−1)·(the other factors)) for every feature j with an exponent e ≥ 1
    of input k, in (j, k) order: ∂φ_j/∂x_k at every row of R (units of φ_j per unit
    of x_k). Kept for a read-only R (a design's); computed afresh for any other."""
    feats = tuple(features)
    for kept_R, kept_f, value in _KEPT:
        if kept_R is R and kept_f == feats:
            return value
    value = []
    for j, f in enumerate(feats):
        for k, e in enumerate(f.exponents):
            if e == 0:
                continue
            lowered = list(f.exponents)
            lowered[k] -= 1
            value.append((j, k, e * evaluate((Feature(tuple(lowered)),), R)[:, 0]))
    if not R.flags.writeable:  # a writable R could change under the kept entry
        _KEPT.insert(0, (R, feats, value))
        del _KEPT[KEEP:]
    return value
