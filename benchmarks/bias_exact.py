"""The bias-instability part of the regression's σ, exactly, without sampling.

    .venv/bin/python benchmarks/bias_exact.py [--example bdus-d] [--degree 3]

The truth's bias instability (benchmarks/montecarlo.py's varied truth: 10× the
datasheet) is a first-order Gauss–Markov process with correlation time τ that the
simulator starts afresh at each position (strapcal.simulate.files). Its covariance
within a position is σ²·exp(−|t − t'|/τ), zero between positions. On the plan's
design X (strapcal.analysis.plan_design) with A = (XᵀWX)⁻¹XᵀW this prints, per gyro:

* the expectation of the data's estimate of σ_b² (σ = 1), E[Σ_s r̄_s²]/D, with the
  old count D = P_s·(1 − F/P) and with D = Σ_s c_s (strapcal.analysis.bias_moments);
  and of the estimate the results use now, E[r̄ᵀMr̄]/tr(M·U) with M the projection
  off the stand's patterns the estimator chooses (strapcal.analysis.bias_projection,
  built from the plan, the truth's white noise and the stand model), under the
  Gauss–Markov process's full covariance of the static mean residuals;
* per physical parameter (μ, β, δ1, δ2, τ, ρ, ε) the true σ of the Gauss–Markov
  process, √(J·A·Σ·Aᵀ·Jᵀ), over the σ of the model the results use (offsets
  constant within each position, σ_b = σ: A·B·Aᵀ), and over that model with the
  expected estimate of σ_b² in place (the old count and the new one).

A ratio below 1 is a σ too large. No Monte Carlo: these are the expectations.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
from strapcal.analysis.bias_projection import model_from_means
from strapcal.analysis.plan_design import design_times, plan_design, position_sums
from strapcal.analysis.regression_errors import physical_jacobian
from strapcal.analysis.stand_covariance import stand_covariance
from strapcal.cli.demo import example_file
from strapcal.fit.channels import quantisation_offset, specs_from_service
from strapcal.results import CANONICAL_FEATURES
from strapcal.service.loader import load_service_file
from strapcal.simulate.forward import true_k_row
from strapcal.simulate.truth import load_truth

sys.path.insert(0, str(Path(__file__).parent))
from montecarlo import varied_truth  # noqa: E402


def _mean_variance(length: float, tau: float) -> float:
    """Var of a Gauss–Markov process's mean over `length` s, per unit σ²."""
    x = length / tau
    return 2.0 * (x - 1.0 + np.exp(-x)) / x**2


def _projected(sf, design, ps, feats, K, spec, noise, ch):  # type: ignore[no-untyped-def]
    """(M, U) over the statics: the estimator's projection (at the datasheet's σ_b)
    and a position-constant offset's share (strapcal.analysis.bias_projection)."""
    static = np.array([p.kind == "static" for p in sf.plan.positions])
    st = stand_covariance(sf, design, feats, K)
    sw = noise.white * np.sqrt(sf.interface.sample_rate) / abs(ch.scale)
    S = np.ix_(static, static)
    model = model_from_means(
        ps.xbar,
        ps.counts,
        np.flatnonzero(static),
        ps.inv,
        (sw, ps.counts[static]),
        quantisation_offset(spec.resolution, sw),
        (st.common_patterns[:, static], st.own_residual[S]),
    )
    return model.projection(np.ones(static.sum(), dtype=bool), spec.position_bias), model.unit


def main() -> None:
    """Print the expectations of the module doc per gyro channel."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--example", default="bdus-d")
    ap.add_argument("--degree", type=int, default=3)
    args = ap.parse_args()
    sf = load_service_file(str(example_file(args.example, "service.xml")))
    truth = varied_truth(sf, load_truth(str(example_file(args.example, "truth.xml")), sf))
    design = plan_design(sf)
    fs = sf.interface.sample_rate
    times = np.concatenate([design_times(p, fs)[0] for p in sf.plan.positions])
    print(f"== {args.example}, degree {args.degree}")
    chans = zip(sf.device.channels, truth.channels, specs_from_service(sf), truth.noise)
    for ch, t, spec, noise in chans:
        if ch.kind != "gyro":
            continue
        feats = spec.features(args.degree)
        ps = position_sums(design, feats, "")
        X, w, inv, starts = ps.X, ps.w, ps.inv, ps.starts
        A = inv @ (X * w[:, None]).T
        F, P, tau = len(feats), len(starts), noise.correlation_time
        true, model = np.zeros((F, F)), np.zeros((F, F))
        ends = [*starts[1:], X.shape[0]]
        statics = []
        for k, (a, b) in enumerate(zip(starts, ends)):
            Ap = A[:, a:b]
            p = sf.plan.positions[k]
            if p.kind == "static":  # one design row: the position's mean
                g = _mean_variance(p.duration, tau)
                true += g * np.outer(Ap[:, 0], Ap[:, 0])
                statics.append((k, g))
            else:
                tt = times[a:b]
                true += Ap @ np.exp(-np.abs(tt[:, None] - tt[None, :]) / tau) @ Ap.T
            model += np.outer(Ap.sum(axis=1), Ap.sum(axis=1))
        num = c_sum = 0.0
        for k, g in statics:  # E[r̄_s²] = Var b_s − 2 Cov(b_s, x_sᵀK̂) + x_sᵀ Cov K̂ x_s
            x = X[starts[k]]
            h = w[starts[k]] * x @ inv @ x
            num += g - 2.0 * g * h + x @ true @ x
            c_sum += 1.0 - 2.0 * h + x @ model @ x
        old = num / (len(statics) * (1.0 - F / P))
        new = num / c_sum
        proj = _projected(sf, design, ps, feats, true_k_row(ch.kind, t, feats), spec, noise, ch)
        xs = np.array([X[starts[k]] for k, _ in statics])  # (S, F)
        gs = np.array([g for _, g in statics])
        ws = np.array([w[starts[k]] for k, _ in statics])
        cross = (gs * ws)[:, None] * (xs @ inv @ xs.T)  # Cov(b_s, x_s'ᵀK̂), [s, s']
        C = np.diag(gs) - cross - cross.T + xs @ true @ xs.T  # Cov(r̄_s, r̄_s')
        M, U = proj
        projected = float(np.sum(M * C)) / float(np.sum(M * U))
        K = true_k_row("gyro", t, feats)
        lin = [[f.name for f in feats].index(n) for n in CANONICAL_FEATURES]
        _, J = physical_jacobian("gyro", K[lin], (ch.alpha_x, ch.alpha_z))

        def sig(C: np.ndarray) -> np.ndarray:
            return np.sqrt(np.diag(J @ C[np.ix_(lin, lin)] @ J.T))  # noqa: B023

        ratio = sig(true) / sig(model)
        print(
            f"{ch.id}: F {F}, P {P}, statics {len(statics)}; E[σ_b² estimate]/σ² old "
            f"{old:.3f}, Σc {new:.3f} (Σc / old count {c_sum / (len(statics) * (1 - F / P)):.3f}), "
            f"projected {projected:.3f} (M of rank {round(float(np.trace(M)))})"
        )
        print(f"   true σ / model σ (σ_b = σ):      {np.array2string(ratio, precision=3)}")
        for label, est in (("old", old), ("Σc", new), ("projected", projected)):
            shown = np.array2string(ratio / np.sqrt(est), precision=3)
            print(f"   true σ / printed, {label} estimate:  {shown}")


if __name__ == "__main__":
    main()
