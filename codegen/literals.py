"""Real literals of the generated code, exact in the target scalar (no SymPy: the
constant tables print without it; strapcal.codegen.c.printer and
strapcal.codegen.ada.printer use the same functions inside expressions)."""

from __future__ import annotations

import math
from decimal import Decimal

import numpy as np


def c_real(value: float, scalar: str = "double") -> str:
    """`value` as a C literal exact in `scalar`: shortest-safe %.17g for double, %.9g
    with an `f` suffix for float (no double promotion), and always a point or
    exponent so `1` never becomes an int literal."""
    v = float(np.float32(value)) if scalar == "float" else float(value)
    if not math.isfinite(v):
        raise ValueError(f"literal {value} is not finite in {scalar}")
    text = ("%.9g" if scalar == "float" else "%.17g") % v
    if not any(ch in text for ch in ".en"):
        text += ".0"
    return text + ("f" if scalar == "float" else "")


def ada_real(value: float, scalar: str = "double") -> str:
    """`value` as an Ada real literal, shortest digits that round-trip in the
    scalar: 1e-05 → "1.0E-05", -9.8 → "-9.8E+00"."""
    if not math.isfinite(value):
        raise ValueError(f"literal {value!r} is not finite")
    text = str(np.float32(value)) if scalar == "float" else repr(float(value))
    sign, digits, exp = Decimal(text).as_tuple()
    significant = "".join(map(str, digits)).lstrip("0")
    if not significant:
        return "0.0E+00"
    exponent = int(exp) + len(significant) - 1
    mantissa = significant[0] + "." + (significant[1:].rstrip("0") or "0")
    return f"{'-' if sign else ''}{mantissa}E{exponent:+03d}"
