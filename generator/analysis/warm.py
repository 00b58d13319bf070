"""Fill the derivation cache ahead of time (`strapcal cache --warm SERVICE`).

Derives every symbolic product a calibration of the service file's device and plan
takes from the cache (strapcal.model.derived): the reading models of each channel
kind in both views, the physical view, and — when the plan holds the canonical
positions — the canonical formulas, their views and the mean inputs' sensitivities.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from strapcal.errors import StrapcalError
from strapcal.service import ServiceFile


@dataclass(frozen=True)
class Warmed:
    """What warming did: each cache file and whether it was derived now (else it was
    already there, verified); `notes` the products left out and why."""

    files: tuple[tuple[Path, bool], ...]
    notes: tuple[str, ...]


def warm_cache(service: ServiceFile) -> Warmed:
    """Derive (or verify) every cached product a calibration of `service` uses."""
    from strapcal.analysis.canonical.derivatives import (
        canonical_formulas,
        input_jacobians,
        physical_jacobian,
    )
    from strapcal.analysis.canonical.formulas import canonical_inputs
    from strapcal.analysis.canonical.positions import find_canonical
    from strapcal.model import derived
    from strapcal.model.jacobians import model_jacobians
    from strapcal.model.physical import NAMES, PAPER_ANGLES
    from strapcal.model.view_source import view_functions

    derived.clear_memory()
    kinds = sorted({c.kind for c in service.device.channels if c.kind in NAMES})
    for kind in kinds:
        for view in ("instant", "full-turn"):
            model_jacobians(service.stand, kind, view)
        view_functions(kind, NAMES[kind], view="nominal")
        view_functions(kind, PAPER_ANGLES, view="paper")
    notes = []
    try:
        subset = find_canonical(
            service.plan, service.stand, require_turning="gyro" in kinds, source=service.path
        )
    except StrapcalError as err:
        notes.append(f"no canonical products: {err}")
    else:
        inputs = canonical_inputs(service.stand, subset)
        for kind in kinds:
            canonical_formulas(kind, subset, inputs)
            physical_jacobian(kind, None)
            physical_jacobian(kind, 0.0)  # the variant for an axis along x (α_X fixed)
        input_jacobians(service.stand)
    return Warmed(tuple(derived.loaded_products()), tuple(notes))
