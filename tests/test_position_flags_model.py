"""Outlier flags against the error model (strapcal.fit.position_flags.reflag,
strapcal.analysis.within_position): what the stand errors leave inside a position is
predicted, clean data with stand errors are not flagged, planted faults are."""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator

import numpy as np
import pytest
from strapcal.analysis.montecarlo.runs import draw_stand_errors, run_seeds
from strapcal.analysis.pipeline import calibrate
from strapcal.analysis.plan_design import plan_design
from strapcal.analysis.within_position import within_position_var
from strapcal.fit.channels import specs_from_service
from strapcal.model.kinematics import StandErrors
from strapcal.readers import ServiceRawData
from strapcal.readers.samples import PositionSamples, SampleChunk
from strapcal.service import StandAccuracy
from strapcal.service.features import parse_feature
from strapcal.simulate.inmemory import fit_in_memory, fixed_degree, simulated_raw
from test_truth_recovery import example, reduced


@pytest.mark.parametrize("name", ["psi_m", "psi_i"])
def test_within_position_misfit_is_what_a_noise_free_run_leaves(name: str) -> None:
    """One table angle off by exactly its accuracy (common model), no noise: each
    turning position's residual spread about its mean, √(RMS² − r̄²), is the
    predicted one to 5 % wherever it is above 1e-5 of the channel's white noise per
    sample (above the rounding of exact readings), reduced bib plan."""
    service, truth = example("bib")
    service = reduced(service)
    delta = 30.0 / 206264.8  # 30″: far above the rounding of the noise-free readings
    stand = dataclasses.replace(
        service.stand, accuracy=StandAccuracy(**{name: delta}), error_model="common"
    )
    service = dataclasses.replace(service, stand=stand)
    specs = fixed_degree(specs_from_service(service), [2, 2, 2, 1, 1, 1])
    run = fit_in_memory(
        service,
        truth,
        1,
        noise=False,
        quantise=False,
        stand_errors=StandErrors(**{name: delta}),
        specs=specs,
    )
    design = plan_design(service)
    index = {p.name: k for k, p in enumerate(service.plan.positions)}
    checked = 0
    for fit in run.fits:
        feats = tuple(parse_feature(f) for f in fit.features)
        want = within_position_var(service, design, feats, fit.coefficients)
        got = np.array([max(r.rms_residual**2 - r.mean_residual**2, 0.0) for r in fit.positions])
        k = np.array([index[r.position] for r in fit.positions])
        want = want[k]
        ch = service.device.channel(fit.channel)
        noise = ch.noise_density * np.sqrt(service.interface.sample_rate) / ch.scale
        big = want > (1e-5 * noise) ** 2  # above the rounding of the exact readings
        if not big.any():
            continue
        ratio = np.sqrt(got[big] / want[big])
        assert np.all(np.abs(ratio - 1.0) < 0.05), (fit.channel, ratio.min(), ratio.max())
        checked += int(big.sum())
    assert checked >= 20


def _planted(raw: ServiceRawData, channel: int, faults: dict[str, str]) -> ServiceRawData:
    """`raw` with a fault planted in `channel` at named positions: "step" adds 3
    LSB to every sample, "burst" adds white noise of 8 LSB."""

    def wrap(ps: PositionSamples, kind: str) -> PositionSamples:
        def chunks() -> Iterator[SampleChunk]:
            rng = np.random.default_rng(4)
            for c in ps.chunks():
                r = c.readings.copy()
                n = r.shape[0]
                r[:, channel] += 3.0 if kind == "step" else 8.0 * rng.standard_normal(n)
                yield dataclasses.replace(c, readings=r)

        return PositionSamples(ps.position, ps.quality, chunks)

    positions = [wrap(p, faults[p.position]) if p.position in faults else p for p in raw.positions]
    return dataclasses.replace(raw, positions=positions)


def test_planted_faults_are_flagged_among_stand_errors() -> None:
    """bib, stand errors drawn from the accuracies ("both"), G2 given a 3 LSB step at
    one static position (30σ of its mean's white noise) and a vibration burst (8 LSB
    white) at one turn: exactly those two positions are flagged, by their own rules
    (offset, scatter about the mean); no other channel has a flag."""
    service, truth = example("bib")
    common, own = draw_stand_errors(service, run_seeds(5, 1)[0][1])
    truth = dataclasses.replace(truth, stand=common, position_stand=own)
    static = next(p.name for p in service.plan.positions if p.kind == "static")
    turn = next(p.name for p in service.plan.positions if p.kind != "static")
    ids = [c.id for c in service.device.channels]
    faults = {static: "step", turn: "burst"}
    raw = _planted(simulated_raw(service, truth, 3), ids.index("G2"), faults)
    results = calibrate(service, raw, with_budget=False)
    fits = {f.channel: f for f in results.fits}
    assert set(fits["G2"].flagged_positions) == {static, turn}
    assert all(not f.flagged_positions for c, f in fits.items() if c != "G2")
    rows = {r.position: r for r in fits["G2"].residuals}
    assert abs(rows[static].mean) > 2.5  # the step, in the mean
    spread = np.sqrt(rows[turn].rms ** 2 - rows[turn].mean ** 2)
    assert spread > 5.0  # the burst, in the scatter about the mean
