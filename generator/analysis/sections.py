"""The analyses that sit beside the regression: noise versus averaging time
(Fig. 1) and the canonical strict-formula calibration with its errors
(canonical.md, eq. 16–17), turned into their results-file sections."""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping, Sequence
from typing import cast

import numpy as np
from strapcal import results as R
from strapcal.analysis.allan import NoiseCurve, noise_vs_averaging_time
from strapcal.analysis.canonical.correction import (
    Correction,
    corrected_means,
    correction_sigma,
    higher_degree_parts,
)
from strapcal.analysis.canonical.correction_stand import joint_stand
from strapcal.analysis.canonical.correction_temperature import (
    temperature_sensitivities,
    temperature_sigma,
)
from strapcal.analysis.canonical.errors import CanonicalErrors, canonical_errors, mean_sigmas
from strapcal.analysis.canonical.method import CanonicalResult, canonical_calibration
from strapcal.analysis.canonical.positions import CanonicalSubset, find_canonical
from strapcal.analysis.plan_design import rate_immune
from strapcal.errors import StrapcalError
from strapcal.fit.assemble import parameter_units
from strapcal.fit.bias_process import kept_variance, mean_share
from strapcal.fit.channels import ChannelFit
from strapcal.fit.collect import Collected
from strapcal.model.physical import angle_deviation
from strapcal.service import Channel, ChannelKind, ServiceFile


def noise_curve(service: ServiceFile, data: Collected) -> NoiseCurve:
    """Median noise curves over the static positions (reading units)."""
    series = list(data.static_series.values())
    if not series:
        raise StrapcalError(
            service.path, "test plan", "the noise analysis needs at least one static position"
        )
    return noise_vs_averaging_time(
        series,
        service.interface.sample_rate,
        averaging_time=service.model.averaging_time,
        source=service.path,
    )


def noise_section(service: ServiceFile, curve: NoiseCurve) -> R.Noise:
    """The results-file form of the noise curves; the budget value is the Allan
    deviation at the service file's averaging time."""

    def clean(col: np.ndarray) -> tuple[float, ...]:
        return tuple(float(v) if math.isfinite(v) else 0.0 for v in col)

    keep = np.isfinite(curve.adev).all(axis=1) & np.isfinite(curve.std_mean).all(axis=1)
    out = []
    for c, ch in enumerate(service.device.channels):
        out.append(
            R.NoiseChannel(
                ch.id,
                tuple(map(float, curve.taus[keep])),
                clean(curve.std_mean[keep, c]),
                clean(curve.adev[keep, c]),
                float(curve.averaging_time),
                float(curve.adev_at[c]),
            )
        )
    return R.Noise(tuple(out))


def position_mean_sigmas(
    service: ServiceFile,
    curve: NoiseCurve,
    subset: CanonicalSubset,
    bias: Mapping[str, float] | None = None,
    process: Mapping[str, tuple[float, float]] | None = None,
    shares: Mapping[str, Mapping[str, tuple[float, float]]] | None = None,
) -> dict[str, np.ndarray]:
    """1σ of each canonical position's mean (C,), reading units: the noise curve at its
    dwell and, in quadrature, the bias instability, which a dwell short of its
    correlation time sees as an offset (the Allan deviation at the dwell misses it):
    `bias` channel → σ (reading units; the regression's, the larger of data and
    datasheet, with the quantisation floor), else the datasheet's. `process` channel →
    (that σ's quantisation part q, τ_c·f_s samples): with a finite τ_c the mean keeps
    w·B² ⊕ q², w = φ(T·f_s/(τ_c·f_s)) of its dwell T (strapcal.fit.bias_process).
    `shares` channel → position → (variance of its mean offset, ν): the regression's
    length groups (strapcal.analysis.bias_length), in place of both for that channel."""
    got = dict(bias or {})
    b = np.array(
        [got.get(ch.id, ch.bias_instability / abs(ch.scale)) for ch in service.device.channels]
    )
    sigmas = mean_sigmas(curve, subset)
    out = {name: np.hypot(sigma, b) for name, sigma in sigmas.items()}
    ids = [ch.id for ch in service.device.channels]
    fs = service.interface.sample_rate
    for cid, (q, samples) in (process or {}).items():
        if math.isinf(samples):
            continue
        j = ids.index(cid)
        for p in (*subset.static, *subset.dynamic):
            w = mean_share(p.source.duration * fs / samples)
            kept = float(kept_variance(float(b[j]), q, w))
            out[p.position][j] = math.sqrt(sigmas[p.position][j] ** 2 + kept)
    for cid, by_position in (shares or {}).items():
        j = ids.index(cid)
        for p in (*subset.static, *subset.dynamic):
            if p.position in by_position:
                kept = by_position[p.position][0]
                out[p.position][j] = math.sqrt(sigmas[p.position][j] ** 2 + kept)
    return out


def run_canonical(
    service: ServiceFile,
    data: Collected,
    curve: NoiseCurve,
    fits: Sequence[ChannelFit] = (),
    t_ref: float | None = None,
) -> tuple[CanonicalResult, CanonicalErrors, Correction] | StrapcalError:
    """The canonical calibration on the same position means with the regression
    `fits`' higher-degree part removed (strapcal.analysis.canonical.correction; the
    strict formulas on the raw means kept beside it), its error budget under the
    stand-error model and the correction's σ; the error naming the missing positions
    when the plan lacks the canonical subset (the regression does not need it). With
    `t_ref` (K) the values of a row with T features are the sensor's at T_ref."""
    needs_turning = any(c.kind == "gyro" for c in service.device.channels)
    try:
        subset = find_canonical(
            service.plan, service.stand, require_turning=needs_turning, source=service.path
        )
    except StrapcalError as missing:
        return missing
    rates = data.realised_rate or None
    formula = canonical_calibration(
        service.device, service.stand, subset, data.means, rates, source=service.path
    )
    higher = higher_degree_parts(service, data, fits, subset, t_ref)
    means = {**data.means, **corrected_means(service, data.means, higher)}
    result = canonical_calibration(
        service.device, service.stand, subset, means, rates, source=service.path
    )
    # With a logged angle the formulas divide by the rate it shows (`rates`).
    errors = canonical_errors(
        service.device,
        rate_immune(service).stand,
        subset,
        result,
        position_mean_sigmas(
            service,
            curve,
            subset,
            {f.channel: f.position_bias for f in fits},
            {f.channel: (f.quantisation, f.correlation_samples) for f in fits},
            {f.channel: f.offset_shares for f in fits if f.offset_shares is not None},
        ),
        angle_errors=service.stand.error_model,  # type: ignore[arg-type]
        rates_used=rates,
    )
    sigma = correction_sigma(service, subset, result, higher)
    stand = joint_stand(service, data, fits, subset, result, higher, rates)
    temperature: dict[str, np.ndarray] = {}
    if service.stand.temperature_accuracy.sigma > 0.0:  # else exact: no part
        sens = temperature_sensitivities(service, data, fits, subset, result, higher)
        temperature = temperature_sigma(service, sens)
    return result, errors, Correction(formula, higher, sigma, stand, temperature)


def _near_nominal(channel: Channel, name: str, value: float) -> float:
    """Axis angles beside their nominal (240°, not −120°), as the regression's are."""
    if name.startswith("alpha") and math.isfinite(value):
        nominal = channel.alpha_x if name == "alpha_x" else channel.alpha_z
        return nominal + angle_deviation(value, nominal)
    return float(value)


def canonical_section(
    service: ServiceFile,
    result: CanonicalResult,
    errors: CanonicalErrors,
    correction: Correction | None = None,
) -> R.Canonical:
    """The results-file form of the canonical method: the corrected values
    (strapcal.analysis.canonical.correction) with σ_total = noise ⊕ stand ⊕
    u(correction) (GUM 5.1.2) and, where a correction was made, the strict formulas'
    value on the raw means beside them; the linear-model checks on the raw means."""
    channels = []
    plain = result if correction is None else correction.formula
    for ch, err, raw in zip(result.channels, errors.channels, plain.channels):
        channel = service.device.channel(ch.channel)
        units = parameter_units(channel.kind)
        corrected = correction is not None and ch.channel in correction.higher
        u = correction.sigma.get(ch.channel, {}) if correction is not None else {}
        joint = correction.stand.get(ch.channel) if correction is not None else None
        u_t = correction.temperature.get(ch.channel) if correction is not None else None
        params = []
        for j, p in enumerate(err.physical):
            if joint is not None:  # the stand part of a corrected value, taken jointly
                by_stand = tuple(float(v) for v in joint[j])
                p = dataclasses.replace(
                    p,
                    sigma_stand=float(np.sqrt(np.sum(joint[j] ** 2))),
                    sigma_by_stand=dict(zip(R.STAND_PARAMETERS, by_stand)),
                )
                p = dataclasses.replace(
                    p, sigma_total=float(np.hypot(p.sigma_noise, p.sigma_stand))
                )
            uc, cross = u.get(p.name, (0.0, 0.0))
            uc, cross = (uc, cross) if math.isfinite(uc) and math.isfinite(cross) else (0, 0)
            formula = _near_nominal(channel, p.name, raw.physical[p.name])
            # GUM 5.2.2: the correction shares the means' noise (`cross`); the noise of
            # the corrected value is one part, so noise ⊕ stand (⊕ T) is the printed σ.
            noise = math.sqrt(max(p.sigma_noise**2 + uc**2 + cross, 0.0))
            # the temperature-reading error's part, its own (GUM 5.1.2): None where none
            temp = None if u_t is None or not math.isfinite(u_t[j]) else float(u_t[j])
            combined = math.hypot(noise, p.sigma_stand, *(() if temp is None else (temp,)))
            params.append(
                R.CanonicalParameter(
                    p.name,
                    _near_nominal(channel, p.name, p.value),
                    float(p.sigma_noise),
                    float(p.sigma_stand),
                    float(combined if corrected else p.sigma_total),
                    units.get(p.name, ""),
                    tuple(float(p.sigma_by_stand[n]) for n in R.STAND_PARAMETERS),
                    float(uc),
                    formula if corrected else None,
                    noise if corrected else None,
                    temp if corrected else None,
                )
            )
        channels.append(R.CanonicalChannel(ch.channel, tuple(map(float, ch.k_row)), tuple(params)))
    usage = []
    for kind, text in sorted(result.used.items()):
        used, _, total = text.partition(" of ")
        usage.append(R.CanonicalUsage(cast(ChannelKind, kind), int(used), int(total), ()))
    checks = tuple(
        R.CanonicalCheck(name, ch.channel, float(v), "reading units")
        for ch in plain.channels
        for name, v in sorted(ch.checks.items())
    )
    names = R.CHANNEL_PARAMETERS
    table = tuple(
        R.NormalisedError(cid, names[j], float(v) if math.isfinite(v) else 0.0)
        for cid, row in errors.table
        for j, v in enumerate(row)
    )
    return R.Canonical(tuple(channels), tuple(usage), checks, table)
