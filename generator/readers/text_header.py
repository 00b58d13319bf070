"""The header line of a text file against the columns the service file declares.

Records are read by position (column k is the k-th declared column), never by the
header's names. A header line that names exactly the declared columns, in another
order, says the columns were exchanged (by a logger's configuration or an edit) and
every value would land in the wrong channel: that file is refused, naming the line.
A header in any other form (units, a title, other names) is not judged.
"""

from __future__ import annotations

from strapcal.errors import StrapcalError
from strapcal.service import TextFormat


def _names(line: bytes, fmt: TextFormat) -> list[str]:
    text = line.decode("utf-8", "replace").lstrip("\ufeff").strip()
    parts = text.split(fmt.delimiter) if fmt.delimiter else text.split()
    return [p.strip().strip('"').casefold() for p in parts]


def check_header(line: bytes, number: int, fmt: TextFormat, source: str) -> None:
    """Refuse header `line` (1-based line `number` of `source`) when it names the
    declared columns in another order."""
    declared = [c.name.casefold() for c in fmt.columns]
    names = _names(line, fmt)
    if len(names) != len(declared) or names == declared or sorted(names) != sorted(declared):
        return
    moved = [f"{d} is headed {n!r}" for d, n in zip(declared, names) if d != n]
    raise StrapcalError(
        source,
        f"line {number}",
        "the header names the declared columns in another order ("
        + ", ".join(moved[:4])
        + "): the columns are exchanged and would be read into the wrong channels",
    )
