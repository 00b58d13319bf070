"""The simulator's `--fault KIND=N` options, turned into `strapcal.readers.writers.Faults`."""

from __future__ import annotations

from typing import Any

from strapcal.errors import StrapcalError
from strapcal.readers.writers import Faults

_KINDS = {
    "bad-checksum": "bad_checksum_frames",
    "drop": "dropped_frames",
    "nan": "nan_samples",
    "truncate": "truncate_bytes",
}


def parse_faults(options: list[str], seed: int) -> Faults | None:
    """Faults from options like "bad-checksum=3" (per position) or "truncate=100"
    (bytes off the last file); None when no option is given."""
    if not options:
        return None
    values: dict[str, Any] = {}  # Faults field → count
    for opt in options:
        kind, _, count = opt.partition("=")
        if kind not in _KINDS or not count.isdigit():
            raise StrapcalError(
                "--fault",
                opt,
                "expected KIND=N with KIND one of " + ", ".join(_KINDS) + " and N a whole number",
            )
        values[_KINDS[kind]] = int(count)
    return Faults(seed=seed, **values)
