"""The stand directions the data's bias estimate gives up are chosen at the σ_b the
covariance uses, not at the datasheet's (strapcal.analysis.bias_projection, module doc).

A stand pattern worth projecting out against the datasheet's σ_b is noise-free
information thrown away against a bias 10× as large: chosen at the datasheet, reduced
bib's A1 kept 8 of 24 statics (ν ≈ 7) and its adequacy χ² failed in 14 of 60 runs.
"""

from __future__ import annotations

import numpy as np
from strapcal.analysis.bias_projection import StaticModel, reference
from strapcal.analysis.dof import moments_dof

N, FIT, PATTERNS = 24, 4, 14
DATASHEET = 1.0


def _model(rng: np.random.Generator) -> StaticModel:
    """24 statics; the fit leaves U = I − QQᵀ (4 directions fitted away); the stand
    leaves 14 directions of variance 4·σ_ds² each (more than the bias there at the
    datasheet's σ_b, 4 % of it at 10×); white noise 0.05·σ_ds² per static."""
    Q, _ = np.linalg.qr(rng.normal(size=(N, FIT)))
    unit = np.eye(N) - Q @ Q.T
    W, _ = np.linalg.qr(unit @ rng.normal(size=(N, PATTERNS)))
    stand = 4.0 * DATASHEET**2 * W @ W.T
    other = stand + 0.05 * DATASHEET**2 * unit
    return StaticModel(unit, other, stand, FIT + PATTERNS)


def _draws(model: StaticModel, sigma: float, count: int, seed: int) -> np.ndarray:
    """`count` draws of the statics' mean residuals r ~ N(0, σ²U + O)."""
    C = sigma**2 * model.unit + model.other
    lam, vec = np.linalg.eigh(C)
    root = vec * np.sqrt(np.clip(lam, 0.0, None))
    return np.random.default_rng(seed).normal(size=(count, N)) @ root.T


def _predicted_sd(model: StaticModel, M: np.ndarray, sigma: float) -> float:
    """sd(s²)/σ² of the estimate with projection M: √(2·tr((MC)²))/tr(MU)/σ²."""
    MC = M @ (sigma**2 * model.unit + model.other)
    return float(np.sqrt(2.0 * np.sum(MC * MC.T)) / np.sum(M * model.unit) / sigma**2)


def test_a_large_bias_keeps_the_statics_the_stand_part_no_longer_outweighs() -> None:
    model = _model(np.random.default_rng(3))
    keep = np.ones(N, dtype=bool)
    sigma = 10.0 * DATASHEET
    s2 = np.array([model.estimate(r, keep, DATASHEET) for r in _draws(model, sigma, 1500, 7)])
    ratio = s2 / sigma**2
    # The best M at the true σ_b: what the estimate should reach (module doc).
    best = _predicted_sd(model, model.projection(keep, sigma), sigma)
    at_datasheet = _predicted_sd(model, model.projection(keep, DATASHEET), sigma)
    assert at_datasheet > 1.5 * best, (at_datasheet, best)  # the case is the one meant
    sd = float(ratio.std(ddof=1))
    assert sd < 1.15 * best, (sd, best, at_datasheet)  # old code: sd ≈ at_datasheet
    se = sd / np.sqrt(ratio.size)
    assert abs(ratio.mean() - 1.0) < 4.0 * se, (ratio.mean(), se)
    # the dof printed for σ_b are those of the estimate made (2/Var of s²/σ_b²)
    nu = [moments_dof(model, keep, DATASHEET, float(s)) for s in s2[s2 > 0][:200]]
    assert abs(np.median(nu) / (2.0 / sd**2) - 1.0) < 0.3, (np.median(nu), 2.0 / sd**2)


def test_where_the_data_stay_below_the_datasheet_the_estimate_is_unchanged() -> None:
    model = _model(np.random.default_rng(4))
    keep = np.ones(N, dtype=bool)
    M = model.projection(keep, DATASHEET)  # the datasheet's choice (the old rule)
    den = float(np.sum(M * model.unit))
    below = 0
    for r in _draws(model, 0.7 * DATASHEET, 200, 8):
        old = (float(r @ M @ r) - float(np.sum(M * model.other))) / den
        if old <= DATASHEET**2:
            below += 1
            assert model.estimate(r, keep, DATASHEET) == old
            assert reference(DATASHEET, old) == DATASHEET
    assert below > 150
