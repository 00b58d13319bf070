"""Compare-or-update for golden files: the one helper every golden text uses.

A test produces a text (or a folder of them) and hands it here with the path of
the golden copy. Normally the two must be equal byte for byte, and a mismatch
fails with a unified diff. With STRAPCAL_UPDATE_GOLDEN=1 in the environment the
golden copy is (re)written instead, and stale golden files are removed, so
`STRAPCAL_UPDATE_GOLDEN=1 pytest tests/...` followed by `git diff` is the review.
"""

from __future__ import annotations

import difflib
import os
from pathlib import Path

UPDATE_ENV = "STRAPCAL_UPDATE_GOLDEN"
MAX_DIFF_LINES = 120
HINT = (
    f"set {UPDATE_ENV}=1 to accept the new output, or run examples/regenerate.py "
    "for the example outputs; review with git diff"
)


def updating() -> bool:
    """True when the environment asks to rewrite golden files."""
    return os.environ.get(UPDATE_ENV, "") not in ("", "0")


def _diff(expected: bytes, actual: bytes, name: str) -> str:
    """A unified diff of two texts, cut to MAX_DIFF_LINES lines."""
    a = expected.decode("utf-8", "replace").splitlines(keepends=True)
    b = actual.decode("utf-8", "replace").splitlines(keepends=True)
    lines = list(difflib.unified_diff(a, b, f"golden/{name}", f"produced/{name}"))
    if not lines:  # same lines, other bytes: line endings or a final newline
        return f"{name}: same lines, different bytes (line endings?)\n"
    cut = len(lines) - MAX_DIFF_LINES
    text = "".join(lines[:MAX_DIFF_LINES])
    return text + (f"... {cut} more diff lines\n" if cut > 0 else "")


def compare_or_update(golden: Path, actual: str | bytes) -> None:
    """Assert that the golden file `golden` holds `actual` (str as UTF-8), or
    write it when updating. Fails with a diff on a mismatch."""
    data = actual.encode("utf-8") if isinstance(actual, str) else actual
    if updating():
        golden.parent.mkdir(parents=True, exist_ok=True)
        if not golden.exists() or golden.read_bytes() != data:
            golden.write_bytes(data)
        return
    if not golden.exists():
        raise AssertionError(f"golden file {golden} is missing; {HINT}")
    expected = golden.read_bytes()
    if expected != data:
        raise AssertionError(
            f"{golden} differs from the produced text; {HINT}\n"
            + _diff(expected, data, golden.name)
        )


def _files(folder: Path) -> set[str]:
    return {p.relative_to(folder).as_posix() for p in folder.rglob("*") if p.is_file()}


def compare_tree(golden_dir: Path, produced_dir: Path) -> None:
    """Assert that `golden_dir` holds exactly the files of `produced_dir`, each
    equal (every difference reported at once); when updating, make it so."""
    produced = _files(produced_dir)
    golden = _files(golden_dir) if golden_dir.exists() else set()
    if updating():
        for stale in sorted(golden - produced):
            (golden_dir / stale).unlink()
        for name in sorted(produced):
            compare_or_update(golden_dir / name, (produced_dir / name).read_bytes())
        return
    problems = [f"missing from {golden_dir}: {n}" for n in sorted(produced - golden)]
    problems += [f"in {golden_dir} but no longer produced: {n}" for n in sorted(golden - produced)]
    for name in sorted(produced & golden):
        try:
            compare_or_update(golden_dir / name, (produced_dir / name).read_bytes())
        except AssertionError as err:
            problems.append(str(err))
    if problems:
        raise AssertionError(
            f"golden folder {golden_dir} differs ({HINT}):\n" + "\n".join(problems)
        )
