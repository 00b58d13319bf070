"""The test plan: expand the compact plan generators into positions.

`<static-grid>`, `<tumble>`, `<dynamic-grid>` and explicit `<position>` elements
are expanded in document order into `Position`s with 1-based indices and unique
names (generated ones: prefix + running number per prefix, "S01", "D01"...).
Body directions ("+x", "+x+y", "+x+y+z") become table angles with the default
kinematics: d = M·[1,0,0] = [cos ψM, sin ψO·sin ψM, cos ψO·sin ψM].
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from lxml import etree
from strapcal.errors import StrapcalError
from strapcal.service import DEFAULT_SEQUENCE, Plan, PlanKind, Position, PositionKind, Stand
from strapcal.service.table_angles import FULL_TURN, check_angle, direction_angles, direction_vector
from strapcal.service.xmlsafe import (
    child,
    local_name,
    opt_quantity,
    quantity,
    quantity_list,
    req_quantity,
    where,
)

# tumble about axis j: the up direction is cos t·u + sin t·v
_TUMBLE_PLANE = {"x": (1, 2), "y": (2, 0), "z": (0, 1)}
_PREFIX = {"static": "S", "dynamic": "D", "rotation": "R", "turn": "T"}
DEFAULT_PLACEMENT = math.radians(2.0)


@dataclass
class _Spec:
    """A position before naming (SI units)."""

    kind: PositionKind
    psi_i: float
    psi_m: float
    psi_o: float
    duration: float
    line: int
    prefix: str
    name: str | None = None
    rate: float = 0.0
    total_angle: float = 0.0
    temperature: float | None = None


def _angles_for(text: str, elem: etree._Element, stand: Stand, path: str) -> tuple[float, float]:
    if stand.sequence != DEFAULT_SEQUENCE:
        raise StrapcalError(
            path,
            where(elem),
            "body directions need the default kinematics "
            "x(O)-y(M)-x(I); give psi-m and psi-o explicitly",
        )
    return direction_angles(direction_vector(text, elem, path))


def _angle(parent: etree._Element, name: str, path: str, default: float) -> float:
    elem = child(parent, name)
    return default if elem is None else check_angle(quantity(elem, "angle", path), elem, path)


def _angles(parent: etree._Element, name: str, path: str) -> tuple[float, ...]:
    elem = child(parent, name)
    if elem is None:
        return (0.0,)
    values = quantity_list(elem, "angle", path)
    if not values:
        raise StrapcalError(path, where(elem), f"<{name}> is empty")
    return tuple(check_angle(v, elem, path) for v in values)


def _dwell(parent: etree._Element, path: str) -> float:
    value = req_quantity(parent, "dwell", "time", path)
    if value <= 0.0:
        raise StrapcalError(path, where(child(parent, "dwell")), "dwell must be positive")
    return value


def _set_temperature(elem: etree._Element, path: str) -> float | None:
    """The set temperature of a generator's positions (K), None where it sets none."""
    return opt_quantity(elem, "temperature", "temperature", path, None)


def _statics(
    elem: etree._Element,
    headings: tuple[float, ...],
    psi_m: float,
    psi_o: float,
    dwell: float,
    temp: float | None,
) -> list[_Spec]:
    """One static position per heading ψ_i (rad) at ψ_m, ψ_o (rad), dwell s, temperature K."""
    prefix = elem.get("prefix", "S")
    return [
        _Spec("static", h, psi_m, psi_o, dwell, elem.sourceline, prefix, temperature=temp)
        for h in headings
    ]


def _static_grid(elem: etree._Element, stand: Stand, path: str) -> list[_Spec]:
    headings, dwell = _angles(elem, "headings", path), _dwell(elem, path)
    temp = _set_temperature(elem, path)
    out = []
    for text in elem.get("directions", "").split():
        psi_m, psi_o = _angles_for(text, elem, stand, path)
        out += _statics(elem, headings, psi_m, psi_o, dwell, temp)
    return out


def _tumble(elem: etree._Element, stand: Stand, path: str) -> list[_Spec]:
    step = check_angle(req_quantity(elem, "step", "angle", path), elem, path)
    n = FULL_TURN / step if step > 0 else 0.0
    if step <= 0 or abs(n - round(n)) > 1e-9:
        raise StrapcalError(path, where(elem), "tumble step must be positive and divide 360 deg")
    if stand.sequence != DEFAULT_SEQUENCE:
        raise StrapcalError(path, where(elem), "a tumble needs the default kinematics")
    headings, dwell = _angles(elem, "headings", path), _dwell(elem, path)
    temp = _set_temperature(elem, path)
    u, v = _TUMBLE_PLANE[elem.get("axis", "x")]
    out = []
    for k in range(int(round(n))):
        d = np.zeros(3)
        d[u], d[v] = math.cos(k * step), math.sin(k * step)
        psi_m, psi_o = direction_angles(d)
        out += _statics(elem, headings, psi_m, psi_o, dwell, temp)
    return out


def _dynamic_grid(elem: etree._Element, stand: Stand, path: str) -> list[_Spec]:
    rates = quantity_list(child(elem, "rates"), "angular-rate", path)
    if not rates or any(r == 0.0 for r in rates):
        raise StrapcalError(path, where(child(elem, "rates")), "<rates> must list nonzero rates")
    heading = _angle(elem, "heading", path, 0.0)
    dwell = opt_quantity(elem, "dwell", "time", path, None)
    turns = int(elem.get("revolutions", "1"))
    temp = _set_temperature(elem, path)
    out = []
    for text in elem.get("directions", "").split():
        psi_m, psi_o = _angles_for(text, elem, stand, path)
        for rate in rates:
            t = dwell if dwell is not None else turns * FULL_TURN / abs(rate)
            out.append(
                _Spec(
                    "dynamic",
                    heading,
                    psi_m,
                    psi_o,
                    t,
                    elem.sourceline,
                    elem.get("prefix", "D"),
                    rate=rate,
                    temperature=temp,
                )
            )
    return out


def _position(elem: etree._Element, stand: Stand, path: str) -> list[_Spec]:
    kind = elem.get("kind", "static")
    if elem.get("direction") is not None:
        if child(elem, "psi-m") is not None or child(elem, "psi-o") is not None:
            raise StrapcalError(path, where(elem), "give either direction or psi-m/psi-o, not both")
        psi_m, psi_o = _angles_for(elem.get("direction", ""), elem, stand, path)
    else:
        psi_m, psi_o = _angle(elem, "psi-m", path, 0.0), _angle(elem, "psi-o", path, 0.0)
    spec = _Spec(
        kind,
        _angle(elem, "psi-i", path, 0.0),
        psi_m,
        psi_o,
        0.0,
        elem.sourceline,
        _PREFIX[kind],
        name=elem.get("name"),
        temperature=_set_temperature(elem, path),
    )
    if kind == "dynamic":
        spec.rate = opt_quantity(elem, "rate", "angular-rate", path, 0.0) or 0.0
        if spec.rate == 0.0:
            raise StrapcalError(path, where(elem), "a dynamic position needs a nonzero <rate>")
        if elem.get("revolutions") is not None and child(elem, "dwell") is None:
            spec.duration = int(elem.get("revolutions", "1")) * FULL_TURN / abs(spec.rate)
            return [spec]
    if kind == "rotation":
        spec.total_angle = opt_quantity(elem, "total-angle", "angle", path, 0.0) or 0.0
        if spec.total_angle == 0.0:
            raise StrapcalError(
                path, where(elem), "a rotation position needs a nonzero <total-angle>"
            )
    spec.duration = _dwell(elem, path)
    return [spec]


_GENERATORS = {
    "static-grid": _static_grid,
    "tumble": _tumble,
    "dynamic-grid": _dynamic_grid,
    "position": _position,
}


def _name(specs: list[_Spec], path: str) -> tuple[Position, ...]:
    counts: dict[str, int] = {}
    for s in specs:
        if s.name is None:
            counts[s.prefix] = counts.get(s.prefix, 0) + 1
    width = {p: max(2, len(str(n))) for p, n in counts.items()}
    running: dict[str, int] = {}
    seen: dict[str, int] = {}
    out = []
    for index, s in enumerate(specs, start=1):
        name = s.name
        if name is None:
            running[s.prefix] = running.get(s.prefix, 0) + 1
            name = f"{s.prefix}{running[s.prefix]:0{width[s.prefix]}d}"
        if name in seen:
            raise StrapcalError(
                path,
                f"line {s.line}",
                f"duplicate position name {name!r} (first at line {seen[name]})",
            )
        seen[name] = s.line
        out.append(
            Position(
                index,
                name,
                s.kind,
                s.psi_i,
                s.psi_m,
                s.psi_o,
                s.duration,
                s.rate,
                s.total_angle,
                s.temperature,
                s.line,
            )
        )
    return tuple(out)


def expand_plan(plan: etree._Element, stand: Stand, path: str) -> Plan:
    """The Plan of a validated <plan> element: positions in document order, SI units."""
    settle = opt_quantity(plan, "settle-time", "time", path, 0.0) or 0.0
    if settle < 0.0:
        raise StrapcalError(path, where(plan), "settle-time must not be negative")
    specs: list[_Spec] = []
    for elem in plan:
        if isinstance(elem.tag, str) and local_name(elem) in _GENERATORS:
            specs += _GENERATORS[local_name(elem)](elem, stand, path)
    if not specs:
        raise StrapcalError(path, where(plan), "the plan has no positions")
    kind: PlanKind = "hand-held" if plan.get("kind") == "hand-held" else "table"
    placement = opt_quantity(plan, "placement-error", "angle", path, DEFAULT_PLACEMENT)
    for s in specs:
        if s.kind == "turn" and kind != "hand-held":
            raise StrapcalError(
                path, f"line {s.line}", 'a turn position needs <plan kind="hand-held">'
            )
    if placement is None or placement <= 0.0:
        raise StrapcalError(path, where(plan), "placement-error must be positive")
    return Plan(_name(specs, path), settle, kind, placement if kind == "hand-held" else 0.0)
