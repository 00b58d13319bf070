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
from strapcal.render.protocol.format import STAND_DISPLAY_UNITS, display_unit
from strapcal.render.symbols import symbol_text
from strapcal.results import STAND_PARAMETERS
from strapcal.service import ServiceFile


def _display(unit: str) -> tuple[str, float]:
    """The protocol's display unit of an SI unit key and its factor (relative: ppm), so
    the budget prints every quantity in the unit the protocol and docs print it."""
    key = "relative:ppm" if unit in ("1", "relative") else unit
    text, factor = display_unit(key)
    return text or "1", factor


# The display unit key of each stand parameter, as in the protocol's accuracy table.
_STAND_UNITS = dict(zip(STAND_PARAMETERS, STAND_DISPLAY_UNITS))


def budget_tables(service: ServiceFile) -> tuple[list[list[str]], list[list[str]]]:
    """(stand requirements, tolerance budget) as text cells; see `budget_text`."""
    from strapcal.analysis.nuisance_plan import posterior_tolerance_budget
    from strapcal.analysis.plan_design import time_base
    from strapcal.analysis.stand_requirements import nominal_analyses, stand_requirements

    view = time_base(service)  # the stand as a run sees it: a stated time base acts
    analyses = nominal_analyses(view)
    req = []
    for r in stand_requirements(view, analyses, service.stand.accuracy):
        unit, k = _display(_STAND_UNITS[r.parameter])
        margin = r.admissible / r.current if r.current > 0 else math.inf
        req.append(
            [
                r.parameter,
                symbol_text(r.parameter),
                unit,
                short(r.current * k),
                short(r.admissible * k),
                short(margin),
                f"{r.limiting_channel} {symbol_text(r.limiting_parameter)}".strip() or "-",
            ]
        )
    tol = []
    # With <accuracy estimate>: the σ that holds after the joint fit (nuisance_plan).
    for t in posterior_tolerance_budget(view, analyses)[0]:
        unit, k = _display(t.unit)
        tol.append(
            [
                t.channel,
                t.parameter,
                symbol_text(t.parameter),
                unit,
                short(t.limit * k),
                short(t.sigma_noise * k),
                short(t.sigma_stand * k),
                short(t.sigma_total * k),
                f"{t.ratio:.3g}",
                "pass" if t.passed else "FAIL",
            ]
        )
    return req, tol


REQ_COLUMNS = (
    "stand parameter",
    "symbol",
    "unit",
    "current 1σ",
    "admissible 1σ",
    "margin",
    "limited by",
)
TOL_COLUMNS = (
    "channel",
    "parameter",
    "symbol",
    "unit",
    "tolerance",
    "σ noise",
    "σ stand",
    "σ total",
    "3σ/tolerance",
    "verdict",
)


def budget_text(service: ServiceFile) -> str:
    """The `budget` report: stand requirements, then the tolerance budget (3σ rule),
    symbols and display units as the protocol prints them (β relative, in ppm)."""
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
            "Tolerances with the stand as given"
            + (
                " (σ stand: what holds after estimating the stand offsets with K)"
                if service.stand.estimate
                else ""
            )
            + ":",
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
