"""One turn's rate under PC stamps: its spread over draws against the white formula.

    .venv/bin/python benchmarks/pc_stamps_turn.py [--draws 200] [--case bib] Q:J:C [...]

Each row 'Q:J:C' has the simulator write the stamps as a PC does
(`strapcal.simulate.pc_stamps`: q_t Q ms, jitter σ_j J ms, device clock C ppm off the
PC's); the case's first turning position is simulated `--draws` times (seeds 0…) and
read as logged (`simulated_raw`: the fields' rounding). Printed per row, relative to
the mean rate: the sd over draws of the turn's rate as `collect` takes it (`turn_line`,
screened), of the plain least-squares slope over every sample, of the end-points' rate
on the line (the canonical's realised L/T, `TurnLine`), the white formula's σ of the
plain slope and of the ends (σ_e/√Σ(t−t̄)², √2·σ_e/T from the stamps' scatter about the
line), and the mean number of samples the screen leaves out of the 120.
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from montecarlo_chunked import _files  # noqa: E402
from strapcal.fit.turn_rate import _ls, realised_rate, turn_line  # noqa: E402
from strapcal.service.loader import load_service_file  # noqa: E402
from strapcal.simulate.inmemory import simulated_raw  # noqa: E402
from strapcal.simulate.pc_stamps import PcStamps  # noqa: E402
from strapcal.simulate.truth import load_truth  # noqa: E402


def _white(t: np.ndarray, a: np.ndarray, rate: float) -> tuple[float, float]:
    e = t - a / rate
    e = e - e.mean()
    s_e = float(np.sqrt(e @ e / (len(t) - 2)))
    dt = t - t.mean()
    return s_e / float(np.sqrt(dt @ dt)), np.sqrt(2.0) * s_e / float(t[-1] - t[0])


def main() -> None:
    """Print one line per row (module doc)."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("rows", nargs="+")
    ap.add_argument("--draws", type=int, default=200)
    ap.add_argument("--case", default="bib")
    args = ap.parse_args()
    service, truth_file = _files(args.case)
    sf = load_service_file(str(service))
    truth = load_truth(str(truth_file), sf)
    stamp = next(f for f in sf.interface.reading_fields() if f.role == "timestamp")
    angle = next(f for f in sf.interface.reading_fields() if f.role == "table-angle")
    q_t, q_psi = stamp.scale, angle.scale  # SI: s, rad
    at = next(k for k, p in enumerate(sf.plan.positions) if p.kind != "static")
    for row in args.rows:
        q, j, c = (float(x) for x in row.split(":"))
        st = dataclasses.replace(truth, stamps=PcStamps(q * 1e-3, j * 1e-3, c * 1e-6))
        got = []
        for seed in range(args.draws):
            chunk = next(iter(simulated_raw(sf, st, seed).positions[at].chunks()))
            t, a = chunk.time, np.unwrap(chunk.table_angle)
            rate, on = turn_line(t, a, q_psi, q_t)
            i, k = np.flatnonzero(on)[[0, -1]]
            ends = realised_rate((t[i], a[i]), (t[k], a[k]))
            plain = _ls(t, a)
            got.append((rate, plain, ends, *_white(t, a, plain), np.sum(~on)))
        g = np.array(got)
        m = g[:, 1].mean()
        sd = [float(np.std(g[:, i] / m, ddof=1)) for i in range(3)]
        print(
            f"{args.case} {sf.plan.positions[at].name} q_t {q:g} ms σ_j {j:g} ms clock {c:g} "
            f"ppm, {args.draws} draws: sd screened {sd[0]:.2e}, plain LS {sd[1]:.2e}, ends "
            f"{sd[2]:.2e}; white σ LS {np.median(g[:, 3]):.2e}, ends {np.median(g[:, 4]):.2e}; "
            f"screened out {g[:, 5].mean():.1f} of {len(t)}",
            flush=True,
        )


if __name__ == "__main__":
    main()
