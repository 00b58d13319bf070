"""Canonical subset and strict formulas on synthetic position means.

The means are built here from the kinematics alone (a turning position's mean is
averaged over 360 samples of one revolution), independently of the formulas.
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from strapcal.analysis.canonical.formulas import physical_view
from strapcal.analysis.canonical.method import canonical_calibration
from strapcal.analysis.canonical.positions import FACES, find_canonical
from strapcal.errors import StrapcalError
from strapcal.model.kinematics import input_vectors, orientation
from strapcal.service import AxisRotation, Channel, Device, Plan, Position, Stand

G, OMEGA_E, PHI = 9.81552, 7.292115e-5, np.radians(55.7558)
STAND = Stand("test", PHI, G, OMEGA_E)
OTHER = Stand(
    "other",
    PHI,
    G,
    OMEGA_E,
    sequence=(AxisRotation(1, "O"), AxisRotation(3, "M", -1), AxisRotation(1, "I")),
)
RATE = np.radians(10.0)
R2 = np.sqrt(2.0)


def _face_angles(stand: Stand) -> dict[str, tuple[float, float]]:
    """(ψM, ψO) putting each face up, searched on the 90° grid with the kinematics."""
    out: dict[str, tuple[float, float]] = {}
    for m, o in itertools.product(np.radians([0, 90, 180, 270]), repeat=2):
        d = orientation(stand, 0.0, m, o)[:, 0]
        j = int(np.argmax(np.abs(d)))
        out.setdefault(("+" if d[j] > 0 else "-") + "xyz"[j], (float(m), float(o)))
    return out


def canonical_plan(
    stand: Stand, *, minus_faces: bool = True, turning: str = "dynamic", drop: tuple[str, ...] = ()
) -> Plan:
    """24 static + 6 or 12 turning positions, plus distractors, named P1..Pn."""
    ang = _face_angles(stand)
    specs: list[tuple[str, float, float, float, float]] = [("static", 0.0, *ang["+x"], 0.0)]
    specs.append(("static", np.radians(45.0), *ang["+z"], 0.0))  # distractor
    for f in FACES:
        specs += [("static", np.radians(h), *ang[f], 0.0) for h in (0, 90, 180, 270)]
    faces = ("+x", "+y", "+z", "-x", "-y", "-z") if minus_faces else ("+x", "+y", "+z")
    for f in faces:
        specs += [(turning, 0.0, *ang[f], w) for w in (RATE, -RATE)]
    specs.append(("dynamic", 0.0, *ang["+x"], 2 * RATE))  # incomplete set
    positions = []
    for k, (kind, pi, pm, po, w) in enumerate(specs, start=1):
        dur = 2 * np.pi / abs(w) if w else 30.0
        rate, total = (w, 0.0) if kind == "dynamic" else (0.0, w * dur)
        positions.append(Position(k, f"P{k}", kind, pi, pm, po, dur, rate=rate, total_angle=total))
    return Plan(tuple(p for p in positions if p.name not in drop))


def mean_inputs(stand: Stand, p: Position) -> np.ndarray:
    """R̄ of a position: exact for static, the average over one revolution otherwise."""
    if p.kind == "static":
        return input_vectors(stand, p, np.zeros(1), None)[0]
    t = np.arange(360) / 360 * p.duration
    return input_vectors(stand, p, t, None).mean(axis=0)


def synthetic_means(stand: Stand, plan: Plan, K: np.ndarray) -> dict[str, np.ndarray]:
    return {p.name: K @ mean_inputs(stand, p) for p in plan.positions}


def k_from_physical(
    kind: str,
    mu: float,
    beta: float,
    ax: float,
    az: float,
    tre: tuple[float, float, float] = (0.0, 0.0, 0.0),
) -> np.ndarray:
    """K row of eq. (9), built from the parameters with NumPy (SPEC §3)."""
    e = np.array([np.cos(az), -np.sin(az) * np.cos(ax), np.sin(az) * np.sin(ax)])
    p = np.array([-np.sin(az), -np.cos(az) * np.cos(ax), np.cos(az) * np.sin(ax)])
    q = np.array([0.0, np.sin(ax), np.cos(ax)])
    C = np.vstack([e, (-p - q) / R2, (-p + q) / R2])
    if kind == "accelerometer":
        return np.concatenate([[-mu / beta], e / beta, np.zeros(3)])
    return np.concatenate([[-mu / beta], -(C.T @ np.asarray(tre)) / beta, e / beta])


CHANNELS = (
    Channel("A1", "accelerometer", 0.0, 0.0, 1e-4, "lsb", 0.0, 0.0),
    Channel("A2", "accelerometer", np.radians(45), np.radians(54.7356), 1e-4, "lsb", 0.0, 0.0),
    Channel("G1", "gyro", np.radians(180), np.radians(90), 1e-7, "lsb", 0.0, 0.0),
    Channel("G2", "gyro", np.radians(-30), np.radians(60), 1e-7, "lsb", 0.0, 0.0),
    Channel("T", "temperature", 0.0, 0.0, 1.0, "lsb", 0.0, 0.0),
)
DEVICE = Device("dev", "unit", "m", "s1", CHANNELS)
TRUE_PHYS = {
    "A1": dict(mu=2e-3, beta=1.01e-4, ax=0.0, az=1e-3),
    "A2": dict(mu=-1e-3, beta=0.99e-4, ax=np.radians(45.2), az=np.radians(54.6)),
    "G1": dict(
        mu=3e-6, beta=1.02e-7, ax=np.radians(179.9), az=np.radians(90.05), tre=(2e-7, -3e-7, 1e-7)
    ),
    "G2": dict(
        mu=-2e-6, beta=0.98e-7, ax=np.radians(-30.1), az=np.radians(60.1), tre=(-1e-7, 4e-7, 2e-7)
    ),
}


def true_rows() -> np.ndarray:
    rows = [k_from_physical(ch.kind, **TRUE_PHYS[ch.id]) for ch in CHANNELS[:4]]
    rows.append(np.concatenate([[1000.0], np.zeros(6)]))  # temperature
    return np.vstack(rows)


def test_finds_the_canonical_subset() -> None:
    plan = canonical_plan(STAND)
    sub = find_canonical(plan, STAND)
    assert [p.label for p in sub.static] == [f"S{k}" for k in range(1, 25)]
    assert [p.label for p in sub.dynamic] == [f"D{k}" for k in range(1, 13)]
    # P1 duplicates S1 and comes first; P2 (45°) is no canonical heading
    assert sub.static[0].position == "P1" and "P2" not in {p.position for p in sub.static}
    assert sub.static[16].face == "+z" and sub.static[16].heading == 0.0  # S17
    assert sub.omega_c == pytest.approx(RATE) and sub.turning_kind == "dynamic"
    assert sub.plan_size == len(plan.positions)


def test_missing_positions_are_named() -> None:
    plan = canonical_plan(STAND, drop=("P19", "P20", "P31"))  # +z at 0°, 90°; D5
    with pytest.raises(StrapcalError) as err:
        find_canonical(plan, STAND, source="unit.xml")
    msg = str(err.value)
    assert msg.startswith("unit.xml: test plan:")
    assert "S17 (face +z up, heading 0°)" in msg and "S18 (face +z up, heading 90°)" in msg
    assert "S19" not in msg and "S16" not in msg
    assert "D5/D6 (face +z up, ±Ω_c = 10 °/s" in msg and "D1/D2" not in msg


@pytest.mark.parametrize("stand", [STAND, OTHER], ids=["default", "x-z-x"])
@pytest.mark.parametrize("minus_faces", [True, False])
def test_reproduces_the_k_rows(stand: Stand, minus_faces: bool) -> None:
    plan = canonical_plan(stand, minus_faces=minus_faces)
    sub = find_canonical(plan, stand)
    K = true_rows()
    res = canonical_calibration(DEVICE, stand, sub, synthetic_means(stand, plan, K))
    assert [c.channel for c in res.channels] == ["A1", "A2", "G1", "G2"]
    for c, ch in enumerate(res.channels):
        scale = np.abs(K[c]).max()
        np.testing.assert_allclose(ch.k_row, K[c], rtol=0, atol=1e-12 * scale)
        assert all(abs(v) < 1e-9 * scale * G for v in ch.checks.values())
    n_dyn = 12 if minus_faces else 6
    assert res.used == {
        "accelerometer": f"24 of {len(plan.positions)}",
        "gyro": f"{24 + n_dyn} of {len(plan.positions)}",
    }


def test_physical_view_recovers_parameters() -> None:
    plan = canonical_plan(STAND)
    res = canonical_calibration(
        DEVICE, STAND, find_canonical(plan, STAND), synthetic_means(STAND, plan, true_rows())
    )
    for ch in res.channels[1:]:
        t = TRUE_PHYS[ch.channel]
        got = ch.physical
        assert got["mu"] == pytest.approx(t["mu"], rel=1e-9)
        assert got["beta"] == pytest.approx(t["beta"], rel=1e-10)
        assert got["alpha_x"] == pytest.approx(t["ax"], abs=1e-10)
        assert got["alpha_z"] == pytest.approx(t["az"], abs=1e-10)
        for name, v in zip(("tau", "rho", "epsilon"), t.get("tre", (0.0, 0.0, 0.0))):
            assert got[name] == pytest.approx(v, rel=1e-8, abs=1e-20)


def test_alpha_x_undefined_on_the_x_axis() -> None:
    K = k_from_physical("accelerometer", 0.0, 1e-4, 0.3, 0.0)
    view = physical_view(list(K), "accelerometer")
    assert view["alpha_z"] == pytest.approx(0.0)
    plan = canonical_plan(STAND)
    rows = true_rows()
    rows[0] = K
    res = canonical_calibration(
        DEVICE, STAND, find_canonical(plan, STAND), synthetic_means(STAND, plan, rows)
    )
    assert np.isnan(res.channel("A1").physical["alpha_x"])
    assert any(n.startswith("A1:") for n in res.notes)


def test_square_law_check_sees_a_quadratic_term() -> None:
    plan = canonical_plan(STAND)
    K = true_rows()
    means = synthetic_means(STAND, plan, K)
    k_yy = 3.0  # A2's a_y² coefficient, LSB/(m/s²)²
    for p in plan.positions:
        means[p.name] = means[p.name] + np.array([0, k_yy, 0, 0, 0]) * mean_inputs(STAND, p)[2] ** 2
    res = canonical_calibration(DEVICE, STAND, find_canonical(plan, STAND), means)
    checks = res.channel("A2").checks  # A2's own axis is x (largest |K_a|)
    assert checks["tumble x/y"] == pytest.approx(k_yy * G**2, rel=1e-9)
    assert checks["tumble x/z"] == pytest.approx(0.0, abs=1e-6)


def test_rotation_positions_and_realised_rates() -> None:
    plan = canonical_plan(STAND, turning="rotation", minus_faces=False)
    sub = find_canonical(plan, STAND)
    assert sub.turning_kind == "rotation" and len(sub.dynamic) == 6
    # the table really turned 0.5 % fast (one turn in a shorter dwell); the log says so
    true = Stand("fast", PHI, G, OMEGA_E)
    K = true_rows()
    means, realised = {}, {}
    for p in plan.positions:
        q = p
        if p.kind == "rotation":
            q = Position(
                p.index,
                p.name,
                p.kind,
                p.psi_i,
                p.psi_m,
                p.psi_o,
                p.duration / 1.005,
                total_angle=p.total_angle,
            )
            realised[p.name] = q.total_angle / q.duration
        means[p.name] = K @ mean_inputs(true, q)
    res = canonical_calibration(DEVICE, STAND, sub, means, rates_used=realised)
    for c in (2, 3):
        np.testing.assert_allclose(res.channels[c].k_row, K[c], atol=1e-12 * np.abs(K[c]).max())
    res_cmd = canonical_calibration(DEVICE, STAND, sub, means)
    assert res_cmd.channels[2].k_row[6] != pytest.approx(K[2, 6], rel=1e-3)


def test_missing_mean_is_an_error() -> None:
    plan = canonical_plan(STAND)
    means = synthetic_means(STAND, plan, true_rows())
    del means["P5"]
    with pytest.raises(StrapcalError, match="position P5: no mean for canonical S3"):
        canonical_calibration(DEVICE, STAND, find_canonical(plan, STAND), means, source="u.xml")
