"""Least squares from normal statistics: one feature set, one or more channels.

The normal matrix Σφ̃φ̃ᵀ of a channel's features is a column selection of the union
statistics. It is equilibrated to unit diagonal (the design with unit-norm columns)
before anything is decided from it:

* rank and condition number come from the eigenvalues λ of that matrix: the design's
  2-norm condition number is √(λ_max/λ_min), and λ ≤ RANK_TOL·λ_max counts as a null
  direction; its largest components name the features the plan cannot separate;
* the solve is a Cholesky factorisation (never an inverse) of the *centred* normal
  matrix of the non-constant features, with the intercept from the means: centring
  removes the near-collinearity of every feature with its own mean.

The residual sum of squares is summed per position as the within-position part plus
n_p·(N̄_p − K·φ̄_p)², so the large offsets and signals of the readings never cancel.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.linalg import cho_factor, cho_solve, eigh
from strapcal.errors import StrapcalError
from strapcal.fit.moments import NormalStats, PositionStats
from strapcal.service.features import Feature

RANK_TOL = 1e-10  # relative, on eigenvalues of the equilibrated normal matrix
PIVOT_TOL = 1e-10  # smallest admissible Cholesky pivot of a unit-diagonal matrix
MAX_NAMED = 3  # null directions named in a message


@dataclass(frozen=True)
class Factor:
    """The factorised normal equations of one feature set over one set of samples.

    `cols`: the features' union indices; `const`: the position of the feature "1"
    in `cols` (None: no intercept, the raw normal matrix is factored); `rest`: the
    positions that the Cholesky factor covers; `e`: their equilibration scales.
    """

    stats: NormalStats
    cols: np.ndarray
    const: int | None
    rest: np.ndarray
    e: np.ndarray
    cho: tuple[np.ndarray, bool]


@dataclass(frozen=True)
class LstsqResult:
    """One channel's fit. Units: coefficients in reading units per SI unit of each
    feature, covariance their squares, rss and sigma2 reading units²."""

    coefficients: np.ndarray
    covariance: np.ndarray
    rss: float
    dof: int
    sigma2: float
    condition_number: float
    rank: int
    n_samples: int
    inverse: np.ndarray | None = None  # (XᵀX)⁻¹, SI feature units, for other noise models


def check_rank(
    stats: NormalStats,
    cols: np.ndarray,
    features: Sequence[Feature],
    source: str = "",
    where: str = "",
) -> tuple[float, int]:
    """The 2-norm condition number of the column-equilibrated design and its rank;
    StrapcalError naming the undetermined feature(s) if the rank is short."""
    A = stats.normal_matrix(cols)
    d = np.sqrt(np.diag(A))
    if np.any(d == 0.0):
        zero = ", ".join(features[int(j)].name for j in np.flatnonzero(d == 0.0))
        raise StrapcalError(
            source,
            where,
            f"the plan cannot determine feature {zero}: it "
            "is zero in every sample; add positions that excite it or "
            "remove the term",
        )
    lam, V = eigh(A / np.outer(d, d))
    null = lam <= RANK_TOL * lam[-1]
    if np.any(null):
        raise StrapcalError(source, where, collinearity_message(V[:, null], features))
    return float(np.sqrt(lam[-1] / lam[0])), len(cols)


def collinearity_message(null: np.ndarray, features: Sequence[Feature]) -> str:
    """Name, per null vector (columns of `null`, equilibrated coordinates), the
    feature to blame: of the components ≥ 10 % of the largest, the one of highest
    degree (the removable term), and (up to four of) the others it is collinear with."""
    parts: list[str] = []
    blamed: set[int] = set()
    for v in np.abs(null.T)[:MAX_NAMED]:
        big = [int(j) for j in np.argsort(-v) if v[j] >= 0.1 * v.max()]
        free = [j for j in big if j not in blamed] or big
        main = max(free, key=lambda j: (features[j].degree, v[j]))
        blamed.add(main)
        others = [features[j].name for j in big if j != main]
        more = f" and {len(others) - 4} more" if len(others) > 4 else ""
        with_ = f" (collinear with {', '.join(others[:4])}{more})" if others else ""
        parts.append(f"feature {features[main].name}{with_}")
    if null.shape[1] > MAX_NAMED:
        parts.append(f"{null.shape[1] - MAX_NAMED} more undetermined combinations")
    return (
        f"the plan cannot determine {'; '.join(parts)}: add positions that vary "
        "these terms independently, or remove the term"
    )


def factor(stats: NormalStats, cols: np.ndarray, const: int | None) -> Factor:
    """Cholesky factor of the equilibrated (centred, if `const` is given) normal
    matrix; numpy LinAlgError if a pivot shows the set collinear on these samples."""
    if const is None:
        rest = np.arange(len(cols))
        S = stats.normal_matrix(cols)
    else:
        rest = np.array([j for j in range(len(cols)) if j != const], dtype=int)
        S = stats.M2[np.ix_(cols[rest], cols[rest])]
    # A constant feature's centred moment can round to a tiny negative number: it does
    # not vary, which is what the test below refuses (no sqrt of a negative).
    e = np.sqrt(np.maximum(np.diag(S), 0.0))
    if np.any(e == 0.0):
        raise np.linalg.LinAlgError("a feature does not vary over these samples")
    cho = cho_factor(S / np.outer(e, e), check_finite=False)
    if np.min(np.abs(np.diag(cho[0]))) ** 2 < PIVOT_TOL:
        raise np.linalg.LinAlgError("the feature set is collinear over these samples")
    return Factor(stats, cols, const, rest, e, cho)


def coefficients(f: Factor, channels: Sequence[int]) -> np.ndarray:
    """Scaled coefficients K̃ (features × channels) of the normal equations."""
    st = f.stats
    ch = st.n_features + np.asarray(channels, dtype=int)
    rc = f.cols[f.rest]
    if f.const is None:
        b = st.M2[np.ix_(rc, ch)] + st.count * np.outer(st.mean[rc], st.mean[ch])
    else:
        b = st.M2[np.ix_(rc, ch)]
    x = cho_solve(f.cho, b / f.e[:, None], check_finite=False) / f.e[:, None]
    K = np.zeros((len(f.cols), len(ch)))
    K[f.rest] = x
    if f.const is not None:
        K[f.const] = st.mean[ch] - st.mean[rc] @ x  # intercept from the means
    return K


def position_residuals(
    part: PositionStats | NormalStats,
    cols: np.ndarray,
    n_features: int,
    channels: Sequence[int],
    K: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """Per channel, the mean residual N̄ − K̃·φ̄ and the sum of squared residuals
    (reading units, units²) of the samples of `part` under scaled coefficients K."""
    ch = n_features + np.asarray(channels, dtype=int)
    K = K.reshape(len(cols), len(ch))
    mean_res = part.mean[ch] - part.mean[cols] @ K
    # The blocks np.ix_ selects, indexed directly: this runs once per position and fold.
    rows = np.asarray(cols)[:, None]
    Mcc = part.M2[rows, rows.T]
    within = (
        part.M2[ch, ch]
        - 2.0 * np.sum(K * part.M2[rows, ch], axis=0)
        + np.sum(K * (Mcc @ K), axis=0)
    )
    # Rounding can leave a tiny negative within-position sum for exact data.
    return mean_res, np.maximum(within, 0.0) + part.count * mean_res**2


def sum_squared_residuals(
    stats: NormalStats, cols: np.ndarray, channels: Sequence[int], K: np.ndarray
) -> np.ndarray:
    """Σ(N − K̃·φ̃)² per channel over all samples of `stats`, position by position."""
    parts: Sequence[PositionStats | NormalStats] = stats.parts or (stats,)
    total = np.zeros(len(channels))
    for part in parts:
        total += position_residuals(part, cols, stats.n_features, channels, K)[1]
    return total


def inverse_normal(f: Factor) -> np.ndarray:
    """(Σφ̃φ̃ᵀ)⁻¹ in scaled units, from the Cholesky factor (block form when centred)."""
    p = len(f.cols)
    G = cho_solve(f.cho, np.eye(len(f.rest)), check_finite=False) / np.outer(f.e, f.e)
    if f.const is None:
        return G
    m = f.stats.mean[f.cols[f.rest]]
    Gm = G @ m
    inv = np.zeros((p, p))
    inv[np.ix_(f.rest, f.rest)] = G
    inv[f.const, f.rest] = inv[f.rest, f.const] = -Gm
    inv[f.const, f.const] = 1.0 / f.stats.count + m @ Gm
    return inv


def solve_channels(
    stats: NormalStats,
    cols: np.ndarray,
    features: Sequence[Feature],
    channels: Sequence[int],
    source: str = "",
    where: str = "",
) -> list[LstsqResult]:
    """Least squares of `channels` (indices into N) on `features` (union columns
    `cols`) over the samples of `stats`; StrapcalError if the set is not identifiable
    or there are no more samples than features."""
    cond, rank = check_rank(stats, cols, features, source, where)
    const = next((j for j, f in enumerate(features) if f.degree == 0), None)
    try:
        f = factor(stats, cols, const)
    except np.linalg.LinAlgError as exc:
        raise StrapcalError(source, where, f"the feature set cannot be solved: {exc}") from exc
    dof = stats.count - len(cols)
    if dof <= 0:
        raise StrapcalError(
            source,
            where,
            f"{stats.count} samples for {len(cols)} features: need more samples than features",
        )
    K = coefficients(f, channels)
    rss = sum_squared_residuals(stats, cols, channels, K)
    scale = stats.feature_scale[cols]
    inv = inverse_normal(f) / np.outer(scale, scale)
    return [
        LstsqResult(
            K[:, i] / scale,
            (rss[i] / dof) * inv,
            float(rss[i]),
            dof,
            float(rss[i] / dof),
            cond,
            rank,
            stats.count,
            inv,
        )
        for i in range(len(channels))
    ]


def solve_channel(
    stats: NormalStats,
    cols: np.ndarray,
    features: Sequence[Feature],
    channel: int,
    source: str = "",
    where: str = "",
) -> LstsqResult:
    """`solve_channels` for one channel."""
    return solve_channels(stats, cols, features, [channel], source, where)[0]
