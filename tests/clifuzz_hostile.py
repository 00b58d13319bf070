"""Hostile mutations for the CLI fuzzer (h55), beyond `clifuzz_mutate`: XML with
entity bombs, external entities, a DOCTYPE hidden by UTF-16, comments and processing
instructions inside numbers, CDATA, another namespace, unicode that displays wrong
(RTL, combining marks, zero-width, NUL) and very long strings; text data with tabs, a
decimal comma, blank lines, a header only, trailing delimiters, quotes, a NUL byte,
UTF-16, old-Mac CR line ends, the rows twice or reversed; binary data cut mid-frame,
with a wrong sync word or checksum, a byte inserted, junk in front, the frames twice.
Each takes the file's bytes and a seeded generator and returns new bytes or None
when it does not apply. Deterministic in (bytes, seed)."""

from __future__ import annotations

import re

import numpy as np
from clifuzz_mutate_xml import _dump, _numeric, _rng_pick, _tree
from lxml import etree

_BOMB = (
    b'<!DOCTYPE x [<!ENTITY a "aaaaaaaaaa"><!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;">'
    b'<!ENTITY c "&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;"><!ENTITY d "&c;&c;&c;&c;&c;&c;&c;&c;&c;">]>'
)
_XXE = b'<!DOCTYPE x [<!ENTITY e SYSTEM "file:///etc/passwd">]>'
_STRINGS = (
    "\u05d0\u05d1\u05d2",  # Hebrew: right to left, but no control character
    "a\u0301\u0327",  # combining marks
    "x\u200by",  # zero-width space
    "\ufeffBOM",
    "\U0001f9ea" * 40,
    "y" * 100_000,
    "\u202eevil",  # RLO override: must be refused
    "tab\there",
)


def _after_declaration(data: bytes) -> int:
    return data.index(b"?>") + 2 if data.startswith(b"<?xml") else 0


def _first_text(data: bytes) -> tuple[int, int] | None:
    m = re.search(rb">([^<>\s&]{2,})<", data)
    return (m.start(1), m.end(1)) if m else None


def _with_doctype(data: bytes, reference: bytes, doctype: bytes) -> bytes | None:
    """`data` with `doctype` after its XML declaration and `reference` in place of
    its first text (None when it has no text to replace)."""
    span = _first_text(data)
    if span is None:
        return None
    i = _after_declaration(data)
    body = data[: span[0]] + reference + data[span[1] :]
    return body[:i] + b"\n" + doctype + body[i:]


def entity_bomb(data: bytes, rng: np.random.Generator) -> bytes | None:
    """A billion-laughs DOCTYPE and a reference to its largest entity in some text."""
    return _with_doctype(data, b"&d;", _BOMB)


def external_entity(data: bytes, rng: np.random.Generator) -> bytes | None:
    """An external entity to /etc/passwd (XXE), referenced in some text."""
    return _with_doctype(data, b"&e;", _XXE)


def utf16_doctype(data: bytes, rng: np.random.Generator) -> bytes | None:
    """The file in UTF-16 with an external-entity DOCTYPE: the byte scan sees no '<!'."""
    new = external_entity(data, rng)
    if new is None:
        return None
    text = new.decode("utf-8", "replace").replace('encoding="UTF-8"', 'encoding="UTF-16"')
    return text.encode("utf-16")


def _split_number(data: bytes, rng: np.random.Generator, insert: str) -> bytes | None:
    root = _tree(data)
    if root is None:
        return None
    nums = [e for e in _numeric(root) if len((e.text or "").strip()) >= 2]
    if not nums:
        return None
    e = _rng_pick(rng, nums)
    text = e.text or ""
    cut = text.index(text.strip()[0]) + 1 + int(rng.integers(0, len(text.strip()) - 1))
    e.text = text[:cut]
    node = etree.Comment(" x ") if insert == "comment" else etree.ProcessingInstruction("p")
    node.tail = text[cut:]
    e.insert(0, node)
    return _dump(root)


def comment_in_number(data: bytes, rng: np.random.Generator) -> bytes | None:
    """A comment inside a number (XML's value is unchanged: the readers must agree)."""
    return _split_number(data, rng, "comment")


def pi_in_number(data: bytes, rng: np.random.Generator) -> bytes | None:
    """A processing instruction inside a number."""
    return _split_number(data, rng, "pi")


def cdata_number(data: bytes, rng: np.random.Generator) -> bytes | None:
    """A number written as a CDATA section (the same value)."""
    root = _tree(data)
    nums = _numeric(root) if root is not None else []
    if not nums:
        return None
    e = _rng_pick(rng, nums)
    e.text = etree.CDATA(e.text or "")
    return _dump(root)


def namespace(data: bytes, rng: np.random.Generator) -> bytes | None:
    """The root's namespace replaced by another strapcal one, an unknown one or none."""
    m = re.search(rb'xmlns="([^"]*)"', data)
    if m is None:
        return None
    others = [b"urn:strapcal:service:1", b"urn:strapcal:results:1", b"urn:strapcal:truth:1",
              b"urn:strapcal:service:2", b"http://example.com/x", b""]  # fmt: skip
    choice = _rng_pick(rng, [o for o in others if o != m.group(1)])
    return data[: m.start(1)] + choice + data[m.end(1) :]


def unicode_text(data: bytes, rng: np.random.Generator) -> bytes | None:
    """An attribute or a text set to unicode that displays differently, or is huge."""
    root = _tree(data)
    if root is None:
        return None
    value = _rng_pick(rng, _STRINGS)
    pairs = [(e, k) for e in root.iter(etree.Element) for k in e.attrib]
    leaves = [e for e in root.iter(etree.Element) if len(e) == 0 and e is not root]
    if pairs and (not leaves or rng.integers(0, 2)):
        e, k = _rng_pick(rng, pairs)
        e.set(k, value)
    elif leaves:
        _rng_pick(rng, leaves).text = value
    else:
        return None
    return _dump(root)


def nul_reference(data: bytes, rng: np.random.Generator) -> bytes | None:
    """A NUL as a character reference in some text (not well-formed XML)."""
    span = _first_text(data)
    return None if span is None else data[: span[0]] + b"&#0;" + data[span[0] :]


XML_HOSTILE = {
    "xml-entity-bomb": entity_bomb,
    "xml-external-entity": external_entity,
    "xml-utf16-doctype": utf16_doctype,
    "xml-comment-in-number": comment_in_number,
    "xml-pi-in-number": pi_in_number,
    "xml-cdata-number": cdata_number,
    "xml-namespace": namespace,
    "xml-unicode": unicode_text,
    "xml-nul": nul_reference,
}


# ---- text data ----


def _is_text(data: bytes) -> bool:
    return bool(data) and b"\x00" not in data[:4096] and b"\n" in data


def _body_start(lines: list[bytes]) -> int:
    """The first line that starts like a number (the data after any header)."""
    for i, ln in enumerate(lines):
        if re.match(rb"^\s*[-+]?[0-9.]", ln):
            return i
    return len(lines)


def _sep(line: bytes) -> bytes:
    return b"," if b"," in line else b" "


def _text(fn):
    def mutate(data: bytes, rng: np.random.Generator) -> bytes | None:
        if not _is_text(data):
            return None
        lines = data.split(b"\n")
        h = _body_start(lines)
        if h >= len(lines) - 2:
            return None
        return fn(lines, h, rng)

    mutate.__doc__ = fn.__doc__
    return mutate


@_text
def tabs(lines, h, rng):
    """Every delimiter of the data lines a tab."""
    sep = _sep(lines[h])
    return b"\n".join(lines[:h] + [ln.replace(sep, b"\t") for ln in lines[h:]])


@_text
def decimal_comma(lines, h, rng):
    """Decimal points written as commas in the data lines."""
    return b"\n".join(lines[:h] + [re.sub(rb"(\d)\.(\d)", rb"\1,\2", ln) for ln in lines[h:]])


@_text
def blank_lines(lines, h, rng):
    """A blank line after every data line."""
    return b"\n".join(lines[:h] + [x for ln in lines[h:] for x in (ln, b"")])


@_text
def header_only(lines, h, rng):
    """Only the header lines left."""
    return b"\n".join(lines[:h]) + b"\n"


@_text
def trailing_delimiter(lines, h, rng):
    """A delimiter at the end of every data line."""
    sep = _sep(lines[h])
    return b"\n".join(lines[:h] + [ln + sep if ln else ln for ln in lines[h:]])


@_text
def quoted(lines, h, rng):
    """Every field of the data lines in double quotes."""
    sep = _sep(lines[h])
    body = [sep.join(b'"' + t + b'"' for t in ln.split(sep)) if ln else ln for ln in lines[h:]]
    return b"\n".join(lines[:h] + body)


@_text
def nul_byte(lines, h, rng):
    """A NUL byte inside one data line."""
    i = int(rng.integers(h, len(lines) - 1))
    ln = lines[i]
    j = int(rng.integers(0, max(1, len(ln))))
    lines[i] = ln[:j] + b"\x00" + ln[j:]
    return b"\n".join(lines)


@_text
def utf16(lines, h, rng):
    """The file in UTF-16 (a spreadsheet's 'Unicode text')."""
    return b"\n".join(lines).decode("latin-1").encode("utf-16")


@_text
def cr_only(lines, h, rng):
    """Old-Mac line ends (CR only)."""
    return b"\r".join(lines)


@_text
def rows_twice(lines, h, rng):
    """The data lines twice: one position recorded twice into one file."""
    body = [ln for ln in lines[h:] if ln]
    return b"\n".join(lines[:h] + body + body) + b"\n"


@_text
def rows_reversed(lines, h, rng):
    """The data lines in reverse order."""
    body = [ln for ln in lines[h:] if ln]
    return b"\n".join(lines[:h] + body[::-1]) + b"\n"


TEXT_HOSTILE = {
    "text-tabs": tabs,
    "text-decimal-comma": decimal_comma,
    "text-blank-lines": blank_lines,
    "text-header-only": header_only,
    "text-trailing-delimiter": trailing_delimiter,
    "text-quoted": quoted,
    "text-nul-byte": nul_byte,
    "text-utf16": utf16,
    "text-cr-only": cr_only,
    "text-rows-twice": rows_twice,
    "text-rows-reversed": rows_reversed,
}


# ---- binary data (frames found by their sync word, the first two bytes) ----


def _frames(data: bytes) -> tuple[bytes, list[int]] | None:
    if len(data) < 64 or _is_text(data):
        return None
    sync = data[:2]
    starts = [m.start() for m in re.finditer(re.escape(sync), data)]
    return (sync, starts) if len(starts) >= 4 else None


def mid_frame_cut(data: bytes, rng: np.random.Generator) -> bytes | None:
    """The file cut inside a frame."""
    f = _frames(data)
    if f is None:
        return None
    k = int(rng.integers(1, len(f[1]) - 1))
    return data[: f[1][k] + int(rng.integers(1, 8))]


def wrong_sync(data: bytes, rng: np.random.Generator) -> bytes | None:
    """The sync word of one to all frames damaged."""
    f = _frames(data)
    if f is None:
        return None
    buf = bytearray(data)
    every = int(_rng_pick(rng, (1, 2, 10, len(f[1]))))
    for k, at in enumerate(f[1]):
        if k % every == 0:
            buf[at] ^= 0xFF
    return bytes(buf)


def bad_checksum(data: bytes, rng: np.random.Generator) -> bytes | None:
    """A payload byte flipped in every n-th frame (the checksum then fails)."""
    f = _frames(data)
    if f is None:
        return None
    buf = bytearray(data)
    every = int(_rng_pick(rng, (1, 3, 50)))
    for k, at in enumerate(f[1]):
        if k % every == 0 and at + 5 < len(buf):
            buf[at + 5] ^= 0x10
    return bytes(buf)


def inserted_byte(data: bytes, rng: np.random.Generator) -> bytes | None:
    """One byte inserted inside a frame (every later frame misaligned)."""
    f = _frames(data)
    if f is None:
        return None
    at = f[1][int(rng.integers(0, len(f[1])))] + 3
    return data[:at] + bytes([int(rng.integers(0, 256))]) + data[at:]


def junk_prefix(data: bytes, rng: np.random.Generator) -> bytes | None:
    """Random bytes in front of the first frame."""
    if _frames(data) is None:
        return None
    return rng.integers(0, 256, size=int(rng.integers(1, 40)), dtype=np.uint8).tobytes() + data


def frames_twice(data: bytes, rng: np.random.Generator) -> bytes | None:
    """The frames twice: one position recorded twice into one file."""
    return None if _frames(data) is None else data + data


BINARY_HOSTILE = {
    "binary-mid-frame-cut": mid_frame_cut,
    "binary-wrong-sync": wrong_sync,
    "binary-bad-checksum": bad_checksum,
    "binary-inserted-byte": inserted_byte,
    "binary-junk-prefix": junk_prefix,
    "binary-frames-twice": frames_twice,
}
