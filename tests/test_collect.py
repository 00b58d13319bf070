"""The shared streaming pass: realised table rates from a logged angle."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from conftest import EXAMPLES
from strapcal.fit.channels import specs_from_service
from strapcal.fit.collect import collect
from strapcal.readers import ServiceRawData
from strapcal.readers.samples import PositionSamples, Quality, SampleChunk
from strapcal.service.loader import load_service_file


def _samples(name: str, chunks: list[SampleChunk]) -> PositionSamples:
    q = Quality(name, samples_kept=sum(len(c) for c in chunks), frames=sum(len(c) for c in chunks))
    return PositionSamples(name, q, lambda: iter(chunks))


def test_rate_from_an_angle_logged_modulo_a_turn_across_chunks():
    """A device logging the table angle in [0, 2π) over three chunks: the realised
    rate still counts every turn."""
    sf = load_service_file(str(EXAMPLES / "bib" / "service.xml"))
    dyn = next(p for p in sf.plan.positions if p.kind == "dynamic")
    stat = next(p for p in sf.plan.positions if p.kind == "static")
    sf = dataclasses.replace(sf, plan=dataclasses.replace(sf.plan, positions=(stat, dyn)))
    rate = sf.interface.sample_rate
    t = np.arange(int(3 * dyn.duration * rate)) / rate  # three turns
    angle = np.mod(dyn.psi_i + dyn.rate * t, 2 * np.pi)
    readings = np.full((t.size, 6), 0.5)
    parts = [
        SampleChunk(readings[k : k + 100], t[k : k + 100], angle[k : k + 100])
        for k in range(0, t.size, 100)
    ]
    still = [SampleChunk(np.full((50, 6), 0.5), np.arange(50) / rate, None)]
    raw = ServiceRawData(
        directory="",
        positions=[_samples(stat.name, still), _samples(dyn.name, parts)],
        file_sha256={},
    )
    data = collect(sf, raw, specs_from_service(sf), quiet=True)
    assert data.realised_rate[dyn.name] == pytest.approx(dyn.rate, rel=1e-9)
