"""Benchmark: symbolic model derivation, cold (empty cache) and warm (cached source).

The largest example (examples/bib: A1–A3, G1–G3, static and dynamic positions)
needs the accelerometer and gyro models in both views. Each measurement runs in
a fresh interpreter so a warm run shows what a user waits for: loading the cached
source, no SymPy. Goals: warm < 0.2 s, cold < 20 s.

    .venv/bin/python benchmarks/model.py
"""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
import time

CHILD = r"""
import json, math, sys, time
t0 = time.perf_counter()
from strapcal.model.jacobians import model_jacobians
from strapcal.service import Stand
t_import = time.perf_counter() - t0
stand = Stand("bib", math.radians(55.7558), 9.81552, 7.292115e-5)
channels = [("A1", "accelerometer"), ("A2", "accelerometer"), ("A3", "accelerometer"),
            ("G1", "gyro"), ("G2", "gyro"), ("G3", "gyro")]
t1 = time.perf_counter()
hashes = {(ch, view): model_jacobians(stand, kind, view, sys.argv[1]).model_hash
          for ch, kind in channels for view in ("instant", "full-turn")}
t_models = time.perf_counter() - t1
print(json.dumps({"import": t_import, "models": t_models,
                  "sympy_loaded": "sympy" in sys.modules,
                  "distinct_models": len(set(hashes.values()))}))
"""


def run(cache_dir: str) -> tuple[dict, float]:
    """One fresh interpreter: its own timings and the wall time of the process."""
    t0 = time.perf_counter()
    out = subprocess.run(
        [sys.executable, "-c", CHILD, cache_dir], check=True, capture_output=True, text=True
    ).stdout
    return json.loads(out.strip().splitlines()[-1]), time.perf_counter() - t0


def main() -> None:
    with tempfile.TemporaryDirectory(prefix="strapcal-bench-") as cache:
        cold, cold_wall = run(cache)
        warm, warm_wall = run(cache)
    print(f"models derived: {cold['distinct_models']} (2 kinds x 2 views, shared by 6 channels)")
    for name, r, wall in (("cold", cold, cold_wall), ("warm", warm, warm_wall)):
        print(
            f"{name}: model_jacobians {r['models']:.3f} s, strapcal import "
            f"{r['import']:.3f} s, process {wall:.3f} s, sympy imported: {r['sympy_loaded']}"
        )
    ratio = cold["models"] / max(warm["models"], 1e-9)
    print(f"cold/warm ratio (model_jacobians): {ratio:.0f}x")
    ok = warm["models"] < 0.2 and cold["models"] < 20.0
    print("goals (warm < 0.2 s, cold < 20 s):", "met" if ok else "NOT met")


if __name__ == "__main__":
    main()
