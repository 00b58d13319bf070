"""A turning position's logged table angle against its logged time, step by step.

Where the data log the table angle, a turning position's rate is the angle's slope in
time (`turn_rate.turn_rate`), so the time column reaches the fit: a clock that jumps forward
or back by a fraction of a period (no frame lost) tilts that slope and moves the gyro
scale factors and g-sensitivities by hundreds of σ (h63's planted `time-jump`, bib: a
0.12 s jump in one of 96 turns, 330σ). Lost frames do not: the angle and the time jump
together. So every step between consecutive samples must advance the angle by the
position's rate times the time step.

**Rule.** With Δψ_k, Δt_k the steps of the unwrapped logged angle (rad) and the logged
time (s), ω̂ = ΣΔψ / ΣΔt the position's realised rate and r_k = Δψ_k − ω̂·Δt_k, a step
is refused where |r_k| > 3·(q_ψ + |ω̂|·q_t) + 10·σ_r: q_ψ and q_t are the raw
resolutions of the angle and time fields (their scale for an integer field, 0 for a
floating one; a rounded value is off by up to q/2 at each end of a step, so rounding
alone keeps |r_k| ≤ q_ψ + |ω̂|·q_t), σ_r the robust σ (1.4826 × the median absolute
deviation) of the position's r_k, which holds the angle's noise and any jitter between
the two clocks (ℓ estimated once from the position's first steps and shared with the
stamp repair: `strapcal.fit.stamp_limit`). The examples' turns have max |r_k| ≤ 8.8e-9
rad against a limit of 1.6e-3 rad (bib: q_t = 1 ms at 0.52 rad/s); the planted jump's
step is 0.062 rad, the planted 9 q_t jump's 4.7e-3 rad (10·(q_ψ + |ω̂|·q_t) hid it:
18.6σ, h74). A jump of less than 3 q_t is not seen. Up to MAX_BURST stamps late or
early with the next on time again (steps whose sum fits) are no jump:
`strapcal.fit.late_stamps` repairs them before this check, with a warning; a longer
burst is refused here, naming it (`stamp_bursts.long_burst_text`).

**Rule (the realised rate).** ω̂ must have the sign of the plan's rate Ω_c and lie within
10 % of it (RATE_TOLERANCE; a table's rate is good to 1e-5 or better, the plans' rates
differ by 2× or more, or by their sign): else the file holds another position's data
(h63's planted `other-sign`: bib's D01 and D02, ±30 deg/s, exchanged, were accepted as
correct data of the other sign, since the fit takes the rate from the logged angle).
"""

from __future__ import annotations

import numpy as np
from strapcal.errors import StrapcalError
from strapcal.fit.stamp_bursts import Steps, long_burst_text
from strapcal.fit.stamp_limit import StepRef, step_limit
from strapcal.model.kinematics import rate_of
from strapcal.service import ServiceFile
from strapcal.service.stand import Position


def _resolution(service: ServiceFile, role: str) -> float:
    """A field's raw resolution in SI: its scale if integer-typed, else 0."""
    iface = service.interface
    fields = iface.binary.fields if iface.binary else iface.text.columns if iface.text else ()
    f = next((f for f in fields if f.role == role), None)
    return abs(f.scale) if f is not None and "int" in f.type else 0.0


def resolutions(service: ServiceFile) -> tuple[float, float]:
    """(q_ψ rad, q_t s): the raw resolutions of the table-angle and time fields."""
    return _resolution(service, "table-angle"), _resolution(service, "timestamp")


RATE_TOLERANCE = 0.10  # of the plan's rate: see the module doc


def _check_rate(pos: Position, rate: float, source: str) -> None:
    """Refuse a realised rate (rad/s) of the wrong sign or more than RATE_TOLERANCE off."""
    planned = rate_of(pos)
    if planned == 0.0 or abs(rate - planned) <= RATE_TOLERANCE * abs(planned):
        return
    raise StrapcalError(
        source,
        f"position {pos.name}",
        f"the logged table angle turns at {np.degrees(rate):+.6g} deg/s over the position, "
        f"where the plan gives {np.degrees(planned):+.6g} deg/s (service file line {pos.line}; "
        f"tolerance {100 * RATE_TOLERANCE:g} %): the file of another position (another rate "
        "or its sign)?",
    )


class AngleSteps:
    """The steps of one turning position's logged angle and time, across chunks."""

    def __init__(self) -> None:
        self._dpsi: list[np.ndarray] = []
        self._dt: list[np.ndarray] = []
        self._t: list[np.ndarray] = []
        self._last: tuple[float, float] | None = None

    def add(self, time: np.ndarray, angle: np.ndarray) -> None:
        """One chunk's time (s from the position's start) and unwrapped angle (rad)."""
        t, a = np.asarray(time, float), np.asarray(angle, float)
        if self._last is not None:
            t, a = np.r_[self._last[0], t], np.r_[self._last[1], a]
        if len(t) > 1:
            self._dpsi.append(np.diff(a))
            self._dt.append(np.diff(t))
            self._t.append(t[1:])
        self._last = (float(t[-1]), float(a[-1]))

    def check(
        self, service: ServiceFile, pos: Position, source: str, ref: StepRef | None = None
    ) -> None:
        """Raise StrapcalError (file, position, sample) on a step beyond the rule; the
        residuals' rate and the limit are `ref`'s where the repair estimated them
        (`stamp_limit`: the check then sees the repair's very residuals), else the
        steps' own."""
        if not self._dt:
            return
        dpsi, dt = np.concatenate(self._dpsi), np.concatenate(self._dt)
        span = float(dt.sum())
        if len(dt) < 3 or span <= 0.0:
            return
        rate = float(dpsi.sum()) / span
        _check_rate(pos, rate, source)
        if ref is not None and ref.rate is not None and ref.limit is not None:
            rate, limit = ref.rate, ref.limit
        else:
            limit = step_limit(dpsi - rate * dt, rate, *resolutions(service))
        r = dpsi - rate * dt
        bad = np.flatnonzero(np.abs(r) > limit)
        if not bad.size:
            return
        k = int(bad[0])
        t_after = np.concatenate(self._t)
        if (burst := long_burst_text(Steps(dpsi, dt, rate, limit), k, t_after)) is not None:
            raise StrapcalError(source, f"position {pos.name}", burst)
        t = t_after[k]
        raise StrapcalError(
            source,
            f"position {pos.name}",
            f"sample {k + 2} (t = {t:.6g} s): the logged table angle advances "
            f"{np.degrees(dpsi[k]):.6g} deg in a time step of {dt[k]:.6g} s, where the "
            f"position's rate ({np.degrees(rate):.6g} deg/s) gives "
            f"{np.degrees(rate * dt[k]):.6g} deg (limit ±{np.degrees(limit):.3g} deg; "
            f"{bad.size} such step{'s' if bad.size > 1 else ''}): a time column that jumps, "
            "or a table angle that skips?",
        )
