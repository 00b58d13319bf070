"""The DCC's human-readable text, in every language the DCC declares.

The rule for the languages (`used_languages`): a DCC declares every language strapcal
writes (`strapcal.render.i18n.LANGUAGES`), its certificate's (the protocol's,
`mandatoryLangCodeISO639_1`) first, so a reader of either language finds every text in
it whatever the device. Every translatable text then carries one
`dcc:content lang="…"` per declared language, in that order, in the protocol's own words
(`strapcal.render.i18n`). A string from the service file or the data (a name, an
address, a serial, a role) has no translation: it is written once, as given, without
`lang`.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

from lxml import etree
from strapcal.render import i18n
from strapcal.render.dcc.element import el
from strapcal.render.dcc.length_groups import languages
from strapcal.results import Results
from strapcal.results.write import format_float

# a text in one language: (lang) -> str
Phrase = Callable[[str], str]


def used_languages(r: Results) -> tuple[str, ...]:
    """The languages `r`'s DCC declares: the protocol's language, then the other."""
    return languages(r.header.protocol.language)


def say(parent: etree._Element, tag: str, langs: Sequence[str], phrase: Phrase) -> etree._Element:
    """A dcc:textType / richContentType `tag` holding `phrase` in each of `langs`."""
    e = el(parent, tag)
    for lang in langs:
        el(e, "content", phrase(lang)).set("lang", lang)
    return e


def given(parent: etree._Element, tag: str, text: str) -> etree._Element:
    """A dcc:textType `tag` holding a string as given (no translation, no `lang`)."""
    e = el(parent, tag)
    el(e, "content", text)
    return e


def word(key: str, **fields: object) -> Phrase:
    """The i18n word `key` as a phrase, its `{field}`s filled (a field `unit` holding a
    results-file SI unit is written in the phrase's language: `unit_text`; a float as the
    results file writes it, with the language's decimal sign: `number_text`)."""

    def fill(k: str, v: object, lang: str) -> object:
        if k == "unit":
            return unit_text(str(v), lang)
        return number_text(v, lang) if isinstance(v, float) else v

    def phrase(lang: str) -> str:
        text = i18n.word(key, lang)
        if not fields:
            return text
        given = {k: fill(k, v, lang) for k, v in fields.items()}
        return text.format(**given).rstrip()  # a dimensionless unit leaves a space

    return phrase


def number_text(x: float, lang: str) -> str:
    """`x` in a text of `lang`: the results file's digits (`format_float`, read back
    bit-exact), a decimal comma in Russian as the protocol prints it (GOST 8.417)."""
    text = format_float(x)
    return text.replace(".", ",") if lang == "ru" else text


def unit_text(unit: str, lang: str) -> str:
    """A results-file SI unit as a text in `lang` writes it ("m/s^2" → "м/с²"; nothing for a
    dimensionless one; as given where i18n has no `dcc-unit:` word for it)."""
    if unit in ("", "1", "relative"):
        return ""
    return known(f"dcc-unit:{unit}", lang)


def known(key: str, lang: str) -> str:
    """The i18n word `key` in `lang`, or `key` itself where the table has none (a kind or
    name the protocol does not translate either)."""
    try:
        return i18n.word(key, lang)
    except KeyError:
        return key
