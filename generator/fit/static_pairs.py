"""Which one or two static positions the other statics' fit does not explain: the
deletion F tests of the Earth-rate swap check (`strapcal.fit.static_rates`).

Per gyro channel the values y_p of the P static positions and the fitted columns
A are whitened by the datasheet σ_p of each position (y_p/σ_p, A_p/σ_p) and fitted
by least squares (rank q): residuals r, hat matrix H = A A⁺, residual sum S = rᵀr.
Deleting a set s of m positions (one, or a pair) lowers S by

    D_s = r_sᵀ (I − H_ss)⁻¹ r_s        (deleting cases s: Cook & Weisberg 1982, §2.2)

and leaves S − D_s on ν = P − q − m degrees of freedom. If the statics hold only
independent Gaussian noise of variance s²σ_p² (any factor s: a bias instability
above the datasheet's included), D_s/s² ~ χ²_m independent of (S − D_s)/s² ~ χ²_ν,
so the scale-free ratio

    F_s = D_s / ŝ²,   ŝ² = max(1, (S − D_s)/ν)

is at most m·F(m, ν) (for a pair P(2F > c) = (1 + c/ν)^(−ν/2); for one position
F(1, ν) = t²_ν). Each family (every single position, every pair) gets half of α;
its limit c is the tail at α/(2·M·C) — M sets tested, C channels (Bonferroni) — so a
run of clean statics is refused with probability ≤ α whatever the true scale s. One
position catches data taken at another position (a mislabel, a copy), a pair two
swapped positions (each off by the other's Earth rate, opposite in sign). The
datasheet floor (ŝ ≥ 1) keeps a channel that scatters less than its datasheet
(quantised, or a quiet run) from refusing a difference the datasheet calls noise. A
set whose deletion leaves the columns unidentified (det(I − H_ss) ≈ 0) is not tested.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

ALPHA = 5e-4  # the false-refusal rate of a clean run (all sets and channels together): half
# the 0.1 % asked (issue 11), a margin for the Gaussian tail the bound assumes
MIN_NU = 3  # degrees of freedom left after deleting a pair, below which nothing is tested
_DET = 1e-8  # det(I − H_ss) under which the pair carries a column alone


@dataclass(frozen=True)
class PairVerdict:
    """The most significant set of the F tests (module doc).

    channel: row of `y` (the gyro); positions: the one or two positions (rows of A);
    ratio: F_s (dimensionless); limit: its c; nu: ν; tested: M sets of that size;
    scale: ŝ of every channel for this set (datasheet σ = 1);
    floored: whether the datasheet floor set ŝ on `channel`;
    coef: (C, columns) each channel's coefficients fitted without the set (SI)."""

    channel: int
    positions: tuple[int, ...]
    ratio: float
    limit: float
    nu: int
    tested: int
    scale: np.ndarray
    floored: bool
    coef: np.ndarray

    @property
    def refused(self) -> bool:
        return self.ratio > self.limit


def f2_limit(alpha: float, nu: int) -> float:
    """c with P(2·F(2, ν) > c) = α: from (1 + c/ν)^(−ν/2) = α."""
    return float(nu * (alpha ** (-2.0 / nu) - 1.0))


def f1_limit(alpha: float, nu: int) -> float:
    """c with P(F(1, ν) > c) = α: the two-sided t_ν quantile squared."""
    from scipy.special import stdtrit  # scipy only where a limit is made

    return float(stdtrit(nu, alpha / 2.0) ** 2)


def _drops(H: np.ndarray, r: np.ndarray, sets: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """D_s of every set (rows of `sets`, one or two positions) and whether it is
    testable (det(I − H_ss) > _DET)."""
    i = sets[:, 0]
    if sets.shape[1] == 1:
        det = 1.0 - H[i, i]
        ok = det > _DET
        return np.where(ok, r[i] ** 2 / np.where(ok, det, 1.0), 0.0), ok
    j = sets[:, 1]
    hi, hj, hij = H[i, i], H[j, j], H[i, j]
    det = (1.0 - hi) * (1.0 - hj) - hij**2
    ok = det > _DET
    num = (1.0 - hj) * r[i] ** 2 + 2.0 * hij * r[i] * r[j] + (1.0 - hi) * r[j] ** 2
    return np.where(ok, num / np.where(ok, det, 1.0), 0.0), ok


def worst_pair(
    A: np.ndarray, y: np.ndarray, sigma: np.ndarray, floor: np.ndarray
) -> PairVerdict | None:
    """The F tests over every single static and every pair of the P statics (module
    doc); the set with the largest F_s/c. A: (P, k) columns, y: (C, P) values (SI),
    sigma: (C, P) datasheet σ of each value (SI, > 0; only relative where `floor`
    (C,) is False: a channel without a datasheet noise). None when nothing can be
    tested (ν < MIN_NU)."""
    P, C = A.shape[0], y.shape[0]
    families = [np.arange(P)[:, None], np.column_stack(np.triu_indices(P, k=1))]
    best: tuple[float, int, np.ndarray, float, int, int, float] | None = None
    scales = []
    for c in range(C):
        Aw, yw = A / sigma[c][:, None], y[c] / sigma[c]
        U, sv, _ = np.linalg.svd(Aw, full_matrices=False)
        U = U[:, sv > sv[0] * 1e-10]
        if P - U.shape[1] - 2 < MIN_NU:
            return None
        r = yw - U @ (U.T @ yw)
        H = U @ U.T
        # Without a datasheet the floor is the values' rounding (relative 1e-9).
        least = 1.0 if floor[c] else float(1e-9 * np.sqrt(np.mean(yw**2))) ** 2 + 1e-300
        per_set = []
        for sets in families:
            m = sets.shape[1]
            nu = P - U.shape[1] - m
            drop, ok = _drops(H, r, sets)
            scale2 = np.maximum(least, (r @ r - drop) / nu)
            ratios = np.where(ok, drop / scale2, 0.0)
            tested = int(np.count_nonzero(ok))
            a = ALPHA / 2.0 / max(tested * C, 1)
            limit = f1_limit(a, nu) if m == 1 else f2_limit(a, nu)
            per_set.append(np.sqrt(scale2))
            k = int(np.argmax(ratios))
            if best is None or ratios[k] / limit > best[0] / best[3]:
                best = (float(ratios[k]), c, sets[k], limit, nu, tested, float(scale2[k]))
        scales.append(per_set)
    assert best is not None
    ratio, c, chosen, limit, nu, tested, scale2 = best
    m, keep = len(chosen), np.ones(P, dtype=bool)
    keep[chosen] = False
    k = int(np.flatnonzero(np.all(families[m - 1] == chosen, axis=1))[0])
    coef = np.array(
        [
            np.linalg.lstsq(A[keep] / sigma[ch, keep, None], y[ch, keep] / sigma[ch, keep])[0]
            for ch in range(C)
        ]
    )
    return PairVerdict(
        channel=c,
        positions=tuple(int(x) for x in chosen),
        ratio=ratio,
        limit=limit,
        nu=nu,
        tested=tested,
        scale=np.array([scales[ch][m - 1][k] for ch in range(C)]),
        floored=bool(floor[c] and scale2 <= 1.0),
        coef=coef,
    )
