"""What an accepted planted fault changes in a results file, and what marks it
(for `planted_faults.py`)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from strapcal import results as R
from strapcal.results.read import load_results


def _z(value: float, clean: float, sigma: float) -> float:
    if not np.isfinite(value):
        return float("inf")
    # a parameter held fixed prints σ 0: then any change beyond rounding counts
    return abs(value - clean) / max(sigma, 1e-12 * max(abs(clean), 1e-300))


def deviations(clean: R.Results, got: R.Results) -> dict[str, float]:
    """|value − clean value| / clean printed σ of every printed parameter the two
    results share ("G1 beta", "canonical G1 beta")."""
    out: dict[str, float] = {}
    base = {f.channel: {p.name: p for p in f.parameters} for f in clean.fits}
    for fit in got.fits:
        for p in fit.parameters:
            q = base.get(fit.channel, {}).get(p.name)
            if q is not None:
                out[f"{fit.channel} {p.name}"] = _z(p.value, q.value, q.sigma)
    if clean.canonical is not None and got.canonical is not None:
        ref = {c.channel: {p.name: p for p in c.parameters} for c in clean.canonical.channels}
        for ch in got.canonical.channels:
            for p in ch.parameters:
                q = ref.get(ch.channel, {}).get(p.name)
                if q is not None:
                    out[f"canonical {ch.channel} {p.name}"] = _z(p.value, q.value, q.sigma_total)
    return out


def marks(clean: R.Results, got: R.Results, notes: list[str]) -> list[str]:
    """What the protocol shows of the fault: warnings, notes, newly flagged positions,
    newly failed χ² adequacy, changed tolerance verdicts."""
    out = [f"warning: {w[:120]}" for w in got.warnings or ()]
    out += [f"note: {n[:120]}" for n in notes if "hand-held plan: no canonical" not in n]
    base = {f.channel: f for f in clean.fits}
    for f in got.fits:
        c = base.get(f.channel)
        if c is None:
            continue
        new = sorted(set(f.flagged_positions) - set(c.flagged_positions))
        if new:
            out.append(f"{f.channel} flags {' '.join(new[:4])}{' …' if len(new) > 4 else ''}")
        if f.adequate is False and c.adequate is not False:
            out.append(f"{f.channel} χ² p={f.adequacy_p:.2g}")
    was = {v.channel: v for v in clean.verdict.channels}
    for v in got.verdict.channels:
        w = was.get(v.channel)
        if w is not None and (v.passed, v.failed_parameters) != (w.passed, w.failed_parameters):
            out.append(f"{v.channel} verdict {w.passed}→{v.passed} {','.join(v.failed_parameters)}")
    return out


def compare(clean_path: Path, got_path: Path, notes: list[str]) -> str:
    """One table cell: the largest |Δ|/σ (and where) and the marks."""
    clean, got = load_results(clean_path), load_results(got_path)
    dev = deviations(clean, got)
    worst = max(dev, key=lambda k: dev[k]) if dev else None
    size = f"max |Δ|/σ {dev[worst]:.3g} ({worst})" if worst else "no shared parameter"
    seen = marks(clean, got, notes)
    return size + "; " + ("marks: " + "; ".join(seen) if seen else "NO MARK")
