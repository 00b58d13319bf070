"""What limits the regression (stand offsets estimated) and the canonical method: their
printed σ by source, side by side, for one simulated run.

    .venv/bin/python benchmarks/nuisance_parts.py [--examples bdus-v] [--run 0] [--seed 1]

One run of `benchmarks/nuisance.py` (run k of seed `seed`, shipped truth, stand
errors drawn from the accuracies, every estimable offset asked for) is calibrated
with the budget. Printed per channel and parameter, in the budget's unit (β
relative): the regression's σ by source (white noise, position-constant bias,
stand after the estimation; GUM 5.1.2, they add in quadrature to its total) and
the canonical method's (noise with its model correction, stand, u(correction),
total), and the ratio of the totals. A parameter whose two largest parts are the
same source in both methods is limited by that source in both: the ratio of the
RMS errors can then be near 1 however the stand is handled.
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

from strapcal.analysis.montecarlo.runs import (
    draw_stand_errors,
    make_context,
    run_seeds,
)
from strapcal.analysis.pipeline import calibrate
from strapcal.cli.demo import example_file
from strapcal.service.loader import load_service_file
from strapcal.simulate.inmemory import simulated_raw
from strapcal.simulate.truth import load_truth

sys.path.insert(0, str(Path(__file__).parent))
from nuisance import with_estimate  # noqa: E402


def parts_table(name: str, run: int, seed: int) -> str:
    """The table of the module doc for example `name`, run `run` of seed `seed`."""
    sf = with_estimate(load_service_file(str(example_file(name, "service.xml"))))
    truth = load_truth(str(example_file(name, "truth.xml")), sf)
    ctx, _ = make_context(sf, truth)
    sim_seed, stand_seq = run_seeds(seed, run + 1)[run]
    common, own = draw_stand_errors(sf, stand_seq)
    raw = simulated_raw(sf, dataclasses.replace(truth, stand=common, position_stand=own), sim_seed)
    results = calibrate(sf, raw, True, [], ctx.specs, with_budget=True)
    assert results.budget is not None and results.canonical is not None
    can = {(c.channel, p.name): p for c in results.canonical.channels for p in c.parameters}
    lines = [
        f"== {name}: run {run} of seed {seed}, estimate {' '.join(sf.stand.estimate)}",
        f"{'ch':4} {'param':9} {'unit':14} | {'reg noise':>9} {'bias':>9} {'stand':>9} "
        f"{'total':>9} | {'can noise':>9} {'stand':>9} {'model':>9} {'total':>9} | "
        f"{'reg/can':>7}",
    ]
    est = results.stand_estimate
    if est is not None:
        lines[1:1] = [f"estimated {o.name}: {o.value:.3g} ± {o.sigma:.3g}" for o in est.offsets]
        lines[1:1] = [f"not estimated {lo.name}: {lo.reason}" for lo in est.left_out]
    for pe in results.budget.parameters:
        c = can.get((pe.channel, pe.parameter))
        if c is None:
            continue
        noise = c.sigma_noise if c.sigma_noise_corrected is None else c.sigma_noise_corrected
        # the canonical β is per reading unit, the budget's relative
        rel = abs(c.value) if pe.parameter == "beta" and c.unit != pe.unit else 1.0
        noise, stand, model, total = (
            x / rel for x in (noise, c.sigma_stand, c.sigma_model, c.sigma_total)
        )
        lines.append(
            f"{pe.channel:4} {pe.parameter:9} {pe.unit:14} | {pe.sigma_noise:9.3e} "
            f"{pe.sigma_bias_instability:9.3e} {pe.sigma_stand:9.3e} {pe.sigma_total:9.3e} | "
            f"{noise:9.3e} {stand:9.3e} {model:9.3e} {total:9.3e} | "
            f"{pe.sigma_total / total:7.3f}"
        )
    return "\n".join(lines)


def main() -> None:
    """Print the table of the module doc for each example."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--examples", nargs="+", default=["bdus-v"])
    ap.add_argument("--run", type=int, default=0)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    for name in args.examples:
        print(parts_table(name, args.run, args.seed), flush=True)
        print()


if __name__ == "__main__":
    main()
