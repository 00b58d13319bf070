"""One error model (strapcal.analysis.uncertainty): the printed σ holds, the noise
comes from the data, sub-LSB channels calibrate, outlier flags are calibrated."""

from __future__ import annotations

import dataclasses

import numpy as np
from strapcal.analysis.montecarlo.report import run_montecarlo
from strapcal.analysis.montecarlo.runs import draw_stand_errors, run_seeds
from strapcal.analysis.pipeline import calibrate
from strapcal.fit.channels import specs_from_service
from strapcal.simulate.inmemory import fixed_degree, simulated_raw, white_noise_only
from strapcal.simulate.truth import ChannelNoise
from test_truth_recovery import example, reduced


def test_printed_sigma_holds_in_a_small_monte_carlo() -> None:
    """24 runs of the reduced bib plan, stand errors drawn from the accuracies under
    the "both" model: spread over the printed σ. The median ratio over the regression's
    parameters lies in [0.8, 1.25] and every one in [0.45, 1.8] — a σ off by 2× fails
    (the ratio's sampling σ is ≈ 1/√46 = 15 %)."""
    service, truth = example("bib")
    service = reduced(service)
    specs = fixed_degree(specs_from_service(service), [2, 2, 2, 1, 1, 1])
    report = run_montecarlo(service, white_noise_only(truth), 24, 5, jobs=2, specs=specs)
    ratios = np.array([r.ratio for r in report.rows if r.method == "regression"])
    assert 0.8 <= float(np.median(ratios)) <= 1.25, ratios
    off = [
        (r.channel, r.parameter, round(r.ratio, 2))
        for r in report.rows
        if r.method == "regression" and not 0.45 <= r.ratio <= 1.8
    ]
    assert not off, off


def test_a_sub_lsb_channel_calibrates_with_its_quantisation_floor() -> None:
    """G1 noiseless: its static readings are constant whole LSB. The run calibrates,
    and G1's σ holds the Δ/√12 floor of a rounding error that stays put."""
    service, truth = example("bib")
    service = reduced(service)
    ids = [c.id for c in service.device.channels]
    noise = list(truth.noise)
    noise[ids.index("G1")] = ChannelNoise()
    truth = dataclasses.replace(truth, noise=tuple(noise))
    results = calibrate(service, simulated_raw(service, truth, 3))
    g1 = next(f for f in results.fits if f.channel == "G1")
    assert g1.quantisation_floor > 0.2 and abs(g1.quantisation_floor - 12**-0.5) < 0.05
    assert all(np.isfinite(p.sigma) and p.sigma > 0 for p in g1.parameters)
    other = next(f for f in results.fits if f.channel == "G2")
    assert other.quantisation_floor < 1e-3  # noise far above 1 LSB dithers the rounding


def test_no_false_flags_with_stand_errors_inside_the_accuracies() -> None:
    """Clean data, stand errors drawn from the accuracies ("both"): at most 1 % of
    the positions × channels flagged (the rule: each position against what noise ⊕
    bias instability ⊕ the stand model predict for its mean and for its scatter,
    strapcal.fit.position_flags.reflag)."""
    service, truth = example("bib")
    common, own = draw_stand_errors(service, run_seeds(21, 1)[0][1])
    truth = dataclasses.replace(truth, stand=common, position_stand=own)
    results = calibrate(service, simulated_raw(service, truth, 8), with_budget=False)
    flagged = sum(len(f.flagged_positions) for f in results.fits)
    total = sum(len(f.residuals) for f in results.fits)
    assert flagged <= 0.01 * total, [(f.channel, f.flagged_positions) for f in results.fits]
