"""The protocol's table of the length groups behind the bias instability part of σ.

Where no correlation time is stated and the plan's positions differ in length, each
group of positions of similar length carries its own mean-offset variance
(strapcal.analysis.bias_length; the results file's channel-fit/bias-length-groups):
one row per group, every number traced to the results file.
"""

from __future__ import annotations

import math

from strapcal.render.protocol.cells import Table, table
from strapcal.render.protocol.format import Formatter
from strapcal.render.protocol.tables import Words, reading_unit
from strapcal.render.typst.escape import TypstSafe
from strapcal.results import Results

DOF_DIGITS = 2  # ν is an estimate's dof: two digits say all it holds


def length_groups_table(r: Results, f: Formatter, w: Words) -> Table | None:
    """Per channel with length groups, per group: its position lengths (s), how many
    positions, the offset σ used and the data's σ (reading units), ν; None where no
    channel has groups."""
    rows = []
    for i, fit in enumerate(r.fits):
        for j, g in enumerate(fit.bias_length_groups or ()):
            p = f"fits[{i}].bias_length_groups[{j}]"
            lengths = f.num(g.shortest, p + ".shortest", "s")
            if g.longest != g.shortest:
                lengths = TypstSafe(f"{lengths}\u2013{f.num(g.longest, p + '.longest', 's')}")
            dof = "\u221e" if math.isinf(g.dof) else f.num(g.dof, p + ".dof", "", DOF_DIGITS)
            rows.append(
                [
                    f.text(fit.channel, f"fits[{i}].channel"),
                    lengths,
                    f.count(g.positions, p + ".positions"),
                    f.num(g.sigma, p + ".sigma"),
                    f.num(g.sigma_data, p + ".sigma_data"),
                    dof,
                    reading_unit(fit, w),
                ]
            )
    if not rows:
        return None
    head = [
        w("channel"),
        w("group-lengths"),
        w("positions"),
        w("sigma-group-used"),
        w("sigma-group-data"),
        w("group-dof"),
        w("unit"),
    ]
    return table(head, rows, ["left", "right", "right", "right", "right", "right", "left"])
