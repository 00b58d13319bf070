"""The apply step, Python reference: readings → physical vector.

The generated C and Ada run the same algorithm, operation for operation where it
matters (the order of the sums, the Cholesky), so they agree with this to 1e-12:

1. the mask must be admissible, else STATUS_TOO_FEW_CHANNELS and x = 0;
2. every healthy reading and every auxiliary input must be finite, else
   STATUS_NONFINITE_INPUT and x = 0 (zeros rather than NaN: Ada has no portable
   NaN literal and a caller testing only x would not miss a NaN-free failure —
   the status is the signal);
3. x0 = P_mask·(N − K1 − K_aux·aux)  (the linear inverse of eq. 5);
4. when a healthy row is nonlinear, exactly `gauss_newton_steps` Gauss–Newton
   steps on the healthy rows, δ from JᵀJ δ = Jᵀr with the columns of J scaled by
   fixed per-unknown scales and a written-out Cholesky; a non-positive pivot
   stops the iteration at the last iterate.

Mask bits above the channel count are ignored.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from strapcal.model.apply.spec import (
    STATUS_NONFINITE_INPUT,
    STATUS_OK,
    STATUS_TOO_FEW_CHANNELS,
    ApplyModel,
)
from strapcal.service.features import INPUTS, parse_feature


@dataclass(frozen=True)
class Term:
    """One monomial of a row: coefficient · Π v_k^exponents[k], v = (x, aux)."""

    coefficient: float
    exponents: tuple[int, ...]


@dataclass(frozen=True)
class RowParts:
    """A model's rows split for the solve (C channels, U unknowns, A auxiliary).

    K1 (C,): constant terms; L (C, U): first-power unknown terms; K_aux (C, A):
    first-power auxiliary terms (reading units per SI unit). `nonlinear`: bit c set
    when row c has any other term. `scales` (U,): the fixed column scales of the
    Gauss–Newton Jacobian, 1/‖L[:, u]‖. `terms`: every nonzero monomial per row.
    """

    K1: np.ndarray
    L: np.ndarray
    K_aux: np.ndarray
    nonlinear: int
    scales: np.ndarray
    terms: tuple[tuple[Term, ...], ...]


def _row_terms(
    model: ApplyModel, features: tuple[str, ...], coefficients: tuple[float, ...]
) -> tuple[Term, ...]:
    order = model.unknowns + model.auxiliary
    terms = []
    for name, value in zip(features, coefficients):
        if value == 0.0:
            continue
        exps = parse_feature(name).exponents
        terms.append(Term(float(value), tuple(exps[INPUTS.index(v)] for v in order)))
    return tuple(terms)


@lru_cache(maxsize=32)
def row_parts(model: ApplyModel) -> RowParts:
    """The model's rows split into constant, linear and nonlinear parts."""
    C, U, A = len(model.channels), len(model.unknowns), len(model.auxiliary)
    K1, L, K_aux = np.zeros(C), np.zeros((C, U)), np.zeros((C, A))
    nonlinear = 0
    terms = tuple(_row_terms(model, r.features, r.coefficients) for r in model.rows)
    for c, row_terms in enumerate(terms):
        for t in row_terms:
            if sum(t.exponents) == 0:
                K1[c] += t.coefficient
            elif sum(t.exponents) == 1:
                k = t.exponents.index(1)
                target = (L, k) if k < U else (K_aux, k - U)
                target[0][c, target[1]] += t.coefficient
            else:
                nonlinear |= 1 << c
    norms = np.linalg.norm(L, axis=0)
    scales = np.where(norms > 0.0, 1.0 / np.where(norms > 0.0, norms, 1.0), 1.0)
    return RowParts(K1, L, K_aux, nonlinear, scales, terms)


def _monomial(v: list[np.ndarray], exps: tuple[int, ...], skip: int = -1) -> np.ndarray:
    """Π v_k^e_k over k ≠ skip, by repeated multiplication."""
    out = np.ones_like(v[0])
    for k, e in enumerate(exps):
        if k != skip:
            for _ in range(e):
                out = out * v[k]
    return out


def forward(model: ApplyModel, x: np.ndarray, auxiliary: np.ndarray | None = None) -> np.ndarray:
    """Predicted readings f(x) (n, C) for inputs x (n, U) in SI (eq. 5)."""
    x = np.atleast_2d(np.asarray(x, dtype=float))
    aux = _aux(model, auxiliary, x.shape[0])
    v = [x[:, u] for u in range(x.shape[1])] + [aux[:, a] for a in range(aux.shape[1])]
    out = np.zeros((x.shape[0], len(model.channels)))
    for c, terms in enumerate(row_parts(model).terms):
        for t in terms:
            out[:, c] = out[:, c] + t.coefficient * _monomial(v, t.exponents)
    return out


def jacobian(model: ApplyModel, x: np.ndarray, auxiliary: np.ndarray | None = None) -> np.ndarray:
    """∂f/∂x (n, C, U) at x (n, U): reading units per SI unit of each unknown."""
    x = np.atleast_2d(np.asarray(x, dtype=float))
    aux = _aux(model, auxiliary, x.shape[0])
    v = [x[:, u] for u in range(x.shape[1])] + [aux[:, a] for a in range(aux.shape[1])]
    U = len(model.unknowns)
    J = np.zeros((x.shape[0], len(model.channels), U))
    for c, terms in enumerate(row_parts(model).terms):
        for t in terms:
            for u in range(U):
                e = t.exponents[u]
                if e:
                    d = _monomial(v, t.exponents, skip=u)
                    for _ in range(e - 1):
                        d = d * v[u]
                    J[:, c, u] = J[:, c, u] + (t.coefficient * e) * d
    return J


def _aux(model: ApplyModel, auxiliary: np.ndarray | None, n: int) -> np.ndarray:
    A = len(model.auxiliary)
    if A == 0:
        return np.zeros((n, 0))
    if auxiliary is None:
        raise ValueError(f"the model needs auxiliary inputs {model.auxiliary}")
    aux = np.asarray(auxiliary, dtype=float)
    aux = np.broadcast_to(aux, (n, A)) if aux.ndim == 1 else aux
    if aux.shape != (n, A):
        raise ValueError(f"auxiliary has shape {aux.shape}, expected ({n}, {A})")
    return aux


def _table(model: ApplyModel, mask: int) -> np.ndarray | None:
    for t in model.masks:
        if t.mask == mask:
            return np.array(t.pinv)
    return None


def _linear(
    parts: RowParts, P: np.ndarray, N: np.ndarray, aux: np.ndarray, healthy: list[int]
) -> list[np.ndarray]:
    """x0 = P·(N − K1 − K_aux·aux), summed over healthy channels in order."""
    y = {}
    for c in healthy:
        yc = N[:, c] - parts.K1[c]
        for a in range(aux.shape[1]):
            yc = yc - parts.K_aux[c, a] * aux[:, a]
        y[c] = yc
    x = []
    for u in range(P.shape[0]):
        s = np.zeros(N.shape[0])
        for c in healthy:
            s = s + P[u, c] * y[c]
        x.append(s)
    return x


def cholesky_solve(
    A: list[list[np.ndarray]], b: list[np.ndarray]
) -> tuple[list[np.ndarray], np.ndarray]:
    """Solve A δ = b (A symmetric, lower triangle used) by Cholesky, per sample.

    Returns (δ, ok); ok is False where a pivot is not positive (δ then invalid).
    """
    U = len(b)
    L = [[np.zeros_like(b[0]) for _ in range(U)] for _ in range(U)]
    ok = np.ones(b[0].shape, dtype=bool)
    for j in range(U):
        d = A[j][j]
        for k in range(j):
            d = d - L[j][k] * L[j][k]
        ok &= d > 0.0
        L[j][j] = np.sqrt(np.where(d > 0.0, d, 1.0))
        for i in range(j + 1, U):
            e = A[i][j]
            for k in range(j):
                e = e - L[i][k] * L[j][k]
            L[i][j] = e / L[j][j]
    y: list[np.ndarray] = []
    for i in range(U):
        z = b[i]
        for k in range(i):
            z = z - L[i][k] * y[k]
        y.append(z / L[i][i])
    delta = [np.zeros_like(b[0])] * U
    for i in reversed(range(U)):
        z = y[i]
        for k in range(i + 1, U):
            z = z - L[k][i] * delta[k]
        delta[i] = z / L[i][i]
    return delta, ok


def _gauss_newton_step(
    model: ApplyModel,
    parts: RowParts,
    x: list[np.ndarray],
    N: np.ndarray,
    aux: np.ndarray,
    healthy: list[int],
) -> tuple[list[np.ndarray], np.ndarray]:
    """One step: (δ in SI, ok) from the scaled normal equations JᵀJ δ = Jᵀr."""
    U = len(x)
    xs = np.stack(x, axis=1)
    f = forward(model, xs, aux)
    J = jacobian(model, xs, aux)
    zero = np.zeros(N.shape[0])
    A = [[zero for _ in range(U)] for _ in range(U)]
    b = [zero for _ in range(U)]
    for c in healthy:
        r = N[:, c] - f[:, c]
        js = [J[:, c, u] * parts.scales[u] for u in range(U)]
        for u in range(U):
            b[u] = b[u] + js[u] * r
            for w in range(u + 1):
                A[u][w] = A[u][w] + js[u] * js[w]
    d, ok = cholesky_solve(A, b)
    return [parts.scales[u] * d[u] for u in range(U)], ok


def apply(
    model: ApplyModel,
    readings: np.ndarray,
    mask: int | None = None,
    auxiliary: np.ndarray | None = None,
) -> tuple[np.ndarray, int | np.ndarray]:
    """Physical vector x (U,) or (n, U) in SI (m/s², rad/s, K) from readings
    (C,) or (n, C) in reading units, and the status (int, or (n,) ints).

    `mask`: bit c set when channel c is healthy (None: all healthy).
    `auxiliary`: (A,) or (n, A) SI values of model.auxiliary.
    """
    N = np.asarray(readings, dtype=float)
    single = N.ndim == 1
    N = np.atleast_2d(N)
    n, C, U = N.shape[0], len(model.channels), len(model.unknowns)
    full = (1 << C) - 1
    mask = full if mask is None else int(mask) & full
    x = np.zeros((n, U))
    status = np.full(n, STATUS_OK)
    P = _table(model, mask)
    if P is None:
        status[:] = STATUS_TOO_FEW_CHANNELS
        return _out(x, status, single)
    aux = _aux(model, auxiliary, n)
    healthy = [c for c in range(C) if mask >> c & 1]
    bad = ~np.all(np.isfinite(N[:, healthy]), axis=1) | ~np.all(np.isfinite(aux), axis=1)
    good = ~bad
    parts = row_parts(model)
    xs = _linear(
        parts, P, np.where(good[:, None], N, 0.0), np.where(good[:, None], aux, 0.0), healthy
    )
    if mask & parts.nonlinear:
        active = good.copy()
        for _ in range(model.gauss_newton_steps):
            d, ok = _gauss_newton_step(
                model,
                parts,
                xs,
                np.where(good[:, None], N, 0.0),
                np.where(good[:, None], aux, 0.0),
                healthy,
            )
            active &= ok
            xs = [np.where(active, xs[u] + d[u], xs[u]) for u in range(U)]
    x = np.where(good[:, None], np.stack(xs, axis=1), 0.0)
    status[bad] = STATUS_NONFINITE_INPUT
    return _out(x, status, single)


def _out(x: np.ndarray, status: np.ndarray, single: bool) -> tuple[np.ndarray, int | np.ndarray]:
    return (x[0], int(status[0])) if single else (x, status)
