"""Latency benchmark: each command of issue 16 timed as a whole process.

    python benchmarks/latency.py [--runs 5] [--only calibrate,codegen] [--cold/--no-cold]

Every command runs `--runs` times with a warm derivation cache (filled once before
the timing) and, unless `--no-cold`, `--runs` times with a cold one (a fresh empty
cache directory per run). The baseline `python -c "import numpy"` runs once before
each timed run, in the same loop, so both see the same load; the ratio is the
command's median over the baseline's median. The commands run on the bundled bib
example (210 positions), the results file that `calibrate` writes, in a temporary
folder. Goals from the issue's table (wall-time ratios on a quiet machine). Each line
also gives the command's median CPU time (user + system) and its ratio to the
baseline's: on a loaded machine the wall time is mostly waiting for a core. The load
average is printed at the start and the end.

The package's modules are byte-compiled first (`compileall`), as installing the
wheel does: from an editable checkout with PYTHONDONTWRITEBYTECODE set, every run
would otherwise compile ~100 strapcal modules from source (≈ 0.2 s CPU a command)
that no installed copy ever compiles. `--no-compile` measures without it.
"""

from __future__ import annotations

import argparse
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
BIB = ROOT / "examples" / "bib"

# (name, arguments after `strapcal`, goal ratio to `import numpy`)
COMMANDS = (
    ("--help", ["--help"], 3.0),
    ("validate", ["validate", str(BIB / "service.xml")], 5.0),
    (
        "calibrate",
        ["calibrate", str(BIB / "service.xml"), "--data", str(BIB / "data"), "--out", "{tmp}/cal"],
        15.0,
    ),
    ("protocol", ["protocol", "{results}", "--out", "{tmp}/protocol.pdf", "--lang", "en"], 20.0),
    ("codegen", ["codegen", "{results}", "--lang", "c", "--out", "{tmp}/code"], 6.0),
    ("demo", ["demo", "--example", "bib", "--out", "{tmp}/demo", "--quiet"], 80.0),
)


def compile_bytecode(*folders: Path) -> None:
    """Write the .pyc files of `folders`, as `pip install` of the wheel does (they are
    used also under PYTHONDONTWRITEBYTECODE, which only stops Python writing them)."""
    for folder in folders:
        subprocess.run(
            [sys.executable, "-m", "compileall", "-q", str(folder)],
            check=True,
            stdout=subprocess.DEVNULL,
        )


def strapcal() -> list[str]:
    """The installed console script next to this Python, else `python -m strapcal`."""
    script = Path(sys.executable).with_name("strapcal")
    return [str(script)] if script.exists() else [sys.executable, "-m", "strapcal"]


def timed(cmd: list[str], env: dict[str, str]) -> float:
    """Wall time (s) of one whole process; its output is discarded, failure is fatal."""
    t0 = time.perf_counter()
    done = subprocess.run(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    dt = time.perf_counter() - t0
    if done.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} failed:\n{done.stderr.decode()}")
    return dt


def cpu_of_children() -> float:
    """User + system CPU seconds of the finished child processes so far."""
    use = resource.getrusage(resource.RUSAGE_CHILDREN)
    return use.ru_utime + use.ru_stime


def measure(
    args: list[str], runs: int, env: dict[str, str], cold_root: Path | None
) -> tuple[float, float, float, float]:
    """Medians (s) of the command's wall time, the baseline's wall time (run before
    each), the command's CPU time and the baseline's CPU time."""
    base, cmd, base_cpu, cmd_cpu = [], [], [], []
    for n in range(runs):
        c0 = cpu_of_children()
        base.append(timed([sys.executable, "-c", "import numpy"], env))
        c1 = cpu_of_children()
        run_env = dict(env)
        if cold_root is not None:  # a fresh, empty derivation cache
            fresh = cold_root / f"cold-{n}"
            shutil.rmtree(fresh, ignore_errors=True)
            run_env["STRAPCAL_CACHE_DIR"] = str(fresh)
        cmd.append(timed(strapcal() + args, run_env))
        base_cpu.append(c1 - c0)
        cmd_cpu.append(cpu_of_children() - c1)
    med = statistics.median
    return med(cmd), med(base), med(cmd_cpu), med(base_cpu)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--only", help="comma-separated command names (default: all)")
    ap.add_argument("--no-cold", dest="cold", action="store_false", help="warm cache only")
    ap.add_argument(
        "--no-compile", dest="compile", action="store_false", help="do not byte-compile first"
    )
    opts = ap.parse_args()
    if opts.compile:
        compile_bytecode(ROOT / "generator", ROOT / "codegen")
    chosen = set(opts.only.split(",")) if opts.only else None
    with tempfile.TemporaryDirectory(prefix="strapcal-latency-") as tmp_name:
        tmp = Path(tmp_name)
        env = {**os.environ, "STRAPCAL_CACHE_DIR": str(tmp / "warm-cache")}
        env.pop("SOURCE_DATE_EPOCH", None)
        # Fill the warm cache and make the results file the later commands read.
        subprocess.run(
            strapcal()
            + ["calibrate", str(BIB / "service.xml"), "--data", str(BIB / "data")]
            + ["--out", str(tmp / "results"), "--quiet"],
            env=env,
            check=True,
            stdout=subprocess.DEVNULL,
        )
        fill = {"tmp": str(tmp), "results": str(tmp / "results" / "results.xml")}
        print(f"load average at start: {os.getloadavg()}; byte-compiled first: {opts.compile}")
        print(
            f"{'command':10s} {'cache':5s} {'median s':>9s} {'numpy s':>8s} {'ratio':>7s} "
            f"{'goal':>6s}  verdict  {'CPU s':>6s} {'CPU ratio':>9s}"
        )
        for name, template, goal in COMMANDS:
            if chosen and name not in chosen:
                continue
            args = [a.format(**fill) for a in template]
            if name == "calibrate":
                args.append("--quiet")
            for label, cold in (("warm", None), ("cold", tmp / "cold")):
                if label == "cold" and not opts.cold:
                    continue
                t_cmd, t_np, c_cmd, c_np = measure(args, opts.runs, env, cold)
                ratio = t_cmd / t_np
                # The goals are for the warm cache; a cold run pays the derivation once.
                verdict = ("met" if ratio <= goal else "NOT met") if label == "warm" else "-"
                print(
                    f"{name:10s} {label:5s} {t_cmd:9.3f} {t_np:8.3f} {ratio:6.1f}x "
                    f"{goal:5.0f}x  {verdict:7s}  {c_cmd:6.2f} {c_cmd / c_np:8.1f}x",
                    flush=True,
                )
        print(f"load average at end: {os.getloadavg()}")


if __name__ == "__main__":
    main()
