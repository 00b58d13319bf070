"""The position-constant bias of each channel, re-estimated inside the joint fit of K
and the stand errors (strapcal.analysis.nuisance).

The per-channel estimate (strapcal.analysis.uncertainty) compares the raw sum of the
static positions' squared mean residuals with its expectation; one draw of the
per-position stand errors leaves a residual whose sum scatters far more than the
bias it looks for, so a run with stand errors often reads as a large bias
instability. Here the residual means are whitened by their full covariance
instead (REML-like): with Σ_i(σ_b) the covariance of channel i's residual means
(strapcal.analysis.nuisance_gls) and Π the projector that removes the estimated
offsets' directions Q_iE, the statistic t(σ_b) = r̄ᵀ·Π(σ_b)·r̄ has expectation
rank Σ_i − |E| when σ_b is right, and decreases with σ_b. The bias used is the
floor (datasheet ⊕ quantisation) unless the data exceed it: t(floor), χ² with that
rank when the floor is right, above its 1 − ALPHA quantile (a test at level ALPHA);
then the root of t(σ_b) = its expectation (bisection in log σ_b). Taking the larger
of the floor and the root instead would read half of all runs of a unit at its
datasheet figure as above it (the root scatters about the truth): their σ_b, up to
2× the truth on bdus-v, inflated the printed σ by up to 30 % and moved the joint
fit's weights off the optimum (issue 11 item 5).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from strapcal.analysis.nuisance_gls import Sources, pseudo_inverse

_STEPS = 40
ALPHA = 0.01  # the level of the test that the data exceed the floor


def _statistic(S: np.ndarray, Q: np.ndarray, r: np.ndarray) -> tuple[float, int]:
    Sinv = pseudo_inverse(S)
    rank = int(np.linalg.matrix_rank(S / np.sqrt(np.outer(np.diag(S), np.diag(S))), 1e-10))
    t = float(r @ Sinv @ r)
    if Q.shape[1]:
        u = Q.T @ Sinv @ r
        t -= float(u @ np.linalg.lstsq(Q.T @ Sinv @ Q, u, rcond=None)[0])
    return t, rank - Q.shape[1]


def channel_bias(src: Sources, i: int, rbar: np.ndarray, E: Sequence[int], floor: float) -> float:
    """σ_b of channel `i` (reading units) from its residual means `rbar` (P,), the
    offsets `E` taken as fixed, at least `floor` (module doc)."""
    C = len(src.white)
    P = src.white[0].shape[0]
    shared = src.Rz.shape[1] - C * P
    sd = src.sd.copy()
    sd[list(E)] = 0.0
    rows = slice(i * P, (i + 1) * P)
    A = src.Rz[rows, :shared] * sd[:shared]
    base = A @ A.T + src.white[i]
    Rb = src.Rz[rows, shared + i * P : shared + (i + 1) * P]
    unit = Rb @ Rb.T
    Q = src.q[rows][:, list(E)]

    def excess(sigma: float) -> float:
        t, expected = _statistic(base + sigma**2 * unit, Q, rbar)
        return t - expected

    lo = max(floor, 1e-12 * float(np.sqrt(np.mean(np.diag(base)))))
    from scipy.stats import chi2  # only when a bias is estimated

    t0, dof = _statistic(base + lo**2 * unit, Q, rbar)
    if dof <= 0 or t0 <= chi2.ppf(1.0 - ALPHA, dof):
        return floor
    hi = lo
    for _ in range(_STEPS):  # bracket: the statistic falls as σ_b grows
        hi *= 4.0
        if excess(hi) <= 0.0:
            break
    else:
        return hi
    for _ in range(_STEPS):
        mid = float(np.sqrt(lo * hi))
        if excess(mid) > 0.0:
            lo = mid
        else:
            hi = mid
        if hi / lo < 1.01:
            break
    return max(floor, hi)
