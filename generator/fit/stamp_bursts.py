"""Bursts of late (or early) time stamps in a PC-stamped table log, told from a clock
that jumps: the windows of steps whose sum fits again.

With r_k = Δψ_k − ω̂·Δt_k the step residuals of `strapcal.fit.angle_steps` and ℓ its
limit (`late_stamps.step_limit`), a stamp t_i late by L_i (s) makes the partial sums of
the steps that follow an on-time sample a telescope: Σ_{j=a..b} r_j = −ω̂·(L_{b+1} − L_a).
A burst of m consecutive late stamps between the on-time samples a and a+m+1 therefore
leaves some of its m+1 steps off (|r| > ℓ) while their sum is within ℓ again. A clock
that jumps by δ at step k shifts every LATER stamp: every window of steps holding k
sums to −ω̂·δ, so the run never closes. The sum of a window is one long step's residual
(the rounding and the jitter enter at its two ends only), as precise as one step, so
a window that fits hides no more than the step check would.

**Rule.** Only a cluster of off steps (over OFF_MARGIN·ℓ, chained unless a cut lies
between them: a point no window that fits crosses, which off steps more than 2·MAX_BURST
apart always have) that holds a step over ℓ is repaired. A window of steps a..a+m (1 ≤ m
≤ MAX_BURST samples a+1..a+m inside) explains the steps off in it (|r| > OFF_MARGIN·ℓ)
when its sum is within ℓ and its steps, with its m samples' times put evenly between its
ends, are each within OFF_MARGIN·ℓ (the angle advanced on time across it; a stale or
skipped angle did not, whatever the times): its m samples have their stamps off. The
windows taken, none overlapping, are those that leave the fewest off steps unexplained,
then the fewest samples out, then the smallest Σ|sum| (`find_bursts`). The departure
step of a late sample may itself fall just inside ℓ (the ± quantum of the rounding)
while its return is over: that is why a window may start before the first step off. An
off step j0 that no window explains:

* more steps may close it (j0 + MAX_BURST beyond the chunk's last step) and the
  position goes on: the decision waits for the next chunk (`Bursts.open_at`);
* the position's last sample lies within MAX_BURST samples after j0: a tail
  (`Burst.tail`). A late last stamp and a clock jump at the last samples cannot be
  told apart (there is no later step), and for both the samples after j0 are the ones
  whose time is wrong: left out of the fit, they harm neither;
* the position's first sample lies within MAX_BURST samples before j0 (`start`): a
  head (`Burst.head`), the tail's mirror. A late first stamp (the time origin) and a
  clock step at the first samples cannot be told apart (there is no earlier step), and
  for both the samples up to j0 are the ones whose time is wrong: left out likewise;
* else it is no stamp burst: the step check refuses it (a jump, a skip, a burst
  longer than MAX_BURST: `long_burst_text` names the last).

The limit ℓ and the rate are the position's, estimated once (`strapcal.fit.stamp_limit`),
as are the MAX_OFF_FRACTION screen and the minimum of steps: a chunk's decisions are
those of the whole position read at once.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

MAX_BURST = 4  # the longest burst of consecutive off stamps repaired (samples)
LONG_BURST = 16  # the longest burst `long_burst_text` names in a refusal (samples)
MAX_OFF_FRACTION = 0.25  # more steps off than this: no stamp errors, not repaired
# A step counts as off here from OFF_MARGIN·ℓ, and a restamped window's steps must be
# within it: the step check after the repair takes its own ℓ over the whole position
# (another σ_r), so a step left at the limit here must not be over it there.
OFF_MARGIN = 0.8
HOLD_MAX = 1024  # the most steps carried into the next chunk from a cluster's last cut


@dataclass(frozen=True)
class Burst:
    """m consecutive samples whose stamps are off: indices first..first+size−1 of the
    steps' samples (the sample after step j is j+1); `tail` when they end the position,
    `head` when they start it."""

    first: int
    size: int
    tail: bool = False
    head: bool = False


@dataclass
class Bursts:
    """The bursts of one chunk, and the first step of a window still open at its end
    (None: every step decided)."""

    found: list[Burst] = field(default_factory=list)
    open_at: int | None = None


@dataclass(frozen=True)
class Steps:
    """A chunk's steps: the angle's Δψ (rad), the time's Δt (s), the rate ω̂ (rad/s)
    and the limit ℓ (rad); r = Δψ − ω̂·Δt."""

    dpsi: np.ndarray
    dt: np.ndarray
    rate: float
    limit: float

    @property
    def r(self) -> np.ndarray:
        return self.dpsi - self.rate * self.dt

    def restamped(self, a: int, m: int) -> bool:
        """True when the window a..a+m fits with its m samples' times evenly between
        its ends: each step within OFF_MARGIN·ℓ (the angle advanced on time across it;
        a stale or skipped angle does not, whatever the times)."""
        dt = float(self.dt[a : a + m + 1].sum()) / (m + 1)
        restamped = np.abs(self.dpsi[a : a + m + 1] - self.rate * dt)
        return bool(np.all(restamped <= OFF_MARGIN * self.limit))


def _sum(r: np.ndarray, a: int, m: int) -> float:
    return abs(float(r[a : a + m + 1].sum()))


def window(steps: Steps, j0: int, floor: int, sizes: range) -> tuple[int, int] | None:
    """(a, m) of the window of steps a..a+m that holds step j0, starts at `floor` or
    later, has m in `sizes`, sums to within ℓ and fits restamped (module doc), or None:
    the fewest samples, then the smallest |sum|."""
    r = steps.r
    for m in sizes:
        fits = [
            (_sum(r, a, m), a)
            for a in range(max(floor, j0 - m), min(j0, len(r) - 1 - m) + 1)
            if _sum(r, a, m) <= steps.limit and steps.restamped(a, m)
        ]
        if fits:
            return min(fits)[1], m
    return None


Cost = tuple[int, int, float]  # (off steps left unexplained, samples left out, Σ|sum|)
# A state's best choice: its cost, the burst it takes (or None), the state after it
# (None: the end) and the step a window still open starts at.
Choice = tuple[Cost, Burst | None, int | None, int | None]
_END: Choice = ((0, 0, 0.0), None, None, None)


def find_bursts(steps: Steps, final: bool, start: bool = False) -> Bursts:
    """The bursts (module doc) among a chunk's `steps`; `final` when they end with the
    position's last sample, `start` when they begin with its first. Where windows
    compete (a late sample's departure step just inside ℓ, two bursts close together),
    the choice that leaves the fewest off steps unexplained, then the fewest samples out,
    wins: a backward dynamic programme over the first step a window may start at (a
    window's choice changes the next one's)."""
    r = steps.r
    off = np.flatnonzero(np.abs(r) > OFF_MARGIN * steps.limit)
    n = len(r)  # steps 0..n−1 between samples 0..n
    if not off.size:  # the last steps still wait: an off step next may need them
        return Bursts() if final else Bursts([], max(0, n - MAX_BURST))
    best: dict[int, Choice] = {}

    def state(f: int) -> int | None:
        """The state standing for `f` (windows from f on): None past the last off step."""
        k = int(np.searchsorted(off, f))
        return None if k == off.size else max(f, int(off[k]) - MAX_BURST)

    def cost(f: int) -> Cost:
        at = state(f)
        return (0, 0, 0.0) if at is None else best[at][0]

    states = {f for j in off for f in range(max(0, int(j) - MAX_BURST), int(j) + 1)}
    for f in sorted(states, reverse=True):  # every later state is decided before
        j0 = int(off[np.searchsorted(off, f)])
        u, out, total = cost(j0 + 1)
        options: list[Choice] = [((u + 1, out, total), None, state(j0 + 1), None)]
        for m in range(1, MAX_BURST + 1):
            for a in range(max(f, j0 - m), min(j0, n - 1 - m) + 1):
                s = _sum(r, a, m)
                if s <= steps.limit and steps.restamped(a, m):
                    u, out, total = cost(a + m + 1)
                    options.append(
                        ((u, out + m, total + s), Burst(a + 1, m), state(a + m + 1), None)
                    )
        if start and f == 0:  # a head: samples 0..k, the steps 0..k they touch
            for k in range(j0, min(MAX_BURST, n)):
                u, out, total = cost(k + 1)
                options.append(
                    ((u, out + k + 1, total), Burst(0, k + 1, head=True), state(k + 1), None)
                )
        if j0 + MAX_BURST > n - 1:  # a window could still close after the last step
            if final:
                options.append(((0, n - j0, 0.0), Burst(j0 + 1, n - j0, tail=True), None, None))
            else:
                options.append(((0, 0, 0.0), None, None, max(f, j0 - MAX_BURST)))
        best[f] = min(options, key=lambda o: o[0])
    out_bursts, at = Bursts(), state(0)
    while at is not None:
        _, burst, at, open_at = best[at]
        if burst is not None:
            out_bursts.found.append(burst)
        out_bursts.open_at = open_at if open_at is not None else out_bursts.open_at
    crossed = _crossed(steps, off, final, start)
    if not final:  # a window across c may end up to MAX_BURST − 1 steps after it: unseen
        crossed[max(0, n - MAX_BURST + 1) :] = True
    ids = _clusters(off, crossed)
    out_bursts.found = _with_a_step_over(out_bursts.found, off, ids, np.abs(r) > steps.limit)
    return out_bursts if final else _wait_for_cluster(out_bursts, off, ids, crossed, n)


def _crossed(steps: Steps, off: np.ndarray, final: bool, start: bool) -> np.ndarray:
    """(n + 1,) True at c where a window that fits (sum within ℓ, restamped, holding an
    off step), a tail (`final`) or a head (`start`) holds both steps c − 1 and c: no
    choice crosses the other points (cuts), so the programme's choice before a cut does
    not depend on the steps after it (every path enters the steps after it in the same
    state), and each read decides alike."""
    r, n = steps.r, len(steps.r)
    crossed = np.zeros(n + 1, dtype=bool)
    if final and off.size and int(off[-1]) + MAX_BURST > n - 1:  # a tail from j0 on
        crossed[int(off[np.searchsorted(off, n - MAX_BURST)]) + 1 :] = True
    if start and off.size and int(off[0]) < MAX_BURST:  # a head: samples 0..k < MAX_BURST
        crossed[1:MAX_BURST] = True
    seen: set[tuple[int, int]] = set()
    for j in (int(x) for x in off):
        for m in range(1, MAX_BURST + 1):
            for a in range(max(0, j - m), min(j, n - 1 - m) + 1):
                if (a, m) not in seen and _sum(r, a, m) <= steps.limit and steps.restamped(a, m):
                    crossed[a + 1 : a + m + 1] = True
                seen.add((a, m))
    return crossed


def _clusters(off: np.ndarray, crossed: np.ndarray) -> np.ndarray:
    """The cluster number of each off step: consecutive off steps chain unless a cut
    lies between them (`_crossed`; off steps more than 2·MAX_BURST apart always have
    one: windows of at most MAX_BURST + 1 steps never join them)."""
    if off.size < 2:
        return np.zeros(off.size, dtype=int)
    # a cut c with off[k] < c ≤ off[k+1]: fewer crossed points than candidates
    counts = np.r_[0, np.cumsum(crossed[1:])]  # crossed points in 1..c
    inside = counts[off[1:]] - counts[off[:-1]]
    split = inside < np.diff(off)
    return np.r_[0, np.cumsum(split)].astype(int)


def _with_a_step_over(found: list[Burst], off: np.ndarray, ids: np.ndarray, over: np.ndarray):
    """The bursts whose cluster of off steps (`ids`, `_clusters`) holds a step over ℓ
    (`over`, per step): latency that leaves every step within ℓ is no stamp error the
    step check refuses, and `turn_rate` keeps it out of the rate; a cluster's choice is
    the same whatever the read chunks, which a chunk's "any step over ℓ" would not be."""
    hard = {int(c) for c, j in zip(ids, off) if over[j]}
    kept = []
    for b in found:
        lo, hi = max(b.first - 1, 0), b.first - 1 + b.size  # the steps it touches
        k = int(np.searchsorted(off, lo))
        if k < off.size and off[k] <= hi and int(ids[k]) in hard:
            kept.append(b)
    return kept


def _wait_for_cluster(
    found: Bursts, off: np.ndarray, ids: np.ndarray, crossed: np.ndarray, n: int
) -> Bursts:
    """`found` with what the next chunk's steps may change left undecided: the last
    MAX_BURST steps (a window holding an off step to come may start there) and the last
    cluster of off steps when it may go on (`_clusters`: the choice within a cluster is
    that of the whole position read at once only when the whole cluster is seen). A
    cluster that would hold more than HOLD_MAX steps is decided up to its last cut
    (`_crossed`) with at most HOLD_MAX steps after it, whose choice the later steps do
    not change (before this rule, the chunk's programme decided it as it stood, and chunked
    reads repaired other samples than a whole read, or refused it). Only a stretch of
    more than HOLD_MAX steps that no cut divides (stamps off every few samples) is
    still decided as the chunk's programme chose (memory stays bounded)."""
    at = max(0, n - MAX_BURST)
    k = off.size - 1
    if k >= 0 and int(off[k]) >= n - 1 - 2 * MAX_BURST:
        first = int(off[np.searchsorted(ids, ids[k])])  # the last cluster's first off step
        cut = np.flatnonzero(~crossed[: first + 1])  # no window of it starts before a cut
        at = min(at, int(cut[-1]) if cut.size else 0)
        if n - at > HOLD_MAX:
            # cuts c with n − c ≤ HOLD_MAX, clear of a head and of the chunk's end windows
            lo, hi = max(n - HOLD_MAX, MAX_BURST + 1), n - 1 - 2 * MAX_BURST
            cuts = [c for c in range(hi, lo - 1, -1) if not crossed[c]]
            if not cuts:
                return found
            at = cuts[0]
    return Bursts([b for b in found.found if b.first - 1 < at], at)


def long_burst_text(steps: Steps, k: int, t_after: np.ndarray) -> str | None:
    """The refusal of a burst of MAX_BURST+1..LONG_BURST samples holding step k (too
    long to repair), naming its samples (1-based), their logged times `t_after` (s, the
    sample after each step) and its steps' residuals, or None when no such window fits
    (a jump: the steps after k never fit again; or a skip of the angle)."""
    hit = window(steps, k, 0, range(MAX_BURST + 1, LONG_BURST + 1))
    if hit is None:
        return None
    a, m = hit
    r = steps.r[a : a + m + 1]
    res = ", ".join(f"{np.degrees(x):+.3g}" for x in r)
    return (
        f"samples {a + 2}–{a + m + 1} (t = {t_after[a]:.6g}–{t_after[a + m - 1]:.6g} s): "
        f"{m} consecutive time stamps are off against the logged table angle (the "
        f"steps' residuals {res} deg, limit ±{np.degrees(steps.limit):.3g} deg, sum "
        f"{np.degrees(r.sum()):+.3g} deg: on time again after them): a burst of late or "
        f"early stamps longer than the {MAX_BURST} samples repaired (a clock that jumps "
        f"and jumps back?)"
    )
