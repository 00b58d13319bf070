"""The data's bias instability with the stand's patterns projected out
(strapcal.analysis.bias_projection, strapcal.analysis.bias_projection.bias_from_data).

A stand error at a turning position moves the fitted row and leaves the same few
patterns in every static's mean residual; the plain sum of squares took them for
scatter between positions.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from strapcal.analysis import bias_projection as BP
from strapcal.analysis.bias_projection import bias_from_data
from strapcal.analysis.montecarlo.runs import draw_stand_errors
from strapcal.analysis.uncertainty import combine
from strapcal.cli.demo import example_file
from strapcal.fit.channels import fit_channels, specs_from_service
from strapcal.fit.collect import collect
from strapcal.fit.tick_steps import with_tick_steps
from strapcal.model.kinematics import StandErrors
from strapcal.service.loader import load_service_file
from strapcal.simulate.inmemory import simulated_raw
from strapcal.simulate.truth import load_truth


def _model(rng: np.random.Generator, pattern: float) -> tuple[BP.StaticModel, np.ndarray]:
    """40 positions, 20 of them static, 5 features; a stand part of the statics'
    residuals x̄_S·Σ·x̄_Sᵀ·pattern² (a shift of the row) plus a small own part."""
    Q, S, F = 40, 20, 5
    means = rng.normal(size=(Q, F))
    means[:S, 3:] = 0.0  # statics see fewer inputs than turns: rank 3 there
    counts = rng.integers(50, 400, size=Q).astype(float)
    inv = np.linalg.inv((means * counts[:, None]).T @ means)
    idx = np.arange(S)
    xs = means[idx]
    shift = pattern**2 * xs @ np.diag([3.0, 2.0, 1.0, 1.0, 1.0]) @ xs.T
    own = np.diag(np.full(S, 0.01))
    model = BP.model_from_means(
        means, counts, idx, inv, (1.0, counts[idx]), 0.0, (np.zeros((0, S)), shift + own)
    )
    return model, np.linalg.cholesky(model.other + 1e-12 * np.eye(S))


def test_projected_estimate_is_unbiased_and_steady() -> None:
    rng = np.random.default_rng(3)
    model, Lo = _model(rng, pattern=3.0)
    S = model.unit.shape[0]
    Lu = np.linalg.cholesky(model.unit)
    keep = np.ones(S, dtype=bool)
    sigma_b, datasheet = 1.0, 0.3
    M = model.projection(keep, datasheet)
    assert round(float(np.trace(M))) == S - 3  # the three static directions go
    new, old = [], []
    for _ in range(2000):
        r = sigma_b * Lu @ rng.standard_normal(S) + Lo @ rng.standard_normal(S)
        new.append(model.estimate(r, keep, datasheet))
        old.append((r @ r - np.trace(model.other)) / np.trace(model.unit))
    new_a, old_a = np.array(new), np.array(old)
    for got in (new_a, old_a):  # both unbiased (E[s²] = σ_b²), within 4 standard errors
        assert abs(got.mean() - sigma_b**2) < 4 * got.std() / np.sqrt(got.size)
    assert new_a.std() < 0.25 * old_a.std()  # the pattern's χ² term is gone


def test_weak_pattern_and_few_statics_keep_the_plain_sum() -> None:
    model, _ = _model(np.random.default_rng(5), pattern=1e-4)
    keep = np.ones(model.unit.shape[0], dtype=bool)
    np.testing.assert_allclose(model.projection(keep, 1.0), np.eye(keep.size))
    few = np.zeros_like(keep)
    few[:2] = True  # two statics: nothing may be given up
    np.testing.assert_allclose(model.projection(few, 0.0), np.eye(2))


@pytest.mark.filterwarnings("error")
def test_stand_errors_alone_show_no_bias_instability() -> None:
    """bib, noise-free, only the per-placement stand errors of one draw: the data's
    σ_b of every gyro is ≈ 0; the plain sum of squares read up to 12× the datasheet.
    The reading step is set to 0: on noise-free data its Δ/√12 floor would hide
    the difference."""
    sf = load_service_file(str(example_file("bib", "service.xml")))
    truth = load_truth(str(example_file("bib", "truth.xml")), sf)
    specs = [dataclasses.replace(s, resolution=0.0) for s in specs_from_service(sf)]
    _, own = draw_stand_errors(sf, np.random.SeedSequence(4))
    truth = dataclasses.replace(truth, stand=StandErrors(), position_stand=own)
    raw = simulated_raw(sf, truth, 5, noise=False, quantise=False)
    data = collect(sf, raw, list(specs), quiet=True)
    specs = with_tick_steps(specs, data)
    static = [p.name for p in sf.plan.positions if p.kind == "static"]
    fits = [f for f in fit_channels(data.accumulator, specs, 2, sf.path, static)]
    gyros = [f for f in fits if f.kind == "gyro"]
    datasheet = {s.channel: s.position_bias for s in specs}
    _, new = combine(sf, data, gyros, specs)
    saved = BP.StaticModel.projection
    try:  # the estimate before: M = I, the plain sum of squares
        BP.StaticModel.projection = lambda self, keep, ds: np.eye(int(keep.sum()))  # type: ignore[method-assign]
        _, old = combine(sf, data, gyros, specs)
    finally:
        BP.StaticModel.projection = saved  # type: ignore[method-assign]
    for f in gyros:
        assert new[f.channel].bias_data <= 0.1 * datasheet[f.channel]
    assert max(old[f.channel].bias_data / datasheet[f.channel] for f in gyros) > 5.0


def test_masking_still_drops_a_fault() -> None:
    """One static position far off is left out of the estimate (offset rule, here at
    k = 3: with 20 statics a lone fault's own share of s keeps it inside 5σ)."""
    model, Lo = _model(np.random.default_rng(8), pattern=3.0)
    S = model.unit.shape[0]
    rng = np.random.default_rng(9)
    r = np.linalg.cholesky(model.unit) @ rng.standard_normal(S) + Lo @ rng.standard_normal(S)
    r[4] += 100.0
    base = np.diag(model.other).copy()
    static = np.ones(S, dtype=bool)
    s, kept = bias_from_data(r, base, static, model, 1.0, 3.0)
    assert not kept[4] and kept.sum() == S - 1
    assert s < 3.0  # the fault did not widen σ_b (it alone would give ≈ 100/√17 ≈ 24)
