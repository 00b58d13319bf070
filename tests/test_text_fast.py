"""The one-call text parser (strapcal.readers.text_fast): exact values, and every
block it cannot read whole is refused (the slower paths then name the line)."""

from __future__ import annotations

import numpy as np
import pytest
from strapcal.readers.text_fast import parse_block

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
    out = parse_block(block, delimiter, INT3, True, 2)
    assert out is not None and out.dtype == np.int64
    np.testing.assert_array_equal(out, [[1, 2, 3], [-4, 5, 6]])


@pytest.mark.parametrize(
    "block, n_lines",
    [
        (b"1,2,3,4\n5,6\n", 2),  # a field too many, then one too few: same total
        (b"1,2,3\n\n4,5,6\n", 3),  # a blank line
        (b"1,2,x\n4,5,6\n", 2),
        (b"1,,3\n4,5,6\n", 2),
        (b"1,2.5,3\n4,5,6\n", 2),  # a decimal in an integer column
        (b"1,-99999989,3\n4,5,6\n", 2),  # the sentinel value itself
    ],
)
def test_refused(block: bytes, n_lines: int) -> None:
    assert parse_block(block, ",", INT3, True, n_lines) is None


def test_floats_and_nan() -> None:
    out = parse_block(b"1.5,2,3\n4,5,6e3\n", ",", ["float32"] * 3, False, 2)
    np.testing.assert_array_equal(out, [[1.5, 2, 3], [4, 5, 6e3]])
    assert parse_block(b"1.5,2,3\n4,5,nan\n", ",", ["float32"] * 3, False, 2) is None


def test_random_blocks_match_loadtxt() -> None:
    rng = np.random.default_rng(4)
    rows = rng.integers(-(2**31), 2**31, size=(5000, 9))
    block = ("\n".join(",".join(map(str, r)) for r in rows) + "\n").encode()
    np.testing.assert_array_equal(parse_block(block, ",", ["int32"] * 9, True, 5000), rows)
