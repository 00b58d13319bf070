"""Plausibility of each position's data before the fit: do the readings look like
what the plan says the table did?

With the nominal channel model (eq. 7, `strapcal.fit.nominal_levels`) each channel's
mean reading over a position gives the mean physical input along its axis; the table
angles (and the commanded rate) give what that input should be: the mean of the
nominal input vectors R over the position's samples (gravity in body axes, body
rate). A position whose means disagree with it by more than the nominal model can
explain (the allowance ℓ of `nominal_levels`) is refused: a swapped, mislabelled or
corrupted file cannot reach the fit.

The message says what was measured against what was expected, channel by channel:
* every channel that is off fits the plan × 1/f for one f of `strapcal.fit.unit_mixup`
  (57.3, 1/57.3, 9.81, 1/9.81, −1): the unit mix-up or flipped sign is named;
* else each channel that is off, its sensed input, the plan's, and their ratio; a
  direction ("gravity along −z, expected +y") only where two or more channels are off
  and the data show an input of the planned size (|û| within ℓ of |ū|): a rotated
  input, i.e. another position's data. One channel off says nothing of a direction.
* the plan positions whose inputs the data do fit (every kind's channels held against
  them, best first, up to three), if any does; where a flipped sign fits too (a ±face or
  ±rate twin of the position), both are named.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
from strapcal.errors import StrapcalError
from strapcal.fit.nominal_levels import SLICE, UNIT, Nominal, nominal, sensing_axis
from strapcal.fit.static_rates import check_static_rates
from strapcal.fit.unit_mixup import mixups_at
from strapcal.service import ServiceFile

__all__ = ["check_plausible", "sensing_axis"]
_AXES = ("x", "y", "z")
MAX_NAMED = 3  # plan positions the data fit, named in a refusal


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
    plan expects (module doc), and the plan position the data look like if one fits.
    """
    # A mean so large that μ + β·n̄ or e·ū overflows is named below, never warned about.
    with np.errstate(all="ignore"):
        for kind in SLICE:
            nom = nominal(service, kind)
            if nom is not None:
                _check_kind(service, nom, means, mean_inputs, sources or {})
    # The Earth rate at rest, with the bias fitted out: swapped statics of a gyro-only unit.
    check_static_rates(service, means, mean_inputs, sources)


def _check_kind(
    service: ServiceFile,
    nom: Nominal,
    means: Mapping[str, np.ndarray],
    mean_inputs: Mapping[str, np.ndarray],
    sources: Mapping[str, str],
) -> None:
    """`check_plausible` for the channels of one kind (`nom`)."""
    for pos in service.plan.positions:
        if pos.name not in means or pos.name not in mean_inputs:
            continue
        if not np.all(np.isfinite(np.asarray(means[pos.name])[nom.idx])):
            continue  # the quality checks own non-finite data
        seen = nom.sensed(means[pos.name])
        u = nom.input(mean_inputs[pos.name])
        off = np.abs(seen - nom.E @ u)
        limit = nom.limit(u)
        where = (sources.get(pos.name, service.path), f"position {pos.name}")
        if not (np.all(np.isfinite(off)) and np.all(np.isfinite(limit))):
            raise StrapcalError(
                *where,
                f"the {nom.kind} readings' mean or the plan's mean input is so large that the "
                "nominal model overflows (a corrupted value?)",
            )
        if np.all(off <= limit):
            continue
        bad = [nom.idx[j] for j in np.flatnonzero(off > limit)]
        mixup = mixups_at(service, means, mean_inputs, pos.name, bad)
        raise StrapcalError(
            *where,
            _message(service, pos.name, nom, seen, u, off, limit, means, mean_inputs, mixup),
        )


def _channels_text(service, nom: Nominal, seen, u, off, limit) -> str:
    """ "G1 senses 1.52 rad/s where the plan gives −0.0831 rad/s (−18.3×)" per channel off."""
    chans, unit = service.device.channels, UNIT[nom.kind]
    parts = []
    for j in np.argsort(-off / limit):
        if off[j] <= limit[j]:
            continue
        x = float(nom.E[j] @ u)
        ratio = f" ({seen[j] / x:.3g}×)" if abs(x) > limit[j] else ""
        parts.append(
            f"{chans[nom.idx[j]].id} senses {seen[j]:.4g} {unit} where the plan gives "
            f"{x:.4g} {unit}{ratio}"
        )
    return ", ".join(parts)


def _fit_scores(
    service: ServiceFile, n: np.ndarray, mean_inputs: Mapping[str, np.ndarray], name: str
) -> dict[str, float]:
    """max over channels of |μ + β·n̄ − e·ū_other| / ℓ (ℓ at `name`'s own input) of the
    mean readings n̄ (C,) against each other position's mean input (1 or less: fits)."""
    out: dict[str, float] = {}
    for kind in SLICE:
        nom = nominal(service, kind)
        if nom is None:
            continue
        seen, limit = nom.sensed(n), nom.limit(nom.input(mean_inputs[name]))
        for other, r in mean_inputs.items():
            if other != name:
                score = float(np.max(np.abs(seen - nom.E @ nom.input(r)) / limit))
                out[other] = max(out.get(other, 0.0), score if np.isfinite(score) else np.inf)
    return out


def _message(service, name, nom: Nominal, seen, u, off, limit, means, mean_inputs, mixup) -> str:
    chans, unit = service.device.channels, UNIT[nom.kind]
    # The plan positions whose nominal inputs the data fit, best first, every kind's
    # channels held against them (gravity alone cannot tell the statics of one face
    # apart); a ±face or ±rate twin shares its inputs with another, so each one is named.
    scores = _fit_scores(service, means[name], mean_inputs, name)
    fit = sorted((s, k, p) for k, (p, s) in enumerate(scores.items()) if s <= 1)
    names = [f"{p}'s" for _, _, p in fit[:MAX_NAMED]] + ["…"] * (len(fit) > MAX_NAMED)
    like = f"{name}'s data look like {' or '.join(names)}" if fit else ""
    if mixup is not None:  # a ±face or ±rate twin fits a flipped sign as well: say both
        return f"{like} (a swapped or mislabelled file?), or {mixup}" if like else mixup
    worst = int(np.argmax(off / limit))
    what = "gravity" if nom.kind == "accelerometer" else "rate"
    shown = _channels_text(service, nom, seen, u, off, limit)
    est = _estimate(nom.E, seen)
    size = float(np.linalg.norm(u))
    if (
        est is not None
        and size > 0
        and int(np.sum(off > limit)) >= 2
        and abs(float(np.linalg.norm(est)) - size) <= float(np.min(limit))
    ):
        shown = f"{what} along {_direction(est)}, expected {_direction(u)}: {shown}"
    return (
        f"{like + ': ' if like else ''}{shown} — the {nom.kind} readings do not fit the table "
        f"position the plan gives (channel {chans[nom.idx[worst]].id} off by {off[worst]:.3g} "
        f"{unit}, the nominal model explains {limit[worst]:.3g} {unit}); a swapped, "
        "mislabelled or corrupted file?"
    )
