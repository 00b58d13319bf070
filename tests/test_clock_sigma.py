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
    mp.setattr(pipeline, "with_clock", lambda service, _: with_clock(service, 0.0))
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


def test_a_clock_resting_on_few_positions_is_warned(runs) -> None:
    """At a 10 ms time field a few turns' rounding flips carry b̂ (the positions' scores'
    (Σu²)²/Σu⁴ 1.4–4.8 on bib-t10ms), its σ is itself uncertain and the gyro β's U
    covered 80–85 % over 40 runs: warned; at 1 ms (24–32) not."""
    from strapcal.fit.channels import specs_from_service
    from strapcal.fit.collect import collect
    from strapcal.fit.sample_clock import FEW_POSITIONS

    res, _ = runs
    assert res.sample_clock.effective_positions >= FEW_POSITIONS
    assert not any("effective positions" in w for w in res.warnings or ())
    case = EXAMPLES.parent / "benchmarks" / "devices" / "bib-t10ms"
    sf = load_service_file(str(case / "service.xml"))
    truth = load_truth(str(case / "truth.xml"), sf)
    raw = simulated_raw(sf, dataclasses.replace(truth, stamps=PcStamps(1e-2, 0.0, 50e-6)), 3)
    clock = collect(sf, raw, specs_from_service(sf), quiet=True).clock
    assert clock is not None and clock.effective_positions < FEW_POSITIONS
    (warned,) = [w for w in raw.warnings if "effective positions" in w]
    assert f"of {clock.positions}" in warned and "not shown to cover" in warned
