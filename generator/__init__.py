"""strapcal: calibration of strapdown inertial measurement units on a rate table.

The public API (each imported on first use, so `import strapcal` stays fast):

* `load_service_file(path) -> ServiceFile`
* `read_data(service, directory) -> RawData`
* `calibrate(service, data) -> Results` (service: a ServiceFile or a path;
  data: RawData from read_data or a directory)
* `write_results(results, path) -> str` and `load_results(path) -> Results`
* `apply(model, readings, mask=None, auxiliary=None) -> (x, status)`: the physical
  vector from raw readings (model: Results or its ApplyModel)

For studies (simulation from a known truth):

* `load_truth(path, service) -> Truth`
* `simulate(service, truth, seed=1, stand_errors=None, faults=None) -> SimulatedRaw`:
  raw data `calibrate` accepts, `.write(folder)` writes them as the device's files
* `draw_stand_errors(service, seed) -> (StandErrors, {position: StandErrors})`: the
  draw `montecarlo` makes (the run's common offsets, each position's own)
* `StandErrors`, `Faults`: the dataclasses the two arguments of `simulate` take
"""

from __future__ import annotations

from typing import Any

from strapcal.threads import pin_environment
from strapcal.version import __version__

pin_environment()  # before NumPy loads: results must not depend on the core count

__all__ = [
    "load_service_file",
    "read_data",
    "calibrate",
    "write_results",
    "load_results",
    "apply",
    "load_truth",
    "simulate",
    "draw_stand_errors",
    "StandErrors",
    "Faults",
    "StrapcalError",
    "__version__",
]


def load_service_file(path: str):
    """Load, validate and convert a service file to SI dataclasses."""
    from strapcal.service.loader import load_service_file as load

    return load(str(path))


def read_data(service, directory):
    """The raw data of a run (lazy, streaming) as the service file's interface says."""
    from strapcal.readers import read_data as read

    return read(service, directory)


def calibrate(service, data, quiet: bool = True):
    """Fit K over all samples, run the canonical method and the error analysis.

    `service`: a ServiceFile or the path of one; `data`: what `read_data` returned,
    or the directory of the raw files. Returns the Results (write them with
    `write_results`).
    """
    from strapcal.analysis.pipeline import calibrate as run
    from strapcal.service import ServiceFile

    sf = service if isinstance(service, ServiceFile) else load_service_file(service)
    raw = data if hasattr(data, "positions") else read_data(sf, data)
    return run(sf, raw, quiet)


def write_results(results, path) -> str:
    """Write a results file atomically; returns the SHA-256 of its bytes."""
    from strapcal.results.write import write_results as write

    return write(results, path)


def load_results(path):
    """Load and validate a results file: its seal, verdict and apply model are
    checked against its values (`strapcal.results.trust`)."""
    from strapcal.results.trust import load_checked

    return load_checked(str(path))


def apply(model, readings, mask: int | None = None, auxiliary=None):
    """Physical vector (SI, in the order of model.unknowns) and status from readings.

    `readings` (C,) or (n, C) in reading units (LSB or tick ratio), device order;
    `mask` the healthy channels (bit c = channel c) for redundant units;
    `auxiliary` the inputs no channel senses (e.g. acceleration, m/s^2, for a
    rate-only unit's g-sensitivity).
    """
    from strapcal.model.apply.solve import apply as run
    from strapcal.results import Results

    if isinstance(model, Results):
        from strapcal.errors import StrapcalError
        from strapcal.results.trust import consistency_problems

        problems = consistency_problems(model)
        if problems:
            raise StrapcalError("results", "apply", "refused: " + "; ".join(problems[:3]))
    m = getattr(model, "apply_model", model)
    return run(m, readings, mask, auxiliary)


def _service(service):
    from strapcal.service import ServiceFile

    return service if isinstance(service, ServiceFile) else load_service_file(service)


def load_truth(path, service):
    """Load and validate a truth file (the true device and stand of a simulation),
    its channels matched to `service` (a ServiceFile or the path of one)."""
    from strapcal.simulate.truth import load_truth as load

    return load(str(path), _service(service))


def draw_stand_errors(service, seed):
    """One draw of the stand errors as each `montecarlo` run makes it, under the service
    file's stand-error model: (the run's common offsets, {position: its own offsets}),
    SI, rate relative; `simulate(..., stand_errors=...)` takes the pair. `seed`: an int
    or a numpy SeedSequence."""
    from strapcal.analysis.montecarlo.runs import draw_stand_errors as draw

    return draw(_service(service), seed)


_LAZY = {
    "StrapcalError": "strapcal.errors",
    "StandErrors": "strapcal.model.kinematics",
    "Faults": "strapcal.readers.writers",
}


def __getattr__(name: str) -> Any:
    import importlib

    if name == "simulate":
        # The stage package itself, made callable (strapcal/simulate/__init__.py): a
        # function of that name here would be replaced by the package on its first import.
        return importlib.import_module("strapcal.simulate")
    if name in _LAZY:
        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(name)
