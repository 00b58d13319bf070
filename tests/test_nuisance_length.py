"""The length groups in the joint fit of K and the stand offsets
(strapcal.analysis.nuisance_length, issue 11 item 5): the REML with the estimated
offsets' patterns fitted away, and on mems6 with a 3 s bias (no τ_c stated) the
groups reach the results file and the joint σ moves from the one-σ rule's towards
the exact covariance the simulator's AR(1) bias implies."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest
import strapcal.analysis.nuisance as NU
from strapcal.analysis.bias_length import grouped_variances
from strapcal.analysis.montecarlo.runs import draw_stand_errors
from strapcal.analysis.nuisance import stand_offsets
from strapcal.analysis.pipeline import calibrate
from strapcal.analysis.plan_design import plan_design
from strapcal.analysis.uncertainty import combine
from strapcal.fit.channels import fit_channels, specs_from_service
from strapcal.fit.collect import collect
from strapcal.fit.tick_steps import with_tick_steps
from strapcal.results.read import load_results
from strapcal.results.write import write_results
from strapcal.service.loader import load_service_file
from strapcal.service.stand_model import ESTIMABLE
from strapcal.simulate.inmemory import simulated_raw
from strapcal.simulate.truth import load_truth

DEVICE = Path(__file__).parent.parent / "benchmarks" / "devices" / "mems6-tau3-unstated"


def _design(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """A position-level design: means (P, F), counts (8 s and 30 s at 10 Hz), (XᵀWX)⁻¹
    and M = I − H (bias_moments' hat)."""
    P, F = 60, 4
    xbar = np.column_stack([np.ones(P), rng.standard_normal((P, F - 1))])
    counts = np.where(np.arange(P) % 2 == 0, 80.0, 300.0)
    inv = np.linalg.inv((xbar * counts[:, None]).T @ xbar)
    M = np.eye(P) - xbar @ inv @ (xbar * counts[:, None]).T
    return xbar, counts, inv, M


def test_the_fixed_patterns_are_fitted_away_and_the_groups_recovered() -> None:
    """Mean residuals r̄ = M·b + Q·c + e, b of variance 4 at the 8 s positions and 1 at
    the 30 s ones, Q two patterns a stand offset leaves (M·b̄): with Q fixed the
    estimate does not move with c (to rounding) while without it a large c ruins it;
    over 200 draws the mean ŝ_j² is within 4 standard errors of the truth."""
    rng = np.random.default_rng(7)
    xbar, counts, inv, M = _design(rng)
    P = len(counts)
    Q = M @ rng.standard_normal((P, 2))
    other = 0.25 * np.eye(P)
    truth = np.where(counts == 80.0, 4.0, 1.0)
    args = (xbar, counts, np.arange(P), inv, other)
    draws = []
    for k in range(200):
        r = M @ (np.sqrt(truth) * rng.standard_normal(P)) + 0.5 * rng.standard_normal(P)
        found = grouped_variances(*args, r, 10.0, Q)
        assert found is not None and found.lengths == ((8.0, 8.0), (30.0, 30.0))
        draws.append(found.variance)
        if k < 3:
            moved = grouped_variances(*args, r + Q @ np.array([300.0, -200.0]), 10.0, Q)
            assert moved is not None
            np.testing.assert_allclose(moved.variance, found.variance, rtol=1e-6)
            ruined = grouped_variances(*args, r + Q @ np.array([300.0, -200.0]), 10.0)
            assert ruined is not None and np.max(ruined.variance) > 100.0
    d = np.array(draws)
    se = d.std(axis=0, ddof=1) / np.sqrt(len(d))
    assert np.all(np.abs(d.mean(axis=0) - np.array([4.0, 1.0])) <= 4.0 * se), (d.mean(0), se)


def _ar1_mean_share(n: int, phi: float) -> float:
    """Var of the mean of n samples of a stationary AR(1) of unit variance, coefficient
    phi (the simulator's bias, strapcal.simulate.files): (n + 2Σ(n−k)φᵏ)/n²."""
    k = np.arange(1, n)
    return float((n + 2.0 * np.sum((n - k) * phi**k)) / n**2)


@pytest.fixture(scope="module")
def mems6_run():  # type: ignore[no-untyped-def]
    sf = load_service_file(str(DEVICE / "service.xml"))
    truth = load_truth(str(DEVICE / "truth.xml"), sf)
    noise = tuple(
        dataclasses.replace(n, bias_instability=10 * n.bias_instability) for n in truth.noise
    )
    names = tuple(n for n in ESTIMABLE if getattr(sf.stand.accuracy, n) > 0.0)
    on = dataclasses.replace(sf, stand=dataclasses.replace(sf.stand, estimate=names))
    common, own = draw_stand_errors(on, 2)
    truth = dataclasses.replace(truth, noise=noise, stand=common, position_stand=own)
    raw = simulated_raw(on, truth, 2)
    specs = specs_from_service(on)
    data = collect(on, raw, specs, True)
    specs = with_tick_steps(specs, data)
    static = [p.name for p in on.plan.positions if p.kind == "static"]
    fits = fit_channels(data.accumulator, specs, on.model.cv_folds, on.path, static)
    fits, _ = combine(on, data, fits, specs, [])  # the main path's σ, before the joint fit
    return on, truth, raw, data, fits


def _joint(service, data, fits, monkeypatch, grouped: bool):  # type: ignore[no-untyped-def]
    """The joint fit's fits, groups and (sources, the σ of the bias columns the
    covariance is taken under, JointFit); `grouped` False: the one-σ rule."""
    seen = []
    real = NU.joint_fit

    def record(src, rbar, E, Sinv=None, bias_sd=None):  # type: ignore[no-untyped-def]
        out = real(src, rbar, E, Sinv, bias_sd)
        P = src.white[0].shape[0]
        law = src.sd[src.Rz.shape[1] - len(src.white) * P :] if bias_sd is None else bias_sd
        seen.append((src, law, out))
        return out

    monkeypatch.setattr(NU, "joint_fit", record)
    if not grouped:
        monkeypatch.setattr(NU, "joint_length_shares", lambda *a: None)
    groups: dict = {}
    out, est = stand_offsets(service, data, fits, [], groups)
    monkeypatch.undo()
    assert est is not None
    return out, groups, seen[-1]


def test_the_joint_sigma_follows_the_length_groups(mems6_run, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    """mems6, bias 10× its datasheet with τ_c 3 s (not stated), the offsets estimated:
    the joint fit's K covariance has one part per length group, the 8 s turns' group
    carries more than the 30 s statics' (φ ratio ≈ 3.4), and its bias part is nearer
    the exact one — the joint fit's own gains applied to the AR(1) means' exact
    variances — than the one-σ rule's, larger where the one-σ rule is too small."""
    service, truth, _, data, main_fits = mems6_run
    chans = [c for c in service.device.channels if c.kind in ("accelerometer", "gyro")]
    accel = [c.kind == "accelerometer" for c in chans]
    d = plan_design(service)  # the samples of each position the simulator draws
    counts = np.add.reduceat(d.weight, np.flatnonzero(np.r_[True, np.diff(d.position) != 0]))
    rate = service.interface.sample_rate
    ratios, estimates = {}, {}
    for grouped in (True, False):
        fits, groups, (src, sd, joint) = _joint(service, data, main_fits, monkeypatch, grouped)
        by_id = {f.channel: f for f in fits}
        estimates[grouped] = [f.coefficients for f in fits]
        v = []
        noise = dict(zip((c.id for c in service.device.channels), truth.noise))
        for c in chans:
            n = noise[c.id]
            phi = np.exp(-1.0 / (rate * n.correlation_time))
            b = n.bias_instability / abs(c.scale)  # reading units
            share = np.array([_ar1_mean_share(int(k), phi) for k in counts])
            v.append(b**2 * share + by_id[c.id].quantisation ** 2)
        v_all = np.concatenate(v)
        r = []
        for k, c in enumerate(chans):
            f = by_id[c.id]
            gain = joint.bias_maps[k] / sd  # a unit offset at each bias column → K̂
            exact = np.diag((gain * v_all) @ gain.T)
            printed = np.diag(f.correlated_covariance)
            if grouped:
                assert f.bias_parts is not None
                total = sum(C for C, _ in f.bias_parts)
                np.testing.assert_allclose(total, f.correlated_covariance, rtol=1e-9, atol=0)
                recs = groups[c.id]
                # a channel pooled to one group keeps the one σ (no offset shares)
                assert (f.offset_shares is None) == (recs == ()), (c.id, recs)
                # the plan's 8 s, 24 s and 30 s groups, or fewer where the joint design
                # cannot tell a group's variance (strapcal.analysis.bias_pooling)
                assert {g.shortest for g in recs} <= {8.0, 24.0, 30.0}, (c.id, recs)
                # the accelerometers' groups are well determined (ν ≈ 10–20): the 8 s
                # turns keep their own, larger variance; the gyros' 8 s turns much less
                # so (their stand misfit dominates: ν ≈ 0.1–3)
                if accel[k]:
                    assert recs[0].shortest == 8.0 and recs[0].sigma > recs[-1].sigma, recs
            else:
                assert f.bias_parts is None and f.offset_shares is None and groups[c.id] == ()
            r.append(printed / exact)
        ratios[grouped] = r
    for a, b in zip(estimates[True], estimates[False]):  # the GLS weights are the one σ's
        np.testing.assert_array_equal(a, b)
    g = np.log(np.concatenate([x for x, a in zip(ratios[True], accel) if a]))
    one = np.log(np.concatenate([x for x, a in zip(ratios[False], accel) if a]))
    assert np.mean(np.abs(g)) < 0.6 * np.mean(np.abs(one)), (
        np.mean(np.abs(g)),
        np.mean(np.abs(one)),
    )
    small = one < np.log(0.7)  # the one-σ rule's σ² too small by 30 % or more
    assert small.sum() >= 5 and np.all(g[small] > one[small])


def test_the_groups_reach_the_results_file(mems6_run, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    service, _, raw, _, _ = mems6_run
    res = calibrate(service, raw, True, [], None, with_budget=False)
    path = tmp_path / "results.xml"
    write_results(res, path)
    back = load_results(path)
    assert res.stand_estimate is not None
    for f, mine in zip(back.fits, res.fits):
        if f.kind in ("accelerometer", "gyro"):
            assert f.bias_length_groups == mine.bias_length_groups, f.channel
        if f.kind == "accelerometer":  # determined: kept apart (the gyros' 8 s pool, bias_pooling)
            assert f.bias_length_groups is not None and len(f.bias_length_groups) == 3


def test_one_length_group_keeps_the_one_sigma_rule(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    """bib's reduced plan (10 s and 12 s positions: one group): the joint fit is taken
    under its GLS prior (no `bias_sd`, so its numbers are the one-σ rule's to the bit),
    no parts by group, no offset shares and no groups in the results."""
    from test_nuisance import PLANTED_PSI_M, _run, _setup

    _, on, truth, specs = _setup()
    laws = []
    real = NU.joint_fit

    def record(src, rbar, E, Sinv=None, bias_sd=None):  # type: ignore[no-untyped-def]
        laws.append(bias_sd)
        return real(src, rbar, E, Sinv, bias_sd)

    monkeypatch.setattr(NU, "joint_fit", record)
    _, res = _run(on, truth, specs, 11, PLANTED_PSI_M)
    assert res.stand_estimate is not None and laws == [None]
    assert all(f.bias_length_groups is None for f in res.fits)
