"""Which turn or face a failed triad fit should name: the data, not only the service file.

When the fit over the turns does not converge (a swapped, sign-flipped or wrongly
scaled gyro column, a turn's data reversed or replaced), the message names the turn
that fits worst at the nominal gains: each turn integrated with W = G₀⁻¹ and the
rest's bias carries the up direction of the face before it to a direction that
misses the face after it by an angle (`gyro._system`'s misfit, no fitted term). A
clean turn misses by the nominal model's error (a few degrees); the worst one is
where to look. A failed accelerometer fit names the static face whose mean readings,
through the nominal model (eq. 7: e·a = μ + β·n per channel), give a specific force
furthest from g in size: a face needs |a| = g whatever its attitude.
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


def worst_face(means: np.ndarray, axes: np.ndarray, bias: np.ndarray, scale: np.ndarray,
               g: float) -> tuple[int, float]:  # fmt: skip
    """(index of the static in `means` (P, 3) reading units, its |a| in m/s²) through
    the nominal model (module doc), the face furthest from |a| = g."""
    a = np.linalg.lstsq(axes, (bias + scale * means).T, rcond=None)[0].T
    size = np.linalg.norm(a, axis=1)
    p = int(np.argmax(np.abs(size - g)))
    return p, float(size[p])


def blamed_face(err: StrapcalError, names: list[str], p: int, size: float, g: float,
                sources: dict[str, str]) -> StrapcalError:  # fmt: skip
    """`err` (the accelerometer fit's failure) naming face `p` (module doc)."""
    if not math.isfinite(size):
        return err
    name = names[p]
    return StrapcalError(
        sources.get(name, err.file),
        f"position {name}",
        f"{err.where}: {err.reason}; at the nominal scales and biases face {name} reads a "
        f"specific force of {size:.4g} m/s^2 where every face needs {g:.6g}, the furthest of "
        f"the {len(names)} faces",
    )
