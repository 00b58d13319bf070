"""What the stand errors leave *within* each position's residuals: the predicted
mean square of the residual about its position mean (reading units²).

A stand parameter off by δs moves each design row's prediction by b_i·δs,
b = (∂X/∂s)·K (`strapcal.analysis.plan_design`), and the fit by g·δs. At a
turning position the rows differ (the table turns through the Earth rate and g
along a tilted axis), so part of the misfit varies within the position. Written
about the position means (Δb_i = b_i − b̄_p, ΔX_i = X_i − x̄_p, weighted):

* common offset (one δs, var f_c·δs²): e_i − ē_p = (Δb_i − ΔX_i·g)·δs, g = Σ_q g_q;
* per position (δs_q at each q, var f_i·δs²): e_i − ē_p = Δb_i·δs_p − ΔX_i·Σ_q g_q·δs_q,
  whose mean square over p is Var_p(b) − 2·Cov_p(b, X)·g_p + tr(S_p·GᵀG),
  S_p the within-position covariance of the features, G (P, F) the g_q.

The same linearisation as the row's stand covariance
(`strapcal.analysis.stand_covariance`); a static position has none (one row).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from strapcal.analysis.design_products import shared_position_sums, stand_response
from strapcal.analysis.plan_design import PlanDesign
from strapcal.results import STAND_PARAMETERS
from strapcal.service import ServiceFile
from strapcal.service.features import Feature
from strapcal.service.stand_model import stand_split


def within_position_var(
    service: ServiceFile,
    design: PlanDesign,
    features: Sequence[Feature],
    coefficients: np.ndarray,
    where: str = "",
    fixed: Sequence[str] = (),
) -> np.ndarray:
    """(P,) the stand errors' predicted mean square of each plan position's residual
    about its own mean (module doc), at the stand's 1σ accuracies and error model;
    reading units², plan order."""
    feats = tuple(features)
    K = np.asarray(coefficients, dtype=float)
    ps = shared_position_sums(design, feats, where, fixed)
    X, w, starts, counts, xbar = ps.X, ps.w, ps.starts, ps.counts, ps.xbar
    dX = X - xbar[design.position]  # rows about their position mean
    S = _within_covariance(w, dX, starts)
    S /= counts[:, None, None]
    acc = service.stand.accuracy
    out = np.zeros(starts.shape[0])
    for s, name in enumerate(STAND_PARAMETERS):
        delta = float(getattr(acc, name))
        if delta == 0.0 or not np.any(design.dR[s]):
            continue
        fc, fi = stand_split(service.stand, name)
        b = stand_response(design, feats, K, s)  # (m,)
        bbar = np.add.reduceat(w * b, starts) / counts
        db = b - bbar[design.position]
        var_b = np.add.reduceat(w * db**2, starts) / counts  # (P,)
        cov_bx = np.add.reduceat(X * (w * db)[:, None], starts, axis=0) / counts[:, None]
        G = ps.gain(b)  # (P, F): g_q
        if fc:
            g = G.sum(axis=0)
            out += fc * delta**2 * (var_b - 2.0 * cov_bx @ g + np.einsum("j,pjk,k->p", g, S, g))
        if fi:
            own = np.einsum("pj,pj->p", cov_bx, G)
            spread = np.einsum("pjk,jk->p", S, G.T @ G)
            out += fi * delta**2 * (var_b - 2.0 * own + spread)
    return np.maximum(out, 0.0)


CHUNK_ROWS = 2048  # rows per block of w_i ΔX_i ΔX_iᵀ: (rows, F, F) stays in the cache


def _within_covariance(w: np.ndarray, dX: np.ndarray, starts: np.ndarray) -> np.ndarray:
    """S_p·W_p = Σ_i∈p w_i ΔX_i ΔX_iᵀ, (P, F, F), for rows grouped by position from
    `starts`. Whole positions at a time, so the (rows, F, F) products never span the
    whole plan (≈ 20 MB for bib); each position's sum is the same reduceat as over
    the whole plan, so the same numbers."""
    ends = np.r_[starts[1:], w.shape[0]]
    out = np.empty((starts.shape[0], dX.shape[1], dX.shape[1]))
    p = 0
    while p < starts.shape[0]:
        q = p + 1
        while q < starts.shape[0] and ends[q] - starts[p] <= CHUNK_ROWS:
            q += 1
        rows = slice(starts[p], ends[q - 1])
        block = np.einsum("i,ij,ik->ijk", w[rows], dX[rows], dX[rows])
        out[p:q] = np.add.reduceat(block, starts[p:q] - starts[p], axis=0)
        p = q
    return out
