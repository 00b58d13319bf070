"""Fixed terms of a K row (ChannelModel.fixed): subtracted from the readings, then
inserted at their value with σ 0.

A channel whose model holds feature f at the value v is fitted as
N − v·φ_f = Σ_{j≠f} K_j·φ_j + δN: the known contribution leaves the readings, the
other coefficients are estimated from what remains, and the degrees of freedom count
only the estimated ones. Subtracting is a linear map of z = [φ̃, N], so it is applied
to the accumulated moments (mean → T·mean, M2 → T·M2·Tᵀ) rather than to the samples.
The first-difference sums are left as they are: Δ(v·φ_f) between neighbouring samples
is of the same order as the change of every fitted term, which they already hold.

The full row then has v at f, and zero rows and columns at f in the covariance and in
(XᵀX)⁻¹: every later use of the row (residuals on the raw moments, the apply model,
the canonical model bias, the error propagation) sees the fixed term like a fitted
one whose estimate does not move with the data.
"""

from __future__ import annotations

import copy
import dataclasses
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
from strapcal.fit.accumulate import Accumulator
from strapcal.fit.moments import PositionStats
from strapcal.service.features import parse_feature

if TYPE_CHECKING:  # channels imports this module
    from strapcal.fit.channels import ChannelFit, ChannelSpec


def subtract_fixed(acc: Accumulator, specs: Sequence[ChannelSpec]) -> Accumulator:
    """`acc` with each channel's readings less its fixed terms' contribution
    Σ v_f·φ_f (module doc); `acc` itself when no channel fixes a term."""
    if not any(s.fixed for s in specs):
        return acc
    p = len(acc.features)
    T = np.eye(p + acc.n_channels)
    scale = acc.feature_scale
    for c, spec in enumerate(specs):
        for name, value in spec.fixed:
            j = int(acc.columns([parse_feature(name)])[0])
            T[p + c, j] -= value * scale[j]  # φ_f = φ̃_f·scale_f
    return _transformed(acc, T)


def _transformed(acc: Accumulator, T: np.ndarray) -> Accumulator:
    """A copy of `acc` whose z = [φ̃, N] is T·z (square, features then channels) in
    every position's moments; the first-difference sums are kept (no more samples)."""
    new = copy.copy(acc)
    # Same scales, features and positions: only each position's moments are mapped.
    new._parts = {
        n: PositionStats(n, p.count, T @ p.mean, T @ p.M2 @ T.T, p.diff_sq.copy(), p.n_diff)
        for n, p in acc._parts.items()
    }
    return new


def _pad(m: np.ndarray | None, at: np.ndarray, size: int) -> np.ndarray | None:
    """(size, size) with `m` at rows and columns `at`, zeros elsewhere."""
    if m is None:
        return None
    out = np.zeros((size, size))
    out[np.ix_(at, at)] = m
    return out


def with_fixed(fit: ChannelFit, spec: ChannelSpec) -> ChannelFit:
    """The full K row of a fit over `spec.estimated(fit.degree)`: the fixed terms
    inserted at their values, σ 0, zero covariance rows and columns (module doc)."""
    if not spec.fixed:
        return fit
    full = [f.name for f in spec.features(fit.degree)]
    at = np.array([full.index(n) for n in fit.features], dtype=int)
    coef = np.zeros(len(full))
    coef[at] = fit.coefficients
    values = dict(spec.fixed)
    for n, v in values.items():
        coef[full.index(n)] = v
    size = len(full)
    cov = _pad(fit.covariance, at, size)
    assert cov is not None
    return dataclasses.replace(
        fit,
        features=tuple(full),
        coefficients=coef,
        covariance=cov,
        correlated_covariance=_pad(fit.correlated_covariance, at, size),
        noise_covariance=_pad(fit.noise_covariance, at, size),
        inverse=_pad(fit.inverse, at, size),
        fixed=tuple(n for n in full if n in values),
    )
