"""The temperature logged in the raw data, gathered over the run in one pass.

The measured environmental conditions of the certificate (ISO/IEC 17025 7.8.4.1 a):
lowest, mean and highest of every finite logged value (K), whether or not the
model uses temperature. Non-finite values are corrupt samples, counted elsewhere.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from strapcal.results import LoggedTemperature


@dataclass
class TemperatureLog:
    """Running minimum, maximum, sum and count of logged temperatures (K)."""

    minimum: float = math.inf
    maximum: float = -math.inf
    total: float = 0.0
    samples: int = 0

    def add(self, values: np.ndarray) -> None:
        """Take in one chunk's logged temperatures (K); non-finite values are skipped."""
        v = np.asarray(values, dtype=float)
        v = v[np.isfinite(v)]
        if v.size:
            self.minimum = min(self.minimum, float(v.min()))
            self.maximum = max(self.maximum, float(v.max()))
            self.total += float(v.sum())
            self.samples += int(v.size)

    def record(self) -> LoggedTemperature | None:
        """The results record; None when the data logged no temperature."""
        if not self.samples:
            return None
        mean = min(max(self.total / self.samples, self.minimum), self.maximum)  # rounding
        return LoggedTemperature(self.minimum, mean, self.maximum, self.samples)
