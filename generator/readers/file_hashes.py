"""The raw files' SHA-256, hashed by a background thread while the samples are read,
and the check that no two positions hold byte-identical samples (a copied file).

hashlib releases the GIL while it hashes a large buffer (as does the file read), so a
thread hashing the files runs on a second core while the main thread parses them; the
digests are waited for only where they are used (the results header). The copy check
needs few of them: two byte ranges can be equal only if their lengths and their first
64 KiB are, so only such candidates are hashed in full before the read.
"""

from __future__ import annotations

import hashlib
import threading
from pathlib import Path

from strapcal.errors import StrapcalError
from strapcal.readers.layout import Source

_BLOCK = 4 << 20  # bytes per hash update: few GIL hand-overs, flat memory
_PREFIX = 64 << 10  # bytes compared first by the copy check


def sha256_file(path: Path, block: int = 1 << 20) -> str:
    """SHA-256 hex digest of a file, read in blocks of `block` bytes."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        while data := f.read(block):
            h.update(data)
    return h.hexdigest()


def sha256_range(path: Path, begin: int, end: int | None, limit: int | None = None) -> str:
    """SHA-256 hex digest of bytes [begin, end) of `path` (end None: to the end of the
    file), or of their first `limit` bytes."""
    h = hashlib.sha256()
    left = None if end is None else end - begin
    if limit is not None:
        left = limit if left is None else min(left, limit)
    with open(path, "rb") as f:
        f.seek(begin)
        while left is None or left > 0:
            data = f.read(_BLOCK if left is None else min(_BLOCK, left))
            if not data:
                break
            h.update(data)
            left = None if left is None else left - len(data)
    return h.hexdigest()


class FileHashes:
    """The SHA-256 of files (relative name → path), computed by one daemon thread from
    construction on; `result()` waits for them."""

    def __init__(self, files: list[tuple[str, Path]]) -> None:
        self._files = files
        self._done: dict[str, str] = {}
        self._error: tuple[str, OSError] | None = None
        self._thread = threading.Thread(target=self._run, name="strapcal-sha256", daemon=True)
        self._thread.start()

    def _run(self) -> None:
        for rel, path in self._files:
            try:
                self._done[rel] = sha256_file(path, _BLOCK)
            except OSError as err:  # reported by result(), in the caller's thread
                self._error = (rel, err)
                return

    def result(self) -> dict[str, str]:
        """relative name → SHA-256 hex, in the order given; StrapcalError naming the
        file if one could not be read."""
        self._thread.join()
        if self._error is not None:
            rel, err = self._error
            raise StrapcalError(rel, "", f"cannot read the raw data file: {err.strerror or err}")
        out = {}
        for rel, path in self._files:
            if rel not in self._done:  # the thread did not run here (a forked child)
                try:
                    self._done[rel] = sha256_file(path, _BLOCK)
                except OSError as err:
                    raise StrapcalError(
                        rel, "", f"cannot read the raw data file: {err.strerror or err}"
                    ) from None
            out[rel] = self._done[rel]
        return out


def _length(s: Source) -> int:
    return (s.path.stat().st_size if s.end is None else s.end) - s.begin


def refuse_copies(srcs: list[Source], hashes: FileHashes) -> None:
    """Two positions with byte-identical samples are one recording filed twice (a
    copied file): real samples carry noise and never repeat. Raises StrapcalError
    naming both positions. Waits for `hashes` (of whole files) only if two whole files
    agree in size and first 64 KiB."""
    cheap = {id(s): (_length(s), sha256_range(s.path, s.begin, s.end, _PREFIX)) for s in srcs}
    count: dict[tuple[int, str], set[tuple[str, int]]] = {}
    for s in srcs:
        count.setdefault(cheap[id(s)], set()).add((s.rel, s.begin))
    full: dict[str, str] | None = None

    def key(s: Source) -> tuple[object, ...]:
        # The content's own SHA-256 where another source might hold the same bytes;
        # else its length and prefix digest, which no other source shares.
        nonlocal full
        if len(count[cheap[id(s)]]) < 2:
            return ("unique", *cheap[id(s)])
        if s.begin == 0 and s.end is None:
            full = hashes.result() if full is None else full
            return ("sha256", full[s.rel])
        return ("sha256", sha256_range(s.path, s.begin, s.end))

    seen: dict[tuple[object, ...], Source] = {}
    for s in srcs:
        first = seen.setdefault(key(s), s)
        if first is s:
            continue
        whole = s.begin == 0 and s.end is None
        # A whole file shared by name is one file read twice; an empty range copies nothing.
        if first.rel != s.rel if whole else s.end != s.begin:
            what = (
                "its file is byte for byte that" if whole else "its samples are byte for byte those"
            )
            raise StrapcalError(
                s.label,
                f"position {s.position.name}",
                f"{what} of position {first.position.name} "
                f"({first.label}): a copied or duplicated file?",
            )
