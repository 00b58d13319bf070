"""Each canonical value's offset share by length group, the model correction's with it.

Where the regression gives each length group j of positions its own offset variance
ŝ_j² (strapcal.analysis.bias_length, ν_j each, independent estimates), the canonical
value's offset share is a linear function of them (GUM 5.2.2):

    u_b²(p) = Σ_j c_j·ŝ_j²,   c_j·ŝ_j² = u²_means,j + u²_corr,j − 2·Ay·Cov_j(Ȳ, K̂_nl)·Aᵀ

— the means' offsets of group j through the formulas (`canonical_errors` with group
j's offsets as the means' σ, linear in their variances), and for a model-corrected
value (strapcal.analysis.canonical.correction) the correction's own share: the
regression's higher-degree coefficients carry group j's part of the position-constant
covariance (`ChannelFit.bias_parts`), and share with the means only group j's offsets.
Its variance is Σ_j c_j²·Var(ŝ_j²) = Σ_j 2·(c_j·ŝ_j²)²/ν_j, so the offset share adds

    u_c⁴/ν_eff ∋ Σ_j (c_j·ŝ_j²)²/ν_j                                 (GUM G.2b, G.4.1)

to the Welch–Satterthwaite denominator, a negative c_j (a correction that takes a
group's offset back out of the means) counting as its square. The rule it replaces
gave the whole offset share of a corrected value the ν of the means' share alone: on
bdus-d the canonical δ₁/δ₂/β rest on the 3 s turns' means (their group's ν 1–6), but
the correction removes most of that group's offset again (the cubic rate terms come
from the same turns), so the share that is left rests on the other groups: printed ν
3–7 where the printed σ² has ν ≈ 70–200 over 200 Monte Carlo runs
(benchmarks/nu_check.py).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from strapcal.analysis.bias_length import length_groups
from strapcal.analysis.canonical.correction import correction_sigma, higher_degree_parts
from strapcal.analysis.canonical.errors import CanonicalErrors, canonical_errors
from strapcal.analysis.canonical.method import CanonicalResult
from strapcal.analysis.canonical.positions import CanonicalSubset
from strapcal.analysis.plan_design import rate_immune
from strapcal.fit.channels import ChannelFit
from strapcal.fit.collect import Collected
from strapcal.fit.offset_variance import offset_variance
from strapcal.service import ServiceFile


@dataclass(frozen=True)
class GroupOffsets:
    """One channel's canonical offset shares by length group (module doc): `shares`
    parameter name → per group c_j·ŝ_j² (the parameter's unit squared, β absolute;
    NaN where the budget has none), `dofs` per group ν_j (inf: the datasheet floor,
    Type B)."""

    shares: dict[str, tuple[float, ...]]
    dofs: tuple[float, ...]

    def total(self, name: str) -> float:
        """u_b² of parameter `name`: Σ_j c_j·ŝ_j² (its unit squared)."""
        return float(sum(self.shares[name]))

    def denominator(self, name: str) -> float:
        """Σ_j (c_j·ŝ_j²)²/ν_j of parameter `name` over the groups of finite ν (its
        unit to the fourth): the offset share's term of u_c⁴/ν_eff (module doc)."""
        return float(
            sum(s**2 / nu for s, nu in zip(self.shares[name], self.dofs) if math.isfinite(nu))
        )


def offset_budget(
    service: ServiceFile,
    data: Collected,
    subset: CanonicalSubset,
    result: CanonicalResult,
    sigmas: dict[str, np.ndarray],
) -> CanonicalErrors:
    """The canonical budget with `sigmas` (position → each channel's σ, reading units)
    as the means' σ and nothing else: an offset's share of every canonical value
    (`canonical_errors` is linear in the means' variances)."""
    return canonical_errors(
        service.device,
        rate_immune(service).stand,
        subset,
        result,
        sigmas,
        angle_errors=service.stand.error_model,  # type: ignore[arg-type]
        rates_used=data.realised_rate or None,
    )


def fit_groups(data: Collected, fit: ChannelFit, sample_rate: float) -> np.ndarray | None:
    """The length group of each of the accumulator's positions as `fit`'s covariance
    parts have them (strapcal.analysis.bias_length's rule over every position's
    length, `sample_rate` Hz); None where the fit keeps no parts by group."""
    if fit.bias_parts is None or fit.offset_shares is None:
        return None
    acc = data.accumulator
    counts = np.array([acc.position(p).count for p in acc.positions], dtype=float)
    group = length_groups(counts / sample_rate)
    if group is None or int(group.max()) + 1 != len(fit.bias_parts):
        return None
    return group


def _only(fit: ChannelFit, names: Sequence[str], group: np.ndarray, j: int) -> ChannelFit:
    """`fit` with group j's offsets alone and no white noise: its covariance the
    group's position-constant part, every other position's offset variance 0."""
    assert fit.offset_shares is not None and fit.bias_parts is not None
    mine = {n for n, g in zip(names, group) if g == j}
    shares = {p: (v if p in mine else 0.0, nu) for p, (v, nu) in fit.offset_shares.items()}
    part = fit.bias_parts[j][0]
    return dataclasses.replace(
        fit,
        noise_covariance=np.zeros_like(fit.covariance),
        noise_sigma=0.0,
        correlated_covariance=part,
        offset_shares=shares,
    )


def group_offsets(
    service: ServiceFile,
    data: Collected,
    result: CanonicalResult,
    fits: Sequence[ChannelFit],
    subset: CanonicalSubset,
    t_ref: float | None = None,
) -> dict[str, GroupOffsets]:
    """channel → its GroupOffsets (module doc) for every channel whose fit keeps its
    offset by length group; `t_ref` (K) as strapcal.analysis.canonical_dof's."""
    acc = data.accumulator
    names = list(acc.positions)
    rate = service.interface.sample_rate
    grouped = {f.channel: (f, g) for f in fits if (g := fit_groups(data, f, rate)) is not None}
    if not grouped:
        return {}
    canon = [p.position for p in (*subset.static, *subset.dynamic)]
    ids = [c.id for c in service.device.channels]
    where = {n: i for i, n in enumerate(names)}
    J = max(len(f.bias_parts or ()) for f, _ in grouped.values())
    per: dict[str, list[dict[str, float]]] = {c: [] for c in grouped}
    for j in range(J):
        b = {n: np.zeros(len(ids)) for n in canon}
        for i, cid in enumerate(ids):
            if cid in grouped and j < len(grouped[cid][0].bias_parts or ()):
                f, g = grouped[cid]
                for n in canon:
                    if g[where[n]] == j:
                        b[n][i] = math.sqrt(offset_variance(f, n, acc.position(n).count))
        means = offset_budget(service, data, subset, result, b)
        only = [
            _only(f, names, g, j)
            for f, g in grouped.values()
            if j < len(f.bias_parts or ()) and f.noise_covariance is not None
        ]
        higher = higher_degree_parts(service, data, only, subset, t_ref)
        corr = correction_sigma(service, subset, result, higher) if higher else {}
        for ch in means.channels:
            if ch.channel not in grouped:
                continue
            c = corr.get(ch.channel, {}) if ch.channel in higher else {}
            row = {}
            for p in ch.physical:
                u, cross = c.get(p.name, (0.0, 0.0))
                row[p.name] = p.sigma_noise**2 + u**2 + cross
            per[ch.channel].append(row)
    out = {}
    for cid, rows in per.items():
        f = grouped[cid][0]
        dofs = tuple(float(nu) for _, nu in f.bias_parts or ())
        keys = rows[0].keys() if rows else ()
        out[cid] = GroupOffsets({k: tuple(r[k] for r in rows) for k in keys}, dofs[: len(rows)])
    return out
