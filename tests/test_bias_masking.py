"""One faulty static among few does not hide behind the σ it inflates
(strapcal.analysis.bias_projection.bias_from_data's leave-one-out test).

With S statics a fault r raises the data's bias σ² by ≈ r²/S, so where S ≤ k² (the
canonical 24 statics at k = 5) no size of fault reaches k·σ of the σ it inflated: the
offset rule alone never flagged it, and the σ of every parameter grew instead."""

from __future__ import annotations

from strapcal.analysis.pipeline import calibrate
from strapcal.fit.channels import specs_from_service
from strapcal.simulate.inmemory import fixed_degree, simulated_raw
from test_nuisance_checks import _stepped
from test_truth_recovery import example, reduced


def test_one_faulty_static_of_24_is_flagged_and_keeps_out_of_the_bias_sigma() -> None:
    service, truth = example("bib")
    service = reduced(service)
    specs = fixed_degree(specs_from_service(service), [2, 2, 2, 1, 1, 1])
    raw = simulated_raw(service, truth, 7)
    statics = [p.name for p in service.plan.positions if p.kind == "static"]
    assert len(statics) == 24
    clean = {f.channel: f for f in calibrate(service, raw, True, [], specs, False).fits}
    assert not any(f.flagged_positions for f in clean.values())
    # 2e-5 m/s² on A1 (≈ 12σ of a static's mean there) at the seventh static
    bad = calibrate(service, _stepped(raw, 0, statics[6], 2e-5), True, [], specs, False)
    fits = {f.channel: f for f in bad.fits}
    assert fits["A1"].flagged_positions == (statics[6],)
    assert all(not f.flagged_positions for c, f in fits.items() if c != "A1")
    # the σ the other 23 give, not the fault's: within 30 % of the clean run's
    seen, before = fits["A1"].bias_instability_data, clean["A1"].bias_instability_data
    assert seen <= 1.3 * max(before, fits["A1"].bias_instability), (seen, before)
