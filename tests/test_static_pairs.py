"""The deletion F tests of the Earth-rate swap check (`strapcal.fit.static_pairs`):
the drop is the refit's, the limits the F distribution's, the rate of refusing pure
noise at most α whatever its scale, and a swap planted in a run with 10× the
datasheet bias instability is still refused."""

from __future__ import annotations

import dataclasses
import itertools

import numpy as np
import pytest
from scipy.stats import f as f_dist
from strapcal.errors import StrapcalError
from strapcal.fit.channels import specs_from_service
from strapcal.fit.collect import collect
from strapcal.fit.static_pairs import ALPHA, f1_limit, f2_limit, worst_pair
from strapcal.fit.static_rates import check_static_rates
from strapcal.simulate.inmemory import simulated_raw
from test_truth_recovery import example

P = 24


def _columns(rng: np.random.Generator) -> np.ndarray:
    return np.column_stack([np.ones(P), rng.normal(size=(P, 6))])


def test_the_limits_are_the_f_distributions() -> None:
    for nu in (3, 15, 137):
        for alpha in (1e-3, 1e-7):
            assert f2_limit(alpha, nu) == pytest.approx(2 * f_dist.isf(alpha, 2, nu), rel=1e-9)
            assert f1_limit(alpha, nu) == pytest.approx(f_dist.isf(alpha, 1, nu), rel=1e-7)


def test_the_drop_is_the_refits() -> None:
    """F_s from the hat matrix, for every single static and pair, equals deleting the
    set and fitting again; the verdict is the set most above its limit."""
    rng = np.random.default_rng(3)
    A = _columns(rng)
    y = rng.normal(size=(2, P)) * 4.0
    sigma = rng.uniform(0.5, 1.5, size=(2, P))
    got = worst_pair(A, y, sigma, np.array([True, True]))
    sets = [(i,) for i in range(P)] + list(itertools.combinations(range(P), 2))
    best = (0.0, 0.0, (), 0)
    for c, s in itertools.product(range(2), sets):
        Aw, yw = A / sigma[c][:, None], y[c] / sigma[c]
        keep = np.ones(P, dtype=bool)
        keep[list(s)] = False
        nu = P - A.shape[1] - len(s)
        full = np.sum((yw - Aw @ np.linalg.lstsq(Aw, yw)[0]) ** 2)
        rest = np.sum((yw[keep] - Aw[keep] @ np.linalg.lstsq(Aw[keep], yw[keep])[0]) ** 2)
        ratio = (full - rest) / max(1.0, rest / nu)
        tested = P if len(s) == 1 else P * (P - 1) // 2
        a = ALPHA / 2 / (tested * 2)
        limit = f1_limit(a, nu) if len(s) == 1 else f2_limit(a, nu)
        if ratio / limit > best[0]:
            best = (ratio / limit, ratio, s, c)
    assert got is not None and got.positions == best[2] and got.channel == best[3]
    assert got.ratio == pytest.approx(best[1], rel=1e-9)
    assert got.tested == (P if len(best[2]) == 1 else P * (P - 1) // 2)


@pytest.mark.parametrize("scale", [0.3, 1.0, 30.0])
def test_pure_noise_is_refused_at_most_alpha(scale: float) -> None:
    """3000 runs of four channels of independent noise, `scale`× the datasheet σ:
    refused at most α (0.05 %) of the time — with the binomial's 3σ margin, ≤ 7."""
    rng = np.random.default_rng([11, int(scale * 10)])
    A = _columns(rng)
    sigma = np.tile(rng.uniform(0.5, 1.5, size=P), (4, 1))
    refused = sum(
        worst_pair(A, scale * sigma * rng.normal(size=(4, P)), sigma, np.ones(4, bool)).refused
        for _ in range(3000)
    )
    assert refused <= 3000 * ALPHA + 3 * np.sqrt(3000 * ALPHA) + 2, refused


def test_the_datasheet_floor_and_a_constant_channel() -> None:
    """Readings that scatter far less than the datasheet are judged on the datasheet
    σ (an offset of 3σ of it is not a swap); identical readings refuse nothing."""
    rng = np.random.default_rng(5)
    A = _columns(rng)
    sigma = np.ones((1, P))
    y = 1e-3 * rng.normal(size=(1, P))
    y[0, 4] += 3.0
    got = worst_pair(A, y, sigma, np.array([True]))
    assert got is not None and got.floored and not got.refused
    assert not worst_pair(A, np.full((1, P), 7.0), sigma, np.array([True])).refused


def test_a_heading_swap_with_ten_times_the_bias_instability_is_refused() -> None:
    """bdus-v with 10× its datasheet bias instability: the clean run passes, S01 and
    S02 (one face, headings 0° and 90°) swapped are refused and both named."""
    service, truth = example("bdus-v")
    noise = tuple(
        dataclasses.replace(n, bias_instability=10 * n.bias_instability) for n in truth.noise
    )
    raw = simulated_raw(service, dataclasses.replace(truth, noise=noise), 12)
    data = collect(service, raw, specs_from_service(service), quiet=True)
    check_static_rates(service, data.means, data.mean_inputs)
    means = dict(data.means)
    means["S01"], means["S02"] = means["S02"], means["S01"]
    with pytest.raises(StrapcalError) as err:
        check_static_rates(service, means, data.mean_inputs)
    text = str(err.value)
    assert "S01's data look like S02's" in text or "S02's data look like S01's" in text, text
    assert "statics' own scatter" in text and "false-refusal rate 0.05%" in text, text
