"""Rotation algebra of the turns: exp of rotation vectors, the right Jacobian, and
the integration of a sampled body rate with its first-order sensitivities.

Each sample's rate is taken as constant over its interval (the gyro's output is
the interval's mean rate), so the body's turn over a section is the ordered
product R = Π_k exp([ω_k·dt_k]×), mapping the end body frame into the start one
(v_start = R·v_end).
"""

from __future__ import annotations

import numpy as np


def skew(v: np.ndarray) -> np.ndarray:
    """[v]× of vectors v (..., 3): (..., 3, 3)."""
    z = np.zeros(v.shape[:-1])
    x, y, w = v[..., 0], v[..., 1], v[..., 2]
    return np.stack(
        [np.stack([z, -w, y], -1), np.stack([w, z, -x], -1), np.stack([-y, x, z], -1)], -2
    )


def _coefficients(phi: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """sin θ/θ, (1 − cos θ)/θ², (θ − sin θ)/θ³ of |phi| = θ, series near 0."""
    t2 = np.einsum("...i,...i->...", phi, phi)
    t = np.sqrt(t2)
    small = t < 1e-4
    safe = np.where(small, 1.0, t)
    a = np.where(small, 1 - t2 / 6, np.sin(safe) / safe)
    b = np.where(small, 0.5 - t2 / 24, (1 - np.cos(safe)) / safe**2)
    c = np.where(small, 1 / 6 - t2 / 120, (safe - np.sin(safe)) / safe**3)
    return a, b, c


def exp_so3(phi: np.ndarray) -> np.ndarray:
    """Rodrigues: exp([φ]×) of rotation vectors (..., 3), rad."""
    a, b, _ = _coefficients(phi)
    K = skew(phi)
    return np.eye(3) + a[..., None, None] * K + b[..., None, None] * (K @ K)


def right_jacobian(phi: np.ndarray) -> np.ndarray:
    """J_r(φ): exp([φ + δ]×) ≈ exp([φ]×)·exp([J_r·δ]×)."""
    _, b, c = _coefficients(phi)
    K = skew(phi)
    return np.eye(3) - b[..., None, None] * K + c[..., None, None] * (K @ K)


def integrate(rate: np.ndarray, dt: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The turn R (3, 3) of body rates `rate` (n, 3) rad/s held over `dt` (n,) s, and
    P (n, 3, 3): a change δφ_k of step k's rotation vector turns the end frame by
    ε = Σ_k P_k·δφ_k (R' = R·exp([ε]×)); P_k = R_Nᵀ·R_{k+1}·J_r(φ_k)."""
    phi = rate * dt[:, None]
    steps = exp_so3(phi)
    cum = steps.copy()  # cum[k] = R_{k+1} = E_0·…·E_k, by a prefix scan (log n steps)
    shift = 1
    while shift < cum.shape[0]:
        cum[shift:] = cum[:-shift] @ cum[shift:]
        shift *= 2
    R = cum[-1] if cum.shape[0] else np.eye(3)
    P = np.einsum("ji,kjl->kil", R, cum) @ right_jacobian(phi)
    return R, P
