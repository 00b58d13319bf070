"""Parameters the hand-held body frame fixes (the first accelerometer along its nominal
axis, the second in the plane of the first two): exactly σ 0, covariance rows 0,
value the nominal's, and "fixed" in the protocol; every other one stays measured."""

from __future__ import annotations

import dataclasses
from functools import cache

import numpy as np
import pytest
from conftest import EXAMPLES
from strapcal import results as R
from strapcal.analysis.handheld import handheld_results
from strapcal.analysis.handheld_frame import frame_fixed_names
from strapcal.fit.handheld.accel import frame
from strapcal.model.apply.structure import nominal_axis
from strapcal.render import i18n
from strapcal.render.protocol.conformity import parameter_table
from strapcal.render.protocol.format import Formatter
from strapcal.render.typst.escape import markup
from strapcal.service.loader import load_service_file
from strapcal.simulate.handheld import HandheldTruth, twin_raw

SERVICE = EXAMPLES / "mpu6050-handheld" / "service.xml"
# held at 0 by the accelerometers' own model (rate terms), not by the frame
DROPPED = {"rate_cross_1", "rate_cross_2", "rate_cross_3"}
FRAME = {"AX": {"delta_1", "delta_2"}, "AY": {"delta_2", "alpha_x"}, "AZ": set()}
TRUTH = HandheldTruth(
    c=np.array([728.0, -356.0, -1833.0]),
    A=np.array([[1666.7, 0.0, 0.0], [3.0, 1677.0, 0.0], [-2.0, 4.0, 1705.0]]),
    k=np.array([-427.0, 148.0, -81.0]),
    G=np.array([[7400.0, -40.0, -35.0], [30.0, 7530.0, 28.0], [-24.0, 20.0, 7460.0]]),
    sigma=np.array([58.0, 56.0, 86.0, 24.0, 28.0, 15.0]),
)


@cache
def _results() -> R.Results:
    service = load_service_file(str(SERVICE))
    return handheld_results(service, twin_raw(service, TRUTH, 7), None, [])[0]


def _accels() -> dict[str, R.ChannelFit]:
    return {f.channel: f for f in _results().fits if f.kind == "accelerometer"}


def test_frame_fixed_parameters_are_exactly_fixed() -> None:
    for cid, fit in _accels().items():
        for p in fit.parameters:
            if p.name in FRAME[cid] | DROPPED:
                assert p.sigma == 0.0 and p.value == p.nominal, (cid, p)
            else:
                assert p.sigma > 1e-9 * max(abs(p.value), 1e-3), (cid, p)


def test_frame_fixed_row_entries_have_zero_covariance() -> None:
    fits = _accels()
    for cid, held in (("AX", ("a_y", "a_z")), ("AY", ("a_z",))):
        f = fits[cid]
        cov = np.array(f.covariance)
        for term in held:
            j = f.features.index(term)
            assert f.coefficients[j] == 0.0
            assert not cov[j].any() and not cov[:, j].any()
    assert np.all(np.diag(np.array(fits["AZ"].covariance)) > 0.0)


def test_a_row_off_the_frame_has_nothing_fixed() -> None:
    """The rule looks at the row: AY tilted out of the x-y plane depends on every angle."""
    service = load_service_file(str(SERVICE))
    chans = [c for c in service.device.channels if c.kind == "accelerometer"]
    C = frame(np.array([nominal_axis(c.alpha_x, c.alpha_z) for c in chans]))
    ay = _accels()["AY"]
    coef = list(ay.coefficients)
    coef[ay.features.index("a_z")] = 40.0
    tilted = dataclasses.replace(ay, coefficients=tuple(coef))
    assert frame_fixed_names(chans[1], ay, C, 1) == FRAME["AY"] | DROPPED
    assert frame_fixed_names(chans[1], tilted, C, 1) == DROPPED


@pytest.mark.parametrize("lang", ["en", "ru"])
def test_the_protocol_shows_fixed(lang: str) -> None:
    r = _results()
    i = next(k for k, f in enumerate(r.fits) if f.channel == "AX")
    word = markup(i18n.word("held-fixed", lang))
    rows = parameter_table(r, i, Formatter(), lambda key: markup(i18n.word(key, lang)))
    zero = sum(p.sigma == 0.0 for p in r.fits[i].parameters)
    assert zero == len(FRAME["AX"] | DROPPED)
    assert str(rows.rows).count(f"[{word}]") == zero
