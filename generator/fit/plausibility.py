"""Plausibility of each position's data before the fit: do the readings look like
what the plan says the table did?

With the nominal channel model (eq. 7: e·u = μ + β·n, e the nominal sensing axis of
α_X, α_Z; μ, β the nominal bias and scale) each channel's mean reading over a
position gives the mean physical input along its axis; the table angles (and the
commanded rate) give what that input should be: the mean of the nominal input
vectors R over the position's samples (gravity in body axes, body rate). A
position whose means disagree with it by more than the nominal model can explain
is refused, and the plan position whose inputs the data do fit is named: a
swapped, mislabelled or corrupted file cannot reach the fit.

What the nominal model can explain: 10 % of the input's size (scale and
misalignment far beyond any tolerance) plus the channel's bias tolerance, plus
2 % of g or of the plan's largest rate as a floor.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
from strapcal.errors import StrapcalError
from strapcal.fit.static_rates import check_static_rates
from strapcal.service import Channel, ServiceFile

_SLICE = {"accelerometer": slice(1, 4), "gyro": slice(4, 7)}
_RELATIVE = 0.10  # of |input|: nominal scale and axes are far better than this
_FLOOR = 0.02  # of the kind's full input (g, or the plan's largest rate)
_AXES = ("x", "y", "z")


def sensing_axis(ch: Channel) -> np.ndarray:
    """The nominal unit sensing axis e of a channel from α_X, α_Z (eq. 7):
    e = [cos α_Z, −sin α_Z cos α_X, sin α_Z sin α_X]."""
    sz = np.sin(ch.alpha_z)
    return np.array([np.cos(ch.alpha_z), -sz * np.cos(ch.alpha_x), sz * np.sin(ch.alpha_x)])


def _bias_tolerance(ch: Channel) -> float:
    return next((t.limit for t in ch.tolerances if t.parameter == "mu"), 0.0)


def _direction(u: np.ndarray) -> str:
    """ "−y" for a vector mostly along −y (body axes)."""
    k = int(np.argmax(np.abs(u)))
    return f"{'+' if u[k] >= 0 else '−'}{_AXES[k]}"


def _estimate(rows: np.ndarray, values: np.ndarray) -> np.ndarray | None:
    """The input vector the channels see, by least squares, or None if they do not
    span three dimensions."""
    if rows.shape[0] < 3 or np.linalg.matrix_rank(rows, tol=1e-6) < 3:
        return None
    return np.linalg.lstsq(rows, values, rcond=None)[0]


def check_plausible(
    service: ServiceFile,
    means: Mapping[str, np.ndarray],
    mean_inputs: Mapping[str, np.ndarray],
    sources: Mapping[str, str] | None = None,
) -> None:
    """Raise StrapcalError for the first position whose mean readings (reading units,
    device order) contradict its mean nominal inputs R (SI, eq. 2-4); `sources`
    names each position's file for the message.

    The message names the position, the channels, what the data show and what the
    plan expects, and the plan position the data look like if one fits.
    """
    chans = service.device.channels
    full = {
        "accelerometer": service.stand.g,
        "gyro": max([abs(p.rate) for p in service.plan.positions] + [service.stand.earth_rate]),
    }
    for kind, part in _SLICE.items():
        idx = [i for i, c in enumerate(chans) if c.kind == kind]
        if not idx:
            continue
        E = np.array([sensing_axis(chans[i]) for i in idx])
        mu = np.array([chans[i].bias for i in idx])
        beta = np.array([chans[i].scale for i in idx])
        slack = np.array([_bias_tolerance(chans[i]) for i in idx]) + _FLOOR * full[kind]
        for pos in service.plan.positions:
            if pos.name not in means or pos.name not in mean_inputs:
                continue
            n = np.asarray(means[pos.name])[idx]
            if not np.all(np.isfinite(n)):
                continue  # the quality checks own non-finite data
            seen = mu + beta * n  # e·u per channel (eq. 7), SI
            u = np.asarray(mean_inputs[pos.name])[part]
            off = np.abs(seen - E @ u)
            limit = slack + _RELATIVE * np.linalg.norm(u)
            if np.all(off <= limit):
                continue
            raise StrapcalError(
                (sources or {}).get(pos.name, service.path),
                f"position {pos.name}",
                _message(service, pos.name, kind, idx, E, seen, u, off, limit, mean_inputs, part),
            )
    # The Earth rate at rest, with the bias fitted out: swapped statics of a gyro-only unit.
    check_static_rates(service, means, mean_inputs, sources)


def _message(service, name, kind, idx, E, seen, u, off, limit, mean_inputs, part) -> str:
    chans = service.device.channels
    worst = int(np.argmax(off / limit))
    what = "gravity" if kind == "accelerometer" else "rate"
    unit = "m/s^2" if kind == "accelerometer" else "rad/s"
    est = _estimate(E, seen)
    if est is not None and np.linalg.norm(u) > 0:
        shown = f"{what} along {_direction(est)}, expected {_direction(u)}"
    else:
        shown = (
            f"channel {chans[idx[worst]].id} sees {seen[worst]:.6g} where the plan gives "
            f"{float(E[worst] @ u):.6g} {unit}"
        )
    # The plan position whose nominal inputs the data fit best, if any fits.
    best, best_score = None, np.inf
    for other, r in mean_inputs.items():
        score = float(np.max(np.abs(seen - E @ np.asarray(r)[part]) / limit))
        if other != name and score < best_score:
            best, best_score = other, score
    like = f"{name}'s data look like {best}'s: " if best is not None and best_score <= 1 else ""
    return (
        f"{like}{shown} — the {kind} readings do not fit the table position the plan gives "
        f"(channel {chans[idx[worst]].id} off by {off[worst]:.3g} {unit}, the nominal model "
        f"explains {limit[worst]:.3g} {unit}); a swapped, mislabelled or corrupted file?"
    )
