"""Stand offsets as nuisance parameters: does the regression then beat the canonical method?

    .venv/bin/python benchmarks/nuisance.py [--runs 40] [--jobs N] [--seed 1]
        [--examples bib bdus-d bdus-v | benchmarks/devices/NAME ...] [--varied]
        [--reference] [--bias-factor 1]
        [--out DIR [--chunk 10] [--report]] [--full]

Each example: `runs` simulated calibrations through the real pipeline
(`strapcal.analysis.montecarlo`), stand errors drawn from the service file's
accuracies under its stand-error model (common and per-position parts), and the
regression fitted with every estimable common offset asked for
(<accuracy estimate="psi-i psi-m psi-o chi rate">, the plan dropping what it cannot
observe). Printed per channel and parameter: the RMS error against the truth of the
regression (with the offsets estimated) and of the canonical method, their ratio
(goal ≤ 1 for every parameter) with its 95 % band by a paired bootstrap over the runs
(a ratio whose band holds 1 is within the runs' noise of 1), and the regression's
spread over its printed σ. Two columns test whether the regression is efficient
(`efficiency`): when it is the best linear unbiased estimate from these data, the
canonical error is the regression's plus a part uncorrelated with it, so the
correlation of the two errors equals the RMS ratio, and mixing in the canonical
estimate cannot help: "corr" and "mix z" (the z-score of that part's covariance with
the regression's error, |z| > 3 a measured inefficiency).
The same runs without estimation are given for reference with `--reference` (the
"without" column, else nan).
`--varied` uses benchmarks/montecarlo.py's varied truth instead of the shipped one.
`--bias-factor F` multiplies the truth's bias instability by F (the service file
keeps the datasheet figure): a unit above its datasheet.
`--out DIR` stores the runs in chunks of `--chunk` as they finish
(DIR/EXAMPLE-TRUTH-on-sSEED-NNNN.pkl, and -off- for the reference, by
montecarlo_chunked.run_chunks: run k takes `SeedSequence(seed).spawn(runs)[k]`, as in
one `run_montecarlo`); a stopped run goes on where it stopped, a larger `--runs` adds
runs, and the table is over every run stored; `--first K` starts at run K (a second
process can take the later chunks). `--report` only prints that table. `--full` adds
benchmarks/montecarlo.py's summary and table (spread/σ and coverage of every printed
parameter and K row, both methods). EXAMPLE may also be a device folder holding
service.xml and truth.xml (benchmarks/devices/NAME).

Measured 2026-12-17 (`--varied --runs 200 --seed 5 --jobs 1 --out DIR`, one example at a
time): regression RMS over canonical RMS ≤ 0.882 on all 33 parameters of bib and ≤ 0.854
on all 28 of bdus-d; on bdus-v 27 of 28 ≤ 0.990 and G3 β 1.015 (band 0.991–1.040, the
errors correlated at 0.987: equal within the runs); no |mix z| > 3; the regression's
spread/σ 0.884–1.115 (band 0.852–1.152). 200 runs took 804 s (bdus-d), 623 s (bdus-v)
and 1 471 s (bib) of one core.
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
import time
from pathlib import Path

import numpy as np
from strapcal.analysis.montecarlo.report import MonteCarloReport, run_montecarlo
from strapcal.analysis.montecarlo.runs import make_context, run_seeds
from strapcal.cli.demo import EXAMPLES
from strapcal.model.physical import NAMES
from strapcal.service import ServiceFile
from strapcal.service.loader import load_service_file
from strapcal.service.stand_model import ESTIMABLE
from strapcal.simulate.truth import Truth, load_truth

sys.path.insert(0, str(Path(__file__).parent))
from montecarlo_chunked import (  # noqa: E402
    _files,
    guarded_run,
    load_chunks,
    report_from,
    run_chunks,
)


def with_estimate(service: ServiceFile) -> ServiceFile:
    """`service` asking for every estimable offset with a common part and an accuracy."""
    names = tuple(n for n in ESTIMABLE if getattr(service.stand.accuracy, n) > 0.0)
    return dataclasses.replace(service, stand=dataclasses.replace(service.stand, estimate=names))


def scaled_bias(truth: Truth, factor: float) -> Truth:
    """`truth` with every channel's bias instability × `factor`."""
    noise = tuple(
        dataclasses.replace(n, bias_instability=n.bias_instability * factor) for n in truth.noise
    )
    return dataclasses.replace(truth, noise=noise)


def rms(report: MonteCarloReport, method: str) -> dict[str, np.ndarray]:
    """channel → (P,) RMS error against the truth (β relative, NAMES order)."""
    return {c: np.sqrt(np.mean(e**2, axis=0)) for c, e in report.errors[method].items()}


def ratio_band(reg: np.ndarray, can: np.ndarray, draws: int = 2000) -> tuple[float, float]:
    """The 95 % band of RMS(reg)/RMS(can) over the runs by a paired bootstrap (the
    same runs resampled for both methods: their errors are correlated)."""
    idx = np.random.default_rng(0).integers(0, reg.shape[0], (draws, reg.shape[0]))
    r = np.sqrt(np.mean(reg[idx] ** 2, axis=1) / np.mean(can[idx] ** 2, axis=1))
    lo, hi = np.percentile(r, [2.5, 97.5])
    return float(lo), float(hi)


def efficiency(reg: np.ndarray, can: np.ndarray) -> tuple[float, float]:
    """(corr, z) of the module doc over the runs: the correlation about the truth of
    the two methods' errors `reg`, `can` (runs,), and the z-score of mean(e_r·(e_c −
    e_r)) (0 in expectation for an efficient regression; negative: the canonical
    estimate holds information the regression leaves unused)."""
    d = can - reg
    prod = reg * d
    corr = float(np.mean(reg * can) / np.sqrt(np.mean(reg**2) * np.mean(can**2)))
    se = float(np.std(prod, ddof=1) / np.sqrt(prod.shape[0]))
    return corr, float(np.mean(prod) / se) if se > 0 else float("nan")


def compare(on: MonteCarloReport, off: MonteCarloReport | None, kinds: dict[str, str]) -> str:
    """The table of the module doc, worst ratio first, with the ratio's 95 % band
    (`ratio_band`); a last line counts the failures and the bands above 1."""
    reg, can = rms(on, "regression"), rms(on, "canonical")
    reg_off = rms(off, "regression") if off is not None else {}
    spread = {(r.channel, r.parameter): r.ratio for r in on.rows if r.method == "regression"}
    lines, worst = [], []
    for cid in reg:
        for k, name in enumerate(NAMES[kinds[cid]]):
            if cid not in can or not np.isfinite(can[cid][k]):
                continue
            ratio = reg[cid][k] / can[cid][k]
            before = reg_off[cid][k] / can[cid][k] if cid in reg_off else float("nan")
            e_r, e_c = on.errors["regression"][cid][:, k], on.errors["canonical"][cid][:, k]
            band, eff = ratio_band(e_r, e_c), efficiency(e_r, e_c)
            worst.append(
                (ratio, cid, name, reg[cid][k], can[cid][k], before, spread[cid, name], band, eff)
            )
    worst.sort(reverse=True)
    lines.append(
        f"{'channel':8} {'parameter':10} {'RMS reg':>11} {'RMS canon':>11} "
        f"{'reg/canon':>9} {'95% band':>13} {'without':>8} {'spread/σ':>8} {'corr':>6} "
        f"{'mix z':>6}"
    )
    for ratio, cid, name, r, c, before, sp, (lo, hi), (corr, z) in worst:
        lines.append(
            f"{cid:8} {name:10} {r:11.3e} {c:11.3e} {ratio:9.3f} {lo:6.3f}–{hi:<6.3f} "
            f"{before:8.3f} {sp:8.3f} {corr:6.3f} {z:6.2f}"
        )
    fails = sum(1 for w in worst if w[0] > 1.0)
    above = sum(1 for w in worst if w[7][0] > 1.0)
    inefficient = sum(1 for w in worst if abs(w[8][1]) > 3.0)
    lines.append(
        f"{fails} of {len(worst)} parameters with regression RMS > canonical RMS; "
        f"{above} with the whole 95 % band above 1; {inefficient} with |mix z| > 3"
    )
    return "\n".join(lines)


def chunked(
    service: ServiceFile, truth: Truth, prefix: Path, args: argparse.Namespace
) -> MonteCarloReport | None:
    """The runs of `service` stored under PREFIX-NNNN.pkl (made first unless
    `args.report`), as one report over every run stored; None below 2 runs."""
    ctx, notes = make_context(service, truth)
    if not args.report:
        seeds = run_seeds(args.seed, args.runs)
        run_chunks(prefix, guarded_run, ctx, seeds, args.chunk, args.jobs, args.first)
    estimates = load_chunks(prefix)
    return report_from(ctx, notes, estimates, args.seed) if len(estimates) >= 2 else None


def main() -> None:
    """Run each example with the offsets estimated (and without, `--reference`) and
    print the comparison."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", type=int, default=40)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=None)
    ap.add_argument("--examples", nargs="+", default=list(EXAMPLES))
    ap.add_argument("--varied", action="store_true", help="the varied truth of montecarlo.py")
    ap.add_argument("--reference", action="store_true", help="also the runs without estimation")
    ap.add_argument("--bias-factor", type=float, default=1.0, help="truth's σ_b × this")
    ap.add_argument("--out", help="store the runs in chunks in this folder (resumable)")
    ap.add_argument("--chunk", type=int, default=10)
    ap.add_argument("--first", type=int, default=0, help="with --out: run chunks from this run on")
    ap.add_argument("--report", action="store_true", help="only the table of the stored runs")
    ap.add_argument(
        "--full", action="store_true", help="also montecarlo.py's summary and table (every row)"
    )
    args = ap.parse_args()
    if args.report and not args.out:
        ap.error("--report reads the chunks of --out")
    for name in args.examples:
        service_path, truth_path = _files(name)  # a bundled example or a device folder
        sf = load_service_file(str(service_path))
        truth = load_truth(str(truth_path), sf)
        if args.varied:
            from montecarlo import varied_truth  # benchmarks/montecarlo.py beside this file

            truth = varied_truth(sf, truth)
        if args.bias_factor != 1.0:
            truth = scaled_bias(truth, args.bias_factor)
        t0 = time.perf_counter()
        off: MonteCarloReport | None = None
        if args.out:
            out = Path(args.out)
            out.mkdir(parents=True, exist_ok=True)
            stem = f"{Path(name).name}-{'varied' if args.varied else 'shipped'}"
            stem += f"-bias{args.bias_factor:g}" if args.bias_factor != 1.0 else ""
            on = chunked(with_estimate(sf), truth, out / f"{stem}-on-s{args.seed}", args)
            if args.reference:
                off = chunked(sf, truth, out / f"{stem}-off-s{args.seed}", args)
            if on is None:
                print(f"== {name}: fewer than 2 runs stored")
                continue
        else:
            on = run_montecarlo(with_estimate(sf), truth, args.runs, args.seed, args.jobs)
            if args.reference:
                off = run_montecarlo(sf, truth, args.runs, args.seed, args.jobs)
        kinds = {c.id: c.kind for c in sf.device.channels}
        print(
            f"== {name}: {on.runs} runs, stand model {sf.stand.error_model}, estimate "
            f"{' '.join(with_estimate(sf).stand.estimate)}, {time.perf_counter() - t0:.0f} s"
        )
        print(compare(on, off, kinds), flush=True)
        if args.full:  # every parameter and K row of both methods, as montecarlo.py has it
            from montecarlo import summary  # benchmarks/montecarlo.py beside this file
            from strapcal.cli.montecarlo import montecarlo_text

            print(summary(on))
            print(montecarlo_text(on), flush=True)
        print()


if __name__ == "__main__":
    main()
