"""Before/after latency in one run: a command of benchmarks/latency.py timed on an
earlier commit's code and on this tree's, interleaved with the `import numpy` baseline.

    python benchmarks/latency_ab.py --before d7d0a0a [--runs 5] [--only protocol,demo]

The earlier commit's package is laid out from `git archive` in a temporary folder
and put first on PYTHONPATH (ahead of the editable install); both sides run with
their own warm cache (filled by one untimed run of the same command first).
Rounds alternate numpy → before → after, so all three see the same load; the
ratios are the medians over the numpy median, for the wall time and for the CPU
time (user + system, which load does not inflate). For `protocol` and `demo`, both
sides are also timed with STRAPCAL_NO_FIGURE_CACHE=1: a results file whose figures
were never drawn (a new calibration), the case the figure cache does not help.
Reported with the load average (`os.getloadavg`) at the start and the end. Both
sides are byte-compiled first, as installing the wheel does (see latency.py;
`--no-compile` to measure without).
"""

from __future__ import annotations

import argparse
import io
import os
import resource
import statistics
import subprocess
import sys
import tarfile
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from latency import BIB, COMMANDS, ROOT, compile_bytecode, timed  # noqa: E402

LAYOUT = {
    "generator": "strapcal",
    "codegen": "strapcal/codegen",
    "schema": "strapcal/schema",
    "templates": "strapcal/templates",
    "examples": "strapcal/examples",
}


def lay_out(commit: str, into: Path) -> Path:
    """The package of `commit` as an importable folder (returns the PYTHONPATH entry)."""
    data = subprocess.run(
        ["git", "-C", str(ROOT), "archive", commit, *LAYOUT], check=True, capture_output=True
    ).stdout
    with tarfile.open(fileobj=io.BytesIO(data)) as tar:
        tar.extractall(into / "src", filter="data")
    for src, dst in sorted(LAYOUT.items(), key=lambda kv: kv[1].count("/")):
        (into / "path" / dst).parent.mkdir(parents=True, exist_ok=True)
        os.replace(into / "src" / src, into / "path" / dst)
    return into / "path"


def timed_cpu(cmd: list[str], env: dict[str, str]) -> tuple[float, float]:
    """(wall, CPU = user + system) seconds of one whole process: under load the wall
    time is mostly waiting for a core, the CPU time is the work."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    wall = timed(cmd, env)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--before", required=True, help="the earlier commit")
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--only", default="protocol", help="comma-separated command names")
    ap.add_argument(
        "--no-compile", dest="compile", action="store_false", help="do not byte-compile first"
    )
    opts = ap.parse_args()
    chosen = opts.only.split(",")
    with tempfile.TemporaryDirectory(prefix="strapcal-ab-") as tmp_name:
        tmp = Path(tmp_name)
        before_path = lay_out(opts.before, tmp / "before")
        if opts.compile:
            compile_bytecode(before_path, ROOT / "generator", ROOT / "codegen")
        base_env = {k: v for k, v in os.environ.items() if k != "SOURCE_DATE_EPOCH"}
        sides = {
            "before": {
                **base_env,
                "PYTHONPATH": str(before_path),
                "STRAPCAL_CACHE_DIR": str(tmp / "cache-before"),
            },
            "after": {**base_env, "STRAPCAL_CACHE_DIR": str(tmp / "cache-after")},
        }
        py = [sys.executable, "-m", "strapcal"]
        # One results file (this tree's calibrate) for the commands that read one.
        subprocess.run(
            py
            + ["calibrate", str(BIB / "service.xml"), "--data", str(BIB / "data")]
            + ["--out", str(tmp / "results"), "--quiet"],
            env=sides["after"],
            check=True,
            stdout=subprocess.DEVNULL,
        )
        fill = {"tmp": str(tmp), "results": str(tmp / "results" / "results.xml")}
        print(f"load average at start: {os.getloadavg()}; byte-compiled first: {opts.compile}")
        print(
            f"{'command':10s} {'side':21s} {'median s':>9s} {'numpy s':>8s} {'ratio':>7s} goal "
            f"{'CPU s':>8s} {'np CPU s':>8s} {'CPU ratio':>7s}"
        )
        for name, template, goal in COMMANDS:
            if name not in chosen:
                continue
            args = [a.format(**fill) for a in template]
            if name == "calibrate":
                args.append("--quiet")
            variants = {"before": sides["before"], "after": sides["after"]}
            if name in ("protocol", "demo"):  # a new results file: figures drawn
                for side in ("before", "after"):
                    variants[f"{side}, no fig cache"] = {
                        **sides[side],
                        "STRAPCAL_NO_FIGURE_CACHE": "1",
                    }
            for env in sides.values():  # warm each side's caches, untimed
                timed(py + args, env)
            times: dict[str, list[tuple[float, float]]] = {k: [] for k in variants}
            numpy: list[tuple[float, float]] = []
            for _ in range(opts.runs):
                numpy.append(timed_cpu([sys.executable, "-c", "import numpy"], base_env))
                for label, env in variants.items():
                    times[label].append(timed_cpu(py + args, env))
            t_np = statistics.median(w for w, _ in numpy)
            c_np = statistics.median(c for _, c in numpy)
            for label, ts in times.items():
                t = statistics.median(w for w, _ in ts)
                c = statistics.median(c for _, c in ts)
                print(
                    f"{name:10s} {label:21s} {t:9.2f} {t_np:8.3f} {t / t_np:6.1f}x {goal:4.0f}x "
                    f"{c:8.2f} {c_np:8.3f} {c / c_np:6.1f}x",
                    flush=True,
                )
        print(f"load average at end: {os.getloadavg()}")


if __name__ == "__main__":
    main()
