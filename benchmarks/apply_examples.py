"""benchmarks/apply.py on the three real examples' apply models: instructions
per call (callgrind) of the generated C apply function against the two plain
dense references in C (per-term and feature-sharing), from examples/X/results.xml.

Inputs: each unknown drawn at 0.2..1 of its range with a random sign (seed 1),
the range g for accelerations and the plan's largest table rate for rates
(the counts hardly depend on the values: fixed Gauss-Newton steps, no
data-dependent loops).

Run: .venv/bin/python benchmarks/apply_examples.py
"""

from __future__ import annotations

import importlib.util
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from strapcal.model.kinematics import rate_of  # noqa: E402
from strapcal.results.read import load_results  # noqa: E402
from strapcal.service.loader import load_service_file  # noqa: E402
from vectors import Shape  # noqa: E402

EXAMPLES = ("bib", "bdus-d", "bdus-v")


def _bench_module():
    spec = importlib.util.spec_from_file_location("bench_apply", ROOT / "benchmarks" / "apply.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)  # type: ignore[union-attr]
    return module


def example_shape(example: str) -> Shape:
    """The example's ApplyModel with SI input ranges (m/s^2, rad/s, K)."""
    model = load_results(ROOT / "examples" / example / "results.xml").apply_model
    service = load_service_file(str(ROOT / "examples" / example / "service.xml"))
    rate = max(abs(rate_of(p)) for p in service.plan.positions) or service.stand.earth_rate
    span = {"a": service.stand.g, "w": rate, "T": 300.0}
    return Shape(
        example,
        model,
        tuple(span[u[0]] for u in model.unknowns),
        tuple(span[u[0]] for u in model.auxiliary),
    )


def main() -> None:
    bench = _bench_module()
    print(bench.HEADER)
    for example in EXAMPLES:
        shape = example_shape(example)
        with tempfile.TemporaryDirectory() as tmp:
            gen, ref, shared = bench.measure(shape, Path(tmp))
        print(bench.row(example, gen, ref, shared))


if __name__ == "__main__":
    np.seterr(all="raise")
    main()
