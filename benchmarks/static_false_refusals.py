"""False refusals of the Earth-rate swap check (`strapcal.fit.static_rates`) on clean
gyro-only runs with a bias instability 10× the datasheet's and stand errors drawn
from the accuracies: how often does a run with nothing swapped get refused?

    .venv/bin/python benchmarks/static_false_refusals.py [EXAMPLES] [RUNS]
    (default: bdus-d,bdus-v 200; ≈ 2 min per example)

Measured 2026-12-16, 200 runs each: before the leverage fix (the scatter of the raw
residuals, which already holds √(1 − h), shrunk by it again) bdus-d 11, bdus-v 9
refused; after it 6 and 5.
"""

from __future__ import annotations

import dataclasses
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

from strapcal.analysis.montecarlo.runs import draw_stand_errors, run_seeds  # noqa: E402
from strapcal.errors import StrapcalError  # noqa: E402
from strapcal.fit.channels import specs_from_service  # noqa: E402
from strapcal.fit.collect import collect  # noqa: E402
from strapcal.fit.static_rates import check_static_rates  # noqa: E402
from strapcal.simulate.inmemory import simulated_raw  # noqa: E402
from test_truth_recovery import example  # noqa: E402


def false_refusals(name: str, runs: int) -> int:
    """Clean runs of example `name` the check refuses (of `runs`)."""
    service, truth = example(name)
    specs = specs_from_service(service)
    ten = tuple(
        dataclasses.replace(x, bias_instability=10 * x.bias_instability) for x in truth.noise
    )
    seeds = run_seeds(21, runs)
    refused = 0
    for run in range(runs):
        common, own = draw_stand_errors(service, seeds[run][1])
        tr = dataclasses.replace(truth, noise=ten, stand=common, position_stand=own)
        data = collect(service, simulated_raw(service, tr, run + 101), specs, quiet=True)
        try:
            check_static_rates(service, data.means, data.mean_inputs)
        except StrapcalError:
            refused += 1
    return refused


if __name__ == "__main__":
    names = (sys.argv[1] if len(sys.argv) > 1 else "bdus-d,bdus-v").split(",")
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 200
    for ex in names:
        print(f"{ex}: 10x bias instability + stand errors: {false_refusals(ex, n)} of {n} refused")
