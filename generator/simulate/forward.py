"""Forward model of a channel from its *true* physical parameters (for the simulator).

n = (u' − μ − c·C·y)/β with u = e·x the input along the sensitive axis
(x = a for an accelerometer, ω for a gyro), the scale-factor nonlinearity
u' = u·(1 + k2·u + k3·u²), y the other input (ω, resp. a) and c the cross terms
(accelerometer: rate_cross; gyro: τ, ρ, ε) in the frame C of eq. (8).
An accelerometer at lever arm r_i (m, body axes, relative to the point R refers
to) senses a ∓ ω×(ω×r_i) (sign of the gravity convention, see
strapcal.model.kinematics). A channel's temperature dependence
(`strapcal.simulate.thermal`) makes μ, the scale and the axis polynomials in T.
`true_k_row` gives the K row over monomial features that represents this model
exactly, so a fit can be compared with the truth.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from strapcal.model.physical import axis_and_frame
from strapcal.service.features import Feature
from strapcal.simulate.poly import ONE, Poly, add, linear, monomial, mul, power_series
from strapcal.simulate.thermal import ThermalTruth, axis_derivatives, k_term_readings, series


@dataclass(frozen=True)
class TrueChannel:
    """True parameters of one channel (SI).

    mu (m/s^2 or rad/s), beta (SI per reading unit), alpha_x / alpha_z (rad),
    tau / rho / epsilon (gyro g-sensitivity, (rad/s)/(m/s^2)), k2 (1/SI),
    k3 (1/SI^2) the scale-factor nonlinearity, lever_arm (m, accelerometers),
    rate_cross (accelerometer sensitivity to rate, (m/s^2)/(rad/s), frame C),
    thermal the temperature dependence (None: none).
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
    thermal: ThermalTruth | None = None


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
    kind: str,
    params: TrueChannel,
    R: np.ndarray,
    *,
    convention: str = "gravity",
    temperature: np.ndarray | None = None,
) -> np.ndarray:
    """Noise-free readings n (n,) for input vectors R (n, 7) or (n, 8) (SI).

    `convention` is the stand's gravity convention (for the lever-arm sign). A
    temperature channel reads n = (T − μ)/β from the last column of R (n, 8).
    `temperature` (n,) K: the device temperature where R carries no T (needed by a
    channel with a temperature dependence).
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
    th = params.thermal
    if th is None:
        u = x @ e
        u_nl = u * (1.0 + params.k2 * u + params.k3 * u * u)
        return (u_nl - params.mu - (y @ C.T) @ cross) / params.beta
    T = _temperature_column(R, temperature)
    dT = T - th.reference
    u = x @ e
    u_nl = u * (1.0 + params.k2 * u + params.k3 * u * u) * (1.0 + series(th.scale, dT))
    # the axis tilt δe(T)·x, first order (strapcal.simulate.thermal)
    de_x, de_z = axis_derivatives(params.alpha_x, params.alpha_z)
    tilt = series(th.alpha_z, dT) * (x @ de_z) + series(th.alpha_x, dT) * (x @ de_x)
    mu = params.mu + series(th.bias, dT)
    n = (u_nl + tilt - mu - (y @ C.T) @ cross) / params.beta
    return n + k_term_readings(th.k_terms, np.column_stack([R[:, :7], T]))


def _temperature_column(R: np.ndarray, temperature: np.ndarray | None) -> np.ndarray:
    if temperature is not None:
        T = np.asarray(temperature, dtype=float).reshape(-1)
        if T.shape[0] != R.shape[0]:
            raise ValueError(f"{T.shape[0]} temperatures for {R.shape[0]} input vectors")
        return T
    if R.shape[1] < 8:
        raise ValueError("a temperature-dependent channel needs T (input vectors (n, 8))")
    return R[:, 7]


def _sensed(kind: str, v: np.ndarray, r: np.ndarray, convention: str) -> Poly:
    """v·x as a polynomial: x = ω for a gyro, a ∓ ω×(ω×r) for an accelerometer."""
    if kind != "accelerometer":
        return linear(v, 3)
    w_sq = add(*((1.0, mul(linear([1.0], 3 + j), linear([1.0], 3 + j))) for j in range(3)))
    # v·(ω×(ω×r)) = (v·ω)(r·ω) − (v·r)|ω|²
    cent = add((1.0, mul(linear(v, 3), linear(r, 3))), (-float(v @ r), w_sq))
    return add((1.0, linear(v, 0)), (_sign(convention), cent))


def _polynomial(kind: str, p: TrueChannel, convention: str) -> Poly:
    """The reading as an exact polynomial in a_x..w_z, T (what true_reading computes)."""
    if kind == "temperature":
        _check_beta(p)
        return {(0,) * 7: -p.mu / p.beta, (0,) * 6 + (1,): 1.0 / p.beta}
    e, C, cross = _parts(kind, p)
    r = np.asarray(p.lever_arm, dtype=float)
    u = _sensed(kind, e, r, convention)
    other = linear(C.T @ cross, 3 if kind == "accelerometer" else 0)
    u2 = mul(u, u)
    u_nl = add((1.0, u), (p.k2, u2), (p.k3, mul(u2, u)))
    n = add((1.0, u_nl), (-p.mu, ONE), (-1.0, other))
    th = p.thermal
    if th is not None:
        # (1 + s(T))·u' + δα_Z(T)·∂e/∂α_Z·x + δα_X(T)·∂e/∂α_X·x − μ(T) (simulate.thermal)
        de_x, de_z = axis_derivatives(p.alpha_x, p.alpha_z)
        n = add(
            (1.0, n),
            (1.0, mul(power_series(th.scale, th.reference), u_nl)),
            (1.0, mul(power_series(th.alpha_z, th.reference), _sensed(kind, de_z, r, convention))),
            (1.0, mul(power_series(th.alpha_x, th.reference), _sensed(kind, de_x, r, convention))),
            (-1.0, power_series(th.bias, th.reference)),
        )
    out = {k: c / p.beta for k, c in n.items()}
    for feature, c in th.k_terms if th is not None else ():
        out = add((1.0, out), (1.0, monomial(feature.exponents, c)))
    return out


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
