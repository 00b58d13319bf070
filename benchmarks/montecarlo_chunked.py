"""The Monte Carlo of `benchmarks/montecarlo.py` in chunks that survive an interruption.

    .venv/bin/python benchmarks/montecarlo_chunked.py run EXAMPLE|FOLDER --out DIR
        [--runs 200] [--chunk 10] [--seed 1] [--jobs 2] [--shipped]
    .venv/bin/python benchmarks/montecarlo_chunked.py report EXAMPLE --out DIR [--shipped]

`run` works through the runs of `strapcal.analysis.montecarlo` (the same seeds as one
`run_montecarlo(…, runs, seed)`: run k takes `SeedSequence(seed).spawn(runs)[k]`) in
chunks of `chunk`, each stored as DIR/EXAMPLE-kind-NNNN.pkl as soon as it is done
(one run's estimates and the σ its results file prints, both methods). `report`
reads every stored chunk and prints the table of `benchmarks/montecarlo.py` over
the runs done so far, with their number. FOLDER (instead of a bundled example's
name) holds a device's service.xml and truth.xml, e.g. benchmarks/devices/skew5;
its runs are stored under the folder's name. Chunks are independent runs; the report
is the one a single call over the same runs would give.
"""

from __future__ import annotations

import argparse
import pickle
import sys
import time
from pathlib import Path

import numpy as np
from strapcal.analysis.montecarlo.parallel import parallel_map
from strapcal.analysis.montecarlo.report import MonteCarloReport, _factors, _rows, _stack, _units
from strapcal.analysis.montecarlo.runs import draw_stand_errors, make_context, one_run, run_seeds
from strapcal.cli.demo import example_file
from strapcal.cli.montecarlo import montecarlo_text
from strapcal.errors import StrapcalError
from strapcal.results import STAND_PARAMETERS
from strapcal.service.loader import load_service_file
from strapcal.service.stand_model import variance_split
from strapcal.simulate.truth import load_truth

sys.path.insert(0, str(Path(__file__).parent))
from montecarlo import summary, varied_truth  # noqa: E402


def guarded_run(ctx, seeds):  # type: ignore[no-untyped-def]
    """`one_run`, or the message of the StrapcalError that stopped the run: a failing
    run is counted and named in the report, never dropped silently, and does not
    take its chunk's other runs down with it."""
    try:
        return one_run(ctx, seeds)
    except StrapcalError as exc:
        return f"{exc}"


def stored_indices(prefix):  # type: ignore[no-untyped-def]
    """The run numbers k of the runs `load_chunks(prefix)` returns, in the same order."""
    done = []
    for path in sorted(prefix.parent.glob(f"{prefix.name}-*.pkl")):
        start = int(path.stem.rsplit("-", 1)[1])
        runs = pickle.loads(path.read_bytes())
        done += [start + k for k, e in enumerate(runs) if not isinstance(e, str)]
    return done


def common_draws_line(service, seed, indices) -> str:  # type: ignore[no-untyped-def]
    """The sample sd of the common stand offsets' normals over runs `indices` of
    `seed`: every channel's parameter carried by one offset shares that one χ² draw
    (benchmarks/draw_conditioned.py); empty without a common part."""
    acc, model = service.stand.accuracy, service.stand.error_model
    names = [n for n in STAND_PARAMETERS if getattr(acc, n) and variance_split(model, n)[0]]
    if not names or len(indices) < 2:
        return ""
    seeds = run_seeds(seed, max(indices) + 1)  # run k's seed does not depend on the count
    z = []
    for k in indices:
        common, _ = draw_stand_errors(service, seeds[k][1])
        z.append(
            [
                getattr(common, n) / (getattr(acc, n) * np.sqrt(variance_split(model, n)[0]))
                for n in names
            ]
        )
    sd = np.std(np.array(z), axis=0, ddof=1)
    return (
        "common stand draws of these runs, sample sd of each offset's normals (a parameter"
        " carried by one offset reads spread/σ ≈ its sd): "
        + ", ".join(f"{n} {v:.3f}" for n, v in zip(names, sd))
    )


def _files(name: str) -> tuple[Path, Path]:
    """(service, truth) of a bundled example, or of a folder holding service.xml and
    truth.xml (a device outside examples/, e.g. benchmarks/devices/skew5)."""
    folder = Path(name)
    if folder.is_dir():
        return folder / "service.xml", folder / "truth.xml"
    return example_file(name, "service.xml"), example_file(name, "truth.xml")


def _context(name: str, shipped: bool):  # type: ignore[no-untyped-def]
    service, truth_file = _files(name)
    sf = load_service_file(str(service))
    truth = load_truth(str(truth_file), sf)
    if not shipped:
        truth = varied_truth(sf, truth)
    return make_context(sf, truth)


def run_chunks(prefix, fn, ctx, seeds, chunk, jobs, first=0):  # type: ignore[no-untyped-def]
    """`fn(ctx, seed)` over `seeds` in chunks of `chunk`, each stored as
    PREFIX-NNNN.pkl (NNNN its first run) as soon as it is done; chunks already stored
    are skipped, and so are those before run `first`."""
    for start in range(first - first % chunk, len(seeds), chunk):
        path = Path(f"{prefix}-{start:04d}.pkl")
        if path.exists():
            continue
        t0 = time.perf_counter()
        part = list(parallel_map(fn, ctx, seeds[start : start + chunk], jobs))
        tmp = path.with_suffix(".tmp")
        tmp.write_bytes(pickle.dumps(part))
        tmp.replace(path)
        print(f"{path.name}: {len(part)} runs, {time.perf_counter() - t0:.0f} s", flush=True)


def load_chunks(prefix):  # type: ignore[no-untyped-def]
    """Every run stored under PREFIX-*.pkl in run order; a run that failed (stored as
    its message) is printed with its number and left out."""
    done, failed = [], []
    for path in sorted(prefix.parent.glob(f"{prefix.name}-*.pkl")):
        start = int(path.stem.rsplit("-", 1)[1])
        for k, e in enumerate(pickle.loads(path.read_bytes())):
            (failed.append((start + k, e)) if isinstance(e, str) else done.append(e))
    for k, message in failed:
        print(f"run {k} failed (left out): {message}")
    return done


def report_from(ctx, notes, estimates, seed):  # type: ignore[no-untyped-def]
    """The MonteCarloReport of `run_montecarlo` over stored `estimates` (runs in order)."""
    runs = len(estimates)
    errors, truth = _stack(ctx, estimates)
    sigmas = {
        m: {c: np.array([e.sigmas[m][c] for e in estimates]) for c in estimates[0].sigmas[m]}
        for m in ("regression", "canonical")
    }
    rows = _rows(ctx, errors, sigmas, _units(ctx), runs, truth, _factors(estimates, sigmas))
    degrees = {s.channel: int(s.degree or 0) for s in ctx.specs}
    return MonteCarloReport(runs, seed, rows, errors, degrees, notes)


def main() -> None:
    """`run` or `report` (module doc)."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("what", choices=("run", "report"))
    ap.add_argument("example")
    ap.add_argument("--out", required=True)
    ap.add_argument("--runs", type=int, default=200)
    ap.add_argument("--chunk", type=int, default=10)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--shipped", action="store_true")
    args = ap.parse_args()
    kind = "shipped" if args.shipped else "varied"
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    ctx, notes = _context(args.example, args.shipped)
    label = Path(args.example).name  # a folder's name, or the example's
    if args.what == "run":
        prefix = out / f"{label}-{kind}-s{args.seed}"
        run_chunks(prefix, guarded_run, ctx, run_seeds(args.seed, args.runs), args.chunk, args.jobs)
        return
    estimates = load_chunks(out / f"{label}-{kind}-s{args.seed}")
    runs = len(estimates)
    if runs < 2:
        raise SystemExit(f"{label}: {runs} runs stored, need at least 2")
    report = report_from(ctx, notes, estimates, args.seed)
    print(f"== {label}: {runs} runs, {kind} truth, stand model {ctx.service.stand.error_model}")
    print(summary(report))
    line = common_draws_line(
        ctx.service, args.seed, stored_indices(out / f"{label}-{kind}-s{args.seed}")
    )
    if line:
        print(line)
    print(montecarlo_text(report))


if __name__ == "__main__":
    main()
