"""The position-constant bias in the joint fit (strapcal.analysis.nuisance_bias): the
main path's rule (larger of the datasheet and the projected estimate) on the joint
design, on bdus-v with its stand offsets estimated and stand errors drawn.

The thresholds come from the estimator's exact moments under the model, not from a
seed: s² = (r̄ᵀMr̄ − tr(MO))/tr(MU) with r̄ᵀMr̄ ≈ g·χ²_ν (Satterthwaite: mean tr(MC)
and variance 2·tr((MC)²) exact, C = σ_b²·U + O), so the σ_b the rule uses, max(datasheet,
s), has known quantiles and mean for the truth's σ_b."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import strapcal.analysis.nuisance_bias as NB
import strapcal.analysis.uncertainty as UN
from scipy.stats import chi2
from strapcal.analysis.bias_projection import StaticModel
from strapcal.analysis.montecarlo.runs import draw_stand_errors
from strapcal.analysis.nuisance import stand_offsets
from strapcal.analysis.uncertainty import combine
from strapcal.cli.demo import example_file
from strapcal.fit.channels import fit_channels, specs_from_service
from strapcal.fit.collect import collect
from strapcal.fit.tick_steps import with_tick_steps
from strapcal.service.loader import load_service_file
from strapcal.service.stand_model import ESTIMABLE
from strapcal.simulate.inmemory import simulated_raw
from strapcal.simulate.truth import load_truth
from test_truth_recovery import reduced

BAND = 1e-3  # two-sided: each channel-run's σ_b within the rule's 99.9 % band


@dataclasses.dataclass(frozen=True)
class Seen:
    """One channel-run: σ_b of the joint fit and of the main path, the datasheet's
    (reading units), and both paths' static models."""

    joint: float
    main: float
    datasheet: float
    joint_model: StaticModel
    main_model: StaticModel


def _runs(
    monkeypatch: pytest.MonkeyPatch, factor: float, seeds: range, rates: tuple[float, ...] = ()
) -> list[Seen]:
    """The channel-runs of bdus-v (its plan cut to the statics and the turns at
    `rates` °/s where given) with the truth's σ_b × `factor`, stand errors drawn."""
    service = load_service_file(str(example_file("bdus-v", "service.xml")))
    if rates:
        service = reduced(service, rates)
    names = tuple(n for n in ESTIMABLE if getattr(service.stand.accuracy, n) > 0.0)
    on = dataclasses.replace(service, stand=dataclasses.replace(service.stand, estimate=names))
    truth = load_truth(str(example_file("bdus-v", "truth.xml")), on)
    noise = tuple(
        dataclasses.replace(n, bias_instability=factor * n.bias_instability) for n in truth.noise
    )
    truth = dataclasses.replace(truth, noise=noise)
    joint_models: list[StaticModel] = []
    main_models: list[StaticModel] = []

    def record(into, original):  # type: ignore[no-untyped-def]
        def wrapped(*args):  # type: ignore[no-untyped-def]
            into.append(original(*args))
            return into[-1]

        return wrapped

    monkeypatch.setattr(NB, "joint_static_model", record(joint_models, NB.joint_static_model))
    monkeypatch.setattr(UN, "static_model", record(main_models, UN.static_model))
    specs = specs_from_service(on)
    static = [p.name for p in on.plan.positions if p.kind == "static"]
    out = []
    for seed in seeds:
        joint_models.clear()
        main_models.clear()
        common, own = draw_stand_errors(on, seed)
        raw = simulated_raw(on, dataclasses.replace(truth, stand=common, position_stand=own), seed)
        data = collect(on, raw, specs, True)
        sp = with_tick_steps(specs, data)
        fits = fit_channels(data.accumulator, sp, on.model.cv_folds, on.path, static)
        fits, _ = combine(on, data, fits, sp, [])
        joint, _ = stand_offsets(on, data, fits, [])
        kept = [(f, j) for f, j in zip(fits, joint) if f.kind in ("accelerometer", "gyro")]
        for (f, j), mj, mm in zip(kept, joint_models, main_models, strict=True):
            ch = on.device.channel(f.channel)
            sheet = ch.bias_instability / abs(ch.scale)
            assert f.quantisation < 1e-9 * sheet  # bdus-v reads volts: σ_b is max(datasheet, s)
            out.append(Seen(j.position_bias, f.position_bias, sheet, mj, mm))
    return out


def _law(model: StaticModel, datasheet: float, sigma: float) -> tuple[float, float, float, float]:
    """(g, ν, tr(MO), tr(MU)) of s² over every static for a true σ_b `sigma` (module doc)."""
    keep = np.ones(model.unit.shape[0], dtype=bool)
    M = model.projection(keep, datasheet)
    MC = M @ (sigma**2 * model.unit + model.other)
    mean, square = float(np.trace(MC)), float(np.sum(MC * MC.T))
    return (
        square / mean,
        mean**2 / square,
        float(np.sum(M * model.other)),
        float(np.sum(M * model.unit)),
    )


def _used_quantile(model: StaticModel, datasheet: float, sigma: float, p: float) -> float:
    """The p-quantile of the σ_b the rule uses, max(datasheet, s), reading units."""
    g, dof, off, den = _law(model, datasheet, sigma)
    s2 = (g * float(chi2.ppf(p, dof)) - off) / den
    return float(np.sqrt(max(datasheet**2, s2)))


def _used_mean_square(model: StaticModel, datasheet: float, sigma: float) -> float:
    """E[max(datasheet², s²)] (reading units²) by the χ² law of the module doc."""
    g, dof, off, den = _law(model, datasheet, sigma)
    x = (datasheet**2 * den + off) / g  # s² ≥ datasheet² ⇔ χ²_ν ≥ x
    # E[χ²·1(χ² ≥ x)] = ν·P(χ²_{ν+2} ≥ x)
    upper = (g * dof * float(chi2.sf(x, dof + 2)) - off * float(chi2.sf(x, dof))) / den
    return datasheet**2 * float(chi2.cdf(x, dof)) + upper


def _below(model: StaticModel, datasheet: float, sigma: float, level: float) -> float:
    """P(the rule's σ_b < `level`) for a true σ_b `sigma` (module doc's χ² law)."""
    g, dof, off, den = _law(model, datasheet, sigma)
    if level <= datasheet:
        return 0.0
    return float(chi2.cdf((level**2 * den + off) / g, dof))


def _allowed(p: list[float], alpha: float) -> int:
    """The fewest events K with P(more than K) < `alpha` among independent events of
    probabilities `p` (the Poisson-binomial law, by recursion)."""
    law = np.array([1.0])
    for q in p:
        law = np.concatenate([law * (1 - q), [0.0]]) + np.concatenate([[0.0], law * q])
    tail = 1.0 - np.cumsum(law)  # tail[K] = P(more than K)
    return int(np.argmax(tail < alpha))


def test_a_unit_three_times_its_datasheet_is_read_as_such(monkeypatch: pytest.MonkeyPatch) -> None:
    """Truth σ_b = 3× the datasheet, 3 runs × 4 gyros: σ_b below 1.5× the datasheet
    in no more channel-runs than the exact law allows at the 0.1 % level (about 1 %
    each: at most 2 of 12), and none above its exact 99.95 % quantile. The former
    rule (the datasheet unless a whitened test over every position rejected) kept
    the datasheet in 5 of these 12 channel-runs."""
    seen = _runs(monkeypatch, 3.0, range(3))
    p = [_below(s.joint_model, s.datasheet, 3 * s.datasheet, 1.5 * s.datasheet) for s in seen]
    low = sum(s.joint < 1.5 * s.datasheet for s in seen)
    assert low <= _allowed(p, BAND), (low, p, [s.joint / s.datasheet for s in seen])
    for s in seen:
        hi = _used_quantile(s.joint_model, s.datasheet, 3 * s.datasheet, 1 - BAND / 2)
        assert s.joint <= hi, (s.joint, hi)


def test_a_unit_at_its_datasheet_is_not_inflated_beyond_the_main_path(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """Truth σ_b at the datasheet, 2 runs × 4 gyros on the plan cut to the statics and
    the turns at 60 and 200 °/s (a third of the cost): the joint design's static model
    is the main path's (U, O, stand part) with the estimated offsets' patterns fixed
    and M·Q_E = 0; the joint rule's exact mean σ_b²
    is within 5 % of the main path's (three more directions projected out cost
    three of some twenty degrees of freedom), the mean σ_b² it used over the 8
    channel-runs is within 3 sd of its exact mean, and no channel-run exceeds its
    99.9 % quantile."""
    seen = _runs(monkeypatch, 1.0, range(2), (60.0, 200.0))
    exact_joint, exact_main, var = [], [], []
    for s in seen:
        ds = s.datasheet
        # one model: the joint fit's maps give the main path's U, O and stand part,
        # and its M is blind to the estimated offsets' patterns
        j, m = s.joint_model, s.main_model
        for a, b in ((j.unit, m.unit), (j.other, m.other), (j.stand, m.stand)):
            assert np.max(np.abs(a - b)) <= 1e-9 * np.max(np.abs(b))
        assert j.fixed is not None and m.fixed is None and j.fixed.shape[1] > 0
        M = j.projection(np.ones(j.unit.shape[0], dtype=bool), ds)
        assert np.max(np.abs(M @ j.fixed)) <= 1e-9 * np.max(np.abs(j.fixed))
        m2 = _used_mean_square(s.joint_model, ds, ds)
        exact_joint.append(m2 / ds**2)
        exact_main.append(_used_mean_square(s.main_model, ds, ds) / ds**2)
        hi = _used_quantile(s.joint_model, ds, ds, 1 - BAND / 2)
        assert s.joint <= hi, (s.joint, hi)
        # Var max(ds², s²) ≤ Var s² = 2g²ν/tr(MU)² (max(ds², ·) is 1-Lipschitz)
        g, dof, off, den = _law(s.joint_model, ds, ds)
        var.append(2 * g**2 * dof / den**2 / ds**4)
    assert np.mean(exact_joint) <= 1.05 * np.mean(exact_main), (exact_joint, exact_main)
    used = np.mean([(s.joint / s.datasheet) ** 2 for s in seen])
    assert used <= np.mean(exact_joint) + 3 * np.sqrt(np.mean(var) / len(seen)), used
