"""The moments of a block whose input vectors vary, from monomials of centred inputs.

The general pass builds the union features φ̃ of a block and centres all of them,
one subtraction pass over every feature row. Here the inputs are centred first,
x = x̄ + x̃ (x̄: the block's mean), and the block is built from the monomials ψ of x̃
over the downward closure of the union set (every monomial dividing a feature).
By the binomial theorem each feature is a fixed combination of them,

    φ_j(x̄ + x̃) = Σ_{α ≤ e_j} Π_k C(e_jk, α_k) x̄_k^(e_jk − α_k) · ψ_α(x̃),    φ = T(x̄)·ψ,

so the block's feature moments follow from those of ψ: mean φ̄ = T·ψ̄ and centred
co-moment M2_φ = T·M2_ψ·Tᵀ, M2_φN = T·M2_ψN, a (features × closure) product per
block instead of a pass per sample. One Gram matrix of [ψ, Ñ] (ψ_0 = 1 gives the
sums) carries every moment; ψ of degree 1 have mean zero and ψ of degree 2 have
mean² ≤ their second moment, so M2_ψ = Σψψᵀ − Σψ·Σψᵀ/b loses no digits. The
readings are centred on their block mean as in the general pass (Ñ = N − N̄), so
a 10⁶ LSB offset never enters a product (accumulate.py's docstring says why).

ψ is built from the unscaled x̃; the inputs' power-of-two scales s_k enter T only
(φ̃_j = Σ_α C·(x̄/s)^(e_j − α)·s^(−α)·ψ_α), which is exact: a power of two scales
every product and sum without rounding. The work per block is a fixed number of
NumPy calls (shifted_rows.py lays out the rows so that products go by runs), so
the cost per sample is the Gram matrix and a few passes over the rows.
"""

from __future__ import annotations

import numpy as np
from strapcal.fit.readings_block import row_dots
from strapcal.fit.shifted_rows import MonomialSteps, RowPlan, closure, support
from strapcal.service.features import INPUTS, Feature


class ShiftedPlan:
    """Rows and binomial coefficients of the shifted pass for a union feature set.

    Rows of the work array: ψ over the closure (`n_psi`, row 0 the constant), then
    the C centred readings. An input that is exactly constant over the block (a
    rate position's gravity, a static position's rate) has x̃ ≡ 0, so every ψ it
    divides vanishes: those rows are left out of the Gram matrix, which is then
    often a fraction of the full one. `block` returns the block's mean and centred
    co-moment of z = [φ̃, N] in the accumulator's layout and Σ(ΔN)² within it.
    """

    def __init__(self, features: tuple[Feature, ...], n_channels: int) -> None:
        self._features = features
        self._psi = closure(features)
        self._steps = MonomialSteps(self._psi)
        self.n_features = len(features)
        self.n_channels = n_channels
        self.n_psi = len(self._psi)
        self.n_rows = self.n_psi + n_channels
        self._inputs = sorted({k for f in self._psi for k in support(f)})
        self._rows: dict[tuple[int, ...], RowPlan] = {}
        self._inv_scale = np.zeros(len(INPUTS))
        self._psi_scale = np.ones(self.n_psi)  # s^(−α) per closure row
        self._D = np.empty((n_channels, 0))

    def _plan_for(self, varying: tuple[int, ...], inv_scale: np.ndarray) -> RowPlan:
        if not np.array_equal(inv_scale, self._inv_scale):  # the scale is fixed once
            self._inv_scale = np.array(inv_scale, dtype=float)
            self._psi_scale = self._steps.at(self._inv_scale)
            self._rows.clear()
        plan = self._rows.get(varying)
        if plan is None:
            plan = RowPlan(self._psi, self._features, varying, self.n_channels)
            plan.scaled_coef = plan.coef * self._psi_scale[plan.alpha]
            self._rows[varying] = plan
        return plan

    def chunk(
        self,
        Z: np.ndarray,
        R: np.ndarray,
        N: np.ndarray,
        starts: list[int],
        size: int,
        inv_scale: np.ndarray,
        ones: np.ndarray,
    ) -> tuple[int, np.ndarray, np.ndarray, np.ndarray, bool]:
        """Count, mean (m,) and centred co-moment (m, m) of z = [φ̃(R), N] over the
        blocks R[s : s + size] of a chunk (s in `starts`), Σ(ΔN)² (C,) within those
        blocks, and whether every value that entered was finite (False: a NaN or
        ±inf in R or N, or a moment that overflowed). R (n, 7|8) input vectors (SI,
        leading 1), N (n, C) readings, Z (≥ n_rows, ≥ size) and `ones` (≥ size) work
        space, `inv_scale` (7,) 1/s_k.

        Every block is centred on one shift, the chunk's mean x̄ (and N̄), so the
        blocks' Gram matrices add up and T(x̄) is applied once per chunk: the moments
        are those of the two-pass algorithm over the chunk, computed in blocks that
        stay in cache. A column equal over the chunk keeps its exact value."""
        # A NaN or ±inf makes the products below invalid; the caller refuses such a
        # chunk with a StrapcalError, so NumPy's warnings would only be noise.
        with np.errstate(invalid="ignore", over="ignore"):
            return self._chunk(Z, R, N, starts, size, inv_scale, ones)

    def _chunk(
        self,
        Z: np.ndarray,
        R: np.ndarray,
        N: np.ndarray,
        starts: list[int],
        size: int,
        inv_scale: np.ndarray,
        ones: np.ndarray,
    ) -> tuple[int, np.ndarray, np.ndarray, np.ndarray, bool]:
        """The work of `chunk`."""
        n, C = R.shape[0], self.n_channels
        r_sum, n_sum = np.zeros(R.shape[1]), np.zeros(C)
        for s in range(0, n, size):  # the first pass: the shift, and R's finite check
            b = min(size, n - s)
            r_sum += ones[:b] @ R[s : s + b]
            n_sum += ones[:b] @ N[s : s + b]
        xbar = np.zeros(len(INPUTS))
        xbar[: R.shape[1] - 1] = r_sum[1:] / n
        n_mean = n_sum / n
        ends = (R[-1] == R[0]).tolist()
        varying = []
        for k in self._inputs:
            if ends[1 + k] and (R[:, 1 + k] == R[0, 1 + k]).all():
                xbar[k] = R[0, 1 + k]  # the exact value: x̃ ≡ 0
            else:
                varying.append(k)
        plan = self._plan_for(tuple(varying), inv_scale)
        q, v = plan.q, len(plan.inputs)
        x_shift = xbar[list(plan.inputs)][:, None]
        gram = np.zeros((q + C, q + C))
        dd = np.zeros(C)
        count = 0
        for s in starts:
            Rb, Nb = R[s : s + size], N[s : s + size]
            b = Rb.shape[0]
            Zb = Z[: q + C, :b]
            Zb[0] = 1.0
            np.subtract(Rb[:, plan.columns].T, x_shift, out=Zb[1 : 1 + v])
            for d0, d1, p0, row in plan.runs:
                np.multiply(Zb[p0 : p0 + d1 - d0], Zb[row], out=Zb[d0:d1])
            Nt = Zb[q:]
            np.subtract(Nb.T, n_mean[:, None], out=Nt)
            gram += Zb @ Zb.T
            # First differences of the centred rows: contiguous, and N − N̄ is exact
            # where the offset dominates (Sterbenz), so they are N's own differences.
            if self._D.shape[1] < b - 1:
                self._D = np.empty((C, b - 1))
            D = self._D[:, : b - 1]
            np.subtract(Nt[:, 1:], Nt[:, :-1], out=D)
            dd += row_dots(D)
            count += b
        finite = bool(np.isfinite(r_sum.sum() + gram.sum()))
        # A NaN or ±inf is refused by the caller: no warning from the products here.
        with np.errstate(invalid="ignore", over="ignore"):
            return (
                count,
                *self._transform(plan, gram, count, xbar * inv_scale, n_mean),
                dd,
                finite,
            )

    def _transform(
        self, plan: RowPlan, gram: np.ndarray, count: int, x: np.ndarray, n_mean: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """Mean and centred co-moment of z from the Gram matrix of [ψ, Ñ] over `count`
        samples, ψ centred on the scaled shift `x` and Ñ on `n_mean`."""
        # z = U·[ψ, Ñ] + [0, N̄] with U = diag(T, I): one product for every moment.
        U = plan.U
        U.flat[plan.flat] = plan.scaled_coef * self._steps.at(x)[plan.shift]
        sums = gram[0]
        mean = U @ (sums / count)  # sums[0] = count: a constant input keeps its value
        mean[self.n_features :] += n_mean
        s = sums[1:]
        M2 = gram[1:, 1:]
        M2 -= np.multiply.outer(s, s / count)  # centred: Σψψᵀ − Σψ·Σψᵀ/n; ψ_0 drops
        Uv = U[:, 1:]
        out = (Uv @ M2) @ Uv.T
        return mean, (out + out.T) * 0.5  # symmetric as a Gram matrix is
