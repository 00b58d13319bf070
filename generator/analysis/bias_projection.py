"""The bias instability from the data, with the stand's patterns projected out.

The data's σ_b² is a quadratic form of the static positions' mean residuals r
(strapcal.analysis.uncertainty): under the model r ~ N(0, C) over the statics with

    C = σ_b²·U + O,   U = (I − H)(I − H)ᵀ,   O = white ⊕ quantisation ⊕ stand

(H the fit's position-level hat matrix, strapcal.analysis.bias_moments; the white
part σ_w²·(N⁻¹ − X̄(XᵀX)⁻¹X̄ᵀ), the quantisation part q²·U, the stand part from
strapcal.analysis.stand_covariance). For any fixed symmetric M the method of moments

    s² = (rᵀ·M·r − tr(M·O)) / tr(M·U)                              (E[s²] = σ_b²)

is unbiased, with Var(rᵀMr) = 2·tr((M·C)²). M = I is the sum of squares used
before. It is unbiased but not steady: a stand error at a *turning* position moves
the fitted row K̂ by δK, and that leaves x̄_s·δK in every static's mean residual, one
pattern of a few dimensions drawn once per run. On bib's gyros the stand part of C
over the 146 statics has four eigenvalues of 20–58 σ_b² (σ_b = 10× the datasheet)
and the rest below 3e-4 σ_b², so rᵀr carries a four-degree-of-freedom χ² term: the
exact sd(s²)/σ_b² is 0.75–0.92 against 0.12 for the bias alone
(benchmarks/bias_variance.py). The common offsets leave almost nothing there.

So M projects out the stand part's leading eigen-directions over the statics:
M_k = I − V_k·V_kᵀ, k chosen to minimise the predicted relative variance
2·tr((M_k·C₀)²)/tr(M_k·U)² at the σ_b the covariance uses (C₀ = σ²·U + O,
σ = max(σ_datasheet, s), `reference`). k = 0 (the plain sum of squares) is one of the
candidates, so a plan with few statics, where each direction projected out costs a
degree of freedom the estimate needs, keeps the plain form; at most n − 2 of n statics
are given up.

Why at the σ the estimate gives and not at the datasheet's: the stand part is fixed
while the bias part grows as σ_b², so the directions worth giving up are fewer the
larger the bias. Chosen at the datasheet's σ_b under a bias 10× the datasheet, reduced
bib's A1 gave up 16 of its 24 statics (tr M = 8, ν_s ≈ 7) where A2, A3 kept 23 (ν_s ≈
21): s² then scatters so much that the adequacy χ² failed (p < 1e-3) in 14 of 60 runs
and A1's coefficients' mean z² was 1.4–1.9 (benchmarks/bias_bi10.py). k is the fixed
point reached from the datasheet upwards: k₀ chosen at σ_datasheet, s² taken with it,
k chosen again at max(σ_datasheet, s), until k repeats. Where s ≤ σ_datasheet at k₀
(the datasheet figure is what is used) nothing changes. The choice depends on the data
through s alone (one number); s² is then unbiased for each fixed k only, and its mean
over runs is measured by benchmarks/bias_bi10.py. A cycle of k's (none settles) takes
the cycle's largest s².

Where the fit estimates some of the stand's common offsets (strapcal.analysis.nuisance:
the joint design), their patterns over the statics (`fixed`, columns) are unknown
constants, not draws from a prior: M is then built in the complement of their span
(M·fixed = 0, whatever the offsets are), the choice of k as above inside it. s² stays
unbiased for any value of the estimated offsets, at the cost of one degree of freedom
per offset.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

# chdtrc(ν, t) is chi2.sf(t, ν) without importing scipy.stats (≈0.9 s): same values.
from scipy.special import chdtrc
from strapcal.analysis.position_means import position_means
from strapcal.analysis.spans import complement_basis
from strapcal.fit.accumulate import Accumulator

# At most this many statics are left out by the leave-one-out test (`bias_from_data`):
# more faults than that are a run to repeat, and their flags say so.
MAX_LEFT_OUT = 3


def reference(datasheet: float, s2: float) -> float:
    """The σ_b (reading units) the projection is chosen at for an estimate s²: the σ
    the covariance uses, max(datasheet, √s²) (module doc)."""
    return max(datasheet, float(np.sqrt(max(s2, 0.0))))


Basis = np.ndarray | None  # an orthonormal basis of the fixed patterns' complement


@dataclass(frozen=True)
class StaticModel:
    """The statics' mean-residual covariances under the model (module doc), over
    the fit's static rows: `unit` U per unit σ_b² (dimensionless), `other` O and
    its stand part `stand` (reading units²); `limit` the most directions projected
    out (the row's estimated coefficients and the common patterns); `fixed` (S, e)
    the patterns of the common offsets the fit estimates (module doc), None: none."""

    unit: np.ndarray
    other: np.ndarray
    stand: np.ndarray
    limit: int
    fixed: np.ndarray | None = None

    def _basis(self, keep: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, Basis]:
        """(U, O, V, B) over the statics `keep`: U and O in the complement of the
        `fixed` patterns (basis B; None: no fixed patterns), V the stand part's
        eigenvectors there, largest first."""
        S = np.ix_(keep, keep)
        U, T, Ot = self.unit[S], self.stand[S], self.other[S]
        B = None if self.fixed is None else complement_basis(self.fixed[keep])
        if B is not None:
            U, T, Ot = B.T @ U @ B, B.T @ T @ B, B.T @ Ot @ B
            if B.shape[1] == 0:
                return U, Ot, np.zeros((0, 0)), B
        lam, vec = np.linalg.eigh(T)
        return U, Ot, vec[:, np.argsort(lam)[::-1]], B

    def _best(self, U: np.ndarray, Ot: np.ndarray, V: np.ndarray, sigma: float) -> int:
        """The k that minimises the predicted relative variance of s² at σ_b = `sigma`
        (module doc), k at most `limit` (the patterns a shift of the row leaves span no
        more than its coefficients) and n − 2."""
        C = V.T @ (sigma**2 * U + Ot) @ V  # C₀ in the eigenbasis
        u = np.cumsum(np.diag(V.T @ U @ V))  # tr(P_k·U), P_k = V_k·V_kᵀ
        c2 = np.cumsum(np.sum(C * C, axis=1))  # tr(P_k·C₀²)
        # tr((M_k·C₀)²) = tr(C₀²) − 2·tr(P_k·C₀²) + ‖C₀[:k, :k]‖², all k at once
        inner = np.cumsum(np.cumsum(C * C, axis=0), axis=1).diagonal()
        best, best_var = 0, np.inf
        for k in range(0, max(0, min(self.limit, U.shape[0] - 2)) + 1):
            den = float(np.trace(U)) - (u[k - 1] if k else 0.0)
            if den <= 0.0:
                break
            square = c2[-1] - 2.0 * (c2[k - 1] if k else 0.0) + (inner[k - 1] if k else 0.0)
            var = 2.0 * float(square) / den**2  # Var(rᵀMr)/tr(MU)²
            if var < best_var:
                best, best_var = k, var
        return best

    @staticmethod
    def _matrix(V: np.ndarray, B: Basis, k: int) -> np.ndarray:
        """M_k = I − V_k·V_kᵀ over the statics kept (inside B's span where given)."""
        M = np.eye(V.shape[0]) - V[:, :k] @ V[:, :k].T
        return M if B is None else B @ M @ B.T

    def choice(self, keep: np.ndarray, sigma: float) -> int:
        """The number k of stand directions `projection` gives up at σ_b = `sigma`."""
        U, Ot, V, _ = self._basis(keep)
        return self._best(U, Ot, V, sigma) if V.shape[0] else 0

    def projection(self, keep: np.ndarray, sigma: float) -> np.ndarray:
        """M over the statics `keep` (bool, this model's order) with k chosen at
        σ_b = `sigma` (reading units; module doc); with `fixed` patterns, inside
        their complement (M·fixed = 0, n then the complement's dimension)."""
        U, Ot, V, B = self._basis(keep)
        if V.shape[0] == 0:
            return np.zeros((int(keep.sum()),) * 2)  # nothing left to estimate from
        return self._matrix(V, B, self._best(U, Ot, V, sigma))

    def estimate(self, r: np.ndarray, keep: np.ndarray, datasheet: float) -> float:
        """s² (reading units², may be < 0) of the module doc over the statics `keep`,
        `r` the statics' mean residuals (this model's order), k chosen at the σ_b
        the estimate itself gives (module doc: `reference`)."""
        S = np.ix_(keep, keep)
        x, unit, other = r[keep], self.unit[S], self.other[S]
        sigma, seen = datasheet, {}  # k → s² taken with it
        k = self.choice(keep, sigma)
        while k not in seen:  # the fixed point from the datasheet's σ_b upwards
            M = self.projection(keep, sigma)
            den = float(np.sum(M * unit))
            seen[k] = (float(x @ M @ x) - float(np.sum(M * other))) / den if den > 0.0 else 0.0
            sigma = reference(datasheet, seen[k])
            k = self.choice(keep, sigma)
        if k != list(seen)[-1]:
            # a cycle of k's (none settles): the cycle's largest estimate, so the σ
            # it gives is not the smallest the choice of k could make it
            cycle = list(seen)[list(seen).index(k) :]
            return max(seen[j] for j in cycle)
        return seen[k]

    def datasheet_test(self, r: np.ndarray, keep: np.ndarray, datasheet: float) -> float:
        """p-value of rᵀMr under σ_b = `datasheet` (the data exceed it when small):
        T/g ~ χ²_ν with g = tr((MC₀)²)/tr(MC₀), ν = tr(MC₀)²/tr((MC₀)²), Satterthwaite's
        scaled χ² (mean and variance exact); for M = I and a diagonal C₀ the plain χ²
        test of Σ r_s²/v_s is its special case with equal v_s."""
        M = self.projection(keep, datasheet)
        S = np.ix_(keep, keep)
        x = r[keep]
        MC = M @ (datasheet**2 * self.unit[S] + self.other[S])
        mean, square = float(np.trace(MC)), float(np.sum(MC * MC.T))
        if mean <= 0.0 or square <= 0.0:
            return 1.0
        g, dof = square / mean, mean**2 / square
        return float(chdtrc(dof, float(x @ M @ x) / g))


def bias_from_data(
    rbar: np.ndarray,
    base: np.ndarray,
    static: np.ndarray,
    model: StaticModel,
    datasheet: float,
    k: float,
    weights: np.ndarray | None = None,
) -> tuple[float, np.ndarray]:
    """The bias instability the static mean residuals `rbar` show beyond the model,
    reading units, by the method of moments with the stand's patterns projected out
    (module doc: `model` over the statics), and
    the static positions it was taken over. `base` is r̄_p's predicted variance
    without it, for the offset rule: a position failing it (|r̄| > k·σ,
    strapcal.fit.position_flags.reflag) is left out and the estimate taken again, so
    one fault does not widen the σ that would flag it (masking); where none fails, the
    worst one is tested against the σ the other statics give (leave-one-out), up to
    MAX_LEFT_OUT of them. `weights` (per row,
    strapcal.fit.bias_process) the share of σ_b² each position's mean keeps; None: 1."""
    dropped = np.zeros_like(static)  # left out by the leave-one-out test, for good

    def fitted(keep: np.ndarray) -> tuple[float, np.ndarray]:
        excess = model.estimate(rbar[static], keep[static], datasheet)
        data = float(np.sqrt(max(excess, 0.0)))
        bias2 = max(datasheet, data) ** 2
        return data, np.sqrt(base + (bias2 if weights is None else bias2 * weights))

    keep = static.copy()
    bias_data = 0.0
    settled: tuple[float, np.ndarray] | None = None  # before any leave-one-out drop
    for _ in range(5 * (MAX_LEFT_OUT + 1)):
        if keep.sum() <= 1:
            bias_data = 0.0
            break
        bias_data, sd = fitted(keep)
        new = static & ~dropped & (np.abs(rbar) <= k * sd)
        if not np.array_equal(new, keep):
            keep = new
            continue
        # One fault among S statics raises s² by ≈ r²/S: below k·σ for good when
        # S ≤ k² (24 statics, k = 5). Its externally studentised form, against the σ
        # the others give, is the test (leave-one-out; Cook & Weisberg 1982, §2.2).
        if not dropped.any():
            settled = (bias_data, keep)
        if dropped.sum() >= MAX_LEFT_OUT or keep.sum() <= 2:
            break
        worst = int(np.argmax(np.where(keep, np.abs(rbar) / sd, -np.inf)))
        trial = keep.copy()
        trial[worst] = False
        _, sd_out = fitted(trial)
        if abs(rbar[worst]) <= k * sd_out[worst]:
            break
        dropped[worst] = True
        keep = trial
    else:  # not settled: the estimate of the statics last kept
        bias_data = fitted(keep)[0] if keep.sum() > 1 else 0.0
    # More statics out than MAX_LEFT_OUT once one was dropped: not a few faults but a
    # misfit of the whole channel (a missing term), which the σ must keep and the χ²
    # reports; the statics as the offset rule alone left them.
    if settled is not None and dropped.any() and int((static & ~keep).sum()) > MAX_LEFT_OUT:
        return settled
    return bias_data, keep


def static_model(
    acc: Accumulator,
    cols: np.ndarray,
    inverse: np.ndarray,
    positions: Sequence[str],
    white: tuple[float, np.ndarray],
    quantisation: float,
    stand: tuple[np.ndarray, np.ndarray],
    weights: np.ndarray | None = None,
) -> StaticModel:
    """The StaticModel of the static rows `positions` (module doc): the fit over the
    accumulator's feature columns `cols` with (XᵀX)⁻¹ `inverse` (SI feature units);
    `white` (σ_w per sample, (S,) sample counts), `quantisation` q, `stand` the
    stand model's common patterns (k, S) and per-placement covariance (S, S) over
    those positions, reading units; `weights` (Q,) over the accumulator's positions
    the share w_p of σ_b² each mean keeps (strapcal.fit.bias_process; None: 1)."""
    means, counts, index = position_means(acc, cols, positions)
    return model_from_means(means, counts, index, inverse, white, quantisation, stand, weights)


def model_from_means(
    means: np.ndarray,
    counts: np.ndarray,
    index: np.ndarray,
    inverse: np.ndarray,
    white: tuple[float, np.ndarray],
    quantisation: float,
    stand: tuple[np.ndarray, np.ndarray],
    weights: np.ndarray | None = None,
) -> StaticModel:
    """static_model from every position's mean features `means` (Q, F) and sample
    counts (Q,), the statics at rows `index` of them (the rest as static_model). With
    `weights` W the bias part is U_W = (I − H)·W·(I − H)ᵀ (a Gauss–Markov bias: each
    mean keeps w_p·B², B the process σ); the quantisation floor keeps q²·U."""
    rows = means[index]  # (S, F) φ̄_s
    H = (rows @ inverse) @ (means * counts[:, None]).T  # (S, Q)
    Hs = H[:, index]
    unit = np.eye(len(index)) - Hs - Hs.T + H @ H.T  # [(I − H)(I − H)ᵀ]_SS
    sw, n = white
    white_cov = sw**2 * (np.diag(1.0 / n) - rows @ inverse @ rows.T)
    patterns, own = stand
    stand_cov = patterns.T @ patterns + own
    other = white_cov + quantisation**2 * unit + stand_cov
    if weights is not None:
        ws = weights[index]
        HW = Hs * ws[None, :]  # [H·W]_SS
        unit = np.diag(ws) - HW - HW.T + (H * weights[None, :]) @ H.T
    return StaticModel(unit, other, stand_cov, inverse.shape[0] + patterns.shape[0])
