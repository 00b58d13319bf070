"""Numeric stand kinematics (strapcal.model.kinematics) against SPEC §2 and the paper."""

from __future__ import annotations

import numpy as np
import pytest
from strapcal.errors import StrapcalError
from strapcal.model.kinematics import (
    StandErrors,
    full_turn_average_inputs,
    inner_angle,
    input_vectors,
    orientation,
    whole_revolutions,
)
from strapcal.service import AxisRotation, Position, Stand

G, OMEGA_E, PHI = 9.81552, 7.292115e-5, np.radians(55.7558)
STAND = Stand("test", PHI, G, OMEGA_E)
D = np.radians


def static(psi_i: float, psi_m: float, psi_o: float) -> Position:
    return Position(1, "S", "static", D(psi_i), D(psi_m), D(psi_o), 10.0)


def dynamic(psi_m: float, psi_o: float, rate_dps: float, turns: int = 1) -> Position:
    duration = turns * 360.0 / abs(rate_dps)
    return Position(2, "D", "dynamic", 0.2, D(psi_m), D(psi_o), duration, rate=D(rate_dps))


def test_orientation_is_a_rotation_and_vectorised() -> None:
    rng = np.random.default_rng(1)
    angles = rng.uniform(-np.pi, np.pi, (3, 5, 4))
    M = orientation(STAND, *angles)
    assert M.shape == (5, 4, 3, 3)
    assert np.allclose(M @ np.swapaxes(M, -1, -2), np.eye(3), atol=1e-14)
    assert np.allclose(np.linalg.det(M), 1.0)
    assert np.allclose(M[2, 3], orientation(STAND, *angles[:, 2, 3]))


def test_elementary_rotations_are_passive() -> None:
    a = 0.3
    c, s = np.cos(a), np.sin(a)
    R1 = orientation(Stand("x", PHI, G, OMEGA_E, sequence=(AxisRotation(1, "I"),)), a, 0, 0)
    R2 = orientation(Stand("x", PHI, G, OMEGA_E, sequence=(AxisRotation(2, "M"),)), 0, a, 0)
    R3 = orientation(Stand("x", PHI, G, OMEGA_E, sequence=(AxisRotation(3, "O", -1),)), 0, 0, -a)
    assert np.allclose(R1, [[1, 0, 0], [0, c, s], [0, -s, c]])
    assert np.allclose(R2, [[c, 0, -s], [0, 1, 0], [s, 0, c]])
    assert np.allclose(R3, [[c, s, 0], [-s, c, 0], [0, 0, 1]])


def test_static_acceleration_matches_eq4() -> None:
    # Eq. 4: a = [-g cos ψM, -g sin ψO sin ψM, -g cos ψO sin ψM]
    psi_i, psi_m, psi_o = 0.4, 1.1, -0.7
    R = input_vectors(
        STAND, Position(1, "S", "static", psi_i, psi_m, psi_o, 1.0), np.zeros(2), None
    )
    expect = -G * np.array(
        [np.cos(psi_m), np.sin(psi_o) * np.sin(psi_m), np.cos(psi_o) * np.sin(psi_m)]
    )
    assert R.shape == (2, 7)
    assert np.allclose(R[0, 1:4], expect, rtol=1e-14)
    assert R[0, 0] == 1.0


@pytest.mark.parametrize(
    "face,psi_m,psi_o",
    [(0, 0, 0), (0, 180, 0), (1, 90, 90), (1, 90, -90), (2, 90, 0), (2, 90, 180)],
)
def test_faces_of_canonical_table(face: int, psi_m: float, psi_o: float) -> None:
    sign = -1.0 if psi_m == 180 or psi_o in (-90, 180) else 1.0
    for heading in (0, 90, 180, 270):
        R = input_vectors(STAND, static(heading, psi_m, psi_o), np.zeros(1), None)[0]
        up = np.zeros(3)
        up[face] = sign
        assert np.allclose(R[1:4], -G * up, atol=1e-12)
        # The vertical Earth rate projects on the up face whatever the heading.
        assert np.isclose(R[4:7] @ up, OMEGA_E * np.sin(PHI), rtol=1e-12)
        assert np.isclose(np.linalg.norm(R[4:7]), OMEGA_E, rtol=1e-12)


def test_static_earth_rate_is_M_times_RG0() -> None:
    pos = static(30, 50, 70)
    M = orientation(STAND, pos.psi_i, pos.psi_m, pos.psi_o)
    RG0 = OMEGA_E * np.array([np.sin(PHI), 0.0, np.cos(PHI)])
    R = input_vectors(STAND, pos, np.zeros(1), None)[0]
    assert np.allclose(R[4:7], M @ RG0, rtol=1e-14)


def test_dynamic_rate_and_full_turn_average() -> None:
    pos = dynamic(90, 90, 30.0)
    t = np.arange(1200) * (pos.duration / 1200)
    R = input_vectors(STAND, pos, t, None)
    up = np.array([0.0, 1.0, 0.0])  # +y face up
    assert np.allclose(R[:, 4:7] @ up, OMEGA_E * np.sin(PHI) + D(30.0), rtol=1e-12)
    avg = full_turn_average_inputs(STAND, pos, 3)
    assert avg.shape == (3, 7)
    # The horizontal Earth rate averages out over the whole turn (eq. 4, k_c = 1).
    assert np.allclose(R.mean(axis=0), avg[0], atol=1e-15)
    assert whole_revolutions(pos)
    assert not whole_revolutions(Position(3, "D", "dynamic", 0, 0, 0, 10.0, rate=D(30)))


def test_logged_angle_and_rotation_kind() -> None:
    pos = Position(4, "R", "rotation", 0.1, D(90), 0.0, 20.0, total_angle=D(360))
    t = np.linspace(0, 20, 5)
    assert np.allclose(inner_angle(pos, t, None), 0.1 + D(360) * t / 20)
    logged = np.array([0.0, 1.0, 2.0, 3.0, 4.0])
    assert np.allclose(inner_angle(pos, t, logged), logged)
    assert np.allclose(inner_angle(static(10, 0, 0), t, logged), D(10))
    R1 = input_vectors(STAND, pos, t, logged)
    R2 = input_vectors(STAND, pos, np.zeros(5), logged)
    assert np.allclose(R1, R2)  # the logged angle wins over the time


def test_stand_errors_enter_as_true_values() -> None:
    pos = dynamic(0, 0, -20.0)
    err = StandErrors(
        g=1e-3,
        earth_rate=1e-9,
        rate=1e-4,
        latitude=1e-5,
        psi_i=1e-4,
        psi_m=2e-4,
        psi_o=3e-4,
        chi=1e-5,
    )
    t = np.linspace(0, 3, 4)
    R = input_vectors(STAND, pos, t, None, errors=err)
    exact = Stand("t", PHI + 1e-5, G + 1e-3, OMEGA_E + 1e-9)
    pos_true = Position(
        2,
        "D",
        "dynamic",
        pos.psi_i + 1e-4,
        pos.psi_m + 2e-4,
        pos.psi_o + 3e-4,
        pos.duration,
        rate=pos.rate * (1 + 1e-4),
    )
    assert np.allclose(R, input_vectors(exact, pos_true, t, None, chi=1 + 1e-5), rtol=1e-14)
    assert not np.allclose(R, input_vectors(STAND, pos, t, None), rtol=1e-9)


def test_centripetal_term_and_convention() -> None:
    r = (0.05, -0.02, 0.03)
    pos = dynamic(90, 0, 120.0)
    t = np.linspace(0, 1, 3)
    plain = input_vectors(STAND, pos, t, None)
    arm = input_vectors(STAND, pos, t, None, lever_arm=r)
    w = plain[:, 4:7]
    accel = np.cross(w, np.cross(w, np.broadcast_to(r, w.shape)))
    # Gravity convention reports -(specific force): the centripetal acceleration
    # of the sensing point enters with a minus sign.
    assert np.allclose(arm[:, 1:4] - plain[:, 1:4], -accel, rtol=1e-12)
    sf = Stand("sf", PHI, G, OMEGA_E, gravity_convention="specific-force", lever_arm=r)
    Rsf = input_vectors(sf, pos, t, None)
    assert np.allclose(Rsf[:, 1:4], -plain[:, 1:4] + accel, rtol=1e-12)


def test_temperature_column_and_errors() -> None:
    R = input_vectors(STAND, static(0, 0, 0), np.zeros(3), None, np.array([290.0, 291, 292]))
    assert R.shape == (3, 8) and np.allclose(R[:, 7], [290, 291, 292])
    with pytest.raises(StrapcalError, match="temperature"):
        input_vectors(STAND, static(0, 0, 0), np.zeros(3), None, np.zeros(2))
    bad = Stand("b", PHI, G, OMEGA_E, sequence=(AxisRotation(4, "I"),))
    with pytest.raises(StrapcalError, match="axis"):
        orientation(bad, 0, 0, 0)
    no_inner = Stand("b", PHI, G, OMEGA_E, sequence=(AxisRotation(1, "O"),))
    with pytest.raises(StrapcalError, match="inner-axis"):
        input_vectors(no_inner, dynamic(0, 0, 10), np.zeros(1), None)


def test_other_sequence_spin_rate_from_orientation_derivative() -> None:
    # x-y-z with the inner rotation in the middle: the body rate of the turn must
    # equal vee(-dM/dt·Mᵀ), checked by differentiating M numerically.
    seq = (AxisRotation(3, "O"), AxisRotation(1, "I", -1), AxisRotation(2, "M"))
    st = Stand("z", PHI, G, 0.0, sequence=seq)
    pos = Position(1, "D", "dynamic", 0.3, 0.4, 0.5, 10.0, rate=0.7)
    t0, h = 1.3, 1e-6
    w = input_vectors(st, pos, np.array([t0]), None)[0, 4:7]
    ang = lambda t: (0.3 + 0.7 * t, 0.4, 0.5)  # noqa: E731
    M = orientation(st, *ang(t0))
    dM = (orientation(st, *ang(t0 + h)) - orientation(st, *ang(t0 - h))) / (2 * h)
    W = -dM @ M.T
    assert np.allclose(w, [W[2, 1], W[0, 2], W[1, 0]], rtol=1e-7)


def _lambdified_R(stand: Stand, view: str):  # noqa: ANN202
    import sympy as sp
    from strapcal.model import symbolic as S

    return sp.lambdify(S.STAND_SYMBOLS, S.input_vector(stand, view), "numpy")


@pytest.mark.parametrize(
    "stand",
    [
        STAND,
        Stand("arm", PHI, G, OMEGA_E, lever_arm=(0.04, -0.03, 0.02)),
        Stand("sf", PHI, G, OMEGA_E, gravity_convention="specific-force", lever_arm=(0, 0.1, 0)),
        Stand(
            "seq",
            PHI,
            G,
            OMEGA_E,
            sequence=(AxisRotation(2, "M", -1), AxisRotation(3, "O"), AxisRotation(1, "I")),
        ),
    ],
)
def test_numeric_kinematics_equal_symbolic(stand: Stand) -> None:
    rng = np.random.default_rng(7)
    f_inst, f_turn = _lambdified_R(stand, "instant"), _lambdified_R(stand, "full-turn")
    for _ in range(5):
        psi_i, psi_m, psi_o = rng.uniform(-np.pi, np.pi, 3)
        rate = rng.uniform(-3, 3)
        pos = Position(1, "D", "dynamic", psi_i, psi_m, psi_o, 2 * np.pi / abs(rate), rate=rate)
        t = rng.uniform(0, pos.duration, 4)
        R = input_vectors(stand, pos, t, None, chi=1.001)
        for k in range(4):
            ang = psi_i + 1.001 * rate * t[k]
            sym = f_inst(G, OMEGA_E, rate, PHI, ang, psi_m, psi_o, 1.001)
            assert np.allclose(R[k], np.ravel(sym), rtol=1e-12, atol=1e-15)
        avg = full_turn_average_inputs(stand, pos, 1, chi=1.001)[0]
        sym = f_turn(G, OMEGA_E, rate, PHI, psi_i, psi_m, psi_o, 1.001)
        assert np.allclose(avg, np.ravel(sym), rtol=1e-12, atol=1e-15)
