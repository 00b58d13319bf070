"""ν_eff of the canonical method's corrected values (`strapcal.analysis.canonical_dof`,
`strapcal.analysis.canonical_group_offsets`): a model-corrected value carries the
position-constant offset also through the regression's higher-degree coefficients it
removes. With the offsets by length group, each group's net share (means ⊕ correction
⊕ their covariance) keeps that group's ν: on bdus-d the correction takes the 3 s
turns' offset (a group of ν ≈ 1–6) back out of the means, so the share left rests on
the well-determined groups (the printed σ² of β/δ has ν ≈ 70–200 over 200 Monte Carlo
runs, benchmarks/nu_check.py), where the rule before gave the whole share the 3 s
group's ν (k up to 14)."""

from __future__ import annotations

import dataclasses as dc
import math
import sys

import numpy as np
import pytest
from conftest import ROOT
from strapcal.analysis import canonical_dof
from strapcal.analysis.canonical.errors import canonical_errors
from strapcal.analysis.canonical_group_offsets import GroupOffsets
from strapcal.analysis.montecarlo.runs import draw_stand_errors
from strapcal.analysis.pipeline import calibrate
from strapcal.analysis.plan_design import rate_immune
from strapcal.fit.offset_variance import offset_variance
from strapcal.simulate.inmemory import simulated_raw

sys.path.insert(0, str(ROOT / "benchmarks"))
from clean_cases import case, vary  # noqa: E402


def _canonical() -> dict:
    """bdus-d under the varied truth (nonlinear terms: corrected values; bias
    instability 10× the datasheet: the data's offset, Type A), one seed."""
    service, truth = case("bdus-d")
    truth = vary(service, truth, "varied")
    common, own = draw_stand_errors(service, 9001)
    raw = simulated_raw(service, dc.replace(truth, stand=common, position_stand=own), 5001)
    r = calibrate(service, raw, True, [], None, with_budget=False)
    assert r.canonical is not None
    return {(c.channel, p.name): p for c in r.canonical.channels for p in c.parameters}


def test_each_groups_net_offset_share_keeps_its_own_dof(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    seen: dict = {}
    real = canonical_dof.group_offsets

    def spy(*a, **k):  # type: ignore[no-untyped-def]
        seen["args"], seen["out"] = (a, k), real(*a, **k)
        return seen["out"]

    monkeypatch.setattr(canonical_dof, "group_offsets", spy)
    new = _canonical()
    (service, data, result, fits, subset, t_ref), _ = seen["args"]
    groups: dict[str, GroupOffsets] = seen["out"]
    assert groups, "bdus-d's varied run keeps its offsets by length group"
    # the groups' shares add to the whole offset share (canonical_errors and the
    # correction are linear in the offsets' variances): the means' offsets of every
    # canonical position at once, and the correction's share of the rule before
    by_id = {f.channel: f for f in fits}
    ids = [c.id for c in service.device.channels]
    b = {
        n: np.array(
            [
                math.sqrt(offset_variance(by_id[c], n, data.accumulator.position(n).count))
                if c in groups
                else 0.0
                for c in ids
            ]
        )
        for n in (p.position for p in (*subset.static, *subset.dynamic))
    }
    stand = rate_immune(service).stand
    means = canonical_errors(
        service.device,
        stand,
        subset,
        result,
        b,
        angle_errors=service.stand.error_model,
        rates_used=data.realised_rate or None,
    )
    corr = canonical_dof._correction_offsets(service, data, result, fits, subset, t_ref)
    checked = 0
    for ch in means.channels:
        if ch.channel not in groups:
            continue
        for p in ch.physical:
            u, cross = corr.get(ch.channel, {}).get(p.name, (0.0, 0.0))
            if math.isfinite(u) and math.isfinite(cross):
                whole = p.sigma_noise**2 + u**2 + cross
                total = groups[ch.channel].total(p.name)
                assert total == pytest.approx(whole, rel=1e-9), (ch.channel, p.name)
                checked += 1
    assert checked >= 24

    # the rule before: the whole share of a corrected value at the means' ν
    monkeypatch.setattr(canonical_dof, "group_offsets", lambda *a, **k: {})
    old = _canonical()
    raised = 0
    for key, p in new.items():
        q = old[key]
        assert p.sigma_total == q.sigma_total and p.value == q.value  # only ν, k move
        if p.sigma_noise_corrected is None:  # the means alone: per group as before
            assert p.coverage_factor == q.coverage_factor, key
            continue
        raised += q.coverage_factor > 2.2 and p.coverage_factor < 2.06
    # β and the axis angles of bdus-d's four gyros rest on the 3 s turns' means
    assert raised >= 6, raised


def test_the_dof_of_a_linear_combination_of_group_variances_matches_a_simulation() -> None:
    """Σ_j c_j·ŝ_j² with independent ŝ_j² ~ s_j²·χ²_ν/ν, one c_j negative (a correction
    taking a group's offset back out): 2·E²/Var over seeded draws against the rule's
    (Σ c_j s_j²)²/Σ (c_j s_j²)²/ν_j, and against the rule before (one ν for the sum)."""
    shares = (0.004, 0.9, -0.3, 0.5, 0.35)  # c_j·s_j², one group nearly cancelled
    dofs = (2.0, 18.0, 22.0, math.inf, 24.0)
    g = GroupOffsets({"p": shares}, dofs)
    rng = np.random.default_rng(7)
    n = 400_000
    draws = sum(
        s * (rng.chisquare(nu, n) / nu if math.isfinite(nu) else np.ones(n))
        for s, nu in zip(shares, dofs)
    )
    nu_mc = 2.0 * np.mean(draws) ** 2 / np.var(draws)
    nu_rule = g.total("p") ** 2 / g.denominator("p")
    assert nu_rule == pytest.approx(nu_mc, rel=0.03)
    assert nu_rule > 10 * min(dofs)  # the smallest group's ν would be far off
