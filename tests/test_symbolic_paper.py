"""The symbolic derivation (strapcal.model.symbolic) against the paper's printed formulas.

Accelerometer rows: the printed eq. (4) and (9) equal the derivation. Gyro rows:
the printed eq. (4), (8) and (9) differ from the derivation, in exactly the
misprints SPEC §2–3 names; the corrected forms equal the derivation.
"""

from __future__ import annotations

import math

import numpy as np
import sympy as sp
from strapcal.model import symbolic as S
from strapcal.service import Stand
from strapcal.service.features import feature_set

STAND = Stand("paper", math.radians(55.7558), 9.81552, 7.292115e-5)
g, W3, Wc, phi, chi = S.g, S.Omega_E, S.Omega_c, S.phi, S.chi
CM, SM = sp.cos(S.psi_M), sp.sin(S.psi_M)
CO, SO = sp.cos(S.psi_O), sp.sin(S.psi_O)  # eq. (3) prints SO = cos ψO: misprint
CI, SI = sp.cos(S.psi_I), sp.sin(S.psi_I)
CF, SF = sp.cos(phi), sp.sin(phi)
CX, SX = sp.cos(S.alpha_X), sp.sin(S.alpha_X)
CZ, SZ = sp.cos(S.alpha_Z), sp.sin(S.alpha_Z)
CC, CS, SC, SS = CZ * CX, CZ * SX, SZ * CX, SZ * SX


def is_zero(expr: sp.Expr) -> bool:
    return sp.simplify(sp.expand_trig(expr)) == 0


def same(a: sp.Matrix, b: sp.Matrix) -> bool:
    return all(is_zero(x) for x in (sp.Matrix(a) - sp.Matrix(b)))


def printed_eq4_gyro(
    kc: int, cf_sign: int = 1, z_sf_sign: int = 1, earth: sp.Expr = Wc
) -> sp.Matrix:
    """Eq. (4) gyro rows as printed (defaults), with optional corrections."""
    vert = W3 * SF + kc * Wc
    horiz = (1 - kc) * earth * CF * cf_sign
    return sp.Matrix(
        [
            vert * CM * chi + horiz * SM * CI * chi,
            vert * SO * SM * chi - horiz * (CO * SI + SO * CM * CI) * chi,
            -z_sf_sign * vert * CO * SM * chi - horiz * (-SO * SI + CO * CM * CI) * chi,
        ]
    )


def test_accelerometer_rows_of_eq4() -> None:
    a_printed = sp.Matrix([-g * CM, -g * SO * SM, -g * CO * SM])
    for view in S.VIEWS:
        a, _ = S.inputs(STAND, view)
        assert same(a, a_printed)
    # With eq. (3)'s printed SO = cos ψO, the y row would not follow.
    a_eq3 = sp.Matrix([-g * CM, -g * CO * SM, -g * CO * SM])
    assert not same(S.inputs(STAND, "instant")[0], a_eq3)


def test_printed_static_gyro_rows_are_misprinted() -> None:
    _, w = S.inputs(STAND, "instant")
    w_static = w.subs(Wc, 0)
    assert not same(printed_eq4_gyro(0).subs(chi, 1), w_static)
    corrected = printed_eq4_gyro(0, cf_sign=-1, z_sf_sign=-1, earth=W3).subs(chi, 1)
    assert same(corrected, w_static)
    # Each of the three corrections is needed: leaving any one out breaks a row.
    for partial in (
        printed_eq4_gyro(0, 1, -1, W3),
        printed_eq4_gyro(0, -1, 1, W3),
        printed_eq4_gyro(0, -1, -1, Wc),
    ):
        assert not same(partial.subs(chi, 1), w_static)
    # The cos φ sign: the printed x row minus the derivation is exactly 2·Ω_E·cosφ·sinψM·cosψI.
    diff = printed_eq4_gyro(0, earth=W3).subs(chi, 1)[0] - w_static[0]
    assert is_zero(diff - 2 * W3 * CF * SM * CI)


def test_printed_dynamic_gyro_rows() -> None:
    _, w = S.inputs(STAND, "full-turn")
    printed = printed_eq4_gyro(1)
    assert not same(printed.subs(chi, 1), w.subs(chi, 1))  # the z-row sign
    corrected = printed_eq4_gyro(1, z_sf_sign=-1)
    assert same(corrected.subs(chi, 1), w.subs(chi, 1))
    # The paper scales Earth's vertical rate by χ too; SPEC §2 puts χ on the
    # table's turn only: the difference is Ω_E·sin φ·(χ − 1) along the up axis.
    up = sp.Matrix([CM, SO * SM, CO * SM])
    assert same(corrected - w, W3 * SF * (chi - 1) * up)


def test_channel_frame_eq8() -> None:
    printed = sp.Matrix(
        [
            [sp.sqrt(2) * CZ, -sp.sqrt(2) * SC, sp.sqrt(2) * SS],
            [SZ, CC - SZ, -CS - CX],
            [SZ, CC + SX, -CS + CX],
        ]
    ) / sp.sqrt(2)
    C = S.channel_frame()
    assert not same(printed, C)
    corrected = printed.copy()
    corrected[1, 1] = (CC - SX) / sp.sqrt(2)  # CCGi − SXGi
    assert same(corrected, C)
    assert same(C * C.T, sp.eye(3))  # orthonormal frame
    assert same(C[0, :].T, S.sensitive_axis())  # eq. (7)
    diff = (printed - C).applyfunc(lambda x: sp.simplify(x))
    assert [(i, j) for i in range(3) for j in range(3) if diff[i, j] != 0] == [(1, 1)]


def test_accelerometer_k_row_eq9() -> None:
    printed = sp.Matrix([-S.mu, CZ, -SC, SS, 0, 0, 0]) / S.beta
    derived = sp.Matrix(S.k_row("accelerometer")).subs({S.tau: 0, S.rho: 0, S.epsilon: 0})
    assert same(printed, derived)


def test_gyro_k_row_eq9_signs() -> None:
    r2 = sp.sqrt(2)
    printed = sp.Matrix(
        [
            -S.mu,
            r2 * CZ * S.tau + SZ * S.rho + SZ * S.epsilon,
            -r2 * SC * S.tau + (CC - SX) * S.rho + (CC + SX) * S.epsilon,
            r2 * SS * S.tau - (CS + CX) * S.rho - (CS - CX) * S.epsilon,
            CZ,
            -SC,
            SS,
        ]
    ) / (r2 * S.beta)
    derived = sp.Matrix(S.k_row("gyro"))
    assert not same(printed, derived)
    # τ, ρ, ε enter with the opposite sign (the printed K_a is −derived).
    assert same(printed[1:4, 0], -derived[1:4, 0])
    # The printed row also lacks a √2 on −μ and on the K_ω entries (not in SPEC).
    assert same(r2 * printed[[0, 4, 5, 6], 0], derived[[0, 4, 5, 6], 0])
    corrected = sp.Matrix([r2 * printed[0], *(-printed[1:4, 0]), *(r2 * printed[4:7, 0])])
    assert same(corrected, derived)


def test_k_row_reproduces_reading() -> None:
    x = S.INPUT_SYMBOLS
    for kind in S.KINDS:
        n = S.reading(kind, sp.Matrix(x[0:3]), sp.Matrix(x[3:6]))
        row = S.k_row(kind)
        assert is_zero(n - sum(k * r for k, r in zip(row, (1, *x[:6]))))


def test_unified_row_linear_equals_k_row() -> None:
    feats = feature_set(1)
    row = S.k_row("gyro")
    n = S.reading("gyro", sp.Matrix(S.INPUT_SYMBOLS[0:3]), sp.Matrix(S.INPUT_SYMBOLS[3:6]))
    assert is_zero(S.unified_row(feats, row) - n)
    cubic = feature_set(3, nonlinear=("w",))
    coeffs = np.arange(len(cubic), dtype=float)
    expr = S.unified_row(cubic, list(coeffs))
    poly = sp.Poly(expr, *S.INPUT_SYMBOLS[:6])
    assert poly.total_degree() == 3 and len(poly.terms()) == len(cubic) - 1


def test_inverse_view_inverts_k_row() -> None:
    vals = {
        S.mu: 0.01,
        S.beta: 2e-6,
        S.tau: 1e-5,
        S.rho: -2e-5,
        S.epsilon: 3e-5,
        S.alpha_X: 2.1,
        S.alpha_Z: 0.95,
    }
    for kind in S.KINDS:
        K = [float(k.subs(vals)) for k in S.k_row(kind)]
        view = S.inverse_view(kind)
        got = {k: float(v.subs(dict(zip(S.K_SYMBOLS, K)))) for k, v in view.items()}
        c1, c2, c3 = S.CROSS_NAMES[kind]
        assert math.isclose(got["beta"], 2e-6, rel_tol=1e-12)
        assert math.isclose(got["mu"], 0.01, rel_tol=1e-12)
        assert math.isclose(got["alpha_x"], 2.1, rel_tol=1e-12)
        assert math.isclose(got["alpha_z"], 0.95, rel_tol=1e-12)
        for name, v in ((c1, 1e-5), (c2, -2e-5), (c3, 3e-5)):
            assert math.isclose(got[name], v, rel_tol=1e-9)
