"""Time stamps late (or early) and the next on time again: a PC-stamped table log's
stamp errors, told from a clock that jumps, repaired chunk by chunk.

Where the data log the table angle, each step between consecutive samples advances the
angle by the position's rate times the time step (`strapcal.fit.angle_steps`, whose
rule and limit ℓ this module shares: r_k = Δψ_k − ω̂·Δt_k, ℓ = 3·(q_ψ + |ω̂|·q_t) +
10·σ_r). A stamp t_k late by δ lengthens step k by δ and shortens step k+1 by δ:
r_k = −ω̂·δ, r_{k+1} = +ω̂·δ, so the two steps' sum is consistent again; a burst of up
to `stamp_bursts.MAX_BURST` late stamps in a row likewise (its steps' sum fits, that
module's rule). A jump leaves every later time shifted (the sum never fits again); a
restamped repeat leaves one step of the angle off; a wrong rate tilts every step.

**Rule.** Within a chunk (with the previous chunk's last decided sample ahead of it),
each burst of `stamp_bursts.find_bursts` has its samples' times replaced by linear
interpolation between the on-time samples either side, and they are left out of the
fit (the angle may be the one that is off: the two cannot be told apart, and a few
samples fewer cost nothing); their readings still count for the means and the noise.
ω̂ = ΣΔψ/ΣΔt is unaffected (the sum telescopes). A burst that ends the position (a tail:
a late last stamp, or a clock jump at the last samples, which no later step can tell
apart) is left out likewise, its times put on the line of the angle at the rate from
the position's first on-time sample to the burst, so that it reaches neither the fit
nor the realised rate: the sums are those of the run with those records cut out, for
either cause. A burst that starts the position (a head: a late first stamp, the time
origin, or a clock step at the first samples) is the mirror: its times are put on the
line of the angle at the reference rate after it, it is left out, and the realised
rate runs from the first sample kept (`collect`). A window still open at a chunk's end
is decided with the next chunk: the samples from its anchor on are carried ahead
(`cut`). Each repair is accepted with a warning naming the file, the position and the
samples. ℓ, the rate of the residuals and whether a position is repaired at all are
the position's, estimated once from its first steps (`strapcal.fit.stamp_limit`), so a
position read in several chunks is repaired as if read at once.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from strapcal.fit.stamp_bursts import Steps, find_bursts
from strapcal.fit.stamp_limit import StepRef, step_limit

__all__ = ["LateStamp", "StepRef", "find_late_stamps", "repair_chunk", "step_limit"]


@dataclass(frozen=True)
class LateStamp:
    """One sample whose stamp is off: its index (0-based in its chunk), its logged time
    and the time put in its place (s from the position's start); `burst` the samples
    of its burst (1: isolated), `tail` when the burst ends the position, `head` when it
    starts it."""

    index: int
    logged: float
    repaired: float
    burst: int = 1
    tail: bool = False
    head: bool = False


def find_late_stamps(
    time: np.ndarray,
    angle: np.ndarray,
    prev: tuple[float, float] | None,
    ref: StepRef,
    final: bool = True,
) -> tuple[list[LateStamp], int]:
    """The stamp errors (module doc) of one chunk's logged `time` (s) and unwrapped
    table `angle` (rad), `prev` the previous chunk's last decided (time, angle) (None:
    the chunk starts the position), `ref` the position's shared limit, `final` when the
    chunk ends the position; and how many of its samples are decided (the rest wait for
    the next chunk; all of them while `ref` is not yet estimated)."""
    t, a = np.asarray(time, float), np.asarray(angle, float)
    lead = 0
    if prev is not None:
        t, a, lead = np.r_[prev[0], t], np.r_[prev[1], a], 1
    dt, dpsi = np.diff(t), np.diff(a)
    if not ref.settle(dpsi, dt, final):
        return [], 0
    if not ref.repairs or ref.rate is None or ref.limit is None or not len(dt):
        return [], len(time)
    rate = ref.rate
    bursts = find_bursts(Steps(dpsi, dt, rate, ref.limit), final, start=prev is None)
    if prev is None:  # the first on-time sample: the tail's rate runs from it
        h = next((b.size for b in bursts.found if b.head), 0)
        ref.origin = (float(t[h]), float(a[h]))
    out = []
    for b in bursts.found:
        lo, hi = b.first - 1, b.first + b.size  # the on-time samples either side
        if b.head:  # on the line of the angle at the reference rate after the head
            at = t[hi] - (a[hi] - a[: b.size]) / rate
        elif b.tail:  # on the line of the angle at the rate before the burst
            o = ref.origin if ref.origin is not None else (t[0], a[0])
            head = (a[lo] - o[1]) / (t[lo] - o[0]) if t[lo] > o[0] else 0.0
            if not (np.isfinite(head) and head * rate > 0.0):
                continue  # no rate before it: the step check decides
            at = t[lo] + (a[b.first :] - a[lo]) / head
        else:
            at = t[lo] + (t[hi] - t[lo]) * np.arange(1, b.size + 1) / (b.size + 1)
        for i, ti in zip(range(b.first, b.first + b.size), at):
            out.append(LateStamp(i - lead, float(t[i]), float(ti), b.size, b.tail, b.head))
    cut = len(time) if bursts.open_at is None else bursts.open_at + 1 - lead
    return out, cut


def repair_chunk(
    time: np.ndarray,
    angle: np.ndarray,
    prev: tuple[float, float] | None,
    before: int,
    late: list[tuple[int, LateStamp]],
    ref: StepRef,
    final: bool = True,
) -> tuple[np.ndarray, np.ndarray | None, int]:
    """A chunk's time (s) with each stamp error repaired, the mask of its samples the
    fit keeps (None: all) and how many of its samples are decided (`find_late_stamps`;
    the caller carries the rest into the next chunk); each one found is appended to
    `late` with its 1-based sample number in the position (`before` samples precede
    the chunk)."""
    found, cut = find_late_stamps(time, angle, prev, ref, final)
    if not found:
        return time, None, cut
    time, keep = np.array(time, dtype=float), np.ones(len(time), dtype=bool)
    for s in found:
        time[s.index], keep[s.index] = s.repaired, False
        late.append((before + s.index + 1, s))
    return time, keep, cut


def _one(source: str, position: str, sample: int, s: LateStamp) -> str:
    late = s.logged - s.repaired
    how = "late" if late > 0 else "early"
    return (
        f"{source}: position {position}: sample {sample} (t = {s.logged:.6g} s logged): its "
        f"time stamp is {abs(late):.3g} s {how} against its neighbours' (the table angle "
        f"advances on time across it) and the next is on time again: an isolated stamp "
        f"error, not a clock jump; the sample is left out of the fit"
    )


def _burst(source: str, position: str, run: list[tuple[int, LateStamp]]) -> str:
    offs = ", ".join(f"{1e3 * (s.logged - s.repaired):+.3g}" for _, s in run)
    logged = ", ".join(f"{s.logged:.6g}" for _, s in run)
    where = f"samples {run[0][0]}–{run[-1][0]}" if len(run) > 1 else f"sample {run[0][0]}"
    if run[0][1].head:
        return (
            f"{source}: position {position}: {where} (t = {logged} s logged), the "
            f"position's first: the time stamps are off by {offs} ms against the table "
            f"angle at the position's rate, with no earlier sample to tell a late stamp "
            f"from a clock step at the start; for either the samples' times are the ones "
            f"that are wrong, so they are left out of the fit"
        )
    if run[0][1].tail:
        return (
            f"{source}: position {position}: {where} (t = {logged} s logged), the "
            f"position's last: the time stamps are off by {offs} ms against the table "
            f"angle at the position's rate, with no later sample to tell a late stamp "
            f"from a clock jump; for either the samples' times are the ones that are "
            f"wrong, so they are left out of the fit"
        )
    return (
        f"{source}: position {position}: {where} (t = {logged} s logged): a burst of "
        f"{len(run)} time stamps off by {offs} ms against the on-time samples either side "
        f"(the steps' sum fits again after them): late stamps, not a clock jump; the "
        f"samples are left out of the fit"
    )


def warnings_text(source: str, position: str, late: list[tuple[int, LateStamp]]) -> list[str]:
    """One warning per accepted burst (consecutive samples), for the results and stderr."""
    out: list[str] = []
    run: list[tuple[int, LateStamp]] = []
    for k, s in [*late, (-1, None)]:
        if run and (s is None or k != run[-1][0] + 1):
            single = len(run) == 1 and not (run[0][1].tail or run[0][1].head)
            out.append(_one(source, position, *run[0]) if single else _burst(source, position, run))
            run = []
        if s is not None:
            run.append((k, s))
    return out
