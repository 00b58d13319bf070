"""Commands `strapcal montecarlo` and `strapcal budget` (SPEC §6).

`montecarlo`: many simulated calibrations, the spread of the estimates against
the predicted σ (strapcal.analysis.montecarlo). `budget`: before any data exists, the
error budget of the plan for the device's nominal channel parameters, with the
noise from the service file's noise densities, and the largest stand error of
each kind that still meets every tolerance (strapcal.analysis.stand_requirements).
"""

from __future__ import annotations

import argparse
import csv
import math
import sys
from collections.abc import Sequence
from typing import IO

from strapcal.analysis.montecarlo.report import MonteCarloReport
from strapcal.cli.command import command
from strapcal.errors import StrapcalError
from strapcal.service import ServiceFile

MC_COLUMNS = (
    "method",
    "channel",
    "parameter",
    "unit",
    "truth",
    "mean_error",
    "empirical",
    "predicted",
    "ratio",
)
# How the budget shows a stand parameter: (unit, SI per unit).
_STAND_DISPLAY = {
    "g": ("m/s^2", 1.0),
    "earth_rate": ("rad/s", 1.0),
    "rate": ("1", 1.0),
    "latitude": ("arcsec", math.pi / 648000.0),
    "psi_i": ("arcsec", math.pi / 648000.0),
    "psi_m": ("arcsec", math.pi / 648000.0),
    "psi_o": ("arcsec", math.pi / 648000.0),
    "chi": ("1", 1.0),
}


def _table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    """A plain text table, columns padded to their widest cell."""
    widths = [
        max(len(h), *(len(r[k]) for r in rows)) if rows else len(h) for k, h in enumerate(header)
    ]
    lines = [
        "  ".join(h.ljust(w) for h, w in zip(header, widths)),
        "  ".join("-" * w for w in widths),
    ]
    lines += ["  ".join(c.ljust(w) for c, w in zip(r, widths)) for r in rows]
    return "\n".join(lines)


def _g(x: float) -> str:
    return f"{x:.4g}"


def montecarlo_rows(report: MonteCarloReport) -> list[list[str]]:
    """The report's rows as text cells in MC_COLUMNS order."""
    return [
        [
            r.method,
            r.channel,
            r.parameter,
            r.unit,
            _g(r.truth),
            _g(r.mean_error),
            _g(r.empirical),
            _g(r.predicted),
            f"{r.ratio:.3f}",
        ]
        for r in report.rows
    ]


def montecarlo_text(report: MonteCarloReport, low: float = 0.85, high: float = 1.15) -> str:
    """The Monte Carlo table, then the ratios outside [low, high] and the notes.
    Errors are estimate − truth; β relative (per unit β), angles rad."""
    out = [
        f"Monte Carlo: {report.runs} runs, seed {report.seed}; degrees "
        + ", ".join(f"{c} {d}" for c, d in report.degrees.items()),
        "spread = std over runs of (estimate − truth); predicted = the 1σ one "
        "calibration reports; β relative",
        _table(MC_COLUMNS, montecarlo_rows(report)),
    ]
    off = [r for r in report.rows if not low <= r.ratio <= high]
    out.append(
        f"{len(off)} of {len(report.rows)} ratios outside [{low:g}, {high:g}]"
        + (
            ": " + ", ".join(f"{r.method} {r.channel} {r.parameter} {r.ratio:.2f}" for r in off)
            if off
            else ""
        )
    )
    out += [f"note: {n}" for n in report.notes]
    return "\n".join(out)


def write_montecarlo_csv(report: MonteCarloReport, fh: IO[str]) -> None:
    """The Monte Carlo table as CSV (MC_COLUMNS; full precision)."""
    w = csv.writer(fh, lineterminator="\n")
    w.writerow(MC_COLUMNS)
    for r in report.rows:
        w.writerow(
            [
                r.method,
                r.channel,
                r.parameter,
                r.unit,
                repr(r.truth),
                repr(r.mean_error),
                repr(r.empirical),
                repr(r.predicted),
                repr(r.ratio),
            ]
        )


def _mc_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("service", help="the service file (XML)")
    p.add_argument("--truth", required=True, help="the truth file (XML)")
    p.add_argument("--runs", type=int, default=100, help="simulated calibrations (default 100)")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--jobs", type=int, default=None, help="processes (default: all cores)")
    p.add_argument("--out", help="also write the table as CSV to this file")
    p.add_argument("--quiet", action="store_true", help="no progress bar")


@command(
    "montecarlo",
    "simulated calibrations: spread of the estimates against the predicted σ",
    _mc_args,
)
def _montecarlo(args: argparse.Namespace) -> int:
    from strapcal.analysis.montecarlo.report import run_montecarlo
    from strapcal.service.loader import load_service_file
    from strapcal.simulate.truth import load_truth

    if args.jobs is not None and args.jobs < 1:
        raise StrapcalError("", "--jobs", f"{args.jobs}: need at least 1 process")
    sf = load_service_file(args.service)
    report = run_montecarlo(
        sf, load_truth(args.truth, sf), args.runs, args.seed, args.jobs, quiet=args.quiet
    )
    print(montecarlo_text(report))
    if args.out:
        from strapcal.atomic import atomic_text

        with atomic_text(args.out) as fh:
            write_montecarlo_csv(report, fh)
    return 0


# ---------------------------------------------------------------- budget
def budget_tables(service: ServiceFile) -> tuple[list[list[str]], list[list[str]]]:
    """(stand requirements, tolerance budget) as text cells; see `budget_text`."""
    from strapcal.analysis.stand_requirements import (
        nominal_analyses,
        stand_requirements,
        tolerance_budget,
    )

    analyses = nominal_analyses(service)
    req = []
    for r in stand_requirements(service, analyses):
        unit, k = _STAND_DISPLAY[r.parameter]
        margin = r.admissible / r.current if r.current > 0 else math.inf
        req.append(
            [
                r.parameter,
                unit,
                _g(r.current / k),
                _g(r.admissible / k),
                _g(margin),
                f"{r.limiting_channel} {r.limiting_parameter}".strip() or "-",
            ]
        )
    tol = [
        [
            t.channel,
            t.parameter,
            t.unit,
            _g(t.limit),
            _g(t.sigma_noise),
            _g(t.sigma_stand),
            _g(t.sigma_total),
            f"{t.ratio:.3g}",
            "pass" if t.passed else "FAIL",
        ]
        for t in tolerance_budget(service, analyses)
    ]
    return req, tol


REQ_COLUMNS = ("stand parameter", "unit", "current 1σ", "admissible 1σ", "margin", "limited by")
TOL_COLUMNS = (
    "channel",
    "parameter",
    "unit",
    "tolerance",
    "σ noise",
    "σ stand",
    "σ total",
    "3σ/tolerance",
    "verdict",
)


def budget_text(service: ServiceFile) -> str:
    """The `budget` report: stand requirements, then the tolerance budget (3σ rule;
    β relative, angles rad, other values SI)."""
    req, tol = budget_tables(service)
    if not tol:
        return "the device has no tolerances: nothing to budget"
    return "\n".join(
        [
            f"Error budget of the plan ({len(service.plan.positions)} positions), nominal "
            "channel parameters, white noise from the noise densities, 3σ rule",
            "",
            "Largest admissible stand error (one at a time, the others as given):",
            _table(REQ_COLUMNS, req),
            "",
            "Tolerances with the stand as given:",
            _table(TOL_COLUMNS, tol),
        ]
    )


def _budget_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("service", help="the service file (XML)")
    p.add_argument("--format", choices=("text", "csv"), default="text")


@command(
    "budget", "error budget of the plan and the stand requirements (no data needed)", _budget_args
)
def _budget(args: argparse.Namespace) -> int:
    from strapcal.service.loader import load_service_file

    sf = load_service_file(args.service)
    if args.format == "text":
        print(budget_text(sf))
        return 0
    req, tol = budget_tables(sf)
    w = csv.writer(sys.stdout, lineterminator="\n")
    w.writerow(("table",) + REQ_COLUMNS)
    w.writerows([["stand"] + r for r in req])
    w.writerow(("table",) + TOL_COLUMNS)
    w.writerows([["tolerance"] + r for r in tol])
    return 0
