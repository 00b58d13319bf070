"""A free-text field with a character no font of the protocol has is named (field
and character) before the protocol is compiled, instead of an empty box."""

from __future__ import annotations

import dataclasses

import pytest
from conftest import EXAMPLES
from strapcal.errors import StrapcalError
from strapcal.render.protocol.document import protocol_source
from strapcal.render.typst.glyphs import check_printed_glyphs, missing_characters
from strapcal.results.read import load_results


def test_missing_characters_found_one_by_one() -> None:
    assert missing_characters("Протокол ψ_I ± № ″ 10⁻⁶ αβγ") == []
    assert missing_characters("ok 漢 fine 😀") == ["漢", "😀"]


def test_the_field_and_the_character_are_named(monkeypatch) -> None:
    import strapcal.render.protocol.context as C

    monkeypatch.setattr(C, "_figures", lambda r, word, w: ([], {}))  # not looked at here
    r = load_results(EXAMPLES / "bib" / "results.xml")
    h = r.header
    bad = dataclasses.replace(h, protocol=dataclasses.replace(h.protocol, operator="Иванов 漢"))
    f = protocol_source(dataclasses.replace(r, header=bad), "0" * 64, "ru")[3]
    texts = [(t.source, t.text) for t in f.texts]
    with pytest.raises(StrapcalError) as err:
        check_printed_glyphs(texts, "results.xml")
    msg = str(err.value)
    assert "header.protocol.operator" in msg and "U+6F22" in msg and "results.xml" in msg
    # every other field of the shipped example prints with the fonts it has
    others = [(s, t) for s, t in texts if s != "header.protocol.operator"]
    assert len(others) > 20
    check_printed_glyphs(others, "results.xml")
