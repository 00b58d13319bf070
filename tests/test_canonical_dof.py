"""ν_eff of the canonical method's corrected values (`strapcal.analysis.canonical_dof`):
a model-corrected value carries the position-constant offset also through the
regression's higher-degree coefficients it removes; that share is Type A with the
offset's few dof, so it lowers ν_eff against the means-only split."""

from __future__ import annotations

import dataclasses as dc
import sys

import pytest
from conftest import ROOT
from strapcal.analysis import canonical_dof
from strapcal.analysis.montecarlo.runs import draw_stand_errors
from strapcal.analysis.pipeline import calibrate
from strapcal.simulate.inmemory import simulated_raw

sys.path.insert(0, str(ROOT / "benchmarks"))
from clean_cases import case, vary  # noqa: E402


def _canonical(monkeypatch: pytest.MonkeyPatch | None = None) -> dict:
    """bdus-d under the varied truth (nonlinear terms: corrected values; bias
    instability 10× the datasheet: the data's offset, Type A), one seed."""
    service, truth = case("bdus-d")
    truth = vary(service, truth, "varied")
    common, own = draw_stand_errors(service, 9001)
    raw = simulated_raw(service, dc.replace(truth, stand=common, position_stand=own), 5001)
    r = calibrate(service, raw, True, [], None, with_budget=False)
    assert r.canonical is not None
    return {(c.channel, p.name): p for c in r.canonical.channels for p in c.parameters}


def test_a_corrected_value_counts_the_corrections_offset_share(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    new = _canonical()
    # The means-only split of before: the correction's share left out.
    monkeypatch.setattr(canonical_dof, "_correction_offsets", lambda *a, **k: {})
    old = _canonical()
    corrected = [
        k for k, p in new.items() if p.sigma_noise_corrected is not None and p.effective_dof
    ]
    assert corrected
    lower = 0
    for key, p in new.items():
        q = old[key]
        assert p.sigma_total == q.sigma_total and p.value == q.value  # only ν, k move
        if key not in corrected:
            assert (p.effective_dof, p.coverage_factor) == (q.effective_dof, q.coverage_factor)
            continue
        # the share moves from the white part (ν_w ≈ 10⁴) to the offset (ν_b ≈ 20)
        assert q.effective_dof is None or p.effective_dof <= q.effective_dof * (1 + 1e-9), key
        grew = p.sigma_noise_corrected > 1.5 * p.sigma_noise
        lower += grew and (q.effective_dof is None or p.effective_dof < 0.9 * q.effective_dof)
    # β and the axis angles of bdus-d's gyros carry the cubic term's correction
    assert lower >= 4, lower
