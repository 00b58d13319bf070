"""The bias instability the two paths take for a unit at or above its datasheet.

    .venv/bin/python benchmarks/nuisance_bias_rule.py [--example bdus-v] [--runs 5]
        [--bias-factor 2] [--seed 1]

Runs k = 0 … runs−1 of `benchmarks/nuisance.py` (stand offsets estimated; the
truth's bias instability × `bias-factor`, the service file's datasheet figure
unchanged) are calibrated once each. Per run and channel it prints the σ_b
(reading units) of the main path (strapcal.analysis.uncertainty: the larger of the
datasheet and the projected estimate, strapcal.analysis.bias_projection) and of the
joint fit (strapcal.analysis.nuisance_bias: the same rule with the estimated offsets'
patterns projected out), against the truth's. The last lines
count, per path, the channel-runs that kept the datasheet figure.
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

import numpy as np
import strapcal.analysis.nuisance as NU
from strapcal.analysis.montecarlo.runs import draw_stand_errors, make_context, run_seeds
from strapcal.analysis.pipeline import calibrate
from strapcal.cli.demo import example_file
from strapcal.service.loader import load_service_file
from strapcal.simulate.inmemory import simulated_raw
from strapcal.simulate.truth import load_truth

sys.path.insert(0, str(Path(__file__).parent))
from nuisance import scaled_bias, with_estimate  # noqa: E402


def main() -> None:
    """Print the table of the module doc."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--example", default="bdus-v")
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--bias-factor", type=float, default=2.0)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    sf = with_estimate(load_service_file(str(example_file(args.example, "service.xml"))))
    truth = scaled_bias(
        load_truth(str(example_file(args.example, "truth.xml")), sf), args.bias_factor
    )
    ctx, _ = make_context(sf, truth)
    seen: list[tuple[list[float], list[float], list[float]]] = []
    original = NU.estimate_stand

    def recording(service, design, fits, notes=None):  # type: ignore[no-untyped-def]
        out, est = original(service, design, fits, notes)
        chans = [f for f in fits if f.kind in ("accelerometer", "gyro")]
        floors = [  # the joint fit's floor: datasheet ⊕ quantisation (strapcal.analysis.nuisance)
            float(np.hypot(sheet[f.channel], f.quantisation)) for f in chans
        ]
        done = [f for f in out if f.kind in ("accelerometer", "gyro")]
        seen.append(([f.position_bias for f in chans], [f.position_bias for f in done], floors))
        return out, est

    NU.estimate_stand = recording  # stand_offsets looks it up at call time
    chans = [c for c in sf.device.channels if c.kind in ("accelerometer", "gyro")]
    true_b = {
        c.id: n.bias_instability / abs(c.scale)
        for c, n in zip(sf.device.channels, truth.noise)
        if c.kind in ("accelerometer", "gyro")
    }
    sheet = {c.id: c.bias_instability / abs(c.scale) for c in chans}
    print(
        f"== {args.example}: truth σ_b = {args.bias_factor:g} × datasheet; "
        "σ_b in reading units: main path / joint fit (truth, datasheet)"
    )
    kept = {"main": 0, "joint": 0}
    total = 0
    for k, (sim_seed, stand_seq) in enumerate(run_seeds(args.seed, args.runs)):
        common, own = draw_stand_errors(sf, stand_seq)
        raw = simulated_raw(
            sf, dataclasses.replace(truth, stand=common, position_stand=own), sim_seed
        )
        seen.clear()
        calibrate(sf, raw, True, [], ctx.specs, with_budget=False)
        before, after, floors = seen[-1]
        cells = []
        for c, main_b, joint_b, floor in zip(chans, before, after, floors):
            # the main path's floor is the datasheet's position bias, the joint fit's
            # datasheet ⊕ quantisation: "kept" = within 1e-9 of the floor
            kept["main"] += bool(main_b <= max(sheet[c.id], floor) * (1 + 1e-9))
            kept["joint"] += bool(joint_b <= floor * (1 + 1e-9))
            total += 1
            cells.append(f"{c.id} {main_b:.3g}/{joint_b:.3g}")
        print(f"run {k}: " + "  ".join(cells), flush=True)
    print("truth " + "  ".join(f"{c} {v:.3g}" for c, v in true_b.items()))
    print("datasheet " + "  ".join(f"{c} {v:.3g}" for c, v in sheet.items()))
    print(
        f"kept the datasheet: main path {kept['main']} of {total}, joint fit "
        f"{kept['joint']} of {total} channel-runs"
    )


if __name__ == "__main__":
    main()
