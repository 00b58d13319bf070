"""The protocol's error-budget table: every regression parameter's σ parts side by side.

One column per part of the printed σ (`strapcal.results.parts.parameter_parts`: the
temperature-reading part only where some parameter has one, "—" where another has
none), their quadrature sum σ total (the u of the parameter tables), then the other routes for
comparison: the eq. (19) bound, the canonical σ, the Monte Carlo spread.
"""

from __future__ import annotations

from strapcal.render.protocol.cells import Table, parameter_name, table
from strapcal.render.protocol.format import Formatter
from strapcal.render.protocol.tables import Words, unit_text
from strapcal.results import Results
from strapcal.results.parts import parameter_parts

# The column heading of each part of the printed σ.
PART_HEADS = {
    "sigma_noise": "sigma-noise",
    "sigma_bias_instability": "sigma-bias",
    "sigma_stand": "sigma-stand",
    "sigma_temperature": "sigma-temperature",
}


def budget_table(r: Results, f: Formatter, w: Words) -> Table:
    """Every regression parameter's σ by part (noise, bias instability, stand), their
    total, and by the other routes: eq. (19), canonical, Monte Carlo ('—': none)."""
    if r.budget is None:
        raise ValueError("the results file has no budget section")
    rows = []
    parts = max((parameter_parts(e) for e in r.budget.parameters), key=len, default=())
    for k, e in enumerate(r.budget.parameters):
        p = f"budget.parameters[{k}]"
        opt = [
            _cell(getattr(e, n), f"{p}.{n}", e.unit, f)
            for n in ("sigma_canonical", "sigma_monte_carlo")
        ]
        rows.append(
            [
                f.text(e.channel, p + ".channel"),
                parameter_name(e.parameter),
                *(_cell(getattr(e, n), f"{p}.{n}", e.unit, f) for n in parts),
                f.num(e.sigma_total, p + ".sigma_total", e.unit),
                f.num(e.bound, p + ".bound", e.unit),
                *opt,
                unit_text(e.unit, w),
            ]
        )
    head = [w("channel"), w("parameter")]
    head += [w(PART_HEADS[n]) for n in parts]
    head += [w("sigma-total"), w("bound-19"), w("sigma-canonical"), w("sigma-mc"), w("unit")]
    n = len(parts) + 4
    return table(head, rows, ["left", "left"] + ["right"] * n + ["left"])


def _cell(v: float | None, source: str, unit: str, f: Formatter) -> str:
    """A σ cell: the number at Results path `source`, or "—" where there is none."""
    return "\u2014" if v is None else f.num(v, source, unit)
