"""Many marks of one style drawn as one matplotlib artist (one SVG element).

`Axes.errorbar` draws its bars as a LineCollection, which the SVG backend writes
as one `<path>` element (with its own style and clip reference) per bar: 210
positions × 3 channels made 630 elements per residual figure, each one drawn
and serialised by matplotlib and parsed and converted again by Typst. One Line2D
whose segments are separated by NaN (matplotlib starts a new sub-path after a
NaN) is one element with the same strokes.
"""

from __future__ import annotations

import matplotlib.axes
import numpy as np
from matplotlib.lines import Line2D


def vertical_bars(
    ax: matplotlib.axes.Axes,
    x: np.ndarray,
    low: np.ndarray,
    high: np.ndarray,
    color: str,
    linewidth: float,
) -> Line2D:
    """One artist of vertical bars from (x, low) to (x, high), data units; `linewidth`
    in pt. Butt caps, like a LineCollection's, so a bar ends where its value does;
    z-order 2, that of errorbar's bars (its markers are at 2.1)."""
    x, low, high = (np.asarray(v, dtype=float).ravel() for v in (x, low, high))
    xs = np.column_stack([x, x, np.full_like(x, np.nan)]).ravel()
    ys = np.column_stack([low, high, np.full_like(x, np.nan)]).ravel()
    (line,) = ax.plot(xs, ys, "-", color=color, linewidth=linewidth, solid_capstyle="butt")
    return line
