"""The picture `strapcal segment --plot` writes: the signals of a continuous log with the
sections it found shaded, to review before keeping the fragment.

Two panels against time (s): the body rate |ω| (deg/s, nominal scales, gyro bias the
median of the log, as the detection sees it) with the static threshold dashed, and the
specific force |a| (m/s^2). Static sections are shaded blue, moving sections matched to a
rotation or turn of the plan orange, unmatched transitions grey; each matched section is
labelled with its position name (statics on the upper row, motions on the lower).

Determinism: matplotlib's Agg canvas on a Figure of its own (no pyplot state), fixed
size and DPI, matplotlib's bundled DejaVu Sans, no "Software" text chunk in the PNG, so
the same log gives the same bytes. matplotlib is imported only when a plot is drawn.
"""

from __future__ import annotations

import io
import math
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from strapcal.errors import StrapcalError
from strapcal.readers.continuous import Section

if TYPE_CHECKING:
    from matplotlib.typing import RcKeyType

SIZE_IN = (12.0, 5.5)  # inches
DPI = 100  # so the PNG is 1200 x 550 pixels
STATIC, MOVING, TRANSITION = "#9ec5e8", "#f6b26b", "#d9d9d9"
_RC: dict[RcKeyType, Any] = {
    "font.family": "DejaVu Sans",
    "font.size": 8.0,
    "axes.grid": True,
    "grid.linewidth": 0.4,
    "grid.alpha": 0.5,
    "lines.linewidth": 0.7,
    "path.simplify": False,  # simplification depends on the figure size in pixels
    "agg.path.chunksize": 0,
}


@dataclass(frozen=True)
class Signals:
    """The log's signals per sample: body rate norm (rad/s) and specific-force norm
    (m/s^2), at `sample_rate` Hz; `rate_threshold` is the static limit (rad/s)."""

    rate: np.ndarray
    force: np.ndarray
    sample_rate: float
    rate_threshold: float


def segment_png(signals: Signals, sections: list[Section], title: str) -> bytes:
    """The PNG bytes (SIZE_IN at DPI) of the two panels with `sections` shaded."""
    import matplotlib
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    fs = signals.sample_rate
    t = np.arange(signals.rate.shape[0]) / fs
    with matplotlib.rc_context():
        # From matplotlib's defaults, not the user's matplotlibrc: the same bytes anywhere.
        matplotlib.rcdefaults()
        matplotlib.rcParams.update(_RC)
        fig = Figure(figsize=SIZE_IN, dpi=DPI)
        FigureCanvasAgg(fig)
        top, bottom = fig.subplots(2, 1, sharex=True)
        top.plot(t, np.degrees(signals.rate), color="black")
        limit = math.degrees(signals.rate_threshold)
        top.axhline(limit, color="#cc0000", ls="--", lw=0.8)
        # Linear up to the threshold, logarithmic above: the edges of a static, where
        # the rate crosses the threshold, stay visible beside turns of 100s of deg/s.
        top.set_yscale("symlog", linthresh=max(limit, 1e-6), linscale=1.0)
        peak = float(np.degrees(signals.rate.max())) if signals.rate.shape[0] else limit
        top.set_ylim(0.0, max(peak, limit) * 2.0)  # headroom for the motion labels
        top.set_ylabel("|ω|, deg/s")
        bottom.plot(t, signals.force, color="black")
        bottom.set_ylabel("|a|, m/s²")
        bottom.set_xlabel("time, s")
        for s in sections:
            t0, t1 = s.first / fs, (s.first + s.count) / fs
            colour = STATIC if s.kind == "static" else MOVING if s.position else TRANSITION
            for ax in (top, bottom):
                ax.axvspan(t0, t1, color=colour, alpha=0.6, lw=0, zorder=0)
            if s.position:
                # Statics and motions alternate: two label rows keep neighbours apart.
                y = 1.02 if s.kind == "static" else 0.93
                top.text(
                    (t0 + t1) / 2,
                    y,
                    s.position,
                    transform=top.get_xaxis_transform(),
                    ha="center",
                    va="bottom" if s.kind == "static" else "top",
                    fontsize=7,
                    clip_on=False,
                    bbox={"facecolor": "white", "alpha": 0.7, "lw": 0, "pad": 1.0},
                )
        top.set_xlim(0.0, t[-1] + 1.0 / fs if t.shape[0] else 1.0)
        fig.legend(
            handles=[
                Patch(color=STATIC, alpha=0.6, label="static"),
                Patch(color=MOVING, alpha=0.6, label="rotation / turn"),
                Patch(color=TRANSITION, alpha=0.6, label="transition"),
                Line2D([], [], color="#cc0000", ls="--", lw=0.8, label="static threshold"),
            ],
            loc="upper right",
            ncols=4,
            frameon=False,
        )
        fig.suptitle(title, x=0.01, ha="left", fontsize=9)
        fig.subplots_adjust(left=0.06, right=0.99, top=0.88, bottom=0.09, hspace=0.08)
        buf = io.BytesIO()
        fig.savefig(buf, format="png", dpi=DPI, metadata={"Software": None})
    return buf.getvalue()


def check_plot_path(path: str, inputs: list[str | None]) -> None:
    """StrapcalError (naming `path`) unless it names a .png file that is none of `inputs`
    and not a directory: checked before any work, so a typo costs nothing."""
    from strapcal.readers.confine import refuse_own_input

    if Path(path).suffix.lower() != ".png":
        raise StrapcalError(path, "--plot", "the plot is a PNG: give a file name ending .png")
    refuse_own_input(path, inputs, "plot")
    target = Path(path)
    if target.is_dir():
        raise StrapcalError(path, "--plot", "is a directory, not a file name")
    above = next((p for p in target.parents if p.exists()), None)
    if above is not None and not above.is_dir():
        raise StrapcalError(path, "--plot", f"cannot write the plot: {above} is not a directory")


def write_plot(path: str, png: bytes, inputs: list[str | None]) -> None:
    """Write `png` to `path` atomically (all or nothing); an unwritable path or one that
    would replace an input is a StrapcalError naming it."""
    from strapcal.atomic import write_bytes

    check_plot_path(path, inputs)
    try:
        write_bytes(path, png)
    except OSError as err:
        raise StrapcalError(path, "--plot", f"cannot write the plot: {err.strerror}") from None
