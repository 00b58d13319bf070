"""Raw-file writers: what the device would write, for the simulator and tests.

`write_raw` takes the raw value of every field of every position (integers for
integer fields, floats for float fields) and writes them in the interface's
layout and format: binary frames with sync word, counter and checksum; CSV or
whitespace text with its header line; semi-structured blocks with the block
template; sections by ranges or marker lines. Floats are written as Python's
shortest round-trip repr, so write → read is exact. `Faults` injects the
defects a real recording has, deterministically from a seed.
"""

from __future__ import annotations

import math
import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from strapcal.atomic import write_bytes
from strapcal.readers import checksums
from strapcal.readers.binary import counter_modulo, frame_dtype
from strapcal.service import BinaryFormat, Field, Interface, Plan, Position, TextFormat

FaultSpec = int | Mapping[str, Sequence[int]]


@dataclass(frozen=True)
class Faults:
    """Defects to inject. Each spec is a count per position (frame / record
    indices drawn with `seed`) or explicit indices per position name.

    `nan_field` names the field written as NaN (default: the first float field
    of a binary format, the first reading column of a text format).
    `truncate_bytes` cuts that many bytes off the file of `truncate_position`
    (default: the last file written).
    """

    bad_checksum_frames: FaultSpec = 0
    dropped_frames: FaultSpec = 0
    nan_samples: FaultSpec = 0
    nan_field: str | None = None
    truncate_bytes: int = 0
    truncate_position: str | None = None
    seed: int = 0


def _pick(spec: FaultSpec, name: str, n: int, rng: np.random.Generator) -> np.ndarray:
    """Sorted sample indices of one position a fault spec selects."""
    if isinstance(spec, int):
        k = min(spec, n)
        return np.sort(rng.choice(n, size=k, replace=False)) if k else np.zeros(0, np.int64)
    return np.asarray(sorted(spec.get(name, ())), dtype=np.int64)


def _column(vals: Mapping[str, np.ndarray], f: Field, n: int) -> np.ndarray:
    if f.name in vals:
        return np.asarray(vals[f.name])
    if f.role in ("ignore", "status"):
        return np.zeros(n)
    raise ValueError(f"no values for field {f.name!r}")


def _n_samples(vals: Mapping[str, np.ndarray]) -> int:
    lengths = {len(v) for v in vals.values()}
    if len(lengths) != 1:
        raise ValueError(f"fields of one position differ in length: {sorted(lengths)}")
    return lengths.pop()


def encode_frames(
    fmt: BinaryFormat,
    vals: Mapping[str, np.ndarray],
    name: str,
    faults: Faults,
    rng: np.random.Generator,
) -> bytes:
    """The bytes of one position's frames (sync, fields, checksum), with faults."""
    n = _n_samples(vals)
    arr = np.zeros(n, frame_dtype(fmt))
    arr["_sync"] = np.frombuffer(fmt.sync, np.uint8)
    modulo = counter_modulo(fmt)
    for f in fmt.fields:
        if f.role == "counter" and f.name not in vals:
            arr[f.name] = np.arange(n) % modulo
        else:
            arr[f.name] = _column(vals, f, n)
    nan_at = _pick(faults.nan_samples, name, n, rng)
    if nan_at.size:
        target = faults.nan_field or next(f.name for f in fmt.fields if f.type.startswith("float"))
        arr[target][nan_at] = np.nan
    if fmt.checksum != "none":
        rows = arr.view(np.uint8).reshape(n, arr.dtype.itemsize)
        at = arr.dtype.itemsize - checksums.checksum_size(fmt.checksum)
        arr["_checksum"] = checksums.compute(fmt.checksum, rows, fmt.checksum_from, at)
        bad = _pick(faults.bad_checksum_frames, name, n, rng)
        arr["_checksum"][bad] ^= 0x5A  # any change of the stored value will do
    drop = _pick(faults.dropped_frames, name, n, rng)
    return np.delete(arr, drop).tobytes()


def _format(f: Field, col: np.ndarray) -> list[str]:
    if f.type.startswith("float"):
        return [repr(float(x)) for x in col.tolist()]
    return [str(int(x)) for x in col.tolist()]


def encode_records(
    fmt: TextFormat,
    vals: Mapping[str, np.ndarray],
    name: str,
    faults: Faults,
    rng: np.random.Generator,
) -> list[str]:
    """The data lines of one position (no header), with faults."""
    n = _n_samples(vals)
    cols = [_format(f, _column(vals, f, n)) for f in fmt.columns]
    nan_at = _pick(faults.nan_samples, name, n, rng)
    if nan_at.size:
        target = faults.nan_field or next(c.name for c in fmt.columns if c.role == "reading")
        k = [c.name for c in fmt.columns].index(target)
        for i in nan_at.tolist():
            cols[k][i] = "nan"
    sep = fmt.delimiter if fmt.delimiter is not None else " "
    lines = [sep.join(row) for row in zip(*cols)]
    if fmt.decimal != ".":
        lines = [ln.replace(".", fmt.decimal) for ln in lines]
    drop = set(_pick(faults.dropped_frames, name, n, rng).tolist())
    return [ln for i, ln in enumerate(lines) if i not in drop]


def header_lines(fmt: TextFormat) -> list[str]:
    """The header lines a text file (or block) starts with: the column names."""
    sep = fmt.delimiter if fmt.delimiter is not None else " "
    return [sep.join(c.name for c in fmt.columns)] * fmt.header_lines


def template_keys(p: Position) -> dict[str, object]:
    """The keys a block template or marker template may use."""
    return dict(
        index=p.index,
        name=p.name,
        psi_i_deg=math.degrees(p.psi_i),
        psi_m_deg=math.degrees(p.psi_m),
        psi_o_deg=math.degrees(p.psi_o),
        rate_dps=math.degrees(p.rate),
        duration_s=p.duration,
        kind=p.kind,
    )


def _text(lines: list[str]) -> bytes:
    return "".join(ln + "\n" for ln in lines).encode("utf-8")


def _single_file(interface: Interface, plan: Plan, data: dict[str, bytes | list[str]]) -> bytes:
    """Sections or blocks: all positions in one file."""
    lay, fmt = interface.layout, interface.text
    if lay.kind == "sections" and lay.ranges:
        order = sorted(lay.ranges, key=lambda r: r[1])
        head = _text(header_lines(fmt)) if fmt is not None else b""
        parts = [d if isinstance(d, bytes) else _text(d) for d in (data[r[0]] for r in order)]
        return head + b"".join(parts)
    assert fmt is not None, "blocks and marker sections are text"
    out: list[str] = []
    for p in plan.positions:
        keys = template_keys(p)
        if lay.kind == "blocks":
            assert lay.blocks is not None
            out += [t.format(**keys) for t in lay.blocks.template]
        else:
            out.append(lay.marker_template.format(**keys))
        lines = data[p.name]
        assert isinstance(lines, list), "text formats encode to lines"
        out += header_lines(fmt) + lines
    return _text(out)


def write_raw(
    interface: Interface,
    plan: Plan,
    directory: str | Path,
    values: dict[str, dict[str, np.ndarray]],
    faults: Faults | None = None,
) -> list[Path]:
    """Write the raw files of a run; returns the files written, in order.

    `values[position name][field name]` holds the raw value of every field of
    every sample (a missing counter is generated, missing status / ignore
    fields are zero). The same inputs give the same bytes.
    """
    faults = faults or Faults()
    rng = np.random.default_rng(faults.seed)
    root = Path(directory)
    root.mkdir(parents=True, exist_ok=True)
    data: dict[str, bytes | list[str]] = {}
    for p in plan.positions:
        if interface.binary is not None:
            data[p.name] = encode_frames(interface.binary, values[p.name], p.name, faults, rng)
        else:
            assert interface.text is not None
            data[p.name] = encode_records(interface.text, values[p.name], p.name, faults, rng)
    files: dict[str, Path] = {}
    lay = interface.layout
    if lay.kind == "file-per-position":
        for p in plan.positions:
            d = data[p.name]
            if isinstance(d, bytes):
                body = d
            else:
                assert interface.text is not None  # lines come from a text format
                body = _text(header_lines(interface.text) + d)
            files[p.name] = root / lay.file_pattern.format(index=p.index, name=p.name)
            write_bytes(files[p.name], body)
    else:
        files[""] = root / lay.file
        write_bytes(files[""], _single_file(interface, plan, data))
    paths = list(files.values())
    if faults.truncate_bytes:
        target = files.get(faults.truncate_position or "", paths[-1])
        os.truncate(target, max(target.stat().st_size - faults.truncate_bytes, 0))
    return paths
