"""Delimited text records, parsed a block of lines at a time.

Fast path: a whole block of lines goes through one `np.fromstring` call
(strapcal.readers.text_fast) as int64 when every column is an integer field, else
float64; a block it refuses goes through `np.loadtxt` (C parser). A block that fails there
(wrong column count, an unparsable token, NaN in an integer column, comment or
blank lines) is re-parsed line by line to count and locate the bad records.
"""

from __future__ import annotations

import io
from collections.abc import Iterator
from pathlib import Path

import numpy as np
from strapcal.readers.quality import Tally
from strapcal.readers.text_fast import Parsed, parse_block
from strapcal.readers.text_header import check_header
from strapcal.service import TextFormat

_INT_TYPES = {"int8", "uint8", "int16", "uint16", "int32", "uint32", "int64"}
_NONFINITE = {b"nan", b"inf", b"infinity"}
_LINE_GUESS = 96  # bytes per line assumed when sizing a read block


def _fast(data: bytes, end: int, fmt: TextFormat) -> Parsed | None:
    """The whole lines `data[:end]` parsed at once, or None if they need the slow path."""
    if fmt.comment and data.find(fmt.comment.encode(), 0, end) >= 0:
        return None
    integer = all(c.type in _INT_TYPES for c in fmt.columns)
    got = parse_block(data, fmt.delimiter, [c.type for c in fmt.columns], integer, end)
    if got is not None:
        # A declared type the block breaks is judged record by record, with its line;
        # so is an int64 bound, which is where the C parser clamps an overflow.
        ok = in_types(got.table, fmt, clamped=integer, bounds=(got.lo, got.hi))
        return got if ok else None
    block = data[:end]
    n_lines = block.count(b"\n") + (0 if block.endswith(b"\n") else 1)
    try:
        arr = np.loadtxt(
            io.BytesIO(block),
            delimiter=fmt.delimiter,
            comments=None,
            dtype=np.int64 if integer else np.float64,
            ndmin=2,
        )
    except ValueError:
        return None
    if arr.shape != (n_lines, len(fmt.columns)):  # blank lines skipped, or ragged
        return None
    return Parsed(arr, n_lines) if in_types(arr, fmt) else None


def in_types(
    arr: np.ndarray,
    fmt: TextFormat,
    clamped: bool = False,
    bounds: tuple[np.ndarray | None, np.ndarray | None] = (None, None),
) -> bool:
    """True if every integer column of `arr` holds integers within its declared type
    (and, if `clamped`, no value sits on an int64 bound). `bounds`: each column's
    minimum and maximum if already known (the parse computed them)."""
    if not arr.size:
        return True
    ints = [j for j, c in enumerate(fmt.columns) if c.type in _INT_TYPES]
    if not ints and not clamped:
        return True
    # Two passes over the whole table instead of two strided passes per column.
    lo, hi = bounds
    if lo is None or hi is None:
        lo, hi = arr.min(axis=0), arr.max(axis=0)
    top = np.iinfo(np.int64)
    if clamped and (lo.min() == top.min or hi.max() == top.max):
        return False
    for j in ints:
        info = np.iinfo(np.dtype(fmt.columns[j].type))
        if lo[j] < info.min or hi[j] > info.max:
            return False
        if arr.dtype.kind == "f" and not np.array_equal(arr[:, j], np.floor(arr[:, j])):
            return False
    return True


def _token(tok: bytes, c) -> float:
    """One token as its column's declared type (ValueError naming what is wrong)."""
    if c.type not in _INT_TYPES or tok.lower().lstrip(b"+-") in _NONFINITE:
        return float(tok)  # a device's NaN / Inf marks a missing value: counted as non-finite
    try:
        value = int(tok)
    except ValueError:
        shown = tok[:40].decode("utf-8", "replace")
        raise ValueError(f"{c.name} = {shown!r} is not an integer") from None
    info = np.iinfo(np.dtype(c.type))
    if not info.min <= value <= info.max:
        raise ValueError(f"{c.name} = {value} is outside {c.type}") from None
    return float(value)


def _slow(
    block: bytes, fmt: TextFormat, line0: int, tally: Tally
) -> tuple[np.ndarray, np.ndarray, int]:
    """Line-by-line parse: (values of good records, their line numbers, records seen)."""
    ncol = len(fmt.columns)
    delim = fmt.delimiter.encode() if fmt.delimiter else None
    comment = fmt.comment.encode() if fmt.comment else None
    rows: list[list[float]] = []
    lines: list[int] = []
    seen = 0
    for i, raw in enumerate(block.split(b"\n")):
        s = raw.strip()
        if not s or (comment and s.startswith(comment)):
            continue
        seen += 1
        if fmt.decimal != ".":
            s = s.replace(fmt.decimal.encode(), b".")
        toks = s.split(delim) if delim else s.split()
        try:
            if len(toks) != ncol:
                raise ValueError(f"{len(toks)} columns, expected {ncol}")
            rows.append([_token(t, c) for t, c in zip(toks, fmt.columns)])
            lines.append(line0 + i)
        except ValueError as err:
            tally.quality.malformed += 1
            tally.note("malformed", f"line {line0 + i} ({err})")
    vals = np.array(rows, dtype=np.float64).reshape(len(rows), ncol)
    return vals, np.array(lines, dtype=np.int64), seen


def _blocks(f: io.BufferedReader, remaining: int | None, size: int) -> Iterator[tuple[bytes, int]]:
    """(data, end) from the current position: `data[:end]` is whole lines (the file's
    or range's last may lack '\\n'); the partial line after `end` is read again as the
    start of the next block (a seek back, not a copy of the block)."""
    while True:
        want = size if remaining is None else min(size, remaining)
        data = f.read(want) if want > 0 else b""
        if not data:
            return
        if len(data) < want or remaining == len(data):  # the last bytes
            yield data, len(data)
            return
        end = data.rfind(b"\n") + 1
        if end == 0:  # a line longer than the block: read it again, in a larger block
            f.seek(-len(data), io.SEEK_CUR)
            size *= 2
            continue
        f.seek(end - len(data), io.SEEK_CUR)
        if remaining is not None:
            remaining -= end
        yield data, end


Bounds = tuple[np.ndarray, np.ndarray] | None


def iter_records(
    path: Path,
    begin: int,
    end: int | None,
    first_line: int,
    skip_lines: int,
    fmt: TextFormat,
    chunk_records: int,
    tally: Tally,
) -> Iterator[tuple[np.ndarray, np.ndarray, np.ndarray, Bounds]]:
    """Records of bytes [begin, end) of `path` after `skip_lines` header lines.

    Yields (values (n, columns), record index in the position (n,), line numbers
    (n,), each column's raw minimum and maximum over the chunk or None when not
    computed); malformed records are counted in `tally` and occupy a record index.
    `first_line` is the 1-based line number at `begin`.
    """
    line = first_line
    with open(path, "rb") as f:
        f.seek(begin)
        remaining = None if end is None else end - begin
        for _ in range(skip_lines):
            got = f.readline() if remaining is None else f.readline(remaining)
            if remaining is not None:
                remaining -= len(got)
            check_header(got, line, fmt, tally.quality.source)
            line += 1
        record = 0
        for data, cut in _blocks(f, remaining, max(chunk_records, 1) * _LINE_GUESS):
            parsed = None if fmt.decimal != "." else _fast(data, cut, fmt)
            bounds: Bounds = None
            if parsed is not None:
                vals, n_lines = parsed.table, parsed.lines
                lines = line + np.arange(n_lines, dtype=np.int64)
                index = record + np.arange(n_lines, dtype=np.int64)
                seen = n_lines
                if parsed.lo is not None and parsed.hi is not None:
                    bounds = (parsed.lo, parsed.hi)
            else:
                block = data[:cut]
                n_lines = block.count(b"\n") + (0 if block.endswith(b"\n") else 1)
                vals, lines, seen = _slow(block, fmt, line, tally)
                index = record + _record_numbers(lines, block, fmt, line)
            tally.quality.frames += seen
            record += seen
            line += n_lines
            if vals.shape[0]:
                yield vals, index, lines, bounds


def _record_numbers(lines: np.ndarray, block: bytes, fmt: TextFormat, line0: int) -> np.ndarray:
    """Record index (within the block) of each good line: malformed ones count too."""
    comment = fmt.comment.encode() if fmt.comment else None
    is_rec = [
        bool(s) and not (comment and s.startswith(comment))
        for s in (r.strip() for r in block.split(b"\n"))
    ]
    rec_of_line = np.cumsum(np.array(is_rec, dtype=np.int64)) - 1
    return rec_of_line[lines - line0]
