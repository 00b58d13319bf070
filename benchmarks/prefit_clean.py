"""Clean runs through the checks before the fit that h73 changed: the stuck-reading
check with the unit mix-up rule (`strapcal.fit.stuck`, `strapcal.fit.unit_mixup`), the
isolated-stamp repair (`strapcal.fit.late_stamps`, where the data log a table angle)
and plausibility (`strapcal.fit.plausibility`).

    .venv/bin/python benchmarks/prefit_clean.py [--runs 20] [--variants shipped,varied]
        [--first 1] [CASE ...]

Each run: a clean simulated run (in memory, stand errors drawn from the accuracies,
`clean_cases` truth variations), `collect` then `check_plausible`, as `calibrate` runs
them. Counted: refused runs (any cause), stamps repaired (a warning: there is no stamp
error in clean data, so every one is a false repair), and the largest off/ℓ over every
position and channel (plausibility's margin: 1 or more is a refusal).
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from clean_cases import case, label, vary  # noqa: E402
from strapcal.analysis.montecarlo.runs import draw_stand_errors  # noqa: E402
from strapcal.errors import StrapcalError  # noqa: E402
from strapcal.fit.channels import specs_from_service  # noqa: E402
from strapcal.fit.collect import collect  # noqa: E402
from strapcal.fit.nominal_levels import SLICE, nominal  # noqa: E402
from strapcal.fit.plausibility import check_plausible  # noqa: E402
from strapcal.simulate.inmemory import simulated_raw  # noqa: E402


def margin(service, data) -> float:
    """max over positions and channels of |μ + β·n̄ − e·ū| / ℓ (plausibility's rule)."""
    worst = 0.0
    for kind in SLICE:
        nom = nominal(service, kind)
        if nom is None:
            continue
        for name, n in data.means.items():
            u = nom.input(data.mean_inputs[name])
            worst = max(worst, float(np.max(np.abs(nom.sensed(n) - nom.E @ u) / nom.limit(u))))
    return worst


def one(service, truth, seed: int) -> tuple[str | None, int, float]:
    """(refusal or None, stamps repaired, plausibility margin) of one clean run."""
    raw = simulated_raw(service, truth, seed)
    try:
        data = collect(service, raw, specs_from_service(service), quiet=True)
        check_plausible(service, data.means, data.mean_inputs)
    except StrapcalError as err:
        return str(err), 0, float("nan")
    repaired = sum("stamp" in w and "left out of the fit" in w for w in raw.warnings)
    return None, repaired, margin(service, data)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", type=int, default=20)
    ap.add_argument("--first", type=int, default=1, help="the first run's seed index")
    ap.add_argument("--variants", default="shipped,varied")
    ap.add_argument(
        "cases", nargs="*", default=["benchmarks/devices/mems6", "benchmarks/devices/skew5"]
    )
    args = ap.parse_args()
    for name in args.cases:
        service, truth = case(name)
        for v in args.variants.split(","):
            tr0 = vary(service, truth, v)
            refused, repaired, worst, first = 0, 0, 0.0, None
            for seed in range(args.first, args.first + args.runs):
                common, own = draw_stand_errors(service, 9000 + seed)
                tr = dataclasses.replace(tr0, stand=common, position_stand=own)
                why, fixed, m = one(service, tr, 5000 + seed)
                refused += why is not None
                first = first or why
                repaired += fixed
                worst = max(worst, m) if why is None else worst
            print(f"{label(name)}: truth {v}: {args.runs} clean runs, refused {refused}, "
                  f"stamps repaired {repaired}, largest plausibility off/limit {worst:.3f}"
                  + (f"; first refusal: {first}" if first else ""), flush=True)  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
