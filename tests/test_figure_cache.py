"""Figures drawn once: the SVG cache returns the drawn bytes, never an altered file;
the shared mathtext parses and the one-compiler Typst pass change no byte."""

from __future__ import annotations

import datetime as dt

import matplotlib.mathtext
import numpy as np
import pytest
from strapcal.render import figure_cache, figures
from strapcal.render.typst.compile import compile_pdf, signature_boxes
from strapcal.render.typst.layout_once import PLACEHOLDER, compile_with_boxes
from test_typst_compile import SVG, demo_document

ARGS = (
    np.array([1, 2, 3]),
    np.array([[1e-3, 2e-4, 3e-5], [2e-3, 1e-3, 4e-4]]),
    np.array([[2e-3, 5e-4, 9e-5], [4e-3, 2e-3, 1e-3]]),
    ["ax", "ay"],
    "degree",
    "LSB",
    "in-sample",
    "held-out",
)


def _fresh(monkeypatch: pytest.MonkeyPatch) -> bytes:
    with monkeypatch.context() as m:
        m.setenv("STRAPCAL_NO_FIGURE_CACHE", "1")
        return figures.error_vs_degree(*ARGS)


@pytest.fixture
def cache(tmp_path, monkeypatch: pytest.MonkeyPatch):
    monkeypatch.setenv("STRAPCAL_CACHE_DIR", str(tmp_path))
    monkeypatch.delenv("STRAPCAL_NO_FIGURE_CACHE", raising=False)
    return tmp_path / "figures"


def _count_draws(monkeypatch: pytest.MonkeyPatch) -> list[int]:
    """Count the figures actually drawn (FigureCanvasSVG.print_svg calls)."""
    calls = [0]
    original = figures.Figure.savefig

    def counted(self, *a, **k):
        calls[0] += 1
        return original(self, *a, **k)

    monkeypatch.setattr(figures.Figure, "savefig", counted)
    return calls


def test_second_call_is_read_back_with_the_same_bytes(cache, monkeypatch) -> None:
    fresh = _fresh(monkeypatch)
    draws = _count_draws(monkeypatch)
    first = figures.error_vs_degree(*ARGS)
    second = figures.error_vs_degree(*ARGS)
    assert first == second == fresh
    assert draws[0] == 1
    (stored,) = cache.iterdir()
    assert stored.read_bytes().endswith(fresh)


def test_other_inputs_other_figure(cache, monkeypatch) -> None:
    a = figures.error_vs_degree(*ARGS)
    b = figures.error_vs_degree(*ARGS[:4], "degree (other words)", *ARGS[5:])
    assert a != b and len(list(cache.iterdir())) == 2


@pytest.mark.parametrize("where", ["body", "mac"])
def test_altered_file_is_drawn_again(cache, monkeypatch, where: str) -> None:
    fresh = figures.error_vs_degree(*ARGS)
    (stored,) = cache.iterdir()
    data = stored.read_bytes()
    head, body = data.split(b"\n", 1)
    if where == "body":  # a changed figure, header kept
        data = head + b"\n" + body.replace(b"<svg", b"<svg onload='x()'", 1)
    else:  # a consistent SHA-256 but a MAC made without the secret
        data = head[: head.index(b"mac=") + 4] + b"0" * 64 + b" -->\n" + body
    stored.write_bytes(data)
    draws = _count_draws(monkeypatch)
    assert figures.error_vs_degree(*ARGS) == fresh
    assert draws[0] == 1
    assert stored.read_bytes().endswith(fresh) and stored.read_bytes() != data


def test_no_trusted_secret_no_cache(cache, monkeypatch) -> None:
    cache.parent.mkdir(parents=True, exist_ok=True)
    secret = cache.parent / ".secret"
    secret.write_bytes(b"x" * 32)
    secret.chmod(0o644)  # readable by others: not trusted
    draws = _count_draws(monkeypatch)
    figures.error_vs_degree(*ARGS)
    figures.error_vs_degree(*ARGS)
    assert draws[0] == 2 and not cache.exists()


def test_old_figures_are_pruned(cache, monkeypatch) -> None:
    monkeypatch.setattr(figure_cache, "KEEP", 2)
    for k in range(4):
        figures.error_vs_degree(*ARGS[:4], f"degree {k}", *ARGS[5:])
    assert len(list(cache.iterdir())) == 2


def test_shared_mathtext_parses_give_the_parser_own_bytes(monkeypatch) -> None:
    monkeypatch.setenv("STRAPCAL_NO_FIGURE_CACHE", "1")
    parser = matplotlib.mathtext.MathTextParser
    assert parser._strapcal_shared  # set by importing strapcal.render.figures
    args = (np.array([1.0, 10.0, 100.0]), np.array([[1e-2, 1e-3, 1e-4]]))
    args += (np.array([[2e-2, 3e-3, 2e-4]]), ["gx"], "τ (s)", "LSB", "σ", "Allan")
    shared = figures.noise_vs_averaging_time(*args)
    monkeypatch.setattr(parser, "_parse_cached", parser._strapcal_original)
    assert figures.noise_vs_averaging_time(*args) == shared


def test_one_compiler_gives_the_two_call_bytes() -> None:
    date = dt.date(2025, 3, 4)
    source = f"#set document(keywords: {PLACEHOLDER})\n" + demo_document("en", rows=5)
    files = {"fig.svg": SVG}

    def words(boxes) -> str:
        return "(" + "".join(f'"b{b.index}:{b.page}:{b.box[1]:.3f}", ' for b in boxes) + ")"

    boxes = signature_boxes(source.replace(PLACEHOLDER, "()"), files=files, date=date)
    expected = compile_pdf(source.replace(PLACEHOLDER, words(boxes)), files=files, date=date)
    pdf, again = compile_with_boxes(source, words, files, date=date)
    assert again == boxes and len(boxes) == 2
    assert pdf == expected
