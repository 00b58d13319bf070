"""Model adequacy: a channel's mean residuals against the covariance its error model
predicts for them, a χ² test at the plan's P − F degrees of freedom (issue 11, item 2).

Each position's mean residual r̄ (P,) is r̄ = (I − H)·e, H the fit's hat on position
means (strapcal.analysis.bias_projection.model_from_means), e what the error model
puts in the means: white noise, each position's offset (bias ⊕ quantisation, or its
length group's share), the stand's common patterns and per-placement part. So
V = Cov r̄ = (I − H)·Σ·(I − H)ᵀ, and r̄ lies in the complement of the normal
equations' directions n_p·x̄_p (F of them: the fit set its residual to zero there).
With U an orthonormal basis of that complement, z = Uᵀr̄ ~ N(0, W), W = UᵀVU, and
T = zᵀW⁺z ~ χ²(rank W) exactly under the model (rank W = P − F).

The test used before, Σ_p r̄_p²/v_p with v_p each mean's unprojected variance, is not
χ²: the stand's common patterns correlate the residuals across positions. On bib with
stand errors drawn from the accuracies it marked 39 of 240 clean channel-runs at
p < 0.001 (benchmarks/joint_flags.py), and printed p = 1.0 on the shipped examples.
The joint stand-offset fit uses the same statistic on its own residuals and V
(strapcal.analysis.nuisance_checks).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

# chdtrc(ν, t) is chi2.sf(t, ν) without importing scipy.stats (≈0.9 s): same values.
from scipy.special import chdtrc
from strapcal.analysis.bias_projection import model_from_means
from strapcal.analysis.position_means import position_means
from strapcal.analysis.spans import complement_basis
from strapcal.fit.accumulate import Accumulator

RCOND = 1e-10  # as nuisance_gls.pseudo_inverse: below this the scaled V is rounding


def adequacy(r: np.ndarray, V: np.ndarray, normal: np.ndarray) -> tuple[float, int, float]:
    """(T, ν, p) of one channel's mean residuals `r` (P,, reading units) with covariance
    `V` (P, P, reading units²), `normal` (P, F) spanning its normal equations'
    directions n_p·x̄_p (module doc): in their complement, T = zᵀW⁺z, z = Uᵀr,
    W = UᵀVU, ν = rank W, p = P(χ²_ν > T); (0, 0, 1) where ν = 0."""
    U = complement_basis(normal)  # columns at unit norm: features of any unit
    z, W = U.T @ r, U.T @ V @ U
    if W.shape[0] == 0:
        return 0.0, 0, 1.0
    d = np.sqrt(np.maximum(np.diag(W), 1e-300))
    lam, Y = np.linalg.eigh(W / np.outer(d, d))
    keep = lam > RCOND * max(float(lam[-1]), 0.0)
    dof = int(keep.sum())
    if dof == 0:
        return 0.0, 0, 1.0
    y = Y[:, keep].T @ (z / d)
    t = float(np.sum(y**2 / lam[keep]))
    return t, dof, float(chdtrc(dof, t))


def channel_adequacy(
    acc: Accumulator,
    cols: np.ndarray,
    inverse: np.ndarray,
    positions: Sequence[str],
    white: tuple[float, np.ndarray],
    stand: tuple[np.ndarray, np.ndarray],
    offsets: np.ndarray,
    rbar: np.ndarray,
) -> tuple[float, int, float]:
    """(T, ν, p) of the main path's fit (module doc) over the accumulator's feature
    columns `cols`, (XᵀX)⁻¹ `inverse` (SI feature units; zero rows and columns for fixed
    terms), its rows `positions` with mean residuals `rbar` (reading units); `white`
    (σ_w per sample, (P,) sample counts), `stand` the stand model's common patterns
    (k, P) and per-placement covariance (P, P) over those rows, `offsets` (Q,) over the
    accumulator's positions the variance of each mean's offset, quantisation included
    (reading units²)."""
    means, counts, index = position_means(acc, cols, positions)
    law = model_from_means(means, counts, index, inverse, white, 0.0, stand, offsets)
    V = law.other + law.unit  # white ⊕ stand, and (I − H)·diag(offsets)·(I − H)ᵀ
    normal = (means[index] * counts[index, None]) @ inverse
    return adequacy(rbar, 0.5 * (V + V.T), normal)
