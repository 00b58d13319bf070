"""Every pair of static positions of the gyro-only examples swapped (issue 15).

For each pair of bdus-d's and bdus-v's 24 static positions (276 each), the two
positions' data are exchanged and the run goes through the checks `calibrate`
makes before its fit on the whole plan. Counted: refused by the nominal rate
check (`fit.plausibility`), refused by the Earth-rate check (`fit.static_rates`),
accepted. For every pair the printed parameters are also recalibrated with the
Earth-rate check switched off (`tests/fuzz_refit`: the real fit and canonical
method), so the table shows what the check stops: swaps that move a printed
parameter by more than 5 printed σ, split by the check's own σ ratio.

Then false refusals: clean simulated runs (4 seeds) as shipped, with stand errors
drawn from the accuracies, and with a bias instability 10× the datasheet's.

Run: .venv/bin/python benchmarks/static_swaps.py  (≈ 1 min per example)
"""

from __future__ import annotations

import dataclasses
import itertools
import re
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

import strapcal.fit.plausibility as plausibility  # noqa: E402
from fuzz_refit import deviations, recalibrate, reference, splice  # noqa: E402
from fuzzkit import clean, read_alone, write_subset  # noqa: E402
from strapcal.analysis.montecarlo.runs import draw_stand_errors, run_seeds  # noqa: E402
from strapcal.errors import StrapcalError  # noqa: E402
from strapcal.fit.channels import specs_from_service  # noqa: E402
from strapcal.fit.collect import collect  # noqa: E402
from strapcal.fit.static_rates import check_static_rates  # noqa: E402
from strapcal.simulate.inmemory import simulated_raw  # noqa: E402
from test_truth_recovery import example  # noqa: E402

MARK = b"--- data ---\n"


def _swapped(c, a: str, b: str) -> dict[str, bytes]:
    if c.service.interface.layout.kind != "blocks":
        return {a: c.files[b], b: c.files[a]}
    cut = {n: c.files[n].index(MARK) + len(MARK) for n in (a, b)}
    head = {n: c.files[n][: cut[n]] for n in (a, b)}
    body = {n: c.files[n][cut[n] :] for n in (a, b)}
    return {a: head[a] + body[b], b: head[b] + body[a]}


def swaps(name: str) -> None:
    c, ref = clean(name), reference(name)
    static = [p.name for p in ref.service.plan.positions if p.kind == "static"]
    nominal = earth = accepted = 0
    harmful = {"stopped": 0, "passed": 0}
    weakest = []
    for a, b in itertools.combinations(static, 2):
        with tempfile.TemporaryDirectory() as tmp:
            sf = write_subset(c, _swapped(c, a, b), Path(tmp))
            data = splice(ref, read_alone(sf, Path(tmp)))
        real = plausibility.check_static_rates
        plausibility.check_static_rates = lambda *args: None  # the nominal check alone
        try:
            plausibility.check_plausible(ref.service, data.means, data.mean_inputs)
        except StrapcalError:
            nominal += 1
            continue
        finally:
            plausibility.check_static_rates = real
        try:
            check_static_rates(ref.service, data.means, data.mean_inputs)
            ratio, stopped = 0.0, False
            accepted += 1
        except StrapcalError as err:
            ratio = float(re.search(r"off by ([\d.]+)σ", str(err)).group(1))
            stopped = True
            earth += 1
        plausibility.check_static_rates = lambda *args: None  # what it stops
        try:
            worst = max(deviations(ref, recalibrate(ref, data)).values())
        finally:
            plausibility.check_static_rates = real
        if worst > 5.0:
            harmful["stopped" if stopped else "passed"] += 1
        weakest.append((ratio, round(worst, 2), a, b))
    weakest.sort()
    print(
        f"{name}: {len(static) * (len(static) - 1) // 2} swaps: {nominal} refused by the nominal "
        f"check, {earth} by the Earth-rate check, {accepted} accepted; moving a printed "
        f"parameter > 5σ: {harmful['stopped']} stopped, {harmful['passed']} passed"
    )
    print(f"  weakest (check σ ratio, worst printed |Δ|/σ, pair): {weakest[:6]}")


def false_refusals(name: str, seeds: int = 4) -> None:
    service, truth = example(name)
    specs = specs_from_service(service)
    ten = tuple(
        dataclasses.replace(n, bias_instability=10 * n.bias_instability) for n in truth.noise
    )
    for label in ("as shipped", "stand errors", "bias instability 10x"):
        refused = 0
        for seed in range(1, seeds + 1):
            tr = truth
            if label == "stand errors":
                common, own = draw_stand_errors(service, run_seeds(21, seed)[seed - 1][1])
                tr = dataclasses.replace(truth, stand=common, position_stand=own)
            elif label.startswith("bias"):
                tr = dataclasses.replace(truth, noise=ten)
            data = collect(service, simulated_raw(service, tr, seed + 10), specs, quiet=True)
            try:
                check_static_rates(service, data.means, data.mean_inputs)
            except StrapcalError:
                refused += 1
        print(f"{name}: clean runs {label}: {refused} of {seeds} refused")


if __name__ == "__main__":
    for ex in sys.argv[1:] or ["bdus-d", "bdus-v"]:
        swaps(ex)
    for ex in sys.argv[1:] or ["bdus-d", "bdus-v", "bib"]:
        false_refusals(ex)
