"""The accumulator's two questions about a chunk, asked without a pass of temporaries.

`Accumulator.add` asks of every chunk whether its input vectors are all one (a
static position) and whether every value is finite. Asked as `array_equal(R,
broadcast)` and `isfinite(R).all()`, each builds a boolean array the size of the
chunk (0.5 MB for 65 536 samples, fresh pages every time) and costs a tenth of
the accumulation. The answers here are the same, cheaper in the common case.
"""

from __future__ import annotations

import numpy as np


def is_constant(R: np.ndarray) -> bool:
    """True when the (n ≥ 2) rows of R are all equal to the first (a NaN never is)."""
    if R.shape[0] < 2:
        return False
    # A moving position's chunk differs already in its last row: one comparison.
    if not np.array_equal(R[-1], R[0]):
        return False
    if not R.flags.c_contiguous:
        return bool((R == R[0]).all())
    # Every row equal to the one before, as one flat comparison: a row-wise
    # broadcast runs an inner loop as short as a row, 5× slower.
    flat, w = R.reshape(-1), R.shape[1]
    return bool((flat[w:] == flat[:-w]).all())


def all_finite(a: np.ndarray) -> bool:
    """True when every value of `a` is finite (no NaN, no ±inf)."""
    # A sum is finite only if every term is (NaN and ±inf propagate); finite values
    # whose sum overflows are checked one by one.
    with np.errstate(over="ignore", invalid="ignore"):
        total = np.add.reduce(a, axis=None)
    return bool(np.isfinite(total)) or bool(np.isfinite(a).all())
