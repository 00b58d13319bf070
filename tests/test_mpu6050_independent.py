"""An independent check of strapcal's MPU-6050 gyro calibration (issue 12, item 6):
who is right where strapcal and the repository's tool disagree (GX scale 1.5 %, the
gyro axes' angles by up to 0.6°)?

The check is its own small Tedaldi (ICRA 2014, imu_tk) calibration written here with
scipy's least squares on the raw CSV; nothing of strapcal's fitting code is used.
The sections are the example's `<range>` elements, read with ElementTree.

* Accelerometers: imu_tk's model a = T·K·(raw + b), with T upper triangular. Each
  static mean must have |a| = g.
* Gyros: ω = W·(raw − b_g), with b_g the initial rest's mean and W a full 3×3 matrix.
  Each turn is integrated by exponentials from the static before to the static after.
  The integration runs through those statics with weights that go to their mean
  attitude: sample i of n by (i + 1)/n before the turn, by (n − 1 − i)/n after it.
  The residual is Rᵀ·u_before − u_after.
* Both triads are fitted jointly. With four faces only, the accelerometers' x–y
  coupling is poorly determined (the accelerometers alone give 0.080 rad). The
  turns, which all see the same faces, fix it.

The quantities compared do not depend on the triad's body frame (strapcal's is
x along AX; the reference's is z along AZ): each gyro's sensitivity (the norm of its
row of W⁻¹) and the angles between the gyro axes.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from functools import cache
from pathlib import Path

import numpy as np
import pytest
from conftest import EXAMPLES
from scipy.optimize import least_squares
from scipy.spatial.transform import Rotation

MPU = EXAMPLES / "mpu6050-handheld"
REAL = Path(__file__).resolve().parents[2] / "shared" / "realdata" / "tomisuarez2_mpu6050_handheld"
needs_realdata = pytest.mark.skipif(
    not (REAL / "imu_90_x_rot.csv").is_file(), reason="../shared/realdata not present"
)
G = 9.80665
DT = 0.01  # s, 100 Hz with no timestamps (README)
LIMIT = 32767  # int16: a reading at ±32767/−32768 is saturated


def _product(M: np.ndarray) -> np.ndarray:
    """M[0]·M[1]·…·M[n−1] for (n, 3, 3), by pairwise products (order kept)."""
    while M.shape[0] > 1:
        if M.shape[0] % 2:
            M = np.concatenate([M, np.eye(3)[None]])
        M = M[0::2] @ M[1::2]
    return M[0]


def _accel(p: np.ndarray, raw: np.ndarray) -> np.ndarray:
    """imu_tk's a = T·K·(raw + b), p = [m_yz, m_zy, m_zx, s (3), b (3)] (m/s²)."""
    T = np.array([[1, -p[0], p[1]], [0, 1, -p[2]], [0, 0, 1]])
    return (raw + p[6:9]) @ (T @ np.diag(p[3:6])).T


@cache
def _session() -> dict:
    root = ET.parse(MPU / "service.xml").getroot()
    ranges = [
        (r.get("position", ""), int(r.get("first", "0")), int(r.get("count", "0")))
        for r in root.iter("{urn:strapcal:service:1}range")
    ]
    N = np.loadtxt(MPU / "data" / "example_data_calibration.csv", delimiter=",", skiprows=5)
    statics = [(a, a + n) for name, a, n in ranges if name.startswith("S")]
    turns = [(a, a + n) for name, a, n in ranges if name.startswith("T")]
    rest = N[statics[0][0] : statics[0][1], 3:].mean(axis=0)
    integrate = []  # per turn: (gyro readings − rest bias, weighted dt)
    for j, (a, b) in enumerate(turns):
        (s0, s1), (t0, t1) = statics[j], statics[j + 1]
        n0, n1 = s1 - s0, t1 - t0
        dt = np.concatenate(
            [(np.arange(n0) + 1) / n0, np.ones(b - a), (n1 - 1 - np.arange(n1)) / n1]
        )
        integrate.append((N[s0:t1, 3:] - rest, dt * DT))
    saturated = [bool(np.any(np.abs(N[a:b, 3:]) >= LIMIT)) for a, b in turns]
    means = np.array([N[a:b, :3].mean(axis=0) for a, b in statics])
    return {"means": means, "turns": integrate, "saturated": saturated}


def _turned(W: np.ndarray, d: np.ndarray, dt: np.ndarray) -> np.ndarray:
    """The turn's rotation R (start body from end body) of readings d (n, 3)."""
    return _product(Rotation.from_rotvec((d @ W.T) * dt[:, None]).as_matrix())


@cache
def _fit(use: tuple[int, ...]) -> tuple[np.ndarray, np.ndarray]:
    """The joint fit over the turns `use`: (accelerometer p (9,), gyro W (3, 3))."""
    s = _session()
    means, turns = s["means"], [s["turns"][j] for j in use]
    sigma_a, sigma_t = 0.003, 0.005  # m/s², rad: the two residuals' scales

    def residuals(x: np.ndarray) -> np.ndarray:
        a = _accel(x[:9], means)
        u = a / np.linalg.norm(a, axis=1, keepdims=True)
        W = x[9:].reshape(3, 3)
        r = [_turned(W, d, dt).T @ u[j] - u[j + 1] for j, (d, dt) in zip(use, turns)]
        return np.concatenate([(np.linalg.norm(a, axis=1) - G) / sigma_a, np.ravel(r) / sigma_t])

    nominal = np.radians(1 / 131)  # rad/s per count, ±250 deg/s
    x0 = np.concatenate([[0, 0, 0, G / 16384, G / 16384, G / 16384, 0, 0, 0],
                         (np.eye(3) * nominal).ravel()])  # fmt: skip
    x = least_squares(residuals, x0, x_scale="jac").x
    return x[:9], x[9:].reshape(3, 3)


def _strapcal() -> tuple[np.ndarray, np.ndarray, dict[str, float]]:
    """The shipped results' gyro G (3, 3), bias k (3) and β σ per channel."""
    from strapcal.results.read import load_results

    results = load_results(MPU / "results.xml")
    rows = [f for f in results.fits if f.kind == "gyro"]
    coef = [dict(zip(f.features, f.coefficients)) for f in rows]
    G_ = np.array([[c.get(n, 0.0) for n in ("w_x", "w_y", "w_z")] for c in coef])
    sig = {f.channel: f.parameter("beta").sigma for f in rows}
    return G_, np.array([c["1"] for c in coef]), sig


def _axes_angles(G_: np.ndarray) -> np.ndarray:
    """The angles between the axes x–y, x–z, y–z (deg) of a triad's rows G (3, 3)."""
    e = G_ / np.linalg.norm(G_, axis=1, keepdims=True)
    return np.degrees(np.arccos([e[0] @ e[1], e[0] @ e[2], e[1] @ e[2]]))


def test_independent_fit_of_the_unsaturated_turns_agrees_with_strapcal() -> None:
    """Over the six unsaturated turns, the independent fit finds each gyro's scale
    within 3 of strapcal's printed σ, and the angles between the gyro axes within 0.1°.
    It finds the accelerometers' x–y coupling near 0 (|m_yz| < 0.02 rad), against
    0.080 rad from the statics alone."""
    s = _session()
    assert s["saturated"] == [True, False, False, False, True, False, False, True, False]
    _, W = _fit(tuple(j for j, sat in enumerate(s["saturated"]) if not sat))
    G_s, _, sig = _strapcal()
    beta_i, beta_s = 1 / np.linalg.norm(np.linalg.inv(W), axis=1), 1 / np.linalg.norm(G_s, axis=1)
    for i, cid in enumerate(("GX", "GY", "GZ")):
        assert abs(beta_i[i] - beta_s[i]) < 3 * sig[cid], (cid, beta_i[i], beta_s[i], sig[cid])
    gap = np.abs(_axes_angles(np.linalg.inv(W)) - _axes_angles(G_s))
    assert np.all(gap < 0.1), gap
    p_alone = least_squares(
        lambda p: np.linalg.norm(_accel(p, s["means"]), axis=1) - G,
        [0, 0, 0, G / 16384, G / 16384, G / 16384, 0, 0, 0],
        x_scale="jac",
    ).x
    assert 0.06 < p_alone[0] < 0.10  # the statics alone: the coupling strapcal has
    assert abs(_fit(tuple(j for j, sat in enumerate(s["saturated"]) if not sat))[0][0]) < 0.02


def test_the_saturated_turns_give_the_reference_its_x_scale() -> None:
    """With the three turns in which a gyro saturates included, the same independent fit
    lands on the reference's x scale (1.3737e-4 rad/s per count, within 0.5 %) and
    1.2–1.8 % above strapcal's. Clipped readings integrate short, so the fit needs a
    larger scale to close those turns."""
    _, W = _fit(tuple(range(9)))
    beta_x = 1 / np.linalg.norm(np.linalg.inv(W)[0])
    reference = 1.373743743438648286e-04  # reference/params_gyro.csv, s_x
    assert abs(beta_x / reference - 1) < 0.005, beta_x
    assert 0.012 < beta_x / (1 / np.linalg.norm(_strapcal()[0][0])) - 1 < 0.018


@needs_realdata
def test_the_separate_x_turn_closes_with_strapcal_not_with_the_reference() -> None:
    """The second recording is one ~90° turn about x made by hand (README: rest rows
    0–1646, turn 1646–2186, rest from 2186). Here the turn is integrated by this
    file's own code, with the gyro biases taken from this recording's own rest. The
    residual is the angle between Rᵀ·u_before and u_after, as in Tedaldi's fit, using
    each calibration's own accelerometers. It is < 0.5° for strapcal's shipped
    calibration and for the independent one, and > 1.2° for the reference."""
    import test_handheld_real as real

    N = np.loadtxt(REAL / "imu_90_x_rot.csv", delimiter=",", skiprows=5)
    bias = N[200:1600, 3:].mean(axis=0)  # this session's rest (the bias moves)

    def misfit(to_si: np.ndarray, W: np.ndarray) -> float:
        u1, u2 = to_si[:1646].mean(axis=0), to_si[2186:].mean(axis=0)
        u1, u2 = u1 / np.linalg.norm(u1), u2 / np.linalg.norm(u2)
        R = _turned(W, N[1646:2186, 3:] - bias, np.full(540, DT))
        return float(np.degrees(np.arccos(np.clip((R.T @ u1) @ u2, -1.0, 1.0))))

    from strapcal.results.read import load_results

    acc = [f for f in load_results(MPU / "results.xml").fits if f.kind == "accelerometer"]
    coef = [dict(zip(f.features, f.coefficients)) for f in acc]
    c = np.array([k["1"] for k in coef])
    A = np.array([[k.get(n, 0.0) for n in ("a_x", "a_y", "a_z")] for k in coef])
    G_s = _strapcal()[0]
    strapcal = misfit((N[:, :3] - c) @ np.linalg.inv(A).T, np.linalg.inv(G_s))
    cr, Ar, _, Gr = real._reference_rows()
    reference = misfit((N[:, :3] - cr) @ np.linalg.inv(Ar).T, np.linalg.inv(Gr))
    s = _session()
    p, W = _fit(tuple(j for j, sat in enumerate(s["saturated"]) if not sat))
    independent = misfit(_accel(p, N[:, :3]), W)
    assert strapcal < 0.5 and independent < 0.5 and reference > 1.2, (
        strapcal,
        independent,
        reference,
    )


def test_independent_fit_agrees_with_strapcal_accelerometers() -> None:
    """The same joint fit's accelerometers, against strapcal's shipped ones (same
    sections, other code). The biases (reading units) and the sensitivities (row
    norms) are within 1 printed σ; measured: ≤ 0.25 σ. The angles between the
    accelerometer axes are within 0.1°; measured: ≤ 0.05°, with AY δ₁'s σ 0.08°."""
    from strapcal.results.read import load_results

    s = _session()
    p, _ = _fit(tuple(j for j, sat in enumerate(s["saturated"]) if not sat))
    T = np.array([[1, -p[0], p[1]], [0, 1, -p[2]], [0, 0, 1]])
    A_i, c_i = np.linalg.inv(T @ np.diag(p[3:6])), -p[6:9]  # raw = A·a + c
    acc = [f for f in load_results(MPU / "results.xml").fits if f.kind == "accelerometer"]
    coef = [dict(zip(f.features, f.coefficients)) for f in acc]
    c = np.array([k["1"] for k in coef])
    A = np.array([[k.get(n, 0.0) for n in ("a_x", "a_y", "a_z")] for k in coef])
    sigma_c = np.array([np.sqrt(f.covariance[0][0]) for f in acc])
    assert np.all(np.abs(c - c_i) < sigma_c), (c, c_i, sigma_c)
    rel = np.array([f.parameter("beta").sigma / f.parameter("beta").value for f in acc])
    gap = np.linalg.norm(A, axis=1) / np.linalg.norm(A_i, axis=1) - 1
    assert np.all(np.abs(gap) < rel), (gap, rel)
    assert np.all(np.abs(_axes_angles(A) - _axes_angles(A_i)) < 0.1)
