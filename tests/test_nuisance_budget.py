"""The budget with the stand offsets estimated with K (issue 11 item 5, strapcal.analysis
.nuisance, .nuisance_plan): the σ parts the budget prints are the joint fit's, they
combine to the σ the parameter tables print, the stand part is what holds after the
estimation (≈ 0 for an exact stand), and `strapcal budget` shows the same joint σ
before any data exists."""

from __future__ import annotations

import dataclasses

import numpy as np
from strapcal.analysis.budget.parts import combined_parts
from strapcal.analysis.montecarlo.runs import draw_stand_errors
from strapcal.analysis.nuisance import estimate_stand
from strapcal.analysis.nuisance_plan import nominal_fits, posterior_tolerance_budget
from strapcal.analysis.pipeline import calibrate
from strapcal.analysis.plan_design import plan_design
from strapcal.analysis.stand_requirements import nominal_analyses, tolerance_budget
from strapcal.cli.budget import budget_text
from strapcal.results import STAND_PARAMETERS
from strapcal.service import ServiceFile
from strapcal.simulate.inmemory import simulated_raw
from test_nuisance import _setup

SEED = 3


def _calibrated(service: ServiceFile, truth, specs):
    common, own = draw_stand_errors(service, SEED)
    raw = simulated_raw(service, dataclasses.replace(truth, stand=common, position_stand=own), SEED)
    return calibrate(service, raw, True, [], specs, with_budget=True)


def _scaled(service: ServiceFile, factor: float) -> ServiceFile:
    """`service` with every stand accuracy times `factor`."""
    acc = service.stand.accuracy
    new = dataclasses.replace(acc, **{n: getattr(acc, n) * factor for n in STAND_PARAMETERS})
    return dataclasses.replace(service, stand=dataclasses.replace(service.stand, accuracy=new))


def _printed(results) -> dict[tuple[str, str], float]:
    """(channel, parameter) → the σ the fits section prints, β relative."""
    out = {}
    for f in results.fits:
        for p in f.parameters:
            out[f.channel, p.name] = p.sigma / abs(p.value) if p.name == "beta" else p.sigma
    return out


def test_budget_parts_are_the_joint_fits_and_add_to_the_printed_sigma() -> None:
    """Reduced bib plan, stand errors drawn, every offset asked for: in the results'
    budget σ_noise ⊕ σ_bias ⊕ σ_stand = σ_total = the printed σ for every parameter;
    and with the stand's accuracies cut 10⁵× (an all but exact stand) the stand part
    is < 1 % of the total everywhere, while noise and bias keep the total — the
    decomposition against the per-channel (OLS) noise and prior bias broke this."""
    _, on, truth, specs = _setup()
    res = _calibrated(on, truth, specs)
    printed = _printed(res)
    checked = 0
    for e in res.budget.parameters:
        parts = np.sqrt(e.sigma_noise**2 + e.sigma_bias_instability**2 + e.sigma_stand**2)
        assert abs(parts - e.sigma_total) <= 1e-9 * e.sigma_total, e
        if (e.channel, e.parameter) in printed:
            assert abs(e.sigma_total - printed[e.channel, e.parameter]) <= 1e-9 * e.sigma_total
            checked += 1
    assert checked >= 40
    exact = _scaled(on, 1e-5)
    res = _calibrated(exact, truth, specs)
    for e in res.budget.parameters:
        assert e.sigma_stand <= 0.01 * e.sigma_total, e


def test_plan_budget_shows_the_joint_sigma_before_any_data() -> None:
    """`strapcal budget` with <accuracy estimate>: every toleranced parameter's σ is
    the joint fit's on the nominal rows (its parts add up), and a calibration
    of simulated data prints the same σ within 30 % (the data's own noise and bias
    estimates differ a little from the datasheet's)."""
    _, on, truth, specs = _setup()
    analyses = nominal_analyses(on)
    prior = tolerance_budget(on, analyses)  # the rows, in order
    post, estimate = posterior_tolerance_budget(on, analyses)
    assert estimate is not None and [o.name for o in estimate.offsets] == ["psi_m"]
    assert len(post) == len(prior) > 0
    for a, b in zip(prior, post):
        assert (a.channel, a.parameter) == (b.channel, b.parameter)
        assert abs(np.hypot(b.sigma_noise, b.sigma_stand) - b.sigma_total) <= 1e-9 * b.sigma_total
    text = budget_text(on)
    assert "what holds after estimating the stand offsets with K" in text
    # A calibration of data at the same degrees prints the same joint σ.
    fits, _ = estimate_stand(on, plan_design(on), nominal_fits(on, specs))
    res = _calibrated(on, truth, specs)
    by_channel = {f.channel: f for f in fits}
    for e in res.budget.parameters:
        ch = on.device.channel(e.channel)
        names = [a.parameters for a in analyses if a.channel == e.channel][0]
        k = names.index(e.parameter)
        plan = combined_parts(by_channel[e.channel], (ch.alpha_x, ch.alpha_z))["total"][k]
        assert 0.7 <= e.sigma_total / plan <= 1.3, (e, plan)
