"""The fuzz harness: the bundled examples' raw data damaged in fixed-seed ways, and
the pre-fit stage of `calibrate` (readers, completeness, types, spikes,
plausibility) run on the damaged positions only. What a case that passes it
prints is recalibrated by `fuzz_refit`.
"""

from __future__ import annotations

import dataclasses
import re
import struct
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import numpy as np
from strapcal.fit.channels import specs_from_service
from strapcal.fit.collect import Collected, collect
from strapcal.fit.plausibility import check_plausible
from strapcal.readers import checksums, read_data
from strapcal.readers.binary import frame_dtype
from strapcal.service import ServiceFile
from strapcal.service.loader import load_service_file

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples"
_BLOCK = re.compile(rb"^=== POSITION (\d+) ===$", re.MULTILINE)


@dataclass(frozen=True)
class Clean:
    """One example's clean reference: service file, per-position files (bytes) and
    the mean and σ of the mean of each position's readings."""

    service: ServiceFile
    files: dict[str, bytes]  # position name -> its raw bytes (a block for bdus-d)
    head: bytes  # bdus-d: what precedes the first block
    mean: dict[str, np.ndarray]
    sem: dict[str, np.ndarray]


def subset_service(sf: ServiceFile, names: list[str]) -> ServiceFile:
    """The service file with the plan cut to `names` (plan order kept)."""
    keep = tuple(p for p in sf.plan.positions if p.name in names)
    return dataclasses.replace(sf, plan=dataclasses.replace(sf.plan, positions=keep))


def _split(sf: ServiceFile, data: Path) -> tuple[dict[str, bytes], bytes]:
    lay = sf.interface.layout
    if lay.kind == "file-per-position":
        return {
            p.name: (data / lay.file_pattern.format(index=p.index, name=p.name)).read_bytes()
            for p in sf.plan.positions
        }, b""
    blob = (data / lay.file).read_bytes()
    starts = [m.start() for m in _BLOCK.finditer(blob)] + [len(blob)]
    by_index = {p.index: p.name for p in sf.plan.positions}
    out = {}
    for a, b in zip(starts, starts[1:]):
        idx = int(_BLOCK.match(blob, a).group(1))
        out[by_index[idx]] = blob[a:b]
    return out, blob[: starts[0]]


def write_subset(c: Clean, files: dict[str, bytes], folder: Path) -> ServiceFile:
    """Write the given positions' bytes into `folder`; the service cut to them."""
    sf = subset_service(c.service, list(files))
    folder.mkdir(parents=True, exist_ok=True)
    lay = sf.interface.layout
    if lay.kind == "file-per-position":
        for p in sf.plan.positions:
            (folder / lay.file_pattern.format(index=p.index, name=p.name)).write_bytes(
                files[p.name]
            )
    else:
        body = b"".join(files[p.name] for p in sf.plan.positions)
        (folder / lay.file).write_bytes(c.head + body)
    return sf


def read_alone(sf: ServiceFile, folder: Path) -> Collected:
    """The readers' and the one pass's checks (completeness, types, saturation,
    spikes) on the positions of `sf` alone; what the pass collected. The checks
    against the plan (`check_plausible`) need the whole run: `fuzz_refit`."""
    return collect(sf, read_data(sf, folder), specs_from_service(sf), quiet=True)


def prefit(sf: ServiceFile, folder: Path) -> Collected:
    """The checks `calibrate` makes before its fit; what its one pass collected."""
    raw = read_data(sf, folder)
    data = collect(sf, raw, specs_from_service(sf), quiet=True)
    check_plausible(sf, data.means, data.mean_inputs, {q.position: q.source for q in data.quality})
    return data


@cache
def clean(example: str) -> Clean:
    """The clean reference of `example` (its shipped data)."""
    sf = load_service_file(str(EXAMPLES / example / "service.xml"))
    data = EXAMPLES / example / "data"
    files, head = _split(sf, data)
    raw = read_data(sf, data)
    mean, sem = {}, {}
    for pos in raw.positions:
        x = pos.load().readings
        mean[pos.position] = x.mean(axis=0)
        sem[pos.position] = x.std(axis=0) / np.sqrt(x.shape[0])
    return Clean(sf, files, head, mean, sem)


# ---------------------------------------------------------------- damage
_EXTREMES = [
    b"99999999999999999999999",
    b"-5",
    b"1.5e3",
    b"1e308",
    b"-1e308",
    b"nan",
    b"inf",
    b"4294967295",
    b"-2147483648",
    b"1e-300",
    b"0",
]


def _lines(data: bytes, skip: int) -> tuple[list[bytes], list[bytes]]:
    lines = data.split(b"\n")
    return lines[:skip], lines[skip:]


def _header_lines(c: Clean, data: bytes) -> int:
    if c.service.interface.layout.kind == "blocks":
        return data.split(b"\n").index(b"--- data ---") + 1
    return c.service.interface.text.header_lines


def _frames(c: Clean) -> int:
    return frame_dtype(c.service.interface.binary).itemsize


def truncate(c: Clean, data: bytes, rng: np.random.Generator) -> bytes:
    """Cut the file at a random byte."""
    return data[: int(rng.integers(0, len(data)))]


def bitflip(c: Clean, data: bytes, rng: np.random.Generator) -> bytes:
    """Flip 1 to 4 random bits."""
    buf = bytearray(data)
    for _ in range(int(rng.integers(1, 5))):
        i = int(rng.integers(0, len(buf)))
        buf[i] ^= 1 << int(rng.integers(0, 8))
    return bytes(buf)


def extreme(c: Clean, data: bytes, rng: np.random.Generator) -> bytes:
    """One number replaced by an extreme one (binary: a reading, CRC recomputed)."""
    if c.service.interface.binary is not None:
        fmt = c.service.interface.binary
        L = _frames(c)
        buf = bytearray(data)
        k = int(rng.integers(0, len(buf) // L))
        reading = [f for f in fmt.fields if f.role == "reading"]
        f = reading[int(rng.integers(0, len(reading)))]
        off = frame_dtype(fmt).fields[f.name][1]
        value = int(rng.choice([2**31 - 1, -(2**31), 10**9, -(10**9), 10**6, 12345]))
        struct.pack_into(">i" if fmt.byte_order == "big" else "<i", buf, k * L + off, value)
        row = np.frombuffer(bytes(buf[k * L : (k + 1) * L]), np.uint8)[None, :]
        at = L - checksums.checksum_size(fmt.checksum)
        crc = int(checksums.compute(fmt.checksum, row, fmt.checksum_from, at)[0])
        buf[k * L + at : (k + 1) * L] = crc.to_bytes(L - at, fmt.byte_order)
        return bytes(buf)
    head, body = _lines(data, _header_lines(c, data))
    rows = [i for i, line in enumerate(body) if line.strip()]
    i = rows[int(rng.integers(0, len(rows)))]
    sep = b"," if b"," in body[i] else None
    toks = body[i].split(sep) if sep else body[i].split()
    toks[int(rng.integers(0, len(toks)))] = _EXTREMES[int(rng.integers(0, len(_EXTREMES)))]
    body[i] = (sep or b" ").join(toks)
    return b"\n".join(head + body)


def _records(c: Clean, data: bytes) -> tuple[bytes, list[bytes], bytes]:
    """(prefix, records, suffix): frames of a binary file, data lines of a text one."""
    if c.service.interface.binary is not None:
        L = _frames(c)
        n = len(data) // L
        return b"", [data[k * L : (k + 1) * L] for k in range(n)], data[n * L :]
    head, body = _lines(data, _header_lines(c, data))
    tail = [b""] if body and body[-1] == b"" else []
    body = body[: len(body) - len(tail)]
    return b"\n".join(head) + b"\n", [line + b"\n" for line in body], b""


def shuffle(c: Clean, data: bytes, rng: np.random.Generator) -> bytes:
    """Samples in a random order (a run of 2 to all of them)."""
    pre, recs, post = _records(c, data)
    a = int(rng.integers(0, len(recs) - 1))
    b = int(rng.integers(a + 2, len(recs) + 1))
    part = recs[a:b]
    order = rng.permutation(len(part))
    if np.all(order == np.arange(len(part))):
        order = order[::-1]
    recs[a:b] = [part[j] for j in order]
    return pre + b"".join(recs) + post


def duplicate(c: Clean, data: bytes, rng: np.random.Generator) -> bytes:
    """One to three samples repeated right after themselves."""
    pre, recs, post = _records(c, data)
    for _ in range(int(rng.integers(1, 4))):
        k = int(rng.integers(0, len(recs)))
        recs.insert(k + 1, recs[k])
    return pre + b"".join(recs) + post


def drop(c: Clean, data: bytes, rng: np.random.Generator) -> bytes:
    """A run of 1 % to 90 % of the samples removed."""
    pre, recs, post = _records(c, data)
    n = max(1, int(len(recs) * float(rng.uniform(0.01, 0.9))))
    a = int(rng.integers(0, len(recs) - n + 1))
    return pre + b"".join(recs[:a] + recs[a + n :]) + post


SINGLE = {
    "truncate": truncate,
    "bitflip": bitflip,
    "extreme": extreme,
    "shuffle": shuffle,
    "duplicate": duplicate,
    "drop": drop,
}
PAIR = ("swap", "copy")  # two positions' files swapped; one copied over another
