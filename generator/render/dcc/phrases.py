"""The DCC's composed phrases: texts built of the protocol's words and a field of the
results, each a function of the language (strapcal.render.dcc.text.Phrase)."""

from __future__ import annotations

from strapcal.render.dcc.text import Phrase, known
from strapcal.render.i18n import word
from strapcal.render.symbols import BY_KEY, reference


def capital(text: str) -> str:
    """`text` with its first letter upper case (a name composed of lower-case words)."""
    return text[:1].upper() + text[1:]


def lower(text: str) -> str:
    """`text` with its first letter lower case (a heading's word inside a sentence)."""
    return text[:1].lower() + text[1:]


def deviation(defect: str) -> Phrase:
    """An accepted defect of the data: the protocol's heading, the defect as recorded (the
    run's English text, which a Russian statement says)."""

    def say(x: str) -> str:
        verbatim = word("defects-verbatim-short", x)
        return f"{word('accepted-defects', x)}{f' ({verbatim})' if verbatim else ''}: {defect}"

    return say


def channel(name: str, kind: str) -> Phrase:
    """A measurementResult's name: "Channel G1 (gyro)" (the kind as the protocol says it)."""
    return lambda x: f"{word('channel', x)} {name} ({known(kind, x)})"


def model(lang: str) -> str:
    """The method's description: its measurement model, the reference paper's citation."""
    return f"{word('measurement-model', lang)}: {reference(lang)}"


def condition(what: str, which: str) -> Phrase:
    """An influence condition's name: "Ambient temperature, lowest" (i18n words)."""
    return lambda x: capital(f"{word(what, x)}, {word(which, x)}")


def meaning(name: str) -> Phrase | None:
    """A result's description: its symbol and meaning (the protocol's `sym:` words);
    None where the parameter has no symbol."""
    s = BY_KEY.get(name)
    if s is None:
        return None
    return lambda x: f"{s.text}: {word('sym:' + s.key, x)}"
