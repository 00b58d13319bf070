"""The parts a printed σ is made of, side by side, and the one that dominates.

A regression parameter's combined standard uncertainty (GUM 5.1.2) is white noise
⊕ the position-constant offset (bias instability, quantisation) ⊕ the stand errors
(`ParameterErrors`: sigma_noise, sigma_bias_instability, sigma_stand, their
sigma_total, the σ the fits section prints). A canonical value's is the noise of
the stated value ⊕ the stand errors (`CanonicalParameter`): for a model-corrected
value that noise is the position means' and the correction's together, with their
covariance (GUM 5.2.2), recorded as sigma_noise_corrected. Every renderer and
test takes the parts from here, so a part added to the budget is one more name
(the temperature-reading part is one only where the results have it).
"""

from __future__ import annotations

from collections.abc import Sequence

from strapcal.results.analyses import CanonicalParameter, ParameterErrors
from strapcal.results.document import Results

# The parts of ParameterErrors.sigma_total, in the order the budget prints them.
PARAMETER_PARTS: tuple[str, ...] = ("sigma_noise", "sigma_bias_instability", "sigma_stand")


def parameter_parts(e: ParameterErrors) -> tuple[str, ...]:
    """The fields of `e` whose quadrature sum is its sigma_total: PARAMETER_PARTS and,
    where the service file gives a temperature accuracy and the row reads T,
    sigma_temperature (kept apart from sigma_stand)."""
    return PARAMETER_PARTS + (() if e.sigma_temperature is None else ("sigma_temperature",))


def canonical_parts(p: CanonicalParameter) -> tuple[str, ...]:
    """The fields of `p` whose quadrature sum is its sigma_total: the noise of the
    stated value (sigma_noise_corrected where the value was corrected, else
    sigma_noise), sigma_stand and, where the service file gives a temperature accuracy
    and the value was corrected for T terms, sigma_temperature. A results file written before
    sigma_noise_corrected existed gives sigma_noise, which misses the correction's
    noise (its σ then need not add up)."""
    noise = "sigma_noise" if p.sigma_noise_corrected is None else "sigma_noise_corrected"
    temperature = () if p.sigma_temperature is None else ("sigma_temperature",)
    return (noise, "sigma_stand", *temperature)


def budget_index(r: Results, channel: str, parameter: str) -> int | None:
    """Index in `r.budget.parameters` of the entry of `channel`'s `parameter`; None
    when the results have no budget or the budget has no such entry."""
    if r.budget is None:
        return None
    for k, e in enumerate(r.budget.parameters):
        if e.channel == channel and e.parameter == parameter:
            return k
    return None


def dominant(record: ParameterErrors | CanonicalParameter, parts: Sequence[str]) -> str | None:
    """The field among `parts` of `record` with the largest σ (the first of equals);
    None when every part is 0 (a value held fixed: nothing to apportion)."""
    best = max(parts, key=lambda name: float(getattr(record, name)))
    return best if float(getattr(record, best)) > 0.0 else None


__all__ = ["PARAMETER_PARTS", "budget_index", "canonical_parts", "dominant", "parameter_parts"]
