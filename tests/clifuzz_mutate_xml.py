"""XML mutations of the bundled examples' service, truth and results files for the
CLI fuzzer: elements deleted, duplicated, reordered, grown 200-fold; numbers to
NaN, inf, 1e308, -0, huge counts, empty or unicode text; attributes and units changed.
Each takes the file's bytes and a seeded generator and returns new bytes or None."""

from __future__ import annotations

import copy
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
    root = _tree(data)
    if root is None or not _elements(root):
        return None
    e = _rng_pick(rng, _elements(root))
    for _ in range(200):
        e.addnext(copy.deepcopy(e))
    return _dump(root)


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
