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
LENGTH_DIGITS = 4  # a position length: at most this many significant digits (or its integer)


def _seconds(f: Formatter, value: float, source: str) -> TypstSafe:
    """A position length in s with no trailing zeros ("3", "10", "10.24", not "3.000"):
    the fewest significant digits that show it as LENGTH_DIGITS would, logged."""

    def whole(x: float) -> int:  # digits before the decimal point: never cut those
        return len(str(int(abs(x))))

    most = max(LENGTH_DIGITS, whole(value))
    target = float(f"{value:.{most}g}")  # what LENGTH_DIGITS show (99.999 → 100)
    least = min(whole(target), most)
    digits = next(d for d in range(least, most + 1) if float(f"{value:.{d}g}") == target)
    return f.num(value, source, "s", digits)


def length_groups_table(
    r: Results, f: Formatter, w: Words, channel: int | None = None
) -> Table | None:
    """Per channel with length groups, per group: its position lengths (s), how many
    positions, the offset σ used and the data's σ (reading units), ν; None where no
    channel has groups. `channel`: that fit's groups only, without the channel column
    (the documentation's table under each channel)."""
    rows = []
    for i, fit in enumerate(r.fits):
        if channel is not None and i != channel:
            continue
        for j, g in enumerate(fit.bias_length_groups or ()):
            p = f"fits[{i}].bias_length_groups[{j}]"
            lengths = _seconds(f, g.shortest, p + ".shortest")
            if g.longest != g.shortest:
                lengths = TypstSafe(f"{lengths}\u2013{_seconds(f, g.longest, p + '.longest')}")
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
        w("group-positions"),
        w("sigma-group-used"),
        w("sigma-group-data"),
        w("group-dof"),
        w("unit"),
    ]
    align = ["left", "right", "right", "right", "right", "right", "left"]
    if channel is not None:  # one channel: its name is the heading above
        head, align, rows = head[1:], align[1:], [row[1:] for row in rows]
    return table(head, rows, align)
