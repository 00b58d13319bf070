"""The simulation stage: raw files (or in-memory data) in the device's own format from a
truth file — the true device and stand — through the same kinematics and channel model
the calibration uses. It hands on data the readers and the fit accept as measured.

The package itself is callable: `strapcal.simulate(service, truth, seed=1, ...)` is
`strapcal.simulate.raw.simulate` (the top-level API names the stage's one job after
the stage, and an attribute of `strapcal` cannot be both a package and a function).
"""

from __future__ import annotations

import sys
import types
from typing import Any


class _CallableStage(types.ModuleType):
    """This package's module type: calling it runs `strapcal.simulate.raw.simulate`."""

    def __call__(self, *args: Any, **kwargs: Any) -> Any:
        from strapcal.simulate.raw import simulate

        return simulate(*args, **kwargs)


sys.modules[__name__].__class__ = _CallableStage
