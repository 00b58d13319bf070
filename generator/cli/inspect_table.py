"""The data-quality table `strapcal inspect` prints."""

from __future__ import annotations

from strapcal.readers.samples import Quality

_COLUMNS = (
    ("position", "position"),
    ("frames", "frames"),
    ("bad crc", "bad_checksums"),
    ("resyncs", "resyncs"),
    ("gaps", "counter_gaps"),
    ("missing", "missing_frames"),
    ("non-finite", "nonfinite"),
    ("malformed", "malformed"),
    ("kept", "samples_kept"),
)


def quality_table(rows: list[Quality]) -> str:
    """A fixed-width text table of `rows`, one line per position, with a total line."""
    cells = [[str(getattr(q, attr)) for _, attr in _COLUMNS] for q in rows]
    totals = ["total"] + [str(sum(int(getattr(q, attr)) for q in rows)) for _, attr in _COLUMNS[1:]]
    header = [title for title, _ in _COLUMNS]
    widths = [max(len(r[k]) for r in [header, totals, *cells]) for k in range(len(header))]

    def line(r: list[str]) -> str:
        return "  ".join(
            c.ljust(w) if k == 0 else c.rjust(w) for k, (c, w) in enumerate(zip(r, widths))
        )

    rule = "-" * len(line(header))
    return "\n".join([line(header), rule, *map(line, cells), rule, line(totals)])
