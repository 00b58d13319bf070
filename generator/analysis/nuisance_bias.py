"""The position-constant bias of each channel in the joint fit of K and the stand
offsets (strapcal.analysis.nuisance): the main path's rule on the joint design.

The rule is the one of strapcal.analysis.uncertainty: σ_b is the larger of the
datasheet figure and the data's unbiased estimate s² = (r̄ᵀMr̄ − tr(M·O))/tr(M·U)
over the statics (strapcal.analysis.bias_projection), each ⊕ the quantisation floor.
Only the model differs: the joint design estimates the common offsets E, so their
patterns over the statics, Q_E, are unknown constants and M is built in their
complement (M·Q_E = 0: `StaticModel.fixed`). Everything else comes from the joint
fit's own maps (strapcal.analysis.nuisance_maps, stacked in
strapcal.analysis.nuisance_gls.Sources), channel i's block over the statics S:

    U = R_b·R_bᵀ,  R_b = I − H (a unit bias at each position → r̄),
    O = σ_w²·W_r + q²·U + A·Aᵀ,  A the stand's common and per-position columns × prior 1σ.

The former rule of this module (the datasheet unless the whitened joint residuals
over every position exceeded it at 1 %) had little power: the bias shows only in the
statics' few directions, so a unit at 2× its datasheet kept the datasheet in 19 of
24 channel-runs on bdus-v and its printed σ was too small (issue 11,
benchmarks/nuisance_bias_rule.py).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from strapcal.analysis.bias_projection import StaticModel, bias_from_data
from strapcal.analysis.dof import moments_dof, offset_dof
from strapcal.analysis.nuisance_gls import Sources


def _blocks(src: Sources, i: int) -> tuple[slice, int, int]:
    """Channel `i`'s rows of Rz, the number of positions P and of shared (stand) columns."""
    P = src.white[0].shape[0]
    return slice(i * P, (i + 1) * P), P, src.shared


def joint_static_model(
    src: Sources,
    i: int,
    static: np.ndarray,
    E: Sequence[int],
    quantisation: float,
    weights: np.ndarray | None = None,
) -> StaticModel:
    """The StaticModel (module doc) of channel `i` over the statics `static` (bool,
    (P,), plan order) with the common offsets `E` (indices) estimated; `quantisation`
    q in reading units; `weights` (P,) the share w_p of B² each mean keeps (a
    Gauss–Markov bias, strapcal.fit.bias_process; None: 1). Reading units² throughout."""
    rows, P, shared = _blocks(src, i)
    S = np.ix_(static, static)
    Rb = src.Rz[rows, shared + i * P : shared + (i + 1) * P][static]  # (S, P)
    unit = Rb @ Rb.T
    A = (src.Rz[rows, :shared] * src.sd[:shared])[static]
    stand = A @ A.T  # every stand part at its prior (the estimated ones act only via Q_E)
    other = src.white[i][S] + quantisation**2 * unit + stand
    if weights is not None:
        unit = (Rb * weights[None, :]) @ Rb.T
    q = src.q[rows][static]
    n_common = q.shape[1]
    patterns = sum(1 for s in range(n_common) if src.sd[s] > 0 and np.any(q[:, s]))
    F = src.Kz[i].shape[0]
    return StaticModel(unit, other, stand, F + patterns, q[:, list(E)])


def joint_bias(
    src: Sources,
    i: int,
    rbar: np.ndarray,
    static: np.ndarray,
    E: Sequence[int],
    datasheet: float,
    quantisation: float,
    k: float,
    weights: np.ndarray | None = None,
) -> tuple[float, float, float]:
    """(σ_b used, the data's estimate, ν_b of σ_b²) of channel `i`, reading units:
    the larger of `datasheet` and the estimate from its per-channel residual means
    `rbar` (P,) on the joint design (module doc), the used one ⊕ `quantisation`; ν_b
    its Satterthwaite dof (strapcal.analysis.dof, ∞ where the datasheet is used). A
    static whose |r̄| exceeds `k` σ of its predicted spread is left out of the
    estimate (bias_projection.bias_from_data, as on the main path); `weights` as in
    joint_static_model."""
    rows, _, shared = _blocks(src, i)
    model = joint_static_model(src, i, static, E, quantisation, weights)
    A = src.Rz[rows, :shared] * src.sd[:shared]
    base = np.diag(src.white[i]) + quantisation**2 + np.sum(A * A, axis=1)
    data, kept = bias_from_data(rbar, base, static, model, datasheet, k, weights)
    nu = offset_dof(
        data, datasheet, quantisation, moments_dof(model, kept[static], datasheet, data**2)
    )
    return float(np.hypot(max(datasheet, data), quantisation)), data, nu
