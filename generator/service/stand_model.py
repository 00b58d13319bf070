"""How the stand's accuracies act on a run: the stand-error model (one for everything).

A 1σ accuracy δs of a stand parameter can act as

* ``common``: one offset for the whole run (an encoder zero, a mis-set g);
* ``per-position``: an independent error at each placement of the table;
* ``both`` (the default): a common offset *and* an independent per-position error,
  the variance split evenly: σ_common² = σ_position² = δs²/2, so the total 1σ of
  any single position is still δs.

The site constants (g, Earth rate, latitude) are one value for the whole run
whatever the setting: they cannot change between placements. The setting acts on
the table's parameters (rate, ψI, ψM, ψO, χ). The regression's σ_stand, the
canonical propagation, the simulator's draws and the Monte Carlo all read
`variance_split`; the results file records the setting.
"""

from __future__ import annotations

import dataclasses
from typing import Literal

from lxml import etree
from strapcal.errors import StrapcalError
from strapcal.service.stand import Stand
from strapcal.service.xmlsafe import child, where

StandErrorModel = Literal["common", "per-position", "both"]
MODELS: tuple[str, ...] = ("common", "per-position", "both")
DEFAULT_MODEL: StandErrorModel = "both"
SITE_PARAMETERS = ("g", "earth_rate", "latitude")  # always common to the run
# The table's common offsets the regression may estimate with K (<accuracy estimate>):
# g, Ω_E and φ act like every channel's scale and axis, never separable from K.
ESTIMABLE = ("psi_i", "psi_m", "psi_o", "chi", "rate")


def variance_split(model: str, name: str) -> tuple[float, float]:
    """(common, per-position) fractions of the variance δs² of stand parameter
    `name` (STAND_PARAMETERS spelling) under `model`; they add up to 1."""
    if name in SITE_PARAMETERS or model == "common":
        return 1.0, 0.0
    if model == "per-position":
        return 0.0, 1.0
    if model == "both":
        return 0.5, 0.5
    raise ValueError(f"unknown stand-error model {model!r}")


def stand_split(stand: Stand, name: str, model: str | None = None) -> tuple[float, float]:
    """`variance_split` of stand parameter `name` under `model` (default the stand's),
    except the turn rate where it comes from the sample clock (`Stand.clock_rate`): one
    period b̂ fitted over the whole run times every logged turn, so its error is one
    common error of the run."""
    if name == "rate" and stand.clock_rate > 0.0:
        return 1.0, 0.0
    return variance_split(model or stand.error_model, name)


def with_error_model(stand: Stand, stand_elem: etree._Element | None, path: str) -> Stand:
    """`stand` with the error model of <accuracy model="..."> (default both) and the
    common offsets <accuracy estimate="..."> asks the regression to estimate."""
    acc = None if stand_elem is None else child(stand_elem, "accuracy")
    model = DEFAULT_MODEL if acc is None else acc.get("model", DEFAULT_MODEL)
    if model not in MODELS:
        raise StrapcalError(
            path, where(acc), f"stand-error model {model!r}: use common, per-position or both"
        )
    estimate = _estimate(stand, acc, model, path)
    return dataclasses.replace(stand, error_model=model, estimate=estimate)


def _estimate(stand: Stand, acc: etree._Element | None, model: str, path: str) -> tuple[str, ...]:
    """The names of <accuracy estimate="psi-i psi-m ..."> (STAND_PARAMETERS spelling),
    checked: each estimable, once, with a common part to estimate."""
    names = [] if acc is None else (acc.get("estimate") or "").split()
    out: list[str] = []
    for xml_name in names:
        name = xml_name.replace("-", "_")
        if name not in ESTIMABLE:
            raise StrapcalError(
                path,
                where(acc),
                f"estimate names {xml_name!r}: only the table's psi-i, psi-m, psi-o, chi "
                "and rate can be estimated with K",
            )
        if name in out:
            raise StrapcalError(path, where(acc), f"estimate names {xml_name} twice")
        if getattr(stand.accuracy, name) == 0.0:
            raise StrapcalError(
                path,
                where(acc),
                f"estimate names {xml_name} but its accuracy is 0 (exact): nothing to estimate",
            )
        if variance_split(model, name)[0] == 0.0:
            raise StrapcalError(
                path,
                where(acc),
                f"estimate names {xml_name} but the stand-error model is per-position: "
                "there is no common offset to estimate",
            )
        out.append(name)
    return tuple(out)
