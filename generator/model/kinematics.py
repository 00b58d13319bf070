"""Stand kinematics, numerically: table orientation and the input vector R.

SPEC §2, the paper's eq. (2)–(4). The local level frame L is x up, y east,
z north. M(ψI, ψM, ψO) maps L coordinates to body coordinates; with the default
sequence M = R1(ψO)·R2(ψM)·R1(ψI) (passive elementary rotations). A sample's
input vector is R = [1, a_x, a_y, a_z, ω_x, ω_y, ω_z(, T)] in SI (m/s^2, rad/s, K).

Centripetal sign: the physical specific force at the sensing point r is
f = ω×(ω×r) − g_vec. The "gravity" convention (the paper) reports the input as
−f (so g·[−1, 0, 0] at rest), the "specific-force" convention as +f; the
centripetal term therefore enters with the convention's sign (`centripetal`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from strapcal.errors import StrapcalError
from strapcal.service import AxisRotation, Position, Stand, StandParameters

_UP = np.array([1.0, 0.0, 0.0])


@dataclass(frozen=True)
class StandErrors(StandParameters):
    """True errors of a stand that is not exact (SI; `rate` relative).

    The true value of each parameter is nominal + error: g + g, Ω_E + earth_rate,
    Ω_c·(1 + rate), φ + latitude, ψ + psi_*, χ + chi. The simulator draws these
    from the service file's `StandAccuracy`.
    """


_NO_ERRORS = StandErrors()


def elementary(axis: int, angle: np.ndarray | float) -> np.ndarray:
    """Passive elementary rotation about body axis 1, 2 or 3 by `angle` (rad).

    Returns (..., 3, 3). R1 = [[1,0,0],[0,c,s],[0,-s,c]],
    R2 = [[c,0,-s],[0,1,0],[s,0,c]], R3 = [[c,s,0],[-s,c,0],[0,0,1]] (SPEC §2).
    """
    a = np.asarray(angle, dtype=float)
    c, s = np.cos(a), np.sin(a)
    out = np.zeros(a.shape + (3, 3))
    i = axis - 1
    j, k = (i + 1) % 3, (i + 2) % 3
    out[..., i, i] = 1.0
    out[..., j, j] = c
    out[..., k, k] = c
    # Passive: the off-diagonal +s sits above the diagonal in cyclic order (j, k).
    out[..., j, k] = s
    out[..., k, j] = -s
    return out


def _check_sequence(sequence: tuple[AxisRotation, ...]) -> None:
    for rot in sequence:
        if rot.axis not in (1, 2, 3) or rot.angle not in ("I", "M", "O"):
            raise StrapcalError(
                "", "stand/kinematics", f"bad axis rotation {rot!r}: axis 1..3, angle I/M/O"
            )


def _angle(rot: AxisRotation, psi: dict[str, np.ndarray]) -> np.ndarray:
    return rot.sign * psi[rot.angle]


def orientation(
    stand: Stand, psi_i: np.ndarray | float, psi_m: np.ndarray | float, psi_o: np.ndarray | float
) -> np.ndarray:
    """Table orientation M (L → body), shape (..., 3, 3), from `stand.sequence`.

    Angles in rad, broadcast against each other. M = R(seq[0])·R(seq[1])·R(seq[2]),
    each factor an `elementary` rotation by sign·ψ (SPEC §2, eq. 2).
    """
    _check_sequence(stand.sequence)
    psi = dict(
        zip(
            "IMO", np.broadcast_arrays(*(np.asarray(x, dtype=float) for x in (psi_i, psi_m, psi_o)))
        )
    )
    shape = psi["I"].shape
    M = np.broadcast_to(np.eye(3), shape + (3, 3)).copy()
    for rot in stand.sequence:
        M = M @ elementary(rot.axis, _angle(rot, psi))
    return M


def spin_axis(
    stand: Stand, psi_i: np.ndarray | float, psi_m: np.ndarray | float, psi_o: np.ndarray | float
) -> tuple[np.ndarray, np.ndarray, np.ndarray, int]:
    """Split M = A·R_k(s·ψI)·B about the inner-axis rotation.

    Returns (A e_k (..., 3): the body direction of the inner axis, B (..., 3, 3),
    e_k (3,), s). A turn of the inner axis at rate ψI' gives the body rate
    s·ψI'·A·e_k, because Ṁ·Mᵀ = −[(A e_k)×]·s·ψI'. Requires exactly one I rotation.
    """
    _check_sequence(stand.sequence)
    where = [k for k, rot in enumerate(stand.sequence) if rot.angle == "I"]
    if len(where) != 1:
        raise StrapcalError(
            "", "stand/kinematics", "a turning position needs exactly one inner-axis (I) rotation"
        )
    psi = dict(
        zip(
            "IMO", np.broadcast_arrays(*(np.asarray(x, dtype=float) for x in (psi_i, psi_m, psi_o)))
        )
    )
    shape = psi["I"].shape
    A = np.broadcast_to(np.eye(3), shape + (3, 3)).copy()
    B = A.copy()
    for k, rot in enumerate(stand.sequence):
        if k < where[0]:
            A = A @ elementary(rot.axis, _angle(rot, psi))
        elif k > where[0]:
            B = B @ elementary(rot.axis, _angle(rot, psi))
    inner = stand.sequence[where[0]]
    e_k = np.eye(3)[inner.axis - 1]
    return A @ e_k, B, e_k, inner.sign


def rate_of(position: Position) -> float:
    """The commanded inner-axis rate Ω_c of a position, rad/s: `rate` (dynamic),
    total_angle / duration (rotation), 0 (static)."""
    if position.kind == "dynamic":
        return position.rate
    if position.kind == "rotation":
        if position.duration <= 0:
            raise StrapcalError(
                "", f"position {position.name}", "a rotation position needs a positive duration"
            )
        return position.total_angle / position.duration
    return 0.0


def inner_angle(
    position: Position,
    time: np.ndarray,
    table_angle: np.ndarray | None,
    chi: float = 1.0,
    *,
    rate_error: float = 0.0,
) -> np.ndarray:
    """Inner-axis angle ψI (rad) at each sample time `time` (s from the position's start).

    static: ψI. dynamic / rotation: the logged `table_angle` (rad) where given,
    else ψI0 + χ·Ω_c·(1 + rate_error)·t (SPEC §2), with Ω_c from `rate_of`.
    """
    t = np.asarray(time, dtype=float)
    if position.kind == "static":
        return np.full(t.shape, position.psi_i)
    if table_angle is not None:
        return np.asarray(table_angle, dtype=float)
    return position.psi_i + chi * rate_of(position) * (1.0 + rate_error) * t


def earth_rate_level(stand: Stand, errors: StandErrors = _NO_ERRORS) -> np.ndarray:
    """R_G0 = Ω_E·[sin φ, 0, cos φ] in L, rad/s (eq. 2), with the true errors added."""
    phi = stand.latitude + errors.latitude
    return (stand.earth_rate + errors.earth_rate) * np.array([np.sin(phi), 0.0, np.cos(phi)])


def gravity_level(stand: Stand, errors: StandErrors = _NO_ERRORS) -> np.ndarray:
    """R_A0 in L, m/s^2: g·[−1, 0, 0] ("gravity", the paper) or g·[1, 0, 0]."""
    g = stand.g + errors.g
    sign = -1.0 if stand.gravity_convention == "gravity" else 1.0
    return sign * g * _UP


def centripetal(stand: Stand, omega: np.ndarray, r: np.ndarray) -> np.ndarray:
    """The centripetal part of the accelerometric input, m/s^2, for body rate
    `omega` (..., 3) rad/s and sensing point `r` (3,) m: ±ω×(ω×r), the sign of
    the stand's convention (− for "gravity", + for "specific-force")."""
    sign = -1.0 if stand.gravity_convention == "gravity" else 1.0
    rr = np.broadcast_to(np.asarray(r, dtype=float), omega.shape)
    return sign * np.cross(omega, np.cross(omega, rr))


def _assemble(a: np.ndarray, w: np.ndarray, temperature: np.ndarray | None) -> np.ndarray:
    n = a.shape[0]
    cols = [np.ones((n, 1)), a, w]
    if temperature is not None:
        T = np.asarray(temperature, dtype=float).reshape(-1)
        if T.shape[0] != n:
            raise StrapcalError("", "temperature", f"{T.shape[0]} values for {n} samples")
        cols.append(T[:, None])
    return np.hstack(cols)


def input_vectors(
    stand: Stand,
    position: Position,
    time: np.ndarray,
    table_angle: np.ndarray | None,
    temperature: np.ndarray | None = None,
    *,
    chi: float = 1.0,
    lever_arm: tuple[float, float, float] | None = None,
    errors: StandErrors | None = None,
) -> np.ndarray:
    """Instantaneous input vectors R of a position's samples, (n, 7) or (n, 8) with T.

    `time` (n,) s from the position's start; `table_angle` (n,) rad or None;
    `temperature` (n,) K or None. a = M·R_A0 + centripetal(ω, r) (m/s^2),
    ω = M(t)·R_G0 + s·χ·Ω_c·A·e_k (rad/s) — for the default sequence
    M(t)·(R_G0 + χ·Ω_c·[1,0,0]) (SPEC §2). `lever_arm` r (m, body) defaults to the
    stand's; `errors` are the true stand errors (the simulator's, nominal if None):
    δψI is added to the logged or commanded inner angle alike.
    """
    err = errors or _NO_ERRORS
    t = np.asarray(time, dtype=float).reshape(-1)
    chi_true = chi + err.chi
    omega_c = rate_of(position) * (1.0 + err.rate)
    psi_i = inner_angle(position, t, table_angle, chi_true, rate_error=err.rate) + err.psi_i
    psi_m = position.psi_m + err.psi_m
    psi_o = position.psi_o + err.psi_o
    M = orientation(stand, psi_i, psi_m, psi_o)
    w = M @ earth_rate_level(stand, err)
    if omega_c != 0.0:
        axis, _, _, sign = spin_axis(stand, psi_i, psi_m, psi_o)
        w = w + sign * chi_true * omega_c * axis
    a = M @ gravity_level(stand, err)
    r = stand.lever_arm if lever_arm is None else lever_arm
    if any(r):
        a = a + centripetal(stand, w, np.asarray(r, dtype=float))
    return _assemble(a, w, temperature)


def full_turn_average_inputs(
    stand: Stand,
    position: Position,
    n_samples: int,
    temperature: np.ndarray | None = None,
    *,
    chi: float = 1.0,
    lever_arm: tuple[float, float, float] | None = None,
    errors: StandErrors | None = None,
) -> np.ndarray:
    """The paper's k_c view: R constant over the position, (n_samples, 7 or 8).

    For data without a table angle or timestamps. A static position gives its
    exact R. A turning position gives R averaged over whole revolutions of the
    inner axis: with M = A·R_k(sψI)·B the average of R_k over a turn is e_k e_kᵀ,
    so a = A e_k e_kᵀ B R_A0 and ω = A e_k (e_kᵀ B R_G0 + s·χ·Ω_c) — the
    horizontal Earth rate averages out (eq. 4, k_c = 1). Valid only if the dwell
    is whole revolutions: the caller must check that (|χ·Ω_c|·duration = 2π·k).
    """
    if position.kind == "static":
        return input_vectors(
            stand,
            position,
            np.zeros(n_samples),
            None,
            temperature,
            chi=chi,
            lever_arm=lever_arm,
            errors=errors,
        )
    err = errors or _NO_ERRORS
    chi_true = chi + err.chi
    omega_c = rate_of(position) * (1.0 + err.rate)
    axis, B, e_k, sign = spin_axis(
        stand, position.psi_i + err.psi_i, position.psi_m + err.psi_m, position.psi_o + err.psi_o
    )
    a = axis * (e_k @ (B @ gravity_level(stand, err)))
    w = axis * (e_k @ (B @ earth_rate_level(stand, err)) + sign * chi_true * omega_c)
    r = stand.lever_arm if lever_arm is None else lever_arm
    if any(r):
        a = a + centripetal(stand, w, np.asarray(r, dtype=float))
    ones = np.ones((n_samples, 1))
    return _assemble(ones * a, ones * w, temperature)


def whole_revolutions(position: Position, chi: float = 1.0, tol: float = 1e-3) -> bool:
    """True if a turning position's dwell is a whole number (≥ 1) of revolutions
    within `tol` of a turn (the precondition of `full_turn_average_inputs`)."""
    if position.kind == "static":
        return True
    turns = abs(chi * rate_of(position) * position.duration) / (2.0 * np.pi)
    return turns >= 1.0 - tol and abs(turns - round(turns)) <= tol
