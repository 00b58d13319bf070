"""One text-metrics cache for every SVG renderer in a process (matplotlib).

matplotlib caches a text's width, height and descent per renderer instance
(`matplotlib.text._get_text_metrics_function`), and every figure makes two SVG
renderers (one for `tight_layout`, one for `savefig`, each wrapped in a
`MixedModeRenderer`), so each tick label, axis
label and legend entry is measured twice per figure and again in the next figure.
An SVG renderer's metrics depend only on the text, the font properties, the
mathtext flag and the dpi (it measures with a fixed 72 dpi `TextToPath`), which
are the key here; the measurement is that of one long-lived SVG renderer, so the
figures' bytes are unchanged (a test compares them with matplotlib's own cache).
"""

from __future__ import annotations

import functools
import io
from collections.abc import Callable
from typing import Any

import matplotlib.text
from matplotlib.backends.backend_mixed import MixedModeRenderer
from matplotlib.backends.backend_svg import RendererSVG

LIMIT = 4096  # distinct texts kept, as matplotlib's own per-renderer cache


def share_svg_metrics() -> bool:
    """Make every `RendererSVG` share one metrics cache (idempotent); False, and
    nothing changed, when this matplotlib lacks the per-renderer cache function."""
    module: Any = matplotlib.text
    if getattr(module, "_strapcal_shared_metrics", False):
        return True
    per_renderer: Callable[..., Any] | None = getattr(module, "_get_text_metrics_function", None)
    if per_renderer is None:
        return False
    measuring = RendererSVG(1.0, 1.0, io.StringIO())  # writes nothing: it only measures

    @functools.lru_cache(LIMIT)
    def measured(text: str, fontprop: Any, ismath: Any, dpi: float) -> Any:
        # `fontprop` is already the caller's private copy (hashable by its state).
        return measuring.get_text_width_height_descent(text, fontprop, ismath)

    def metrics_function(renderer: Any, *args: Any, **kwargs: Any) -> Callable[..., Any]:
        # savefig's SVG renderer is wrapped in a MixedModeRenderer, whose inner
        # renderer is a raster one while it draws a rasterized artist.
        if type(renderer) is MixedModeRenderer:
            inner = renderer._renderer
        else:
            inner = renderer
        if type(inner) is RendererSVG:
            return measured
        return per_renderer(renderer, *args, **kwargs)

    module._strapcal_original_metrics = per_renderer  # kept for comparison (tests)
    module._get_text_metrics_function = metrics_function
    module._strapcal_shared_metrics = True
    return True
