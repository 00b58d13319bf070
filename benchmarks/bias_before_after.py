"""Monte Carlo of the printed σ before and after the bias estimate's projection, same runs.

    .venv/bin/python benchmarks/bias_before_after.py run EXAMPLE --out DIR
        [--runs 60] [--chunk 5] [--seed 1] [--jobs 1] [--first 0]
    .venv/bin/python benchmarks/bias_before_after.py report EXAMPLE --out DIR

The projection of the stand's patterns out of the static residuals
(strapcal.analysis.bias_projection) changes no estimate, only the data's bias
instability and so the printed σ. Each run of `benchmarks/montecarlo_chunked.py`
(same seeds: run k takes `SeedSequence(seed).spawn(runs)[k]`, varied truth) is
simulated once and calibrated twice: as now, and with M = I (the plain sum of
squares of the static residuals, the estimate before). Chunks are stored as they
finish (DIR/EXAMPLE-pair-sSEED-NNNN.pkl); `report` prints the table of
`benchmarks/montecarlo.py` for both over the runs done, with their number.
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

import numpy as np
from strapcal.analysis import bias_projection as BP
from strapcal.analysis.montecarlo.runs import calibrated, draw_stand_errors, run_seeds
from strapcal.cli.montecarlo import montecarlo_text
from strapcal.errors import StrapcalError
from strapcal.simulate.inmemory import simulated_raw

sys.path.insert(0, str(Path(__file__).parent))
from montecarlo import summary  # noqa: E402
from montecarlo_chunked import _context, load_chunks, report_from, run_chunks  # noqa: E402


def pair_run(ctx, seeds):  # type: ignore[no-untyped-def]
    """(after, before) RunEstimates of one run, or the StrapcalError's message."""
    sim_seed, stand_seq = seeds
    common, own = draw_stand_errors(ctx.service, stand_seq)
    truth = dataclasses.replace(ctx.truth, stand=common, position_stand=own)
    try:
        raw = simulated_raw(ctx.service, truth, sim_seed)
        after = calibrated(ctx, raw)
        saved = BP.StaticModel.projection
        BP.StaticModel.projection = lambda self, keep, datasheet: np.eye(int(keep.sum()))
        try:
            before = calibrated(ctx, raw)
        finally:
            BP.StaticModel.projection = saved
    except StrapcalError as exc:
        return f"{exc}"
    return after, before


def _report(ctx, notes, estimates, label: str, seed: int) -> None:  # type: ignore[no-untyped-def]
    report = report_from(ctx, notes, estimates, seed)
    print(
        f"== {label}: {report.runs} runs, varied truth, stand model {ctx.service.stand.error_model}"
    )
    print(summary(report))
    print(montecarlo_text(report))
    print()


def main() -> None:
    """`run` or `report` (module doc)."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("what", choices=("run", "report"))
    ap.add_argument("example")
    ap.add_argument("--out", required=True)
    ap.add_argument("--runs", type=int, default=60)
    ap.add_argument("--chunk", type=int, default=5)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--first", type=int, default=0, help="run chunks from this run on")
    args = ap.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    ctx, notes = _context(args.example, False)
    if args.what == "run":
        seeds = run_seeds(args.seed, args.runs)
        prefix = out / f"{args.example}-pair-s{args.seed}"
        run_chunks(prefix, pair_run, ctx, seeds, args.chunk, args.jobs, args.first)
        return
    pairs = load_chunks(out / f"{args.example}-pair-s{args.seed}")
    if len(pairs) < 2:
        raise SystemExit(f"{args.example}: {len(pairs)} runs stored, need at least 2")
    same = sum(
        all(np.array_equal(a.sigmas[m][c], b.sigmas[m][c]) for m in a.sigmas for c in a.sigmas[m])
        for a, b in pairs
    )
    print(f"{args.example}: {same} of {len(pairs)} runs print the same σ (1e-12) before and after")
    _report(ctx, notes, [a for a, _ in pairs], f"{args.example} after", args.seed)
    _report(ctx, notes, [b for _, b in pairs], f"{args.example} before", args.seed)


if __name__ == "__main__":
    main()
