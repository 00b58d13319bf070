"""Fuzz cases for the CLI: one example, one target file, one mutation, one seed.

Targets: the service file, a raw data file (text or binary), the truth file, the
results file (as shipped, or edited and sealed again so that only the value checks
can catch it). `apply_case` makes the working copy and mutates it; `COMMANDS`
says which commands read each target. `silent_change` compares a calibration on
mutated raw data with the shipped results.
"""

from __future__ import annotations

import math
import shutil
from pathlib import Path

import numpy as np
from clifuzz_hostile import BINARY_HOSTILE, TEXT_HOSTILE, XML_HOSTILE
from clifuzz_mutate import BYTES, LINES, XML
from clifuzz_run import EXAMPLES, Case, working_copy

EXAMPLE_NAMES = ("bib", "bdus-d", "bdus-v", "mpu6050-handheld")
COMMANDS = {
    "service": (
        "validate",
        "plan",
        "budget",
        "codegen-routine",
        "inspect",
        "calibrate",
        "simulate",
    ),
    "data": ("inspect", "calibrate"),
    "truth": ("simulate",),
    "results": ("codegen", "codegen-table", "archive", "docs", "protocol"),
    "results-resealed": ("codegen", "codegen-table", "archive", "docs", "protocol"),
}
DATA_FILES = {
    "other-example",
    "swap-files",
    "delete-file",
    "binary-swap-fields",
    "binary-scale-field",
}
MUTATORS = {
    "service": {**XML, **XML_HOSTILE, **BYTES},
    "truth": {**XML, **XML_HOSTILE, **BYTES},
    "results": {**XML, **XML_HOSTILE, **BYTES},
    "results-resealed": {**XML, **XML_HOSTILE},
    "data": {
        **BYTES,
        **LINES,
        **TEXT_HOSTILE,
        **BINARY_HOSTILE,
        **{k: None for k in DATA_FILES},
    },
}


def _data_files(case: Case) -> list[Path]:
    return sorted(p for p in case.data.iterdir() if p.is_file() and p.name != "SIMULATED")


def _binary_fields(case: Case, data: bytes, rng: np.random.Generator, swap: bool) -> bytes | None:
    """Two reading fields exchanged (or one scaled by 2) in every frame of a binary
    file, each frame's checksum recomputed: valid frames with wrong values."""
    from strapcal.readers import checksums
    from strapcal.readers.binary import frame_dtype
    from strapcal.service.loader import load_service_file

    fmt = load_service_file(str(EXAMPLES / case.example / "service.xml")).interface.binary
    if fmt is None:
        return None
    dt = frame_dtype(fmt)
    n = len(data) // dt.itemsize
    frames = np.frombuffer(data[: n * dt.itemsize], dt).copy()
    reading = [f.name for f in fmt.fields if f.role == "reading"]
    a, b = (reading[int(i)] for i in rng.choice(len(reading), size=2, replace=False))
    if swap:
        frames[a], frames[b] = frames[b].copy(), frames[a].copy()
    else:
        frames[a] = (frames[a].astype(np.int64) * 2).clip(
            np.iinfo(frames[a].dtype).min, np.iinfo(frames[a].dtype).max
        )
    if fmt.checksum != "none":
        rows = frames.view(np.uint8).reshape(n, dt.itemsize)
        at = dt.itemsize - checksums.checksum_size(fmt.checksum)
        frames["_checksum"] = checksums.compute(fmt.checksum, rows, fmt.checksum_from, at)
    return frames.tobytes() + data[n * dt.itemsize :]


def _timestamp_first(case: Case) -> bool:
    from strapcal.service.loader import load_service_file

    text = load_service_file(str(EXAMPLES / case.example / "service.xml")).interface.text
    return text is not None and text.columns[0].role == "timestamp"


def _mutate_data(case: Case, kind: str, rng: np.random.Generator) -> str | None:
    files = _data_files(case)
    target = files[int(rng.integers(0, len(files)))]
    if kind == "delete-file":
        target.unlink()
        return target.name
    if kind == "swap-files":
        if len(files) < 2:
            return None
        other = files[(files.index(target) + 1 + int(rng.integers(0, len(files) - 1))) % len(files)]
        a, b = target.read_bytes(), other.read_bytes()
        target.write_bytes(b)
        other.write_bytes(a)
        return f"{target.name}<->{other.name}"
    if kind == "other-example":
        others = [e for e in EXAMPLE_NAMES if e != case.example]
        ex = others[int(rng.integers(0, len(others)))]
        pool = sorted(p for p in (EXAMPLES / ex / "data").iterdir() if p.name != "SIMULATED")
        shutil.copy(pool[int(rng.integers(0, len(pool)))], target)
        return f"{target.name} from {ex}"
    data = target.read_bytes()
    if kind == "time-scale" and not _timestamp_first(case):
        return None  # the first column is a reading: scaling it is another unit, not damage
    if kind.startswith("binary-"):
        new = _binary_fields(case, data, rng, kind == "binary-swap-fields")
    else:
        new = {**BYTES, **LINES, **TEXT_HOSTILE, **BINARY_HOSTILE}[kind](data, rng)
    if new is None or new == data:
        return None
    target.write_bytes(new)
    return target.name


def _reseal(path: Path) -> None:
    from lxml import etree
    from strapcal.results.seal import apply_seal

    try:
        root = etree.fromstring(path.read_bytes())
    except etree.XMLSyntaxError:
        return
    apply_seal(root)
    path.write_bytes(etree.tostring(root, xml_declaration=True, encoding="UTF-8"))


def apply_case(example: str, target: str, kind: str, seed: int, folder: Path) -> tuple[Case, str]:
    """The working copy in `folder` with one mutation; (case, what was mutated) or
    (case, "") when the mutation does not apply to this example."""
    case = working_copy(example, folder)
    rng = np.random.default_rng([34, seed, EXAMPLE_NAMES.index(example), len(kind), len(target)])
    if target == "data":
        return case, _mutate_data(case, kind, rng) or ""
    path = {"service": case.service, "truth": case.truth}.get(target, case.results)
    if path is None:
        return case, ""
    data = path.read_bytes()
    new = MUTATORS[target][kind](data, rng)
    if new is None or new == data:
        return case, ""
    path.write_bytes(new)
    if target == "results-resealed":
        _reseal(path)
    return case, path.name


def silent_change(case: Case, out: Path) -> str | None:
    """For a calibration of mutated raw data that exited 0: the worst printed parameter
    more than 5 shipped σ from the shipped results, unless the results record a warning."""
    from strapcal.results.read import load_results

    new = load_results(out / "results.xml")
    if new.warnings:
        return None
    ref = load_results(EXAMPLES / case.example / "results.xml")
    for f_ref, f_new in zip(ref.fits, new.fits):
        # a result marked inadequate or with new flagged positions carries its note
        if f_new.adequate is False and f_ref.adequate is not False:
            return None
        if set(f_new.flagged_positions) - set(f_ref.flagged_positions):
            return None
    worst, what = 0.0, ""
    for f_ref, f_new in zip(ref.fits, new.fits):
        for p, q in zip(f_ref.parameters, f_new.parameters):
            if not math.isfinite(q.value):
                return f"{f_new.channel} {q.name} = {q.value!r}"
            if p.sigma <= 0.0:  # fixed by the frame (hand-held angles): must stay put
                if q.value != p.value:
                    return f"{f_new.channel} {q.name} = {q.value!r}, fixed at {p.value!r}"
                continue
            z = abs(q.value - p.value) / p.sigma
            if z > worst:
                worst, what = z, f"{f_new.channel} {q.name} off by {z:.1f} σ"
    return what if worst > 5.0 else None
