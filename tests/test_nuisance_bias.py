"""The position-constant bias re-estimated in the joint fit (strapcal.analysis.nuisance_bias):
a unit at its datasheet figure keeps the datasheet's σ_b (the test at level ALPHA),
a unit 10× above it is read as such."""

from __future__ import annotations

import dataclasses

from strapcal.analysis.montecarlo.runs import draw_stand_errors
from strapcal.analysis.nuisance import stand_offsets
from strapcal.analysis.uncertainty import combine
from strapcal.fit.channels import fit_channels
from strapcal.fit.collect import collect
from strapcal.fit.tick_steps import with_tick_steps
from strapcal.simulate.inmemory import simulated_raw
from test_nuisance import _setup


def _joint_bias(service, truth, specs, seed: int) -> list[tuple[float, float]]:
    """Per channel (σ_b used by the joint fit, the datasheet's floor), reading units."""
    common, own = draw_stand_errors(service, seed)
    raw = simulated_raw(service, dataclasses.replace(truth, stand=common, position_stand=own), seed)
    data = collect(service, raw, specs, True)
    specs = with_tick_steps(specs, data)
    static = [p.name for p in service.plan.positions if p.kind == "static"]
    fits = fit_channels(data.accumulator, specs, service.model.cv_folds, service.path, static)
    fits, _ = combine(service, data, fits, specs, [])
    fits, _ = stand_offsets(service, data, fits, [])
    out = []
    for f in fits:
        ch = service.device.channel(f.channel)
        out.append((f.position_bias, abs(ch.bias_instability / ch.scale)))
    return out


def test_bias_at_the_datasheet_stays_and_ten_times_is_found() -> None:
    """Reduced bib plan with stand errors drawn: with the truth's instability at the
    datasheet figure, the joint σ_b stays at the floor in ≥ 10 of 12 channel runs (at
    the 1 % level about none move; taking the larger of floor and estimate moved
    about half); with the truth at 10× the datasheet, every gyro's σ_b is ≥ 4× the
    floor."""
    _, on, truth, specs = _setup()
    at_floor = [
        b <= floor * (1 + 1e-12)
        for seed in (0, 1)
        for b, floor in _joint_bias(on, truth, specs, seed)
    ]
    assert sum(at_floor) >= 10, at_floor
    noisy = dataclasses.replace(
        truth,
        noise=tuple(
            dataclasses.replace(n, bias_instability=10 * n.bias_instability) for n in truth.noise
        ),
    )
    kinds = [ch.kind for ch in on.device.channels]
    got = _joint_bias(on, noisy, specs, 0)
    for kind, (b, floor) in zip(kinds, got):
        if kind == "gyro":
            assert b >= 4 * floor, got
