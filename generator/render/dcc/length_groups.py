r"""The DCC's record of a channel's bias length groups (results: channel-fit/bias-length-groups).

Where no correlation time is stated and the plan's positions differ in length, each
group of positions of similar length carries its own mean-offset variance
(strapcal.analysis.bias_length). The DCC states them beside the channel's results as
measurement metadata: one dcc:list per group of dcc:quantity elements (the lengths in
s, the number of positions, the σ used and the data's σ in the channel's reading unit —
an si:hybrid of D-SI \one and "LSB" for an LSB count, \one alone for a tick ratio — and
ν). Every value is the results file's float written the same way (bit-exact). The text
is given in English and Russian (dcc:content lang), the DCC's own language first.
A channel without groups gets nothing, so its bytes stay as before.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from lxml import etree
from strapcal.render import i18n
from strapcal.render.dcc.element import el
from strapcal.render.dcc.units import d_si_unit
from strapcal.results import BiasLengthGroup, ChannelFit
from strapcal.results.write import format_float

# the words are i18n's: "dcc-group…" (render.i18n_dcc) and the protocol's title and note
# The non-SI unit an LSB reading is counted in, beside D-SI's \one (si:hybrid); a tick
# ratio is a plain ratio, \one alone
_READING_UNIT = {"lsb": "LSB"}


def languages(lang: str) -> tuple[str, ...]:
    """The languages of the groups' text: the DCC's `lang` first, then the other."""
    return (lang,) + tuple(x for x in i18n.LANGUAGES if x != lang)


def _texts(parent: etree._Element, tag: str, pairs: Sequence[tuple[str, str]]) -> etree._Element:
    """A dcc:textType / richContentType `tag` with one dcc:content per (lang, text)."""
    e = el(parent, tag)
    for lang, text in pairs:
        el(e, "content", text).set("lang", lang)
    return e


def _named(key: str, langs: Sequence[str], **fields: object) -> list[tuple[str, str]]:
    name = "dcc-group" if key == "group" else f"dcc-group-{key}"
    return [(x, i18n.word(name, x).format(**fields)) for x in langs]


def _protocol(key: str, langs: Sequence[str]) -> list[tuple[str, str]]:
    return [(x, i18n.word(key, x)) for x in langs]


def _real(parent: etree._Element, value: str, unit: str) -> None:
    real = el(parent, "si:real")
    el(real, "si:value", value)
    el(real, "si:unit", unit)


def _quantity(lst: etree._Element, key: str, langs: Sequence[str]) -> etree._Element:
    q = el(lst, "quantity")
    _texts(q, "name", _named(key, langs))
    return q


def _group(
    data: etree._Element,
    fit: ChannelFit,
    g: BiasLengthGroup,
    j: int,
    n: int,
    where: str,
    langs: Sequence[str],
) -> None:
    """One group as a dcc:list: lengths (s), positions, σ used, σ data, ν."""
    lst = el(data, "list")
    _texts(lst, "name", _named("group", langs, j=j + 1, n=n))
    second, one = d_si_unit("s", where), d_si_unit("1", where)
    for key, length in (("shortest", g.shortest), ("longest", g.longest)):
        _real(_quantity(lst, key, langs), format_float(length), second)
    _real(_quantity(lst, "positions", langs), str(g.positions), one)
    counted = _READING_UNIT.get(fit.reading)
    for key, sigma in (("sigma", g.sigma), ("sigma-data", g.sigma_data)):
        q = _quantity(lst, key, langs)
        if counted is None:
            _real(q, format_float(sigma), one)
            continue
        # an LSB count is dimensionless: D-SI \one, and the count's own unit
        hybrid = el(q, "si:hybrid")
        for unit in (one, counted):
            _real(hybrid, format_float(sigma), unit)
    q = _quantity(lst, "dof", langs)
    if math.isinf(g.dof):  # D-SI has no infinity: say it in words
        _texts(q, "noQuantity", _named("dof-inf", langs))
    else:
        _real(q, format_float(g.dof), one)


def length_groups_metadata(mr: etree._Element, fit: ChannelFit, i: int, lang: str) -> None:
    """Append to the measurementResult `mr` of fit `i` its bias length groups as
    dcc:measurementMetaData (nothing where the fit has none). `lang`: the DCC's."""
    groups = fit.bias_length_groups or ()
    if not groups:
        return
    langs = languages(lang)
    md = el(el(mr, "measurementMetaData"), "metaData")
    _texts(md, "name", _protocol("bias-length-groups", langs))
    _texts(md, "description", _protocol("bias-length-groups-note", langs))
    data = el(md, "data")
    for j, g in enumerate(groups):
        _group(data, fit, g, j, len(groups), f"fits[{i}].bias_length_groups[{j}]", langs)
