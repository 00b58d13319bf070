"""Figures: same input → same SVG bytes; the SVG parses; bad shapes are refused."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Callable

import numpy as np
import pytest
from strapcal.render import figures as F

rng = np.random.default_rng(7)
CH = ["A1", "A2", "G1"]
TAU = np.logspace(-2, 2, 15)
SIGMA = np.array([1e-3 / np.sqrt(TAU) * k for k in (1, 2, 3)])
POS = [f"S{i}" for i in range(1, 41)]
NAMES = ["g", "Ω_E", "Ω_c", "φ", "ψ_I", "ψ_M", "ψ_O", "χ", "μ", "β", "шум"]

MAKERS: dict[str, Callable[[], bytes]] = {
    "noise": lambda: F.noise_vs_averaging_time(
        TAU, SIGMA, SIGMA * 1.1, CH, "τ, с", "σ, м/с²", "СКО среднего", "девиация Аллана"
    ),
    "per_position": lambda: F.error_per_position(
        POS, rng.random((3, 40)) + 0.1, CH, "position", "σN, LSB"
    ),
    "polar": lambda: F.contributions_polar(
        NAMES, np.logspace(-5, 0, 11), np.r_[0.0, np.logspace(-3, 1, 10)], "S1", "D1"
    ),
    "residuals": lambda: F.residuals_per_channel(
        [rng.normal(size=3000) for _ in CH], [np.repeat(np.arange(6), 500)] * 3, CH, "sample", "LSB"
    ),
    "degree": lambda: F.error_vs_degree(
        np.array([1, 2, 3]),
        rng.random((3, 3)) + 0.1,
        rng.random((3, 3)) + 0.2,
        CH,
        "degree",
        "RMS",
        "in",
        "out",
    ),
}


@pytest.mark.parametrize("name", sorted(MAKERS))
def test_same_input_same_bytes_and_valid_svg(name: str) -> None:
    global rng
    rng = np.random.default_rng(7)
    first = MAKERS[name]()
    rng = np.random.default_rng(7)
    second = MAKERS[name]()
    assert first == second
    root = ET.fromstring(first)
    assert root.tag == "{http://www.w3.org/2000/svg}svg"
    assert b"<dc:date>" not in first and b"<text" not in first  # no date; text as paths
    assert len(first) < 450_000  # the residual scatter is a 150 dpi raster


def test_residual_scatter_is_small_even_for_many_samples() -> None:
    svg = F.residuals_per_channel(
        [np.zeros(200_000)], [np.zeros(200_000, dtype=int)], ["A1"], "s", "LSB"
    )
    assert len(svg) < 300_000


def test_bad_shapes_are_refused() -> None:
    with pytest.raises(ValueError, match="sigma_mean"):
        F.noise_vs_averaging_time(TAU, SIGMA[:2], SIGMA, CH, "", "", "", "")
    with pytest.raises(ValueError, match="errors"):
        F.error_per_position(POS[:3], np.ones((3, 4)), CH, "", "")
    with pytest.raises(ValueError, match="residuals"):
        F.residuals_per_channel([np.ones(3)], [np.ones(3), np.ones(3)], CH, "", "")
