"""A raw file named in an error by its name inside `--data` is named by the path the
user typed: `data/bib_106.csv`, not `bib_106.csv`.

The readers and checks name raw files relative to the data folder (as the results
file records them); only the command line knows the folder as typed, so the error is
completed here, once for every stage that raises it."""

from __future__ import annotations

import argparse
import os

from strapcal.errors import StrapcalError


def in_data_folder(err: StrapcalError, args: argparse.Namespace) -> StrapcalError:
    """`err` with its file joined to `args.data` when it names a file inside that folder
    (a relative name that is no argument the user gave and no file beside the command's
    working directory that the folder lacks); otherwise `err` unchanged."""
    folder = getattr(args, "data", None)
    name = err.file
    if not isinstance(folder, str) or not name or not os.path.isdir(folder):
        return err
    if os.path.isabs(name) or name.startswith("--"):  # "--interval": an option, no file
        return err
    typed = {str(v) for v in vars(args).values() if isinstance(v, str | os.PathLike)}
    if name in typed or os.path.normpath(name).startswith(os.path.normpath(folder) + os.sep):
        return err
    here = name.split(" ", 1)[0]  # "log.csv records 0..3760": the label after the name
    if os.path.lexists(here) and not os.path.lexists(os.path.join(folder, here)):
        return err  # a file of the working directory, not of the data folder
    return StrapcalError(os.path.join(folder, name), err.where, err.reason)
