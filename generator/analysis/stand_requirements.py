"""Stand requirements (the paper's open question, SPEC §6): how good must the stand be?

For every toleranced parameter p of a channel (Channel.tolerances, limit L, β
relative) the regression's 1σ is

    σ_p² = σ_noise,p² + Σ_s (S_ps·δs)²

with S_ps = ∂p/∂s the propagated sensitivity (strapcal.analysis.regression_errors) and δs
the 1σ accuracy of stand parameter s. The 3σ rule: a tolerance is met when
3·σ_p ≤ L, i.e. σ_p ≤ L/3 (a healthy unit then lies within its limit with 99.7 %
probability when the estimate is Gaussian and unbiased).

Taking one stand parameter s at a time, the others at the stand's current accuracy,
the largest admissible δs for p is, in closed form (the model is linear in δs),

    δs_max = √((L/3)² − σ_noise,p² − Σ_{s'≠s} (S_ps'·δs')²) / |S_ps|

(0 when the rest alone already exceeds L/3; ∞ when p does not depend on s). The
requirement on s is the smallest δs_max over all toleranced parameters of all
channels, and that parameter is the limiting one.

`nominal_analyses` gives the analyses these take before any data exists: the device's
nominal channel parameters, the noise of the service file's noise densities.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from strapcal.analysis.plan_design import (
    PlanDesign,
    estimated,
    estimated_inverse,
    plan_design,
    time_base,
)
from strapcal.analysis.regression_errors import ChannelErrors, accuracy_vector, channel_errors
from strapcal.errors import StrapcalError
from strapcal.fit.bias_process import position_weights
from strapcal.fit.channels import ChannelSpec, specs_from_service
from strapcal.model.physical import NAMES, k_row_from_physical
from strapcal.results import CANONICAL_FEATURES, STAND_PARAMETERS, StandRequirement
from strapcal.service import ServiceFile, StandAccuracy
from strapcal.service.features import INPUTS, evaluate

_T = INPUTS.index("T")

COVERAGE = 3.0  # the 3σ rule: σ ≤ tolerance / 3


@dataclass(frozen=True)
class ToleranceBudget:
    """One toleranced parameter with the plan and stand as given: its limit L, 1σ
    parts (in `unit`, β relative), and `ratio` = 3·σ_total / L (≤ 1: met)."""

    channel: str
    parameter: str
    unit: str
    limit: float
    sigma_noise: float
    sigma_stand: float
    sigma_total: float
    ratio: float

    @property
    def passed(self) -> bool:
        """True when the 3σ rule holds: 3·σ_total ≤ limit."""
        return self.ratio <= 1.0


@dataclass(frozen=True)
class _Toleranced:
    """A toleranced parameter: channel, name, limit, σ_noise, sensitivity row (8,)."""

    channel: str
    parameter: str
    unit: str
    limit: float
    sigma_noise: float
    sensitivity: np.ndarray


def _toleranced(service: ServiceFile, analyses: Sequence[ChannelErrors]) -> list[_Toleranced]:
    """Every tolerance of the device matched to its channel's analysis."""
    out = []
    for a in analyses:
        ch = service.device.channel(a.channel)
        for tol in ch.tolerances:
            if tol.parameter not in a.parameters:
                raise StrapcalError(
                    service.path,
                    f"line {ch.line}: channel {ch.id}",
                    f"tolerance on {tol.parameter!r}: a {ch.kind} channel "
                    f"has {', '.join(a.parameters)}",
                )
            if not (tol.limit > 0 and math.isfinite(tol.limit)):
                raise StrapcalError(
                    service.path,
                    f"line {ch.line}: channel {ch.id}",
                    f"tolerance on {tol.parameter} must be positive and finite",
                )
            k = a.parameters.index(tol.parameter)
            out.append(
                _Toleranced(
                    a.channel,
                    tol.parameter,
                    a.units[k],
                    tol.limit,
                    float(a.sigma_noise[k]),
                    a.sensitivity[k],
                )
            )
    return out


def tolerance_budget(
    service: ServiceFile, analyses: Sequence[ChannelErrors], accuracy: StandAccuracy | None = None
) -> list[ToleranceBudget]:
    """The error budget of the plan as given: σ of every toleranced parameter with
    the stand's accuracies (or `accuracy`), against its tolerance (3σ rule)."""
    acc = accuracy_vector(accuracy or service.stand.accuracy)
    out = []
    for t in _toleranced(service, analyses):
        stand = float(np.linalg.norm(t.sensitivity * acc))
        total = math.hypot(t.sigma_noise, stand)
        out.append(
            ToleranceBudget(
                t.channel,
                t.parameter,
                t.unit,
                t.limit,
                t.sigma_noise,
                stand,
                total,
                COVERAGE * total / t.limit,
            )
        )
    return out


def admissible_error(t: _Toleranced, s: int, accuracy: np.ndarray) -> float:
    """The largest 1σ of stand parameter `s` (index in STAND_PARAMETERS) that keeps
    σ_p ≤ L/3 with the other stand parameters at `accuracy` (module doc); SI as
    StandAccuracy (rate relative)."""
    others = np.delete(t.sensitivity * accuracy, s)
    room = (t.limit / COVERAGE) ** 2 - t.sigma_noise**2 - float(others @ others)
    slope = abs(float(t.sensitivity[s]))
    if slope == 0.0:
        return math.inf
    return math.sqrt(room) / slope if room > 0 else 0.0


def _span(service: ServiceFile) -> dict[str, float]:
    """The whole range of each stand parameter (SI as StandAccuracy)."""
    st = service.stand
    return {
        "g": st.g,
        "earth_rate": st.earth_rate,
        "rate": 1.0,
        "latitude": math.pi / 2,
        "psi_i": math.pi,
        "psi_m": math.pi,
        "psi_o": math.pi,
        "chi": 1.0,
    }


def stand_requirements(
    service: ServiceFile,
    analyses: Sequence[ChannelErrors],
    declared: StandAccuracy | None = None,
) -> list[StandRequirement]:
    """One StandRequirement per stand parameter (STAND_PARAMETERS order): the largest
    admissible 1σ (SI as StandAccuracy; ∞ with empty limiting names when no
    toleranced parameter depends on it, or only beyond the parameter's whole range),
    the current accuracy, and the limiting channel and parameter. Empty when the
    device has no tolerances. `declared`: the service file's accuracies where
    `service` is the analysis's view of the stand (plan_design.time_base): the
    current column then shows the stand as declared, and the turn rate at the rate
    error that acts on logged turns (the fitted clock's δb/b ⊕ the stated time base)."""
    tols = _toleranced(service, analyses)
    if not tols:
        return []
    acc = accuracy_vector(service.stand.accuracy)
    shown = acc
    if declared is not None:
        st = service.stand
        rate = st.clock_rate if st.clock_rate > 0.0 else declared.rate
        shown = accuracy_vector(dataclasses.replace(declared, rate=rate))
    span = _span(service)
    out = []
    for s, name in enumerate(STAND_PARAMETERS):
        limits = [admissible_error(t, s, acc) for t in tols]
        # An "admissible" error as large as the parameter itself (a heading error of
        # 10⁵ rad) lies far outside the linearisation: the plan does not constrain it.
        limits = [v if v < span[name] else math.inf for v in limits]
        k = int(np.argmin(limits))
        lim = tols[k] if math.isfinite(limits[k]) else None
        out.append(
            StandRequirement(
                name,
                limits[k],
                float(shown[s]),
                lim.channel if lim else "",
                lim.parameter if lim else "",
            )
        )
    return out


def with_accuracy(accuracy: StandAccuracy, parameter: str, value: float) -> StandAccuracy:
    """`accuracy` with stand parameter `parameter` (a STAND_PARAMETERS name) set to
    `value` (SI, rate relative): to re-check a requirement."""
    if parameter not in STAND_PARAMETERS:
        raise StrapcalError("", "stand/accuracy", f"no stand parameter {parameter!r}")
    return dataclasses.replace(accuracy, **{parameter: value})


def nominal_analyses(service: ServiceFile) -> list[ChannelErrors]:
    """regression_errors.ChannelErrors of every accelerometer / gyro channel for its
    nominal parameters (μ = bias, β = scale, nominal axis, no cross terms), at its
    fixed degree (else its highest), with white noise σ = N·√f_s / β per sample
    (reading units; N the service file's noise density) and LS covariance σ²(XᵀX)⁻¹
    plus the datasheet bias instability's part (`fit.bias_process.position_bias_covariance`).
    A row with temperature features is taken at the plan's set temperatures and its
    parameters at T_ref, the plan mean a run with nothing logged states them at
    (strapcal.fit.reference_temperature)."""
    specs = specs_from_service(service)
    chosen = [s.features(s.degree or s.max_degree) for s in specs]
    thermal = any(
        f.exponents[_T]
        for c, fs in zip(service.device.channels, chosen)
        if c.kind in NAMES
        for f in fs
    )
    design = plan_design(service, with_temperature=thermal)
    t_ref = _plan_mean_temperature(service) if thermal else None
    out = []
    for ch, spec, feats in zip(service.device.channels, specs, chosen):
        if ch.kind not in NAMES:
            continue
        names = tuple(f.name for f in feats)
        K = np.zeros(len(feats))
        nominal_row = k_row_from_physical(
            ch.kind, {"mu": ch.bias, "beta": ch.scale, "alpha_x": ch.alpha_x, "alpha_z": ch.alpha_z}
        )
        for n, value in zip(CANONICAL_FEATURES, nominal_row):
            if n in names:  # a dropped linear term is held at 0
                K[names.index(n)] = value
        held = tuple(n for n, _ in spec.fixed)
        for n, value in spec.fixed:  # a fixed term is held at its value
            K[names.index(n)] = value
        sigma = ch.noise_density * math.sqrt(service.interface.sample_rate) / ch.scale
        where = f"line {ch.line}: channel {ch.id}"
        X = evaluate(feats, design.R)
        try:
            inv = estimated_inverse(X, design.weight, where, estimated(feats, held))
        except StrapcalError as exc:
            raise StrapcalError(service.path, where, exc.reason) from None
        # σ²(XᵀX)⁻¹ and, as the calibration reports it, the bias instability's part
        sums = np.zeros((len(service.plan.positions), X.shape[1]))
        np.add.at(sums, design.position, X * design.weight[:, None])
        middle = inv @ sums.T
        cov = sigma**2 * inv + datasheet_bias_covariance(middle, spec, design)
        out.append(channel_errors(service, design, ch.id, names, K, cov, sigma, held, t_ref=t_ref))
    return out


def datasheet_bias_covariance(
    middle: np.ndarray, spec: ChannelSpec, design: PlanDesign
) -> np.ndarray:
    """The datasheet bias instability's part of a nominal plan's K covariance
    (fit.bias_process.position_bias_covariance): σ_b²·M·Mᵀ, M = (XᵀX)⁻¹·S (S the plan
    positions' feature sums, (F, P)), or M·diag(w_p·B²)·Mᵀ for a Gauss–Markov bias
    with the weights of each position's sample count; reading units²."""
    if math.isinf(spec.correlation_samples):
        return spec.position_bias**2 * (middle @ middle.T)
    samples = np.bincount(design.position, design.weight, middle.shape[1])
    w = position_weights(samples, spec.correlation_samples)
    return (middle * (spec.position_bias**2 * w)) @ middle.T


def _plan_mean_temperature(service: ServiceFile) -> float:
    """The mean of the plan positions' set temperatures (K), as
    `strapcal.fit.reference_temperature` takes T_ref with nothing logged; every
    position sets one (`plan_design` has refused the plan otherwise)."""
    temps = [float(p.temperature) for p in service.plan.positions if p.temperature is not None]
    return sum(temps) / len(temps)


def service_requirements(service: ServiceFile) -> list[StandRequirement]:
    """`stand_requirements` before any data exist (`strapcal budget`, `docs SERVICE`): on
    the nominal analyses of the stand as a run sees it (`plan_design.time_base`: a
    stated time-base accuracy acts on logged turns), the current column as declared."""
    view = time_base(service)
    return stand_requirements(view, nominal_analyses(view), service.stand.accuracy)
