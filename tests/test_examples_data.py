"""The shipped example data and results are reproducible: simulating again with
seed 1 gives the shipped raw files byte for byte, and calibrating the shipped
raw files gives the shipped results.xml byte for byte.

The results record the tool version and the model hash (symbolic.py /
jacobians.py), and every number of the fit: a change to any of those changes
them. The fix is then to run examples/regenerate.py and review the diff.
"""

from __future__ import annotations

import difflib
import hashlib
from pathlib import Path

import pytest
from strapcal.analysis.pipeline import RESULTS_NAME, calibrate
from strapcal.readers import read_data
from strapcal.results.read import load_results, results_from_bytes
from strapcal.results.write import write_results
from strapcal.service.loader import load_service_file
from strapcal.simulate.files import simulate
from strapcal.simulate.truth import load_truth

EXAMPLES_DIR = Path(__file__).resolve().parents[1] / "examples"
EXAMPLES = ("bib", "bdus-d", "bdus-v")
# Real recordings ship their data: only the simulation test does not apply to them.
REAL_EXAMPLES = ("mpu6050-handheld",)
SEED = 1
REGENERATE = "run `/opt/venv/bin/python examples/regenerate.py` and review git diff examples/"


def _hashes(folder: Path) -> dict[str, str]:
    return {
        p.relative_to(folder).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted(folder.rglob("*"))
        if p.is_file()
    }


def _why(shipped: bytes, produced: bytes) -> str:
    """Which header fields moved, and the first differing lines."""
    old, new = results_from_bytes(shipped).header, results_from_bytes(produced).header
    moved = [
        f"{name}: shipped {getattr(old, name)!r}, now {getattr(new, name)!r}"
        for name in ("tool_version", "model_hash", "created_from")
        if getattr(old, name) != getattr(new, name)
    ]
    diff = difflib.unified_diff(
        shipped.decode().splitlines(),
        produced.decode().splitlines(),
        "shipped",
        "produced",
        lineterm="",
        n=0,
    )
    return "\n".join(moved + list(diff)[:30])


@pytest.mark.parametrize("example", EXAMPLES)
def test_simulation_reproduces_the_shipped_data(example: str, tmp_path: Path) -> None:
    folder = EXAMPLES_DIR / example
    service = load_service_file(str(folder / "service.xml"))
    simulate(service, load_truth(str(folder / "truth.xml"), service), tmp_path, SEED)
    shipped, produced = _hashes(folder / "data"), _hashes(tmp_path)
    assert shipped.keys() == produced.keys(), (
        f"{example}: raw file names differ from examples/{example}/data; {REGENERATE}"
    )
    differing = [name for name in shipped if shipped[name] != produced[name]]
    assert not differing, (
        f"{example}: {len(differing)} raw file(s) differ with seed {SEED} "
        f"(first: {differing[0]}); {REGENERATE}"
    )


@pytest.mark.parametrize("example", EXAMPLES + REAL_EXAMPLES)
def test_results_record_the_shipped_files(example: str) -> None:
    folder = EXAMPLES_DIR / example
    header = load_results(folder / RESULTS_NAME).header
    recorded = {f.path: f.sha256 for f in header.raw_files}
    assert recorded == _hashes(folder / "data"), (
        f"{example}: results.xml and data/ are from different runs; {REGENERATE}"
    )
    service_sha = hashlib.sha256((folder / "service.xml").read_bytes()).hexdigest()
    assert header.service_file.sha256 == service_sha, (
        f"{example}: service.xml changed since results.xml was made; {REGENERATE}"
    )


@pytest.mark.parametrize("example", EXAMPLES + REAL_EXAMPLES)
def test_calibration_reproduces_the_shipped_results(
    example: str, tmp_path: Path, monkeypatch
) -> None:
    monkeypatch.delenv("SOURCE_DATE_EPOCH", raising=False)
    folder = EXAMPLES_DIR / example
    service = load_service_file(str(folder / "service.xml"))
    results = calibrate(service, read_data(service, str(folder / "data")), quiet=True)
    write_results(results, tmp_path / RESULTS_NAME)
    shipped, produced = (folder / RESULTS_NAME).read_bytes(), (tmp_path / RESULTS_NAME).read_bytes()
    assert shipped == produced, (
        f"{example}: calibrating examples/{example}/data no longer gives the shipped "
        f"results.xml (tool version, model hash or fit changed); {REGENERATE}\n"
        + _why(shipped, produced)
    )
