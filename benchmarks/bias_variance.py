"""How much the data's bias-instability estimate varies from run to run, exactly.

    .venv/bin/python benchmarks/bias_variance.py [--example bib] [--degree 2]
        [--kinds gyro accelerometer]

The estimate is a quadratic form of the static mean residuals r (strapcal.analysis
.uncertainty): s² = (rᵀ·M·r − tr(M·E))/tr(M·B), M = I over the statics (the estimate
before the projection) or the projection onto the complement of a span of patterns
(strapcal.analysis.bias_projection). With r ~ N(0, C) (Gaussian sources, the plan's
design X of strapcal.analysis.plan_design), E[rᵀMr] = tr(M·C) and
Var(rᵀMr) = 2·tr((M·C)²), so the relative sd of s² follows from C alone, no
sampling. C is split into its sources, on benchmarks/montecarlo.py's varied truth:

* `bias`: σ_b²·(I − H)(I − H)ᵀ, offsets constant within each position (H the fit's
  position-level hat matrix, strapcal.analysis.bias_moments);
* `white`: σ_w²·(N⁻¹ − X̄(XᵀX)⁻¹X̄ᵀ), σ_w the per-sample white noise;
* `common`: the stand's common offsets, Σ_s r_s r_sᵀ (one draw per run: r_s the
  residual pattern a 1σ offset leaves, strapcal.analysis.stand_covariance);
* `own`: the per-placement stand errors' covariance of r.

The spans compared: none (the plain sum of squares, before), the common offsets'
patterns, the statics' mean features (every pattern a shift of the row leaves),
both, and the projection the estimator chooses (`StaticModel.projection`, at the
datasheet's σ_b; quantisation left out here).

Printed per channel: sd(s²)/σ_b² with the bias alone and with each other source
added, for each M; the largest eigenvalues of the stand part over the statics (a
few large ones are a few-degree-of-freedom χ² term), and E[s²]/σ_b² (1 by
construction; a check of the algebra).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
from strapcal.analysis.bias_projection import model_from_means
from strapcal.analysis.plan_design import plan_design, position_sums
from strapcal.analysis.spans import complement
from strapcal.analysis.stand_covariance import stand_covariance
from strapcal.cli.demo import example_file
from strapcal.fit.channels import specs_from_service
from strapcal.service.loader import load_service_file
from strapcal.simulate.forward import true_k_row
from strapcal.simulate.truth import load_truth

sys.path.insert(0, str(Path(__file__).parent))
from montecarlo import varied_truth  # noqa: E402


def _sd(M: np.ndarray, C: np.ndarray) -> float:
    MC = M @ C
    return float(np.sqrt(2.0 * np.trace(MC @ MC)))


def main() -> None:
    """Print the exact spread of the estimate per channel (module doc)."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--example", default="bib")
    ap.add_argument("--degree", type=int, default=2)
    ap.add_argument("--kinds", nargs="+", default=["gyro"])
    args = ap.parse_args()
    sf = load_service_file(str(example_file(args.example, "service.xml")))
    truth = varied_truth(sf, load_truth(str(example_file(args.example, "truth.xml")), sf))
    design = plan_design(sf)
    fs = sf.interface.sample_rate
    static = np.array([p.kind == "static" for p in sf.plan.positions])
    print(f"== {args.example}, degree {args.degree}, statics {static.sum()} of {static.size}")
    chans = zip(sf.device.channels, truth.channels, specs_from_service(sf), truth.noise)
    for ch, t, spec, noise in chans:
        if ch.kind not in args.kinds:
            continue
        feats = spec.features(args.degree)
        K = true_k_row(ch.kind, t, feats)
        ps = position_sums(design, feats, "")
        st = stand_covariance(sf, design, feats, K)
        xbar, n, inv = ps.xbar, ps.counts, ps.inv
        H = xbar @ inv @ (xbar * n[:, None]).T
        IH = np.eye(len(n)) - H
        sb = noise.bias_instability / abs(ch.scale)
        sw = noise.white * np.sqrt(fs) / abs(ch.scale)
        S = np.ix_(static, static)
        parts = {
            "bias": sb**2 * (IH @ IH.T)[S],
            "white": sw**2 * (np.diag(1.0 / n) - xbar @ inv @ xbar.T)[S],
            "common": (st.common_patterns.T @ st.common_patterns)[S],
            "own": st.own_residual[S],
        }
        unit = parts["bias"] / sb**2
        spans = {
            "none (old)": np.zeros((static.sum(), 0)),
            "common patterns": st.common_patterns[:, static].T,
            "static features": xbar[static],
            "both": np.hstack([st.common_patterns[:, static].T, xbar[static]]),
            "chosen (new)": None,
        }
        stand = parts["common"] + parts["own"]
        ev = np.sort(np.linalg.eigvalsh(stand))[::-1]
        print(
            f"{ch.id} ({ch.kind}, F {len(feats)}): σ_b {sb:.3e}, σ_w {sw:.3e} ru; "
            f"tr stand/tr bias {np.trace(stand) / np.trace(parts['bias']):.3f}; "
            f"stand eigenvalues / σ_b²: {np.array2string(ev[:6] / sb**2, precision=3)}"
        )
        model = model_from_means(
            xbar,
            n,
            np.flatnonzero(static),
            inv,
            (sw, n[static]),
            0.0,
            (st.common_patterns[:, static], st.own_residual[S]),
        )
        chosen = model.projection(np.ones(static.sum(), dtype=bool), spec.position_bias)
        for label, span in spans.items():
            M = chosen if span is None else complement(span)
            den = float(np.trace(M @ unit))
            total = sum(parts.values())
            row = [f"bias {_sd(M, parts['bias']) / (sb**2 * den):.3f}"]
            for extra in ("white", "own", "common"):
                sd = _sd(M, parts["bias"] + parts[extra]) / (sb**2 * den)
                row.append(f"+{extra} {sd:.3f}")
            row.append(f"all {_sd(M, total) / (sb**2 * den):.3f}")
            dof = int(round(np.trace(M)))
            print(
                f"   M ⊥ {label:16} (dof {dof:3d}, tr MB/σ_b² {den:7.2f}): sd(s²)/σ_b² "
                + ", ".join(row)
            )


if __name__ == "__main__":
    main()
