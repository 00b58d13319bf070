"""The data of benchmarks/fit.py: simulated 6-channel readings of a known K·φ(R).

P positions, each a random direction × g with a per-position radius (0.6..1.4 g, as
on a centrifuge arm, so every monomial of a is identifiable) and a random body rate
(±2 rad/s); the readings are K·φ(R) (all monomials of a and ω up to the degree) plus
1 LSB of white noise. Regenerated from seeds, chunk by chunk, so every worker sees
the same samples and none holds them all. Kinds of R: fit.py's docstring.
"""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np

G = 9.80665
C = 6
POSITIONS = 200
CHUNK = 1 << 16  # samples per chunk, as a reader delivers them
SEED = 20250145


def features(degree: int):
    from strapcal.service.features import feature_set

    return feature_set(degree, ("a", "w"))


def _monomials(feats, X: np.ndarray) -> np.ndarray:
    """φ(R) by products of cached lower-degree columns (the benchmark's own code)."""
    cache: dict[tuple[int, ...], np.ndarray] = {(0,) * 7: np.ones(len(X))}
    out = np.empty((len(X), len(feats)))
    for f in sorted(feats, key=lambda f: f.degree):
        e = list(f.exponents)
        if f.degree:
            k = max(i for i, v in enumerate(e) if v)
            e[k] -= 1
            cache[f.exponents] = cache[tuple(e)] * X[:, k]
    for j, f in enumerate(feats):
        out[:, j] = cache[f.exponents]
    return out


def truth(degree: int) -> np.ndarray:
    """K (C × features): every term ~10³ LSB at typical inputs, offset 10⁵ LSB."""
    rng = np.random.default_rng(SEED)
    feats = features(degree)
    typical = np.array(
        [
            np.prod([(G if k < 3 else 1.0) ** e for k, e in enumerate(f.exponents[:6])])
            for f in feats
        ]
    )
    K = 1e3 * rng.uniform(0.5, 2, (C, len(feats))) * rng.choice([-1, 1], (C, len(feats)))
    K /= typical
    K[:, 0] += 1e5
    return K


EARTH_RATE = 7.292115e-5 * np.cos(np.radians(48.0))  # rad/s, its horizontal part
RATE_HZ = 100.0  # samples per second of the plan's turning positions


def _inputs(kind: str, p: int, n: int, start: int, u: np.ndarray, w: np.ndarray, r) -> np.ndarray:
    """X (n, 7) = a, ω, T of samples start..start+n of position p."""
    X = np.zeros((n, 7))
    if kind == "moving":
        X[:, 0:3] = u + 0.05 * G * r.normal(size=(n, 3))
        X[:, 3:6] = w + 0.01 * r.normal(size=(n, 3))
        return X
    X[:, 0:3] = u
    X[:, 3:6] = w
    if kind == "plan" and p % 2:
        # Turning at |w|: the Earth rate's horizontal part turns in the body frame.
        e1 = np.cross(w, [0.0, 0.0, 1.0])
        e1 /= np.linalg.norm(e1)
        e2 = np.cross(w / np.linalg.norm(w), e1)
        angle = np.linalg.norm(w) * (start + np.arange(n)) / RATE_HZ
        X[:, 3:6] += EARTH_RATE * (np.outer(np.cos(angle), e1) + np.outer(np.sin(angle), e2))
    elif kind == "plan":
        X[:, 3:6] = EARTH_RATE * w / np.linalg.norm(w)  # at rest: the Earth rate alone
    return X


def chunks(
    n_samples: int, degree: int, chunk: int = CHUNK, kind: str = "moving"
) -> Iterator[tuple[str, np.ndarray, np.ndarray]]:
    """The benchmark data, position by position, in chunks of ≤ `chunk` samples;
    `kind`: moving, static or plan (the module's docstring)."""
    rng = np.random.default_rng(SEED + 1)
    u = rng.normal(size=(POSITIONS, 3))
    u *= (G * rng.uniform(0.6, 1.4, POSITIONS) / np.linalg.norm(u, axis=1))[:, None]
    w = rng.uniform(-2, 2, size=(POSITIONS, 3))
    feats, K = features(degree), truth(degree)
    per = np.full(POSITIONS, n_samples // POSITIONS)
    per[: n_samples % POSITIONS] += 1
    for p in range(POSITIONS):
        for c, start in enumerate(range(0, per[p], chunk)):
            n = min(chunk, per[p] - start)
            r = np.random.default_rng([SEED, p, c])
            X = _inputs(kind, p, n, start, u[p], w[p], r)
            N = _monomials(feats, X) @ K.T + r.normal(size=(n, C))
            yield f"P{p + 1}", np.column_stack([np.ones(n), X[:, :6]]), N
