"""The protocol's residual figure: each position's mean residual and RMS, one
panel per channel (SVG bytes, drawn once per input; see `strapcal.render.figures`)."""

from __future__ import annotations

from collections.abc import Sequence

import matplotlib
import numpy as np
from matplotlib.lines import Line2D
from matplotlib.ticker import ScalarFormatter
from strapcal.render.figure_cache import svg_cached
from strapcal.render.figure_paths import vertical_bars
from strapcal.render.figures import _RC, _new_figure, _svg


@svg_cached
def residual_panels(
    channels: Sequence[str],
    means: Sequence[np.ndarray],
    rms: Sequence[np.ndarray],
    flagged: Sequence[np.ndarray],
    xlabel: str,
    ylabel: str,
    labels: tuple[str, str, str],
) -> bytes:
    """One panel per channel: each position's mean residual, its RMS as a bar, and
    the flagged positions (indices) as red crosses; one SVG, drawn once per input.
    `labels`: the legend's words for the markers and the decimal sign.

    Vector markers, not `figures.residuals_per_channel`'s rasterized scatter: the
    results hold per-position values (a few hundred points), and a raster image
    makes `typst_compile.missing_glyphs` scan its bytes for seconds.
    """
    with matplotlib.rc_context(_RC):
        fig = _new_figure((6.3, 1.2 + 1.15 * len(channels)))
        axes = fig.subplots(len(channels), 1, sharex=True, squeeze=False)[:, 0]
        for ax, ch, mean, bar, flags in zip(axes, channels, means, rms, flagged):
            x = np.arange(mean.size)
            # errorbar's look (bars under the markers), one SVG element per kind of mark
            vertical_bars(ax, x, mean - bar, mean + bar, "C0", 0.5)
            ax.plot(x, mean, "o", color="C0", markersize=1.8, zorder=2.1)
            ax.plot(x[flags], mean[flags], "x", color="tab:red", markersize=5)
            ax.set_ylabel(f"{ch}\n{ylabel}")
            ax.yaxis.set_major_formatter(ScalarFormatter(useMathText=True))  # ×10⁻⁶, not 1e-6
        # What the markers are: the legend above the panels, outside the data, at the
        # right: the first panel's ×10⁻ⁿ offset sits above its left end.
        handles = [
            Line2D([], [], marker="o", linestyle="", markersize=3, label=labels[0]),
            Line2D([], [], marker="x", linestyle="", color="tab:red", label=labels[1]),
        ]
        axes[0].legend(
            handles=handles, loc="lower right", bbox_to_anchor=(1.0, 1.0), ncols=1, frameon=False
        )
        axes[-1].set_xlabel(xlabel)
        fig.tight_layout()
        return _svg(fig, labels[2])
