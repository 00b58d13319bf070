"""False outlier flags, the adequacy χ² and the predicted residual σ in the joint fit of
K and the stand offsets (strapcal.analysis.nuisance_checks), on clean data with stand
errors drawn from the accuracies.

    .venv/bin/python benchmarks/joint_flags.py [--runs 40] [--seed 21]
        [--examples bib bdus-d bdus-v] [--variant shipped] [--reduced]
        [--degrees 2 2 2 1 1 1] [--jobs 1]

Each run: the example's truth (`--variant`, benchmarks/clean_cases.py), stand errors
drawn from the accuracies under the service file's stand-error model, every stand
offset the plan lets it estimate asked for (<accuracy estimate="psi-i psi-m psi-o chi
rate">), simulated and calibrated by the real pipeline. Per example it prints

* flags: the flagged positions × channels of the joint path (goal ≤ 1 %, issue 11),
  beside those the main path's rule gave the same data (what the results file showed
  before: flags from the per-channel residuals);
* adequacy: the joint χ²'s p over channel × runs — the share below 1e-3, 1e-2, 0.05,
  its mean (0.5 for a uniform), the KS p against uniform — beside the main path's;
* σ check: z = r_p/σ_p of every joint mean residual (σ_p = √V_pp, the run's own), its
  mean square over the runs per position × channel (1 where V is right), summarised
  over the positions: the median and the 5–95 % range, against the χ²_n/n band of n
  runs; and the mean square over everything (its χ² band: ± 3√(2/N_eff), quoted).
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

import numpy as np
import strapcal.analysis.nuisance as NU
import strapcal.analysis.pipeline as PL
from strapcal.analysis.montecarlo.runs import draw_stand_errors, run_seeds
from strapcal.analysis.pipeline import calibrate
from strapcal.cli.demo import EXAMPLES
from strapcal.errors import StrapcalError
from strapcal.service.stand_model import ESTIMABLE
from strapcal.simulate.inmemory import simulated_raw

sys.path.insert(0, str(Path(__file__).resolve().parent))
from clean_cases import case, label, rate_text, vary  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

GOAL = 0.01
_SEEN: dict[str, list] = {"z": [], "main": []}


def _recording_rows(service, design, fit, mean, sigma):  # type: ignore[no-untyped-def]
    """nuisance_checks.joint_rows as the joint path calls it, keeping z = r/σ."""
    _SEEN["z"].append((fit.channel, mean / sigma))
    return _joint_rows(service, design, fit, mean, sigma)


def _recording_combine(*args, **kwargs):  # type: ignore[no-untyped-def]
    """uncertainty.combine as the pipeline calls it, keeping the main path's flags and χ²."""
    fits, found = _combine(*args, **kwargs)
    _SEEN["main"].append(
        {
            f.channel: (len(f.flagged), found[f.channel].adequacy[2])
            for f in fits
            if f.channel in found
        }
    )
    return fits, found


_joint_rows = NU.joint_rows
NU.joint_rows = _recording_rows  # type: ignore[assignment]
_combine = PL.combine
PL.combine = _recording_combine  # type: ignore[assignment]


def one_run(args):  # type: ignore[no-untyped-def]
    """(joint flags, main flags, total, joint p, main p, z per channel) of one run."""
    sf, truth, sim, seq, specs = args
    common, own = draw_stand_errors(sf, seq)
    tr = dataclasses.replace(truth, stand=common, position_stand=own)
    _SEEN["z"].clear()
    _SEEN["main"].clear()
    try:
        res = calibrate(sf, simulated_raw(sf, tr, sim), True, [], specs, with_budget=False)
    except StrapcalError as exc:
        return None, str(exc)
    main = _SEEN["main"][0]
    fits = [f for f in res.fits if f.channel in main]
    return (
        sum(len(f.flagged_positions) for f in fits),
        sum(main[f.channel][0] for f in fits),
        sum(len(f.residuals) for f in fits),
        [f.adequacy_p for f in fits],
        [main[f.channel][1] for f in fits],
        {c: z for c, z in _SEEN["z"]},
        [(f.channel, f.degree) for f in fits],
    ), ""


def _p_line(name: str, ps: np.ndarray) -> str:
    from scipy.stats import kstest

    shares = " ".join(f"<{a:g}: {int(np.sum(ps < a))}" for a in (1e-3, 1e-2, 0.05))
    ks = float(kstest(ps, "uniform").pvalue)
    return (
        f"  {name} χ² p over {len(ps)} channel-runs: {shares}; mean {ps.mean():.3f}; KS p {ks:.3g}"
    )


def main() -> None:
    """Run the cases (module doc)."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", type=int, default=40)
    ap.add_argument("--seed", type=int, default=21)
    ap.add_argument("--examples", nargs="+", default=list(EXAMPLES))
    ap.add_argument("--variant", default="shipped")
    ap.add_argument("--reduced", action="store_true", help="the reduced bib-style plan")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--degrees", type=int, nargs="+", help="fixed degree per channel")
    args = ap.parse_args()
    for name in args.examples:
        sf, truth = case(name)
        if args.reduced:
            from test_truth_recovery import reduced

            sf = reduced(sf)
        stand = dataclasses.replace(sf.stand, estimate=tuple(ESTIMABLE))
        sf = dataclasses.replace(sf, stand=stand)
        truth = vary(sf, truth, args.variant)
        specs = None
        if args.degrees:
            from strapcal.fit.channels import specs_from_service
            from strapcal.simulate.inmemory import fixed_degree

            specs = fixed_degree(specs_from_service(sf), args.degrees)
        runs = run_seeds(args.seed, args.runs)
        todo = [(sf, truth, sim, seq, specs) for sim, seq in runs]
        if args.jobs > 1:
            from concurrent.futures import ProcessPoolExecutor

            with ProcessPoolExecutor(args.jobs) as pool:
                done = list(pool.map(one_run, todo))
        else:
            done = [one_run(t) for t in todo]
        ok = [d for d, _ in done if d is not None]
        for d, why in done:
            if d is None:
                print(f"{label(name)}: clean run refused: {why}", flush=True)
        total = sum(d[2] for d in ok)
        print(
            f"{label(name)}{' (reduced)' if args.reduced else ''} ({args.variant} truth, "
            f"{len(ok)} runs, seed {args.seed}): flagged, joint path "
            f"{rate_text(sum(d[0] for d in ok), total, GOAL)}; main path's rule on the same "
            f"data {rate_text(sum(d[1] for d in ok), total, GOAL)}",
            flush=True,
        )
        print(_p_line("joint", np.array([p for d in ok for p in d[3]])), flush=True)
        print(_p_line("main path's", np.array([p for d in ok for p in d[4]])), flush=True)
        low = {}  # channel → (joint p < 1e-3, main p < 1e-3, degrees seen)
        for d in ok:
            for (c, deg), pj, pm in zip(d[6], d[3], d[4]):
                j, m, degs = low.get(c, (0, 0, {}))
                degs[deg] = degs.get(deg, 0) + 1
                low[c] = (j + (pj < 1e-3), m + (pm < 1e-3), degs)
        print(
            "  p < 1e-3 by channel (joint, main; degrees chosen: runs): "
            + "; ".join(f"{c} {j}, {m} ({degs})" for c, (j, m, degs) in low.items()),
            flush=True,
        )
        z = {c: np.array([d[5][c] for d in ok]) for c in ok[0][5]}  # (runs, P)
        n = len(ok)
        lo, hi = _band(n)
        for c, zc in z.items():
            ms = np.mean(zc**2, axis=0)
            q5, q50, q95 = np.percentile(ms, [5, 50, 95])
            outside = int(np.sum((ms < lo) | (ms > hi)))
            print(
                f"  {c}: mean z² per position over {n} runs: median {q50:.3f}, 5–95 % "
                f"{q5:.3f}–{q95:.3f} (χ²_{n}/{n} 99 % band {lo:.3f}–{hi:.3f}: "
                f"{outside} of {ms.size} outside); all {np.mean(zc**2):.3f}",
                flush=True,
            )


def _band(n: int) -> tuple[float, float]:
    from scipy.stats import chi2

    return float(chi2.ppf(0.005, n) / n), float(chi2.ppf(0.995, n) / n)


if __name__ == "__main__":
    main()
