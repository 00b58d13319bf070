"""The results writer's float text (issue 16: ~30 000 values a file, now formatted in one
pass): every list and attribute must read exactly as `format_float` writes each value —
repr, NaN / INF / -INF, the sign of zero, NumPy scalars — and a value that is not a
float is refused as before."""

from __future__ import annotations

import math

import numpy as np
import pytest
from strapcal.results.write import FLOATS, FieldSpec, _float_list, _format_scalar, format_float

LISTS = [
    (),
    (1.0, -0.0, 0.1, 1e-300, 5e-324, 1.7976931348623157e308),
    (math.nan, 2.5, math.inf, -math.inf, 1e22),
    tuple(np.array([0.1, -2.0, np.nan, np.inf])),  # np.float64 values
    (1, 2.0, np.int64(3), np.float32(0.1)),  # ints and float32: the checked path
    (-math.inf,),
]


@pytest.mark.parametrize("values", LISTS)
def test_float_list_reads_as_format_float(values: tuple) -> None:
    spec = FieldSpec("v", "v", FLOATS, float, False)
    assert _float_list(values, spec, "here") == " ".join(map(format_float, values))
    fixed = FieldSpec("v", "v", FLOATS, float, False, length=len(values) + 1)
    with pytest.raises(TypeError, match="values, not"):
        _float_list(values, fixed, "here")


@pytest.mark.parametrize("bad", [(1.0, True), (1.0, "2"), (None,)])
def test_float_list_refuses_what_is_not_a_float(bad: tuple) -> None:
    spec = FieldSpec("v", "v", FLOATS, float, False)
    with pytest.raises(TypeError, match="not a float"):
        _float_list(bad, spec, "here")


def test_float_attribute_reads_as_format_float() -> None:
    spec = FieldSpec("x", "x", "attr", float, False)
    for x in (0.1, -0.0, math.nan, -math.inf, np.float64(1e-7), 3, np.float32(0.5)):
        assert _format_scalar(x, spec, "here") == format_float(x)
    with pytest.raises(TypeError):
        _format_scalar(True, spec, "here")
