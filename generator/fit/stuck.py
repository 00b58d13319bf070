"""Stuck and clipped readings: a channel that repeats one value for longer than its
noise allows.

A frozen interface (the last value repeated), a channel stuck in one position, or a
sensor that clips below its field's range (the reader's saturation check counts only
readings at the field's own limits) all parse and pass the checks on each sample.
What gives them away is a run: the same reading in many consecutive samples.

The rule. Each reading holds white noise of σ (per sample) on top of whatever the
signal does. Whatever the signal and the past samples, the next reading falls in any
one quantisation step q with probability at most p = erf(q / (2√2·σ)) (the most a
Gaussian puts into one interval of width q, centred). So a given sample starts a run
of L equal readings with probability at most p^(L−1), and a run of N samples holds
one anywhere with probability at most N·p^(L−1) (union bound). A channel is refused
when a run reaches L_c, the least L with C·N·p_c^(L−1) ≤ `ALPHA` (C channels): the
false-refusal rate is at most `ALPHA` a run whenever the noise is white Gaussian with
σ at least `MARGIN` × the estimate. σ is the median over the static positions of
√(Σ(Δn)² / 2(n − 1)) (first differences: a drift cancels), q the smallest nonzero
step between two consecutive readings of the channel in the run (the data's own
grid: an LSB channel whose low bits never move has a coarser one). Runs at a limit of
the field's raw range are the saturation check's and are skipped; tick-ratio
channels (a count over a varying tick count) are not tested. `MIN_RUN` keeps
unquantised readings (floats: q ≪ σ) from refusing a short run.

A run has a second cause: a channel logged in a unit 57.3× too large (rad/s for deg/s)
barely moves on integer counts. Where the position's mean reading fits the plan once
× 57.3 (or another factor of `strapcal.fit.unit_mixup`) the refusal names that instead.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np
from strapcal.errors import StrapcalError
from strapcal.fit.unit_mixup import mixups_at
from strapcal.service import ServiceFile

ALPHA = 1e-6  # false-refusal bound a run
MARGIN = 0.8  # the noise σ assumed: at least this share of the estimate
MIN_RUN = 16  # samples: a shorter run is not refused whatever its probability


@dataclass
class Runs:
    """The longest run of one repeated reading per channel over one position's
    samples (fed chunk by chunk), and the noise statistics the rule needs."""

    skip: list[tuple[float, float]]  # per channel: readings whose runs are not counted
    n: int = 0
    length: np.ndarray = field(init=False)  # (C,) longest run, samples
    start: np.ndarray = field(init=False)  # (C,) its first sample (0-based)
    start_time: np.ndarray = field(init=False)  # (C,) s
    value: np.ndarray = field(init=False)  # (C,) the repeated reading
    diff_sq: np.ndarray = field(init=False)  # (C,) Σ(Δn)²
    step: np.ndarray = field(init=False)  # (C,) smallest nonzero |Δn|
    _last: np.ndarray | None = None
    _cur: np.ndarray = field(init=False)
    _cur_start: np.ndarray = field(init=False)
    _cur_time: np.ndarray = field(init=False)

    @property
    def channels(self) -> int:
        return len(self.skip)

    def __post_init__(self) -> None:
        c = self.channels
        self.length, self.start = np.zeros(c, int), np.zeros(c, int)
        self.start_time, self.value = np.zeros(c), np.zeros(c)
        self.diff_sq, self.step = np.zeros(c), np.full(c, np.inf)
        self._cur, self._cur_start, self._cur_time = np.zeros(c, int), np.zeros(c, int), np.zeros(c)

    def add(self, readings: np.ndarray, time: np.ndarray) -> None:
        """Feed (n, C) `readings` at `time` (n,) s; a run of a value in `skip[c]`
        (the field's limits, reading units) is not counted."""
        n = readings.shape[0]
        if n == 0:
            return
        C = self.channels
        if C == 0:  # nothing to test
            self._last = readings[-1].copy()
            self.n += n
            return
        # Channel-major rows, contiguous: each channel's sums are then the same
        # pairwise sums as over that channel alone.
        X = np.ascontiguousarray(readings.T)
        with np.errstate(invalid="ignore", over="ignore"):
            d = (
                np.diff(X, axis=1)
                if self._last is None
                else np.diff(np.hstack([self._last[:, None], X]), axis=1)
            )
            self.diff_sq += (d**2).sum(axis=1)
            moved = np.where(d != 0, np.abs(d), np.inf).min(axis=1, initial=np.inf)
        # min(step, moved) as Python's min: a NaN among the steps leaves the step as it was.
        self.step = np.where(moved < self.step, moved, self.step)
        # Runs of the flattened channel-major readings, a new run at each channel's start.
        flat = X.ravel()
        new = np.empty(C * n, dtype=bool)
        new[0] = True
        np.not_equal(flat[1:], flat[:-1], out=new[1:])
        new[::n] = True
        starts = np.flatnonzero(new)
        lens = np.diff(np.r_[starts, C * n])
        chan, at = np.divmod(starts, n)
        first, first_t = self.n + at, time[at].astype(float)
        values = flat[starts]
        lead = np.flatnonzero(at == 0)  # each channel's first run (one a channel)
        last_run = np.r_[lead[1:], len(starts)] - 1
        if self._last is not None:
            carry = lead[X[:, 0] == self._last]
            c = chan[carry]
            lens[carry] += self._cur[c]
            first[carry], first_t[carry] = self._cur_start[c], self._cur_time[c]
        skip = np.asarray(self.skip, dtype=float).reshape(C, 2)
        at_limit = (values == skip[chan, 0]) | (values == skip[chan, 1])
        counted = np.where(at_limit, 0, lens)
        for c in range(C):
            lo, hi = lead[c], last_run[c] + 1
            k = lo + int(np.argmax(counted[lo:hi]))
            if counted[k] > self.length[c]:
                self.length[c], self.start[c] = counted[k], first[k]
                self.start_time[c], self.value[c] = first_t[k], values[k]
        end = last_run
        self._cur, self._cur_start, self._cur_time = lens[end], first[end], first_t[end]
        self._last = readings[-1].copy()
        self.n += n


def field_limits(service: ServiceFile) -> list[tuple[float, float]]:
    """Per channel (device order), the readings at the limits of its integer reading
    field's raw range (raw · scale + offset); (nan, nan) for a float field."""
    fields = {f.channel: f for f in service.interface.reading_fields() if f.role == "reading"}
    out = []
    for ch in service.device.channels:
        f = fields.get(ch.id)
        if f is None or not f.type.startswith(("int", "uint")):
            out.append((math.nan, math.nan))
            continue
        info = np.iinfo(np.dtype(f.type))
        out.append((float(info.min) * f.scale + f.offset, float(info.max) * f.scale + f.offset))
    return out


def run_limit(sigma: float, step: float, samples: int, channels: int) -> int | None:
    """L_c (module doc): the least run length refused for a channel with white-noise
    σ and grid `step` (reading units) over `samples` samples; None: no test."""
    if not (sigma > 0.0 and math.isfinite(step) and samples > 0):
        return None
    p = math.erf(step / (2.0 * math.sqrt(2.0) * MARGIN * sigma))
    if p >= 1.0:
        return None
    if p <= 0.0:
        return MIN_RUN
    need = 1 + math.ceil(math.log(ALPHA / (samples * channels)) / math.log(p))
    return max(MIN_RUN, need)


def channel_limits(
    service: ServiceFile, runs: Mapping[str, Runs], statics: set[str]
) -> dict[int, tuple[int, float, float]]:
    """{channel index: (L_c, σ, grid step)} of every tested channel (module doc)."""
    chans = service.device.channels
    tested = [k for k, c in enumerate(chans) if c.reading == "lsb"]
    total = sum(r.n for r in runs.values())
    out = {}
    for k in tested:
        per = [
            math.sqrt(r.diff_sq[k] / (2.0 * (r.n - 1)))
            for name, r in runs.items()
            if name in statics and r.n > 1
        ]
        step = min((float(r.step[k]) for r in runs.values()), default=math.inf)
        sigma = float(np.median(per)) if per else 0.0
        L = run_limit(sigma, step, total, len(tested))
        if L is not None:
            out[k] = (L, sigma, step)
    return out


def check_stuck(
    service: ServiceFile,
    runs: Mapping[str, Runs],
    sources: Mapping[str, str],
    statics: set[str],
    means: Mapping[str, np.ndarray] | None = None,
    mean_inputs: Mapping[str, np.ndarray] | None = None,
) -> None:
    """Raise StrapcalError for the position and channel whose longest run of one
    repeated reading reaches its limit L_c (module doc), the one most over it; with
    each position's mean readings and mean nominal inputs (`means`, `mean_inputs`:
    reading units, SI) a run the position's level puts down to a unit mix-up names it."""
    limits = channel_limits(service, runs, statics)
    worst: tuple[float, str, int] | None = None
    for k, (L, _, _) in limits.items():
        for name, r in runs.items():
            if r.length[k] >= L and (worst is None or r.length[k] / L > worst[0]):
                worst = (r.length[k] / L, name, k)
    if worst is None:
        return
    _, name, k = worst
    r, (L, sigma, step) = runs[name], limits[k]
    mixup = mixups_at(service, means or {}, mean_inputs or {}, name, [k])
    if mixup is not None:
        raise StrapcalError(
            sources.get(name, service.path),
            f"position {name}",
            f"{mixup} (its readings repeat one value in {r.length[k]} consecutive samples)",
        )
    raise StrapcalError(
        sources.get(name, service.path),
        f"position {name}",
        f"channel {service.device.channels[k].id} repeats one reading ({r.value[k]:.6g}) in "
        f"{r.length[k]} consecutive samples (samples {r.start[k] + 1}-{r.start[k] + r.length[k]} "
        f"of {r.n}, from t = {r.start_time[k]:.6g} s); its noise (σ {sigma:.3g} per sample "
        f"on a grid of {step:.3g}, from the static positions) makes {L} or more a "
        f"false alarm at most {ALPHA:g} a run: a stuck, frozen or clipped channel?",
    )
