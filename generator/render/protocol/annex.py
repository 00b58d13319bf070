"""The traceability annex: file hashes compact, three files to a row.

Each file shows the first 16 hex digits (64 bits) of its SHA-256 — enough to tell
files apart at a glance; the full digests are in the results file, which the
PDF carries as an attachment, and the results file's own SHA-256 is printed in
full in the provenance table.
"""

from __future__ import annotations

from collections.abc import Sequence

from strapcal.render.protocol.cells import Table, table
from strapcal.render.protocol.format import Formatter
from strapcal.render.protocol.tables import Words
from strapcal.render.typst.escape import TypstSafe
from strapcal.results import FileHash

PREFIX = 16  # hex digits of SHA-256 printed per file
PER_ROW = 3


def _mono(text: TypstSafe) -> TypstSafe:
    return TypstSafe(f'#text(font: "DejaVu Sans Mono", size: 6.5pt)[{text}]')


def compact_hash_table(
    files: Sequence[FileHash], source: str | None, f: Formatter, w: Words
) -> Table:
    """Files and their SHA-256 prefixes, up to `PER_ROW` to a row; `source` their
    Results path."""
    cells: list[TypstSafe] = []
    for k, fh in enumerate(files):
        where = f"{source}[{k}]" if source else f"sha256({fh.path})"
        path_src = f"{where}.path" if source else f"code file {fh.path}"
        sha_src = f"{where}.sha256" if source else where
        cells += [
            TypstSafe(f"#text(size: 7pt)[{f.text(fh.path, path_src)}]"),
            _mono(f.text(fh.sha256[:PREFIX], sha_src)),
        ]
    per_row = max(1, min(PER_ROW, len(files)))  # no empty column pairs for one file
    width = 2 * per_row
    cells += [TypstSafe("")] * (-len(cells) % width)
    rows = [cells[i : i + width] for i in range(0, len(cells), width)]
    head = [w("file"), w("sha256-prefix")] * per_row
    return table(head, rows, ["left"] * width)
