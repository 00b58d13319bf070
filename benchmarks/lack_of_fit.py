"""Study: lack of fit from replicated static positions, a term the channel model lacks.

    .venv/bin/python benchmarks/lack_of_fit.py [--runs 3]

Not part of `calibrate` (see the end of this doc for why). bib, stand errors drawn
from the accuracies, shipped truth and the same with the accelerometers' k₂ of
`benchmarks/accel_mu_bias.py`: per channel the model-adequacy χ² p the results
print and the F test below.

Static positions that hold the unit in the same attitude to gravity (the same
face or tumble step at another heading) are replicates for every input the
model could miss as a function of a: an unmodelled term (an accelerometer's k₂·u²
under a model with no a² terms) is the same at all of them, while white noise,
bias instability and the stand errors are not. The bias instability from the data
(`strapcal.analysis.uncertainty`) takes the between-position scatter whatever its
cause, so it cannot tell the two apart; the split into pure error (within groups)
and lack of fit (between the group means) can (Draper & Smith, *Applied
Regression Analysis*, §2.1). With z_i = r̄_i/σ_i the standardised mean residuals
(σ_i from noise ⊕ bias instability ⊕ stand), n_g members and mean z̄_g per group,

    F = [Σ_g n_g·z̄_g² / G] / [Σ_g Σ_i (z_i − z̄_g)² / (N − G)]  ~  F(G, N − G)

when the model holds (the fit's own shrinking of the residuals makes it
conservative). A small p says: the replicates agree with each other better than
with the model.

Why it is a study only: the common stand errors and the per-position errors of the
turns move K, and that shift's residual at the static positions is a function of the
attitude too — common to the replicates. σ_i holds its variance but not its
correlation between positions, so for bib's gyros (rate errors at the turns) F is
10–40 on clean data. A calibrated test needs the stand model's full residual
covariance between positions (or the stand errors as fitted nuisance parameters).
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.stats import f as f_dist
from strapcal.analysis.plan_design import PlanDesign, plan_design
from strapcal.analysis.stand_covariance import stand_covariance
from strapcal.service.features import parse_feature

MIN_PURE_DOF = 10  # the test needs this many replicate degrees of freedom


@dataclass(frozen=True)
class LackOfFit:
    """The test's F, its degrees of freedom (groups, pure error) and p-value."""

    F: float
    groups: int
    pure_dof: int
    p: float


def gravity_groups(design: PlanDesign, positions: Sequence[int]) -> np.ndarray:
    """A group label per plan position index in `positions`: static positions with
    the same body-frame acceleration input share one (to 1e-9 of its size); -1 for
    a position the design holds more than one row for (turning)."""
    starts = np.flatnonzero(np.r_[True, np.diff(design.position) != 0])
    ends = np.r_[starts[1:], design.position.shape[0]]
    keys: dict[tuple[float, ...], int] = {}
    out = np.full(len(positions), -1)
    for j, p in enumerate(positions):
        if ends[p] - starts[p] != 1:
            continue
        a = design.R[starts[p], 1:4]
        key = tuple(np.round(a / max(float(np.linalg.norm(a)), 1e-300), 9))
        out[j] = keys.setdefault(key, len(keys))
    return out


def lack_of_fit(z: np.ndarray, groups: np.ndarray) -> LackOfFit | None:
    """The test of the module doc on standardised mean residuals `z` with group labels
    `groups` (−1: not a replicate); None when the plan has fewer than MIN_PURE_DOF
    replicate degrees of freedom."""
    labels, counts = np.unique(groups[groups >= 0], return_counts=True)
    labels = labels[counts > 1]
    if labels.size == 0:
        return None
    keep = np.isin(groups, labels)
    zk, gk = z[keep], groups[keep]
    _, inv, n = np.unique(gk, return_inverse=True, return_counts=True)
    zbar = np.bincount(inv, weights=zk) / n
    G, N = labels.size, zk.size
    if N - G < MIN_PURE_DOF:
        return None
    pure = float(np.sum((zk - zbar[inv]) ** 2)) / (N - G)
    between = float(np.sum(n * zbar**2)) / G
    F = between / pure if pure > 0 else float("inf")
    return LackOfFit(F, G, N - G, float(f_dist.sf(F, G, N - G)))


def main() -> None:
    """Print the χ² adequacy p and the F test per channel and run (module doc)."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", type=int, default=3)
    args = ap.parse_args()
    sys.path.insert(0, str(Path(__file__).parent))
    from accel_mu_bias import with_accel_k2
    from strapcal.analysis.montecarlo.runs import draw_stand_errors, run_seeds
    from strapcal.analysis.pipeline import calibrate
    from strapcal.cli.demo import example_file
    from strapcal.fit.channels import specs_from_service
    from strapcal.service.loader import load_service_file
    from strapcal.simulate.inmemory import fixed_degree, simulated_raw
    from strapcal.simulate.truth import load_truth

    sf = load_service_file(str(example_file("bib", "service.xml")))
    truth = load_truth(str(example_file("bib", "truth.xml")), sf)
    specs = fixed_degree(specs_from_service(sf), [2, 2, 2, 1, 1, 1])
    design = plan_design(sf)
    index = {p.name: k for k, p in enumerate(sf.plan.positions)}
    for on in (False, True):
        tr0 = with_accel_k2(sf, truth, on)
        for sim, seq in run_seeds(7, args.runs):
            common, own = draw_stand_errors(sf, seq)
            tr = dataclasses.replace(tr0, stand=common, position_stand=own)
            res = calibrate(sf, simulated_raw(sf, tr, sim), True, [], specs, with_budget=False)
            for f in res.fits:
                feats = tuple(parse_feature(x) for x in f.features)
                st = stand_covariance(sf, design, feats, np.array(f.coefficients))
                k = [index[r.position] for r in f.residuals]
                n = np.array([r.samples for r in f.residuals], dtype=float)
                rbar = np.array([r.mean for r in f.residuals])
                v = f.noise_sigma**2 / n + f.bias_instability**2 + st.residual_var[k]
                lof = lack_of_fit(rbar / np.sqrt(v), gravity_groups(design, k))
                shown = (
                    "n/a"
                    if lof is None
                    else f"F {lof.F:6.2f} ({lof.groups}, {lof.pure_dof}) p {lof.p:.2g}"
                )
                print(
                    f"{'k2' if on else 'clean':5s} {f.channel}: χ² adequacy p "
                    f"{f.adequacy_p:.3f}, bias instability from data "
                    f"{f.bias_instability_data:.3g}; lack of fit {shown}",
                    flush=True,
                )


if __name__ == "__main__":
    main()
