"""One mathtext parse per expression in a process, shared by every renderer.

matplotlib caches `MathTextParser._parse_cached` per parser instance, and every
renderer makes its own parser (`RendererBase._text2path`), so each figure parses
its log-axis tick labels (`$\\mathdefault{10^{-3}}$`) and symbols again, twice
(once for `tight_layout`, once for `savefig`): the protocol's ten figures made 249
parses of 39 expressions, a third of their drawing time. The parse of an
expression depends only on the output kind, the string, the dpi, the font
properties and the glyph flags, which are the key here; the figures' bytes are
unchanged (a test compares them with the parser's own). A parse missing here is
looked up on disk first (`strapcal.render.mathtext_store`): most are the same in
every protocol.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import matplotlib.mathtext
from strapcal.render.mathtext_store import stored

LIMIT = 4096  # expressions kept; a protocol needs ~40
_MEMO: dict[tuple[Any, ...], Any] = {}


def share_parses() -> bool:
    """Make every MathTextParser share one parse cache (idempotent); False, and
    nothing changed, when this matplotlib lacks the cached method."""
    parser: Any = matplotlib.mathtext.MathTextParser
    if getattr(parser, "_strapcal_shared", False):
        return True
    inner: Callable[..., Any] | None = getattr(
        getattr(parser, "_parse_cached", None), "__wrapped__", None
    )
    if inner is None:
        return False
    parse = stored(inner)

    def shared(self: Any, s: str, dpi: float, prop: Any, antialiased: Any, flags: Any) -> Any:
        # `prop` is already the parser's private copy (hashable by its state).
        key = (self._output_type, s, dpi, prop, antialiased, flags)
        hit = _MEMO.get(key)
        if hit is None:
            if len(_MEMO) >= LIMIT:
                _MEMO.clear()
            hit = _MEMO[key] = parse(self, s, dpi, prop, antialiased, flags)
        return hit

    parser._strapcal_original = parser._parse_cached  # kept for comparison (tests)
    parser._parse_cached = shared
    parser._strapcal_shared = True
    return True
