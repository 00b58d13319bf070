"""Simulated raw data for notebooks and studies (what `strapcal.simulate` returns).

Without faults the samples stay in memory: `strapcal.simulate.inmemory.simulated_raw`
wraps them in the readers' own containers and generates each position on demand, as a
reader re-reads its file, so a study over many seeds writes nothing. Faults are defects
of the device's *files* (bad checksums, dropped frames, NaN fields, a truncated file):
with faults the data go through those files, written by the simulator into a private
temporary folder (removed with the object) and read back by the readers, which meet
the faults exactly as in a real run. Either way `write(folder)` writes the device's
files, the same bytes for the same inputs.
"""

from __future__ import annotations

import dataclasses
import shutil
import tempfile
import weakref
from dataclasses import dataclass
from os import PathLike
from pathlib import Path

from strapcal.model.kinematics import StandErrors
from strapcal.readers import ServiceRawData, read_data
from strapcal.readers.writers import Faults
from strapcal.service import ServiceFile
from strapcal.service.loader import load_service_file
from strapcal.simulate.files import simulate as write_files
from strapcal.simulate.inmemory import simulated_raw
from strapcal.simulate.truth import Truth, load_truth

# A whole run's stand errors, or (common offsets, each position's own) as drawn.
StandDraw = StandErrors | tuple[StandErrors, dict[str, StandErrors]]


@dataclass(kw_only=True)
class SimulatedRaw(ServiceRawData):
    """Raw data simulated from a truth: the `ServiceRawData` that `calibrate` takes,
    plus what made it. `truth` carries the stand errors the run used."""

    service: ServiceFile
    truth: Truth
    seed: int
    faults: Faults | None = None

    def write(self, folder: str | Path) -> list[Path]:
        """Write this run's raw files in the device's format into `folder` (created if
        missing); returns the paths written."""
        return write_files(self.service, self.truth, folder, self.seed, self.faults)


def simulate_raw(
    service: ServiceFile,
    truth: Truth,
    seed: int = 1,
    stand_errors: StandDraw | None = None,
    faults: Faults | None = None,
) -> SimulatedRaw:
    """The raw data of the whole plan simulated from `truth` with `seed`.

    `stand_errors` (SI, rate relative) replace the truth file's stand errors: one
    StandErrors for the whole run, or a draw of `strapcal.draw_stand_errors` (the run's
    common offsets and each position's own);
    `faults` are injected into the device's files (module doc). The samples are
    those `strapcal simulate` writes for the same service file, truth and seed.
    """
    if isinstance(stand_errors, tuple):
        common, own = stand_errors
        truth = dataclasses.replace(truth, stand=common, position_stand=own)
    elif stand_errors is not None:
        truth = dataclasses.replace(truth, stand=stand_errors)
    tmp: str | None = None
    if faults is None:
        raw = simulated_raw(service, truth, seed)
    else:
        tmp = tempfile.mkdtemp(prefix="strapcal-simulated-")
        try:
            write_files(service, truth, tmp, seed, faults)
            raw = read_data(service, tmp)
        except BaseException:
            shutil.rmtree(tmp, ignore_errors=True)
            raise
    fields = {f.name: getattr(raw, f.name) for f in dataclasses.fields(raw)}
    out = SimulatedRaw(**fields, service=service, truth=truth, seed=seed, faults=faults)
    if tmp is not None:
        weakref.finalize(out, shutil.rmtree, tmp, True)
    return out


def simulate(
    service: ServiceFile | str | PathLike[str],
    truth: Truth | str | PathLike[str],
    seed: int = 1,
    stand_errors: StandDraw | None = None,
    faults: Faults | None = None,
) -> SimulatedRaw:
    """`simulate_raw` for scripts and notebooks (`strapcal.simulate(...)`): `service`
    a ServiceFile or its path, `truth` a Truth or the path of a truth file."""
    sf = service if isinstance(service, ServiceFile) else load_service_file(str(service))
    true = truth if isinstance(truth, Truth) else load_truth(str(truth), sf)
    return simulate_raw(sf, true, seed, stand_errors, faults)
