"""Input vectors R of many positions in one pass (strapcal.model.kinematics).

`kinematics.input_vectors` handles one position; a plan's design asks for all of them
13 times (R and a central difference per stand parameter), ~2700 calls of a dozen
small NumPy operations each for a 210-position plan, most of the time in call
overhead. Here every position's samples are put in one stack and M, ω and a are
computed once over it. Each row goes through the very same operations as in
`input_vectors` (the angles per position, then the same elementwise and per-matrix
products), so every value is bit for bit the one `input_vectors` gives; a test checks it.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from strapcal.errors import StrapcalError
from strapcal.model.kinematics import (
    StandErrors,
    centripetal,
    earth_rate_level,
    gravity_level,
    inner_angle,
    orientation,
    rate_of,
    spin_axis,
)
from strapcal.service import Position, Stand

_NO_ERRORS = StandErrors()
KEEP = 2  # orientations kept: the nominal one and the last (a design's variants)
# (sequence, angle bytes, M, (inner axis, sign) or None) most recent first
_KEPT: list[tuple[object, bytes, np.ndarray, tuple[np.ndarray, int] | None]] = []


def _orientation(
    stand: Stand, pi: np.ndarray, pm: np.ndarray, po: np.ndarray, turning: np.ndarray
) -> tuple[np.ndarray, tuple[np.ndarray, int] | None]:
    """M over the stack and, at the `turning` rows, the body inner axis A·e_k and its
    sign (kinematics.spin_axis). A design's g, Ω_E and φ variants turn the table
    through the very same angles, so the last results are kept and matched on the
    angles' bytes (the same bytes give the same M: no tolerance)."""
    angles = b"".join(np.ascontiguousarray(x).tobytes() for x in (pi, pm, po, turning))
    for seq, kept_angles, M, spin in _KEPT:
        if seq == stand.sequence and kept_angles == angles:
            return M, spin
    M = orientation(stand, pi, pm, po)
    spin = None
    if turning.size:
        axis, _, _, sign = spin_axis(stand, pi[turning], pm[turning], po[turning])
        spin = (axis, sign)
    M.setflags(write=False)  # shared by later calls
    _KEPT.insert(0, (stand.sequence, angles, M, spin))
    del _KEPT[KEEP:]
    return M, spin


def stacked_input_vectors(
    stand: Stand,
    positions: Sequence[Position],
    times: Sequence[np.ndarray],
    temperatures: Sequence[np.ndarray] | None = None,
    *,
    chi: float = 1.0,
    errors: StandErrors | None = None,
) -> np.ndarray:
    """R of every sample of `positions`, stacked in their order: (Σn, 7) or (Σn, 8)
    with T, equal to `np.vstack` of `input_vectors(stand, p, t, None, T, chi=chi,
    errors=errors)` over (p, t, T).

    `times[k]` (n_k,) s from position k's start (the commanded table angle: no log);
    `temperatures[k]` (n_k,) K or None for all. Units and conventions as
    `kinematics.input_vectors` (SPEC §2, eq. 2–4); the stand's lever arm.
    """
    err = errors or _NO_ERRORS
    chi_true = chi + err.chi
    psi_i, counts, per_position = [], [], []
    for p, t in zip(positions, times, strict=True):
        t = np.asarray(t, dtype=float).reshape(-1)
        omega_c = rate_of(p) * (1.0 + err.rate)
        # the angles exactly as input_vectors forms them, one position at a time
        psi_i.append(inner_angle(p, t, None, chi_true, rate_error=err.rate) + err.psi_i)
        counts.append(t.shape[0])
        # ψM, ψO, χ·Ω_c and whether it turns: constant over the position
        per_position.append((p.psi_m + err.psi_m, p.psi_o + err.psi_o, chi_true * omega_c, omega_c))
    if not psi_i:
        raise StrapcalError("", "plan", "no positions")
    pi = np.concatenate(psi_i)
    pm, po, rate, omega = np.repeat(np.array(per_position, dtype=float), counts, axis=0).T
    turning = np.flatnonzero(omega != 0.0)
    M, spin = _orientation(stand, pi, pm, po, turning)
    w = M @ earth_rate_level(stand, err)
    if spin is not None:
        axis, sign = spin
        # input_vectors forms the scalar s·χ·Ω_c, then times the axis; s = ±1, so
        # s·(χ·Ω_c) is the same number as (s·χ)·Ω_c
        w[turning] = w[turning] + (sign * rate[turning])[:, None] * axis
    a = M @ gravity_level(stand, err)
    r = stand.lever_arm
    if any(r):
        a = a + centripetal(stand, w, np.asarray(r, dtype=float))
    cols = [np.ones((pi.shape[0], 1)), a, w]
    if temperatures is not None:
        T = np.concatenate([np.asarray(x, dtype=float).reshape(-1) for x in temperatures])
        if T.shape[0] != pi.shape[0]:
            raise StrapcalError("", "temperature", f"{T.shape[0]} values for {pi.shape[0]} samples")
        cols.append(T[:, None])
    return np.hstack(cols)
