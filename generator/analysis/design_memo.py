"""The plan design built once per service file and temperatures in a process.

A calibration asks `strapcal.analysis.plan_design.plan_design` for the same design
from several sections (the combined uncertainty, the canonical stand correction,
the error budget, the stand estimate); each build evaluates the plan's inputs 17
times (R and a central difference per stand parameter), about a third of a
calibration's own CPU for a 210-position plan. The service file is a frozen
dataclass, so an entry holds the very object it was built from (compared with
`is`, never by a reused id) and the arguments that shape the design; the arrays
are made read-only, so no caller can change what another one reads.
"""

from __future__ import annotations

from collections.abc import Callable, Hashable
from typing import Any, TypeVar

import numpy as np

KEEP = 4  # designs kept: one run needs one or two (with and without temperature)
D = TypeVar("D")
_KEPT: list[tuple[Any, Hashable, Any]] = []


def remembered(source: Any, key: Hashable, build: Callable[[], D]) -> D:
    """The value `build()` made earlier for the same `source` object and `key`, else
    `build()` now (its NumPy array fields set read-only) and kept."""
    for kept_source, kept_key, value in _KEPT:
        if kept_source is source and kept_key == key:
            return value
    value = build()
    for field in vars(value).values():
        if isinstance(field, np.ndarray):
            field.setflags(write=False)
    _KEPT.insert(0, (source, key, value))
    del _KEPT[KEEP:]
    return value


def forget() -> None:
    """Drop every kept design (tests that change a service file in place)."""
    _KEPT.clear()
