"""The stand errors' covariance of a regression row, under the service file's
stand-error model (strapcal.service.stand_model).

Data made on a stand whose parameter s is off by δs, fitted with the nominal design
X, moves the row by δK = (XᵀWX)⁻¹XᵀW·b_s·δs, b_s = (∂X/∂s)·K the change of each
row's prediction per unit of s (linearised; `strapcal.analysis.plan_design`).

* common offset: one δs for the run, var = f_c·δs²:
  C_c = Σ_s f_c,s·δs²·g_s g_sᵀ with g_s = (XᵀWX)⁻¹XᵀW b_s;
* independent per position: δs_p at each position p, var = f_i·δs²:
  C_i = Σ_s f_i,s·δs²·Σ_p g_ps g_psᵀ, g_ps = (XᵀWX)⁻¹X_pᵀW_p b_s,p.

A temperature-reading error δT (strapcal.service.temperature_accuracy: the T the fit
reads is off the device's) acts the same way with b_T = (∂X/∂T)·K, ∂R/∂T the
design's `dT`, under its own common / per-position split; it is kept apart
(`temperature`) so the budget shows it as its own part (GUM 5.1.2).

Where the turns' rates rest on the fitted sample clock (`Stand.clock_rate`), the rate
source is that clock's error: one common error, a Type A estimate with its own ν
(`Stand.clock_dof`). It stays in `common`, and is also kept as `clock` so the
Welch–Satterthwaite can give it that ν (strapcal.fit.parameter_dof).

The same propagation gives the part of each position's mean residual that the
stand errors leave (what the fit cannot absorb): the outlier flags and the
model-adequacy check expect it. All in reading units (K per feature unit).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from strapcal.analysis.design_products import shared_position_sums, stand_response
from strapcal.analysis.plan_design import PlanDesign, PositionSums, clock_dof
from strapcal.results import STAND_PARAMETERS
from strapcal.service import ServiceFile
from strapcal.service.features import Feature
from strapcal.service.stand_model import stand_split


@dataclass(frozen=True)
class StandCovariance:
    """`common` and `per_position` (F, F): the row's covariance from the two parts of
    the stand model; `residual_var` (P,): the variance of each plan position's mean
    residual that the stand errors and the temperature-reading error leave, reading
    units²; `temperature` (F, F): the temperature-reading error's covariance (both of
    its parts), None where it is 0 or the row has no T; `common_patterns` (k, P): the
    mean residuals one 1σ common offset of each source leaves (the same in every
    position's share of one draw: a pattern, not scatter), and `own_residual` (P, P):
    the per-position errors' covariance of the mean residuals
    (strapcal.analysis.bias_projection)."""

    common: np.ndarray
    per_position: np.ndarray
    residual_var: np.ndarray
    common_patterns: np.ndarray
    own_residual: np.ndarray
    temperature: np.ndarray | None = None
    clock: np.ndarray | None = None

    @property
    def total(self) -> np.ndarray:
        """common + per_position (+ temperature where there is one)."""
        out = self.common + self.per_position
        return out if self.temperature is None else out + self.temperature


def stand_covariance(
    service: ServiceFile,
    design: PlanDesign,
    features: Sequence[Feature],
    coefficients: np.ndarray,
    where: str = "",
    fixed: Sequence[str] = (),
) -> StandCovariance:
    """The stand errors' covariance of the row `coefficients` over `features`
    (module doc), at the stand's 1σ accuracies and error model."""
    feats = tuple(features)
    K = np.asarray(coefficients, dtype=float)
    ps = shared_position_sums(design, feats, where, fixed)
    acc = service.stand.accuracy
    F = len(feats)
    common, indep = np.zeros((F, F)), np.zeros((F, F))
    n_pos = ps.starts.shape[0]
    resid = np.zeros(n_pos)
    patterns: list[np.ndarray] = []
    own = np.zeros((n_pos, n_pos))
    clock = None
    for s, name in enumerate(STAND_PARAMETERS):
        delta = float(getattr(acc, name))
        if delta == 0.0 or not np.any(design.dR[s]):
            continue
        b = stand_response(design, feats, K, s)  # (m,)
        fc, fi = stand_split(service.stand, name)
        into = common
        if name == "rate" and clock_dof(service) is not None:  # kept apart too, for its ν
            clock = into = np.zeros((F, F))
        _one_source(ps, b, fc * delta**2, fi * delta**2, (into, indep, resid, patterns, own))
        if into is clock:
            common += clock
    temperature = None
    t_acc = service.stand.temperature_accuracy
    if t_acc.sigma > 0.0 and design.dT is not None:
        b = stand_response(design, feats, K, None)  # (m,): ∂X/∂T·K per K
        fc, fi = t_acc.variance_split()
        t_common, t_indep = np.zeros((F, F)), np.zeros((F, F))
        _one_source(
            ps,
            b,
            fc * t_acc.sigma**2,
            fi * t_acc.sigma**2,
            (t_common, t_indep, resid, patterns, own),
        )
        temperature = t_common + t_indep
    shaped = np.array(patterns).reshape(len(patterns), n_pos)
    return StandCovariance(common, indep, resid, shaped, own, temperature, clock)


def _one_source(
    ps: PositionSums,
    b: np.ndarray,
    var_common: float,
    var_position: float,
    into: tuple[np.ndarray, np.ndarray, np.ndarray, list[np.ndarray], np.ndarray],
) -> None:
    """Add one error source's (common, per-position) (F, F) covariance, (P,) residual
    variance, common residual pattern and (P, P) per-position residual covariance to
    `into`, in place; a unit of the source moves the rows'
    prediction by `b` (m,); `var_*` the variances of its common offset and of its
    independent per-position error (module doc)."""
    common, indep, resid, patterns, own = into
    w, starts, counts, xbar = ps.w, ps.starts, ps.counts, ps.xbar
    bbar = np.add.reduceat(w * b, starts) / counts  # (P,) mean change per position
    G = ps.gain(b)  # (P, F): g_ps
    g = G.sum(axis=0)  # common offset: all positions move together
    if var_common:
        common += var_common * np.outer(g, g)
        r = bbar - xbar @ g  # residual the common offset leaves at each position
        resid += var_common * r**2
        patterns.append(np.sqrt(var_common) * r)
    if var_position:
        indep += var_position * (G.T @ G)
        # δs_q at position q: residual at p is δ_pq·b̄_p − x̄_p·g_q.
        Rm = np.diag(bbar) - xbar @ G.T  # (P, P): [p, q]
        resid += var_position * np.sum(Rm**2, axis=1)
        own += var_position * (Rm @ Rm.T)
