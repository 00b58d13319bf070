"""ν_eff of each printed σ of a regression row (GUM G.4.1, eq. G.2b).

A parameter's combined variance u_c² is the sum of its parts' variances, each part
the row's covariance part taken through the same map as the total (linear for the
K coefficients, the delta method's Jacobian for the physical view): white noise
(ν_w), the position-constant offset (ν_b, Type A only when the data's bias
instability is used; by length group where each group has its own variance,
strapcal.analysis.bias_length, each part with its ν), the sample clock's rate error
where the turns rest on it (Type A, ν_c of strapcal.fit.sample_clock) and the rest
(stand, temperature reading, datasheet figures: Type B, ν = ∞). The parts' ν come
from strapcal.analysis.dof (on the fit).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np
from strapcal.fit.channels import ChannelFit
from strapcal.results.coverage import effective_dof


def _dof_list(
    total: np.ndarray,
    noise: np.ndarray,
    offsets: list[np.ndarray],
    dofs: list[float],
    fit: ChannelFit,
) -> list:
    out = []
    for j, (uc, un) in enumerate(zip(total, noise)):
        ub = [float(part[j]) for part in offsets]
        known = float(un) ** 2 + sum(u**2 for u in ub)
        rest = math.sqrt(max(float(uc) ** 2 - known, 0.0))
        out.append(effective_dof([un, *ub, rest], [fit.noise_dof, *dofs, math.inf]))
    return out


def parameter_dofs(
    fit: ChannelFit,
    sigmas: Sequence[float] | np.ndarray,
    view: Callable[[np.ndarray], Sequence[float] | np.ndarray],
) -> list[float]:
    """ν_eff of each of `sigmas` (the total σ of some view of the row), `view(C)`
    that view's σ from a covariance part C; ∞ where the fit keeps no parts."""
    zero = np.zeros_like(fit.covariance)
    bias = fit.correlated_covariance if fit.correlated_covariance is not None else zero
    # the offset part as one (its ν bias_dof) or by length group, each with its ν
    groups = fit.bias_parts if fit.bias_parts is not None else ((bias, fit.bias_dof),)
    if fit.clock_part is not None:  # a Type A part like the offsets: its own ν
        groups = (*groups, fit.clock_part)
    dofs = [nu for _, nu in groups]
    if fit.noise_covariance is None or (math.isinf(fit.noise_dof) and all(map(math.isinf, dofs))):
        return [math.inf] * len(sigmas)
    noise = np.asarray(view(fit.noise_covariance), dtype=float)
    parts = [np.asarray(view(C), dtype=float) for C, _ in groups]
    return _dof_list(np.asarray(sigmas, dtype=float), noise, parts, dofs, fit)


def coefficient_dofs(fit: ChannelFit) -> list[float]:
    """ν_eff of each K coefficient's σ (√ of the covariance's diagonal), as
    `parameter_dofs` for the identity view."""
    total = np.sqrt(np.maximum(np.diag(fit.covariance), 0.0))

    def diag(C: np.ndarray) -> np.ndarray:
        return np.sqrt(np.maximum(np.diag(C), 0.0))

    return parameter_dofs(fit, total, diag)
