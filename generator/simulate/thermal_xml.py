"""`<temperature-dependence>` of a truth-file channel → `ThermalTruth` (SI).

Each coefficient element names the power of ΔT = T − T_ref it multiplies; its value
is in the unit of the quantity (bias: the channel's quantity; scale: ratio; axis
angles: angle) per K^power. A K-row term names its feature, which must contain T.
"""

from __future__ import annotations

from lxml import etree
from strapcal.errors import StrapcalError
from strapcal.service import xmlsafe
from strapcal.service.features import Feature, parse_feature
from strapcal.simulate.poly import T_INDEX
from strapcal.simulate.thermal import ThermalTruth

_COEFFICIENTS = (("bias", None), ("scale", "ratio"), ("alpha-x", "angle"), ("alpha-z", "angle"))


def _powers(elem: etree._Element, name: str, kind: str, path: str) -> tuple[float, ...]:
    """The coefficients of ΔT^1..ΔT^max (0 for a power not given), SI per K^k."""
    given: dict[int, float] = {}
    for c in xmlsafe.children(elem, name):
        k = int(c.get("power", "1"))
        if k in given:
            raise StrapcalError(path, xmlsafe.where(c), f"<{name}> power {k} given twice")
        given[k] = xmlsafe.quantity(c, kind, path)
    return tuple(given.get(k, 0.0) for k in range(1, max(given, default=0) + 1))


def load_thermal(
    elem: etree._Element | None, bias_kind: str, default_reference: float, path: str
) -> ThermalTruth | None:
    """The temperature dependence under `elem` (None when absent). `bias_kind` is the
    unit kind of the channel's bias; `default_reference` K where no reference is given."""
    if elem is None:
        return None
    reference = xmlsafe.opt_quantity(elem, "reference", "temperature", path, default_reference)
    assert reference is not None
    kinds = {name: kind or bias_kind for name, kind in _COEFFICIENTS}
    terms: list[tuple[Feature, float]] = []
    for t in xmlsafe.children(elem, "k-term"):
        try:
            feature = parse_feature(t.get("feature", ""))
        except ValueError as exc:
            raise StrapcalError(path, xmlsafe.where(t), str(exc)) from None
        if feature.exponents[T_INDEX] == 0:
            raise StrapcalError(
                path,
                xmlsafe.where(t),
                f"k-term {feature.name!r} has no T: a term without temperature is a "
                "physical parameter of the channel (bias, scale, axis, cross terms)",
            )
        if feature in {f for f, _ in terms}:
            raise StrapcalError(path, xmlsafe.where(t), f"k-term {feature.name!r} given twice")
        terms.append((feature, float(xmlsafe.text_of(t))))
    return ThermalTruth(
        reference=reference,
        bias=_powers(elem, "bias", kinds["bias"], path),
        scale=_powers(elem, "scale", kinds["scale"], path),
        alpha_x=_powers(elem, "alpha-x", kinds["alpha-x"], path),
        alpha_z=_powers(elem, "alpha-z", kinds["alpha-z"], path),
        k_terms=tuple(terms),
    )
