"""The hand-held example's protocol and documentation render (en, ru).

Its results hold parameters the body frame fixes exactly (σ ~1e-27 beside π), which
once made the GUM rounding raise decimal.InvalidOperation with a traceback."""

from __future__ import annotations

import subprocess

import pytest
from conftest import EXAMPLES
from strapcal.cli.app import main
from strapcal.render import i18n

RESULTS = EXAMPLES / "mpu6050-handheld" / "results.xml"


@pytest.mark.parametrize("lang", ["en", "ru"])
def test_the_hand_held_protocol_renders(tmp_path, lang, capsys) -> None:
    out = tmp_path / f"p-{lang}.pdf"
    assert main(["protocol", str(RESULTS), "--out", str(out), "--lang", lang]) == 0
    text = subprocess.run(
        ["pdftotext", str(out), "-"], capture_output=True, text=True, check=True
    ).stdout
    assert "MPU-6050" in text and "tomisuarez2-example" in text
    assert "Traceback" not in capsys.readouterr().err
    words = {
        "en": ("turn by hand", "placement error of a face", "NO VERDICT", "PASS"),
        "ru": ("поворот вручную", "погрешность установки грани", "БЕЗ ЗАКЛЮЧЕНИЯ", "СООТВЕТСТВУЕТ"),
    }[lang]
    flat = " ".join(text.split())
    # the plan's turns are listed, the session's placement error replaces the stand
    # accuracies, and with no tolerance anywhere nothing is declared to pass
    assert words[0] in flat and words[1] in flat and words[2] in flat
    rule = i18n.word("overall-rule", lang)
    assert flat.count(words[3]) == rule.count(words[3])  # only in the stated rule


def test_the_hand_held_docs_render(tmp_path) -> None:
    assert main(["docs", str(RESULTS), "--out", str(tmp_path / "docs")]) == 0
    assert (tmp_path / "docs" / "docs.pdf").stat().st_size > 10_000
