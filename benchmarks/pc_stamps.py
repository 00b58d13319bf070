"""PC-stamped table logs (issue 11, h83): clean simulated runs whose time stamps carry a
PC's stamp latency, through the checks ahead of the fit, as `calibrate` runs them.

    .venv/bin/python benchmarks/pc_stamps.py [--runs 40] [--means 1,2,3,5] [--rate 0.02]
        [--burst 4] [--chunk 0] [--first 1] [CASE ...]

Latency model (per sample, on the true time, before the field's rounding): every stamp
is off by a uniform ±q_t/2 (the stamp is exact to ± one quantum after rounding); with
probability `--rate` a sample starts a late event of b consecutive late stamps, b
uniform in 1..`--burst` (a busy OS: a burst of 2–4 in 3 of 4 events at --burst 4), each
late by an exponential of mean `--means` ms. Bursts never overlap a position's start
(the first stamp is the time origin) unless `--head` (h86: a late first stamp is
repaired as the tail's mirror). `--ref` sets the steps the shared step limit is
estimated from (`stamp_limit.REF_STEPS`; 0: as shipped, 4096, which holds bib's whole
positions, so that a smaller value exercises the chunk-wise repair). `--chunk` splits
each position into read chunks of that many samples (0: one chunk, as the reader gives
positions below 65 536 samples), so chunk edges fall inside turns. Each run: a clean
simulated run (`simulated_raw`, stand errors drawn from the accuracies), the latency
added to every position's stamps, `collect` then `check_plausible`. Counted: runs
refused (and the first cause), stamps late by more than 3 quanta, stamps repaired
(warnings), and the number of late events; with `--fit`, each accepted run is also
fitted (`fit_channels`, as `fit_in_memory`) and compared with the same run without the
latency: the largest |Δ coefficient| / σ over every channel's coefficients (σ the
printed covariance's). A device without a timestamp field (bdus-v: the frame counter
gives the time) is given the stamps the field would hold, as if a PC stamped it.
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from collections.abc import Iterator
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from clean_cases import case, label  # noqa: E402
from strapcal.analysis.montecarlo.runs import draw_stand_errors  # noqa: E402
from strapcal.errors import StrapcalError  # noqa: E402
from strapcal.fit import stamp_limit  # noqa: E402
from strapcal.fit.channels import fit_channels, specs_from_service  # noqa: E402
from strapcal.fit.collect import collect  # noqa: E402
from strapcal.fit.plausibility import check_plausible  # noqa: E402
from strapcal.fit.tick_steps import with_tick_steps  # noqa: E402
from strapcal.readers.samples import PositionSamples, SampleChunk  # noqa: E402
from strapcal.simulate.inmemory import simulated_raw  # noqa: E402

Q_T = 1e-3  # s: the stamp's quantum (bib's t_ms field)


def latency(n: int, rng: np.random.Generator, mean: float, rate: float, burst: int, k: int = 1):
    """(n,) s of stamp latency (module doc) from sample k on, and the number of late
    events."""
    late = np.zeros(n)
    events = 0
    while k < n:
        if rng.random() < rate:
            b = int(rng.integers(1, burst + 1))
            late[k : k + b] = rng.exponential(mean, size=len(late[k : k + b]))
            events += 1
            k += b + 1  # the stamp after a burst is on time again (else a longer burst)
        else:
            k += 1
    return late, events


def _split(chunk: SampleChunk, size: int) -> Iterator[SampleChunk]:
    n = len(chunk)
    for i in range(0, n, size if size > 0 else n):
        at = slice(i, i + size if size > 0 else n)

        def part(a, at=at):
            return None if a is None else a[at]

        yield dataclasses.replace(
            chunk,
            readings=chunk.readings[at],
            time=chunk.time[at],
            table_angle=part(chunk.table_angle),
            temperature=part(chunk.temperature),
        )


def stamped(samples: PositionSamples, late: dict[str, np.ndarray], chunk: int) -> PositionSamples:
    """`samples` with each stamp's latency (s) added and rounded to Q_T, read in chunks."""

    def chunks() -> Iterator[SampleChunk]:
        # Each chunk takes its own samples' latency: from where the last chunk ended
        # (taking [:len(c)] for every chunk gave each chunk the first chunk's draws).
        at = 0
        for c in samples.chunks():
            extra = late[samples.position][at : at + len(c)]
            at += len(c)
            t = np.rint((c.time + np.asarray(extra)) / Q_T) * Q_T
            yield from _split(dataclasses.replace(c, time=t), chunk)

    return dataclasses.replace(samples, _chunks=chunks)


def fitted(service, data) -> list[tuple]:
    """(coefficients, σ) of each channel's fit of the collected `data`."""
    specs = with_tick_steps(specs_from_service(service), data)
    static = [p.name for p in service.plan.positions if p.kind == "static"]
    fits = fit_channels(data.accumulator, specs, service.model.cv_folds, service.path, static)
    return [(f.coefficients, np.sqrt(np.diag(f.covariance))) for f in fits]


def shift(service, truth, seed: int, data) -> float:
    """max |Δ coefficient| / σ of `data`'s fits against the run without latency."""
    clean = collect(service, simulated_raw(service, truth, seed), specs_from_service(service))
    worst = 0.0
    for (c, _s), (c0, s0) in zip(fitted(service, data), fitted(service, clean)):
        if c.shape == c0.shape:
            worst = max(worst, float(np.max(np.abs(c - c0) / s0)))
    return worst


def one(service, truth, seed: int, args, mean: float) -> tuple[str | None, int, int, int, float]:
    """(refusal or None, late events, stamps > 3 q_t late, bursts repaired, the fit's
    largest shift in σ or NaN) of one run."""
    raw = simulated_raw(service, truth, seed)
    rng = np.random.default_rng(77_000 + seed)
    late: dict[str, np.ndarray] = {}
    events = over = 0
    for pos in service.plan.positions:
        n = max(int(round(pos.duration * service.interface.sample_rate)), 1)
        jitter = rng.uniform(-0.5 * Q_T, 0.5 * Q_T, n)
        jitter[0] = 0.0
        lat, e = latency(n, rng, mean, args.rate, args.burst, 0 if args.head else 1)
        late[pos.name] = jitter + lat
        events += e
        over += int(np.sum(lat > 3 * Q_T)) if pos.kind != "static" else 0
    raw.positions = [stamped(s, late, args.chunk) for s in raw.positions]
    try:
        data = collect(service, raw, specs_from_service(service), quiet=True)
        check_plausible(service, data.means, data.mean_inputs)
    except StrapcalError as err:
        return str(err), events, over, 0, float("nan")
    repaired = sum("stamp" in w and "left out of the fit" in w for w in raw.warnings)
    return None, events, over, repaired, shift(service, truth, seed, data) if args.fit else 0.0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", type=int, default=40)
    ap.add_argument("--first", type=int, default=1, help="the first run's seed index")
    ap.add_argument("--means", default="1,2,3,5", help="ms, the late stamps' mean latency")
    ap.add_argument("--rate", type=float, default=0.02, help="late events per sample")
    ap.add_argument("--burst", type=int, default=4, help="the longest burst (samples)")
    ap.add_argument("--chunk", type=int, default=0, help="read chunk (samples; 0: whole)")
    ap.add_argument("--fit", action="store_true", help="fit accepted runs against clean")
    ap.add_argument("--head", action="store_true", help="late events from the first stamp")
    ap.add_argument("--ref", type=int, default=0, help="stamp_limit.REF_STEPS (0: shipped)")
    ap.add_argument("cases", nargs="*", default=["bib", "bdus-v"])
    args = ap.parse_args()
    if args.ref > 0:
        stamp_limit.REF_STEPS = args.ref
    for name in args.cases:
        service, truth = case(name)
        for mean_ms in (float(m) for m in args.means.split(",")):
            refused, events, over, repaired, first, worst = 0, 0, 0, 0, None, 0.0
            for seed in range(args.first, args.first + args.runs):
                common, own = draw_stand_errors(service, 9000 + seed)
                tr = dataclasses.replace(truth, stand=common, position_stand=own)
                why, e, o, r, z = one(service, tr, 5000 + seed, args, mean_ms * 1e-3)
                refused += why is not None
                first = first or why
                events, over, repaired = events + e, over + o, repaired + r
                worst = worst if why is not None else max(worst, z)
            fit = f"; accepted runs' largest fit shift {worst:.3g}σ" if args.fit else ""
            print(f"{label(name)}: mean latency {mean_ms:g} ms, rate {args.rate:g}, burst ≤ "
                  f"{args.burst}, chunk {args.chunk}, ref {stamp_limit.REF_STEPS}"
                  f"{', head' if args.head else ''}: {args.runs} runs, refused {refused}; "
                  f"late events {events}, turn stamps > 3 q_t late {over}, bursts repaired "
                  f"{repaired}{fit}"
                  + (f"; first refusal: {first[:300]}" if first else ""), flush=True)  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
