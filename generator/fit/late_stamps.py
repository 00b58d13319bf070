"""One time stamp late (or early) and the next on time again: a PC-stamped table log's
isolated stamp error, told from a clock that jumps.

Where the data log the table angle, each step between consecutive samples advances the
angle by the position's rate times the time step (`strapcal.fit.angle_steps`, whose
rule and limit ℓ this module shares: r_k = Δψ_k − ω̂·Δt_k, ℓ = 3·(q_ψ + |ω̂|·q_t) +
10·σ_r). A stamp t_k late by δ lengthens step k by δ and shortens step k+1 by δ:
r_k = −ω̂·δ, r_{k+1} = +ω̂·δ, so the two steps' sum is consistent again. A jump leaves
one step off and every later time shifted; a restamped repeat leaves one step of the
angle off; a wrong rate tilts every step. None of these is a pair of opposite steps.

**Rule.** Within a chunk (with the previous chunk's last sample ahead of it), a sample
whose two steps are both off (|r| > ℓ) with opposite signs, whose two steps' sum is
within ℓ (|r_k + r_{k+1}| ≤ ℓ), and whose neighbours' outer steps are within ℓ, has an
isolated stamp error. ω̂ = ΣΔψ/ΣΔt is unaffected by it (the sum telescopes). Its time is
replaced by its neighbours' mean and it is left out of the fit (the angle may be the
one that is off: the two cannot be told apart, and one sample fewer costs nothing); its
readings still count for the means and the noise. The run is accepted with a warning
naming the file, the position and the sample. A chunk of fewer than `MIN_STEPS` steps
is not repaired (its σ_r would be unreliable): the step check then decides.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

MIN_STEPS = 8
QUANTA = 3.0  # the step limit's multiple of the worst rounding error (`step_limit`)


def step_limit(r: np.ndarray, rate: float, q_psi: float, q_t: float) -> float:
    """ℓ (rad): the limit on a step's residual r (rad) at the realised rate (rad/s) with
    the angle and time fields' resolutions q_psi (rad), q_t (s) (module doc)."""
    sigma = 1.4826 * float(np.median(np.abs(r - np.median(r))))  # robust σ_r
    # Rounding alone keeps |r| ≤ q_ψ + |ω̂|·q_t (q/2 at each end of a step): 3× that is
    # clear of it, where 10× hid a clock jump of 9 q_t (bib's planted time-jump-9q, 18.6σ).
    return QUANTA * (q_psi + abs(rate) * q_t) + 10.0 * sigma


@dataclass(frozen=True)
class LateStamp:
    """One isolated stamp error: the sample (0-based in its chunk), its logged time and
    the time its neighbours give (s from the position's start)."""

    index: int
    logged: float
    repaired: float


def find_late_stamps(
    time: np.ndarray,
    angle: np.ndarray,
    prev: tuple[float, float] | None,
    q_psi: float,
    q_t: float,
) -> list[LateStamp]:
    """The isolated stamp errors (module doc) of one chunk's logged `time` (s) and
    unwrapped table `angle` (rad); `prev` the previous chunk's last (time, angle)."""
    t, a = np.asarray(time, float), np.asarray(angle, float)
    lead = 0
    if prev is not None:
        t, a, lead = np.r_[prev[0], t], np.r_[prev[1], a], 1
    dt, dpsi = np.diff(t), np.diff(a)
    span = float(dt.sum())
    if len(dt) < MIN_STEPS or not span > 0.0:
        return []
    rate = float(dpsi.sum()) / span
    r = dpsi - rate * dt
    limit = step_limit(r, rate, q_psi, q_t)
    over = np.abs(r) > limit
    out = []
    for j in np.flatnonzero(over[:-1] & over[1:]):
        isolated = (j == 0 or not over[j - 1]) and (j + 2 >= len(r) or not over[j + 2])
        if isolated and r[j] * r[j + 1] < 0.0 and abs(r[j] + r[j + 1]) <= limit:
            k = int(j) + 1  # the sample between the two steps, in t
            out.append(LateStamp(k - lead, float(t[k]), 0.5 * float(t[k - 1] + t[k + 1])))
    return out


def repair_chunk(
    time: np.ndarray,
    angle: np.ndarray,
    prev: tuple[float, float] | None,
    before: int,
    late: list[tuple[int, LateStamp]],
    q_psi: float,
    q_t: float,
) -> tuple[np.ndarray, np.ndarray | None]:
    """A chunk's time (s) with each isolated stamp error repaired, and the mask of its
    samples the fit keeps (None: all); each one found is appended to `late` with its
    1-based sample number in the position (`before` samples precede the chunk)."""
    found = find_late_stamps(time, angle, prev, q_psi, q_t)
    if not found:
        return time, None
    time, keep = np.array(time, dtype=float), np.ones(len(time), dtype=bool)
    for s in found:
        time[s.index], keep[s.index] = s.repaired, False
        late.append((before + s.index + 1, s))
    return time, keep


def warning_text(source: str, position: str, sample: int, s: LateStamp) -> str:
    """The accepted defect, for the results and stderr."""
    late = s.logged - s.repaired
    how = "late" if late > 0 else "early"
    return (
        f"{source}: position {position}: sample {sample} (t = {s.logged:.6g} s logged): its "
        f"time stamp is {abs(late):.3g} s {how} against its neighbours' (the table angle "
        f"advances on time across it) and the next is on time again: an isolated stamp "
        f"error, not a clock jump; the sample is left out of the fit"
    )
