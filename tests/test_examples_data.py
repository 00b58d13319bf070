"""The shipped example data and results are reproducible: simulating again with
seed 1 gives the shipped raw files byte for byte, and calibrating the shipped
raw files gives the shipped results.xml byte for byte on the numeric platform they
were made on (examples/numeric-platform.json, strapcal.threads.numeric_platform); on
another (another BLAS kernel, SIMD level or library version) the same text with every
number within NUMBER_TOL of its scale.

The results record the tool version and the model hash (symbolic.py /
jacobians.py), and every number of the fit: a change to any of those changes
them. The fix is then to run examples/regenerate.py and review the diff.
"""

from __future__ import annotations

import difflib
import hashlib
import json
from pathlib import Path

import pytest
from lxml import etree
from strapcal.analysis.pipeline import RESULTS_NAME, calibrate
from strapcal.readers import read_data
from strapcal.results.read import load_results, results_from_bytes
from strapcal.results.write import write_results
from strapcal.service.loader import load_service_file
from strapcal.simulate.files import simulate
from strapcal.simulate.truth import load_truth
from strapcal.threads import numeric_platform

EXAMPLES_DIR = Path(__file__).resolve().parents[1] / "examples"
EXAMPLES = ("bib", "bdus-d", "bdus-v")
# Real recordings ship their data: only the simulation test does not apply to them.
REAL_EXAMPLES = ("mpu6050-handheld",)
SEED = 1
REGENERATE = "run `/opt/venv/bin/python examples/regenerate.py` and review git diff examples/"
# Another numeric platform moves a number by ≤ 1.6e-10 of its scale on the examples
# (measured: OpenBLAS Haswell against the kernel the files were made with); a change
# of the code moves them by far more.
NUMBER_TOL = 1e-7


def _same_platform() -> bool:
    path = EXAMPLES_DIR / "numeric-platform.json"
    return path.is_file() and json.loads(path.read_text(encoding="utf-8")) == numeric_platform()


def _number(text: str) -> float | None:
    try:
        return float(text)
    except ValueError:
        return None


def _differences(a: etree._Element, b: etree._Element, path: str = "") -> list[str]:
    """Where the results trees `a` and `b` differ beyond NUMBER_TOL: the same elements,
    attributes and words; numbers within NUMBER_TOL × their scale (an attribute's:
    the largest of it over its siblings of the same tag, so a residual near 0 counts
    against its channel's; a text's: its largest entry). The seal is not compared."""
    if a.tag != b.tag or a.attrib.keys() != b.attrib.keys() or len(a) != len(b):
        return [f"{path}: structure differs"]
    out = []
    siblings = [s for s in (a.getparent() if a.getparent() is not None else [a]) if s.tag == a.tag]
    for key, x in a.attrib.items():
        y = b.attrib[key]
        if x == y or key == "seal":
            continue
        fx, fy = _number(x), _number(y)
        if fx is None or fy is None:
            out.append(f"{path}@{key}: {x!r} against {y!r}")
            continue
        scale = max([abs(fx), abs(fy)] + [abs(_number(s.get(key, "")) or 0.0) for s in siblings])
        if abs(fx - fy) > NUMBER_TOL * scale:
            out.append(f"{path}@{key}: {x} against {y}")
    ta, tb = (a.text or "").split(), (b.text or "").split()
    if ta != tb:
        va, vb = [_number(t) for t in ta], [_number(t) for t in tb]
        if len(ta) != len(tb) or None in va or None in vb:
            out.append(f"{path}: text differs")
        else:
            scale = max(abs(v) for v in va + vb)  # type: ignore[operator, type-var]
            if max(abs(x - y) for x, y in zip(va, vb)) > NUMBER_TOL * scale:  # type: ignore[operator]
                out.append(f"{path}: numbers differ")
    for k, (x, y) in enumerate(zip(a, b)):
        out += _differences(x, y, f"{path}/{etree.QName(x).localname}[{k}]")
    return out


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
    if not _same_platform():
        moved = _differences(etree.fromstring(shipped), etree.fromstring(produced))
        assert not moved, (
            f"{example}: calibrating examples/{example}/data on this numeric platform moves "
            f"{len(moved)} value(s) beyond {NUMBER_TOL:g} of their scale (first: {moved[:3]}); "
            f"{REGENERATE}"
        )
        return
    assert shipped == produced, (
        f"{example}: calibrating examples/{example}/data no longer gives the shipped "
        f"results.xml (tool version, model hash or fit changed); {REGENERATE}\n"
        + _why(shipped, produced)
    )


def test_the_platform_comparison_sees_a_change_of_the_code() -> None:
    # what it lets through is another platform's rounding, not a change of a result
    shipped = (EXAMPLES_DIR / "bib" / RESULTS_NAME).read_bytes()
    tree = etree.fromstring(shipped)
    assert _differences(tree, etree.fromstring(shipped)) == []
    row = next(tree.iter("{*}position-residual"))
    mean = float(row.get("mean"))
    row.set("mean", repr(mean * (1 + 1e-10)))  # rounding: passes
    assert _differences(etree.fromstring(shipped), tree) == []
    sigma = next(e for e in tree.iter("{*}physical-parameter") if float(e.get("sigma")) > 0)
    sigma.set("sigma", repr(float(sigma.get("sigma")) * (1 + 1e-5)))
    assert len(_differences(etree.fromstring(shipped), tree)) == 1
