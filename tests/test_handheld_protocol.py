"""The hand-held example's protocol and documentation render (en, ru).

Its results hold parameters the body frame fixes exactly (σ ~1e-27 beside π), which
once made the GUM rounding raise decimal.InvalidOperation with a traceback."""

from __future__ import annotations

import subprocess

import pytest
from conftest import EXAMPLES
from strapcal.cli.app import main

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


def test_the_hand_held_docs_render(tmp_path) -> None:
    assert main(["docs", str(RESULTS), "--out", str(tmp_path / "docs")]) == 0
    assert (tmp_path / "docs" / "docs.pdf").stat().st_size > 10_000
