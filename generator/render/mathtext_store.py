"""Mathtext parses kept on disk between runs, so a new figure does not parse again
the tick labels every figure has.

A parse (`$\\mathdefault{10^{-3}}$`, `×10⁻⁶`, the parameters' symbols) costs
matplotlib's pyparsing grammar 10–50 ms; a protocol's figures need ~45 of them, a
third of their drawing time, and nearly the same ones for every results file (the
log axes' decades, the offsets, the polar figure's symbols). `mathtext_memo`
shares them within a process; this module keeps the vector parses (the only kind
an SVG figure makes) in `<cache>/mathtext/<key>.json`, where the key is the
SHA-256 of matplotlib's version, its `mathtext.*` and `font.*` settings and the
parse's own arguments (expression, dpi, font properties, flags).

A parse is its box metrics and a list of glyphs (font file, size, character,
glyph index, position) and rectangles; it is stored as JSON, floats in hex (exact,
NumPy floats marked as such), and rebuilt with the same font objects
(`font_manager.get_font` of the same file). The file carries the derivation
cache's signed header (`strapcal.model.derived.signed`: SHA-256 and the per-user
secret's HMAC): a file altered on disk or not ours is never used, the expression
is parsed again. The figures' bytes are those of a fresh parse (a test compares
them).
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Callable
from pathlib import Path
from typing import Any

import matplotlib
import numpy as np
from matplotlib.font_manager import get_font
from matplotlib.mathtext import VectorParse
from strapcal.model.derived import SignedFormat, _secret, _store, cache_directory, signed, verified

FORMAT = "strapcal-mathtext-1"
STORED = SignedFormat("# strapcal-mathtext", "", "mathtext\0")


def _settings() -> str:
    """The rcParams a parse reads (fonts and mathtext), canonical text."""
    keys = sorted(k for k in matplotlib.rcParams if k.startswith(("mathtext.", "font.")))
    return repr([(k, matplotlib.rcParams[k]) for k in keys])


def parse_key(output: str, s: str, dpi: float, prop: Any, antialiased: Any, flags: Any) -> str:
    """SHA-256 (hex) naming one parse (the arguments of `MathTextParser._parse_cached`)."""
    state = (
        tuple(prop.get_family()),
        prop.get_slant(),
        prop.get_variant(),
        prop.get_weight(),
        prop.get_stretch(),
        prop.get_size_in_points(),
        prop.get_file(),
        prop.get_math_fontfamily(),
    )
    text = repr((FORMAT, matplotlib.__version__, _settings(), output, s, dpi, state))
    text += repr((antialiased, str(flags)))
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def _num(x: Any) -> list[Any]:
    if isinstance(x, np.floating):
        return ["n", float(x).hex()]
    if isinstance(x, float):
        return ["f", x.hex()]
    if isinstance(x, (int, np.integer)) and not isinstance(x, bool):
        return ["i", int(x)]
    raise TypeError(f"mathtext value of type {type(x).__name__}")


def _value(v: list[Any]) -> Any:
    tag, x = v
    if tag == "n":
        return np.float64(float.fromhex(x))
    if tag == "f":
        return float.fromhex(x)
    if tag == "i" and isinstance(x, int):
        return x
    raise ValueError(f"mathtext value tag {tag!r}")


def encode(parse: VectorParse) -> bytes | None:
    """`parse` as JSON bytes; None for a parse of another shape (not stored)."""
    try:
        glyphs = []
        for font, size, num, index, ox, oy in parse.glyphs:
            fname = getattr(font, "fname", None)
            if not isinstance(fname, str):
                return None
            glyphs.append([fname, font.postscript_name, *map(_num, (size, num, index, ox, oy))])
        body = {
            "metrics": [_num(v) for v in (parse.width, parse.height, parse.depth)],
            "glyphs": glyphs,
            "rects": [[_num(v) for v in rect] for rect in parse.rects],
        }
    except (TypeError, ValueError, AttributeError):
        return None
    return json.dumps(body, separators=(",", ":")).encode("utf-8")


def decode(data: bytes) -> VectorParse | None:
    """The parse `encode` wrote; None when a font is gone or differs."""
    try:
        body = json.loads(data)
        glyphs = []
        for fname, postscript, *values in body["glyphs"]:
            font = get_font(fname)
            if font.postscript_name != postscript:
                return None
            glyphs.append((font, *map(_value, values)))
        width, height, depth = map(_value, body["metrics"])
        rects = [tuple(map(_value, rect)) for rect in body["rects"]]
    except (OSError, RuntimeError, ValueError, TypeError, KeyError):
        return None
    return VectorParse(width, height, depth, glyphs, rects)


def _path(key: str) -> Path:
    return cache_directory() / "mathtext" / f"{key}.json"


def load(key: str) -> VectorParse | None:
    """The stored parse named `key` if its HMAC is ours, else None."""
    secret = _secret(cache_directory())
    if secret is None:
        return None
    try:
        raw = _path(key).read_bytes()
    except OSError:
        return None
    data = verified(STORED, raw, "parse", key, secret)
    return None if data is None else decode(data)


def save(key: str, parse: Any) -> None:
    """Keep a vector parse under `key` (nothing without a trusted secret)."""
    if not isinstance(parse, VectorParse):
        return
    secret = _secret(cache_directory())
    data = encode(parse)
    if secret is None or data is None:
        return
    _store(_path(key), signed(STORED, "parse", key, data, secret))


def stored(parse: Callable[..., Any]) -> Callable[..., Any]:
    """`parse` (the parser's uncached `_parse_cached`) that reads and keeps vector
    parses on disk; other outputs (raster) are parsed as before."""

    def through_disk(self: Any, s: str, dpi: float, prop: Any, antialiased: Any, flags: Any) -> Any:
        if self._output_type != "vector" or prop is None:
            return parse(self, s, dpi, prop, antialiased, flags)
        key = parse_key(self._output_type, s, dpi, prop, antialiased, flags)
        hit = load(key)
        if hit is None:
            hit = parse(self, s, dpi, prop, antialiased, flags)
            save(key, hit)
        return hit

    return through_disk
