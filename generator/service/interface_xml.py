"""XML to `Interface`: sample rate, binary or text format with its fields, file layout."""

from __future__ import annotations

import re

from lxml import etree
from strapcal.errors import StrapcalError, printable
from strapcal.service import (
    BinaryFormat,
    BlockPattern,
    Device,
    Field,
    Interface,
    Layout,
    QualityLimits,
    ServiceFile,
    TextFormat,
    units,
)
from strapcal.service.xmlsafe import SI_MAX, SI_MIN, child, children, req_quantity, where

_FIELD_KIND = {"timestamp": "time", "table-angle": "angle", "temperature": "temperature-interval"}


def interface_from_xml(elem: etree._Element, device: Device, path: str) -> Interface:
    """The `Interface` of a validated <interface> element; sample rate Hz, fields SI."""
    rate = req_quantity(elem, "sample-rate", "frequency", path)
    if rate <= 0.0:
        raise StrapcalError(path, where(child(elem, "sample-rate")), "sample rate must be positive")
    binary, text = child(elem, "binary"), child(elem, "text")
    fmt_elem = binary if binary is not None else text
    fields = _fields(fmt_elem, device, path)
    q = child(elem, "quality")
    quality = (
        QualityLimits()
        if q is None
        else QualityLimits(
            max_bad_checksum_fraction=float(q.get("max-bad-checksum-fraction", "0.01")),
            max_counter_gaps=int(q.get("max-counter-gaps", "10")),
            max_nonfinite_fraction=float(q.get("max-nonfinite-fraction", "0")),
            min_samples_kept_fraction=float(q.get("min-samples-kept-fraction", "0.95")),
            max_malformed_fraction=float(q.get("max-malformed-fraction", "0")),
            sample_count_tolerance=float(q.get("sample-count-tolerance", "0.02")),
            max_saturated_fraction=float(q.get("max-saturated-fraction", "0")),
        )
    )
    return Interface(
        rate,
        _layout(child(elem, "layout"), path),
        binary=None if binary is None else _binary(binary, fields),
        text=None if text is None else _text_format(text, fields, path),
        quality=quality,
    )


def _binary(elem: etree._Element, fields: tuple[Field, ...]) -> BinaryFormat:
    return BinaryFormat(
        sync=bytes.fromhex(elem.get("sync", "")),
        byte_order=elem.get("byte-order", "little"),
        fields=fields,
        checksum=elem.get("checksum", "none"),
        checksum_from=int(elem.get("checksum-from", "0")),
        counter_modulo=int(elem.get("counter-modulo", "0")),
    )


# Characters a number is written with cannot separate numbers; a quote or a line end
# would be read as something else than a delimiter by the line splitter.
_NOT_DELIMITERS = set("0123456789+-.eE\"'\r\n")


def _text_format(elem: etree._Element, fields: tuple[Field, ...], path: str) -> TextFormat:
    delim = elem.get("delimiter", "whitespace")
    delimiter = {"whitespace": None, "tab": "\t"}.get(delim, delim)
    if delimiter is not None and (len(delimiter) != 1 or delimiter in _NOT_DELIMITERS):
        raise StrapcalError(
            path,
            where(elem) + " attribute delimiter",
            f"{printable(delim[:40])!r} is no delimiter: give one character that no number "
            'is written with (",", ";", "|"), "tab" or "whitespace"',
        )
    if delimiter is not None and delimiter == elem.get("decimal", "."):
        raise StrapcalError(
            path,
            where(elem) + " attribute delimiter",
            f"{delimiter!r} is also the decimal separator: the columns cannot be told apart",
        )
    return TextFormat(
        delimiter,
        fields,
        int(elem.get("header-lines", "0")),
        elem.get("comment"),
        elem.get("decimal", "."),
    )


def _field(elem: etree._Element, path: str) -> Field:
    role, unit, name = elem.get("role", "ignore"), elem.get("unit", "1"), elem.get("name", "")
    try:  # scale and offset are given in `unit`
        factor = units.factor(unit, _FIELD_KIND.get(role, "ratio"))
    except units.UnitError as exc:
        raise StrapcalError(path, where(elem), f"field {name!r} ({role}): {exc}") from None
    scale = float(elem.get("scale", "1")) * factor
    offset = float(elem.get("offset", "0")) * factor
    # raw · scale + offset must not overflow for any raw value (|raw| < 2^64): the same
    # magnitudes as every other quantity (xmlsafe.SI_MIN … SI_MAX); 1e308 made NumPy warn
    if not SI_MIN <= abs(scale) <= SI_MAX or not abs(offset) <= SI_MAX:
        raise StrapcalError(
            path,
            where(elem),
            f"field {name!r} ({role}): scale {elem.get('scale', '1')} and offset "
            f"{elem.get('offset', '0')} {unit} must be nonzero and within {SI_MIN:g} … "
            f"{SI_MAX:g} (offset at most {SI_MAX:g}) in SI",
        )
    if role == "temperature" and unit == "degC":
        offset += units.ZERO_CELSIUS
    return Field(
        name,
        elem.get("type", "float64"),
        role,
        elem.get("channel"),
        scale,
        offset,
    )


def _fields(fmt: etree._Element, device: Device, path: str) -> tuple[Field, ...]:
    elems = [e for e in fmt if isinstance(e.tag, str)]
    fields = tuple(_field(e, path) for e in elems)
    ids = {ch.id: ch for ch in device.channels}
    names: set[str] = set()
    readers: dict[str, etree._Element] = {}
    for f, e in zip(fields, elems):
        # a name is a column of the reader's structured array: empty or "_…" (its own
        # "_sync", "_checksum") made NumPy fail inside inspect
        if not f.name.strip() or f.name.startswith("_"):
            raise StrapcalError(
                path, where(e), f"field name {f.name!r}: give a name not empty, not starting '_'"
            )
        if f.name in names:
            raise StrapcalError(path, where(e), f"duplicate field name {f.name!r}")
        names.add(f.name)
        if f.channel is not None and f.channel not in ids:
            raise StrapcalError(
                path,
                where(e),
                f"field {f.name!r} names unknown channel "
                f"{f.channel!r} (channels: {', '.join(ids)})",
            )
        if f.role == "reading":
            if f.channel is None or f.channel in readers:
                raise StrapcalError(
                    path,
                    where(e),
                    f"reading field {f.name!r} needs a channel "
                    "attribute naming a channel no other field reads",
                )
            readers[f.channel] = e
    _check_channel_fields(fmt, fields, device, path)
    return fields


def _check_channel_fields(
    fmt: etree._Element, fields: tuple[Field, ...], device: Device, path: str
) -> None:
    read = {f.channel for f in fields if f.role == "reading"}
    ticks = {f.channel for f in fields if f.role == "time-ticks"}
    for ch in device.channels:
        if ch.id not in read:
            raise StrapcalError(path, where(fmt), f"channel {ch.id!r} has no reading field")
        if ch.reading == "tick-ratio" and not ({None, ch.id} & ticks):
            raise StrapcalError(
                path,
                where(fmt),
                f"channel {ch.id!r} reads tick ratios but no time-ticks field serves it",
            )


def _regex(elem: etree._Element | None, path: str, group: str | None) -> str | None:
    if elem is None:
        return None
    text = (elem.text or "").strip()
    try:
        rx = re.compile(text)
    except re.error as exc:
        raise StrapcalError(path, where(elem), f"bad regular expression {text!r}: {exc}") from None
    if group is not None and group not in rx.groupindex:
        raise StrapcalError(
            path, where(elem), f"regular expression {text!r} lacks the named group (?P<{group}>...)"
        )
    return text


def _layout(elem: etree._Element, path: str) -> Layout:
    fpp, sec, blk = (child(elem, n) for n in ("file-per-position", "sections", "blocks"))
    if fpp is not None:
        pattern = fpp.get("pattern", "")
        try:
            pattern.format(index=1, name="S01")
        except (KeyError, ValueError, IndexError) as exc:
            raise StrapcalError(path, where(fpp), f"bad file pattern {pattern!r}: {exc}") from None
        if "{index" not in pattern and "{name" not in pattern:
            raise StrapcalError(
                path,
                where(fpp),
                f"file pattern {pattern!r} lacks {{index}} "
                "or {name}: every position would read the same file",
            )
        return Layout("file-per-position", file_pattern=pattern)
    if sec is not None:
        marker = child(sec, "marker")
        ranges = tuple(
            (r.get("position", ""), int(r.get("first", "0")), int(r.get("count", "1")))
            for r in children(sec, "range")
        )
        return Layout(
            "sections",
            file=sec.get("file", ""),
            ranges=ranges,
            marker=_regex(marker, path, "position"),
            marker_template="" if marker is None else marker.get("template", ""),
        )
    if blk is None:
        raise StrapcalError(path, where(elem), "layout needs file-per-position, sections or blocks")
    template = child(blk, "template")
    blocks = BlockPattern(
        start=_regex(child(blk, "start"), path, "position") or "",
        data_start=_regex(child(blk, "data-start"), path, None),
        fields=tuple(
            (h.get("key", ""), _regex(h, path, "value") or "")
            for h in children(blk, "header-field")
        ),
        template=()
        if template is None
        else tuple(line.text or "" for line in children(template, "line")),
    )
    return Layout("blocks", file=blk.get("file", ""), blocks=blocks)


def check_ranges(elem: etree._Element, service: ServiceFile, path: str) -> None:
    """Refuse a <sections> range that names a position the plan does not have."""
    names = {p.name for p in service.plan.positions}
    for name, _, _ in service.interface.layout.ranges:
        if name not in names:
            raise StrapcalError(path, where(elem), f"layout range names unknown position {name!r}")
