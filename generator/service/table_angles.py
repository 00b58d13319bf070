"""Table angles and body directions with the stand's kinematics (eq. 1-3).

The table matrix M (local level → body) as the product of the stand's elementary
rotations, the body vector that points up, body directions ("+x", "+x+y", "+x+y+z")
and their table angles with the default kinematics:
d = M·[1,0,0] = [cos ψM, sin ψO·sin ψM, cos ψO·sin ψM]; and the |angle| ≤ 360° check.
"""

from __future__ import annotations

import math
import re

import numpy as np
from lxml import etree
from strapcal.errors import StrapcalError
from strapcal.service import AxisRotation, Position, Stand
from strapcal.service.xmlsafe import local_name, where

FULL_TURN = 2.0 * math.pi
_MAX_ANGLE = FULL_TURN * (1.0 + 1e-12)  # |angle| > 360° is refused
_AXIS = {"x": 0, "y": 1, "z": 2}


def elementary(axis: int, angle: float) -> np.ndarray:
    """The passive elementary rotation R_axis(angle) (axis 1, 2, 3; angle rad)."""
    c, s = math.cos(angle), math.sin(angle)
    i, j = [(1, 2), (2, 0), (0, 1)][axis - 1]
    R = np.eye(3)
    R[i, i], R[i, j], R[j, i], R[j, j] = c, s, -s, c
    return R


def table_matrix(
    sequence: tuple[AxisRotation, ...], psi_i: float, psi_m: float, psi_o: float
) -> np.ndarray:
    """M (local level → body) for table angles in rad: the product of the sequence."""
    angles = {"I": psi_i, "M": psi_m, "O": psi_o}
    M = np.eye(3)
    for rot in sequence:
        M = M @ elementary(rot.axis, rot.sign * angles[rot.angle])
    return M


def body_up(stand: Stand, p: Position) -> np.ndarray:
    """The unit body vector pointing up (local x) in position `p`: M·[1,0,0]."""
    return table_matrix(stand.sequence, p.psi_i, p.psi_m, p.psi_o)[:, 0]


def direction_vector(text: str, elem: etree._Element, path: str) -> np.ndarray:
    """The unit body vector of a direction like "+x", "+x-y", "+x+y+z"."""
    d = np.zeros(3)
    for sign, axis in re.findall(r"([+\-])([xyz])", text):
        if d[_AXIS[axis]] != 0.0:
            raise StrapcalError(path, where(elem), f"direction {text!r} names axis {axis} twice")
        d[_AXIS[axis]] = 1.0 if sign == "+" else -1.0
    if not d.any():
        raise StrapcalError(path, where(elem), f"malformed direction {text!r}")
    return d / np.linalg.norm(d)


def direction_angles(d: np.ndarray) -> tuple[float, float]:
    """(ψM, ψO) in rad putting unit body vector d up with the default kinematics."""
    d = np.where(np.abs(d) < 1e-12, 0.0, d)  # no -0.0: ψO = 180°, not -180°
    horizontal = math.hypot(d[1], d[2])
    psi_m = math.atan2(horizontal, d[0])  # in [0, π]
    psi_o = math.atan2(d[1], d[2]) if horizontal > 1e-12 else 0.0
    return psi_m, psi_o


def check_angle(value: float, elem: etree._Element, path: str) -> float:
    """`value` (rad) if |value| ≤ 360°, else StrapcalError naming `elem`."""
    if abs(value) > _MAX_ANGLE:
        raise StrapcalError(
            path,
            where(elem),
            f"<{local_name(elem)}>: angle "
            f"{math.degrees(value):g} deg is out of range (|angle| <= 360 deg)",
        )
    return value
