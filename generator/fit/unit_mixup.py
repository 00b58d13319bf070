"""A channel logged in the wrong unit, or with its sign flipped, in one position: what
its mean reading says against what the plan expects.

A gyro logged in deg/s where the service file says rad/s reads 180/π ≈ 57.30 times what
the plan expects; the reverse 1/57.30 (on integer counts it then barely moves: long runs
of one value, which the stuck-reading check would otherwise blame on a frozen channel).
An accelerometer logged in m/s² for g reads 9.807×, in g for m/s² 1/9.807×; a reversed
axis or wiring reads −1×.

**Rule.** With the nominal channel model (eq. 7: sensed = μ + β·n̄, n̄ the position's
mean reading) and the plan's mean input along the nominal axis, x = e·ū, the position's
readings are put down to a factor f of the list below when (a) they do not fit as logged,
|μ + β·n̄ − x| > ℓ, (b) they fit once divided by f, |μ + β·n̄/f − x| ≤ ℓ, and (c) the plan
expects a level the allowance cannot hide, |x| > ℓ (a near-zero input cannot tell a
scale). ℓ is the allowance of `strapcal.fit.plausibility` (10 % of |ū| + the bias
tolerance + a 2 % floor). The factors differ by 5.8× or more, so (b) holds for at most
one of them. Clean data never reach this rule (it explains a refusal, it refuses
nothing itself).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
from strapcal.fit.nominal_levels import Nominal, nominal
from strapcal.service import ServiceFile

STANDARD_GRAVITY = 9.80665  # m/s², the g of a reading "in g" (CGPM 1901)

# (factor on the reading, what a technician should look for), per channel kind
FACTORS: dict[str, tuple[tuple[float, str, str], ...]] = {
    "gyro": (
        (180.0 / math.pi, "57.3×", "deg/s logged for rad/s?"),
        (math.pi / 180.0, "1/57.3×", "rad/s logged for deg/s?"),
        (-1.0, "−1×", "its sign flipped (axis or wiring reversed)?"),
    ),
    "accelerometer": (
        (STANDARD_GRAVITY, "9.81×", "m/s^2 logged for g?"),
        (1.0 / STANDARD_GRAVITY, "1/9.81×", "g logged for m/s^2?"),
        (-1.0, "−1×", "its sign flipped (axis or wiring reversed)?"),
    ),
}


@dataclass(frozen=True)
class UnitMixup:
    """A position's channel whose mean reading fits the plan only × 1/factor."""

    channel: str
    factor: float  # on the reading: logged = factor × meant
    ratio: str  # "57.3×"
    cause: str  # "deg/s logged for rad/s?"
    mean: float  # n̄, the position's mean reading as logged (reading units)
    meant: float  # (e·ū − μ)/β, the reading the plan's input gives (reading units)


def unit_factor(
    kind: str, channel: str, mean: float, mu: float, beta: float, expected: float, limit: float
) -> UnitMixup | None:
    """The factor f of `FACTORS[kind]` that explains a channel's mean reading `mean`
    (reading units) against the `expected` input (SI) within `limit` (SI), by the module
    doc's rule; None if the reading fits as logged, or no factor (or several) does."""
    sensed = mu + beta * mean  # eq. 7
    if not (abs(expected) > limit and abs(sensed - expected) > limit):
        return None
    hits = [
        UnitMixup(channel, f, ratio, cause, mean, (expected - mu) / beta)
        for f, ratio, cause in FACTORS.get(kind, ())
        if abs(mu + beta * mean / f - expected) <= limit
    ]
    return hits[0] if len(hits) == 1 else None


def _fits_as_logged(
    nom: Nominal, j: int, means: Mapping[str, np.ndarray], inputs: Mapping[str, np.ndarray]
) -> tuple[int, int]:
    """(positions with a clear input, of them those read as planned) of channel `j` of
    `nom` (the neighbours a one-position mix-up leaves as they are)."""
    clear = fine = 0
    for name, n in means.items():
        if name not in inputs or not np.all(np.isfinite(np.asarray(n)[nom.idx])):
            continue
        u = nom.input(inputs[name])
        x, ell = float(nom.E[j] @ u), float(nom.limit(u)[j])
        if abs(x) > ell:
            clear += 1
            fine += abs(float(nom.sensed(n)[j]) - x) <= ell
    return clear, fine


def mixups_at(
    service: ServiceFile,
    means: Mapping[str, np.ndarray],
    mean_inputs: Mapping[str, np.ndarray],
    position: str,
    channels: list[int],
) -> str | None:
    """The message naming a unit or sign mix-up of every channel in `channels` (device
    indices) at `position` (module doc's rule), or None unless each of them has one."""
    if position not in means or position not in mean_inputs or not channels:
        return None
    chans = service.device.channels
    texts = []
    for k in channels:
        nom = nominal(service, chans[k].kind)
        if nom is None:
            return None
        j = nom.idx.index(k)
        u = nom.input(mean_inputs[position])
        n = float(np.asarray(means[position])[k])
        m = unit_factor(
            nom.kind,
            chans[k].id,
            n,
            float(nom.mu[j]),
            float(nom.beta[j]),
            float(nom.E[j] @ u),
            float(nom.limit(u)[j]),
        )
        if m is None:
            return None
        others = {p: v for p, v in means.items() if p != position}
        clear, fine = _fits_as_logged(nom, j, others, mean_inputs)
        texts.append(unit_text(m, position, fine if fine == clear else None))
    return "; ".join(texts)


def unit_text(m: UnitMixup, position: str, others: int | None = None) -> str:
    """ "G1 in D27 reads 57.3× what the plan expects (…): deg/s logged for rad/s?";
    `others`: the count of its other positions that read as planned."""
    rest = f"; its other {others} positions with a clear input read as planned" if others else ""
    return (
        f"{m.channel} in {position} reads {m.ratio} what the plan expects (mean reading "
        f"{m.mean:.6g} where the plan's input, with the nominal bias and scale, gives "
        f"{m.meant:.6g}{rest}): {m.cause}"
    )
