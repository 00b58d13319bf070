"""An ordinary x-y-z triad (issue 12, item 1): axes along body x, y and z validate,
simulate and calibrate; the misalignment about the nominal axis comes back exactly
without noise, and the results stay in the body frame the service file uses."""

from __future__ import annotations

import math
from functools import cache
from pathlib import Path

import numpy as np
import pytest
from lxml import etree
from strapcal.analysis.pipeline import calibrate
from strapcal.cli.demo import example_file
from strapcal.fit.assemble import channel_fit
from strapcal.fit.channels import specs_from_service
from strapcal.model.kinematics import StandErrors
from strapcal.model.physical import axis_and_frame
from strapcal.readers import read_data
from strapcal.service import ServiceFile
from strapcal.service.loader import load_service_file
from strapcal.simulate.files import simulate
from strapcal.simulate.inmemory import fit_in_memory, fixed_degree
from strapcal.simulate.truth import Truth, load_truth

NS = {"s": "urn:strapcal:service:1", "t": "urn:strapcal:truth:1"}
DEG = math.pi / 180
# (α_X0, α_Z0) in deg of body x, y and z (eq. 7: e = [cos αZ, −sin αZ cos αX, sin αZ sin αX]).
AXES = {"1": (0.0, 0.0), "2": (180.0, 90.0), "3": (90.0, 90.0)}


def _triad_files(tmp: Path) -> tuple[Path, Path]:
    """bib's service file and truth with its axes turned to body x, y, z; the x
    channels' true axes tilted towards both y and z (α_X error 30°)."""
    tree = etree.parse(str(example_file("bib", "service.xml")))
    for ch in tree.getroot().iterfind(".//s:channel", NS):
        ax, az = AXES[ch.get("id", "")[1]]
        ch.find("s:alpha-x", NS).text = repr(ax)
        ch.find("s:alpha-z", NS).text = repr(az)
        for tol in ch.iterfind("s:tolerance", NS):
            name = {"alpha_x": "delta_2", "alpha_z": "delta_1"}.get(tol.get("parameter"))
            if name:
                tol.set("parameter", name)
    service = tmp / "service.xml"
    tree.write(str(service), xml_declaration=True, encoding="UTF-8")
    truth_tree = etree.parse(str(example_file("bib", "truth.xml")))
    for ch in truth_tree.getroot().iterfind("t:channel", NS):
        if ch.get("ref") in ("A1", "G1"):
            err = ch.find("t:alpha-x-error", NS)
            err.set("unit", "deg")
            err.text = "30"
    truth = tmp / "truth.xml"
    truth_tree.write(str(truth), xml_declaration=True, encoding="UTF-8")
    return service, truth


@cache
def _triad() -> tuple[ServiceFile, Truth, Path]:
    import tempfile

    tmp = Path(tempfile.mkdtemp(prefix="strapcal-triad-"))
    service_path, truth_path = _triad_files(tmp)
    service = load_service_file(str(service_path))
    return service, load_truth(str(truth_path), service), tmp


def _expected(service: ServiceFile, truth: Truth, cid: str) -> dict[str, float]:
    """δ1, δ2 straight from the truth's axis (independent of the view's code)."""
    ch = service.device.channel(cid)
    t = truth.channels[[c.id for c in service.device.channels].index(cid)]
    e = axis_and_frame(t.alpha_x, t.alpha_z)[0]
    e0, p0, q0 = (
        axis_and_frame(ch.alpha_x, ch.alpha_z)[0],
        np.array(
            [
                -math.sin(ch.alpha_z),
                -math.cos(ch.alpha_z) * math.cos(ch.alpha_x),
                math.cos(ch.alpha_z) * math.sin(ch.alpha_x),
            ]
        ),
        np.array([0.0, math.sin(ch.alpha_x), math.cos(ch.alpha_x)]),
    )
    return {
        "mu": t.mu,
        "beta": t.beta,
        "delta_1": math.atan2(e @ p0, e @ e0),
        "delta_2": math.atan2(e @ q0, e @ e0),
    }


def test_triad_validates_with_body_axes() -> None:
    service, _, _ = _triad()
    e = [axis_and_frame(c.alpha_x, c.alpha_z)[0] for c in service.device.channels[:3]]
    np.testing.assert_allclose(np.array(e), np.eye(3), atol=1e-15)


def test_noise_free_triad_recovers_the_misalignment() -> None:
    service, truth, _ = _triad()
    specs = fixed_degree(specs_from_service(service), [2, 2, 2, 1, 1, 1])
    run = fit_in_memory(
        service, truth, 1, noise=False, quantise=False, stand_errors=StandErrors(), specs=specs
    )
    for fit in run.fits:
        ch = service.device.channel(fit.channel)
        got = {p.name: p.value for p in channel_fit(ch, fit).parameters}
        want = _expected(service, truth, fit.channel)
        assert abs(want["delta_1"]) > 1e-5 and abs(want["delta_2"]) > 1e-6  # really tilted
        assert got["beta"] == pytest.approx(want["beta"], rel=1e-9)
        assert got["mu"] == pytest.approx(want["mu"], abs=1e-9 * abs(want["mu"]) + 1e-13)
        for name in ("delta_1", "delta_2"):
            assert got[name] == pytest.approx(want[name], abs=1e-9), (fit.channel, name)
        # The paper's angles where defined (y and z), none along x.
        assert ("alpha_x" in got) == (fit.channel[1] != "1")


def test_triad_calibrates_in_the_body_frame() -> None:
    """Raw files from the truth (noise, stand errors), then `calibrate`: no refusal,
    every channel passes its misalignment tolerance, and the x accelerometer's K row
    points along body x."""
    service, truth, tmp = _triad()
    data = tmp / "data"
    simulate(service, truth, str(data), 3)
    results = calibrate(service, read_data(service, str(data)))
    fits = {f.channel: f for f in results.fits}
    for cid, f in fits.items():
        d1, d2 = f.parameter("delta_1"), f.parameter("delta_2")
        want = _expected(service, truth, cid)
        # σ is the noise part; the truth's table-angle errors (≤ 0.3″ each) turn
        # every axis by up to ~1″ on top.
        stand = 5e-6
        assert abs(d1.value - want["delta_1"]) < 5 * d1.sigma + stand, (cid, d1)
        assert abs(d2.value - want["delta_2"]) < 5 * d2.sigma + stand, (cid, d2)
        assert d1.passed and d2.passed
    a1 = fits["A1"]
    k = dict(zip(a1.features, a1.coefficients))
    assert abs(k["a_x"]) > 1e3 * max(abs(k["a_y"]), abs(k["a_z"]))
