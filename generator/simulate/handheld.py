"""The simulated twin of a hand-held session: the same plan with a known truth.

Each static position is a placement by hand: its nominal face up, tilted by a
placement error of random direction and a magnitude drawn uniformly from
`placement` (rad), at a random heading. Each turn carries the body from one
placement to the next about a body-fixed axis, its rate swinging ±`swing` about
its mean within the turn, ω(t) ∝ 1 + swing·sin(2π·t/T); each sample is the mean
rate over its interval, so the turn's angle is exact. Readings are
n = c + A·a (accelerometers, a the specific force in the stand's convention) and
n = k + G·ω (gyros) plus white noise of σ per channel; the Earth rate is left
out (the twin's stand must have earth-rate 0).
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np
from strapcal.errors import StrapcalError
from strapcal.fit.handheld.so3 import exp_so3
from strapcal.readers import ServiceRawData
from strapcal.readers.samples import PositionSamples, Quality, SampleChunk
from strapcal.service import ServiceFile
from strapcal.service.table_angles import body_up


@dataclass(frozen=True)
class HandheldTruth:
    """The twin's device: accelerometer c (3) reading units, A (3, 3) reading units
    per m/s²; gyro k (3), G (3, 3) reading units per rad/s; `sigma` (6,) white noise
    per sample, reading units (the 3 accelerometers in device order, then the gyros)."""

    c: np.ndarray
    A: np.ndarray
    k: np.ndarray
    G: np.ndarray
    sigma: np.ndarray


def _log(R: np.ndarray) -> np.ndarray:
    """Rotation vector of R (angle < π)."""
    angle = np.arccos(np.clip((np.trace(R) - 1) / 2, -1.0, 1.0))
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    return w * (angle / (2 * np.sin(angle))) if angle > 1e-12 else w / 2


def _placement(up: np.ndarray, rng: np.random.Generator, placement: tuple[float, float]):
    """A world-from-body attitude with body `up` tilted by the placement error to
    world up [0, 0, 1], at a random heading."""
    axis = np.cross(up, rng.normal(size=3))
    axis /= np.linalg.norm(axis)
    tilted = exp_so3(axis * rng.uniform(*placement)) @ up
    z = np.array([0.0, 0.0, 1.0])
    v = np.cross(tilted, z)
    s, c = float(np.linalg.norm(v)), float(tilted @ z)
    if s > 1e-12:  # turn `tilted` onto z about tilted × z
        align = exp_so3(v / s * np.arctan2(s, c))
    else:
        align = np.eye(3) if c > 0 else np.diag([1.0, -1.0, -1.0])
    return exp_so3(z * rng.uniform(0, 2 * np.pi)) @ align


def twin_raw(
    service: ServiceFile,
    truth: HandheldTruth,
    seed: int,
    placement: tuple[float, float] = (np.radians(1.0), np.radians(2.0)),
    swing: float = 0.5,
) -> ServiceRawData:
    """In-memory raw data of the twin (module doc), seeded."""
    if service.stand.earth_rate != 0.0:
        raise StrapcalError(service.path, "stand", "the hand-held twin needs earth-rate 0")
    rng = np.random.default_rng(seed)
    fs = service.interface.sample_rate
    sign = 1.0 if service.stand.gravity_convention == "specific-force" else -1.0
    g = service.stand.g
    world_up = np.array([0.0, 0.0, 1.0])
    attitude = {
        p.name: _placement(body_up(service.stand, p), rng, placement)
        for p in service.plan.positions
        if p.kind == "static"
    }
    positions = service.plan.positions
    kinds = [c.kind for c in service.device.channels]
    acc = [i for i, kind in enumerate(kinds) if kind == "accelerometer"]
    gyr = [i for i, kind in enumerate(kinds) if kind == "gyro"]
    out = []
    for k, pos in enumerate(positions):
        n = max(2, int(round(pos.duration * fs)))
        if pos.kind == "static":
            R = np.broadcast_to(attitude[pos.name], (n, 3, 3))
            w = np.zeros((n, 3))
        else:
            start, end = attitude[positions[k - 1].name], attitude[positions[k + 1].name]
            phi = _log(start.T @ end)  # body-fixed axis: v_start = Δ·v_end
            u = np.arange(n) / n
            # the mean of 1 + swing·sin(2πt/T) over each sample interval
            mean = 1 + swing * (np.cos(2 * np.pi * u) - np.cos(2 * np.pi * (u + 1 / n))) * n / (
                2 * np.pi
            )
            step = np.outer(mean / mean.sum(), phi)  # rotation vector of each sample
            w = step * fs
            R = start @ exp_so3(np.cumsum(step, axis=0) - step)
        a = sign * g * np.einsum("nji,j->ni", R, world_up)
        N = np.zeros((n, len(kinds)))
        N[:, acc] = truth.c + a @ truth.A.T
        N[:, gyr] = truth.k + w @ truth.G.T
        N[:, acc + gyr] += rng.normal(size=(n, 6)) * truth.sigma

        def chunks(N: np.ndarray = N, n: int = n) -> Iterator[SampleChunk]:
            yield SampleChunk(readings=N, time=np.arange(n) / fs)

        q = Quality(pos.name, source="twin", frames=n, samples_kept=n)
        out.append(PositionSamples(pos.name, q, chunks))
    return ServiceRawData(
        directory="", file_sha256={}, limits=service.interface.quality, positions=out
    )


def truth_parameters(service: ServiceFile, truth: HandheldTruth) -> dict[tuple[str, str], float]:
    """The truth's physical parameters {(channel, name): value}, through the same
    physical view as the results (`strapcal.fit.assemble.physical_parameters`)."""
    from strapcal.fit.assemble import physical_parameters
    from strapcal.fit.channels import ChannelFit
    from strapcal.fit.handheld.rows import ACCEL_FEATURES, GYRO_FEATURES

    out = {}
    chans = service.device.channels
    acc = [c for c in chans if c.kind == "accelerometer"]
    gyr = [c for c in chans if c.kind == "gyro"]
    for group, c0, M, feats in ((acc, truth.c, truth.A, ACCEL_FEATURES),
                                (gyr, truth.k, truth.G, GYRO_FEATURES)):  # fmt: skip
        for i, ch in enumerate(group):
            fit = ChannelFit(ch.id, ch.kind, 1, "service file", feats,
                             np.concatenate([[c0[i]], M[i]]), np.zeros((4, 4)), 1.0, 1.0,
                             1.0, 4, 1, 1, (), (), ())  # fmt: skip
            for p in physical_parameters(ch, fit):
                out[(ch.id, p.name)] = p.value
    return out
