"""Degrees of freedom of the parts of a regression row's combined covariance.

The combined covariance (strapcal.analysis.uncertainty) is white noise ⊕
position-constant offset ⊕ stand ⊕ temperature reading. Each part is a known
matrix times a variance; the part's degrees of freedom are those of that variance
(GUM G.3.3, G.4.2):

* white noise, σ_w² from first differences within positions: Type A. For white
  noise d_i = e_i − e_{i−1} has E[d²] = 2σ², Var(d²) = 8σ⁴ and neighbours'
  Cov(d_i², d_{i+1}²) = 2σ⁴, so the mean of m squared differences has variance
  12σ⁴/m and ν_w = 2·(2σ²)²/(12σ⁴/m) = 2m/3, m = Σ_p (n_p − 1) (about 10⁴–10⁶:
  effectively ∞, computed all the same);
* the offset σ_b² when the data's estimate is used (larger than the datasheet):
  Type A. s² = (rᵀMr − tr(MO))/tr(MU) with r ~ N(0, Σ), Σ = s²U + O over the
  statics (strapcal.analysis.bias_projection) has Var(rᵀMr) = 2·tr((MΣ)²) for a
  Gaussian r, so Var(s²) = 2·tr((MΣ)²)/tr(MU)² and Satterthwaite's

      ν_s = 2·E[s²]²/Var(s²) = (s²·tr(MU))² / tr((MΣ)²)

  (evaluated at the estimate). The offset used is b² = s² + q² (q the quantisation
  floor, Type B), so Var(b²) = Var(s²) and ν_b = ν_s·(b²/s²)²;
* the datasheet's σ_b, the stand, the temperature reading and the channel
  parameters: Type B, ν = ∞ (GUM G.4.2: the accuracies are taken as exact).
"""

from __future__ import annotations

import math

import numpy as np
from strapcal.analysis.bias_projection import StaticModel, reference


def white_dof(counts: np.ndarray) -> float:
    """ν of σ_w² from first differences within positions (module doc): 2m/3 with m
    = Σ (n_p − 1) over the positions' sample counts `counts`; ∞ without any."""
    m = float(np.sum(np.maximum(np.asarray(counts, dtype=float) - 1.0, 0.0)))
    return math.inf if m <= 0 else 2.0 * m / 3.0


def moments_dof(model: StaticModel, keep: np.ndarray, datasheet: float, s2: float) -> float:
    """ν_s of the moments estimate s² (reading units²) over the statics `keep` (bool,
    the model's order) with the projection the estimate used (module doc);
    ∞ where s² ≤ 0 (the estimate is not used) or nothing is left to estimate from."""
    if s2 <= 0.0:
        return math.inf
    M = model.projection(keep, reference(datasheet, s2))  # the M the estimate used
    S = np.ix_(keep, keep)
    U, other = model.unit[S], model.other[S]
    mu = float(np.sum(M * U))  # tr(MU), M and U symmetric
    MS = M @ (s2 * U + other)
    square = float(np.sum(MS * MS.T))  # tr((MΣ)²)
    if mu <= 0.0 or square <= 0.0:
        return math.inf
    return (s2 * mu) ** 2 / square


def offset_dof(bias_data: float, datasheet: float, quantisation: float, nu_s: float) -> float:
    """ν_b of the offset variance b² = max(σ_data, σ_datasheet)² + q² the covariance
    uses (module doc): ∞ (Type B) when the datasheet figure is used, else
    ν_s·(b²/s²)²; reading units throughout."""
    if bias_data <= datasheet or bias_data <= 0.0:
        return math.inf
    s2 = bias_data**2
    b2 = s2 + quantisation**2
    return nu_s * (b2 / s2) ** 2
