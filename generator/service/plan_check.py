"""Can the plan determine the model? The semantic checks of a loaded plan.

A plan passes the XSD and still may leave coefficients undetermined: gyros without
any rotation, too few distinct up-directions or body rates for the degree asked
for, more features than positions. `check_plan` refuses such a plan with the reason.
"""

from __future__ import annotations

import itertools

import numpy as np
from lxml import etree
from strapcal.errors import StrapcalError
from strapcal.service import ChannelModel, Position, ServiceFile
from strapcal.service.features import feature_set
from strapcal.service.handheld_check import check_handheld
from strapcal.service.table_angles import body_up
from strapcal.service.xmlsafe import where


def _monomials(points: np.ndarray, degree: int) -> np.ndarray:
    """Every monomial of degree 1..`degree` of the 3-vectors `points` (n, 3)."""
    cols = [
        np.prod(points[:, list(combo)], axis=1)
        for d in range(1, degree + 1)
        for combo in itertools.combinations_with_replacement(range(3), d)
    ]
    return np.column_stack(cols)


def _determined(points: np.ndarray, degree: int) -> bool:
    """True if the polynomial of `degree` (no constant) in a 3-vector is identifiable
    from its values at `points`: full column rank of the column-scaled monomials."""
    if points.shape[0] == 0:
        return False
    X = _monomials(points, degree)
    norms = np.linalg.norm(X, axis=0)
    if X.shape[0] < X.shape[1] or not np.all(norms > 0.0):
        return False
    s = np.linalg.svd(X / norms, compute_uv=False)
    return bool(s[-1] > 1e-9 * s[0])


def _mean_rate(p: Position) -> float:
    return p.rate if p.kind == "dynamic" else p.total_angle / p.duration


def _group_degree(group: str, cm: ChannelModel) -> int:
    """The degree the channel asks for in input group `group` (1: linear only)."""
    if cm.terms is not None:  # explicit terms: only the linear part is checked by rank
        return 1
    return (cm.degree or cm.max_degree) if group in cm.nonlinear else 1


def _need(ok: bool, plan: etree._Element, path: str, reason: str) -> None:
    if not ok:
        raise StrapcalError(path, where(plan), f"the plan cannot determine the model: {reason}")


def check_section_dwells(service: ServiceFile, plan_elem: etree._Element, path: str) -> None:
    """Refuse a rotation position whose section (sample range of a "sections" layout)
    and plan dwell disagree by more than 1.5 sample periods: its rate is
    total angle ÷ dwell, so a wrong dwell would scale every gyro reading of it."""
    fs = service.interface.sample_rate
    ranges = {name: count for name, _, count in service.interface.layout.ranges}
    for p in service.plan.positions:
        if p.kind != "rotation" or p.name not in ranges:
            continue
        section = ranges[p.name] / fs
        if abs(section - p.duration) > 1.5 / fs:
            raise StrapcalError(
                path,
                f"line {p.line}: position {p.name}" if p.line else where(plan_elem),
                f"rotation section of {ranges[p.name]} samples is {section:g} s at "
                f"{fs:g} Hz but the plan's dwell is {p.duration:g} s: the turn rate "
                "(total angle ÷ dwell) would be wrong; make the dwell the section's length",
            )


def check_plan(service: ServiceFile, plan_elem: etree._Element, path: str) -> None:
    """Refuse a plan that cannot determine the model the service file asks for."""
    if service.plan.kind == "hand-held":
        check_handheld(service, plan_elem, path)
        return
    check_section_dwells(service, plan_elem, path)
    plan, stand = service.plan, service.stand
    statics = [p for p in plan.positions if p.kind == "static"]
    moving = [p for p in plan.positions if p.kind != "static"]
    gyros = [ch.id for ch in service.device.channels if ch.kind == "gyro"]
    _need(
        not gyros or bool(moving),
        plan_elem,
        path,
        f"gyro channels {', '.join(gyros)} need a dynamic or rotation position; the plan has none",
    )
    ups = np.array([body_up(stand, p) for p in statics]).reshape(-1, 3)
    rates = np.array([body_up(stand, p) * _mean_rate(p) for p in moving]).reshape(-1, 3)
    temperature = any(p.temperature is not None for p in plan.positions)
    for ch in service.device.channels:
        if ch.kind == "temperature":
            continue
        cm = service.model.for_channel(ch.id)
        da, dw = _group_degree("a", cm), _group_degree("w", cm)
        if ch.kind == "accelerometer" or da > 1:
            faces = len(np.unique(ups.round(9), axis=0))
            _need(
                _determined(ups, da),
                plan_elem,
                path,
                f"channel {ch.id} needs degree {da} in "
                f"acceleration but the static positions have only {faces} "
                "distinct up-directions; add static positions at other faces, edges or corners",
            )
        if ch.kind == "gyro" or dw > 1:
            distinct = len(np.unique(rates.round(9), axis=0))
            _need(
                _determined(rates, dw),
                plan_elem,
                path,
                f"channel {ch.id} needs degree {dw} in "
                f"rate but the plan has only {distinct} distinct body rates (direction x rate); "
                "add dynamic positions at more body directions (edges, corners) or rates",
            )
        n_feat = len(
            feature_set(cm.degree or cm.max_degree, cm.nonlinear, cm.terms, temperature, cm.drop)
        ) - len(cm.fixed)  # fixed terms are not estimated
        _need(
            n_feat <= len(plan.positions),
            plan_elem,
            path,
            f"channel {ch.id} has {n_feat} "
            f"features but the plan only {len(plan.positions)} positions",
        )
