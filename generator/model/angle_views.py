"""The paper's (α_X, α_Z) of eq. (7) seen as the two misalignment angles about a
nominal axis (δ1, δ2 of strapcal.model.physical), with the first-order σ.

For a result that carries only the paper angles (the canonical method's), this gives
the view every other result uses: e = e(α_X, α_Z) (eq. 7), δ1 = atan2(e·p0, e·e0),
δ2 = atan2(e·q0, e·e0) with e0, p0 = ∂e/∂α_Z, q0 = ∂e/∂α_X / sin α_Z at the nominal.
"""

from __future__ import annotations

import numpy as np
from strapcal.model.physical import Nominal, axis_and_frame


def _basis(alpha_x: float, alpha_z: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """e (eq. 7), p = ∂e/∂α_Z and q = ∂e/∂α_X / sin α_Z, orthonormal."""
    cx, sx, cz, sz = np.cos(alpha_x), np.sin(alpha_x), np.cos(alpha_z), np.sin(alpha_z)
    e = axis_and_frame(alpha_x, alpha_z)[0]
    return e, np.array([-sz, -cz * cx, cz * sx]), np.array([0.0, sx, cx])


def deltas_from_paper(
    alpha_x: float,
    alpha_z: float,
    nominal: Nominal,
    sigma: tuple[float, float] | None = None,
) -> tuple[tuple[float, float], tuple[float, float] | None]:
    """(δ1, δ2) in rad of the axis at the paper angles (α_X, α_Z) about `nominal` =
    (α_X0, α_Z0), and with `sigma` = (σ_αX, σ_αZ) (rad, independent) their σ by the
    delta method (the 2×2 Jacobian, exact at the estimate)."""
    e, p, q = _basis(alpha_x, alpha_z)
    e0, p0, q0 = _basis(*nominal)
    c, s1, s2 = float(e @ e0), float(e @ p0), float(e @ q0)
    deltas = (float(np.arctan2(s1, c)), float(np.arctan2(s2, c)))
    if sigma is None:
        return deltas, None
    de = np.column_stack([np.sin(alpha_z) * q, p])  # ∂e/∂(α_X, α_Z), (3, 2)
    # d atan2(s, c) = (c·ds − s·dc) / (c² + s²)
    J = np.vstack(
        [(c * (p0 @ de) - s1 * (e0 @ de)) / (c * c + s1 * s1),
         (c * (q0 @ de) - s2 * (e0 @ de)) / (c * c + s2 * s2)]
    )  # fmt: skip
    var = (J**2) @ np.square(np.asarray(sigma, dtype=float))
    return deltas, (float(np.sqrt(var[0])), float(np.sqrt(var[1])))
