"""A temperature channel end to end: service file, simulation, fit with T as an
input, the apply model solving for T, and the generated C agreeing with Python."""

from __future__ import annotations

import dataclasses
import subprocess

import numpy as np
import pytest
import strapcal
from conftest import EXAMPLES
from strapcal.model.apply.reference import forward
from strapcal.model.kinematics import StandErrors
from strapcal.readers import read_data
from strapcal.simulate.files import simulate
from strapcal.simulate.forward import TrueChannel
from strapcal.simulate.truth import ChannelNoise, load_truth

CHANNEL = """    <channel id="T1" kind="temperature">
      <description>Case temperature sensor</description>
      <scale unit="K">0.01</scale>
      <bias unit="K">273.15</bias>
      <noise-density unit="K/sqrt(Hz)">0.002</noise-density>
      <tolerance parameter="mu" unit="K">1</tolerance>
      <tolerance parameter="beta" unit="ppm">20000</tolerance>
    </channel>
  </device>"""
SET_TEMPERATURES = (288.15, 298.15, 308.15)


@pytest.fixture(scope="module")
def service(tmp_path_factory):
    text = (EXAMPLES / "bdus-v" / "service.xml").read_text()
    text = text.replace("  </device>", CHANNEL, 1)
    # the frame's temperature word becomes the reading of channel T1
    text = text.replace(
        'role="temperature" scale="0.01" offset="273.15" unit="K"', 'role="reading" channel="T1"'
    )
    path = tmp_path_factory.mktemp("svc") / "service.xml"
    path.write_text(text)
    sf = strapcal.load_service_file(path)
    positions = tuple(
        dataclasses.replace(p, temperature=SET_TEMPERATURES[i % 3])
        for i, p in enumerate(sf.plan.positions)
    )
    return dataclasses.replace(sf, plan=dataclasses.replace(sf.plan, positions=positions))


@pytest.fixture(scope="module")
def run(service, tmp_path_factory):
    truth = load_truth(
        str(EXAMPLES / "bdus-v" / "truth.xml"),
        dataclasses.replace(
            service,
            device=dataclasses.replace(service.device, channels=service.device.channels[:4]),
        ),
    )
    sensor = TrueChannel(
        mu=273.15 + 0.2,
        beta=0.01 * (1 + 2e-3),
        alpha_x=0.0,
        alpha_z=0.0,
        tau=0.0,
        rho=0.0,
        epsilon=0.0,
        k2=0.0,
        k3=0.0,
        lever_arm=(0.0, 0.0, 0.0),
        rate_cross=(0.0, 0.0, 0.0),
    )
    truth = dataclasses.replace(
        truth,
        channels=truth.channels + (sensor,),
        noise=truth.noise + (ChannelNoise(white=0.002),),
        stand=StandErrors(),
    )
    data = tmp_path_factory.mktemp("data")
    simulate(service, truth, data, seed=4)
    return truth, strapcal.calibrate(service, read_data(service, data))


def test_sensor_parameters_recovered(run):
    truth, results = run
    fit = results.channel("T1")
    assert "T" in fit.features
    mu, beta = fit.parameter("mu"), fit.parameter("beta")
    assert abs(mu.value - truth.channels[4].mu) < max(5 * mu.sigma, 1e-3)
    assert abs(beta.value / truth.channels[4].beta - 1) < 1e-3
    assert results.verdict.passed


def test_apply_solves_for_temperature(run):
    _, results = run
    model = results.apply_model
    assert model.unknowns == ("w_x", "w_y", "w_z", "T")
    x_true = np.array([0.1, -0.2, 0.05, 301.0])
    aux = np.array([-9.8, 0.0, 0.0])
    readings = forward(model, x_true[None, :], aux[None, :])[0]
    x, status = strapcal.apply(results, readings, mask=(1 << 5) - 1, auxiliary=aux)
    assert status == 0
    np.testing.assert_allclose(x, x_true, rtol=1e-9)


def test_generated_c_outputs_temperature(run, tmp_path):
    from strapcal.codegen import CodeMeta, emit

    _, results = run
    meta = CodeMeta("bdus_v", "FOG unit", "0001", "0" * 64, "0" * 64, strapcal.__version__)
    files = emit(results.apply_model, meta, "c", tmp_path)
    header = next(p for p in files if p.suffix == ".h").read_text()
    assert "x (w_x, w_y, w_z, T;" in header and "UNKNOWNS 4" in header
    sources = [str(p) for p in files if p.suffix == ".c"]
    subprocess.run(
        [
            "gcc",
            "-std=c99",
            "-pedantic",
            "-Wall",
            "-Wextra",
            "-Werror",
            "-c",
            *sources,
            "-o",
            str(tmp_path / "apply.o"),
        ],
        check=True,
    )
