"""Orthogonal complements of a few patterns over the statics, columns scaled so that a
column of small values counts like any other (strapcal.analysis.bias_projection)."""

from __future__ import annotations

import numpy as np

RANK_TOL = 1e-9  # singular values below this (columns scaled to unit norm) span nothing


def _unit_columns(span: np.ndarray) -> np.ndarray:
    """`span`'s non-zero columns scaled to unit norm, so a column of small values (the
    Earth rate's share of a static's features) counts like any other."""
    norms = np.linalg.norm(span, axis=0)
    return span[:, norms > 0] / norms[norms > 0]


def complement(span: np.ndarray) -> np.ndarray:
    """(n, n) the orthogonal projection onto the complement of the column span of
    `span` (n, k), dimensionless; the identity for k = 0 or an all-zero span (each
    column scaled to unit norm first, `_unit_columns`)."""
    n = span.shape[0]
    cols = _unit_columns(span)
    if cols.shape[1] == 0:
        return np.eye(n)
    u, sv, _ = np.linalg.svd(cols, full_matrices=False)
    basis = u[:, sv > RANK_TOL * sv[0]]
    return np.eye(n) - basis @ basis.T


def complement_basis(span: np.ndarray) -> np.ndarray:
    """(n, n − r) an orthonormal basis of the complement of the column span of `span`
    (n, k) of rank r (columns scaled as in `complement`); the identity for r = 0."""
    n = span.shape[0]
    cols = _unit_columns(span)
    if cols.shape[1] == 0:
        return np.eye(n)
    u, sv, _ = np.linalg.svd(cols, full_matrices=True)
    rank = int(np.sum(sv > RANK_TOL * sv[0]))
    return u[:, rank:]
