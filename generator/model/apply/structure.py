"""The apply model's structure: what a device *type* fixes before any unit is
calibrated (channels, features, unknowns, admissible masks, the limits the
service file sets). The generated apply routine is made from this alone, so a
recalibration changes only the per-unit table (`strapcal.codegen.table`).

Admissibility of a mask is decided on the nominal geometry (each channel's
nominal axis, eq. 7) with the rule of `build.admissible`: two nominally
parallel axes never count as determining a direction, whatever misalignment a
unit happens to have.
"""

from __future__ import annotations

import hashlib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from strapcal.model.apply.limits import chi2_thresholds, input_ranges
from strapcal.service.features import GROUPS, INPUTS, parse_feature

# Which inputs each channel kind senses (SPEC §3), as in `build.SENSED`.
_SENSED: dict[str, str] = {"accelerometer": "a", "gyro": "w", "temperature": "T"}


@dataclass(frozen=True)
class NominalChannel:
    """One channel as the device type defines it: id, kind, nominal axis angles
    (rad, eq. 7; unused for temperature) and every feature a unit of the type
    may have (the superset: the highest degree the service file allows)."""

    id: str
    kind: str
    alpha_x: float
    alpha_z: float
    features: tuple[str, ...]


@dataclass(frozen=True)
class ApplyStructure:
    """The device type's apply structure (no fitted value in it).

    `features[c]`: channel c's feature names (superset over units). `masks`:
    the admissible masks on the nominal geometry, the all-healthy one first.
    `output_range` (U, SI) and `auxiliary_range` (A, SI): from the plan's
    largest inputs (`limits.input_ranges`); `chi2_threshold[d - 1]` for d
    redundant channels (`limits.FALSE_ALARM`). `redundant`: C > U.
    """

    channels: tuple[str, ...]
    kinds: tuple[str, ...]
    features: tuple[tuple[str, ...], ...]
    unknowns: tuple[str, ...]
    auxiliary: tuple[str, ...]
    masks: tuple[int, ...]
    gauss_newton_steps: int
    redundant: bool
    output_range: tuple[float, ...]
    auxiliary_range: tuple[float, ...]
    chi2_threshold: tuple[float, ...]


def nominal_axis(alpha_x: float, alpha_z: float) -> np.ndarray:
    """Unit sensitivity axis of the paper's angles (eq. 7): α_Z from body x,
    α_X about it from −y towards z (x: α_Z 0; y: (180°, 90°); z: (90°, 90°))."""
    return np.array(
        [np.cos(alpha_z), -np.sin(alpha_z) * np.cos(alpha_x), np.sin(alpha_z) * np.sin(alpha_x)]
    )


def nominal_linear_block(channels: Sequence[NominalChannel], unknowns: Sequence[str]) -> np.ndarray:
    """L (C × U) of a unit exactly at nominal: each channel's unit axis on the
    unknowns of the quantity it senses, 1 for a temperature channel on T, and 0
    for every first-power feature the channel lacks."""
    L = np.zeros((len(channels), len(unknowns)))
    for c, ch in enumerate(channels):
        group = _SENSED[ch.kind]
        axis = nominal_axis(ch.alpha_x, ch.alpha_z) if group != "T" else np.ones(1)
        linear = {parse_feature(f).exponents.index(1) for f in ch.features if _degree(f) == 1}
        for i, k in enumerate(GROUPS[group]):
            if INPUTS[k] in unknowns and k in linear:
                L[c, unknowns.index(INPUTS[k])] = axis[i]
    return L


def _degree(name: str) -> int:
    return parse_feature(name).degree


def structure_inputs(
    channels: Sequence[NominalChannel],
) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """(unknowns, auxiliary) in INPUTS order: what the channels sense, and what
    their features use beyond that."""
    sensed = {k for ch in channels for k in GROUPS[_SENSED[ch.kind]]}
    used = {
        k
        for ch in channels
        for f in ch.features
        for k, e in enumerate(parse_feature(f).exponents)
        if e
    }
    return (
        tuple(INPUTS[k] for k in sorted(sensed)),
        tuple(INPUTS[k] for k in sorted(used - sensed)),
    )


def make_structure(
    channels: Sequence[NominalChannel],
    gauss_newton_steps: int,
    masks: Sequence[int],
    magnitude: Mapping[str, float],
) -> ApplyStructure:
    """The structure of `channels` with the admissible `masks` (the caller's
    `build.admissible` on the nominal block) and the plan's largest input per
    quantity `magnitude` ({"a": m/s², "w": rad/s, "T": K})."""
    unknowns, auxiliary = structure_inputs(channels)
    C = len(channels)
    return ApplyStructure(
        channels=tuple(ch.id for ch in channels),
        kinds=tuple(ch.kind for ch in channels),
        features=tuple(tuple(ch.features) for ch in channels),
        unknowns=unknowns,
        auxiliary=auxiliary,
        masks=tuple(masks),
        gauss_newton_steps=gauss_newton_steps,
        redundant=C > len(unknowns),
        output_range=input_ranges(unknowns, magnitude),
        auxiliary_range=input_ranges(auxiliary, magnitude),
        chi2_threshold=chi2_thresholds(C - len(unknowns)),
    )


def type_hash(structure: ApplyStructure) -> bytes:
    """SHA-256 (32 bytes) of the structure's canonical text: every field, reals
    as their exact hex (float.hex), so two service files that define the same
    apply routine share the hash and any difference in it changes the hash."""

    def real(v: float) -> str:
        return float(v).hex()

    s = structure
    text = "\n".join(
        [
            "strapcal-apply-structure 1",
            "channels " + " ".join(f"{i}:{k}" for i, k in zip(s.channels, s.kinds)),
            *("features " + " ".join(f) for f in s.features),
            "unknowns " + " ".join(s.unknowns),
            "auxiliary " + " ".join(s.auxiliary),
            "masks " + " ".join(str(m) for m in s.masks),
            f"gauss-newton-steps {s.gauss_newton_steps}",
            "output-range " + " ".join(real(v) for v in s.output_range),
            "auxiliary-range " + " ".join(real(v) for v in s.auxiliary_range),
            "chi2-threshold " + " ".join(real(v) for v in s.chi2_threshold),
        ]
    )
    return hashlib.sha256(text.encode("utf-8")).digest()
