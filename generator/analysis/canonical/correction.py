"""The canonical method's model correction: the regression's higher-degree part removed.

The strict formulas assume the linear model. Where a channel has higher-degree terms
(k₃·ω³, cross products …) its position means hold them too, and the formulas turn
them into a systematic error, e.g. k₃(e·Ω)² in β at the largest rate. It is a
recognised systematic effect, so it is corrected (GUM 3.2.4) rather than added to σ:
the regression estimates the higher-degree coefficients K_j, and the formulas run on

    Ȳ'_k = Ȳ_k − Σ_{j nonlinear} K_j·φ̄_jk,                       φ̄_jk the position's mean feature.

A temperature feature T^k·g (g one of 1, a_x … ω_z) is removed only beyond the
reference temperature, φ̄_jk = mean(T^k·g) − T_ref^k·mean(g) (issue 11): the part
T_ref^k·K_j·g stays in the means, so the formulas give the linear row at T_ref
(`strapcal.model.reference_row`), the temperature the regression states its
parameters at; without a T_ref (no T features) nothing changes.

The strict formulas on the raw means (the classical value) are kept beside it. The
correction's uncertainty follows by linearising the formulas (the K row is linear in
the means: H of eq. 16; the physical view by J = ∂p/∂K): δK = −H·Φ·δK_nl, so

    u²(correction) = diag(J·H·Φ·C_nl·Φᵀ·Hᵀ·Jᵀ),

C_nl the regression's covariance of those coefficients from noise (white ⊕ bias
instability ⊕ quantisation, `strapcal.analysis.uncertainty`). The regression's K̂_nl
comes from the same samples as the canonical means, so the correction is correlated
with the canonical's own noise: with δp = Ay·δȲ − A·δK_nl (Ay = J·H, A = Ay·Φ),

    u²(p) = u²_noise + u²(correction) − 2·Ay·Cov(Ȳ, K̂_nl)·Aᵀ + u²_stand    (GUM 5.2.2),

Cov(Ȳ_k, K̂) from the regression's noise model (white noise and the position-constant
offset, `_shared`). The stand errors move the means and K̂_nl together; their part
u_stand of a corrected value is propagated jointly
(strapcal.analysis.canonical.correction_stand), not added as a second part.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np
from strapcal.analysis.canonical.derivatives import canonical_formulas, physical_jacobian
from strapcal.analysis.canonical.formulas import PHYSICAL_NAMES, STAND_NAMES, alpha_x_fallback
from strapcal.analysis.canonical.method import CanonicalResult
from strapcal.analysis.canonical.positions import CanonicalSubset
from strapcal.fit.channels import ChannelFit
from strapcal.fit.collect import Collected
from strapcal.fit.offset_variance import offset_variance
from strapcal.model.reference_row import LINEAR, fold_matrix
from strapcal.service import ServiceFile
from strapcal.service.features import INPUTS, linear_features, parse_feature


@dataclass(frozen=True)
class HigherDegree:
    """One channel's higher-degree part at the canonical positions: `features` the
    regression's terms beyond the linear K row, `phi` position name → their mean
    values φ̄ as removed (SI feature units; a T feature's beyond T_ref),
    `coefficients` K_nl (reading units per SI feature unit), `covariance` C_nl, the
    regression's noise covariance of them, and
    `cross` position name → Cov(Ȳ_k, K̂_nl) (reading units², per SI feature unit):
    the noise the position's mean shares with the regression's estimate."""

    channel: str
    features: tuple[str, ...]
    phi: dict[str, np.ndarray]
    coefficients: np.ndarray
    covariance: np.ndarray
    cross: dict[str, np.ndarray]

    def part(self, position: str) -> float:
        """Σ_j K_j·φ̄_j at `position`, reading units."""
        return float(self.coefficients @ self.phi[position])


@dataclass(frozen=True)
class Correction:
    """The canonical model correction: `formula` the strict formulas on the raw means
    (the classical values), `higher` channel → its higher-degree part (channels
    without one are absent: nothing is corrected there), `sigma` channel → physical
    parameter → (u(correction), 2·Cov(noise part, correction) with its sign) (its
    unit, its unit squared; β absolute; 0 where nothing is corrected), `stand`
    channel → (7, 8) the joint stand part of a corrected value per stand parameter
    (PHYSICAL_NAMES × STAND_PARAMETERS; channels without a correction absent),
    `temperature` channel → (7,) the temperature-reading error's part (PHYSICAL_NAMES;
    strapcal.analysis.canonical.correction_temperature; absent: no such part)."""

    formula: CanonicalResult
    higher: dict[str, HigherDegree]
    sigma: dict[str, dict[str, tuple[float, float]]]
    stand: dict[str, np.ndarray] = field(default_factory=dict)
    temperature: dict[str, np.ndarray] = field(default_factory=dict)


def higher_degree_parts(
    service: ServiceFile,
    data: Collected,
    fits: Sequence[ChannelFit],
    subset: CanonicalSubset,
    t_ref: float | None = None,
) -> dict[str, HigherDegree]:
    """Per accelerometer / gyro fit with terms beyond the linear row, its higher-degree
    part at every canonical position (temperature terms count among them: the
    formulas know no T; with `t_ref` (K) a T^k·g term only beyond T_ref, module doc)."""
    acc = data.accumulator
    linear = {f.name for f in linear_features()}
    names = [p.position for p in (*subset.static, *subset.dynamic)]
    out = {}
    for fit in fits:
        if fit.kind not in ("accelerometer", "gyro"):
            continue
        nl = np.array([f not in linear for f in fit.features])
        if not nl.any():
            continue
        cols = acc.columns(tuple(parse_feature(f) for f in fit.features))
        phi = {n: acc.position(n).mean[cols] * acc.feature_scale[cols] for n in names}
        # T_ref^k·mean(g) of each T^k·g stays in the means: the row at T_ref remains
        beyond = fold_matrix(fit.features, t_ref) - fold_matrix(fit.features, None)
        removed = {n: v - beyond.T @ _linear_means(data, n) for n, v in phi.items()}
        out[fit.channel] = HigherDegree(
            fit.channel,
            tuple(f for f, k in zip(fit.features, nl) if k),
            {n: v[nl] for n, v in removed.items()},
            np.asarray(fit.coefficients, dtype=float)[nl],
            _noise_covariance(fit)[np.ix_(nl, nl)],
            {n: _shared(fit, n, acc.position(n).count, v)[nl] for n, v in phi.items()},
        )
    return out


def _linear_means(data: Collected, position: str) -> np.ndarray:
    """The position's mean of each linear feature (LINEAR order, SI): the
    accumulator's where it holds the feature, else the mean input."""
    acc = data.accumulator
    index = {f.name: j for j, f in enumerate(acc.features)}
    stats = acc.position(position)
    out = np.ones(len(LINEAR))
    for i, g in enumerate(LINEAR[1:], start=1):
        j = index.get(g)
        if j is not None:
            out[i] = stats.mean[j] * acc.feature_scale[j]
        else:
            out[i] = data.mean_inputs[position][INPUTS.index(g)]
    return out


def _noise_covariance(fit: ChannelFit) -> np.ndarray:
    """The noise part of the fit's covariance (white ⊕ position-constant offset): the
    stand part is propagated jointly (strapcal.analysis.canonical.correction_stand)."""
    if fit.noise_covariance is None or fit.correlated_covariance is None:
        return np.asarray(fit.covariance, dtype=float)
    return np.asarray(fit.noise_covariance + fit.correlated_covariance, dtype=float)


def _shared(fit: ChannelFit, name: str, count: int, phi: np.ndarray) -> np.ndarray:
    """Cov(Ȳ_k, K̂) of position `name` with `count` samples and mean features `phi`
    (SI): the mean Ȳ_k = (1/n_k)·Σ_{i∈k} y_i and K̂ = (XᵀX)⁻¹·Σ_i φ_i·y_i share the
    white noise, σ_w²·(XᵀX)⁻¹·φ̄_k, and the position's offset (bias instability ⊕
    quantisation floor as the fit's covariance has it, strapcal.fit.offset_variance),
    σ_b²·n_k·(XᵀX)⁻¹·φ̄_k."""
    if fit.inverse is None or not np.isfinite(fit.noise_sigma):
        return np.zeros_like(phi)
    offset = offset_variance(fit, name, count)
    return (fit.noise_sigma**2 + count * offset) * (fit.inverse @ phi)


def corrected_means(
    service: ServiceFile, means: Mapping[str, np.ndarray], higher: Mapping[str, HigherDegree]
) -> dict[str, np.ndarray]:
    """The position means with each channel's higher-degree part removed (reading
    units), for the canonical positions; channels without one unchanged."""
    ids = [c.id for c in service.device.channels]
    positions = {n for h in higher.values() for n in h.phi}
    out = {}
    for name in positions:
        y = np.array(means[name], dtype=float).reshape(-1)
        for cid, h in higher.items():
            y[ids.index(cid)] -= h.part(name)
        out[name] = y
    return out


def correction_sigma(
    service: ServiceFile,
    subset: CanonicalSubset,
    result: CanonicalResult,
    higher: Mapping[str, HigherDegree],
) -> dict[str, dict[str, tuple[float, float]]]:
    """channel → physical parameter → (u(correction), its covariance term with the
    canonical's own noise): the regression covariance of the higher-degree terms
    through the linearised formulas and −2·Ay·Cov(Ȳ, K̂_nl)·Aᵀ (module doc); units
    those of the parameter and its square (β absolute), NaN where α_X is undefined."""
    s = np.array([result.stand[n] for n in STAND_NAMES])
    by_label = {p.label: p.position for p in (*subset.static, *subset.dynamic)}
    out: dict[str, dict[str, tuple[float, float]]] = {}
    for ch in result.channels:
        h = higher.get(ch.channel)
        if h is None:
            out[ch.channel] = {n: (0.0, 0.0) for n in PHYSICAL_NAMES}
            continue
        f = canonical_formulas(ch.kind, subset, result.inputs)
        H = np.asarray(f.dk_dy(np.zeros(len(f.labels)), s), dtype=float)  # eq. 16
        phi = np.array([h.phi[by_label[lb]] for lb in f.labels])  # (labels, nl)
        fixed = alpha_x_fallback(ch.k_row, ch.kind, service.device.channel(ch.channel))
        J = np.asarray(physical_jacobian(ch.kind, fixed)(np.array(ch.k_row)), dtype=float)
        Ay = J @ H  # ∂p/∂Ȳ (eq. 16)
        A = Ay @ phi  # ∂p/∂K_nl, up to sign: δp = Ay·δȲ − A·δK_nl
        shared = np.array([h.cross[by_label[lb]] for lb in f.labels])  # (labels, nl)
        var = np.einsum("ij,jk,ik->i", A, h.covariance, A)
        cross = -2.0 * np.einsum("ij,jk,ik->i", Ay, shared, A)
        sig = np.sqrt(np.maximum(var, 0.0))
        if fixed is not None:
            sig[PHYSICAL_NAMES.index("alpha_x")] = np.nan
            cross[PHYSICAL_NAMES.index("alpha_x")] = np.nan
        out[ch.channel] = {n: (float(a), float(b)) for n, a, b in zip(PHYSICAL_NAMES, sig, cross)}
    return out
