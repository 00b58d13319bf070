"""The top-level API for studies: load_truth, simulate, draw_stand_errors.

The in-memory data must be what the readers get from the files `write` produces,
faults must reach the readers, and the stand-error draw must be montecarlo's.
"""

from __future__ import annotations

import dataclasses
import gc
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import strapcal
from conftest import ROOT
from strapcal.analysis.montecarlo.runs import draw_stand_errors, run_seeds

EXAMPLE = ROOT / "examples" / "bdus-v"


@pytest.fixture(scope="module")
def service():
    return strapcal.load_service_file(EXAMPLE / "service.xml")


@pytest.fixture(scope="module")
def truth(service):
    return strapcal.load_truth(EXAMPLE / "truth.xml", service)


def _samples(raw, name: str) -> dict[str, np.ndarray]:
    chunks = list(raw.by_name(name).chunks())
    return {
        key: np.concatenate([getattr(c, key) for c in chunks])
        for key in ("readings", "time", "temperature")
    }


def test_import_stays_light_and_simulate_survives_its_package_import() -> None:
    code = (
        "import sys, strapcal\n"
        "assert not any(m.split('.')[0] in ('numpy', 'lxml', 'scipy') for m in sys.modules)\n"
        "import strapcal.simulate.truth\n"
        "assert callable(strapcal.simulate) and strapcal.simulate.truth.Truth\n"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr


def test_in_memory_data_are_what_the_readers_get_from_the_written_files(
    service, truth, tmp_path: Path
) -> None:
    raw = strapcal.simulate(service, truth, seed=3)
    assert raw.file_sha256 == {}  # nothing was written
    written = raw.write(tmp_path)
    assert len(written) == len(service.plan.positions)
    read = strapcal.read_data(service, tmp_path)
    for p in service.plan.positions:
        mine, theirs = _samples(raw, p.name), _samples(read, p.name)
        for key in mine:
            np.testing.assert_array_equal(mine[key], theirs[key], err_msg=f"{p.name} {key}")


def test_faults_reach_the_readers_and_the_temporary_files_go(service, truth, tmp_path) -> None:
    faults = strapcal.Faults(bad_checksum_frames=1, seed=3)
    raw = strapcal.simulate(EXAMPLE / "service.xml", EXAMPLE / "truth.xml", 3, None, faults)
    for p in raw.positions:
        list(p.chunks())
        assert p.quality.bad_checksums == 1, p.quality
    raw.write(tmp_path)
    assert raw.file_sha256 == strapcal.read_data(service, tmp_path).file_sha256
    folder = Path(raw.directory)
    assert folder.is_dir()
    del raw, p
    gc.collect()
    assert not folder.exists()


def test_stand_errors_replace_the_truth_files(service, truth) -> None:
    # 0.1 % of the commanded rate: far more than a reading's step at any turning rate.
    errors = dataclasses.replace(truth.stand, rate=truth.stand.rate + 1e-3)
    raw = strapcal.simulate(service, truth, seed=3, stand_errors=errors)
    assert raw.truth.stand == errors
    turning = next(p.name for p in service.plan.positions if p.kind != "static")
    plain = strapcal.simulate(service, truth, seed=3)
    moved = _samples(raw, turning)["readings"] - _samples(plain, turning)["readings"]
    assert np.any(moved != 0.0)


def test_draw_stand_errors_is_the_montecarlo_draw(service) -> None:
    seq = run_seeds(11, 3)[2][1]
    assert strapcal.draw_stand_errors(service, seq) == draw_stand_errors(service, seq)
    a, b = strapcal.draw_stand_errors(service, 5), strapcal.draw_stand_errors(service, 5)
    assert a == b and a != strapcal.draw_stand_errors(service, 6)
    common, own = a  # the run's common offsets and each plan position's own
    assert isinstance(common, strapcal.StandErrors)
    assert set(own) == {p.name for p in service.plan.positions}
    assert all(isinstance(e, strapcal.StandErrors) for e in own.values())
