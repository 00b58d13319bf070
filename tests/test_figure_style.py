"""The figures' presentation: decimal commas on Russian ticks, a log axis only where
the values span decades, a polar radius that does not run to 10⁻²⁶, and captions
and legends that say what is drawn."""

from __future__ import annotations

import numpy as np
import pytest
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from strapcal.render import figures as F
from strapcal.render import i18n
from strapcal.render.figure_style import decimal_ticks, value_scale


def _labels(values: np.ndarray, decimal: str) -> tuple[str, list[str], str]:
    fig = Figure()
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    ax.plot(np.arange(values.size), values)
    value_scale(ax, values)
    decimal_ticks(fig, decimal)
    fig.canvas.draw()
    labels = [t.get_text() for t in ax.get_yticklabels() if t.get_text()]
    return ax.get_yscale(), labels, ax.yaxis.get_major_formatter().get_offset()


def test_narrow_range_is_linear_with_decimal_commas() -> None:
    scale, labels, _ = _labels(np.array([1.0, 1.004, 1.01]), ",")
    assert scale == "linear"
    assert labels and all("." not in t for t in labels)
    assert any("," in t for t in labels)  # 1,000 … 1,010, not 1.002·10⁰


def test_english_keeps_the_decimal_point() -> None:
    _, labels, _ = _labels(np.array([1.0, 1.004, 1.01]), ".")
    assert any("." in t for t in labels) and not any("," in t for t in labels)


def test_wide_range_is_log() -> None:
    scale, _, _ = _labels(np.array([1e-3, 1.0, 10.0]), ",")
    assert scale == "log"


def test_small_values_print_an_offset_with_a_comma() -> None:
    _, labels, offset = _labels(np.array([1.5e-6, 2.5e-6, 3.5e-6]), ",")
    assert "." not in "".join(labels) + offset


def test_polar_radius_stops_six_decades_below_the_largest() -> None:
    names = ["a", "b", "c", "d"]
    dyn = np.array([1.0, 0.5, 0.2, 0.1])

    def svg(smallest: float) -> bytes:
        return F.contributions_polar(names, np.array([1.0, 1e-2, smallest, 0.0]), dyn, "S", "D")

    # anything below 10⁻⁶ of the largest sits at the centre: the same drawing
    assert svg(1e-26) == svg(1e-12) == svg(0.0)
    assert svg(1e-26) != svg(1e-3)
    assert "10⁻⁶" in i18n.word("polar-floor", "en") and "10⁻⁶" in i18n.word("polar-floor", "ru")


@pytest.mark.parametrize(("lang", "word"), [("en", "Predicted"), ("ru", "Прогнозируемая")])
def test_error_per_position_says_predicted(lang, word) -> None:
    assert i18n.word("fig-error-per-position", lang).startswith(word)
    assert i18n.word("decimal-sign", lang) == ("," if lang == "ru" else ".")
