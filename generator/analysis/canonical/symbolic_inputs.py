"""The numbers of the canonical inputs as parameters of the derived formulas.

`strapcal.analysis.canonical.derivatives` derives the formulas once per *structure*
(which faces, labels and pairs, which body axis a pair measures) and takes the
kinematic numbers (heading-averaged inputs, spin vectors; they change with the
realised rates) as arguments, so one cache entry serves every run of a plan.
`flatten` lists those numbers and describes the rest; `rebuild` puts other values
(SymPy symbols) in the numbers' places. Both walk dataclasses, dicts, tuples,
lists and float arrays in the same order.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator
from typing import Any

import numpy as np


def flatten(obj: Any) -> tuple[str, list[float]]:
    """(a text describing everything but the numbers, the numbers in walk order)."""
    numbers: list[float] = []
    return _walk(obj, numbers), numbers


def rebuild(obj: Any, leaves: Iterator[Any]) -> Any:
    """A copy of `obj` with each number (in walk order) replaced by next(leaves);
    float arrays become object arrays of the new values."""
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        fields = {f.name: rebuild(getattr(obj, f.name), leaves) for f in dataclasses.fields(obj)}
        return type(obj)(**fields)
    if isinstance(obj, dict):
        return {k: rebuild(v, leaves) for k, v in obj.items()}
    if isinstance(obj, (tuple, list)):
        return type(obj)(rebuild(v, leaves) for v in obj)
    if isinstance(obj, np.ndarray) and obj.dtype.kind == "f":
        out = np.empty(obj.shape, dtype=object)
        for idx in np.ndindex(obj.shape):
            out[idx] = next(leaves)
        return out
    if isinstance(obj, (float, np.floating)):
        return next(leaves)
    return obj


def _walk(obj: Any, numbers: list[float]) -> str:
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        inner = ", ".join(
            f"{f.name}={_walk(getattr(obj, f.name), numbers)}" for f in dataclasses.fields(obj)
        )
        return f"{type(obj).__name__}({inner})"
    if isinstance(obj, dict):
        return "{" + ", ".join(f"{k!r}: {_walk(v, numbers)}" for k, v in obj.items()) + "}"
    if isinstance(obj, (tuple, list)):
        return "(" + ", ".join(_walk(v, numbers) for v in obj) + ")"
    if isinstance(obj, np.ndarray) and obj.dtype.kind == "f":
        numbers.extend(float(x) for x in obj.reshape(-1))
        return f"array{obj.shape}"
    if isinstance(obj, (float, np.floating)):
        numbers.append(float(obj))
        return "number"
    if isinstance(obj, (bool, int, str, type(None), np.integer)):
        return repr(obj)
    raise TypeError(f"cannot describe a {type(obj).__name__} of the canonical inputs")
