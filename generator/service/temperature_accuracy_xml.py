"""XML to `TemperatureAccuracy`: <stand><temperature-accuracy> (module
strapcal.service.temperature_accuracy)."""

from __future__ import annotations

import math

from lxml import etree
from strapcal.errors import StrapcalError
from strapcal.service.temperature_accuracy import DEFAULT_MODEL, MODELS, TemperatureAccuracy
from strapcal.service.xmlsafe import child, quantity, where


def temperature_accuracy_from_xml(stand: etree._Element | None, path: str) -> TemperatureAccuracy:
    """The `TemperatureAccuracy` of <stand>'s <temperature-accuracy> (absent: exact);
    StrapcalError with the file and line for a negative value or an unknown model."""
    elem = None if stand is None else child(stand, "temperature-accuracy")
    if elem is None:
        return TemperatureAccuracy()
    sigma = quantity(elem, "temperature-interval", path)  # refuses NaN / INF
    if not math.isfinite(sigma) or sigma < 0.0:
        raise StrapcalError(
            path, where(elem), f"temperature-accuracy is {sigma:g} K: it must be finite and ≥ 0"
        )
    model = elem.get("model", DEFAULT_MODEL)
    if model not in MODELS:
        raise StrapcalError(
            path,
            where(elem),
            f"temperature-accuracy model {model!r}: use common, per-position or both",
        )
    return TemperatureAccuracy(sigma, model, int(elem.sourceline or 0))
