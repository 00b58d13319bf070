"""Write files whole or not at all: a temporary file in the same directory, then
os.replace. A failure leaves any earlier file untouched."""

from __future__ import annotations

import contextlib
import glob
import os
import tempfile
import time
from collections.abc import Iterator
from pathlib import Path
from typing import IO


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


_STALE_S = 3600.0  # a temporary file this old is a killed run's, not a running one's


def _remove_stale(target: Path) -> None:
    """Remove the temporary files a killed earlier write of `target` left behind."""
    now = time.time()
    for old in target.parent.glob(f".{glob.escape(target.name)}.*.tmp"):
        with contextlib.suppress(OSError):
            if now - old.stat().st_mtime > _STALE_S:
                old.unlink()


@contextlib.contextmanager
def _atomic(path: str | Path, mode: str, encoding: str | None) -> Iterator[IO]:
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    # mkstemp makes the file 0600: keep the old file's mode, else what open() would give.
    perms = target.stat().st_mode & 0o777 if target.exists() else 0o666 & ~_umask()
    _remove_stale(target)
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
    try:
        with os.fdopen(fd, mode, encoding=encoding, newline="" if encoding else None) as fh:
            yield fh
            fh.flush()
            os.fsync(fh.fileno())
        os.chmod(tmp, perms)
        os.replace(tmp, target)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise


def atomic_text(path: str | Path) -> contextlib.AbstractContextManager[IO[str]]:
    """A text file (UTF-8) that appears at `path` only when the block succeeds."""
    return _atomic(path, "w", "utf-8")


def atomic_bytes(path: str | Path) -> contextlib.AbstractContextManager[IO[bytes]]:
    """A binary file that appears at `path` only when the block succeeds."""
    return _atomic(path, "wb", None)


def write_bytes(path: str | Path, data: bytes) -> None:
    """Write `data` to `path` atomically."""
    with atomic_bytes(path) as fh:
        fh.write(data)
