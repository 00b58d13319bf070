"""Which turn a failed gyro fit should name: the data, not only the service file.

When the fit over the turns does not converge (a swapped, sign-flipped or wrongly
scaled gyro column, a turn's data reversed or replaced), the message names the turn
that fits worst at the nominal gains: each turn integrated with W = G₀⁻¹ and the
rest's bias carries the up direction of the face before it to a direction that
misses the face after it by an angle (`gyro._system`'s misfit, no fitted term). A
clean turn misses by the nominal model's error (a few degrees); the worst one is
where to look.
"""

from __future__ import annotations

import math

import numpy as np
from strapcal.errors import StrapcalError
from strapcal.fit.handheld.gyro import GyroInputs, _bias, _system


def worst_turn(x: GyroInputs, G0: np.ndarray) -> tuple[int, float]:
    """(index of the turn in `x.turns`, its misfit angle in rad) at the nominal
    gains G0 (reading units per rad/s), the turn that misses its faces most."""
    Sg = np.zeros((3, 3))
    k, cov_k = _bias(x, G0, Sg)
    misfit = _system(x, np.linalg.inv(G0), Sg, k, cov_k, full=False)[4]
    angles = np.linalg.norm(misfit, axis=1)
    j = int(np.argmax(angles))
    return j, float(angles[j])


def blamed(err: StrapcalError, x: GyroInputs, G0: np.ndarray, names: list[str],
           sources: dict[str, str]) -> StrapcalError:  # fmt: skip
    """`err` (the gyro fit's failure) with the worst turn named (module doc):
    its data's file and records as the file, the turn as the place."""
    j, angle = worst_turn(x, G0)
    if not math.isfinite(angle):
        return err
    name = names[j]
    return StrapcalError(
        sources.get(name, err.file),
        f"position {name}",
        f"{err.where}: {err.reason}; at the nominal gains turn {name} misses the face after "
        f"it by {math.degrees(angle):.1f} deg, the most of the {len(names)} turns: a swapped, "
        "sign-flipped or wrongly scaled gyro column, or this turn's data wrong?",
    )
