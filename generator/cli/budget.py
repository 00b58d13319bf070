"""Command `strapcal budget` (SPEC §6): before any data exists, the error budget of
the plan for the device's nominal channel parameters, with the noise from the service
file's noise densities, and the largest stand error of each kind that still meets
every tolerance (strapcal.analysis.stand_requirements).
"""

from __future__ import annotations

import argparse
import csv
import math
import sys

from strapcal.cli.text_table import short, text_table
from strapcal.service import ServiceFile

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
                short(r.current / k),
                short(r.admissible / k),
                short(margin),
                f"{r.limiting_channel} {r.limiting_parameter}".strip() or "-",
            ]
        )
    tol = [
        [
            t.channel,
            t.parameter,
            t.unit,
            short(t.limit),
            short(t.sigma_noise),
            short(t.sigma_stand),
            short(t.sigma_total),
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
            text_table(REQ_COLUMNS, req),
            "",
            "Tolerances with the stand as given:",
            text_table(TOL_COLUMNS, tol),
        ]
    )


def budget_command(args: argparse.Namespace) -> int:
    """`strapcal budget`: the budget as text or CSV on standard output."""
    from strapcal.service.handheld_check import refuse_handheld
    from strapcal.service.loader import load_service_file

    sf = load_service_file(args.service)
    refuse_handheld(sf, "an error budget of stand parameters")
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
