"""What a Monte Carlo seed's own stand-error draws let its spread/σ be.

    .venv/bin/python benchmarks/draw_conditioned.py [--example bdus-d] [--runs 80]
        [--seed 1] [--shipped]

Every run of `benchmarks/montecarlo*.py` draws the stand's common offsets from the
same seed sequence (`strapcal.analysis.montecarlo.runs.draw_stand_errors`), and one
common offset (e.g. ψ_O on a rate table) moves the same parameter of *every* channel
and both methods. Where such an offset dominates a parameter's σ, that parameter's
spread over the runs is, channel after channel, the sample standard deviation of
the same R normals — one χ² draw, not one per channel.

A parameter's error from the common offsets is linear in them (checked here
against the pipeline): e_r = Σ_s Δp_s·z_{r,s}, Δp_s the change of the estimate
when offset s alone is set to its 1σ common part √f_c·δs (one noise-free simulated
calibration per offset, not linearised), z_{r,s} run r's drawn normal. Printed per
parameter: the common offsets' share of the printed variance (one noisy run's
printed σ, its C_common), the realised spread of e over these runs against its
expected √ΣΔp_s², and the spread/σ these draws make the expectation,
√(1 − share + share·ρ²), if every other part is exact and its own draws are many
(the per-position offsets: 8 × positions normals; the noise: per sample).
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

import numpy as np
from strapcal.analysis.montecarlo.report import relative_errors, true_values
from strapcal.analysis.montecarlo.runs import draw_stand_errors, make_context, run_seeds
from strapcal.analysis.plan_design import plan_design
from strapcal.analysis.stand_covariance import stand_covariance
from strapcal.analysis.uncertainty import combine
from strapcal.cli.demo import example_file
from strapcal.fit.assemble import physical_parameters
from strapcal.fit.channels import fit_channels, uses_temperature
from strapcal.fit.collect import collect
from strapcal.fit.tick_steps import with_tick_steps
from strapcal.model.kinematics import StandErrors
from strapcal.model.physical import NAMES
from strapcal.results import STAND_PARAMETERS
from strapcal.service.features import parse_feature
from strapcal.service.loader import load_service_file
from strapcal.service.stand_model import variance_split
from strapcal.simulate.inmemory import simulated_raw
from strapcal.simulate.truth import load_truth

sys.path.insert(0, str(Path(__file__).parent))
from bias_sandwich import exact_over_model  # noqa: E402
from montecarlo import varied_truth  # noqa: E402


def calibrated(ctx, truth, stand, noise):  # type: ignore[no-untyped-def]
    """channel → (physical errors (P,) NAMES order, β relative), the fits and data."""
    sf = ctx.service
    t = dataclasses.replace(truth, stand=stand, position_stand={})
    raw = simulated_raw(sf, t, 1, noise=noise, quantise=noise)
    data = collect(sf, raw, list(ctx.specs), quiet=True)
    specs = with_tick_steps(list(ctx.specs), data)
    static = [p.name for p in sf.plan.positions if p.kind == "static"]
    fits = fit_channels(data.accumulator, specs, 0, sf.path, static)
    if noise:
        fits, _ = combine(sf, data, fits, specs)
    truths = dict(zip((c.id for c in sf.device.channels), truth.channels))
    out = {}
    for fit in fits:
        if fit.kind not in NAMES:
            continue
        ch = sf.device.channel(fit.channel)
        got = {p.name: p.value for p in physical_parameters(ch, fit)}
        v = np.array([got[n] for n in NAMES[fit.kind]])
        tv = true_values(fit.kind, truths[fit.channel], (ch.alpha_x, ch.alpha_z))
        out[fit.channel] = relative_errors(fit.kind, v, tv)
    return out, fits, data


def sigmas(sf, fit, C):  # type: ignore[no-untyped-def]
    """(P,) 1σ of covariance C of `fit`'s row, NAMES order, β relative."""
    ch = sf.device.channel(fit.channel)
    got = {
        p.name: (p.value, p.sigma)
        for p in physical_parameters(ch, dataclasses.replace(fit, covariance=C))
    }
    v = np.array([got[n][0] for n in NAMES[fit.kind]])
    s = np.array([got[n][1] for n in NAMES[fit.kind]])
    b = NAMES[fit.kind].index("beta")
    s[b] /= abs(v[b])
    return s


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--example", default="bdus-d")
    ap.add_argument("--runs", type=int, default=80)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--shipped", action="store_true")
    args = ap.parse_args()
    path = Path(args.example)
    folder = path if path.is_dir() else None
    sf = load_service_file(
        str(folder / "service.xml" if folder else example_file(args.example, "service.xml"))
    )
    truth = load_truth(
        str(folder / "truth.xml" if folder else example_file(args.example, "truth.xml")), sf
    )
    if not args.shipped:
        truth = varied_truth(sf, truth)
    ctx, _ = make_context(sf, truth)
    acc, model = sf.stand.accuracy, sf.stand.error_model
    base, _, _ = calibrated(ctx, truth, StandErrors(), False)
    names = [n for n in STAND_PARAMETERS if getattr(acc, n) and variance_split(model, n)[0]]
    dp = {}  # offset → channel → (P,) change per 1σ common part
    for n in names:
        d = float(getattr(acc, n)) * np.sqrt(variance_split(model, n)[0])
        got, _, _ = calibrated(ctx, truth, StandErrors(**{n: d}), False)
        dp[n] = {c: got[c] - base[c] for c in got}
    # z: the common row of every run's draw, exactly as the Monte Carlo draws it
    z = []
    for _, seq in run_seeds(args.seed, args.runs):
        common, _ = draw_stand_errors(sf, seq)
        z.append(
            [
                getattr(common, n) / (getattr(acc, n) * np.sqrt(variance_split(model, n)[0]))
                for n in names
            ]
        )
    Z = np.array(z)
    # one noisy run's printed σ and its common part
    _, fits, data = calibrated(ctx, truth, StandErrors(), True)
    design = plan_design(
        sf, with_temperature=uses_temperature(sf), temperatures=data.mean_temperature
    )
    sd = Z.std(axis=0, ddof=1)
    print(
        f"== {args.example}: seed {args.seed}, {args.runs} runs, "
        f"{'shipped' if args.shipped else 'varied'} truth, stand model {model}"
    )
    print(
        "sample sd of each common offset's normals: "
        + " ".join(f"{n} {v:.3f}" for n, v in zip(names, sd))
    )
    ratio_b = exact_over_model(sf, truth, ctx.specs)
    print(
        f"{'ch':4} {'param':9} {'share':>6} {'realised/expected':>18} "
        f"{'expected spread/σ':>18} {'bias share':>10} {'r_bias':>7} {'with bias':>9}"
    )
    for fit in fits:
        if fit.kind not in NAMES:
            continue
        feats = tuple(parse_feature(f) for f in fit.features)
        st = stand_covariance(sf, design, feats, fit.coefficients)
        total, common = sigmas(sf, fit, fit.covariance), sigmas(sf, fit, st.common)
        bias = sigmas(sf, fit, fit.correlated_covariance)
        D = np.array([dp[n][fit.channel] for n in names])  # (S, P)
        e = Z @ D
        for j, name in enumerate(NAMES[fit.kind]):
            expected = float(np.sqrt(np.sum(D[:, j] ** 2)))
            rho = float(np.std(e[:, j], ddof=1) / expected) if expected else float("nan")
            share = (common[j] / total[j]) ** 2
            cond = np.sqrt(1 - share + share * rho**2)
            sb = (bias[j] / total[j]) ** 2
            r = ratio_b[fit.channel][j]
            both = np.sqrt(max(1 - share - sb, 0.0) + share * rho**2 + sb * r**2)
            print(
                f"{fit.channel:4} {name:9} {share:6.3f} {rho:18.3f} {cond:18.3f} "
                f"{sb:10.3f} {r:7.3f} {both:9.3f}"
            )


if __name__ == "__main__":
    main()
