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
