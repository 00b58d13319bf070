"""The residual figure's bars are one SVG element with errorbar's geometry (issue 16)."""

from __future__ import annotations

import io

import matplotlib
import numpy as np
from matplotlib.backends.backend_svg import FigureCanvasSVG
from matplotlib.figure import Figure
from strapcal.render.figure_paths import vertical_bars


def _axes() -> tuple[Figure, matplotlib.axes.Axes]:
    fig = Figure(figsize=(4, 2))
    FigureCanvasSVG(fig)
    return fig, fig.add_subplot()


def _svg(fig: Figure) -> str:
    buf = io.BytesIO()
    with matplotlib.rc_context({"svg.hashsalt": "t", "path.simplify": False}):
        fig.savefig(buf, format="svg", metadata={"Date": None})
    return buf.getvalue().decode()


def test_bars_are_one_path_with_the_errorbar_segments() -> None:
    x = np.arange(50.0)
    y = np.sin(x)
    e = 0.1 + 0.01 * x
    fig, ax = _axes()
    line = vertical_bars(ax, x, y - e, y + e, "C0", 0.5)
    ref_fig, ref_ax = _axes()
    ref = ref_ax.errorbar(x, y, yerr=e, fmt="none", elinewidth=0.5, capsize=0)
    ref_segments = np.asarray(ref.lines[2][0].get_segments())  # (50, 2, 2)
    # the same end points, bar by bar, in data units
    xy = line.get_xydata().reshape(-1, 3, 2)[:, :2, :]
    np.testing.assert_array_equal(xy, ref_segments)
    assert line.get_solid_capstyle() == "butt" and line.get_linewidth() == 0.5
    # one <path> for the 50 bars (errorbar writes one per bar)
    ours, theirs = _svg(fig), _svg(ref_fig)
    assert ours.count("<path") + 49 <= theirs.count("<path")
    assert ours.count("\nM ") >= 49  # the 50 bars: sub-paths of that one element
