"""The condition number a hand-held fit reports: the regression's (strapcal.fit.solve).

The information matrix JᵀWJ mixes units (counts per m/s², per rad/s, rad of the
orientations), so its own condition number is the ratio of those units: 1e16 on the
MPU-6050 recording, at rounding level and different on every LAPACK kernel. Scaled
to unit diagonal it is the weighted design with unit-norm columns, whose 2-norm
condition √(λ_max/λ_min) is what the stand fits print.
"""

from __future__ import annotations

import numpy as np


def design_condition(info: np.ndarray) -> float:
    """√(λ_max/λ_min) of `info` (JᵀWJ) scaled to unit diagonal (dimensionless; ∞ when
    it is singular)."""
    d = np.sqrt(np.diag(info))
    lam = np.linalg.eigvalsh(info / np.outer(d, d))
    return float(np.sqrt(lam[-1] / lam[0])) if lam[0] > 0.0 else float("inf")
