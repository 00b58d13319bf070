"""The Earth-rate swap check (`strapcal.fit.static_rates`) on simulated runs: how often
is a clean run refused, and how often is a planted swap or copy let through?

Both rules on the same runs: before, the fixed 5σ limit on the datasheet σ or the
statics' MAD scatter (`static_rates_5sigma.py`, main at 15c8c87); after, the
pair-deletion F test. Clean runs: stand errors drawn from the accuracies and a bias
instability FACTOR× the datasheet's. Planted on each run's position means: a heading
swap (two statics of one face, the first such pair of the plan), a face swap (the
first pair whose gravity differs), and each of the two copies (one position's data
over the other's).

    .venv/bin/python benchmarks/static_false_refusals.py [EXAMPLES] [RUNS] [FACTOR]
    (default: bdus-d,bdus-v,bib 400 10; ≈ 0.05 s CPU a bdus run, 0.3 s a bib run)

Measured 2026-12-16, 400 runs each, refused (before → after, α = 0.05 % a run):
* 10× bias instability, clean: bdus-d 9 → 1, bdus-v 10 → 0, bib 0 → 0.
  bdus-v, bib: every planted kind 400 → 400. bdus-d (its noise a third of the Earth
  rate): heading swap 19 → 0, heading copies 5, 9 → 0, 0; face swap 69 → 15, face
  copies 122, 143 → 28, 26 (partly the old rule's 2 % false refusals; the F limit on
  an estimated scale needs 6.6–9σ where the old rule took 5σ).
* 1× (the datasheet's): clean 0 → 0, every planted kind 400 → 400 in all three.
Runs 400 on (the same seeds, RUNS larger) at α = 0.1 % refused 3 more of 1737+ bdus-d
and 2 of 1573+ bdus-v runs; re-checked at 0.05 %, 0 and 1 of them stay.
"""

from __future__ import annotations

import dataclasses
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from fuzzkit import subset_service  # noqa: E402
from static_rates_5sigma import check_static_rates as before  # noqa: E402
from strapcal.analysis.montecarlo.runs import draw_stand_errors, run_seeds  # noqa: E402
from strapcal.errors import StrapcalError  # noqa: E402
from strapcal.fit.channels import specs_from_service  # noqa: E402
from strapcal.fit.collect import collect  # noqa: E402
from strapcal.fit.static_rates import check_static_rates  # noqa: E402
from strapcal.simulate.inmemory import simulated_raw  # noqa: E402
from test_truth_recovery import example  # noqa: E402

RULES = {"before": before, "after": check_static_rates}


def planted_pairs(service, mean_inputs) -> dict[str, tuple[str, str]]:
    """The first pair of statics (plan order) of one face and different headings,
    and the first pair of different faces."""
    static = [p.name for p in service.plan.positions if p.kind == "static"]
    out: dict[str, tuple[str, str]] = {}
    for k, a in enumerate(static):
        for b in static[k + 1 :]:
            ra, rb = np.asarray(mean_inputs[a]), np.asarray(mean_inputs[b])
            same_g = np.allclose(ra[1:4], rb[1:4], atol=1e-3)
            if same_g and not np.allclose(ra[4:7], rb[4:7], atol=1e-7):
                out.setdefault("heading", (a, b))
            elif not same_g:
                out.setdefault("face", (a, b))
    return out


def _refused(rule, service, means, mean_inputs) -> bool:
    try:
        rule(service, means, mean_inputs)
    except StrapcalError:
        return True
    return False


def run(name: str, runs: int, factor: float) -> dict[str, int]:
    """Refused counts of `runs` clean runs of example `name` and of each planted kind."""
    service, truth = example(name)
    # The statics alone are simulated: each position's noise has its own seed, so
    # their means are the whole run's bit for bit (checked on one run of each
    # example), at a tenth of the time.
    statics = subset_service(
        service, [p.name for p in service.plan.positions if p.kind == "static"]
    )
    specs = specs_from_service(statics)
    noise = tuple(
        dataclasses.replace(x, bias_instability=factor * x.bias_instability) for x in truth.noise
    )
    seeds = run_seeds(21, runs)
    counts: dict[str, int] = {}
    pairs: dict[str, tuple[str, str]] = {}
    for k in range(runs):
        common, own = draw_stand_errors(service, seeds[k][1])
        tr = dataclasses.replace(truth, noise=noise, stand=common, position_stand=own)
        data = collect(statics, simulated_raw(statics, tr, k + 101), specs, quiet=True)
        pairs = pairs or planted_pairs(service, data.mean_inputs)
        cases = {"clean": dict(data.means)}
        for kind, (a, b) in pairs.items():
            swap = dict(data.means)
            swap[a], swap[b] = swap[b], swap[a]
            cases[f"{kind} swap {a}<->{b}"] = swap
            cases[f"{kind} copy {a}->{b}"] = {**data.means, b: data.means[a]}
            cases[f"{kind} copy {b}->{a}"] = {**data.means, a: data.means[b]}
        for label, means in cases.items():
            for rule, check in RULES.items():
                key = f"{label} [{rule}]"
                counts[key] = counts.get(key, 0) + _refused(check, service, means, data.mean_inputs)
    return counts


if __name__ == "__main__":
    names = (sys.argv[1] if len(sys.argv) > 1 else "bdus-d,bdus-v,bib").split(",")
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 400
    f = float(sys.argv[3]) if len(sys.argv) > 3 else 10.0
    for ex in names:
        for label, c in run(ex, n, f).items():
            print(f"{ex}: {f:g}x bias instability + stand errors, {label}: {c} of {n} refused")
        sys.stdout.flush()
