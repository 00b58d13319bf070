"""The protocol's table of the stand offsets estimated with K (nuisance parameters),
for the conditions section beside the stand accuracy; None when the results have none."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from strapcal.render.protocol.cells import stand_name, table
from strapcal.render.protocol.format import STAND_DISPLAY_UNITS, Formatter
from strapcal.render.protocol.tables import unit_text
from strapcal.render.typst.escape import TypstSafe
from strapcal.results import STAND_PARAMETERS, Results

Words = Callable[[str], TypstSafe]


def stand_estimate_section(r: Results, f: Formatter, w: Words) -> dict[str, Any] | None:
    """The estimated offsets (value, 1σ, prior 1σ, unit) and the ones left out with
    why (the results' kind, in the protocol's language); None without a stand estimate."""
    est = r.stand_estimate
    if est is None:
        return None
    rows = []
    for k, o in enumerate(est.offsets):
        unit = STAND_DISPLAY_UNITS[STAND_PARAMETERS.index(o.name)]
        src = f"stand_estimate.offsets[{k}]"
        rows.append(
            [
                stand_name(o.name),
                f.num(o.value, f"{src}.value", unit),
                f.num(o.sigma, f"{src}.sigma", unit),
                f.num(o.prior, f"{src}.prior", unit),
                unit_text(unit, w),
            ]
        )
    head = [w("parameter"), w("estimate"), w("sigma"), w("prior-sigma"), w("unit")]
    left = [TypstSafe(f"{stand_name(lo.name)}: {w(f'left-out-{lo.kind}')}") for lo in est.left_out]
    return {
        "table": table(head, rows, ["left", "right", "right", "right", "left"]) if rows else None,
        "left_out": left,
    }
