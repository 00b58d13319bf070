"""The measurement model, symbolically (SymPy): eq. (2)–(9) of the paper, SPEC §2–3.

Everything here is derived from the definitions, never typed in from the
paper's printed formulas (those carry misprints; tests/test_symbolic_paper.py
shows which). Two views of a position (the paper's k_c of eq. 4):

* "instant" (k_c = 0): M at the given inner angle ψI, body rate
  M·R_G0 + s·χ·Ω_c·A·e_k — exact for a static position (Ω_c = 0) and for a
  turning position's sample at a known ψI(t);
* "full-turn" (k_c = 1): the average over whole revolutions of the inner axis,
  where the horizontal Earth rate averages out.

The channel reading n (LSB or tick ratio) of eq. (6):
accelerometer n = (e·a − μ − [τ,ρ,ε]·C·ω)/β (τ,ρ,ε here: its rate
cross-sensitivity, nominally 0; the paper's model has none),
gyro n = (e·ω − μ − [τ,ρ,ε]·C·a)/β, with C = [e; (−p−q)/√2; (−p+q)/√2] (eq. 8).
"""

from __future__ import annotations

from collections.abc import Sequence

import sympy as sp
from strapcal.service import AxisRotation, Stand
from strapcal.service.features import INPUTS, Feature

# Stand parameters (eq. 12) and channel parameters (eq. 13), in that order.
g, Omega_E, Omega_c, phi = sp.symbols("g Omega_E Omega_c phi", real=True)
psi_I, psi_M, psi_O, chi = sp.symbols("psi_I psi_M psi_O chi", real=True)
mu, beta, tau, rho, epsilon = sp.symbols("mu beta tau rho epsilon", real=True)
alpha_X, alpha_Z = sp.symbols("alpha_X alpha_Z", real=True)
STAND_SYMBOLS: tuple[sp.Symbol, ...] = (g, Omega_E, Omega_c, phi, psi_I, psi_M, psi_O, chi)
CHANNEL_SYMBOLS: tuple[sp.Symbol, ...] = (mu, beta, tau, rho, epsilon, alpha_X, alpha_Z)

# The inputs of R (features.INPUTS), and the linear K row's symbols.
INPUT_SYMBOLS: tuple[sp.Symbol, ...] = tuple(sp.Symbol(n, real=True) for n in INPUTS)
K_SYMBOLS: tuple[sp.Symbol, ...] = sp.symbols("K_1 K_ax K_ay K_az K_wx K_wy K_wz", real=True)

VIEWS = ("instant", "full-turn")
KINDS = ("accelerometer", "gyro")
_PSI = {"I": psi_I, "M": psi_M, "O": psi_O}


def elementary(axis: int, angle: sp.Expr) -> sp.Matrix:
    """Passive elementary rotation R1, R2 or R3 by `angle` (SPEC §2)."""
    c, s = sp.cos(angle), sp.sin(angle)
    i = axis - 1
    j, k = (i + 1) % 3, (i + 2) % 3
    out = sp.zeros(3, 3)
    out[i, i] = 1
    out[j, j] = c
    out[k, k] = c
    out[j, k] = s
    out[k, j] = -s
    return out


def orientation(sequence: Sequence[AxisRotation]) -> sp.Matrix:
    """M(ψI, ψM, ψO) = R(seq[0])·R(seq[1])·R(seq[2]) (eq. 2), L → body."""
    M = sp.eye(3)
    for rot in sequence:
        M = M * elementary(rot.axis, rot.sign * _PSI[rot.angle])
    return M


def _split(sequence: Sequence[AxisRotation]) -> tuple[sp.Matrix, sp.Matrix, int, int]:
    """M = A·R_k(s·ψI)·B: returns (A, B, k, s). Exactly one I rotation required."""
    where = [n for n, rot in enumerate(sequence) if rot.angle == "I"]
    if len(where) != 1:
        raise ValueError("a turning position needs exactly one inner-axis (I) rotation")
    n = where[0]
    return (
        orientation(sequence[:n]),
        orientation(sequence[n + 1 :]),
        sequence[n].axis - 1,
        sequence[n].sign,
    )


def level_vectors(stand: Stand) -> tuple[sp.Matrix, sp.Matrix]:
    """R_A0 (gravity, or specific force) and R_G0 = Ω_E·[sin φ, 0, cos φ] in L (eq. 2)."""
    sign = -1 if stand.gravity_convention == "gravity" else 1
    return sp.Matrix([sign * g, 0, 0]), Omega_E * sp.Matrix([sp.sin(phi), 0, sp.cos(phi)])


def inputs(stand: Stand, view: str) -> tuple[sp.Matrix, sp.Matrix]:
    """Symbolic accelerometric input a and body rate ω of a position (eq. 2, 4).

    a includes the centripetal term ∓ω×(ω×r) of the stand's lever arm (sign of
    the convention, see strapcal.model.kinematics); r enters as numbers.
    """
    RA0, RG0 = level_vectors(stand)
    if view == "instant":
        M = orientation(stand.sequence)
        a, w = M * RA0, M * RG0
        if any(rot.angle == "I" for rot in stand.sequence):
            A, _, k, s = _split(stand.sequence)
            w = w + s * chi * Omega_c * A[:, k]
    elif view == "full-turn":
        A, B, k, s = _split(stand.sequence)
        e_k = sp.eye(3)[:, k]
        a = A[:, k] * (e_k.T * B * RA0)[0]  # ⟨R_k⟩ over a turn = e_k e_kᵀ
        w = A[:, k] * ((e_k.T * B * RG0)[0] + s * chi * Omega_c)
    else:
        raise ValueError(f"unknown view {view!r}: one of {VIEWS}")
    if any(stand.lever_arm):
        r = sp.Matrix([sp.Float(x) for x in stand.lever_arm])
        sign = -1 if stand.gravity_convention == "gravity" else 1
        a = a + sign * w.cross(w.cross(r))
    return a, w


def input_vector(stand: Stand, view: str) -> sp.Matrix:
    """R = [1, a, ω] (7×1), symbolic in the stand parameters (eq. 2, 4)."""
    a, w = inputs(stand, view)
    return sp.Matrix([1, *a, *w])


def sensitive_axis(ax: sp.Expr = alpha_X, az: sp.Expr = alpha_Z) -> sp.Matrix:
    """e = [cos αZ, −sin αZ·cos αX, sin αZ·sin αX] (eq. 7)."""
    return sp.Matrix([sp.cos(az), -sp.sin(az) * sp.cos(ax), sp.sin(az) * sp.sin(ax)])


def channel_frame(ax: sp.Expr = alpha_X, az: sp.Expr = alpha_Z) -> sp.Matrix:
    """C = [e; (−p−q)/√2; (−p+q)/√2] (rows), p = ∂e/∂αZ, q = [0, sin αX, cos αX]
    (eq. 8 as corrected in SPEC §3). Orthonormal for every (αX, αZ)."""
    e = sensitive_axis()
    p = e.diff(alpha_Z)
    q = sp.Matrix([0, sp.sin(alpha_X), sp.cos(alpha_X)])
    C = sp.Matrix.vstack(e.T, ((-p - q) / sp.sqrt(2)).T, ((-p + q) / sp.sqrt(2)).T)
    return C.subs({alpha_X: ax, alpha_Z: az}, simultaneous=True)


def reading(kind: str, a: sp.Matrix, w: sp.Matrix) -> sp.Expr:
    """The reading n of a channel for inputs a, ω (eq. 6 solved for n)."""
    e, C = sensitive_axis(), channel_frame()
    cross = sp.Matrix([tau, rho, epsilon])
    if kind == "accelerometer":
        u, other = a, w
    elif kind == "gyro":
        u, other = w, a
    else:
        raise ValueError(f"unknown channel kind {kind!r}: one of {KINDS}")
    return ((e.T * u)[0] - mu - (cross.T * C * other)[0]) / beta


def model_reading(stand: Stand, kind: str, view: str) -> sp.Expr:
    """n as a function of the stand and channel parameters (what eq. 12–13 differentiate)."""
    a, w = inputs(stand, view)
    return reading(kind, a, w)


def k_row(kind: str) -> list[sp.Expr]:
    """The linear K row over R = [1, a, ω] (eq. 9), derived: n = K·R."""
    x = INPUT_SYMBOLS
    n = sp.expand(reading(kind, sp.Matrix(x[0:3]), sp.Matrix(x[3:6])))
    zero = {s: 0 for s in x[:6]}
    return [n.subs(zero)] + [sp.diff(n, s) for s in x[:6]]


def unified_row(
    features: Sequence[Feature],
    coeffs: Sequence[sp.Expr | float],
    R: Sequence[sp.Expr] | None = None,
) -> sp.Expr:
    """Σ_j c_j·φ_j(R): a channel as a K row over monomials of R (the unified view).

    `R` are the inputs a_x..w_z(, T) (default: INPUT_SYMBOLS), `features` from
    strapcal.service.features (degree ≤ 3).
    """
    if len(features) != len(coeffs):
        raise ValueError(f"{len(features)} features but {len(coeffs)} coefficients")
    x = INPUT_SYMBOLS if R is None else tuple(R)
    total: sp.Expr = sp.Integer(0)
    for f, c in zip(features, coeffs):
        term = sp.Integer(1)
        for s, k in zip(x, f.exponents):
            term = term * s**k
        total += sp.sympify(c) * term
    return total


def inverse_view(kind: str) -> dict[str, sp.Expr]:
    """Physical parameters of a linear K row, in the K_SYMBOLS (SPEC §3).

    β = 1/‖K_u‖ (u = a for accelerometers, ω for gyros), e = β·K_u, μ = −β·K_1,
    α_Z = acos(e_x), α_X = atan2(e_z, −e_y); the cross terms −β·C·K_other:
    τ, ρ, ε of a gyro (to acceleration, (rad/s)/(m/s^2)) or the rate
    cross-sensitivity of an accelerometer ((m/s^2)/(rad/s)), in the frame C.
    """
    K1, Ka, Kw = K_SYMBOLS[0], sp.Matrix(K_SYMBOLS[1:4]), sp.Matrix(K_SYMBOLS[4:7])
    Ku, Kother = (Ka, Kw) if kind == "accelerometer" else (Kw, Ka)
    b = 1 / sp.sqrt((Ku.T * Ku)[0])
    e = b * Ku
    az = sp.acos(e[0])
    ax = sp.atan2(e[2], -e[1])
    cross = -b * channel_frame(ax, az) * Kother
    names = CROSS_NAMES[kind]
    out = {"mu": -b * K1, "beta": b, "alpha_x": ax, "alpha_z": az}
    out.update({name: cross[j] for j, name in enumerate(names)})
    return out


def nominal_frame(ax0: sp.Expr, az0: sp.Expr) -> tuple[sp.Matrix, sp.Matrix, sp.Matrix]:
    """(e0, p0, q0): the nominal axis (eq. 7) and the unit directions it moves in
    when α_Z, resp. α_X, increase (p0 = ∂e/∂α_Z, q0 = ∂e/∂α_X / sin α_Z). An
    orthonormal right-handed triad for every nominal (α_X0, α_Z0), α_Z0 = 0 included."""
    e0 = sensitive_axis(ax0, az0)
    p0 = sp.Matrix([-sp.sin(az0), -sp.cos(az0) * sp.cos(ax0), sp.cos(az0) * sp.sin(ax0)])
    q0 = sp.Matrix([0, sp.sin(ax0), sp.cos(ax0)])
    return e0, p0, q0


def nominal_view(kind: str) -> dict[str, sp.Expr]:
    """Physical parameters of a linear K row about the nominal axis (IEEE Std 952/1293
    style), in K_SYMBOLS and the nominal angles alpha_X0, alpha_Z0.

    β = 1/‖K_u‖, e = β·K_u, μ = −β·K_1 as in `inverse_view`; the two misalignment
    angles δ1 = atan2(e·p0, e·e0) (towards increasing α_Z) and δ2 = atan2(e·q0, e·e0)
    (towards increasing α_X), both 0 at the nominal and defined for every nominal
    direction; the cross terms −β·C0·K_other in the fixed frame C0 of eq. (8) at the
    nominal angles (equal to the paper's τ, ρ, ε where the axis is nominal).
    """
    K1, Ka, Kw = K_SYMBOLS[0], sp.Matrix(K_SYMBOLS[1:4]), sp.Matrix(K_SYMBOLS[4:7])
    Ku, Kother = (Ka, Kw) if kind == "accelerometer" else (Kw, Ka)
    b = 1 / sp.sqrt((Ku.T * Ku)[0])
    e0, p0, q0 = nominal_frame(alpha_X0, alpha_Z0)
    # atan2 is homogeneous: the K_u components need not be normalised first.
    along = (Ku.T * e0)[0]
    d1 = sp.atan2((Ku.T * p0)[0], along)
    d2 = sp.atan2((Ku.T * q0)[0], along)
    cross = -b * channel_frame(alpha_X0, alpha_Z0) * Kother
    out = {"mu": -b * K1, "beta": b, "delta_1": d1, "delta_2": d2}
    out.update({name: cross[j] for j, name in enumerate(CROSS_NAMES[kind])})
    return out


alpha_X0, alpha_Z0 = sp.symbols("alpha_X0 alpha_Z0", real=True)

CROSS_NAMES: dict[str, tuple[str, str, str]] = {
    "gyro": ("tau", "rho", "epsilon"),
    "accelerometer": ("rate_cross_1", "rate_cross_2", "rate_cross_3"),
}
