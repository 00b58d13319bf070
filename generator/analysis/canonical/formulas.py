"""The canonical (strict-formula) calibration's formulas, canonical.md.

Each position's readings are averaged; each parameter group follows from a few of
those means by closed formulas, in sequence: the gyro g-sensitivity uses the rate
test's K_ω (the paper's point: later formulas inherit earlier errors). Every
input difference (Δa_j, the Earth-rate term, the turning rate) is computed from the
kinematics at the positions' nominal angles, never written as a sign by hand.

The formula functions are written once, over plain arithmetic, so they take floats,
NumPy arrays (vectorised, e.g. Monte Carlo draws) or SymPy symbols
(`strapcal.analysis.canonical.errors` differentiates these very functions).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from types import SimpleNamespace
from typing import Any

import numpy as np
from strapcal.analysis.canonical.positions import FACES, CanonicalSubset
from strapcal.errors import StrapcalError
from strapcal.model.kinematics import gravity_level, orientation, spin_axis
from strapcal.service import Channel, Stand

K_ROW_NAMES: tuple[str, ...] = ("K1", "K_a_x", "K_a_y", "K_a_z", "K_w_x", "K_w_y", "K_w_z")
PHYSICAL_NAMES: tuple[str, ...] = ("mu", "beta", "tau", "rho", "epsilon", "alpha_x", "alpha_z")
STAND_NAMES: tuple[str, ...] = ("g", "earth_rate", "omega_c", "latitude", "chi")
NUMPY_LIB = SimpleNamespace(sqrt=np.sqrt, acos=np.arccos, atan2=np.arctan2, sin=np.sin, cos=np.cos)
_SINGULAR = 1e-6  # |sin α_Z| below this: α_X undefined (SPEC §3)


@dataclass(frozen=True)
class PairInputs:
    """A turning pair (+Ω_c, −Ω_c): labels, the face up, the body axis it measures, the
    difference of its mean body rates Δω̄ per unit χ·Ω_c (`spin`), per unit
    Ω_E·sin φ and Ω_E·cos φ (`earth_sin`, `earth_cos`; zero for equal start angles)."""

    plus: str
    minus: str
    face: str
    axis: int
    spin: np.ndarray
    earth_sin: np.ndarray
    earth_cos: np.ndarray


@dataclass(frozen=True)
class CanonicalInputs:
    """Heading-averaged nominal inputs of the static faces, per unit stand parameter:
    `a_unit` ā/g, `w_sin` ω̄/(Ω_E sin φ), `w_cos` ω̄/(Ω_E cos φ) (face → (3,));
    `labels` face → its four S labels; `pairs` the turning pairs."""

    a_unit: dict[str, np.ndarray]
    w_sin: dict[str, np.ndarray]
    w_cos: dict[str, np.ndarray]
    labels: dict[str, tuple[str, ...]]
    pairs: tuple[PairInputs, ...]


def canonical_inputs(
    stand: Stand, subset: CanonicalSubset, rates_used: Mapping[str, float] | None = None
) -> CanonicalInputs:
    """The nominal inputs of `subset` from the stand's kinematics (SPEC §2).

    `rates_used`: position name → the realised mean inner-axis rate, rad/s (e.g.
    from the logged table angle); positions not named use the commanded rate.
    """
    a_unit, w_sin, w_cos, labels = {}, {}, {}, {}
    for face in FACES:
        ps = subset.faces(face)
        psi = np.array([[p.source.psi_i, p.source.psi_m, p.source.psi_o] for p in ps])
        M = orientation(stand, psi[:, 0], psi[:, 1], psi[:, 2])
        a_unit[face] = (M @ gravity_level(stand)).mean(axis=0) / stand.g
        w_sin[face], w_cos[face] = M[:, :, 0].mean(axis=0), M[:, :, 2].mean(axis=0)
        labels[face] = tuple(p.label for p in ps)
    rates = dict(rates_used or {})
    pairs = []
    for plus, minus in subset.pairs():
        parts = [
            _turning_inputs(stand, p, rates.get(p.position, p.rate) / subset.omega_c)
            for p in (plus, minus)
        ]
        spin, e_sin, e_cos = (parts[0][k] - parts[1][k] for k in range(3))
        axis = int(np.argmax(np.abs(spin)))
        pairs.append(PairInputs(plus.label, minus.label, plus.face, axis, spin, e_sin, e_cos))
    return CanonicalInputs(a_unit, w_sin, w_cos, labels, tuple(pairs))


def _turning_inputs(stand: Stand, p: Any, ratio: float) -> tuple[np.ndarray, ...]:
    """Full-turn mean body rate of a turning position per unit χΩ_c, Ω_E sinφ, Ω_E cosφ:
    ω̄ = A e_k (e_kᵀ B R_G0 + s·χ·Ω_c) (kinematics.full_turn_average_inputs)."""
    src = p.source
    axis, B, e_k, sign = spin_axis(stand, src.psi_i, src.psi_m, src.psi_o)
    return (sign * ratio * axis, axis * (e_k @ B[:, 0]), axis * (e_k @ B[:, 2]))


def face_means(y: Mapping[str, Any], inp: CanonicalInputs) -> dict[str, Any]:
    """A(d) or S(d): the mean over the four headings of each face."""
    return {f: sum(y[label] for label in inp.labels[f]) / 4 for f in FACES}


def _delta_a(inp: CanonicalInputs, j: int, g: Any) -> Any:
    """Δa_j = a_j(face +j) − a_j(face −j) from the inputs (−2g in the paper's convention)."""
    ax = "xyz"[j]
    return g * (inp.a_unit["+" + ax][j] - inp.a_unit["-" + ax][j])


def accelerometer_row(
    y: Mapping[str, Any], s: Mapping[str, Any], inp: CanonicalInputs
) -> list[Any]:
    """K row [K1, K_a, K_ω] of an accelerometer channel from its S-label means `y`
    (reading units) and stand values `s` (STAND_NAMES, SI). K_ω is 0 by the canonical
    model (accelerometers insensitive to rate, as the paper assumes)."""
    A = face_means(y, inp)
    # K_a,j = [A(+j) − A(−j)] / Δa_j
    Ka = [(A["+" + ax] - A["-" + ax]) / _delta_a(inp, j, s["g"]) for j, ax in enumerate("xyz")]
    K1 = sum(A[f] for f in FACES) / 6  # the up/down sums cancel the input
    return [K1, *Ka, K1 * 0, K1 * 0, K1 * 0]


def gyro_row(
    y: Mapping[str, Any], s: Mapping[str, Any], inp: CanonicalInputs, lib: Any = NUMPY_LIB
) -> list[Any]:
    """K row of a gyro channel from its S- and D-label means `y` (reading units) and
    stand values `s` (SI), in the canonical sequence: rate test, bias, g-sensitivity."""
    sin_phi, cos_phi = lib.sin(s["latitude"]), lib.cos(s["latitude"])
    Kw = []
    for j in range(3):
        est = [
            (y[p.plus] - y[p.minus])  # K_ω,j = [D+ − D−]/(2χΩ_c)
            / (
                s["chi"] * s["omega_c"] * p.spin[j]
                + s["earth_rate"] * (sin_phi * p.earth_sin[j] + cos_phi * p.earth_cos[j])
            )
            for p in inp.pairs
            if p.axis == j
        ]
        if not est:
            raise StrapcalError("", "canonical subset", f"no turning pair measures axis {'xyz'[j]}")
        Kw.append(sum(est) / len(est))
    S = face_means(y, inp)
    K1 = sum(S[f] for f in FACES) / 6
    Ka = []
    for j, ax in enumerate("xyz"):
        # Earth rate seen by the up/down faces: Δω̄ = Ω_E·(sinφ·Δw_sin + cosφ·Δw_cos)
        dw = [
            s["earth_rate"]
            * (
                sin_phi * (inp.w_sin["+" + ax][k] - inp.w_sin["-" + ax][k])
                + cos_phi * (inp.w_cos["+" + ax][k] - inp.w_cos["-" + ax][k])
            )
            for k in range(3)
        ]
        earth = sum(Kw[k] * dw[k] for k in range(3))
        # K_a,j = [S(+j) − S(−j) − 2Ω_E sinφ K_ω,j] / Δa_j
        Ka.append((S["+" + ax] - S["-" + ax] - earth) / _delta_a(inp, j, s["g"]))
    return [K1, *Ka, *Kw]


def physical_view(
    K: Sequence[Any], kind: str, lib: Any = NUMPY_LIB, alpha_x_fixed: float | None = None
) -> dict[str, Any]:
    """The physical parameters of a K row (SPEC §3): β = 1/‖K_own‖ (SI per reading),
    e = β·K_own, μ = −β·K1 (SI), α_Z = acos e_x, α_X = atan2(e_z, −e_y) (rad), and for
    gyros (τ, ρ, ε) = −β·C·K_a (rad/s per m/s^2). `alpha_x_fixed` replaces α_X in the
    frame C where it is undefined (α_Z at 0 or π); τ, ρ, ε are 0 for accelerometers."""
    k1, ka, kw = K[0], list(K[1:4]), list(K[4:7])
    own = ka if kind == "accelerometer" else kw
    beta = 1 / lib.sqrt(own[0] ** 2 + own[1] ** 2 + own[2] ** 2)
    e = [beta * k for k in own]
    az = lib.acos(e[0])
    ax = lib.atan2(e[2], -e[1]) if alpha_x_fixed is None else alpha_x_fixed
    out = {"mu": -beta * k1, "beta": beta, "alpha_x": ax, "alpha_z": az}
    if kind == "accelerometer":
        return {**out, "tau": beta * 0, "rho": beta * 0, "epsilon": beta * 0}
    p = [-lib.sin(az), -lib.cos(az) * lib.cos(ax), lib.cos(az) * lib.sin(ax)]  # ∂e/∂α_Z
    q = [0, lib.sin(ax), lib.cos(ax)]
    c2 = [(-p[k] - q[k]) / np.sqrt(2.0) for k in range(3)]
    c3 = [(-p[k] + q[k]) / np.sqrt(2.0) for k in range(3)]
    dot = lambda u, v: u[0] * v[0] + u[1] * v[1] + u[2] * v[2]  # noqa: E731
    return {
        **out,
        "tau": -beta * dot(e, ka),
        "rho": -beta * dot(c2, ka),
        "epsilon": -beta * dot(c3, ka),
    }


def alpha_x_fallback(K: Sequence[float], kind: str, channel: Channel) -> float | None:
    """The nominal α_X where the estimated axis makes α_X undefined, else None."""
    own = np.asarray(K[1:4] if kind == "accelerometer" else K[4:7], dtype=float)
    e_x = own[0] / np.linalg.norm(own)
    return channel.alpha_x if np.sqrt(max(0.0, 1.0 - e_x**2)) < _SINGULAR else None


def stand_values(stand: Stand, subset: CanonicalSubset, chi: float = 1.0) -> dict[str, float]:
    """The nominal stand values the formulas use (SI): g, Ω_E, |Ω_c|, φ, χ."""
    return {
        "g": stand.g,
        "earth_rate": stand.earth_rate,
        "omega_c": subset.omega_c,
        "latitude": stand.latitude,
        "chi": chi,
    }
