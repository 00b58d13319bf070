"""Typst source → PDF bytes, deterministic, offline, with font checks.

Fonts: only the fonts embedded in the `typst` wheel are used (Libertinus Serif,
New Computer Modern (+ Math), DejaVu Sans Mono). All three text families cover
Latin, Cyrillic and Greek, so a protocol in Russian needs no system font, and the
same wheel gives the same bytes on every machine. System fonts are ignored on
purpose: they differ between hosts. Extra font folders can be passed explicitly.

Typst has no warning for a character that no font has (it draws the .notdef
box); `missing_glyphs` finds those in the PDF, and `compile_pdf` refuses them.
"""

from __future__ import annotations

import contextlib
import datetime as dt
import json
import os
import re
import shutil
import tempfile
import zlib
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

import typst
from strapcal.errors import StrapcalError
from strapcal.render.typst.escape import string

LIBRARY_NAME = "lib.typ"
_FONT_WARNINGS = ("unknown font", "font family", "glyph")
_STREAM = re.compile(rb"stream\r?\n(.*?)\r?\nendstream", re.S)
# A literal or hex string followed by Tj, or a TJ array: the shown glyph codes. The
# lookahead lets the engine skip to a `(`, `<` or `[` (pages with figures inlined are
# mostly path data): twice as fast, the same matches.
_SHOW = re.compile(
    rb"(?=[(<\[])(?:"
    rb"(\((?:\\.|[^\\)])*\))\s*Tj|(<[0-9A-Fa-f\s]*>)\s*Tj|\[((?:[^\]\\]|\\.)*)\]\s*TJ)",
    re.S,
)
_LITERAL = re.compile(rb"\((?:\\.|[^\\)])*\)", re.S)
_OCTAL = re.compile(rb"\\([0-7]{1,3}|.)", re.S)
_SIMPLE_ESCAPES = {b"n": b"\n", b"r": b"\r", b"t": b"\t", b"b": b"\b", b"f": b"\f"}


def library_source() -> bytes:
    """The layout library `templates/protocol/lib.typ` as bytes."""
    return resources.files("strapcal.templates").joinpath("protocol", LIBRARY_NAME).read_bytes()


class _Undated:
    """The `date` of an undated document (a draft): no creation date in the PDF."""

    def __repr__(self) -> str:
        return "UNDATED"


UNDATED = _Undated()


def source_date(date: dt.datetime | dt.date | None = None) -> dt.datetime:
    """The document date: `date`, else SOURCE_DATE_EPOCH (UTC), never the clock.

    Raises StrapcalError when neither is given: a protocol without a date
    source would not be reproducible.
    """
    if isinstance(date, dt.datetime):
        return date if date.tzinfo else date.replace(tzinfo=dt.UTC)
    if isinstance(date, dt.date):
        return dt.datetime(date.year, date.month, date.day, tzinfo=dt.UTC)
    epoch = os.environ.get("SOURCE_DATE_EPOCH")
    if epoch is None:
        raise StrapcalError("", "document date", "no date given and SOURCE_DATE_EPOCH unset")
    try:
        return dt.datetime.fromtimestamp(int(epoch), tz=dt.UTC)
    except ValueError:
        raise StrapcalError("SOURCE_DATE_EPOCH", "", f"not an integer: {epoch!r}") from None


def _date_preamble(when: dt.datetime) -> str:
    """A `#set document(date: ...)` line for `when` (UTC, seconds)."""
    w = when.astimezone(dt.UTC)
    return (
        f"#set document(date: datetime(year: {w.year}, month: {w.month}, day: {w.day}, "
        f"hour: {w.hour}, minute: {w.minute}, second: {w.second}))\n"
    )


def _unescape_literal(lit: bytes) -> bytes:
    """Decode a PDF literal string `( ... )` into its bytes."""

    def repl(m: re.Match[bytes]) -> bytes:
        tok = m.group(1)
        if tok[:1].isdigit():
            return bytes([int(tok, 8) & 0xFF])
        return _SIMPLE_ESCAPES.get(tok, tok if tok not in (b"\n", b"\r") else b"")

    return _OCTAL.sub(repl, lit[1:-1])


def _shown_codes(content: bytes) -> list[bytes]:
    """The byte strings shown by Tj/TJ operators in one content stream."""
    shown: list[bytes] = []
    for lit, hexs, array in _SHOW.findall(content):
        if lit:
            shown.append(_unescape_literal(lit))
        elif hexs:
            shown.append(bytes.fromhex(hexs[1:-1].decode("ascii")))
        else:
            shown.extend(_unescape_literal(x) for x in _LITERAL.findall(array))
    return shown


def missing_glyphs(pdf: bytes) -> int:
    """Count glyphs drawn as .notdef (CID 0) in a Typst PDF (no unit).

    Typst writes text with two-byte Identity-H codes where 0 is .notdef, the
    box a font draws for a character it lacks.
    """
    count = 0
    for m in _STREAM.finditer(pdf):
        header = pdf[pdf.rfind(b" obj", 0, m.start()) : m.start()]
        if b"/Image" in header:
            continue  # the regexes below crawl over raster bytes for nothing
        try:
            content = zlib.decompress(m.group(1))
        except zlib.error:
            continue  # fonts and the like: not content streams
        if b"Tj" not in content and b"TJ" not in content:
            continue
        for codes in _shown_codes(content):
            count += sum(1 for i in range(0, len(codes) - 1, 2) if codes[i : i + 2] == b"\0\0")
    return count


def _populate(workdir: Path, root: Path | None, files: Mapping[str, bytes]) -> None:
    """Fill the compile root: a copy of `root`, the library, then `files` on top."""
    if root is not None:
        shutil.copytree(root, workdir, dirs_exist_ok=True)
    (workdir / LIBRARY_NAME).write_bytes(library_source())
    for name, data in files.items():
        target = (workdir / name).resolve()
        if workdir.resolve() not in target.parents:
            raise StrapcalError(name, "", "file name escapes the compile root")
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_bytes(data)


def _check_warnings(warnings: Sequence[typst.TypstWarning], strict: bool) -> None:
    """Raise on font warnings always, and on any warning when `strict`."""
    for w in warnings:
        text = f"{w.message}"
        if strict or any(key in text for key in _FONT_WARNINGS):
            raise StrapcalError("<typst source>", "", f"typst warning: {w.diagnostic or text}")


@contextlib.contextmanager
def _prepared(
    source: str | bytes,
    root: Path | None,
    files: Mapping[str, bytes] | None,
    date: dt.datetime | dt.date | _Undated | None,
) -> Iterator[tuple[Path, dt.datetime | None]]:
    """A temporary compile root with `main.typ` (date preamble + source) and the files."""
    when = None if isinstance(date, _Undated) else source_date(date)
    preamble = "#set document(date: none)\n" if when is None else _date_preamble(when)
    text = source.decode("utf-8") if isinstance(source, bytes) else source
    with tempfile.TemporaryDirectory(prefix="strapcal-typst-") as tmp:
        workdir = Path(tmp)
        _populate(workdir, root, files or {})
        main = workdir / "main.typ"
        main.write_text(preamble + text, encoding="utf-8")
        try:
            yield main, when
        except typst.TypstError as err:
            raise StrapcalError(
                "<typst source>", "", f"typst error: {err.diagnostic or err.message}"
            ) from None


def compile_pdf(
    source: str | bytes,
    root: Path | None = None,
    files: Mapping[str, bytes] | None = None,
    *,
    date: dt.datetime | dt.date | _Undated | None = None,
    font_paths: Sequence[Path] = (),
    strict: bool = True,
    pdf_standards: Sequence[str] = (),
) -> bytes:
    """Compile Typst `source` to PDF bytes, the same bytes for the same inputs.

    The source is compiled as `main.typ` in a fresh root holding a copy of `root`
    (if given), the layout library as `lib.typ`, and `files` (relative path →
    bytes, e.g. SVG figures). The document date comes from `date` or
    SOURCE_DATE_EPOCH (see `source_date`), or none for `UNDATED`; line numbers in
    Typst messages are one more than in `source` (the date line comes first). Typst errors, font
    warnings, missing glyphs and (when `strict`) any other warning raise
    StrapcalError. `pdf_standards` (e.g. "a-3b") makes Typst check and mark the PDF.
    """
    with _prepared(source, root, files, date) as (main, when):
        pdf, warnings = typst.compile_with_warnings(
            str(main),
            root=str(main.parent),
            font_paths=[str(p) for p in font_paths],
            ignore_system_fonts=True,
            timestamp=when,
            pdf_standards=list(pdf_standards),  # type: ignore[arg-type]
        )
    _check_warnings(warnings, strict)
    missing = missing_glyphs(pdf)
    if missing:
        raise StrapcalError("<typst source>", "", f"{missing} glyph(s) missing from every font")
    return pdf


@dataclass(frozen=True)
class SignatureBox:
    """An empty signature box of `approval-block`, in PDF user space (pt, origin
    bottom-left): `page` is 0-based, `box` is (x1, y1, x2, y2)."""

    index: int
    page: int
    box: tuple[float, float, float, float]


def signature_boxes(
    source: str | bytes,
    root: Path | None = None,
    files: Mapping[str, bytes] | None = None,
    *,
    date: dt.datetime | dt.date | _Undated | None = None,
) -> list[SignatureBox]:
    """Where `approval-block` left its signature boxes, for placing PAdES stamps (pt)."""
    with _prepared(source, root, files, date) as (main, _):
        found = json.loads(
            typst.query(
                str(main),
                "<strapcal-signature>",
                field="value",
                format="json",
                root=str(main.parent),
                ignore_system_fonts=True,
            )
        )
    return boxes_from_query(found)


def boxes_from_query(found: Sequence[Mapping[str, Any]]) -> list[SignatureBox]:
    """The signature boxes from the JSON of a `<strapcal-signature>` query (pt)."""
    boxes = []
    for m in found:
        top = m["page-height"] - m["y"]  # Typst measures y downwards from the top
        boxes.append(
            SignatureBox(
                m["index"], m["page"] - 1, (m["x"], top - m["height"], m["x"] + m["width"], top)
            )
        )
    return sorted(boxes, key=lambda b: b.index)


def string_list(items: Sequence[str]) -> str:
    """A Typst array literal of strings `("a", "b",)` (helper for templates)."""
    return "(" + "".join(f"{string(i)}, " for i in items) + ")"
