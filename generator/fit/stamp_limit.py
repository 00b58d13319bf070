"""A turning position's step limit ℓ and reference rate, estimated once and shared by the
stamp repair (`strapcal.fit.late_stamps`) and the step check (`strapcal.fit.angle_steps`).

A position longer than one read chunk (the reader's 65 536 samples: a 72 s dwell at
1 kHz) was repaired chunk by chunk with each chunk's own ℓ, while the step check took
ℓ over the whole position. Their 10·σ_r terms are MADs of rounding-level residuals,
which differ by a whole quantum between a chunk and a position: a step under the
chunk's ℓ (not repaired) was over the position's (refused). With 50-sample chunks, 19 /
33 / 38 of 40 bib runs with PC stamp latency (1 / 3 / 5 ms mean) were refused (h83).

**Rule.** ℓ = `step_limit` (3·(q_ψ + |ω̂|·q_t) + 10·σ_r) and the residuals' rate ω̂_ref
are estimated ONCE per position from its first REF_STEPS steps as logged (all its steps
when it has fewer), and both the repair and the step check use them, so the check sees
the repair's very residuals r = Δψ − ω̂_ref·Δt: a step the check refuses is one the
repair saw over ℓ and could not explain. The chunks that hold those first steps wait
(carried, `stamp_chunks.Carry`) until REF_STEPS steps or the position's end are read,
so ℓ is the same whatever the read chunks, and so are the repair's decisions (it
decides a cluster of off steps only once it has seen all of it: `stamp_bursts`) and
the check's verdict. ω̂_ref = ΣΔψ/ΣΔt over the reference steps less the first and last
MAX_BURST (a late first or last stamp would tilt it; a burst inside telescopes away);
σ_r is the robust σ of those steps' r. The realised rate rule (`angle_steps`) keeps the
whole position's ΣΔψ/ΣΔt. A position whose reference steps have more than
MAX_OFF_FRACTION off (|r| > OFF_MARGIN·ℓ: no PC stamp pattern), or fewer than
MIN_STEPS, is not repaired: the step check decides, with the same ℓ. For a position of
at most REF_STEPS + 1 samples (every example) ℓ is the whole position's as before,
with σ_r now of the logged steps rather than the repaired ones (the same on clean data).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from strapcal.fit.stamp_bursts import MAX_BURST, MAX_OFF_FRACTION, OFF_MARGIN

REF_STEPS = 4096  # steps the limit is estimated from (4 s at 1 kHz)
MIN_STEPS = 8  # fewer reference steps: σ_r unreliable, no repair
QUANTA = 3.0  # the step limit's multiple of the worst rounding error (`step_limit`)


def step_limit(r: np.ndarray, rate: float, q_psi: float, q_t: float) -> float:
    """ℓ (rad): the limit on a step's residual r (rad) at the realised rate (rad/s) with
    the angle and time fields' resolutions q_psi (rad), q_t (s) (module doc)."""
    sigma = 1.4826 * float(np.median(np.abs(r - np.median(r))))  # robust σ_r
    # Rounding alone keeps |r| ≤ q_ψ + |ω̂|·q_t (q/2 at each end of a step): 3× that is
    # clear of it, where 10× hid a clock jump of 9 q_t (bib's planted time-jump-9q, 18.6σ).
    return QUANTA * (q_psi + abs(rate) * q_t) + 10.0 * sigma


@dataclass
class StepRef:
    """One turning position's shared limit (module doc): the raw resolutions q_psi
    (rad) and q_t (s); once `settle`d, the reference rate (rad/s), ℓ (rad), whether
    stamps are repaired, and `origin`, the position's first on-time (t s, ψ rad)."""

    q_psi: float
    q_t: float
    settled: bool = False
    rate: float | None = None
    limit: float | None = None
    repairs: bool = False
    origin: tuple[float, float] | None = None

    def settle(self, dpsi: np.ndarray, dt: np.ndarray, final: bool) -> bool:
        """Estimate ω̂_ref and ℓ from the position's first steps Δψ (rad), Δt (s), once:
        False while fewer than REF_STEPS are read and the position goes on (wait)."""
        if self.settled:
            return True
        if len(dt) < REF_STEPS and not final:
            return False
        self.settled = True
        dpsi, dt = dpsi[:REF_STEPS], dt[:REF_STEPS]
        inner = slice(MAX_BURST, len(dt) - MAX_BURST) if len(dt) > 4 * MAX_BURST else slice(None)
        span = float(dt[inner].sum())
        if len(dt) < 3 or not span > 0.0:
            return True
        rate = float(dpsi[inner].sum()) / span
        r = dpsi - rate * dt
        limit = step_limit(r, rate, self.q_psi, self.q_t)
        if not (np.isfinite(rate) and np.isfinite(limit)):
            return True
        self.rate, self.limit = rate, limit
        off = int(np.sum(np.abs(r) > OFF_MARGIN * limit))
        self.repairs = len(dt) >= MIN_STEPS and off <= MAX_OFF_FRACTION * len(dt)
        return True
