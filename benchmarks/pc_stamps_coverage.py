"""Does the printed σ hold for PC-stamped data? A coverage Monte Carlo under stamp latency.

    .venv/bin/python benchmarks/pc_stamps_coverage.py run [CASE] --out DIR [--runs 100]
        [--means 0,1,3,5] [--rate 0.02] [--burst 4] [--seed 1] [--chunk 10] [--shipped]
    .venv/bin/python benchmarks/pc_stamps_coverage.py report [CASE] --out DIR [...]
    .venv/bin/python benchmarks/pc_stamps_coverage.py run bib --out DIR --runs 40 \
        --means 0,1:0:50,10:0:50,1:0.5:50        # PC stamps: rounding, drift, jitter

`run`: the runs of `benchmarks/montecarlo_chunked.py` (the same seeds: run k takes
`run_seeds(seed, runs)[k]`, stand errors drawn from the accuracies under the service
file's stand-error model, by default the varied truth of `benchmarks/montecarlo.py`),
each calibrated as `strapcal calibrate` does (`montecarlo.runs.calibrated`, both
methods) once per latency row: row 0 is the run as simulated (stamps on time); row m
adds to every stamp of every position the latency of `benchmarks/pc_stamps.py` (a
uniform ±q_t/2 jitter, and with probability `--rate` per sample a burst of 1..`--burst`
consecutive stamps late by an exponential of mean m ms; never the first stamp) before
the field's rounding (on bib's exact 100 ms grid at a 1 ms field the ±q_t/2 jitter is
rounded away: those rows carried the late stamps alone). A row 'Q:J:C' instead has the
simulator write the stamps as a PC does (`strapcal.simulate.pc_stamps`: the true
instants of a device clock C ppm off the PC's, a Gaussian jitter of σ J ms, rounded to
Q ms), with no late stamps. The latency of run k, row m is drawn from its own seed
(77 000, k, m in µs), so rows differ only in their latency. Stored per row in chunks
of `--chunk` runs (DIR/CASE-kind-sSEED-mM-NNNN.pkl: each run's estimates and the σ its
results file prints, the number of repaired stamps' warnings, or the refusal's text).

`report`: per row, over the runs stored, each parameter's spread/printed σ against the
χ² band for the run count (`montecarlo.report.spread_band`), |bias|/σ, coverage of the
printed U = k·σ (k the results file's) against its binomial floor, and the paired
shift: sd over the runs of (estimate in row m − estimate in row 0, the same run) over
the printed σ. The paired shift isolates the latency's own error: with it in the σ
the ratio would be √(1 + shift²) times row 0's, so a shift of 0.2 moves the ratio by
2 % (inside the band at 100 runs), a shift of 0.5 by 12 %.
"""

from __future__ import annotations

import argparse
import dataclasses
import pickle
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from montecarlo_chunked import _context, report_from  # noqa: E402
from pc_stamps import Q_T, latency  # noqa: E402
from strapcal.analysis.montecarlo.report import bias_limit, coverage_floor, spread_band  # noqa: E402
from strapcal.analysis.montecarlo.runs import calibrated, drawn_truth, run_seeds  # noqa: E402
from strapcal.errors import StrapcalError  # noqa: E402
from strapcal.readers.samples import PositionSamples  # noqa: E402
from strapcal.simulate.inmemory import simulated_raw  # noqa: E402
from strapcal.simulate.pc_stamps import PcStamps  # noqa: E402


def _late_stamps(samples: PositionSamples, late: np.ndarray) -> PositionSamples:
    """`samples` with each stamp's latency `late` (s, per sample of the position) added
    and rounded to Q_T, chunk by chunk (the latency of a chunk's own samples)."""

    def chunks():  # type: ignore[no-untyped-def]
        at = 0
        for c in samples.chunks():
            extra = late[at : at + len(c)]
            at += len(c)
            t = np.rint((c.time + extra) / Q_T) * Q_T
            yield dataclasses.replace(c, time=t)

    return dataclasses.replace(samples, _chunks=chunks)


def stamps_of(row: str) -> PcStamps | None:
    """The PC stamps of a `--stamps` row 'Q:J:C' (q_t ms, σ_j ms, clock ppm), None for a
    latency row (a number, ms)."""
    if ":" not in row:
        return None
    q, j, c = (float(x) for x in row.split(":"))
    return PcStamps(q * 1e-3, j * 1e-3, c * 1e-6)


def stamped_run(ctx, k: int, seeds, row: str, rate: float, burst: int):  # type: ignore[no-untyped-def]
    """Run k's raw data (as `montecarlo.runs.one_run` simulates it) with the latency of
    row `row` (module doc; 0: as simulated), or its stamps drawn by the simulator
    (`strapcal.simulate.pc_stamps`, a row 'Q:J:C')."""
    sim_seed, stand_seq = seeds
    truth = dataclasses.replace(
        drawn_truth(ctx.service, ctx.truth, stand_seq), stamps=stamps_of(row)
    )
    raw = simulated_raw(ctx.service, truth, sim_seed)
    mean_ms = 0.0 if truth.stamps is not None else float(row)
    if mean_ms <= 0.0:
        return raw
    rng = np.random.default_rng([77_000, k, int(round(mean_ms * 1000))])
    positions = []
    for pos, samples in zip(ctx.service.plan.positions, raw.positions):
        n = max(int(round(pos.duration * ctx.service.interface.sample_rate)), 1) + 8
        jitter = rng.uniform(-0.5 * Q_T, 0.5 * Q_T, n)
        jitter[0] = 0.0
        lat, _ = latency(n, rng, mean_ms * 1e-3, rate, burst)
        positions.append(_late_stamps(samples, jitter + lat))
    raw.positions = positions
    return raw


def one(ctx, k, seeds, mean_ms, rate, burst):  # type: ignore[no-untyped-def]
    """(estimates, stamp warnings) of run k in row `mean_ms`, or the refusal's text."""
    raw = stamped_run(ctx, k, seeds, mean_ms, rate, burst)
    try:
        est = calibrated(ctx, raw)
    except StrapcalError as exc:
        return f"{exc}"
    return est, sum("time stamp" in w for w in raw.warnings)


def _prefix(out: Path, args, row: str) -> Path:  # type: ignore[no-untyped-def]
    kind = "shipped" if args.shipped else "varied"
    tag = f"m{float(row):g}" if stamps_of(row) is None else "q" + row.replace(":", "_")
    return out / f"{Path(args.case).name}-{kind}-s{args.seed}-{tag}"


def run(args) -> None:  # type: ignore[no-untyped-def]
    """Store every row's runs in chunks (module doc); chunks already stored are kept."""
    ctx, _ = _context(args.case, args.shipped)
    seeds = run_seeds(args.seed, args.runs)
    for start in range(0, args.runs, args.chunk):
        for mean in args.means:
            path = Path(f"{_prefix(Path(args.out), args, mean)}-{start:04d}.pkl")
            if path.exists():
                continue
            t0 = time.perf_counter()
            ks = range(start, min(start + args.chunk, args.runs))
            part = [one(ctx, k, seeds[k], mean, args.rate, args.burst) for k in ks]
            path.with_suffix(".tmp").write_bytes(pickle.dumps(part))
            path.with_suffix(".tmp").replace(path)
            print(f"{path.name}: {len(part)} runs, {time.perf_counter() - t0:.0f} s", flush=True)


def load(prefix: Path) -> dict[int, object]:
    """Run number → (estimates, warnings) or refusal text, over the stored chunks."""
    got: dict[int, object] = {}
    for path in sorted(prefix.parent.glob(f"{prefix.name}-*.pkl")):
        start = int(path.stem.rsplit("-", 1)[1])
        for j, e in enumerate(pickle.loads(path.read_bytes())):
            got[start + j] = e
    return got


def report(args) -> None:  # type: ignore[no-untyped-def]
    """Print each row's table (module doc) over the runs stored in every row."""
    ctx, notes = _context(args.case, args.shipped)
    rows = {m: load(_prefix(Path(args.out), args, m)) for m in args.means}
    common = sorted(set.intersection(*(set(r) for r in rows.values())))
    ok = [k for k in common if all(not isinstance(rows[m][k], str) for m in args.means)]
    n = len(ok)
    if n < 2:
        raise SystemExit(f"{n} runs stored in every row, need at least 2")
    low, high = spread_band(n)
    floor, blim = coverage_floor(n), bias_limit(n)
    base = args.means[0]
    print(
        f"== {Path(args.case).name}: {n} runs in every row (seed {args.seed}, "
        f"{'shipped' if args.shipped else 'varied'} truth), late events {args.rate:g}/sample, "
        f"bursts ≤ {args.burst}; spread/σ band {low:.3f}–{high:.3f}, |bias|/σ ≤ {blim:.3f}, "
        f"U coverage floor {100 * floor:.1f} %; paired shift against row {base}"
    )
    reps = {m: report_from(ctx, notes, [rows[m][k][0] for k in ok], args.seed) for m in args.means}
    for m in args.means:
        refused = [k for k in common if isinstance(rows[m][k], str)]
        warned = sum(rows[m][k][1] for k in ok)
        rep, rep0 = reps[m], reps[base]
        out, worst = [], []
        for r in rep.rows:
            e = rep.errors[r.method][r.channel][:, _index(ctx, r.channel, r.parameter)]
            e0 = rep0.errors[r.method][r.channel][:, _index(ctx, r.channel, r.parameter)]
            paired = float(np.std(e - e0, ddof=1)) / r.predicted
            out.append((r, paired))
        for method in ("regression", "canonical"):
            mine = [(r, p) for r, p in out if r.method == method]
            if not mine:
                continue
            ratio = np.array([r.ratio for r, _ in mine])
            bias = np.abs([r.bias_ratio for r, _ in mine])
            cover = np.array([r.coverage_u for r, _ in mine])
            paired = np.array([p for _, p in mine])
            outside = sum(not (low <= x <= high) for x in ratio)
            print(
                f"  {_label(m)} {method[:3]}: {len(mine)} parameters, refused {len(refused)} of "
                f"{len(common)}, stamp warnings {warned}; spread/σ {ratio.min():.3f}–"
                f"{ratio.max():.3f} ({outside} outside the band), |bias|/σ max "
                f"{bias.max():.3f} ({sum(bias > blim)} over), U coverage min "
                f"{100 * cover.min():.1f} % ({sum(cover < floor)} below the floor); paired "
                f"shift/σ max {paired.max():.3f}, median {np.median(paired):.3f}"
            )
        if args.all or m != base:
            for method in ("regression", "canonical"):
                mine = sorted((rp for rp in out if rp[0].method == method), key=lambda rp: -rp[1])
                worst += mine[: None if args.all else 4]
            for r, p in worst:
                print(
                    f"      {r.method[:3]} {r.channel} {r.parameter:10} spread/σ {r.ratio:.3f} "
                    f"bias/σ {r.bias_ratio:+.3f} U cover {100 * r.coverage_u:5.1f} % "
                    f"paired shift/σ {p:.3f}"
                )
        for k in refused[:2]:
            print(f"      run {k} refused: {str(rows[m][k])[:300]}")


def _label(row: str) -> str:
    st = stamps_of(row)
    if st is None:
        return f"{float(row):g} ms"
    return f"q_t {st.quantum * 1e3:g} ms σ_j {st.jitter * 1e3:g} ms clock {st.clock * 1e6:g} ppm"


def _index(ctx, channel: str, parameter: str) -> int:  # type: ignore[no-untyped-def]
    from strapcal.model.physical import NAMES

    kind = next(c.kind for c in ctx.service.device.channels if c.id == channel)
    return NAMES[kind].index(parameter)


def main() -> None:
    """`run` or `report` (module doc)."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("what", choices=("run", "report"))
    ap.add_argument("case", nargs="?", default="bib")
    ap.add_argument("--out", required=True)
    ap.add_argument("--runs", type=int, default=100)
    ap.add_argument(
        "--means",
        default="0,1,3,5",
        help="rows: a mean latency (ms) or PC stamps Q:J:C (q_t ms, σ_j ms, clock ppm); "
        "the first row is the reference",
    )
    ap.add_argument("--rate", type=float, default=0.02, help="late events per sample")
    ap.add_argument("--burst", type=int, default=4, help="the longest burst (samples)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--chunk", type=int, default=10)
    ap.add_argument("--shipped", action="store_true")
    ap.add_argument("--all", action="store_true", help="every parameter of every row")
    args = ap.parse_args()
    args.means = args.means.split(",")
    Path(args.out).mkdir(parents=True, exist_ok=True)
    (run if args.what == "run" else report)(args)


if __name__ == "__main__":
    main()
