"""One error model for the regression: every σ the results print is the combined
standard uncertainty (GUM 5.1.2) of the row, noise ⊕ bias instability ⊕ stand.

Per accelerometer / gyro channel, from the fit (strapcal.fit.channels: the white
noise from first differences and the position-constant offset, datasheet bias
instability ⊕ quantisation floor) and the plan:

* stand: the row's covariance under the service file's stand-error model
  (`strapcal.analysis.stand_covariance`), added to the K covariance;
* bias instability from the data: the scatter of the static positions' mean
  residuals beyond what white noise, quantisation and the stand model predict,
  s² = (r̄ᵀMr̄ − tr(M·O))/tr(M·U) over the statics (method of moments: O what
  white noise, quantisation and the stand leave in r̄, U a position-constant
  offset's share, M the projection off the pattern a stand error at the turning
  positions leaves in every static, `strapcal.analysis.bias_projection`); the
  larger of it and the datasheet figure is used, and a note says when the data
  exceed the datasheet significantly (rᵀMr against its scaled χ² at the datasheet);
* a Gauss–Markov bias: with a correlation time τ_c (the service file's
  <bias-correlation-time>) each position's mean keeps w_p·B² of the process σ B,
  w_p = φ(T_p/τ_c) of its length (strapcal.fit.bias_process): U becomes
  (I − H)·W·(I − H)ᵀ, so what is estimated is B; the K covariance sums w_p·s_p·s_pᵀ and
  v_p holds w_p·B². Without one, w_p = 1 (the offset stays put within a position),
  except where the plan's positions differ in length: then each length group gets
  its own variance, estimated from every position's mean residual, never below the
  datasheet's (strapcal.analysis.bias_length), and the offset's dof is that estimate's;
* model adequacy: the mean residuals against the covariance this model predicts for
  them, χ² at the plan's P − F degrees of freedom (strapcal.analysis.adequacy);
  p < 0.001 marks the channel (its σ then holds for the model, not for the device);
* outlier flags against the same v_p and, for the scatter about each position's
  mean, the noise ⊕ what the stand model leaves inside the position
  (`strapcal.fit.position_flags.reflag`, `strapcal.analysis.within_position`).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from strapcal import results as R
from strapcal.analysis.adequacy import channel_adequacy
from strapcal.analysis.bias_length import data_shares
from strapcal.analysis.bias_projection import bias_from_data, static_model
from strapcal.analysis.dof import moments_dof, offset_dof, white_dof
from strapcal.analysis.plan_design import PlanDesign, plan_design
from strapcal.analysis.stand_covariance import stand_covariance
from strapcal.analysis.within_position import within_position_var
from strapcal.fit.bias_process import (
    bias_weights,
    position_bias_covariance,
    position_bias_parts,
    position_variances,
)
from strapcal.fit.channels import ChannelFit, ChannelSpec, uses_temperature
from strapcal.fit.collect import Collected
from strapcal.fit.position_flags import reflag
from strapcal.service import ServiceFile
from strapcal.service.features import parse_feature

ADEQUACY_P = 1e-3  # a channel whose χ² p-value falls below this is marked
WARN_P = 1e-2  # the data's bias instability exceeds the datasheet's at this level


@dataclass(frozen=True)
class Uncertainty:
    """What the combination found for one channel (reading units): `bias_data` the
    bias instability the residuals show (0: none beyond the model), `bias_used` the
    σ used, `adequacy` (T, dof, p) (dof 0: not testable), `note` a warning or ''."""

    channel: str
    bias_data: float
    bias_used: float
    adequacy: tuple[float, int, float]
    stand_covariance: np.ndarray
    note: str = ""
    # τ_c of the bias weights (s, strapcal.fit.bias_process) and its source; inf: none
    correlation_time: float = math.inf
    correlation_source: str = ""
    # the length groups the σ rest on (strapcal.analysis.bias_length); (): none used
    length_groups: tuple[R.BiasLengthGroup, ...] = ()


def combine(
    service: ServiceFile,
    data: Collected,
    fits: Sequence[ChannelFit],
    specs: Sequence[ChannelSpec],
    notes: list[str] | None = None,
) -> tuple[list[ChannelFit], dict[str, Uncertainty]]:
    """`fits` with their covariance the combined one (module doc), flags against the
    error model; and what was found per channel. Notes go to `notes`."""
    design = plan_design(
        service, with_temperature=uses_temperature(service), temperatures=data.mean_temperature
    )
    out, found = [], {}
    for fit, spec in zip(fits, specs):
        if fit.kind not in ("accelerometer", "gyro"):
            out.append(fit)
            continue
        new, u = _combine_one(service, data, design, fit, spec)
        out.append(new)
        found[fit.channel] = u
        if u.note and notes is not None:
            notes.append(u.note)
    return out, found


def _combine_one(
    service: ServiceFile, data: Collected, design: PlanDesign, fit: ChannelFit, spec: ChannelSpec
) -> tuple[ChannelFit, Uncertainty]:
    acc = data.accumulator
    feats = tuple(parse_feature(f) for f in fit.features)
    cols, inverse = acc.columns(feats), _inverse(fit)
    where = f"channel {fit.channel}"
    st = stand_covariance(service, design, feats, fit.coefficients, where, fit.fixed)
    index = {p.name: k for k, p in enumerate(service.plan.positions)}
    kinds = {p.name: p.kind for p in service.plan.positions}
    rows = fit.positions
    k = np.array([index[r.position] for r in rows])
    n = np.array([r.samples for r in rows], dtype=float)
    rbar = np.array([r.mean_residual for r in rows])
    white = fit.noise_sigma if np.isfinite(fit.noise_sigma) else fit.sigma
    base = white**2 / n + fit.quantisation**2 + st.residual_var[k]
    static = np.array([kinds[r.position] == "static" for r in rows])
    F = len(feats) - len(fit.fixed)  # estimated coefficients only
    datasheet = spec.position_bias
    # a Gauss–Markov bias: each mean keeps w_p·B² (strapcal.fit.bias_process; None: 1)
    w_all = bias_weights(acc, fit.correlation_samples)
    where_acc = {p: j for j, p in enumerate(acc.positions)}
    w = None if w_all is None else w_all[[where_acc[r.position] for r in rows]]
    # the statics' residual covariances under the model (analysis.bias_projection)
    ks = k[static]
    model = static_model(
        acc,
        cols,
        inverse,
        [r.position for r, s in zip(rows, static) if s],
        (white, n[static]),
        fit.quantisation,
        (st.common_patterns[:, ks], st.own_residual[np.ix_(ks, ks)]),
        w_all,
    )
    bias_data, kept = bias_from_data(
        rbar, base, static, model, datasheet, spec.residual_flag_sigma, w
    )
    bias = max(datasheet, bias_data)
    note = ""
    if bias_data > datasheet and kept.sum() > F:
        if model.datasheet_test(rbar[static], kept[static], datasheet) < WARN_P:
            ch = service.device.channel(fit.channel)
            seen, sheet = ch.in_datasheet_unit(bias_data), ch.in_datasheet_unit(datasheet)
            note = (
                f"channel {fit.channel}: the static residuals show a bias instability of "
                f"{bias_data:.3g} reading units{f' ({seen})' if seen else ''}, above the "
                f"datasheet's {datasheet:.3g}{f' ({sheet})' if sheet else ''}; "
                "the larger is used (a term the channel model lacks, such as an "
                "accelerometer's a², shows the same way and biases μ beyond this σ)"
            )
    b = float(np.hypot(bias, fit.quantisation))
    nu_s = moments_dof(model, kept[static], datasheet, bias_data**2)
    counts = n[static] if static.any() else n  # σ_w from the statics' differences
    shares = position_variances(bias, fit.quantisation, w_all)
    v = base + (bias**2 if w is None else bias**2 * w)
    tau = fit.correlation_samples / service.interface.sample_rate
    source = "" if math.isinf(tau) else "datasheet"
    bias_dof = offset_dof(bias_data, datasheet, fit.quantisation, nu_s)
    by_length = None
    groups: tuple[R.BiasLengthGroup, ...] = ()
    names = [r.position for r in rows]
    stand_rows = (st.common_patterns[:, k], st.own_residual[np.ix_(k, k)])
    if w_all is None:  # no τ_c stated: the length dependence from the data (bias_length)
        by_length = data_shares(
            acc,
            cols,
            inverse,
            names,
            (white, n),
            fit.quantisation,
            stand_rows,
            rbar,
            service.interface.sample_rate,
            datasheet,
        )
        # where every group keeps today's variance, today's numbers to the last bit
        if by_length is not None and not np.all(by_length.shares == shares):
            shares, groups = by_length.shares, by_length.records
            v = base + shares[[where_acc[r.position] for r in rows]] - fit.quantisation**2
    correlated = position_bias_covariance(acc, cols, inverse, b, shares)
    parts, offsets = None, None
    if by_length is not None and shares is by_length.shares:  # each group's part, its ν
        offsets = {
            p: (float(shares[j]), float(by_length.dof[by_length.group[j]]))
            for j, p in enumerate(acc.positions)
        }
        split = position_bias_parts(acc, cols, inverse, shares, by_length.group)
        parts = tuple((C, float(nu)) for C, nu in zip(split, by_length.dof))
    offset_var = np.broadcast_to(shares, (len(acc.positions),))
    adequacy = channel_adequacy(acc, cols, inverse, names, (white, n), stand_rows, offset_var, rbar)
    noise_cov = fit.noise_covariance if fit.noise_covariance is not None else 0.0
    inside = within_position_var(service, design, feats, fit.coefficients, where, fit.fixed)[k]
    flagged = reflag(rows, np.sqrt(v), spec.residual_flag_sigma, inside)
    new = dataclasses.replace(
        fit,
        covariance=noise_cov + correlated + st.total,
        correlated_covariance=correlated,
        temperature_covariance=st.temperature,
        clock_part=None if st.clock is None else (st.clock, service.stand.clock_dof),
        position_bias=b,
        positions=flagged,
        flagged=tuple(r.position for r in flagged if r.flagged),
        noise_dof=white_dof(counts),
        bias_dof=bias_dof,
        bias_parts=parts,
        offset_shares=offsets,
    )
    found = Uncertainty(fit.channel, bias_data, bias, adequacy, st.total, note, tau, source, groups)
    return new, found


def _inverse(fit: ChannelFit) -> np.ndarray:
    """(XᵀX)⁻¹ of the fit, SI feature units."""
    if fit.inverse is None:
        raise ValueError(f"channel {fit.channel}: the fit kept no (XᵀX)⁻¹")
    return fit.inverse


def annotate(chan: R.ChannelFit, fit: ChannelFit, found: Uncertainty | None) -> R.ChannelFit:
    """The results-file fit `chan` with the error model's findings (module doc)."""
    if found is None:
        return chan
    t, dof, p = found.adequacy
    return dataclasses.replace(
        chan,
        bias_instability=float(fit.position_bias),
        bias_instability_data=float(found.bias_data),
        quantisation_floor=float(fit.quantisation),
        adequacy_chi2=float(t) if dof else None,
        adequacy_dof=int(dof) if dof else None,
        adequacy_p=float(p) if dof else None,
        adequate=bool(p >= ADEQUACY_P) if dof else None,
        bias_correlation_time=None
        if math.isinf(found.correlation_time)
        else found.correlation_time,
        bias_correlation_source=found.correlation_source or None,  # type: ignore[arg-type]
        bias_length_groups=found.length_groups or None,
    )
