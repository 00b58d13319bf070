"""False outlier flags on clean data with stand errors inside the accuracies.

    .venv/bin/python benchmarks/false_flags.py [--runs 5] [--examples bib bdus-d bdus-v]
        [--varied]

Each run: the example's truth (or `montecarlo.varied_truth` with `--varied`: bias
instability 10× the datasheet …), stand errors drawn from the accuracies under the
service file's stand-error model, simulated and calibrated by the real pipeline;
the flagged positions × channels are counted (goal ≤ 1 %; the offset rule's own
rate is 2Φ(−k) per test, strapcal.fit.position_flags.reflag).
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

from strapcal.analysis.montecarlo.runs import draw_stand_errors, run_seeds
from strapcal.analysis.pipeline import calibrate
from strapcal.cli.demo import EXAMPLES, example_file
from strapcal.service.loader import load_service_file
from strapcal.simulate.inmemory import simulated_raw
from strapcal.simulate.truth import load_truth


def main() -> None:
    """Count the flags per example (module doc)."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--seed", type=int, default=21)
    ap.add_argument("--examples", nargs="+", default=list(EXAMPLES))
    ap.add_argument("--varied", action="store_true")
    args = ap.parse_args()
    sys.path.insert(0, str(Path(__file__).parent))
    from montecarlo import varied_truth

    for name in args.examples:
        sf = load_service_file(str(example_file(name, "service.xml")))
        truth = load_truth(str(example_file(name, "truth.xml")), sf)
        if args.varied:
            truth = varied_truth(sf, truth)
        flagged = total = 0
        where = []
        for sim, seq in run_seeds(args.seed, args.runs):
            common, own = draw_stand_errors(sf, seq)
            tr = dataclasses.replace(truth, stand=common, position_stand=own)
            res = calibrate(sf, simulated_raw(sf, tr, sim), True, [], with_budget=False)
            for f in res.fits:
                total += len(f.residuals)
                flagged += len(f.flagged_positions)
                where += [f"{f.channel}:{p}" for p in f.flagged_positions]
        kind = "varied" if args.varied else "shipped"
        print(
            f"{name} ({kind} truth, {args.runs} runs): {flagged} of {total} position × "
            f"channel flagged ({100 * flagged / total:.2f} %) {' '.join(where[:12])}",
            flush=True,
        )


if __name__ == "__main__":
    main()
