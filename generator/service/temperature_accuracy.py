"""How accurate the temperature the fit reads is: `<stand><temperature-accuracy>`.

The fit takes each position's temperature from the data's temperature log, else the
plan's set temperature (strapcal.fit.collect). Either may differ from the device's
true temperature: a thermometer's calibration error, a chamber off its set point.
`<temperature-accuracy unit="K" model="both">0.2</temperature-accuracy>` gives the
1σ of that reading error, split like the table's stand accuracies
(strapcal.service.stand_model): ``common`` one offset for the whole run (the
thermometer's calibration), ``per-position`` an independent error at every placement
(the chamber's set-point scatter), ``both`` (the default) half the variance each, so
one position's total 1σ is still the stated accuracy. Absent: 0 (exact), no σ
changes. Parsed by strapcal.service.temperature_accuracy_xml. The regression's σ
(strapcal.analysis.stand_covariance), the simulator and the Monte Carlo
(strapcal.simulate.temperature_error) read the split here.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

MODELS: tuple[str, ...] = ("common", "per-position", "both")
DEFAULT_MODEL = "both"


@dataclass(frozen=True)
class TemperatureAccuracy:
    """1σ error of the temperature the fit reads, K (0: exact), and how it acts:
    `model` "common", "per-position" or "both" (module doc); `line` in the file."""

    sigma: float = 0.0
    model: str = DEFAULT_MODEL
    line: int = 0

    def variance_split(self) -> tuple[float, float]:
        """(common, per-position) fractions of σ², adding up to 1 (module doc)."""
        if self.model == "common":
            return 1.0, 0.0
        if self.model == "per-position":
            return 0.0, 1.0
        if self.model == "both":
            return 0.5, 0.5
        raise ValueError(f"unknown temperature-accuracy model {self.model!r}")

    def parts(self) -> tuple[float, float]:
        """(common, per-position) 1σ, K: √(f·σ²) of each part."""
        fc, fi = self.variance_split()
        return math.sqrt(fc) * self.sigma, math.sqrt(fi) * self.sigma
