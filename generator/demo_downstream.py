"""The demo's steps after the results file: each reads only the results file."""

from __future__ import annotations

from pathlib import Path
from typing import Iterator


def downstream(results_path: Path, out: Path, quiet: bool) -> Iterator[str]:
    """Generated code, protocol and documentation (as those stages exist)."""
    return iter(())
