"""The error budget of a results file against its own parts (eq. 11–15): each
entry's stand σ is the root sum of squares of its per-parameter parts, its channel σ
likewise, and its total the root sum of squares of stand, channel and noise. A part
edited alone (and the file sealed again) contradicts the sums it enters."""

from __future__ import annotations

import math

from strapcal.results import Results

_REL = 1e-9  # the writer's sums agree to ~2e-16; a print rounding is far below this


def _rss(values: tuple[float, ...] | list[float]) -> float:
    return math.sqrt(math.fsum(v * v for v in values))


def _differs(a: float, b: float) -> bool:
    return not (math.isfinite(a) and math.isfinite(b)) or abs(a - b) > _REL * max(abs(a), abs(b))


def budget_problems(r: Results) -> list[str]:
    """Every budget entry whose σ (reading units) are not the sums of their parts."""
    budget = getattr(r, "budget", None)
    if budget is None:
        return []
    out = []
    for e in budget.entries:
        parts = (e.sigma_stand, e.sigma_channel, e.sigma_noise, *e.stand, *e.channel_parameters)
        if any(v < 0.0 for v in parts):
            out.append(f"budget of {e.channel} at {e.position} holds a negative σ")
        elif (
            _differs(_rss(e.stand), e.sigma_stand)
            or _differs(_rss(e.channel_parameters), e.sigma_channel)
            or _differs(_rss([e.sigma_stand, e.sigma_channel, e.sigma_noise]), e.total)
        ):
            out.append(
                f"budget of {e.channel} at {e.position}: its σ are not the sums of its parts"
            )
        if len(out) >= 3:
            break
    return out
