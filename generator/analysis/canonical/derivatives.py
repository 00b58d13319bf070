"""The derivatives of the canonical formulas (strapcal.analysis.canonical.errors).

SymPy differentiates the very formulas of `strapcal.analysis.canonical.formulas` with
respect to the position means (H of eq. 16) and the nominal stand values, the
symbolic physical view with respect to the K row (J), and the position means' model
Ȳ_k(s) = K·R̄_k(s) (`strapcal.model.symbolic`) with respect to the stand parameters
(eq. 12); all are lambdified to NumPy.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from functools import lru_cache
from types import SimpleNamespace

import numpy as np
import sympy as sp
from strapcal.analysis.canonical.formulas import (
    PHYSICAL_NAMES,
    STAND_NAMES,
    CanonicalInputs,
    accelerometer_row,
    gyro_row,
    physical_view,
)
from strapcal.analysis.canonical.positions import CanonicalPosition, CanonicalSubset
from strapcal.model import symbolic
from strapcal.service import Stand

SYMPY_LIB = SimpleNamespace(sqrt=sp.sqrt, acos=sp.acos, atan2=sp.atan2, sin=sp.sin, cos=sp.cos)


@dataclass(frozen=True)
class CanonicalFormulas:
    """The strict formulas of one channel kind, lambdified.

    `labels` the means' order; `k_row(y, s)` (7,), `dk_dy(y, s)` (7, n) — H of eq. 16
    (constant: the formulas are linear in the means), `dk_ds(y, s)` (7, 5) the explicit
    dependence on the nominal STAND_NAMES values. y (n,) reading units, s (5,) SI.
    """

    kind: str
    labels: tuple[str, ...]
    k_row: Callable[..., np.ndarray]
    dk_dy: Callable[..., np.ndarray]
    dk_ds: Callable[..., np.ndarray]


def canonical_formulas(
    kind: str, subset: CanonicalSubset, inp: CanonicalInputs
) -> CanonicalFormulas:
    """Build f symbolically from `strapcal.analysis.canonical.formulas` and differentiate it."""
    positions = subset.static if kind == "accelerometer" else (*subset.static, *subset.dynamic)
    labels = tuple(p.label for p in positions)
    y = sp.symbols(" ".join(f"Y_{label}" for label in labels), real=True)
    s = sp.symbols(" ".join(STAND_NAMES), real=True)
    ys, ss = dict(zip(labels, y)), dict(zip(STAND_NAMES, s))
    K = sp.Matrix(
        accelerometer_row(ys, ss, inp)
        if kind == "accelerometer"
        else gyro_row(ys, ss, inp, SYMPY_LIB)
    )
    args = [list(y), list(s)]
    lam = lambda e: sp.lambdify(args, e, modules="numpy", cse=True)  # noqa: E731
    return CanonicalFormulas(kind, labels, lam(K), lam(K.jacobian(y)), lam(K.jacobian(s)))


_K = sp.symbols("k0:7", real=True)


@lru_cache(maxsize=8)
def physical_jacobian(kind: str, alpha_x_fixed: float | None) -> Callable[..., np.ndarray]:
    """J = ∂(PHYSICAL_NAMES)/∂(K row), lambdified over the 7 K values."""
    view = physical_view(list(_K), kind, SYMPY_LIB, alpha_x_fixed)
    P = sp.Matrix([sp.sympify(view[name]) for name in PHYSICAL_NAMES])
    return sp.lambdify([list(_K)], P.jacobian(_K), modules="numpy", cse=True)


@lru_cache(maxsize=8)
def _input_jacobians(stand: Stand) -> dict[str, Callable[..., np.ndarray]]:
    """∂R̄/∂s (7, 8) of a static and a turning position's mean input, over STAND_SYMBOLS."""
    out = {}
    for view in ("instant", "full-turn"):
        R = symbolic.input_vector(stand, view)
        if view == "instant":
            R = R.subs(symbolic.Omega_c, 0)  # a static position does not turn
        out[view] = sp.lambdify(
            list(symbolic.STAND_SYMBOLS),
            R.jacobian(list(symbolic.STAND_SYMBOLS)),
            modules="numpy",
            cse=True,
        )
    return out


def mean_sensitivities(
    stand: Stand,
    positions: tuple[CanonicalPosition, ...],
    K: np.ndarray,
    rates: Mapping[str, float],
    chi: float = 1.0,
) -> np.ndarray:
    """∂Ȳ_k/∂s for each position (n, 8) in reading units per SI stand unit (STAND_PARAMETERS),
    the Ω_c column per unit *relative* rate error (the service file's accuracy)."""
    jac = _input_jacobians(stand)
    G = np.zeros((len(positions), 8))
    for n, p in enumerate(positions):
        src = p.source
        w = 0.0 if src.kind == "static" else rates.get(p.position, p.rate)
        view = "instant" if src.kind == "static" else "full-turn"
        dR = np.asarray(
            jac[view](
                stand.g, stand.earth_rate, w, stand.latitude, src.psi_i, src.psi_m, src.psi_o, chi
            ),
            dtype=float,
        )
        G[n] = K @ dR
        G[n, 2] *= w
    return G
