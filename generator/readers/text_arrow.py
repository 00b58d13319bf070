"""A block of delimited numbers parsed by pyarrow's multi-threaded CSV reader (optional).

Installed with `pip install strapcal[fast]`; without pyarrow `parse_block` answers
None and the caller's NumPy paths (strapcal.readers.text_fast, then np.loadtxt, then
the exact line-by-line parser) read the block. The reader is kept strict so that it
only ever accepts what those paths would read to the same values: no quoting, no
blank lines skipped, no nulls, exactly the declared column count, every column typed
int64 (integer formats) or float64. Anything else raises inside pyarrow and the block
is refused; the exact parser then names the bad line. Declared widths (int8 … uint32)
are checked by the caller on the int64/float64 table, as for the NumPy paths.
"""

from __future__ import annotations

from types import ModuleType

import numpy as np

_MODULES: list[tuple[ModuleType, ModuleType] | None] = []  # empty: import not yet tried


def _arrow() -> tuple[ModuleType, ModuleType] | None:
    """(pyarrow, pyarrow.csv) or None when pyarrow is not installed (imported once)."""
    if not _MODULES:
        try:
            import pyarrow as pa
            import pyarrow.csv as pacsv
        except ImportError:
            _MODULES.append(None)
        else:
            _MODULES.append((pa, pacsv))
    return _MODULES[0]


def available() -> bool:
    """True if pyarrow is installed and this path is used."""
    return _arrow() is not None


def parse_block(
    block: bytes, delimiter: str | None, ncol: int, integer: bool, n_lines: int
) -> np.ndarray | None:
    """The (n_lines, ncol) values of `block` (whole lines; the last may lack '\\n'),
    int64 if `integer` else float64, or None when the block needs the NumPy paths."""
    mods = _arrow()
    if mods is None or delimiter is None or len(delimiter) != 1 or not block:
        return None  # whitespace-separated text: any run of blanks separates (NumPy path)
    if block.startswith(b"\xef\xbb\xbf"):
        return None  # pyarrow drops a UTF-8 BOM; the exact parser calls that line malformed
    pa, pacsv = mods
    kind = pa.int64() if integer else pa.float64()
    names = [f"c{j}" for j in range(ncol)]
    try:
        table = pacsv.read_csv(
            pa.py_buffer(block),
            read_options=pacsv.ReadOptions(column_names=names, block_size=1 << 24),
            parse_options=pacsv.ParseOptions(
                delimiter=delimiter,
                quote_char=False,
                escape_char=False,
                newlines_in_values=False,
                ignore_empty_lines=False,
            ),
            convert_options=pacsv.ConvertOptions(
                column_types={n: kind for n in names},
                null_values=[],
                strings_can_be_null=False,
                quoted_strings_can_be_null=False,
                include_columns=names,
                include_missing_columns=False,
            ),
        )
    except (pa.ArrowInvalid, pa.ArrowException):
        return None  # a ragged line, an empty field, a token not of the type
    if table.num_rows != n_lines or table.num_columns != ncol:
        return None
    # Column-major: each column is copied whole, and the readers take columns.
    out = np.empty((n_lines, ncol), dtype=np.int64 if integer else np.float64, order="F")
    for j, col in enumerate(table.columns):
        if col.null_count:
            return None
        out[:, j] = col.to_numpy()
    return out
