"""The stand errors' part of a model-corrected canonical value, taken jointly.

A stand error moves the canonical position means (∂Ȳ_k/∂s, eq. 12) and, through the
regression, the higher-degree coefficients the correction removes (δK̂ = g·δs,
`strapcal.analysis.stand_covariance`). The two act on the corrected value
p' = f(Ȳ − Φ·K̂_nl) together, δp' = Ay·(∂Ȳ/∂s)·δs − A·δK̂_nl (Ay = J·H, A = Ay·Φ,
strapcal.analysis.canonical.correction), so they are propagated as one sum, not as
two independent parts (which double counts what the correction cancels):

* common offset, var f_c·δs²:   (Ay·G_s − A·Σ_q g_q,s)²;
* per position q, var f_i·δs²:  Σ_q (Ay_q·G_q,s·[q canonical] − A·g_q,s)²,

G the canonical means' sensitivities (`mean_sensitivities`), g_q,s the regression's
response to position q's error (`PositionSums.gain`), both linearised at the row.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
from strapcal.analysis.canonical.correction import HigherDegree
from strapcal.analysis.canonical.correction_rows import corrected_rows
from strapcal.analysis.canonical.derivatives import mean_sensitivities
from strapcal.analysis.canonical.formulas import PHYSICAL_NAMES
from strapcal.analysis.canonical.method import CanonicalResult
from strapcal.analysis.canonical.positions import CanonicalSubset
from strapcal.analysis.design_products import shared_position_sums, stand_response
from strapcal.analysis.plan_design import plan_design, rate_immune
from strapcal.fit.channels import ChannelFit, uses_temperature
from strapcal.fit.collect import Collected
from strapcal.results import STAND_PARAMETERS
from strapcal.service import ServiceFile
from strapcal.service.stand_model import stand_split


def stand_sensitivities(
    service: ServiceFile,
    data: Collected,
    fits: Sequence[ChannelFit],
    subset: CanonicalSubset,
    result: CanonicalResult,
    higher: Mapping[str, HigherDegree],
    rates: Mapping[str, float] | None,
) -> dict[str, np.ndarray]:
    """channel → (7, S, P) ∂p'/∂s_q: each physical parameter's (PHYSICAL_NAMES) change
    per unit of stand parameter s (STAND_PARAMETERS, their SI unit) at plan position q
    (plan order) of the corrected canonical value (module doc: own_q), in the
    parameter's unit (β absolute; α_X NaN where undefined); a common offset moves it
    by the sum over q. Only channels with a higher-degree part."""
    if not higher:
        return {}
    immune = rate_immune(service)
    design = plan_design(
        service, with_temperature=uses_temperature(service), temperatures=data.mean_temperature
    )
    index = {p.name: k for k, p in enumerate(service.plan.positions)}
    out = {}
    for ch, fit, row in corrected_rows(service, fits, subset, result, higher):
        feats, nl, Ay, A, positions = row.features, row.nonlinear, row.Ay, row.A, row.positions
        # the gain of the fit as made: its fixed terms are not estimated
        ps = shared_position_sums(design, feats, f"channel {fit.channel}", fit.fixed)
        G = mean_sensitivities(immune.stand, positions, np.array(ch.k_row), dict(rates or {}))
        where = np.array([index[p.position] for p in positions])
        own_all = np.zeros((len(PHYSICAL_NAMES), len(STAND_PARAMETERS), ps.counts.size))
        for s in range(len(STAND_PARAMETERS)):
            b = stand_response(design, feats, fit.coefficients, s)
            g = ps.gain(b)[:, nl]  # (P, nl): δK̂_nl per unit error at each position
            own = -(A @ g.T)  # (7, P): each position's error through the correction
            np.add.at(own.T, where, (Ay * G[:, s]).T)  # …and through its own mean
            own_all[:, s, :] = own
        if row.fixed is not None:
            own_all[PHYSICAL_NAMES.index("alpha_x")] = np.nan
        out[ch.channel] = own_all
    return out


def joint_stand(
    service: ServiceFile,
    data: Collected,
    fits: Sequence[ChannelFit],
    subset: CanonicalSubset,
    result: CanonicalResult,
    higher: Mapping[str, HigherDegree],
    rates: Mapping[str, float] | None,
) -> dict[str, np.ndarray]:
    """channel → (7, 8) 1σ of each physical parameter (PHYSICAL_NAMES) per stand
    parameter (STAND_PARAMETERS) of the corrected canonical value (module doc), in
    the parameter's unit (β absolute); only channels with a higher-degree part."""
    stand = rate_immune(service).stand
    out = {}
    sens = stand_sensitivities(service, data, fits, subset, result, higher, rates)
    for cid, own_all in sens.items():
        sig = np.zeros((len(PHYSICAL_NAMES), len(STAND_PARAMETERS)))
        for s, name in enumerate(STAND_PARAMETERS):
            delta = float(getattr(stand.accuracy, name))
            if delta == 0.0:
                continue
            fc, fi = stand_split(stand, name)
            own = own_all[:, s, :]
            var = fc * (own.sum(axis=1) ** 2) + fi * np.sum(own**2, axis=1)
            sig[:, s] = np.sqrt(var) * delta
        # α_X undefined (stand_sensitivities): no σ
        if np.isnan(own_all[PHYSICAL_NAMES.index("alpha_x")]).all():
            sig[PHYSICAL_NAMES.index("alpha_x")] = np.nan
        out[cid] = sig
    return out
