"""Physical parameters of a channel with temperature features, stated at T_ref.

The test unit (tests/data/thermal: bdus-v's FOGs over 15, 25 and 35 °C, gyro rows
with T and T·ω terms) fitted noise-free: μ and β at T_ref (the mean logged
temperature) must be the truth's at T_ref, computed here by hand from the truth
file's polynomials; at T = 0 K (the old view) they are far off. A μ tolerance the
unit meets passes at T_ref. The fold itself is checked against a direct sum.
"""

from __future__ import annotations

import dataclasses
import math
from functools import cache
from pathlib import Path

import numpy as np
import pytest
from strapcal.fit.assemble import physical_parameters
from strapcal.fit.reference_temperature import reference_temperature
from strapcal.model.kinematics import StandErrors
from strapcal.model.reference_row import has_temperature_terms, row_at
from strapcal.service.device import Tolerance
from strapcal.service.loader import load_service_file
from strapcal.simulate.inmemory import fit_in_memory
from strapcal.simulate.truth import load_truth

DATA = Path(__file__).resolve().parent / "data" / "thermal"
DEG_H = math.pi / 180.0 / 3600.0  # rad/s per °/h


@cache
def run():
    sf = load_service_file(str(DATA / "service.xml"))
    truth = load_truth(str(DATA / "truth.xml"), sf)
    fitted = fit_in_memory(sf, truth, 1, noise=False, quantise=False, stand_errors=StandErrors())
    return sf, truth, fitted


def _axis(ax: float, az: float) -> np.ndarray:  # eq. (7)
    return np.array([math.cos(az), -math.sin(az) * math.cos(ax), math.sin(az) * math.sin(ax)])


def _truth_at(p, T: float) -> tuple[float, float]:
    """(μ, β) of the true gyro at T by hand: K1 = −μ(T)/β, K_ω = ((1+s(T))·e +
    δα_X(T)·∂e/∂α_X + δα_Z(T)·∂e/∂α_Z)/β + the T·ω k-terms; the view's β = 1/‖K_ω‖,
    μ = −β·K1 (SPEC §3)."""
    th = p.thermal
    dT = T - th.reference

    def poly(c: tuple[float, ...]) -> float:
        return sum(ck * dT ** (k + 1) for k, ck in enumerate(c))

    ax, az = p.alpha_x, p.alpha_z
    de_x = np.array([0.0, math.sin(az) * math.sin(ax), math.sin(az) * math.cos(ax)])
    de_z = np.array([-math.sin(az), -math.cos(az) * math.cos(ax), math.cos(az) * math.sin(ax)])
    k_w = ((1 + poly(th.scale)) * _axis(ax, az) + poly(th.alpha_x) * de_x) / p.beta
    k_w = k_w + poly(th.alpha_z) * de_z / p.beta
    for feature, c in th.k_terms:
        name = feature.name
        assert name in ("w_x*T", "w_y*T", "w_z*T"), name  # the unit's only kind of k-term
        k_w["xyz".index(name[2])] += c * T
    k1 = -(p.mu + poly(th.bias)) / p.beta
    beta = 1.0 / float(np.linalg.norm(k_w))
    return -beta * k1, beta


def test_mu_and_beta_at_the_reference_temperature_are_the_truths() -> None:
    sf, truth, fitted = run()
    logged = fitted.collected.logged_temperature.record()
    ref = reference_temperature(fitted.fits, logged, fitted.collected.mean_temperature)
    assert ref is not None and ref.source == "logged-mean"
    assert ref.value == pytest.approx(logged.mean) and 297.0 < ref.value < 299.5
    for fit, ch, p in zip(fitted.fits, sf.device.channels, truth.channels):
        # T_ref, and 7 K off it where the truth's scale, bias and tilt terms all act
        for t in (ref.value, ref.value + 7.0):
            mu, beta = _truth_at(p, t)
            got = {q.name: q for q in physical_parameters(ch, fit, t)}
            assert got["mu"].value == pytest.approx(mu, rel=1e-9, abs=1e-9 * DEG_H), ch.id
            assert got["beta"].value == pytest.approx(beta, rel=1e-9), ch.id
            assert got["mu"].sigma > 0.0 and got["beta"].sigma > 0.0
        mu, beta = _truth_at(p, ref.value)
        # the old view, at T = 0 K, is an extrapolation hundreds of °/h away
        at_zero = {q.name: q.value for q in physical_parameters(ch, fit)}
        assert abs(at_zero["mu"] - mu) > 100 * DEG_H


def test_a_bias_tolerance_the_unit_meets_passes_at_t_ref() -> None:
    sf, truth, fitted = run()
    t_ref = reference_temperature(
        fitted.fits, fitted.collected.logged_temperature.record(), {}
    ).value
    for fit, ch in zip(fitted.fits, sf.device.channels):
        tol = dataclasses.replace(ch, tolerances=(Tolerance("mu", 1.0 * DEG_H),))
        mu = next(q for q in physical_parameters(tol, fit, t_ref) if q.name == "mu")
        assert mu.passed is True, (ch.id, mu.value / DEG_H)
        old = next(q for q in physical_parameters(tol, fit) if q.name == "mu")
        assert old.passed is False


def test_the_fold_is_the_row_evaluated_at_t_ref() -> None:
    features = ("1", "T", "T^2", "a_x", "w_x", "w_x*T", "w_y", "w_z", "a_x*w_y", "T*w_z^2")
    rng = np.random.default_rng(5)
    c = rng.normal(size=len(features))
    A = rng.normal(size=(len(features), len(features)))
    cov = A @ A.T
    t = 301.7
    k, kc = row_at(features, c, cov, t)
    assert has_temperature_terms(features) and not has_temperature_terms(("1", "w_x", "T*w_x^2"))
    want = [c[0] + c[1] * t + c[2] * t**2, c[3], 0.0, 0.0, c[4] + c[5] * t, c[6], c[7]]
    np.testing.assert_allclose(k, want, rtol=1e-14)
    # the covariance by sampling the map: Var(K1) = v·Cov·v with v = (1, t, t², 0, …)
    v = np.zeros(len(features))
    v[:3] = (1.0, t, t**2)
    assert kc[0, 0] == pytest.approx(v @ cov @ v, rel=1e-12)
    assert kc[2, 2] == 0.0
    k0, _ = row_at(features, c, None, None)  # at 0 K: the plain linear part
    np.testing.assert_allclose(k0, [c[0], c[3], 0, 0, c[4], c[6], c[7]])


def test_no_reference_without_temperature_features() -> None:
    sf, truth, fitted = run()
    plain = [dataclasses.replace(f, features=("1", "w_x", "w_y", "w_z")) for f in fitted.fits]
    assert reference_temperature(plain, None, {"a": 290.0}) is None
    ref = reference_temperature(fitted.fits, None, {"a": 290.0, "b": 300.0})
    assert ref is not None and ref.source == "plan-mean" and ref.value == pytest.approx(295.0)


def test_results_record_t_ref_trust_uses_it_and_the_protocol_prints_it() -> None:
    """calibrate → results bytes (schema-valid, T_ref recorded) → trust (accepts it,
    and refuses the same values against another T_ref) → the protocol's note."""
    import hashlib

    from strapcal.analysis.pipeline import calibrate
    from strapcal.render.protocol.document import protocol_source
    from strapcal.results.trust import checked_results, consistency_problems
    from strapcal.results.write import results_to_bytes
    from strapcal.simulate.inmemory import simulated_raw

    sf, truth, _ = run()
    truth = dataclasses.replace(truth, stand=StandErrors())
    raw = simulated_raw(sf, truth, 1, noise=False, quantise=False)
    data = results_to_bytes(calibrate(sf, raw, with_budget=False))
    assert b'<parameters-temperature value="298.15" source="logged-mean"/>' in data
    r = checked_results(data, "thermal.xml")
    assert r.header.parameters_temperature is not None
    mu = {f.channel: next(p for p in f.parameters if p.name == "mu").value for f in r.fits}
    assert max(abs(v) for v in mu.values()) < 0.2 * DEG_H  # the truth's 0.05–0.12 °/h
    moved = dataclasses.replace(r.header.parameters_temperature, value=300.0)
    edited = dataclasses.replace(
        r, header=dataclasses.replace(r.header, parameters_temperature=moved)
    )
    assert any("G1 mu" in p for p in consistency_problems(edited))
    unrecorded = dataclasses.replace(
        r, header=dataclasses.replace(r.header, parameters_temperature=None)
    )
    assert any("G1 mu" in p for p in consistency_problems(unrecorded))
    sha = hashlib.sha256(data).hexdigest()
    en = protocol_source(r, sha, "en")[0]
    assert "stated at T#sub[ref] = 298.15 K (the mean temperature logged over the run)" in en
    ru = protocol_source(r, sha, "ru")[0]
    assert "приведены при T#sub[ref] = 298,15 K (средняя температура по данным" in ru
