"""Drift of one parameter over a unit's calibrations, by weighted least squares.

Model value(t) = a + b·(t − t̄), t in years, weights 1/σᵢ² from each calibration's
stated standard uncertainty; t̄ is the weighted mean time, so â and b̂ are
uncorrelated. u(b̂)² = 1 / Σ wᵢ(tᵢ − t̄)² (GUM H.3, the covariance (XᵀWX)⁻¹ with
known σᵢ; not rescaled by χ², which is printed beside it as a consistency check).
The prediction at the next due date carries u² = u(â)² + (t_due − t̄)² u(b̂)².

Verdict at the due date, against |value − nominal| ≤ tolerance:
  "leaves"  the predicted value itself is outside the tolerance;
  "at risk" the predicted value ± k·u (k = 2) reaches outside it;
  "stays"   otherwise.
"""

from __future__ import annotations

import datetime as dt
import math
from dataclasses import dataclass

import numpy as np
from strapcal.archive.records import COVERAGE_K, CalibrationRecord

DAYS_PER_YEAR = 365.25


@dataclass(frozen=True)
class Drift:
    """Drift of one parameter: `rate` and its standard uncertainty `sigma_rate` in
    unit per year; `chi2_dof` the reduced χ² of the fit (None: no degrees of
    freedom); the prediction at `due_date` with its standard uncertainty; the
    verdict "leaves", "at risk", "stays" or "" (no tolerance)."""

    channel: str
    name: str
    unit: str
    n: int
    rate: float
    sigma_rate: float
    chi2_dof: float | None
    due_date: dt.date
    predicted: float
    sigma_predicted: float
    nominal: float
    tolerance: float | None
    verdict: str


def years(dates: list[dt.date], origin: dt.date) -> np.ndarray:
    """Dates as years since `origin` (Julian years of 365.25 days)."""
    return np.array([(d - origin).days / DAYS_PER_YEAR for d in dates])


def weighted_line(
    t: np.ndarray, y: np.ndarray, sigma: np.ndarray
) -> tuple[float, float, float, float, float, float | None]:
    """Weighted LS line through (t, y ± σ): (t̄, a, u(a), b, u(b), χ²/ν). Needs ≥ 2
    distinct times and σ > 0."""
    w = 1.0 / sigma**2
    t_bar = float(np.sum(w * t) / np.sum(w))
    dt_ = t - t_bar
    s_tt = float(np.sum(w * dt_**2))
    a = float(np.sum(w * y) / np.sum(w))
    b = float(np.sum(w * dt_ * y) / s_tt)
    u_a = math.sqrt(1.0 / float(np.sum(w)))
    u_b = math.sqrt(1.0 / s_tt)
    dof = len(t) - 2
    chi2 = float(np.sum(w * (y - a - b * dt_) ** 2))
    return t_bar, a, u_a, b, u_b, (chi2 / dof if dof > 0 else None)


def _verdict(predicted: float, u: float, nominal: float, tol: float | None) -> str:
    if tol is None:
        return ""
    off = abs(predicted - nominal)
    if off > tol:
        return "leaves"
    if off + COVERAGE_K * u > tol:
        return "at risk"
    return "stays"


def drifts(history: list[CalibrationRecord]) -> list[Drift]:
    """The drift of every parameter over `history` (oldest first), predicted to the
    due date of the newest calibration. Parameters seen in fewer than two
    calibrations on distinct dates, or with σ ≤ 0, get no drift."""
    if len(history) < 2:
        return []
    origin = history[0].test_date
    due = history[-1].due_date
    keys = list(dict.fromkeys((p.channel, p.name) for p in history[-1].parameters))
    out = []
    for channel, name in keys:
        points = []
        for rec in history:
            try:
                points.append((rec.test_date, rec.parameter(channel, name)))
            except KeyError:
                continue
        sig = np.array([p.sigma for _, p in points])
        dates = [d for d, _ in points]
        if len(set(dates)) < 2 or not np.all(np.isfinite(sig)) or np.any(sig <= 0):
            continue
        t = years(dates, origin)
        y = np.array([p.value for _, p in points])
        t_bar, a, u_a, b, u_b, chi2 = weighted_line(t, y, sig)
        t_due = (due - origin).days / DAYS_PER_YEAR
        pred = a + b * (t_due - t_bar)
        u_pred = math.hypot(u_a, (t_due - t_bar) * u_b)
        last = points[-1][1]
        out.append(
            Drift(
                channel, name, last.unit, len(points), b, u_b, chi2, due, pred, u_pred,
                last.nominal, last.tolerance,
                _verdict(pred, u_pred, last.nominal, last.tolerance),
            )
        )  # fmt: skip
    return out
