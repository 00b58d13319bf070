"""The derivatives of the canonical formulas (strapcal.analysis.canonical.errors).

SymPy differentiates the very formulas of `strapcal.analysis.canonical.formulas` with
respect to the position means (H of eq. 16) and the nominal stand values, the
symbolic physical view with respect to the K row (J), and the position means' model
Ȳ_k(s) = K·R̄_k(s) (`strapcal.model.symbolic`) with respect to the stand parameters
(eq. 12). Each product is derived once and kept as NumPy source in the derivation
cache (strapcal.model.derived): the canonical inputs' numbers are arguments of the
cached functions (strapcal.analysis.canonical.symbolic_inputs), so a warm run never
imports SymPy.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from strapcal.analysis.canonical.formulas import (
    PHYSICAL_NAMES,
    STAND_NAMES,
    CanonicalInputs,
    accelerometer_row,
    gyro_row,
    physical_view,
)
from strapcal.analysis.canonical.positions import CanonicalPosition, CanonicalSubset
from strapcal.analysis.canonical.symbolic_inputs import flatten, rebuild
from strapcal.model.derived import cached_namespace, derivation_key
from strapcal.model.jacobian_cache import stand_parts
from strapcal.service import Stand

# The modules whose code decides what the cached products hold.
CANONICAL_CODE = (
    "analysis/canonical/formulas.py",
    "analysis/canonical/derivatives.py",
    "analysis/canonical/symbolic_inputs.py",
)


def _sympy_lib() -> object:
    """The functions the formulas call, as SymPy's (formulas.NUMPY_LIB's twin)."""
    from types import SimpleNamespace

    import sympy as sp

    return SimpleNamespace(sqrt=sp.sqrt, acos=sp.acos, atan2=sp.atan2, sin=sp.sin, cos=sp.cos)


@dataclass(frozen=True)
class CanonicalFormulas:
    """The strict formulas of one channel kind, as NumPy functions.

    `labels` the means' order; `k_row(y, s)` (7, 1), `dk_dy(y, s)` (7, n) — H of eq. 16
    (constant: the formulas are linear in the means), `dk_ds(y, s)` (7, 5) the explicit
    dependence on the nominal STAND_NAMES values. y (n,) reading units, s (5,) SI.
    """

    kind: str
    labels: tuple[str, ...]
    k_row: Callable[..., np.ndarray]
    dk_dy: Callable[..., np.ndarray]
    dk_ds: Callable[..., np.ndarray]


def _formulas_source(kind: str, labels: tuple[str, ...], inp: CanonicalInputs, n_c: int) -> str:
    """K(y, s, c), ∂K/∂y and ∂K/∂s of one kind, c the inputs' numbers (`flatten`)."""
    import sympy as sp
    from strapcal.model.numpy_source import function_source, module_source

    y = sp.symbols(f"y_0:{len(labels)}", real=True)
    s = sp.symbols(" ".join(STAND_NAMES), real=True)
    c = sp.symbols(f"c_0:{n_c}", real=True)
    sym = rebuild(inp, iter(c))
    ys, ss = dict(zip(labels, y)), dict(zip(STAND_NAMES, s))
    K = sp.Matrix(
        accelerometer_row(ys, ss, sym)
        if kind == "accelerometer"
        else gyro_row(ys, ss, sym, _sympy_lib())
    )
    params = [list(y), list(s), list(c)]
    return module_source(
        f"canonical {kind} formulas",
        [
            function_source("k_row", params, K),
            function_source("dk_dy", params, K.jacobian(y)),
            function_source("dk_ds", params, K.jacobian(s)),
        ],
    )


def canonical_formulas(
    kind: str, subset: CanonicalSubset, inp: CanonicalInputs
) -> CanonicalFormulas:
    """The formulas of `strapcal.analysis.canonical.formulas` for `kind`, differentiated
    (derived once per structure of the subset, then from the cache)."""
    positions = subset.static if kind == "accelerometer" else (*subset.static, *subset.dynamic)
    labels = tuple(p.label for p in positions)
    structure, numbers = flatten(inp)
    key = derivation_key("canon", (kind, repr(labels), structure), CANONICAL_CODE)
    ns = cached_namespace(
        "canon",
        key,
        lambda: _formulas_source(kind, labels, inp, len(numbers)),
        required=("k_row", "dk_dy", "dk_ds"),
    )
    c = np.array(numbers, dtype=float)

    def bind(name: str) -> Callable[..., np.ndarray]:
        return lambda y, s: ns[name](y, s, c)

    return CanonicalFormulas(kind, labels, bind("k_row"), bind("dk_dy"), bind("dk_ds"))


def _view_source(kind: str, fixed: bool) -> str:
    """J(k[, α_X fixed]) of the canonical physical view (formulas.physical_view)."""
    import sympy as sp
    from strapcal.model.numpy_source import function_source, module_source

    k = sp.symbols("k0:7", real=True)
    ax = sp.Symbol("alpha_x_fixed", real=True) if fixed else None
    view = physical_view(list(k), kind, _sympy_lib(), ax)
    P = sp.Matrix([sp.sympify(view[name]) for name in PHYSICAL_NAMES])
    params = [list(k), ax] if fixed else [list(k)]
    return module_source(
        f"canonical {kind} view", [function_source("jacobian", params, P.jacobian(k))]
    )


@lru_cache(maxsize=8)
def physical_jacobian(kind: str, alpha_x_fixed: float | None) -> Callable[..., np.ndarray]:
    """J = ∂(PHYSICAL_NAMES)/∂(K row) (7, 7), a function of the 7 K values."""
    fixed = alpha_x_fixed is not None
    key = derivation_key("cview", (kind, repr(fixed)), CANONICAL_CODE)
    ns = cached_namespace("cview", key, lambda: _view_source(kind, fixed), required=("jacobian",))
    f = ns["jacobian"]
    return (lambda K: f(K, alpha_x_fixed)) if fixed else f


def _inputs_source(stand: Stand) -> str:
    """∂R̄/∂s (7, 8) of a static and a turning position, over STAND_SYMBOLS."""
    from strapcal.model import symbolic
    from strapcal.model.numpy_source import function_source, module_source

    functions = []
    for name, view in (("instant", "instant"), ("full_turn", "full-turn")):
        R = symbolic.input_vector(stand, view)
        if view == "instant":
            R = R.subs(symbolic.Omega_c, 0)  # a static position does not turn
        syms = list(symbolic.STAND_SYMBOLS)
        functions.append(function_source(name, syms, R.jacobian(syms)))
    return module_source("mean inputs' stand sensitivities", functions)


@lru_cache(maxsize=8)
def input_jacobians(stand: Stand) -> dict[str, Callable[..., np.ndarray]]:
    """∂R̄/∂s (7, 8) of a static and a turning position's mean input, over STAND_SYMBOLS."""
    key = derivation_key(
        "rbar",
        stand_parts(stand),
        ("model/symbolic.py", *CANONICAL_CODE),
    )
    ns = cached_namespace(
        "rbar", key, lambda: _inputs_source(stand), required=("instant", "full_turn")
    )
    return {"instant": ns["instant"], "full-turn": ns["full_turn"]}


def mean_sensitivities(
    stand: Stand,
    positions: tuple[CanonicalPosition, ...],
    K: np.ndarray,
    rates: Mapping[str, float],
    chi: float = 1.0,
) -> np.ndarray:
    """∂Ȳ_k/∂s for each position (n, 8) in reading units per SI stand unit (STAND_PARAMETERS),
    the Ω_c column per unit *relative* rate error (the service file's accuracy)."""
    jac = input_jacobians(stand)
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
