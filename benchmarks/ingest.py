"""Ingest benchmark: strapcal's readers against numpy.fromfile, numpy.loadtxt and
pandas.read_csv on the same bytes.

    python benchmarks/ingest.py [--size-mb 500] [--repeat 3] [--no-loadtxt] [--before DIR]

Generates a binary frame file (the bdus-v format: 25-byte big-endian frames,
CRC-16) and a CSV file (the bib format) of about `--size-mb` each in a temporary
directory (deleted afterwards), then times each reader in its own subprocess and
reports MB/s, samples/s and the peak resident memory (getrusage maxrss) of that
subprocess, and its CPU seconds (all threads: strapcal hashes on a second thread). strapcal
is also run on a 100 MB file to show memory flat in size. `--before DIR` also times the
strapcal package found at DIR/strapcal (e.g. `git archive` of an older commit, generator/
laid out as strapcal/) in the same rounds.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))
from strapcal.readers import read_data, scan  # noqa: E402
from strapcal.readers.binary import frame_dtype  # noqa: E402
from strapcal.readers.writers import Faults, encode_frames, encode_records, header_lines  # noqa: E402
from test_writers_roundtrip import (  # noqa: E402  (the example interfaces)
    bdus_v_interface,
    bib_device,
    bib_interface,
    gyro_device,
    plan,
    random_values,
    service,
)

PIECE = 1 << 20  # frames per generated piece


def make_binary(path: Path, size_mb: float) -> None:
    """Frames of the bdus-v format, written piece by piece (bounded memory)."""
    iface = bdus_v_interface()
    fmt = iface.binary
    n_total = int(size_mb * 1e6) // frame_dtype(fmt).itemsize
    rng = np.random.default_rng(0)
    with open(path, "wb") as f:
        for start in range(0, n_total, PIECE):
            n = min(PIECE, n_total - start)
            vals = {f"G{i}": rng.integers(-(2**20), 2**20, n) for i in (1, 2, 3, 4)}
            vals["counter"] = (start + np.arange(n)) % 65536
            vals["temp"] = rng.integers(2000, 2500, n)
            f.write(encode_frames(fmt, vals, "P", Faults(), rng))


def make_text(path: Path, size_mb: float) -> None:
    """CSV of the bib format: one generated piece of ~20 MB, repeated."""
    iface = bib_interface()
    vals = random_values(iface, plan(1, 0), 200_000)["S01"]
    piece = "".join(
        ln + "\n"
        for ln in encode_records(iface.text, vals, "S01", Faults(), np.random.default_rng(0))
    ).encode()
    with open(path, "wb") as f:
        f.write(("\n".join(header_lines(iface.text)) + "\n").encode())
        written = 0
        while written < size_mb * 1e6:
            f.write(piece)
            written += len(piece)


def _strapcal(path: Path, binary: bool) -> tuple[int, float, float]:
    iface = bdus_v_interface() if binary else bib_interface()
    iface = type(iface)(
        **{
            **iface.__dict__,
            "layout": type(iface.layout)("file-per-position", file_pattern=path.name),
        }
    )
    svc = service(gyro_device() if binary else bib_device(), iface, plan(1, 0))
    t0 = time.perf_counter()
    raw = read_data(svc, path.parent, allow_incomplete=True)  # one plan, any file size
    t1 = time.perf_counter()
    q = scan(raw, limits=type(iface.quality)(max_counter_gaps=10**9))[0]
    return q.samples_kept, time.perf_counter() - t0, time.perf_counter() - t1


def measure(kind: str, path: Path) -> dict[str, float]:
    """Run one reader on `path` (in this process) and report its numbers."""
    t0 = time.perf_counter()
    c0 = time.process_time()  # all threads' CPU: the load on a shared machine stretches wall time
    scan_only = None
    if kind in ("strapcal-binary", "strapcal-text"):
        n, total, scan_only = _strapcal(path, kind == "strapcal-binary")
    elif kind == "numpy.fromfile":
        arr = np.fromfile(path, dtype=frame_dtype(bdus_v_interface().binary))
        n = arr.shape[0]
    elif kind == "numpy.loadtxt":
        n = np.loadtxt(path, delimiter=",", skiprows=1).shape[0]
    elif kind == "pandas.read_csv":
        import pandas as pd

        n = pd.read_csv(path, engine="c").to_numpy(dtype=float).shape[0]
    else:
        raise SystemExit(f"unknown reader {kind}")
    total = time.perf_counter() - t0
    cpu = time.process_time() - c0
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    return {
        "seconds": total,
        "cpu_seconds": cpu,
        "scan_seconds": scan_only or total,
        "samples": n,
        "maxrss_mb": rss,
    }


BEFORE = " (before)"  # a reader run on the package tree given with --before


def run(kind: str, path: Path, before: str | None = None) -> dict[str, float]:
    """`measure` in a fresh subprocess, so peak memory is the reader's own; a kind
    ending in BEFORE imports strapcal from `before` (a tree holding `strapcal/`)."""
    env = dict(os.environ)
    if kind.endswith(BEFORE):
        env["PYTHONPATH"] = str(before)
        kind = kind[: -len(BEFORE)]
    out = subprocess.run(
        [sys.executable, __file__, "--measure", kind, str(path)],
        check=True,
        capture_output=True,
        text=True,
        env=env,
    ).stdout
    res = json.loads(out)
    res["mb"] = path.stat().st_size / 1e6
    return res


def report(label: str, res: dict[str, float], ref: dict[str, float] | None) -> None:
    ratio = f"{res['seconds'] / ref['seconds']:6.2f}x" if ref else "   ref"
    print(
        f"{label:34s} {res['mb']:7.0f} MB {res['mb'] / res['seconds']:8.0f} MB/s "
        f"{res['samples'] / res['seconds'] / 1e6:7.2f} Msamples/s"
        f"  scan {res['mb'] / res['scan_seconds']:6.0f} MB/s"
        f"  cpu {res['cpu_seconds']:6.2f} s  maxrss {res['maxrss_mb']:6.0f} MB  time {ratio}"
    )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size-mb", type=float, default=500.0)
    ap.add_argument("--only", choices=("bin", "csv"), help="one format only")
    ap.add_argument("--repeat", type=int, default=3, help="rounds per reader (median)")
    ap.add_argument("--no-loadtxt", action="store_true", help="skip numpy.loadtxt (slow)")
    ap.add_argument(
        "--before",
        metavar="DIR",
        help="also time strapcal imported from DIR/strapcal (an older tree), same run",
    )
    ap.add_argument("--measure", nargs=2, metavar=("READER", "FILE"), help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.measure:
        print(json.dumps(measure(args.measure[0], Path(args.measure[1]))))
        return
    with tempfile.TemporaryDirectory(prefix="strapcal-ingest-") as tmp:
        for name, make, readers in (
            ("bin", make_binary, ["numpy.fromfile", "strapcal-binary"]),
            (
                "csv",
                make_text,
                ["pandas.read_csv"]
                + ([] if args.no_loadtxt else ["numpy.loadtxt"])
                + ["strapcal-text"],
            ),
        ):
            if args.before:
                readers.insert(-1, readers[-1] + BEFORE)
            if args.only and name != args.only:
                continue
            small, big = Path(tmp) / f"small.{name}", Path(tmp) / f"big.{name}"
            make(small, 100.0)
            make(big, args.size_mb)
            # The readers take turns, `--repeat` rounds; each reports its median round
            # (a shared machine's load drifts: turns spread the drift over all readers).
            rounds: dict[str, list[dict[str, float]]] = {k: [] for k in readers}
            for i in range(args.repeat):
                for kind in readers:
                    rounds[kind].append(run(kind, big, args.before))
                print(
                    f"round {i + 1}: "
                    + ", ".join(f"{k} {rounds[k][-1]['seconds']:.2f} s" for k in readers)
                    + f"; load average {os.getloadavg()[0]:.1f}",
                    flush=True,
                )
            ref = None
            for kind in readers:
                res = sorted(rounds[kind], key=lambda r: r["seconds"])[len(rounds[kind]) // 2]
                report(kind, res, ref)
                ref = ref or res
            small_res = run(readers[-1], small)
            report(readers[-1] + " (100 MB)", small_res, None)
            # Goals (issue 16): text at least as fast as pandas.read_csv, binary within
            # 2x of numpy.fromfile, memory flat (the 100 MB run's peak against the big one's).
            speed = ref["seconds"] / res["seconds"]
            cpu_speed = ref["cpu_seconds"] / res["cpu_seconds"]
            goal, what = (1.0, "speed vs pandas") if name == "csv" else (0.5, "speed vs fromfile")
            print(
                f"{what}: {speed:.2f}x (goal >= {goal:g}x: "
                f"{'met' if speed >= goal else 'NOT met'}; on CPU seconds {cpu_speed:.2f}x); "
                f"peak memory {small_res['maxrss_mb']:.0f} MB at 100 MB, "
                f"{res['maxrss_mb']:.0f} MB at {res['mb']:.0f} MB",
                flush=True,
            )
            small.unlink()
            big.unlink()


if __name__ == "__main__":
    main()
