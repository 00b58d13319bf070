"""How a position's mean offset depends on its length, from the data (no τ_c stated).

Without a `<bias-correlation-time>` the regression takes the bias as constant within
a position, σ_b from the statics' scatter (strapcal.analysis.bias_projection). A bias
that decorrelates within a dwell (Gauss–Markov of correlation time τ_c: a mean over T
keeps B²·φ(T/τ_c), strapcal.fit.bias_process) or wanders (a rate random walk K
started with the position: K²·T/3) leaves a position's mean a variance that depends
on T, and on a plan whose turns are shorter or longer than its statics the statics'
σ_b is then wrong for the turns.

The model. Each position p's mean offset has the variance s²·g(T_p), g one of the
shapes

    constant  g = 1                      (today's model, τ_c = ∞)
    GM(τ)     g = φ(T/τ),  τ on a grid of GRID_POINTS from T_min/GRID_BELOW to
              T_max·GRID_ABOVE (log spaced)
    walk      g = T/T_med                 (K² = 3·s²/T_med)

The mean residuals r̄ of ALL positions (statics and turns), each with its exact share
of the fit (U_g = (I − H)·G·(I − H)ᵀ as in strapcal.analysis.bias_moments) and the
rest O = white ⊕ quantisation ⊕ stand as the statics' model has it (the turns'
stand misfit through the stand covariance, common patterns and own part), are
Gaussian r̄ ~ N(0, s²·U_g + O). In the residual space (the range of (I − H)(I − H)ᵀ,
where r̄ lives: a restricted likelihood, so s² carries no first-order bias from the
fitted coefficients) the log-likelihood, O whitened and U_g diagonalised (λ_i, y_i),

    ℓ_g(s²) = −½·Σ_i [log(1 + s²λ_i) + y_i²/(1 + s²λ_i)]

is maximised over s² ≥ 0 per shape (profile likelihood), Fisher's information
½·Σ(λ_i/(1 + s²λ_i))² giving ν_g = s⁴·Σ(λ_i/(1 + s²λ_i))² (Satterthwaite's ν of ŝ²:
2·s⁴/Var, GUM G.4).

The rule (identifiability and GUM 4.3's conservative limit). A shape is excluded
when 2·(ℓ_best − ℓ_g) > EXCLUDE (χ²₁ at 99 %, the likelihood-ratio test of one
shape parameter). The data may then leave several shapes standing — always all of
them when every position has the same length, nearly so when the lengths differ
little — and the σ must not rest on the one that makes it smallest. Each position
therefore gets the envelope max_g ŝ_g²·g(T_p) over the shapes left standing. Every
parameter's variance Σ_p v_p·s_p·s_pᵀ grows with every v_p, so the envelope's
covariance bounds that of every shape the data do not exclude, for every parameter
at once. Where the constant shape is not excluded the statics' σ_b (today's value)
stays a floor, so the σ never falls below today's where the data cannot tell; where
it is excluded, the datasheet's σ_b stays the floor. A plan whose positions span
less than MIN_RATIO in length, or with fewer than MIN_DOF residual dimensions,
cannot tell the shapes apart at all: no model (today's behaviour). τ_c is reported
as the data's (source "data") only when the best shape is GM(τ) and the constant
shape is excluded. The dof of the data's part is the smallest ν_g over the shapes
the envelope takes from, statics and turns both contributing.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize_scalar
from strapcal.analysis.bias_projection import static_model
from strapcal.fit.accumulate import Accumulator
from strapcal.fit.bias_process import mean_share

GRID_POINTS = 13  # GM τ values (log spaced)
GRID_BELOW = 10.0  # τ from the shortest position over this ...
GRID_ABOVE = 10.0  # ... to the longest times this
EXCLUDE = 6.635  # χ²₁ at 99 %: a shape this far (2Δℓ) below the best is excluded
MIN_RATIO = 1.5  # the longest position at least this times the shortest
MIN_DOF = 5  # residual dimensions needed to compare shapes at all
RANK_TOL = 1e-8  # eigenvalues of (I − H)(I − H)ᵀ below this × the largest: fitted away
LOG_SPAN = 14.0  # s²·mean(λ) searched over e^{±LOG_SPAN}


@dataclass(frozen=True)
class Shape:
    """One shape g of the module doc: `kind` constant / gauss-markov / random-walk,
    `tau` its τ_c (s; inf unless GM), `share` g over the accumulator's positions
    (dimensionless), `scale2` the maximum-likelihood s² (reading units²), `loglik`
    ℓ at it, `dof` ν of ŝ² (Fisher, module doc)."""

    kind: str
    tau: float
    share: np.ndarray
    scale2: float
    loglik: float
    dof: float


@dataclass(frozen=True)
class LengthModel:
    """The shapes compared (module doc) and those the data leave standing."""

    shapes: tuple[Shape, ...]
    kept: tuple[Shape, ...]

    @property
    def best(self) -> Shape:
        """The shape of largest likelihood."""
        return max(self.shapes, key=lambda s: s.loglik)

    @property
    def constant_excluded(self) -> bool:
        """True when the data exclude a position-constant offset (module doc)."""
        return all(s.kind != "constant" for s in self.kept)

    @property
    def tau(self) -> float:
        """τ_c the data show (s): the best shape's, if GM and the constant excluded;
        inf otherwise."""
        b = self.best
        return b.tau if (b.kind == "gauss-markov" and self.constant_excluded) else math.inf

    def envelope(self) -> np.ndarray:
        """max over the shapes left standing of ŝ²·g per accumulator position,
        reading units² (module doc)."""
        return np.max([s.scale2 * s.share for s in self.kept], axis=0)

    def dof(self, floor: float) -> float:
        """ν of the envelope above `floor` (reading units²): the smallest ν_g of the
        shapes it takes from anywhere above the floor; inf where none does."""
        env = self.envelope()
        used = [s for s in self.kept if np.any((s.scale2 * s.share >= env) & (env > floor))]
        return min((s.dof for s in used), default=math.inf)


def shapes_for(lengths: np.ndarray) -> list[tuple[str, float, np.ndarray]]:
    """(kind, τ, g) of every shape of the module doc for the position lengths
    `lengths` (s, every accumulator position), g dimensionless."""
    lo, hi = float(np.min(lengths)), float(np.max(lengths))
    taus = np.geomspace(lo / GRID_BELOW, hi * GRID_ABOVE, GRID_POINTS)
    out = [("constant", math.inf, np.ones_like(lengths))]
    out += [("gauss-markov", float(t), mean_share(lengths / t)) for t in taus]
    out.append(("random-walk", math.inf, lengths / float(np.median(lengths))))
    return out


def length_model(
    means: np.ndarray,
    counts: np.ndarray,
    index: np.ndarray,
    inverse: np.ndarray,
    other: np.ndarray,
    rbar: np.ndarray,
    sample_rate: float,
) -> LengthModel | None:
    """The LengthModel of the mean residuals `rbar` (reading units) of the fit's rows
    `index` into every position's mean features `means` (Q, F, SI) and sample counts
    `counts` (Q,), (XᵀX)⁻¹ `inverse`; `other` (R, R) what white noise, quantisation
    and the stand leave in those means (reading units², strapcal.analysis.
    bias_projection's O over every row), `sample_rate` Hz. None where the plan cannot
    tell the shapes apart (module doc)."""
    lengths = np.asarray(counts, dtype=float) / sample_rate
    rows_len = lengths[index]
    if rows_len.max() < MIN_RATIO * rows_len.min():
        return None
    rows = means[index]
    H = (rows @ inverse) @ (means * counts[:, None]).T  # (R, Q), bias_moments' hat
    Hs = H[:, index]
    lam0, vec0 = np.linalg.eigh(np.eye(len(index)) - Hs - Hs.T + H @ H.T)
    basis = vec0[:, lam0 > RANK_TOL * lam0.max()]
    if basis.shape[1] < MIN_DOF:
        return None
    cov = basis.T @ other @ basis
    cov = 0.5 * (cov + cov.T)
    L = np.linalg.cholesky(cov + 1e-12 * np.trace(cov) / len(cov) * np.eye(len(cov)))
    z = np.linalg.solve(L, basis.T @ rbar)
    shapes = []
    for kind, tau, g in shapes_for(lengths):
        HG = Hs * g[index][None, :]
        U = np.diag(g[index]) - HG - HG.T + (H * g[None, :]) @ H.T  # (I − H)G(I − H)ᵀ
        Lu = np.linalg.solve(L, basis.T @ U @ basis)
        A = np.linalg.solve(L, Lu.T)  # L⁻¹·U_r·L⁻ᵀ
        lam, vec = np.linalg.eigh(0.5 * (A + A.T))
        lam = np.maximum(lam, 0.0)
        y2 = (vec.T @ z) ** 2
        s2, ll = _profile(lam, y2)
        dof = s2**2 * float(np.sum((lam / (1.0 + s2 * lam)) ** 2)) if s2 > 0 else math.inf
        shapes.append(Shape(kind, tau, g, s2, ll, dof))
    best = max(s.loglik for s in shapes)
    kept = tuple(s for s in shapes if 2.0 * (best - s.loglik) <= EXCLUDE)
    return LengthModel(tuple(shapes), kept)


def _profile(lam: np.ndarray, y2: np.ndarray) -> tuple[float, float]:
    """(ŝ², ℓ(ŝ²)) maximising the module doc's ℓ over s² ≥ 0, for the whitened
    eigenvalues `lam` and squared coordinates `y2`."""

    def minus(s2: float) -> float:
        d = 1.0 + s2 * lam
        return 0.5 * float(np.sum(np.log(d) + y2 / d))

    top = float(np.mean(lam))
    if top <= 0.0:
        return 0.0, -minus(0.0)
    res = minimize_scalar(
        lambda u: minus(math.exp(u) / top),
        bounds=(-LOG_SPAN, LOG_SPAN),
        method="bounded",
        options={"xatol": 1e-6},
    )
    s2 = math.exp(float(res.x)) / top
    at0 = minus(0.0)
    if at0 <= float(res.fun):
        return 0.0, -at0
    return s2, -float(res.fun)


def data_shares(
    acc: Accumulator,
    cols: np.ndarray,
    inverse: np.ndarray,
    positions: Sequence[str],
    white: tuple[float, np.ndarray],
    quantisation: float,
    stand: tuple[np.ndarray, np.ndarray],
    rbar: np.ndarray,
    sample_rate: float,
    floors: tuple[float, float],
) -> tuple[np.ndarray, float, float] | None:
    """Per accumulator position the variance v_p + q² of its mean offset (reading
    units²) by the module doc's rule, the τ_c the data show (s, inf: none) and the ν
    of the data's part; None where today's model stands unchanged (no model, or the
    envelope nowhere above the statics' σ_b² with the constant shape standing).
    `positions`, `white`, `quantisation` and `stand` as strapcal.analysis.
    bias_projection.static_model has them, here over every row of the fit; `rbar`
    those rows' mean residuals; `floors` (σ_b used today, the datasheet's σ_b)."""
    names = list(acc.positions)
    scale = acc.feature_scale[cols]
    means = np.array([acc.position(p).mean[cols] * scale for p in names])
    counts = np.array([acc.position(p).count for p in names], dtype=float)
    index = np.array([names.index(p) for p in positions], dtype=int)
    other = static_model(acc, cols, inverse, positions, white, quantisation, stand).other
    model = length_model(means, counts, index, inverse, other, rbar, sample_rate)
    if model is None:
        return None
    today, datasheet = floors
    env = model.envelope()
    if not model.constant_excluded:
        if not np.any(env > today**2):
            return None
        floor = today**2
    else:
        floor = datasheet**2
    return np.maximum(env, floor) + quantisation**2, model.tau, model.dof(floor)
