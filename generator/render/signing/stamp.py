"""The visible signature stamp: typeset by Typst, imported as the field's appearance.

pyHanko's own text stamps need the base-14 fonts (no Cyrillic) or the optional
uharfbuzz dependency; a Typst page has the protocol's fonts, Cyrillic included.
"""

from __future__ import annotations

import datetime as dt
from pathlib import Path

from pyhanko import stamp
from pyhanko.pdf_utils import layout
from strapcal.render.typst.compile import compile_pdf
from strapcal.render.typst.escape import markup

BOX_SIZE = (230.0, 56.0)  # pt: default stamp box when the caller gives none

Box = tuple[float, float, float, float]


def stamp_pdf(lines: list[str], box: Box, when: dt.datetime) -> bytes:
    """A one-page PDF of the box's size holding the stamp text (first line bold)."""
    w, h = box[2] - box[0], box[3] - box[1]
    body = " \\\n".join([f"*{markup(lines[0])}*"] + [markup(x) for x in lines[1:]])
    # The margin keeps the frame's stroke (centred on the edge) on the page.
    src = (
        f"#set page(width: {w:.3f}pt, height: {h:.3f}pt, margin: 0.6pt)\n"
        f'#set text(font: "Libertinus Serif", size: {min(8.0, h / 6.2):.2f}pt)\n'
        f'#rect(width: 100%, height: 100%, inset: 4pt, stroke: 0.8pt + rgb("#1f3b73"))[{body}]\n'
    )
    return compile_pdf(src, date=when)


def stamp_style(
    lines: list[str], box: Box, when: dt.datetime, workdir: Path
) -> stamp.StaticStampStyle:
    """The visible stamp as a static appearance imported from a Typst page."""
    path = workdir / "stamp.pdf"
    path.write_bytes(stamp_pdf(lines, box, when))
    # No margins: the Typst page already has the box's size, so it fills it 1:1.
    fit = layout.SimpleBoxLayoutRule(
        x_align=layout.AxisAlignment.ALIGN_MID,
        y_align=layout.AxisAlignment.ALIGN_MID,
        margins=layout.Margins.uniform(0),
    )
    return stamp.StaticStampStyle.from_pdf_file(str(path), border_width=0, background_layout=fit)


def default_box(n_existing: int) -> Box:
    """Stamp box (pt) for a PDF without approval-block boxes: page bottom, two per row."""
    w, h = BOX_SIZE
    x = 57.0 + (n_existing % 2) * (w + 12.0)
    y = 70.0 + (n_existing // 2) * (h + 8.0)
    return (x, y, x + w, y + h)
