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

import numpy as np
from strapcal.cli.command import command
from strapcal.cli.text_table import short, text_table
from strapcal.errors import StrapcalError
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


def inverse_normal(X: np.ndarray, weight: np.ndarray, where: str) -> np.ndarray:
    """(XᵀWX)⁻¹ from the QR factor of the column-scaled √W·X (no normal equations);
    StrapcalError if the plan leaves a coefficient undetermined."""
    A = X * np.sqrt(weight)[:, None]
    scale = np.linalg.norm(A, axis=0)
    if np.any(scale == 0):
        raise StrapcalError("", where, "a feature is zero over the whole plan")
    R = np.linalg.qr(A / scale, mode="r")
    d = np.abs(np.diag(R))
    if d.min() <= 1e-10 * d.max():
        raise StrapcalError("", where, "the plan cannot determine every coefficient")
    Rinv = np.linalg.solve(R, np.eye(R.shape[0]))
    return (Rinv @ Rinv.T) / np.outer(scale, scale)


def nominal_analyses(service: ServiceFile) -> list:
    """regression_errors.ChannelErrors of every accelerometer / gyro channel for its
    nominal parameters (μ = bias, β = scale, nominal axis, no cross terms), at its
    fixed degree (else its highest), with white noise σ = N·√f_s / β per sample
    (reading units; N the service file's noise density) and LS covariance σ²(XᵀX)⁻¹
    plus the datasheet bias instability's part (`fit.position_bias_covariance`)."""
    from strapcal.analysis.regression_errors import channel_errors, plan_design
    from strapcal.fit.channels import specs_from_service
    from strapcal.model.physical import NAMES, k_row_from_physical
    from strapcal.results import CANONICAL_FEATURES
    from strapcal.service.features import evaluate

    design = plan_design(service)
    out = []
    for ch, spec in zip(service.device.channels, specs_from_service(service)):
        if ch.kind not in NAMES:
            continue
        feats = spec.features(spec.degree or spec.max_degree)
        names = tuple(f.name for f in feats)
        K = np.zeros(len(feats))
        K[[names.index(n) for n in CANONICAL_FEATURES]] = k_row_from_physical(
            ch.kind, {"mu": ch.bias, "beta": ch.scale, "alpha_x": ch.alpha_x, "alpha_z": ch.alpha_z}
        )
        sigma = ch.noise_density * math.sqrt(service.interface.sample_rate) / ch.scale
        where = f"line {ch.line}: channel {ch.id}"
        X = evaluate(feats, design.R)
        try:
            inv = inverse_normal(X, design.weight, where)
        except StrapcalError as exc:
            raise StrapcalError(service.path, where, exc.reason) from None
        # σ²(XᵀX)⁻¹ and, as the calibration reports it, the bias instability's part
        sums = np.zeros((len(service.plan.positions), X.shape[1]))
        np.add.at(sums, design.position, X * design.weight[:, None])
        middle = inv @ sums.T
        cov = sigma**2 * inv + spec.position_bias**2 * (middle @ middle.T)
        out.append(channel_errors(service, design, ch.id, names, K, cov, sigma))
    return out


def budget_tables(service: ServiceFile) -> tuple[list[list[str]], list[list[str]]]:
    """(stand requirements, tolerance budget) as text cells; see `budget_text`."""
    from strapcal.analysis.stand_requirements import stand_requirements, tolerance_budget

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
