"""A block of delimited numbers parsed by one C call (`np.fromstring` with a separator).

Each newline becomes a separator plus a sentinel token, so the parsed values come
back as a (lines, columns + 1) table whose last column must be the sentinel, and
nowhere else: a line with a field too many or too few shifts the sentinel out of
place and the block is refused (the caller's slower paths then locate the bad
records and their line numbers). The sentinel is short and rare (outside the range
of 8- and 16-bit columns, NaN for floats); a block whose data holds the sentinel
value itself is only refused, never misread. Anything the C parser cannot read to
its end (a malformed token, an empty field, a blank line) is refused the same way.

The line count comes from the replacement itself (each newline grows the text by the
same number of bytes), and the integer path's per-column minimum and maximum, which
the declared-type check and the saturation check need anyway, also prove that the
sentinel sits in the last column only: one pair of reductions does all three jobs.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np

_SHORT_TOP = {"int8": 2**7, "uint8": 2**8, "int16": 2**15, "uint16": 2**16}
_RARE = -99999989  # short, and rare in readings; should data hold it, the block is refused


@dataclass(frozen=True)
class Parsed:
    """One parsed block: `table` (lines, columns) int64 or float64 (a view), the
    number of `lines`, and for the integer path each column's minimum `lo` and
    maximum `hi` (raw units; None on the float path)."""

    table: np.ndarray
    lines: int
    lo: np.ndarray | None = None
    hi: np.ndarray | None = None


def _sentinel(types: list[str], integer: bool) -> tuple[bytes, float]:
    """(token, value): one past the columns' range for 8- and 16-bit integers, a
    short rare number for wider integers, NaN for floats."""
    if not integer:
        return b"nan", float("nan")
    if all(t in _SHORT_TOP for t in types):
        top = max(_SHORT_TOP[t] for t in types)
        return str(top).encode(), float(top)
    return str(_RARE).encode(), float(_RARE)


def column_bounds(table: np.ndarray, rows: int = 64) -> tuple[np.ndarray, np.ndarray]:
    """Each column's (minimum, maximum) of a C-contiguous 2-D `table`.

    A reduction down the columns of a narrow table runs a short inner loop per row;
    viewing `rows` rows as one wide row first lets the loop run over rows × columns
    values (about five times faster), then the `rows` partial results are folded.
    """
    n, m = table.shape
    whole = n // rows * rows
    if whole == 0:
        return table.min(axis=0), table.max(axis=0)
    wide = table[:whole].reshape(-1, rows * m)
    lo = wide.min(axis=0).reshape(rows, m).min(axis=0)
    hi = wide.max(axis=0).reshape(rows, m).max(axis=0)
    if whole < n:
        lo = np.minimum(lo, table[whole:].min(axis=0))
        hi = np.maximum(hi, table[whole:].max(axis=0))
    return lo, hi


def _integer_table(flat: np.ndarray, ncol: int, value: int) -> Parsed | None:
    """The sentinel checks of the integer path from the column bounds alone (a data
    column whose range spans the sentinel is searched for it)."""
    table = flat.reshape(-1, ncol + 1)
    lo, hi = column_bounds(table)
    if lo[ncol] != value or hi[ncol] != value:  # a line was short or long
        return None
    for j in np.flatnonzero((lo[:ncol] <= value) & (hi[:ncol] >= value)):
        if np.any(table[:, j] == value):
            return None
    return Parsed(table[:, :ncol], table.shape[0], lo[:ncol], hi[:ncol])


def parse_block(
    data: bytes, delimiter: str | None, types: list[str], integer: bool, end: int | None = None
) -> Parsed | None:
    """The values of the whole lines `data[:end]` (default: all of `data`; the last
    line may lack '\\n' only if `end` is the length of `data`; bytes after `end` hold
    no newline and are ignored), int64 if `integer` else float64, or None when the
    block needs the line-by-line path."""
    ncol = len(types)
    if delimiter is not None and len(delimiter) != 1:
        return None
    end = len(data) if end is None else end
    if end == 0:
        return None
    sep = " " if delimiter is None else delimiter
    token, value = _sentinel(types, integer)
    if end == len(data) and not data.endswith(b"\n"):
        data += b"\n"  # the file's last line (one copy, once per file)
    # Whitespace separates any field when no delimiter is given, the newline included;
    # a trailing separator ends the text cleanly.
    grow = b" " + token + b"\n" if delimiter is None else sep.encode() + token + sep.encode()
    text = data.replace(b"\n", grow)
    lines = (len(text) - len(data)) // (len(grow) - 1)  # every newline lies before `end`
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # a short read warns in older NumPy
            flat = np.fromstring(
                text,
                dtype=np.int64 if integer else np.float64,
                count=lines * (ncol + 1),
                sep=sep,
            )
    except (ValueError, DeprecationWarning, OverflowError):
        return None
    if flat.size != lines * (ncol + 1):
        return None
    if integer:
        return _integer_table(flat, ncol, int(value))
    # Exactly `lines` NaN sentinels, all in the last column: then no data value is NaN,
    # and every line gave exactly ncol values.
    hit = np.isnan(flat)
    table = flat.reshape(lines, ncol + 1)
    if np.count_nonzero(hit) != lines or not hit[ncol :: ncol + 1].all():
        return None
    return Parsed(table[:, :ncol], lines)
