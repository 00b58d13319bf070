"""Query the signature boxes and compile the PDF with one Typst compiler.

The protocol needs the signature boxes' positions in its own PDF keywords, so it
is laid out twice: once to query the boxes, once with the keywords filled in.
Keywords do not change the layout, and one `typst.Compiler` keeps its memoised
layout between the two calls, so the second pass mostly exports the PDF, provided
the keywords' `set document` rule comes after the content: a set rule styles
everything after it, so one at the top changes every element's styles and Typst lays
the whole document out again (bib protocol: 0.37 s CPU again instead of 0.09 s). The
bytes are those of `compile.signature_boxes` followed by `compile.compile_pdf`
on the same source (a test compares them); the checks are the same as
`compile_pdf`'s (warnings, font warnings, missing glyphs).
"""

from __future__ import annotations

import datetime as dt
import json
from collections.abc import Callable, Mapping, Sequence

import typst
from strapcal.errors import StrapcalError
from strapcal.render.typst.compile import (
    SignatureBox,
    _check_warnings,
    _prepared,
    _Undated,
    boxes_from_query,
    missing_glyphs,
)

PLACEHOLDER = "#strapcal-keywords#"


def compile_with_boxes(
    source: str,
    keywords: Callable[[list[SignatureBox]], str],
    files: Mapping[str, bytes] | None = None,
    *,
    date: dt.datetime | dt.date | _Undated | None = None,
    pdf_standards: Sequence[str] = (),
    strict: bool = True,
) -> tuple[bytes, list[SignatureBox]]:
    """(PDF bytes, signature boxes in pt) of `source`, whose `PLACEHOLDER` is first
    laid out as `()` (no keywords) and then replaced by `keywords(boxes)`."""
    with _prepared(source.replace(PLACEHOLDER, "()"), None, files, date) as (main, when):
        compiler = typst.Compiler(str(main), root=str(main.parent), ignore_system_fonts=True)
        found = json.loads(compiler.query("<strapcal-signature>", field="value", format="json"))
        boxes = boxes_from_query(found)
        # The date preamble is the first line `_prepared` wrote; the body changes.
        preamble = main.read_text(encoding="utf-8").split("\n", 1)[0]
        body = source.replace(PLACEHOLDER, keywords(boxes))
        main.write_text(f"{preamble}\n{body}", encoding="utf-8")
        pdf, warnings = compiler.compile_with_warnings(
            timestamp=when,
            pdf_standards=list(pdf_standards),  # type: ignore[arg-type]
        )
    if not isinstance(pdf, bytes):  # one PDF, never pages (that is PNG/SVG output)
        raise StrapcalError("<typst source>", "", "typst returned no PDF")
    _check_warnings(warnings, strict)
    missing = missing_glyphs(pdf)
    if missing:
        raise StrapcalError("<typst source>", "", f"{missing} glyph(s) missing from every font")
    return pdf, boxes
