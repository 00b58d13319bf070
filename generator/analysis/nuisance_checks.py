"""The joint fit's own checks: outlier flags and model adequacy from the joint
residuals and what the joint error model predicts for them (issue 11, items 2 and 6;
strapcal.analysis.nuisance).

The joint fit (strapcal.analysis.nuisance_gls) writes each position's mean residual
r = r̄ − Q_E·ĉ_E, ĉ_E = Hc·r̄, Hc = (Q_EᵀΣ⁺Q_E)⁻¹Q_EᵀΣ⁺: the GLS residual of the
stacked per-channel residual means r̄ = Q_E·c_E + e after the estimated common offsets
E. With A = I − Q_E·Hc (A·Q_E = 0, so the true offsets E do not reach r),

    r = A·e,   V = Cov r = A·Σ_law·Aᵀ,

Σ_law = Cov e under every source the joint fit carries — white noise, each channel's
position-constant bias ⊕ quantisation, each position's own stand errors, the common
offsets not estimated — at the σ the joint covariance is taken under (the length
groups' √share where a channel has them, strapcal.analysis.nuisance_length.bias_law;
the GLS prior otherwise). With Σ_law = Σ this is Σ − Q_E(Q_EᵀΣ⁺Q_E)⁻¹Q_Eᵀ.

* Offset flag (strapcal.fit.position_flags.reflag): |r_p| against k·√V_pp. The
  scatter rule is the main path's: the spread about each position's mean is the per-
  channel fit's (the joint fit moves the means only), so each row's RMS is rewritten
  √(RMS² − r̄_p² + r_p²) and the within-position stand term is the main path's.
* Adequacy, per channel i, in the complement of its normal equations' directions
  n_p·x̄_p (U (P, P − F) an orthonormal basis of it): z = Uᵀr_i, W = UᵀV_iiU,
  T_i = zᵀW⁺z at ν_i = rank W. z ~ N(0, W) under the model, so T_i ~ χ²(ν_i) exactly.
  Those F directions are where the channel's own fit put its residual to zero: exactly
  at the statics, and to within the features' spread inside a turn elsewhere (V_ii's
  eigenvalues there are 1e-13…4e-9 of the largest on bib and bdus-d, against ≥ 1e-4
  for the rest), so they hold no data worth testing and a pseudo-inverse's rank would
  depend on where its cut fell in them. ν_i = P − F as on the main path, less any
  direction the estimated offsets E take from this channel alone (W singular there:
  a one-channel device; W⁺ drops eigenvalues below RCOND of the largest, on the
  unit-diagonal scaling: strapcal.analysis.adequacy, the main path's test too). The
  offsets' dof is shared by the channels that determine them, so a per-channel T
  keeps all of its P − F; the channels' T are correlated through ĉ_E and are not
  summed. A per-channel statistic keeps the results file's
  per-channel verdict and names the channel whose model lacks a term (a whole-fit
  rᵀV⁺r at Σ(P − F_i) − |E| would not).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from strapcal.analysis.adequacy import adequacy
from strapcal.analysis.nuisance_gls import Sources, residual_covariance
from strapcal.analysis.plan_design import PlanDesign
from strapcal.analysis.within_position import within_position_var
from strapcal.fit.channels import ChannelFit
from strapcal.fit.position_flags import PositionResidual, reflag
from strapcal.service import ServiceFile
from strapcal.service.features import parse_feature


@dataclass(frozen=True)
class JointChecks:
    """Per channel (the joint fit's order): `sigma` (P,) the 1σ of each position's
    joint mean residual (reading units, plan order), `adequacy` (T, ν, p)."""

    sigma: list[np.ndarray]
    adequacy: list[tuple[float, int, float]]


def residual_law_covariance(
    src: Sources, E: Sequence[int], Sinv: np.ndarray, bias_sd: np.ndarray | None = None
) -> np.ndarray:
    """V = A·Σ_law·Aᵀ (module doc), (C·P, C·P) reading units²: `E` the estimated common
    offsets (indices), `Sinv` the GLS's Σ⁺ for that E, `bias_sd` (C·P,) the σ of the
    channels' position offsets the covariance is taken under (None: the GLS prior)."""
    E = list(E)
    law = src
    if bias_sd is not None:
        sd = src.sd.copy()
        sd[src.shared :] = bias_sd
        law = dataclasses.replace(src, sd=sd)
    S = residual_covariance(law, E)
    if not E:
        return S
    QE = src.q[:, E]
    Hc = np.linalg.solve(QE.T @ Sinv @ QE, QE.T @ Sinv)  # (E, C·P), as joint_fit's
    SH = S @ Hc.T  # (C·P, E)
    V = S - QE @ SH.T - SH @ QE.T + QE @ (Hc @ SH) @ QE.T
    return 0.5 * (V + V.T)


def joint_checks(
    src: Sources,
    E: Sequence[int],
    Sinv: np.ndarray,
    residuals: np.ndarray,
    bias_sd: np.ndarray | None = None,
) -> JointChecks:
    """The 1σ of every joint residual mean and each channel's adequacy (module doc):
    `residuals` (C·P,) the joint fit's r, the rest as `residual_law_covariance`."""
    V = residual_law_covariance(src, E, Sinv, bias_sd)
    C, P = len(src.white), src.white[0].shape[0]
    sigma, found = [], []
    for i in range(C):
        rows = slice(i * P, (i + 1) * P)
        Vi = V[rows, rows]
        sigma.append(np.sqrt(np.maximum(np.diag(Vi), 0.0)))
        # the bias columns' map into K₀_i is (XᵀWX)⁻¹·(n_p·x̄_p) (nuisance_maps): its
        # rows span the normal equations' directions
        bias_k = src.Kz[i][:, src.shared + i * P : src.shared + (i + 1) * P]
        found.append(adequacy(residuals[rows], Vi, bias_k.T))
    return JointChecks(sigma, found)


def joint_rows(
    service: ServiceFile,
    design: PlanDesign,
    fit: ChannelFit,
    mean: np.ndarray,
    sigma: np.ndarray,
) -> tuple[PositionResidual, ...]:
    """`fit`'s per-channel rows with the joint fit's mean residuals `mean` (P,, plan
    order, reading units), each RMS rewritten about the new mean (the spread about the
    mean kept) and flagged by `reflag` against `sigma` (P,, plan order: the joint 1σ)
    at the service file's k, with the main path's within-position stand term for the
    scatter rule (strapcal.analysis.within_position, at `fit`'s K) on `design`."""
    index = {p.name: k for k, p in enumerate(service.plan.positions)}
    k = np.array([index[r.position] for r in fit.positions])
    feats = tuple(parse_feature(f) for f in fit.features)
    where = f"channel {fit.channel}"
    inside = within_position_var(service, design, feats, fit.coefficients, where, fit.fixed)
    moved = []
    for r, m in zip(fit.positions, mean[k]):
        spread2 = max(r.rms_residual**2 - r.mean_residual**2, 0.0)
        rms = float(np.sqrt(spread2 + m * m))
        moved.append(dataclasses.replace(r, mean_residual=float(m), rms_residual=rms))
    return reflag(tuple(moved), sigma[k], service.model.residual_flag_sigma, inside[k])
