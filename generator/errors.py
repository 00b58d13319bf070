"""The one error type a user sees: it names the file, the place and the reason."""

from __future__ import annotations


class StrapcalError(Exception):
    """A user error: bad input, an impossible plan, a failed check.

    `where` is a line ("line 12"), an element path, a record ("frame 1031") or
    empty. The CLI prints `str(err)` and exits 1, with no traceback.
    """

    def __init__(self, file: str, where: str, reason: str) -> None:
        self.file = file
        self.where = where
        self.reason = reason
        place = f"{file}: {where}" if where else file
        super().__init__(f"{place}: {reason}" if place else reason)


# Characters that make text display other than stored: C0 and C1 controls (but
# tab and newline), the bidirectional embeddings, overrides, isolates and marks.
_HIDDEN = {c for c in range(0x20) if c not in (0x09, 0x0A)} | set(range(0x7F, 0xA0))
_HIDDEN |= {0x061C, 0x200E, 0x200F, *range(0x202A, 0x202F), *range(0x2066, 0x206A)}


def hidden_character(text: str) -> int | None:
    """Index of the first character of `text` that displays other than stored
    (a control or bidi character), else None."""
    for i, ch in enumerate(text):
        if ord(ch) in _HIDDEN:
            return i
    return None


def printable(text: str) -> str:
    """`text` with every control and bidi character shown as its \\uXXXX escape, so a
    message prints as stored (no terminal control, no reordering)."""
    return "".join(f"\\u{ord(c):04x}" if ord(c) in _HIDDEN else c for c in text)
