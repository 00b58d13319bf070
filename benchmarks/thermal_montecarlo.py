"""Monte Carlo of the temperature coefficients: is their printed σ the σ that holds?

    .venv/bin/python benchmarks/thermal_montecarlo.py [--runs 300] [--jobs N] [--seed S]
        [--temperature-accuracy K [--model both|common|per-position] [--stated K]]

The test unit tests/data/thermal (bdus-v's four FOGs over a plan at 15, 25 and 35 °C,
gyro rows with T and T·ω terms; the truth: bias 0.5 °/h per K, scale 50 ppm per K,
one axis tilting with T, one extra K-row term). Each run: noise (white ⊕ bias
instability) and stand errors drawn from the service file's accuracies under its
stand-error model (`strapcal.analysis.montecarlo.runs.draw_stand_errors`); with
--temperature-accuracy, a temperature-reading error drawn at that 1σ under --model
(`strapcal.simulate.temperature_error`: the log reads the device's temperature plus
it), which the service file states as <temperature-accuracy> (--stated: another
value, e.g. 0, the file that does not say how accurate its thermometer is); the fit and
the error combination the pipeline runs (`strapcal.analysis.uncertainty.combine`: the
σ the results file prints — checked against a real `calibrate` on the first run).

Per T coefficient (T, w_x*T, w_y*T, w_z*T of each gyro): the coverage of the truth by
the printed 3σ (goal ≥ 99 %), spread/σ and mean error/σ. Baseline, same runs: the
fit's own covariance before the combination (noise scaled by the residual ⊕ bias
instability, no stand part) — the σ these coefficients had before the one error model.

Measured 2026-12-17 (`--runs 300 --seed 21 --jobs 1`, 486 s): every T coefficient
covered by its printed 3σ in 99.3–100 % of runs (pooled 99.69 %), spread/σ 0.925–1.045
(band 0.879–1.124); the linear row at T_ref 98.7–100 %; the baseline 4.0–17.3 %.
"""

from __future__ import annotations

import argparse
import dataclasses
import time
from pathlib import Path

import numpy as np
from strapcal.analysis.montecarlo.parallel import parallel_map
from strapcal.analysis.montecarlo.report import spread_band
from strapcal.analysis.montecarlo.runs import draw_stand_errors, run_seeds
from strapcal.analysis.pipeline import calibrate
from strapcal.analysis.uncertainty import combine
from strapcal.fit.channels import specs_from_service
from strapcal.fit.reference_temperature import reference_temperature
from strapcal.model.reference_row import fold_matrix
from strapcal.results import CANONICAL_FEATURES
from strapcal.service import ServiceFile
from strapcal.service.features import parse_feature
from strapcal.service.loader import load_service_file
from strapcal.service.temperature_accuracy import TemperatureAccuracy
from strapcal.simulate.forward import true_k_row
from strapcal.simulate.inmemory import fit_in_memory, simulated_raw
from strapcal.simulate.temperature_error import (
    draw_temperature_errors,
    temperature_seed,
    with_temperature_errors,
)
from strapcal.simulate.true_row_at import true_linear_row_at
from strapcal.simulate.truth import Truth, load_truth

DATA = Path(__file__).resolve().parent.parent / "tests" / "data" / "thermal"
# the service file the fit reads, the truth, the service file the errors are drawn from
Context = tuple[ServiceFile, Truth, ServiceFile]


def _with_accuracy(service: ServiceFile, acc: TemperatureAccuracy) -> ServiceFile:
    """`service` whose stand states the temperature accuracy `acc`."""
    stand = dataclasses.replace(service.stand, temperature_accuracy=acc)
    return dataclasses.replace(service, stand=stand)


def t_columns(features: tuple[str, ...]) -> list[int]:
    """The columns of the features with T."""
    return [j for j, n in enumerate(features) if "T" in n]


def _truth_run(ctx: Context, seeds: tuple[int, np.random.SeedSequence]) -> Truth:
    """The run's truth: stand errors and temperature-reading errors drawn."""
    service, truth, errs = ctx
    common, own = draw_stand_errors(service, seeds[1])
    truth_run = dataclasses.replace(truth, stand=common, position_stand=own)
    temps = draw_temperature_errors(errs, temperature_seed(seeds[1]))
    return with_temperature_errors(truth_run, temps)


def one_run(ctx: Context, seeds: tuple[int, np.random.SeedSequence]) -> np.ndarray:
    """(C, 15): per channel the T coefficients' errors over the combined σ (4) and
    over the fit's own σ (4), and the linear row at T_ref's over its combined σ (7)."""
    service, truth, _ = ctx
    sim_seed = seeds[0]
    truth_run = _truth_run(ctx, seeds)
    specs = specs_from_service(service)
    run = fit_in_memory(service, truth_run, sim_seed, specs=specs)
    fits, _ = combine(service, run.collected, run.fits, specs)
    logged = run.collected.logged_temperature.record()
    t_ref = reference_temperature(fits, logged, run.collected.mean_temperature)
    assert t_ref is not None
    out = np.empty((len(fits), 15))
    for c, (own_fit, fit, ch, t) in enumerate(
        zip(run.fits, fits, service.device.channels, truth.channels)
    ):
        K = true_k_row(ch.kind, t, [parse_feature(n) for n in fit.features])
        cols = t_columns(fit.features)
        err = fit.coefficients[cols] - K[cols]
        out[c, :4] = err / np.sqrt(np.diag(fit.covariance)[cols])
        out[c, 4:8] = err / np.sqrt(np.diag(own_fit.covariance)[cols])
        # the row the results state at T_ref (the logged mean): the fold (GUM 5.1.2)
        S = fold_matrix(fit.features, t_ref.value)
        lin_err = S @ fit.coefficients - true_linear_row_at(ch.kind, t, t_ref.value)
        out[c, 8:] = lin_err / np.sqrt(np.diag(S @ fit.covariance @ S.T))
    return out


def check_printed(ctx: Context, seeds: tuple[int, np.random.SeedSequence]) -> float:
    """The largest relative difference between the σ of `one_run`'s combination and the
    σ a real `calibrate` of the same run prints (T coefficients)."""
    service = ctx[0]
    sim_seed = seeds[0]
    truth_run = _truth_run(ctx, seeds)
    specs = specs_from_service(service)
    run = fit_in_memory(service, truth_run, sim_seed, specs=specs)
    fits, _ = combine(service, run.collected, run.fits, specs)
    results = calibrate(service, simulated_raw(service, truth_run, sim_seed), True, [], specs)
    worst = 0.0
    for fit, printed in zip(fits, results.fits):
        cols = t_columns(fit.features)
        mine = np.sqrt(np.diag(fit.covariance)[cols])
        theirs = np.sqrt(np.diag(np.array(printed.covariance))[cols])
        worst = max(worst, float(np.max(np.abs(mine / theirs - 1.0))))
    return worst


def table(z: np.ndarray, channels: list[str], names: list[str], band: tuple[float, float]) -> str:
    """Per coefficient: coverage of 3σ, spread/σ, mean/σ; then the pooled figures."""
    lines = [f"{'coefficient':<14} {'cover 3σ':>9} {'spread/σ':>9} {'mean/σ':>8}"]
    for c, ch in enumerate(channels):
        for k, n in enumerate(names):
            if not np.all(np.isfinite(z[:, c, k])):
                continue  # a coefficient the row does not have (σ 0)
            col = z[:, c, k]
            lines.append(
                f"{ch + ' ' + n:<14} {100 * np.mean(np.abs(col) <= 3):8.1f}% "
                f"{np.std(col, ddof=1):9.3f} {np.mean(col):+8.3f}"
            )
    flat = z.reshape(z.shape[0], -1)
    flat = flat[:, np.all(np.isfinite(flat), axis=0)]
    cover = np.mean(np.abs(flat) <= 3, axis=0)
    spread = np.std(flat, axis=0, ddof=1)
    lines.append(
        f"pooled: coverage {100 * np.mean(np.abs(flat) <= 3):.2f} % (worst coefficient "
        f"{100 * cover.min():.1f} %), spread/σ {spread.min():.3f}…{spread.max():.3f} "
        f"(χ² band {band[0]:.3f}…{band[1]:.3f}), max |z| {np.abs(flat).max():.2f}"
    )
    return "\n".join(lines)


def main() -> None:
    """Run the Monte Carlo and print both tables."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", type=int, default=300)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=None)
    ap.add_argument("--temperature-accuracy", type=float, default=0.0, help="K, 1σ drawn")
    ap.add_argument("--model", default="both", choices=("common", "per-position", "both"))
    ap.add_argument("--stated", type=float, default=None, help="K the service file states")
    args = ap.parse_args()
    drawn = TemperatureAccuracy(args.temperature_accuracy, args.model)
    stated = drawn if args.stated is None else TemperatureAccuracy(args.stated, args.model)
    base = load_service_file(str(DATA / "service.xml"))
    service, errs = _with_accuracy(base, stated), _with_accuracy(base, drawn)
    truth = load_truth(str(DATA / "truth.xml"), service)
    ctx = (service, truth, errs)
    seeds = run_seeds(args.seed, args.runs)
    t0 = time.perf_counter()
    diff = check_printed(ctx, seeds[0])
    z = np.array(list(parallel_map(one_run, ctx, seeds, args.jobs, "thermal monte carlo")))
    elapsed = time.perf_counter() - t0
    channels = [c.id for c in service.device.channels]
    names = [n for n in specs_from_service(service)[0].features(2) if "T" in n.name]
    band = spread_band(args.runs)
    print(
        f"== {args.runs} runs, stand model {service.stand.error_model}, temperature "
        f"accuracy drawn {drawn.sigma:g} K, stated {stated.sigma:g} K ({drawn.model}), "
        f"{elapsed:.0f} s; combined σ = printed σ to {diff:.1e}"
    )
    print("-- printed σ (combined: noise ⊕ bias instability ⊕ stand ⊕ temperature reading)")
    print(table(z[:, :, :4], channels, [n.name for n in names], band))
    print("-- baseline: the fit's own covariance (no stand part)")
    print(table(z[:, :, 4:8], channels, [n.name for n in names], band))
    print("-- the linear row at T_ref (the logged mean) the results state, printed σ")
    print(table(z[:, :, 8:], channels, list(CANONICAL_FEATURES), band))


if __name__ == "__main__":
    main()
