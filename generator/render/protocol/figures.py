"""The protocol's figures (SVG via `strapcal.render.figures`) from the results file's numbers.

Channels are grouped by kind, since accelerometer and gyro readings have
different units. Nothing is computed here beyond arranging Results arrays.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from strapcal.render.figure_cache import lazy_figure
from strapcal.render.symbols import mathtext
from strapcal.results import CHANNEL_PARAMETERS, STAND_PARAMETERS, ChannelFit, Results

Word = Callable[[str], str]
# The drawing functions, imported (with matplotlib) only when a figure is not cached.
_noise_vs_averaging_time = lazy_figure("strapcal.render.figures", "noise_vs_averaging_time")
_error_per_position = lazy_figure("strapcal.render.figures", "error_per_position")
_contributions_polar = lazy_figure("strapcal.render.figures", "contributions_polar")
_error_vs_degree = lazy_figure("strapcal.render.figures", "error_vs_degree")
_residual_panels = lazy_figure("strapcal.render.figure_residuals", "residual_panels")


@dataclass(frozen=True)
class Figure:
    """One figure: file name in the compile root, SVG bytes, caption word key and channel kind."""

    name: str
    svg: bytes
    caption: str
    kind: str


def _mpl(text: str) -> str:
    """A name from the results as literal matplotlib text (`$` would start mathtext)."""
    return text.replace("$", r"\$")


def _kinds(r: Results) -> list[str]:
    return list(dict.fromkeys(f.kind for f in r.fits))


def _fits(r: Results, kind: str) -> list[ChannelFit]:
    return [f for f in r.fits if f.kind == kind]


def _reading_label(fits: Sequence[ChannelFit], w: Word) -> str:
    units = {w("unit-lsb") if f.reading == "lsb" else w("unit-tick-ratio") for f in fits}
    return ", ".join(sorted(units))


def noise_figures(r: Results, w: Word) -> list[Figure]:
    """Fig. 1: σ of the mean and Allan deviation versus τ, per kind (channels sharing τ)."""
    if r.noise is None:
        return []
    out = []
    for kind in _kinds(r):
        ids = {f.channel for f in _fits(r, kind)}
        chans = [c for c in r.noise.channels if c.channel in ids]
        chans = [c for c in chans if chans and c.taus == chans[0].taus]
        if not chans or not chans[0].taus:
            continue
        svg = _noise_vs_averaging_time(
            np.array(chans[0].taus),
            np.array([c.sigma_of_mean for c in chans]),
            np.array([c.allan_deviation for c in chans]),
            [_mpl(c.channel) for c in chans],
            w("averaging-time"),
            _reading_label(_fits(r, kind), w),
            w("sigma-mean"),
            w("allan-deviation"),
            w("decimal-sign"),
        )
        out.append(Figure(f"fig-noise-{kind}.svg", svg, "fig-noise", kind))
    return out


def residual_figures(r: Results, w: Word) -> list[Figure]:
    """Fig. 4–6: the mean residual (± RMS) of each position, one panel per channel."""
    out = []
    for kind in _kinds(r):
        fits = [f for f in _fits(r, kind) if f.residuals]
        if fits:
            svg = _residual_panels(
                [_mpl(f.channel) for f in fits],
                [np.array([p.mean for p in f.residuals]) for f in fits],
                [np.array([p.rms for p in f.residuals]) for f in fits],
                [np.array([k for k, p in enumerate(f.residuals) if p.flagged], int) for f in fits],
                w("position-index"),
                _reading_label(fits, w),
                (w("residual-mean-rms"), w("flagged-position"), w("decimal-sign")),
            )
            out.append(Figure(f"fig-residuals-{kind}.svg", svg, "fig-residuals", kind))
    return out


def degree_figures(r: Results, w: Word) -> list[Figure]:
    """In-sample and held-out RMS versus degree (cross-validation tables), per kind."""
    out = []
    for kind in _kinds(r):
        fits = [f for f in _fits(r, kind) if f.degree_table]
        degrees = sorted({d.degree for f in fits for d in f.degree_table})
        if len(degrees) < 2:
            continue  # one degree: nothing to compare
        ins = np.full((len(fits), len(degrees)), np.nan)
        held = np.full_like(ins, np.nan)
        for i, f in enumerate(fits):
            for d in f.degree_table:
                ins[i, degrees.index(d.degree)] = d.rms_in_sample
                if d.rms_held_out is not None:
                    held[i, degrees.index(d.degree)] = d.rms_held_out
        svg = _error_vs_degree(
            np.array(degrees),
            ins,
            held,
            [_mpl(f.channel) for f in fits],
            w("degree"),
            _reading_label(fits, w),
            w("in-sample"),
            w("held-out"),
            w("decimal-sign"),
        )
        out.append(Figure(f"fig-degree-{kind}.svg", svg, "fig-degree", kind))
    return out


def budget_figures(r: Results, w: Word) -> list[Figure]:
    """Fig. 2 (σN per position) and Fig. 3 (polar contributions) per kind; none without a budget."""
    if r.budget is None or not r.budget.entries:
        return []
    out = []
    names = [p.name for p in r.header.plan]
    kinds = {p.name: p.kind for p in r.header.plan}
    for kind in _kinds(r):
        fits = _fits(r, kind)
        table = {(e.channel, e.position): e for e in r.budget.entries}
        pos = [n for n in names if all((f.channel, n) in table for f in fits)]
        if not pos:
            continue
        err = np.array([[table[(f.channel, n)].total for n in pos] for f in fits])
        svg = _error_per_position(
            [_mpl(n) for n in pos],
            err,
            [_mpl(f.channel) for f in fits],
            w("position"),
            _reading_label(fits, w),
            w("decimal-sign"),
        )
        out.append(Figure(f"fig-budget-{kind}.svg", svg, "fig-error-per-position", kind))
        static = next((n for n in pos if kinds[n] == "static"), None)
        dynamic = next((n for n in pos if kinds[n] == "dynamic"), None)
        if static and dynamic:
            ch = fits[0].channel
            labels = [mathtext(n) for n in STAND_PARAMETERS + CHANNEL_PARAMETERS] + [w("noise")]
            s, d = table[(ch, static)], table[(ch, dynamic)]
            svg = _contributions_polar(
                labels,
                np.array([*s.stand, *s.channel_parameters, s.sigma_noise]),
                np.array([*d.stand, *d.channel_parameters, d.sigma_noise]),
                _mpl(f"{ch} {static} ({w('static')})"),
                _mpl(f"{ch} {dynamic} ({w('dynamic')})"),
                w("polar-floor"),
                w("decimal-sign"),
            )
            out.append(Figure(f"fig-contributions-{kind}.svg", svg, "fig-contributions", kind))
    return out
