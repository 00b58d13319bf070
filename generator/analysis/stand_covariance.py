"""The stand errors' covariance of a regression row, under the service file's
stand-error model (strapcal.service.stand_model).

Data made on a stand whose parameter s is off by δs, fitted with the nominal design
X, moves the row by δK = (XᵀWX)⁻¹XᵀW·b_s·δs, b_s = (∂X/∂s)·K the change of each
row's prediction per unit of s (linearised; `strapcal.analysis.plan_design`).

* common offset: one δs for the run, var = f_c·δs²:
  C_c = Σ_s f_c,s·δs²·g_s g_sᵀ with g_s = (XᵀWX)⁻¹XᵀW b_s;
* independent per position: δs_p at each position p, var = f_i·δs²:
  C_i = Σ_s f_i,s·δs²·Σ_p g_ps g_psᵀ, g_ps = (XᵀWX)⁻¹X_pᵀW_p b_s,p.

The same propagation gives the part of each position's mean residual that the
stand errors leave (what the fit cannot absorb): the outlier flags and the
model-adequacy check expect it. All in reading units (K per feature unit).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from strapcal.analysis.plan_design import PlanDesign, feature_increment, position_sums
from strapcal.results import STAND_PARAMETERS
from strapcal.service import ServiceFile
from strapcal.service.features import Feature
from strapcal.service.stand_model import variance_split


@dataclass(frozen=True)
class StandCovariance:
    """`common` and `per_position` (F, F): the row's covariance from the two parts of
    the stand model; `residual_var` (P,): the variance of each plan position's mean
    residual that the stand errors leave, reading units²; `common_patterns` (k, P):
    the mean residuals one 1σ common offset of each stand parameter leaves (the
    same in every position's share of one draw: a pattern, not scatter), and
    `own_residual` (P, P): the per-position errors' covariance of the mean residuals
    (strapcal.analysis.bias_projection)."""

    common: np.ndarray
    per_position: np.ndarray
    residual_var: np.ndarray
    common_patterns: np.ndarray
    own_residual: np.ndarray

    @property
    def total(self) -> np.ndarray:
        """common + per_position."""
        return self.common + self.per_position


def stand_covariance(
    service: ServiceFile,
    design: PlanDesign,
    features: Sequence[Feature],
    coefficients: np.ndarray,
    where: str = "",
    fixed: Sequence[str] = (),
) -> StandCovariance:
    """The stand errors' covariance of the row `coefficients` over `features`
    (module doc), at the stand's 1σ accuracies and error model."""
    feats = tuple(features)
    K = np.asarray(coefficients, dtype=float)
    ps = position_sums(design, feats, where, fixed)
    w, starts, counts, xbar = ps.w, ps.starts, ps.counts, ps.xbar
    n_pos = starts.shape[0]
    acc = service.stand.accuracy
    F = len(feats)
    common, indep = np.zeros((F, F)), np.zeros((F, F))
    resid = np.zeros(n_pos)
    patterns, own = [], np.zeros((n_pos, n_pos))
    for s, name in enumerate(STAND_PARAMETERS):
        delta = float(getattr(acc, name))
        if delta == 0.0 or not np.any(design.dR[s]):
            continue
        fc, fi = variance_split(service.stand.error_model, name)
        b = feature_increment(feats, design.R, design.dR[s]) @ K  # (m,)
        bbar = np.add.reduceat(w * b, starts) / counts  # (P,) mean change per position
        G = ps.gain(b)  # (P, F): g_ps
        g = G.sum(axis=0)  # common offset: all positions move together
        if fc:
            common += fc * delta**2 * np.outer(g, g)
            r = bbar - xbar @ g  # residual the common offset leaves at each position
            resid += fc * delta**2 * r**2
            patterns.append(np.sqrt(fc) * delta * r)
        if fi:
            indep += fi * delta**2 * (G.T @ G)
            # δs_q at position q: residual at p is δ_pq·b̄_p − x̄_p·g_q.
            Rm = np.diag(bbar) - xbar @ G.T  # (P, P): [p, q]
            resid += fi * delta**2 * np.sum(Rm**2, axis=1)
            own += fi * delta**2 * (Rm @ Rm.T)
    shaped = np.array(patterns).reshape(len(patterns), n_pos)
    return StandCovariance(common, indep, resid, shaped, own)
