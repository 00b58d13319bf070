"""Degree selection by leave-positions-out cross-validation (SPEC §4).

All folds come from the one union accumulator: a fold's training statistics are
the totals minus the held-out positions' moments (`moments.remove`), and the
held-out error is the held-out positions' own residual sum of squares under the
fold's coefficients (`solve.position_residuals`). No sample is read twice.

Holding out whole positions, not random samples, is what tests a degree: samples
of one position share their input vector, so a sample-wise split would reward a
model that merely memorises positions.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from strapcal.errors import StrapcalError
from strapcal.fit.accumulate import Accumulator
from strapcal.fit.moments import NormalStats, remove
from strapcal.fit.solve import coefficients, factor, position_residuals, solve_channels
from strapcal.service.features import Feature

DEGREE_TOLERANCE = 0.02  # a higher degree must beat the lower by more than 2 %


@dataclass(frozen=True)
class DegreeScore:
    """Cross-validation of one channel at one degree. RMS in reading units:
    in-sample √(RSS/n) of the fit on all positions, held-out √(Σ SSE_fold / n).
    Not identifiable: the plan (or some fold of it) cannot determine the set;
    `note` says why."""

    degree: int
    n_features: int
    rms_in_sample: float
    rms_held_out: float
    identifiable: bool
    note: str = ""


def make_folds(
    positions: Sequence[str], cv_folds: int = 0, source: str = ""
) -> list[tuple[str, ...]]:
    """The held-out position groups: one per position for `cv_folds` 0 (leave one
    position out), else `cv_folds` contiguous groups in plan order."""
    where = "model: cv-folds"
    if len(positions) < 2:
        raise StrapcalError(source, where, "cross-validation needs at least 2 positions")
    if cv_folds == 0 or cv_folds >= len(positions):
        return [(p,) for p in positions]
    if cv_folds < 2:
        raise StrapcalError(
            source, where, f"cv-folds is {cv_folds}: use 0 (leave one position out) or at least 2"
        )
    groups = np.array_split(np.arange(len(positions)), cv_folds)
    return [tuple(positions[i] for i in g) for g in groups]


def choose_degree(scores: Sequence[DegreeScore], tolerance: float = DEGREE_TOLERANCE) -> int | None:
    """The lowest identifiable degree whose held-out RMS is within `tolerance`
    (relative) of the best held-out RMS: a higher degree is chosen only when it
    improves the held-out error by more than ~2 % over every lower one that is
    kept. None if no degree is identifiable."""
    ok = [s for s in scores if s.identifiable and np.isfinite(s.rms_held_out)]
    if not ok:
        return None
    best = min(s.rms_held_out for s in ok)
    return min(s.degree for s in ok if s.rms_held_out <= best * (1.0 + tolerance))


def _groups(
    candidates: Mapping[int, Mapping[int, tuple[Feature, ...]]],
) -> dict[tuple[Feature, ...], list[tuple[int, int]]]:
    """Channels (and their degree) sharing one feature set share one factorisation."""
    out: dict[tuple[Feature, ...], list[tuple[int, int]]] = {}
    for channel, by_degree in candidates.items():
        for degree, feats in by_degree.items():
            out.setdefault(tuple(feats), []).append((channel, degree))
    return out


def _held_out(
    acc: Accumulator,
    folds: list[tuple[str, ...]],
    train: list[NormalStats],
    feats: tuple[Feature, ...],
    channels: list[int],
) -> tuple[np.ndarray, str]:
    """Held-out RMS per channel of one feature set; inf and a note if a fold's
    training positions cannot determine it."""
    cols = acc.columns(feats)
    const = next((j for j, f in enumerate(feats) if f.degree == 0), None)
    sse, n = np.zeros(len(channels)), 0
    for fold, st in zip(folds, train):
        try:
            K = coefficients(factor(st, cols, const), channels)
        except np.linalg.LinAlgError:
            return np.full(len(channels), np.inf), (
                f"without position(s) {', '.join(fold)} the set is undetermined"
            )
        for name in fold:
            part = acc.position(name)
            sse += position_residuals(part, cols, st.n_features, channels, K)[1]
            n += part.count
    return np.sqrt(sse / n), ""


def cross_validate(
    acc: Accumulator,
    candidates: Mapping[int, Mapping[int, tuple[Feature, ...]]],
    cv_folds: int = 0,
    source: str = "",
    total: NormalStats | None = None,
) -> dict[int, list[DegreeScore]]:
    """Score every candidate feature set: `candidates[channel][degree]` = features
    (a subset of the union). Returns, per channel, the scores in degree order.
    `total`: `acc.stats()`, if the caller has it already."""
    total = acc.stats() if total is None else total
    folds = make_folds(acc.positions, cv_folds, source)
    train = [remove(total, acc.stats(f)) for f in folds]
    scores: dict[int, list[DegreeScore]] = {c: [] for c in candidates}
    for feats, members in _groups(candidates).items():
        channels = [c for c, _ in members]
        cols = acc.columns(feats)
        try:
            fits = solve_channels(total, cols, feats, channels, source)
        except StrapcalError as exc:
            for c, d in members:
                scores[c].append(DegreeScore(d, len(feats), np.nan, np.nan, False, exc.reason))
            continue
        held, note = _held_out(acc, folds, train, feats, channels)
        for (c, d), fit, h in zip(members, fits, held):
            rms_in = float(np.sqrt(fit.rss / fit.n_samples))
            scores[c].append(DegreeScore(d, len(feats), rms_in, float(h), not note, note))
    for c in scores:
        scores[c].sort(key=lambda s: s.degree)
    return scores
