"""Static positions: samples sharing one input vector take the readings-only pass
(Σφφᵀ = n·φφᵀ) and give the moments of the general block pass."""

from __future__ import annotations

import numpy as np
from strapcal.fit.accumulate import BLOCK, Accumulator, nominal_input_scale
from strapcal.fit.solve import solve_channels
from strapcal.service.features import evaluate, feature_set

G = 9.80665
FEATS = feature_set(2, ("a", "w"))


def _static(
    rng: np.random.Generator, n_pos: int, n: int
) -> list[tuple[str, np.ndarray, np.ndarray]]:
    K = rng.normal(size=(3, len(FEATS))) * 1e3
    out = []
    for p in range(n_pos):
        u = rng.normal(size=3)
        a = G * rng.uniform(0.6, 1.4) * u / np.linalg.norm(u)
        r = np.r_[1.0, a, rng.uniform(-2, 2, 3)]
        R = np.tile(r, (n, 1))
        out.append((f"P{p}", R, 1e6 + evaluate(FEATS, R) @ K.T + rng.normal(size=(n, 3))))
    return out


def _general(acc: Accumulator, name: str, R: np.ndarray, N: np.ndarray) -> None:
    """The per-block pass, whatever R is (the path before the static shortcut)."""
    acc.add(name, R[:1], N[:1])  # creates the position and fixes nothing else
    part = acc.position(name)
    for start in range(1, len(R), BLOCK):
        acc._add_block(part, R[start : start + BLOCK], N[start : start + BLOCK])


def test_static_pass_matches_the_block_pass() -> None:
    data = _static(np.random.default_rng(3), 40, 2 * BLOCK + 17)
    fast = Accumulator(FEATS, 3, nominal_input_scale(G, 2.0))
    slow = Accumulator(FEATS, 3, nominal_input_scale(G, 2.0))
    for name, R, N in data:
        for start in range(0, len(R), 5000):  # several chunks per position
            fast.add(name, R[start : start + 5000], N[start : start + 5000])
        _general(slow, name, R, N)
    m = len(FEATS)
    for name, _, _ in data:
        a, b = fast.position(name), slow.position(name)
        assert a.count == b.count and a.n_diff == b.n_diff
        np.testing.assert_allclose(a.mean, b.mean, rtol=1e-13)  # the block pass rounds
        scale = np.abs(np.diag(b.M2[m:, m:])).max()  # Σ of the noise²: off-diagonals are small
        np.testing.assert_allclose(a.M2[m:, m:], b.M2[m:, m:], rtol=0, atol=1e-10 * scale)
        np.testing.assert_allclose(a.diff_sq, b.diff_sq, rtol=1e-12)
        assert not a.M2[:m].any()  # the features do not vary within the position
        assert np.abs(b.M2[:m, :m]).max() < 1e-18 * a.count
    cols = np.arange(m)
    one = solve_channels(fast.stats(), cols, FEATS, range(3))
    two = solve_channels(slow.stats(), cols, FEATS, range(3))
    for x, y in zip(one, two):
        np.testing.assert_allclose(x.coefficients, y.coefficients, rtol=1e-9, atol=1e-9)


def test_a_varying_chunk_takes_the_general_pass() -> None:
    name, R, N = _static(np.random.default_rng(5), 1, 3000)[0]
    R = R.copy()
    R[1500:, 1] += 1e-3  # the table moved: not one input vector any more
    acc = Accumulator(FEATS, 3, nominal_input_scale(G, 2.0))
    acc.add(name, R, N)
    assert acc.position(name).M2[1, 1] > 0  # the a_x feature varies


def test_a_nan_reading_in_a_static_chunk_is_refused_and_adds_nothing() -> None:
    import pytest
    from strapcal.errors import StrapcalError

    name, R, N = _static(np.random.default_rng(6), 1, 3 * BLOCK)[0]
    acc = Accumulator(FEATS, 3, nominal_input_scale(G, 2.0))
    acc.add(name, R[:100], N[:100])
    before = acc.position(name).count
    N = N.copy()
    N[2 * BLOCK + 5, 1] = np.nan
    with pytest.raises(StrapcalError, match="non-finite"):
        acc.add(name, R[100:], N[100:])
    assert acc.position(name).count == before
