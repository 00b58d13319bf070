"""Monte Carlo of the hand-held calibration: is the printed σ the σ that holds?

    .venv/bin/python benchmarks/handheld.py [--session mpu|xsens] [--runs 200] [--jobs 2]
        [--log FILE]   (each run appended as it completes; --summary FILE prints the table
                        of the runs a log holds, e.g. of a run stopped early)

The simulated twin of a real session (`strapcal.simulate.handheld`): the same plan
(mpu: examples/mpu6050-handheld, six usable turns, g-sensitivity dropped; xsens:
the imu_tk recording's 38 faces and 37 turns with each section's real length,
g-sensitivity fitted, built by tests/xsens_session.py from ../shared/realdata),
the truth the real recording's calibration found, its white noise, every run with
new placements (1–2° off the faces, random headings), rates swinging ±50 % within
each turn, and new noise. Printed per parameter: spread/σ (std of the error over
the mean printed σ), RMS of z = error/σ (σ follows each run's placements), and
bias/σ; goal 0.85–1.15 for both ratios (the χ² band of 200 runs is about ±0.1).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from multiprocessing import Pool
from pathlib import Path

import numpy as np
from strapcal.analysis.handheld import handheld_results
from strapcal.errors import StrapcalError
from strapcal.readers import read_data
from strapcal.service import ServiceFile
from strapcal.service.loader import load_service_file
from strapcal.simulate.handheld import HandheldTruth, truth_parameters, twin_raw

ROOT = Path(__file__).resolve().parents[1]
NAMES = ("mu", "beta", "delta_1", "delta_2", "tau", "rho", "epsilon")


def _session(name: str) -> tuple[ServiceFile, ServiceFile, object]:
    """(service of the real run, service of the twin, the real run's raw data)."""
    if name == "mpu":
        sf = load_service_file(str(ROOT / "examples/mpu6050-handheld/service.xml"))
        return sf, sf, read_data(sf, str(ROOT / "examples/mpu6050-handheld/data"))
    sys.path.insert(0, str(ROOT / "tests"))
    import xsens_session

    return xsens_session.service(), xsens_session.twin_service(), xsens_session.raw()


def _truth(name: str) -> tuple[ServiceFile, HandheldTruth]:
    real, twin, raw = _session(name)
    run = handheld_results(real, raw, None, [])[1]  # type: ignore[arg-type]
    sigma = run.data.white_sigma()
    return twin, HandheldTruth(run.accel.c, run.accel.A, run.gyro.k, run.gyro.G, sigma)


def _one(args: tuple[str, int]) -> dict[tuple[str, str], tuple[float, float]] | str:
    """One twin run's parameters {(channel, name): (value, σ)}, or why it failed."""
    name, seed = args
    twin, truth = _TRUTH[name]
    try:
        results = handheld_results(twin, twin_raw(twin, truth, seed), None, [])[0]
    except StrapcalError as err:  # counted and shown, never silently dropped
        return f"seed {seed}: {err}"
    return {
        (f.channel, p.name): (p.value, p.sigma)
        for f in results.fits
        for p in f.parameters
        if p.name in NAMES and p.sigma > 1e-12
    }


_TRUTH: dict[str, tuple[ServiceFile, HandheldTruth]] = {}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--session", choices=("mpu", "xsens"), default="mpu")
    ap.add_argument("--runs", type=int, default=200)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--seed", type=int, default=1000)
    ap.add_argument("--log", help="append each run (JSON line) to this file as it completes")
    ap.add_argument("--summary", help="only print the table of the runs this log holds")
    args = ap.parse_args()
    _TRUTH[args.session] = _truth(args.session)
    twin, truth = _TRUTH[args.session]
    want = truth_parameters(twin, truth)
    if args.summary:
        done = [_decode(line) for line in Path(args.summary).read_text().splitlines()]
        print(f"{args.session}: {len(done)} twin runs from {args.summary}")
        return _table(done, want)
    start = time.perf_counter()
    tasks = [(args.session, args.seed + k) for k in range(args.runs)]
    done = []
    with Pool(args.jobs) as pool:
        for r in pool.imap_unordered(_one, tasks):
            done.append(r)
            if args.log:  # a long run stopped early keeps what it did
                with open(args.log, "a") as f:
                    f.write(_encode(r) + "\n")
    took = time.perf_counter() - start
    print(f"{args.session}: {args.runs} twin runs in {took:.0f} s "
          f"({took / args.runs:.2f} s per run on {args.jobs} jobs)")  # fmt: skip
    return _table(done, want)


def _encode(r: dict[tuple[str, str], tuple[float, float]] | str) -> str:
    if isinstance(r, str):
        return json.dumps({"failed": r})
    return json.dumps({f"{c} {n}": v for (c, n), v in r.items()})


def _decode(line: str) -> dict[tuple[str, str], tuple[float, float]] | str:
    d = json.loads(line)
    if "failed" in d:
        return str(d["failed"])
    return {tuple(k.split(" ")): tuple(v) for k, v in d.items()}  # type: ignore[misc]


def _table(done: list, want: dict[tuple[str, str], float]) -> int:
    """Print spread/σ, RMS z and bias/σ per parameter of the runs `done`."""
    failed = [r for r in done if isinstance(r, str)]
    runs = [r for r in done if not isinstance(r, str)]
    for text in failed:
        print("failed:", text)
    keys = sorted(runs[0])
    print(f"{len(runs)} runs used, {len(failed)} failed")
    print(f"{'parameter':22s} {'spread/σ':>9s} {'rms z':>7s} {'bias/σ':>7s}")
    worst = []
    for key in keys:
        e = np.array([r[key][0] - want.get(key, 0.0) for r in runs])
        s = np.array([r[key][1] for r in runs])
        spread, rms_z, bias = np.std(e) / np.mean(s), np.sqrt(np.mean((e / s) ** 2)), np.mean(e / s)
        worst.append(max(abs(spread - 1), abs(rms_z - 1)))
        print(f"{key[0] + ' ' + key[1]:22s} {spread:9.3f} {rms_z:7.3f} {bias:7.3f}")
    z = np.concatenate([[(r[k][0] - want.get(k, 0.0)) / r[k][1] for r in runs] for k in keys])
    print(f"pooled rms z {np.sqrt(np.mean(z**2)):.3f}; largest |ratio − 1| {max(worst):.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
