"""Read a results file back into `Results`: safe parse, XSD check, conversion.

XML stops here: downstream code sees only the dataclasses of `strapcal.results`.
Every error is a StrapcalError naming the file, the line and what is wrong.
"""

from __future__ import annotations

import os
import re
import typing
from pathlib import Path
from typing import Any, Literal

from lxml import etree
from strapcal.errors import StrapcalError
from strapcal.results import Results
from strapcal.results.rule import undecided_as_no_verdict
from strapcal.results.write import (
    ATTR,
    FLOATS,
    MATRIX,
    NODE,
    NODES,
    NS,
    ROOT,
    STRS,
    FieldSpec,
    field_specs,
    first_schema_error,
    record_tag,
)

_Q = f"{{{NS}}}"
_DECLARATION = re.compile(rb"<!\s*(DOCTYPE|ENTITY)", re.IGNORECASE)
# A service file's texts (≤ 4000 characters, xmlsafe.MAX_TEXT) become attributes here.
MAX_ATTRIBUTE = 4096


class _Bad(Exception):
    """A conversion error at one element; turned into StrapcalError at the top."""

    def __init__(self, el: etree._Element, reason: str) -> None:
        super().__init__(reason)
        self.line = el.sourceline or 0
        self.reason = reason


def _parse(data: bytes, name: str) -> etree._Element:
    """Parse without entities, network or DTD; refuse any DOCTYPE or ENTITY (XXE)."""
    found = _DECLARATION.search(data)
    if found:
        line = data.count(b"\n", 0, found.start()) + 1
        raise StrapcalError(name, f"line {line}", "DOCTYPE is not allowed in a results file")
    parser = etree.XMLParser(
        resolve_entities=False,
        no_network=True,
        load_dtd=False,
        dtd_validation=False,
        huge_tree=False,
        remove_comments=True,  # a comment inside a number must not cut it (as xmlsafe)
        remove_pis=True,
    )
    try:
        root = etree.fromstring(data, parser)
    except etree.XMLSyntaxError as exc:
        raise StrapcalError(name, f"line {exc.lineno}", f"not well-formed XML: {exc.msg}") from exc
    if root.getroottree().docinfo.doctype:  # e.g. a DOCTYPE hidden by a UTF-16 encoding
        raise StrapcalError(name, "line 1", "DOCTYPE is not allowed in a results file")
    for el in root.iter(etree.Element):  # names and descriptions come from a service file
        for key, value in el.attrib.items():
            if len(value) > MAX_ATTRIBUTE:
                raise StrapcalError(
                    name,
                    f"line {el.sourceline}",
                    f"attribute {key} holds {len(value)} characters, more than the "
                    f"{MAX_ATTRIBUTE} any field of a results file needs",
                )
    return root


def _validate(root: etree._Element, name: str) -> None:
    """Check against schema/results.xsd; the first violation is the error."""
    error = first_schema_error(root)
    if error is None:
        return
    line = getattr(error, "sourceline", None)
    if line is None and error.elem is not None:
        line = getattr(error.elem, "sourceline", None)
    where = f"line {line}" if line else (error.path or "")
    raise StrapcalError(name, where, f"schema violation at {error.path}: {error.reason}")


def _scalar(text: str, spec: FieldSpec, el: etree._Element) -> Any:
    typ = spec.type
    try:
        if typ is bool:
            if text.strip() not in ("true", "false", "1", "0"):
                raise ValueError("expected true or false")
            return text.strip() in ("true", "1")
        if typ in (int, float):
            return typ(text)
    except ValueError as exc:
        raise _Bad(el, f"attribute {spec.xml}={text!r}: {exc}") from exc
    if typing.get_origin(typ) is Literal and text not in typing.get_args(typ):
        raise _Bad(el, f"attribute {spec.xml}={text!r} is not one of {typing.get_args(typ)}")
    return text


def _floats(el: etree._Element, spec: FieldSpec) -> tuple[float, ...]:
    try:
        values = tuple(float(t) for t in (el.text or "").split())
    except ValueError as exc:
        raise _Bad(el, f"<{spec.xml}>: {exc}") from exc
    if spec.length is not None and len(values) != spec.length:
        raise _Bad(el, f"<{spec.xml}> has {len(values)} values, not {spec.length}")
    return values


def _local(el: etree._Element) -> str:
    return etree.QName(el).localname


def _elements(el: etree._Element, tag: str) -> list[etree._Element]:
    return [c for c in el.iterchildren(_Q + tag)]


def _child(spec: FieldSpec, el: etree._Element) -> Any:
    if spec.kind == NODE:
        return _record(spec.type, el)
    if spec.kind == NODES:
        return tuple(_record(spec.type, c) for c in _elements(el, record_tag(spec.type)))
    if spec.kind == FLOATS:
        return _floats(el, spec)
    if spec.kind == STRS:
        return tuple(c.text or "" for c in _elements(el, "item"))
    if spec.kind == MATRIX:
        return tuple(_floats(c, spec) for c in _elements(el, "row"))
    raise AssertionError(spec.kind)


def _record(cls: type, el: etree._Element) -> Any:
    """The dataclass `cls` from element `el` (attributes and children by name)."""
    children = {_local(c): c for c in el.iterchildren(etree.Element)}
    kwargs: dict[str, Any] = {}
    for spec in field_specs(cls):
        if spec.kind == ATTR:
            text = el.get(spec.xml)
            found = text is not None
            value = _scalar(text, spec, el) if found else None
        else:
            child = children.get(spec.xml)
            found = child is not None
            value = _child(spec, child) if found else None
        if found or spec.optional:
            kwargs[spec.name] = value
        elif not spec.has_default:  # older files lack fields added later with a default
            raise _Bad(el, f"<{_local(el)}> lacks {spec.xml}")
    return cls(**kwargs)


def parse_safe(data: bytes, name: str = "") -> etree._Element:
    """The root of a results file after the safe parse (no DTD, no entities)."""
    return _parse(data, name)


def parse_checked(data: bytes, name: str = "") -> etree._Element:
    """The root of a results file after the safe parse and the XSD check."""
    root = _parse(data, name)
    if root.tag != _Q + ROOT:
        raise StrapcalError(
            name, f"line {root.sourceline}", f"root element is {root.tag}, not {{{NS}}}{ROOT}"
        )
    _validate(root, name)
    return root


def results_from_bytes(data: bytes, name: str = "") -> Results:
    """Results from the bytes of a results file; `name` is used in messages. The
    seal and the consistency are checked by `strapcal.results.trust`."""
    return results_from_root(parse_checked(data, name), name)


def results_from_root(root: etree._Element, name: str = "") -> Results:
    """Results from the root `parse_checked` returned."""
    try:
        # files written before "no verdict" was stored said passed="true" for it
        return undecided_as_no_verdict(_record(Results, root))
    except _Bad as bad:
        raise StrapcalError(name, f"line {bad.line}", bad.reason) from bad


def load_results(path: str | os.PathLike[str]) -> Results:
    """Load and validate the results file at `path` (the hand-off of a run)."""
    name = str(path)
    try:
        data = Path(path).read_bytes()
    except OSError as exc:
        raise StrapcalError(name, "", f"cannot read results: {exc.strerror or exc}") from exc
    return results_from_bytes(data, name)
