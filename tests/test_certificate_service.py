"""The service file's <certificate> element: number from the pattern, dates, references;
bad patterns and reversed dates are user errors naming the line; the results keep it."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from strapcal.cli.demo import example_file
from strapcal.errors import StrapcalError
from strapcal.service.loader import load_service_file


def _variant(tmp_path: Path, old: str, new: str) -> str:
    text = Path(str(example_file("bdus-d", "service.xml"))).read_text(encoding="utf-8")
    assert old in text
    path = tmp_path / "service.xml"
    path.write_text(text.replace(old, new), encoding="utf-8")
    return str(path)


def test_certificate_is_loaded_and_recorded() -> None:
    s = load_service_file(str(example_file("bdus-d", "service.xml")))
    c = s.certificate
    assert c is not None and c.number == f"SC-2025-{s.device.serial}-0017"
    assert (c.test_start, c.test_end, c.issued) == ("2025-02-03", "2025-02-04", "2025-02-05")
    assert [r.role for r in c.references] == ["stand", "thermometer"]
    assert c.environment.temperature_min == pytest.approx(293.65)  # 20.5 °C in K


def test_unknown_pattern_field_names_the_line(tmp_path) -> None:
    path = _variant(tmp_path, 'number-pattern="SC-{year}', 'number-pattern="SC-{month}')
    with pytest.raises(StrapcalError, match=r"unknown field\(s\) month") as err:
        load_service_file(path)
    assert re.search(r"line \d+", str(err.value))


def test_end_before_start_is_refused(tmp_path) -> None:
    path = _variant(tmp_path, 'end="2025-02-04"', 'end="2025-02-01"')
    with pytest.raises(StrapcalError, match="before start"):
        load_service_file(path)


def test_due_date_must_be_a_date(tmp_path) -> None:
    path = _variant(tmp_path, 'due="2025-12-31"', 'due="soon"')
    with pytest.raises(StrapcalError, match="due"):
        load_service_file(path)


def test_absent_certificate_is_none(tmp_path) -> None:
    text = Path(str(example_file("bdus-d", "service.xml"))).read_text(encoding="utf-8")
    text = re.sub(r"\s*<certificate .*?</certificate>", "", text, flags=re.S)
    path = tmp_path / "service.xml"
    path.write_text(text, encoding="utf-8")
    assert load_service_file(str(path)).certificate is None
