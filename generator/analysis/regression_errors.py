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

X is built on the plan's sample times (strapcal.analysis.budget.variations.sample_times: k/f_s over the
dwell), with the commanded table angle ψI0 + χ·Ω_c·t (not a logged one). A static
position is one row weighted by its sample count: its R is constant, so this is
exactly the sum over its samples. ∂X/∂s is exact in φ (the monomials' derivative)
and a central difference in R (step 1e-6 of the parameter's scale).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from strapcal.analysis.budget.variations import sample_times
from strapcal.errors import StrapcalError
from strapcal.model.kinematics import StandErrors, input_vectors
from strapcal.model.physical import NAMES, physical_view, view_jacobian
from strapcal.results import CANONICAL_FEATURES, STAND_PARAMETERS, ParameterErrors
from strapcal.service import Channel, Position, ServiceFile, StandAccuracy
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
_COMMON_UNITS = {"beta": "1", "alpha_x": "rad", "alpha_z": "rad"}
_STEP = 1e-6


def accuracy_vector(accuracy: StandAccuracy) -> np.ndarray:
    """The 1σ stand accuracies in STAND_PARAMETERS order (SI; rate relative)."""
    return np.array([getattr(accuracy, n) for n in STAND_PARAMETERS], dtype=float)


@dataclass(frozen=True)
class PlanDesign:
    """Inputs of the regression over the plan: R (m, 7|8), row weights (m,) (sample
    counts), dR (8, m, 7|8) = ∂R/∂s per unit of each stand parameter (STAND_PARAMETERS
    order, units as StandAccuracy: rate relative, angles rad, g m/s^2, Ω_E rad/s),
    `position` (m,) the plan index (0-based) of each row's position."""

    R: np.ndarray
    weight: np.ndarray
    dR: np.ndarray
    position: np.ndarray


def _position_inputs(
    service: ServiceFile,
    p: Position,
    temperatures: Mapping[str, float] | None,
    chi: float,
    errors: StandErrors | None,
) -> np.ndarray:
    t = sample_times(p, service.interface.sample_rate)
    temp = None
    if temperatures is not None:
        T = p.temperature if p.temperature is not None else temperatures.get(p.name)
        if T is None:
            raise StrapcalError(
                service.path,
                f"line {p.line}: position {p.name}",
                "the model has temperature terms but the position sets none",
            )
        temp = np.full(t.shape, T)
    return input_vectors(service.stand, p, t, None, temp, chi=chi, errors=errors)


def _plan_inputs(
    service: ServiceFile,
    temperatures: Mapping[str, float] | None,
    chi: float,
    errors: StandErrors | None,
) -> np.ndarray:
    return np.vstack(
        [_position_inputs(service, p, temperatures, chi, errors) for p in service.plan.positions]
    )


def logs_table_angle(service: ServiceFile) -> bool:
    """Whether the raw data carries the table's inner-axis angle."""
    iface = service.interface
    if iface.binary is None and iface.text is None:
        return False  # an interface under construction (tests): nothing logged
    return any(f.role == "table-angle" for f in iface.reading_fields())


def rate_immune(service: ServiceFile) -> ServiceFile:
    """`service` with no rate or turn-angle error where the data logs the table
    angle: the fit and the canonical formulas then take the turning rate from the
    log, so the stand's rate and χ errors do not reach them."""
    if not logs_table_angle(service):
        return service
    acc = dataclasses.replace(service.stand.accuracy, rate=0.0, chi=0.0)
    return dataclasses.replace(service, stand=dataclasses.replace(service.stand, accuracy=acc))


def plan_design(
    service: ServiceFile,
    *,
    with_temperature: bool = False,
    chi: float = 1.0,
    temperatures: Mapping[str, float] | None = None,
) -> PlanDesign:
    """R, weights and ∂R/∂s over the plan's sample times (module doc), for a nominal
    rotation-angle factor `chi`. With temperature terms, T of a position is the
    plan's set temperature, else `temperatures` (position → K, e.g. the mean the
    data logged). Raises StrapcalError on an empty plan."""
    temps = dict(temperatures or {}) if with_temperature else None
    if not service.plan.positions:
        raise StrapcalError(service.path, "plan", "the plan has no positions")
    fs = service.interface.sample_rate
    weight = [
        np.full(1, float(max(1, round(p.duration * fs))))
        if p.kind == "static"
        else np.ones(sample_times(p, fs).shape[0])
        for p in service.plan.positions
    ]
    position = np.concatenate([np.full(w.shape[0], k) for k, w in enumerate(weight)])
    weight = np.concatenate(weight)
    R = _plan_inputs(service, temps, chi, None)
    scale = {"g": service.stand.g, "earth_rate": service.stand.earth_rate}
    # Where the data logs the table angle, the fit takes the turning rate from it
    # (strapcal.fit.collect): a rate or turn-angle error of the stand does not enter.
    immune = {"rate", "chi"} if logs_table_angle(service) else set()
    dR = []
    for name in STAND_PARAMETERS:
        if name in immune:
            dR.append(np.zeros_like(R))
            continue
        h = _STEP * scale.get(name, 1.0)
        plus = _plan_inputs(service, temps, chi, StandErrors(**{name: h}))
        minus = _plan_inputs(service, temps, chi, StandErrors(**{name: -h}))
        dR.append((plus - minus) / (2.0 * h))
    return PlanDesign(R, weight, np.stack(dR), position)


def feature_increment(features: Sequence[Feature], R: np.ndarray, dR: np.ndarray) -> np.ndarray:
    """dX = Σ_k ∂φ/∂x_k · dx_k, (m, F), for input increments dR shaped like R."""
    out = np.zeros((R.shape[0], len(features)))
    for j, f in enumerate(features):
        for k, e in enumerate(f.exponents):
            if e == 0:
                continue
            lowered = list(f.exponents)
            lowered[k] -= 1
            out[:, j] += e * evaluate((Feature(tuple(lowered)),), R)[:, 0] * dR[:, k + 1]
    return out


def weighted_solve(X: np.ndarray, weight: np.ndarray, B: np.ndarray, where: str) -> np.ndarray:
    """(XᵀWX)⁻¹XᵀW·B by least squares on column-scaled √W·X (no normal equations)."""
    sw = np.sqrt(weight)[:, None]
    A = X * sw
    scale = np.linalg.norm(A, axis=0)
    if np.any(scale == 0):
        raise StrapcalError("", where, "a feature is zero over the whole plan")
    sol, _, rank, _ = np.linalg.lstsq(A / scale, B * sw, rcond=None)
    if rank < X.shape[1]:
        raise StrapcalError(
            "", where, f"the plan determines only {rank} of {X.shape[1]} coefficients"
        )
    return sol / scale[:, None]


def coefficient_sensitivity(
    design: PlanDesign, features: Sequence[Feature], coefficients: np.ndarray, where: str = ""
) -> np.ndarray:
    """∂K/∂s, (F, 8): the estimator's response to each stand parameter per unit
    (STAND_PARAMETERS order), δK = (XᵀX)⁻¹Xᵀ·(∂X/∂s)·K (linearised, reading units
    per feature unit per unit of s)."""
    X = evaluate(tuple(features), design.R)
    B = np.column_stack(
        [feature_increment(features, design.R, d) @ coefficients for d in design.dR]
    )
    return weighted_solve(X, design.weight, B, where)


def physical_jacobian(kind: str, k_linear: Sequence[float]) -> tuple[np.ndarray, np.ndarray]:
    """Physical parameters (PARAMETERS[kind]; β SI per reading unit) of a linear K row
    over CANONICAL_FEATURES and J = ∂p/∂K (P, 7), the exact Jacobian of the delta
    method (strapcal.model.physical), its β row relative (∂β/∂K / β, so σ_β comes out
    relative like the tolerance). StrapcalError at α_Z = 0 or 180°."""
    view = physical_view(kind, np.asarray(k_linear, dtype=float))
    J = view_jacobian(kind, np.asarray(k_linear, dtype=float))
    values = np.array(view.values)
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
    `units`; β relative): `values` (β SI per reading unit), `sigma_noise` (P,),
    `sensitivity` (P, 8) = ∂p/∂s per unit of each stand parameter (StandAccuracy
    units), `bound` (P,) eq. 19. Per coefficient: `coefficient_sensitivity` (F, 8),
    `coefficient_bound` (F,), `feature_rms` (F,)."""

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
    features: Sequence[str], coefficients: Sequence[float], covariance: np.ndarray, where: str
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
    names = [f.name for f in feats]
    missing = [n for n in CANONICAL_FEATURES if n not in names]
    if missing:
        raise StrapcalError("", where, f"the row lacks the linear terms {missing}")
    return np.array([names.index(n) for n in CANONICAL_FEATURES])


def channel_errors(
    service: ServiceFile,
    design: PlanDesign,
    channel_id: str,
    features: Sequence[str],
    coefficients: Sequence[float],
    covariance: np.ndarray,
    residual_rms: float,
) -> ChannelErrors:
    """The error analysis of channel `channel_id` (module doc).

    `features`: names ("1", "a_x", "w_x^2"...), `coefficients` (F,) reading units per
    feature unit, `covariance` (F, F) their LS covariance, `residual_rms` Δ per sample
    (reading units); `design` from `plan_design` on the same service file.
    """
    ch = _channel(service, channel_id)
    where = f"line {ch.line}: channel {ch.id}"
    try:
        feats, K, C = _parsed(features, coefficients, covariance, where)
        if any(f.exponents[6] for f in feats) and design.R.shape[1] < 8:
            raise StrapcalError("", where, "temperature terms need a design with T")
        lin = _linear_index(feats, where)
        values, J = physical_jacobian(ch.kind, K[lin])
        dK = coefficient_sensitivity(design, feats, K, where)
        b_coef, R_rms = eq19_bound(evaluate(feats, design.R), design.weight, K, float(residual_rms))
    except StrapcalError as exc:
        raise StrapcalError(service.path, where, exc.reason) from None
    names = PARAMETERS[ch.kind]
    units = tuple({**_COMMON_UNITS, **_UNITS[ch.kind]}[n] for n in names)
    # Delta method: Cov_p = J·Cov_K·Jᵀ over the linear sub-row.
    sigma_noise = np.sqrt(np.maximum(np.einsum("pi,ij,pj->p", J, C[np.ix_(lin, lin)], J), 0.0))
    # Eq. 19 for p: the worst case of the coefficient bounds, Σ_j |∂p/∂K_j|·b_j.
    bound = np.abs(J) @ b_coef[lin]
    return ChannelErrors(
        ch.id, ch.kind, names, units, values, sigma_noise, J @ dK[lin], bound, dK, b_coef, R_rms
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
