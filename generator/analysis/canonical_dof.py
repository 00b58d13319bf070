"""ν_eff and the coverage factor of the canonical method's σ_total (GUM G.4.1).

The canonical noise part comes from each position mean's σ: the noise curve at its
dwell ⊕ the position-constant offset b of the regression (strapcal.analysis.sections.
position_mean_sigmas), b from the data where their bias instability exceeds the
datasheet's (then Type A with the fit's ν_b, strapcal.analysis.dof). The offset's
share of each parameter's noise part is the same budget taken with b alone as the
means' σ (`canonical_errors` is linear in the means' variances); the rest of the
noise part rests on the samples (ν_w of the fit); stand, temperature reading and the
model correction's u are Type B (∞). A model-corrected value (`strapcal.analysis.
canonical.correction`) carries the offset twice more: through the regression's
higher-degree coefficients it removes (A·C_b·Aᵀ, C_b the fit's position-constant
covariance of them) and their covariance with the means (−2·Ay·Cov_b(Ȳ, K̂)·Aᵀ, the
offset's n_k·σ_b²·(XᵀX)⁻¹·φ̄_k); both come from the same correction budget run with the
white noise set to zero, and join the offset share (GUM 5.2.2); the corrected value's
white part is the rest of its noise. Where the regression gives each length group of
positions its own offset variance (strapcal.analysis.bias_length), each group's net
share of a value — its means' offsets, and for a corrected value the correction's part
of that group and their covariance — keeps the group's ν, combined by Welch–
Satterthwaite (strapcal.analysis.canonical_group_offsets: the correction can take a
group's offset back out of the means, so a corrected value's share may rest on other
groups than its means do). Where the turns' rates rest on the fitted sample clock
(`Stand.clock_rate`), the stand's rate contribution is that clock's Type A error and
keeps its ν (`Stand.clock_dof`) in every path; the rest of the stand part is Type B.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence

import numpy as np
from strapcal import results as R
from strapcal.analysis.canonical.correction import correction_sigma, higher_degree_parts
from strapcal.analysis.canonical.errors import CanonicalErrors
from strapcal.analysis.canonical.method import CanonicalResult
from strapcal.analysis.canonical.positions import CanonicalSubset, find_canonical
from strapcal.analysis.canonical_group_offsets import GroupOffsets, group_offsets, offset_budget
from strapcal.analysis.plan_design import clock_dof
from strapcal.fit.channels import ChannelFit
from strapcal.fit.collect import Collected
from strapcal.fit.offset_variance import offset_variance, position_dof
from strapcal.results.coverage import coverage_factor, effective_dof, stated_dof
from strapcal.service import ServiceFile


def _classes(fit: ChannelFit | None, names: Sequence[str]) -> list[float]:
    """The distinct finite ν of the canonical positions' offsets in `fit` (one per
    length group, strapcal.fit.offset_variance; one at most without groups)."""
    if fit is None:
        return []
    return sorted({nu for n in names if math.isfinite(nu := position_dof(fit, n))})


def _offset_errors(
    service: ServiceFile,
    data: Collected,
    result: CanonicalResult,
    fits: Sequence[ChannelFit],
    subset: CanonicalSubset,
) -> list[CanonicalErrors]:
    """The canonical budget with only the Type A offsets as the means' σ, one budget
    per class of ν (`_classes`: the j-th class of each channel in budget j); empty
    where no channel's offset is Type A. `canonical_errors` is linear in the means'
    variances, so the budgets' parts add to the offsets' whole share."""
    by_id = {f.channel: f for f in fits}
    acc = data.accumulator
    names = [p.position for p in (*subset.static, *subset.dynamic)]
    classes = [_classes(by_id.get(c.id), names) for c in service.device.channels]
    out = []
    for j in range(max((len(k) for k in classes), default=0)):
        b = {n: np.zeros(len(classes)) for n in names}
        for i, c in enumerate(service.device.channels):
            if j < len(classes[i]):
                f = by_id[c.id]
                for n in names:
                    if position_dof(f, n) == classes[i][j]:
                        b[n][i] = math.sqrt(offset_variance(f, n, acc.position(n).count))
        out.append(offset_budget(service, data, subset, result, b))
    return out


def _correction_offsets(
    service: ServiceFile,
    data: Collected,
    result: CanonicalResult,
    fits: Sequence[ChannelFit],
    subset: CanonicalSubset,
    t_ref: float | None,
) -> dict[str, dict[str, tuple[float, float]]]:
    """channel → parameter → (u_b(correction), 2·Cov_b(means, correction)): the
    correction's own share of the offset (module doc), the correction budget of fits
    whose white noise is set to zero (their units, and squared); channels whose fit
    keeps no covariance parts are absent."""
    offset_only = [
        dataclasses.replace(f, noise_covariance=np.zeros_like(f.covariance), noise_sigma=0.0)
        for f in fits
        if f.noise_covariance is not None and f.correlated_covariance is not None
    ]
    higher = higher_degree_parts(service, data, offset_only, subset, t_ref)
    return {
        c: v for c, v in correction_sigma(service, subset, result, higher).items() if c in higher
    }


def with_coverage(
    service: ServiceFile,
    data: Collected,
    result: CanonicalResult,
    fits: Sequence[ChannelFit],
    section: R.Canonical,
    t_ref: float | None = None,
) -> R.Canonical:
    """`section` with each parameter's ν_eff and k (module doc); `t_ref` (K) the
    reference temperature the correction removed T terms beyond, as `run_canonical`."""
    needs_turning = any(c.kind == "gyro" for c in service.device.channels)
    subset = find_canonical(
        service.plan, service.stand, require_turning=needs_turning, source=service.path
    )
    offsets = _offset_errors(service, data, result, fits, subset)
    grouped = group_offsets(service, data, result, fits, subset, t_ref)
    clock = clock_dof(service)
    if not offsets and not grouped and clock is None:
        return section
    corrections = _correction_offsets(service, data, result, fits, subset, t_ref)
    by_id = {f.channel: f for f in fits}
    names = [p.position for p in (*subset.static, *subset.dynamic)]
    channels = []
    for i, ch in enumerate(section.channels):
        fit = by_id.get(ch.channel)
        if fit is not None and ch.channel in grouped:  # by length group, correction too
            channels.append(_by_group(ch, grouped[ch.channel], fit.noise_dof, clock))
            continue
        nus = _classes(fit, names)
        if fit is None or not nus:
            channels.append(ch if clock is None else _clock_only(ch, fit, clock))
            continue
        parts = [{p.name: p.sigma_noise for p in o.channels[i].physical} for o in offsets]
        params = []
        for p in ch.parameters:
            ub = [parts[j].get(p.name, 0.0) for j in range(len(nus))]
            nu_b = effective_dof(ub, nus)  # the means' offsets, by class (GUM G.2b)
            nus_p = nus
            noise = p.sigma_noise if p.sigma_noise_corrected is None else p.sigma_noise_corrected
            if p.sigma_noise_corrected is not None:  # the correction's offset share too
                u_c, cov = corrections.get(ch.channel, {}).get(p.name, (0.0, 0.0))
                if math.isfinite(u_c) and math.isfinite(cov):  # GUM 5.2.2, the means' ν_b
                    ub = [math.sqrt(max(sum(u**2 for u in ub) + u_c**2 + cov, 0.0))]
                    nus_p = [nu_b]
            known = sum(u**2 for u in ub)
            uw = math.sqrt(max(noise**2 - known, 0.0))
            uc, nu_c = _clock_share(p, clock)
            rest = math.sqrt(max(p.sigma_total**2 - known - uw**2 - uc**2, 0.0))
            if not all(math.isfinite(x) for x in (*ub, uw, uc, rest)):
                params.append(p)
                continue
            nu = effective_dof([*ub, uw, uc, rest], [*nus_p, fit.noise_dof, nu_c, math.inf])
            params.append(_stated(p, nu))
        channels.append(dataclasses.replace(ch, parameters=tuple(params)))
    return dataclasses.replace(section, channels=tuple(channels))


def _clock_share(p: R.CanonicalParameter, clock: float | None) -> tuple[float, float]:
    """(u, ν) of `p`'s sample-clock part: its stand contribution of the rate (0, ∞
    without a clock)."""
    if clock is None:
        return 0.0, math.inf
    return p.stand_contributions[R.STAND_PARAMETERS.index("rate")], clock


def _clock_only(ch: R.CanonicalChannel, fit: ChannelFit | None, clock: float) -> R.CanonicalChannel:
    """`ch` with each parameter's ν_eff and k from its noise part (ν_w of `fit`, ∞
    without one), its sample-clock part (ν `clock`) and the Type B rest (GUM G.2b)."""
    nu_w = math.inf if fit is None else fit.noise_dof
    params = []
    for p in ch.parameters:
        noise = p.sigma_noise if p.sigma_noise_corrected is None else p.sigma_noise_corrected
        uc, nu_c = _clock_share(p, clock)
        rest = math.sqrt(max(p.sigma_total**2 - noise**2 - uc**2, 0.0))
        if not all(math.isfinite(x) for x in (noise, uc, rest)):
            params.append(p)
            continue
        params.append(_stated(p, effective_dof([noise, uc, rest], [nu_w, nu_c, math.inf])))
    return dataclasses.replace(ch, parameters=tuple(params))


def _stated(p: R.CanonicalParameter, nu: float) -> R.CanonicalParameter:
    """`p` with the k and stated ν_eff of `nu`."""
    return dataclasses.replace(p, coverage_factor=coverage_factor(nu), effective_dof=stated_dof(nu))


def _by_group(
    ch: R.CanonicalChannel, groups: GroupOffsets, nu_w: float, clock: float | None
) -> R.CanonicalChannel:
    """`ch` with each parameter's ν_eff and k from its offset shares by length group
    (strapcal.analysis.canonical_group_offsets): u_c⁴/ν_eff = Σ_j (c_j·ŝ_j²)²/ν_j +
    u_w⁴/ν_w (+ u_clock⁴/ν_clock, `_clock_share`) (GUM G.2b), u_w² the noise part less
    the offset share; a parameter whose shares are not all finite keeps its k."""
    params = []
    for p in ch.parameters:
        shares = groups.shares.get(p.name)
        noise = p.sigma_noise if p.sigma_noise_corrected is None else p.sigma_noise_corrected
        if shares is None or not all(math.isfinite(x) for x in shares):
            params.append(p)
            continue
        uw2 = max(noise**2 - groups.total(p.name), 0.0)
        den = groups.denominator(p.name) + (uw2**2 / nu_w if math.isfinite(nu_w) else 0.0)
        uc, nu_c = _clock_share(p, clock)
        den += uc**4 / nu_c if math.isfinite(nu_c) else 0.0
        nu = math.inf if den <= 0.0 else p.sigma_total**4 / den
        if not nu > 0.0:  # a zero or undefined σ_total: nothing to state
            params.append(p)
            continue
        params.append(_stated(p, nu))
    return dataclasses.replace(ch, parameters=tuple(params))
