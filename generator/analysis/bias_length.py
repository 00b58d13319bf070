"""How a position's mean offset depends on its length, from the data (no τ_c stated).

Without a `<bias-correlation-time>` the regression took the bias as constant within a
position, σ_b from the statics' scatter (strapcal.analysis.bias_projection). A bias
that decorrelates within a dwell (Gauss–Markov of correlation time τ_c: a mean over T
keeps B²·φ(T/τ_c), strapcal.fit.bias_process) or wanders (a rate random walk K
started with the position: K²·T/3) leaves a position's mean a variance that depends
on T; on a plan whose turns are shorter or longer than its statics, the statics' σ_b
is then wrong for the turns (mems6 with τ_c 3 s: 8 s turns keep 2.7× the variance
of 30 s statics).

The model: one variance per length group. The positions are grouped by length
(lengths within GROUP_RATIO of a group's shortest share it; a group of fewer than
MIN_GROUP positions joins its nearer neighbour in log length), and group j's means
carry offsets of variance s_j², whatever process made them: a Gauss–Markov bias of
any τ_c, a random walk, a constant offset (all s_j equal) or a mix are all of this
form, so no correlation time has to be chosen and none is picked for making σ
small. The mean residuals r̄ of ALL positions (statics and turns) are Gaussian,

    r̄ ~ N(0, Σ_j s_j²·U_j + O),   U_j = (I − H)·D_j·(I − H)ᵀ

(H the fit's position-level hat matrix as in strapcal.analysis.bias_moments, D_j the
indicator of group j, O white ⊕ quantisation ⊕ stand as strapcal.analysis.
bias_projection.static_model has it: the turns' stand misfit through the stand
covariance). The s_j² are estimated by restricted maximum likelihood in the residual
space (the range of (I − H)(I − H)ᵀ, where r̄ lives: REML, Patterson & Thompson 1971,
so the fitted coefficients leave no first-order bias), Fisher scoring with s_j² ≥ 0.
Each s_j² carries ν_j = 2·s_j⁴/Var(ŝ_j²) from the inverse Fisher information
(Satterthwaite, GUM G.4), statics and turns both contributing.

The rule. The datasheet's σ_b stays a floor for every group (the larger-of rule of
strapcal.analysis.uncertainty, now per group). Where the plan has one length group
(every position within GROUP_RATIO, or too few positions to split) the data cannot
show a length dependence: no model, today's behaviour. Nor can it where the design
leaves a group too few residual dimensions against O: such a group joins its
neighbour in length (strapcal.analysis.bias_pooling, in the main path as in the joint
fit), and where one group is left the one σ stands. Each group's part of the K
covariance keeps its own ν_j (∞ where the datasheet floor is used), and a parameter's
ν_eff combines its parts by Welch–Satterthwaite (GUM G.2b, strapcal.fit.parameter_dof):
one channel-wide ν (the smallest group's) would give a parameter the statics alone fix
the few dof of a group of turns it barely depends on (k up to 14 on bib's canonical
gyro μ, whose statics' σ_b is Type B). No correlation time is
reported: the grouped variances need none (`bias-correlation-source` "data" stays
unused).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from strapcal import results as R
from strapcal.analysis.bias_pooling import merge, pooled_groups
from strapcal.analysis.bias_projection import model_from_means
from strapcal.analysis.position_means import position_means
from strapcal.fit.accumulate import Accumulator

GROUP_RATIO = 1.2  # lengths within this of a group's shortest share its variance
MIN_GROUP = 8  # positions a group needs to carry its own variance
MIN_DOF = 5  # residual dimensions needed at all
RANK_TOL = 1e-8  # eigenvalues of (I − H)(I − H)ᵀ below this × the largest: fitted away
ITERATIONS = 100  # Fisher scoring steps at most
CONVERGED = 1e-8  # relative change of every s_j² that ends the scoring


@dataclass(frozen=True)
class LengthGroups:
    """The module doc's estimate: `group` the group of each accumulator position
    (index into the rest), `lengths` (shortest, longest) per group (s), `variance`
    ŝ_j² (reading units²), `dof` ν_j (inf where ŝ_j² = 0)."""

    group: np.ndarray
    lengths: tuple[tuple[float, float], ...]
    variance: np.ndarray
    dof: np.ndarray


def length_groups(lengths: np.ndarray) -> np.ndarray | None:
    """The group index of each position of `lengths` (s) by the module doc's rule;
    None where there is one group only."""
    order = np.argsort(lengths, kind="stable")
    groups: list[list[int]] = []
    for i in order:
        if groups and lengths[i] <= GROUP_RATIO * lengths[groups[-1][0]]:
            groups[-1].append(int(i))
        else:
            groups.append([int(i)])
    while len(groups) > 1 and min(len(g) for g in groups) < MIN_GROUP:
        merge(groups, min(range(len(groups)), key=lambda k: len(groups[k])), lengths)
    if len(groups) < 2:
        return None
    out = np.empty(len(lengths), dtype=int)
    for k, g in enumerate(groups):
        out[g] = k
    return out


def grouped_variances(
    means: np.ndarray,
    counts: np.ndarray,
    index: np.ndarray,
    inverse: np.ndarray,
    other: np.ndarray,
    rbar: np.ndarray,
    sample_rate: float,
    fixed: np.ndarray | None = None,
    pool: bool = False,
) -> LengthGroups | None:
    """The LengthGroups of the mean residuals `rbar` (reading units) of the fit's
    rows `index` into every position's mean features `means` (Q, F, SI) and sample
    counts `counts` (Q,), (XᵀX)⁻¹ `inverse`; `other` (R, R) what white noise,
    quantisation and the stand leave in those means (reading units²), `sample_rate`
    Hz; `fixed` (R, E) patterns in `rbar` of unknown constants (the stand offsets a
    joint fit estimates, strapcal.analysis.nuisance_length), fitted away with the
    coefficients; `pool` groups the design cannot determine join their neighbours
    (strapcal.analysis.bias_pooling). None where the plan has one length group
    (module doc), or one is left after pooling."""
    lengths = np.asarray(counts, dtype=float) / sample_rate
    group = length_groups(lengths)
    if group is None:
        return None
    rows = means[index]
    H = (rows @ inverse) @ (means * counts[:, None]).T  # (R, Q), bias_moments' hat
    M = -H
    M[np.arange(len(index)), index] += 1.0  # (I − H) from every position's offset
    MM = M @ M.T
    if fixed is not None and fixed.shape[1]:  # the residual space also ⟂ the fixed patterns
        Pf = np.eye(len(index)) - fixed @ np.linalg.pinv(fixed)
        MM = Pf @ MM @ Pf
    lam0, vec0 = np.linalg.eigh(MM)
    basis = vec0[:, lam0 > RANK_TOL * lam0.max()]
    if basis.shape[1] < MIN_DOF:
        return None
    cov = basis.T @ other @ basis
    cov = 0.5 * (cov + cov.T)
    L = np.linalg.cholesky(cov + 1e-12 * np.trace(cov) / len(cov) * np.eye(len(cov)))
    K = np.linalg.solve(L, basis.T @ M)  # whitened: C = I + Σ_j s_j²·K_j·K_jᵀ
    y = np.linalg.solve(L, basis.T @ rbar)
    if pool:  # the level of every position together: the one-group REML
        level = float(_scoring(K, y, np.zeros(len(group), dtype=int), 1)[0][0])
        pooled = pooled_groups(K, group, lengths, level)
        if pooled is None:
            return None
        group = pooled
    J = int(group.max()) + 1
    s2, info = _scoring(K, y, group, J)
    var = np.linalg.pinv(info).diagonal()
    dof = np.where((s2 > 0) & (var > 0), 2.0 * s2**2 / np.where(var > 0, var, 1.0), math.inf)
    spans = tuple(
        (float(lengths[group == j].min()), float(lengths[group == j].max())) for j in range(J)
    )
    return LengthGroups(group, spans, s2, dof)


def _scoring(
    K: np.ndarray, y: np.ndarray, group: np.ndarray, J: int
) -> tuple[np.ndarray, np.ndarray]:
    """(ŝ², Fisher information) of the REML in the whitened space (module doc):
    C = I + Σ_j s_j²·K_j·K_jᵀ, K_j the columns of group j; Fisher scoring
    s ← s + F⁻¹·g with the score g_j = ½(‖K_jᵀC⁻¹y‖² − tr(K_jᵀC⁻¹K_j)) and
    F_jk = ½‖K_jᵀC⁻¹K_k‖², s_j² kept ≥ 0."""
    d = K.shape[0]
    blocks = [np.flatnonzero(group == j) for j in range(J)]
    total = float(np.sum(K * K))
    s2 = np.full(J, max((float(y @ y) - d) / total, 1e-6 * d / total))
    info = np.eye(J)
    for _ in range(ITERATIONS):
        C = np.eye(d) + (K * s2[group][None, :]) @ K.T
        Ci = np.linalg.inv(C)
        G = K.T @ Ci @ K  # (Q, Q)
        u = K.T @ (Ci @ y)
        info = 0.5 * np.array([[np.sum(G[np.ix_(a, b)] ** 2) for b in blocks] for a in blocks])
        score = 0.5 * np.array([np.sum(u[a] ** 2) - np.trace(G[np.ix_(a, a)]) for a in blocks])
        new = np.maximum(s2 + np.linalg.lstsq(info, score, rcond=None)[0], 0.0)
        done = np.all(np.abs(new - s2) <= CONVERGED * max(float(np.max(new)), 1e-300))
        s2 = new
        if done:
            break
    return s2, info


@dataclass(frozen=True)
class LengthShares:
    """What the length groups give the covariance: `shares` per accumulator position
    the variance max(ŝ_j², σ_ds²) + q² of its mean offset (reading units², j its
    group), `group` each accumulator position's group, `dof` per group the ν of that
    variance (inf where the datasheet floor is used: Type B), `records` the groups as
    the results file keeps them."""

    shares: np.ndarray
    group: np.ndarray
    dof: np.ndarray
    records: tuple[R.BiasLengthGroup, ...] = ()  # as the results file keeps them


def data_shares(
    acc: Accumulator,
    cols: np.ndarray,
    inverse: np.ndarray,
    positions: Sequence[str],
    white: tuple[float, np.ndarray],
    quantisation: float,
    stand: tuple[np.ndarray, np.ndarray],
    rbar: np.ndarray,
    sample_rate: float,
    datasheet: float,
) -> LengthShares | None:
    """The LengthShares of a fit (module doc); None where the plan has one length group
    (today's model stands). `positions`, `white`, `quantisation` and `stand` as
    strapcal.analysis.bias_projection.static_model has them, here over every row of the
    fit; `rbar` those rows' mean residuals; `datasheet` σ_ds (reading units)."""
    means, counts, index = position_means(acc, cols, positions)
    other = model_from_means(means, counts, index, inverse, white, quantisation, stand).other
    # the joint fit's rule (strapcal.analysis.bias_pooling): a group the plan cannot
    # determine would carry REML's boundary noise (bdus-d's 3 s turns, bias at its
    # datasheet: ŝ² 0 in half the runs, 11–15× the truth on average)
    found = grouped_variances(means, counts, index, inverse, other, rbar, sample_rate, pool=True)
    return None if found is None else group_shares(found, datasheet, quantisation)


def group_shares(found: LengthGroups, datasheet: float, quantisation: float) -> LengthShares:
    """The LengthShares of the groups `found`: the datasheet σ_ds `datasheet` a floor
    per group, ⊕ the quantisation floor q `quantisation` (reading units)."""
    floor, q2 = datasheet**2, quantisation**2
    used = np.maximum(found.variance, floor) + q2
    # ν of b² = ŝ² + q² where only ŝ² is estimated: ν·(b²/ŝ²)² (strapcal.analysis.dof)
    above = found.variance > floor
    dof = np.full(len(used), math.inf)
    dof[above] = found.dof[above] * (used[above] / found.variance[above]) ** 2
    records = group_records(found, datasheet, dof)
    return LengthShares(used[found.group], found.group, dof, records)


def group_records(
    found: LengthGroups, datasheet: float, dof: np.ndarray
) -> tuple[R.BiasLengthGroup, ...]:
    """The results file's record of each length group of `found`, shortest first:
    lengths (s), count, the σ used max(ŝ_j, σ_ds) and the data's ŝ_j (reading units,
    `datasheet` σ_ds; quantisation excluded) and the ν `dof` of the variance used
    (∞ where the datasheet floor is used)."""
    return tuple(
        R.BiasLengthGroup(
            shortest=lo,
            longest=hi,
            positions=int(np.sum(found.group == j)),
            sigma=float(np.sqrt(max(float(found.variance[j]), datasheet**2))),
            sigma_data=float(np.sqrt(found.variance[j])),
            dof=float(dof[j]),
        )
        for j, (lo, hi) in enumerate(found.lengths)
    )
