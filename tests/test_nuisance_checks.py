"""The joint fit's own outlier flags and adequacy χ² (strapcal.analysis.nuisance_checks,
issue 11 items 2 and 6): the predicted covariance of the joint residuals against a
brute-force simulation of the linear model, a planted fault flagged by the joint
residual beside a common offset the joint fit takes out, no false flags and adequate
channels on clean data, inadequate ones where the model lacks a term."""

from __future__ import annotations

import dataclasses

import numpy as np
from scipy.stats import kstest
from strapcal.analysis.adequacy import adequacy
from strapcal.analysis.montecarlo.runs import draw_stand_errors, run_seeds
from strapcal.analysis.nuisance_checks import residual_law_covariance
from strapcal.analysis.nuisance_gls import (
    Sources,
    joint_fit,
    pseudo_inverse,
    residual_covariance,
)
from strapcal.analysis.pipeline import calibrate
from strapcal.analysis.uncertainty import ADEQUACY_P
from strapcal.fit.channels import specs_from_service
from strapcal.readers import ServiceRawData
from strapcal.readers.samples import PositionSamples
from strapcal.simulate.inmemory import fixed_degree, simulated_raw
from test_truth_recovery import example, reduced

ALL = ("psi_i", "psi_m", "psi_o", "chi", "rate")
ARCSEC = 1.0 / 206264.8


def _linear_model(rng: np.random.Generator, C: int = 2, P: int = 12, F: int = 3):
    """A small joint model built from the raw level (statics, so every map is exact):
    per channel mean readings x̄·K + U·z + ε, ε_p ~ N(0, σ²/n_p), U the raw effect of
    every source (8 common offsets, 2 per-position stand parameters, the channel's own
    position biases). Returns the Sources, the per-channel (M = I − H, U, σ, n) and
    the number of shared columns."""
    n_own = 2
    shared = 8 + n_own * P
    nz = shared + C * P
    Rz, Kz, white, white_k, raw = np.zeros((C * P, nz)), [], [], [], []
    own_fx = rng.standard_normal((n_own, C, P))
    for i in range(C):
        xbar = np.column_stack([np.ones(P), rng.standard_normal((P, F - 1))])
        n = rng.integers(50, 400, P).astype(float)
        inv = np.linalg.inv((xbar * n[:, None]).T @ xbar)
        L = inv @ (n[:, None] * xbar).T  # (F, P): K₀ = L·(mean readings)
        M = np.eye(P) - xbar @ L
        U = np.zeros((P, nz))
        U[:, :8] = rng.standard_normal((P, 8))
        U[:, 7] = 0.0  # a stand parameter that does not act
        for s in range(n_own):
            U[:, 8 + s * P : 8 + (s + 1) * P] = np.diag(own_fx[s, i])
        U[:, shared + i * P : shared + (i + 1) * P] = np.eye(P)
        sigma = 0.5 + i
        Rz[i * P : (i + 1) * P] = M @ U
        Kz.append(L @ U)
        white.append(sigma**2 * (np.diag(1.0 / n) - xbar @ inv @ xbar.T))
        white_k.append(sigma**2 * inv)
        raw.append((M, U, sigma, n))
    sd = np.concatenate([np.full(8, 0.3), np.full(n_own * P, 0.2), np.full(C * P, 0.7)])
    q = Rz[:, :8]
    src = Sources(Rz, Kz, sd, white, white_k, q, [k[:, :8] for k in Kz])
    return src, raw, shared


def test_the_residual_covariance_is_that_of_the_joint_residuals_over_draws() -> None:
    """Brute force on a small linear model: 40 000 draws of every source at its law
    (channel 0's biases at twice the GLS prior: the length groups' sandwich), the
    estimated offsets E set far outside their prior, each run through `joint_fit`
    itself; the sample covariance of its residuals is the predicted V (diagonal to
    3 %, ≈ 3 standard errors; correlations to 0.03), and each channel's T is χ² at its
    ν = P − F (KS p > 1e-3 over 2 000 draws, the mean T within 4 standard errors)."""
    rng = np.random.default_rng(3)
    src, raw, shared = _linear_model(rng)
    P = raw[0][0].shape[0]
    E = [0, 2, 5]
    law_sd = src.sd.copy()
    law_sd[shared : shared + P] *= 2.0
    Sinv = pseudo_inverse(residual_covariance(src, E))
    N = 40_000
    z = law_sd[:, None] * rng.standard_normal((src.sd.shape[0], N))
    z[E] = 1e3 * rng.standard_normal((len(E), 1))  # the true offsets: fixed, large
    rbar = np.vstack(
        [
            M @ (U @ z + sigma / np.sqrt(n)[:, None] * rng.standard_normal((P, N)))
            for M, U, sigma, n in raw
        ]
    )
    res = joint_fit(src, rbar, E, Sinv, law_sd[shared:]).residuals  # (C·P, N)
    V = residual_law_covariance(src, E, Sinv, law_sd[shared:])
    got = res @ res.T / N
    np.testing.assert_allclose(np.diag(got), np.diag(V), rtol=0.03)
    d = np.sqrt(np.diag(V))
    assert np.max(np.abs(got / np.outer(d, d) - V / np.outer(d, d))) < 0.03
    for i, (M, _, _, _) in enumerate(raw):
        rows = slice(i * P, (i + 1) * P)
        normal = np.linalg.svd((np.eye(P) - M).T)[0][:, :3]  # span of n_p·x̄_p (Hᵀ)
        found = [adequacy(res[rows, k], V[rows, rows], normal) for k in range(2000)]
        assert {f[1] for f in found} == {P - 3}
        t = np.array([f[0] for f in found])
        assert abs(t.mean() - (P - 3)) <= 4.0 * np.sqrt(2.0 * (P - 3) / len(t))
        assert kstest([f[2] for f in found], "uniform").pvalue > 1e-3
    # the GLS prior as the law: V = Σ − Q_E(Q_EᵀΣ⁺Q_E)⁻¹Q_Eᵀ (module doc)
    S, QE = residual_covariance(src, E), src.q[:, E]
    want = S - QE @ np.linalg.solve(QE.T @ Sinv @ QE, QE.T)
    np.testing.assert_allclose(residual_law_covariance(src, E, Sinv), want, atol=1e-12 * np.max(S))


def _stepped(raw: ServiceRawData, channel: int, position: str, size: float) -> ServiceRawData:
    """`raw` with `size` LSB added to every reading of `channel` at `position`."""

    def chunks(ps: PositionSamples):  # type: ignore[no-untyped-def]
        for c in ps.chunks():
            r = c.readings.copy()
            r[:, channel] += size
            yield dataclasses.replace(c, readings=r)

    def wrap(ps: PositionSamples) -> PositionSamples:
        return PositionSamples(ps.position, ps.quality, lambda: chunks(ps))

    return dataclasses.replace(
        raw, positions=[wrap(p) if p.position == position else p for p in raw.positions]
    )


def _bib(degrees: list[int]):
    service, truth = example("bib")
    service = reduced(service)
    on = dataclasses.replace(service, stand=dataclasses.replace(service.stand, estimate=ALL))
    return service, on, truth, fixed_degree(specs_from_service(service), degrees)


def test_a_planted_fault_is_flagged_by_the_joint_residual() -> None:
    """bib, stand errors drawn from the accuracies and the common ψM set to 30″ (far
    outside its accuracy: the per-channel residuals carry its pattern, and the main
    path flags over a hundred positions and fails every χ²), G2 given a 3 LSB step at
    one static (9σ of its joint mean residual there): with the offsets estimated
    exactly that position is flagged, its joint mean residual holding the step,
    every RMS is about the joint mean (≥ |r̄|) and every other channel is adequate.
    (G2's χ² does not see the step: the bias σ taken from the statics' scatter grows
    with it, on the main path as here.) On the reduced plan (24 statics) a step large
    enough to flag inflates that σ enough to hide itself, or the checks before the fit
    refuse the position, so the whole plan is used."""
    service, truth = example("bib")
    on = dataclasses.replace(service, stand=dataclasses.replace(service.stand, estimate=ALL))
    common, own = draw_stand_errors(service, 4)
    common = dataclasses.replace(common, psi_m=30.0 * ARCSEC)
    tr = dataclasses.replace(truth, stand=common, position_stand=own)
    static = next(p.name for p in service.plan.positions if p.kind == "static")
    ids = [c.id for c in service.device.channels]
    raw = _stepped(simulated_raw(service, tr, 4), ids.index("G2"), static, 3.0)
    plain = calibrate(service, raw, True, [], with_budget=False)
    assert sum(len(f.flagged_positions) for f in plain.fits) > 50  # the offset shows
    assert all(not f.adequate for f in plain.fits)
    res = calibrate(on, raw, True, [], with_budget=False)
    fits = {f.channel: f for f in res.fits}
    assert fits["G2"].flagged_positions == (static,)
    assert all(not f.flagged_positions for c, f in fits.items() if c != "G2")
    row = next(r for r in fits["G2"].residuals if r.position == static)
    assert abs(row.mean) > 2.5  # the step, in the joint mean
    assert all(r.rms >= abs(r.mean) for f in res.fits for r in f.residuals)
    assert all(f.adequate for c, f in fits.items() if c != "G2"), [
        (f.channel, f.adequacy_p) for f in res.fits
    ]


def test_clean_data_no_false_flags_and_adequate_in_the_joint_path() -> None:
    """Reduced bib, 4 runs, stand errors drawn from the accuracies ("both" model), the
    offsets estimated: at most 1 % of the positions × channels flagged, no channel's
    p below 1e-3, the p-values' mean over the 24 channel-runs in [0.25, 0.75] (a
    uniform's is 0.5 ± 0.06), each channel's ν = P − F."""
    service, on, truth, specs = _bib([2, 2, 2, 1, 1, 1])
    flagged, total, ps = 0, 0, []
    for sim, seq in run_seeds(5, 4):
        common, own = draw_stand_errors(service, seq)
        tr = dataclasses.replace(truth, stand=common, position_stand=own)
        res = calibrate(on, simulated_raw(on, tr, sim), True, [], specs, with_budget=False)
        assert res.stand_estimate is not None and res.stand_estimate.offsets
        for f in res.fits:
            flagged += len(f.flagged_positions)
            total += len(f.residuals)
            assert f.adequacy_dof == len(f.residuals) - len(f.features)
            ps.append(f.adequacy_p)
    assert flagged <= 0.01 * total, flagged
    assert min(ps) >= ADEQUACY_P, ps
    assert 0.25 <= float(np.mean(ps)) <= 0.75, ps


def test_a_model_lacking_a_term_fails_the_joint_chi2() -> None:
    """Reduced bib with the accelerometers fitted at degree 1 while the truth has their
    quadratic terms, the offsets estimated: A2 fails the joint χ² (p ~ 1e-64); A1's
    misfit sits at the statics, where it reads as the data's bias instability (394 µg
    against the datasheet's 5 µg: the σ_b the covariance uses, its projection chosen at
    that σ_b) and a note names the missing term; the gyros, whose model is complete,
    are adequate (as the main path: test_main_adequacy)."""
    service, on, truth, specs = _bib([1, 1, 1, 1, 1, 1])
    common, own = draw_stand_errors(service, 2)
    tr = dataclasses.replace(truth, stand=common, position_stand=own)
    notes: list[str] = []
    res = calibrate(on, simulated_raw(on, tr, 2), True, notes, specs, with_budget=False)
    fits = {f.channel: f for f in res.fits}
    assert fits["A2"].adequacy_p < 1e-20 and not fits["A2"].adequate
    assert any(n.startswith("channel A1: the static residuals show") for n in notes), notes
    assert all(fits[g].adequate for g in ("G1", "G2", "G3")), [
        (f.channel, f.adequacy_p) for f in res.fits
    ]
