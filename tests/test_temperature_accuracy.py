"""The accuracy of the temperature the fit reads, in the σ (issue 11 item 7).

`<stand><temperature-accuracy>` (strapcal.service.temperature_accuracy): parsed and
refused in the service stage; its σ on the T coefficients through ∂R/∂T
(strapcal.analysis.stand_covariance) equals an independent finite difference — the
temperatures the fit reads perturbed position by position in noise-free simulated
data, the real chain refitted; the budget shows it as its own part, the results file
records it; the simulator reads it as the truth's error; absent, nothing changes.
"""

from __future__ import annotations

import dataclasses
from functools import cache
from pathlib import Path

import numpy as np
import pytest
from strapcal.analysis.pipeline import calibrate
from strapcal.analysis.plan_design import plan_design
from strapcal.analysis.stand_covariance import stand_covariance
from strapcal.errors import StrapcalError
from strapcal.fit.channels import specs_from_service
from strapcal.model.kinematics import StandErrors
from strapcal.render import i18n
from strapcal.render.protocol.budget_table import budget_table
from strapcal.render.protocol.format import Formatter
from strapcal.render.protocol.tables import accuracy_table
from strapcal.render.typst.escape import markup
from strapcal.results import Results
from strapcal.results.parts import parameter_parts
from strapcal.results.read import load_results
from strapcal.results.write import write_results
from strapcal.service import ServiceFile
from strapcal.service.features import parse_feature
from strapcal.service.loader import load_service_file
from strapcal.service.temperature_accuracy import TemperatureAccuracy
from strapcal.simulate.files import simulate_readings
from strapcal.simulate.inmemory import fit_in_memory, simulated_raw
from strapcal.simulate.temperature_error import draw_temperature_errors, with_temperature_errors
from strapcal.simulate.truth import Truth, load_truth

DATA = Path(__file__).resolve().parent / "data" / "thermal"
TRUTH = DATA / "truth.xml"
ELEMENT = '<temperature-accuracy unit="K"{model}>{value}</temperature-accuracy>'


def _service_text(value: str, model: str = "", small: bool = False) -> str:
    text = (DATA / "service.xml").read_text()
    if value:
        attr = f' model="{model}"' if model else ""
        text = text.replace(
            "</accuracy>\n", "</accuracy>\n    " + ELEMENT.format(model=attr, value=value) + "\n", 1
        )
    if small:  # one heading, one rate: 36 positions, for the finite differences
        text = text.replace(
            '<headings unit="deg">0 180</headings>', '<headings unit="deg">0</headings>'
        )
        text = text.replace("60 -60 200 -200", "60").replace(" +x+y+z", "")
    return text


def _write(tmp: Path, text: str) -> str:
    path = tmp / "service.xml"
    path.write_text(text)
    return str(path)


@cache
def _small(tmp: str, model: str) -> tuple[ServiceFile, Truth]:
    path = _write(Path(tmp), _service_text("0.4", model, small=True))
    sf = load_service_file(path)
    # No stand errors: the data then fit the row exactly, so the response to the read
    # temperatures is the linear one (a misfit r adds (XᵀX)⁻¹·(∂X/∂T)ᵀr per K).
    return sf, dataclasses.replace(load_truth(str(TRUTH), sf), stand=StandErrors())


def test_parsed_with_its_split(tmp_path: Path) -> None:
    sf = load_service_file(_write(tmp_path, _service_text("0.25", "common")))
    acc = sf.stand.temperature_accuracy
    assert (acc.sigma, acc.model) == (0.25, "common") and acc.line > 0
    assert acc.variance_split() == (1.0, 0.0)
    both = TemperatureAccuracy(0.4)  # the default split, as the stand model's
    assert both.model == "both" and both.parts() == pytest.approx((0.4 / 2**0.5,) * 2)
    absent = load_service_file(str(DATA / "service.xml")).stand.temperature_accuracy
    assert absent == TemperatureAccuracy() and absent.sigma == 0.0


@pytest.mark.parametrize(
    ("value", "model", "words"),
    [("-0.1", "", "must be finite and ≥ 0"), ("INF", "", "finite"), ("0.1", "often", "often")],
)
def test_refused_with_file_and_line(tmp_path: Path, value: str, model: str, words: str) -> None:
    path = _write(tmp_path, _service_text(value, model))
    with pytest.raises(StrapcalError) as err:
        load_service_file(path)
    text = str(err.value)
    assert "service.xml" in text and "line 104" in text and words in text


def _t_columns(features: tuple[str, ...]) -> list[int]:
    return [j for j, n in enumerate(features) if "T" in n]


@pytest.mark.parametrize("model", ["common", "per-position"])
def test_sigma_equals_refitting_with_perturbed_temperatures(tmp_path: Path, model: str) -> None:
    """σ² of each T coefficient = Σ over the error's parts of (ΔK/h)²·var: the common
    part one refit with every read temperature + h, the per-position part one refit
    per position with its read temperature alone + h (noise-free, unrounded data)."""
    sf, truth = _small(str(tmp_path), model)
    specs = [dataclasses.replace(s, degree=2, max_degree=2) for s in specs_from_service(sf)]

    def fitted(common: float, own: dict[str, float]) -> np.ndarray:
        t = with_temperature_errors(truth, (common, own))
        run = fit_in_memory(sf, t, 1, noise=False, quantise=False, specs=specs)
        return np.array([f.coefficients for f in run.fits])

    h = 1e-3  # K: the response is linear in the read temperature to ~1e-9 at this step
    base = fitted(0.0, {})
    if model == "common":
        steps = [fitted(h, {})]
    else:
        steps = [fitted(0.0, {p.name: h}) for p in sf.plan.positions]
    gains = np.array([(s - base) / h for s in steps])  # (steps, C, F): ∂K/∂T per K
    var_fd = 0.4**2 * np.sum(gains**2, axis=0)  # (C, F)
    run = fit_in_memory(sf, truth, 1, noise=False, quantise=False, specs=specs)
    design = plan_design(sf, with_temperature=True, temperatures=run.collected.mean_temperature)
    for c, fit in enumerate(run.fits):
        feats = [parse_feature(n) for n in fit.features]
        st = stand_covariance(sf, design, feats, fit.coefficients, fit.channel)
        assert st.temperature is not None
        mine, theirs = np.sqrt(np.diag(st.temperature)), np.sqrt(var_fd[c])
        cols = _t_columns(fit.features)
        if model == "common":
            # a common offset δ is absorbed by the rows below T (K_g -= K_{g·T}·δ): the T
            # coefficients do not move, their partners "1", w_x, w_y, w_z do
            assert np.all(mine[cols] <= 1e-6 * np.abs(fit.coefficients[cols]))
            cols = [fit.features.index(n) for n in ("1", "w_x", "w_y", "w_z")]
        assert np.all(theirs[cols] > 0)
        np.testing.assert_allclose(mine[cols], theirs[cols], rtol=1e-3, err_msg=fit.channel)


def test_absent_or_zero_changes_no_sigma(tmp_path: Path) -> None:
    sf = load_service_file(_write(tmp_path, _service_text("0", small=True)))
    truth = load_truth(str(TRUTH), sf)
    run = fit_in_memory(sf, truth, 1, noise=False, quantise=False)
    design = plan_design(sf, with_temperature=True, temperatures=run.collected.mean_temperature)
    fit = run.fits[0]
    st = stand_covariance(sf, design, [parse_feature(n) for n in fit.features], fit.coefficients)
    assert st.temperature is None


def test_simulator_reads_the_error_not_the_device(tmp_path: Path) -> None:
    sf, truth = _small(str(tmp_path), "both")
    common, own = draw_temperature_errors(sf, np.random.SeedSequence(5))
    assert len(own) == len(sf.plan.positions) and common != 0.0
    errs = np.array(list(own.values()))
    assert np.std(errs) == pytest.approx(0.4 / 2**0.5, rel=0.35)  # 36 draws of the half
    p = sf.plan.positions[3]
    t = with_temperature_errors(truth, (common, own))
    clean = simulate_readings(sf, truth, p, 1, noise=False, quantise=False)
    erring = simulate_readings(sf, t, p, 1, noise=False, quantise=False)
    # the device reads the same (it sits at its true temperature), the log is off by the error
    assert np.array_equal(clean.readings, erring.readings)
    assert erring.temperature - clean.temperature == pytest.approx(common + own[p.name])
    zero = load_service_file(str(DATA / "service.xml"))
    assert draw_temperature_errors(zero, np.random.SeedSequence(5)) == (0.0, {})


@pytest.fixture(scope="module")
def calibrated(tmp_path_factory: pytest.TempPathFactory) -> Results:
    """One noisy calibration of the thermal unit with a 0.3 K temperature accuracy."""
    tmp = tmp_path_factory.mktemp("calibrated")
    sf = load_service_file(_write(tmp, _service_text("0.3")))
    truth = load_truth(str(TRUTH), sf)
    return calibrate(sf, simulated_raw(sf, truth, 3), True, [], specs_from_service(sf))


def test_budget_shows_it_as_its_own_part_and_the_results_record_it(
    tmp_path: Path, calibrated: Results
) -> None:
    res = calibrated
    assert (res.header.stand.temperature_accuracy, res.header.stand.temperature_accuracy_model) == (
        0.3,
        "both",
    )
    params = res.budget.parameters if res.budget is not None else ()
    assert params and all(p.sigma_temperature is not None for p in params)
    # μ at T_ref moves with a common reading error: K_T·δT (0.5 °/h per K)
    mu = next(p for p in params if p.channel == "G1" and p.parameter == "mu")
    assert mu.sigma_temperature is not None and mu.sigma_temperature > 0.3 * mu.sigma_total
    for p in params:  # the parts add in quadrature to the printed σ (GUM 5.1.2)
        assert parameter_parts(p)[-1] == "sigma_temperature"  # the tables' list of parts
        parts = [getattr(p, n) for n in parameter_parts(p)]
        assert np.hypot.reduce(np.array(parts, dtype=float)) == pytest.approx(p.sigma_total)
    path = tmp_path / "results.xml"
    write_results(res, path)  # validated against the results XSD before a byte is written
    back = load_results(path)
    assert back.header.stand.temperature_accuracy == 0.3
    assert back.budget is not None and back.budget.parameters == params
    for lang, label in (("en", "σ temperature reading"), ("ru", "σ измерения температуры")):
        w = lambda k, lang=lang: markup(i18n.word(k, lang))  # noqa: E731
        tab = budget_table(res, Formatter(), w)
        assert label in str(tab)
    w = lambda k: markup(i18n.word(k, "en"))  # noqa: E731
    stand = str(accuracy_table(res, Formatter(), w))
    assert "temperature reading (common and per position)" in stand and "0.3" in stand


def test_no_column_without_the_part(calibrated: Results) -> None:
    """Without a temperature accuracy (every shipped example) the table keeps its columns."""
    res = calibrated
    assert res.budget is not None
    plain = [dataclasses.replace(p, sigma_temperature=None) for p in res.budget.parameters]
    res = dataclasses.replace(res, budget=dataclasses.replace(res.budget, parameters=tuple(plain)))
    w = lambda k: markup(i18n.word(k, "en"))  # noqa: E731
    assert "σ temperature reading" not in str(budget_table(res, Formatter(), w))
