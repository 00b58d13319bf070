"""The accuracy of the clock the data's times are counted in, in every σ it reaches.

`<stand><time-base-accuracy>` (strapcal.service.stand_xml): where the data log the table
angle, every turn's rate is the angle's slope over the logged times, so a time base
running 1 + e times true time makes every rate 1/(1 + e) of the true one, one common
error the stand's own rate accuracy does not describe (a logged angle is immune to it).

Independent reference: β is input per reading (strapcal.model.physical: K = e/β), so a
planted time-base error e moves every gyro's fitted β by exactly 1/(1 + e) − 1 and no
accelerometer's (bib has no lever arm: no rate input), whatever the fit does; and a
stated 1σ δ is then β·δ of each gyro β's σ, in both methods.
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest
from conftest import EXAMPLES
from strapcal.analysis.montecarlo.runs import draw_stand_errors, drawn_truth
from strapcal.analysis.pipeline import calibrate
from strapcal.analysis.plan_design import time_base
from strapcal.errors import StrapcalError
from strapcal.render import i18n
from strapcal.render.protocol.format import Formatter, resolve
from strapcal.render.protocol.sample_clock import sample_clock_note
from strapcal.render.protocol.tables import accuracy_table
from strapcal.render.typst.escape import markup
from strapcal.results import Results
from strapcal.results.coverage import effective_dof
from strapcal.results.read import results_from_bytes
from strapcal.results.write import results_to_bytes
from strapcal.service.loader import load_service_file
from strapcal.simulate.inmemory import simulated_raw
from strapcal.simulate.pc_stamps import PcStamps
from strapcal.simulate.truth import load_truth

BIB = EXAMPLES / "bib"
PLANTED = 40e-6  # the time base's true error
STATED = 20e-6  # its stated 1σ


def _service(tmp: Path, value: str = "20", unit: str = "ppm") -> str:
    text = (BIB / "service.xml").read_text()
    element = f'<time-base-accuracy unit="{unit}">{value}</time-base-accuracy>'
    text = text.replace("    </accuracy>\n", "    </accuracy>\n    " + element + "\n", 1)
    path = tmp / "service.xml"
    path.write_text(text)
    return str(path)


def _beta(r: Results, channel: str):
    return next(p for p in r.channel(channel).parameters if p.name == "beta")


def _canonical(r: Results, channel: str, name: str = "beta"):
    ch = next(c for c in r.canonical.channels if c.channel == channel)
    return next(p for p in ch.parameters if p.name == name)


@pytest.fixture(scope="module")
def runs(tmp_path_factory) -> tuple[Results, Results, Results]:
    """bib as shipped; bib stating a 20 ppm time base, data on an exact one; the same
    with the data's time base 40 ppm fast (one seed: the noise is the same)."""
    declared = load_service_file(str(BIB / "service.xml"))
    stated = load_service_file(_service(tmp_path_factory.mktemp("tb")))
    truth = load_truth(str(BIB / "truth.xml"), declared)
    plain = calibrate(declared, simulated_raw(declared, truth, 3), quiet=True)
    exact = calibrate(stated, simulated_raw(stated, truth, 3), quiet=True)
    off = dataclasses.replace(truth, time_base_error=PLANTED)
    fast = calibrate(stated, simulated_raw(stated, off, 3), quiet=True)
    return plain, exact, fast


def test_parsed_in_ppm_and_absent_is_exact(tmp_path: Path) -> None:
    assert load_service_file(_service(tmp_path)).stand.time_base_accuracy == pytest.approx(2e-5)
    assert load_service_file(str(BIB / "service.xml")).stand.time_base_accuracy == 0.0


@pytest.mark.parametrize(
    ("value", "unit", "words"),
    [("-1", "ppm", "at least 0"), ("0.05", "1", "below 0.05"), ("3", "m/s", "unit")],
)
def test_refused_with_file_and_line(tmp_path: Path, value: str, unit: str, words: str) -> None:
    with pytest.raises(StrapcalError) as err:
        load_service_file(_service(tmp_path, value, unit))
    text = str(err.value)
    assert "service.xml" in text and "line 134" in text and words in text


def test_a_planted_time_base_error_moves_each_gyro_beta_by_its_reference(runs) -> None:
    _, exact, fast = runs
    for g in ("G1", "G2", "G3"):
        for was, now in (
            (_beta(exact, g), _beta(fast, g)),
            (_canonical(exact, g), _canonical(fast, g)),
        ):
            shift = now.value / was.value - 1.0
            assert shift == pytest.approx(1.0 / (1.0 + PLANTED) - 1.0, rel=0.01), g
    for a in ("A1", "A2", "A3"):
        assert _beta(fast, a).value == pytest.approx(_beta(exact, a).value, rel=1e-12), a


def test_the_stated_accuracy_is_each_gyro_betas_rate_part(runs) -> None:
    plain, exact, _ = runs
    for g in ("G1", "G2", "G3"):
        now, was = _beta(exact, g), _beta(plain, g)
        assert now.value == was.value  # the σ moved, not the estimate
        part = math.sqrt(now.sigma**2 - was.sigma**2)
        assert part == pytest.approx(abs(now.value) * STATED, rel=0.03), g
        assert now.coverage_factor == 2.0  # a stated accuracy: Type B, ν = ∞
        can = _canonical(exact, g)
        assert can.stand_contributions[2] == pytest.approx(abs(can.value) * STATED, rel=1e-3)
    for a in ("A1", "A2", "A3"):
        assert _beta(exact, a).sigma == pytest.approx(_beta(plain, a).sigma, rel=1e-9), a


def test_recorded_read_back_and_shown_with_its_source(runs) -> None:
    _, exact, _ = runs
    assert runs[0].header.stand.time_base_accuracy is None
    assert exact.header.stand.time_base_accuracy == pytest.approx(STATED)
    back = results_from_bytes(results_to_bytes(exact, "x.xml"), "x.xml")  # XSD-validated
    assert back.header.stand.time_base_accuracy == exact.header.stand.time_base_accuracy
    rows = {r.parameter: r.current for r in exact.budget.stand_requirements}
    assert rows["rate"] == pytest.approx(STATED)  # the rate error that acts on the turns
    for lang in ("en", "ru"):
        f = Formatter(decimal="," if lang == "ru" else ".")
        table = accuracy_table(exact, f, lambda k, lang=lang: markup(i18n.word(k, lang)))
        assert i18n.word("time-base-accuracy", lang) in str(table)
        (n,) = [n for n in f.numbers if n.source == "header.stand.time_base_accuracy"]
        assert float(resolve(exact, n.source)) == n.value == exact.header.stand.time_base_accuracy


def test_with_a_fitted_sample_clock_the_two_add_and_keep_the_clocks_dof(tmp_path: Path) -> None:
    """A PC's stamps: the fitted period's δb/b (Type A, ν_c) ⊕ the stated accuracy of
    the PC's clock (Type B), ν by Welch–Satterthwaite (GUM G.2b)."""
    sf = load_service_file(_service(tmp_path))
    truth = load_truth(str(BIB / "truth.xml"), sf)
    raw = simulated_raw(sf, dataclasses.replace(truth, stamps=PcStamps(1e-3, 0.0, 50e-6)), 3)
    res = calibrate(sf, raw, quiet=True)
    clock, stated = res.sample_clock, sf.stand.time_base_accuracy
    assert 2e-7 < clock.relative_sigma < 5e-6  # ~q_t/T over √P positions (test_clock_sigma)
    delta = math.hypot(stated, clock.relative_sigma)
    nu_c = max(clock.effective_positions - 1.0, 1.0)
    view = time_base(sf, clock.relative_sigma, nu_c).stand
    assert view.clock_rate == pytest.approx(delta, rel=1e-12)
    assert view.clock_dof == pytest.approx(nu_c * (delta / clock.relative_sigma) ** 4)
    assert view.clock_dof == effective_dof([stated, clock.relative_sigma], [math.inf, nu_c])
    rows = {r.parameter: r.current for r in res.budget.stand_requirements}
    assert rows["rate"] == pytest.approx(delta, rel=1e-12)
    for lang in ("en", "ru"):  # the clock's note says the two are one rate error
        note = sample_clock_note(res, Formatter(), lambda k, lang=lang: markup(i18n.word(k, lang)))
        assert note is not None and markup(i18n.word("sample-clock-time-base", lang)) in note
    plain = dataclasses.replace(
        res,
        header=dataclasses.replace(
            res.header, stand=dataclasses.replace(res.header.stand, time_base_accuracy=None)
        ),
    )
    note = sample_clock_note(plain, Formatter(), lambda k: markup(i18n.word(k, "en")))
    assert note is not None and markup(i18n.word("sample-clock-time-base", "en")) not in note


def test_the_monte_carlo_draws_it_on_its_own_stream(tmp_path: Path) -> None:
    declared = load_service_file(str(BIB / "service.xml"))
    stated = load_service_file(_service(tmp_path))
    truth = load_truth(str(BIB / "truth.xml"), declared)
    seqs = np.random.SeedSequence(4).spawn(200)
    errors = np.array([drawn_truth(stated, truth, s).time_base_error for s in seqs])
    assert abs(errors.mean()) < 4 * STATED / math.sqrt(200)
    assert errors.std() == pytest.approx(STATED, rel=0.15)
    assert all(drawn_truth(declared, truth, s).time_base_error == 0.0 for s in seqs[:5])
    # the stand draws are those of a run without it
    s = seqs[0]
    assert drawn_truth(stated, truth, s).stand == draw_stand_errors(declared, s)[0]


def test_a_truth_file_sets_it_and_refuses_an_absurd_one(tmp_path: Path) -> None:
    sf = load_service_file(str(BIB / "service.xml"))
    text = (BIB / "truth.xml").read_text()
    assert "<channel" in text
    head, sep, tail = text.partition("  <channel")
    for value, ok in (("-25", True), ("60000", False)):
        path = tmp_path / "truth.xml"
        element = f'  <time-base-error unit="ppm">{value}</time-base-error>\n'
        path.write_text(head + element + sep + tail)
        if ok:
            assert load_truth(str(path), sf).time_base_error == pytest.approx(-25e-6)
        else:
            with pytest.raises(StrapcalError, match="below 5 %"):
                load_truth(str(path), sf)


def test_before_any_data_the_budget_sees_it(tmp_path: Path) -> None:
    """`strapcal budget` / `docs SERVICE`: the stated time base acts on the logged turns
    there too (the rate's admissible error is finite, limited by a gyro β), and the
    current column is the stand as declared with the rate at the time base."""
    from strapcal.analysis.stand_requirements import service_requirements

    stated = load_service_file(_service(tmp_path))
    rows = {r.parameter: r for r in service_requirements(stated)}
    assert rows["rate"].current == stated.stand.time_base_accuracy
    assert math.isfinite(rows["rate"].admissible) and rows["rate"].limiting_parameter == "beta"
    assert rows["chi"].current == stated.stand.accuracy.chi
    plain = {
        r.parameter: r for r in service_requirements(load_service_file(str(BIB / "service.xml")))
    }
    assert math.isinf(plain["rate"].admissible)  # exact time base: the logged rate is immune
