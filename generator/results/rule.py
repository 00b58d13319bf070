"""The verdict rule, in one place: the calibration applies it, every reader of a
results file re-applies it to the values it reads."""

from __future__ import annotations

import math


def passes(value: float, nominal: float, tolerance: float | None) -> bool | None:
    """A parameter passes iff its estimate is finite and |value − nominal| ≤ tolerance
    (same units); None without a tolerance. A NaN or infinite estimate fails."""
    if tolerance is None:
        return None
    return bool(math.isfinite(value) and abs(value - nominal) <= tolerance)
