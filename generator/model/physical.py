"""The physical-parameter view of a fitted linear K row, with its covariance.

SPEC §3 and canonical.md: for a row N = K1 + K_a·a + K_ω·ω,
β = 1/‖K_u‖ (u = a for accelerometers, ω for gyros), e = β·K_u, μ = −β·K1,
α_Z = acos(e_x), α_X = atan2(e_z, −e_y), and the cross terms −β·C·K_other in
the frame C = [e; (−p−q)/√2; (−p+q)/√2] of eq. (8): a gyro's τ, ρ, ε
((rad/s)/(m/s^2)) and an accelerometer's rate cross-sensitivity
rate_cross_1..3 ((m/s^2)/(rad/s), same sign convention: e·a = μ + β·n + c·C·ω).
σ by the delta method, Cov_p = J·Cov_K·Jᵀ, J the exact derivative of the view
(SymPy-derived once, kept in the derivation cache: strapcal.model.view_source).

The view is singular at α_Z = 0 or 180° (α_X undefined): refused there.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from functools import cache

import numpy as np
from strapcal.errors import StrapcalError

NAMES: dict[str, tuple[str, ...]] = {
    "gyro": ("mu", "beta", "alpha_x", "alpha_z", "tau", "rho", "epsilon"),
    "accelerometer": (
        "mu",
        "beta",
        "alpha_x",
        "alpha_z",
        "rate_cross_1",
        "rate_cross_2",
        "rate_cross_3",
    ),
}
_MIN_SIN_ALPHA_Z = 1e-6


@dataclass(frozen=True)
class PhysicalView:
    """Physical parameters of one channel (SI), in the order of `names`.

    μ in m/s^2 or rad/s, β in SI per reading unit, α_X and α_Z in rad, cross
    terms as in the module docstring. `sigmas` and `cov` are None without a K
    covariance.
    """

    kind: str
    names: tuple[str, ...]
    values: tuple[float, ...]
    sigmas: tuple[float, ...] | None = None
    cov: np.ndarray | None = field(default=None, compare=False, repr=False)

    def __getitem__(self, name: str) -> float:
        return self.values[self.names.index(name)]

    def sigma(self, name: str) -> float | None:
        """1σ of parameter `name` (delta method), None without a covariance."""
        return None if self.sigmas is None else self.sigmas[self.names.index(name)]

    def as_dict(self) -> dict[str, float]:
        """{name: value}."""
        return dict(zip(self.names, self.values))

    @property
    def cross(self) -> tuple[float, float, float]:
        """The three cross terms (τ, ρ, ε or rate_cross_1..3)."""
        return tuple(self.values[4:7])  # type: ignore[return-value]


def _check_kind(kind: str) -> None:
    if kind not in NAMES:
        raise StrapcalError(
            "", f"channel kind {kind!r}", "a physical view exists for accelerometer and gyro rows"
        )


@cache
def _view_functions(kind: str) -> tuple[Callable[..., object], Callable[..., object]]:
    """The view's values and their Jacobian with respect to the K row, as NumPy
    functions (SymPy-derived once, then from the derivation cache)."""
    from strapcal.model.view_source import view_functions

    return view_functions(kind, NAMES[kind])


def _validate(kind: str, k: np.ndarray, channel: str) -> None:
    where = f"channel {channel}" if channel else "K row"
    if k.shape != (7,) or not np.all(np.isfinite(k)):
        raise StrapcalError("", where, "the linear K row needs 7 finite numbers")
    ku = k[1:4] if kind == "accelerometer" else k[4:7]
    norm = float(np.linalg.norm(ku))
    if norm == 0.0:
        raise StrapcalError("", where, "the row has no sensitivity to its input (‖K‖ = 0)")
    if np.hypot(ku[1], ku[2]) / norm < _MIN_SIN_ALPHA_Z:
        raise StrapcalError(
            "",
            where,
            "the axis is along x (α_Z = 0 or 180°): α_X is "
            "undefined in the parameterisation of eq. (7)",
        )


def physical_view(
    kind: str, k_linear: np.ndarray, cov: np.ndarray | None = None, *, channel: str = ""
) -> PhysicalView:
    """The physical view of a linear K row [K1, K_a(3), K_ω(3)] (reading units per SI).

    `cov` (7, 7) is the covariance of the row; the parameters' covariance is
    J·cov·Jᵀ (delta method). `channel` names the channel in error messages.
    """
    _check_kind(kind)
    k = np.asarray(k_linear, dtype=float).reshape(-1)
    _validate(kind, k, channel)
    f_val, f_jac = _view_functions(kind)
    values = np.asarray(f_val(*k), dtype=float).reshape(-1)
    if cov is None:
        return PhysicalView(kind, NAMES[kind], tuple(float(v) for v in values))
    C_k = np.asarray(cov, dtype=float)
    if C_k.shape != (7, 7):
        raise StrapcalError(
            "",
            f"channel {channel}" if channel else "K row",
            f"the K covariance must be 7×7, got {C_k.shape}",
        )
    Jm = np.asarray(f_jac(*k), dtype=float)
    C_p = Jm @ C_k @ Jm.T
    sig = np.sqrt(np.clip(np.diag(C_p), 0.0, None))
    return PhysicalView(
        kind, NAMES[kind], tuple(float(v) for v in values), tuple(float(s) for s in sig), C_p
    )


def physical_values(kind: str, K: np.ndarray) -> np.ndarray:
    """The view of many rows at once, (n, 7) → (n, 7), no checks (for Monte Carlo)."""
    _check_kind(kind)
    rows = np.atleast_2d(np.asarray(K, dtype=float))
    out = np.asarray(_view_functions(kind)[0](*rows.T), dtype=float)
    return out.reshape(7, rows.shape[0]).T


def angle_deviation(value: float, nominal: float) -> float:
    """value − nominal wrapped to (−π, π], rad: α_X comes back in (−π, π]
    (atan2), so compare it with a nominal such as 240° through this."""
    return float((value - nominal + np.pi) % (2.0 * np.pi) - np.pi)


def view_jacobian(kind: str, k_linear: np.ndarray) -> np.ndarray:
    """J = ∂(physical parameters)/∂(K row), (7, 7), rows in NAMES[kind] order."""
    _check_kind(kind)
    k = np.asarray(k_linear, dtype=float).reshape(-1)
    _validate(kind, k, "")
    return np.asarray(_view_functions(kind)[1](*k), dtype=float)


def axis_and_frame(alpha_x: float, alpha_z: float) -> tuple[np.ndarray, np.ndarray]:
    """e (eq. 7) and C = [e; (−p−q)/√2; (−p+q)/√2] (eq. 8 corrected), NumPy."""
    cx, sx, cz, sz = np.cos(alpha_x), np.sin(alpha_x), np.cos(alpha_z), np.sin(alpha_z)
    e = np.array([cz, -sz * cx, sz * sx])
    p = np.array([-sz, -cz * cx, cz * sx])
    q = np.array([0.0, sx, cx])
    return e, np.vstack([e, (-p - q) / np.sqrt(2.0), (-p + q) / np.sqrt(2.0)])


def k_row_from_physical(kind: str, params: Mapping[str, float] | PhysicalView) -> np.ndarray:
    """The linear K row (7,) of physical parameters (eq. 9, derived): reading units per SI.

    `params` has mu, beta, alpha_x, alpha_z and optionally the cross terms
    (NAMES[kind][4:], default 0).
    """
    _check_kind(kind)
    p = params.as_dict() if isinstance(params, PhysicalView) else dict(params)
    beta = float(p["beta"])
    if not np.isfinite(beta) or beta == 0.0:
        raise StrapcalError("", "physical parameters", f"β must be finite and non-zero, got {beta}")
    e, C = axis_and_frame(float(p["alpha_x"]), float(p["alpha_z"]))
    cross = np.array([float(p.get(n, 0.0)) for n in NAMES[kind][4:7]])
    k_u, k_other = e / beta, -(C.T @ cross) / beta
    k_a, k_w = (k_u, k_other) if kind == "accelerometer" else (k_other, k_u)
    return np.concatenate([[-float(p["mu"]) / beta], k_a, k_w])
