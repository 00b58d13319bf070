"""Safe XML parsing and schema validation for every XML file strapcal reads.

Service, truth and results files all come through here: no entity expansion,
no DTD, no network, no huge trees, and any DOCTYPE or ENTITY declaration is
refused outright (XXE, billion laughs). Errors are StrapcalError naming the file,
the line, the element path and the reason.
"""

from __future__ import annotations

import functools
import importlib.resources
import math
import os
import re
from typing import TYPE_CHECKING

from lxml import etree
from strapcal.errors import StrapcalError, hidden_character, printable
from strapcal.service import units

if TYPE_CHECKING:  # xmlschema loads only to explain a violation
    import xmlschema

_DECLARATION = re.compile(rb"<!\s*(DOCTYPE|ENTITY)", re.IGNORECASE)
# A service or truth file is small (the plan expands lazily from grids): a few MB at
# most. Anything larger is refused from its size, before a byte is parsed.
_MAX_BYTES = 8 * 1024 * 1024


def _parser() -> etree.XMLParser:
    return etree.XMLParser(
        resolve_entities=False,
        no_network=True,
        load_dtd=False,
        huge_tree=False,
        dtd_validation=False,
        # XML's value of <scale>3<!-- x -->0</scale> is "30" (the schema and the
        # seal's C14N see that); lxml's .text would stop at the comment: drop them
        remove_comments=True,
        remove_pis=True,
    )


def read_bytes(path: str) -> bytes:
    """The bytes of `path`; StrapcalError if it cannot be read or is too large."""
    try:
        with open(path, "rb") as fh:
            size = os.fstat(fh.fileno()).st_size
            if size > _MAX_BYTES:
                raise StrapcalError(
                    path, "", f"file of {size} bytes is larger than {_MAX_BYTES}: refused"
                )
            data = fh.read(_MAX_BYTES + 1)
    except OSError as exc:
        raise StrapcalError(path, "", f"cannot read the file: {exc.strerror}") from None
    if len(data) > _MAX_BYTES:
        raise StrapcalError(path, "", f"file larger than {_MAX_BYTES} bytes: refused")
    return data


def _refuse_declarations(data: bytes, path: str) -> None:
    m = _DECLARATION.search(data)
    if m is not None:
        line = data.count(b"\n", 0, m.start()) + 1
        raise StrapcalError(
            path,
            f"line {line}",
            f"<!{m.group(1).decode().upper()}> declarations are not allowed "
            "(DTDs and entities are refused for safety: XXE, entity expansion)",
        )


def parse_bytes(data: bytes, path: str) -> etree._ElementTree:
    """Parse `data` (the contents of `path`) safely into an lxml tree."""
    _refuse_declarations(data, path)
    try:
        root = etree.fromstring(data, _parser())
    except etree.XMLSyntaxError as exc:
        line = exc.lineno if exc.lineno else 1
        raise StrapcalError(path, f"line {line}", f"not well-formed XML: {exc.msg}") from None
    tree = root.getroottree()
    # A declaration in another encoding (UTF-16) escapes the byte scan: check again.
    if tree.docinfo.doctype or tree.docinfo.internalDTD is not None:
        raise StrapcalError(path, "line 1", "a DOCTYPE is not allowed (refused for safety)")
    _refuse_hidden(root, path)
    return tree


# The longest attribute and element text a service or truth file needs (names, ids,
# patterns; descriptions): a 20 000-character serial made the protocol's PDF/A fail
# ("a PDF string is longer than 32767 characters") and names no file at all.
MAX_ATTRIBUTE, MAX_TEXT = 1000, 4000


def _refuse_hidden(root: etree._Element, path: str) -> None:
    """Refuse control and bidi characters in any text or attribute: a serial
    "abc\u202edcba" must not print as something else than it is; and texts longer
    than any field needs (MAX_ATTRIBUTE, MAX_TEXT characters)."""
    for el in root.iter(etree.Element):
        values = [(f"<{local_name(el)}>", el.text or "")]
        values += [(f"attribute {k}", v) for k, v in el.attrib.items()]
        for what, value in values:
            limit = MAX_TEXT if what.startswith("<") else MAX_ATTRIBUTE
            if len(value) > limit:
                raise StrapcalError(
                    path,
                    f"line {el.sourceline}",
                    f"{what} holds {len(value)} characters ('{printable(value[:40])}…'), "
                    f"more than the {limit} any field here needs",
                )
            i = hidden_character(value)
            if i is not None:
                code = ord(value[i])
                raise StrapcalError(
                    path,
                    f"line {el.sourceline}",
                    f"{what} holds the control or bidi character U+{code:04X} at position "
                    f"{i + 1} ('{printable(value[:60])}'): text must display as stored",
                )


def parse_xml(path: str) -> etree._ElementTree:
    """Parse the XML file at `path` safely; StrapcalError on any problem."""
    return parse_bytes(read_bytes(path), path)


def _schema_text(xsd_name: str) -> str:
    return importlib.resources.files("strapcal.schema").joinpath(xsd_name).read_text("utf-8")


@functools.lru_cache(maxsize=8)
def schema(xsd_name: str) -> xmlschema.XMLSchema10:
    """The XSD 1.0 schema `xsd_name` shipped in strapcal.schema (cached)."""
    import xmlschema

    return xmlschema.XMLSchema10(_schema_text(xsd_name))


def passes_fast(tree: etree._ElementTree | etree._Element, xsd_name: str) -> bool:
    """True when libxml2 finds `tree` valid against `xsd_name` (then xmlschema, slow to
    load and run, is not needed; a rejection is explained by xmlschema)."""
    return bool(_fast_schema(xsd_name).validate(tree))


@functools.lru_cache(maxsize=8)
def _fast_schema(xsd_name: str) -> etree.XMLSchema:
    """The same schema compiled by libxml2: a valid file passes in milliseconds."""
    return etree.XMLSchema(etree.fromstring(_schema_text(xsd_name).encode("utf-8"), _parser()))


def local_name(elem: etree._Element) -> str:
    """The element's tag without its namespace."""
    return etree.QName(elem).localname


def element_path(elem: etree._Element) -> str:
    """A readable path of `elem`: /service-file/device/channel[2]/alpha-z."""
    parts = []
    node: etree._Element | None = elem
    while node is not None:
        parent = node.getparent()
        name = local_name(node)
        if parent is not None:
            same = [c for c in parent if isinstance(c.tag, str) and c.tag == node.tag]
            if len(same) > 1:
                name += f"[{same.index(node) + 1}]"
        parts.append(name)
        node = parent
    return "/" + "/".join(reversed(parts))


def where(elem: etree._Element) -> str:
    """'line N, /path' of `elem`, for StrapcalError.where."""
    return f"line {elem.sourceline}, {element_path(elem)}"


def _schema_reason(err: xmlschema.XMLSchemaValidationError) -> str:
    reason = err.reason or err.message
    value = getattr(err, "obj", None)
    if "doesn't match any pattern" in reason and "[eE]" in reason:  # our finiteDouble
        reason = (
            "not a finite decimal number (write digits with '.' as the decimal "
            "separator; NaN and INF are refused)"
        )
    if isinstance(value, str) and len(value) < 80:
        reason = f"value {value!r}: {reason}"
    return f"schema violation: {re.sub(r'{[^}]*}', '', reason)}"  # no namespace noise


def validate(tree: etree._ElementTree, xsd_name: str, path: str) -> None:
    """Validate `tree` against the shipped schema `xsd_name`; StrapcalError naming
    the line and element of the first violation.

    libxml2 checks first; only a file it rejects goes through xmlschema, whose
    messages name the violation (a file either accepts is valid)."""
    if passes_fast(tree, xsd_name):
        return
    for err in schema(xsd_name).iter_errors(tree):
        elem = err.elem if isinstance(err.elem, etree._Element) else None
        if elem is None:
            line = err.sourceline or 1
            raise StrapcalError(path, f"line {line}, {err.path or '/'}", _schema_reason(err))
        raise StrapcalError(path, where(elem), _schema_reason(err))


# ---- reading typed values from a validated tree (shared by every XML reader) ----


def child(parent: etree._Element, name: str) -> etree._Element | None:
    """The first child `name` of `parent` in the parent's namespace, or None."""
    ns = etree.QName(parent).namespace
    return parent.find(f"{{{ns}}}{name}" if ns else name)


def children(parent: etree._Element, name: str) -> list[etree._Element]:
    """Every child `name` of `parent` in the parent's namespace, in document order."""
    ns = etree.QName(parent).namespace
    return parent.findall(f"{{{ns}}}{name}" if ns else name)


def text_of(elem: etree._Element | None) -> str:
    """The text of `elem` with runs of whitespace collapsed to one space ("" if None)."""
    return "" if elem is None else " ".join((elem.text or "").split())


def _number(text: str, elem: etree._Element, path: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise StrapcalError(path, where(elem), f"{text!r} is not a number") from None
    if not math.isfinite(value):
        raise StrapcalError(path, where(elem), f"{text!r} is not a finite number")
    return value


# Every quantity of a service or truth file, in SI, lies within these magnitudes (or is
# 0): the smallest are noise densities and accuracies (~1e-10), the largest sample
# counts' factors (dwell, rates, ~1e7). A value outside (a denormal 5e-324, 1e308)
# would overflow or divide to inf in the budget and the simulator: it is refused here.
SI_MIN, SI_MAX = 1e-30, 1e12


def _to_si(value: float, elem: etree._Element, kind: str, path: str) -> float:
    unit = (elem.get("unit") or "").strip()
    try:
        si = units.to_si(value, unit, kind)
    except units.UnitError as exc:
        raise StrapcalError(path, where(elem), f"<{local_name(elem)}>: {exc}") from None
    if si != 0.0 and not SI_MIN <= abs(si) <= SI_MAX:
        raise StrapcalError(
            path,
            where(elem),
            f"<{local_name(elem)}> {value!r} {unit} is {si:.3g} in SI: outside the "
            f"magnitudes {SI_MIN:g} … {SI_MAX:g} any quantity here can have (check the unit)",
        )
    return si


def quantity(elem: etree._Element, kind: str, path: str) -> float:
    """The SI value of a quantity element (text = number, attribute unit)."""
    return _to_si(_number((elem.text or "").strip(), elem, path), elem, kind, path)


def quantity_list(elem: etree._Element, kind: str, path: str) -> tuple[float, ...]:
    """The SI values of a quantity-list element (whitespace-separated numbers, one unit)."""
    return tuple(
        _to_si(_number(t, elem, path), elem, kind, path) for t in (elem.text or "").split()
    )


def opt_quantity(
    parent: etree._Element, name: str, kind: str, path: str, default: float | None
) -> float | None:
    """The SI value of child quantity `name`, or `default` when it is absent."""
    elem = child(parent, name)
    return default if elem is None else quantity(elem, kind, path)


def req_quantity(parent: etree._Element, name: str, kind: str, path: str) -> float:
    """The SI value of the child quantity `name`; StrapcalError when it is absent."""
    elem = child(parent, name)
    if elem is None:
        raise StrapcalError(path, where(parent), f"<{local_name(parent)}> needs a <{name}> element")
    return quantity(elem, kind, path)
