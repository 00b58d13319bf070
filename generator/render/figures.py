"""The protocol's figures as deterministic SVG bytes (matplotlib, no pyplot state).

Each function takes plain NumPy arrays and already translated labels (strings
with units, from `strapcal.i18n` and the caller) and returns SVG bytes; it
computes nothing that belongs to the analysis. Determinism: a fixed
`svg.hashsalt` (matplotlib otherwise names clip paths and markers with random
ids), no Date/Creator metadata, and text drawn as paths (`svg.fonttype = "path"`):
the glyph outlines come from matplotlib's bundled DejaVu Sans (Latin, Greek,
Cyrillic), so the figure does not depend on which fonts Typst or the viewer has.
The price is that figure text is not searchable in the PDF.
"""

from __future__ import annotations

import io
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any, cast

import matplotlib
import matplotlib.ticker
import numpy as np
from matplotlib.backends.backend_svg import FigureCanvasSVG
from matplotlib.figure import Figure
from matplotlib.projections.polar import PolarAxes
from strapcal.render.figure_cache import svg_cached
from strapcal.render.figure_style import decimal_ticks, legend_below, value_scale
from strapcal.render.mathtext_memo import share_parses
from strapcal.render.text_metrics import share_svg_metrics

if TYPE_CHECKING:
    from matplotlib.typing import RcKeyType

_RC: dict[RcKeyType, Any] = {
    "svg.hashsalt": "strapcal",
    "svg.fonttype": "path",
    "font.family": "DejaVu Sans",
    "font.size": 8.0,
    "axes.grid": True,
    "grid.linewidth": 0.4,
    "grid.alpha": 0.5,
    "lines.linewidth": 1.0,
    "lines.markersize": 3.0,
    "legend.fontsize": 7.0,
    "path.simplify": False,  # simplification depends on the figure size in pixels
}
_SIZE = (6.3, 3.4)  # inches: the A4 text width of lib.typ at 100 %
_CYCLE_STYLES = ("-", "--", ":", "-.")
share_parses()  # one mathtext parse per expression, not per renderer
share_svg_metrics()  # one measurement per text, not per renderer


def _new_figure(size: tuple[float, float] = _SIZE) -> Figure:
    """A Figure with its own SVG canvas (no global pyplot state)."""
    fig = Figure(figsize=size)
    FigureCanvasSVG(fig)
    return fig


def _svg(fig: Figure, decimal: str = ".") -> bytes:
    """Serialise `fig` as SVG with no date and no creator line; `decimal` the
    decimal sign of the tick labels."""
    decimal_ticks(fig, decimal)
    # `tight_layout()` leaves a placeholder layout engine, and with any engine set
    # savefig draws the whole figure once more (no output) before the real draw:
    # a third of the figure's time. The layout is already done, so drop it.
    fig.set_layout_engine(None)
    buf = io.BytesIO()
    # dpi only affects rasterized artists (the residual scatter).
    fig.savefig(buf, format="svg", dpi=150, metadata={"Date": None, "Creator": None})
    return buf.getvalue()


def _check_rows(name: str, values: np.ndarray, rows: int, cols: int | None = None) -> np.ndarray:
    """`values` as a 2-D float array of `rows` rows (and `cols` columns), or ValueError."""
    arr = np.atleast_2d(np.asarray(values, dtype=float))
    if arr.shape[0] != rows or (cols is not None and arr.shape[1] != cols):
        raise ValueError(
            f"{name}: shape {arr.shape}, expected ({rows}, {cols if cols is not None else 'n'})"
        )
    return arr


@svg_cached
def noise_vs_averaging_time(
    tau: np.ndarray,
    sigma_mean: np.ndarray,
    allan_deviation: np.ndarray,
    channels: Sequence[str],
    xlabel: str,
    ylabel: str,
    sigma_label: str,
    allan_label: str,
    decimal: str = ".",
) -> bytes:
    """Paper Fig. 1: σ of the mean and Allan deviation per channel versus τ (log-log).

    `tau` in s, shape (m,); `sigma_mean`, `allan_deviation` shape (channels, m) in
    the unit `ylabel` names. Non-positive values are left out (log axes).
    """
    tau = np.asarray(tau, dtype=float)
    s = _check_rows("sigma_mean", sigma_mean, len(channels), tau.size)
    a = _check_rows("allan_deviation", allan_deviation, len(channels), tau.size)
    with matplotlib.rc_context(_RC):
        fig = _new_figure()
        ax = fig.add_subplot()
        for i, ch in enumerate(channels):
            ok = (s[i] > 0) & (a[i] > 0)
            (line,) = ax.loglog(tau[ok], s[i][ok], "-", label=f"{ch}: {sigma_label}")
            ax.loglog(tau[ok], a[i][ok], "--", color=line.get_color(), label=f"{ch}: {allan_label}")
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        legend_below(ax, 2 * len(channels))
        fig.tight_layout()
        return _svg(fig, decimal)


def _position_ticks(ax: matplotlib.axes.Axes, positions: Sequence[str], most: int = 30) -> None:
    """Label at most `most` positions on the x axis: 217 labels would overlap."""
    step = max(1, int(np.ceil(len(positions) / most)))
    idx = np.arange(0, len(positions), step)
    ax.set_xticks(idx, [positions[int(i)] for i in idx], rotation=90)


@svg_cached
def error_per_position(
    positions: Sequence[str],
    errors: np.ndarray,
    channels: Sequence[str],
    xlabel: str,
    ylabel: str,
    decimal: str = ".",
) -> bytes:
    """Paper Fig. 2: the predicted error σN per position, one line per channel.

    `errors` shape (channels, positions), in the unit `ylabel` names (log axis
    when the values are positive and span more than a decade and a half).
    """
    e = _check_rows("errors", errors, len(channels), len(positions))
    with matplotlib.rc_context(_RC):
        fig = _new_figure()
        ax = fig.add_subplot()
        x = np.arange(len(positions))
        for i, ch in enumerate(channels):
            ax.plot(x, e[i], marker="o", linestyle=_CYCLE_STYLES[i // 10 % 4], label=ch)
        value_scale(ax, e)
        _position_ticks(ax, positions)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.legend(
            loc="lower center",
            bbox_to_anchor=(0.5, 1.0),
            ncols=min(len(channels), 6),
            frameon=False,
        )
        fig.tight_layout()
        return _svg(fig, decimal)


@svg_cached
def contributions_polar(
    names: Sequence[str],
    static: np.ndarray,
    dynamic: np.ndarray,
    static_label: str,
    dynamic_label: str,
    floor_label: str = "",
    decimal: str = ".",
    decades: int = 6,
) -> bytes:
    """Paper Fig. 3: partial error contributions, one spoke per source, log radius.

    `static`, `dynamic`: |contribution| of each named source (stand or channel
    parameter, noise) at one static and one dynamic position, same unit. The
    radius spans `decades` decades below the largest value (a contribution of
    10⁻²⁶ of it is not worth a scale); smaller values and zeros are drawn at that
    floor, at the centre, and `floor_label` (if given) says so in the legend.
    """
    vals = _check_rows("contributions", np.vstack([static, dynamic]), 2, len(names))
    vals = np.abs(vals)
    positive = vals[vals > 0]
    top = positive.max() if positive.size else 1.0
    floor = 10.0 ** (np.floor(np.log10(top)) - decades)
    vals = np.where(vals > floor, vals, floor)
    theta = np.linspace(0, 2 * np.pi, len(names), endpoint=False)
    closed = np.append(theta, theta[0])
    with matplotlib.rc_context(_RC):
        fig = _new_figure((6.3, 4.6))
        ax = cast(PolarAxes, fig.add_subplot(projection="polar"))
        ax.set_rscale("log")
        ax.set_rlim(floor, vals.max() * 2)
        for row, label, style in ((vals[0], static_label, "-o"), (vals[1], dynamic_label, "--s")):
            ax.plot(closed, np.append(row, row[0]), style, label=label)
        if floor_label:
            ax.plot([], [], " ", label=floor_label)  # a legend line, no data
        ax.set_xticks(theta, list(names))
        # One label every few decades, along a spoke between two sources: a label
        # per decade over ten decades piles up on the 0° spoke.
        lo, hi = int(np.floor(np.log10(floor))), int(np.ceil(np.log10(vals.max() * 2)))
        step = max(2, (hi - lo) // 4)
        ax.set_yticks([10.0**k for k in range(lo, hi + 1, step)])
        ax.yaxis.set_minor_locator(matplotlib.ticker.NullLocator())
        ax.set_rlabel_position(float(np.degrees(theta[1] / 2)) if len(theta) > 1 else 22.5)
        ax.tick_params(axis="y", labelsize=7)
        ax.legend(loc="upper left", bbox_to_anchor=(0.72, -0.02), frameon=False)
        fig.tight_layout()
        return _svg(fig, decimal)


def _decimate(x: np.ndarray, y: np.ndarray, most: int) -> tuple[np.ndarray, np.ndarray]:
    """Every k-th point so at most `most` remain: an SVG of 10⁶ dots is unusable."""
    step = max(1, int(np.ceil(x.size / most)))
    return x[::step], y[::step]


@svg_cached
def residuals_per_channel(
    residuals: Sequence[np.ndarray],
    positions: Sequence[np.ndarray],
    channels: Sequence[str],
    xlabel: str,
    ylabel: str,
    max_points: int = 4000,
    decimal: str = ".",
) -> bytes:
    """Paper Fig. 4–6: calibration residuals of each channel versus sample index.

    `residuals[i]`: the residuals of channel i (unit of `ylabel`), `positions[i]`:
    the position index of each sample, used for the colour. At most
    `max_points` points per channel are drawn (every k-th sample).
    """
    if not len(residuals) == len(positions) == len(channels):
        raise ValueError("residuals, positions and channels differ in length")
    n = len(channels)
    with matplotlib.rc_context(_RC):
        fig = _new_figure((6.3, 1.5 + 1.3 * n))
        axes = fig.subplots(n, 1, sharex=True, squeeze=False)[:, 0]
        for ax, r, p, ch in zip(axes, residuals, positions, channels):
            r, p = np.asarray(r, dtype=float), np.asarray(p)
            if r.shape != p.shape:
                raise ValueError(f"channel {ch}: {r.size} residuals but {p.size} position indices")
            x, y = _decimate(np.arange(r.size), r, max_points)
            ax.scatter(
                x,
                y,
                c=p[x] % 10,
                cmap="tab10",
                vmin=0,
                vmax=9,
                s=1.5,
                linewidths=0,
                rasterized=True,
            )  # vector dots: ~100 bytes each
            ax.set_ylabel(f"{ch}\n{ylabel}")
        axes[-1].set_xlabel(xlabel)
        fig.tight_layout()
        return _svg(fig, decimal)


@svg_cached
def error_vs_degree(
    degrees: np.ndarray,
    in_sample: np.ndarray,
    held_out: np.ndarray,
    channels: Sequence[str],
    xlabel: str,
    ylabel: str,
    in_label: str,
    held_label: str,
    decimal: str = ".",
) -> bytes:
    """Error versus polynomial degree: in-sample (solid) and held-out (dashed) per channel.

    `in_sample`, `held_out` shape (channels, degrees), e.g. residual RMS in the
    unit of `ylabel` (log axis only over more than a decade and a half).
    """
    d = np.asarray(degrees)
    a = _check_rows("in_sample", in_sample, len(channels), d.size)
    b = _check_rows("held_out", held_out, len(channels), d.size)
    with matplotlib.rc_context(_RC):
        fig = _new_figure()
        ax = fig.add_subplot()
        for i, ch in enumerate(channels):
            (line,) = ax.plot(d, a[i], "-o", label=f"{ch}: {in_label}")
            ax.plot(d, b[i], "--s", color=line.get_color(), label=f"{ch}: {held_label}")
        value_scale(ax, np.concatenate([a.ravel(), b.ravel()]))
        ax.set_xticks(d)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        legend_below(ax, 2 * len(channels))
        fig.tight_layout()
        return _svg(fig, decimal)
