"""Both hand-held triads in one fit: the static faces and the turns together.

The faces' up directions u_p are shared. The accelerometers see them through
m_p = c + A·(s·g·u_p), and the gyros through the turns, r_j = T_afterᵀ·R_jᵀ·u_before.
In the sequential fit (`accel`, then `gyro`), the faces come from the statics alone,
and their covariance is then carried into the turns to first order (S ∋ F_t·C_u·F_tᵀ).
The trouble is a plan whose faces lie on or near the axes. There, the statics fix the
accelerometers' x–y coupling only through the 1–2° placement errors. In one
MPU-6050 twin run in 100 the coupling came out 17° off with χ² 0.7. The face
directions were then so far off that the first-order step failed: the gyro scales
came out at 13–14 σ, which alone makes the 200-run RMS z 1.4.

The turns fix those angles between faces to a few hundredths of a degree. So the
statics and the turns are fitted together, and u_p is estimated from both:
x = [c (3), L's free entries (6), the faces' tangent angles (2P), θ = [vec W, vec Sg]].
* Residuals: the statics' whitened residuals (`accel`), and the turns' residuals
  whitened by S. Here S holds the white noise, the rest bias and the Earth rate, but
  not the faces, which are now parameters.
* Method: Levenberg–Marquardt. The faces are re-centred in their tangent planes at
  every step. S is held fixed during each inner fit and updated between them, as in
  `gyro`.
* Covariance: (JᵀJ)⁻¹ of the whitened system, first order (GUM 5.1.2). θ's covariance
  with the rest's mean n̄ is −H_θ·J_gᵀ·S⁻¹·F_k·C_n̄.
* Not iterated: the turns' specific force for the gyros' g-sensitivity stays the
  sequential accelerometer fit's. A change of A by its σ moves that force by a few
  1e-4 of g.
"""

from __future__ import annotations

import dataclasses

import numpy as np
from strapcal.errors import StrapcalError
from strapcal.fit.handheld.accel import (
    _TRI,
    AccelFit,
    _design,
    _residual_and_jacobian,
    frame,
    tangent_basis,
)
from strapcal.fit.handheld.conditioning import design_condition
from strapcal.fit.handheld.gyro import GyroFit, GyroInputs, _state, gyro_result


@dataclasses.dataclass(frozen=True)
class Statics:
    """The accelerometer side: static means (P, 3) and variances (P, 3), reading
    units; g (m/s²), the convention's sign, nominal unit axes (3, 3)."""

    means: np.ndarray
    var: np.ndarray
    g: float
    sign: float
    axes: np.ndarray


def fit_jointly(
    st: Statics, afit: AccelFit, x: GyroInputs, gfit: GyroFit, where: str, iterations: int = 500
) -> tuple[AccelFit, GyroFit]:
    """Refine the sequential fits `afit`, `gfit` into the joint one (module doc).
    StrapcalError naming `where` if it does not converge."""
    P, C = st.means.shape[0], frame(st.axes)
    M, w, tri = _design(C), 1.0 / np.sqrt(st.var), tuple(np.array(_TRI).T)
    c, L, u = afit.c, np.tril(afit.A @ C.T), afit.ups
    theta = np.concatenate([np.linalg.inv(gfit.G).ravel(), gfit.Sg.ravel()])
    theta = theta[: 18 if x.accel is not None else 9]
    n_a = 9 + 2 * P

    def system(c, L, u, theta, chol):
        T = tangent_basis(u)
        ra, Ja = _residual_and_jacobian(st.means, c, L @ C, C, u, T, st.g, st.sign, w, M)
        xs = dataclasses.replace(x, ups=u, tangent=T, ups_cov=np.zeros((2 * P, 2 * P)))
        (rg, Jg, S, Fk, _, _, Ft), _, cov_k = _state(xs, theta)
        if chol is None:
            chol = np.linalg.cholesky(S)
        Jgx = np.hstack([np.zeros((rg.shape[0], 9)), Ft, Jg])
        Jw = np.vstack([np.hstack([Ja, np.zeros((3 * P, theta.shape[0]))]),
                        np.linalg.solve(chol, Jgx)])  # fmt: skip
        return np.concatenate([ra, np.linalg.solve(chol, rg)]), Jw, (xs, S, Fk, cov_k, Jgx, chol)

    def moved(c, L, u, theta, step):
        L = L.copy()
        L[tri] += step[3:9]
        u = u + np.einsum("pk,pki->pi", step[9:n_a].reshape(P, 2), tangent_basis(u))
        u = u / np.linalg.norm(u, axis=1, keepdims=True)
        return c + step[:3], L, u, theta + step[n_a:]

    for _ in range(10):  # outer: S at the current estimate, as in `gyro`
        r, J, (_, _, _, _, _, chol) = system(c, L, u, theta, None)
        start = np.concatenate([c, L[tri], np.zeros(2 * P), theta])
        lam, last, ok = 1e-6, np.inf, False
        for _ in range(iterations):
            info = J.T @ J
            step = -np.linalg.solve(info + lam * np.diag(np.diag(info)), J.T @ r)
            c1, L1, u1, th1 = moved(c, L, u, theta, step)
            r1, J1, _ = system(c1, L1, u1, th1, chol)
            if r1 @ r1 <= r @ r:
                c, L, u, theta, r, J = c1, L1, u1, th1, r1, J1
                lam = max(lam / 10, 1e-12)
                size = float(np.linalg.norm(J @ step))
                if size < 1e-6 or (size < 1e-3 and size >= last):
                    ok = True
                    break
                last = size
            else:
                lam *= 10
                if lam > 1e12:
                    ok = True  # no step lowers the cost: at the minimum to rounding
                    break
        if not ok:
            raise StrapcalError(where, "hand-held triads", "the joint fit did not converge")
        now = np.concatenate([c, L[tri], np.zeros(2 * P), theta])
        d = (now - start)[np.r_[0:9, n_a : now.shape[0]]]
        Jd = J[:, np.r_[0:9, n_a : now.shape[0]]]
        if float(d @ (Jd.T @ Jd) @ d) < 1e-6:  # [c, L, θ] moved < 1e-3 σ
            break
    else:
        raise StrapcalError(where, "hand-held triads", "the reweighted joint fit did not settle")
    r, J, (xs, S, Fk, cov_k, Jgx, _) = system(c, L, u, theta, None)
    info = J.T @ J
    cov = np.linalg.inv(info)
    cross = -cov @ Jgx.T @ np.linalg.solve(S, Fk @ cov_k)  # x with the rest's mean n̄
    T = tangent_basis(u)
    ra = r[: 3 * P]
    accel = AccelFit(
        c=c,
        A=L @ C,
        cov=M @ cov[:9, :9] @ M.T,
        ups=u,
        tangent=T,
        ups_cov=cov[9:n_a, 9:n_a],
        chi2=float(ra @ ra),
        dof=afit.dof,
        residuals=(ra / w.ravel()).reshape(P, 3),
        condition=design_condition(info),
    )
    gyro = gyro_result(xs, theta, cov[n_a:, n_a:], cross[n_a:], design_condition(info))
    return accel, gyro
