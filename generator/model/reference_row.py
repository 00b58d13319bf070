"""The linear K row of a channel at a reference temperature.

A K row with temperature features (T, T·ω_x, T^2, …; T absolute, K) has a linear
part [K1, K_a, K_ω] that is its value at T = 0 K. At a reference temperature T_ref
every feature T^k·g (g one of 1, a_x … ω_z) adds T_ref^k times its coefficient to
the coefficient of g: K_g(T_ref) = Σ_k K_{T^k·g}·T_ref^k. That is a linear map S of
the whole row, so its covariance is S·Cov·Sᵀ (exact, no linearisation). The
physical view (μ, β, the angles, strapcal.model.physical) of the folded row is the
sensor's at T_ref.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from strapcal.service.features import INPUTS, parse_feature

LINEAR: tuple[str, ...] = ("1", "a_x", "a_y", "a_z", "w_x", "w_y", "w_z")
_T = INPUTS.index("T")


def _split(name: str) -> tuple[str, int] | None:
    """(g, k) for a feature T^k·g with g in LINEAR, None for any other feature."""
    e = list(parse_feature(name).exponents)
    k, e[_T] = e[_T], 0
    if sum(e) > 1:
        return None
    g = "1" if sum(e) == 0 else INPUTS[e.index(1)]
    return g, k


def has_temperature_terms(features: Sequence[str]) -> bool:
    """Whether any feature T^k·g (k ≥ 1) moves the linear row with temperature."""
    return any((s := _split(n)) is not None and s[1] > 0 for n in features)


def fold_matrix(features: Sequence[str], t_ref: float | None) -> np.ndarray:
    """S (7, n): the linear row at `t_ref` (K) is S·coefficients; `t_ref` None
    gives the T = 0 K row (the T features are dropped)."""
    S = np.zeros((len(LINEAR), len(features)))
    for j, name in enumerate(features):
        s = _split(name)
        if s is None:
            continue
        g, k = s
        if k == 0:
            S[LINEAR.index(g), j] = 1.0
        elif t_ref is not None:
            S[LINEAR.index(g), j] = float(t_ref) ** k
    return S


def row_at(
    features: Sequence[str],
    coefficients: Sequence[float] | np.ndarray,
    covariance: np.ndarray | None,
    t_ref: float | None,
) -> tuple[np.ndarray, np.ndarray | None]:
    """The linear row [K1, K_a, K_ω] at `t_ref` (K; None: at 0 K) and its covariance
    S·Cov·Sᵀ (None without one); a linear term the row lacks is 0 (σ 0)."""
    S = fold_matrix(features, t_ref)
    k = S @ np.asarray(coefficients, dtype=float)
    if covariance is None:
        return k, None
    return k, S @ np.asarray(covariance, dtype=float) @ S.T
