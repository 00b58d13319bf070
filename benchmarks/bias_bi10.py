"""Where the main path's bias model under-predicts (issue 11, a bias instability 10×
the datasheet): per channel, the data's σ_b, the statics left out, the adequacy χ²,
the mean residuals' z² by position kind and length, and the K coefficients' error
over their printed σ.

    .venv/bin/python benchmarks/bias_bi10.py [--runs 40] [--seed 21]
        [--example bib] [--variant bi10] [--reduced] [--degrees 2 2 2 1 1 1]

Each run: the truth (`--variant`, benchmarks/clean_cases.py), stand errors drawn from
the accuracies (the service file's stand-error model), simulated and calibrated by the
real pipeline (no joint stand fit). The main path's `combine` is watched:

* per channel: the runs whose χ² p < 1e-3 (goal: about 0.1 % of them) and a KS p of
  the p-values against uniform; the mean σ_b(data)/σ_b(datasheet); the statics the
  offset rule and the leave-one-out test left out (total over the runs);
* z = r̄_p/√v_p of every position's mean residual: the mean z² over runs and positions
  of each kind (static/turn) and dwell length (1 where v_p is right);
* z = (K̂_j − K_j)/σ_j of every coefficient (σ_j from the combined covariance): the
  mean z² over the runs per coefficient, against the χ²_n/n 99 % band of n runs, and
  the shares of |z| ≤ 2 and ≤ 3 (the coverage of K by 2σ, 3σ).
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

import numpy as np
import strapcal.analysis.uncertainty as UN
from scipy.stats import t as student_t
from strapcal.analysis.montecarlo.runs import draw_stand_errors, run_seeds
from strapcal.analysis.pipeline import calibrate
from strapcal.errors import StrapcalError
from strapcal.fit.channels import specs_from_service
from strapcal.service.features import parse_feature
from strapcal.simulate.forward import true_k_row
from strapcal.simulate.inmemory import fixed_degree, simulated_raw

sys.path.insert(0, str(Path(__file__).resolve().parent))
from clean_cases import case, vary  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

_SEEN: dict[str, list] = {"bias": [], "flag": [], "fits": []}


def _bias(*args, **kwargs):  # type: ignore[no-untyped-def]
    out = _bias_from_data(*args, **kwargs)
    static = args[2]
    _SEEN["bias"].append((out[0] / args[4], int((static & ~out[1]).sum())))
    return out


def _reflag(rows, sd, *args, **kwargs):  # type: ignore[no-untyped-def]
    rbar = np.array([r.mean_residual for r in rows])
    _SEEN["flag"].append((rbar, np.asarray(sd), [(r.position, r.samples) for r in rows]))
    return _reflag0(rows, sd, *args, **kwargs)


def _combine(*args, **kwargs):  # type: ignore[no-untyped-def]
    fits, found = _combine0(*args, **kwargs)
    _SEEN["fits"].append((fits, found))
    return fits, found


_bias_from_data, UN.bias_from_data = UN.bias_from_data, _bias  # type: ignore[assignment]
_reflag0, UN.reflag = UN.reflag, _reflag  # type: ignore[assignment]
_combine0, UN.combine = UN.combine, _combine  # type: ignore[assignment]
import strapcal.analysis.pipeline as PL  # noqa: E402

PL.combine = _combine  # type: ignore[assignment]


def one_run(sf, truth, specs, sim, seq):  # type: ignore[no-untyped-def]
    """Per channel (p, σ_data, statics out, r̄/√v, (K̂ − K)/σ) of one run."""
    common, own = draw_stand_errors(sf, seq)
    tr = dataclasses.replace(truth, stand=common, position_stand=own)
    for v in _SEEN.values():
        v.clear()
    try:
        calibrate(sf, simulated_raw(sf, tr, sim), True, [], specs, with_budget=False)
    except StrapcalError as exc:
        return None, str(exc)
    fits, found = _SEEN["fits"][0]
    fits = [f for f in fits if f.channel in found]
    out = {}
    ids = [c.id for c in sf.device.channels]
    for j, f in enumerate(fits):
        t = truth.channels[ids.index(f.channel)]
        ch = sf.device.channel(f.channel)
        K = true_k_row(
            ch.kind,
            t,
            [parse_feature(x) for x in f.features],
            convention=sf.stand.gravity_convention,
        )
        zK = (f.coefficients - K) / np.sqrt(np.diag(f.covariance))
        # U = k·σ, k from ν_eff of the offset part alone (the rest Type B or ν ≈ ∞;
        # Welch–Satterthwaite, GUM G.4.1): ν_eff = σ⁴ / (σ_b-part² / ν_b)
        part = np.diag(f.correlated_covariance) if f.correlated_covariance is not None else 0.0
        nu = np.diag(f.covariance) ** 2 / np.maximum(part**2 / f.bias_dof, 1e-300)
        kU = student_t.ppf(0.97725, np.minimum(nu, 1e9))
        rbar, sd, where = _SEEN["flag"][j]
        ratio, out_n = _SEEN["bias"][j]
        out[f.channel] = (
            found[f.channel].adequacy[2],
            ratio,
            out_n,
            rbar / sd,
            zK,
            f.features,
            where,
            kU,
        )
    return out, ""


def main() -> None:
    """Run the case (module doc)."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", type=int, default=40)
    ap.add_argument("--seed", type=int, default=21)
    ap.add_argument("--example", default="bib")
    ap.add_argument("--variant", default="bi10")
    ap.add_argument("--reduced", action="store_true")
    ap.add_argument("--degrees", type=int, nargs="+", default=[2, 2, 2, 1, 1, 1])
    args = ap.parse_args()
    from scipy.stats import chi2, kstest

    sf, truth = case(args.example)
    if args.reduced:
        from test_truth_recovery import reduced

        sf = reduced(sf)
    truth = vary(sf, truth, args.variant)
    specs = fixed_degree(specs_from_service(sf), args.degrees)
    done = []
    for sim, seq in run_seeds(args.seed, args.runs):
        d, why = one_run(sf, truth, specs, sim, seq)
        if d is None:
            print(f"run refused: {why}", flush=True)
        else:
            done.append(d)
    n = len(done)
    lo, hi = chi2.ppf(0.005, n) / n, chi2.ppf(0.995, n) / n
    kinds = {p.name: p.kind for p in sf.plan.positions}
    print(
        f"{args.example}{' reduced' if args.reduced else ''} {args.variant}, {n} runs, "
        f"seed {args.seed}, degrees {args.degrees}; χ²_{n}/{n} 99 % band {lo:.3f}–{hi:.3f}"
    )
    for c in done[0]:
        ps = np.array([d[c][0] for d in done])
        sb = np.array([d[c][1] for d in done])
        nout = sum(d[c][2] for d in done)
        z = np.array([d[c][3] for d in done])
        zk = np.array([d[c][4] for d in done])
        print(
            f"{c}: p<1e-3 {int(np.sum(ps < 1e-3))}/{n}, mean p {ps.mean():.3f}, KS p "
            f"{kstest(ps, 'uniform').pvalue:.3g}; σ_b(data)/datasheet mean {sb.mean():.3g}; "
            f"statics left out {nout}; z² all {np.mean(z**2):.3f}"
        )
        groups: dict[tuple[str, int], list[int]] = {}
        for i, (pos, cnt) in enumerate(done[0][c][6]):
            groups.setdefault((kinds[pos], cnt), []).append(i)
        print(
            "   r̄ z² by (kind, samples: positions): "
            + ", ".join(
                f"{kd} {cnt}: {len(ix)} → {np.mean(z[:, ix] ** 2):.3f}"
                for (kd, cnt), ix in sorted(groups.items())
            )
        )
        ms = np.mean(zk**2, axis=0)
        ku = np.array([d[c][7] for d in done])
        print(
            f"   K coverage by U = k·σ (k from ν_eff, median k {np.median(ku):.2f}): "
            f"{np.mean(np.abs(zk) <= ku):.3f} (goal 0.954)"
        )
        print(
            f"   K coverage over {zk.size} coefficient-runs: |z| ≤ 2: "
            f"{np.mean(np.abs(zk) <= 2):.3f} (normal 0.954), |z| ≤ 3: "
            f"{np.mean(np.abs(zk) <= 3):.4f} (normal 0.9973); mean z² {np.mean(zk**2):.3f}"
        )
        print(
            "   K z² per coefficient: "
            + ", ".join(
                f"{name} {m:.2f}{'*' if not lo <= m <= hi else ''}"
                for name, m in zip(done[0][c][5], ms)
            )
        )


if __name__ == "__main__":
    main()
