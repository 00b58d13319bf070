"""The truth's linear K row at a temperature: what a run states μ, β and the angles at.

A truth with a temperature dependence (strapcal.simulate.thermal) reads as an exact
polynomial in a_x … ω_z and T (strapcal.simulate.forward). Its monomials T^k·g, g one
of 1, a_x … ω_z, fold into the linear row at T: K_g(T) = Σ_k c_{T^k·g}·T^k — the same
fold the results apply to the fitted row at T_ref (strapcal.model.reference_row), so
the Monte Carlo compares like with like.
"""

from __future__ import annotations

import numpy as np
from strapcal.simulate.forward import TrueChannel, _polynomial


def true_linear_row_at(
    kind: str, params: TrueChannel, temperature: float, convention: str = "gravity"
) -> np.ndarray:
    """The truth's linear row [K1, K_a(3), K_ω(3)] (reading units per SI) at
    `temperature` (K, absolute): every monomial T^k·g folded into g (module doc);
    monomials of higher degree in a or ω are left out, as the physical view does."""
    row = np.zeros(7)
    for exponents, c in _polynomial(kind, params, convention).items():
        rest, k = exponents[:6], exponents[6]
        if sum(rest) > 1:
            continue
        slot = 0 if sum(rest) == 0 else 1 + list(rest).index(1)
        row[slot] += c * float(temperature) ** k
    return row
