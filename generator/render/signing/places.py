"""Where in a damaged PDF or PEM file the reading failed, as a byte offset or a line,
for the messages of `verify` and `sign` (h55: "not a readable PDF: EOF marker not
found" named no place). The library's reason is kept; this adds the place."""

from __future__ import annotations

import binascii
import re

# pyHanko writes offsets as "position 34102" or "byte 0x0x10" (sic)
_POSITION = re.compile(r"(?:position|offset|byte)\s+((?:0x)+[0-9a-f]+|\d+)(?![\dx])", re.I)
_BEGIN, _END = b"-----BEGIN CERTIFICATE-----", b"-----END CERTIFICATE-----"


def pdf_place(data: bytes, reason: str) -> str:
    """The byte offset where a PDF reader with `reason` failed on `data`: the one the
    reason names, else the header, the end, or where the last startxref points."""
    found = _POSITION.search(reason)
    if found:
        text = found.group(1).lower()
        return f"byte {int(text.replace('0x', ''), 16) if '0x' in text else int(text)}"
    low = reason.lower()
    if "header" in low:
        return f"byte 0 (the file starts {data[:8]!r}, not b'%PDF-')"
    if "eof" in low:
        return f"byte {len(data)} (the end of the file: no %%EOF in its last 1024 bytes)"
    if "ended prematurely" in low or "unexpected end" in low:
        return f"byte {len(data)} (the end of the file, reached inside an object)"
    # otherwise the reader failed in what the file's last startxref led it to
    at = data.rfind(b"startxref")
    if at < 0:
        return f"byte {len(data)} (no startxref before the end of the file)"
    number = re.match(rb"startxref\s+(\d+)", data[at:])
    target = f" points to byte {int(number.group(1))}" if number else " gives no offset"
    return f"byte {at} (its startxref{target})"


def pdf_reason(err: Exception) -> str:
    """The reader's reason in words (a KeyError's text is only the missing key)."""
    if isinstance(err, KeyError):
        return f"a required entry {err.args[0] if err.args else ''} is missing"
    return str(err) or type(err).__name__


def byte_ranges(ranges: object) -> str:
    """'bytes 0..a-1 and b..b+c-1' of a signature's /ByteRange [0 a b c] ("" if none)."""
    try:
        values = [int(v) for v in ranges]  # type: ignore[attr-defined]
    except (TypeError, ValueError):
        return ""
    spans = [f"{s}..{s + n - 1}" for s, n in zip(values[::2], values[1::2]) if n > 0]
    return "bytes " + " and ".join(spans) if spans else ""


def _line(data: bytes, at: int) -> int:
    return data.count(b"\n", 0, at) + 1


def pem_place(data: bytes) -> str:
    """The line where a PEM certificate stops being readable."""
    begin = data.find(_BEGIN)
    if begin < 0:
        return "line 1 (no '-----BEGIN CERTIFICATE-----' line in the file)"
    end = data.find(_END, begin)
    if end < 0:
        return f"line {_line(data, begin)} (a BEGIN line with no END line after it)"
    body_at = data.find(b"\n", begin) + 1
    for i, line in enumerate(data[body_at:end].split(b"\n")):
        text = line.strip()
        if text and not re.fullmatch(rb"[A-Za-z0-9+/=]+", text):
            return f"line {_line(data, body_at) + i} (not base64)"
    try:
        binascii.a2b_base64(b"".join(data[body_at:end].split()))
    except binascii.Error as err:
        return f"line {_line(data, begin)} (the base64 block does not decode: {err})"
    return f"line {_line(data, begin)} (the block is no DER certificate)"
