"""What the length groups' REML gives per run, and what the canonical ν is built from.

    .venv/bin/python benchmarks/nu_diagnose.py EXAMPLE|FOLDER [--runs 20] [--seed 63]
        [--shipped]

Runs the Monte Carlo's runs 0…runs−1 of `seed` (the same as montecarlo_chunked's) in
this process and records, per gyro/accelerometer channel and length group: the REML
ŝ_j² (over the truth's position-mean offset variance where known), its Fisher ν_j and
the ν the code gives the variance it uses (strapcal.analysis.bias_length), and per
canonical parameter the Welch–Satterthwaite inputs of strapcal.analysis.canonical_dof
(the offset parts and their ν, the white and Type B rests). Printed: the spread of ŝ_j²
over the runs as a ν (2·mean²/var: what ν_j should be) beside the median Fisher ν_j,
and each canonical parameter's median share of u_c² by part.
"""

from __future__ import annotations

import argparse
import math
import sys
from collections import defaultdict
from pathlib import Path

import numpy as np
from strapcal.analysis import bias_length, canonical_dof, uncertainty
from strapcal.analysis.montecarlo.runs import one_run, run_seeds

sys.path.insert(0, str(Path(__file__).parent))
from floor_dof import floored_dof  # noqa: E402
from montecarlo_chunked import _context  # noqa: E402

GROUPS: dict = defaultdict(list)  # (run, call) → LengthGroups
WS: list = []  # (parts, dofs) of every canonical_dof effective_dof call
USED: list = []  # per data_shares call: (datasheet, quantisation, LengthShares)


def _record_used(orig):  # type: ignore[no-untyped-def]
    def wrapped(*a, **k):  # type: ignore[no-untyped-def]
        out = orig(*a, **k)
        if out is not None:
            USED.append((a[-1], a[5], out))
        return out

    return wrapped


def _record_groups(orig):  # type: ignore[no-untyped-def]
    def wrapped(*a, **k):  # type: ignore[no-untyped-def]
        out = orig(*a, **k)
        GROUPS["current"].append(out)
        return out

    return wrapped


def _record_ws(orig):  # type: ignore[no-untyped-def]
    def wrapped(parts, dofs):  # type: ignore[no-untyped-def]
        WS.append((list(map(float, parts)), list(map(float, dofs))))
        return orig(parts, dofs)

    return wrapped


def main() -> None:
    """Print the diagnosis (module doc)."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("example")
    ap.add_argument("--runs", type=int, default=20)
    ap.add_argument("--seed", type=int, default=63)
    ap.add_argument("--shipped", action="store_true")
    args = ap.parse_args()
    ctx, _ = _context(args.example, args.shipped)
    bias_length.grouped_variances = _record_groups(bias_length.grouped_variances)  # type: ignore[assignment]
    uncertainty.data_shares = _record_used(uncertainty.data_shares)  # type: ignore[assignment]
    canonical_dof.effective_dof = _record_ws(canonical_dof.effective_dof)  # type: ignore[assignment]
    per_run = []
    ws_runs = []
    used_runs = []
    for k, s in enumerate(run_seeds(args.seed, args.runs)):
        GROUPS["current"] = []
        WS.clear()
        USED.clear()
        one_run(ctx, s)
        used_runs.append(list(USED))
        per_run.append([g for g in GROUPS["current"] if g is not None])
        ws_runs.append(list(WS))
        print(f"run {k} done", file=sys.stderr, flush=True)
    n_ch = min(len(r) for r in per_run)
    for c in range(n_ch):
        first = per_run[0][c]
        print(
            f"-- channel call {c}: groups {first.lengths}, positions "
            f"{[int(np.sum(first.group == j)) for j in range(len(first.lengths))]}"
        )
        var = np.array([r[c].variance for r in per_run])
        dof = np.array([r[c].dof for r in per_run])
        for j in range(var.shape[1]):
            v = var[:, j]
            nu_spread = 2 * np.mean(v) ** 2 / np.var(v, ddof=1) if np.var(v) > 0 else math.inf
            zero = float(np.mean(v == 0.0))
            print(
                f"   group {j}: mean ŝ² {np.mean(v):.3g}, sd {np.std(v, ddof=1):.3g}, "
                f"ν of the spread {nu_spread:.1f}, Fisher ν median {np.median(dof[:, j]):.1f} "
                f"(min {np.min(dof[:, j]):.1f}, max {np.max(dof[:, j]):.1f}), ŝ²=0 in "
                f"{100 * zero:.0f} %"
            )
    print(
        "-- the variance used v = max(ŝ², σ_ds²) + q² per group: ν of its spread over the"
        " runs; the code's ν (median, share of runs at ∞); the floored law's ν (median)"
    )
    for c in range(min(len(r) for r in used_runs)):
        ds, q, first = used_runs[0][c]
        for j in range(len(first.records)):
            v, code, flo = [], [], []
            for ir, r in enumerate(used_runs):
                dsr, qr, sh = r[c]
                rec = sh.records[j]
                v.append(rec.sigma**2 + qr**2)
                code.append(rec.dof)
                s2 = rec.sigma_data**2
                g = per_run[ir][c]
                flo.append(floored_dof(s2, float(g.dof[j]), dsr**2, qr**2))
            v = np.array(v)
            nu_sp = 2 * np.mean(v) ** 2 / np.var(v, ddof=1) if np.var(v) > 0 else math.inf
            code, flo = np.array(code), np.array(flo)
            print(
                f"   call {c} group {j} ({first.records[j].shortest:.0f}–"
                f"{first.records[j].longest:.0f} s): floor σ {ds:.3g}, mean ŝ "
                f"{np.mean([r[c][2].records[j].sigma_data for r in used_runs]):.3g}; ν spread "
                f"{nu_sp:.1f}; code ν median {np.median(code):.1f} (∞ in "
                f"{100 * np.mean(np.isinf(code)):.0f} %), floored ν median {np.median(flo):.1f}"
            )
    # the canonical ν_eff calls: the last len(parts)-long call per parameter
    print("-- canonical WS calls of run 0 (parts as shares of u_c², their ν):")
    for parts, dofs in ws_runs[0]:
        u = np.array(parts)
        tot = float(np.sum(u**2))
        if tot <= 0 or len(parts) < 3:
            continue
        share = ", ".join(
            f"{x**2 / tot:.3f}@{'∞' if math.isinf(n) else f'{n:.1f}'}" for x, n in zip(parts, dofs)
        )
        print(f"   {share}")


if __name__ == "__main__":
    main()
