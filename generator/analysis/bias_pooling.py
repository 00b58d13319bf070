"""Which length groups of strapcal.analysis.bias_length the design can determine.

A group's REML variance ŝ_j² is estimated from the residual dimensions its positions
keep after the fit (the coefficients, and in the joint fit the estimated stand
offsets' patterns, fitted away) and against what white noise, quantisation and the
stand leave there (O). Where those dimensions are few or O dominates them, ŝ_j² is
noise: its relative σ √(F⁻¹)_jj/s_j² (F the REML Fisher information) is ≫ 1, the
estimate sits at REML's boundary 0 in many runs and far above the truth in the rest,
and its positive part (with the datasheet floor) is biased high. Measured on
bdus-d with the shipped truth (the bias at its datasheet figure, 16 runs,
benchmarks/nuisance_groups.py): the 3 s and 6 s turns' groups had relative σ 4–25 at
the truth, ŝ²/truth 9–15 on average for the 3 s turns, in the main path and the joint
fit alike (the joint design's stand patterns take little: the information is the
plan's).

The rule: a group is kept separate only when the design determines its variance to
within POOL_REL_SD relative σ (ν_j = 2/rel² ≥ 2) at the level the data show for all
positions together — F evaluated at s_j² = s̄² for every j, s̄² the one-group REML —
i.e. when its variance could be told from zero at 1σ were it like the others'. At
POOL_REL_SD = 1 the positive part of a Gaussian estimate is at most 8 % above its
mean (E max(x, 0) = t·Φ(1) + t·φ(1) at σ = t). The worst group joins its nearer
neighbour in log length (as bias_length's MIN_GROUP rule), and F is taken again, until
every group passes or one is left (then no length model: the one σ). The reference is
the pooled level and not the group's own ŝ_j², which for an undetermined group is the
noise being judged. A group of higher true variance than s̄² is determined better than
F(s̄²) says (its relative σ falls as its variance grows against O), so the rule errs
towards pooling.
"""

from __future__ import annotations

import numpy as np

POOL_REL_SD = 1.0  # a group keeps its own variance when determined to this relative σ
_EIG_FLOOR = 1e-12  # Fisher eigenvalues below this × the largest: not determined


def fisher(K: np.ndarray, group: np.ndarray, s2: np.ndarray) -> np.ndarray:
    """The REML Fisher information F_jk = ½‖K_jᵀC⁻¹K_k‖² (J, J) at the group
    variances `s2` (J,) in the whitened space of strapcal.analysis.bias_length
    (C = I + Σ_j s_j²·K_j·K_jᵀ, `group` the group of each column of K)."""
    J = len(s2)
    blocks = [np.flatnonzero(group == j) for j in range(J)]
    C = np.eye(K.shape[0]) + (K * s2[group][None, :]) @ K.T
    G = K.T @ np.linalg.solve(C, K)
    return 0.5 * np.array([[np.sum(G[np.ix_(a, b)] ** 2) for b in blocks] for a in blocks])


def relative_sd(K: np.ndarray, group: np.ndarray, level: float) -> np.ndarray:
    """Per group √(F⁻¹)_jj / s̄² with F at s_j² = `level` for every group (module doc);
    inf where `level` is 0, ≫ 1 where the design does not see a group at all (F's
    eigenvalues floored at _EIG_FLOOR of the largest)."""
    J = int(group.max()) + 1
    if level <= 0.0:
        return np.full(J, np.inf)
    lam, vec = np.linalg.eigh(fisher(K, group, np.full(J, level)))
    if lam[-1] <= 0.0:
        return np.full(J, np.inf)
    lam = np.maximum(lam, _EIG_FLOOR * lam[-1])  # an undetermined direction: huge variance
    return np.sqrt((vec**2 / lam[None, :]).sum(axis=1)) / level


def merge(groups: list[list[int]], j: int, lengths: np.ndarray) -> None:
    """Join group `j` of `groups` (position indices, shortest group first) with its
    nearer neighbour in mean log length (`lengths` s), in place."""
    centre = [float(np.mean(np.log(lengths[g]))) for g in groups]
    if j == 0:
        other = 1
    elif j == len(groups) - 1:
        other = j - 1
    else:
        other = min((j - 1, j + 1), key=lambda k: abs(centre[k] - centre[j]))
    groups[min(j, other)] = sorted(groups[j] + groups[other], key=lambda i: lengths[i])
    del groups[max(j, other)]


def pooled_groups(
    K: np.ndarray, group: np.ndarray, lengths: np.ndarray, level: float
) -> np.ndarray | None:
    """The groups of the module doc's rule from `group` (each column's, shortest group
    0), `K` the whitened design, `lengths` (s) of the columns' positions, `level` the
    one-group REML s̄²; None where one group is left."""
    J = int(group.max()) + 1
    groups = [[int(i) for i in np.flatnonzero(group == j)] for j in range(J)]
    current = group
    while len(groups) > 1:
        rel = relative_sd(K, current, level)
        worst = int(np.argmax(rel))
        if rel[worst] <= POOL_REL_SD:
            return current
        merge(groups, worst, lengths)
        current = np.empty(len(group), dtype=int)
        for k, g in enumerate(groups):
            current[g] = k
    return None
