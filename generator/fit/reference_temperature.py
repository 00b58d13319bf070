"""Which temperature a run's physical parameters are stated at (T_ref).

A channel whose K row has temperature features (T, T·ω_x, …, T absolute) has
μ, β and its angles depend on T; stated at T = 0 K they would be an extrapolation
far outside the run. They are stated at the mean temperature logged over the run
(the service file states no reference temperature), else, with nothing logged, at
the mean of the positions' temperatures the fit used. A run with no temperature
feature has no T_ref: its parameters do not depend on T.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from strapcal.fit.channels import ChannelFit
from strapcal.model.reference_row import has_temperature_terms
from strapcal.results import LoggedTemperature, ReferenceTemperature


def reference_temperature(
    fits: Sequence[ChannelFit],
    logged: LoggedTemperature | None,
    position_temperatures: Mapping[str, float],
) -> ReferenceTemperature | None:
    """T_ref (K) and its source for the physical parameters of `fits`; None when no
    accelerometer or gyro row has a temperature feature or no temperature is known."""
    if not any(
        f.kind in ("accelerometer", "gyro") and has_temperature_terms(f.features) for f in fits
    ):
        return None
    if logged is not None:
        return ReferenceTemperature(float(logged.mean), "logged-mean")
    values = [float(t) for t in position_temperatures.values()]
    if not values:
        return None
    return ReferenceTemperature(sum(values) / len(values), "plan-mean")
