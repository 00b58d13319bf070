"""The joint fit of K and the stand's errors over all channels at once, as a
generalised least squares on the per-channel fits' position-mean residuals
(strapcal.analysis.nuisance).

Every error source but the white noise is one vector z (prior 1σ `sd`): the
common offsets of the 8 stand parameters, each plan position's own table errors
(shared by every channel: one stand), each channel's position-constant bias. The
stacked residual means are r̄ = Rz·z + w and each K₀_i = K_i + Kz_i·z + w_K,i
(maps of strapcal.analysis.nuisance_maps; w and w_K uncorrelated). With the offsets
E estimated (fixed, flat prior) and the rest random with their priors, Σ =
Rz·diag(sd²)·Rzᵀ + Cov w (sd_E = 0):

    ĉ_E = (Q_Eᵀ Σ⁺ Q_E)⁻¹ Q_Eᵀ Σ⁺ r̄,   ẑ = diag(sd²)·Rzᵀ·Σ⁺·(r̄ − Q_E ĉ_E),
    K̂_i = K₀_i − g_iE ĉ_E − Kz_i ẑ =: K₀_i − B_i r̄,

which is the GLS estimate of K (the OLS–GLS difference is a function of the
residuals only, and Xᵀ·E[w | r̄] = 0). The errors are linear in z and w:
K̂_i − K_i = (Kz_i − B_i Rz)·z + w_K,i − B_i w, so Cov K̂_i holds every source
(and the common offsets in E not at all: B_i Q_E = g_iE). Σ is singular (each
channel's residuals obey its F normal equations): Σ⁺ is the pseudo-inverse of Σ
scaled to unit diagonal, eigenvalues below 1e-10 of the largest dropped.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from strapcal.analysis.nuisance_maps import ChannelMaps
from strapcal.fit.bias_process import kept_variance, position_weights
from strapcal.fit.channels import ChannelFit

_RCOND = 1e-10


@dataclass(frozen=True)
class Sources:
    """Rz (C·P, nz), Kz per channel (F_i, nz), `sd` (nz,) prior 1σ with the common
    offsets first (index = STAND_PARAMETERS), `white` the per-channel Cov w blocks
    (P, P), `white_k` Cov w_K,i (F_i, F_i), `q` (C·P, 8) the common maps stacked."""

    Rz: np.ndarray
    Kz: list[np.ndarray]
    sd: np.ndarray
    white: list[np.ndarray]
    white_k: list[np.ndarray]
    q: np.ndarray
    g: list[np.ndarray]

    @property
    def shared(self) -> int:
        """The number of stand columns of Rz: each channel's P bias columns follow."""
        return self.Rz.shape[1] - len(self.white) * self.white[0].shape[0]


def sources(
    maps: Sequence[ChannelMaps],
    fits: Sequence[ChannelFit],
    var_c: np.ndarray,
    var_i: np.ndarray,
) -> Sources:
    """The stacked maps of the module doc, `maps` and `fits` channel by channel;
    var_c, var_i (8,): the common and per-position prior variances."""
    C, P = len(maps), maps[0].q.shape[0]
    own = [
        s for s in range(var_i.shape[0]) if var_i[s] > 0 and any(np.any(m.own_r[s]) for m in maps)
    ]
    nz = var_c.shape[0] + len(own) * P + C * P
    Rz = np.zeros((C * P, nz))
    sd = np.zeros(nz)
    sd[: var_c.shape[0]] = np.sqrt(var_c)
    Kz, white, white_k = [], [], []
    for i, (m, f) in enumerate(zip(maps, fits)):
        rows = slice(i * P, (i + 1) * P)
        K = np.zeros((m.g.shape[0], nz))
        Rz[rows, : var_c.shape[0]] = m.q
        K[:, : var_c.shape[0]] = m.g
        for k, s in enumerate(own):
            cols = slice(var_c.shape[0] + k * P, var_c.shape[0] + (k + 1) * P)
            Rz[rows, cols] = m.own_r[s]
            K[:, cols] = m.own_k[s].T
            sd[cols] = np.sqrt(var_i[s])
        cols = slice(nz - (C - i) * P, nz - (C - i - 1) * P)
        Rz[rows, cols] = m.bias_r
        K[:, cols] = m.bias_k
        sd[cols] = f.position_bias
        if not math.isinf(f.correlation_samples):  # Gauss–Markov: w_p·B² ⊕ q² (fit.bias_process)
            w = position_weights(m.counts, f.correlation_samples)
            sd[cols] = np.sqrt(kept_variance(f.position_bias, f.quantisation, w))
        Kz.append(K)
        sigma_w = f.noise_sigma if np.isfinite(f.noise_sigma) else f.sigma
        white.append(sigma_w**2 * m.white_r)
        if f.noise_covariance is None:
            raise ValueError(f"channel {f.channel}: the fit kept no white-noise covariance")
        white_k.append(f.noise_covariance)
    return Sources(Rz, Kz, sd, white, white_k, np.vstack([m.q for m in maps]), [m.g for m in maps])


def _block_add(S: np.ndarray, blocks: Sequence[np.ndarray]) -> np.ndarray:
    out = S.copy()
    P = blocks[0].shape[0]
    for i, b in enumerate(blocks):
        out[i * P : (i + 1) * P, i * P : (i + 1) * P] += b
    return out


def residual_covariance(src: Sources, fixed: Sequence[int]) -> np.ndarray:
    """Σ = Cov r̄ with the common offsets `fixed` (indices) taken as estimated.
    The biases are each channel's own (block-diagonal), so they are added by block."""
    sd = src.sd.copy()
    sd[list(fixed)] = 0.0
    P = src.white[0].shape[0]
    shared = src.shared
    A = src.Rz[:, :shared] * sd[:shared]
    blocks = []
    for i, W in enumerate(src.white):
        cols = slice(shared + i * P, shared + (i + 1) * P)
        Rb = src.Rz[i * P : (i + 1) * P, cols] * sd[cols]
        blocks.append(W + Rb @ Rb.T)
    return _block_add(A @ A.T, blocks)


def pseudo_inverse(S: np.ndarray) -> np.ndarray:
    """Σ⁺ of the module doc (scaled to unit diagonal; small eigenvalues dropped)."""
    d = np.sqrt(np.maximum(np.diag(S), 1e-300))
    lam, U = np.linalg.eigh(S / np.outer(d, d))
    keep = lam > _RCOND * lam[-1]
    inv = (U[:, keep] / lam[keep]) @ U[:, keep].T
    return inv / np.outer(d, d)


@dataclass(frozen=True)
class JointFit:
    """ĉ_E (E,) and its covariance, per channel the K correction B_i r̄ (F_i,) and
    Cov K̂_i, and the joint model's residual means r̄ − Q_E ĉ_E (C·P,). Cov K̂_i is
    the sum of its parts by source, kept for the budget: `noise_parts` (white noise:
    Cov w_K,i + Σ_j B_ij·Cov w_j·B_ijᵀ), `bias_parts` (the channels' position-constant
    biases) and `stand_parts` (the stand's common and per-position errors that hold
    after the estimation: the estimated offsets' prior is not in it); `bias_maps`
    (F_i, C·P) each bias column's map into K̂_i × its σ (bias_parts = M·Mᵀ), and
    `stand_maps` (F_i, nz_stand) each stand column's (stand_parts = M·Mᵀ; the common
    offsets first, in STAND_PARAMETERS order, 0 for the estimated ones)."""

    offsets: np.ndarray
    offsets_cov: np.ndarray
    corrections: list[np.ndarray]
    covariances: list[np.ndarray]
    residuals: np.ndarray
    noise_parts: list[np.ndarray]
    bias_parts: list[np.ndarray]
    stand_parts: list[np.ndarray]
    bias_maps: list[np.ndarray]
    stand_maps: list[np.ndarray]


def joint_fit(
    src: Sources,
    rbar: np.ndarray,
    E: Sequence[int],
    Sinv: np.ndarray | None = None,
    bias_sd: np.ndarray | None = None,
) -> JointFit:
    """The GLS of the module doc for the fixed common offsets `E` (indices); `Sinv`
    the Σ⁺ for this E where the caller has it. `bias_sd` (C·P,): the σ of each
    channel's position offsets the covariances are taken under where it differs from
    the prior the GLS weighs with (the length groups, strapcal.analysis.nuisance_length:
    the sandwich, GUM 5.1.2 on the linear K̂); None: that prior."""
    E = list(E)
    if Sinv is None:
        Sinv = pseudo_inverse(residual_covariance(src, E))
    n_r = rbar.shape[0]
    QE = src.q[:, E]
    if E:
        Hc = np.linalg.solve(QE.T @ Sinv @ QE, QE.T @ Sinv)  # (E, C·P)
    else:
        Hc = np.zeros((0, n_r))
    sd = src.sd.copy()
    sd[E] = 0.0
    P = src.white[0].shape[0]
    shared = src.shared  # stand columns first, then the biases
    law = sd.copy()  # the σ the errors have (the covariances'); sd weighs the GLS
    if bias_sd is not None:
        law[shared:] = bias_sd
    corrections, covariances, parts, maps, stand_maps = [], [], [], [], []
    for i, Kz in enumerate(src.Kz):
        # Kz·ẑ = Kz·diag(sd²)·Rzᵀ·Σ⁺·(I − Q_E·Hc)·r̄, F rows first (F ≪ C·P).
        T = ((Kz * sd**2) @ src.Rz.T) @ Sinv
        B = src.g[i][:, E] @ Hc + T - (T @ QE) @ Hc  # (F, C·P)
        M = (Kz - B @ src.Rz) * law
        stand, bias = M[:, :shared] @ M[:, :shared].T, M[:, shared:] @ M[:, shared:].T
        noise = src.white_k[i].copy()
        for j, W in enumerate(src.white):
            Bj = B[:, j * P : (j + 1) * P]
            noise += Bj @ W @ Bj.T
        sym = [0.5 * (c + c.T) for c in (noise, bias, stand)]
        corrections.append(B @ rbar)
        covariances.append(sym[0] + sym[1] + sym[2])
        parts.append(sym)
        maps.append(M[:, shared:])
        stand_maps.append(M[:, :shared])
    Mc = (Hc @ src.Rz) * law
    cc = Mc @ Mc.T
    for j, W in enumerate(src.white):
        Hj = Hc[:, j * P : (j + 1) * P]
        cc += Hj @ W @ Hj.T
    est = Hc @ rbar
    return JointFit(
        est,
        cc,
        corrections,
        covariances,
        rbar - QE @ est,
        [p[0] for p in parts],
        [p[1] for p in parts],
        [p[2] for p in parts],
        maps,
        stand_maps,
    )


def normal_matrix(src: Sources, candidates: Sequence[int]) -> tuple[np.ndarray, np.ndarray]:
    """Q_Cᵀ Σ⁺ Q_C over the candidate offsets, Σ with all of them taken as fixed:
    the information the plan holds on them (the observability check); and that Σ⁺."""
    C = list(candidates)
    Sinv = pseudo_inverse(residual_covariance(src, C))
    QC = src.q[:, C]
    return QC.T @ Sinv @ QC, Sinv
