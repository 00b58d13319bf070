"""The fuzz suite's judge: a damaged run recalibrated by the real estimator and held
against the shipped (clean) results file.

A full `calibrate` per case costs seconds (the combined uncertainty alone, 3-9 s);
the printed *values* do not depend on that step (it changes covariances and flags
only). So a case is recalibrated through the normal equations: the clean run is
collected once, the damaged positions' moments (read and collected by the real
readers and `collect`) replace theirs, and `fit_channels` (cross-validated degree,
eq. 18), the physical view (`channel_fit`) and the canonical method
(`run_canonical`, `canonical_section`) run on the spliced statistics. With nothing
damaged this reproduces the shipped results file to the last digits
(`test_fuzz_raw.test_the_fast_refit_is_the_real_estimator`).

The σ a case is judged by is the shipped file's printed σ (the combined standard
uncertainty the clean data support): a damage cannot hide behind a σ it inflated.
"""

from __future__ import annotations

import copy
import dataclasses
from dataclasses import dataclass
from functools import cache

import numpy as np
from fuzzkit import EXAMPLES
from strapcal import results as R
from strapcal.analysis.sections import canonical_section, noise_curve, run_canonical
from strapcal.errors import StrapcalError
from strapcal.fit.accumulate import Accumulator
from strapcal.fit.assemble import channel_fit
from strapcal.fit.channels import ChannelSpec, fit_channels, specs_from_service
from strapcal.fit.collect import Collected, collect
from strapcal.fit.moments import PositionStats
from strapcal.fit.plausibility import check_plausible
from strapcal.fit.tick_steps import with_tick_steps
from strapcal.readers import read_data
from strapcal.results.read import load_results
from strapcal.service import ServiceFile
from strapcal.service.loader import load_service_file

LIMIT = 5.0  # printed σ


@dataclass(frozen=True)
class Reference:
    """One example's clean run: its service file, the collected statistics of every
    position and the shipped results file (printed values and σ)."""

    service: ServiceFile
    specs: list[ChannelSpec]
    data: Collected
    results: R.Results


@dataclass(frozen=True)
class Refit:
    """What a recalibration prints: the regression fits and the canonical section."""

    fits: tuple[R.ChannelFit, ...]
    canonical: R.Canonical | None


@cache
def reference(example: str) -> Reference:
    """The clean reference of `example` (shipped data and results file)."""
    sf = load_service_file(str(EXAMPLES / example / "service.xml"))
    specs = specs_from_service(sf)
    data = collect(sf, read_data(sf, EXAMPLES / example / "data"), specs, quiet=True)
    return Reference(sf, specs, data, load_results(EXAMPLES / example / "results.xml"))


def _rescaled(part: PositionStats, ratio: np.ndarray) -> PositionStats:
    """`part` with its feature columns multiplied by `ratio` (powers of two: exact),
    the readings' columns kept: z̃' = D·z̃, M2' = D·M2·D."""
    d = np.concatenate([ratio, np.ones(part.mean.size - ratio.size)])
    return dataclasses.replace(part, mean=part.mean * d, M2=part.M2 * np.outer(d, d))


def splice(ref: Reference, damaged: Collected) -> Collected:
    """The clean run with the positions of `damaged` (collected alone, by the real
    readers and `collect`) in place of its own: moments rescaled to the clean run's
    input scale, means, inputs, series, rates, temperatures and quality replaced."""
    clean_acc, sub_acc = ref.data.accumulator, damaged.accumulator
    assert sub_acc.features == clean_acc.features
    ratio = sub_acc.feature_scale / clean_acc.feature_scale
    acc: Accumulator = copy.copy(clean_acc)
    acc._parts = dict(clean_acc._parts)  # the positions' moments, plan order kept
    for name in sub_acc.positions:
        acc._parts[name] = _rescaled(sub_acc.position(name), ratio)
    names = set(damaged.means)

    def merged(clean: dict, new: dict) -> dict:
        return {k: v for k, v in clean.items() if k not in names} | new

    quality = [
        damaged.quality[[q.position for q in damaged.quality].index(q.position)]
        if q.position in names
        else q
        for q in ref.data.quality
    ]
    return dataclasses.replace(
        ref.data,
        accumulator=acc,
        quality=quality,
        means=merged(ref.data.means, damaged.means),
        static_series=merged(ref.data.static_series, damaged.static_series),
        realised_rate=merged(ref.data.realised_rate, damaged.realised_rate),
        mean_temperature=merged(ref.data.mean_temperature, damaged.mean_temperature),
        mean_inputs=merged(ref.data.mean_inputs, damaged.mean_inputs),
    )


def recalibrate(ref: Reference, data: Collected) -> Refit:
    """The printed values of a run on `data`: `calibrate`'s plausibility checks, fit,
    physical view and canonical method (the combined σ, which changes no value, is
    left out). StrapcalError where `calibrate` would refuse the data."""
    sf = ref.service
    # What `calibrate` checks on the whole run before its fit (the subset had too
    # few static positions for the Earth-rate check).
    check_plausible(sf, data.means, data.mean_inputs, {q.position: q.source for q in data.quality})
    static = [p.name for p in sf.plan.positions if p.kind == "static"]
    specs = with_tick_steps(ref.specs, data)
    fits = fit_channels(data.accumulator, specs, sf.model.cv_folds, sf.path, static)
    chans = tuple(channel_fit(sf.device.channel(f.channel), f) for f in fits)
    canonical = run_canonical(sf, data, noise_curve(sf, data), fits)
    section = None if isinstance(canonical, StrapcalError) else canonical_section(sf, *canonical)
    return Refit(chans, section)


def deviations(ref: Reference, refit: Refit) -> dict[str, float]:
    """|value − clean value| / clean printed σ of every printed parameter:
    "G1 beta" (regression), "canonical G1 beta"; a NaN value counts as infinite."""
    out: dict[str, float] = {}
    clean = {f.channel: f for f in ref.results.fits}
    for fit in refit.fits:
        for p in fit.parameters:
            q = clean[fit.channel].parameter(p.name)
            out[f"{fit.channel} {p.name}"] = _z(p.value, q.value, q.sigma)
    if ref.results.canonical is not None:
        assert refit.canonical is not None, "the clean run has a canonical section"
        shipped = {
            c.channel: {p.name: p for p in c.parameters} for c in ref.results.canonical.channels
        }
        for ch in refit.canonical.channels:
            for p in ch.parameters:
                q = shipped[ch.channel][p.name]
                out[f"canonical {ch.channel} {p.name}"] = _z(p.value, q.value, q.sigma_total)
    return out


def _z(value: float, clean: float, sigma: float) -> float:
    if not np.isfinite(value):
        return float("inf")
    # A parameter held fixed prints σ 0: then any change beyond rounding counts.
    return abs(value - clean) / max(sigma, 1e-12 * max(abs(clean), 1e-300))
