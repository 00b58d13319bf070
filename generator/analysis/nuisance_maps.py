"""How every error source moves one channel's fit and its position-mean residuals:
the linear maps the joint estimation of stand offsets with K needs
(strapcal.analysis.nuisance).

Data made on a stand off by δs and fitted with the nominal design X give
N = X·K + b_s·δs + ε, b_s = (∂X/∂s)·K (linearised, `strapcal.analysis.plan_design`).
The per-channel LS row K₀ = (XᵀWX)⁻¹XᵀW·N and the position means r̄ of its
residual are then linear in every source (reading units, K per feature unit):

* a common offset δs of the run: K₀ += g_s·δs, r̄ += q_s·δs with
  g_s = (XᵀWX)⁻¹XᵀW b_s and q_s = b̄ − x̄·g_s (what the fit cannot absorb);
* an offset δs_q of position q alone: K₀ += G_s[q]·δs_q, r̄ += (δ_pq·b̄_p − x̄_p·G_s[q]);
* a bias constant within position q (σ_b): K₀ += (XᵀWX)⁻¹·n_q·x̄_q, r̄ += δ_pq − x̄_p·(…);
* white noise (σ_w per sample): Cov K₀ = σ_w²(XᵀWX)⁻¹, Cov(r̄_p, r̄_q) =
  σ_w²(δ_pq/n_p − x̄_pᵀ(XᵀWX)⁻¹x̄_q), and K₀ and r̄ uncorrelated (LS residuals).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from strapcal.analysis.design_products import shared_position_sums, stand_response
from strapcal.analysis.plan_design import PlanDesign
from strapcal.service.features import Feature


@dataclass(frozen=True)
class ChannelMaps:
    """The linear maps of one channel (module doc), P plan positions, F features,
    S = 8 stand parameters (STAND_PARAMETERS order, StandAccuracy units):

    `g` (F, S) and `q` (P, S): a common unit offset → K₀ and r̄;
    `own_k` (S, P, F) and `own_r` (S, P, P): a unit offset at position q (index 1)
    → K₀ and r̄ (r̄ index [s, p, q]); `bias_k` (F, P), `bias_r` (P, P): a unit
    position-constant bias at q → K₀, r̄; `white_r` (P, P): Cov r̄ per σ_w² = 1;
    `counts` (P,) samples per position."""

    g: np.ndarray
    q: np.ndarray
    own_k: np.ndarray
    own_r: np.ndarray
    bias_k: np.ndarray
    bias_r: np.ndarray
    white_r: np.ndarray
    counts: np.ndarray


def channel_maps(
    design: PlanDesign,
    features: Sequence[Feature],
    coefficients: np.ndarray,
    where: str = "",
    fixed: Sequence[str] = (),
) -> ChannelMaps:
    """The maps of the row `coefficients` over `features` on the plan `design`; the
    `fixed` features are not estimated (`position_sums`)."""
    feats = tuple(features)
    K = np.asarray(coefficients, dtype=float)
    ps = shared_position_sums(design, feats, where, fixed)
    w, starts, counts, xbar, inv = ps.w, ps.starts, ps.counts, ps.xbar, ps.inv
    P, F, S = xbar.shape[0], len(feats), design.dR.shape[0]
    g, q = np.zeros((F, S)), np.zeros((P, S))
    own_k, own_r = np.zeros((S, P, F)), np.zeros((S, P, P))
    for s in range(S):
        if not np.any(design.dR[s]):
            continue
        b = stand_response(design, feats, K, s)  # (m,)
        bbar = np.add.reduceat(w * b, starts) / counts
        G = ps.gain(b)  # (P, F)
        g[:, s] = G.sum(axis=0)
        q[:, s] = bbar - xbar @ g[:, s]
        own_k[s] = G
        own_r[s] = np.diag(bbar) - xbar @ G.T
    bias_k = inv @ (counts[:, None] * xbar).T  # (F, P)
    bias_r = np.eye(P) - xbar @ bias_k
    white_r = np.diag(1.0 / counts) - xbar @ inv @ xbar.T
    return ChannelMaps(g, q, own_k, own_r, bias_k, bias_r, white_r, counts)
