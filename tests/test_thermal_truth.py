"""Temperature in the truth, the simulator and the σ (issue 11 item 7).

The test unit (tests/data/thermal: bdus-v's FOGs over a plan at 15, 25 and 35 °C,
gyro rows with T and T·ω terms) has a bias of 0.5 °/h per K and a scale of
50 ppm per K, one axis tilting with T and one extra K-row term. Checked here: the
truth file loads as SI polynomials; one simulated reading against a hand
computation; the logged temperature is the set one; the noise-free fit is the truth's
K row to 1e-9; with noise and stand errors drawn from the accuracies, the T
coefficients lie within the combined σ the results print (a few seeded runs; the
benchmark benchmarks/thermal_montecarlo.py runs hundreds).
"""

from __future__ import annotations

import dataclasses
import math
from functools import cache
from pathlib import Path

import numpy as np
import pytest
from strapcal.analysis.montecarlo.runs import draw_stand_errors, run_seeds
from strapcal.analysis.uncertainty import combine
from strapcal.errors import StrapcalError
from strapcal.fit.channels import specs_from_service
from strapcal.model.kinematics import StandErrors, input_vectors
from strapcal.service import ServiceFile
from strapcal.service.features import parse_feature
from strapcal.service.loader import load_service_file
from strapcal.simulate.files import simulate_readings
from strapcal.simulate.forward import TrueChannel, true_k_row, true_reading
from strapcal.simulate.inmemory import fit_in_memory, simulated_raw
from strapcal.simulate.thermal import ThermalTruth
from strapcal.simulate.truth import Truth, load_truth

DATA = Path(__file__).resolve().parent / "data" / "thermal"
DEG_H = math.pi / 180.0 / 3600.0  # rad/s per °/h
ARCSEC = math.pi / 180.0 / 3600.0
SCALE = '<scale unit="ppm">50</scale>'


@cache
def unit() -> tuple[ServiceFile, Truth]:
    sf = load_service_file(str(DATA / "service.xml"))
    return sf, load_truth(str(DATA / "truth.xml"), sf)


def test_truth_file_gives_the_polynomials_in_si() -> None:
    sf, truth = unit()
    assert sorted({p.temperature for p in sf.plan.positions}) == [288.15, 298.15, 308.15]
    th = [c.thermal for c in truth.channels]
    assert all(t is not None and t.reference == pytest.approx(298.15) for t in th)
    g1, g2, g3, g4 = th
    assert g1.bias == pytest.approx((0.5 * DEG_H,)) and g1.scale == pytest.approx((50e-6,))
    assert g2.alpha_z == pytest.approx((0.2 * ARCSEC,)) and g2.alpha_x == ()
    assert g3.alpha_x == pytest.approx((-0.3 * ARCSEC,))
    assert [(f.name, c) for f, c in g4.k_terms] == [("w_z*T", 0.02)]


def _truth_text(after: str, extra: str) -> str:
    """The test truth with `extra` inserted after the first `after` (G1's)."""
    text = (DATA / "truth.xml").read_text()
    return text.replace(after, after + extra, 1)


@pytest.mark.parametrize(
    ("after", "extra", "message"),
    [
        (SCALE, '<k-term feature="w_x">1</k-term>', "has no T"),
        (SCALE, '<k-term feature="T*q_x">1</k-term>', "malformed feature"),
        (SCALE, '<k-term feature="T">1</k-term><k-term feature="T">2</k-term>', "given twice"),
        ('<bias unit="deg/h">0.5</bias>', '<bias unit="deg/h">0.1</bias>', "power 1 given twice"),
    ],
)
def test_bad_temperature_dependence_names_the_line(
    tmp_path, after: str, extra: str, message: str
) -> None:
    sf, _ = unit()
    path = tmp_path / "truth.xml"
    path.write_text(_truth_text(after, extra))
    with pytest.raises(StrapcalError, match=message) as err:
        load_truth(str(path), sf)
    assert err.value.file == str(path) and "line" in err.value.where


def _hand_reading(p: TrueChannel, th: ThermalTruth, a: np.ndarray, w: np.ndarray, T: float):
    """One gyro reading from its definition, written out (not the simulator's code)."""
    ax, az = p.alpha_x, p.alpha_z

    def axis(alpha_x: float, alpha_z: float) -> np.ndarray:  # eq. (7)
        return np.array(
            [math.cos(alpha_z), -math.sin(alpha_z) * math.cos(alpha_x),
             math.sin(alpha_z) * math.sin(alpha_x)]
        )  # fmt: skip

    e = axis(ax, az)
    pp = np.array([-math.sin(az), -math.cos(az) * math.cos(ax), math.cos(az) * math.sin(ax)])
    q = np.array([0.0, math.sin(ax), math.cos(ax)])
    C = np.vstack([e, (-pp - q) / math.sqrt(2.0), (-pp + q) / math.sqrt(2.0)])  # eq. (8)
    dT = T - th.reference
    h = 1e-6  # central differences of eq. (7) for the axis tilt
    de_x = (axis(ax + h, az) - axis(ax - h, az)) / (2 * h)
    de_z = (axis(ax, az + h) - axis(ax, az - h)) / (2 * h)
    u = e @ w
    scale = 1.0 + th.scale[0] * dT + th.scale[1] * dT**2
    tilt = th.alpha_x[0] * dT * (de_x @ w) + th.alpha_z[1] * dT**2 * (de_z @ w)
    mu = p.mu + th.bias[0] * dT + th.bias[1] * dT**2
    cross = np.array([p.tau, p.rho, p.epsilon]) @ (C @ a)
    extra = th.k_terms[0][1] * T * w[1] + th.k_terms[1][1] * T**2 * a[2]
    return (u * (1.0 + p.k2 * u) * scale + tilt - mu - cross) / p.beta + extra


def test_one_simulated_reading_matches_a_hand_computation() -> None:
    sf, truth = unit()
    th = ThermalTruth(
        reference=298.15,
        bias=(0.5 * DEG_H, -0.01 * DEG_H),
        scale=(50e-6, 0.3e-6),
        alpha_x=(0.4 * ARCSEC,),
        alpha_z=(0.0, 0.05 * ARCSEC),
        k_terms=((parse_feature("T*w_y"), 0.02), (parse_feature("T^2*a_z"), -1e-4)),
    )
    g1 = dataclasses.replace(truth.channels[0], thermal=th, k2=2e-4)
    truth = dataclasses.replace(truth, channels=(g1, *truth.channels[1:]), stand=StandErrors())
    pos = next(p for p in sf.plan.positions if p.kind == "dynamic" and p.temperature == 308.15)
    sim = simulate_readings(sf, truth, pos, seed=3, noise=False, quantise=False)
    np.testing.assert_array_equal(sim.temperature, 308.15)
    k = 17
    t = np.arange(sim.readings.shape[0]) / sf.interface.sample_rate
    R = input_vectors(sf.stand, pos, t[k : k + 1], None, sim.temperature[k : k + 1])[0]
    want = _hand_reading(g1, th, R[1:4], R[4:7], 308.15)
    assert abs(R[4:7]).max() > 1.0  # a turning position: the scale and tilt terms act
    assert sim.readings[k, 0] == pytest.approx(want, rel=1e-12, abs=1e-9)
    # the temperature terms matter at this reading: 10 K · 50 ppm/K of a turning reading
    plain = true_reading("gyro", dataclasses.replace(g1, thermal=None), R[None, :])[0]
    assert abs(sim.readings[k, 0] - plain) > 4e-4 * abs(plain)


def test_simulated_data_log_the_set_temperature() -> None:
    sf, truth = unit()
    raw = simulated_raw(sf, truth, 2)
    for pos, samples in zip(sf.plan.positions[::40], raw.positions[::40]):
        chunk = next(iter(samples.chunks()))
        np.testing.assert_allclose(chunk.temperature, pos.temperature, atol=0.005)


def test_truth_temperatures_reach_the_fit_through_the_log(tmp_path) -> None:
    """A plan that sets no temperature, the truth giving each position's: the data log
    it and the noise-free fit still recovers the truth's T coefficients."""
    sf, truth = unit()
    unset = tuple(dataclasses.replace(p, temperature=None) for p in sf.plan.positions)
    bare = dataclasses.replace(sf, plan=dataclasses.replace(sf.plan, positions=unset))
    truth = dataclasses.replace(
        truth, position_temperature={p.name: p.temperature for p in sf.plan.positions}
    )
    run = fit_in_memory(bare, truth, 1, noise=False, quantise=False, stand_errors=StandErrors())
    assert run.collected.mean_temperature["D84"] == pytest.approx(308.15)
    for fit, (K, cols) in zip(run.fits, _t_rows(sf, truth, run.fits)):
        main = [j for j in cols if abs(K[j]) >= 1e-3 * abs(K[cols]).max()]
        np.testing.assert_allclose(fit.coefficients[main], K[main], rtol=1e-9)
    text = (
        (DATA / "truth.xml")
        .read_text()
        .replace(
            '  <channel ref="G1">',
            '  <position-temperature position="S01" unit="degC">16.5</position-temperature>\n'
            '  <position-temperature position="S99" unit="degC">16.5</position-temperature>\n'
            '  <channel ref="G1">',
            1,
        )
    )
    path = tmp_path / "truth.xml"
    path.write_text(text)
    with pytest.raises(StrapcalError, match="'S99' is not in the service file's plan"):
        load_truth(str(path), sf)
    path.write_text(text.replace("S99", "S02"))
    loaded = load_truth(str(path), sf)
    assert loaded.temperature_at(sf.plan.positions[0]) == pytest.approx(289.65)
    assert loaded.temperature_at(sf.plan.positions[2]) == pytest.approx(288.15)


def _t_rows(sf: ServiceFile, truth: Truth, fits) -> list[tuple[np.ndarray, list[int]]]:
    out = []
    for f, ch, t in zip(fits, sf.device.channels, truth.channels):
        K = true_k_row(ch.kind, t, [parse_feature(n) for n in f.features])
        out.append((K, [j for j, n in enumerate(f.features) if "T" in n]))
    return out


def test_noise_free_fit_recovers_the_t_coefficients() -> None:
    sf, truth = unit()
    run = fit_in_memory(sf, truth, 1, noise=False, quantise=False, stand_errors=StandErrors())
    acc = run.collected.accumulator
    for fit, (K, t_cols) in zip(run.fits, _t_rows(sf, truth, run.fits)):
        assert len(t_cols) == 4
        # each coefficient's contribution |ΔK_j|·max|φ_j| against the row's largest
        scale = acc.feature_scale[acc.columns([parse_feature(n) for n in fit.features])]
        contrib, err = np.abs(K) * scale, np.abs(fit.coefficients - K) * scale
        assert np.all(err <= 1e-9 * contrib.max()), (fit.channel, err / contrib.max())
        big = [j for j in t_cols if contrib[j] >= 1e-3 * contrib[t_cols].max()]
        rel = np.abs(fit.coefficients[big] / K[big] - 1.0)
        assert np.all(rel <= 1e-9), (fit.channel, rel)
    # the truth's temperature coefficients are the ones recovered (not trivially zero)
    k_t = run.fits[0].coefficients[run.fits[0].features.index("T")]
    assert k_t == pytest.approx(-0.5 * DEG_H / truth.channels[0].beta, rel=1e-9)


def test_t_coefficients_within_the_printed_sigma_with_stand_errors() -> None:
    """A few seeded runs, stand errors drawn from the accuracies (common ⊕ per
    position): every T coefficient within 4σ of the truth, and the spread of the
    z-scores near 1 (the σ neither misses nor swamps the error)."""
    sf, truth = unit()
    specs = specs_from_service(sf)
    z = []
    for sim_seed, stand_seq in run_seeds(11, 3):
        common, own = draw_stand_errors(sf, stand_seq)
        run = fit_in_memory(sf, dataclasses.replace(truth, stand=common, position_stand=own),
                            sim_seed, specs=specs)  # fmt: skip
        fits, _ = combine(sf, run.collected, run.fits, specs)
        for fit, (K, cols) in zip(fits, _t_rows(sf, truth, fits)):
            sigma = np.sqrt(np.diag(fit.covariance))[cols]
            z.extend((fit.coefficients[cols] - K[cols]) / sigma)
    z = np.array(z)
    assert np.abs(z).max() < 4.0, z
    assert 0.6 < np.sqrt(np.mean(z**2)) < 1.5, np.sqrt(np.mean(z**2))


def test_every_truth_declaration_is_documented() -> None:
    """The truth XSD keeps the documentation on every declaration (and says the
    accelerometer's rate term is in frame C, as the simulator applies it)."""
    from lxml import etree

    xs = "{http://www.w3.org/2001/XMLSchema}"
    root = Path(__file__).resolve().parent.parent
    tree = etree.parse(str(root / "schema" / "truth.xsd"))
    undocumented = [
        d.get("name")
        for d in tree.iter(f"{xs}element", f"{xs}attribute")
        if not (d.findtext(f"{xs}annotation/{xs}documentation") or "").strip()
    ]
    assert undocumented == []
    rate = next(d for d in tree.iter(f"{xs}element") if d.get("name") == "rate-sensitivity")
    text = rate.findtext(f"{xs}annotation/{xs}documentation") or ""
    assert "frame C" in text and "not per body axis" in text


@pytest.mark.parametrize("kind", ["accelerometer", "gyro"])
def test_true_k_row_reproduces_the_thermal_reading(kind: str) -> None:
    """The exact K row of a temperature-dependent channel (lever arm, nonlinearity,
    tilts, K-row terms) gives the simulator's readings at random inputs and T."""
    from strapcal.service.features import feature_set

    rng = np.random.default_rng(5)
    th = ThermalTruth(
        reference=298.15,
        bias=(1e-3, -2e-5),
        scale=(50e-6,),
        alpha_x=(2e-6,),
        alpha_z=(-3e-6,),
        k_terms=((parse_feature("T*a_y"), 1e-4),),
    )
    p = TrueChannel(
        mu=0.01, beta=2e-6, alpha_x=0.3, alpha_z=1.1, tau=1e-4, rho=-2e-4, epsilon=3e-4,
        # (a nonlinearity with a lever arm needs degree 4: the gyro carries k2)
        k2=0.0 if kind == "accelerometer" else 1e-3,
        lever_arm=(0.04, -0.02, 0.03) if kind == "accelerometer" else (0.0, 0.0, 0.0),
        thermal=th,
    )  # fmt: skip
    n = 50
    R = np.column_stack(
        [np.ones(n), rng.normal(0, 9.8, (n, 3)), rng.normal(0, 2.0, (n, 3)),
         rng.uniform(288.0, 309.0, n)]
    )  # fmt: skip
    feats = feature_set(3, ("a", "w", "T"), with_temperature=True)
    K = true_k_row(kind, p, feats)
    from strapcal.service.features import evaluate

    np.testing.assert_allclose(evaluate(feats, R) @ K, true_reading(kind, p, R), rtol=1e-10)
    with pytest.raises(ValueError, match="not in the set"):
        true_k_row(kind, p, feature_set(2, ("a", "w"), with_temperature=True))
