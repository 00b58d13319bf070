"""The exact covariance of the regression under the simulator's Gauss–Markov bias,
against the σ's position-constant model (no Monte Carlo sampling in it).

    .venv/bin/python benchmarks/bias_sandwich.py [--example bdus-d] [--shipped]
        [--tau 100]

The simulator (strapcal.simulate.files.physical_noise) draws each channel's bias
instability as a stationary AR(1) b_i = φ·b_{i−1} + drive, φ = exp(−Δt/τ_c), started
anew in each position: Cov(b_i, b_j) = B²·φ^|i−j| within a position, 0 between them.
The fit is least squares on the samples, δK = (XᵀX)⁻¹Xᵀb, so its exact covariance is

    C_exact = B²·(XᵀX)⁻¹·(Σ_p X_pᵀ Φ_p X_p)·(XᵀX)⁻¹,   Φ_p[i, j] = φ^|i−j|.

The σ models it (strapcal.fit.bias_process.position_bias_covariance) as an offset
constant within each position: X_pᵀΦ_pX_p → w_p·s_p s_pᵀ, s_p = X_pᵀ1 (the sum of the
position's regressors), w_p = 1 with no correlation time stated, w_p = φ(T_p/τ_c)
with it stated. Both are exact when the regressors are constant within a position
(a static) and differ where they vary (a turn: the specific force rotates under the
unit, so the rotating components' s_p ≈ 0 over one revolution while a bias that
drifts within the turn still projects on them).

Here X is rebuilt from the very input vectors the pipeline accumulates (recorded
from `Accumulator.add` on one noise-free simulated run; the features are the
monomials the fit uses), not from the accumulator's sums; the position-constant
model computed from this X is checked against the code's own `correlated_covariance`.
Printed per parameter: σ_exact / σ_model (unstated and stated τ_c) — the spread/σ a
Monte Carlo of the bias source with the truth's B put in must converge to.
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from collections import defaultdict
from pathlib import Path

import numpy as np
from strapcal.analysis.montecarlo.runs import make_context
from strapcal.cli.demo import example_file
from strapcal.fit import accumulate as A
from strapcal.fit.assemble import physical_parameters
from strapcal.fit.bias_process import mean_share
from strapcal.fit.channels import fit_channels
from strapcal.fit.collect import collect
from strapcal.fit.tick_steps import with_tick_steps
from strapcal.model.kinematics import StandErrors
from strapcal.model.physical import NAMES
from strapcal.service.features import parse_feature
from strapcal.service.loader import load_service_file
from strapcal.simulate.inmemory import simulated_raw
from strapcal.simulate.truth import load_truth

sys.path.insert(0, str(Path(__file__).parent))
from montecarlo import varied_truth  # noqa: E402


def recorded_inputs(sf, truth, specs):  # type: ignore[no-untyped-def]
    """One noise-free run's fits and the input vectors R (n, 7|8) of every position,
    as the pipeline handed them to the accumulator."""
    seen: dict[str, list[np.ndarray]] = defaultdict(list)
    original = A.Accumulator.add

    def spy(self, position, R, N):  # type: ignore[no-untyped-def]
        seen[position].append(np.array(R, dtype=float))
        return original(self, position, R, N)

    A.Accumulator.add = spy  # type: ignore[method-assign]
    try:
        t = dataclasses.replace(truth, stand=StandErrors(), position_stand={})
        raw = simulated_raw(sf, t, 1, noise=False, quantise=False)
        data = collect(sf, raw, list(specs), quiet=True)
    finally:
        A.Accumulator.add = original  # type: ignore[method-assign]
    specs = with_tick_steps(list(specs), data)
    static = [p.name for p in sf.plan.positions if p.kind == "static"]
    fits = fit_channels(data.accumulator, specs, 0, sf.path, static)
    return fits, {p: np.vstack(r) for p, r in seen.items()}, data


def design(R: np.ndarray, features) -> np.ndarray:  # type: ignore[no-untyped-def]
    """(n, F) monomials of the inputs R[:, 1:] (SI) for `features`."""
    x = R[:, 1:]
    return np.column_stack(
        [
            np.prod([x[:, k] ** e for k, e in enumerate(f.exponents) if e], axis=0)
            if any(f.exponents)
            else np.ones(len(R))
            for f in features
        ]
    )


def ar1_middle(X: np.ndarray, phi: float) -> np.ndarray:
    """Xᵀ Φ X with Φ[i, j] = φ^|i−j|, in O(n·F): with y_i = φ·y_{i−1} + x_i (so
    y_i = Σ_{j≤i} φ^{i−j} x_j), Σ_ij φ^|i−j| x_i x_jᵀ = Σ_i (x_i y_iᵀ + y_i x_iᵀ) − XᵀX
    (tests/test_bdus_d_sigma_mechanisms.py checks the dense form on bdus-d)."""
    from scipy.signal import lfilter

    Y = lfilter([1.0], [1.0, -phi], X, axis=0)
    XY = X.T @ Y
    return XY + XY.T - X.T @ X


def exact_over_model(sf, truth, specs) -> dict[str, np.ndarray]:  # type: ignore[no-untyped-def]
    """channel → (P,) σ_exact / σ_model of the bias part, NAMES order, the σ's model
    as the service file states it (position-constant, or φ-weighted with its τ_c);
    the truth's B and τ_c."""
    fits, inputs, data = recorded_inputs(sf, truth, specs)
    fs = sf.interface.sample_rate
    ids = [c.id for c in sf.device.channels]
    out = {}
    for fit in fits:
        if fit.kind not in NAMES:
            continue
        ch = sf.device.channel(fit.channel)
        n_t = truth.noise[ids.index(fit.channel)]
        phi = float(np.exp(-1.0 / (n_t.correlation_time * fs)))
        feats = [parse_feature(f) for f in fit.features]
        XtX = np.zeros((len(feats),) * 2)
        exact, model = np.zeros_like(XtX), np.zeros_like(XtX)
        for p in data.accumulator.positions:
            X = design(inputs[p], feats)
            XtX += X.T @ X
            s = X.sum(axis=0)
            exact += ar1_middle(X, phi)
            w = float(mean_share(len(X) / (ch.bias_correlation_time * fs)))
            model += w * np.outer(s, s)
        inv = np.linalg.inv(XtX)
        sig = []
        for M in (exact, model):
            C = inv @ M @ inv
            got = {
                q.name: q.sigma
                for q in physical_parameters(ch, dataclasses.replace(fit, covariance=C))
            }
            sig.append(np.array([got[n] for n in NAMES[fit.kind]]))
        out[fit.channel] = sig[0] / sig[1]
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--example", default="bdus-d")
    ap.add_argument("--shipped", action="store_true")
    ap.add_argument("--tau", type=float, default=None, help="τ_c, s (default: the truth's)")
    args = ap.parse_args()
    sf = load_service_file(str(example_file(args.example, "service.xml")))
    truth = load_truth(str(example_file(args.example, "truth.xml")), sf)
    if not args.shipped:
        truth = varied_truth(sf, truth)
    ctx, _ = make_context(sf, truth)
    fits, inputs, data = recorded_inputs(sf, truth, ctx.specs)
    fs = sf.interface.sample_rate
    ids = [c.id for c in sf.device.channels]
    print(
        f"== {args.example} ({'shipped' if args.shipped else 'varied'} truth): "
        "σ_exact / σ_model of the bias instability part, B = the truth's"
    )
    print(f"{'ch':4} {'param':9} {'exact':>10} {'unstated':>9} {'stated':>9} {'check':>8}")
    for fit in fits:
        if fit.kind not in NAMES:
            continue
        ch = sf.device.channel(fit.channel)
        n_t = truth.noise[ids.index(fit.channel)]
        tau = args.tau if args.tau is not None else n_t.correlation_time
        B = n_t.bias_instability / abs(ch.scale)  # reading units
        phi = float(np.exp(-1.0 / (tau * fs)))
        feats = [parse_feature(f) for f in fit.features]
        XtX = np.zeros((len(feats),) * 2)
        exact, const, stated = (np.zeros_like(XtX) for _ in range(3))
        for p in data.accumulator.positions:
            X = design(inputs[p], feats)
            XtX += X.T @ X
            s = X.sum(axis=0)
            exact += ar1_middle(X, phi)
            const += np.outer(s, s)
            stated += float(mean_share(len(X) / (tau * fs))) * np.outer(s, s)
        inv = np.linalg.inv(XtX)
        covs = {
            k: B**2 * inv @ M @ inv
            for k, M in (("exact", exact), ("unstated", const), ("stated", stated))
        }
        # the code's own position-constant part at the truth's B (its σ_b = the fit's)
        code = (
            fit.correlated_covariance * (B / fit.position_bias) ** 2 if fit.position_bias else None
        )
        sig = {}
        for k, C in list(covs.items()) + ([("code", code)] if code is not None else []):
            got = {
                q.name: q.sigma
                for q in physical_parameters(ch, dataclasses.replace(fit, covariance=C))
            }
            sig[k] = np.array([got[n] for n in NAMES[fit.kind]])
        for j, name in enumerate(NAMES[fit.kind]):
            chk = sig["unstated"][j] / sig["code"][j] if "code" in sig else float("nan")
            print(
                f"{fit.channel:4} {name:9} {sig['exact'][j]:10.3e} "
                f"{sig['exact'][j] / sig['unstated'][j]:9.3f} "
                f"{sig['exact'][j] / sig['stated'][j]:9.5f} {chk:8.4f}"
            )


if __name__ == "__main__":
    main()
