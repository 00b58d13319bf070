"""The pyarrow text path (strapcal.readers.text_arrow, the `fast` extra): the same
values, the same malformed counts and the same line numbers as the NumPy paths, and
strapcal reads identically without pyarrow (the tests of that path run either way)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from strapcal.readers import text_arrow
from strapcal.readers.quality import Quality, Tally
from strapcal.readers.text import iter_records
from strapcal.service.interface import Field, TextFormat

INT3 = TextFormat(",", tuple(Field(f"c{i}", "int32", "reading", channel=f"c{i}") for i in range(3)))


@pytest.fixture(params=["arrow", "numpy"])
def path_kind(request: pytest.FixtureRequest, monkeypatch: pytest.MonkeyPatch) -> str:
    """Run a test with pyarrow's reader and with the NumPy paths alone."""
    if request.param == "arrow":
        pytest.importorskip("pyarrow")
        monkeypatch.setattr(text_arrow, "_MODULES", [])
        assert text_arrow.available()
    else:
        monkeypatch.setattr(text_arrow, "_MODULES", [None])
        assert not text_arrow.available()
    return str(request.param)


def _read(path: Path, fmt: TextFormat, chunk: int = 1000) -> tuple[np.ndarray, np.ndarray, Tally]:
    tally = Tally(Quality(position="P", source=path.name))
    parts = list(iter_records(path, 0, None, 1, fmt.header_lines, fmt, chunk, tally))
    vals = np.concatenate([p[0] for p in parts]) if parts else np.empty((0, len(fmt.columns)))
    lines = np.concatenate([p[2] for p in parts]) if parts else np.empty(0, np.int64)
    return vals, lines, tally


def test_parse_block_exact() -> None:
    pytest.importorskip("pyarrow")
    rng = np.random.default_rng(7)
    rows = rng.normal(0, 1e3, size=(4000, 5))
    # repr gives the shortest round-trip digits; 17 significant digits stress rounding
    text = "".join(",".join(f"{v:.17g}" for v in r) + "\n" for r in rows).encode()
    out = text_arrow.parse_block(text, ",", 5, False, 4000)
    assert out is not None
    np.testing.assert_array_equal(out, rows)  # bit for bit, as float() would read them
    ints = rng.integers(-(2**62), 2**62, size=(3000, 4))
    text = "".join(",".join(map(str, r)) + "\n" for r in ints).encode()
    np.testing.assert_array_equal(text_arrow.parse_block(text, ",", 4, True, 3000), ints)


@pytest.mark.parametrize(
    "block, n_lines",
    [
        (b"1,2,3,4\n5,6\n", 2),  # a field too many, then one too few
        (b"1,2,3\n\n4,5,6\n", 3),  # a blank line
        (b"1,2,x\n4,5,6\n", 2),
        (b"1,,3\n4,5,6\n", 2),  # an empty field (never a null)
        (b'1,"2",3\n4,5,6\n', 2),  # quoting is not part of the formats
        (b"1,2.5,3\n4,5,6\n", 2),  # a decimal in an integer column
        (b"1,99999999999999999999,3\n", 1),  # beyond int64
        (b"\xef\xbb\xbf1,2,3\n", 1),  # a BOM: the exact parser judges that line
        (b"1,2,3\r4,5,6\n", 1),  # a lone CR: pyarrow sees two lines
    ],
)
def test_parse_block_refused(block: bytes, n_lines: int) -> None:
    pytest.importorskip("pyarrow")
    assert text_arrow.parse_block(block, ",", 3, True, n_lines) is None


def test_float_empty_field_refused() -> None:
    pytest.importorskip("pyarrow")
    assert text_arrow.parse_block(b"1.5,,3\n", ",", 3, False, 1) is None
    out = text_arrow.parse_block(b"1.5,nan,-inf\n", ",", 3, False, 1)
    assert out is not None and out[0, 0] == 1.5 and np.isnan(out[0, 1]) and out[0, 2] < 0


def test_whitespace_left_to_numpy() -> None:
    assert text_arrow.parse_block(b"1 2 3\n", None, 3, True, 1) is None


def test_same_values_large(tmp_path: Path, path_kind: str) -> None:
    rng = np.random.default_rng(3)
    rows = rng.integers(-(2**31), 2**31, size=(20_000, 3))
    p = tmp_path / "d.csv"
    p.write_bytes(b"a,b,c\n" + "".join(",".join(map(str, r)) + "\n" for r in rows).encode())
    fmt = TextFormat(",", INT3.columns, header_lines=1)
    vals, lines, tally = _read(p, fmt, chunk=3000)
    np.testing.assert_array_equal(vals, rows)
    np.testing.assert_array_equal(lines, np.arange(2, 20_002))
    assert tally.quality.malformed == 0 and tally.quality.frames == 20_000


@pytest.mark.parametrize(
    "bad, why",
    [
        (b"1,2,3,4", "4 columns"),
        (b"1,,3", "is not an integer"),  # an empty field is a malformed record, not a zero
        (b"1,2,3000000000", "outside int32"),  # a declared width, within int64
        (b"1,2.0,3", "not an integer"),
    ],
)
def test_bad_line_named(tmp_path: Path, path_kind: str, bad: bytes, why: str) -> None:
    good = [b"%d,%d,%d" % (i, -i, 2 * i) for i in range(500)]
    p = tmp_path / "d.csv"
    p.write_bytes(b"\n".join(good[:321] + [bad] + good[321:]) + b"\n")
    vals, lines, tally = _read(p, INT3)
    assert tally.quality.malformed == 1
    assert tally.first["malformed"].startswith("line 322 (") and why in tally.first["malformed"]
    assert vals.shape == (500, 3) and 322 not in lines
    np.testing.assert_array_equal(vals[:, 0], np.arange(500))
