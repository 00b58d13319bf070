"""The derivation caches of the bundled examples, shipped in the package.

`shipped/<name>-<key>.derived` holds a product's generated NumPy source (no header);
`strapcal.model.shipped_index.SHIPPED` lists each file's SHA-256. That listing, in
package code, is the trust root: it needs no per-user secret. `install_shipped` copies
a shipped product into the user's cache (strapcal.model.derived) only where that cache
has no file of the product yet, and only after the shipped bytes match their listed
SHA-256; it then signs them with this user's secret like a product derived here, so
the cache's own check runs before anything is executed. A shipped file altered on disk
is skipped, and the product is derived again as without it. Nothing is executed here.

A product's key holds the SymPy version and the derivation code's syntax trees, so
the shipped files serve only the code and SymPy they were derived with (other keys
simply never ask for them). `examples/ship_caches.py` makes them again.
"""

from __future__ import annotations

import hashlib
import os
import re
from collections.abc import Mapping
from pathlib import Path

from strapcal.model import derived
from strapcal.model.shipped_index import SHIPPED

SHIPPED_DIR = Path(__file__).resolve().parent / "shipped"
SUFFIX = ".derived"
_NAME = re.compile(r"([a-z0-9_]+)-([0-9a-f]{64})")


def install_shipped(
    cache_dir: str | os.PathLike[str] | None = None,
    index: Mapping[str, str] = SHIPPED,
    source: Path = SHIPPED_DIR,
) -> list[Path]:
    """Put every shipped product the cache lacks into it (see the module docstring);
    returns the cache files written. `index`: "<name>-<key>" → SHA-256 (hex) of the
    shipped source; `source`: the folder of the shipped files."""
    directory = derived.cache_directory(cache_dir)
    missing = [s for s in sorted(index) if not (directory / f"{s}.py").exists()]
    if not missing:
        return []
    secret = derived._secret(directory)
    if secret is None:  # a cache we cannot trust is never read: nothing to fill
        return []
    written = []
    for stem in missing:
        found = _NAME.fullmatch(stem)
        if found is None:
            continue
        try:
            body = (source / f"{stem}{SUFFIX}").read_bytes()
            text = body.decode("utf-8")
        except (OSError, UnicodeDecodeError):
            continue
        if hashlib.sha256(body).hexdigest() != index[stem]:
            continue  # altered since it was listed: derived again when needed
        target = directory / f"{stem}.py"
        derived._store(target, derived._signed(found.group(1), found.group(2), text, secret))
        written.append(target)
    return written
