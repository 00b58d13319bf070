"""One Monte Carlo run (strapcal.analysis.montecarlo): its context, seeds, stand-error
draw (the service file's stand-error model) and both methods' estimates with the σ
their results file prints."""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from strapcal import results as R
from strapcal.analysis.canonical.positions import CanonicalSubset, find_canonical
from strapcal.errors import StrapcalError
from strapcal.fit.assemble import linear_part
from strapcal.fit.channels import ChannelFit, ChannelSpec, specs_from_service
from strapcal.model.angle_views import deltas_from_paper
from strapcal.model.kinematics import StandErrors
from strapcal.model.physical import NAMES
from strapcal.readers import ServiceRawData
from strapcal.results import STAND_PARAMETERS
from strapcal.service import ServiceFile
from strapcal.service.stand_model import variance_split
from strapcal.simulate.inmemory import fit_in_memory, fixed_degree, simulated_raw
from strapcal.simulate.temperature_error import (
    draw_temperature_errors,
    temperature_seed,
    with_temperature_errors,
)
from strapcal.simulate.truth import Truth


@dataclass(frozen=True)
class Context:
    """What every run needs: the service file, the truth, the fixed-degree specs and
    the canonical subset (None: the plan has none, the canonical method is left out)."""

    service: ServiceFile
    truth: Truth
    specs: tuple[ChannelSpec, ...]
    subset: CanonicalSubset | None


@dataclass(frozen=True)
class RunEstimates:
    """One run's estimates and the σ its results file prints: method → channel →
    parameter values / 1σ (NAMES order; SI, β SI per reading unit and its σ relative;
    NaN where a method does not estimate the parameter); `t_ref` the header's
    temperature of the parameters."""

    values: dict[str, dict[str, np.ndarray]]
    sigmas: dict[str, dict[str, np.ndarray]]
    # the temperature (K) the results state the parameters at (None: no T feature)
    t_ref: float | None = None
    # the coverage factor k per parameter, method → channel → (P,) (NAMES order; NaN
    # where not estimated): U = k·σ as printed (strapcal.results.coverage)
    factors: dict[str, dict[str, np.ndarray]] | None = None


def run_seeds(seed: int, runs: int) -> list[tuple[int, np.random.SeedSequence]]:
    """Per run: the simulator's integer seed and the stand errors' seed sequence."""
    out = []
    for child in np.random.SeedSequence(seed).spawn(runs):
        sim, stand = child.spawn(2)
        out.append((int(sim.generate_state(1, np.uint32)[0]), stand))
    return out


def draw_stand_errors(
    service: ServiceFile, seq: int | np.random.SeedSequence
) -> tuple[StandErrors, dict[str, StandErrors]]:
    """One draw of the stand errors under the service file's stand-error model
    (strapcal.service.stand_model): the run's common offsets N(0, f_c·δs²) and each
    plan position's own N(0, f_i·δs²) (SI; rate relative)."""
    rng = np.random.default_rng(seq)
    acc, model = service.stand.accuracy, service.stand.error_model
    split = {n: variance_split(model, n) for n in STAND_PARAMETERS}
    z = rng.standard_normal((1 + len(service.plan.positions), len(STAND_PARAMETERS)))

    def errors(row: np.ndarray, part: int) -> StandErrors:
        return StandErrors(
            **{
                n: float(getattr(acc, n) * np.sqrt(split[n][part]) * row[j])
                for j, n in enumerate(STAND_PARAMETERS)
            }
        )

    common = errors(z[0], 0)
    own = {p.name: errors(z[1 + k], 1) for k, p in enumerate(service.plan.positions)}
    return common, own


def linear_row(fit: ChannelFit) -> tuple[np.ndarray, np.ndarray]:
    """The linear sub-row of a fit (CANONICAL_FEATURES order) and its covariance."""
    return linear_part(fit)


def printed(results: R.Results) -> tuple[dict[str, dict], dict[str, dict]]:
    """The values and the 1σ a results file prints, method → channel → (P,) in NAMES
    order (β's σ relative; NaN where the method has no such parameter)."""
    values: dict[str, dict] = {"regression": {}, "canonical": {}}
    sigmas: dict[str, dict] = {"regression": {}, "canonical": {}}
    for f in results.fits:
        if f.kind in NAMES:
            got = {p.name: (p.value, p.sigma) for p in f.parameters}
            values["regression"][f.channel], sigmas["regression"][f.channel] = _arrays(f.kind, got)
    fits = {f.channel: f for f in results.fits}
    for ch in results.canonical.channels if results.canonical else ():
        got = {p.name: (p.value, p.sigma_total) for p in ch.parameters}
        f = fits[ch.channel]
        if "alpha_x" in got and "alpha_z" in got:
            # The canonical method prints the paper's angles: compared in the view about
            # the nominal axis the regression prints (δ1, δ2); NaN where it has no α_X.
            (ax, sx), (az, sz) = got["alpha_x"], got["alpha_z"]
            nominal = (f.nominal_alpha_x, f.nominal_alpha_z)
            d, sd = deltas_from_paper(ax, az, nominal, (sx, sz))
            if sd is not None:
                got["delta_1"], got["delta_2"] = (d[0], sd[0]), (d[1], sd[1])
        values["canonical"][ch.channel], sigmas["canonical"][ch.channel] = _arrays(f.kind, got)
    return values, sigmas


def _arrays(kind: str, got: dict[str, tuple[float, float]]) -> tuple[np.ndarray, np.ndarray]:
    v = np.array([got.get(n, (np.nan, np.nan))[0] for n in NAMES[kind]], dtype=float)
    s = np.array([got.get(n, (np.nan, np.nan))[1] for n in NAMES[kind]], dtype=float)
    b = NAMES[kind].index("beta")
    s[b] /= abs(v[b])
    return v, s


def one_run(ctx: Context, seeds: tuple[int, np.random.SeedSequence]) -> RunEstimates:
    """Simulate one run and calibrate it as `strapcal calibrate` does (both methods):
    the estimates and the σ its results file would print."""
    sim_seed, stand_seq = seeds
    raw = simulated_raw(ctx.service, drawn_truth(ctx.service, ctx.truth, stand_seq), sim_seed)
    return calibrated(ctx, raw)


def drawn_truth(service: ServiceFile, truth: Truth, seq: np.random.SeedSequence) -> Truth:
    """`truth` with one run's draw of every error the service file states an accuracy
    for: the stand errors (`draw_stand_errors`), the temperature-reading error and the
    time base's (each from a stream of its own beside `seq`, none drawn at 0)."""
    common, own = draw_stand_errors(service, seq)
    truth = dataclasses.replace(truth, stand=common, position_stand=own)
    truth = with_temperature_errors(truth, draw_temperature_errors(service, temperature_seed(seq)))
    acc = service.stand.time_base_accuracy
    if acc > 0.0:  # one clock for the run (GUM: a common Type B error)
        tb_seq = np.random.SeedSequence(seq.entropy, spawn_key=(*seq.spawn_key, 9_002))
        z = float(np.random.default_rng(tb_seq).standard_normal())
        truth = dataclasses.replace(truth, time_base_error=acc * z)
    return truth


def calibrated(ctx: Context, raw: ServiceRawData) -> RunEstimates:
    """Calibrate the simulated `raw` data as `strapcal calibrate` does (both methods,
    no budget): the estimates and the σ its results file would print."""
    from strapcal.analysis.pipeline import calibrate

    results = calibrate(ctx.service, raw, True, [], ctx.specs, with_budget=False)
    values, sigmas = printed(results)
    if ctx.subset is None:
        values["canonical"], sigmas["canonical"] = {}, {}
    ref = results.header.parameters_temperature
    factors: dict[str, dict[str, np.ndarray]] = {"regression": {}, "canonical": {}}
    for f in results.fits:
        if f.kind in NAMES:
            got = {p.name: p.coverage_factor for p in f.parameters}
            factors["regression"][f.channel] = np.array([got.get(n, np.nan) for n in NAMES[f.kind]])
    kinds = {f.channel: f.kind for f in results.fits}
    for ch in results.canonical.channels if results.canonical and ctx.subset else ():
        got = {p.name: p.coverage_factor for p in ch.parameters}
        # δ1, δ2 come from (α_X, α_Z) (`printed`): the larger of their k
        both = max(got.get("alpha_x", 2.0), got.get("alpha_z", 2.0))
        got |= {"delta_1": both, "delta_2": both}
        factors["canonical"][ch.channel] = np.array(
            [got.get(n, np.nan) for n in NAMES[kinds[ch.channel]]]
        )
    return RunEstimates(values, sigmas, None if ref is None else ref.value, factors)


def make_context(
    service: ServiceFile, truth: Truth, specs: Sequence[ChannelSpec] | None = None
) -> tuple[Context, tuple[str, ...]]:
    """The runs' context: each channel's degree fixed (as given, else as a noisy
    calibration on the nominal stand chooses by cross-validation) and the canonical
    subset; notes say what is left out and why."""
    base = list(specs) if specs is not None else specs_from_service(service)
    if all(s.degree is not None for s in base):
        degrees = [int(s.degree) for s in base]  # type: ignore[arg-type]
    else:
        probe = fit_in_memory(
            service, truth, run_seeds(0, 1)[0][0], stand_errors=StandErrors(), specs=base
        )
        degrees = [f.degree for f in probe.fits]
    needs_turning = any(c.kind == "gyro" for c in service.device.channels)
    try:
        subset: CanonicalSubset | None = find_canonical(
            service.plan, service.stand, require_turning=needs_turning, source=service.path
        )
        notes: tuple[str, ...] = ()
    except StrapcalError as exc:
        subset, notes = None, (f"canonical method left out: {exc.reason}",)
    return Context(service, truth, tuple(fixed_degree(base, degrees)), subset), notes
