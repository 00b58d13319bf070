"""A block of delimited numbers parsed by one C call (`np.fromstring` with a separator).

Each newline becomes a separator plus a sentinel token, so the parsed values come
back as a (lines, columns + 1) table whose last column must be the sentinel, and
nowhere else: a line with a field too many or too few shifts the sentinel out of
place and the block is refused (the caller's slower paths then locate the bad
records and their line numbers). The sentinel is short and rare (outside the range
of 8- and 16-bit columns, NaN for floats); a block whose data holds the sentinel
value itself is only refused (the count of sentinels is off), never misread. Anything
the C parser cannot read to its end (a malformed token, an empty field, a blank
line) is refused the same way.
"""

from __future__ import annotations

import warnings

import numpy as np

_SHORT_TOP = {"int8": 2**7, "uint8": 2**8, "int16": 2**15, "uint16": 2**16}
_RARE = -99999989  # short, and rare in readings; should data hold it, the block is refused


def _sentinel(types: list[str], integer: bool) -> tuple[bytes, float]:
    """(token, value): one past the columns' range for 8- and 16-bit integers, a
    short rare number for wider integers, NaN for floats."""
    if not integer:
        return b"nan", float("nan")
    if all(t in _SHORT_TOP for t in types):
        top = max(_SHORT_TOP[t] for t in types)
        return str(top).encode(), float(top)
    return str(_RARE).encode(), float(_RARE)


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
    # Exactly n_lines sentinels, all in the last column: then no data value equals
    # the sentinel, and every line gave exactly ncol values.
    hit = np.isnan(flat) if not integer else flat == int(value)
    table = flat.reshape(n_lines, ncol + 1)
    if np.count_nonzero(hit) != n_lines or not hit[ncol :: ncol + 1].all():
        return None
    return table[:, :ncol]
