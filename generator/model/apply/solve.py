"""The apply step, Python reference: readings → physical vector, with a status
that means something (the generated C and Ada run this algorithm):

1. BAD_MASK: a mask bit at or above the channel count;
2. TOO_FEW_CHANNELS: the mask is not admissible;
3. NONFINITE_INPUT: a healthy reading or an auxiliary input is NaN or ±Inf
   (unhealthy readings are never read);
4. OUT_OF_RANGE: a healthy reading beyond what any in-range output explains
   (`limits.reading_limits`) or an auxiliary input beyond its range — checked
   before any arithmetic, so nothing below can overflow;
5. x0 = P_mask·(N − K1 − K_aux·aux); when a healthy row is nonlinear, exactly
   `gauss_newton_steps` scaled Gauss–Newton steps; NOT_CONVERGED when an iterate
   leaves GUARD × output_range, a Cholesky pivot is not above PIVOT_MIN, or the
   last scaled step exceeds step_tolerance (+ rounding allowance);
6. OUT_OF_RANGE: some |x_u| > output_range[u] (NaN fails the test too);
7. RESIDUAL_TOO_LARGE: with d = healthy − U > 0 redundant channels,
   Σ r_c²/(σ_c² + (k ε n_c)²) over the healthy channels above the χ²_d
   threshold; `worst` names the channel of the largest w-test (the term over
   its redundancy number, `limits.isolation_weights`).

x is zero on every status but OK (zeros rather than NaN: Ada has no portable
NaN literal; the status is the signal).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from strapcal.model.apply.limits import (
    EPSILON,
    GUARD,
    ROUNDING_ULPS,
    chi2_of_mask,
    isolation_weights,
    reading_limits,
)
from strapcal.model.apply.reference import (
    RowParts,
    _aux,
    _gauss_newton_step,
    _linear,
    _table,
    forward,
    row_parts,
)
from strapcal.model.apply.spec import (
    STATUS_BAD_MASK,
    STATUS_NONFINITE_INPUT,
    STATUS_NOT_CONVERGED,
    STATUS_OK,
    STATUS_OUT_OF_RANGE,
    STATUS_RESIDUAL_TOO_LARGE,
    STATUS_TOO_FEW_CHANNELS,
    ApplyModel,
)


@dataclass(frozen=True)
class Solution:
    """One apply's outcome: x (U,) or (n, U) SI, status (int or (n,) ints, the
    STATUS_* codes) and worst (the channel index of the largest normalised
    residual where the status is RESIDUAL_TOO_LARGE, else -1), isolated (True
    where that largest term exceeds every other by more than ISOLATION: with one
    redundant channel the residual cannot tell the channels apart and ties are
    decided by rounding)."""

    x: np.ndarray
    status: int | np.ndarray
    worst: int | np.ndarray
    isolated: bool | np.ndarray


ISOLATION = 1.01


def _rounding(N: np.ndarray, healthy: list[int], scalar: str) -> np.ndarray:
    """ROUNDING_ULPS·ε·|n_c| per sample and healthy channel (reading units)."""
    return ROUNDING_ULPS * EPSILON[scalar] * np.abs(N[:, healthy])


def solve(
    model: ApplyModel,
    readings: np.ndarray,
    mask: int | None = None,
    auxiliary: np.ndarray | None = None,
    scalar: str = "double",
) -> Solution:
    """The apply step with every status (the generated code's algorithm).

    `readings` (C,) or (n, C) reading units; `mask` bit c set when channel c is
    healthy (None: all); `auxiliary` (A,) or (n, A) SI; `scalar` the arithmetic
    whose rounding the thresholds allow for ("double" here; "float" mirrors the
    float32 code's allowance). Checks in order: BAD_MASK, TOO_FEW_CHANNELS,
    NONFINITE_INPUT, OUT_OF_RANGE (inputs), NOT_CONVERGED, OUT_OF_RANGE (output),
    RESIDUAL_TOO_LARGE; x is zero on every status but OK.
    """
    lim = model.limits
    if lim is None:
        raise ValueError("the apply model has no limits (results file predates them)")
    N = np.asarray(readings, dtype=float)
    single = N.ndim == 1
    N = np.atleast_2d(N)
    n, C, U = N.shape[0], len(model.channels), len(model.unknowns)
    full = (1 << C) - 1
    mask = full if mask is None else int(mask)
    status = np.full(n, STATUS_OK)
    worst = np.full(n, -1)
    isolated = np.zeros(n, dtype=bool)
    P = _table(model, mask) if 0 <= mask <= full else None
    if P is None:
        status[:] = STATUS_BAD_MASK if not 0 <= mask <= full else STATUS_TOO_FEW_CHANNELS
        return _solution(np.zeros((n, U)), status, worst, isolated, single)
    aux = _aux(model, auxiliary, n)
    healthy = [c for c in range(C) if mask >> c & 1]
    parts = row_parts(model)
    with np.errstate(all="ignore"):
        bad = ~np.all(np.isfinite(N[:, healthy]), axis=1) | ~np.all(np.isfinite(aux), axis=1)
        status[bad] = STATUS_NONFINITE_INPUT
        rlim = np.array(
            reading_limits(lim, [[(t.coefficient, t.exponents) for t in r] for r in parts.terms])
        )
        far = np.any(np.abs(N[:, healthy]) > rlim[healthy], axis=1) | np.any(
            np.abs(aux) > np.array(lim.auxiliary_range), axis=1
        )
        status[~bad & far] = STATUS_OUT_OF_RANGE
        live = status == STATUS_OK
        N = np.where(live[:, None], N, 0.0)
        aux = np.where(live[:, None], aux, 0.0)
        xs = _linear(parts, P, N, aux, healthy)
        if mask & parts.nonlinear and model.gauss_newton_steps > 0:
            xs = _iterate(model, parts, xs, N, aux, healthy, status, scalar)
        x = np.stack(xs, axis=1)
        live = status == STATUS_OK
        out = ~np.all(np.abs(x) <= np.array(lim.output_range), axis=1)
        status[live & out] = STATUS_OUT_OF_RANGE
        threshold = chi2_of_mask(lim, mask, U)
        if threshold > 0.0:
            r = N[:, healthy] - forward(model, np.where(live[:, None], x, 0.0), aux)[:, healthy]
            sigma = np.array(lim.residual_sigma)[healthy]
            z = r * r / (sigma * sigma + _rounding(N, healthy, scalar) ** 2)
            high = (status == STATUS_OK) & ~(np.sum(z, axis=1) <= threshold)
            status[high] = STATUS_RESIDUAL_TOO_LARGE
            weight = np.array(isolation_weights(parts.L, P, mask))[healthy]
            score = z[high] * weight  # w-test²: the faulty channel's is largest
            worst[high] = np.array(healthy)[np.argmax(score, axis=1)]
            top = np.sort(score, axis=1)
            isolated[high] = top[:, -1] > ISOLATION * top[:, -2]
    x = np.where((status == STATUS_OK)[:, None], x, 0.0)
    return _solution(x, status, worst, isolated, single)


def _guard(model: ApplyModel, xs: list[np.ndarray], status: np.ndarray) -> list[np.ndarray]:
    """NOT_CONVERGED where an iterate leaves GUARD × output_range; those reset to 0."""
    assert model.limits is not None
    box = GUARD * np.array(model.limits.output_range)
    away = (status == STATUS_OK) & ~np.all(np.abs(np.stack(xs, axis=1)) <= box, axis=1)
    status[away] = STATUS_NOT_CONVERGED
    live = status == STATUS_OK
    return [np.where(live, v, 0.0) for v in xs]


def _iterate(
    model: ApplyModel,
    parts: RowParts,
    xs: list[np.ndarray],
    N: np.ndarray,
    aux: np.ndarray,
    healthy: list[int],
    status: np.ndarray,
    scalar: str,
) -> list[np.ndarray]:
    """`gauss_newton_steps` steps; NOT_CONVERGED (in `status`) on leaving the
    guard box, a pivot below PIVOT_MIN, or a last scaled step above tolerance."""
    assert model.limits is not None
    U = len(xs)
    last = np.zeros(N.shape[0])
    for _ in range(model.gauss_newton_steps):
        xs = _guard(model, xs, status)
        d, ok = _gauss_newton_step(model, parts, xs, N, aux, healthy)
        status[(status == STATUS_OK) & ~ok] = STATUS_NOT_CONVERGED
        live = status == STATUS_OK
        xs = [np.where(live, xs[u] + d[u], 0.0) for u in range(U)]
        last = np.max(np.abs(np.stack([d[u] / parts.scales[u] for u in range(U)])), axis=0)
    tol = model.limits.step_tolerance + np.max(_rounding(N, healthy, scalar), axis=1)
    status[(status == STATUS_OK) & ~(last <= tol)] = STATUS_NOT_CONVERGED
    return _guard(model, xs, status)


def apply(
    model: ApplyModel,
    readings: np.ndarray,
    mask: int | None = None,
    auxiliary: np.ndarray | None = None,
) -> tuple[np.ndarray, int | np.ndarray]:
    """Physical vector x (U,) or (n, U) in SI (m/s², rad/s, K) from readings
    (C,) or (n, C) in reading units, and the status (int, or (n,) ints); see
    `solve` for the checks and for the worst channel.

    `mask`: bit c set when channel c is healthy (None: all healthy).
    `auxiliary`: (A,) or (n, A) SI values of model.auxiliary.
    """
    s = solve(model, readings, mask, auxiliary)
    return s.x, s.status


def _solution(
    x: np.ndarray, status: np.ndarray, worst: np.ndarray, isolated: np.ndarray, single: bool
) -> Solution:
    if single:
        return Solution(x[0], int(status[0]), int(worst[0]), bool(isolated[0]))
    return Solution(x, status, worst, isolated)
