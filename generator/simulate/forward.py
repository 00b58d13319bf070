"""Forward model of a channel from its *true* physical parameters (for the simulator).

n = (u' − μ − c·C·y)/β with u = e·x the input along the sensitive axis
(x = a for an accelerometer, ω for a gyro), the scale-factor nonlinearity
u' = u·(1 + k2·u + k3·u²), y the other input (ω, resp. a) and c the cross terms
(accelerometer: rate_cross; gyro: τ, ρ, ε) in the frame C of eq. (8).
An accelerometer at lever arm r_i (m, body axes, relative to the point R refers
to) senses a ∓ ω×(ω×r_i) (sign of the gravity convention, see
strapcal.model.kinematics). `true_k_row` gives the K row over monomial features that
represents this model exactly, so a fit can be compared with the truth.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from strapcal.model.physical import axis_and_frame
from strapcal.service.features import Feature

Poly = dict[tuple[int, ...], float]  # exponents over features.INPUTS → coefficient


@dataclass(frozen=True)
class TrueChannel:
    """True parameters of one channel (SI).

    mu (m/s^2 or rad/s), beta (SI per reading unit), alpha_x / alpha_z (rad),
    tau / rho / epsilon (gyro g-sensitivity, (rad/s)/(m/s^2)), k2 (1/SI),
    k3 (1/SI^2) the scale-factor nonlinearity, lever_arm (m, accelerometers),
    rate_cross (accelerometer sensitivity to rate, (m/s^2)/(rad/s), frame C).
    """

    mu: float
    beta: float
    alpha_x: float
    alpha_z: float
    tau: float = 0.0
    rho: float = 0.0
    epsilon: float = 0.0
    k2: float = 0.0
    k3: float = 0.0
    lever_arm: tuple[float, float, float] = (0.0, 0.0, 0.0)
    rate_cross: tuple[float, float, float] = (0.0, 0.0, 0.0)


def _parts(kind: str, p: TrueChannel) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    if kind not in ("accelerometer", "gyro"):
        raise ValueError(f"no forward model for channel kind {kind!r}")
    _check_beta(p)
    e, C = axis_and_frame(p.alpha_x, p.alpha_z)
    cross = np.array(
        p.rate_cross if kind == "accelerometer" else (p.tau, p.rho, p.epsilon), dtype=float
    )
    return e, C, cross


def _check_beta(p: TrueChannel) -> None:
    if not np.isfinite(p.beta) or p.beta == 0.0:
        raise ValueError(f"beta must be finite and non-zero, got {p.beta}")


def _sign(convention: str) -> float:
    if convention not in ("gravity", "specific-force"):
        raise ValueError(f"unknown gravity convention {convention!r}")
    return -1.0 if convention == "gravity" else 1.0


def true_reading(
    kind: str, params: TrueChannel, R: np.ndarray, *, convention: str = "gravity"
) -> np.ndarray:
    """Noise-free readings n (n,) for input vectors R (n, 7) or (n, 8) (SI).

    `convention` is the stand's gravity convention (for the lever-arm sign). A
    temperature channel reads n = (T − μ)/β from the last column of R (n, 8).
    """
    if kind == "temperature":
        _check_beta(params)
        if R.shape[1] < 8:
            raise ValueError("a temperature channel needs input vectors with T (n, 8)")
        return (R[:, 7] - params.mu) / params.beta
    e, C, cross = _parts(kind, params)
    a, w = R[:, 1:4], R[:, 4:7]
    if kind == "accelerometer":
        r = np.broadcast_to(np.asarray(params.lever_arm, dtype=float), w.shape)
        x, y = a + _sign(convention) * np.cross(w, np.cross(w, r)), w
    else:
        x, y = w, a
    u = x @ e
    u_nl = u * (1.0 + params.k2 * u + params.k3 * u * u)
    return (u_nl - params.mu - (y @ C.T) @ cross) / params.beta


def _linear(coeffs: Sequence[float] | np.ndarray, first: int) -> Poly:
    """Σ c_j·x_{first+j} as a polynomial over the 7 inputs."""
    out: Poly = {}
    for j, c in enumerate(coeffs):
        ex = [0] * 7
        ex[first + j] = 1
        out[tuple(ex)] = out.get(tuple(ex), 0.0) + float(c)
    return out


def _add(*polys: tuple[float, Poly]) -> Poly:
    out: Poly = {}
    for scale, p in polys:
        for k, c in p.items():
            out[k] = out.get(k, 0.0) + scale * c
    return out


def _mul(p: Poly, q: Poly) -> Poly:
    out: Poly = {}
    for kp, cp in p.items():
        for kq, cq in q.items():
            k = tuple(x + y for x, y in zip(kp, kq))
            out[k] = out.get(k, 0.0) + cp * cq
    return out


def _polynomial(kind: str, p: TrueChannel, convention: str) -> Poly:
    """The reading as an exact polynomial in a_x..w_z, T (what true_reading computes)."""
    one: Poly = {(0,) * 7: 1.0}
    if kind == "temperature":
        _check_beta(p)
        return {(0,) * 7: -p.mu / p.beta, (0,) * 6 + (1,): 1.0 / p.beta}
    e, C, cross = _parts(kind, p)
    if kind == "accelerometer":
        r = np.asarray(p.lever_arm, dtype=float)
        w_sq = _add(*((1.0, _mul(_linear([1.0], 3 + j), _linear([1.0], 3 + j))) for j in range(3)))
        # e·(ω×(ω×r)) = (e·ω)(r·ω) − (e·r)|ω|²
        cent = _add((1.0, _mul(_linear(e, 3), _linear(r, 3))), (-float(e @ r), w_sq))
        u = _add((1.0, _linear(e, 0)), (_sign(convention), cent))
        other = _linear(C.T @ cross, 3)
    else:
        u = _linear(e, 3)
        other = _linear(C.T @ cross, 0)
    u2 = _mul(u, u)
    u_nl = _add((1.0, u), (p.k2, u2), (p.k3, _mul(u2, u)))
    n = _add((1.0, u_nl), (-p.mu, one), (-1.0, other))
    return {k: c / p.beta for k, c in n.items()}


def true_k_row(
    kind: str,
    params: TrueChannel,
    features: Sequence[Feature],
    *,
    convention: str = "gravity",
    rel_tol: float = 1e-12,
) -> np.ndarray:
    """Coefficients over `features` (reading units per SI unit of each feature)
    that reproduce `true_reading` exactly. ValueError if the truth needs a
    monomial the features lack (e.g. k2 with a lever arm gives degree 4)."""
    poly = _polynomial(kind, params, convention)
    scale = max((abs(c) for c in poly.values()), default=0.0)
    wanted = {f.exponents for f in features}
    missing = [
        Feature(k).name
        for k, c in sorted(poly.items())
        if k not in wanted and abs(c) > rel_tol * scale
    ]
    if missing:
        shown = ", ".join(missing[:6]) + (
            f" and {len(missing) - 6} more" if len(missing) > 6 else ""
        )
        raise ValueError(f"the true model needs features not in the set: {shown}")
    return np.array([poly.get(f.exponents, 0.0) for f in features])
