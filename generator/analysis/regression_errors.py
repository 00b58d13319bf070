"""Errors of the regression's parameters (SPEC §6): noise, stand errors, eq. (19) bound.

Per channel the fit gives a K row over features φ(R) (eq. 5, 18), its LS covariance
σ²(XᵀX)⁻¹ and the residual RMS Δ. Three routes, reported side by side:

* noise: the covariance of the linear sub-row through the delta method, J·C·Jᵀ,
  J = ∂p/∂K_lin the exact Jacobian of the physical view (strapcal.model.physical);
* stand: data made on a stand with true parameters s + δs but fitted with the
  nominal X(s) gives δK = (XᵀX)⁻¹Xᵀ(X(s+δs) − X(s))·K; linearised,
  δK = (XᵀX)⁻¹Xᵀ·(∂X/∂s)·K·δs, then δp = J·δK_lin. Each stand parameter is kept
  apart; σ_stand is their root-sum-square (independent errors);
* the paper's bound (eq. 19), see `eq19_bound`.

X, its weights and ∂X/∂s come from `strapcal.analysis.plan_design`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike
from strapcal.analysis.plan_design import PlanDesign, coefficient_sensitivity
from strapcal.errors import StrapcalError
from strapcal.model.physical import (
    NAMES,
    PAPER_ANGLES,
    angle_deviation,
    paper_jacobian,
    paper_view_defined,
    physical_view,
    view_jacobian,
)
from strapcal.model.reference_row import fold_matrix
from strapcal.results import CANONICAL_FEATURES, STAND_PARAMETERS, ParameterErrors
from strapcal.service import Channel, ServiceFile, StandAccuracy
from strapcal.service.features import Feature, evaluate, parse_feature

# Parameters in strapcal.model.physical's order; an accelerometer's cross terms are its
# sensitivity to rate (the paper's next question, SPEC §3).
PARAMETERS: dict[str, tuple[str, ...]] = NAMES
_UNITS: dict[str, dict[str, str]] = {
    "accelerometer": {
        "mu": "m/s^2",
        "rate_cross_1": "m/s^2/(rad/s)",
        "rate_cross_2": "m/s^2/(rad/s)",
        "rate_cross_3": "m/s^2/(rad/s)",
    },
    "gyro": {
        "mu": "rad/s",
        "tau": "rad/s/(m/s^2)",
        "rho": "rad/s/(m/s^2)",
        "epsilon": "rad/s/(m/s^2)",
    },
}
_COMMON_UNITS = {
    "beta": "1",
    "delta_1": "rad",
    "delta_2": "rad",
    "alpha_x": "rad",
    "alpha_z": "rad",
}


def parameter_names(kind: str, nominal: tuple[float, float]) -> tuple[str, ...]:
    """NAMES[kind], then the paper's alpha_x, alpha_z where they are defined."""
    return NAMES[kind] + (PAPER_ANGLES if paper_view_defined(nominal) else ())


def accuracy_vector(accuracy: StandAccuracy) -> np.ndarray:
    """The 1σ stand accuracies in STAND_PARAMETERS order (SI; rate relative)."""
    return np.array([getattr(accuracy, n) for n in STAND_PARAMETERS], dtype=float)


def physical_jacobian(
    kind: str, k_linear: ArrayLike, nominal: tuple[float, float], *, paper: bool = False
) -> tuple[np.ndarray, np.ndarray]:
    """Physical parameters (PARAMETERS[kind]; β SI per reading unit) of a linear K row
    over CANONICAL_FEATURES and J = ∂p/∂K (P, 7), the exact Jacobian of the delta
    method (strapcal.model.physical), its β row relative (∂β/∂K / β, so σ_β comes out
    relative like the tolerance); angles about the nominal axis `nominal` (rad).
    `paper` appends the paper's alpha_x, alpha_z rows where they are defined (P = 9),
    for the callers that compare with the canonical method or hold tolerances on them."""
    view = physical_view(kind, np.asarray(k_linear, dtype=float), nominal=nominal)
    J = view_jacobian(kind, np.asarray(k_linear, dtype=float), nominal)
    values = np.array(view.values)
    if paper and paper_view_defined(nominal):  # the paper's angles as two more rows
        paper_values, J_paper = paper_jacobian(kind, np.asarray(k_linear, dtype=float))
        paper_values[0] = nominal[0] + angle_deviation(paper_values[0], nominal[0])
        values, J = np.concatenate([values, paper_values]), np.vstack([J, J_paper])
    b = PARAMETERS[kind].index("beta")
    J[b] /= values[b]
    return values, J


def eq19_bound(
    X: np.ndarray, weight: np.ndarray, coefficients: np.ndarray, residual_rms: float
) -> tuple[np.ndarray, np.ndarray]:
    """The paper's bound (eq. 19) per coefficient, and R_j (the weighted RMS of each
    feature over the plan, feature units).

    The reduced error δK_j·R_j of coefficient j is bounded by its share of Δ (the
    residual RMS, reading units): |δK_j·R_j| < w_j·Δ, w_j = |K_j·R_j| / Σ|K_i·R_i|,
    so |δK_j| < w_j·Δ / R_j (reading units per feature unit)."""
    R_rms = np.sqrt((weight @ X**2) / weight.sum())
    c = np.abs(coefficients) * R_rms
    if np.any(R_rms == 0) or c.sum() == 0:
        raise StrapcalError("", "eq. 19", "a feature, or the whole row, is zero over the plan")
    w = c / c.sum()  # Eq. 19
    return w * residual_rms / R_rms, R_rms


@dataclass(frozen=True)
class ChannelErrors:
    """Error analysis of one regression channel. Per physical parameter (`parameters`,
    `units`; PARAMETERS[kind], angles about the nominal axis; β relative): `values`
    (β SI per reading unit), `sigma_noise` (P,), `sensitivity` (P, 8) = ∂p/∂s per unit
    of each stand parameter (StandAccuracy units), `bound` (P,) eq. 19. Per
    coefficient: `coefficient_sensitivity` (F, 8), `coefficient_bound` (F,),
    `feature_rms` (F,). `parameters` are PARAMETERS[kind] (angles about the nominal
    axis), then the paper's alpha_x, alpha_z where they are defined (P = 9): the
    canonical method, eq. (13) and the tolerances speak them."""

    channel: str
    kind: str
    parameters: tuple[str, ...]
    units: tuple[str, ...]
    values: np.ndarray
    sigma_noise: np.ndarray
    sensitivity: np.ndarray
    bound: np.ndarray
    coefficient_sensitivity: np.ndarray
    coefficient_bound: np.ndarray
    feature_rms: np.ndarray

    def stand_contributions(self, accuracy: StandAccuracy) -> np.ndarray:
        """|∂p/∂s|·δs, (P, 8), for the 1σ stand accuracies `accuracy`."""
        return np.abs(self.sensitivity) * accuracy_vector(accuracy)

    def sigma_stand(self, accuracy: StandAccuracy) -> np.ndarray:
        """The root-sum-square of the stand contributions, (P,)."""
        return np.linalg.norm(self.stand_contributions(accuracy), axis=1)


def _parsed(
    features: Sequence[str], coefficients: ArrayLike, covariance: np.ndarray, where: str
) -> tuple[tuple[Feature, ...], np.ndarray, np.ndarray]:
    try:
        feats = tuple(parse_feature(f) for f in features)
    except ValueError as exc:
        raise StrapcalError("", where, str(exc)) from exc
    K = np.asarray(coefficients, dtype=float).reshape(-1)
    C = np.asarray(covariance, dtype=float)
    if K.shape[0] != len(feats) or C.shape != (len(feats), len(feats)):
        raise StrapcalError(
            "",
            where,
            f"{len(feats)} features but {K.shape[0]} coefficients and a {C.shape} covariance",
        )
    if not (np.all(np.isfinite(K)) and np.all(np.isfinite(C))):
        raise StrapcalError("", where, "coefficients and covariance must be finite")
    return feats, K, C


def _linear_index(feats: tuple[Feature, ...], where: str) -> np.ndarray:
    """S (7, F): the linear sub-row is S·K; a linear term the channel model drops
    (held at 0) is a zero row."""
    names = [f.name for f in feats]
    S = np.zeros((len(CANONICAL_FEATURES), len(names)))
    for i, n in enumerate(CANONICAL_FEATURES):
        if n in names:
            S[i, names.index(n)] = 1.0
    if not S.any():
        raise StrapcalError("", where, "the row has no linear terms")
    return S


def channel_errors(
    service: ServiceFile,
    design: PlanDesign,
    channel_id: str,
    features: Sequence[str],
    coefficients: ArrayLike,
    covariance: np.ndarray,
    residual_rms: float,
    fixed: Sequence[str] = (),
    *,
    t_ref: float | None = None,
) -> ChannelErrors:
    """The error analysis of channel `channel_id` (module doc); the `fixed` features
    are held at their value, not estimated (no stand response, no eq. 19 share).

    `features`: names ("1", "a_x", "w_x^2"...), `coefficients` (F,) reading units per
    feature unit, `covariance` (F, F) their LS covariance, `residual_rms` Δ per sample
    (reading units); `design` from `plan_design` on the same service file. The
    physical parameters are those of the linear row at `t_ref` (K): every T^k·g
    feature folded into g (strapcal.model.reference_row), as the results state them;
    None: at 0 K, the T features left out.
    """
    ch = _channel(service, channel_id)
    where = f"line {ch.line}: channel {ch.id}"
    try:
        feats, K, C = _parsed(features, coefficients, covariance, where)
        if any(f.exponents[6] for f in feats) and design.R.shape[1] < 8:
            raise StrapcalError("", where, "temperature terms need a design with T")
        lin = _linear_index(feats, where)
        if t_ref is not None:  # the linear row at T_ref, as the results state it
            lin = fold_matrix([f.name for f in feats], t_ref)
        nominal = (ch.alpha_x, ch.alpha_z)
        values, J = physical_jacobian(ch.kind, lin @ K, nominal, paper=True)
        dK = coefficient_sensitivity(design, feats, K, where, fixed)
        b_coef, R_rms = eq19_bound(evaluate(feats, design.R), design.weight, K, float(residual_rms))
        b_coef = np.where([f.name in set(fixed) for f in feats], 0.0, b_coef)
    except StrapcalError as exc:
        raise StrapcalError(service.path, where, exc.reason) from None
    names = parameter_names(ch.kind, nominal)
    units = tuple({**_COMMON_UNITS, **_UNITS[ch.kind]}[n] for n in names)
    # Delta method: Cov_p = J·Cov_K·Jᵀ over the linear sub-row.
    sigma_noise = np.sqrt(np.maximum(np.einsum("pi,ij,pj->p", J, lin @ C @ lin.T, J), 0.0))
    # Eq. 19 for p: the worst case of the coefficient bounds, Σ_j |∂p/∂K_j|·b_j.
    # At T_ref a coefficient K_j of T^k·g moves p by Σ_g J_pg·S_gj (S the fold).
    bound = np.abs(J) @ (lin @ b_coef) if t_ref is None else np.abs(J @ lin) @ b_coef
    return ChannelErrors(
        ch.id, ch.kind, names, units, values, sigma_noise, J @ (lin @ dK), bound, dK, b_coef, R_rms
    )


def _channel(service: ServiceFile, channel_id: str) -> Channel:
    """The accelerometer or gyro channel `channel_id`, or a StrapcalError."""
    try:
        ch = service.device.channel(channel_id)
    except KeyError:
        raise StrapcalError(service.path, f"channel {channel_id}", "no such channel") from None
    if ch.kind not in PARAMETERS:
        raise StrapcalError(
            service.path,
            f"line {ch.line}: channel {ch.id}",
            f"a {ch.kind} channel has no physical view",
        )
    return ch


def parameter_errors(
    analysis: ChannelErrors,
    accuracy: StandAccuracy,
    canonical_sigma: Mapping[str, float] | None = None,
    monte_carlo_sigma: Mapping[str, float] | None = None,
) -> list[ParameterErrors]:
    """One ParameterErrors per physical parameter of the channel: σ_noise, σ_stand at
    the stand's `accuracy`, the eq. (19) bound and, where given (parameter name →
    1σ in the same unit, β relative), the canonical and Monte Carlo σ."""
    sigma_stand = analysis.sigma_stand(accuracy)
    canon = canonical_sigma or {}
    mc = monte_carlo_sigma or {}
    return [
        ParameterErrors(
            analysis.channel,
            name,
            unit,
            float(analysis.sigma_noise[k]),
            float(sigma_stand[k]),
            float(analysis.bound[k]),
            canon.get(name),
            mc.get(name),
        )
        for k, (name, unit) in enumerate(zip(analysis.parameters, analysis.units))
    ]
