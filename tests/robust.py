"""Hostile inputs for the generated apply code: NaN, ±Inf, ±1e300, INT32_MAX and
random 64-bit patterns in every channel and every auxiliary input, under every
mask (admissible or not, and one with a bit beyond the channels).

Expected outcomes come from the Python reference (`solve`); the
compiled mains compare status, worst channel and output with it, and the
invariants (OK ⇒ finite output inside the range, zeros otherwise) are checked
on the reference itself.
"""

from __future__ import annotations

import numpy as np
from strapcal.model.apply.solve import solve
from strapcal.model.apply.spec import ApplyModel
from vectors import Case

INT32_MAX = 2147483647.0


def hostile_values(rng: np.random.Generator, patterns: int = 3) -> list[float]:
    """The fixed hostile values plus `patterns` random 64-bit patterns."""
    bits = rng.integers(0, 2**63, size=patterns, dtype=np.int64).astype(np.uint64)
    bits[::2] |= np.uint64(1 << 63)  # both signs
    return [np.nan, np.inf, -np.inf, 1e300, -1e300, INT32_MAX, -INT32_MAX] + list(
        bits.view(np.float64)
    )


def robust_cases(model: ApplyModel, N: np.ndarray, aux: np.ndarray, seed: int = 13) -> list[Case]:
    """For each mask (redundant units: 0..2^C, the last with a bit beyond the
    channels; others: all healthy), each channel and each auxiliary input, each
    hostile value: one case from a row of the in-range readings N (n, C) /
    aux (n, A), taken in turn. One batched reference call per mask."""
    rng = np.random.default_rng(seed)
    C, A = N.shape[1], aux.shape[1]
    values = hostile_values(rng)
    masks = range((1 << C) + 1) if model.redundant else [(1 << C) - 1]
    out: list[Case] = []
    for mask in masks:
        rows = [(slot, v) for slot in range(C + A) for v in values]
        pick = np.arange(len(rows)) % len(N)
        n, a = N[pick].copy(), aux[pick].copy()
        for k, (slot, v) in enumerate(rows):
            if slot < C:
                n[k, slot] = v
            else:
                a[k, slot - C] = v
        s = solve(model, n, mask, a if A else None)
        for k in range(len(rows)):
            worst = int(s.worst[k]) if s.isolated[k] or s.worst[k] < 0 else -2
            out.append(Case(mask, n[k], a[k], int(s.status[k]), s.x[k], worst))
    return out
