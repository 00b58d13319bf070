"""CPU time of each stage of `strapcal calibrate` (bib, warm cache), before and after.

    python benchmarks/calibrate_stages.py --before cbc0ff2 [--runs 3]

Each run is a fresh interpreter that times, with `time.process_time` (CPU, which load
inflates less than wall time), the pipeline's imports and every stage function that
`strapcal.analysis.pipeline` calls (collect, combine, fit_channels, write_results, …).
The earlier commit's package is laid out as in latency_ab.py and put first on
PYTHONPATH; the sides take turns, and the medians over the runs are printed. Both
sides are byte-compiled first. Units: seconds of CPU.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from latency import BIB, compile_bytecode  # noqa: E402
from latency_ab import ROOT, lay_out  # noqa: E402

STAGES = (
    "load_service_file read_data collect fit_channels combine stand_offsets apply_model "
    "noise_curve run_canonical canonical_section budget_section write_results channel_fit"
).split()

CHILD = """
import json, sys, time
t0 = time.process_time()
import strapcal.analysis.pipeline as P
import strapcal.cli.chain
spent = {"imports": time.process_time() - t0}
def wrap(name):
    f = getattr(P, name)
    def timed(*a, **k):
        t = time.process_time()
        try:
            return f(*a, **k)
        finally:
            spent[name] = spent.get(name, 0.0) + time.process_time() - t
    setattr(P, name, timed)
for name in json.loads(sys.argv[1]):
    wrap(name)
from strapcal.cli.app import main
sys.argv = ["strapcal"] + sys.argv[2:]
main()
spent["total"] = time.process_time() - t0
print(json.dumps(spent), file=sys.stderr)
"""


def one_run(pythonpath: str | None, out: Path) -> dict[str, float]:
    """{stage: CPU s} of one calibration of bib into `out`."""
    env = dict(os.environ)
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    if pythonpath:
        env["PYTHONPATH"] = pythonpath
    args = ["calibrate", str(BIB / "service.xml"), "--data", str(BIB / "data"), "--out", str(out)]
    proc = subprocess.run(
        [sys.executable, "-c", CHILD, json.dumps(STAGES), *args],
        env=env,
        capture_output=True,
        text=True,
        check=True,
    )
    return json.loads(proc.stderr.strip().splitlines()[-1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--before", required=True, help="the earlier commit")
    ap.add_argument("--runs", type=int, default=3)
    opts = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix="strapcal-stages-") as tmp_name:
        tmp = Path(tmp_name)
        before = lay_out(opts.before, tmp / "before")
        compile_bytecode(before, ROOT / "generator", ROOT / "codegen")
        sides: dict[str, list[dict[str, float]]] = {"before": [], "after": []}
        one_run(str(before), tmp / "warm-b")  # warm caches, untimed
        one_run(None, tmp / "warm-a")
        for _ in range(opts.runs):
            sides["before"].append(one_run(str(before), tmp / "b"))
            sides["after"].append(one_run(None, tmp / "a"))
    names = ["total", "imports", *STAGES]
    print(f"{'stage':20s} {'before':>8s} {'after':>8s}   (median CPU s of {opts.runs} runs)")
    for name in names:
        b, a = (statistics.median(r.get(name, 0.0) for r in sides[s]) for s in ("before", "after"))
        if max(a, b) >= 0.002:
            print(f"{name:20s} {b:8.3f} {a:8.3f}")
    print(f"load average at end: {os.getloadavg()}")


if __name__ == "__main__":
    main()
