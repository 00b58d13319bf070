"""The length groups' REML in the joint stand-offset fit against the main path's and
the truth (issue 11, the joint path's poorly determined groups).

    .venv/bin/python benchmarks/nuisance_groups.py [EXAMPLE|FOLDER] [--runs 20]
        [--seed 1] [--shipped]

Runs the Monte Carlo's runs 0…runs−1 of `seed` (those of benchmarks/nuisance.py:
every estimable offset asked for, the varied truth unless `--shipped`) in this
process and records every REML of strapcal.analysis.bias_length (main path: each
channel's `data_shares`; joint path: `nuisance_length.joint_length_shares`): the
whitened design K, the estimate ŝ_j², its Fisher ν_j. Printed per channel, path and
group, over the runs:

* the truth t_j: the simulator's Gauss–Markov bias (σ B, τ_c) kept by a mean of n
  samples, B²·(n + 2Σ(n−k)φᵏ)/n² (strapcal.simulate.files), averaged over the group;
* mean ŝ_j²/t_j and the share of runs at ŝ_j² = 0 (REML's boundary);
* ν of the spread of ŝ_j² (2·mean²/var over the runs) beside the median Fisher ν_j
  at the estimate and the Fisher ν_j at the truth (the design's own information:
  2·t_j²/(F(t)⁻¹)_jj, what the group could give at best);
* rows per position length: the group a length was in (the joint fit pools groups
  the design cannot determine, strapcal.analysis.bias_pooling), in how many runs.
"""

from __future__ import annotations

import argparse
import math
import sys
from collections import defaultdict
from pathlib import Path

import numpy as np
from strapcal.analysis import bias_length as BL
from strapcal.analysis import nuisance_length as NL
from strapcal.analysis.montecarlo.runs import make_context, one_run, run_seeds
from strapcal.service.loader import load_service_file
from strapcal.simulate.truth import load_truth

sys.path.insert(0, str(Path(__file__).parent))
from montecarlo_chunked import _files  # noqa: E402
from nuisance import with_estimate  # noqa: E402

CALLS: list[dict] = []
STATE = {"path": "main"}


def _fisher(K: np.ndarray, group: np.ndarray, s2: np.ndarray) -> np.ndarray:
    """Fisher information of the REML (bias_length._scoring) at `s2`."""
    J = len(s2)
    blocks = [np.flatnonzero(group == j) for j in range(J)]
    C = np.eye(K.shape[0]) + (K * s2[group][None, :]) @ K.T
    G = K.T @ np.linalg.solve(C, K)
    return 0.5 * np.array([[np.sum(G[np.ix_(a, b)] ** 2) for b in blocks] for a in blocks])


def _record_scoring(orig):  # type: ignore[no-untyped-def]
    def wrapped(K, y, group, J):  # type: ignore[no-untyped-def]
        s2, info = orig(K, y, group, J)
        CALLS.append({"path": STATE["path"], "K": K, "group": group, "s2": s2, "info": info})
        return s2, info

    return wrapped


def _joint_tag(orig):  # type: ignore[no-untyped-def]
    def wrapped(*a, **k):  # type: ignore[no-untyped-def]
        STATE["path"] = "joint"
        try:
            return orig(*a, **k)
        finally:
            STATE["path"] = "main"

    return wrapped


def _record_counts(orig):  # type: ignore[no-untyped-def]
    def wrapped(means, counts, *a, **k):  # type: ignore[no-untyped-def]
        out = orig(means, counts, *a, **k)
        if CALLS and out is not None:
            CALLS[-1]["counts"] = np.asarray(counts, dtype=float)
        return out

    return wrapped


def ar1_share(n: int, phi: float) -> float:
    """Var of the mean of n samples of a unit stationary AR(1) of coefficient phi."""
    k = np.arange(1, n)
    return float((n + 2.0 * np.sum((n - k) * phi**k)) / n**2)


def main() -> None:
    """Print the comparison (module doc)."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("example", nargs="?", default="bdus-d")
    ap.add_argument("--runs", type=int, default=20)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--shipped", action="store_true")
    args = ap.parse_args()
    service_path, truth_path = _files(args.example)
    sf = load_service_file(str(service_path))
    truth = load_truth(str(truth_path), sf)
    if not args.shipped:
        from montecarlo import varied_truth

        truth = varied_truth(sf, truth)
    on = with_estimate(sf)
    ctx, _ = make_context(on, truth)
    BL._scoring = _record_scoring(BL._scoring)  # type: ignore[assignment]
    BL.grouped_variances = _record_counts(BL.grouped_variances)  # type: ignore[assignment]
    NL.grouped_variances = _record_counts(NL.grouped_variances)  # type: ignore[assignment]
    NL.joint_length_shares = _joint_tag(NL.joint_length_shares)  # type: ignore[assignment]
    import strapcal.analysis.nuisance as NU

    NU.joint_length_shares = NL.joint_length_shares  # type: ignore[assignment]
    chans = [c for c in sf.device.channels if c.kind in ("accelerometer", "gyro")]
    noise = dict(zip((c.id for c in sf.device.channels), truth.noise))
    rate = sf.interface.sample_rate
    rows: dict = defaultdict(list)
    for r, seeds in enumerate(run_seeds(args.seed, args.runs)):
        CALLS.clear()
        one_run(ctx, seeds)
        seen: dict[str, int] = defaultdict(int)
        for call in CALLS:
            if "counts" not in call:
                continue
            c = chans[seen[call["path"]]]
            seen[call["path"]] += 1
            n = noise[c.id]
            phi = math.exp(-1.0 / (rate * n.correlation_time))
            b2 = (n.bias_instability / abs(c.scale)) ** 2
            g = call["group"]
            J = int(g.max()) + 1
            tp = np.array([b2 * ar1_share(int(k), phi) for k in call["counts"]])
            t = np.array([tp[g == j].mean() for j in range(J)])
            var_t = np.linalg.pinv(_fisher(call["K"], g, t)).diagonal()
            var_e = np.linalg.pinv(call["info"]).diagonal()
            s2 = call["s2"]
            nu_e = np.where(s2 > 0, 2 * s2**2 / np.where(var_e > 0, var_e, 1), np.inf)
            length = np.round(call["counts"] / rate, 1)
            for cls in np.unique(length):
                j = int(g[length == cls][0])
                span = f"{length[g == j].min():g}–{length[g == j].max():g}"
                t_cls = float(tp[length == cls].mean())
                rows[(c.id, call["path"], float(cls))].append(
                    (span, s2[j] / t_cls, s2[j] == 0, nu_e[j], 2 * t[j] ** 2 / var_t[j])
                )
        print(f"run {r} done", file=sys.stderr, flush=True)
    print(f"== {args.example}: {args.runs} runs, seed {args.seed}")
    print(
        "per channel, path and position length: the group it was in (most runs), ŝ²/truth"
        " of that group's estimate, runs at ŝ² = 0, ν of the spread of ŝ², median Fisher ν"
        " at the estimate and at the truth"
    )
    print(
        f"{'chan':5} {'path':5} {'len s':>6} {'group s':>9} {'runs':>4} {'ŝ²/t':>6} "
        f"{'ŝ²=0':>5} {'ν spread':>8} {'ν Fisher':>8} {'ν@truth':>8}"
    )
    for (cid, path, cls), got in sorted(rows.items()):
        spans = [x[0] for x in got]
        span = max(set(spans), key=spans.count)
        v = np.array([x[1] for x in got])
        sp = 2 * np.mean(v) ** 2 / np.var(v, ddof=1) if np.var(v) > 0 else math.inf
        print(
            f"{cid:5} {path:5} {cls:6.1f} {span:>9} {spans.count(span):4d} {np.mean(v):6.2f} "
            f"{100 * np.mean([x[2] for x in got]):4.0f}% {sp:8.2f} "
            f"{np.median([x[3] for x in got]):8.2f} {np.median([x[4] for x in got]):8.2f}"
        )


if __name__ == "__main__":
    main()
