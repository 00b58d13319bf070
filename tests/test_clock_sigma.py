"""The sample clock's period σ in every printed σ, the results file and the protocol.

A turn's rate from a logged angle on the device's sample clock (`strapcal.fit.sample_clock`)
is dψ/dk over the fitted period b̂, so b̂'s relative error δb/b is one common relative
error of every turn's rate. A gyro's output is K·Ω, so a relative rate error δ moves
its fitted scale by β·δ exactly: that is the independent reference for the rate part.
Before, a logged angle made the rate immune (`plan_design.rate_immune`), and δb/b reached
no σ: at a 10 ms time field the gyro β spread 3.4–12× its σ (REPORT-hH, 40 runs).
"""

from __future__ import annotations

import dataclasses

import pytest
from conftest import EXAMPLES
from strapcal.analysis import pipeline
from strapcal.analysis.pipeline import calibrate
from strapcal.analysis.plan_design import with_clock
from strapcal.render import i18n
from strapcal.render.protocol.format import Formatter, resolve
from strapcal.render.protocol.sample_clock import sample_clock_note
from strapcal.render.typst.escape import markup
from strapcal.results import Results
from strapcal.results.read import results_from_bytes
from strapcal.results.write import results_to_bytes
from strapcal.service.loader import load_service_file
from strapcal.simulate.inmemory import simulated_raw
from strapcal.simulate.pc_stamps import PcStamps
from strapcal.simulate.truth import load_truth


@pytest.fixture(scope="module")
def runs() -> tuple[Results, Results]:
    """bib stamped by a PC (1 ms, 50 ppm device clock): calibrated as shipped, and with
    the clock's σ held at 0 (the old immune rate) for the reference."""
    sf = load_service_file(str(EXAMPLES / "bib" / "service.xml"))
    truth = load_truth(str(EXAMPLES / "bib" / "truth.xml"), sf)
    raw = simulated_raw(sf, dataclasses.replace(truth, stamps=PcStamps(1e-3, 0.0, 50e-6)), 3)
    with_sigma = calibrate(sf, raw, quiet=True)
    mp = pytest.MonkeyPatch()
    mp.setattr(pipeline, "time_base", lambda service, *_: with_clock(service, 0.0))
    try:
        without = calibrate(sf, raw, quiet=True)
    finally:
        mp.undo()
    return with_sigma, without


def _beta(r: Results, channel: str):
    return next(p for p in r.channel(channel).parameters if p.name == "beta")


def test_the_clock_sigma_is_each_gyro_betas_rate_part(runs) -> None:
    res, old = runs
    clock = res.sample_clock
    assert clock is not None and clock.positions == 210 and not clock.kept_stamps
    delta = clock.relative_sigma
    assert 2e-7 < delta < 5e-6  # ~q_t/T over √P positions
    assert old.sample_clock == clock  # the same clock, only its σ held out
    for g in ("G1", "G2", "G3"):
        new, was = _beta(res, g), _beta(old, g)
        assert new.value == was.value  # the σ moved, not the estimate
        part = (new.sigma**2 - was.sigma**2) ** 0.5
        assert part == pytest.approx(abs(new.value) * delta, rel=0.03), g
        can = next(c for c in res.canonical.channels if c.channel == g)
        beta = next(p for p in can.parameters if p.name == "beta")
        rate = beta.stand_contributions[2]  # STAND_PARAMETERS: g, Ω_E, rate, …
        assert rate == pytest.approx(abs(beta.value) * delta, rel=1e-3), g


def test_the_clock_reaches_only_what_the_turn_rate_reaches(runs) -> None:
    res, old = runs
    for fit in res.fits:
        if fit.kind == "accelerometer":  # no lever arm on bib: no rate input
            was = old.channel(fit.channel)
            for p, q in zip(fit.parameters, was.parameters, strict=True):
                assert p.sigma == pytest.approx(q.sigma, rel=1e-9), (fit.channel, p.name)


def test_the_clock_is_recorded_and_read_back(runs) -> None:
    res, _ = runs
    back = results_from_bytes(results_to_bytes(res, "x.xml"), "x.xml")  # XSD-validated
    assert back.sample_clock == res.sample_clock


@pytest.mark.parametrize("lang, sigma_text", [("en", "relative 1σ"), ("ru", "относительная σ")])
def test_the_protocol_names_the_clock_and_traces_its_numbers(runs, lang, sigma_text) -> None:
    res, _ = runs
    f = Formatter(decimal="," if lang == "ru" else ".")
    note = sample_clock_note(res, f, lambda k: markup(i18n.word(k, lang)))
    assert note is not None and sigma_text in note and "210" in note
    assert {n.source for n in f.numbers} == {
        "sample_clock.positions",
        "sample_clock.period",
        "sample_clock.nominal_period",
        "sample_clock.relative_sigma",
    }
    for n in f.numbers:
        assert float(resolve(res, n.source)) == n.value
    exact = dataclasses.replace(res, sample_clock=None)
    assert sample_clock_note(exact, Formatter(), lambda k: markup(i18n.word(k, lang))) is None


@pytest.fixture(scope="module")
def coarse() -> Results:
    """bib-t10ms stamped by a PC at a 10 ms field: a few turns' rounding flips carry b̂."""
    case = EXAMPLES.parent / "benchmarks" / "devices" / "bib-t10ms"
    sf = load_service_file(str(case / "service.xml"))
    truth = load_truth(str(case / "truth.xml"), sf)
    raw = simulated_raw(sf, dataclasses.replace(truth, stamps=PcStamps(1e-2, 0.0, 50e-6)), 3)
    return calibrate(sf, raw, quiet=True)


def test_a_clock_resting_on_few_positions_is_warned(runs, coarse) -> None:
    """At a 10 ms time field a few turns' rounding flips carry b̂ (the positions' scores'
    (Σu²)²/Σu⁴ 1.4–4.8 on bib-t10ms), its σ is itself uncertain and with k = 2 the gyro
    β's U covered 80–85 % over 40 runs: warned, with its ν; at 1 ms (24–32) not."""
    from strapcal.fit.sample_clock import FEW_POSITIONS

    res, _ = runs
    assert res.sample_clock.effective_positions >= FEW_POSITIONS
    assert not any("effective positions" in w for w in res.warnings or ())
    clock = coarse.sample_clock
    assert clock is not None and clock.effective_positions < FEW_POSITIONS
    (warned,) = [w for w in coarse.warnings if "effective positions" in w]
    assert f"of {clock.positions}" in warned and "coverage factor k" in warned


@pytest.mark.parametrize("which", ["1 ms", "10 ms"])
def test_the_clock_part_keeps_its_degrees_of_freedom(runs, coarse, which) -> None:
    """The clock's σ is a Type A estimate resting on `effective_positions` positions, so
    the Welch–Satterthwaite gives it ν_c = effective − 1 (GUM G.4.1): where it dominates a
    gyro's β, ν_eff = ν_c·(u_c/u_clock)⁴, with u_clock = |β|·δb/b by the reference above
    (the other parts rest on ~10⁵ samples). Before, it was Type B and k stayed 2."""
    from strapcal.results.coverage import coverage_factor

    res = runs[0] if which == "1 ms" else coarse
    clock = res.sample_clock
    nu_c = max(clock.effective_positions - 1.0, 1.0)
    for g in ("G1", "G2", "G3"):
        reg = _beta(res, g)
        can = next(
            p
            for c in res.canonical.channels
            if c.channel == g
            for p in c.parameters
            if p.name == "beta"
        )
        for p, sigma in ((reg, reg.sigma), (can, can.sigma_total)):
            nu = nu_c * (sigma / (abs(p.value) * clock.relative_sigma)) ** 4
            assert p.coverage_factor == coverage_factor(nu), (g, which)
            if p.effective_dof is not None:
                assert p.effective_dof == pytest.approx(nu, rel=0.05), (g, which)
    if which == "10 ms":  # ν_c ~1–4 there: k far above 2 for every gyro's β
        assert min(_beta(res, g).coverage_factor for g in ("G1", "G2", "G3")) > 3.0


def test_the_stand_requirements_show_the_stand_as_declared_and_the_clocks_rate(runs) -> None:
    """The current column is the stand's accuracy: as the service file declares it (χ
    too, though a logged angle makes it immune), and the turn rate at δb/b, the rate
    error that acts on a run on the sample clock; before, χ read 0."""
    from strapcal.results import STAND_PARAMETERS

    res, _ = runs
    declared = load_service_file(str(EXAMPLES / "bib" / "service.xml")).stand.accuracy
    assert declared.chi > 0.0  # the case the old column hid
    rows = {r.parameter: r for r in res.budget.stand_requirements}
    assert set(rows) == set(STAND_PARAMETERS)
    for name, row in rows.items():
        want = res.sample_clock.relative_sigma if name == "rate" else getattr(declared, name)
        assert row.current == want, name


def test_the_joint_stand_fit_keeps_the_clock_part_and_its_dof(tmp_path) -> None:
    """With the stand's offsets estimated jointly (<accuracy estimate>), the clock's part
    is the rate column's map into K̂ (nuisance_gls.JointFit.stand_maps): β's part is
    still |β|·δb/b (a common rate error is a scale error whatever the offsets do), and
    its ν sets k as in the ordinary fit; before, it was Type B and k stayed 2."""
    from strapcal.results.coverage import coverage_factor

    case = EXAMPLES.parent / "benchmarks" / "devices" / "bib-t10ms"
    text = (case / "service.xml").read_text("utf-8")
    assert text.count("<accuracy>") == 1
    path = tmp_path / "service.xml"
    path.write_text(text.replace("<accuracy>", '<accuracy estimate="psi-m psi-o">'), "utf-8")
    sf = load_service_file(str(path))
    truth = load_truth(str(case / "truth.xml"), sf)
    raw = simulated_raw(sf, dataclasses.replace(truth, stamps=PcStamps(1e-2, 0.0, 50e-6)), 3)
    res = calibrate(sf, raw, quiet=True)
    assert res.stand_estimate is not None and res.stand_estimate.offsets
    clock = res.sample_clock
    nu_c = max(clock.effective_positions - 1.0, 1.0)
    for g in ("G1", "G2", "G3"):
        p = _beta(res, g)
        u = abs(p.value) * clock.relative_sigma
        assert 0.95 < u / p.sigma < 1.05, g  # the clock dominates at 10 ms
        assert p.coverage_factor == coverage_factor(nu_c * (p.sigma / u) ** 4), g
        assert p.coverage_factor > 3.0, g
