"""What a user with a real recording hits first (issue 12, item 2): no Earth rate or
no latitude, a rotation section that disagrees with its dwell, and per-channel
choice of the fitted terms."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
from strapcal.cli.demo import example_file
from strapcal.errors import StrapcalError
from strapcal.fit.assemble import apply_model, channel_fit
from strapcal.fit.channels import specs_from_service
from strapcal.model.kinematics import StandErrors
from strapcal.service.features import parse_feature
from strapcal.service.loader import load_service_file
from strapcal.simulate.forward import true_k_row
from strapcal.simulate.inmemory import fit_in_memory, fixed_degree
from strapcal.simulate.truth import load_truth


def _edited(tmp: Path, name: str, edit) -> Path:
    text = example_file(name, "service.xml").read_text(encoding="utf-8")
    out = tmp / "service.xml"
    out.write_text(edit(text), encoding="utf-8")
    return out


def _stand(text: str, edit) -> str:
    head, rest = text.split("<stand", 1)
    stand, tail = rest.split("</stand>", 1)
    return head + "<stand" + edit(stand) + "</stand>" + tail


def _no_earth_rate(text: str) -> str:
    return re.sub(r"<earth-rate unit=\"[^\"]*\">[^<]*</earth-rate>",
                  '<earth-rate unit="rad/s">0</earth-rate>', text, count=1)  # fmt: skip


def test_zero_earth_rate_and_no_latitude_calibrate(tmp_path: Path) -> None:
    """earth-rate 0 without a latitude loads and fits (the design's Ω_E step was 0);
    a non-zero Earth rate without a latitude is refused by name."""
    path = _edited(
        tmp_path,
        "bdus-v",
        lambda t: _stand(
            _no_earth_rate(t), lambda s: re.sub(r"<latitude[^>]*>[^<]*</latitude>", "", s, count=1)
        ),
    )
    service = load_service_file(str(path))
    assert service.stand.earth_rate == 0.0 and service.stand.latitude == 0.0
    truth = load_truth(str(example_file("bdus-v", "truth.xml")), service)
    run = fit_in_memory(service, truth, 1, stand_errors=StandErrors())
    for fit in run.fits:
        assert np.all(np.isfinite(fit.coefficients))
    # The error analysis differentiates the inputs in Ω_E: finite with Ω_E = 0.
    from strapcal.analysis.plan_design import plan_design

    assert np.all(np.isfinite(plan_design(service).dR))
    bad = _edited(
        tmp_path,
        "bdus-v",
        lambda t: _stand(t, lambda s: re.sub(r"<latitude[^>]*>[^<]*</latitude>", "", s, count=1)),
    )
    with pytest.raises(StrapcalError, match="earth-rate is 7.29.*no <latitude>"):
        load_service_file(str(bad))


def test_dropped_terms_are_not_fitted_and_not_applied(tmp_path: Path) -> None:
    """bib's accelerometers without their rate terms w_x, w_y, w_z: the fit has no
    such features, recovers the truth exactly without noise, and the apply model
    has exactly the fitted terms."""
    drop = (
        '<channel-model channels="A1 A2 A3" degree="2" nonlinear="w" drop="w_x w_y w_z"/>'
        '<channel-model channels="G1 G2 G3" degree="1"/>'
    )
    path = _edited(
        tmp_path, "bib", lambda t: re.sub(r'<channel-model channels="A1[^>]*>', drop, t, count=1)
    )
    assert drop in path.read_text(encoding="utf-8")
    service = load_service_file(str(path))
    truth = load_truth(str(example_file("bib", "truth.xml")), service)
    specs = fixed_degree(specs_from_service(service), [2, 2, 2, 1, 1, 1])
    run = fit_in_memory(
        service, truth, 1, noise=False, quantise=False, stand_errors=StandErrors(), specs=specs
    )
    model = apply_model(service, run.fits)
    rows = {r.channel: r for r in model.rows}
    for fit, t in zip(run.fits, truth.channels):
        if fit.kind != "accelerometer":
            assert "a_x" in fit.features
            continue
        assert not {"w_x", "w_y", "w_z"} & set(fit.features)
        assert rows[fit.channel].features == fit.features
        K = true_k_row("accelerometer", t, [parse_feature(n) for n in fit.features])
        np.testing.assert_allclose(fit.coefficients, K, rtol=1e-9, atol=1e-9 * np.abs(K).max())
        params = {
            p.name: p for p in channel_fit(service.device.channel(fit.channel), fit).parameters
        }
        assert params["rate_cross_1"].value == 0.0 and params["rate_cross_1"].sigma == 0.0


def test_dropping_the_own_input_is_refused(tmp_path: Path) -> None:
    path = _edited(
        tmp_path,
        "bib",
        lambda t: re.sub(
            r'<channel-model channels="A1[^>]*>',
            '<channel-model channels="A1 A2 A3 G1 G2 G3" drop="w_y"/>',
            t,
            count=1,
        ),
    )
    with pytest.raises(StrapcalError, match="w_y, the own input of gyro channel G1"):
        load_service_file(str(path))
