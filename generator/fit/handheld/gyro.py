"""The gyro triad from turns of unknown angle between static faces (Tedaldi et al.,
ICRA 2014, as imu_tk implements it), in strapcal's K-row form n = k + G·ω.

The biases k are the mean readings over the first static position (the initial
rest), less the Earth rate's vertical part where the stand has an Earth rate and a
latitude (its horizontal part, of unknown heading, counts as noise: covariance
(Ω_E·cos φ)²/2 across the horizontal). The gains come from ω = W·(n − k),
W = G⁻¹: the turn R_j integrated from each turn's samples (`so3.integrate`) must
carry the up direction of the static before it into the one after it,
r_j = T_afterᵀ·(R_jᵀ·u_before) = 0 (2 components per turn, T_after the tangent
basis there). Generalised least squares over W with the residuals' covariance S
from every source, to first order (GUM 5.1.2):

* each turn's integrated white noise, Σ_k dt_k²·P_k·W·Σ_n·Wᵀ·P_kᵀ (independent per turn);
* the biases' noise (shared by every turn), through −Σ_k dt_k·P_k·W;
* the faces' up directions, with the accelerometer fit's covariance (shared by the
  two turns beside a face);
* the Earth rate during a turn where the stand has one: (Ω_E·T_j)²/3 per axis.

Cov(W) = (JᵀS⁻¹J)⁻¹; the biases' covariance and their correlation with W follow.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from strapcal.errors import StrapcalError
from strapcal.fit.handheld.conditioning import design_condition
from strapcal.fit.handheld.so3 import integrate, skew


@dataclass(frozen=True)
class GyroInputs:
    """What the gyro fit takes: `turns` [(readings (n, 3), dt (n,), before, after)],
    the faces' `ups` (P, 3), `tangent` (P, 2, 3) and `ups_cov` (2P, 2P) from the
    accelerometer fit, the initial rest's mean `rest_mean` (3,) over `rest_n`
    samples, the white σ per sample `sigma` (3,) (reading units), the stand's
    Earth rate (rad/s) and latitude (rad, None: unknown)."""

    turns: list[tuple[np.ndarray, np.ndarray, int, int]]
    ups: np.ndarray
    tangent: np.ndarray
    ups_cov: np.ndarray
    rest_mean: np.ndarray
    rest_n: int
    sigma: np.ndarray
    earth_rate: float = 0.0
    latitude: float | None = None
    # g-sensitivity (the rows' a_x, a_y, a_z terms): fitted when `accel` holds each
    # turn's calibrated specific force (n, 3) m/s² and `rest_accel` the rest's mean
    accel: list[np.ndarray] | None = None
    rest_accel: np.ndarray | None = None


@dataclass(frozen=True)
class GyroFit:
    """k (3) reading units, G (3, 3) reading units per rad/s, Sg (3, 3) the
    g-sensitivity, reading units per m/s² (0 where not fitted), `cov` (21, 21) of
    [k, Sg row-major, G row-major]; `misfit` (J, 3) each turn's angle misfit (rad, body) and
    `chi2` rᵀS⁻¹r at `dof` = 2J − 9; `condition` of JᵀS⁻¹J; `peak` the largest
    calibrated rate |ω| over the turns (rad/s); `misfit_sigma` (J,) each turn's
    predicted misfit σ per component (rad)."""

    k: np.ndarray
    G: np.ndarray
    Sg: np.ndarray
    cov: np.ndarray
    misfit: np.ndarray
    chi2: float
    dof: int
    condition: float
    peak: float
    misfit_sigma: np.ndarray  # (J,) rad, each turn's predicted misfit σ per component


def _bias(x: GyroInputs, G: np.ndarray, Sg: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    u0 = x.ups[0]
    cov = np.diag(x.sigma**2 / x.rest_n)
    k = x.rest_mean - (Sg @ x.rest_accel if x.rest_accel is not None else 0.0)
    if x.earth_rate > 0.0:
        if x.latitude is None:  # no latitude: the whole Earth rate of unknown direction
            horizontal, vertical = x.earth_rate**2 / 3 * np.eye(3), 0.0
        else:
            ch = x.earth_rate * math.cos(x.latitude)
            horizontal = ch**2 / 2 * (np.eye(3) - np.outer(u0, u0))
            vertical = x.earth_rate * math.sin(x.latitude)
        k = k - G @ (vertical * u0)
        cov = cov + G @ horizontal @ G.T
    return k, cov


def _system(
    x: GyroInputs,
    W: np.ndarray,
    Sg: np.ndarray,
    k: np.ndarray,
    cov_k: np.ndarray,
    full: bool = True,
):
    """r (2J,), J (2J, 9|18) over [W, Sg], S (2J, 2J), F_k (2J, 3), misfits (J, 3),
    peak rate, F_t (2J, 2P) ∂r/∂(faces' tangent angles); without `full` only r and J
    (S, F_k, F_t zero)."""
    nj, fit_g = len(x.turns), x.accel is not None
    r, J = np.zeros(2 * nj), np.zeros((2 * nj, 18 if fit_g else 9))
    S, Fk = np.zeros((2 * nj, 2 * nj)), np.zeros((2 * nj, 3))
    Ft = np.zeros((2 * nj, x.ups_cov.shape[0]))
    misfit, peak = np.zeros((nj, 3)), 0.0
    for j, (N, dt, b, a) in enumerate(x.turns):
        d = N - k
        if x.accel is not None:
            d = d - x.accel[j] @ Sg.T
        w = d @ W.T
        peak = max(peak, float(np.max(np.linalg.norm(w, axis=1))))
        R, P = integrate(w, dt)
        v = R.T @ x.ups[b]
        Ta = x.tangent[a]
        rows = slice(2 * j, 2 * j + 2)
        r[rows] = Ta @ v
        misfit[j] = Ta.T @ r[rows]
        front = Ta @ skew(v)  # δr = Ta·[v]×·ε
        PW = P @ W
        J[rows, :9] = front @ np.einsum("k,kia,kb->iab", dt, P, d).reshape(3, 9)
        if x.accel is not None and x.rest_accel is not None:
            # d = N − n̄_rest − Sg·(a − a_rest): ∂d/∂Sg_ab = −e_a·(a − a_rest)_b
            da = x.accel[j] - x.rest_accel
            J[rows, 9:] = -front @ np.einsum("k,kia,kb->iab", dt, PW, da).reshape(3, 9)
        if not full:
            continue
        X = PW * (dt[:, None, None] * x.sigma[None, None, :])  # noise is diagonal
        cov_eps = np.einsum("kia,kja->ij", X, X)
        cov_eps += (x.earth_rate * float(dt.sum())) ** 2 / 3 * np.eye(3)
        S[rows, rows] += front @ cov_eps @ front.T
        Fk[rows] = front @ (-np.einsum("k,kia->ia", dt, PW))
        Ft[rows, 2 * b : 2 * b + 2] = Ta @ R.T @ x.tangent[b].T
        Ft[rows, 2 * a : 2 * a + 2] -= np.eye(2)
    S += Fk @ cov_k @ Fk.T + Ft @ x.ups_cov @ Ft.T
    return r, J, S, Fk, misfit, peak, Ft


def _split(theta: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(W, Sg) of the parameter vector [vec W, vec Sg] (Sg 0 when not fitted)."""
    Sg = theta[9:].reshape(3, 3) if theta.shape[0] > 9 else np.zeros((3, 3))
    return theta[:9].reshape(3, 3), Sg


def _state(x: GyroInputs, theta: np.ndarray, full: bool = True):
    W, Sg = _split(theta)
    k, cov_k = _bias(x, np.linalg.inv(W), Sg)
    return _system(x, W, Sg, k, cov_k, full), k, cov_k


def _minimise(x: GyroInputs, theta: np.ndarray, Si: np.ndarray, where: str, iterations: int):
    """θ minimising rᵀ·Si·r (Levenberg–Marquardt, Si fixed)."""

    def cost(theta: np.ndarray):
        r, J = _state(x, theta, full=False)[0][:2]
        return r, J, float(r @ Si @ r)

    r, J, c = cost(theta)
    lam, last = 1e-6, np.inf
    for _ in range(iterations):
        info = J.T @ Si @ J
        step = -np.linalg.solve(info + lam * np.diag(np.diag(info)), J.T @ Si @ r)
        r1, J1, c1 = cost(theta + step)
        if c1 <= c:
            theta, r, J, c, lam = theta + step, r1, J1, c1, max(lam / 10, 1e-12)
            moved = float(np.sqrt(max(step @ info @ step, 0.0)))
            # done when the step is < 1e-4 σ of θ, or stops shrinking below 1e-2 σ
            if moved < 1e-4 or (moved < 1e-2 and moved >= last):
                return theta
            last = moved
        else:
            lam *= 10
            if lam > 1e12:
                return theta  # no step lowers the cost: at the minimum to rounding
    raise StrapcalError(where, "gyro triad", "the fit over the turns did not converge")


def fit_gyro(x: GyroInputs, G0: np.ndarray, where: str, iterations: int = 50) -> GyroFit:
    """Fit the gyro triad (module doc) from the nominal gains G0 (reading units per
    rad/s); StrapcalError naming `where` if the turns cannot determine it."""
    n_par = 18 if x.accel is not None else 9
    if 2 * len(x.turns) <= n_par:
        raise StrapcalError(
            where, "turns", f"{len(x.turns)} turns cannot determine {n_par} gyro parameters"
        )
    theta = np.concatenate([np.linalg.inv(G0).ravel(), np.zeros(n_par - 9)])
    # S grows with W (the noise is integrated through W): minimised together, the
    # weights would favour ever larger W. So S is held at each outer estimate and
    # the fit reweighted until θ stays put (iteratively reweighted least squares).
    for _ in range(10):
        Si = np.linalg.inv(_state(x, theta)[0][2])
        outer = theta
        theta = _minimise(x, theta, Si, where, iterations)
        J = _state(x, theta, full=False)[0][1]
        d = theta - outer
        if float(d @ (J.T @ Si @ J) @ d) < 1e-6:  # moved < 1e-3 σ
            break
    else:
        raise StrapcalError(where, "gyro triad", "the reweighted fit did not settle")
    (r, J, S, Fk, *_), _, cov_k = _state(x, theta)
    Si = np.linalg.inv(S)
    info = J.T @ Si @ J
    H = np.linalg.inv(info)
    # δθ = −H·JᵀS⁻¹·(F_k·δn̄ + …): θ's covariance with the rest's mean n̄
    return gyro_result(x, theta, H, -H @ J.T @ Si @ Fk @ cov_k, design_condition(info))


def gyro_result(
    x: GyroInputs, theta: np.ndarray, H: np.ndarray, cross: np.ndarray, condition: float
) -> GyroFit:
    """The fit at θ = [vec W, vec Sg] with covariance H and covariance `cross` (n_θ, 3)
    with the rest's mean n̄ (reading units): [k, Sg, G] and their joint covariance,
    first order (GUM 5.1.2); χ² with S at θ."""
    n_par = theta.shape[0]
    W, Sg = _split(theta)
    G = np.linalg.inv(W)
    (r, J, S, Fk, misfit, peak, _), k, cov_k = _state(x, theta)
    Si = np.linalg.inv(S)
    joint = np.zeros((3 + n_par, 3 + n_par))
    joint[:3, :3] = cov_k
    joint[3:, 3:] = H
    joint[3:, :3] = cross
    joint[:3, 3:] = cross.T
    # [k, vec Sg, vec G] = L·[n̄, vec W, vec Sg]: k = n̄ − Sg·a_rest, vec δG = −(G ⊗ Gᵀ)·vec δW
    L = np.zeros((21, 3 + n_par))
    L[:3, :3] = np.eye(3)
    L[12:, 3:12] = -1.0 * np.kron(G, G.T)
    if n_par > 9 and x.rest_accel is not None:
        L[:3, 12:] = -np.kron(np.eye(3), x.rest_accel)
        L[3:12, 12:] = np.eye(9)
    return GyroFit(
        k=k,
        G=G,
        Sg=Sg,
        cov=L @ joint @ L.T,
        misfit=misfit,
        chi2=float(r @ Si @ r),
        dof=2 * len(x.turns) - n_par,
        condition=condition,
        peak=peak,
        misfit_sigma=np.sqrt(np.diag(S).reshape(-1, 2).mean(axis=1)),
    )
