"""A minimal progress bar on stderr: shown only on a terminal and never with --quiet."""

from __future__ import annotations

import sys
from collections.abc import Iterable, Iterator
from typing import TypeVar

T = TypeVar("T")


class Progress:
    """Counts steps of a named task and redraws one stderr line per step."""

    def __init__(self, label: str, total: int, quiet: bool = False) -> None:
        self.label = label
        self.total = max(total, 1)
        self.done = 0
        self.enabled = not quiet and sys.stderr.isatty()

    def step(self, n: int = 1) -> None:
        """Advance by `n` steps."""
        self.done += n
        if self.enabled:
            width = 30
            filled = int(width * min(self.done, self.total) / self.total)
            bar = "#" * filled + "-" * (width - filled)
            sys.stderr.write(f"\r{self.label:<12} [{bar}] {self.done}/{self.total}")
            if self.done >= self.total:
                sys.stderr.write("\n")
            sys.stderr.flush()

    def wrap(self, items: Iterable[T]) -> Iterator[T]:
        """Yield `items`, advancing one step per item."""
        for item in items:
            yield item
            self.step()
