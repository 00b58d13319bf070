"""Monte Carlo of the three examples: is every printed σ the σ that holds?

    .venv/bin/python benchmarks/montecarlo.py [--runs 200] [--jobs N]
        [--examples bib bdus-d bdus-v] [--shipped] [--out DIR]

Each example: `runs` simulated calibrations, each calibrated by the real pipeline
(`strapcal.analysis.montecarlo`: the σ compared is the one each run's results file
prints, both methods), stand errors drawn from the service file's accuracies under
its stand-error model. By default the truth *differs* from the shipped one
(`varied_truth`): misalignments 3× larger plus 1 mrad, g-sensitivities 2×, the
nonlinear terms 1.5× (and a quadratic term where there was none) wherever the
channel's model holds them (an accelerometer of bib's `nonlinear="w"` has no a² term,
so it gets no k₂: a truth outside the declared model biases μ by −k₂·c, see
`benchmarks/accel_mu_bias.py`), every accelerometer's lever arm moved by
(10, −20, 15) mm, and a bias instability 10× the datasheet's. `--shipped` keeps the
shipped truth. Printed per example and method: the coverage of the truth by the
printed 3σ (goal ≥ 99 %), spread/σ (goal inside the χ² band, 0.85–1.15 at 200 runs)
and |bias|/σ (goal ≤ 0.3), worst parameter first. For long runs on a shared machine,
`benchmarks/montecarlo_chunked.py` runs the same seeds in stored chunks and reports
over the runs done.
"""

from __future__ import annotations

import argparse
import dataclasses
import time
from pathlib import Path

import numpy as np
from strapcal.analysis.montecarlo.report import MonteCarloReport, run_montecarlo, spread_band
from strapcal.cli.demo import EXAMPLES, example_file
from strapcal.cli.montecarlo import montecarlo_text, write_montecarlo_csv
from strapcal.fit.channels import specs_from_service
from strapcal.service import ServiceFile
from strapcal.service.loader import load_service_file
from strapcal.simulate.forward import TrueChannel, true_k_row
from strapcal.simulate.truth import Truth, load_truth

LEVER_SHIFT = (0.010, -0.020, 0.015)  # m, added to every accelerometer's lever arm


def varied_truth(service: ServiceFile, truth: Truth) -> Truth:
    """A truth the examples do not ship (module doc)."""
    chans, noise = [], []
    specs = {s.channel: s for s in specs_from_service(service)}
    for k, (ch, t, n) in enumerate(zip(service.device.channels, truth.channels, truth.noise)):
        if ch.kind == "temperature":
            chans.append(t)
            noise.append(n)
            continue
        sign = 1.0 if k % 2 == 0 else -1.0
        full = 3.0 if ch.kind == "gyro" else 20.0  # rad/s, m/s²: the order of the plan's inputs
        varied = dataclasses.replace(
            t,
            alpha_x=ch.alpha_x + 3.0 * (t.alpha_x - ch.alpha_x) + sign * 1e-3,
            alpha_z=ch.alpha_z + 3.0 * (t.alpha_z - ch.alpha_z) - sign * 1e-3,
            tau=2.0 * t.tau,
            rho=2.0 * t.rho,
            epsilon=2.0 * t.epsilon,
            k2=1.5 * t.k2 if t.k2 else sign * 1e-4 / full,
            k3=1.5 * t.k3,
            lever_arm=tuple(
                a + (d if ch.kind == "accelerometer" else 0.0)
                for a, d in zip(t.lever_arm, LEVER_SHIFT)
            ),
        )
        spec = specs[ch.id]
        if not representable(
            ch.kind, varied, spec.features(max(spec.max_degree, spec.degree or 0))
        ):
            varied = dataclasses.replace(varied, k2=t.k2, k3=t.k3)
        chans.append(varied)
        noise.append(dataclasses.replace(n, bias_instability=10.0 * ch.bias_instability))
    return dataclasses.replace(truth, channels=tuple(chans), noise=tuple(noise))


def representable(kind: str, t: TrueChannel, features) -> bool:  # type: ignore[no-untyped-def]
    """Whether the channel model's `features` can represent the truth `t` exactly."""
    try:
        true_k_row(kind, t, features)
    except ValueError:
        return False
    return True


def summary(report: MonteCarloReport) -> str:
    """Per method: coverage, spread/σ and |bias|/σ over the parameters, and failures."""
    low, high = spread_band(report.runs)
    out = []
    for method in ("regression", "canonical"):
        rows = [r for r in report.rows if r.method == method]
        if not rows:
            continue
        ratio = np.array([r.ratio for r in rows])
        bias = np.abs([r.bias_ratio for r in rows])
        cover = np.array([r.coverage for r in rows])
        fails = [r for r in rows if not r.passed]
        out.append(
            f"{method}: {len(rows)} parameters; coverage of printed 3σ min "
            f"{100 * cover.min():.1f} % (mean {100 * cover.mean():.2f} %); spread/σ "
            f"{ratio.min():.3f}…{ratio.max():.3f} (band {low:.3f}…{high:.3f}); |bias|/σ max "
            f"{bias.max():.3f}; {len(fails)} fail"
        )
        for r in sorted(fails, key=lambda r: -max(abs(np.log(r.ratio)), abs(r.bias_ratio)))[:8]:
            out.append(
                f"    {r.channel} {r.parameter}: spread/σ {r.ratio:.3f}, bias/σ "
                f"{r.bias_ratio:+.3f}, coverage {100 * r.coverage:.1f} %"
            )
    return "\n".join(out)


def main() -> None:
    """Run the Monte Carlo of each example and print its table and summary."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", type=int, default=200)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=None)
    ap.add_argument("--examples", nargs="+", default=list(EXAMPLES))
    ap.add_argument("--shipped", action="store_true", help="the shipped truth files")
    ap.add_argument("--out", help="directory for one CSV per example")
    args = ap.parse_args()
    for name in args.examples:
        sf = load_service_file(str(example_file(name, "service.xml")))
        truth = load_truth(str(example_file(name, "truth.xml")), sf)
        if not args.shipped:
            truth = varied_truth(sf, truth)
        t0 = time.perf_counter()
        report = run_montecarlo(sf, truth, args.runs, args.seed, args.jobs, quiet=True)
        elapsed = time.perf_counter() - t0
        kind = "shipped truth" if args.shipped else "varied truth"
        print(
            f"== {name}: {args.runs} runs, {kind}, stand model {sf.stand.error_model}, "
            f"{elapsed:.0f} s"
        )
        print(summary(report))
        print(montecarlo_text(report))
        print(flush=True)
        if args.out:
            Path(args.out).mkdir(parents=True, exist_ok=True)
            with open(Path(args.out) / f"montecarlo-{name}.csv", "w") as fh:
                write_montecarlo_csv(report, fh)


if __name__ == "__main__":
    main()
