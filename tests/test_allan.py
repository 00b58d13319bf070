"""Overlapping Allan deviation and σ of the mean against allantools and theory."""

from __future__ import annotations

import allantools
import numpy as np
import pytest
from strapcal.analysis.allan import (
    noise_vs_averaging_time,
    overlapping_allan_deviation,
    std_of_mean,
)
from strapcal.errors import StrapcalError

RATE = 100.0


def _series(kind: str, n: int = 20000, seed: int = 1) -> np.ndarray:
    rng = np.random.default_rng(seed)
    white = rng.normal(0.0, 2.0, n)
    if kind == "white":
        return white + 1e4  # a large bias: the precision guard must hold
    if kind == "random-walk":
        return np.cumsum(rng.normal(0.0, 0.05, n)) + white
    t = np.arange(n) / RATE
    return white + 0.3 * t + 5.0  # linear drift


@pytest.mark.parametrize("kind", ["white", "random-walk", "drift"])
def test_matches_allantools(kind: str) -> None:
    y = _series(kind)
    taus = np.array([0.01, 0.02, 0.05, 0.1, 0.5, 1.0, 3.3, 10.0, 40.0])
    t_ref, a_ref, _, n_ref = allantools.oadev(y, rate=RATE, data_type="freq", taus=taus)
    t, a, n = overlapping_allan_deviation(y, RATE, taus)
    np.testing.assert_allclose(t, t_ref, rtol=1e-12)
    np.testing.assert_allclose(a, a_ref, rtol=1e-10)
    np.testing.assert_array_equal(n, n_ref)


def test_default_grid_is_octave_to_quarter() -> None:
    y = _series("white", n=1000)
    t, _, _ = overlapping_allan_deviation(y, RATE)
    np.testing.assert_allclose(t * RATE, [1, 2, 4, 8, 16, 32, 64, 128])  # 128 ≤ 250 < 256


def test_white_noise_law() -> None:
    sigma = 2.0
    y = _series("white", n=200000, seed=4)
    t, a, _ = overlapping_allan_deviation(y, RATE, np.array([0.01, 0.1, 1.0]))
    np.testing.assert_allclose(a, sigma / np.sqrt(t * RATE), rtol=0.05)
    ts, s, blocks = std_of_mean(y, RATE, np.array([0.1, 1.0]))
    assert list(blocks) == [20000, 2000]
    np.testing.assert_allclose(s, sigma / np.sqrt(ts * RATE), rtol=0.05)


def test_std_of_mean_blocks() -> None:
    y = np.array([1.0, 3.0, 2.0, 6.0, 10.0, 0.0, 7.0])
    t, s, blocks = std_of_mean(y, 1.0, np.array([2.0, 3.0, 4.0]))
    # blocks of two: means 2, 4, 5 (the last sample is dropped); of three: 2, 16/3
    assert list(t) == [2.0, 3.0] and list(blocks) == [3, 2]
    np.testing.assert_allclose(s, [np.std([2, 4, 5], ddof=1), np.std([2, 16 / 3], ddof=1)])


def test_noise_curve_median_and_budget_value() -> None:
    rng = np.random.default_rng(7)
    scales = np.array([1.0, 3.0])
    positions = [
        rng.normal(0.0, 1.0, (n, 2)) * scales * k
        for n, k in ((6000, 1.0), (8000, 1.1), (2000, 0.9))
    ]
    curve = noise_vs_averaging_time(positions, RATE, averaging_time=0.4)
    assert curve.adev.shape == (curve.taus.shape[0], 2)
    # each channel's median curve follows the middle position's (k = 1.0) white law
    expect = scales / np.sqrt(0.4 * RATE)
    np.testing.assert_allclose(curve.adev_at, expect, rtol=0.15)
    np.testing.assert_allclose(curve.std_mean_at, expect, rtol=0.15)
    assert not curve.extrapolated.any()
    # grid to 8000/4 → m = 1024, which the 2000-sample position cannot reach
    assert curve.taus[-1] == 10.24
    assert curve.positions[-1] == 2 and curve.positions[0] == 3


def test_noise_curve_interpolates_loglog() -> None:
    rng = np.random.default_rng(3)
    curve = noise_vs_averaging_time([rng.normal(0, 1, (4096, 1))], 1.0, averaging_time=3.0)
    a2, a4 = curve.adev[1, 0], curve.adev[2, 0]
    assert curve.at(3.0)[0] == pytest.approx(
        np.exp(np.interp(np.log(3.0), np.log([2.0, 4.0]), np.log([a2, a4])))
    )
    far = noise_vs_averaging_time([rng.normal(0, 1, (64, 1))], 1.0, averaging_time=100.0)
    assert far.extrapolated[0]


def test_averaging_time_below_sample_is_refused() -> None:
    with pytest.raises(StrapcalError, match="below one sample"):
        noise_vs_averaging_time([np.zeros((10, 1))], 10.0, averaging_time=0.01, source="s.xml")
