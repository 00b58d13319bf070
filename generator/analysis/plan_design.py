"""The regression's design over the plan (strapcal.analysis.regression_errors): the
inputs R, the row weights, ∂R/∂s, and the weighted least-squares solves over them.

X is built on the plan's sample times (strapcal.analysis.budget.variations.sample_times:
k/f_s over the dwell), with the commanded table angle ψI0 + χ·Ω_c·t (not a logged one). A static
position is one row weighted by its sample count: its R is constant, so this is
exactly the sum over its samples. ∂X/∂s is exact in φ (the monomials' derivative)
and a central difference in R (step 1e-6 of the parameter's scale).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import cast

import numpy as np
from strapcal.analysis.budget.variations import sample_times
from strapcal.analysis.design_memo import remembered
from strapcal.analysis.feature_partials import partials
from strapcal.errors import StrapcalError
from strapcal.model.kinematics import StandErrors
from strapcal.model.stacked_inputs import stacked_input_vectors
from strapcal.results import STAND_PARAMETERS
from strapcal.results.coverage import effective_dof
from strapcal.service import Position, ServiceFile
from strapcal.service.features import Feature, evaluate

_STEP = 1e-6
MAX_ROWS = 720  # design rows of one turning position (thinned beyond)


@dataclass(frozen=True)
class PlanDesign:
    """Inputs of the regression over the plan: R (m, 7|8), row weights (m,) (sample
    counts), dR (8, m, 7|8) = ∂R/∂s per unit of each stand parameter (STAND_PARAMETERS
    order, units as StandAccuracy: rate relative, angles rad, g m/s^2, Ω_E rad/s),
    `position` (m,) the plan index (0-based) of each row's position; `dT` (m, 8)
    = ∂R/∂T per K of a temperature-reading error (the T column 1, the rest 0) where
    R carries T, else None (strapcal.service.temperature_accuracy)."""

    R: np.ndarray
    weight: np.ndarray
    dR: np.ndarray
    position: np.ndarray
    dT: np.ndarray | None = None


def _plan_samples(
    service: ServiceFile, temperatures: Mapping[str, float] | None
) -> tuple[list[np.ndarray], list[np.ndarray] | None]:
    """Each position's design times (s) and, with temperature terms, its T (K)."""
    fs = service.interface.sample_rate
    times = [design_times(p, fs)[0] for p in service.plan.positions]
    if temperatures is None:
        return times, None
    temps = []
    for p, t in zip(service.plan.positions, times, strict=True):
        # the data's mean T where logged, as the fit uses it (strapcal.fit.collect)
        T = temperatures.get(p.name, p.temperature)
        if T is None:
            raise StrapcalError(
                service.path,
                f"line {p.line}: position {p.name}",
                "the model has temperature terms but the position sets none",
            )
        temps.append(np.full(t.shape, T))
    return times, temps


def _plan_inputs(
    service: ServiceFile,
    samples: tuple[list[np.ndarray], list[np.ndarray] | None],
    chi: float,
    errors: StandErrors | None,
) -> np.ndarray:
    # all positions in one stack: the same values as input_vectors per position
    times, temps = samples
    return stacked_input_vectors(
        service.stand, service.plan.positions, times, temps, chi=chi, errors=errors
    )


def design_times(p: Position, fs: float) -> tuple[np.ndarray, np.ndarray]:
    """The design's sample times of position `p` (s) and their weights: every
    THIN-th sample of a turning position, weighted by the samples it stands for
    (the sums over a turn of the degree ≤ 3 features are trigonometric polynomials
    of low order, which the thinned grid sums alike); a static position's one row."""
    t = sample_times(p, fs)
    if p.kind == "static" or t.shape[0] <= MAX_ROWS:
        return t, np.ones(t.shape[0])
    step = int(np.ceil(t.shape[0] / MAX_ROWS))
    w = np.full(t[::step].shape[0], float(step))
    w[-1] = t.shape[0] - step * (w.shape[0] - 1)
    return t[::step], w


def logs_table_angle(service: ServiceFile) -> bool:
    """Whether the raw data carries the table's inner-axis angle."""
    iface = service.interface
    if iface.binary is None and iface.text is None:
        return False  # an interface under construction (tests): nothing logged
    return any(f.role == "table-angle" for f in iface.reading_fields())


def rate_immune(service: ServiceFile) -> ServiceFile:
    """`service` with no stand rate or turn-angle error where the data logs the table
    angle: the fit and the canonical formulas then take the turning rate from the
    log, so the stand's rate and χ errors do not reach them. A rate error remains where
    the log's stamps were put on the device's sample clock: its period's relative σ
    (`Stand.clock_rate`, `with_clock`), one common error of every logged turn, and so
    does the time base's stated accuracy (`time_base`)."""
    st = service.stand
    if st.clock_rate > 0.0:  # the analysis's view already
        return with_clock(service, st.clock_rate, st.clock_dof)
    return time_base(service)


def time_base(service: ServiceFile, fitted: float = 0.0, dof: float = math.inf) -> ServiceFile:
    """`with_clock` at the relative 1σ of every logged turn's rate: the stated accuracy
    of the clock the times are counted in (`Stand.time_base_accuracy`, Type B) ⊕ the
    fitted sample clock's δb/b (`fitted`, Type A with ν `dof`; 0 without a fitted
    clock), with its ν by Welch–Satterthwaite (GUM G.2b, 5.1.2)."""
    stated = service.stand.time_base_accuracy
    nu = effective_dof([stated, fitted], [math.inf, dof])
    return with_clock(service, math.hypot(stated, fitted), nu)


def clock_dof(service: ServiceFile) -> float | None:
    """ν of the logged turns' rate error where it is a Type A estimate (a fitted sample
    clock, `with_clock`), else None: no such error, or a stated (Type B) one alone."""
    st = service.stand
    return st.clock_dof if st.clock_rate > 0.0 and math.isfinite(st.clock_dof) else None


def with_clock(service: ServiceFile, clock_rate: float, dof: float = math.inf) -> ServiceFile:
    """`rate_immune`'s service with `clock_rate` (relative 1σ; 0: none) the rate accuracy
    of every logged turn (strapcal.fit.sample_clock), `dof` that σ's degrees of freedom
    (∞: Type B): the analysis's view of the stand once the data are read. Unchanged
    where no table angle is logged."""
    st = service.stand
    if not logs_table_angle(service) or (
        st.clock_rate == clock_rate == st.accuracy.rate
        and st.accuracy.chi == 0
        and st.clock_dof == dof
    ):
        return service  # the analysis's view already: the same object keeps its design
    acc = dataclasses.replace(st.accuracy, rate=clock_rate, chi=0.0)
    stand = dataclasses.replace(st, accuracy=acc, clock_rate=clock_rate, clock_dof=dof)
    return dataclasses.replace(service, stand=stand)


def plan_design(
    service: ServiceFile,
    *,
    with_temperature: bool = False,
    chi: float = 1.0,
    temperatures: Mapping[str, float] | None = None,
) -> PlanDesign:
    """R, weights and ∂R/∂s over the plan's sample times (module doc), for a nominal
    rotation-angle factor `chi`. With temperature terms, T of a position is
    `temperatures` (position → K, the mean the data logged), else the plan's set
    temperature. Raises StrapcalError on an empty plan. Built once per service file,
    χ and temperatures in a process (strapcal.analysis.design_memo)."""
    temps = dict(temperatures or {}) if with_temperature else None
    key = (chi, None if temps is None else tuple(sorted(temps.items())))
    return remembered(service, key, lambda: _build(service, chi, temps))


def _build(service: ServiceFile, chi: float, temps: dict[str, float] | None) -> PlanDesign:
    if not service.plan.positions:
        raise StrapcalError(service.path, "plan", "the plan has no positions")
    fs = service.interface.sample_rate
    weights = [
        np.full(1, float(max(1, round(p.duration * fs))))
        if p.kind == "static"
        else design_times(p, fs)[1]
        for p in service.plan.positions
    ]
    position = np.concatenate([np.full(w.shape[0], k) for k, w in enumerate(weights)])
    weight = np.concatenate(weights)
    samples = _plan_samples(service, temps)
    R = _plan_inputs(service, samples, chi, None)
    scale = {"g": service.stand.g, "earth_rate": service.stand.earth_rate}
    # A logged table angle gives the turns' rate (strapcal.fit.collect): no stand rate or
    # turn-angle error enters, but the sample clock's relative rate error does (`with_clock`).
    logged, clock = logs_table_angle(service), service.stand.clock_rate > 0.0
    immune = ({"chi"} if clock else {"rate", "chi"}) if logged else set()
    dR = np.zeros((len(STAND_PARAMETERS), *R.shape))  # filled in place: no 6 MB stack copy
    for k, name in enumerate(STAND_PARAMETERS):
        if name in immune:
            continue
        # R is linear in g and Ω_E: any step is exact, one of 0 (a bench without
        # Earth rate) is not a step.
        h = _STEP * (scale.get(name, 1.0) or 1.0)
        plus = _plan_inputs(service, samples, chi, StandErrors(**{name: h}))
        minus = _plan_inputs(service, samples, chi, StandErrors(**{name: -h}))
        np.divide(np.subtract(plus, minus, out=dR[k]), 2.0 * h, out=dR[k])
    dT = None
    if temps is not None:  # the fit reads T into R's last column as it is logged or set
        dT = np.zeros_like(R)
        dT[:, -1] = 1.0
    return PlanDesign(R, weight, dR, position, dT)


def feature_increment(features: Sequence[Feature], R: np.ndarray, dR: np.ndarray) -> np.ndarray:
    """dX = Σ_k ∂φ/∂x_k · dx_k, (m, F), for input increments dR shaped like R."""
    out = np.zeros((R.shape[0], len(features)))
    for j, k, slope in partials(features, R):  # ∂φ_j/∂x_k, once per design
        out[:, j] += slope * dR[:, k + 1]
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
    design: PlanDesign,
    features: Sequence[Feature],
    coefficients: np.ndarray,
    where: str = "",
    fixed: Sequence[str] = (),
) -> np.ndarray:
    """∂K/∂s, (F, 8): the estimator's response to each stand parameter per unit
    (STAND_PARAMETERS order), δK = (XᵀX)⁻¹Xᵀ·(∂X/∂s)·K (linearised, reading units
    per feature unit per unit of s); 0 at the `fixed` features, which are not
    estimated (their contribution still moves with s, in ∂X/∂s·K)."""
    # the responses b_s the other sections share (that module imports this one)
    from strapcal.analysis.design_products import stand_response

    X = evaluate(tuple(features), design.R)
    B = np.column_stack(
        [stand_response(design, features, coefficients, s) for s in range(len(design.dR))]
    )
    est = estimated(features, fixed)
    if est.all():  # the same array, so the same bytes as without fixed terms
        return weighted_solve(X, design.weight, B, where)
    out = np.zeros((len(est), B.shape[1]))
    out[est] = weighted_solve(X[:, est], design.weight, B, where)
    return out


def estimated(features: Sequence[Feature], fixed: Sequence[str]) -> np.ndarray:
    """True at the features a fit estimates: those not held at a given value."""
    held = set(fixed)
    return np.array([f.name not in held for f in features], dtype=bool)


def estimated_inverse(X: np.ndarray, weight: np.ndarray, where: str, est: np.ndarray) -> np.ndarray:
    """(XᵀWX)⁻¹ over the estimated columns `est` (bool), zero rows and columns at the
    others (held at a given value: no data moves them)."""
    if est.all():  # the same array, so the same bytes as without fixed terms
        return inverse_normal(X, weight, where)
    inv = np.zeros((len(est), len(est)))
    inv[np.ix_(est, est)] = inverse_normal(X[:, est], weight, where)
    return inv


def inverse_normal(X: np.ndarray, weight: np.ndarray, where: str) -> np.ndarray:
    """(XᵀWX)⁻¹ from the QR factor of the column-scaled √W·X (no normal equations);
    StrapcalError if the plan leaves a coefficient undetermined."""
    A = X * np.sqrt(weight)[:, None]
    scale = np.linalg.norm(A, axis=0)
    if np.any(scale == 0):
        raise StrapcalError("", where, "a feature is zero over the whole plan")
    # numpy's stubs type every mode as QRResult; mode "r" returns R alone.
    R = cast(np.ndarray, np.linalg.qr(A / scale, mode="r"))
    d = np.abs(np.diag(R))
    if d.min() <= 1e-10 * d.max():
        raise StrapcalError("", where, "the plan cannot determine every coefficient")
    Rinv = np.linalg.solve(R, np.eye(R.shape[0]))
    return (Rinv @ Rinv.T) / np.outer(scale, scale)


@dataclass(frozen=True)
class PositionSums:
    """A row's features over the plan, grouped by position (rows of one position are
    contiguous, plan order): what the stand-error maps start from.

    `X` (m, F) the features at every sample, `w` (m,) the weights, `inv` (XᵀWX)⁻¹,
    `starts` (P,) each position's first row, `counts` (P,) its weight, `xbar` (P, F)
    its weighted mean feature vector."""

    X: np.ndarray
    w: np.ndarray
    inv: np.ndarray
    starts: np.ndarray
    counts: np.ndarray
    xbar: np.ndarray

    def gain(self, b: np.ndarray) -> np.ndarray:
        """(P, F) each position's least-squares response to the reading increment `b`
        (m,): Σ_i∈p w_i b_i X_i, times (XᵀWX)⁻¹."""
        return np.add.reduceat(self.X * (self.w * b)[:, None], self.starts, axis=0) @ self.inv


def position_sums(
    design: PlanDesign, features: Sequence[Feature], where: str, fixed: Sequence[str] = ()
) -> PositionSums:
    """The PositionSums of `features` on the plan `design` (StrapcalError naming
    `where` if the plan cannot determine every coefficient). The `fixed` features
    (held at a given value, strapcal.fit.fixed_terms) are not estimated: `inv` has
    zero rows and columns there, so no gain or covariance reaches them."""
    X = evaluate(tuple(features), design.R)
    w = design.weight
    inv = estimated_inverse(X, w, where, estimated(features, fixed))
    # Rows of one position are contiguous (plan order): position sums by reduceat.
    starts = np.flatnonzero(np.r_[True, np.diff(design.position) != 0])
    counts = np.add.reduceat(w, starts)
    xbar = np.add.reduceat(X * w[:, None], starts, axis=0) / counts[:, None]
    return PositionSums(X, w, inv, starts, counts, xbar)
