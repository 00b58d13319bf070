"""Malformed service files: each must fail with a StrapcalError naming the file, a
line and the reason its first comment announces (`<!-- expect: ... -->`)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from strapcal.errors import StrapcalError
from strapcal.service.loader import load_service_file

CORPUS = Path(__file__).parent / "corpus" / "service"
CASES = sorted(CORPUS.glob("*.xml"))
_EXPECT = re.compile(r"<!-- expect: (.*?) -->")


def test_corpus_is_large_enough() -> None:
    assert len(CASES) >= 20


@pytest.mark.parametrize("case", CASES, ids=[c.stem for c in CASES])
def test_malformed_service_file_is_refused(case: Path) -> None:
    expected = _EXPECT.search(case.read_text("utf-8"))
    assert expected is not None, f"{case.name} announces no expected reason"
    with pytest.raises(StrapcalError) as info:
        load_service_file(str(case))
    message = str(info.value)
    assert str(case) in message
    assert re.search(r"line \d+", message), message
    assert expected.group(1) in message, message
    assert "Traceback" not in message and 'File "' not in message


def test_entities_are_never_expanded(tmp_path: Path) -> None:
    # The XXE case must fail before anything reads /etc/passwd into the message.
    with pytest.raises(StrapcalError) as info:
        load_service_file(str(CORPUS / "xxe_external_entity.xml"))
    assert "root:" not in str(info.value)


def test_missing_file_names_it(tmp_path: Path) -> None:
    missing = tmp_path / "nope.xml"
    with pytest.raises(StrapcalError, match="cannot read the file"):
        load_service_file(str(missing))


def test_utf16_doctype_is_refused(tmp_path: Path) -> None:
    # A byte scan for "<!DOCTYPE" misses UTF-16; the parsed tree is checked too.
    text = '<?xml version="1.0" encoding="UTF-16"?>\n<!DOCTYPE a [<!ENTITY e "x">]>\n<a>&e;</a>\n'
    f = tmp_path / "u16.xml"
    f.write_bytes(text.encode("utf-16"))
    with pytest.raises(StrapcalError, match="not allowed"):
        load_service_file(str(f))
