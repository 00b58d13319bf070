"""Both real hand-held recordings calibrate with the hand-held plan kind (issue 12,
item 6): the shipped MPU-6050 example against the coefficients its repository's
tool published (tomisuarez2/ImuCalibration, `reference/` in its README), and the
imu_tk Xsens session against the bounds a third-party port asserts (jnz/INSLIB).

The reference's conventions (README): a = T_a·K_a·(raw + b_a) with the bias
*added* and T_a upper triangular (its body frame: accelerometer z first, y in the
y-z plane), w = T_g·K_g·(raw − b_g). So its K rows are raw = (T_a·K_a)⁻¹·a − b_a and
raw = (T_g·K_g)⁻¹·w + b_g, turned into strapcal's frame (accelerometer x first, y
in the x-y plane) by the rotation that takes one triad frame to the other.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

import numpy as np
import pytest
import xsens_session as xsens
from conftest import EXAMPLES
from strapcal.analysis.handheld import handheld_results
from strapcal.results import Results
from strapcal.results.read import load_results
from strapcal.service.loader import load_service_file
from strapcal.simulate.handheld import HandheldTruth, truth_parameters

MPU = EXAMPLES / "mpu6050-handheld"
REFERENCE = (
    Path(__file__).resolve().parents[2]
    / "shared"
    / "realdata"
    / "tomisuarez2_mpu6050_handheld"
    / "reference"
)
needs_reference = pytest.mark.skipif(
    not (REFERENCE / "params_acc.csv").is_file(), reason="../shared/realdata not present"
)


def _reference_rows() -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(c, A, k, G) of the reference in strapcal's K-row form and triad frame."""
    pa = np.loadtxt(REFERENCE / "params_acc.csv")
    pg = np.loadtxt(REFERENCE / "params_gyro.csv")
    m_yz, m_zy, m_zx = pa[:3]
    Ta = np.array([[1, -m_yz, m_zy], [0, 1, -m_zx], [0, 0, 1]])
    A = np.linalg.inv(Ta @ np.diag(pa[3:6]))
    m_yz, m_zy, m_xz, m_zx, m_xy, m_yx = pg[:6]
    Tg = np.array([[1, -m_yz, m_zy], [m_xz, 1, -m_zx], [-m_xy, m_yx, 1]])
    G = np.linalg.inv(Tg @ np.diag(pg[6:9]))
    b1 = A[0] / np.linalg.norm(A[0])
    b2 = A[1] - (A[1] @ b1) * b1
    b2 /= np.linalg.norm(b2)
    Q = np.array([b1, b2, np.cross(b1, b2)])  # the reference's frame → strapcal's
    return -pa[6:9], A @ Q.T, pg[9:12], G @ Q.T


@cache
def _mpu() -> tuple[Results, dict[tuple[str, str], float]]:
    service = load_service_file(str(MPU / "service.xml"))
    c, A, k, G = _reference_rows()
    ref = truth_parameters(service, HandheldTruth(c, A, k, G, np.zeros(6)))
    return load_results(MPU / "results.xml"), ref


@needs_reference
def test_mpu6050_accelerometers_against_the_reference() -> None:
    """The reference's accelerometer fit did not reach its own minimum, so it is checked
    only to the level of its scales. On the reference's own static intervals
    (reference/static_intervals.csv; some are 2 to 64 samples long), imu_tk's cost
    Σ(|a_p| − g)² at the published coefficients is more than 5 times the cost at the
    least-squares minimum. The published misalignments (1e-5, 2e-6, 2e-6) stay near
    their start value of 0. strapcal's scales are within 0.1 % of the reference's.
    tests/test_mpu6050_independent.py then checks every accelerometer parameter
    against an independent fit of the same sections."""
    from scipy.optimize import least_squares

    pa = np.loadtxt(REFERENCE / "params_acc.csv")
    bounds = np.loadtxt(REFERENCE / "static_intervals.csv", delimiter=",").astype(int)
    N = np.loadtxt(REFERENCE.parent / "example_data_calibration.csv", delimiter=",", skiprows=5)
    means = np.array([N[a:b, :3].mean(axis=0) for a, b in zip(bounds[0], bounds[1])])

    def cost(p: np.ndarray) -> np.ndarray:  # imu_tk: a = T·K·(raw + b), |a| = g
        T = np.array([[1, -p[0], p[1]], [0, 1, -p[2]], [0, 0, 1]])
        return np.linalg.norm((means + p[6:9]) @ (T @ np.diag(p[3:6])).T, axis=1) - 9.80665

    best = least_squares(cost, pa, x_scale="jac").fun
    assert np.sum(cost(pa) ** 2) > 5 * np.sum(best**2)
    results, ref = _mpu()
    for f in results.fits:
        if f.kind == "accelerometer":
            beta = f.parameter("beta").value
            assert abs(beta / ref[(f.channel, "beta")] - 1) < 1e-3, (f.channel, beta)


@needs_reference
def test_mpu6050_gyros_against_the_reference() -> None:
    """Gyro biases (readings at rest), and the y and z scales, within 3 printed σ of
    the reference. The
    x scale is not: the reference integrates the three turns in which gx saturates
    (README: rows 3910-3911, 6662-6671), which read short and so ask for a larger
    scale; strapcal leaves them out (a saturated turn cannot be integrated). Its x
    scale sits 1.5 % below the reference's, more than 5 σ."""
    results, ref = _mpu()
    k_ref = _reference_rows()[2]
    for i, cid in enumerate(("GX", "GY", "GZ")):
        f = results.channel(cid)  # the bias as a reading (μ is it times the scale)
        k, sigma = f.coefficients[f.features.index("1")], float(np.sqrt(f.covariance[0][0]))
        assert abs(k - k_ref[i]) < 3 * sigma, (cid, k, k_ref[i], sigma)
    for cid in ("GY", "GZ"):
        beta = results.channel(cid).parameter("beta")
        assert abs(beta.value - ref[(cid, "beta")]) < 3 * beta.sigma, cid
    gx = results.channel("GX").parameter("beta")
    assert ref[("GX", "beta")] - gx.value > 5 * gx.sigma
    assert 0.010 < ref[("GX", "beta")] / gx.value - 1 < 0.02


def test_mpu6050_fit_is_consistent_with_its_error_model() -> None:
    """The shipped results: both triads' χ² at their degrees of freedom not below
    p = 0.001 (statics P − 9 = 1, turns 2·6 − 9 = 3), the saturated turns left out."""
    results, _ = _mpu()
    for f in results.fits:
        assert f.adequate, (f.channel, f.adequacy_chi2, f.adequacy_dof)
    assert {r.position for r in results.channel("GX").residuals} == {
        "T2", "T3", "T4", "T6", "T7", "T9"
    }  # fmt: skip


@pytest.mark.skipif(not xsens.available(), reason="../shared/realdata not present")
def test_xsens_session_within_the_published_bounds() -> None:
    """jnz/INSLIB's bounds for imu_tk on this recording: ≥ 35 static positions, the
    accelerometer's |a| − g rms < 0.005 m/s², the gyro's gravity-direction misfit
    < 1° rms, inverse scales 405–425 counts/(m/s²) and 4600–4950 counts/(rad/s),
    accelerometer biases within 1500 counts of 32768. From imu_tk's seed of 1/6258
    rad/s per count, with the gyros' g-sensitivity fitted (37 turns)."""
    service = xsens.service()
    notes: list[str] = []
    results, run = handheld_results(service, xsens.raw(), None, notes)
    assert len(run.data.statics) == 38 and len(run.used_turns) == 37
    a = (np.array([s.mean[:3] for s in run.data.statics]) - run.accel.c) @ np.linalg.inv(
        run.accel.A
    ).T
    rms_a = float(np.sqrt(np.mean((np.linalg.norm(a, axis=1) - xsens.G) ** 2)))
    assert rms_a < 0.005
    misfit = np.degrees(np.linalg.norm(run.gyro.misfit, axis=1))
    assert float(np.sqrt(np.mean(misfit**2))) < 1.0
    for f in results.fits:
        inverse = 1.0 / f.parameter("beta").value
        low, high = (405, 425) if f.kind == "accelerometer" else (4600, 4950)
        assert low < inverse < high, (f.channel, inverse)
    assert np.all(np.abs(run.accel.c) < 1500)  # the columns' offset took 32768 off


@needs_reference
def test_mpu6050_calibration_closes_an_independent_turn() -> None:
    """The repository's second recording, one turn of about 90° about x by hand
    (README: rest rows 0–1646, turn 1646–2186, rest from 2186): the shipped
    calibration's integrated turn and the angle its accelerometers see gravity turn
    agree within 1° (the reference calibration: 94.8° against 92.3°, README)."""
    from strapcal.fit.handheld.so3 import integrate

    results, _ = _mpu()

    def rows(kind: str, feats: tuple[str, ...]) -> tuple[np.ndarray, np.ndarray]:
        M = np.array(
            [
                [dict(zip(f.features, f.coefficients)).get(n, 0.0) for n in feats]
                for f in results.fits
                if f.kind == kind
            ]  # fmt: skip
        )
        return M[:, 0], M[:, 1:]

    c, A = rows("accelerometer", ("1", "a_x", "a_y", "a_z"))
    k, G = rows("gyro", ("1", "w_x", "w_y", "w_z"))
    N = np.loadtxt(REFERENCE.parent / "imu_90_x_rot.csv", delimiter=",", skiprows=5)
    a = (N[:, :3] - c) @ np.linalg.inv(A).T
    w = (N[:, 3:] - k) @ np.linalg.inv(G).T
    u1, u2 = a[:1646].mean(axis=0), a[2186:].mean(axis=0)
    gravity = np.degrees(np.arccos(u1 @ u2 / np.linalg.norm(u1) / np.linalg.norm(u2)))
    R = integrate(w[1646:2186], np.full(540, 0.01))[0]
    turned = np.degrees(np.arccos((np.trace(R) - 1) / 2))
    assert 85 < gravity < 100 and abs(turned - gravity) < 1.0, (turned, gravity)
