"""The one-call text parser (strapcal.readers.text_fast): exact values, and every
block it cannot read whole is refused (the slower paths then name the line)."""

from __future__ import annotations

import numpy as np
import pytest
from strapcal.readers.text_fast import column_bounds, parse_block

INT3 = ["int32"] * 3


@pytest.mark.parametrize(
    "block, delimiter",
    [
        (b"1,2,3\n-4,5,6\n", ","),
        (b"1,2,3\n-4,5,6", ","),  # the file's last line without '\n'
        (b"1,2,3\r\n-4,5,6\r\n", ","),
        (b"1 2  3\n -4\t5 6\n", None),
        (b"1;2;3\n-4;5;6\n", ";"),
    ],
)
def test_values(block: bytes, delimiter: str | None) -> None:
    out = parse_block(block, delimiter, INT3, True)
    assert out is not None and out.table.dtype == np.int64 and out.lines == 2
    np.testing.assert_array_equal(out.table, [[1, 2, 3], [-4, 5, 6]])
    assert out.lo is not None and out.hi is not None
    np.testing.assert_array_equal(out.lo, [-4, 2, 3])
    np.testing.assert_array_equal(out.hi, [1, 5, 6])


@pytest.mark.parametrize(
    "block",
    [
        b"1,2,3,4\n5,6\n",  # a field too many, then one too few: same total
        b"1,2,3\n\n4,5,6\n",  # a blank line
        b"1,2,x\n4,5,6\n",
        b"1,,3\n4,5,6\n",
        b"1,2.5,3\n4,5,6\n",  # a decimal in an integer column
        b"1,-99999989,3\n4,5,6\n",  # the sentinel value itself
        b"1,-99999989,3\n4,-99999990,6\n",  # ... in a column whose range spans it
        b"1,2,3\n4,5\n7,8,9,10",  # a short line, made up by the next line's fields
    ],
)
def test_refused(block: bytes) -> None:
    assert parse_block(block, ",", INT3, True) is None


def test_sentinel_inside_a_column_range_but_absent() -> None:
    out = parse_block(b"1,-99999999,3\n4,5,6\n", ",", INT3, True)
    assert out is not None
    np.testing.assert_array_equal(out.table, [[1, -99999999, 3], [4, 5, 6]])


@pytest.mark.parametrize("tail", [b"", b"7,8", b"7,8,9", b"-", b"7,8,9,10,11"])
def test_partial_line_after_end_is_ignored(tail: bytes) -> None:
    block = b"1,2,3\n-4,5,6\n"
    out = parse_block(block + tail, ",", INT3, True, len(block))
    assert out is not None and out.lines == 2
    np.testing.assert_array_equal(out.table, [[1, 2, 3], [-4, 5, 6]])
    # ... also when the whole lines end short: the tail never makes up the count.
    assert parse_block(b"1,2,3\n-4,5\n" + tail, ",", INT3, True, 11) is None


def test_floats_and_nan() -> None:
    out = parse_block(b"1.5,2,3\n4,5,6e3\n", ",", ["float32"] * 3, False)
    assert out is not None and out.lo is None
    np.testing.assert_array_equal(out.table, [[1.5, 2, 3], [4, 5, 6e3]])
    assert parse_block(b"1.5,2,3\n4,5,nan\n", ",", ["float32"] * 3, False) is None


def test_random_blocks_match_loadtxt() -> None:
    rng = np.random.default_rng(4)
    rows = rng.integers(-(2**31), 2**31, size=(5000, 9))
    block = ("\n".join(",".join(map(str, r)) for r in rows) + "\n").encode()
    out = parse_block(block, ",", ["int32"] * 9, True)
    assert out is not None and out.lines == 5000
    np.testing.assert_array_equal(out.table, rows)


@pytest.mark.parametrize("n", [0, 1, 63, 64, 65, 1000])
def test_column_bounds(n: int) -> None:
    t = np.random.default_rng(n).integers(-(2**40), 2**40, size=(n, 5))
    if n == 0:
        t = np.zeros((1, 5), np.int64)
    lo, hi = column_bounds(t)
    np.testing.assert_array_equal(lo, t.min(axis=0))
    np.testing.assert_array_equal(hi, t.max(axis=0))
