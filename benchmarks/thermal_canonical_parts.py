"""The canonical σ parts of a thermal unit, each against its own source simulated alone.

    .venv/bin/python benchmarks/thermal_canonical_parts.py [--runs 40] [--jobs N]
        [--seed S] [--part noise|stand|temperature]

The unit and plan of `thermal_canonical_montecarlo` (tests/data/thermal with the
static headings 0/90/180/270). `--part noise`: noise only (white ⊕ bias instability),
no stand errors, no temperature-reading error — the spread of the canonical value
against the truth at T_ref over the printed noise part of the corrected value
(`sigma-noise-corrected`); `--part stand`: noise-free data, stand errors drawn from
the accuracies under the service file's model — over the printed stand part;
`--part temperature`: noise-free, no stand errors, a temperature-reading error drawn
from `--temperature-accuracy` (stated in the service file too) — over the printed
temperature part. Per gyro parameter it prints the spread over the part, the mean
printed part and, for noise, the printed pieces (σ of the means, u(correction), the
cross term).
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
from strapcal.model.kinematics import StandErrors
from strapcal.results import CanonicalParameter
from strapcal.service import ServiceFile
from strapcal.service.loader import load_service_file
from strapcal.simulate.inmemory import simulated_raw
from strapcal.simulate.temperature_error import draw_temperature_errors, with_temperature_errors
from strapcal.simulate.true_row_at import true_linear_row_at
from strapcal.simulate.truth import Truth, load_truth
from thermal_canonical_montecarlo import DATA, HEADINGS, NAMES, deviation, truth_values

Context = tuple[ServiceFile, Truth, str]


def _printed_part(p: CanonicalParameter, part: str) -> float:
    """The printed part of `p` that `part` simulates alone (its unit)."""
    if part == "noise":
        return float(p.sigma_noise if p.sigma_noise_corrected is None else p.sigma_noise_corrected)
    if part == "stand":
        return float(p.sigma_stand)
    return float(p.sigma_temperature or 0.0)


def one_run(ctx: Context, seeds: tuple[int, np.random.SeedSequence]) -> np.ndarray:
    """(C, 7, 5): per gyro and parameter the error (SI, rad), the printed part, σ of
    the means' noise, u(correction) and the printed σ total."""
    service, truth, part = ctx
    run = dataclasses.replace(truth, stand=StandErrors(), position_stand={})
    if part == "stand":
        common, own = draw_stand_errors(service, seeds[1])
        run = dataclasses.replace(truth, stand=common, position_stand=own)
    if part == "temperature":
        run = with_temperature_errors(run, draw_temperature_errors(service, seeds[1]))
    raw = simulated_raw(service, run, seeds[0], noise=part == "noise", quantise=part == "noise")
    res = calibrate(service, raw, True, [], specs_from_service(service))
    assert res.canonical is not None and res.header.parameters_temperature is not None
    t_ref = res.header.parameters_temperature.value
    ids = [c.id for c in service.device.channels]
    out = np.full((len(res.canonical.channels), len(NAMES), 5), np.nan)
    for c, ch in enumerate(res.canonical.channels):
        dev, true = service.device.channel(ch.channel), truth.channels[ids.index(ch.channel)]
        nominal = (dev.alpha_x, dev.alpha_z)
        at_ref = truth_values(dev.kind, true_linear_row_at(dev.kind, true, t_ref), nominal)
        got = {p.name: p for p in ch.parameters}
        for k, name in enumerate(NAMES):
            p = got[name]
            err = deviation(name, p.value, at_ref[k])
            out[c, k] = (err, _printed_part(p, part), p.sigma_noise, p.sigma_model, p.sigma_total)
    return out


def main() -> None:
    """Run the parts Monte Carlo and print the table."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", type=int, default=40)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=None)
    ap.add_argument("--part", choices=("noise", "stand", "temperature"), default="noise")
    ap.add_argument("--temperature-accuracy", type=float, default=0.5)
    args = ap.parse_args()
    text = (DATA / "service.xml").read_text()
    text = text.replace(HEADINGS, '<headings unit="deg">0 90 180 270</headings>')
    if args.part == "temperature":
        text = text.replace(
            "</accuracy>",
            '</accuracy>\n    <temperature-accuracy unit="K">'
            f"{args.temperature_accuracy}</temperature-accuracy>",
        )
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "service.xml"
        path.write_text(text)
        service = load_service_file(str(path))
    ctx = (service, load_truth(str(DATA / "truth.xml"), service), args.part)
    t0 = time.perf_counter()
    seeds = run_seeds(args.seed, args.runs)
    z = np.array(list(parallel_map(one_run, ctx, seeds, args.jobs, "canonical parts")))
    band = spread_band(args.runs)
    print(
        f"== part {args.part}: {args.runs} runs, {time.perf_counter() - t0:.0f} s; "
        f"χ² band of spread/part {band[0]:.3f}…{band[1]:.3f}"
    )
    print(
        f"{'parameter':<12} {'spread/part':>11} {'mean/part':>9} {'part':>10} "
        f"{'σ means':>10} {'u(corr)':>10} {'σ total':>10}"
    )
    channels = [c.id for c in service.device.channels if c.kind == "gyro"]
    for c, ch in enumerate(channels):
        for k, name in enumerate(NAMES):
            err, part = z[:, c, k, 0], z[:, c, k, 1]
            rms = float(np.sqrt(np.mean(part**2)))
            print(
                f"{ch + ' ' + name:<12} {np.std(err, ddof=1) / rms:11.3f} "
                f"{np.mean(err) / rms:+9.3f} {rms:10.3e} {np.mean(z[:, c, k, 2]):10.3e} "
                f"{np.mean(z[:, c, k, 3]):10.3e} {np.mean(z[:, c, k, 4]):10.3e}"
            )


if __name__ == "__main__":
    main()
