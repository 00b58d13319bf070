"""Monte Carlo of the canonical method on a thermal unit: values at T_ref, σ that holds?

    .venv/bin/python benchmarks/thermal_canonical_montecarlo.py [--runs 40] [--jobs N]
        [--seed S] [--temperature-accuracy K]

The test unit tests/data/thermal (bdus-v's four FOGs over a plan at 15, 25 and 35 °C,
gyro rows with T and T·ω terms; the truth: bias 0.5 °/h per K, scale 50 ppm per K,
one axis tilting with T, one extra absolute-T K-row term) with the static headings
0/90/180/270, which give the canonical subset. Each run: noise (white ⊕ bias
instability) and stand errors drawn from the service file's accuracies under its
stand-error model (`strapcal.analysis.montecarlo.runs.draw_stand_errors`), then the
whole `calibrate`. Per canonical parameter (μ, β, τ, ρ, ε, α_X, α_Z of each gyro): the
error of the printed canonical value against the truth's linear row at the results'
T_ref (`true_linear_row_at`, its physical view) over the printed canonical σ total —
coverage of 3σ (goal ≥ 99 %), spread/σ and mean/σ; and truth(0 K) − truth(T_ref)
over the printed σ: the bias the canonical value had when the correction removed the
temperature terms whole (the value at 0 K). With --temperature-accuracy K (> 0) a
temperature-reading error is drawn at that 1σ (model both,
`strapcal.simulate.temperature_error`, its own seed stream) and the service file
states it, so the printed σ carries the canonical temperature part
(strapcal.analysis.canonical.correction_temperature).
"""

from __future__ import annotations

import argparse
import dataclasses
import tempfile
import time
from pathlib import Path

import numpy as np
from strapcal.analysis.montecarlo.parallel import parallel_map
from strapcal.analysis.montecarlo.report import spread_band
from strapcal.analysis.montecarlo.runs import draw_stand_errors, run_seeds
from strapcal.analysis.pipeline import calibrate
from strapcal.fit.channels import specs_from_service
from strapcal.model.physical import angle_deviation, paper_angles, physical_view
from strapcal.service import ServiceFile
from strapcal.service.loader import load_service_file
from strapcal.service.temperature_accuracy import TemperatureAccuracy
from strapcal.simulate.inmemory import simulated_raw
from strapcal.simulate.temperature_error import (
    draw_temperature_errors,
    temperature_seed,
    with_temperature_errors,
)
from strapcal.simulate.true_row_at import true_linear_row_at
from strapcal.simulate.truth import Truth, load_truth

DATA = Path(__file__).resolve().parent.parent / "tests" / "data" / "thermal"
NAMES = ("mu", "beta", "tau", "rho", "epsilon", "alpha_x", "alpha_z")
HEADINGS = '<headings unit="deg">0 180</headings>'
Context = tuple[ServiceFile, Truth]


def truth_values(kind: str, row: np.ndarray, nominal: tuple[float, float]) -> np.ndarray:
    """μ, β, τ, ρ, ε, α_X, α_Z (NAMES order; SI, rad) of a linear K row."""
    view = physical_view(kind, row, nominal=nominal)
    angles = paper_angles(kind, row)
    assert angles is not None
    by = dict(zip(view.names, view.values))
    return np.array([by[n] for n in NAMES[:5]] + list(angles[0]))


def deviation(name: str, value: float, ref: float) -> float:
    """value − ref in the parameter's unit; angles wrapped (`angle_deviation`)."""
    return angle_deviation(value, ref) if name.startswith("alpha") else value - ref


def one_run(ctx: Context, seeds: tuple[int, np.random.SeedSequence]) -> np.ndarray:
    """(C, 7, 2): per gyro and canonical parameter, the error over the printed σ total
    and truth(0 K) − truth(T_ref) over it (the old value's bias in printed σ)."""
    service, truth = ctx
    common, own = draw_stand_errors(service, seeds[1])
    run = dataclasses.replace(truth, stand=common, position_stand=own)
    run = with_temperature_errors(run, draw_temperature_errors(service, temperature_seed(seeds[1])))
    res = calibrate(
        service, simulated_raw(service, run, seeds[0]), True, [], specs_from_service(service)
    )
    assert res.canonical is not None and res.header.parameters_temperature is not None
    t_ref = res.header.parameters_temperature.value
    out = np.full((len(res.canonical.channels), len(NAMES), 2), np.nan)
    ids = [c.id for c in service.device.channels]
    for c, ch in enumerate(res.canonical.channels):
        dev, true = service.device.channel(ch.channel), truth.channels[ids.index(ch.channel)]
        nominal = (dev.alpha_x, dev.alpha_z)
        at_ref = truth_values(dev.kind, true_linear_row_at(dev.kind, true, t_ref), nominal)
        at_zero = truth_values(dev.kind, true_linear_row_at(dev.kind, true, 0.0), nominal)
        got = {p.name: p for p in ch.parameters}
        for k, name in enumerate(NAMES):
            p = got[name]
            out[c, k, 0] = deviation(name, p.value, at_ref[k]) / p.sigma_total
            out[c, k, 1] = deviation(name, at_zero[k], at_ref[k]) / p.sigma_total
    return out


def main() -> None:
    """Run the Monte Carlo and print the table."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", type=int, default=40)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=None)
    ap.add_argument("--temperature-accuracy", type=float, default=0.0)
    args = ap.parse_args()
    text = (DATA / "service.xml").read_text()
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "service.xml"
        path.write_text(text.replace(HEADINGS, '<headings unit="deg">0 90 180 270</headings>'))
        service = load_service_file(str(path))
    acc = TemperatureAccuracy(args.temperature_accuracy)
    service = dataclasses.replace(
        service, stand=dataclasses.replace(service.stand, temperature_accuracy=acc)
    )
    ctx = (service, load_truth(str(DATA / "truth.xml"), service))
    t0 = time.perf_counter()
    seeds = run_seeds(args.seed, args.runs)
    z = np.array(list(parallel_map(one_run, ctx, seeds, args.jobs, "thermal canonical")))
    band = spread_band(args.runs)
    print(
        f"== {args.runs} runs, stand model {service.stand.error_model}, temperature "
        f"accuracy {acc.sigma} K ({acc.model}), "
        f"{time.perf_counter() - t0:.0f} s; χ² band of spread/σ {band[0]:.3f}…{band[1]:.3f}"
    )
    print(f"{'parameter':<12} {'cover 3σ':>9} {'spread/σ':>9} {'mean/σ':>8} {'0 K shift/σ':>12}")
    channels = [c.id for c in service.device.channels if c.kind == "gyro"]
    for c, ch in enumerate(channels):
        for k, name in enumerate(NAMES):
            col, shift = z[:, c, k, 0], z[:, c, k, 1]
            print(
                f"{ch + ' ' + name:<12} {100 * np.mean(np.abs(col) <= 3):8.1f}% "
                f"{np.std(col, ddof=1):9.3f} {np.mean(col):+8.3f} {np.mean(shift):+12.2e}"
            )
    flat = z[:, :, :, 0].reshape(args.runs, -1)
    print(
        f"pooled: coverage {100 * np.mean(np.abs(flat) <= 3):.2f} %, spread/σ "
        f"{np.std(flat, axis=0, ddof=1).min():.3f}…{np.std(flat, axis=0, ddof=1).max():.3f}, "
        f"max |z| {np.abs(flat).max():.2f}"
    )


if __name__ == "__main__":
    main()
