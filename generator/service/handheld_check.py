"""Can a hand-held plan calibrate the device? The semantic checks of `<plan
kind="hand-held">` (Tedaldi, Pretto, Menegatti, ICRA 2014).

The accelerometer triad is fitted from the static faces alone (9 parameters: 3
biases, 3 scales, 3 non-orthogonalities; the frame's 3 rotations are fixed by the
triad itself), the gyro triad from the turns between them (9 gain terms; its biases
from the first static position). So the device has exactly three accelerometer and
three gyro channels on non-coplanar axes; the plan starts at rest, holds at least 10
static faces (one degree of freedom beyond the 9 parameters) and has a turn between
two static positions wherever it has one, at least 5 (10 constraints on 9 gains),
or 10 where the gyros' g-sensitivity (their a_x, a_y, a_z terms) is fitted too: it is,
unless the gyro channels' models drop those terms.
"""

from __future__ import annotations

import numpy as np
from lxml import etree
from strapcal.errors import StrapcalError
from strapcal.service.settings import ServiceFile
from strapcal.service.xmlsafe import where

MIN_STATICS = 10
MIN_TURNS = 5
MIN_TURNS_G = 10  # with the gyros' g-sensitivity: 18 parameters


def nominal_axis(alpha_x: float, alpha_z: float) -> np.ndarray:
    """The unit sensitive axis of eq. (7) from the nominal angles (rad)."""
    sz = np.sin(alpha_z)
    return np.array([np.cos(alpha_z), -sz * np.cos(alpha_x), sz * np.sin(alpha_x)])


def _refuse(plan: etree._Element, path: str, reason: str, line: int = 0) -> None:
    raise StrapcalError(path, f"line {line}" if line else where(plan), reason)


def check_handheld(service: ServiceFile, plan: etree._Element, path: str) -> None:
    """Refuse a hand-held plan or device the hand-held calibration cannot determine."""
    for kind in ("accelerometer", "gyro"):
        chans = [c for c in service.device.channels if c.kind == kind]
        if len(chans) != 3:
            _refuse(plan, path, f"a hand-held plan calibrates a triad: the device has "
                    f"{len(chans)} {kind} channels, not 3")  # fmt: skip
        axes = np.array([nominal_axis(c.alpha_x, c.alpha_z) for c in chans])
        if abs(np.linalg.det(axes)) < 0.1:
            _refuse(plan, path, f"the {kind} channels' nominal axes are (nearly) coplanar")
    other = [c.id for c in service.device.channels if c.kind not in ("accelerometer", "gyro")]
    if other:
        _refuse(plan, path, f"a hand-held plan has no temperature model: channel {other[0]}")
    for cm in service.model.channels:
        if (cm.degree or 1) > 1 or cm.nonlinear or cm.terms:
            _refuse(plan, path, f"channel {cm.channel}: a hand-held plan fits degree 1 only")
        if cm.fixed:  # the triad fit (strapcal.fit.handheld) has no fixed coefficients
            _refuse(
                plan,
                path,
                f"channel {cm.channel}: a hand-held plan cannot fix terms "
                f"({' '.join(n for n, _ in cm.fixed)}); fit them or drop them",
            )
    positions = service.plan.positions
    for p in positions:
        if p.kind in ("dynamic", "rotation"):
            _refuse(plan, path, f"position {p.name}: a hand-held plan has only static and "
                    "turn positions", p.line)  # fmt: skip
    if positions[0].kind != "static":
        _refuse(plan, path, "a hand-held plan starts at rest (a static position): the gyro "
                "biases come from it", positions[0].line)  # fmt: skip
    for k, p in enumerate(positions):
        if p.kind == "turn" and (k + 1 >= len(positions) or positions[k + 1].kind != "static"
                                 or positions[k - 1].kind != "static"):  # fmt: skip
            _refuse(plan, path, f"turn {p.name} must lie between two static positions", p.line)
    statics = sum(p.kind == "static" for p in positions)
    turns = sum(p.kind == "turn" for p in positions)
    if statics < MIN_STATICS:
        _refuse(plan, path, f"a hand-held plan needs at least {MIN_STATICS} static positions "
                f"for the accelerometer's 9 parameters; it has {statics}")  # fmt: skip
    need = MIN_TURNS_G if gyro_g_sensitivity(service, plan, path) else MIN_TURNS
    if turns < need:
        what = "9 gain terms" if need == MIN_TURNS else "9 gain and 9 g-sensitivity terms"
        _refuse(plan, path, f"a hand-held plan needs at least {need} turns for the gyro's "
                f"{what}; it has {turns}")  # fmt: skip


def gyro_g_sensitivity(service: ServiceFile, plan: etree._Element | None = None,
                       path: str = "") -> bool:  # fmt: skip
    """Whether the hand-held fit estimates the gyros' g-sensitivity (their a_x, a_y,
    a_z terms): unless their channel models drop them, as a whole triad."""
    gyros = [c.id for c in service.device.channels if c.kind == "gyro"]
    dropped = [{"a_x", "a_y", "a_z"} <= set(service.model.for_channel(g).drop) for g in gyros]
    partial = [g for g in gyros if {"a_x", "a_y", "a_z"} & set(service.model.for_channel(g).drop)]
    if plan is not None and (any(dropped) != all(dropped) or len(partial) > sum(dropped)):
        _refuse(plan, path, "a hand-held plan fits or drops the gyro triad's g-sensitivity "
                "(a_x a_y a_z) as a whole")  # fmt: skip
    return not all(dropped)


def refuse_handheld(service: ServiceFile, what: str) -> None:
    """Refuse `what` (a stand-based analysis) for a hand-held plan, saying why."""
    if service.plan.kind == "hand-held":
        raise StrapcalError(
            service.path,
            "plan",
            f"{what} needs a stand; a hand-held plan has none (its σ come from "
            "`calibrate`; benchmarks/handheld.py runs its Monte Carlo)",
        )
