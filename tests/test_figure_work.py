"""Work the protocol's figures and Typst pass do not repeat: one draw per savefig, one
measurement per text, keywords filled in without a second layout; bytes unchanged."""

from __future__ import annotations

import re
from importlib import resources

import matplotlib.text
import numpy as np
import pytest
from matplotlib.figure import Figure
from strapcal.render import figures
from strapcal.render.figure_residuals import residual_panels
from test_figure_cache import ARGS as DEGREE  # the error-vs-degree figure's arguments


def _residual_args() -> tuple[object, ...]:
    rng = np.random.default_rng(3)
    r = [rng.normal(0, 1e-4, 300), rng.normal(0, 2e-4, 300)]
    p = [np.repeat(np.arange(30), 10)] * 2
    return (r, p, ["gx", "gy"], "sample", "LSB")


@pytest.fixture(autouse=True)
def _no_cache(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("STRAPCAL_NO_FIGURE_CACHE", "1")


def test_savefig_draws_each_figure_once(monkeypatch: pytest.MonkeyPatch) -> None:
    draws = [0]
    draw = Figure.draw

    def counted(self: Figure, renderer: object) -> None:
        draws[0] += 1
        draw(self, renderer)

    monkeypatch.setattr(Figure, "draw", counted)
    figures.error_vs_degree(*DEGREE)
    # tight_layout measures without Figure.draw; savefig draws once (it drew twice
    # while tight_layout's placeholder layout engine stayed set)
    assert draws[0] == 1


def test_shared_text_metrics_give_matplotlib_own_bytes(monkeypatch: pytest.MonkeyPatch) -> None:
    module = matplotlib.text
    assert module._strapcal_shared_metrics  # set by importing strapcal.render.figures
    means = [np.array([1e-4, -2e-4, 3e-4]), np.array([2e-3, 1e-3, -1e-3])]
    rms = [np.array([1e-4, 1e-4, 2e-4]), np.array([1e-3, 1e-3, 2e-3])]
    flags = [np.array([1], int), np.array([], int)]
    panels = (["ax", "ay"], means, rms, flags, "position", "LSB", ("mean", "flagged", ","))
    # the rasterized scatter draws through the mixed renderer's raster side
    shared = [
        figures.error_vs_degree(*DEGREE),
        figures.residuals_per_channel(*_residual_args()),
        residual_panels(*panels),
        figures.error_vs_degree(*DEGREE, decimal=","),
    ]
    monkeypatch.setattr(module, "_get_text_metrics_function", module._strapcal_original_metrics)
    own = [
        figures.error_vs_degree(*DEGREE),
        figures.residuals_per_channel(*_residual_args()),
        residual_panels(*panels),
        figures.error_vs_degree(*DEGREE, decimal=","),
    ]
    assert shared == own


def test_keywords_are_set_after_the_content() -> None:
    # A set rule styles everything after it: keywords set before the content would
    # make the compile after the signature-box query lay the document out again.
    template = (
        resources.files("strapcal.templates").joinpath("protocol", "protocol.typ.j2").read_text()
    )
    body = re.sub(r"\{#.*?#\}", "", template, flags=re.S)
    lines = [line for line in body.splitlines() if line.strip() and not line.startswith("{%")]
    assert lines[-1] == "#set document(keywords: {{ keywords }})"
    assert body.count("keywords:") == 1
