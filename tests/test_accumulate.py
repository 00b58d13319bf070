"""Streaming sufficient statistics: chunking invariance, agreement with a direct
computation, column scaling, noise from first differences."""

from __future__ import annotations

import numpy as np
import pytest
from strapcal.errors import StrapcalError
from strapcal.fit.accumulate import BLOCK, Accumulator, nominal_input_scale, power_of_two
from strapcal.fit.moments import remove
from strapcal.service.features import evaluate, feature_set, parse_feature

G = 9.80665


def make_positions(
    rng: np.random.Generator, n_pos: int, n_per: int, spread: float = 0.3
) -> list[tuple[str, np.ndarray]]:
    """Random orientations × g (radius varied by `spread`), random rates, jitter."""
    out = []
    for p in range(n_pos):
        u = rng.normal(size=3)
        u /= np.linalg.norm(u)
        a = G * u * (1 + spread * rng.uniform(-1, 1, size=(n_per, 1)))
        w = rng.uniform(-2, 2, size=3) + 1e-3 * rng.normal(size=(n_per, 3))
        out.append((f"P{p + 1}", np.column_stack([np.ones(n_per), a, w])))
    return out


FEATS = feature_set(3, ("a", "w"))


def _readings(rng: np.random.Generator, R: np.ndarray, C: int = 3) -> np.ndarray:
    K = rng.normal(size=(C, len(FEATS)))
    return 1e5 + evaluate(FEATS, R) @ K.T + rng.normal(size=(R.shape[0], C))


def _fill(chunk_sizes: list[int], data: list[tuple[str, np.ndarray, np.ndarray]]) -> Accumulator:
    acc = Accumulator(FEATS, 3, input_scale=nominal_input_scale(G, 2.0))
    i = 0
    for name, R, N in data:
        start = 0
        while start < len(R):
            size = chunk_sizes[i % len(chunk_sizes)]
            acc.add(name, R[start : start + size], N[start : start + size])
            start += size
            i += 1
    return acc


@pytest.fixture(scope="module")
def data() -> list[tuple[str, np.ndarray, np.ndarray]]:
    rng = np.random.default_rng(11)
    return [(n, R, _readings(rng, R)) for n, R in make_positions(rng, 4, BLOCK + 500)]


@pytest.mark.parametrize(
    "sizes, keep",
    [([1, 2, 3], 300), ([7], 2000), ([1000], None), ([BLOCK + 3], None), ([5, 4000, 77], None)],
)
def test_chunked_equals_one_shot(data, sizes, keep):
    data = [(n, R[:keep], N[:keep]) for n, R, N in data]
    whole = _fill([10**9], data)
    parts = _fill(sizes, data)
    for name in whole.positions:
        a, b = whole.position(name), parts.position(name)
        assert a.count == b.count and a.n_diff == b.n_diff
        np.testing.assert_allclose(b.mean, a.mean, rtol=1e-12, atol=0)
        np.testing.assert_allclose(b.M2, a.M2, rtol=0, atol=1e-12 * np.abs(a.M2).max())
        np.testing.assert_allclose(b.diff_sq, a.diff_sq, rtol=1e-12)


def test_moments_match_direct_computation(data):
    acc = _fill([3000], data)
    st = acc.stats()
    R = np.vstack([R for _, R, _ in data])
    N = np.vstack([N for _, _, N in data])
    X = evaluate(FEATS, R) / acc.feature_scale  # independent evaluator
    np.testing.assert_allclose(
        st.normal_matrix(np.arange(len(FEATS))),
        X.T @ X,
        rtol=1e-11,
        atol=1e-11 * np.abs(X.T @ X).max(),
    )
    Z = np.column_stack([X, N])
    np.testing.assert_allclose(st.mean, Z.mean(axis=0), rtol=1e-12, atol=1e-12)
    Zc = Z - Z.mean(axis=0)
    np.testing.assert_allclose(st.M2, Zc.T @ Zc, rtol=0, atol=1e-9 * np.abs(Zc.T @ Zc).max())
    assert st.count == len(R)


def test_memory_does_not_grow_with_samples(data):
    small = _fill([500], [(n, R[:600], N[:600]) for n, R, N in data])
    big = _fill([500], data)
    for name in big.positions:
        assert big.position(name).M2.shape == small.position(name).M2.shape
        assert big.position(name).M2.nbytes == (len(FEATS) + 3) ** 2 * 8
    assert big.n_samples > 10 * small.n_samples


def test_scale_is_power_of_two_from_first_chunk():
    rng = np.random.default_rng(3)
    ((_, R),) = make_positions(rng, 1, 50, spread=0.0)
    acc = Accumulator(feature_set(2, ("w",)), 1)
    acc.add("P1", R, rng.normal(size=(50, 1)))
    sa, _, _, sw, _, _, sT = acc.input_scale
    assert sa == power_of_two(np.abs(R[:, 1:4]).max())
    assert sw == power_of_two(np.abs(R[:, 4:7]).max()) and sT == 1.0
    assert np.log2(sw) == int(np.log2(sw))
    w2 = acc.features.index(parse_feature("w_x^2"))
    assert acc.feature_scale[w2] == sw**2


def test_parent_missing_from_union_is_built():
    feats = (parse_feature("1"), parse_feature("w_x^2*w_y"), parse_feature("a_z^3"))
    rng = np.random.default_rng(4)
    ((_, R),) = make_positions(rng, 1, 300)
    N = rng.normal(size=(300, 1))
    acc = Accumulator(feats, 1, nominal_input_scale(G, 2.0))
    acc.add("P1", R, N)
    X = evaluate(feats, R) / acc.feature_scale
    np.testing.assert_allclose(acc.stats().normal_matrix(np.arange(3)), X.T @ X, rtol=1e-12)


def test_remove_equals_subset(data):
    acc = _fill([4000], data)
    total = acc.stats()
    fold = remove(total, acc.stats(["P2", "P3"]))
    direct = acc.stats(["P1", "P4"])
    assert fold.count == direct.count
    assert [p.name for p in fold.parts] == ["P1", "P4"]
    np.testing.assert_allclose(fold.mean, direct.mean, rtol=1e-11, atol=1e-11)
    np.testing.assert_allclose(fold.M2, direct.M2, rtol=0, atol=1e-10 * np.abs(direct.M2).max())


def test_first_differences_ignore_drift():
    rng = np.random.default_rng(5)
    n, sigma = 20000, 0.7
    R = np.tile([1.0, -G, 0, 0, 0, 0, 0], (n, 1))
    drift = np.linspace(0, 500.0, n)[:, None]  # 500 LSB over the dwell
    N = 3e6 + drift + sigma * rng.normal(size=(n, 1))
    acc = Accumulator(feature_set(1), 1)
    for s in range(0, n, 3333):
        acc.add("S1", R[s : s + 3333], N[s : s + 3333])
    p = acc.position("S1")
    assert p.n_diff == n - 1
    est = np.sqrt(p.diff_sq[0] / (2 * p.n_diff))
    assert abs(est / sigma - 1) < 0.03
    assert np.sqrt(p.M2[-1, -1] / n) > 100 * sigma  # the plain std would not


def test_non_finite_sample_names_the_position():
    acc = Accumulator(feature_set(1), 1)
    R = np.tile([1.0, -G, 0, 0, 0, 0, 0], (5, 1))
    N = np.array([[1.0], [2.0], [np.nan], [4.0], [5.0]])
    with pytest.raises(StrapcalError, match="position S7"):
        acc.add("S7", R, N)


def test_shape_errors():
    acc = Accumulator(feature_set(2, ("T",), with_temperature=True), 2)
    with pytest.raises(ValueError, match="R must be"):
        acc.add("P", np.ones((3, 7)), np.ones((3, 2)))
    with pytest.raises(ValueError, match="N must be"):
        acc.add("P", np.ones((3, 8)), np.ones((3, 1)))
