"""Load a service file: safe parse, XSD validation, conversion to SI dataclasses.

XML stops here. `load_service_file` returns a `ServiceFile`; every user error is
a StrapcalError naming the file, the line, the element path and the reason.
"""

from __future__ import annotations

import hashlib
import math
import re

from lxml import etree
from strapcal.errors import StrapcalError
from strapcal.service import (
    AxisRotation,
    BinaryFormat,
    BlockPattern,
    Channel,
    ChannelModel,
    Device,
    Field,
    Interface,
    Layout,
    ModelSettings,
    ProtocolSettings,
    QualityLimits,
    ServiceFile,
    Stand,
    StandAccuracy,
    TextFormat,
    Tolerance,
    units,
)
from strapcal.service.expand import check_angle, check_plan, expand_plan
from strapcal.service.features import parse_feature
from strapcal.service.xmlsafe import (
    child,
    children,
    opt_quantity,
    parse_bytes,
    quantity,
    quantity_list,
    read_bytes,
    req_quantity,
    validate,
    where,
)

XSD = "servicefile.xsd"
_PHYSICAL = {
    "accelerometer": "acceleration",
    "gyro": "angular-rate",
    "temperature": "temperature-interval",
}
_NOISE = {
    "accelerometer": "acceleration-noise-density",
    "gyro": "rate-noise-density",
    "temperature": "temperature-noise-density",
}
_TOLERANCE_KIND = {
    "beta": "ratio",
    "alpha_x": "angle",
    "alpha_z": "angle",
    "tau": "g-sensitivity",
    "rho": "g-sensitivity",
    "epsilon": "g-sensitivity",
}
_FIELD_KIND = {"timestamp": "time", "table-angle": "angle", "temperature": "temperature-interval"}
_SINGULAR = 1e-9  # rad: α_Z this close to 0 or 180° leaves α_X undefined


def load_service_file(path: str) -> ServiceFile:
    """Load and validate the service file at `path`; all values in SI."""
    path = str(path)
    data = read_bytes(path)
    tree = parse_bytes(data, path)
    validate(tree, XSD, path)
    root = tree.getroot()
    device = _device(child(root, "device"), path)
    interface = _interface(child(root, "interface"), device, path)
    stand = _stand(child(root, "stand"), path)
    plan = expand_plan(child(root, "plan"), stand, path)
    model = _model(child(root, "model"), device, path)
    service = ServiceFile(
        path,
        hashlib.sha256(data).hexdigest(),
        device,
        interface,
        stand,
        plan,
        model,
        _protocol(child(root, "protocol")),
    )
    _check_ranges(child(root, "interface"), service, path)
    check_plan(service, child(root, "plan"), path)
    return service


def _text(elem: etree._Element | None) -> str:
    return "" if elem is None else " ".join((elem.text or "").split())


# ---------------------------------------------------------------- device


def _device(elem: etree._Element, path: str) -> Device:
    channels: list[Channel] = []
    seen: dict[str, int] = {}
    for ch_elem in children(elem, "channel"):
        ch = _channel(ch_elem, path)
        if ch.id in seen:
            raise StrapcalError(
                path,
                where(ch_elem),
                f"duplicate channel id {ch.id!r} (first at line {seen[ch.id]})",
            )
        seen[ch.id] = ch.line
        channels.append(ch)
    return Device(
        elem.get("id", ""),
        elem.get("type", ""),
        elem.get("model", ""),
        elem.get("serial", ""),
        tuple(channels),
        _text(child(elem, "description")),
    )


def _axis_angles(elem: etree._Element, kind: str, path: str) -> tuple[float, float]:
    ax, az = child(elem, "alpha-x"), child(elem, "alpha-z")
    if kind == "temperature":
        return 0.0, 0.0
    if ax is None or az is None:
        raise StrapcalError(path, where(elem), f"a {kind} channel needs <alpha-x> and <alpha-z>")
    alpha_x = check_angle(quantity(ax, "angle", path), ax, path)
    alpha_z = check_angle(quantity(az, "angle", path), az, path)
    if abs(math.sin(alpha_z)) < _SINGULAR:
        raise StrapcalError(
            path,
            where(az),
            (
                f"alpha_z = {math.degrees(alpha_z):g} deg is the singularity of the axis "
                "parameterisation e = [cos aZ, -sin aZ cos aX, sin aZ sin aX] (eq. 7): alpha_x "
                "is undefined there. Rotate the body frame so that no sensitive axis lies "
                "along body x"
            ),
        )
    return alpha_x, alpha_z


def _channel(elem: etree._Element, path: str) -> Channel:
    kind = elem.get("kind", "")
    alpha_x, alpha_z = _axis_angles(elem, kind, path)
    scale = req_quantity(elem, "scale", _PHYSICAL[kind], path)
    if scale == 0.0:
        raise StrapcalError(path, where(child(elem, "scale")), "scale must be nonzero")
    bias_kind = "temperature" if kind == "temperature" else _PHYSICAL[kind]
    return Channel(
        id=elem.get("id", ""),
        kind=kind,
        alpha_x=alpha_x,
        alpha_z=alpha_z,  # type: ignore[arg-type]
        scale=scale,
        reading=elem.get("reading", "lsb"),  # type: ignore[arg-type]
        noise_density=req_quantity(elem, "noise-density", _NOISE[kind], path),
        bias_instability=opt_quantity(elem, "bias-instability", _PHYSICAL[kind], path, 0.0) or 0.0,
        tolerances=tuple(_tolerance(t, kind, path) for t in children(elem, "tolerance")),
        description=_text(child(elem, "description")),
        line=elem.sourceline,
        bias=opt_quantity(elem, "bias", bias_kind, path, 0.0) or 0.0,
    )


def _tolerance(elem: etree._Element, kind: str, path: str) -> Tolerance:
    parameter = elem.get("parameter", "")
    if parameter in ("tau", "rho", "epsilon") and kind != "gyro":
        raise StrapcalError(
            path,
            where(elem),
            f"tolerance on {parameter} applies to gyro channels only, not to a {kind} channel",
        )
    limit = quantity(elem, _TOLERANCE_KIND.get(parameter, _PHYSICAL[kind]), path)
    if limit <= 0.0:
        raise StrapcalError(path, where(elem), f"tolerance on {parameter} must be positive")
    return Tolerance(parameter, limit)


# ---------------------------------------------------------------- interface


def _interface(elem: etree._Element, device: Device, path: str) -> Interface:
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
        )
    )
    return Interface(
        rate,
        _layout(child(elem, "layout"), path),
        binary=None if binary is None else _binary(binary, fields),
        text=None if text is None else _text_format(text, fields),
        quality=quality,
    )


def _binary(elem: etree._Element, fields: tuple[Field, ...]) -> BinaryFormat:
    return BinaryFormat(
        sync=bytes.fromhex(elem.get("sync", "")),
        byte_order=elem.get("byte-order", "little"),  # type: ignore[arg-type]
        fields=fields,
        checksum=elem.get("checksum", "none"),  # type: ignore[arg-type]
        checksum_from=int(elem.get("checksum-from", "0")),
        counter_modulo=int(elem.get("counter-modulo", "0")),
    )


def _text_format(elem: etree._Element, fields: tuple[Field, ...]) -> TextFormat:
    delim = elem.get("delimiter", "whitespace")
    delimiter = {"whitespace": None, "tab": "\t"}.get(delim, delim)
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
    if role == "temperature" and unit == "degC":
        offset += units.ZERO_CELSIUS
    return Field(
        name,
        elem.get("type", "float64"),
        role,  # type: ignore[arg-type]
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
        else tuple(l.text or "" for l in children(template, "line")),
    )
    return Layout("blocks", file=blk.get("file", ""), blocks=blocks)


def _check_ranges(elem: etree._Element, service: ServiceFile, path: str) -> None:
    names = {p.name for p in service.plan.positions}
    for name, _, _ in service.interface.layout.ranges:
        if name not in names:
            raise StrapcalError(path, where(elem), f"layout range names unknown position {name!r}")


# ---------------------------------------------------------------- stand


def _stand(elem: etree._Element, path: str) -> Stand:
    lat_elem = child(elem, "latitude")
    latitude = quantity(lat_elem, "angle", path)
    if abs(latitude) > math.pi / 2 * (1 + 1e-12):
        raise StrapcalError(path, where(lat_elem), "latitude must lie within +-90 deg")
    g = req_quantity(elem, "g", "acceleration", path)
    if g <= 0.0:
        raise StrapcalError(path, where(child(elem, "g")), "g must be positive")
    arm = child(elem, "lever-arm")
    lever = (0.0, 0.0, 0.0) if arm is None else quantity_list(arm, "length", path)
    if len(lever) != 3:
        raise StrapcalError(path, where(arm), "lever-arm needs exactly three lengths x y z")
    kin = child(elem, "kinematics")
    return Stand(
        elem.get("name", ""),
        latitude,
        g,
        req_quantity(elem, "earth-rate", "angular-rate", path),
        lever,  # type: ignore[arg-type]
        *_kinematics(kin, path),
        accuracy=_accuracy(child(elem, "accuracy"), path),
    )


def _kinematics(kin: etree._Element | None, path: str) -> tuple:
    if kin is None:
        return Stand.__dataclass_fields__["sequence"].default, "gravity"
    seq = tuple(
        AxisRotation(
            "xyz".index(r.get("axis", "x")) + 1,
            r.get("angle", "I"),  # type: ignore[arg-type]
            -1 if r.get("sign", "+") == "-" else 1,
        )
        for r in children(kin, "rotation")
    )
    if sorted(r.angle for r in seq) != ["I", "M", "O"]:
        raise StrapcalError(path, where(kin), "kinematics must use each table angle I, M, O once")
    return seq, kin.get("gravity-convention", "gravity")


def _accuracy(elem: etree._Element | None, path: str) -> StandAccuracy:
    if elem is None:
        return StandAccuracy()
    kinds = {
        "g": "acceleration",
        "earth-rate": "angular-rate",
        "rate": "ratio",
        "latitude": "angle",
        "psi-i": "angle",
        "psi-m": "angle",
        "psi-o": "angle",
        "chi": "ratio",
    }
    values = {
        name.replace("-", "_"): opt_quantity(elem, name, kind, path, 0.0) or 0.0
        for name, kind in kinds.items()
    }
    for name, value in values.items():
        if value < 0.0:
            raise StrapcalError(path, where(elem), f"accuracy {name} must not be negative")
    return StandAccuracy(**values)


# ---------------------------------------------------------------- model, protocol


def _model(elem: etree._Element, device: Device, path: str) -> ModelSettings:
    ids = [ch.id for ch in device.channels]
    given: dict[str, ChannelModel] = {}
    for cm in children(elem, "channel-model"):
        terms_elem = child(cm, "terms")
        terms = None if terms_elem is None else tuple((terms_elem.text or "").split())
        for t in terms or ():
            try:
                parse_feature(t)
            except ValueError as exc:
                raise StrapcalError(path, where(terms_elem), str(exc)) from None
        degree = cm.get("degree", "1")
        for cid in cm.get("channels", "").split():
            if cid not in ids:
                raise StrapcalError(path, where(cm), f"channel-model names unknown channel {cid!r}")
            if cid in given:
                raise StrapcalError(path, where(cm), f"channel {cid!r} has two channel-models")
            given[cid] = ChannelModel(
                cid,
                None if degree == "auto" else int(degree),
                int(cm.get("max-degree", "3")),
                tuple(cm.get("nonlinear", "").split()),
                terms,
            )  # type: ignore[arg-type]
    averaging = opt_quantity(elem, "averaging-time", "time", path, 50.0) or 0.0
    if averaging <= 0.0:
        raise StrapcalError(path, where(elem), "averaging-time must be positive")
    return ModelSettings(
        tuple(given.get(cid, ChannelModel(cid, degree=1)) for cid in ids),
        averaging,
        int(elem.get("gauss-newton-steps", "3")),
        float(elem.get("residual-flag-sigma", "5")),
        int(elem.get("cv-folds", "0")),
    )


def _protocol(elem: etree._Element | None) -> ProtocolSettings:
    if elem is None:
        return ProtocolSettings()
    return ProtocolSettings(
        elem.get("language", "en"),
        _text(child(elem, "operator")),  # type: ignore[arg-type]
        _text(child(elem, "organisation")),
        tuple((a.get("role", ""), _text(a)) for a in children(elem, "approver")),
    )
