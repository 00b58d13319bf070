"""TypstMathPrinter: exact Typst math for symbols, fractions, functions, matrices, K rows (eq. 9)."""

from __future__ import annotations

import datetime as dt

import pytest
import sympy as sp
from strapcal.render.typst.compile import compile_pdf
from strapcal.render.typst.math import symbol_name, typst_equation, typst_math

aX, aZ, mu, beta, tau, rho, eps = sp.symbols("alpha_X alpha_Z mu beta tau rho epsilon")
g, phi, psiM, psiO, chi = sp.symbols("g phi psi_M psi_O chi")
OmE, Omc = sp.symbols("Omega_E Omega_c")
ax, ay, az = sp.symbols("a_x a_y a_z")

# Eq. 7: the sensitive axis; p = de/dαZ, q as in SPEC §3
e = sp.Matrix([sp.cos(aZ), -sp.sin(aZ) * sp.cos(aX), sp.sin(aZ) * sp.sin(aX)])
p = e.diff(aZ)
q = sp.Matrix([0, sp.sin(aX), sp.cos(aX)])


def accelerometer_row() -> sp.Matrix:
    """Eq. 9, accelerometer: K_A = [-μ, e, 0, 0, 0]/β."""
    return sp.Matrix([[-mu, *e, 0, 0, 0]]) / beta


def gyro_row() -> sp.Matrix:
    """Eq. 9, gyro, from n = (e·ω − μ − τ a□ − ρ a⊗ − ε a⊥)/β with the eq. 8 frame."""
    K_a = -(tau * e + rho * (-p - q) / sp.sqrt(2) + eps * (-p + q) / sp.sqrt(2)) / beta
    return sp.Matrix([[-mu / beta, *[sp.simplify(k) for k in K_a], *(e / beta)]])


CASES = [
    (sp.Symbol("mu_A1"), "mu_(A 1)"),
    (aX + aZ, "alpha_X + alpha_Z"),
    (sp.Symbol("a_x^perp"), "a_x^⊥"),
    (sp.Symbol("a_i^otimes"), "a_i^⊗"),
    (sp.Symbol("a_i^square"), "a_i^□"),
    (sp.Symbol("SZ_Gi"), '"SZ"_(G i)'),
    ((mu - beta) / (2 * tau), "(-beta + mu)/(2 dot tau)"),
    (sp.sqrt(2) * sp.cos(aZ), "sqrt(2) dot cos(alpha_Z)"),
    (-g * sp.sin(psiO) * sp.sin(psiM), "-g dot sin(psi_M) dot sin(psi_O)"),
    (OmE * sp.sin(phi) + chi * Omc, "Omega_E dot sin(phi) + Omega_c dot chi"),
    (ax**2 * ay / 2, "(a_x^2 dot a_y)/(2)"),
    (1 / sp.sqrt(2), "(sqrt(2))/(2)"),
    ((ax + ay) ** 2, "(a_x + a_y)^2"),
    (ax ** sp.Rational(-1, 2), "(1)/(sqrt(a_x))"),
    (sp.Float(1.5e-5) * g, "1.5 dot 10^(-5) dot g"),
    (sp.Derivative(sp.Function("N")(g), g), "(partial N(g))/(partial g)"),
    (sp.Matrix([[1, 2], [3, 4]]), 'mat(delim: "[", 1, 2; 3, 4)'),
    (
        e,
        'vec(delim: "[", cos(alpha_Z), -sin(alpha_Z) dot cos(alpha_X), sin(alpha_X) dot sin(alpha_Z))',
    ),
    (
        accelerometer_row(),
        'mat(delim: "[", -(mu)/(beta), (cos(alpha_Z))/(beta), -(sin(alpha_Z) dot cos(alpha_X))/(beta), '
        "(sin(alpha_X) dot sin(alpha_Z))/(beta), 0, 0, 0)",
    ),
]

GYRO = (
    'mat(delim: "[", -(mu)/(beta), '
    "-(sqrt(2) dot epsilon dot sin(alpha_Z) + sqrt(2) dot rho dot sin(alpha_Z) + 2 dot tau dot cos(alpha_Z))"
    "/(2 dot beta), "
    "(-sqrt(2) dot epsilon dot (sin(alpha_X) + cos(alpha_X) dot cos(alpha_Z)) + sqrt(2) dot rho dot "
    "(sin(alpha_X) - cos(alpha_X) dot cos(alpha_Z)) + 2 dot tau dot sin(alpha_Z) dot cos(alpha_X))/(2 dot beta), "
    "(sqrt(2) dot epsilon dot (sin(alpha_X) dot cos(alpha_Z) - cos(alpha_X)) + sqrt(2) dot rho dot "
    "(sin(alpha_X) dot cos(alpha_Z) + cos(alpha_X)) - 2 dot tau dot sin(alpha_X) dot sin(alpha_Z))/(2 dot beta), "
    "(cos(alpha_Z))/(beta), -(sin(alpha_Z) dot cos(alpha_X))/(beta), (sin(alpha_X) dot sin(alpha_Z))/(beta))"
)


@pytest.mark.parametrize("expr, expected", CASES)
def test_exact_output(expr: sp.Basic, expected: str) -> None:
    assert typst_math(expr) == expected


def test_gyro_row() -> None:
    assert typst_math(gyro_row()) == GYRO


def test_gyro_row_matches_the_paper_up_to_the_sign_of_the_g_terms() -> None:
    # Eq. 9 prints the a_x element as (√2·CZ·τ + SZ·ρ + SZ·ε)/(√2·β); SPEC §3
    # calls its sign a misprint: the derivation gives the negative.
    printed = (sp.sqrt(2) * sp.cos(aZ) * tau + sp.sin(aZ) * rho + sp.sin(aZ) * eps) / (
        sp.sqrt(2) * beta
    )
    assert sp.simplify(gyro_row()[1] + printed) == 0


def test_symbol_names() -> None:
    assert symbol_name("psi_I") == "psi_I"
    assert symbol_name("Omega") == "Omega"
    assert symbol_name("K_1") == "K_1"
    assert symbol_name("beta_G12") == "beta_(G 12)"
    assert symbol_name("varepsilon_G1") == "epsilon_(G 1)"


def test_relations_and_equations() -> None:
    assert typst_math(sp.Eq(sp.Symbol("n"), (ax - mu) / beta)) == "n = (a_x - mu)/(beta)"
    assert typst_equation(sp.Symbol("N"), sp.Symbol("K") * sp.Symbol("R")) == "$ N = K dot R $"


def test_everything_compiles_in_typst() -> None:
    body = "\n".join(f"$ {typst_math(x)} $" for x, _ in CASES) + f"\n$ {GYRO} $"
    pdf = compile_pdf("#set page(width: 40cm, height: auto)\n" + body, date=dt.date(2025, 1, 1))
    assert pdf.startswith(b"%PDF")
