"""The declared-type check of a parsed text block (strapcal.readers.text.in_types): a
block breaking a declared width, or sitting on an int64 bound (where NumPy's C parser
clamps an overflow), is refused, so the exact parser names the line."""

from __future__ import annotations

import numpy as np
import pytest
from strapcal.readers.text import in_types
from strapcal.service.interface import Field, TextFormat

FMT = TextFormat(
    ",",
    (
        Field("a", "uint8", "reading", channel="a"),
        Field("b", "int32", "reading", channel="b"),
        Field("x", "float64", "reading", channel="x"),
    ),
)
TOP = np.iinfo(np.int64)


def _table(**cols: float) -> np.ndarray:
    t = np.array([[0.0, -5.0, 1.5], [255.0, 2.0**31 - 1, -7.25]])
    for name, value in cols.items():
        t[1, "abx".index(name)] = value
    return t


def test_within_types() -> None:
    assert in_types(_table(), FMT)
    assert in_types(np.empty((0, 3)), FMT)
    assert in_types(_table(x=np.nan), FMT)  # a float column may hold anything


@pytest.mark.parametrize(
    "cols", [{"a": 256.0}, {"a": -1.0}, {"b": 2.0**31}, {"b": 0.5}, {"b": np.nan}]
)
def test_refused(cols: dict[str, float]) -> None:
    assert not in_types(_table(**cols), FMT)


def test_int64_bounds_refused_when_clamped() -> None:
    ints = TextFormat(",", (Field("t", "int64", "timestamp"), Field("g", "int32", "reading")))
    t = np.array([[1, 2], [TOP.max, 3]], dtype=np.int64)
    assert in_types(t, ints) and not in_types(t, ints, clamped=True)
    t[1, 0] = TOP.min
    assert not in_types(t, ints, clamped=True)
    t[1, 0] = TOP.max - 1
    assert in_types(t, ints, clamped=True)
