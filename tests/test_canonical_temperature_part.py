"""The canonical σ of a thermal unit (issue 11): the temperature-reading part and the
stand errors' (non-)effect on the noise part.

The thermal test unit (tests/data/thermal: T and T·ω terms, bias 0.5 °/h per K,
scale 50 ppm per K) with the static headings 0/90/180/270 that give the canonical
subset, noise-free and unrounded.

* ∂p'/∂T_q of `temperature_sensitivities` against finite differences: the
  temperatures the fit reads perturbed by h (all of them: the common direction; one
  position at a time: a canonical static, a canonical turning and a position the
  canonical method does not use), the real chain refitted each time and the
  canonical value recomputed at the same T_ref.
* A calibration with `<temperature-accuracy>`: every canonical value of a corrected
  row carries sigma-temperature, the parts add to sigma-total, the results file keeps
  it (XSD, read back) and the protocol shows its column.
* Stand errors inside the accuracies leave the canonical σ of τ, ρ, ε unchanged: the
  σ of the position means takes the regression's bias instability, which before
  039f055 read the stand errors' residual pattern as bias instability (the 10–20 %
  too large τ, ρ, ε σ of the 200-run thermal canonical Monte Carlo).
"""

from __future__ import annotations

import dataclasses
from functools import cache
from pathlib import Path

import numpy as np
import pytest
from strapcal.analysis.canonical.correction import higher_degree_parts
from strapcal.analysis.canonical.correction_temperature import temperature_sensitivities
from strapcal.analysis.canonical.formulas import PHYSICAL_NAMES
from strapcal.analysis.canonical.positions import find_canonical
from strapcal.analysis.montecarlo.runs import draw_stand_errors, run_seeds
from strapcal.analysis.pipeline import calibrate
from strapcal.analysis.sections import noise_curve, run_canonical
from strapcal.errors import StrapcalError
from strapcal.fit.channels import specs_from_service
from strapcal.model.kinematics import StandErrors
from strapcal.render import i18n
from strapcal.render.protocol.document import protocol_source
from strapcal.render.typst.escape import markup
from strapcal.results import Results
from strapcal.results.parts import canonical_parts
from strapcal.results.read import load_results
from strapcal.results.write import write_results
from strapcal.service import ServiceFile
from strapcal.service.loader import load_service_file
from strapcal.simulate.inmemory import fit_in_memory, simulated_raw
from strapcal.simulate.truth import Truth, load_truth

DATA = Path(__file__).resolve().parent / "data" / "thermal"
HEADINGS = '<headings unit="deg">0 180</headings>'
T_ACC = '<temperature-accuracy unit="K">0.5</temperature-accuracy>'
T_REF = 298.15  # K, held fixed (correction_temperature's module doc)
H = 1e-3  # K, the finite-difference step


@cache
def _unit(tmp: str, accuracy: bool) -> tuple[ServiceFile, Truth]:
    text = (DATA / "service.xml").read_text()
    text = text.replace(HEADINGS, '<headings unit="deg">0 90 180 270</headings>')
    if accuracy:
        text = text.replace("</accuracy>", f"</accuracy>\n    {T_ACC}")
    path = Path(tmp) / f"service-{int(accuracy)}.xml"
    path.write_text(text)
    sf = load_service_file(str(path))
    return sf, dataclasses.replace(load_truth(str(DATA / "truth.xml"), sf), stand=StandErrors())


@pytest.fixture(scope="module")
def unit(tmp_path_factory: pytest.TempPathFactory) -> tuple[ServiceFile, Truth]:
    return _unit(str(tmp_path_factory.mktemp("thermal-t-part")), True)


def _canonical(sf: ServiceFile, truth: Truth, errors: dict[str, float]) -> tuple:
    """(physical values (C, 7), the run, the canonical result, its correction) of a
    noise-free run whose read temperatures are off by `errors` (position → K)."""
    run = dataclasses.replace(truth, position_temperature_error=errors)
    got = fit_in_memory(sf, run, 1, noise=False, quantise=False)
    out = run_canonical(sf, got.collected, noise_curve(sf, got.collected), got.fits, T_REF)
    assert not isinstance(out, StrapcalError)
    result, _, correction = out
    values = np.array([[ch.physical[n] for n in PHYSICAL_NAMES] for ch in result.channels])
    return values, got, result, correction


def test_temperature_sensitivities_match_finite_differences(
    unit: tuple[ServiceFile, Truth],
) -> None:
    sf, truth = unit
    base, got, result, correction = _canonical(sf, truth, {})
    subset = find_canonical(sf.plan, sf.stand, require_turning=True)
    higher = higher_degree_parts(sf, got.collected, got.fits, subset, T_REF)
    sens = temperature_sensitivities(sf, got.collected, got.fits, subset, result, higher)
    assert set(sens) == {ch.channel for ch in result.channels}
    names = [p.name for p in sf.plan.positions]
    chosen = [subset.static[0].position, subset.dynamic[0].position, names[-1]]
    assert chosen[-1] not in {p.position for p in (*subset.static, *subset.dynamic)}
    cases = [("common", {n: H for n in names})] + [(n, {n: H}) for n in chosen]
    for label, errors in cases:
        fd = (_canonical(sf, truth, errors)[0] - base) / H
        for c, ch in enumerate(result.channels):
            own = sens[ch.channel]
            want = own.sum(axis=1) if label == "common" else own[:, names.index(label)]
            for k, name in enumerate(PHYSICAL_NAMES):
                if not np.isfinite(want[k]):
                    continue
                # a scale: the parameter's largest response to any position's error
                scale = float(np.nanmax(np.abs(own[k])))
                assert abs(fd[c, k] - want[k]) <= 2e-3 * scale, (label, ch.channel, name)
        if label != "common":  # the test means something: the position moves the value
            assert np.nanmax(np.abs(fd)) > 0.0


@pytest.fixture(scope="module")
def calibrated(unit: tuple[ServiceFile, Truth]) -> Results:
    """A noisy calibration of the unit with a temperature accuracy of 0.5 K."""
    sf, truth = unit
    return calibrate(sf, simulated_raw(sf, truth, 2), True, [], specs_from_service(sf))


def test_the_temperature_part_adds_to_the_printed_sigma(
    calibrated: Results, tmp_path: Path
) -> None:
    res = calibrated
    assert res.canonical is not None
    for ch in res.canonical.channels:
        for p in ch.parameters:
            if p.name == "alpha_x" and p.sigma_temperature is None:
                continue  # undefined α_X: no σ
            assert p.sigma_temperature is not None and p.sigma_temperature > 0.0
            parts = canonical_parts(p)
            assert parts[-1] == "sigma_temperature"
            total = np.sqrt(sum(getattr(p, n) ** 2 for n in parts))
            assert total == pytest.approx(p.sigma_total, rel=1e-12), (ch.channel, p.name)
        mu = next(p for p in ch.parameters if p.name == "mu")
        assert mu.sigma_temperature > 0.3 * mu.sigma_total  # a part that matters here
    path = tmp_path / "results.xml"
    write_results(res, str(path))
    back = load_results(str(path))
    assert back.canonical == res.canonical


@pytest.mark.parametrize("lang", ["en", "ru"])
def test_the_protocol_shows_the_temperature_column(calibrated: Results, lang: str) -> None:
    source = protocol_source(calibrated, "0" * 64, lang)[0]
    canonical = source[source.index(markup(i18n.word("canonical-vs-regression", lang))) :]
    assert markup(i18n.word("sigma-temperature", lang)) in canonical
    assert markup(i18n.word("canonical-temperature-note", lang)) in canonical


def test_stand_errors_leave_the_canonical_sigma_unchanged(
    tmp_path_factory: pytest.TempPathFactory,
) -> None:
    """One noisy run with and without stand errors drawn from the accuracies (model
    both; the same noise): the printed canonical σ of τ, ρ, ε (the means' noise with
    the bias instability, their stand part is < 1 %) agree within 2 %. On the code
    before the stand patterns were projected out of the bias-instability estimate
    (039f055) the stand-error run printed G1 τ σ 2.39e-8 against 1.40e-8."""
    sf, truth = _unit(str(tmp_path_factory.mktemp("thermal-stand")), False)
    noise, stand_seed = run_seeds(7, 1)[0]
    common, own = draw_stand_errors(sf, stand_seed)
    out = []
    for run in (truth, dataclasses.replace(truth, stand=common, position_stand=own)):
        res = calibrate(sf, simulated_raw(sf, run, noise), True, [], specs_from_service(sf))
        assert res.canonical is not None
        out.append({(c.channel, p.name): p for c in res.canonical.channels for p in c.parameters})
    clean, with_stand = out
    for key, p in clean.items():
        if key[1] in ("tau", "rho", "epsilon"):
            assert p.sigma_stand < 0.01 * p.sigma_total, key
            assert with_stand[key].sigma_total == pytest.approx(p.sigma_total, rel=0.02), key
