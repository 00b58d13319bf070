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
"""

from __future__ import annotations

from math import comb

import numpy as np
from strapcal.fit.feature_plan import parent, unit
from strapcal.service.features import INPUTS, Feature


def _closure(features: tuple[Feature, ...]) -> list[Feature]:
    """Every monomial that divides a feature, by degree, the constant first."""
    seen: set[tuple[int, ...]] = set()
    for f in features:
        grid = np.indices([e + 1 for e in f.exponents]).reshape(len(INPUTS), -1).T
        seen.update(tuple(int(v) for v in a) for a in grid)
    return sorted((Feature(a) for a in seen), key=lambda f: (f.degree, f.exponents))


class _Rows:
    """The work rows for one set of varying inputs: ψ whose factors all vary."""

    def __init__(self, psi: list[Feature], varying: frozenset[int]) -> None:
        keep = [i for i, f in enumerate(psi) if all(k in varying for k in _support(f))]
        rows = {psi[i]: r for r, i in enumerate(keep)}
        self.index = np.array(keep)  # ψ rows → columns of T
        self.inputs = [(k, rows[unit(k)]) for k in sorted(varying) if unit(k) in rows]
        self.steps: list[tuple[int, int, int]] = []  # (row, parent row, input row)
        for f, r in rows.items():
            if f.degree >= 2:
                up, k = parent(f)
                self.steps.append((r, rows[up], rows[unit(k)]))


def _support(f: Feature) -> list[int]:
    return [k for k, e in enumerate(f.exponents) if e]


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
        self._psi = _closure(features)
        rows = {f: i for i, f in enumerate(self._psi)}
        self.n_features = len(features)
        self.n_channels = n_channels
        self.n_psi = len(self._psi)
        self.n_rows = self.n_psi + n_channels
        self._inputs = sorted({k for f in self._psi for k in _support(f)})
        self._rows: dict[frozenset[int], _Rows] = {}
        # T(x̄)'s non-zero entries: (feature j, ψ row i), C(e_j, α_i) and e_j − α_i.
        tj, ti, coef, powers = [], [], [], []
        for j, f in enumerate(features):
            for a in self._psi:
                if all(x <= e for x, e in zip(a.exponents, f.exponents)):
                    tj.append(j)
                    ti.append(rows[a])
                    coef.append(np.prod([comb(e, x) for x, e in zip(a.exponents, f.exponents)]))
                    powers.append([e - x for x, e in zip(a.exponents, f.exponents)])
        self._tj, self._ti = np.array(tj), np.array(ti)
        self._coef = np.array(coef, dtype=float)
        self._powers = np.array(powers, dtype=float)

    def transform(self, xbar: np.ndarray) -> np.ndarray:
        """T (features × ψ) at the shift x̄ (7 scaled inputs): φ̃ = T·ψ(x̃)."""
        T = np.zeros((self.n_features, self.n_psi))
        T[self._tj, self._ti] = self._coef * np.prod(xbar**self._powers, axis=1)
        return T

    def _plan_for(self, varying: frozenset[int]) -> _Rows:
        plan = self._rows.get(varying)
        if plan is None:
            plan = self._rows[varying] = _Rows(self._psi, varying)
        return plan

    def block(
        self,
        Z: np.ndarray,
        R: np.ndarray,
        N: np.ndarray,
        inv_scale: np.ndarray,
        ones: np.ndarray,
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Mean (m,) and centred co-moment (m, m) of z = [φ̃(R), N] over one block
        and Σ(ΔN)² (C,) within it: R (b, 7|8) input vectors (SI, leading 1), N (b, C)
        readings, Z (n_rows, b) and `ones` (b,) work space, `inv_scale` (7,) 1/s_k."""
        b = R.shape[0]
        r_mean = (ones @ R) / b
        xbar = np.zeros(len(INPUTS))
        varying = []
        for k in self._inputs:
            col = R[:, 1 + k]
            if col[-1] == col[0] and (col == col[0]).all():
                xbar[k] = col[0] * inv_scale[k]  # the exact value: x̃ ≡ 0
            else:
                varying.append(k)
                # The power-of-two scale is exact: x̄/s_k is the scaled input's mean.
                xbar[k] = r_mean[1 + k] * inv_scale[k]
        plan = self._plan_for(frozenset(varying))
        for k, row in plan.inputs:
            np.subtract(R[:, 1 + k], r_mean[1 + k], out=Z[row])
            Z[row] *= inv_scale[k]
        Z[0] = 1.0
        for dst, up, inp in plan.steps:
            np.multiply(Z[up], Z[inp], out=Z[dst])
        q, p, C = len(plan.index), self.n_features, self.n_channels
        Z = Z[: q + C]
        n_mean = (ones @ N) / b
        Nt = Z[q:]
        np.subtract(N.T, n_mean[:, None], out=Nt)
        Gram = Z @ Z.T
        sums = Gram[0].copy()
        M2 = Gram - np.outer(sums, sums / b)  # centred: Σψψᵀ − Σψ·Σψᵀ/b
        M2[0] = M2[:, 0] = 0.0  # the constant does not vary
        # z = U·[ψ, Ñ] + [0, N̄] with U = diag(T, I): one product for every moment.
        U = np.zeros((p + C, q + C))
        U[:p, :q] = self.transform(xbar)[:, plan.index]
        U[p:, q:] = np.eye(C)
        mean = U @ (sums / b)  # sums[0]/b = 1: a constant input keeps its exact value
        mean[p:] += n_mean
        out = U @ M2 @ U.T
        out = (out + out.T) * 0.5  # symmetric as a Gram matrix is
        # First differences of the centred rows: contiguous, and N − N̄ is exact
        # where the offset dominates (Sterbenz), so they are N's own differences.
        dd = np.empty(C)
        for c in range(C):
            d = Nt[c, 1:] - Nt[c, :-1]
            dd[c] = d @ d
        return mean, out, dd
