"""A channel's true temperature dependence (truth files, `<temperature-dependence>`).

Polynomials in ΔT = T − T_ref (T the device temperature, K) of the channel's
bias, relative scale and axis angles, and any extra K-row term with T:

* μ(T) = μ + Σ_k b_k·ΔT^k (the channel quantity, SI);
* the scale: the sensed input u' (after the nonlinearity) gains the factor
  1 + Σ_k s_k·ΔT^k (s_k per K^k);
* the axis, to first order: the input gains δα_Z(T)·(∂e/∂α_Z·x) + δα_X(T)·(∂e/∂α_X·x),
  δα(T) = Σ_k a_k·ΔT^k (rad; eq. 7 differentiated), x the sensed input vector; the
  tilt term is not renormalised, scaled or made nonlinear (products of two small
  temperature effects, ~1e-10 per kelvin², are left out, so the K row stays exact);
* a K-row term: the reading gains c·φ(R), φ a monomial of the inputs with T
  (absolute T, K) and c in reading units per SI unit of φ.

So n = ((1 + s(T))·u' + tilt − μ(T) − c·C·y)/β + Σ c·φ(R) (strapcal.simulate.forward).
The cross terms (g-sensitivity, rate sensitivity) keep the frame C of the
temperature-independent axis.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from strapcal.service.features import Feature, evaluate


@dataclass(frozen=True)
class ThermalTruth:
    """The temperature dependence of one channel (module doc). `reference` K; the
    coefficient tuples hold the powers 1, 2, ... of ΔT in order: `bias` SI per K^k,
    `scale` 1/K^k, `alpha_x` / `alpha_z` rad/K^k; `k_terms` (feature, coefficient in
    reading units per SI unit of the feature), each feature with T."""

    reference: float
    bias: tuple[float, ...] = ()
    scale: tuple[float, ...] = ()
    alpha_x: tuple[float, ...] = ()
    alpha_z: tuple[float, ...] = ()
    k_terms: tuple[tuple[Feature, float], ...] = ()


def series(coeffs: Sequence[float], dT: np.ndarray) -> np.ndarray:
    """Σ_k c_k·ΔT^(k+1) for ΔT (n,) (K); zeros for no coefficients."""
    out = np.zeros_like(dT, dtype=float)
    for k, c in enumerate(coeffs):
        out += c * dT ** (k + 1)
    return out


def axis_derivatives(alpha_x: float, alpha_z: float) -> tuple[np.ndarray, np.ndarray]:
    """(∂e/∂α_X, ∂e/∂α_Z) of eq. (7)'s e = [cos α_Z, −sin α_Z·cos α_X, sin α_Z·sin α_X]."""
    cx, sx, cz, sz = np.cos(alpha_x), np.sin(alpha_x), np.cos(alpha_z), np.sin(alpha_z)
    return np.array([0.0, sz * sx, sz * cx]), np.array([-sz, -cz * cx, cz * sx])


def k_term_readings(terms: Sequence[tuple[Feature, float]], R: np.ndarray) -> np.ndarray:
    """Σ c·φ(R) (reading units) for input vectors R (n, 8) with T last."""
    if not terms:
        return np.zeros(R.shape[0])
    feats = tuple(f for f, _ in terms)
    return evaluate(feats, R) @ np.array([c for _, c in terms])
