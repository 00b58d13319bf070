"""The readings' part of a block: centred rows, their co-moment and first differences.

The readings arrive as (b, C) rows of samples. Centring them in that layout runs a
NumPy inner loop as short as a row (C values) and their co-moment a BLAS product
over a skinny (b, C) matrix, both several times slower than the same work on C
contiguous rows of b samples. So the block is transposed once into a kept (C, b)
buffer, where the mean, the centring, the co-moment (BLAS syrk) and the differences
are each one pass over contiguous rows.
"""

from __future__ import annotations

import numpy as np

# Row-wise dot products: np.vecdot (NumPy ≥ 2) runs a contiguous dot per row,
# twice as fast as the einsum that NumPy 1.26 falls back on.
_vecdot = getattr(np, "vecdot", None)


def row_dots(D: np.ndarray) -> np.ndarray:
    """Σ_t D[c, t]² for each row c of D (C, n)."""
    if _vecdot is not None:
        return _vecdot(D, D)
    return np.einsum("ij,ij->i", D, D)


class ReadingsBlock:
    """Kept work space for the readings-only pass over blocks of ≤ `size` samples."""

    def __init__(self, n_channels: int, size: int) -> None:
        self._W = np.empty((n_channels, size))
        self._D = np.empty((n_channels, size - 1))
        self._ones = np.ones(size)

    def moments(self, N: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Mean (C,), centred co-moment (C, C) and Σ(ΔN)² (C,) of the (b, C) readings N
        (reading units), each centred on the block's mean (two passes)."""
        b = N.shape[0]
        W = self._W[:, :b]
        np.copyto(W, N.T)
        mu = (W @ self._ones[:b]) / b
        W -= mu[:, None]
        # N − N̄ is exact where the offset dominates (Sterbenz): these are N's own
        # differences, and elsewhere they differ by a rounding of N̄.
        D = self._D[:, : b - 1]
        np.subtract(W[:, 1:], W[:, :-1], out=D)
        # BLAS syrk is slow for so few rows (≈ 2× a general product): rows 1.. by
        # a product with all rows (different data, so NumPy calls gemm), row 0 apart.
        M2 = np.empty((W.shape[0], W.shape[0]))
        M2[1:] = W[1:] @ W.T
        M2[0] = W[0] @ W.T
        return mu, (M2 + M2.T) * 0.5, row_dots(D)


def boundary_differences(N: np.ndarray, size: int) -> np.ndarray:
    """Σ(ΔN)² (C,) over the steps between consecutive blocks of `size` samples of
    the (n, C) readings N: the differences that no block holds."""
    d = N[size::size] - N[size - 1 : -1 : size]
    return np.einsum("ij,ij->j", d, d)
