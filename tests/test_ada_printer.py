"""AdaPrinter: exact output for literals, powers, products, arrays, comments."""

from __future__ import annotations

import sympy
from strapcal.codegen.ada.config import AdaConfig
from strapcal.codegen.ada.printer import AdaPrinter, ada_real
from strapcal.codegen.expressions import AUX, J, X
from sympy import Idx

P = AdaPrinter()
F = AdaPrinter(AdaConfig("float"))


def test_real_literals_have_point_and_exponent() -> None:
    assert ada_real(1e-5) == "1.0E-05"
    assert ada_real(-9.8) == "-9.8E+00"
    assert ada_real(100.0) == "1.0E+02"
    assert ada_real(0.0) == "0.0E+00"
    assert ada_real(1 / 3) == "3.333333333333333E-01"
    assert ada_real(1 / 3, "float") == "3.3333334E-01"
    assert float(ada_real(0.1).replace("E", "e")) == 0.1


def test_integers_in_real_expressions_are_real_literals() -> None:
    assert P.doprint(2 * X[0]) == "2.0E+00 * X (1)"
    assert P.doprint(X[0] + 1) == "X (1) + 1.0E+00"


def test_powers_only_with_integer_exponents() -> None:
    assert P.doprint(X[0] ** 3) == "X (1) ** 3"
    assert P.doprint(2 / X[1] ** 2) == "2.0E+00 / X (2) ** 2"
    assert P.doprint(1 / X[1]) == "1.0E+00 / X (2)"
    assert P.doprint((X[0] + AUX[1]) ** 2) == "(Aux (2) + X (1)) ** 2"
    assert P.doprint(sympy.sqrt(X[0])) == "Sqrt (X (1))"
    try:
        P.doprint(X[0] ** sympy.Rational(1, 3))
    except ValueError as err:
        assert "non-integer exponent" in str(err)
    else:
        raise AssertionError("x**(1/3) must be refused")


def test_products_and_sums() -> None:
    e = sympy.Float(0.5) * X[0] * X[1] - sympy.Float(3.0) * X[2] ** 2
    assert P.doprint(e) == "5.0E-01 * X (1) * X (2) - 3.0E+00 * X (3) ** 2"
    assert F.doprint(sympy.Float(0.1) * X[0]) == "1.0E-01 * X (1)"


def test_temporaries_arrays_assignments_and_reserved_words() -> None:
    t0 = sympy.Symbol("t0")
    assert P.temporary(t0, X[0] * X[1]) == "T0 : constant Real := X (1) * X (2);"
    assert P.assignment(J[2, 0], 4 * t0) == "J (3, 1) := 4.0E+00 * T0;"
    assert P.doprint(sympy.Symbol("range") + sympy.Symbol("w_x")) == "Range_Unit + W_X"


def test_comments_number_constants_and_loops() -> None:
    assert P._get_comment("g — 9.8") == '-- g ["2014"] 9.8'
    assert P._get_comment("a\nb") == "-- a b"
    assert (
        P._declare_number_const("pi", sympy.pi.evalf()) == "Pi : constant := 3.141592653589793E+00;"
    )
    i = Idx("i", 3)
    opening, closing = P._get_loop_opening_ending([i])
    assert opening == ["for I in 1 .. 3 loop"] and closing == ["end loop;"]
    assert P._format_code(["for I in 1 .. 3 loop", "X (I) := 0.0E+00;", "end loop;"]) == [
        "for I in 1 .. 3 loop",
        "   X (I) := 0.0E+00;",
        "end loop;",
    ]
