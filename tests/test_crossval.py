"""Degree selection by leave-positions-out cross-validation."""

from __future__ import annotations

import numpy as np
import pytest
from strapcal.errors import StrapcalError
from strapcal.fit.accumulate import Accumulator
from strapcal.fit.channels import ChannelSpec, fit_stream
from strapcal.fit.crossval import DegreeScore, choose_degree, cross_validate, make_folds
from strapcal.fit.solve import solve_channel
from strapcal.service.features import evaluate, feature_set

G = 9.80665


def make_positions(
    rng: np.random.Generator, n_pos: int, n_per: int
) -> list[tuple[str, np.ndarray]]:
    """Random orientations × g, random rates (±3 rad/s) constant per position."""
    out = []
    for p in range(n_pos):
        u = rng.normal(size=3)
        u /= np.linalg.norm(u)
        w = rng.uniform(-3, 3, size=3)
        out.append((f"P{p + 1}", np.tile(np.r_[1.0, G * u, w], (n_per, 1))))
    return out


def simulate(rng, positions, feats, K, sigma=1.0):
    return [
        (n, R, evaluate(feats, R) @ K.T + sigma * rng.normal(size=(len(R), len(K))))
        for n, R in positions
    ]


def truth(rng: np.random.Generator, feats, C: int, nonlinear_size: float) -> np.ndarray:
    """Linear part ~10³ LSB per unit input; higher-degree terms `nonlinear_size` LSB
    per (rad/s)^d."""
    K = np.array(
        [
            [1e5]
            + list(rng.uniform(100, 1000, size=6))
            + [nonlinear_size * rng.uniform(0.5, 1) * rng.choice([-1, 1]) for _ in feats[7:]]
            for _ in range(C)
        ]
    )
    return K


SPEC = ChannelSpec("G1", "gyro", None, 3, ("w",))


@pytest.mark.parametrize("true_degree, expected", [(1, 1), (3, 3)])
def test_cv_finds_the_true_degree(true_degree, expected):
    rng = np.random.default_rng(true_degree)
    positions = make_positions(rng, 40, 100)
    feats = feature_set(true_degree, ("w",))
    K = truth(rng, feats, 2, 2.0)
    fits = fit_stream(simulate(rng, positions, feats, K), [SPEC, SPEC])
    for fit in fits:
        assert fit.degree == expected and fit.degree_source == "cross-validation"
        table = {s.degree: s for s in fit.degree_table}
        assert sorted(table) == [1, 2, 3] and all(s.identifiable for s in table.values())
        assert table[expected].rms_held_out < 1.1  # σ = 1 LSB
        if expected == 3:
            assert table[1].rms_held_out > 3 and table[2].rms_held_out > 1.2
        assert all(s.rms_in_sample <= s.rms_held_out for s in table.values())


def test_held_out_equals_brute_force_refit():
    rng = np.random.default_rng(5)
    positions = make_positions(rng, 20, 50)
    feats = feature_set(2, ("w",))
    K = truth(rng, feats, 1, 5.0)
    data = simulate(rng, positions, feats, K)
    acc = Accumulator(feats, 1)
    for name, R, N in data:
        acc.add(name, R, N)
    (score,) = cross_validate(acc, {0: {2: feats}}, cv_folds=3)[0]
    sse, n = 0.0, 0
    for fold in make_folds(acc.positions, 3):
        train = Accumulator(feats, 1, acc.input_scale)
        for name, R, N in data:
            if name not in fold:
                train.add(name, R, N)
        r = solve_channel(train.stats(), np.arange(len(feats)), feats, 0)
        for name, R, N in data:
            if name in fold:
                sse += float(np.sum((N[:, 0] - evaluate(feats, R) @ r.coefficients) ** 2))
                n += len(R)
    # Subtracted and re-accumulated moments differ by rounding, amplified by cond².
    assert score.rms_held_out == pytest.approx(np.sqrt(sse / n), rel=1e-7)
    full = solve_channel(acc.stats(), np.arange(len(feats)), feats, 0)
    assert score.rms_in_sample == pytest.approx(np.sqrt(full.rss / full.n_samples), rel=1e-9)


def test_fixed_degree_overrides_but_table_is_reported():
    rng = np.random.default_rng(6)
    positions = make_positions(rng, 30, 50)
    feats = feature_set(1)
    K = truth(rng, feats, 1, 0.0)
    spec = ChannelSpec("G1", "gyro", 2, 3, ("w",))
    (fit,) = fit_stream(simulate(rng, positions, feats, K), [spec])
    assert fit.degree == 2 and fit.degree_source == "service file"
    assert [s.degree for s in fit.degree_table] == [1, 2, 3]
    assert choose_degree(list(fit.degree_table)) == 1


def test_fold_that_loses_a_feature_is_not_identifiable():
    rng = np.random.default_rng(7)
    positions = make_positions(rng, 13, 20)  # 13 distinct R for 1 + 6 + 6 features
    feats = feature_set(2, ("w",))
    K = truth(rng, feature_set(1), 1, 0.0)
    acc = Accumulator(feats, 1)
    for name, R, N in simulate(rng, positions, feature_set(1), K):
        acc.add(name, R, N)
    scores = cross_validate(acc, {0: {1: feature_set(1), 2: feats}})[0]
    assert scores[0].identifiable
    assert not scores[1].identifiable and "without position(s) P" in scores[1].note
    assert np.isfinite(scores[1].rms_in_sample)  # all 13 positions do determine it
    assert choose_degree(scores) == 1


def _score(d: int, rms: float, ok: bool = True) -> DegreeScore:
    return DegreeScore(d, 7 * d, rms * 0.9, rms, ok)


def test_choose_degree_prefers_lower_within_two_percent():
    assert choose_degree([_score(1, 1.00), _score(2, 0.99), _score(3, 0.985)]) == 1
    assert choose_degree([_score(1, 1.00), _score(2, 0.97), _score(3, 0.965)]) == 2
    assert choose_degree([_score(1, 1.00), _score(2, 0.97), _score(3, 0.90)]) == 3
    assert choose_degree([_score(1, 1.0), _score(2, 0.5, ok=False)]) == 1
    assert choose_degree([_score(1, np.nan, ok=False)]) is None


def test_make_folds():
    names = [f"P{i}" for i in range(1, 8)]
    assert make_folds(names) == [(n,) for n in names]
    assert make_folds(names, 3) == [("P1", "P2", "P3"), ("P4", "P5"), ("P6", "P7")]
    assert make_folds(names, 10) == [(n,) for n in names]
    with pytest.raises(StrapcalError, match="cv-folds"):
        make_folds(names, 1)
    with pytest.raises(StrapcalError, match="at least 2 positions"):
        make_folds(["P1"])
