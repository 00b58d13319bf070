"""GUM 7.2.6 rounding (U to two significant digits, value to the same place) and the
ILAC-G8 decision rules (inside, outside and straddling a tolerance)."""

from __future__ import annotations

import math

import pytest
from strapcal.render.rounding import round_to_uncertainty
from strapcal.results.decision import decide, expanded

# value, U -> printed value, printed U (worked by hand from GUM 7.2.6)
ROUNDING = [
    (10.05815, 0.01152, "10.058", "0.012"),  # GUM 7.2.2's example, U to 2 digits
    (1.234567, 0.0123, "1.235", "0.012"),
    (1.234567, 0.0125, "1.235", "0.013"),  # half up, in decimal
    (100.0215, 0.35, "100.02", "0.35"),
    (-0.5, 0.0996, "\u22120.50", "0.10"),  # U 0.0996 → 0.10: the value follows
    (12345.6, 123.0, "1.235·10^4", "0.012·10^4"),
    (1234.56, 12.3, "1235", "12"),
    (9876.5, 123.0, "9880", "120"),  # rounded to tens
    (-1.539944e-10, 2.652e-10, "\u22121.5·10^-10", "2.7·10^-10"),  # the κω1
    (2.5e-5, 3.14159e-7, "2.500·10^-5", "0.031·10^-5"),
    (-14.998996, 2.4e-5, "\u221214.998996", "0.000024"),  # one power for both
    (0.0004, 0.0009, "4.0·10^-4", "9.0·10^-4"),
    (3.0, 1e-3, "3.0000", "0.0010"),
    (0.0, 0.5, "0.00", "0.50"),
    (-1e-12, 0.5, "0.00", "0.50"),  # no negative zero
]


@pytest.mark.parametrize(("value", "U", "v_text", "u_text"), ROUNDING)
def test_gum_rounding_table(value, U, v_text, u_text) -> None:
    assert round_to_uncertainty(value, U) == (v_text, u_text)


@pytest.mark.parametrize("U", [0.0, -1.0, math.nan, math.inf])
def test_no_uncertainty_no_rounding(U) -> None:
    assert round_to_uncertainty(1.0, U) is None


def test_expanded_is_k_times_u() -> None:
    assert expanded(0.5) == 1.0 and expanded(0.5, 3.0) == 1.5


# deviation, U, tolerance -> simple, guarded
DECISIONS = [
    (0.2, 0.1, 1.0, "pass", "pass"),  # well inside
    (-0.2, 0.1, 1.0, "pass", "pass"),  # sign does not matter
    (0.95, 0.1, 1.0, "conditional-pass", "fail"),  # inside, interval straddles
    (1.05, 0.1, 1.0, "conditional-fail", "fail"),  # outside, interval straddles
    (1.5, 0.1, 1.0, "fail", "fail"),  # well outside
    (0.9, 0.1, 1.0, "pass", "pass"),  # |d| + U = T exactly: accepted
    (0.0, 2.0, 1.0, "conditional-pass", "fail"),  # U above the tolerance
    (math.nan, 0.1, 1.0, "fail", "fail"),
]


@pytest.mark.parametrize(("d", "U", "T", "simple", "guarded"), DECISIONS)
def test_decision_rules(d, U, T, simple, guarded) -> None:
    assert decide(d, U, T, "simple") == simple
    assert decide(d, U, T, "guarded") == guarded


def test_unknown_rule_is_refused() -> None:
    with pytest.raises(ValueError, match="unknown decision rule"):
        decide(0.0, 0.1, 1.0, "lenient")  # type: ignore[arg-type]


def test_an_uncertainty_below_the_doubles_resolution_rounds_at_its_last_digit() -> None:
    """σ ~1e-27 rad beside π (an angle the body frame fixes exactly) used to raise
    decimal.InvalidOperation in the hand-held example's protocol."""
    value, U = round_to_uncertainty(math.pi, 1.8e-27)
    assert value == "3.1415926535897930" and U == "0.0000000000000000"
    assert round_to_uncertainty(1e20, 1e-10) == (
        "1.0000000000000000·10^20",
        "0.0000000000000000·10^20",
    )
