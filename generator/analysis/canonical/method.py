"""The canonical (strict-formula) calibration, canonical.md: every accelerometer and
gyro channel through the formulas of `strapcal.analysis.canonical.formulas`, on the
position means of the canonical subset, with the linear-model checks.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
from strapcal.analysis.canonical.formulas import (
    NUMPY_LIB,
    CanonicalInputs,
    accelerometer_row,
    alpha_x_fallback,
    canonical_inputs,
    face_means,
    gyro_row,
    physical_view,
    stand_values,
)
from strapcal.analysis.canonical.positions import CanonicalSubset
from strapcal.errors import StrapcalError
from strapcal.service import Channel, Device, Stand


@dataclass(frozen=True)
class CanonicalChannel:
    """The canonical result of one channel.

    `k_row` [K1, K_a, K_ω] (reading units per SI input, K_ROW_NAMES); `physical`
    (PHYSICAL_NAMES, SI; α_X NaN where undefined); `checks` in reading units: for
    accelerometers the square-law tumble terms (A90 + A270 − A0 − A180)/2, for gyros
    [D+ + D−]/2 − S(face); `positions_used` how many position means entered.
    """

    channel: str
    kind: str
    k_row: tuple[float, ...]
    physical: dict[str, float]
    checks: dict[str, float]
    positions_used: int


@dataclass(frozen=True)
class CanonicalResult:
    """All channels' canonical results; `used` kind → "24 of 217"; `inputs` the
    nominal inputs the formulas used; `notes` anything the protocol should say."""

    channels: tuple[CanonicalChannel, ...]
    used: dict[str, str]
    inputs: CanonicalInputs
    stand: dict[str, float]
    notes: tuple[str, ...]

    def channel(self, channel_id: str) -> CanonicalChannel:
        """The result of `channel_id`; KeyError if it was not calibrated."""
        for ch in self.channels:
            if ch.channel == channel_id:
                return ch
        raise KeyError(channel_id)


def _labels_for(kind: str, subset: CanonicalSubset) -> list[str]:
    static = [p.label for p in subset.static]
    return static if kind == "accelerometer" else static + [p.label for p in subset.dynamic]


def _label_means(
    kind: str, c: int, subset: CanonicalSubset, means: Mapping[str, np.ndarray], source: str
) -> dict[str, float]:
    """Channel c's mean at each canonical label, checked for presence and finiteness."""
    by_label = {p.label: p.position for p in (*subset.static, *subset.dynamic)}
    out = {}
    for label in _labels_for(kind, subset):
        name = by_label[label]
        if name not in means:
            raise StrapcalError(source, f"position {name}", f"no mean for canonical {label}")
        v = np.asarray(means[name], dtype=float).reshape(-1)
        if c >= v.shape[0] or not np.isfinite(v[c]):
            raise StrapcalError(
                source, f"position {name}", f"no finite mean of channel {c + 1} (canonical {label})"
            )
        out[label] = float(v[c])
    return out


def _checks(
    kind: str, y: dict[str, float], K: list[float], inp: CanonicalInputs
) -> dict[str, float]:
    """Linear-model checks: zero in a linear, lever-arm-free model."""
    faces = face_means(y, inp)
    if kind == "accelerometer":
        j = int(np.argmax(np.abs(K[1:4])))
        ax = "xyz"
        pair = lambda k: faces["+" + ax[k]] + faces["-" + ax[k]]  # noqa: E731
        return {f"tumble {ax[j]}/{ax[k]}": (pair(k) - pair(j)) / 2 for k in range(3) if k != j}
    out = {}
    for p in inp.pairs:
        out[f"D± {p.face}"] = (y[p.plus] + y[p.minus]) / 2 - faces[p.face]
    return out


def _calibrate_channel(
    ch: Channel,
    c: int,
    subset: CanonicalSubset,
    means: Mapping[str, np.ndarray],
    s: dict[str, float],
    inp: CanonicalInputs,
    source: str,
) -> tuple[CanonicalChannel, str | None]:
    """One channel's K row, physical view and checks; a note where α_X is undefined."""
    if ch.kind == "gyro" and not subset.pairs():
        raise StrapcalError(source, "test plan", f"gyro channel {ch.id} needs turning positions")
    y = _label_means(ch.kind, c, subset, means, source)
    K = accelerometer_row(y, s, inp) if ch.kind == "accelerometer" else gyro_row(y, s, inp)
    fixed = alpha_x_fallback(K, ch.kind, ch)
    phys = {k: float(v) for k, v in physical_view(K, ch.kind, NUMPY_LIB, fixed).items()}
    note = None
    if fixed is not None:
        phys["alpha_x"] = float("nan")
        note = f"{ch.id}: axis along body x, α_X undefined (frame uses nominal α_X)"
    return CanonicalChannel(
        ch.id, ch.kind, tuple(float(k) for k in K), phys, _checks(ch.kind, y, K, inp), len(y)
    ), note


def canonical_calibration(
    device: Device,
    stand: Stand,
    subset: CanonicalSubset,
    means: Mapping[str, np.ndarray],
    rates_used: Mapping[str, float] | None = None,
    *,
    chi: float = 1.0,
    source: str = "",
) -> CanonicalResult:
    """Strict-formula calibration of every accelerometer and gyro channel of `device`.

    `means`: plan position name → (C,) mean reading of each channel in device order
    (reading units). `rates_used`: position name → realised mean turning rate, rad/s
    (default: commanded). `chi` the nominal rotation-angle factor. Temperature
    channels are not part of the canonical method and are left out.
    """
    inp = canonical_inputs(stand, subset, rates_used)
    s = stand_values(stand, subset, chi)
    done = [
        _calibrate_channel(ch, c, subset, means, s, inp, source)
        for c, ch in enumerate(device.channels)
        if ch.kind in ("accelerometer", "gyro")
    ]
    channels = tuple(d[0] for d in done)
    used = {
        kind: f"{n} of {subset.plan_size}"
        for kind, n in (
            ("accelerometer", len(subset.static)),
            ("gyro", len(subset.static) + len(subset.dynamic)),
        )
        if any(ch.kind == kind for ch in channels)
    }
    return CanonicalResult(channels, used, inp, s, tuple(d[1] for d in done if d[1]))
