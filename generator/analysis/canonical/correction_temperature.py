"""The temperature-reading error's part of a model-corrected canonical value.

The canonical value of a row with temperature features is the strict formulas on
the means with the higher-degree part removed beyond T_ref,
p' = f(Ȳ − Φ(T)·K̂_nl(T)) (strapcal.analysis.canonical.correction). The readings
do not depend on the temperature the fit reads, but both terms of the correction
do: an error δT_q of the temperature read at position q (strapcal.service.
temperature_accuracy) moves

* its mean features, δφ̄_q = (∂φ̄_q/∂T)·δT_q, so the part removed at a canonical
  position q moves by b̄_q·δT_q, b̄_q = (∂φ̄_q/∂T)·K_nl (a T^k·g term gives
  k·T^{k−1}·g; the features without T give 0, so b̄_q = (∂X/∂T)·K over the whole row);
* the regression's higher-degree coefficients: the features move, the readings do
  not, so δK̂ = −(XᵀX)⁻¹Xᵀ·δX·K̂, i.e. δK̂_nl = −g_q·δT_q with g_q the least squares
  response to a reading increment b = (∂X/∂T)·K at q (`PositionSums.gain`, as for
  the regression's own part, strapcal.analysis.stand_covariance, where the sign
  does not matter; here it does, the two terms partly cancel).

So δp' = Σ_q own_q·δT_q with own_q = −Ay_q·b̄_q·[q canonical] + A·g_q (Ay = J·H,
A = Ay·Φ), and under the accuracy's split (common fraction f_c, per-position f_i)

    u²_T(p') = σ_T²·(f_c·(Σ_q own_q)² + f_i·Σ_q own_q²)                 (GUM 5.1.2).

T_ref is held at its stated value: where it is the mean read temperature it moves
with the errors too, but the value stated at T_ref and the truth at T_ref then move
alike (∂p'/∂T_ref = ∂p/∂T_ref, the row's T slope), so the error of the stated value
does not depend on it to first order; the regression's part holds T_ref the same way.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
from strapcal.analysis.canonical.correction import HigherDegree
from strapcal.analysis.canonical.correction_rows import corrected_rows
from strapcal.analysis.canonical.formulas import PHYSICAL_NAMES
from strapcal.analysis.canonical.method import CanonicalResult
from strapcal.analysis.canonical.positions import CanonicalSubset
from strapcal.analysis.design_products import shared_position_sums, stand_response
from strapcal.analysis.plan_design import plan_design
from strapcal.fit.channels import ChannelFit, uses_temperature
from strapcal.fit.collect import Collected
from strapcal.service import ServiceFile


def temperature_sensitivities(
    service: ServiceFile,
    data: Collected,
    fits: Sequence[ChannelFit],
    subset: CanonicalSubset,
    result: CanonicalResult,
    higher: Mapping[str, HigherDegree],
) -> dict[str, np.ndarray]:
    """channel → (7, P) ∂p'/∂T_q: each physical parameter's (PHYSICAL_NAMES) change
    per K of error in the temperature read at plan position q (plan order), in the
    parameter's unit per K (β absolute; α_X NaN where undefined); only channels with
    a higher-degree part and a design that reads T (module doc)."""
    if not higher or not uses_temperature(service):
        return {}
    design = plan_design(service, with_temperature=True, temperatures=data.mean_temperature)
    if design.dT is None:
        return {}
    index = {p.name: k for k, p in enumerate(service.plan.positions)}
    out = {}
    for ch, fit, row in corrected_rows(service, fits, subset, result, higher):
        feats, nl, Ay, A = row.features, row.nonlinear, row.Ay, row.A
        ps = shared_position_sums(design, feats, f"channel {fit.channel}", fit.fixed)
        b = stand_response(design, feats, fit.coefficients, None)  # (m,) per K
        bbar = np.add.reduceat(ps.w * b, ps.starts) / ps.counts  # (P,): b̄_q
        own = A @ ps.gain(b)[:, nl].T  # (7, P): through K̂_nl (δK̂_nl = −g·δT)
        where = np.array([index[p.position] for p in row.positions])
        np.add.at(own.T, where, -(Ay * bbar[where]).T)  # …and through φ̄ of the mean
        if row.fixed is not None:
            own[PHYSICAL_NAMES.index("alpha_x")] = np.nan
        out[ch.channel] = own
    return out


def temperature_sigma(
    service: ServiceFile, sensitivities: Mapping[str, np.ndarray]
) -> dict[str, np.ndarray]:
    """channel → (7,) u_T of each physical parameter (PHYSICAL_NAMES; its unit, β
    absolute) at the service file's temperature accuracy and split (module doc);
    empty where the accuracy is 0 (exact: no part)."""
    acc = service.stand.temperature_accuracy
    if acc.sigma == 0.0:
        return {}
    fc, fi = acc.variance_split()
    out = {}
    for cid, own in sensitivities.items():
        var = fc * own.sum(axis=1) ** 2 + fi * np.sum(own**2, axis=1)
        out[cid] = np.sqrt(var) * acc.sigma
    return out
