"""CPrinter: exact output for literals, powers, products, arrays, temporaries."""

from __future__ import annotations

import sympy
from strapcal.codegen.c.config import CConfig
from strapcal.codegen.c.printer import CPrinter
from strapcal.codegen.expressions import J, X

P = CPrinter()
F = CPrinter(CConfig("float"))


def test_double_literals_are_repr_exact_with_a_point() -> None:
    assert P.doprint(sympy.Float(0.1)) == "0.10000000000000001"
    assert P.doprint(sympy.Float(1.0)) == "1.0"
    assert P.doprint(sympy.Float(1e6)) == "1000000.0"
    assert P.doprint(sympy.Float(-2.5e-300)) == "-2.5e-300"
    assert float(P.literal(1 / 3)) == 1 / 3


def test_float_literals_have_the_f_suffix() -> None:
    assert F.doprint(sympy.Float(0.1)) == "0.100000001f"
    assert F.literal(2.0) == "2.0f"
    assert F.doprint(sympy.sqrt(X[0])) == "sqrtf(x[0])"


def test_integer_powers_are_products_without_pow() -> None:
    assert P.doprint(X[0] ** 2) == "(x[0]*x[0])"
    assert P.doprint(X[0] ** 3 * X[1]) == "(x[0]*x[0]*x[0])*x[1]"
    assert P.doprint(2 / X[1] ** 2) == "2.0/(x[1]*x[1])"  # no int operand (MISRA 10.4)
    assert P.doprint(1 / X[1]) == "1.0/x[1]"
    assert P.doprint((X[0] + 1) ** 2) == "((x[0] + 1.0)*(x[0] + 1.0))"


def test_products_sums_and_rationals() -> None:
    e = sympy.Float(0.5) * X[0] * X[1] - sympy.Float(3.0) * X[2] + sympy.Rational(1, 4)
    assert P.doprint(e) == "0.5*x[0]*x[1] - 3.0*x[2] + 0.25"


def test_arrays_temporaries_and_assignments() -> None:
    t0 = sympy.Symbol("t0")
    assert P.temporary(t0, X[0] * X[1]) == "const double t0 = x[0]*x[1];"
    assert F.temporary(t0, X[0] ** 2) == "const float t0 = (x[0]*x[0]);"
    assert P.assignment(J[2, 1], sympy.Float(4.0) * t0) == "J[2][1] = 4.0*t0;"


def test_comments_use_the_c_syntax() -> None:
    assert P._get_comment("pinv") == "/* pinv */"
