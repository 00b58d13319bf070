"""`strapcal demo`: the whole chain on a bundled example, in one working folder.

simulate (unless data is given) → calibrate → results file → C and Ada code,
protocols (one signed with demo keys) and documentation sections. Each step
writes its files atomically.
"""

from __future__ import annotations

import importlib.resources
from collections.abc import Iterator
from pathlib import Path
from typing import Literal

from strapcal.analysis.pipeline import RESULTS_NAME, calibrate
from strapcal.cli.demo_render import demo_outputs
from strapcal.codegen.flight import generate_table
from strapcal.codegen.run import generate_code
from strapcal.errors import StrapcalError
from strapcal.readers import SIMULATED_MARKER, read_data
from strapcal.results.overall import overall_outcome
from strapcal.results.write import write_results
from strapcal.service.loader import load_service_file
from strapcal.simulate.files import simulate
from strapcal.simulate.truth import load_truth

EXAMPLES = ("bib", "bdus-d", "bdus-v")
DEMO_SEED = 1


def example_file(example: str, name: str) -> Path:
    """A bundled example's file (service.xml, truth.xml), from the installed package."""
    if example not in EXAMPLES:
        raise StrapcalError(
            "", f"example {example!r}", f"no such bundled example (one of: {', '.join(EXAMPLES)})"
        )
    path = importlib.resources.files("strapcal.examples").joinpath(example, name)
    return Path(str(path))


def run_demo(
    example: str, out: Path, data: str | None = None, quiet: bool = False
) -> Iterator[str]:
    """Run the chain; yields one line per file or folder written."""
    service_path = example_file(example, "service.xml")
    service = load_service_file(str(service_path))
    if data is None:
        truth = load_truth(str(example_file(example, "truth.xml")), service)
        data_dir = out / "data"
        # A folder the demo simulated before (it holds the marker) may be replaced.
        again = (data_dir / SIMULATED_MARKER).is_file()
        files = simulate(service, truth, data_dir, DEMO_SEED, force=again)
        yield f"simulated {len(files)} raw file(s) into {data_dir} (seed {DEMO_SEED})"
        data = str(data_dir)
    notes: list[str] = []
    results = calibrate(service, read_data(service, data), quiet, notes)
    yield from (f"note: {n}" for n in notes)
    results_path = out / RESULTS_NAME
    write_results(results, results_path)
    # The certificate's verdict: every decision under the stated rule (results.overall).
    outcome = overall_outcome(results)
    if outcome is None:
        yield f"results: {results_path} (no verdict: no parameter has a tolerance)"
    else:
        yield f"results: {results_path} (verdict under the decision rule: {outcome.upper()})"
    yield from _downstream(results_path, service_path, out, quiet)


def _downstream(results_path: Path, service_path: Path, out: Path, quiet: bool) -> Iterator[str]:
    """Generated C and Ada (the baked form, then the flight routine of the device type
    with this unit's table), the protocol and the documentation sections: each reads
    the results file (and the routine the service file)."""
    for lang in ("c", "ada"):
        files = generate_code(results_path, lang, out / "generated" / lang)
        yield f"{lang} code: {', '.join(str(p) for p in files)}"
    flight: tuple[Literal["c", "ada"], ...] = ("c", "ada")
    for lang in flight:
        target = out / "generated" / f"flight-{lang}"
        files = generate_table(results_path, service_path, lang, target, with_routine=True)
        yield f"{lang} flight routine and table: {', '.join(str(p) for p in files)}"
    yield from demo_outputs(results_path, out, quiet)
