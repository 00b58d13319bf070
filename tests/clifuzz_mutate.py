"""Mutations of the bundled examples' input files for the CLI fuzzer (`clifuzz_run`,
`benchmarks/fuzz.py`, `tests/test_fuzz_cli.py`).

Every mutator takes the file's bytes and a seeded generator and returns new bytes
(or None when the mutation does not apply to this file). XML mutators work on the
element tree (delete, duplicate, reorder elements; numbers to NaN, inf, 1e308, -0,
huge counts, empty or unicode text; units); raw mutators work on lines, columns,
frames or bytes. A mutation is deterministic in (bytes, seed).
"""

from __future__ import annotations

import re

import numpy as np
from lxml import etree

# Values a number in an XML file is replaced by: non-finite, overflowing, signed
# zeros, denormals, huge counts, empty, unicode digits, locale commas, units inline.
NUMBERS = (
    "NaN",
    "nan",
    "INF",
    "-inf",
    "1e308",
    "-1e308",
    "1e309",
    "-0",
    "0",
    "-0.0",
    "4.9e-324",
    "99999999999999999999",
    "1e30",
    "-1",
    "",
    "   ",
    "\u0661\u0662",
    "1,5",
    "5 m",
    "0x10",
    "1e99999",
    "+1",
    "1.",
    ".5",
    "\uff11",
    "1e-300",
    "123456789012",
    "1_000",
)
TEXTS = (
    "",
    " ",
    "x" * 5000,
    "\u6f22\u5b57",
    "\u0645\u0631\u062d\u0628\u0627",
    "é\u0301",
    "\U0001f600",
    "<&>",
    "a\u00a0b",
    "{index}",
    "{0}",
    "../x",
    "/etc/passwd",
)
UNITS = (
    "",
    "deg",
    "rad",
    "m/s^2",
    "rad/s",
    "ppm",
    "furlong",
    "Hz",
    "s",
    "1",
    "deg/h",
    "g",
    "mg",
    "ug",
    "arcsec",
    "mm",
    "K",
    "%",
    "\u00b0",
    "m/s/s",
    "rad/s/sqrt(Hz)",
)
LINE_TOKENS = (
    b"nan",
    b"NaN",
    b"inf",
    b"-inf",
    b"1e308",
    b"-1e308",
    b"1e999",
    b"",
    b"99999999999999999999999",
    b"-5",
    b"1.5e3",
    b"0x1F",
    b"\xef\xbb\xbf1",
    b"\xff\xfe",
    b"1,5",
    b"--",
    b"+",
    b"4294967296",
    b"-2147483649",
)


def _rng_pick(rng: np.random.Generator, seq):
    return seq[int(rng.integers(0, len(seq)))]


def _tree(data: bytes) -> etree._Element | None:
    try:
        return etree.fromstring(data, etree.XMLParser(resolve_entities=False, no_network=True))
    except etree.XMLSyntaxError:
        return None


def _dump(root: etree._Element) -> bytes:
    return etree.tostring(root, xml_declaration=True, encoding="UTF-8")


def _elements(root: etree._Element) -> list[etree._Element]:
    return [e for e in root.iter(etree.Element) if e is not root]


def _numeric(root: etree._Element) -> list[etree._Element]:
    out = []
    for e in _elements(root):
        toks = (e.text or "").split()
        if toks and all(re.fullmatch(r"[-+0-9.eE]+", t) for t in toks) and len(e) == 0:
            out.append(e)
    return out


def xml_delete(data: bytes, rng: np.random.Generator) -> bytes | None:
    """One element (and its subtree) removed."""
    root = _tree(data)
    if root is None or not _elements(root):
        return None
    e = _rng_pick(rng, _elements(root))
    e.getparent().remove(e)
    return _dump(root)


def xml_duplicate(data: bytes, rng: np.random.Generator) -> bytes | None:
    """One element repeated right after itself."""
    import copy

    root = _tree(data)
    if root is None or not _elements(root):
        return None
    e = _rng_pick(rng, _elements(root))
    e.addnext(copy.deepcopy(e))
    return _dump(root)


def xml_reorder(data: bytes, rng: np.random.Generator) -> bytes | None:
    """The children of one element in another order."""
    root = _tree(data)
    if root is None:
        return None
    parents = [e for e in root.iter(etree.Element) if len([c for c in e]) >= 2]
    if not parents:
        return None
    p = _rng_pick(rng, parents)
    kids = list(p)
    order = rng.permutation(len(kids))
    if np.all(order == np.arange(len(kids))):
        order = order[::-1]
    for k in kids:
        p.remove(k)
    for j in order:
        p.append(kids[int(j)])
    return _dump(root)


def xml_number(data: bytes, rng: np.random.Generator) -> bytes | None:
    """One number in an element's text (one token of a list) replaced by a hostile one."""
    root = _tree(data)
    if root is None:
        return None
    nums = _numeric(root)
    if not nums:
        return None
    e = _rng_pick(rng, nums)
    toks = (e.text or "").split()
    toks[int(rng.integers(0, len(toks)))] = _rng_pick(rng, NUMBERS)
    e.text = " ".join(toks)
    return _dump(root)


def xml_attribute(data: bytes, rng: np.random.Generator) -> bytes | None:
    """One attribute's value replaced by a hostile number, text or unit, or removed."""
    root = _tree(data)
    if root is None:
        return None
    pairs = [(e, k) for e in root.iter(etree.Element) for k in e.attrib]
    if not pairs:
        return None
    e, k = _rng_pick(rng, pairs)
    choice = int(rng.integers(0, 4))
    if choice == 0:
        del e.attrib[k]
    elif choice == 1:
        e.set(k, _rng_pick(rng, NUMBERS))
    elif choice == 2:
        e.set(k, _rng_pick(rng, TEXTS))
    else:
        e.set(k, _rng_pick(rng, UNITS))
    return _dump(root)


def xml_unit(data: bytes, rng: np.random.Generator) -> bytes | None:
    """One unit attribute changed to another (valid or not) unit."""
    root = _tree(data)
    if root is None:
        return None
    withunit = [e for e in root.iter(etree.Element) if "unit" in e.attrib]
    if not withunit:
        return None
    _rng_pick(rng, withunit).set("unit", _rng_pick(rng, UNITS))
    return _dump(root)


def xml_text(data: bytes, rng: np.random.Generator) -> bytes | None:
    """One element's text replaced by empty, long or unicode text."""
    root = _tree(data)
    if root is None:
        return None
    leaves = [e for e in _elements(root) if len(e) == 0]
    if not leaves:
        return None
    _rng_pick(rng, leaves).text = _rng_pick(rng, TEXTS)
    return _dump(root)


def xml_huge_count(data: bytes, rng: np.random.Generator) -> bytes | None:
    """One element duplicated many times (a plan or channel list grown 200-fold)."""
    import copy

    root = _tree(data)
    if root is None or not _elements(root):
        return None
    e = _rng_pick(rng, _elements(root))
    for _ in range(200):
        e.addnext(copy.deepcopy(e))
    return _dump(root)


# ---- byte-level mutations (any file) ----


def truncate(data: bytes, rng: np.random.Generator) -> bytes | None:
    """The file cut at a random byte (possibly to nothing)."""
    return data[: int(rng.integers(0, max(1, len(data))))]


def bitflip(data: bytes, rng: np.random.Generator) -> bytes | None:
    """One to four bits flipped."""
    if not data:
        return None
    buf = bytearray(data)
    for _ in range(int(rng.integers(1, 5))):
        i = int(rng.integers(0, len(buf)))
        buf[i] ^= 1 << int(rng.integers(0, 8))
    return bytes(buf)


def crlf(data: bytes, rng: np.random.Generator) -> bytes | None:
    """Windows line endings."""
    return data.replace(b"\r\n", b"\n").replace(b"\n", b"\r\n") if b"\n" in data else None


def bom(data: bytes, rng: np.random.Generator) -> bytes | None:
    """A UTF-8 byte-order mark in front."""
    return b"\xef\xbb\xbf" + data


def garbage(data: bytes, rng: np.random.Generator) -> bytes | None:
    """A file of the same size holding random bytes (or random printable text)."""
    if rng.integers(0, 2):
        return rng.integers(0, 256, size=len(data), dtype=np.uint8).tobytes()
    alphabet = np.frombuffer(b"0123456789 ,.-\n+eE", np.uint8)
    return alphabet[rng.integers(0, len(alphabet), size=len(data))].tobytes()


def empty(data: bytes, rng: np.random.Generator) -> bytes | None:
    """An empty file."""
    return b""


# ---- line-level mutations (text data) ----


def _split_lines(data: bytes) -> list[bytes]:
    return data.split(b"\n")


def cut_line(data: bytes, rng: np.random.Generator) -> bytes | None:
    """One line removed (or cut in the middle)."""
    lines = _split_lines(data)
    if len(lines) < 3:
        return None
    i = int(rng.integers(0, len(lines)))
    if rng.integers(0, 2):
        del lines[i]
    else:
        lines[i] = lines[i][: len(lines[i]) // 2]
    return b"\n".join(lines)


def duplicate_rows(data: bytes, rng: np.random.Generator) -> bytes | None:
    """A run of 1 to 50 lines repeated right after itself."""
    lines = _split_lines(data)
    if len(lines) < 3:
        return None
    i = int(rng.integers(1, len(lines) - 1))
    n = int(rng.integers(1, 51))
    lines[i:i] = lines[i : i + n]
    return b"\n".join(lines)


def _tokens(line: bytes) -> tuple[list[bytes], bytes]:
    sep = b"," if b"," in line else b" "
    return line.split(sep), sep


def token(data: bytes, rng: np.random.Generator) -> bytes | None:
    """One field of one line replaced by NaN, inf, an overflow or malformed text."""
    lines = _split_lines(data)
    full = [i for i, ln in enumerate(lines) if len(_tokens(ln)[0]) > 2]
    if not full:
        return None
    i = _rng_pick(rng, full)
    toks, sep = _tokens(lines[i])
    toks[int(rng.integers(0, len(toks)))] = _rng_pick(rng, LINE_TOKENS)
    lines[i] = sep.join(toks)
    return b"\n".join(lines)


def swap_columns(data: bytes, rng: np.random.Generator) -> bytes | None:
    """Two columns exchanged on every line that has them (the header too)."""
    lines = _split_lines(data)
    widths = [len(_tokens(ln)[0]) for ln in lines]
    w = max(widths) if widths else 0
    if w < 3:
        return None
    a, b = (int(x) for x in rng.choice(w, size=2, replace=False))
    out = []
    for ln in lines:
        toks, sep = _tokens(ln)
        if len(toks) == w:
            toks[a], toks[b] = toks[b], toks[a]
        out.append(sep.join(toks))
    return b"\n".join(out)


def time_scale(data: bytes, rng: np.random.Generator) -> bytes | None:
    """The first column (the timestamp) of every data line multiplied by 2 or 0.5:
    the data of another sample rate."""
    lines = _split_lines(data)
    factor = 2.0 if rng.integers(0, 2) else 0.5
    changed = False
    out = []
    for ln in lines:
        toks, sep = _tokens(ln)
        if len(toks) > 2:
            try:
                v = float(toks[0])
            except ValueError:
                out.append(ln)
                continue
            toks[0] = (str(int(v * factor)) if b"." not in toks[0] else repr(v * factor)).encode()
            changed = True
        out.append(sep.join(toks))
    return b"\n".join(out) if changed else None


BYTES = {
    "truncate": truncate,
    "bitflip": bitflip,
    "crlf": crlf,
    "bom": bom,
    "garbage": garbage,
    "empty": empty,
}
LINES = {
    "cut-line": cut_line,
    "duplicate-rows": duplicate_rows,
    "token": token,
    "swap-columns": swap_columns,
    "time-scale": time_scale,
}
XML = {
    "xml-delete": xml_delete,
    "xml-duplicate": xml_duplicate,
    "xml-reorder": xml_reorder,
    "xml-number": xml_number,
    "xml-attribute": xml_attribute,
    "xml-unit": xml_unit,
    "xml-text": xml_text,
    "xml-huge-count": xml_huge_count,
}
