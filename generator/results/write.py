"""Write a `Results` to its XML file, deterministically and atomically.

The mapping from dataclass to XML is mechanical and lives here (the reader
imports it): a scalar field is an attribute, anything else a child element, in
field order, snake_case names in kebab-case. Floats are written with repr(), so
they read back bit-exact. The tree is validated against `schema/results.xsd`
before a byte is written, and the file is replaced atomically.
"""

from __future__ import annotations

import dataclasses
import functools
import hashlib
import importlib.resources
import os
import re
import types
import typing
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import numpy as np
from lxml import etree
from strapcal.atomic import write_bytes
from strapcal.errors import StrapcalError
from strapcal.results import Results
from strapcal.service.xmlsafe import passes_fast

if typing.TYPE_CHECKING:  # loaded only to explain a violation
    import xmlschema
from strapcal.results.seal import apply_seal

NS = "urn:strapcal:results:1"
_Q = f"{{{NS}}}"
ROOT = "results"

# Field kinds: how a field maps to XML.
ATTR = "attr"  # str, int, float, bool, Literal: an attribute
NODE = "node"  # a dataclass: a child element
NODES = "nodes"  # tuple of dataclasses: wrapper element, one element per record
FLOATS = "floats"  # tuple of floats: element with a whitespace-separated list
STRS = "strs"  # tuple of str: wrapper element of <item> elements
MATRIX = "matrix"  # tuple of tuples of floats: wrapper of <row> lists


@dataclass(frozen=True)
class FieldSpec:
    """How one dataclass field maps to XML. `type` is the scalar type, the Literal,
    or the record dataclass; `length` the fixed length of a vector, if any."""

    name: str
    xml: str
    kind: str
    type: Any
    optional: bool
    length: int | None = None
    has_default: bool = False


def kebab(name: str) -> str:
    """XML name of a field ("psi_i" -> "psi-i")."""
    return name.replace("_", "-")


@functools.cache
def record_tag(cls: type) -> str:
    """XML element name of a record in a tuple ("ChannelFit" -> "channel-fit")."""
    return re.sub(r"(?<!^)(?=[A-Z])", "-", cls.__name__).lower()


def _strip_optional(hint: Any) -> tuple[Any, bool]:
    if typing.get_origin(hint) in (typing.Union, types.UnionType):
        args = [a for a in typing.get_args(hint) if a is not type(None)]
        if len(args) == 1 and len(typing.get_args(hint)) == 2:
            return args[0], True
    return hint, False


def _classify(hint: Any) -> tuple[str, Any, int | None]:
    """(kind, type, fixed length) of a non-optional type hint."""
    if hint in (str, int, float, bool) or typing.get_origin(hint) is Literal:
        return ATTR, hint, None
    if dataclasses.is_dataclass(hint):
        return NODE, hint, None
    if typing.get_origin(hint) is tuple:
        args = typing.get_args(hint)
        length = None if len(args) == 2 and args[1] is Ellipsis else len(args)
        item = args[0]
        if item is float:
            return FLOATS, float, length
        if item is str and length is None:
            return STRS, str, None
        if dataclasses.is_dataclass(item) and length is None:
            return NODES, item, None
        if typing.get_origin(item) is tuple and typing.get_args(item) == (float, Ellipsis):
            return MATRIX, float, None
    raise TypeError(f"no XML mapping for type {hint!r}")


@functools.cache
def field_specs(cls: type) -> tuple[FieldSpec, ...]:
    """The XML mapping of every field of dataclass `cls`, in field order."""
    hints = typing.get_type_hints(cls)
    specs = []
    for f in dataclasses.fields(cls):
        hint, optional = _strip_optional(hints[f.name])
        kind, typ, length = _classify(hint)
        has_default = (
            f.default is not dataclasses.MISSING or f.default_factory is not dataclasses.MISSING
        )
        specs.append(FieldSpec(f.name, kebab(f.name), kind, typ, optional, length, has_default))
    return tuple(specs)


@functools.cache
def results_schema() -> xmlschema.XMLSchema10:
    """The results XSD (package data `strapcal.schema/results.xsd`)."""
    import xmlschema

    text = importlib.resources.files("strapcal.schema").joinpath("results.xsd").read_text("utf-8")
    return xmlschema.XMLSchema10(text)


def first_schema_error(root: etree._Element) -> Any:
    """The first violation of results.xsd in `root` (xmlschema's error), or None;
    libxml2 checks first, so a valid tree never waits on xmlschema."""
    if passes_fast(root, "results.xsd"):
        return None
    return next(iter(results_schema().iter_errors(root)), None)


# ---------------------------------------------------------------- dataclass -> tree
_SPECIAL = {"nan": "NaN", "inf": "INF", "-inf": "-INF"}  # repr → xs:double


def format_float(x: Any) -> str:
    """xs:double text of `x` that reads back bit-exact (repr; INF, -INF, NaN)."""
    text = repr(float(x))  # one call per value: a results file holds ~30 000
    return _SPECIAL.get(text, text)


def _is_number(x: Any) -> bool:
    return isinstance(x, (int, float, np.integer, np.floating)) and not isinstance(
        x, (bool, np.bool_)
    )


def _format_scalar(value: Any, spec: FieldSpec, where: str) -> str:
    typ = spec.type
    if typ is float and isinstance(value, float):  # the common case (np.float64 is a float)
        text = float.__repr__(value)
        return _SPECIAL.get(text, text)
    if typ is bool and isinstance(value, (bool, np.bool_)):
        return "true" if value else "false"
    if (
        typ is int
        and isinstance(value, (int, np.integer))
        and not isinstance(value, (bool, np.bool_))
    ):
        return str(int(value))
    if typ is float and _is_number(value):
        return format_float(value)
    if typ is str and isinstance(value, str):
        return value
    if typing.get_origin(typ) is Literal and value in typing.get_args(typ):
        return str(value)
    raise TypeError(f"{where}: {spec.name} = {value!r} is not a {typ!r}")


def _float_list(values: Any, spec: FieldSpec, where: str) -> str:
    items = tuple(values)
    try:  # every item a float (np.float64 is one): repr each, in C (~30 000 a file)
        text = " ".join(map(float.__repr__, items))
    except TypeError:  # an int, another NumPy type, or not a number: checked below
        pass
    else:
        if spec.length is not None and len(items) != spec.length:
            raise TypeError(f"{where}: {spec.name} has {len(items)} values, not {spec.length}")
        # repr writes no "n" but in nan and inf: the rare list that holds one is mapped.
        return " ".join(_SPECIAL.get(t, t) for t in text.split(" ")) if "n" in text else text
    if not all(_is_number(v) for v in items):
        raise TypeError(f"{where}: {spec.name} holds a value that is not a float")
    if spec.length is not None and len(items) != spec.length:
        raise TypeError(f"{where}: {spec.name} has {len(items)} values, not {spec.length}")
    return " ".join(map(format_float, items))


def _add_child(parent: etree._Element, spec: FieldSpec, value: Any, where: str) -> None:
    child = etree.SubElement(parent, _Q + spec.xml)
    here = f"{where}/{spec.xml}"
    if spec.kind == NODE:
        _fill(child, value, here)
    elif spec.kind == NODES:
        for k, record in enumerate(value, 1):
            if not isinstance(record, spec.type):
                raise TypeError(f"{here}: item {k} is not a {spec.type.__name__}")
            tag = record_tag(spec.type)
            _fill(etree.SubElement(child, _Q + tag), record, f"{here}/{tag}[{k}]")
    elif spec.kind == FLOATS:
        child.text = _float_list(value, spec, here)
    elif spec.kind == STRS:
        for k, text in enumerate(value, 1):
            if not isinstance(text, str):
                raise TypeError(f"{here}: item {k} = {text!r} is not a str")
            etree.SubElement(child, _Q + "item").text = text
    else:  # MATRIX
        for row in value:
            etree.SubElement(child, _Q + "row").text = _float_list(row, spec, here)


def _fill(el: etree._Element, obj: Any, where: str) -> None:
    """Set the attributes and children of `el` from dataclass instance `obj`."""
    cls: type = type(obj)
    for spec in field_specs(cls):
        value = getattr(obj, spec.name)
        if value is None:
            if not spec.optional:
                raise TypeError(f"{where}: {spec.name} is None but not optional")
        elif spec.kind == ATTR:
            el.set(spec.xml, _format_scalar(value, spec, where))
        else:
            _add_child(el, spec, value, where)


def results_to_tree(results: Results, path: str = "") -> etree._Element:
    """The results as an lxml element tree, validated against the XSD.

    Raises StrapcalError(path, element path, reason) when a field has the wrong
    type or the tree breaks the schema (e.g. a vector of the wrong length).
    """
    root = etree.Element(_Q + ROOT, nsmap={None: NS})
    try:
        _fill(root, results, ROOT)
    except (TypeError, ValueError) as exc:  # ValueError: lxml refuses non-XML characters
        raise StrapcalError(path, "", f"cannot write results: {exc}") from exc
    error = first_schema_error(root)
    if error is not None:
        raise StrapcalError(path, error.path or "", f"results break the schema: {error.reason}")
    return root


def results_to_bytes(results: Results, path: str = "") -> bytes:
    """The exact bytes `write_results` writes (UTF-8 XML, pretty-printed), sealed
    last (`strapcal.results.seal`)."""
    root = results_to_tree(results, path)
    apply_seal(root)
    return etree.tostring(root, xml_declaration=True, encoding="UTF-8", pretty_print=True)


# ---------------------------------------------------------------- file
def write_results(results: Results, path: str | os.PathLike[str]) -> str:
    """Write `results` to `path` atomically; return the SHA-256 (hex) of the bytes.

    The same Results give the same bytes. On any error the old file stays.
    """
    target = Path(path)
    data = results_to_bytes(results, str(target))
    try:
        write_bytes(target, data)
    except OSError as exc:
        raise StrapcalError(
            str(target), "", f"cannot write results: {exc.strerror or exc}"
        ) from exc
    return hashlib.sha256(data).hexdigest()
