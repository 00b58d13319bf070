"""The main path's adequacy χ² (strapcal.analysis.adequacy, issue 11 item 2): its
covariance against a brute-force draw of the error model it states, clean data
adequate at a uniform-like p, a model lacking a term marked."""

from __future__ import annotations

import dataclasses

import numpy as np
from scipy.stats import kstest
from strapcal.analysis.adequacy import adequacy
from strapcal.analysis.montecarlo.runs import draw_stand_errors, run_seeds
from strapcal.analysis.pipeline import calibrate
from strapcal.analysis.uncertainty import ADEQUACY_P
from strapcal.fit.channels import specs_from_service
from strapcal.simulate.inmemory import fixed_degree, simulated_raw
from test_truth_recovery import example, reduced


def test_the_statistic_is_chi2_at_p_minus_f_under_correlated_residuals() -> None:
    """A small weighted fit of position means with a common pattern (the stand's) in
    every mean: T ~ χ²(P − F) by KS over 4000 draws of the model, while the sum of
    squared residuals over each one's unprojected variance (the old test) is not."""
    rng = np.random.default_rng(3)
    P, F = 30, 4
    X = np.column_stack([np.ones(P), rng.standard_normal((P, F - 1))])
    n = rng.integers(50, 300, P).astype(float)
    inv = np.linalg.inv((X * n[:, None]).T @ X)
    M = np.eye(P) - X @ inv @ (X * n[:, None]).T  # r̄ = M·e
    pattern = 3.0 * rng.standard_normal((2, P))  # two common stand offsets
    S = np.diag(1.0 / n + 0.2) + pattern.T @ pattern  # white ⊕ offset ⊕ stand
    V = M @ S @ M.T
    L = np.linalg.cholesky(S)
    e = L @ rng.standard_normal((P, 4000))
    r = M @ e
    found = [adequacy(r[:, j], V, X * n[:, None]) for j in range(r.shape[1])]
    assert {d for _, d, _ in found} == {P - F}
    assert kstest([t for t, _, _ in found], "chi2", args=(P - F,)).pvalue > 1e-3
    old = np.sum(r**2 / np.diag(S)[:, None], axis=0)
    assert kstest(old, "chi2", args=(P - F,)).pvalue < 1e-6


def _bib(degrees: list[int]):
    service, truth = example("bib")
    service = reduced(service)
    return service, truth, fixed_degree(specs_from_service(service), degrees)


def test_clean_data_with_stand_errors_is_adequate() -> None:
    """Reduced bib, 6 runs, stand errors drawn from the accuracies: no channel's p below
    1e-3, the mean p over the 36 channel-runs in [0.3, 0.7] (a uniform's is
    0.5 ± 0.05), ν = P − F. The old diagonal test printed p ≈ 1 here: the stand's
    common patterns made each mean's unprojected variance far larger than its
    residual's."""
    service, truth, specs = _bib([2, 2, 2, 1, 1, 1])
    ps = []
    for sim, seq in run_seeds(11, 6):
        common, own = draw_stand_errors(service, seq)
        tr = dataclasses.replace(truth, stand=common, position_stand=own)
        res = calibrate(
            service, simulated_raw(service, tr, sim), True, [], specs, with_budget=False
        )
        for f in res.fits:
            assert f.adequacy_dof == len(f.residuals) - len(f.features)
            ps.append(f.adequacy_p)
    assert min(ps) >= ADEQUACY_P, ps
    assert 0.3 <= float(np.mean(ps)) <= 0.7, ps


def test_a_model_lacking_a_term_fails_the_main_chi2() -> None:
    """Reduced bib, accelerometers at degree 1 while the truth has quadratic terms, stand
    errors drawn: A2 is marked (p ~ 1e-51); A1's misfit sits at the statics, where the
    main path takes it as the data's bias instability (444 µg against the datasheet's
    5 µg) and says so in a note naming the missing term; the gyros are adequate."""
    service, truth, specs = _bib([1, 1, 1, 1, 1, 1])
    common, own = draw_stand_errors(service, 2)
    tr = dataclasses.replace(truth, stand=common, position_stand=own)
    notes: list[str] = []
    res = calibrate(service, simulated_raw(service, tr, 2), True, notes, specs, with_budget=False)
    fits = {f.channel: f for f in res.fits}
    assert not fits["A2"].adequate and fits["A2"].adequacy_p < 1e-20
    assert any(n.startswith("channel A1: the static residuals show") for n in notes), notes
    assert all(fits[g].adequate for g in ("G1", "G2", "G3")), [
        (f.channel, f.adequacy_p) for f in res.fits
    ]
