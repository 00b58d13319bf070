"""Why the bib accelerometers' μ came out biased in the varied-truth Monte Carlo.

    .venv/bin/python benchmarks/accel_mu_bias.py [--runs 20] [--jobs 2]

The varied truth of `benchmarks/montecarlo.py` (before this study) gave every
accelerometer a quadratic scale nonlinearity k₂·u², u = e·a the acceleration along
its axis, while bib's channel model (`nonlinear="w"`) has quadratic terms in ω only:
the truth was outside the model the service file declares. Its projection on the
fitted features is a bias, δK = (XᵀWX)⁻¹XᵀW·d with d the k₂ part of each design
row's reading (eq. 18 solved for the misfit), mostly on the constant: δμ = −k₂·c.

Printed per accelerometer, three routes:

* hand: δμ ≈ −k₂·g²·⟨(e·n)²⟩, n the body-frame gravity direction of each
  position (constant within a turn about the vertical), the sample-weighted mean over
  the plan — exact only if no other feature took a share of the misfit;
* projection: the weighted least squares above on the plan design
  (`strapcal.analysis.plan_design`), numpy.linalg.lstsq, no simulator, no fit code;
* Monte Carlo: the mean error of the printed μ over `runs` simulated calibrations
  with the k₂ (stand errors drawn from the accuracies), and with k₂ = 0.
"""

from __future__ import annotations

import argparse
import dataclasses

import numpy as np
from strapcal.analysis.montecarlo.report import run_montecarlo
from strapcal.analysis.plan_design import plan_design
from strapcal.cli.demo import example_file
from strapcal.fit.channels import specs_from_service
from strapcal.model.physical import NAMES, axis_and_frame, physical_values
from strapcal.service.features import evaluate
from strapcal.service.loader import load_service_file
from strapcal.simulate.forward import true_k_row, true_reading
from strapcal.simulate.truth import Truth, load_truth

K2_REL = 1e-4  # the old varied truth's quadratic term: 1e-4 of the reading at 20 m/s²
FULL = 20.0  # m/s²


def with_accel_k2(service, truth: Truth, on: bool) -> Truth:  # type: ignore[no-untyped-def]
    """`truth` whose accelerometers carry k₂ = ±K2_REL/FULL (sign alternating by
    channel index, as the old varied truth did) or none."""
    chans = []
    for k, (c, t) in enumerate(zip(service.device.channels, truth.channels)):
        if c.kind == "accelerometer":
            t = dataclasses.replace(t, k2=(1.0 if k % 2 == 0 else -1.0) * K2_REL / FULL * on)
        chans.append(t)
    return dataclasses.replace(truth, channels=tuple(chans))


def predicted(service, truth: Truth) -> dict[str, tuple[float, float]]:  # type: ignore[no-untyped-def]
    """channel → (hand, projection) δμ in m/s² (module doc)."""
    design = plan_design(service)
    specs = {s.channel: s for s in specs_from_service(service)}
    g = service.stand.g
    w = design.weight
    out = {}
    for c, t in zip(service.device.channels, truth.channels):
        if c.kind != "accelerometer":
            continue
        spec = specs[c.id]
        feats = spec.features(spec.max_degree)
        X = evaluate(feats, design.R)
        base = dataclasses.replace(t, k2=0.0)
        d = true_reading(c.kind, t, design.R) - true_reading(c.kind, base, design.R)
        sw = np.sqrt(w)
        dK = np.linalg.lstsq(X * sw[:, None], d * sw, rcond=None)[0]
        K = true_k_row(c.kind, base, feats)
        lin = [f.name for f in feats].index  # the linear sub-row's order
        idx = [lin(n) for n in ("1", "a_x", "a_y", "a_z", "w_x", "w_y", "w_z")]
        nominal = (c.alpha_x, c.alpha_z)
        mu = NAMES[c.kind].index("mu")
        p0 = physical_values(c.kind, K[idx], nominal)[0, mu]
        p1 = physical_values(c.kind, (K + dK)[idx], nominal)[0, mu]
        e, _ = axis_and_frame(t.alpha_x, t.alpha_z)
        n = design.R[:, 1:4] / np.linalg.norm(design.R[:, 1:4], axis=1)[:, None]
        hand = -t.k2 * g**2 * float(np.sum(w * (n @ e) ** 2) / w.sum())
        out[c.id] = (hand, float(p1 - p0))
    return out


def main() -> None:
    """Print the three routes per accelerometer (module doc)."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", type=int, default=20)
    ap.add_argument("--seed", type=int, default=3)
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args()
    sf = load_service_file(str(example_file("bib", "service.xml")))
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).parent))
    from montecarlo import varied_truth

    truth = varied_truth(sf, load_truth(str(example_file("bib", "truth.xml")), sf))
    on, off = with_accel_k2(sf, truth, True), with_accel_k2(sf, truth, False)
    pred = predicted(sf, on)
    mc = {}
    for label, tr in (("k2", on), ("no k2", off)):
        rep = run_montecarlo(sf, tr, args.runs, args.seed, args.jobs)
        mc[label] = {
            r.channel: r for r in rep.rows if r.method == "regression" and r.parameter == "mu"
        }
    print(f"bib accelerometers, {args.runs} runs each, varied truth, stand errors drawn")
    print(
        "channel  k2 (1/(m/s²))  δμ hand      δμ projection  MC mean (k2)   bias/σ  "
        "MC (no k2) bias/σ"
    )
    for c, t in zip(sf.device.channels, on.channels):
        if c.id not in pred:
            continue
        a, b = mc["k2"][c.id], mc["no k2"][c.id]
        s = a.predicted / np.sqrt(args.runs)
        print(
            f"{c.id:8s} {t.k2:+.2e}      {pred[c.id][0]:+.3e}  {pred[c.id][1]:+.3e}     "
            f"{a.mean_error:+.3e}±{s:.1e} {a.bias_ratio:+.2f}   {b.mean_error:+.3e} "
            f"{b.bias_ratio:+.2f}"
        )


if __name__ == "__main__":
    main()
