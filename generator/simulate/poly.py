"""Exact polynomials over the regression's inputs (a_x..w_z, T): the algebra the
simulator's `true_k_row` builds the true K row with.

A polynomial is a dict exponents → coefficient, the exponents over
`strapcal.service.features.INPUTS` (length 7), so a term maps one to one onto a
regression feature.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

Poly = dict[tuple[int, ...], float]  # exponents over features.INPUTS → coefficient
T_INDEX = 6  # T's place in features.INPUTS

ONE: Poly = {(0,) * 7: 1.0}


def linear(coeffs: Sequence[float] | np.ndarray, first: int) -> Poly:
    """Σ c_j·x_{first+j} as a polynomial over the 7 inputs."""
    out: Poly = {}
    for j, c in enumerate(coeffs):
        ex = [0] * 7
        ex[first + j] = 1
        out[tuple(ex)] = out.get(tuple(ex), 0.0) + float(c)
    return out


def add(*polys: tuple[float, Poly]) -> Poly:
    """Σ scale·p over the (scale, p) pairs."""
    out: Poly = {}
    for scale, p in polys:
        for k, c in p.items():
            out[k] = out.get(k, 0.0) + scale * c
    return out


def mul(p: Poly, q: Poly) -> Poly:
    """The product p·q."""
    out: Poly = {}
    for kp, cp in p.items():
        for kq, cq in q.items():
            k = tuple(x + y for x, y in zip(kp, kq))
            out[k] = out.get(k, 0.0) + cp * cq
    return out


def power_series(coeffs: Sequence[float], reference: float) -> Poly:
    """Σ_k c_k·(T − reference)^(k+1) expanded in powers of T (K)."""
    dT = add((1.0, linear([1.0], T_INDEX)), (-reference, ONE))
    out: Poly = {}
    term = ONE
    for c in coeffs:
        term = mul(term, dT)
        out = add((1.0, out), (float(c), term))
    return out


def monomial(exponents: tuple[int, ...], scale: float = 1.0) -> Poly:
    """scale·Π x_k^e_k."""
    return {tuple(exponents): float(scale)}
