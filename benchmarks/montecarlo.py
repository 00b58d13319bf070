"""Monte Carlo of the three examples: empirical spread against predicted σ.

    /opt/venv/bin/python benchmarks/montecarlo.py [--runs 500] [--jobs N]
        [--examples bib bdus-d bdus-v] [--white] [--out DIR]

Each example: `runs` simulated calibrations with the truth file's noise and stand
errors drawn from the service file's accuracies (strapcal.analysis.montecarlo), both
methods; prints the table of spread / predicted σ per channel × parameter and
the ratios outside the goal 0.85–1.15. `--white` keeps only the white part of the
truth's noise (the noise the LS covariance assumes), to separate the estimator
from the noise model. The 1σ sampling error of a ratio is about 1/√(2·runs)
(3 % at 500 runs).
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from strapcal.analysis.montecarlo.report import run_montecarlo
from strapcal.cli.demo import EXAMPLES, example_file
from strapcal.cli.montecarlo import montecarlo_text, write_montecarlo_csv
from strapcal.service.loader import load_service_file
from strapcal.simulate.inmemory import white_noise_only
from strapcal.simulate.truth import load_truth


def main() -> None:
    """Run the Monte Carlo of each example and print its table."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", type=int, default=500)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=None)
    ap.add_argument("--examples", nargs="+", default=list(EXAMPLES))
    ap.add_argument("--white", action="store_true", help="white noise only")
    ap.add_argument("--out", help="directory for one CSV per example")
    args = ap.parse_args()
    for name in args.examples:
        sf = load_service_file(str(example_file(name, "service.xml")))
        truth = load_truth(str(example_file(name, "truth.xml")), sf)
        if args.white:
            truth = white_noise_only(truth)
        t0 = time.perf_counter()
        report = run_montecarlo(sf, truth, args.runs, args.seed, args.jobs, quiet=False)
        elapsed = time.perf_counter() - t0
        print(
            f"== {name}: {args.runs} runs in {elapsed:.0f} s "
            f"({elapsed / args.runs:.2f} s per run){' — white noise only' if args.white else ''}"
        )
        print(montecarlo_text(report))
        print(flush=True)
        if args.out:
            Path(args.out).mkdir(parents=True, exist_ok=True)
            suffix = "-white" if args.white else ""
            with open(Path(args.out) / f"montecarlo-{name}{suffix}.csv", "w") as fh:
                write_montecarlo_csv(report, fh)


if __name__ == "__main__":
    main()
