"""XML to `ModelSettings` and `ProtocolSettings`: channel models, fit and protocol options."""

from __future__ import annotations

import math

from lxml import etree
from strapcal.errors import StrapcalError
from strapcal.service import ChannelModel, Device, ModelSettings, ProtocolSettings
from strapcal.service.features import feature_set, parse_feature
from strapcal.service.fixed_terms import coefficient_si
from strapcal.service.xmlsafe import child, children, opt_quantity, text_of, where


def model_from_xml(elem: etree._Element, device: Device, path: str) -> ModelSettings:
    """The `ModelSettings` of a validated <model> element; averaging time s."""
    ids = [ch.id for ch in device.channels]
    given: dict[str, ChannelModel] = {}
    lines: dict[str, str] = {}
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
        fixed = _fixed_terms(cm, drop, path)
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
                fixed,
            )
            lines[cid] = where(cm)
    _check_held(given, lines, device, path)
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


def _fixed_terms(cm: etree._Element, drop: tuple[str, ...], path: str):
    """The <fix> children of a <channel-model>: (feature name, K-row coefficient in
    reading units per SI feature unit), refused with file and line when a term is
    malformed, dropped too, fixed twice, or its value is 0, not finite or in a unit
    that is not the coefficient's (strapcal.service.fixed_terms)."""
    out: dict[str, float] = {}
    gone = {parse_feature(t) for t in drop}
    for fx in children(cm, "fix"):
        term = fx.get("term", "")
        try:
            feature = parse_feature(term)
            value = float(fx.get("value", "nan"))
            if not math.isfinite(value):
                raise ValueError(f"value {fx.get('value')!r} of term {term} is not finite")
            if value == 0.0:
                raise ValueError(f"term {term} is fixed at 0: leave it out with drop instead")
            si = coefficient_si(term, value, fx.get("unit", ""))
        except ValueError as exc:
            raise StrapcalError(path, where(fx), f"fix: {exc}") from None
        if feature in gone:
            raise StrapcalError(path, where(fx), f"term {term} is both fixed and dropped")
        if feature.name in out:
            raise StrapcalError(path, where(fx), f"term {term} is fixed twice")
        out[feature.name] = si
    return tuple(out.items())


def _check_held(
    given: dict[str, ChannelModel], lines: dict[str, str], device: Device, path: str
) -> None:
    """Refuse a fixed term the channel's model does not hold (at its largest degree,
    with T where the run has temperature: `strapcal.fit.channels.uses_temperature`)."""
    temperature = any(ch.kind == "temperature" for ch in device.channels) or any(
        "T" in cm.nonlinear or any("T" in t for t in (cm.terms or ())) for cm in given.values()
    )
    for cid, cm in given.items():
        top = cm.degree if cm.degree is not None else cm.max_degree
        held = {f.name for f in feature_set(top, cm.nonlinear, cm.terms, temperature)}
        for name, _ in cm.fixed:
            if name not in held:
                raise StrapcalError(
                    path,
                    lines[cid],
                    f"term {name} is fixed but the model of channel {cid} does not hold it "
                    f"(degree {top}, nonlinear {' '.join(cm.nonlinear) or 'none'}); "
                    "add it with terms, nonlinear or degree",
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
