"""The regression calibration of every channel: N = K·φ(R) + δN (eq. 5, 18).

One streaming pass fills an `Accumulator` with the union of all channels'
features; each channel then gets its degree (cross-validation, or the service
file's), its K row with covariance σ²(XᵀX)⁻¹, its noise estimate from first
differences, and a per-position residual summary with outlier flags.
"""

from __future__ import annotations

import math
from collections.abc import Collection, Iterable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from strapcal.errors import StrapcalError
from strapcal.fit.accumulate import Accumulator
from strapcal.fit.bias_process import bias_weights, position_bias_covariance, position_variances
from strapcal.fit.crossval import DegreeScore, choose_degree, cross_validate, raised_degree
from strapcal.fit.fixed_terms import subtract_fixed, with_fixed
from strapcal.fit.moments import NormalStats
from strapcal.fit.position_flags import PositionResidual, flag_positions, noise_sigma
from strapcal.fit.solve import solve_channel
from strapcal.service import ServiceFile
from strapcal.service.features import Feature, feature_set, parse_feature

Chunk = tuple[str, np.ndarray, np.ndarray]  # (position name, R (n, 7|8), N (n, C))


@dataclass(frozen=True)
class ChannelSpec:
    """What to fit for one channel (the service file's ChannelModel, resolved).

    `degree` None: choose 1..`max_degree` by cross-validation. `nonlinear` / `terms`
    as in `features.feature_set`. `residual_flag_sigma` is k of the position flags.
    """

    channel: str
    kind: str
    degree: int | None = None
    max_degree: int = 3
    nonlinear: tuple[str, ...] = ()
    terms: tuple[str, ...] | None = None
    residual_flag_sigma: float = 5.0
    with_temperature: bool = False
    position_bias: float = 0.0  # σ of a bias constant within a position, reading units
    resolution: float = 0.0  # Δ, one step of the reading (reading units; 0: unquantised)
    drop: tuple[str, ...] = ()  # features left out (ChannelModel.drop)
    # The part of the first-difference variance the rounding itself makes (reading
    # units²): a tick-ratio channel's time-tick jitter moves its rounding error from
    # sample to sample, but among a few values only, so it does not dither it away.
    rounding_variance: float = 0.0
    # (feature, value) held at value, reading units per SI feature unit (ChannelModel.fixed)
    fixed: tuple[tuple[str, float], ...] = ()
    # τ_c·f_s of the bias instability (samples; inf: constant within a position)
    correlation_samples: float = math.inf

    def features(self, degree: int) -> tuple[Feature, ...]:
        """The channel's K-row features at `degree`: its fixed terms at every degree
        (their contribution is known), after the features of that degree."""
        feats = feature_set(degree, self.nonlinear, self.terms, self.with_temperature, self.drop)
        held = [parse_feature(n) for n, _ in self.fixed]
        return feats + tuple(f for f in held if f not in feats)

    def estimated(self, degree: int) -> tuple[Feature, ...]:
        """The features the fit estimates at `degree`: `features` less the fixed ones."""
        held = {parse_feature(n) for n, _ in self.fixed}
        return tuple(f for f in self.features(degree) if f not in held)

    def degrees(self) -> range:
        """The degrees cross-validation scores: 1..max_degree (and a fixed degree)."""
        return range(1, max(self.max_degree, self.degree or 0) + 1)


@dataclass(frozen=True)
class ChannelFit:
    """The regression result of one channel.

    `coefficients[j]`: reading units per SI unit of feature `features[j]`;
    `covariance`: their covariance σ²(XᵀX)⁻¹ plus, where the service file gives a
    bias instability, `correlated_covariance` (`position_bias_covariance`);
    `sigma`: residual std per sample
    √(RSS/dof); `noise_sigma`: white-noise std per sample from first differences,
    √(Σ(ΔN)²/(2·Σ(n−1))) (reading units); `degree_source` is "service file",
    "cross-validation" or "lowest identifiable".
    """

    channel: str
    kind: str
    degree: int
    degree_source: str
    features: tuple[str, ...]
    coefficients: np.ndarray
    covariance: np.ndarray
    sigma: float
    noise_sigma: float
    condition_number: float
    rank: int
    n_samples: int
    dof: int
    degree_table: tuple[DegreeScore, ...]
    positions: tuple[PositionResidual, ...]
    flagged: tuple[str, ...]
    # the part of `covariance` from position-constant bias (`position_bias_covariance`)
    correlated_covariance: np.ndarray | None = None
    # the white-noise part σ_w²(XᵀX)⁻¹ of `covariance`, σ_w from first differences
    # (after the joint stand fit, strapcal.analysis.nuisance: that fit's white-noise part)
    noise_covariance: np.ndarray | None = None
    # σ of the offset in `correlated_covariance` (reading units): bias instability ⊕ Δ/√12
    position_bias: float = 0.0
    quantisation: float = 0.0  # the quantisation part of `position_bias`
    inverse: np.ndarray | None = None  # (XᵀX)⁻¹, SI feature units
    fixed: tuple[str, ...] = ()  # features held at a given value (σ 0, not estimated)
    # the temperature-reading error's part of `covariance` (None: none; stand_covariance)
    temperature_covariance: np.ndarray | None = None
    # the sample clock's part of `covariance` and its ν (None: no clock, or the joint
    # stand fit's covariance, where it is not separated; strapcal.analysis.stand_covariance)
    clock_part: tuple[np.ndarray, float] | None = None
    # ν of the white-noise and offset parts (strapcal.analysis.dof; inf: Type B);
    # `bias_dof` that of `position_bias`, the statics' figure
    noise_dof: float = float("inf")
    bias_dof: float = float("inf")
    # where each length group of positions carries its own offset variance
    # (strapcal.analysis.bias_length): `correlated_covariance` split by group, each
    # part with its ν (inf where the datasheet floor is used); None: one offset σ
    bias_parts: tuple[tuple[np.ndarray, float], ...] | None = None
    # …and per accumulator position (name) the variance of its mean offset those
    # groups give it (reading units², bias ⊕ quantisation) with that group's ν
    offset_shares: Mapping[str, tuple[float, float]] | None = None
    # τ_c·f_s the bias weights used (samples, strapcal.fit.bias_process; inf: w = 1)
    correlation_samples: float = math.inf


def uses_temperature(service: ServiceFile) -> bool:
    """Whether the run's input vectors carry T: a temperature channel, or a model
    that names T among its nonlinear inputs or terms."""
    if any(ch.kind == "temperature" for ch in service.device.channels):
        return True
    return any(
        "T" in cm.nonlinear or any("T" in t for t in (cm.terms or ()))
        for cm in service.model.channels
    )


def specs_from_service(
    service: ServiceFile, with_temperature: bool | None = None
) -> list[ChannelSpec]:
    """One ChannelSpec per device channel, in device order (the columns of N).
    `with_temperature` None: as `uses_temperature` says."""
    if with_temperature is None:
        with_temperature = uses_temperature(service)
    out = []
    for ch in service.device.channels:
        cm = service.model.for_channel(ch.id)
        # The datasheet's bias instability: over a dwell short of its correlation
        # time it is an offset that stays put within a position.
        out.append(
            ChannelSpec(
                ch.id,
                ch.kind,
                cm.degree,
                cm.max_degree,
                cm.nonlinear,
                cm.terms,
                service.model.residual_flag_sigma,
                with_temperature,
                ch.bias_instability / abs(ch.scale),
                1.0 if ch.reading == "lsb" else 0.0,
                cm.drop,
                fixed=cm.fixed,
                correlation_samples=ch.bias_correlation_time * service.interface.sample_rate,
            )
        )
    return out


def union_features(specs: Sequence[ChannelSpec]) -> tuple[Feature, ...]:
    """Every feature any channel uses at any degree it may be fitted at."""
    seen: dict[Feature, None] = {}
    for spec in specs:
        for d in spec.degrees():
            for f in spec.features(d):
                seen.setdefault(f, None)
    return tuple(sorted(seen, key=lambda f: f.degree))


def fit_stream(
    chunks: Iterable[Chunk],
    specs: Sequence[ChannelSpec],
    cv_folds: int = 0,
    input_scale: Sequence[float] | None = None,
    source: str = "",
) -> list[ChannelFit]:
    """Accumulate `chunks` (position, R SI, N reading units) and fit every channel."""
    acc = Accumulator(union_features(specs), len(specs), input_scale)
    for position, R, N in chunks:
        acc.add(position, R, N)
    return fit_channels(acc, specs, cv_folds, source)


def fit_channels(
    acc: Accumulator,
    specs: Sequence[ChannelSpec],
    cv_folds: int = 0,
    source: str = "",
    static: Collection[str] = (),
) -> list[ChannelFit]:
    """Fit each channel (specs in the column order of N) from the accumulator.
    `source` (the service file) names the file in error messages; the white noise
    comes from the `static` positions' first differences where there are any."""
    if len(specs) != acc.n_channels:
        raise ValueError(f"{len(specs)} channel specs for {acc.n_channels} channels")
    if acc.n_samples == 0:
        raise StrapcalError(source, "", "no samples to fit")
    # Fixed terms leave the readings first (strapcal.fit.fixed_terms).
    held = subtract_fixed(acc, specs)
    candidates = {i: {d: s.estimated(d) for d in s.degrees()} for i, s in enumerate(specs)}
    total = held.stats()
    table = cross_validate(held, candidates, cv_folds, source, total)
    static = frozenset(static)
    return [
        with_fixed(_fit_one(held, total, i, spec, table[i], source, static), spec)
        for i, spec in enumerate(specs)
    ]


def _pick_degree(
    spec: ChannelSpec, scores: list[DegreeScore], source: str, where: str
) -> tuple[int, str]:
    if spec.degree is not None:
        return spec.degree, "service file"
    chosen = choose_degree(scores)
    if chosen is not None:
        return raised_degree(scores, chosen)[0], "cross-validation"
    # Every degree fails some fold: fall back to the lowest one all data determine.
    solvable = [s.degree for s in scores if np.isfinite(s.rms_in_sample)]
    if solvable:
        return min(solvable), "lowest identifiable"
    raise StrapcalError(source, where, scores[0].note)


def _fit_one(
    acc: Accumulator,
    total: NormalStats,
    index: int,
    spec: ChannelSpec,
    scores: list[DegreeScore],
    source: str,
    static: frozenset[str] = frozenset(),
) -> ChannelFit:
    where = f"channel {spec.channel}"
    degree, how = _pick_degree(spec, scores, source, where)
    feats = spec.estimated(degree)
    cols = acc.columns(feats)
    res = solve_channel(total, cols, feats, index, source, where)  # Eq. 18
    noise = noise_sigma(acc, index, static)
    # The noise comes from the data (first differences), never from the misfit: the
    # residual also holds stand errors and model error, which are counted apart.
    # Without any pair of samples only the residual is left to stand for it.
    white = noise if np.isfinite(noise) else float(np.sqrt(res.sigma2))
    assert res.inverse is not None
    q = quantisation_offset(
        spec.resolution, float(np.sqrt(max(white**2 - spec.rounding_variance, 0)))
    )
    b = float(np.hypot(spec.position_bias, q))
    rows = flag_positions(acc, cols, index, res, noise, spec.residual_flag_sigma)
    weights = bias_weights(acc, spec.correlation_samples)
    correlated = position_bias_covariance(
        acc, cols, res.inverse, b, position_variances(spec.position_bias, q, weights)
    )
    white_cov = white**2 * res.inverse
    return ChannelFit(
        spec.channel,
        spec.kind,
        degree,
        how,
        tuple(f.name for f in feats),
        res.coefficients,
        white_cov + correlated,
        float(np.sqrt(res.sigma2)),
        noise,
        res.condition_number,
        res.rank,
        res.n_samples,
        res.dof,
        tuple(scores),
        rows,
        tuple(r.position for r in rows if r.flagged),
        correlated,
        white_cov,
        b,
        q,
        res.inverse,
        correlation_samples=spec.correlation_samples,
    )


def quantisation_offset(resolution: float, white: float) -> float:
    """σ of the offset a reading's rounding leaves in a position's mean (reading
    units): Δ/√12 when the noise σ_w is far below one step Δ (constant readings:
    the rounding error stays put over the dwell), fading as the noise dithers it,
    by the first Fourier term of the rounding error: ·exp(−2π²σ_w²/Δ²). Above
    σ_w ≈ Δ/2 the rounding is part of the white noise the first differences see."""
    if resolution <= 0.0:
        return 0.0
    return float(resolution / np.sqrt(12.0) * np.exp(-2.0 * np.pi**2 * (white / resolution) ** 2))
