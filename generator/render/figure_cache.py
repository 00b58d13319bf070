"""Each protocol figure rendered once: its SVG bytes kept on disk, keyed by its inputs.

A figure is a pure function of its arguments (arrays and translated labels), of
the code that draws it and of matplotlib, so rendering the same results again (the
other language shares none of its labels, a re-print, the demo run twice) reuses
the bytes instead of drawing them for seconds. The key is the SHA-256 of this
format's version, the matplotlib version, the syntax trees of the drawing modules
(`strapcal.model.derived.code_digest`) and a canonical serialisation of the
arguments (array dtype, shape and bytes; strings as UTF-8; numbers by repr).

A file `<cache>/figures/<name>-<key>.svg` starts with one header line

    <!-- strapcal-figure <name> <key> sha256=<SHA-256 of the SVG> mac=<HMAC-SHA256> -->

keyed with the same per-user secret as the derivation cache and written and checked
by the same code (`strapcal.model.derived.signed` / `verified`); a file whose key,
digest or HMAC does not match (altered on disk, or written without the secret) is
never used, only drawn again and replaced. At most `KEEP` figures are kept (the
oldest are removed), since every new calibration adds its own.
"""

from __future__ import annotations

import functools
import hashlib
import importlib
import os
from collections.abc import Callable
from importlib import metadata
from pathlib import Path
from typing import Any, ParamSpec

import numpy as np
from strapcal.model.derived import (
    SignedFormat,
    _secret,
    _store,
    cache_directory,
    code_digest,
    signed,
    verified,
)

FORMAT_VERSION = "strapcal-figure-1"
KEEP = 400  # ~40 protocols of 10 figures, ~0.1 MB each
# The modules whose code decides what a figure looks like.
DRAWING_CODE = (
    "render/figures.py",
    "render/protocol/figures.py",
    "render/figure_style.py",
    "render/figure_paths.py",
    "render/figure_residuals.py",
    "render/symbols.py",
    "render/mathtext_memo.py",
    "render/mathtext_store.py",
    "render/text_metrics.py",
    "render/figure_cache.py",
)
FIGURE = SignedFormat("<!-- strapcal-figure", " -->", "fig\0")
P = ParamSpec("P")


def _feed(h: Any, value: Any) -> None:
    """Add `value` to the hash `h` unambiguously (type tag, length, content)."""
    if isinstance(value, np.ndarray):
        arr = np.ascontiguousarray(value)
        h.update(f"a{arr.dtype.str}{arr.shape}:".encode())
        h.update(arr.tobytes() if arr.dtype != object else repr(arr.tolist()).encode())
    elif isinstance(value, str):
        data = value.encode("utf-8")
        h.update(f"s{len(data)}:".encode() + data)
    elif isinstance(value, bytes):
        h.update(f"b{len(value)}:".encode() + value)
    elif value is None or isinstance(value, (bool, int, float, np.generic)):
        text = repr(value.item() if isinstance(value, np.generic) else value)
        h.update(f"n{type(value).__name__}{len(text)}:{text}".encode())
    elif isinstance(value, (list, tuple)):
        h.update(f"l{len(value)}:".encode())
        for item in value:
            _feed(h, item)
    elif isinstance(value, dict):
        h.update(f"d{len(value)}:".encode())
        for k in sorted(value):
            _feed(h, k)
            _feed(h, value[k])
    else:
        raise TypeError(f"figure argument of type {type(value).__name__} has no digest")


@functools.lru_cache(maxsize=1)
def matplotlib_version() -> str:
    """The installed matplotlib's version, read without importing it (a protocol
    whose figures are all cached loads no matplotlib)."""
    try:
        return metadata.version("matplotlib")
    except metadata.PackageNotFoundError:  # not installed as a distribution
        import matplotlib

        return matplotlib.__version__


def figure_key(name: str, args: tuple[Any, ...], kwargs: dict[str, Any]) -> str:
    """SHA-256 (hex) of figure `name` drawn from `args`, `kwargs` by the current code."""
    h = hashlib.sha256()
    for part in (FORMAT_VERSION, matplotlib_version(), name):
        _feed(h, part)
    for rel in DRAWING_CODE:
        _feed(h, code_digest(rel))
    _feed(h, list(args))
    _feed(h, dict(kwargs))
    return h.hexdigest()


def _read(path: Path, name: str, key: str, secret: bytes) -> bytes | None:
    """The SVG of `path` if its header carries this figure's key, the SVG's own
    SHA-256 and our HMAC; None otherwise."""
    try:
        data = path.read_bytes()
    except OSError:
        return None
    return verified(FIGURE, data, name, key, secret)


def _prune(folder: Path, keep: int) -> None:
    """Remove the oldest figures beyond `keep` (a vanished file is not an error)."""
    try:
        files = sorted(folder.glob("*.svg"), key=lambda p: p.stat().st_mtime)
    except OSError:
        return
    for old in files[: max(0, len(files) - keep)]:
        try:
            old.unlink()
        except OSError:
            pass


def read_cached(name: str, key: str) -> bytes | None:
    """The SVG of figure `name` with `key` from a verified cache file, else None."""
    directory = cache_directory()
    secret = _secret(directory)
    if secret is None:
        return None
    return _read(directory / "figures" / f"{name}-{key}.svg", name, key, secret)


def store_figure(name: str, key: str, svg: bytes) -> None:
    """Keep `svg` as figure `name` with `key` (nothing without a trusted secret)."""
    directory = cache_directory()
    secret = _secret(directory)
    if secret is None:
        return
    path = directory / "figures" / f"{name}-{key}.svg"
    _store(path, signed(FIGURE, name, key, svg, secret))
    _prune(path.parent, KEEP)


def cached_figure(name: str, key: str, draw: Callable[[], bytes]) -> bytes:
    """The SVG bytes of figure `name` with `key`: from a verified cache file, else
    `draw()` and stored (nothing is stored when the cache has no trusted secret)."""
    svg = read_cached(name, key)
    if svg is None:
        svg = draw()
        store_figure(name, key, svg)
    return svg


def disk_cache_used() -> bool:
    """False when STRAPCAL_NO_FIGURE_CACHE is set (every figure drawn, none kept)."""
    return not os.environ.get("STRAPCAL_NO_FIGURE_CACHE")


# While set (by `strapcal.render.figure_parallel`), every decorated figure call goes
# to this function as (name, key, draw) instead of the cache.
ROUTE: Callable[[str, str, Callable[[], bytes]], bytes] | None = None


def _through_cache(
    name: str, args: tuple[Any, ...], kwargs: dict[str, Any], draw: Callable[[], bytes]
) -> bytes:
    route = ROUTE
    if route is None and not disk_cache_used():
        return draw()
    key = figure_key(name, args, kwargs)
    if route is not None:
        return route(name, key, draw)
    return cached_figure(name, key, draw)


def svg_cached(draw: Callable[P, bytes]) -> Callable[P, bytes]:
    """Decorate a figure function (arguments: arrays, strings, numbers, sequences of
    them) so that it draws each distinct input once (see the module docstring)."""
    name = draw.__name__.strip("_")

    @functools.wraps(draw)
    def wrapper(*args: P.args, **kwargs: P.kwargs) -> bytes:
        return _through_cache(name, tuple(args), dict(kwargs), lambda: draw(*args, **kwargs))

    return wrapper


# The modules `lazy_figure` draws with (imported before a fork: figure_parallel).
LAZY_MODULES: set[str] = set()


def lazy_figure(module: str, function: str) -> Callable[..., bytes]:
    """The figure function `function` of `module` (decorated with `svg_cached`), the
    module imported only when a figure is drawn: a cached one needs no matplotlib.
    Same cache keys as calling the function itself."""
    name = function.strip("_")
    LAZY_MODULES.add(module)

    def call(*args: Any, **kwargs: Any) -> bytes:
        def draw() -> bytes:
            decorated = getattr(importlib.import_module(module), function)
            return decorated.__wrapped__(*args, **kwargs)

        return _through_cache(name, args, kwargs, draw)

    call.__name__ = call.__qualname__ = function
    call.__doc__ = f"`{module}.{function}`, imported when drawn."
    return call
