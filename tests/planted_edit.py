"""A run's raw files as editable records (`benchmarks/planted_faults.py`, the tests of
the checks it led to).

Each position's samples are a list of records: data lines of a text file (header
lines, block headers and comment lines kept as they are) or frames of a binary
file (every CRC recomputed after an edit, so only the checks after the checksum
can see the fault). Untouched records keep their bytes: a run written back without
an edit is byte for byte the original.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from strapcal.readers import checksums
from strapcal.readers.binary import frame_dtype
from strapcal.service import ServiceFile


@dataclass
class Segment:
    """Lines of one text file (or block of one): `head` kept as is, `data` the
    records (comment lines among them stay where they are)."""

    head: list[bytes]
    data: list[bytes]
    end: list[bytes] = field(default_factory=list)  # trailing empty lines


@dataclass
class RunFiles:
    """A run's raw files: text segments or binary frames, and where each position's
    records are ((file, segment index, first, stop) of `data`; binary: stop = frames)."""

    service: ServiceFile
    text: dict[str, list[Segment]] = field(default_factory=dict)
    frames: dict[str, np.ndarray] = field(default_factory=dict)
    where: dict[str, tuple[str, int, int, int]] = field(default_factory=dict)
    tail: dict[str, bytes] = field(default_factory=dict)  # binary: bytes after the frames

    # ------------------------------------------------------------ reading
    @classmethod
    def read(cls, sf: ServiceFile, folder: Path) -> RunFiles:
        """The raw files of `sf`'s plan in `folder`."""
        run, lay = cls(sf), sf.interface.layout
        if lay.kind == "file-per-position":
            for p in sf.plan.positions:
                name = lay.file_pattern.format(index=p.index, name=p.name)
                blob = (folder / name).read_bytes()
                if sf.interface.binary is not None:
                    L = frame_dtype(sf.interface.binary).itemsize
                    n = len(blob) // L
                    run.frames[name] = np.frombuffer(blob[: n * L], np.uint8).reshape(n, L).copy()
                    run.tail[name] = blob[n * L :]
                    run.where[p.name] = (name, 0, 0, n)
                else:
                    seg = _segment(blob.split(b"\n"), sf.interface.text.header_lines)
                    run.text[name] = [seg]
                    run.where[p.name] = (name, 0, 0, len(seg.data))
        elif lay.kind == "blocks":
            lines = (folder / lay.file).read_bytes().split(b"\n")
            start = re.compile(lay.blocks.start.encode())
            data_start = re.compile(lay.blocks.data_start.encode())
            heads = [i for i, ln in enumerate(lines) if start.match(ln)] + [len(lines)]
            segs = [Segment(lines[: heads[0]], [])]
            by_index = {str(p.index): p.name for p in sf.plan.positions}
            for a, b in zip(heads, heads[1:]):
                cut = next(i for i in range(a, b) if data_start.match(lines[i])) + 1
                segs.append(_segment(lines[a:b], cut - a))
                name = by_index[start.match(lines[a]).group("position").decode()]
                run.where[name] = (lay.file, len(segs) - 1, 0, len(segs[-1].data))
            run.text[lay.file] = segs
        else:  # sections by ranges
            lines = (folder / lay.file).read_bytes().split(b"\n")
            run.text[lay.file] = [_segment(lines, sf.interface.text.header_lines)]
            for name, first, count in lay.ranges:
                run.where[name] = (lay.file, 0, first, first + count)
        return run

    # ------------------------------------------------------------ writing
    def write(self, folder: Path) -> None:
        """Write every file into `folder` (created)."""
        folder.mkdir(parents=True, exist_ok=True)
        for name, segs in self.text.items():
            lines = [ln for s in segs for ln in s.head + s.data + s.end]
            (folder / name).write_bytes(b"\n".join(lines))
        for name, rows in self.frames.items():
            (folder / name).write_bytes(rows.tobytes() + self.tail[name])

    # ------------------------------------------------------------ records
    def records(self, position: str) -> list:
        """The position's records: data lines (bytes) or frames (uint8 rows)."""
        f, s, a, b = self.where[position]
        if f in self.frames:
            return list(self.frames[f])
        return self.text[f][s].data[a:b]

    def set_records(self, position: str, recs: list) -> None:
        """Replace the position's records (their number may change: later positions
        of a sections file move with them)."""
        f, s, a, b = self.where[position]
        if f in self.frames:
            self.frames[f] = np.array(recs, np.uint8).reshape(len(recs), -1)
            self.where[position] = (f, 0, 0, len(recs))
            return
        seg = self.text[f][s]
        seg.data[a:b] = recs
        shift = len(recs) - (b - a)
        self.where[position] = (f, s, a, a + len(recs))
        for other, (f2, s2, a2, b2) in self.where.items():
            if f2 == f and s2 == s and a2 >= b and other != position:
                self.where[other] = (f2, s2, a2 + shift, b2 + shift)

    def is_data(self, rec) -> bool:
        """Whether a text record is a data line (not a comment or an empty line)."""
        if not isinstance(rec, bytes):
            return True
        comment = self.service.interface.text.comment
        text = rec.strip()
        return bool(text) and not (comment and text.startswith(comment.encode()))

    # ------------------------------------------------------------ fields
    def column(self, channel: str) -> int:
        """Index of a channel's reading column (text) or field (binary)."""
        fmt = self.service.interface.binary or self.service.interface.text
        fields = fmt.fields if hasattr(fmt, "fields") else fmt.columns
        return next(i for i, c in enumerate(fields) if c.role == "reading" and c.channel == channel)

    def _fields(self) -> tuple:
        fmt = self.service.interface.binary
        return fmt.fields if fmt is not None else self.service.interface.text.columns

    def get(self, rec, col: int, reading: bool = False) -> float:
        """One record's value of column/field `col`: as written (raw), or with
        `reading` as the reader takes it (raw · scale + offset)."""
        if isinstance(rec, bytes):
            raw = float(self._tokens(rec)[col])
        else:
            fmt = self.service.interface.binary
            raw = float(np.frombuffer(bytes(rec), frame_dtype(fmt))[fmt.fields[col].name][0])
        f = self._fields()[col]
        return raw * f.scale + f.offset if reading else raw

    def put(self, rec, values: dict[int, float], reading: bool = False):
        """`rec` with columns/fields set to `values` (raw, or readings with
        `reading`; integers rounded; a binary frame's CRC recomputed)."""
        if reading:
            fs = self._fields()
            values = {c: (v - fs[c].offset) / fs[c].scale for c, v in values.items()}
        if isinstance(rec, bytes):
            toks = self._tokens(rec)
            cols = self.service.interface.text.columns
            for col, v in values.items():
                toks[col] = _fmt(v, cols[col].type)
            sep = self.service.interface.text.delimiter
            return (b" " if sep in (None, "whitespace") else sep.encode()).join(toks)
        fmt = self.service.interface.binary
        dt = frame_dtype(fmt)
        row = np.frombuffer(bytes(rec), dt).copy()
        for col, v in values.items():
            f = fmt.fields[col]
            info = np.iinfo(np.dtype(f.type)) if "int" in f.type else None
            row[f.name] = np.clip(round(v), info.min, info.max) if info else v
        u8 = row.view(np.uint8).reshape(1, -1).copy()
        if fmt.checksum != "none":
            at = dt.itemsize - checksums.checksum_size(fmt.checksum)
            crc = int(checksums.compute(fmt.checksum, u8, fmt.checksum_from, at)[0])
            u8[0, at:] = np.frombuffer(crc.to_bytes(dt.itemsize - at, fmt.byte_order), np.uint8)
        return u8[0]

    def renumber(self, recs: list, start: int | None = None) -> list:
        """Binary frames with consecutive counters (a device that wrote these frames
        itself); text records unchanged."""
        fmt = self.service.interface.binary
        if fmt is None or not recs:
            return recs
        col = next((i for i, f in enumerate(fmt.fields) if f.role == "counter"), None)
        if col is None:
            return recs
        first = self.get(recs[0], col) if start is None else start
        mod = fmt.counter_modulo or 2 ** (8 * np.dtype(fmt.fields[col].type).itemsize)
        return [self.put(r, {col: (first + k) % mod}) for k, r in enumerate(recs)]

    def _tokens(self, rec: bytes) -> list[bytes]:
        sep = self.service.interface.text.delimiter
        return rec.split() if sep in (None, "whitespace") else rec.split(sep.encode())


def _segment(lines: list[bytes], header: int) -> Segment:
    n = len(lines)
    while n > header and not lines[n - 1].strip():
        n -= 1
    return Segment(lines[:header], lines[header:n], lines[n:])


def _fmt(v: float, typ: str) -> bytes:
    if typ.startswith(("int", "uint")):
        return str(int(round(v))).encode()
    return repr(float(v)).encode()
