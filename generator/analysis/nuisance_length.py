"""The length groups of strapcal.analysis.bias_length in the joint fit of K and the
stand offsets (strapcal.analysis.nuisance).

With no `<bias-correlation-time>` stated the main path gives each group of positions
of similar length its own mean-offset variance (REML over every position's mean
residual, the datasheet a floor per group). The joint fit kept one position-constant
σ per channel instead (strapcal.analysis.nuisance_bias): a bias that decorrelates or
wanders within a dwell then got the statics' σ for its turns. Here the same rule on
the joint design:

* the group variances by REML from channel i's per-channel mean residuals r̄ over
  every plan position (`bias_length.grouped_variances`), the residual space also ⟂ the
  estimated common offsets' patterns Q_E (unknown constants of the joint model, as
  `StaticModel.fixed` has them for the one σ); O = white ⊕ quantisation ⊕ the stand at
  its prior over every position (`nuisance_bias.joint_static_model`);
* a group the joint design cannot determine to within `bias_pooling.POOL_REL_SD`
  relative σ at the level of all positions together joins its neighbour in length
  (strapcal.analysis.bias_pooling): bdus-d's 3 s and 6 s turns with the bias at its
  datasheet figure had relative σ 4–25, ŝ² at 0 in half the runs and 9–15× the truth
  on average in the rest, and their positive part made the gyro σ conservative;
* the datasheet a floor per group, ⊕ q² (`bias_length.group_shares`); the GLS keeps
  its weights (the one-σ prior: its estimates as before) and its covariances are
  taken under the groups' variances (the sandwich on the linear K̂, GUM 5.1.2:
  `nuisance_gls.joint_fit`'s `bias_sd`). Weighing by the groups was tried first: a
  poorly determined group (the gyros' 8 s turns on mems6, ν ≈ 0.1–3, often at the
  floor) then steers the estimate too, and the gyros' spread rose (mems6 with a 3 s
  bias, 80 runs: G2 τ spread/σ 1.17 → 1.29, RMS +9 %);
* Cov K̂_i's bias part split by source (every channel's biases reach every K̂ through
  the GLS): one part per length group of each channel with groups, with that group's
  ν, and one per channel without, with its `bias_dof`; so strapcal.fit.parameter_dof
  combines them by Welch–Satterthwaite (GUM G.2b) and the canonical budget reads the
  positions' variances (`offset_shares`, strapcal.fit.offset_variance).

Where every group keeps today's variance (within rounding), or the plan has one length
group, nothing changes: the joint fit's numbers as before, bit for bit.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
from strapcal.analysis.bias_length import LengthShares, group_shares, grouped_variances
from strapcal.analysis.design_products import shared_position_sums
from strapcal.analysis.nuisance_bias import joint_static_model
from strapcal.analysis.nuisance_gls import JointFit, Sources
from strapcal.analysis.plan_design import PlanDesign
from strapcal.fit.channels import ChannelFit
from strapcal.service.features import parse_feature

ROUNDING = 8 * np.finfo(float).eps  # shares this close to today's b²: today's numbers


def joint_length_shares(
    src: Sources,
    i: int,
    design: PlanDesign,
    fit: ChannelFit,
    rbar: np.ndarray,
    E: Sequence[int],
    datasheet: float,
    sample_rate: float,
) -> LengthShares | None:
    """The LengthShares (plan order) of channel `i` of the joint sources `src` (module
    doc): `fit` its per-channel fit (features, fixed terms, quantisation, `position_bias`
    the joint one-σ rule's b), `rbar` (P,) its mean residuals (reading units), `E` the
    estimated common offsets (indices), `datasheet` σ_ds (reading units),
    `sample_rate` Hz. None where the plan has one length group or every group keeps
    b² (today's model stands)."""
    feats = tuple(parse_feature(f) for f in fit.features)
    sums = shared_position_sums(design, feats, f"channel {fit.channel}", fit.fixed)
    P = sums.counts.shape[0]
    every = np.ones(P, dtype=bool)
    model = joint_static_model(src, i, every, E, fit.quantisation)
    fixed = src.q[i * P : (i + 1) * P][:, list(E)]
    found = grouped_variances(
        sums.xbar, sums.counts, np.arange(P), sums.inv, model.other, rbar, sample_rate, fixed, True
    )
    if found is None:
        return None
    shares = group_shares(found, datasheet, fit.quantisation)
    today = fit.position_bias**2
    if np.all(np.abs(shares.shares - today) <= ROUNDING * today):
        return None
    return shares


def bias_law(src: Sources, lengths: Mapping[int, LengthShares]) -> np.ndarray:
    """(C·P,) the σ of every channel's position offsets the joint covariance is taken
    under (module doc): the length groups' √share for the channels (index) in
    `lengths`, the GLS prior of `src` (the one σ) for the rest (reading units)."""
    P = src.white[0].shape[0]
    law = src.sd[src.shared :].copy()
    for n, found in lengths.items():
        law[n * P : (n + 1) * P] = np.sqrt(found.shares)
    return law


def bias_parts(
    joint: JointFit, lengths: Mapping[int, LengthShares], dofs: Sequence[float]
) -> list[tuple[tuple[np.ndarray, float], ...]]:
    """Per channel the parts of Cov K̂'s bias part (module doc): `joint` the GLS,
    `lengths` the channels (index) with length groups, `dofs` every channel's
    one-σ ν. Their sum is `joint.bias_parts[n]` (reading units² per feature unit²)."""
    C = len(dofs)
    out = []
    for n in range(C):
        M = joint.bias_maps[n]  # (F, C·P): a unit-σ bias column → K̂_n, × its prior σ
        P = M.shape[1] // C
        parts: list[tuple[np.ndarray, float]] = []
        for j in range(C):
            cols = M[:, j * P : (j + 1) * P]
            if j not in lengths:
                parts.append((cols @ cols.T, float(dofs[j])))
                continue
            g = lengths[j]
            for k, nu in enumerate(g.dof):
                part = cols[:, g.group == k]
                parts.append((part @ part.T, float(nu)))
        out.append(tuple(parts))
    return out


def offset_shares(
    found: LengthShares | None, positions: Sequence[str]
) -> dict[str, tuple[float, float]] | None:
    """`ChannelFit.offset_shares` of the groups `found` over the plan's `positions`
    (names, plan order): each position's variance and its group's ν; None: one σ."""
    if found is None:
        return None
    return {
        p: (float(found.shares[k]), float(found.dof[found.group[k]]))
        for k, p in enumerate(positions)
    }
