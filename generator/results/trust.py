"""Trust nothing a results file says that its own values contradict.

`checked_results` is what every consumer of a results file (protocol, docs,
codegen, the Python API) calls instead of reading it blindly: the seal must match
(`strapcal.results.seal`), every parameter's pass/fail must follow from its
estimate, nominal and tolerance (`strapcal.results.rule`), each channel's and the
overall verdict from those, the physical parameters from the fitted K row, and the
apply model from the fitted rows. A mismatch is a StrapcalError; with
`accept_edited(True)` (the CLI's --accept-edited) the results come back with the
recomputed verdict and an "EDITED" mark in the device type and the provenance, so
that every page and file made from them shows it.
"""

from __future__ import annotations

import dataclasses
import math
import os
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from strapcal.errors import StrapcalError
from strapcal.results import Results, Verdict
from strapcal.results.rule import passes, verdict_from
from strapcal.results.seal import seal_problem
from strapcal.results.structure import structure_problems

if TYPE_CHECKING:
    from strapcal.model.apply.spec import MaskTable

_ACCEPT = {"edited": False}
# The apply tables as recomputed from the fitted rows and as stored agree to this, in
# the equilibrated form of `_same_table`: tables written by another machine's LAPACK
# kernel without the equilibration (before 2026-12) differ by ≤ 8e-9 there (bib), and a
# change below 1e-7 of a table's scale moves no apply output by more than 1e-7 of its
# full scale. Anything larger was not computed from these rows.
TABLE_TOL = 1e-7
_LINEAR = ("1", "a_x", "a_y", "a_z", "w_x", "w_y", "w_z")
EDITED = "EDITED"
_ACCEPT_HINT = "--accept-edited renders it marked EDITED"


def accept_edited(flag: bool) -> None:
    """Let `checked_results` return edited results (marked EDITED) instead of refusing."""
    _ACCEPT["edited"] = bool(flag)


def recomputed_verdict(r: Results) -> Verdict:
    """The verdict that follows from the parameter values and tolerances of `r`."""
    return verdict_from(
        [
            (f.channel, [(p.name, passes(p.value, p.nominal, p.tolerance)) for p in f.parameters])
            for f in r.fits
        ]
    )


def _word(passed: bool | None) -> str:
    return "no verdict" if passed is None else "PASS" if passed else "FAIL"


def _verdict_problems(r: Results) -> list[str]:
    out = []
    for f in r.fits:
        for p in f.parameters:
            want = passes(p.value, p.nominal, p.tolerance)
            if p.passed != want:
                out.append(
                    f"channel {f.channel} {p.name} = {p.value!r} (nominal {p.nominal!r}, "
                    f"tolerance {p.tolerance!r}) is marked passed={p.passed} but the rule "
                    f"gives {want}"
                )
    if r.verdict != recomputed_verdict(r):
        out.append(
            f"the verdict says {_word(r.verdict.passed)} but the parameters "
            f"give {_word(recomputed_verdict(r).passed)} (or differ per channel)"
        )
    return out


def _close(a: float, b: float) -> bool:
    return (math.isnan(a) and math.isnan(b)) or math.isclose(a, b, rel_tol=1e-7, abs_tol=1e-12)


def _view(kind: str, k: np.ndarray) -> dict[str, float]:
    """μ, β, α_X, α_Z of a linear K row [K1, K_a, K_ω] (SPEC §3): β = 1/‖K_u‖,
    e = β·K_u, μ = −β·K1, α_Z = acos(e_x), α_X = atan2(e_z, −e_y) (u = a or ω)."""
    ku = k[1:4] if kind == "accelerometer" else k[4:7]
    norm = float(np.linalg.norm(ku))
    if not np.isfinite(norm) or norm == 0.0:
        return {}
    beta = 1.0 / norm
    e = beta * ku
    return {
        "mu": -beta * float(k[0]),
        "beta": beta,
        "alpha_z": float(np.arccos(np.clip(e[0], -1.0, 1.0))),
        "alpha_x": float(np.arctan2(e[2], -e[1])),
    }


def _parameter_problems(r: Results) -> list[str]:
    """μ, β, α_X, α_Z must be the view of the fitted K row (eq. 7-8), at the T_ref the
    header records where the row has temperature features (strapcal.model.reference_row)."""
    from strapcal.model.physical import angle_deviation
    from strapcal.model.reference_row import row_at

    ref = r.header.parameters_temperature
    t_ref = None if ref is None else ref.value
    out = []
    for f in r.fits:
        if f.kind not in ("accelerometer", "gyro") or not set(_LINEAR) <= set(f.features):
            continue
        k, _ = row_at(f.features, f.coefficients, None, t_ref)
        view = _view(f.kind, k)
        for p in f.parameters:
            if p.name not in view:
                continue
            v = view[p.name]
            if p.name.startswith("alpha"):
                v = p.nominal + angle_deviation(v, p.nominal)
            if not _close(v, p.value):
                out.append(
                    f"channel {f.channel} {p.name} = {p.value!r} but its fitted K row gives {v!r}"
                )
    return out


def _apply_problems(r: Results) -> list[str]:
    """The apply model must be the one the fitted rows give: its inputs from the
    structure of the fitted channels (`build_structure`, no fitted value and no
    limit involved), its mask tables from the fitted rows (`unit_masks`)."""
    from strapcal.model.apply.build import column_scales, linear_block, nominal_masks, unit_masks
    from strapcal.model.apply.spec import ApplyRow
    from strapcal.model.apply.structure import NominalChannel, structure_inputs

    m = r.apply_model
    rows = [ApplyRow(f.channel, f.features, f.coefficients) for f in r.fits]
    mine = {row.channel: row for row in m.rows}
    for row in rows:
        if mine.get(row.channel) != row:
            return [f"the apply model's row of channel {row.channel} is not its fitted K row"]
    nominal = [
        NominalChannel(f.channel, f.kind, f.nominal_alpha_x, f.nominal_alpha_z, f.features)
        for f in r.fits
    ]
    try:
        # The limits are not compared here (a results file alone does not carry
        # the plan's inputs): the structure's checks and inputs without them.
        nominal_masks(nominal, m.gauss_newton_steps, "results")
        inputs = structure_inputs(nominal)
        _, unknowns, auxiliary, masks = unit_masks(
            [(f.channel, f.kind) for f in r.fits], rows, "results"
        )
    except StrapcalError as err:
        return [f"the fitted rows give no apply model ({err.reason})"]
    same = (
        tuple(f.channel for f in r.fits),
        *inputs,
        len(nominal) > len(inputs[0]),
        unknowns,
        auxiliary,
    ) == (m.channels, m.unknowns, m.auxiliary, m.redundant, m.unknowns, m.auxiliary) and [
        t.mask for t in masks
    ] == [t.mask for t in m.masks]
    if same:
        L = linear_block(rows, m.unknowns)
        same = all(_same_table(a, b, column_scales(a.mask, L)) for a, b in zip(masks, m.masks))
    return [] if same else ["the apply model's tables are not those of the fitted rows"]


def _same_table(mine: MaskTable, stored: MaskTable, scale: np.ndarray) -> bool:
    """True if the `stored` pseudo-inverse is the recomputed one (`mine`) to TABLE_TOL,
    compared as D⁻¹·P, `scale` = D⁻¹ (strapcal.model.apply.build.column_scales): the
    pseudo-inverse of the column-equilibrated L, dimensionless and O(1/σ_min), where
    a kernel's rounding is ε·κ of the geometry on every entry alike."""
    a = np.array(mine.pinv, dtype=float)
    try:
        b = np.array(stored.pinv, dtype=float)
    except ValueError:  # ragged rows
        return False
    if a.shape != b.shape or not np.all(np.isfinite(b)):
        return False
    sa, sb = a * scale[:, None], b * scale[:, None]
    return bool(np.max(np.abs(sa - sb), initial=0.0) <= TABLE_TOL * max(np.max(np.abs(sa)), 1.0))


def consistency_problems(r: Results) -> list[str]:
    """Everything in `r` that its own values contradict (empty if nothing)."""
    out: list[str] = []
    from strapcal.results.trust_budget import budget_problems

    for check in (_verdict_problems, _parameter_problems, _apply_problems, budget_problems):
        try:
            with np.errstate(all="ignore"):
                out += check(r)
        except (ValueError, IndexError, TypeError, ZeroDivisionError, np.linalg.LinAlgError):
            # Lengths that disagree (features against coefficients, ragged tables).
            out.append(f"its {check.__name__.strip('_').split('_')[0]} data do not fit together")
    return out


def mark_edited(r: Results, problems: list[str]) -> Results:
    """`r` with the recomputed verdict and the EDITED mark where every output shows it."""
    h = r.header
    device = dataclasses.replace(h.device, type=f"[{EDITED}] {h.device.type}")
    why = "; ".join(problems)[:500]
    header = dataclasses.replace(h, device=device, created_from=f"{EDITED}: {why}")
    return dataclasses.replace(r, header=header, verdict=recomputed_verdict(r))


def checked_results(data: bytes, name: str) -> Results:
    """The results in the bytes of a results file, after checking its seal and its
    consistency (see the module docstring). `name` names the file in messages."""
    from strapcal.results.read import parse_checked, parse_safe, results_from_root

    # The seal first: it is cheap, and an edited file need not reach the schema.
    problems = [p for p in (seal_problem(parse_safe(data, name)),) if p]
    if problems and not _ACCEPT["edited"]:
        raise StrapcalError(name, "", f"refused: {problems[0]}. {_ACCEPT_HINT}")
    root = parse_checked(data, name)
    r = results_from_root(root, name)
    broken = structure_problems(r)
    if broken:  # no rendering can show a value in an unknown unit or a σ of √(−1): not EDITED
        raise StrapcalError(name, "", "refused: " + "; ".join(broken[:3]))
    problems += consistency_problems(r)
    if not problems:
        return r
    if not _ACCEPT["edited"]:
        raise StrapcalError(
            name,
            "",
            "refused: "
            + "; ".join(problems[:3])
            + (f" (and {len(problems) - 3} more)" if len(problems) > 3 else "")
            + f". {_ACCEPT_HINT}",
        )
    return mark_edited(r, problems)


def load_checked(path: str | os.PathLike[str]) -> Results:
    """`checked_results` of the file at `path`."""
    name = str(path)
    try:
        data = Path(path).read_bytes()
    except OSError as exc:
        raise StrapcalError(name, "", f"cannot read results: {exc.strerror or exc}") from exc
    return checked_results(data, name)
