"""Output paths checked before a command does its work (h55): a file output that is a
folder, a folder output that is a file, a parent that is a file, and an existing file
of another kind (`protocol --out service.xml` replaced the service file by a PDF) are
refused with a StrapcalError naming the path and the option. Nothing is written over a
file the command did not write itself, and no OSError reaches the user as a bug."""

from __future__ import annotations

import os
import re
from pathlib import Path

from strapcal.errors import StrapcalError

_HEAD = 4096  # bytes read to tell what an existing file is
_TEMPORARY = re.compile(r"\.(.+)\.[a-z0-9_]{8}(?:\.unsigned\.pdf|\.tmp)")


def _parent_ok(path: Path, option: str) -> None:
    for above in path.parents:
        if above.exists():
            if not above.is_dir():
                raise StrapcalError(str(path), option, f"cannot write here: {above} is a file")
            return


def file_out(path: str | os.PathLike[str], marks: tuple[bytes, ...], what: str,
             option: str = "--out") -> None:  # fmt: skip
    """StrapcalError unless `path` can take the output file `what`: not a folder, under
    no file, and either absent or a file whose first bytes hold one of `marks` (a file
    this command wrote earlier, which it may replace)."""
    p = Path(path)
    if p.is_dir():
        raise StrapcalError(str(p), option, f"is a folder: give a file name for the {what}")
    _parent_ok(p, option)
    if not p.exists():
        return
    try:
        with open(p, "rb") as fh:
            head = fh.read(_HEAD)
    except OSError as err:
        raise StrapcalError(str(p), option, f"cannot replace it: {err.strerror}") from None
    if not any(m in head for m in marks):
        raise StrapcalError(
            str(p),
            option,
            f"exists and is no {what}: not replaced (delete it or choose another name)",
        )


def folder_out(path: str | os.PathLike[str], option: str = "--out") -> None:
    """StrapcalError unless `path` is a folder or can be made one."""
    p = Path(path)
    if p.exists() and not p.is_dir():
        raise StrapcalError(str(p), option, "is a file: give a folder for the outputs")
    _parent_ok(p, option)


PDF = (b"%PDF-",)
DCC = (b"digitalCalibrationCertificate",)
RESULTS = (b"urn:strapcal:results",)


def os_error(err: OSError, args: object) -> StrapcalError | None:
    """An OSError naming a file (a full disk, a read-only or vanished folder), as the
    user error it is: the file, the option that gave it (or its folder), the reason.
    None when it names no file (then it is a bug)."""
    name = err.filename2 if err.filename2 is not None else err.filename
    if name is None:
        return None
    name = os.fsdecode(name)
    temporary = _TEMPORARY.fullmatch(os.path.basename(name))  # strapcal.atomic's, mkstemp's
    if temporary:
        name = os.path.join(os.path.dirname(name), temporary.group(1))
    option = ""
    for key, value in vars(args).items():
        if (
            isinstance(value, str)
            and value
            and (name == value or Path(name).resolve().is_relative_to(Path(value).resolve()))
        ):
            option = "--" + key.replace("_", "-")
            break
    return StrapcalError(name, option, f"cannot read or write: {err.strerror or err}")
