"""A moving chunk is one shift for all its blocks (shifted_block.ShiftedPlan.chunk):
its moments against the general pass when the inputs ramp across the blocks (each
block's mean far from the chunk's), and its finite check, made on the blocks' sums
instead of a pass over the chunk, refusing what the pass refused and adding nothing."""

from __future__ import annotations

import numpy as np
import pytest
from strapcal.errors import StrapcalError
from strapcal.fit.accumulate import BLOCK, Accumulator, nominal_input_scale
from strapcal.service.features import evaluate, feature_set

G = 9.80665
FEATS = feature_set(2, ("a", "w"))
C = 3


def _ramp(rng: np.random.Generator, n: int) -> tuple[np.ndarray, np.ndarray]:
    """A spin-up: ω_z ramps 0 → 2 rad/s over the chunk, a and ω_x,y jitter; readings
    10⁶ LSB + K·φ + 1 LSB noise."""
    R = np.zeros((n, 7))
    R[:, 0] = 1.0
    R[:, 1:4] = [0.3 * G, -0.2 * G, 0.93 * G] + 0.01 * G * rng.normal(size=(n, 3))
    R[:, 4:6] = 1e-3 * rng.normal(size=(n, 2))
    R[:, 6] = np.linspace(0.0, 2.0, n)
    K = rng.uniform(0.5, 2, (C, len(FEATS))) * 1e3
    K /= [np.prod([(G if k < 3 else 1.0) ** e for k, e in enumerate(f.exponents)]) for f in FEATS]
    return R, 1e6 + evaluate(FEATS, R) @ K.T + rng.normal(size=(n, C))


def test_one_shift_per_chunk_gives_the_general_pass_moments_under_a_ramp() -> None:
    R, N = _ramp(np.random.default_rng(4), 3 * BLOCK + 777)
    fast, slow = (Accumulator(FEATS, C, nominal_input_scale(G, 2.0), reference=r) for r in (0, 1))
    for acc in (fast, slow):
        for s in range(0, len(R), 2 * BLOCK + 100):  # chunks of several blocks
            acc.add("P", R[s : s + 2 * BLOCK + 100], N[s : s + 2 * BLOCK + 100])
    a, b = fast.position("P"), slow.position("P")
    assert a.count == b.count == len(R) and a.n_diff == b.n_diff == len(R) - 1
    np.testing.assert_allclose(a.mean, b.mean, rtol=1e-12)
    d = np.sqrt(np.diag(b.M2))  # every feature but the constant varies: no floor
    np.testing.assert_array_less(np.abs(a.M2 - b.M2), 1e-11 * np.outer(d, d) + 1e-300)
    np.testing.assert_allclose(a.diff_sq, b.diff_sq, rtol=1e-12)


@pytest.mark.parametrize(
    ("where", "value"),
    [
        ("reading", np.nan),
        ("reading", -np.inf),
        ("varying input", np.nan),
        ("varying input", np.inf),
        ("leading column", np.nan),  # enters no product: caught by the column sums
        ("constant input", np.inf),  # equal over the chunk: kept as its exact value
    ],
)
def test_a_non_finite_value_in_a_later_block_is_refused_and_adds_nothing(where, value) -> None:
    R, N = _ramp(np.random.default_rng(5), 3 * BLOCK)
    if where == "constant input":
        R[:, 1] = 0.3 * G
    acc = Accumulator(FEATS, C, nominal_input_scale(G, 2.0))
    acc.add("P", R[:500], N[:500])
    before = acc.position("P")
    count, mean, last = before.count, before.mean.copy(), before.last.copy()
    R2, N2 = R[500:].copy(), N[500:].copy()
    i = 2 * BLOCK + 11  # in the chunk's third block
    if where == "reading":
        N2[i, 2] = value
    elif where == "varying input":
        R2[i, 6] = value
    elif where == "leading column":
        R2[i, 0] = value
    else:
        R2[:, 1] = value
    with pytest.raises(StrapcalError, match="non-finite"):
        acc.add("P", R2, N2)
    after = acc.position("P")
    assert after.count == count and np.array_equal(after.mean, mean)
    assert np.array_equal(after.last, last)
    with pytest.raises(StrapcalError):  # a first chunk: no position, no scale is kept
        fresh = Accumulator(FEATS, C)
        fresh.add("Q", R2, N2)
    assert fresh.positions == ()
    with pytest.raises(ValueError, match="input scale"):
        _ = fresh.input_scale


def test_finite_values_whose_moments_overflow_are_kept_as_before() -> None:
    """The block check only asks the chunk again: finite inputs still pass."""
    R, N = _ramp(np.random.default_rng(6), 2000)
    N[7, 0] = 1e200  # finite, but its square overflows
    acc = Accumulator(FEATS, C, nominal_input_scale(G, 2.0))
    with np.errstate(over="ignore", invalid="ignore"):
        acc.add("P", R, N)
    assert acc.position("P").count == 2000
