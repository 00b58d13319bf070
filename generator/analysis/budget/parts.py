"""The parts of a regression parameter's combined uncertainty, side by side.

The fit's covariance (strapcal.analysis.uncertainty) is the sum of the white-noise,
the position-constant offset (bias instability ⊕ quantisation), the stand and, where
the service file gives a temperature accuracy, the temperature-reading parts;
each goes through the same Jacobian of the physical view (delta method, β relative
as the budget reports it), so the parts add in quadrature to the printed σ.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence

import numpy as np
from strapcal import results as R
from strapcal.analysis.regression_errors import PARAMETERS, physical_jacobian
from strapcal.fit.channels import ChannelFit
from strapcal.model.reference_row import fold_matrix
from strapcal.results import CANONICAL_FEATURES


def combined_parts(
    fit: ChannelFit, nominal: tuple[float, float], t_ref: float | None = None
) -> dict[str, np.ndarray]:
    """Per part ("noise", "bias", "stand", "total", and "temperature" where the fit
    has a temperature-reading part): the 1σ of each physical parameter
    (PARAMETERS[kind] order, then the paper angles where defined; β relative, others
    SI); `nominal` the channel's nominal (α_X0, α_Z0), rad; at `t_ref` (K) where the
    row has temperature features, as the results state the parameters (None: 0 K)."""
    if t_ref is None:
        lin = [fit.features.index(n) for n in CANONICAL_FEATURES]
        _, J = physical_jacobian(fit.kind, fit.coefficients[lin], nominal, paper=True)
    else:  # the T^k·g features folded in at T_ref (strapcal.model.reference_row)
        S = fold_matrix(fit.features, t_ref)
        _, J = physical_jacobian(fit.kind, S @ fit.coefficients, nominal, paper=True)
    total = fit.covariance
    noise = fit.noise_covariance if fit.noise_covariance is not None else total
    bias = fit.correlated_covariance if fit.correlated_covariance is not None else 0.0 * total
    temperature = fit.temperature_covariance
    stand = total - noise - bias if temperature is None else total - noise - bias - temperature
    parts = [("noise", noise), ("bias", bias), ("stand", stand), ("total", total)]
    if temperature is not None:  # the temperature-reading error, its own part
        parts.append(("temperature", temperature))
    out = {}
    for name, C in parts:
        Cl = C[np.ix_(lin, lin)] if t_ref is None else S @ C @ S.T
        out[name] = np.sqrt(np.maximum(np.einsum("pi,ij,pj->p", J, Cl, J), 0.0))
    return out


def combined_parameter_errors(
    errors: Sequence[R.ParameterErrors], parts: dict[str, np.ndarray]
) -> list[R.ParameterErrors]:
    """`errors` (one channel, PARAMETERS order) with σ_stand under the stand-error
    model, σ_bias_instability, σ_total and, where there is one, σ_temperature from
    `parts`."""
    out = []
    for k, e in enumerate(errors):
        out.append(
            dataclasses.replace(
                e,
                sigma_stand=float(parts["stand"][k]),
                sigma_bias_instability=float(parts["bias"][k]),
                sigma_total=float(parts["total"][k]),
                sigma_temperature=(
                    float(parts["temperature"][k]) if "temperature" in parts else None
                ),
            )
        )
    return out


__all__ = ["PARAMETERS", "combined_parameter_errors", "combined_parts"]
