"""The shifted block pass (monomials of centred inputs, only the varying ones) against
the general pass (every feature built and centred per sample), on hostile readings:
10⁶ LSB offsets against 1 LSB of noise, where raw sums would keep no residual digit."""

from __future__ import annotations

import numpy as np
import pytest
from strapcal.fit.accumulate import BLOCK, Accumulator, nominal_input_scale
from strapcal.fit.solve import solve_channels
from strapcal.service.features import evaluate, feature_set

G = 9.80665
FEATS = feature_set(2, ("a", "w"))
C = 3


def _inputs(rng: np.random.Generator, kind: str, n: int) -> np.ndarray:
    """R (n, 7): `moving` every input jitters; `turning` gravity and the table rate
    constant, the Earth rate's horizontal part turning; `dwell` a constant first
    block, then moving (a dwell inside a chunk)."""
    u = rng.normal(size=3)
    a = G * rng.uniform(0.6, 1.4) * u / np.linalg.norm(u)
    w = rng.uniform(-2, 2, 3)
    R = np.tile(np.r_[1.0, a, w], (n, 1))
    if kind == "turning":
        angle = np.linalg.norm(w) * np.arange(n) / 100.0
        R[:, 4] += 5e-5 * np.cos(angle)
        R[:, 5] += 5e-5 * np.sin(angle)
    else:
        start = BLOCK if kind == "dwell" else 0
        R[start:, 1:4] += 0.05 * G * rng.normal(size=(n - start, 3))
        R[start:, 4:7] += 0.01 * rng.normal(size=(n - start, 3))
    return R


def _data(seed: int, kinds: list[str], n: int) -> list[tuple[str, np.ndarray, np.ndarray]]:
    rng = np.random.default_rng(seed)
    K = rng.uniform(0.5, 2, (C, len(FEATS))) * 1e3 * rng.choice([-1, 1], (C, len(FEATS)))
    K /= [np.prod([(G if k < 3 else 1.0) ** e for k, e in enumerate(f.exponents)]) for f in FEATS]
    out = []
    for p, kind in enumerate(kinds):
        R = _inputs(rng, kind, n)
        out.append((f"P{p}", R, 1e6 + evaluate(FEATS, R) @ K.T + rng.normal(size=(n, C))))
    return out


def _both(data: list[tuple[str, np.ndarray, np.ndarray]], chunk: int) -> list[Accumulator]:
    accs = [Accumulator(FEATS, C, nominal_input_scale(G, 2.0), reference=r) for r in (False, True)]
    for name, R, N in data:
        for start in range(0, len(R), chunk):
            for acc in accs:
                acc.add(name, R[start : start + chunk], N[start : start + chunk])
    return accs


def _long_double_rss(data, coefficients: np.ndarray) -> np.ndarray:
    """Σ(N − φ·k)² per channel in 80-bit arithmetic: the residual's own digits."""
    ssr = np.zeros(C, dtype=np.longdouble)
    for _, R, N in data:
        X = np.ones((len(R), len(FEATS)), dtype=np.longdouble)
        for j, f in enumerate(FEATS):
            for k, e in enumerate(f.exponents[:6]):
                X[:, j] *= R[:, 1 + k].astype(np.longdouble) ** e
        r = N.astype(np.longdouble) - X @ coefficients.T.astype(np.longdouble)
        ssr += (r * r).sum(axis=0)
    return ssr


@pytest.mark.parametrize(
    ("kinds", "n", "chunk"),
    [
        (["moving"] * 10, 3000, 1000),
        (["turning"] * 16 + ["moving"] * 14, 3000, 5000),
        (["dwell", "moving", "turning"] * 12, BLOCK + 1500, BLOCK + 1500),
    ],
)
def test_the_shifted_pass_gives_the_general_pass_moments(kinds, n, chunk) -> None:
    data = _data(len(kinds) + n, kinds, n)
    fast, slow = _both(data, chunk)
    m = len(FEATS)
    for name, _, _ in data:
        a, b = fast.position(name), slow.position(name)
        assert a.count == b.count and a.n_diff == b.n_diff
        np.testing.assert_allclose(a.mean, b.mean, rtol=1e-12)
        # Scale of entry ij: the spreads √M2_ii·√M2_jj, a feature's floored at 1e-4 of
        # its mean's (√n·1e-4·|φ̄|): the general pass leaves its mean's rounding in a
        # constant feature's centred values (M2 ~ 1e-27, and Chan cross terms ~ 1e-18
        # between blocks) where the shifted pass has exact zeros. The readings (10⁶
        # LSB offsets) get no floor: their centred moments must agree to 1e-12.
        floor = np.sqrt(a.count) * 1e-4 * np.abs(b.mean)
        floor[m:] = 0.0
        d = np.sqrt(np.diag(b.M2)) + floor
        # Between blocks, Chan's term n_a·n_b/n·Δz̄_i·Δz̄_j carries each block's mean,
        # rounded to ε·|z̄| (1e-10 LSB for a reading at a 10⁶ offset) in either pass:
        # a perturbation of at most 4ε·|z̄_j|·√n·√M2_ii in entry (i, j).
        g = 4 * np.finfo(float).eps * np.sqrt(a.count) * np.abs(b.mean)
        tol = 1e-12 * np.outer(d, d) + np.outer(d, g) + np.outer(g, d) + 1e-300
        np.testing.assert_array_less(np.abs(a.M2 - b.M2), tol)
        np.testing.assert_allclose(a.diff_sq, b.diff_sq, rtol=1e-12)
    cols = np.arange(m)
    one = solve_channels(fast.stats(), cols, FEATS, range(C))
    two = solve_channels(slow.stats(), cols, FEATS, range(C))
    coefficients = np.array([x.coefficients for x in one])
    for x, y in zip(one, two):  # the moments' 1e-12 through a solve (κ up to ~300)
        np.testing.assert_allclose(x.coefficients, y.coefficients, rtol=1e-11)
    # The residual: 1 LSB² per sample under 10⁶ LSB offsets, to 1e-10 on either path.
    exact = _long_double_rss(data, coefficients)
    for c in range(C):
        assert abs(one[c].rss - exact[c]) < 1e-10 * exact[c]
        assert abs(two[c].rss - exact[c]) < 1e-10 * exact[c]
        assert 0.9 < one[c].sigma2 < 1.1


def test_only_the_varying_inputs_enter_the_gram_matrix() -> None:
    """A turning block varies in two inputs: six ψ rows (1, ω_x, ω_y, ω_x², ω_xω_y,
    ω_y²) instead of the closure's 28."""
    ((_, R, N),) = _data(1, ["turning"], 2000)
    acc = Accumulator(FEATS, C, nominal_input_scale(G, 2.0))
    acc.add("P0", R, N)
    (plan,) = acc._shifted._rows.values()
    assert len(plan.index) == 6 and acc._shifted.n_psi == len(FEATS)


def _long_double_solve(A: np.ndarray, B: np.ndarray) -> np.ndarray:
    """A⁻¹B by Gaussian elimination in 80-bit arithmetic (A symmetric positive)."""
    A, B = A.copy(), B.copy()
    for i in range(len(A)):
        f = A[i + 1 :, i] / A[i, i]
        A[i + 1 :, i:] -= np.outer(f, A[i, i:])
        B[i + 1 :] -= np.outer(f, B[i])
    X = np.zeros_like(B)
    for i in range(len(A) - 1, -1, -1):
        X[i] = (B[i] - A[i, i + 1 :] @ X[i + 1 :]) / A[i, i]
    return X


def test_the_shifted_pass_is_as_close_to_exact_least_squares_as_the_general_one() -> None:
    """Against least squares in 80-bit arithmetic on the same samples (κ ≈ 300)."""
    data = _data(3010, ["moving"] * 10, 3000)
    fast, slow = _both(data, 1000)
    cols = np.arange(len(FEATS))
    assert FEATS[0].degree == 0  # the intercept
    X = np.concatenate([evaluate(FEATS, R) for _, R, _ in data])[:, 1:].astype(np.longdouble)
    Y = np.concatenate([N for _, _, N in data]).astype(np.longdouble)
    Xc, Yc = X - X.mean(axis=0), Y - Y.mean(axis=0)
    k = _long_double_solve(Xc.T @ Xc, Xc.T @ Yc)
    exact = np.vstack([(Y.mean(axis=0) - X.mean(axis=0) @ k)[None, :], k]).T.astype(float)
    errors = []
    for acc in (fast, slow):
        fits = solve_channels(acc.stats(), cols, FEATS, range(C))
        errors.append(
            max(np.max(np.abs(f.coefficients / exact[c] - 1)) for c, f in enumerate(fits))
        )
    assert errors[0] < 1e-11 and errors[0] <= 2 * errors[1], errors
