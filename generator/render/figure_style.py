"""Tick labels, axis scales and legends of the protocol's figures (matplotlib).

Shared by `strapcal.render.figures`: the decimal sign of the document's language
on every numeric tick (GOST 8.417: a comma in Russian), a log axis only where the
values span enough decades to need one, and legends placed outside the data.
"""

from __future__ import annotations

from typing import Any

import matplotlib
import matplotlib.axes
import matplotlib.ticker
import numpy as np
from matplotlib.figure import Figure


class _DecimalSign(matplotlib.ticker.Formatter):
    """Another formatter's tick labels with `sign` for the decimal point (GOST 8.417:
    a comma in Russian); in mathtext `{,}`, so no space follows the comma."""

    def __init__(self, inner: matplotlib.ticker.Formatter, sign: str) -> None:
        self.inner, self.sign = inner, sign

    def _swap(self, text: str) -> str:
        return text.replace(".", "{,}" if "$" in text else self.sign)

    def __call__(self, x: float, pos: int | None = None) -> str:
        return self._swap(self.inner(x, pos))

    def set_axis(self, axis: Any) -> None:
        super().set_axis(axis)
        self.inner.set_axis(axis)

    def set_locs(self, locs: Any) -> None:
        self.inner.set_locs(locs)

    def get_offset(self) -> str:
        return self._swap(self.inner.get_offset())


def decimal_ticks(fig: Figure, sign: str) -> None:
    """Every numeric tick label of `fig` with `sign` as the decimal sign."""
    if sign == ".":
        return
    for ax in fig.axes:
        for axis in (ax.xaxis, ax.yaxis):
            for get, put in (
                (axis.get_major_formatter, axis.set_major_formatter),
                (axis.get_minor_formatter, axis.set_minor_formatter),
            ):
                inner = get()
                if not isinstance(inner, matplotlib.ticker.FixedFormatter | _DecimalSign):
                    put(_DecimalSign(inner, sign))


def value_scale(ax: matplotlib.axes.Axes, values: np.ndarray) -> None:
    """A log y axis only when the values span more than a decade and a half; a narrow
    range on a log axis prints 1.002·10⁰ … labels. The linear axis uses an offset."""
    v = np.asarray(values, dtype=float)
    v = v[np.isfinite(v)]
    if v.size and np.all(v > 0) and v.max() / v.min() > 30.0:
        ax.set_yscale("log")
        return
    fmt = matplotlib.ticker.ScalarFormatter(useMathText=True)
    fmt.set_powerlimits((-3, 4))
    ax.yaxis.set_major_formatter(fmt)


def legend_below(ax: matplotlib.axes.Axes, entries: int) -> None:
    """The legend under the axes, outside the data, in as many columns as fit."""
    ax.legend(
        loc="upper center",
        bbox_to_anchor=(0.5, -0.22),
        ncols=min(max(entries, 1), 3),
        frameon=False,
    )
