"""Continuous logs: one recording of a whole session, split into static and moving
sections from the data and matched to the plan in order.

Detection (`detect`): the body rate |ω| (nominal gyro scales, the bias the median of
the readings) and the change of the specific force |Δa| per sample, each smoothed
over `smooth` s, give an energy e = max(|ω|/ω_T, |a − ā|/a_T) per sample. A stretch
is static where e stays below 1 and moving where it rises above `high` (> 1,
hysteresis); statics shorter than `min_static` s and motions shorter than
`min_motion` s are merged into their neighbours. Each static's ends are then refined
on the unsmoothed rate: its first and last samples are the outermost ones whose |ω|
stays within 5σ of the static's own rate noise, so a step in rate is found to the
sample.

Matching (`match`): the plan's static positions take the detected statics in order;
a rotation position of the plan takes the motion between its two neighbouring
statics (a motion with no rotation planned there is a transition). Checks: each
static's mean specific force against the position's expected up direction
(`max_tilt`), each rotation's integrated nominal rate against its total angle
(`angle_tolerance`, relative).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from strapcal.errors import StrapcalError
from strapcal.readers import layout
from strapcal.readers.decode import Decoder
from strapcal.service import Position, ServiceFile
from strapcal.service.table_angles import body_up


@dataclass(frozen=True)
class Section:
    """One detected section: samples [first, first + count) of the log, `kind`
    "static" or "motion", and the plan position it was matched to ("" if none)."""

    kind: str
    first: int
    count: int
    position: str = ""


@dataclass(frozen=True)
class Settings:
    """Detection thresholds: rate ω_T rad/s, specific-force change a_T m/s^2 per
    sample, hysteresis ratio, smoothing and minimum durations s."""

    rate_threshold: float = math.radians(3.0)
    accel_threshold: float = 0.5
    high: float = 1.2
    smooth: float = 0.2
    min_static: float = 1.0
    min_motion: float = 0.2
    max_tilt: float = math.radians(25.0)
    angle_tolerance: float = 0.25


def read_log(service: ServiceFile, path: str | Path) -> np.ndarray:
    """Every reading (n, C) of one continuous log in the service file's format."""
    from strapcal.readers import _binary_chunks, _text_chunks
    from strapcal.readers.quality import Tally
    from strapcal.readers.samples import Quality

    p = Path(path)
    if not p.is_file():
        raise StrapcalError(str(p), "", "no such data file")
    iface = service.interface
    whole = Position(0, "log", "static", 0.0, 0.0, 0.0, 0.0)
    skip = iface.text.header_lines if iface.text is not None else 0
    src = layout.Source(whole, p, p.name, p.name, 0, None, 1, skip)
    dec = Decoder(service.device, iface, service.path)
    reader = _binary_chunks if iface.binary is not None else _text_chunks
    tally = Tally(Quality(position="log", source=p.name))
    parts = [c.readings for c in reader(src, iface, dec, 1 << 16, tally)]
    if not parts:
        raise StrapcalError(str(p), "", "the log holds no samples")
    return np.concatenate(parts)


def _physical(service: ServiceFile, N: np.ndarray, kind: str) -> np.ndarray:
    """Body vectors (n, 3) of the channels of `kind` by their nominal scale and axis
    (least squares over the channels; readings minus their median for gyros)."""
    idx = [k for k, ch in enumerate(service.device.channels) if ch.kind == kind]
    if len(idx) < 3:
        raise StrapcalError(
            service.path, "device", f"segmenting needs at least three {kind} channels"
        )
    chans = [service.device.channels[k] for k in idx]
    E = np.array(  # eq. (7)
        [
            [
                math.cos(c.alpha_z),
                -math.sin(c.alpha_z) * math.cos(c.alpha_x),
                math.sin(c.alpha_z) * math.sin(c.alpha_x),
            ]  # fmt: skip
            for c in chans
        ]
    )
    u = N[:, idx] * np.array([c.scale for c in chans]) + np.array([c.bias for c in chans])
    if kind == "gyro":
        u = u - np.median(u, axis=0)
    return np.linalg.lstsq(E, u.T, rcond=None)[0].T


def norms(service: ServiceFile, N: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The body rate |ω| (rad/s, gyro bias the median of the log) and specific force |a|
    (m/s^2) of readings N (n, C) per sample, by nominal scales: what `detect` sees."""
    rate = np.linalg.norm(_physical(service, N, "gyro"), axis=1)
    return rate, np.linalg.norm(_physical(service, N, "accelerometer"), axis=1)


def _smooth(x: np.ndarray, width: int) -> np.ndarray:
    if width <= 1:
        return x
    kernel = np.ones(width) / width
    return np.convolve(x, kernel, mode="same")


def _runs(static: np.ndarray) -> list[list[int]]:
    """[kind 1/0, first, count] of each run of equal values."""
    edges = np.flatnonzero(np.diff(static.astype(np.int8))) + 1
    starts = np.r_[0, edges]
    ends = np.r_[edges, static.shape[0]]
    return [[int(static[s]), int(s), int(e - s)] for s, e in zip(starts, ends)]


def _merge(runs: list[list[int]], min_len: dict[int, int]) -> list[list[int]]:
    """Runs shorter than their kind's minimum join their neighbours (shortest first)."""
    runs = [r[:] for r in runs]
    while len(runs) > 1:
        short = [i for i, r in enumerate(runs) if r[2] < min_len[r[0]]]
        if not short:
            break
        i = min(short, key=lambda j: runs[j][2])
        runs[i][0] = 1 - runs[i][0]
        merged: list[list[int]] = []
        for r in runs:
            if merged and merged[-1][0] == r[0]:
                merged[-1][2] += r[2]
            else:
                merged.append(r)
        runs = merged
    return runs


def detect(service: ServiceFile, N: np.ndarray, settings: Settings = Settings()) -> list[Section]:
    """Static and motion sections of readings N (n, C), in time order (module doc)."""
    fs = service.interface.sample_rate
    w = np.linalg.norm(_physical(service, N, "gyro"), axis=1)
    a = _physical(service, N, "accelerometer")
    da = np.r_[0.0, np.linalg.norm(np.diff(a, axis=0), axis=1)]
    width = max(1, int(round(settings.smooth * fs)))
    energy = np.maximum(
        _smooth(w, width) / settings.rate_threshold, _smooth(da, width) / settings.accel_threshold
    )
    static = np.zeros(energy.shape[0], dtype=bool)
    state = bool(energy[0] < 1.0)
    for k, e in enumerate(energy):  # hysteresis: enter below 1, leave above `high`
        state = e < settings.high if state else e < 1.0
        static[k] = state
    min_len = {
        1: max(1, int(round(settings.min_static * fs))),
        0: max(1, int(round(settings.min_motion * fs))),
    }
    runs = _merge(_runs(static), min_len)
    out: list[Section] = []
    for kind, first, count in runs:
        if kind:
            first, count = _refine(w, first, count, width, settings.rate_threshold)
        out.append(Section("static" if kind else "motion", first, count))
    return _fill_gaps(out, N.shape[0])


def _refine(w: np.ndarray, first: int, count: int, width: int, level: float) -> tuple[int, int]:
    """A static's ends moved to where the unsmoothed rate |ω| crosses `level` (rad/s)
    within `width` samples of them: the smoothing blurs a step by ±width/2."""
    end = first + count
    lo = max(0, first - width)
    above = np.flatnonzero(w[lo : min(w.shape[0], first + width)] > level)
    start = lo + int(above[-1]) + 1 if above.shape[0] else first
    lo = max(start, end - width)
    above = np.flatnonzero(w[lo : min(w.shape[0], end + width)] > level)
    stop = lo + int(above[0]) if above.shape[0] else end
    return (start, stop - start) if stop > start else (first, count)


def _fill_gaps(sections: list[Section], n: int) -> list[Section]:
    """Motions made to cover exactly what the refined statics leave between them."""
    statics = [s for s in sections if s.kind == "static"]
    out: list[Section] = []
    pos = 0
    for s in statics:
        if s.first > pos:
            out.append(Section("motion", pos, s.first - pos))
        out.append(s)
        pos = s.first + s.count
    if pos < n:
        out.append(Section("motion", pos, n - pos))
    return out


def match(
    service: ServiceFile, N: np.ndarray, sections: list[Section], settings: Settings = Settings()
) -> list[Section]:
    """The sections with the plan positions they stand for, checked (module doc)."""
    plan = service.plan.positions
    statics = [s for s in sections if s.kind == "static"]
    planned = [p for p in plan if p.kind == "static"]
    if len(statics) != len(planned):
        raise StrapcalError(
            service.path,
            "plan",
            f"the log has {len(statics)} static sections but the plan {len(planned)} static "
            f"positions (found at samples {', '.join(str(s.first) for s in statics)})",
        )
    named = {id(s): p for s, p in zip(statics, planned)}
    a = _physical(service, N, "accelerometer")
    for s, p in zip(statics, planned):
        _check_up(service, p, a[s.first : s.first + s.count].mean(axis=0), s, settings)
    out: list[Section] = []
    for k, s in enumerate(sections):
        if s.kind == "static":
            out.append(Section(s.kind, s.first, s.count, named[id(s)].name))
            continue
        rot = _planned_rotation(plan, sections, k, named)
        if rot is not None and rot.kind == "rotation":  # a turn's angle is unknown
            _check_angle(service, N, rot, s, settings)
        out.append(Section(s.kind, s.first, s.count, "" if rot is None else rot.name))
    return out


def _planned_rotation(
    plan: tuple[Position, ...], sections: list[Section], k: int, named: dict[int, Position]
) -> Position | None:
    before = next((named[id(s)] for s in reversed(sections[:k]) if s.kind == "static"), None)
    after = next((named[id(s)] for s in sections[k + 1 :] if s.kind == "static"), None)
    i0 = plan.index(before) if before is not None else -1
    i1 = plan.index(after) if after is not None else len(plan)
    between = [p for p in plan[i0 + 1 : i1] if p.kind in ("rotation", "turn")]
    return between[0] if len(between) == 1 else None


def _check_up(
    service: ServiceFile, p: Position, mean: np.ndarray, s: Section, st: Settings
) -> None:
    # At rest a = ∓g·up ("gravity" convention: R_A0 = −g along the local up, eq. 2).
    sign = 1.0 if service.stand.gravity_convention == "specific-force" else -1.0
    seen = sign * mean / max(float(np.linalg.norm(mean)), 1e-12)
    tilt = math.acos(max(-1.0, min(1.0, float(seen @ body_up(service.stand, p)))))
    if tilt > st.max_tilt:
        raise StrapcalError(
            service.path,
            f"line {p.line}: position {p.name}",
            f"the static section at samples {s.first}..{s.first + s.count - 1} has its up "
            f"direction {math.degrees(tilt):.1f} deg from the position's",
        )


def _check_angle(
    service: ServiceFile, N: np.ndarray, p: Position, s: Section, st: Settings
) -> None:
    w = _physical(service, N, "gyro")[s.first : s.first + s.count]
    turned = float(np.linalg.norm(w.sum(axis=0))) / service.interface.sample_rate
    want = abs(p.total_angle)
    if abs(turned - want) > st.angle_tolerance * want:
        raise StrapcalError(
            service.path,
            f"line {p.line}: position {p.name}",
            f"the motion at samples {s.first}..{s.first + s.count - 1} turns "
            f"{math.degrees(turned):.1f} deg but the rotation's total angle is "
            f"{math.degrees(want):.1f} deg",
        )
