"""Two static positions of a gyro-only unit swapped (issue 15 leftover): no
accelerometer shows gravity, the gyros at rest see only the Earth rate. The
Earth-rate check (`strapcal.fit.static_rates`) refuses the run before the fit and
names both positions."""

from __future__ import annotations

import dataclasses
import shutil
from pathlib import Path

import pytest
from fuzz_refit import reference
from fuzzkit import EXAMPLES
from strapcal.analysis.pipeline import calibrate
from strapcal.errors import StrapcalError
from strapcal.fit import plausibility
from strapcal.fit.channels import specs_from_service
from strapcal.fit.collect import collect
from strapcal.fit.plausibility import check_plausible
from strapcal.fit.static_rates import check_static_rates
from strapcal.readers import read_data
from strapcal.simulate.inmemory import simulated_raw
from test_truth_recovery import example


def test_swap_of_two_headings_of_one_face_is_refused_and_named(tmp_path: Path) -> None:
    """bdus-v S01 and S02: the same face up (the same gravity, so the same
    g-sensitivity), headings 0° and 90°: only the Earth rate's horizontal part
    tells them apart (4e-5 rad/s against 3e-7 rad/s of noise in the mean)."""
    data = tmp_path / "data"
    shutil.copytree(EXAMPLES / "bdus-v" / "data", data)
    a, b = data / "pos001.bin", data / "pos002.bin"
    a_bytes, b_bytes = a.read_bytes(), b.read_bytes()
    a.write_bytes(b_bytes)
    b.write_bytes(a_bytes)
    service = reference("bdus-v").service
    with pytest.raises(StrapcalError) as err:
        calibrate(service, read_data(service, data))
    text = str(err.value)
    assert err.value.file.endswith(("pos001.bin", "pos002.bin")), text
    assert "S01's data look like S02's" in text or "S02's data look like S01's" in text, text
    assert "Earth rate" in text and "swapped or mislabelled static position" in text


def test_the_nominal_rate_check_alone_does_not_see_it(monkeypatch) -> None:
    """Without the Earth-rate check the swapped means pass the pre-fit check: they
    differ by far less than the bias tolerance the nominal check must allow."""
    ref = reference("bdus-v")
    means = dict(ref.data.means)
    means["S01"], means["S02"] = means["S02"], means["S01"]
    with pytest.raises(StrapcalError, match="S0[12]'s data look like S0[12]'s"):
        check_plausible(ref.service, means, ref.data.mean_inputs)
    monkeypatch.setattr(plausibility, "check_static_rates", lambda *a: None)
    plausibility.check_plausible(ref.service, means, ref.data.mean_inputs)


@pytest.mark.parametrize("example", ["bib", "bdus-d", "bdus-v"])
def test_clean_runs_pass_the_earth_rate_check(example: str) -> None:
    ref = reference(example)
    check_static_rates(ref.service, ref.data.means, ref.data.mean_inputs)


def test_swap_of_two_faces_is_refused() -> None:
    """bdus-d S01 (+x up) and S05 (another face): gravity and Earth rate both move;
    the g-sensitivity fitted over 24 statics cannot absorb it."""
    ref = reference("bdus-d")
    means = dict(ref.data.means)
    means["S01"], means["S05"] = means["S05"], means["S01"]
    with pytest.raises(StrapcalError, match=r"position S0[15].*Earth rate"):
        check_static_rates(ref.service, means, ref.data.mean_inputs)


def test_a_bias_instability_ten_times_the_datasheet_is_not_taken_for_a_swap() -> None:
    """bdus-v simulated with 10× its datasheet bias instability: the statics'
    own scatter (1.4826·MAD of the residuals) stands in for the datasheet's σ."""
    service, truth = example("bdus-v")
    noise = tuple(
        dataclasses.replace(n, bias_instability=10 * n.bias_instability) for n in truth.noise
    )
    data = collect(
        service,
        simulated_raw(service, dataclasses.replace(truth, noise=noise), 11),
        specs_from_service(service),
        quiet=True,
    )
    check_static_rates(service, data.means, data.mean_inputs)
