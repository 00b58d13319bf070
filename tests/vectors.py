"""Synthetic apply models of three device shapes, and the shared vector file the
compiled C and Ada test mains read (expected values from strapcal.model.apply.reference).

Vector file (text, one value per line, so C's fgets and Ada's Get_Line read it
alike): the line "strapcal-apply-vectors 2", then C, U, A, the number of cases,
and per case: mask, expected status, expected worst channel (0-based; -1 none;
-2 any, where the reference cannot isolate one), C readings, A auxiliary inputs,
U expected outputs. Reals are the 16 hex digits of their IEEE-754 binary64 bits
(exact, and NaN / infinity need no spelling).
"""

from __future__ import annotations

import struct
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from strapcal.model.apply.build import build_apply_model
from strapcal.model.apply.reference import forward
from strapcal.model.apply.solve import solve
from strapcal.model.apply.spec import ApplyModel, ApplyRow
from strapcal.service.features import feature_set, linear_features, monomials


@dataclass(frozen=True)
class Shape:
    """A synthetic device: its model and the SI range of each unknown / aux input."""

    name: str
    model: ApplyModel
    x_range: tuple[float, ...]
    aux_range: tuple[float, ...]


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


def _row(channel: str, features: tuple, coefficients: list[float]) -> ApplyRow:
    return ApplyRow(channel, tuple(f.name for f in features), tuple(float(c) for c in coefficients))


def imu6(seed: int = 1) -> Shape:
    """3 accelerometers with degree-2 rate terms (lever arm) + 3 gyros with
    g-sensitivity; a ≈ 1e4 LSB per m/s², ω ≈ 1e6 LSB per rad/s."""
    rng = np.random.default_rng(seed)
    rows, channels = [], []
    quad = monomials(("w",), 2)
    feats_a = linear_features() + quad
    for i, axis in enumerate("xyz"):
        e = _unit(np.eye(3)[i] + 1e-3 * rng.normal(size=3))
        K = 1e4 * (1 + 1e-3 * rng.normal())
        coef = [
            50 * rng.normal(),
            *(K * e),
            *(K * 1e-4 * rng.normal(size=3)),
            *(K * 0.05 * rng.normal(size=len(quad))),
        ]
        rows.append(_row(f"a{axis}", feats_a, coef))
        channels.append((f"a{axis}", "accelerometer"))
    for i, axis in enumerate("xyz"):
        e = _unit(np.eye(3)[i] + 1e-3 * rng.normal(size=3))
        K = 1e6 * (1 + 1e-3 * rng.normal())
        coef = [30 * rng.normal(), *(K * 1e-5 * rng.normal(size=3)), *(K * e)]
        rows.append(_row(f"g{axis}", linear_features(), coef))
        channels.append((f"g{axis}", "gyro"))
    model = build_apply_model(
        channels,
        rows,
        gauss_newton_steps=3,
        residual_sigma=[2.0] * 3 + [4.0] * 3,
        magnitude={"a": 10.0, "w": 2.0},
    )
    return Shape("imu6", model, (10.0,) * 3 + (2.0,) * 3, ())


def rate4_cubic(seed: int = 2) -> Shape:
    """4 gyros on a pyramid (any 3 determine ω) with cubic rate terms, linear
    g-sensitivity and an a_x·a_z term; acceleration is an auxiliary input."""
    rng = np.random.default_rng(seed)
    theta = np.arccos(1 / np.sqrt(3))
    feats = feature_set(3, ("w",)) + (monomials(("a",), 2)[2],)  # ..., a_x*a_z
    rows, channels = [], []
    for k in range(4):
        phi = np.pi / 4 + k * np.pi / 2
        e = _unit(
            np.array([np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.cos(theta)])
            + 1e-3 * rng.normal(size=3)
        )
        K = 1e6 * (1 + 1e-3 * rng.normal())
        n_quad, n_cubic = len(monomials(("w",), 2)), len(monomials(("w",), 3))
        coef = [
            20 * rng.normal(),
            *(K * 1e-5 * rng.normal(size=3)),
            *(K * e),
            *(K * 1e-4 * rng.normal(size=n_quad)),
            *(K * 1e-3 * rng.normal(size=n_cubic)),
            K * 1e-7 * rng.normal(),
        ]
        rows.append(_row(f"g{k + 1}", feats, coef))
        channels.append((f"g{k + 1}", "gyro"))
    model = build_apply_model(
        channels,
        rows,
        gauss_newton_steps=4,
        residual_sigma=[4.0] * 4,
        magnitude={"a": 10.0, "w": 1.5},
    )
    return Shape("rate4", model, (1.5,) * 3, (10.0,) * 3)


def gyro4_masks(seed: int = 3) -> Shape:
    """4 linear gyros along x, y, z and x again: of the 16 masks only all-healthy,
    {1,2,3} and {2,3,4} determine ω (the two x gyros are parallel)."""
    rng = np.random.default_rng(seed)
    feats = (linear_features()[0],) + linear_features()[4:7]
    rows, channels = [], []
    for k, i in enumerate((0, 1, 2, 0)):
        e = _unit(np.eye(3)[i] + 1e-6 * rng.normal(size=3))
        K = 1e6 * (1 + 1e-3 * rng.normal())
        rows.append(_row(f"g{k + 1}", feats, [10 * rng.normal(), *(K * e)]))
        channels.append((f"g{k + 1}", "gyro"))
    model = build_apply_model(
        channels, rows, gauss_newton_steps=2, residual_sigma=[3.0] * 4, magnitude={"w": 1.0}
    )
    return Shape("gyro4", model, (1.0,) * 3, ())


def gyro5(seed: int = 21) -> Shape:
    """Five linear gyros in general directions: two redundant, so a single
    faulty channel is isolable (the worst channel is unambiguous)."""
    rng = np.random.default_rng(seed)
    feats = (linear_features()[0],) + linear_features()[4:7]
    rows, channels = [], []
    for k in range(5):
        rows.append(_row(f"g{k + 1}", feats, [5.0 * k, *(1e6 * _unit(rng.normal(size=3)))]))
        channels.append((f"g{k + 1}", "gyro"))
    model = build_apply_model(channels, rows, 2, residual_sigma=[4.0] * 5, magnitude={"w": 2.0})
    return Shape("gyro5", model, (3.0,) * 3, ())


SHAPES = (imu6, rate4_cubic, gyro4_masks, gyro5)


def random_inputs(shape: Shape, n: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """(x (n, U), aux (n, A)): each component 0.2..1 of its range, random sign
    (no exact zeros, so a relative comparison is meaningful)."""
    rng = np.random.default_rng(seed)

    def draw(ranges: tuple[float, ...]) -> np.ndarray:
        r = np.array(ranges)
        return rng.choice([-1.0, 1.0], size=(n, len(r))) * rng.uniform(0.2, 1.0, (n, len(r))) * r

    return draw(shape.x_range), draw(shape.aux_range)


@dataclass(frozen=True)
class Case:
    mask: int
    readings: np.ndarray
    aux: np.ndarray
    status: int
    x: np.ndarray
    worst: int = -1


def reference_case(model: ApplyModel, mask: int, n: np.ndarray, aux: np.ndarray) -> Case:
    """A case with its expected outcome from the Python reference (`solve`);
    worst -2 ("any channel") where the reference cannot isolate one."""
    s = solve(model, n, mask, aux if aux.size else None)
    worst = int(s.worst) if s.isolated or s.worst < 0 else -2
    return Case(mask, n, aux, int(s.status), s.x, worst)


def cases(shape: Shape, per_mask: int = 4, seed: int = 7) -> list[Case]:
    """Every admissible mask (unhealthy readings garbage), non-finite readings and
    auxiliary inputs, and inadmissible masks; expected values from apply()."""
    model = shape.model
    C = len(model.channels)
    x, aux = random_inputs(shape, per_mask * len(model.masks) + 4, seed)
    N = forward(model, x, aux if aux.shape[1] else None)
    out: list[tuple[int, np.ndarray, np.ndarray]] = []
    k = 0
    for table in model.masks:
        for _ in range(per_mask):
            n = N[k].copy()
            n[[c for c in range(C) if not table.mask >> c & 1]] = np.nan
            out.append((table.mask, n, aux[k]))
            k += 1
    full = (1 << C) - 1
    for bad in (np.nan, np.inf, -np.inf):
        n = N[k].copy()
        n[C - 1] = bad
        out.append((full, n, aux[k]))
    if aux.shape[1]:
        a = aux[k].copy()
        a[0] = np.nan
        out.append((full, N[k], a))
    if model.redundant:
        admissible = {t.mask for t in model.masks}
        out += [(m, N[k], aux[k]) for m in range(1 << C) if m not in admissible][:4]
    if model.redundant:
        n = N[k].copy()
        n[0] += 1000.0 * model.limits.residual_sigma[0]  # a stuck channel
        out.append((full, n, aux[k]))
        out.append((full | 1 << C, N[k], aux[k]))  # a bit beyond the channels
    return [reference_case(model, mask, n, a) for mask, n, a in out]


def _hex(v: float) -> str:
    return struct.pack(">d", float(v)).hex()


def write_vectors(
    path: Path, model: ApplyModel, case_list: list[Case], invariants_only: bool = False
) -> Path:
    """Write the vector file of `case_list` for `model` (format in the module doc).
    `invariants_only`: expected status -1, the mains then check only that the
    status is valid, OK outputs finite, other outputs zero (for a float32 build,
    whose rounding of hostile inputs differs from the binary64 reference)."""
    lines = [
        "strapcal-apply-vectors 2",
        str(len(model.channels)),
        str(len(model.unknowns)),
        str(len(model.auxiliary)),
        str(len(case_list)),
    ]
    for case in case_list:
        status, worst = (-1, -1) if invariants_only else (case.status, case.worst)
        lines += [str(case.mask), str(status), str(worst)]
        lines += [_hex(v) for v in case.readings] + [_hex(v) for v in case.aux]
        lines += [_hex(v) for v in case.x]
    path.write_text("\n".join(lines) + "\n", encoding="ascii")
    return path
