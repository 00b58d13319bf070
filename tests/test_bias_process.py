"""A Gauss–Markov bias instability with a correlation time (strapcal.fit.bias_process):
φ against the simulator's own process and the autocovariance integral, the weighted
position-bias covariance against a dense sandwich, the weighted data estimate
unbiased where the unweighted one is not, τ_c = ∞ the old model, and the service
file's <bias-correlation-time> read and refused."""

from __future__ import annotations

import dataclasses
import math
import re
from pathlib import Path

import numpy as np
import pytest
from conftest import EXAMPLES
from scipy.integrate import quad
from strapcal.analysis.bias_moments import residual_shares
from strapcal.analysis.bias_projection import bias_from_data, static_model
from strapcal.errors import StrapcalError
from strapcal.fit.accumulate import Accumulator, nominal_input_scale
from strapcal.fit.bias_process import (
    SERIES_BELOW,
    bias_weights,
    mean_share,
    position_bias_covariance,
    position_variances,
    position_weights,
)
from strapcal.fit.channels import specs_from_service
from strapcal.fit.static_rates import _datasheet_sigma
from strapcal.service.features import evaluate
from strapcal.service.loader import load_service_file
from strapcal.simulate.files import physical_noise
from strapcal.simulate.truth import ChannelNoise
from test_bias_moments import FEATS, G, plan_of


def _autocovariance_share(T: float, tau: float) -> float:
    """(1/T²)∫₀ᵀ∫₀ᵀ e^{−|t−t′|/τ} dt dt′ = (2/T²)∫₀ᵀ (T − s)·e^{−s/τ} ds, by quadrature."""
    val, _ = quad(lambda s: (T - s) * math.exp(-s / tau), 0.0, T, epsabs=0, epsrel=1e-12)
    return 2.0 * val / T**2


def test_phi_is_the_variance_of_the_mean_by_quadrature() -> None:
    for x in (1e-3, 0.02, 0.3, 1.0, 3.0, 10.0, 80.0):
        assert float(mean_share(x)) == pytest.approx(_autocovariance_share(x * 7.0, 7.0), rel=1e-9)
    # the series and the closed form meet at the switch; the limits
    lo, hi = np.nextafter(SERIES_BELOW, 0.0), SERIES_BELOW
    assert float(mean_share(lo)) == pytest.approx(float(mean_share(hi)), rel=1e-13)
    assert float(mean_share(0.0)) == 1.0
    assert float(mean_share(1e4)) == pytest.approx(2e-4 * (1 - 1e-4), rel=1e-9)


def test_phi_is_the_variance_of_the_simulated_process_mean() -> None:
    """The simulator's own Gauss–Markov bias (strapcal.simulate.files.physical_noise,
    each path started in the stationary law), no white noise: the variance of the
    mean over n samples at 200 Hz against B²·φ(T/τ_c), T = n/f_s. 3000 paths: the
    sample variance's relative sd is 2.6 %; the sampled process differs from the
    continuous by O(Δt/τ_c) ≤ 0.5 %."""
    rate, tau, B = 200.0, 1.0, 2.0
    noise = ChannelNoise(white=0.0, bias_instability=B, correlation_time=tau)
    rng = np.random.default_rng(11)
    for n in (20, 200, 2000):  # T/τ_c = 0.1, 1, 10
        means = np.array([physical_noise(noise, n, rate, rng).mean() for _ in range(3000)])
        want = B**2 * float(mean_share(n / rate / tau))
        assert np.var(means) == pytest.approx(want, rel=0.11)
    # and the model the regression used before is far off at the longest dwell
    assert float(mean_share(10.0)) < 0.2


def _setup(seed: int, turn: int = 400):  # type: ignore[no-untyped-def]
    plan = plan_of(np.random.default_rng(seed), 18, turn)
    acc = Accumulator(FEATS, 1, input_scale=nominal_input_scale(G, 2.0))
    for name, _, R in plan:
        acc.add(name, R, np.zeros((R.shape[0], 1)))
    X = np.vstack([evaluate(FEATS, R) for _, _, R in plan])
    pos = np.concatenate([np.full(R.shape[0], k) for k, (_, _, R) in enumerate(plan)])
    return plan, acc, X, pos, np.linalg.inv(X.T @ X)


def test_weighted_covariance_is_the_dense_sandwich() -> None:
    plan, acc, X, pos, inv = _setup(3, turn=60)  # a dense Σ of 1 320² samples
    assert list(acc.positions) == [n for n, _, _ in plan]
    B, q, samples = 0.7, 0.2, 20.0  # τ_c·f_s = 20 samples: statics w 0.57, turns 0.44
    w = bias_weights(acc, samples)
    assert w is not None
    counts = np.array([R.shape[0] for _, _, R in plan], dtype=float)
    np.testing.assert_array_equal(w, position_weights(counts, samples))
    v = position_variances(B, q, w)
    got = position_bias_covariance(acc, acc.columns(FEATS), inv, math.hypot(B, q), v)
    # dense: Σ = Σ_p v_p·1_p1_pᵀ (constant within a position), Cov = (XᵀX)⁻¹XᵀΣX(XᵀX)⁻¹
    same = pos[:, None] == pos[None, :]
    Sigma = np.where(same, np.asarray(v)[pos][:, None], 0.0)
    want = inv @ X.T @ Sigma @ X @ inv
    np.testing.assert_allclose(got, want, rtol=1e-9, atol=1e-12 * np.abs(want).max())
    # τ_c = ∞: no weights, and the covariance the same bytes as the scalar σ_b
    assert bias_weights(acc, math.inf) is None
    old = position_bias_covariance(acc, acc.columns(FEATS), inv, math.hypot(B, q))
    scalar = position_variances(B, q, None)
    same_old = position_bias_covariance(acc, acc.columns(FEATS), inv, math.hypot(B, q), scalar)
    np.testing.assert_array_equal(old, same_old)
    # a τ_c far beyond the dwells approaches it
    far = position_variances(B, q, bias_weights(acc, 1e15))
    near = position_bias_covariance(acc, acc.columns(FEATS), inv, math.hypot(B, q), far)
    np.testing.assert_allclose(near, old, rtol=1e-10)


def test_weighted_estimate_finds_the_process_sigma() -> None:
    """Position means b̄_p ~ N(0, B²·w_p): the estimate with U_W = (I−H)W(I−H)ᵀ is
    unbiased for B²; the unweighted one (today's, τ_c = ∞) is not (> 10 % off)."""
    plan, acc, X, pos, inv = _setup(7)
    rng = np.random.default_rng(8)
    static = np.array([s for _, s, _ in plan])
    n = np.array([R.shape[0] for _, _, R in plan], dtype=float)
    B, sw, samples = 1.0, 2.0, 100.0
    w = position_weights(n, samples)
    S = int(static.sum())
    stand = (np.zeros((0, S)), np.zeros((S, S)))
    cols = acc.columns(FEATS)
    statics = [p for p, s in zip(acc.positions, static) if s]
    weighted = static_model(acc, cols, inv, statics, (sw, n[static]), 0.0, stand, w)
    plain = static_model(acc, cols, inv, statics, (sw, n[static]), 0.0, stand)
    # the weighted unit's diagonal is the weighted residual share c_p
    _, shares = residual_shares(acc, cols, inv, statics, w)
    np.testing.assert_allclose(np.diag(weighted.unit), shares, rtol=1e-9)
    K = rng.normal(size=len(FEATS))
    got_w, got_p = [], []
    for _ in range(600):
        b = B * np.sqrt(w) * rng.standard_normal(len(plan))
        N = X @ K + b[pos] + sw * rng.standard_normal(X.shape[0])
        r = N - X @ (inv @ (X.T @ N))
        rbar = np.array([r[pos == k].mean() for k in range(len(plan))])
        s, _ = bias_from_data(rbar, sw**2 / n, static, weighted, 0.0, 50.0, w)
        got_w.append(s**2)
        got_p.append(bias_from_data(rbar, sw**2 / n, static, plain, 0.0, 50.0)[0] ** 2)
    gw, gp = np.array(got_w), np.array(got_p)
    assert abs(gw.mean() - B**2) < 3 * gw.std() / np.sqrt(gw.size) + 0.02
    assert abs(gp.mean() - B**2) > 0.1


def _with_time(tmp_path: Path, text: str) -> Path:
    src = (EXAMPLES / "bib" / "service.xml").read_text(encoding="utf-8")
    end = src.index("</bias-instability>") + len("</bias-instability>")
    out = tmp_path / "service.xml"
    out.write_text(src[:end] + text + src[end:], encoding="utf-8")
    return out


def test_service_file_reads_the_correlation_time(tmp_path: Path) -> None:
    path = _with_time(tmp_path, '<bias-correlation-time unit="min">2</bias-correlation-time>')
    service = load_service_file(str(path))
    times = [ch.bias_correlation_time for ch in service.device.channels]
    assert times[0] == 120.0 and all(math.isinf(t) for t in times[1:])
    specs = specs_from_service(service)
    assert specs[0].correlation_samples == 120.0 * service.interface.sample_rate
    assert math.isinf(specs[1].correlation_samples)


@pytest.mark.parametrize(
    ("text", "why"),
    [
        ("0", "must be positive"),
        ("-5", "must be positive"),
        ("INF", "finite"),
        ("NaN", "finite"),
    ],
)
def test_bad_correlation_time_is_refused(tmp_path: Path, text: str, why: str) -> None:
    path = _with_time(tmp_path, f'<bias-correlation-time unit="s">{text}</bias-correlation-time>')
    line = next(
        k + 1
        for k, ln in enumerate(path.read_text(encoding="utf-8").splitlines())
        if "bias-correlation-time" in ln
    )
    with pytest.raises(StrapcalError) as err:
        load_service_file(str(path))
    message = str(err.value)
    assert str(path) in message and why in message
    assert re.search(rf"line {line}\b", message), message


def test_correlation_time_needs_a_unit_of_time(tmp_path: Path) -> None:
    path = _with_time(tmp_path, '<bias-correlation-time unit="m">3</bias-correlation-time>')
    with pytest.raises(StrapcalError, match="bias-correlation-time|unit"):
        load_service_file(str(path))


def test_a_correlation_time_far_beyond_the_dwells_gives_todays_sigma(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """bdus-d's shipped data calibrated with τ_c = 10¹² s on every channel: every
    weighted branch (the K covariance, the data estimate, v_p, the canonical means and
    their shared part) runs and must give the position-constant model's σ (τ_c = ∞,
    the length groups of strapcal.analysis.bias_length off: a stated τ_c takes
    precedence over them) to 1e-6, and the results record the τ_c used; the shipped
    results themselves record none."""
    import dataclasses

    import strapcal.analysis.uncertainty as uncertainty
    from strapcal.analysis.pipeline import calibrate
    from strapcal.readers import read_data
    from strapcal.results.read import load_results

    folder = EXAMPLES / "bdus-d"
    service = load_service_file(str(folder / "service.xml"))
    assert all(c.bias_correlation_time is None for c in load_results(folder / "results.xml").fits)
    data = read_data(service, str(folder / "data"))
    far = 1e12 * service.interface.sample_rate
    specs = [dataclasses.replace(s, correlation_samples=far) for s in specs_from_service(service)]
    got = calibrate(service, data, specs=specs)
    monkeypatch.setattr(uncertainty, "data_shares", lambda *a, **k: None)
    shipped = calibrate(service, data)
    assert shipped.canonical is not None and got.canonical is not None
    for new, old in zip(got.fits, shipped.fits):
        assert new.bias_correlation_time == pytest.approx(1e12)
        assert new.bias_correlation_source == "datasheet"
        for a, b in zip(new.parameters, old.parameters):
            assert a.sigma == pytest.approx(b.sigma, rel=1e-6), (new.channel, a.name)
    for new_c, old_c in zip(got.canonical.channels, shipped.canonical.channels):
        for pa, pb in zip(new_c.parameters, old_c.parameters):
            assert pa.sigma_total == pytest.approx(pb.sigma_total, rel=1e-6, nan_ok=True)


def _with_correlation_time(service, seconds: float):  # type: ignore[no-untyped-def]
    import dataclasses

    chans = tuple(
        dataclasses.replace(c, bias_correlation_time=seconds) for c in service.device.channels
    )
    return dataclasses.replace(service, device=dataclasses.replace(service.device, channels=chans))


def test_the_plan_budgets_weight_the_datasheet_bias_too() -> None:
    """Before any data (stand_requirements.nominal_analyses, nuisance_plan.nominal_fits):
    τ_c far beyond the dwells gives the τ_c = ∞ σ to 1e-8; τ_c = 3 s on mems6's 30 s
    statics shrinks the bias-dominated σ (every mean keeps less of B²)."""
    from strapcal.analysis.nuisance_plan import nominal_fits
    from strapcal.analysis.stand_requirements import nominal_analyses

    service = load_service_file(
        str(Path(__file__).parents[1] / "benchmarks/devices/mems6/service.xml")
    )
    far, short = _with_correlation_time(service, 1e12), _with_correlation_time(service, 3.0)
    base, near, low = (nominal_analyses(s) for s in (service, far, short))
    for a, b, c in zip(base, near, low):
        np.testing.assert_allclose(b.sigma_noise, a.sigma_noise, rtol=1e-8)
        assert np.all(np.asarray(c.sigma_noise) < 0.9 * np.asarray(a.sigma_noise)), a.channel
    for a, b, c in zip(*(nominal_fits(s) for s in (service, far, short))):
        assert a.correlated_covariance is not None and b.correlated_covariance is not None
        assert c.correlated_covariance is not None
        np.testing.assert_allclose(b.correlated_covariance, a.correlated_covariance, rtol=1e-8)
        assert np.trace(c.correlated_covariance) < 0.9 * np.trace(a.correlated_covariance)


def test_swap_check_weights_keep_the_dwells_share_of_the_bias() -> None:
    """The Earth-rate swap check's σ_p (fit.static_rates) counts B²·φ(T_p/τ_c) of a
    Gauss–Markov bias: a 30 s static with τ_c = 3 s keeps φ(10) = 0.18 of B², and
    without a correlation time all of it (the check's former weights)."""
    ch = dataclasses.replace(
        load_service_file(EXAMPLES / "bib" / "service.xml").device.channels[3],
        tolerances=(),
    )
    ch = dataclasses.replace(ch, noise_density=0.0, bias_instability=2e-6)
    dwell, omega = np.array([30.0, 0.3]), np.zeros((2, 3))
    assert np.allclose(_datasheet_sigma(ch, dwell, omega), 2e-6, rtol=1e-15)
    short = dataclasses.replace(ch, bias_correlation_time=3.0)
    want = 2e-6 * np.sqrt(2.0 * (dwell / 3 - 1 + np.exp(-dwell / 3)) / (dwell / 3) ** 2)
    assert np.allclose(_datasheet_sigma(short, dwell, omega), want, rtol=1e-12)
    assert _datasheet_sigma(short, dwell, omega)[0] < 0.43 * 2e-6
