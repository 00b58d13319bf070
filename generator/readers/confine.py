"""Raw-file paths stay inside the data folder; file patterns stay small and plain.

A service file is input too: its layout must not make strapcal read /etc/passwd,
climb out with "..", or format a 300-million-character name. A pattern may use
only the fields {index} (optionally zero-padded, width ≤ 6: `{index:03d}`) and
{name}; every raw-file path is relative, has no ".." part and, once resolved,
lies inside the folder given with --data (symbolic links that leave it only
with --follow-symlinks).
"""

from __future__ import annotations

import os
import re
import string
from pathlib import Path, PurePosixPath

from strapcal.errors import StrapcalError

MAX_WIDTH = 6
_SPEC = re.compile(r"0?[1-6]?d?")  # the format specs {index} accepts: "", "3d", "03d", "06"


def check_pattern(pattern: str, service_path: str) -> None:
    """Refuse a file pattern with fields other than {index} and {name}, attribute or
    item access, conversions, or an {index} format wider than MAX_WIDTH."""

    def bad(reason: str) -> StrapcalError:
        return StrapcalError(
            service_path, "interface/layout", f"file pattern {pattern!r}: {reason}"
        )

    try:
        parts = list(string.Formatter().parse(pattern))
    except ValueError as err:
        raise bad(str(err)) from None
    for _, name, spec, conv in parts:
        if name is None:
            continue
        if name not in ("index", "name"):
            raise bad(f"field {{{name}}} is not allowed (only {{index}} and {{name}})")
        if conv:
            raise bad(f"conversion !{conv} is not allowed")
        if name == "name" and spec:
            raise bad("{name} takes no format spec")
        if name == "index" and not _SPEC.fullmatch(spec or ""):
            raise bad(
                f"format {{index:{spec}}} is not allowed (only d, 0Nd with width ≤ {MAX_WIDTH})"
            )


def confine(root: Path, rel: str, service_path: str, follow_symlinks: bool = False) -> Path:
    """`root`/`rel` after checking that it stays inside `root`; returns the joined path.

    Raises StrapcalError for an empty, absolute or ".."-climbing `rel`, or one
    that resolves (through a symbolic link) outside `root` unless
    `follow_symlinks`.
    """
    where = "interface/layout"
    if not rel or "\x00" in rel:
        raise StrapcalError(service_path, where, f"raw-file path {rel!r} is empty or not text")
    pure = PurePosixPath(rel.replace("\\", "/"))
    if pure.is_absolute() or re.match(r"^[A-Za-z]:", rel):
        raise StrapcalError(
            service_path, where, f"raw-file path {rel!r} is absolute; it must be relative to --data"
        )
    if ".." in pure.parts:
        raise StrapcalError(
            service_path, where, f"raw-file path {rel!r} climbs out of --data with '..'"
        )
    path = root / rel
    if not follow_symlinks:
        base = root.resolve()
        try:
            real = path.resolve()
        except (OSError, RuntimeError) as err:  # a symlink loop
            raise StrapcalError(rel, "", f"cannot resolve the raw-file path: {err}") from None
        if real != base and base not in real.parents:
            raise StrapcalError(
                rel,
                "",
                f"raw-file path leads outside the data folder (to {real}) through a symbolic "
                "link; --follow-symlinks allows it",
            )
    return path


def refuse_own_input(out: str | Path, inputs: list, what: str = "output") -> None:
    """Raise StrapcalError if writing `out` would replace one of `inputs` (the same
    file by resolved path or inode): no command writes over its own input."""
    target = Path(out)
    for src in inputs:
        if src is None or not Path(src).exists():
            continue
        s = Path(src)
        same = target.exists() and os.path.samefile(target, s)
        if same or target.resolve() == s.resolve():
            raise StrapcalError(str(out), "", f"the {what} would overwrite its own input {src}")
