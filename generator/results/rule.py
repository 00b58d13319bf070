"""The verdict rule, in one place: the calibration applies it, every reader of a
results file re-applies it to the values it reads; a unit or channel without any
tolerance has no verdict (None), stored as such."""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence

from strapcal.results.analyses import ChannelVerdict, Verdict
from strapcal.results.document import Results


def passes(value: float, nominal: float, tolerance: float | None) -> bool | None:
    """A parameter passes iff its estimate is finite and |value − nominal| ≤ tolerance
    (same units); None without a tolerance. A NaN or infinite estimate fails."""
    if tolerance is None:
        return None
    return bool(math.isfinite(value) and abs(value - nominal) <= tolerance)


def verdict_from(channels: Sequence[tuple[str, Sequence[tuple[str, bool | None]]]]) -> Verdict:
    """The stored verdict from each channel's (parameter name, passed) pairs, passed
    None for a parameter without a tolerance. A channel passes iff none of its
    toleranced parameters fails; it has no verdict (None) when none has a tolerance.
    Overall likewise over the channels that have one: None ("no verdict") when no
    parameter of the unit has a tolerance, never a pass by default."""
    chans = []
    for channel, params in channels:
        decided = [(name, ok) for name, ok in params if ok is not None]
        failed = tuple(name for name, ok in decided if ok is False)
        chans.append(ChannelVerdict(channel, (not failed) if decided else None, failed))
    decided_chans = [c.passed for c in chans if c.passed is not None]
    return Verdict(all(decided_chans) if decided_chans else None, tuple(chans))


def undecided_as_no_verdict(r: Results) -> Results:
    """`r` with the verdict of a file written before "no verdict" was stored: such a
    file says passed="true" for a channel (and a unit) without any tolerance, which
    is read here as no verdict. A verdict that was decided is kept as stored."""
    fits = {f.channel: f for f in r.fits}

    def undecided(c: ChannelVerdict) -> bool:
        fit = fits.get(c.channel)
        return fit is not None and all(p.tolerance is None for p in fit.parameters)

    chans = tuple(
        dataclasses.replace(c, passed=None)
        if c.passed is True and not c.failed_parameters and undecided(c)
        else c
        for c in r.verdict.channels
    )
    overall = r.verdict.passed
    if overall is True and chans and all(c.passed is None for c in chans):
        overall = None
    if chans == r.verdict.channels and overall == r.verdict.passed:
        return r
    return dataclasses.replace(r, verdict=Verdict(overall, chans))
