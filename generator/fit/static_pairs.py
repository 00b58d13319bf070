"""Which pair of static positions the other statics' fit does not explain: the
pair-deletion F test of the Earth-rate swap check (`strapcal.fit.static_rates`).

Per gyro channel the values y_p of the P static positions and the fitted columns
A are whitened by the datasheet σ_p of each position (y_p/σ_p, A_p/σ_p) and fitted
by least squares (rank q): residuals r, hat matrix H = A A⁺, residual sum S = rᵀr.
Deleting the two positions s = {i, j} lowers S by

    D_ij = r_sᵀ (I − H_ss)⁻¹ r_s        (deleting cases s: Cook & Weisberg 1982, §2.2)

and leaves S − D_ij on ν = P − q − 2 degrees of freedom. If the statics hold only
independent Gaussian noise of variance s²σ_p² (any factor s: a bias instability
above the datasheet's included), D_ij/s² ~ χ²₂ independent of (S − D_ij)/s² ~ χ²_ν,
so the scale-free ratio

    F_ij = D_ij / ŝ²,   ŝ² = max(1, (S − D_ij)/ν)

is at most 2·F(2, ν), whose tail is P(2F > c) = (1 + c/ν)^(−ν/2). The limit c is
that tail at α/(M·C) — M pairs tested, C channels (Bonferroni) — so a run of clean
statics is refused with probability ≤ α whatever the true scale s. The datasheet
floor (ŝ ≥ 1) keeps a channel that scatters less than its datasheet (quantised, or
a quiet run) from refusing a difference the datasheet calls noise. A pair whose
deletion leaves the columns unidentified (det(I − H_ss) ≈ 0) is not tested.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

ALPHA = 1e-3  # the false-refusal rate of a clean run (all pairs and channels together)
MIN_NU = 3  # degrees of freedom left after deleting a pair, below which nothing is tested
_DET = 1e-8  # det(I − H_ss) under which the pair carries a column alone


@dataclass(frozen=True)
class PairVerdict:
    """The worst pair of statics of the F test (module doc).

    channel: row of `y` (the gyro); i, j: the pair's positions (rows of A);
    ratio: F_ij (dimensionless); limit: c; nu: ν; pairs: M tested;
    scale: ŝ of every channel for this pair (datasheet σ = 1);
    floored: whether the datasheet floor set ŝ on `channel`;
    coef: (C, q-columns) each channel's coefficients fitted without the pair (SI)."""

    channel: int
    i: int
    j: int
    ratio: float
    limit: float
    nu: int
    pairs: int
    scale: np.ndarray
    floored: bool
    coef: np.ndarray

    @property
    def refused(self) -> bool:
        return self.ratio > self.limit


def f2_limit(alpha: float, nu: int) -> float:
    """c with P(2·F(2, ν) > c) = α: from (1 + c/ν)^(−ν/2) = α."""
    return float(nu * (alpha ** (-2.0 / nu) - 1.0))


def worst_pair(
    A: np.ndarray, y: np.ndarray, sigma: np.ndarray, floor: np.ndarray
) -> PairVerdict | None:
    """The F test over every pair of the P statics (module doc). A: (P, k) columns,
    y: (C, P) values (SI), sigma: (C, P) datasheet σ of each value (SI, > 0; only
    relative where `floor` (C,) is False: a channel without a datasheet noise).
    None when no pair can be tested (ν < MIN_NU)."""
    P = A.shape[0]
    iu, ju = np.triu_indices(P, k=1)
    best: tuple[float, int, int] | None = None
    fits = []
    for c in range(y.shape[0]):
        Aw, yw = A / sigma[c][:, None], y[c] / sigma[c]
        U, sv, _ = np.linalg.svd(Aw, full_matrices=False)
        U = U[:, sv > sv[0] * 1e-10]
        nu = P - U.shape[1] - 2
        if nu < MIN_NU:
            return None
        r = yw - U @ (U.T @ yw)
        H = U @ U.T
        hi, hj, hij = H[iu, iu], H[ju, ju], H[iu, ju]
        det = (1.0 - hi) * (1.0 - hj) - hij**2
        ok = det > _DET
        drop = np.zeros(len(iu))
        ri, rj = r[iu[ok]], r[ju[ok]]
        drop[ok] = (
            (1.0 - hj[ok]) * ri**2 + 2.0 * hij[ok] * ri * rj + (1.0 - hi[ok]) * rj**2
        ) / det[ok]
        # Without a datasheet the floor is the values' rounding (relative 1e-9).
        least = 1.0 if floor[c] else float(1e-9 * np.sqrt(np.mean(yw**2))) ** 2 + 1e-300
        scale2 = np.maximum(least, (r @ r - drop) / nu)
        ratio = np.where(ok, drop / scale2, 0.0)
        fits.append((scale2, nu, ok))
        k = int(np.argmax(ratio))
        if best is None or ratio[k] > best[0]:
            best = (float(ratio[k]), c, k)
    assert best is not None
    ratio, c, k = best
    scale2, nu, ok = fits[c]
    pairs = int(np.count_nonzero(ok))
    i, j = int(iu[k]), int(ju[k])
    keep = np.ones(P, dtype=bool)
    keep[[i, j]] = False
    coef = np.array(
        [
            np.linalg.lstsq(A[keep] / sigma[ch, keep, None], y[ch, keep] / sigma[ch, keep])[0]
            for ch in range(y.shape[0])
        ]
    )
    return PairVerdict(
        channel=c,
        i=i,
        j=j,
        ratio=ratio,
        limit=f2_limit(ALPHA / max(pairs * y.shape[0], 1), nu),
        nu=nu,
        pairs=pairs,
        scale=np.sqrt(np.array([f[0][k] for f in fits])),
        floored=bool(floor[c] and scale2[k] <= 1.0),
        coef=coef,
    )
