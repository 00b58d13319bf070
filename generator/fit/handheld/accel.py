"""The accelerometer triad from static faces of unknown orientation.

Each static mean m_p (reading units) is m_p = c + A·a_p with a_p = s·g·u_p (s = +1
in the specific-force convention, −1 in the paper's gravity one) and u_p the unit
up direction in the body, unknown. A rotation of the body frame leaves every m_p
unchanged, so the frame is the one the triad defines: the first channel lies along
its nominal axis, the second in the plane of the first two nominal axes,
A = L·C with L lower triangular and C the orthonormal frame of the nominal axes
(Gram–Schmidt). Unknowns: c (3), L (6) and two angles per face; weighted least
squares (Gauss–Newton, each face's angles re-centred in its tangent plane every
step) on the white-noise σ of the means. Their covariance is (JᵀWJ)⁻¹ at the
solution (GUM 5.1.2, first order); with the faces' angles estimated, a placement
error of the face does not enter it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from strapcal.errors import StrapcalError
from strapcal.fit.handheld.conditioning import design_condition

_TRI = [(0, 0), (1, 0), (1, 1), (2, 0), (2, 1), (2, 2)]  # L's free entries
SNAP = 1e-12  # a nominal-axis component this small is a rounded 0


@dataclass(frozen=True)
class AccelFit:
    """c (3) reading units, A (3, 3) reading units per m/s², `cov` the covariance of
    [c, A row-major] (12, 12); `ups` (P, 3) each face's up direction, `tangent`
    (P, 2, 3) its tangent basis, `ups_cov` (2P, 2P) the covariance of the faces'
    tangent angles (rad); `chi2` Σ of squared whitened residuals at `dof`;
    `residuals` (P, 3) m_p − c − A·a_p, reading units; `condition` of JᵀWJ."""

    c: np.ndarray
    A: np.ndarray
    cov: np.ndarray
    ups: np.ndarray
    tangent: np.ndarray
    ups_cov: np.ndarray
    chi2: float
    dof: int
    residuals: np.ndarray
    condition: float


def frame(axes: np.ndarray) -> np.ndarray:
    """C: rows the Gram–Schmidt frame of the nominal axes (3, 3) (first along the
    first axis, second in the plane of the first two)."""
    c1 = _snapped(axes[0] / np.linalg.norm(axes[0]))
    c2 = axes[1] - (axes[1] @ c1) * c1
    c2 = _snapped(c2 / np.linalg.norm(c2))
    return np.array([c1, c2, _snapped(np.cross(c1, c2))])


def _snapped(v: np.ndarray) -> np.ndarray:
    """The unit vector v with components below SNAP (rounding of the nominal angles,
    cos 90° = 6e-17) set to exactly 0 and re-normalised: on axis-aligned nominal axes
    the frame's fixed entries of A are then exactly 0 with exactly zero covariance
    rows (M's rows for them vanish), not 1e-13 ± 1e-16 of rounding."""
    v = np.where(np.abs(v) < SNAP, 0.0, v)
    return v / np.linalg.norm(v)


def tangent_basis(u: np.ndarray) -> np.ndarray:
    """(P, 2, 3): two unit vectors perpendicular to each unit u (P, 3)."""
    helper = np.where(np.abs(u[:, :1]) < 0.9, [[1.0, 0.0, 0.0]], [[0.0, 1.0, 0.0]])
    t1 = np.cross(u, helper)
    t1 /= np.linalg.norm(t1, axis=1, keepdims=True)
    return np.stack([t1, np.cross(u, t1)], axis=1)


def _design(C: np.ndarray) -> np.ndarray:
    """M (12, 9): [c, vec(A)] = M·[c, l] for A = L·C."""
    M = np.zeros((12, 9))
    M[:3, :3] = np.eye(3)
    for j, (r, k) in enumerate(_TRI):
        M[3 + 3 * r : 6 + 3 * r, 3 + j] = C[k]
    return M


def fit_accel(
    means: np.ndarray,
    var: np.ndarray,
    g: float,
    sign: float,
    axes: np.ndarray,
    scale: np.ndarray,
    where: str,
    iterations: int = 2000,
) -> AccelFit:
    """Fit the triad (module doc) to static means (P, 3) with variances (P, 3),
    reading units; `axes` (3, 3) nominal unit axes, `scale` (3,) nominal β (m/s² per
    reading unit). StrapcalError naming `where` if it does not converge.

    `iterations` counts trial steps. Where few faces lie off the axes, the x–y coupling
    sits in a long curved valley, and the fit creeps along it by ~0.005 σ per accepted
    step, with a rejected step between accepted ones. One twin run in 100 of the
    MPU-6050 session needed 203 trial steps; 2000 leaves room, and each step costs
    microseconds."""
    P = means.shape[0]
    C = frame(axes)
    L = np.tril((axes / scale[:, None]) @ C.T)
    # Start from the midpoint of each channel's extreme faces (a face and its
    # opposite read c ± the sensitivity): a bias of any size is then no obstacle.
    c = (means.max(axis=0) + means.min(axis=0)) / 2
    a0 = np.linalg.solve(L @ C, (means - c).T).T
    u = a0 / np.linalg.norm(a0, axis=1, keepdims=True) * sign
    w = 1.0 / np.sqrt(var)  # (P, 3)
    M = _design(C)
    tri = tuple(np.array(_TRI).T)

    def moved(c, L, u, step):
        """The state after `step` (faces re-centred on their new directions)."""
        L = L.copy()
        L[tri] += step[3:9]
        u = u + np.einsum("pk,pki->pi", step[9:].reshape(P, 2), tangent_basis(u))
        return c + step[:3], L, u / np.linalg.norm(u, axis=1, keepdims=True)

    # Levenberg–Marquardt: the faces' angles and the x-y coupling can be weakly
    # determined (few faces off the axes), where plain Gauss–Newton oscillates.
    lam, last = 1e-3, np.inf
    r, J = _residual_and_jacobian(means, c, L @ C, C, u, tangent_basis(u), g, sign, w, M)
    for _ in range(iterations):
        info, grad = J.T @ J, J.T @ r
        step = -np.linalg.solve(info + lam * np.diag(np.diag(info)), grad)
        c1, L1, u1 = moved(c, L, u, step)
        r1, J1 = _residual_and_jacobian(means, c1, L1 @ C, C, u1, tangent_basis(u1), g, sign, w, M)
        if r1 @ r1 <= r @ r:
            c, L, u, r, J, lam = c1, L1, u1, r1, J1, max(lam / 10, 1e-12)
            size = float(np.linalg.norm(J @ step))
            # done when the step moves the residuals by < 1e-6 σ, or stops shrinking
            # below 1e-3 σ (the rounding floor of a near noise-free run)
            if size < 1e-6 or (size < 1e-3 and size >= last):
                break
            last = size
        else:
            lam *= 10
            if lam > 1e12:
                break  # no step lowers the cost: at the minimum to rounding
    else:
        raise StrapcalError(
            where,
            "accelerometer triad",
            "the static-face fit did not converge: the faces' mean readings fit no "
            "accelerometer triad (a swapped or mislabelled column in the raw data?)",
        )
    A = L @ C
    T = tangent_basis(u)
    r, J = _residual_and_jacobian(means, c, A, C, u, T, g, sign, w, M)
    info = J.T @ J
    cov = np.linalg.inv(info)
    return AccelFit(
        c=c,
        A=A,
        cov=M @ cov[:9, :9] @ M.T,
        ups=u,
        tangent=T,
        ups_cov=cov[9:, 9:],
        chi2=float(r @ r),
        dof=int(3 * P - 9 - 2 * P),
        residuals=(r / w.ravel()).reshape(P, 3),
        condition=design_condition(info),
    )


def _residual_and_jacobian(
    means: np.ndarray,
    c: np.ndarray,
    A: np.ndarray,
    C: np.ndarray,
    u: np.ndarray,
    T: np.ndarray,
    g: float,
    sign: float,
    w: np.ndarray,
    M: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """Whitened residuals (3P,) and their Jacobian over [c, l, t] at t = 0."""
    P = means.shape[0]
    a = sign * g * u
    r = ((means - c - a @ A.T) * w).ravel()
    J = np.zeros((3 * P, 9 + 2 * P))
    for p in range(P):
        rows = slice(3 * p, 3 * p + 3)
        # ∂(c + A·a_p)/∂[c, vec A] = [I, I ⊗ a_pᵀ]; then through M to [c, l].
        D = np.hstack([np.eye(3), np.kron(np.eye(3), a[p])]) @ M
        J[rows, :9] = -D * w[p][:, None]
        J[rows, 9 + 2 * p : 11 + 2 * p] = -(sign * g * A @ T[p].T) * w[p][:, None]
    return r, J
