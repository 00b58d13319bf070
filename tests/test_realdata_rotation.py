"""Rotations by a known angle with any rate profile (issue 12, item 3): the integral
form — the section mean of the readings against the known angle — recovers the truth
exactly without noise when the rate swings ±50 % within each turn, and its σ matches
the spread of noisy runs; a section that disagrees with its dwell is refused."""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterator
from functools import cache
from pathlib import Path

import numpy as np
import pytest
from strapcal.errors import StrapcalError
from strapcal.fit.channels import fit_channels, specs_from_service
from strapcal.fit.collect import collect
from strapcal.model.kinematics import input_vectors
from strapcal.readers import ServiceRawData
from strapcal.readers.samples import PositionSamples, Quality, SampleChunk
from strapcal.service import Position, ServiceFile
from strapcal.service.features import linear_features
from strapcal.service.loader import load_service_file
from strapcal.simulate.forward import TrueChannel, true_k_row, true_reading

FS = 100.0
RUNS = 20
SERVICE = """<?xml version="1.0" encoding="UTF-8"?>
<service-file xmlns="urn:strapcal:service:1" format="1">
  <device id="triad" type="test unit" model="T-1" serial="0001">
    {channels}
  </device>
  <interface>
    <sample-rate unit="Hz">100</sample-rate>
    <layout><file-per-position pattern="pos{{index:03d}}.csv"/></layout>
    <text delimiter=",">
      {columns}
    </text>
  </interface>
  <stand name="bench">
    <latitude unit="deg">45</latitude>
    <g unit="m/s^2">9.80665</g>
    <earth-rate unit="rad/s">{earth_rate}</earth-rate>
  </stand>
  <plan>
    <static-grid directions="+x -x +y -y +z -z">
      <headings unit="deg">0 90 180 270</headings>
      <dwell unit="s">2</dwell>
    </static-grid>
    {rotations}
  </plan>
  <model><averaging-time unit="s">1</averaging-time></model>
</service-file>
"""
AXES = {"x": (0.0, 0.0), "y": (180.0, 90.0), "z": (90.0, 90.0)}


def _service_text(earth_rate: float) -> str:
    channels, columns = [], []
    for kind, prefix, scale, unit, noise in (
        ("accelerometer", "A", "0.0006", "m/s^2", '<noise-density unit="m/s^2/sqrt(Hz)">0.004'),
        ("gyro", "G", "0.000133", "rad/s", '<noise-density unit="rad/s/sqrt(Hz)">0.0001'),
    ):
        for k, (ax, az) in enumerate(AXES.values(), start=1):
            channels.append(
                f'<channel id="{prefix}{k}" kind="{kind}"><alpha-x unit="deg">{ax}</alpha-x>'
                f'<alpha-z unit="deg">{az}</alpha-z><scale unit="{unit}">{scale}</scale>'
                f"{noise}</noise-density></channel>"
            )
            columns.append(
                f'<column name="{prefix.lower()}{k}" type="float64" role="reading" '
                f'channel="{prefix}{k}"/>'
            )
    rotations = "".join(
        f'<position kind="rotation" name="R{d.strip("+-")}{i}" direction="{d}">'
        f'<psi-i unit="deg">{30 * i}</psi-i><total-angle unit="deg">{angle}</total-angle>'
        f'<dwell unit="s">3</dwell></position>'
        for i, (d, angle) in enumerate(
            [("+x", 90), ("+x", -180), ("+y", 90), ("+y", -180), ("+z", 90), ("+z", -180)]
        )
    )
    return SERVICE.format(
        channels="\n    ".join(channels),
        columns="\n      ".join(columns),
        rotations=rotations,
        earth_rate=earth_rate,
    )


TRUTH = [
    TrueChannel(0.3, 0.000601, 0.01, 0.002, rate_cross=(1e-3, -2e-3, 5e-4)),
    TrueChannel(-0.2, 0.000597, math.pi + 0.004, math.pi / 2 - 0.003),
    TrueChannel(0.5, 0.000586, math.pi / 2 - 0.002, math.pi / 2 + 0.001),
    TrueChannel(-0.05, 0.0001374, 0.5, 0.008, 2e-4, -1e-4, 3e-4),
    TrueChannel(0.02, 0.0001329, math.pi + 0.01, math.pi / 2 + 0.006, 1e-4, 2e-4, 0.0),
    TrueChannel(-0.01, 0.0001339, math.pi / 2 + 0.007, math.pi / 2 - 0.009, 0.0, 0.0, -2e-4),
]


@cache
def _service(earth_rate: float = 7.292115e-5) -> ServiceFile:
    import tempfile

    path = Path(tempfile.mkdtemp(prefix="strapcal-rot-")) / "service.xml"
    path.write_text(_service_text(earth_rate), encoding="utf-8")
    return load_service_file(str(path))


def _inputs(service: ServiceFile, pos: Position, n: int) -> np.ndarray:
    """R of each sample; a rotation's rate swings ±50 % about its mean (the turn
    still ends at its total angle): ψ(u) = ψ0 + θ·(u + 0.5·(1 − cos 2πu)/(2π))."""
    t = np.arange(n) / FS
    if pos.kind == "static":
        return input_vectors(service.stand, pos, t, None)
    T, theta = n / FS, pos.total_angle
    u = t / T
    psi = pos.psi_i + theta * (u + 0.5 * (1 - np.cos(2 * np.pi * u)) / (2 * np.pi))
    rate = theta / T * (1 + 0.5 * np.sin(2 * np.pi * u))
    # R is affine in the commanded rate: evaluate at rates 0 and 1, combine per sample.
    R0, R1 = (
        input_vectors(service.stand, dataclasses.replace(pos, kind="dynamic", rate=r), t, psi)
        for r in (0.0, 1.0)
    )
    return R0 + (R1 - R0) * rate[:, None]


def _raw(service: ServiceFile, seed: int | None, extra: int = 0) -> ServiceRawData:
    rng = None if seed is None else np.random.default_rng(seed)
    positions = []
    for pos in service.plan.positions:
        n = int(round(pos.duration * FS)) + (extra if pos.kind == "rotation" else 0)
        R = _inputs(service, pos, n)
        N = np.column_stack(
            [true_reading(ch.kind, t, R) for ch, t in zip(service.device.channels, TRUTH)]
        )
        if rng is not None:
            sigma = np.array([ch.noise_density * math.sqrt(FS) / t.beta
                              for ch, t in zip(service.device.channels, TRUTH)])  # fmt: skip
            N = N + rng.normal(size=N.shape) * sigma

        def chunks(N: np.ndarray = N, n: int = n) -> Iterator[SampleChunk]:
            yield SampleChunk(readings=N, time=np.arange(n) / FS)

        q = Quality(pos.name, source="test", frames=n, samples_kept=n)
        positions.append(PositionSamples(pos.name, q, chunks))
    return ServiceRawData(directory="", file_sha256={}, limits=service.interface.quality,
                          positions=positions)  # fmt: skip


def _fit(service: ServiceFile, raw: ServiceRawData):
    specs = specs_from_service(service)
    data = collect(service, raw, specs, quiet=True)
    return fit_channels(data.accumulator, specs, service.model.cv_folds, service.path)


def test_swinging_rate_is_recovered_exactly() -> None:
    """Exact where the turn's inputs average independently of the profile: here
    each turn is about the vertical (gravity fixed in the body) and the Earth rate is
    left out (its horizontal part turns with the table; over a turn with a swinging
    rate its mean moves by up to ~Ω_E·0.1, a bias the module docstring states)."""
    service = _service(0.0)
    feats = linear_features()
    for fit, ch, t in zip(_fit(service, _raw(service, None)), service.device.channels, TRUTH):
        K = true_k_row(ch.kind, t, feats)
        scale = np.array([1, 10, 10, 10, 3, 3, 3.0])  # |inputs| of the plan, SI
        err = np.abs(fit.coefficients - K) * scale
        assert np.all(err <= 1e-9 * np.abs(K * scale).max()), (ch.id, err)


def test_integral_sigma_matches_the_spread() -> None:
    """RUNS noisy runs: the mean of z² over every coefficient of every channel is 1
    (σ honest), and so is its largest per-channel value within sampling error."""
    service = _service()
    feats = linear_features()
    K = [true_k_row(ch.kind, t, feats) for ch, t in zip(service.device.channels, TRUTH)]
    z = []
    for seed in range(RUNS):
        fits = _fit(service, _raw(service, 100 + seed))
        z.append(
            np.concatenate(
                [(f.coefficients - k) / np.sqrt(np.diag(f.covariance)) for f, k in zip(fits, K)]
            )
        )
    z2 = np.array(z) ** 2
    ratio = math.sqrt(z2.mean())  # spread over printed σ
    assert 0.9 < ratio < 1.1, ratio
    per_channel = np.sqrt(z2.reshape(RUNS, 6, 7).mean(axis=(0, 2)))
    assert np.all((per_channel > 0.8) & (per_channel < 1.2)), per_channel


def test_section_longer_than_the_dwell_is_refused() -> None:
    service = _service()
    with pytest.raises(StrapcalError, match=r"312 samples = 3.12 s at 100 Hz.*dwell is 3 s"):
        _fit(service, _raw(service, None, extra=12))
