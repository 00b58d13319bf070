"""Redo the shipped example outputs: raw data, results file and generated code.

For each example X (bib, bdus-d, bdus-v; mpu6050-handheld, a real recording):

1. examples/X/data/         strapcal simulate X/service.xml --truth X/truth.xml --seed 1
                            (not for the real recordings of REAL_EXAMPLES: their data are shipped)
2. examples/X/results.xml   strapcal calibrate X/service.xml --data X/data --out X
3. examples/X/generated/c/ and generated/ada/   strapcal codegen (double), and
   generated/c-float32/ for the examples in FLOAT32_EXAMPLES.
4. examples/X/generated/flight-c/ and flight-ada/   strapcal codegen RESULTS --service
   (the device type's routine and the unit's table, double).

and examples/numeric-platform.json: the NumPy/SciPy/BLAS/SIMD platform the bytes were
made on (strapcal.threads.numeric_platform).

The results record the tool version and the model hash (the content of
symbolic.py and the jacobian modules), so they change whenever those do: run this, review
`git diff examples/`, commit. SOURCE_DATE_EPOCH is removed from the environment
so the results file is dated "undated", as the tests expect.

Run: .venv/bin/python examples/regenerate.py [EXAMPLE ...]  (any venv with the project
installed; on the platform of examples/numeric-platform.json the bytes are the same)
"""

from __future__ import annotations

import json
import os
import shutil
import sys
from pathlib import Path

from strapcal.analysis.pipeline import RESULTS_NAME, calibrate
from strapcal.codegen.flight import generate_table
from strapcal.codegen.run import generate_code
from strapcal.readers import read_data
from strapcal.results.write import write_results
from strapcal.service.loader import load_service_file
from strapcal.simulate.files import simulate
from strapcal.simulate.truth import load_truth
from strapcal.threads import numeric_platform

HERE = Path(__file__).resolve().parent
SIMULATED_EXAMPLES = ("bib", "bdus-d", "bdus-v")
# Real recordings: the data are the recording itself (with its licence), never simulated.
REAL_EXAMPLES = ("mpu6050-handheld",)
EXAMPLES = SIMULATED_EXAMPLES + REAL_EXAMPLES
SEED = 1
PLATFORM_NAME = "numeric-platform.json"
# One float32 variant is enough to pin the single-precision printing.
FLOAT32_EXAMPLES = ("bib",)
# (folder under generated/, language, scalar)
VARIANTS = (("c", "c", "double"), ("ada", "ada", "double"))
FLOAT32_VARIANT = ("c-float32", "c", "float")
# (folder under generated/, language, scalar) of the routine + table form
FLIGHT_VARIANTS = (("flight-c", "c", "double"), ("flight-ada", "ada", "double"))


def variants(example: str) -> tuple[tuple[str, str, str], ...]:
    """The generated-code folders of `example`: (folder, language, scalar)."""
    extra = (FLOAT32_VARIANT,) if example in FLOAT32_EXAMPLES else ()
    return VARIANTS + extra


def _fresh(directory: Path) -> Path:
    """An empty `directory`: stale files of an earlier run must not survive."""
    if directory.exists():
        shutil.rmtree(directory)
    directory.mkdir(parents=True)
    return directory


def regenerate(example: str, root: Path = HERE) -> list[str]:
    """Simulate, calibrate and emit code for one example under `root`/`example`;
    returns one line per step for the console."""
    folder = root / example
    service = load_service_file(str(folder / "service.xml"))
    data = folder / "data"
    if example in REAL_EXAMPLES:
        raw = read_data(service, str(data))
        count = len(raw.file_sha256)
    else:
        truth = load_truth(str(folder / "truth.xml"), service)
        count = len(simulate(service, truth, _fresh(data), SEED))
        raw = read_data(service, str(data))
    results = calibrate(service, raw, quiet=True)
    results_path = folder / RESULTS_NAME
    write_results(results, results_path)
    lines = [f"{example}: {count} raw file(s), {results_path.relative_to(root)}"]
    generated = _fresh(folder / "generated")
    for sub, lang, scalar in variants(example):
        paths = generate_code(results_path, lang, generated / sub, scalar)  # type: ignore[arg-type]
        lines.append(f"{example}: generated/{sub}: {', '.join(p.name for p in paths)}")
    for sub, lang, scalar in FLIGHT_VARIANTS:
        paths = generate_table(
            results_path,
            folder / "service.xml",
            lang,  # type: ignore[arg-type]
            generated / sub,
            scalar,  # type: ignore[arg-type]
            with_routine=True,
        )
        lines.append(f"{example}: generated/{sub}: {', '.join(p.name for p in paths)}")
    return lines


def main(argv: list[str]) -> int:
    """Regenerate the examples named in `argv` (all when empty)."""
    os.environ.pop("SOURCE_DATE_EPOCH", None)
    chosen = argv or list(EXAMPLES)
    unknown = [x for x in chosen if x not in EXAMPLES]
    if unknown:
        print(
            f"unknown example(s): {', '.join(unknown)} (one of {', '.join(EXAMPLES)})",
            file=sys.stderr,
        )
        return 2
    for example in chosen:
        for line in regenerate(example):
            print(line)
    # the numeric platform these bytes were made on: elsewhere the tests compare the
    # examples' numbers to their last digits instead of their bytes
    platform = json.dumps(numeric_platform(), indent=1, sort_keys=True) + "\n"
    (HERE / PLATFORM_NAME).write_text(platform, encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
