"""The physical-parameter view of a fitted linear K row, with its covariance.

For a row N = K1 + K_a·a + K_ω·ω: β = 1/‖K_u‖ (u = a for accelerometers, ω for
gyros), e = β·K_u, μ = −β·K1, and the axis as two small misalignment angles about
the channel's nominal axis e0 (IEEE Std 952/1293 style, `symbolic.nominal_view`):
δ1 towards p0 = ∂e/∂α_Z, δ2 towards q0 = ∂e/∂α_X / sin α_Z, defined for every
nominal direction (body x included). The cross terms −β·C0·K_other are in the
fixed frame C0 = [e0; (−p0−q0)/√2; (−p0+q0)/√2] of eq. (8) at the nominal: a gyro's
τ, ρ, ε ((rad/s)/(m/s^2)) and an accelerometer's rate cross-sensitivity
rate_cross_1..3 ((m/s^2)/(rad/s), e·a = μ + β·n + c·C0·ω). Everything stays in the
user's body frame: only the angles are measured about the nominal.

The paper's (α_X, α_Z) of eq. (7), α_Z = acos(e_x), α_X = atan2(e_z, −e_y), stay
available as a second view (`paper_angles`) where they are defined (not at α_Z = 0
or 180°). σ by the delta method, Cov_p = J·Cov_K·Jᵀ, J the exact derivative of the
view (SymPy-derived once, then from the derivation cache: strapcal.model.view_source).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from functools import cache

import numpy as np
from strapcal.errors import StrapcalError

NAMES: dict[str, tuple[str, ...]] = {
    "gyro": ("mu", "beta", "delta_1", "delta_2", "tau", "rho", "epsilon"),
    "accelerometer": (
        "mu",
        "beta",
        "delta_1",
        "delta_2",
        "rate_cross_1",
        "rate_cross_2",
        "rate_cross_3",
    ),
}
PAPER_ANGLES: tuple[str, str] = ("alpha_x", "alpha_z")
Nominal = tuple[float, float]  # the nominal (α_X0, α_Z0) of a channel, rad
_MIN_SIN_ALPHA_Z = 1e-6


@dataclass(frozen=True)
class PhysicalView:
    """Physical parameters of one channel (SI), in the order of `names`.

    μ in m/s^2 or rad/s, β in SI per reading unit, δ1 and δ2 in rad, cross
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
    functions of the 7 K entries, then the nominal α_X0, α_Z0."""
    from strapcal.model.view_source import view_functions

    return view_functions(kind, NAMES[kind], view="nominal")


@cache
def _paper_functions(kind: str) -> tuple[Callable[..., object], Callable[..., object]]:
    """The paper angles (α_X, α_Z) of eq. (7) and their Jacobian (2, 7), as NumPy
    functions of the 7 K entries."""
    from strapcal.model.view_source import view_functions

    return view_functions(kind, PAPER_ANGLES, view="paper")


def _where(channel: str) -> str:
    return f"channel {channel}" if channel else "K row"


def _validate(kind: str, k: np.ndarray, channel: str, nominal: Nominal) -> None:
    if k.shape != (7,) or not np.all(np.isfinite(k)):
        raise StrapcalError("", _where(channel), "the linear K row needs 7 finite numbers")
    ku = k[1:4] if kind == "accelerometer" else k[4:7]
    norm = float(np.linalg.norm(ku))
    if norm == 0.0:
        raise StrapcalError(
            "", _where(channel), "the row has no sensitivity to its input (‖K‖ = 0)"
        )
    if len(nominal) != 2 or not all(np.isfinite(nominal)):
        raise StrapcalError("", _where(channel), "the nominal axis needs two finite angles")
    e0 = axis_and_frame(*nominal)[0]
    if float(ku @ e0) <= 0.0:
        # Beyond 90° from the nominal the misalignment angles would wrap: a sign or
        # axis error in the service file, not a misalignment.
        raise StrapcalError(
            "",
            _where(channel),
            "the fitted sensitive axis is more than 90° from the nominal axis "
            "(check the sign of the scale and the nominal alpha-x / alpha-z)",
        )


def physical_view(
    kind: str,
    k_linear: np.ndarray,
    cov: np.ndarray | None = None,
    *,
    nominal: Nominal,
    channel: str = "",
) -> PhysicalView:
    """The physical view of a linear K row [K1, K_a(3), K_ω(3)] (reading units per SI)
    about the nominal axis `nominal` = (α_X0, α_Z0) in rad.

    `cov` (7, 7) is the covariance of the row; the parameters' covariance is
    J·cov·Jᵀ (delta method). `channel` names the channel in error messages.
    """
    _check_kind(kind)
    k = np.asarray(k_linear, dtype=float).reshape(-1)
    _validate(kind, k, channel, nominal)
    f_val, f_jac = _view_functions(kind)
    values = np.asarray(f_val(*k, *nominal), dtype=float).reshape(-1)
    if cov is None:
        return PhysicalView(kind, NAMES[kind], tuple(float(v) for v in values))
    C_k = np.asarray(cov, dtype=float)
    if C_k.shape != (7, 7):
        raise StrapcalError("", _where(channel), f"the K covariance must be 7×7, got {C_k.shape}")
    Jm = np.asarray(f_jac(*k, *nominal), dtype=float)
    C_p = Jm @ C_k @ Jm.T
    sig = np.sqrt(np.clip(np.diag(C_p), 0.0, None))
    return PhysicalView(
        kind, NAMES[kind], tuple(float(v) for v in values), tuple(float(s) for s in sig), C_p
    )


def physical_values(kind: str, K: np.ndarray, nominal: Nominal) -> np.ndarray:
    """The view of many rows at once, (n, 7) → (n, 7), no checks (for Monte Carlo)."""
    _check_kind(kind)
    rows = np.atleast_2d(np.asarray(K, dtype=float))
    out = np.asarray(_view_functions(kind)[0](*rows.T, *nominal), dtype=float)
    return out.reshape(7, rows.shape[0]).T


def paper_view_defined(nominal: Nominal) -> bool:
    """Whether the paper's (α_X, α_Z) describe a channel of this nominal axis: not
    along body ±x (sin α_Z0 ≥ 1e-6), where α_X is undefined or ill-conditioned."""
    return abs(float(np.sin(nominal[1]))) >= _MIN_SIN_ALPHA_Z


def paper_angles(
    kind: str, k_linear: np.ndarray, cov: np.ndarray | None = None
) -> tuple[tuple[float, float], tuple[float, float] | None] | None:
    """The paper's (α_X, α_Z) of eq. (7) of a linear K row, rad, and their σ (delta
    method) with a covariance; None where they are undefined (the axis within
    1e-6 rad of body ±x, α_Z = 0 or 180°). α_X comes back in (−π, π]."""
    _check_kind(kind)
    k = np.asarray(k_linear, dtype=float).reshape(-1)
    ku = k[1:4] if kind == "accelerometer" else k[4:7]
    norm = float(np.linalg.norm(ku))
    if norm == 0.0 or np.hypot(ku[1], ku[2]) / norm < _MIN_SIN_ALPHA_Z:
        return None
    f_val, f_jac = _paper_functions(kind)
    ax, az = (float(v) for v in np.asarray(f_val(*k), dtype=float).reshape(-1))
    if cov is None:
        return (ax, az), None
    Jm = np.asarray(f_jac(*k), dtype=float)
    var = np.clip(np.diag(Jm @ np.asarray(cov, dtype=float) @ Jm.T), 0.0, None)
    return (ax, az), (float(np.sqrt(var[0])), float(np.sqrt(var[1])))


def angle_deviation(value: float, nominal: float) -> float:
    """value − nominal wrapped to (−π, π], rad: α_X comes back in (−π, π]
    (atan2), so compare it with a nominal such as 240° through this."""
    return float((value - nominal + np.pi) % (2.0 * np.pi) - np.pi)


def paper_jacobian(kind: str, k_linear: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The paper's (α_X, α_Z) (2,) of a linear K row and ∂(α_X, α_Z)/∂K (2, 7), rad;
    the caller checks `paper_view_defined` first."""
    _check_kind(kind)
    k = np.asarray(k_linear, dtype=float).reshape(-1)
    f_val, f_jac = _paper_functions(kind)
    return (
        np.asarray(f_val(*k), dtype=float).reshape(-1),
        np.asarray(f_jac(*k), dtype=float).reshape(2, 7),
    )


def view_jacobian(kind: str, k_linear: np.ndarray, nominal: Nominal) -> np.ndarray:
    """J = ∂(physical parameters)/∂(K row), (7, 7), rows in NAMES[kind] order."""
    _check_kind(kind)
    k = np.asarray(k_linear, dtype=float).reshape(-1)
    _validate(kind, k, "", nominal)
    return np.asarray(_view_functions(kind)[1](*k, *nominal), dtype=float)


def axis_and_frame(alpha_x: float, alpha_z: float) -> tuple[np.ndarray, np.ndarray]:
    """e (eq. 7) and C = [e; (−p−q)/√2; (−p+q)/√2] (eq. 8 corrected), NumPy."""
    cx, sx, cz, sz = np.cos(alpha_x), np.sin(alpha_x), np.cos(alpha_z), np.sin(alpha_z)
    e = np.array([cz, -sz * cx, sz * sx])
    p = np.array([-sz, -cz * cx, cz * sx])
    q = np.array([0.0, sx, cx])
    return e, np.vstack([e, (-p - q) / np.sqrt(2.0), (-p + q) / np.sqrt(2.0)])


def k_row_from_physical(
    kind: str, params: Mapping[str, float] | PhysicalView, nominal: Nominal | None = None
) -> np.ndarray:
    """The linear K row (7,) of physical parameters (eq. 9, derived): reading units per SI.

    `params` has mu, beta, optionally the cross terms (NAMES[kind][4:], default 0)
    and either delta_1, delta_2 about `nominal` = (α_X0, α_Z0) (the cross terms
    then in the nominal frame C0, the inverse of `physical_view`) or the paper's
    alpha_x, alpha_z (the cross terms in the frame C of eq. 8 at those angles).
    """
    _check_kind(kind)
    p = params.as_dict() if isinstance(params, PhysicalView) else dict(params)
    beta = float(p["beta"])
    if not np.isfinite(beta) or beta == 0.0:
        raise StrapcalError("", "physical parameters", f"β must be finite and non-zero, got {beta}")
    if "delta_1" in p:
        if nominal is None:
            raise StrapcalError("", "physical parameters", "delta_1, delta_2 need a nominal axis")
        e0, C = axis_and_frame(*nominal)
        p0 = np.array([-np.sin(nominal[1]), -np.cos(nominal[1]) * np.cos(nominal[0]),
                       np.cos(nominal[1]) * np.sin(nominal[0])])  # fmt: skip
        q0 = np.array([0.0, np.sin(nominal[0]), np.cos(nominal[0])])
        e = e0 + np.tan(float(p["delta_1"])) * p0 + np.tan(float(p.get("delta_2", 0.0))) * q0
        e = e / np.linalg.norm(e)  # δ = atan2(e·p0, e·e0) inverted
    else:
        e, C = axis_and_frame(float(p["alpha_x"]), float(p["alpha_z"]))
    cross = np.array([float(p.get(n, 0.0)) for n in NAMES[kind][4:7]])
    k_u, k_other = e / beta, -(C.T @ cross) / beta
    k_a, k_w = (k_u, k_other) if kind == "accelerometer" else (k_other, k_u)
    return np.concatenate([[-float(p["mu"]) / beta], k_a, k_w])
