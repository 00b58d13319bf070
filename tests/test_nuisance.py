"""Stand errors as nuisance parameters (strapcal.analysis.nuisance, issue 11 item 5):
the setting, the recovery of planted offsets within their printed σ, an honest σ on
a small Monte Carlo, the results file and the protocol table."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest
from conftest import EXAMPLES
from scipy.stats import chi2
from strapcal.analysis.montecarlo.report import relative_errors, true_values
from strapcal.analysis.montecarlo.runs import draw_stand_errors, printed
from strapcal.analysis.pipeline import calibrate
from strapcal.errors import StrapcalError
from strapcal.fit.channels import specs_from_service
from strapcal.service import ServiceFile
from strapcal.service.loader import load_service_file
from strapcal.simulate.inmemory import fixed_degree, simulated_raw
from strapcal.simulate.truth import Truth
from test_truth_recovery import example, reduced

ALL = ("psi_i", "psi_m", "psi_o", "chi", "rate")
PLANTED_PSI_M = 4.8e-5  # rad (10″): far beyond the accuracy, so a fit that ignores it fails


def _service_text(attrs: str) -> str:
    text = (EXAMPLES / "bib" / "service.xml").read_text("utf-8")
    assert text.count("<accuracy>") == 1
    return text.replace("<accuracy>", f"<accuracy {attrs}>")


@pytest.mark.parametrize(
    ("attrs", "message"),
    [
        ('model="per-position" estimate="psi-m"', "no common offset"),
        ('estimate="psi-m psi-m"', "twice"),
        ('estimate="g"', "schema"),
    ],
)
def test_bad_estimate_settings_are_refused(tmp_path: Path, attrs: str, message: str) -> None:
    path = tmp_path / "service.xml"
    path.write_text(_service_text(attrs), "utf-8")
    with pytest.raises(StrapcalError) as exc:
        load_service_file(str(path))
    assert message in str(exc.value) and str(path) in str(exc.value)


def test_the_setting_is_read_and_off_by_default(tmp_path: Path) -> None:
    path = tmp_path / "service.xml"
    path.write_text(_service_text('estimate="psi-m chi"'), "utf-8")
    assert load_service_file(str(path)).stand.estimate == ("psi_m", "chi")
    assert load_service_file(str(EXAMPLES / "bib" / "service.xml")).stand.estimate == ()


def _setup() -> tuple[ServiceFile, ServiceFile, Truth, list]:
    service, truth = example("bib")
    service = reduced(service)
    specs = fixed_degree(specs_from_service(service), [2, 2, 2, 1, 1, 1])
    on = dataclasses.replace(service, stand=dataclasses.replace(service.stand, estimate=ALL))
    return service, on, truth, specs


def _run(service: ServiceFile, truth: Truth, specs: list, seed: int, psi_m: float):
    common, own = draw_stand_errors(service, seed)
    common = dataclasses.replace(common, psi_m=psi_m)
    raw = simulated_raw(service, dataclasses.replace(truth, stand=common, position_stand=own), seed)
    return common, calibrate(service, raw, True, [], specs, with_budget=False)


def _worst_z(service: ServiceFile, truth: Truth, results) -> float:
    """The largest |error|/printed σ over every regression parameter of the run."""
    values, sigmas = printed(results)
    worst = 0.0
    for ch, t in zip(service.device.channels, truth.channels):
        if ch.id not in values["regression"]:
            continue
        tv = true_values(ch.kind, t, (ch.alpha_x, ch.alpha_z))
        err = relative_errors(ch.kind, values["regression"][ch.id][None, :], tv)[0]
        worst = max(worst, float(np.max(np.abs(err) / sigmas["regression"][ch.id])))
    return worst


def test_planted_offsets_are_recovered_within_their_printed_sigma() -> None:
    """Reduced bib plan, stand errors drawn from the accuracies (both parts) and the
    common ψM set to 10″: over 6 runs the estimate of ψM lies within 3σ of the planted
    offset, Σz² of the 6 runs inside χ²₆'s 99.9 % band (a σ off by 2× fails), and every
    regression parameter within 4 printed σ of the truth — which the same data fitted
    without the offsets break."""
    service, on, truth, specs = _setup()
    z = []
    for seed in range(6):
        common, res = _run(on, truth, specs, seed, PLANTED_PSI_M)
        est = res.stand_estimate
        assert est is not None
        got = {o.name: o for o in est.offsets}
        assert "psi_m" in got, est.left_out
        left = {lo.name: lo.kind for lo in est.left_out}
        assert left["psi_o"] == "absorbed"  # a body-fixed turn: the misalignments take it
        for name, o in got.items():
            planted = getattr(common, name)
            assert abs(o.value - planted) <= 3.0 * o.sigma, (name, o, planted)
            assert o.sigma < o.prior
        z.append((got["psi_m"].value - common.psi_m) / got["psi_m"].sigma)
        assert _worst_z(on, truth, res) <= 4.0
    total = float(np.sum(np.square(z)))
    assert chi2.ppf(0.0005, len(z)) <= total <= chi2.ppf(0.9995, len(z)), z
    _, plain = _run(service, truth, specs, 0, PLANTED_PSI_M)
    assert plain.stand_estimate is None
    assert _worst_z(service, truth, plain) > 4.0


def test_results_file_and_protocol_carry_the_estimate(tmp_path: Path) -> None:
    from strapcal.render.i18n import word
    from strapcal.render.protocol.document import protocol_source
    from strapcal.render.protocol.format import format_again, resolve
    from strapcal.results.read import load_results
    from strapcal.results.trust import checked_results
    from strapcal.results.write import write_results

    _, on, truth, specs = _setup()
    _, res = _run(on, truth, specs, 11, PLANTED_PSI_M)
    path = tmp_path / "results.xml"
    write_results(res, path)
    back = checked_results(path.read_bytes(), str(path))
    assert back.stand_estimate == res.stand_estimate == load_results(path).stand_estimate
    for lang, title in (("en", "Stand offsets estimated"), ("ru", "Смещения стенда")):
        source, _, _, f, _ = protocol_source(back, "0" * 64, lang)
        assert title in source
        mine = [n for n in f.numbers if n.source.startswith("stand_estimate.")]
        assert "stand_estimate.offsets[0].value" in {n.source for n in mine}
        for n in mine:  # every printed number is its results field, formatted again
            assert float(resolve(back, n.source)) == n.value and format_again(n, n.value) == n.text
        kinds = {lo.kind for lo in back.stand_estimate.left_out}
        assert all(word(f"left-out-{k}", lang) in source for k in kinds)


def test_the_canonical_method_does_not_depend_on_the_joint_fit() -> None:
    """The canonical values and σ of the same data are the same with the stand offsets
    estimated or not: the model correction and its stand part rest on the ordinary
    regression (strapcal.analysis.pipeline; with the joint K̂ the corrected values' σ
    missed the truth, bdus-d δ₁ spread/σ 0.29–1.68 over 40 runs). The regression's own
    values do change (the planted ψM is fitted away), so the comparison has power."""
    service, on, truth, specs = _setup()
    common, own = draw_stand_errors(service, 3)
    common = dataclasses.replace(common, psi_m=PLANTED_PSI_M)
    raw = simulated_raw(service, dataclasses.replace(truth, stand=common, position_stand=own), 3)
    plain = calibrate(service, raw, True, [], specs, with_budget=False)
    joint = calibrate(on, raw, True, [], specs, with_budget=False)
    assert joint.stand_estimate is not None and plain.canonical is not None
    assert joint.canonical == plain.canonical
    assert joint.fits != plain.fits
