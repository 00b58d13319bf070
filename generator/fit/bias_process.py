"""How much of a Gauss–Markov bias a position's mean keeps, as a function of its length.

The bias instability is simulated (strapcal.simulate.files) and modelled as a
first-order Gauss–Markov process b(t) of stationary σ B and correlation time τ_c,
autocovariance B²·exp(−|t − t′|/τ_c), each position starting independently in the
stationary law. The mean over a dwell of length T then has the variance

    Var(b̄_T) = (B²/T²)·∫₀ᵀ∫₀ᵀ exp(−|t − t′|/τ_c) dt dt′ = B²·φ(T/τ_c),
    φ(x) = 2·(x − 1 + e^{−x})/x²                                   (GM mean variance)

(Papoulis, *Probability, Random Variables and Stochastic Processes*, the variance of
a time average: (1/T)∫_{−T}^{T}(1 − |s|/T)·C(s) ds, here with C(s) = B²e^{−|s|/τ_c}).
φ → 1 for x → 0 (a dwell far short of τ_c sees an offset, the model the regression
used before), φ ≈ 2/x for x ≫ 1 (the bias averages like white noise of density
B·√(2τ_c)). τ_c = ∞ (no correlation time known) gives w = 1 exactly, today's model.
The sampled process differs from the continuous one by O(Δt/τ_c) (Δt one sample).

A position's weight w_p = φ(T_p/τ_c), T_p = n_p/f_s from its sample count and the
sample rate; τ_c enters as τ_c·f_s, the correlation time in samples.
"""

from __future__ import annotations

import math

import numpy as np
from strapcal.fit.accumulate import Accumulator

SERIES_BELOW = 1e-2  # x under this: φ by its series (x − 1 + e^{−x} cancels to ~x²/2)


def mean_share(x: np.ndarray | float) -> np.ndarray:
    """φ(x) = 2(x − 1 + e^{−x})/x² (module doc), dimensionless, x = T/τ_c ≥ 0
    (x = 0: 1). Below SERIES_BELOW by its Taylor series 1 − x/3 + x²/12 − x³/60 +
    x⁴/360 (next term x⁵/2520: < 4e-15 there)."""
    x = np.asarray(x, dtype=float)
    small = x < SERIES_BELOW
    big = np.where(small, 1.0, x)
    exact = 2.0 * (big + np.expm1(-big)) / big**2
    series = 1.0 - x / 3.0 + x**2 / 12.0 - x**3 / 60.0 + x**4 / 360.0
    return np.where(small, series, exact)


def position_weights(counts: np.ndarray, correlation_samples: float) -> np.ndarray:
    """w_p = φ(n_p/(τ_c·f_s)) per position (module doc), dimensionless, from the
    sample counts n_p and τ_c·f_s (`correlation_samples`, samples); all ones for
    τ_c = ∞."""
    n = np.asarray(counts, dtype=float)
    if math.isinf(correlation_samples):
        return np.ones_like(n)
    return mean_share(n / correlation_samples)


def position_variances(
    process: float, quantisation: float, weights: np.ndarray | None
) -> np.ndarray | float:
    """The variance of the offset each position's mean carries (reading units²):
    B²·w_p of the bias process (σ `process` B) ⊕ the quantisation floor q², which
    stays put within a position whatever its length; `weights` None: B² + q²."""
    if weights is None:
        return process**2 + quantisation**2
    return process**2 * weights + quantisation**2


def kept_variance(used: float, quantisation: float, weights: np.ndarray | float) -> np.ndarray:
    """`position_variances` from the σ a fit uses, `used` = √(B² + q²) (a ChannelFit's
    `position_bias`, quantisation floor included): (used² − q²)·w + q², reading units²."""
    q2 = quantisation**2
    return (used**2 - q2) * np.asarray(weights, dtype=float) + q2


def bias_weights(acc: Accumulator, correlation_samples: float) -> np.ndarray | None:
    """w_p over the accumulator's positions (`position_weights`), dimensionless;
    None for τ_c = ∞ (every position keeps the whole offset, today's model)."""
    if math.isinf(correlation_samples):
        return None
    counts = np.array([acc.position(p).count for p in acc.positions], dtype=float)
    return position_weights(counts, correlation_samples)


def _middle(acc: Accumulator, cols: np.ndarray, inverse: np.ndarray) -> np.ndarray:
    """(F, Q) (XᵀX)⁻¹·s_p for every accumulator position p, s_p = Σ_{i∈p} φ_i (SI)."""
    scale = acc.feature_scale[cols]
    sums = np.array(
        [acc.position(p).count * acc.position(p).mean[cols] * scale for p in acc.positions]
    )
    return inverse @ sums.T


def position_bias_parts(
    acc: Accumulator,
    cols: np.ndarray,
    inverse: np.ndarray,
    variances: np.ndarray,
    group: np.ndarray,
) -> list[np.ndarray]:
    """`position_bias_covariance` with per-position `variances` split by `group` (each
    accumulator position's index 0…J−1): the J parts, which add to the whole."""
    middle = _middle(acc, cols, inverse)
    return [
        (middle * np.where(group == j, variances, 0.0)) @ middle.T
        for j in range(int(group.max()) + 1)
    ]


def position_bias_covariance(
    acc: Accumulator,
    cols: np.ndarray,
    inverse: np.ndarray,
    sigma_b: float,
    variances: np.ndarray | float | None = None,
) -> np.ndarray:
    """What a bias offset that is constant within each position and independent
    between positions (1σ `sigma_b`, reading units) adds to the LS covariance:
    σ_b²·(XᵀX)⁻¹·(Σ_p s_p s_pᵀ)·(XᵀX)⁻¹ with s_p = Σ_{i∈p} φ_i (the sandwich of
    Σ = σ²I + σ_b²·blocks). White noise alone under-reports the σ of everything the
    between-position contrasts determine, when the dwell is short of the bias
    instability's correlation time. An array `variances` (reading units², per
    accumulator position, fit.bias_process) puts each position's own v_p for σ_b²."""
    if sigma_b == 0.0:
        return np.zeros_like(inverse)
    middle = _middle(acc, cols, inverse)
    if isinstance(variances, np.ndarray):
        return (middle * variances) @ middle.T
    return sigma_b**2 * (middle @ middle.T)
