"""How much of a position-constant offset a fit leaves in each position's mean residual.

The bias instability from the data (strapcal.analysis.uncertainty) is the scatter
of the static positions' mean residuals r̄_s beyond what white noise, quantisation
and the stand model predict, by the method of moments: E[Σ_s r̄_s²] set equal to
its value under the model. With offsets b_q constant within each position q
(independent, 1σ σ_b), the least-squares fit over the features φ leaves

    r̄_p = b_p − Σ_q H_pq·b_q,   H_pq = φ̄_pᵀ·(XᵀX)⁻¹·n_q·φ̄_q

(φ̄_q the mean feature vector of position q over its n_q samples: H is the fit's
hat matrix at the position level), so E[r̄_p²] = σ_b²·c_p with
c_p = [(I − H)(I − H)ᵀ]_pp = 1 − 2·H_pp + Σ_q H_pq². White noise of σ_w per sample
leaves (σ_w²/n_p)·(1 − H_pp). A count like P_s·(1 − F/P) stands for Σ_s c_s only
when every position carries the same share of the F coefficients; on a plan of a
few short statics beside many long turns it does not: on bdus-d (24 statics of
10 s, 104 turns, F = 23) Σ_s c_s is 1.29× that count, so the estimate of σ_b² came
out 1.29× too large and the printed σ of every bias-dominated parameter 10–15 %
too large (benchmarks/sigma_parts.py, benchmarks/bias_exact.py).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from strapcal.analysis.position_means import position_means
from strapcal.fit.accumulate import Accumulator


def residual_shares(
    acc: Accumulator,
    cols: np.ndarray,
    inverse: np.ndarray,
    positions: Sequence[str],
    weights: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """(H_pp, c_p) for each of `positions` (module doc), dimensionless: the fit over
    the accumulator's feature columns `cols` with (XᵀX)⁻¹ `inverse` (SI feature
    units), H over every position the accumulator holds. `weights` (Q,) over those
    positions, the share w_q of B² a Gauss–Markov bias leaves in each mean
    (strapcal.fit.bias_process): c_p = [(I − H)W(I − H)ᵀ]_pp = w_p(1 − 2H_pp) + Σ_q H_pq²w_q."""
    means, counts, index = position_means(acc, cols, positions)  # φ̄_q, n_q
    H = (means[index] @ inverse) @ (means * counts[:, None]).T  # (P, Q)
    own = H[np.arange(len(positions)), index]
    if weights is not None:
        wp = weights[index]
        return own, wp * (1.0 - 2.0 * own) + np.sum(H**2 * weights[None, :], axis=1)
    share = 1.0 - 2.0 * own + np.sum(H**2, axis=1)
    return own, share
