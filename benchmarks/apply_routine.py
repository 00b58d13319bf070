"""Instructions per call (callgrind) of the two forms of the generated C on the
three examples: the baked function (the unit's numbers as static arrays) and
the device type's routine reading them through its table (the unit's
initializer, checked once before the loop), same inputs, same compiler flags.
The difference is the price of a recalibration without a new build: the table
pointer and the per-call header check (magic, version, width, type hash).

Run: .venv/bin/python benchmarks/apply_routine.py
"""

from __future__ import annotations

import importlib.util
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from strapcal.codegen.flight import generate_table  # noqa: E402
from strapcal.codegen.run import generate_code  # noqa: E402
from strapcal.model.apply.reference import forward  # noqa: E402
from vectors import random_inputs  # noqa: E402

CALLS = (2000, 6000)
SAMPLES = 64


def _module(name: str):
    spec = importlib.util.spec_from_file_location(name, ROOT / "benchmarks" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)  # type: ignore[union-attr]
    return module


DRIVER = r"""
#include <stdlib.h>
#include "%(header)s"
%(table_header)s
static const double READINGS[%(S)d][%(C)d] = { %(readings)s };
static const double AUX[%(S)d][%(A1)d] = { %(aux)s };
volatile double sink;
int main(int argc, char **argv)
{
    long calls = atol(argv[1]), k, bad = 0; double x[%(U)d]; int32_t worst = -1;
    %(check)s
    for (k = 0; k < calls; ++k) {
        const double *n = READINGS[k %% %(S)d];
        bad += %(call)s != 0;
        sink = x[0];
    }
    (void)worst; (void)argc;
    return bad != 0;
}
"""


def per_call(work: Path, sources: list[str], bench) -> float:
    """Instructions per call of the driver built from `sources` in `work`."""
    cmd = ["gcc", "-std=c99", "-O2", "-o", "bench", *sources, "-lm"]
    subprocess.run(cmd, cwd=work, check=True)
    lo, hi = (bench.instructions(work / "bench", n, n, work) for n in CALLS)
    return (hi - lo) / (CALLS[1] - CALLS[0])


def main() -> None:
    bench, examples = _module("apply"), _module("apply_examples")
    print(f"{'example':8} {'baked':>8} {'routine':>8} {'ratio':>6}  (instructions per call)")
    for name in examples.EXAMPLES:
        shape = examples.example_shape(name)
        model = shape.model
        x, aux = random_inputs(shape, SAMPLES, seed=1)
        N = forward(model, x, aux if aux.shape[1] else None)
        C, U, A = len(model.channels), len(model.unknowns), len(model.auxiliary)
        args = ["n"] + ([f"0x{(1 << C) - 1:X}u"] if model.redundant else [])
        args += [f"AUX[k % {SAMPLES}]"] if A else []
        args += ["x"] + (["&worst"] if model.redundant else [])
        common = dict(
            S=SAMPLES,
            C=C,
            U=U,
            A1=max(1, A),
            readings=bench._c_list(N.tolist()),
            aux=bench._c_list(aux.tolist() if A else [[0.0]] * SAMPLES),
        )
        prefix = name.replace("-", "_")
        counts = []
        with tempfile.TemporaryDirectory() as tmp:
            work = Path(tmp)
            results = ROOT / "examples" / name / "results.xml"
            generate_code(results, "c", work)
            baked = DRIVER % dict(
                common,
                header=f"{prefix}_apply.h",
                table_header="",
                check="",
                call=f"(int){prefix}_apply({', '.join(args)})",
            )
            (work / "driver.c").write_text(baked)
            counts.append(per_call(work, [f"{prefix}_apply.c", "driver.c"], bench))
            generate_table(
                results, ROOT / "examples" / name / "service.xml", "c", work, with_routine=True
            )
            table = f"&{prefix}_unit_table"
            routine = DRIVER % dict(
                common,
                header=f"{prefix}_routine.h",
                table_header=f'#include "{prefix}_table.h"',
                check=f"if ({prefix}_routine_check_table({table}) != 0) return 3;",
                call=f"(int){prefix}_routine({table}, {', '.join(args)})",
            )
            (work / "driver.c").write_text(routine)
            sources = [f"{prefix}_routine.c", f"{prefix}_table.c", "driver.c"]
            counts.append(per_call(work, sources, bench))
        print(f"{name:8} {counts[0]:8.0f} {counts[1]:8.0f} {counts[1] / counts[0]:6.3f}")


if __name__ == "__main__":
    np.seterr(all="raise")
    main()
