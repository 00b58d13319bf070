"""Effective degrees of freedom and the coverage factor of U (issue 11, GUM G.4).

Welch–Satterthwaite against the GUM's worked example H.1 (end gauge), the
Student factor against EA-4/02 M:2022 Table E.1 (= GUM Table G.2, p = 95.45 %),
the moments estimate's Satterthwaite dof against a simulated variance, a verdict
that turns conditional when k grows (ILAC-G8 simple acceptance), the results file
round trip of the new attributes and the DCC carrying the per-parameter k.
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest
from conftest import EXAMPLES, ROOT
from lxml import etree
from mems6_biased import mems6_biased
from scipy.special import stdtrit
from strapcal.analysis.bias_projection import StaticModel
from strapcal.analysis.dof import moments_dof, offset_dof, white_dof
from strapcal.cli.demo import example_file
from strapcal.render.dcc.write import DCC, SI, dcc_bytes
from strapcal.results.coverage import coverage_factor, effective_dof, stated_dof
from strapcal.results.overall import parameter_outcomes
from strapcal.results.read import load_results
from strapcal.results.write import write_results
from strapcal.service.loader import load_service_file

# GUM (JCGM 100:2008) H.1, Table H.1: the end gauge's uncertainty contributions (nm)
# and their degrees of freedom; components as the GTC documentation of the example
# lists them (MSLNZ/GTC docs/API/GUM_H1.rst): l_s 25 (18), δθ 16.6 (2), d's three
# parts 6.7 (8), 5.8 (24), 3.9 (5), δα 2.9 (50); the rest contribute 0.
H1 = [(25.0, 18), (16.599, 2), (6.7, 8), (5.8, 24), (3.9, 5), (2.88679, 50)]


def test_welch_satterthwaite_gum_h1() -> None:
    u, nu = zip(*H1)
    # GUM H.1.6: u_c = 32 nm, ν_eff = 16.7; U_99 = t_99(ν_eff)·u_c = 93 nm
    assert math.sqrt(sum(x * x for x in u)) == pytest.approx(31.7, abs=0.05)
    nu_eff = effective_dof(u, nu)
    assert nu_eff == pytest.approx(16.7, abs=0.1)
    # u(d) from its three parts: GUM H.1.3.2 gives ν = 25.6 with u(d) rounded to
    # 9.7 nm in the numerator; the unrounded u(d) = 9.68 nm gives 25.45
    parts = [5.8, 3.9, 6.7]
    assert effective_dof(parts, [24, 5, 8]) == pytest.approx(25.45, abs=0.01)
    den = sum(x**4 / n for x, n in zip(parts, [24, 5, 8]))
    assert 9.7**4 / den == pytest.approx(25.6, abs=0.05)
    t99 = float(stdtrit(math.floor(nu_eff), 0.995))
    assert round(t99 * 32.0) == 93
    # a Type B part (ν = ∞) adds to u_c only; zero parts change nothing
    assert effective_dof([*u, 0.0], [*nu, math.inf]) == pytest.approx(nu_eff)
    assert effective_dof([3.0, 4.0], [math.inf, 10]) == pytest.approx(10 * 625 / 256)
    assert math.isinf(effective_dof([1.0, 2.0], [math.inf, math.inf]))


# EA-4/02 M:2022 Table E.1 (GUM Table G.2, p = 95.45 %)
TABLE_E1 = {1: 13.97, 2: 4.53, 3: 3.31, 4: 2.87, 5: 2.65, 6: 2.52, 7: 2.43, 8: 2.37}
TABLE_E1 |= {10: 2.28, 20: 2.13, 50: 2.05}


def test_coverage_factor_from_t_matches_table_e1() -> None:
    for nu, k in TABLE_E1.items():
        assert coverage_factor(nu) == k, nu
    assert coverage_factor(7.9) == 2.43  # truncated, not rounded (GUM G.6.4)
    assert coverage_factor(0.4) == 13.97  # never below one degree of freedom
    assert coverage_factor(math.inf) == 2.0 and coverage_factor(None) == 2.0
    assert coverage_factor(501) == 2.01 and coverage_factor(502) == 2.0  # the stated cut
    assert stated_dof(1e4) is None and stated_dof(7.5) == 7.5
    with pytest.raises(ValueError):
        coverage_factor(float("nan"))


def _model(rng: np.random.Generator, S: int, Q: int, F: int) -> StaticModel:
    """A static model of S statics among Q positions fitted with F features."""
    means = rng.normal(size=(Q, F))
    counts = np.full(Q, 50.0)
    inverse = np.linalg.inv((means * counts[:, None]).T @ means)
    rows = means[:S]
    H = (rows @ inverse) @ (means * counts[:, None]).T
    unit = np.eye(S) - H[:, :S] - H[:, :S].T + H @ H.T
    white = 0.3**2 * (np.eye(S) / 50.0 - rows @ inverse @ rows.T)
    pattern = rng.normal(size=(2, S)) * 0.4
    stand = pattern.T @ pattern
    return StaticModel(unit, white + stand, stand, F + 2)


def test_bias_dof_matches_simulated_chi2() -> None:
    rng = np.random.default_rng(7)
    model = _model(rng, S=14, Q=40, F=6)
    keep = np.ones(14, bool)
    sigma_b2 = 0.5**2
    cov = sigma_b2 * model.unit + model.other
    L = np.linalg.cholesky(cov + 1e-15 * np.eye(14))
    draws = (L @ rng.standard_normal((14, 40000))).T
    # s² = (rᵀMr − tr(MO))/tr(MU) with the M the estimate uses, all draws at once
    M = model.projection(keep, 0.1)
    s2 = (np.einsum("ni,ij,nj->n", draws, M, draws) - np.sum(M * model.other)) / np.sum(
        M * model.unit
    )
    assert s2[0] == pytest.approx(model.estimate(draws[0], keep, 0.1))
    nu = moments_dof(model, keep, 0.1, sigma_b2)
    assert s2.mean() == pytest.approx(sigma_b2, rel=0.02)  # unbiased
    # Satterthwaite: Var(s²) = 2σ⁴/ν, the simulated variance within its sampling error
    assert np.var(s2) == pytest.approx(2 * sigma_b2**2 / nu, rel=0.05)
    assert 2.0 < nu < 14.0
    # the datasheet figure (Type B) and the white noise's many differences
    assert math.isinf(offset_dof(0.1, 0.2, 0.0, nu))
    assert offset_dof(0.5, 0.2, 0.25, nu) == pytest.approx(nu * (1.25) ** 2)
    assert white_dof(np.array([301, 301])) == pytest.approx(400.0)


def _with_factor(r, fi: int, pi: int, k: float, deviation: float):  # type: ignore[no-untyped-def]
    fit = r.fits[fi]
    p = fit.parameters[pi]
    new = dataclasses.replace(
        p, value=p.nominal + deviation, coverage_factor=k, effective_dof=7.4 if k != 2 else None
    )
    pars = list(fit.parameters)
    pars[pi] = new
    fits = list(r.fits)
    fits[fi] = dataclasses.replace(fit, parameters=tuple(pars))
    return dataclasses.replace(r, fits=tuple(fits))


def _bib():  # type: ignore[no-untyped-def]
    r = load_results(Path(str(EXAMPLES / "bib" / "results.xml")))
    s = load_service_file(str(example_file("bib", "service.xml")))
    r = dataclasses.replace(r, header=dataclasses.replace(r.header, certificate=s.certificate))
    fi, pi = next(
        (i, k)
        for i, f in enumerate(r.fits)
        for k, p in enumerate(f.parameters)
        if p.tolerance is not None and p.sigma > 0
    )
    return r, fi, pi


def test_verdict_turns_conditional_when_k_grows(tmp_path: Path) -> None:
    """Simple acceptance (ILAC-G8 4.2.1): pass when |d| + U ≤ tolerance; with |d| =
    tolerance − 2.2·u, k = 2 passes outright, k = 2.43 straddles: conditional pass."""
    r, fi, pi = _bib()
    p = r.fits[fi].parameters[pi]
    d = p.tolerance - 2.2 * p.sigma
    assert d > 0
    outcome = {
        o.fit: o for o in parameter_outcomes(_with_factor(r, fi, pi, 2.0, d)) if o.parameter == pi
    }
    assert outcome[fi].outcome == "pass"
    r7 = _with_factor(r, fi, pi, 2.43, d)
    outcome = {o.fit: o for o in parameter_outcomes(r7) if o.parameter == pi}
    assert outcome[fi].outcome == "conditional-pass"
    # the results file keeps k and ν_eff
    write_results(r7, tmp_path / "r.xml")
    back = load_results(tmp_path / "r.xml").fits[fi].parameters[pi]
    assert (back.coverage_factor, back.effective_dof) == (2.43, 7.4)
    # the DCC states that k, validates, and its conformity follows U = 2.43·u
    schema_file = ROOT.parent / "shared" / "dcc" / "dcc.xsd"
    if not schema_file.is_file():
        pytest.skip(f"DCC schema not found at {schema_file}")
    import xmlschema

    data = dcc_bytes(r7)
    schema = xmlschema.XMLSchema(str(schema_file), allow="local")
    root = etree.fromstring(data)
    assert not list(schema.iter_errors(root))
    ns = {"dcc": DCC, "si": SI}
    group = root.findall("dcc:measurementResults/dcc:measurementResult", ns)[fi]
    res = group.findall("dcc:results/dcc:result", ns)[pi]
    mu = res.find(".//si:expandedMU", ns)
    assert mu.findtext("si:coverageFactor", namespaces=ns) == "2.43"
    assert float(mu.findtext("si:valueExpandedMU", namespaces=ns)) == 2.43 * p.sigma
    assert float(mu.findtext("si:coverageProbability", namespaces=ns)) == 0.9545
    assert res.findtext(".//dcc:conformity", namespaces=ns) == "conditionalPass"


def test_calibrate_states_k_from_the_data_bias_dof(tmp_path: Path) -> None:
    """mems6 (benchmarks/devices/mems6) at 5× its datasheet bias instability: the
    offsets its σ uses come from the data (one variance per length group of
    positions, analysis.bias_length), Type A on a few dof, so its accelerometers' U
    carry k > 2 by Welch–Satterthwaite over the parts (fit.parameter_dof); every k is
    t₉₅.₄₅ at the ν_eff the results file keeps beside it, and k = 2 exactly where no ν
    is kept. The results file round-trips them all."""
    r = mems6_biased()
    for fit in r.fits:
        for p in fit.parameters:
            if p.effective_dof is None:
                assert p.coverage_factor == 2.0, (fit.channel, p.name)
            else:
                assert p.coverage_factor == coverage_factor(p.effective_dof) > 2.0
        if fit.coverage_factors is not None:  # each recorded k with the ν_eff behind it
            nu_k = fit.effective_dofs
            assert nu_k is not None and len(nu_k) == len(fit.coverage_factors) == len(fit.features)
            assert [coverage_factor(nu) for nu in nu_k] == list(fit.coverage_factors)
        else:
            assert fit.effective_dofs is None
    accels = [p for f in r.fits if f.kind == "accelerometer" for p in f.parameters]
    assert max(p.coverage_factor for p in accels) > 2.05
    assert min(p.effective_dof or math.inf for p in accels) < 60
    write_results(r, tmp_path / "m.xml")
    assert load_results(tmp_path / "m.xml") == r


def test_joint_fit_bias_dof_follows_the_rule() -> None:
    """bdus-v with its stand offsets estimated (strapcal.analysis.nuisance), a bias
    instability 3× the datasheet's: a channel on the data's figure gets the joint
    design's finite ν_b (its M built in the complement of the estimated offsets'
    patterns, fewer dof than the statics), one on the datasheet's keeps ν_b = ∞."""
    from strapcal.analysis.montecarlo.runs import draw_stand_errors
    from strapcal.analysis.nuisance import stand_offsets
    from strapcal.analysis.uncertainty import combine
    from strapcal.fit.channels import fit_channels, specs_from_service
    from strapcal.fit.collect import collect
    from strapcal.fit.tick_steps import with_tick_steps
    from strapcal.service.stand_model import ESTIMABLE
    from strapcal.simulate.inmemory import simulated_raw
    from strapcal.simulate.truth import load_truth

    service = load_service_file(str(example_file("bdus-v", "service.xml")))
    names = tuple(n for n in ESTIMABLE if getattr(service.stand.accuracy, n) > 0.0)
    on = dataclasses.replace(service, stand=dataclasses.replace(service.stand, estimate=names))
    truth = load_truth(str(example_file("bdus-v", "truth.xml")), on)
    noise = tuple(
        dataclasses.replace(n, bias_instability=3 * n.bias_instability) for n in truth.noise
    )
    truth = dataclasses.replace(truth, noise=noise)
    specs = specs_from_service(on)
    static = [p.name for p in on.plan.positions if p.kind == "static"]
    common, own = draw_stand_errors(on, 5)
    raw = simulated_raw(on, dataclasses.replace(truth, stand=common, position_stand=own), 5)
    data = collect(on, raw, specs, True)
    sp = with_tick_steps(specs, data)
    fits = fit_channels(data.accumulator, sp, on.model.cv_folds, on.path, static)
    fits, _ = combine(on, data, fits, sp, [])
    joint, _ = stand_offsets(on, data, fits, [])
    n_static = len(static)
    seen = 0
    for f in joint:
        if f.kind not in ("accelerometer", "gyro"):
            continue
        ch = on.device.channel(f.channel)
        sheet = ch.bias_instability / abs(ch.scale)
        if f.position_bias > sheet * (1 + 1e-12):
            assert 1.0 < f.bias_dof < n_static, (f.channel, f.bias_dof)
            seen += 1
        else:
            assert math.isinf(f.bias_dof)
    assert seen >= 1
