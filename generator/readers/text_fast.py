"""A block of delimited numbers parsed by one C call (`np.fromstring` with a separator).

Each newline becomes a separator plus a sentinel token, so the parsed values come
back as a (lines, columns + 1) table whose last column must be the sentinel, and
nowhere else: a line with a field too many or too few shifts the sentinel out of
place and the block is refused (the caller's slower paths then locate the bad
records and their line numbers). The sentinel lies outside the columns' integer
range (integer formats) or is NaN (float formats), so data never imitates it; a
block holding the sentinel value itself is only refused, never misread. Anything
the C parser cannot read to its end (a malformed token, an empty field, a blank
line) is refused the same way.
"""

from __future__ import annotations

import warnings

import numpy as np

_RANGE_TOP = {"int8": 2**7, "uint8": 2**8, "int16": 2**15, "uint16": 2**16}
_RANGE_TOP.update({"int32": 2**31, "uint32": 2**32})


def _sentinel(types: list[str], integer: bool) -> tuple[bytes, float]:
    """(token, value): one past the largest of the columns' ranges, or NaN."""
    if not integer:
        return b"nan", float("nan")
    if all(t in _RANGE_TOP for t in types):
        top = max(_RANGE_TOP[t] for t in types)
        return str(top).encode(), float(top)
    return str(-(2**63)).encode(), float(-(2**63))  # int64: only its minimum is left


def parse_block(
    block: bytes, delimiter: str | None, types: list[str], integer: bool, n_lines: int
) -> np.ndarray | None:
    """The (n_lines, len(types)) values of `block` (whole lines; the last may lack
    '\\n'), int64 if `integer` else float64, or None when the block needs the
    line-by-line path."""
    ncol = len(types)
    if delimiter is not None and len(delimiter) != 1:
        return None
    sep = " " if delimiter is None else delimiter
    token, value = _sentinel(types, integer)
    body = block if block.endswith(b"\n") else block + b"\n"
    if delimiter is None:  # any whitespace separates, the newline included
        text = body.replace(b"\n", b" " + token + b"\n")
    else:
        text = body.replace(b"\n", sep.encode() + token + sep.encode())[:-1]
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # a short read warns in older NumPy
            flat = np.fromstring(text, dtype=np.int64 if integer else np.float64, sep=sep)
    except (ValueError, DeprecationWarning, OverflowError):
        return None
    if flat.size != n_lines * (ncol + 1):
        return None
    table = flat.reshape(n_lines, ncol + 1)
    marks, values = table[:, ncol], table[:, :ncol]
    if integer:
        ok = bool((marks == int(value)).all()) and not bool((values == int(value)).any())
    else:
        ok = bool(np.isnan(marks).all()) and not bool(np.isnan(values).any())
    return values if ok else None
