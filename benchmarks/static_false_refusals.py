"""The Earth-rate swap check (`strapcal.fit.static_rates`) on simulated runs: how often
is a clean run refused, and how often is a planted swap or copy let through?

Both rules on the same runs: before, the fixed 5σ limit on the datasheet σ or the
statics' MAD scatter (`static_rates_5sigma.py`, main at 15c8c87); after, the
pair-deletion F test. Clean runs: stand errors drawn from the accuracies and a bias
instability FACTOR× the datasheet's. Planted on each run's position means: a heading
swap (two statics of one face, the first such pair of the plan), a face swap (the
first pair whose gravity differs), and each of the two copies (one position's data
over the other's).

    .venv/bin/python benchmarks/static_false_refusals.py [CASES] [RUNS] [FACTOR|VARIANT]
        [--after]
    (default: bdus-d,bdus-v,bib 400 10; ≈ 0.05 s CPU a bdus run, 0.3 s a bib run)

CASES: examples or device folders (benchmarks/devices/skew5); a number FACTOR scales
the truth's bias instability, a VARIANT is one of `clean_cases.VARIANTS` (the
datasheet's ×10, correlation times 3 s / 1000 s, the varied truth) or carriedTAU (the
datasheet's ×10 carried over from position to position with correlation time TAU s,
`carried_bias`). `--after`: the
current rule only. The clean line quotes the rate with its binomial interval
against ALPHA.

Measured 2026-12-16, 400 runs each, refused (before → after, α = 0.05 % a run):
* 10× bias instability, clean: bdus-d 9 → 1, bdus-v 10 → 0, bib 0 → 0.
  bdus-v, bib: every planted kind 400 → 400. bdus-d (its noise a third of the Earth
  rate): heading swap 19 → 0, heading copies 5, 9 → 0, 0; face swap 69 → 15, face
  copies 122, 143 → 28, 26 (partly the old rule's 2 % false refusals; the F limit on
  an estimated scale needs 6.6–9σ where the old rule took 5σ).
* 1× (the datasheet's): clean 0 → 0, every planted kind 400 → 400 in all three.
Runs 400 on (the same seeds, RUNS larger) at α = 0.1 % refused 3 more of 1737+ bdus-d
and 2 of 1573+ bdus-v runs; re-checked at 0.05 %, 0 and 1 of them stay.

Measured 2026-12-17 (`--after`, stand errors drawn; clean refused at 0.05 %, at
α = 1 % in brackets), the current rule: bi10 (400 runs) bdus-d 1 (5), bdus-v 0 (8),
skew5 0 (2); bib 0 (0) of 200; carried1000 and carried30 on bdus-v (100 runs) 0 (0),
0 (1). A candidate rule fitting the scale and axis errors'
Earth-rate pattern (branch h64 commit 57fa60b, backed out): bi10 (400) 0 (4), 0 (4),
0 (5); 200 runs each of 1×, tau3, varied, tau1000 on bdus-d / bdus-v / skew5: 0 refused
but skew5 tau1000 1. Its price: bdus-d at 10× face swap 15 → 0, face copies 28, 26 →
15, 13 of 400; mems6 at 10× face swap 21 of 30 (70 %) → 16 of 100 (16 %); at 1× every
kind refused.

Measured 2026-12-17 (`bdus-v 4000 varied --after`), after one run of the 200-run
varied Monte Carlo (seed 12) was refused by this check: clean 3 of 4000 (0.075 %, 95 %
CI 0.016–0.22 %) at α = 0.05 %, 46 (1.15 %, 0.84–1.53 %) at 1 %, 202 (5.05 %,
4.39–5.77 %) at 5 %: the check refuses clean runs at its stated rate, under the varied
truth's 10× bias instability too; every planted kind 4000 of 4000.
"""

from __future__ import annotations

import dataclasses
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from clean_cases import case, label, rate_text, vary  # noqa: E402
from fuzzkit import subset_service  # noqa: E402
from static_rates_5sigma import check_static_rates as before  # noqa: E402
from strapcal.analysis.montecarlo.runs import draw_stand_errors, run_seeds  # noqa: E402
from strapcal.errors import StrapcalError  # noqa: E402
from strapcal.fit.channels import specs_from_service  # noqa: E402
from strapcal.fit.collect import collect  # noqa: E402
from strapcal.fit.static_pairs import ALPHA  # noqa: E402
from strapcal.fit.static_rates import check_static_rates  # noqa: E402
from strapcal.simulate.inmemory import simulated_raw  # noqa: E402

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


LADDER = (0.05, 0.01)  # larger false-refusal rates the clean runs are also tested at: the
# F tests' bound holds at every α, and a rate of a few % is seen in a few hundred runs


def _refused_at(alpha: float, service, means, mean_inputs) -> bool:  # type: ignore[no-untyped-def]
    """The current rule with `static_pairs.ALPHA` set to `alpha` for one call."""
    from strapcal.fit import static_pairs

    old, static_pairs.ALPHA = static_pairs.ALPHA, alpha
    try:
        return _refused(check_static_rates, service, means, mean_inputs)
    finally:
        static_pairs.ALPHA = old


def carried_bias(service, truth, tau: float, rng: np.random.Generator) -> dict[str, np.ndarray]:  # type: ignore[no-untyped-def]
    """Per static position, a gyro bias (reading units, device order) that continues
    from position to position: a Gauss–Markov process of the truth's bias
    instability and correlation time `tau` (s) sampled at each static's mid-time on
    the plan's timeline (positions end to end; the bias is taken as constant over a
    dwell, which holds for tau ≫ the dwells). The simulator draws every position's
    bias afresh; a real unit's bias does not restart when the table moves."""
    t, mid = 0.0, {}
    for p in service.plan.positions:
        mid[p.name] = t + p.duration / 2.0
        t += p.duration
    names = [p.name for p in service.plan.positions if p.kind == "static"]
    times = np.array([mid[n] for n in names])
    corr = np.exp(-np.abs(times[:, None] - times[None, :]) / tau)
    L = np.linalg.cholesky(corr + 1e-12 * np.eye(len(names)))
    out = np.zeros((len(names), len(service.device.channels)))
    for c, (ch, tc, n) in enumerate(zip(service.device.channels, truth.channels, truth.noise)):
        if ch.kind == "gyro":
            out[:, c] = n.bias_instability / tc.beta * (L @ rng.standard_normal(len(names)))
    return {n: out[k] for k, n in enumerate(names)}


def run(name: str, runs: int, factor: float | str, rules=RULES) -> dict[str, int]:  # type: ignore[no-untyped-def]
    """Refused counts of `runs` clean runs of case `name` and of each planted kind;
    `factor` a number (the truth's bias instability ×) or a `clean_cases` variant."""
    service, truth = case(name)
    # The statics alone are simulated: each position's noise has its own seed, so
    # their means are the whole run's bit for bit (checked on one run of each
    # example), at a tenth of the time.
    statics = subset_service(
        service, [p.name for p in service.plan.positions if p.kind == "static"]
    )
    specs = specs_from_service(statics)
    carried = isinstance(factor, str) and factor.startswith("carried")
    if carried:
        # the bias instability 10× the datasheet's, carried over from position to
        # position (carried_bias) instead of drawn afresh in each
        tau = float(str(factor)[len("carried") :])
        truth = vary(service, truth, "bi10")
        gm = truth.noise
        noise = tuple(
            dataclasses.replace(x, bias_instability=0.0) if ch.kind == "gyro" else x
            for ch, x in zip(service.device.channels, truth.noise)
        )
    elif isinstance(factor, str):
        truth = vary(service, truth, factor)
        noise = truth.noise
    else:
        noise = tuple(
            dataclasses.replace(x, bias_instability=factor * x.bias_instability)
            for x in truth.noise
        )
    seeds = run_seeds(21, runs)
    counts: dict[str, int] = {}
    pairs: dict[str, tuple[str, str]] = {}
    for k in range(runs):
        common, own = draw_stand_errors(service, seeds[k][1])
        tr = dataclasses.replace(truth, noise=noise, stand=common, position_stand=own)
        data = collect(statics, simulated_raw(statics, tr, k + 101), specs, quiet=True)
        if carried:
            extra = carried_bias(
                service, dataclasses.replace(truth, noise=gm), tau, np.random.default_rng(k + 7)
            )
            data = dataclasses.replace(
                data, means={n: np.asarray(m) + extra.get(n, 0.0) for n, m in data.means.items()}
            )
        pairs = pairs or planted_pairs(service, data.mean_inputs)
        cases = {"clean": dict(data.means)}
        for kind, (a, b) in pairs.items():
            swap = dict(data.means)
            swap[a], swap[b] = swap[b], swap[a]
            cases[f"{kind} swap {a}<->{b}"] = swap
            cases[f"{kind} copy {a}->{b}"] = {**data.means, b: data.means[a]}
            cases[f"{kind} copy {b}->{a}"] = {**data.means, a: data.means[b]}
        for a in LADDER:
            key = f"clean at alpha {a:g}"
            counts[key] = counts.get(key, 0) + _refused_at(a, service, data.means, data.mean_inputs)
        for name_, means in cases.items():
            for rule, check in rules.items():
                key = f"{name_} [{rule}]"
                counts[key] = counts.get(key, 0) + _refused(check, service, means, data.mean_inputs)
    return counts


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    names = (args[0] if args else "bdus-d,bdus-v,bib").split(",")
    n = int(args[1]) if len(args) > 1 else 400
    v = args[2] if len(args) > 2 else "10"
    f: float | str = float(v) if v.replace(".", "", 1).isdigit() else v
    what = f"{f:g}x bias instability" if isinstance(f, float) else f"truth {f}"
    chosen = {"after": check_static_rates} if "--after" in sys.argv else RULES
    for ex in names:
        for key, c in run(ex, n, f, chosen).items():
            bound = float(key.split()[-1]) if key.startswith("clean at") else ALPHA
            text = rate_text(c, n, bound) if key.startswith("clean") else f"{c} of {n} refused"
            print(f"{label(ex)}: {what} + stand errors, {key}: {text}")
        sys.stdout.flush()
