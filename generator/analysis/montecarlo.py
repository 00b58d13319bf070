"""Monte Carlo check of the predicted errors (SPEC §6): many simulated calibrations.

Each run simulates the whole plan from the truth with the truth's noise and with
stand errors drawn from the service file's `StandAccuracy` (1σ normal, one draw
per run, common to all positions), then calibrates it both ways on the same
samples: the regression (`strapcal.simulate.inmemory.fit_in_memory`, physical view of the
linear part of K) and the canonical strict formulas on the run's position means
and realised rates. Per channel × parameter the spread of the estimates over the
runs is set against the σ one calibration predicts:

* regression: σ_noise from the LS covariance (delta method) ⊕ σ_stand propagated
  through the estimator (`strapcal.analysis.regression_errors`);
* canonical: σ_total of `strapcal.analysis.canonical.errors` (eq. 16), with the table-angle
  errors "common", as they are drawn here.

The prediction is the one run 0 reports (a calibration reports its own σ, so run 0
stands for "the σ the tool would print"). The degree of each channel is fixed
for all runs at the degree run 0 chose, so every run estimates the same model.

Runs are independent: run k takes its seeds from `SeedSequence(seed).spawn(runs)[k]`,
so the report does not depend on how many processes share the work.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from typing import Any

import numpy as np
from strapcal.analysis.canonical.positions import CanonicalSubset, find_canonical
from strapcal.errors import StrapcalError
from strapcal.fit.channels import ChannelFit, ChannelSpec, specs_from_service
from strapcal.model.kinematics import StandErrors
from strapcal.model.physical import NAMES, angle_deviation, physical_view
from strapcal.progress import Progress
from strapcal.results import CANONICAL_FEATURES, STAND_PARAMETERS
from strapcal.service import ServiceFile
from strapcal.simulate.forward import TrueChannel
from strapcal.simulate.inmemory import InMemoryRun, fit_in_memory, fixed_degree
from strapcal.simulate.truth import Truth

METHODS: tuple[str, ...] = ("regression", "canonical")
_ANGLES = ("alpha_x", "alpha_z")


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
    """One run's estimates: method → channel → parameter values (NAMES order; SI,
    β SI per reading unit; NaN where a method does not estimate the parameter)."""

    values: dict[str, dict[str, np.ndarray]]


@dataclass(frozen=True)
class ParameterSpread:
    """One method × channel × parameter over the runs. `truth` the true value;
    `mean_error`, `rms_error`, `empirical` (std of the estimates, ddof 1) and
    `predicted` (1σ) in `unit` — β relative (per unit β), angles rad; `ratio` =
    empirical / predicted."""

    method: str
    channel: str
    parameter: str
    unit: str
    truth: float
    mean_error: float
    rms_error: float
    empirical: float
    predicted: float
    ratio: float


@dataclass(frozen=True)
class MonteCarloReport:
    """The Monte Carlo result: `rows` in method, channel, parameter order; `errors`
    method → channel → (runs, P) estimate − truth (β relative, angles wrapped);
    `degrees` channel → the fixed degree; `notes` anything the table should say."""

    runs: int
    seed: int
    rows: tuple[ParameterSpread, ...]
    errors: dict[str, dict[str, np.ndarray]]
    degrees: dict[str, int]
    notes: tuple[str, ...]


def run_seeds(seed: int, runs: int) -> list[tuple[int, np.random.SeedSequence]]:
    """Per run: the simulator's integer seed and the stand errors' seed sequence."""
    out = []
    for child in np.random.SeedSequence(seed).spawn(runs):
        sim, stand = child.spawn(2)
        out.append((int(sim.generate_state(1, np.uint32)[0]), stand))
    return out


def draw_stand_errors(service: ServiceFile, seq: np.random.SeedSequence) -> StandErrors:
    """One draw of every stand error, N(0, accuracy²) (SI; rate relative)."""
    rng = np.random.default_rng(seq)
    acc = service.stand.accuracy
    return StandErrors(
        **{n: float(getattr(acc, n) * rng.standard_normal()) for n in STAND_PARAMETERS}
    )


def linear_row(fit: ChannelFit) -> tuple[np.ndarray, np.ndarray]:
    """The linear sub-row of a fit (CANONICAL_FEATURES order) and its covariance."""
    idx = [fit.features.index(n) for n in CANONICAL_FEATURES]
    return fit.coefficients[idx], fit.covariance[np.ix_(idx, idx)]


def regression_values(service: ServiceFile, fits: Sequence[ChannelFit]) -> dict[str, np.ndarray]:
    """The physical view of each accelerometer / gyro fit's linear part (NAMES order)."""
    out = {}
    for f in fits:
        if f.kind in NAMES:
            out[f.channel] = np.array(
                physical_view(f.kind, linear_row(f)[0], channel=f.channel).values
            )
    return out


def canonical_values(ctx: Context, run: InMemoryRun) -> dict[str, np.ndarray]:
    """The canonical estimates of the run, in NAMES order (cross terms NaN for
    accelerometers: the canonical model has none)."""
    from strapcal.analysis.canonical.method import canonical_calibration

    if ctx.subset is None:
        return {}
    service = ctx.service
    result = canonical_calibration(
        service.device,
        service.stand,
        ctx.subset,
        run.means,
        run.realised_rate or None,
        source=service.path,
    )
    out = {}
    for ch in result.channels:
        names = NAMES[ch.kind]
        out[ch.channel] = np.array([ch.physical.get(n, np.nan) for n in names])
    return out


def one_run(
    ctx: Context, seeds: tuple[int, np.random.SeedSequence]
) -> tuple[RunEstimates, InMemoryRun]:
    """Simulate and calibrate one run (both methods)."""
    sim_seed, stand_seq = seeds
    errors = draw_stand_errors(ctx.service, stand_seq)
    run = fit_in_memory(ctx.service, ctx.truth, sim_seed, stand_errors=errors, specs=ctx.specs)
    values = {
        "regression": regression_values(ctx.service, run.fits),
        "canonical": canonical_values(ctx, run),
    }
    return RunEstimates(values), run


_WORKER: dict[str, Any] = {}


def _init_worker(ctx: Any, task: Callable[[Any, Any], Any]) -> None:
    _WORKER["ctx"], _WORKER["task"] = ctx, task


def _call(item: Any) -> Any:
    return _WORKER["task"](_WORKER["ctx"], item)


def parallel_map(
    task: Callable[[Any, Any], Any],
    ctx: Any,
    items: Sequence[Any],
    jobs: int | None = None,
    label: str = "monte carlo",
    quiet: bool = True,
) -> Iterator[Any]:
    """`task(ctx, item)` for each item, in item order, over `jobs` processes (default
    os.cpu_count(); 1: in this process). `task` must be a module-level function.
    `ctx` is sent once per process, not once per item."""
    jobs = max(1, jobs or os.cpu_count() or 1)
    bar = Progress(label, len(items), quiet)
    if jobs == 1 or len(items) <= 1:
        for item in items:
            yield task(ctx, item)
            bar.step()
        return
    chunk = max(1, len(items) // (4 * jobs))
    with ProcessPoolExecutor(jobs, initializer=_init_worker, initargs=(ctx, task)) as pool:
        for out in pool.map(_call, items, chunksize=chunk):
            yield out
            bar.step()


def _estimates_only(ctx: Context, seeds: tuple[int, np.random.SeedSequence]) -> RunEstimates:
    return one_run(ctx, seeds)[0]


def true_values(kind: str, t: TrueChannel) -> np.ndarray:
    """The truth's physical parameters in NAMES[kind] order (SI)."""
    cross = t.rate_cross if kind == "accelerometer" else (t.tau, t.rho, t.epsilon)
    return np.array([t.mu, t.beta, t.alpha_x, t.alpha_z, *cross])


def relative_errors(kind: str, values: np.ndarray, truth: np.ndarray) -> np.ndarray:
    """estimate − truth per parameter (runs, P): β relative, angles wrapped to ±π."""
    err = np.asarray(values, dtype=float) - truth
    names = NAMES[kind]
    err[..., names.index("beta")] /= abs(truth[names.index("beta")])
    for a in _ANGLES:
        k = names.index(a)
        err[..., k] = [angle_deviation(v, truth[k]) for v in np.atleast_1d(values[..., k])]
    return err


Prediction = dict[str, dict[str, tuple[np.ndarray, tuple[str, ...]]]]


def regression_prediction(
    service: ServiceFile, fits: Sequence[ChannelFit]
) -> dict[str, tuple[np.ndarray, tuple[str, ...]]]:
    """channel → (σ per parameter (NAMES order; β relative), units): σ_noise of the
    LS covariance ⊕ σ_stand at the stand's accuracy (strapcal.analysis.regression_errors).

    The covariance is taken at the first-difference noise σ (`noise_sigma`), not at
    the residual σ: a stand error the nominal model cannot absorb leaves a misfit in
    the residuals (a 1e-4 rad ψM error makes bib's gyro residual 20× its noise), and
    counting it as noise would predict it a second time, besides σ_stand."""
    from strapcal.analysis.regression_errors import channel_errors, plan_design

    design = plan_design(service)
    out = {}
    for f in fits:
        if f.kind not in NAMES:
            continue
        noise = f.noise_sigma / f.sigma if np.isfinite(f.noise_sigma) and f.sigma > 0 else 1.0
        corr = f.correlated_covariance if f.correlated_covariance is not None else 0.0
        ce = channel_errors(
            service,
            design,
            f.channel,
            f.features,
            f.coefficients,
            (f.covariance - corr) * noise**2 + corr,
            f.sigma,
        )
        out[f.channel] = (
            np.hypot(ce.sigma_noise, ce.sigma_stand(service.stand.accuracy)),
            ce.units,
        )
    return out


def canonical_prediction(ctx: Context, run: InMemoryRun) -> dict[str, np.ndarray]:
    """channel → σ_total of the canonical parameters (NAMES order; β relative; NaN for
    an accelerometer's cross terms), with common table-angle errors as drawn here."""
    from strapcal.analysis.canonical.errors import canonical_errors
    from strapcal.analysis.canonical.method import canonical_calibration
    from strapcal.analysis.regression_errors import rate_immune
    from strapcal.analysis.sections import noise_curve, position_mean_sigmas

    if ctx.subset is None:
        return {}
    sf, rates = ctx.service, run.realised_rate or None
    result = canonical_calibration(
        sf.device, sf.stand, ctx.subset, run.means, rates, source=sf.path
    )
    errors = canonical_errors(
        sf.device,
        rate_immune(sf).stand,
        ctx.subset,
        result,
        position_mean_sigmas(sf, noise_curve(sf, run.collected), ctx.subset),
        angle_errors="common",
        rates_used=rates,
    )
    out = {}
    for ch in errors.channels:
        beta = abs(ch.parameter("beta").value)
        sig = {p.name: p.sigma_total / (beta if p.name == "beta" else 1.0) for p in ch.physical}
        out[ch.channel] = np.array([sig.get(n, np.nan) for n in NAMES[ch.kind]])
    return out


def run_montecarlo(
    service: ServiceFile,
    truth: Truth,
    runs: int,
    seed: int,
    jobs: int | None = None,
    *,
    quiet: bool = True,
    specs: Sequence[ChannelSpec] | None = None,
) -> MonteCarloReport:
    """`runs` simulated calibrations (module doc) over `jobs` processes (default
    os.cpu_count()). `specs` overrides the service file's model settings. The
    report does not depend on `jobs`. Raises StrapcalError for fewer than 2 runs or
    a plan the regression cannot fit."""
    if runs < 2:
        raise StrapcalError(service.path, "monte carlo", f"{runs} runs: need at least 2")
    ctx, notes = make_context(service, truth, specs)
    seeds = run_seeds(seed, runs)
    est0, run0 = one_run(ctx, seeds[0])
    reg = regression_prediction(service, run0.fits)
    predicted = {
        "regression": {c: v[0] for c, v in reg.items()},
        "canonical": canonical_prediction(ctx, run0),
    }
    units = {c: v[1] for c, v in reg.items()}
    rest = list(parallel_map(_estimates_only, ctx, seeds[1:], jobs, quiet=quiet))
    errors = _stack(ctx, [est0, *rest])
    rows = _rows(ctx, errors, predicted, units)
    degrees = {s.channel: int(s.degree or 0) for s in ctx.specs}
    return MonteCarloReport(runs, seed, rows, errors, degrees, notes)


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


def _stack(ctx: Context, estimates: list[RunEstimates]) -> dict[str, dict[str, np.ndarray]]:
    """method → channel → (runs, P) errors against the truth."""
    truths = {c.id: (c.kind, t) for c, t in zip(ctx.service.device.channels, ctx.truth.channels)}
    out: dict[str, dict[str, np.ndarray]] = {}
    for method in METHODS:
        out[method] = {}
        for cid in estimates[0].values[method]:
            kind, t = truths[cid]
            values = np.array([e.values[method][cid] for e in estimates])
            out[method][cid] = relative_errors(kind, values, true_values(kind, t))
    return out


def _rows(
    ctx: Context,
    errors: dict[str, dict[str, np.ndarray]],
    predicted: dict[str, dict[str, np.ndarray]],
    units: dict[str, tuple[str, ...]],
) -> tuple[ParameterSpread, ...]:
    truths = {c.id: (c.kind, t) for c, t in zip(ctx.service.device.channels, ctx.truth.channels)}
    rows = []
    for method in METHODS:
        for cid, err in errors[method].items():
            kind, t = truths[cid]
            tv = true_values(kind, t)
            for k, name in enumerate(NAMES[kind]):
                e = err[:, k]
                if not np.all(np.isfinite(e)):
                    continue  # a parameter this method does not estimate
                spread = float(np.std(e, ddof=1))
                pred = float(predicted[method][cid][k])
                rows.append(
                    ParameterSpread(
                        method,
                        cid,
                        name,
                        units[cid][k],
                        float(tv[k]),
                        float(np.mean(e)),
                        float(np.sqrt(np.mean(e**2))),
                        spread,
                        pred,
                        spread / pred if pred > 0 else float("inf"),
                    )
                )
    return tuple(rows)
