"""The calibration protocol: results file → protocol data → Typst source → PDF (ru/en).

Rendered from the results file alone (STYLE: a renderer never recomputes a
number): every value passes through `protocol_format.Formatter`, whose log a test
traces back to the Results. The date of test is the data's, else the service
file's <test> element; without one the protocol is a marked draft and the PDF is
undated — never the clock, never 1970 — so the same results give the same bytes.
The approval block's signature boxes are written into the PDF's keywords
(`strapcal-sig:i:page:x1:y1:x2:y2`, pt), so `strapcal sign` can place a later
signature on the PDF alone.
"""

from __future__ import annotations

import datetime as dt
import hashlib
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from strapcal.atomic import write_bytes
from strapcal.errors import StrapcalError
from strapcal.render import i18n
from strapcal.render.marks import data_marks, deviations
from strapcal.render.protocol.analysis import hash_table
from strapcal.render.protocol.attach import PDF_STANDARD, attachments
from strapcal.render.protocol.certificate import certificate_dates, certificate_section
from strapcal.render.protocol.context import sections
from strapcal.render.protocol.format import Formatter
from strapcal.render.protocol.legend import legend_context
from strapcal.render.typst.compile import UNDATED, SignatureBox
from strapcal.render.typst.escape import TypstSafe, markup, string
from strapcal.render.typst.glyphs import check_printed_glyphs
from strapcal.render.typst.layout_once import PLACEHOLDER, compile_with_boxes
from strapcal.render.typst.templates import render
from strapcal.results import FileHash, Results
from strapcal.results.trust import checked_results

TEMPLATE = "protocol/protocol.typ.j2"
_ISO_DATE = re.compile(r"^(\d{4})-(\d{2})-(\d{2})")


@dataclass(frozen=True)
class ProtocolDate:
    """The document date and how it is printed; `recorded` False prints the note."""

    when: dt.datetime | None
    text: str
    source: str
    recorded: bool


@dataclass
class Rendered:
    """A rendered protocol: Typst source, figure files, date, PDF and the value log."""

    source: str
    files: dict[str, bytes]
    date: ProtocolDate
    pdf: bytes
    formatter: Formatter
    boxes: list[SignatureBox] = field(default_factory=list)
    dcc: bytes | None = None  # the DCC twin, also attached to the PDF


def protocol_date(r: Results) -> ProtocolDate:
    """Date of test from the data, else the service file's <test> element, else none.

    Never the clock and never SOURCE_DATE_EPOCH (the time a build ran is not the
    time a unit was tested): without either date the protocol is a draft.
    """
    found = _ISO_DATE.match(r.header.test_date or "")
    if found:
        y, m, d = (int(x) for x in found.groups())
        return ProtocolDate(
            dt.datetime(y, m, d, tzinfo=dt.UTC), r.header.test_date or "", "header.test_date", True
        )
    c = r.header.certificate
    if c is not None and _ISO_DATE.match(c.test_start):
        y, m, d = (int(x) for x in c.test_start[:10].split("-"))
        text = (
            c.test_start if c.test_end in ("", c.test_start) else f"{c.test_start} … {c.test_end}"
        )
        return ProtocolDate(
            dt.datetime(y, m, d, tzinfo=dt.UTC), text, "header.certificate.test_start", True
        )
    return ProtocolDate(None, "", "no date", False)


def document_date(r: Results, date: ProtocolDate) -> dt.datetime | None:
    """The PDF's date: the certificate's date of issue, else its last date of test,
    else the date of test; None (an undated PDF) for a draft."""
    c = r.header.certificate
    for text in (c.issued, c.test_end) if c is not None else ():
        if _ISO_DATE.match(text):
            year, month, day = (int(x) for x in text[:10].split("-"))
            return dt.datetime(year, month, day, tzinfo=dt.UTC)
    return date.when


def code_hashes(code_dir: Path) -> tuple[FileHash, ...]:
    """SHA-256 of every file under `code_dir` (relative paths, sorted)."""
    files = sorted(p for p in Path(code_dir).rglob("*") if p.is_file())
    return tuple(
        FileHash(p.relative_to(code_dir).as_posix(), hashlib.sha256(p.read_bytes()).hexdigest())
        for p in files
    )


def _signatories(r: Results, f: Formatter, w: Any, date: TypstSafe) -> TypstSafe:
    """The approval block's rows: the engineer (operator), then each approver."""
    rows = [(w("engineer"), f.text(r.header.protocol.operator, "header.protocol.operator"))]
    rows += [
        (
            f.text(a.role, f"header.protocol.approvers[{k}].role"),
            f.text(a.name, f"header.protocol.approvers[{k}].name"),
        )
        for k, a in enumerate(r.header.protocol.approvers)
    ]
    return TypstSafe(
        "("
        + "".join(f"(role: [{role}], name: [{name}], date: [{date}]), " for role, name in rows)
        + ")"
    )


def keywords(boxes: list[SignatureBox], date: ProtocolDate) -> TypstSafe:
    """The PDF keywords: the document date (when recorded) and each signature box."""
    items = [f"strapcal-date:{date.when.isoformat()}"] if date.when is not None else []
    items += [
        f"strapcal-sig:{b.index}:{b.page}:" + ":".join(f"{x:.3f}" for x in b.box) for b in boxes
    ]
    return TypstSafe("(" + "".join(f"{string(i)}, " for i in items) + ")")


def protocol_source(
    r: Results, results_sha: str, lang: str, code: tuple[FileHash, ...] = (), demo: str = ""
) -> tuple[str, dict[str, bytes], ProtocolDate, Formatter, TypstSafe]:
    """The Typst source (keywords still a placeholder `#strapcal-keywords#`), figures, date, log."""
    f = Formatter(decimal="," if lang == "ru" else ".")  # GOST 8.417: decimal comma
    wm = lambda key: markup(i18n.word(key, lang))  # noqa: E731 - escaped word lookup
    date = protocol_date(r)
    if not date.recorded:
        date_text = wm("date-not-recorded")
    elif date.source == "header.certificate.test_start":
        date_text = certificate_dates(r, f)
    else:
        date_text = f.text(date.text, date.source)
    ctx, files = sections(r, f, wm, lambda k: i18n.word(k, lang), date_text, results_sha)
    if code:
        ctx["code_files"] = hash_table(code, None, f, wm)
    ctx["certificate"] = certificate_section(r, f, wm, bool(ctx["exclusions"]))
    ctx["legend"] = legend_context(r, lang, wm)
    ctx["signatories"] = _signatories(r, f, wm, date_text)
    # What the results file records about its data: on every page, and the defects
    # --allow-incomplete accepted among the deviations (issue 15).
    ctx["marks"] = TypstSafe(" #linebreak() ".join(wm(k) for k in data_marks(r)))
    ctx["accepted_defects"] = [f.text(d, f"warnings[{k}]") for k, d in enumerate(deviations(r))]
    source = render(
        TEMPLATE,
        w=i18n.words(lang),
        lib_words=TypstSafe(i18n.lib_words(lang)),
        demo=markup(demo) if demo else "",
        keywords=TypstSafe(PLACEHOLDER),
        date_note="" if date.recorded else wm("draft"),
        **ctx,
    )
    return source, files, date, f, ctx["signatories"]


def render_protocol(
    results_path: Path, lang: str | None = None, code_dir: Path | None = None, demo: str = ""
) -> Rendered:
    """Render the protocol of the results file at `results_path` in `lang` (ru or en;
    None: the language the service file set)."""
    try:
        data = Path(results_path).read_bytes()
    except OSError as err:
        raise StrapcalError(str(results_path), "", f"cannot read results: {err.strerror}") from None
    r = checked_results(data, str(results_path))
    lang = lang or r.header.protocol.language
    if code_dir is not None and not Path(code_dir).is_dir():
        raise StrapcalError(str(code_dir), "", "--code is not a directory")
    code = code_hashes(code_dir) if code_dir is not None else ()
    source, files, date, f, _ = protocol_source(
        r, hashlib.sha256(data).hexdigest(), lang, code, demo
    )
    # A field with a character no font has is named here, before the long compile.
    check_printed_glyphs(((t.source, t.text) for t in f.texts), str(results_path))
    # Keywords do not change the layout: query the boxes first, then compile with them.
    att = attachments(r, data, lang)
    files = {**files, **att.files}
    source += "\n" + att.typst
    when = document_date(r, date) or UNDATED
    # PDF/A-3 needs a document date: an undated draft is not archived as PDF/A.
    standards = () if when is UNDATED else (PDF_STANDARD,)
    pdf, boxes = compile_with_boxes(
        source, lambda b: keywords(b, date), files, date=when, pdf_standards=standards
    )
    source = source.replace(PLACEHOLDER, keywords(boxes, date))
    return Rendered(source, files, date, pdf, f, boxes, att.dcc)


def write_protocol(
    results_path: Path,
    out: Path,
    lang: str | None = None,
    code_dir: Path | None = None,
    demo: str = "",
) -> Rendered:
    """Render and write the PDF atomically to `out`, and its DCC beside it
    (`dcc_path(out)`) when the results have a certificate; returns what was rendered."""
    rendered = render_protocol(results_path, lang, code_dir, demo)
    write_bytes(out, rendered.pdf)
    if rendered.dcc is not None:
        write_bytes(dcc_path(out), rendered.dcc)
    return rendered


def dcc_path(pdf: Path) -> Path:
    """Where the DCC of the protocol `pdf` is written: `name.dcc.xml` beside it."""
    return Path(pdf).with_suffix(".dcc.xml")
