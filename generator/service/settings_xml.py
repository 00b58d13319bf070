"""XML to `ModelSettings` and `ProtocolSettings`: channel models, fit and protocol options."""

from __future__ import annotations

from lxml import etree
from strapcal.errors import StrapcalError
from strapcal.service import ChannelModel, Device, ModelSettings, ProtocolSettings
from strapcal.service.features import parse_feature
from strapcal.service.xmlsafe import child, children, opt_quantity, text_of, where


def model_from_xml(elem: etree._Element, device: Device, path: str) -> ModelSettings:
    """The `ModelSettings` of a validated <model> element; averaging time s."""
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
        drop = tuple(cm.get("drop", "").split())
        for t in drop:
            try:
                parse_feature(t)
            except ValueError as exc:
                raise StrapcalError(path, where(cm), f"drop: {exc}") from None
        degree = cm.get("degree", "1")
        for cid in cm.get("channels", "").split():
            if cid not in ids:
                raise StrapcalError(path, where(cm), f"channel-model names unknown channel {cid!r}")
            if cid in given:
                raise StrapcalError(path, where(cm), f"channel {cid!r} has two channel-models")
            own = {"accelerometer": "a_", "gyro": "w_", "temperature": "T"}
            kind = next(ch.kind for ch in device.channels if ch.id == cid)
            kept = [t for t in drop if t.startswith(own[kind]) and parse_feature(t).degree == 1]
            if kept:
                raise StrapcalError(
                    path,
                    where(cm),
                    f"drop names {' '.join(kept)}, the own input of {kind} channel {cid}: "
                    "its sensitivity cannot be left out",
                )
            given[cid] = ChannelModel(
                cid,
                None if degree == "auto" else int(degree),
                int(cm.get("max-degree", "3")),
                tuple(cm.get("nonlinear", "").split()),
                terms,
                drop,
            )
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


def protocol_from_xml(elem: etree._Element | None) -> ProtocolSettings:
    """The `ProtocolSettings` of the <protocol> element, defaults if it is absent."""
    if elem is None:
        return ProtocolSettings()
    return ProtocolSettings(
        elem.get("language", "en"),
        text_of(child(elem, "operator")),
        text_of(child(elem, "organisation")),
        tuple((a.get("role", ""), text_of(a)) for a in children(elem, "approver")),
    )
