"""The canonical subset of a test plan (canonical.md, "Positions").

Positions are recognised by their *inputs*, not by angle values: the body
direction that points up, d = M·[1,0,0] with the stand's own kinematics, and the
heading ψI. So a plan written for another axis sequence is still understood.

Labels: S1–S24 are the faces +x, −x, +y, −y, +z, −z (canonical.md's table order),
each at headings 0/90/180/270° (S1 = +x at 0°, S2 = +x at 90°, …, S24 = −z at 270°).
D1/D2 are face +x up at +Ω_c / −Ω_c, D3/D4 face +y, D5/D6 face +z; the optional
D7–D12 are −x, −y, −z likewise. Where a plan holds a slot twice, the first
position in plan order is taken.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal, cast

import numpy as np
from strapcal.errors import StrapcalError
from strapcal.model.kinematics import orientation, rate_of, whole_revolutions
from strapcal.service import Plan, Position, Stand

FACES: tuple[str, ...] = ("+x", "-x", "+y", "-y", "+z", "-z")
HEADINGS_DEG: tuple[int, ...] = (0, 90, 180, 270)
DYNAMIC_FACES: tuple[str, ...] = ("+x", "+y", "+z", "-x", "-y", "-z")
DEFAULT_TOLERANCE = np.radians(0.01)


@dataclass(frozen=True)
class CanonicalPosition:
    """One slot of the canonical scheme filled by a plan position.

    `label` "S1".."S24" or "D1".."D12"; `position` the plan position's name;
    `face` "+x".."-z"; `heading` the nominal heading, rad (static; 0 for turning);
    `rate` the commanded signed inner-axis rate, rad/s (0 for static);
    `source` the plan position itself (its angles feed the inputs).
    """

    label: str
    position: str
    face: str
    heading: float
    rate: float
    source: Position


@dataclass(frozen=True)
class CanonicalSubset:
    """The canonical positions found in a plan.

    `static`: S1–S24 in label order. `dynamic`: D1–D6 and any complete D7–D12
    pairs, in label order (empty if not required). `omega_c` |Ω_c| rad/s of the
    turning pairs; `turning_kind` "dynamic" (commanded rate) or "rotation" (by a
    known angle, the alternative of canonical.md); `plan_size` positions in the plan.
    """

    static: tuple[CanonicalPosition, ...]
    dynamic: tuple[CanonicalPosition, ...]
    omega_c: float
    turning_kind: Literal["dynamic", "rotation", "none"]
    plan_size: int

    def faces(self, face: str) -> tuple[CanonicalPosition, ...]:
        """The static positions with `face` up (four headings)."""
        return tuple(p for p in self.static if p.face == face)

    def pairs(self) -> tuple[tuple[CanonicalPosition, CanonicalPosition], ...]:
        """The turning pairs (+Ω_c, −Ω_c), D1/D2 first."""
        return tuple(zip(self.dynamic[0::2], self.dynamic[1::2]))


def _face_of(d: np.ndarray, tol: float) -> str | None:
    """The face whose outward axis is within `tol` rad of the up direction `d`."""
    j = int(np.argmax(np.abs(d)))
    if np.arccos(min(1.0, abs(float(d[j])))) > tol:
        return None
    return ("+" if d[j] > 0 else "-") + "xyz"[j]


def _heading_of(psi_i: float, tol: float) -> int | None:
    """The canonical heading (deg) that ψI is within `tol` of, wrapping at 360°."""
    for h in HEADINGS_DEG:
        diff = (psi_i - np.radians(h) + np.pi) % (2.0 * np.pi) - np.pi
        if abs(diff) <= tol:
            return h
    return None


def _up_directions(stand: Stand, positions: tuple[Position, ...]) -> np.ndarray:
    """d = M·[1,0,0] for every position at its start angles, (n, 3)."""
    psi = np.array([[p.psi_i, p.psi_m, p.psi_o] for p in positions]).reshape(-1, 3)
    return orientation(stand, psi[:, 0], psi[:, 1], psi[:, 2])[:, :, 0]


def _static_slots(plan: Plan, ups: np.ndarray, tol: float) -> dict[tuple[str, int], Position]:
    """(face, heading°) → the first static position in plan order that fills it."""
    slots: dict[tuple[str, int], Position] = {}
    for p, d in zip(plan.positions, ups):
        if p.kind != "static":
            continue
        face, heading = _face_of(d, tol), _heading_of(p.psi_i, tol)
        if face is not None and heading is not None:
            slots.setdefault((face, heading), p)
    return slots


def _turning_groups(
    plan: Plan,
    ups: np.ndarray,
    tol: float,
) -> dict[tuple[str, float], dict[tuple[str, int], Position]]:
    """(kind, |Ω| rounded) → {(face, sign of Ω): first position} over whole turns."""
    groups: dict[tuple[str, float], dict[tuple[str, int], Position]] = {}
    for p, d in zip(plan.positions, ups):
        if p.kind == "static" or rate_of(p) == 0.0 or not whole_revolutions(p):
            continue
        face = _face_of(d, tol)
        if face is None:
            continue
        w = rate_of(p)
        key = (p.kind, float(f"{abs(w):.6g}"))
        groups.setdefault(key, {}).setdefault((face, int(np.sign(w))), p)
    return groups


def _complete(group: dict[tuple[str, int], Position], face: str) -> bool:
    return (face, 1) in group and (face, -1) in group


def _choose_group(
    groups: dict[tuple[str, float], dict[tuple[str, int], Position]],
) -> tuple[tuple[str, float] | None, list[str]]:
    """The best turning group and the +faces it lacks: complete beats incomplete,
    a commanded rate beats a rotation by angle, then the largest |Ω_c|."""
    if not groups:
        return None, list(DYNAMIC_FACES[:3])

    def score(key: tuple[str, float]) -> tuple[int, int, float]:
        n_ok = sum(_complete(groups[key], f) for f in DYNAMIC_FACES[:3])
        return (n_ok, key[0] == "dynamic", key[1])

    best = max(groups, key=score)
    return best, [f for f in DYNAMIC_FACES[:3] if not _complete(groups[best], f)]


def _static_label(face: str, heading: int) -> str:
    return f"S{FACES.index(face) * 4 + HEADINGS_DEG.index(heading) + 1}"


def _dynamic_labels(face: str) -> str:
    k = DYNAMIC_FACES.index(face)
    return f"D{2 * k + 1}/D{2 * k + 2}"


def find_canonical(
    plan: Plan,
    stand: Stand,
    *,
    require_turning: bool = True,
    tolerance: float = DEFAULT_TOLERANCE,
    source: str = "",
) -> CanonicalSubset:
    """The canonical subset of `plan` (S1–S24, D1–D6, optional D7–D12).

    `tolerance` rad on the up direction and the heading (default 0.01°).
    `require_turning` False for a device without gyro channels. Turning positions
    must span whole revolutions; rotation-by-angle positions stand in for D when no
    complete commanded-rate set exists. A plan lacking part of the scheme raises
    StrapcalError listing every missing slot. `source` names the file in messages.
    """
    ups = _up_directions(stand, plan.positions)
    slots = _static_slots(plan, ups, tolerance)
    missing = [
        f"{_static_label(f, h)} (face {f} up, heading {h}°)"
        for f in FACES
        for h in HEADINGS_DEG
        if (f, h) not in slots
    ]
    groups = _turning_groups(plan, ups, tolerance) if require_turning else {}
    key, lacking = _choose_group(groups) if require_turning else (None, [])
    rate_txt = f" = {np.degrees(key[1]):g} °/s" if key else ""
    missing += [
        f"{_dynamic_labels(f)} (face {f} up, ±Ω_c{rate_txt}, whole revolutions)" for f in lacking
    ]
    if missing:
        raise StrapcalError(
            source,
            "test plan",
            "the canonical method needs positions the plan lacks: missing " + "; ".join(missing),
        )
    static = tuple(
        _canonical(_static_label(f, h), slots[(f, h)], f, np.radians(h))
        for f in FACES
        for h in HEADINGS_DEG
    )
    dynamic = _dynamic_subset(groups[key]) if key else ()
    # key[0] is the kind of the turning group's positions: "dynamic" or "rotation".
    turning: Literal["dynamic", "rotation", "none"] = (
        cast(Literal["dynamic", "rotation"], key[0]) if key else "none"
    )
    return CanonicalSubset(static, dynamic, key[1] if key else 0.0, turning, len(plan.positions))


def _canonical(label: str, p: Position, face: str, heading: float) -> CanonicalPosition:
    return CanonicalPosition(label, p.name, face, heading, rate_of(p), p)


def _dynamic_subset(group: dict[tuple[str, int], Position]) -> tuple[CanonicalPosition, ...]:
    """D1–D6 and every complete −face pair (D7–D12), in label order."""
    out: list[CanonicalPosition] = []
    for k, face in enumerate(DYNAMIC_FACES):
        if not _complete(group, face):
            continue
        for n, sign in ((2 * k + 1, 1), (2 * k + 2, -1)):
            out.append(_canonical(f"D{n}", group[(face, sign)], face, 0.0))
    return tuple(out)
