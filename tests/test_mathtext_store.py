"""Mathtext parses kept on disk: a figure drawn from stored parses has the bytes of
one drawn from fresh parses, without parsing; an altered file is parsed again."""

from __future__ import annotations

import matplotlib._mathtext
import numpy as np
import pytest
from strapcal.render import figures, mathtext_memo, mathtext_store

# Values over four decades: a log axis, its labels mathtext (10^{-k}).
ARGS = (
    np.array([1, 2, 3]),
    np.array([[1e-3, 2e-4, 3e-6], [2e-3, 1e-3, 4e-4]]),
    np.array([[2e-3, 5e-4, 9e-6], [4e-3, 2e-3, 1e-3]]),
    ["ax", "ay"],
    "degree",
    "LSB",
    "in-sample",
    "held-out",
    ",",
)


@pytest.fixture
def store(tmp_path, monkeypatch: pytest.MonkeyPatch):
    monkeypatch.setenv("STRAPCAL_CACHE_DIR", str(tmp_path))
    monkeypatch.setenv("STRAPCAL_NO_FIGURE_CACHE", "1")  # draw every time
    monkeypatch.setattr(mathtext_memo, "_MEMO", {})
    return tmp_path / "mathtext"


def _draw(monkeypatch: pytest.MonkeyPatch) -> bytes:
    monkeypatch.setattr(mathtext_memo, "_MEMO", {})  # as in a new process
    return figures.error_vs_degree(*ARGS)


def _no_parsing(monkeypatch: pytest.MonkeyPatch) -> None:
    def refuse(*a, **k):
        raise AssertionError("parsed instead of read from the store")

    monkeypatch.setattr(matplotlib._mathtext.Parser, "parse", refuse)


def test_stored_parses_draw_the_same_bytes_without_parsing(store, monkeypatch) -> None:
    fresh = _draw(monkeypatch)
    files = sorted(store.glob("*.json"))
    assert files  # the log axis labels were parsed and kept
    with monkeypatch.context() as m:
        _no_parsing(m)
        assert _draw(m) == fresh


def test_an_altered_parse_is_parsed_again(store, monkeypatch) -> None:
    fresh = _draw(monkeypatch)
    victim = sorted(store.glob("*.json"))[0]
    head, data = victim.read_bytes().split(b"\n", 1)
    victim.write_bytes(head + b"\n" + data.replace(b'"f"', b'"n"', 1).replace(b"0x1", b"0x2", 1))
    key = victim.stem
    assert mathtext_store.load(key) is None
    assert _draw(monkeypatch) == fresh
    assert mathtext_store.load(key) is not None  # replaced by the new parse


def test_encode_and_decode_keep_values_and_their_types() -> None:
    font = matplotlib._mathtext.get_font(
        matplotlib.font_manager.findfont(matplotlib.font_manager.FontProperties())
    )
    parse = matplotlib._mathtext.VectorParse(
        np.float64(12.0), np.float64(9.5), 0.25, [(font, 8.0, 65, 36, np.float64(1.5), 0.1)], []
    )
    data = mathtext_store.encode(parse)
    assert data is not None
    back = mathtext_store.decode(data)
    assert back == parse
    assert [type(v) for v in back[:3]] == [type(v) for v in parse[:3]]
    assert [type(v) for v in back.glyphs[0]] == [type(v) for v in parse.glyphs[0]]
    assert back.glyphs[0][0] is font  # the same font object, as a fresh parse uses
