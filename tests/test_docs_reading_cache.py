"""The documentation's reading equations come from the derivation cache on a second
run (no SymPy simplify); a cache file altered on disk is derived again (issue 16)."""

from __future__ import annotations

from pathlib import Path

import pytest
from strapcal.model import derived
from strapcal.render.docs.reading_terms import printed_reading_terms


def test_printed_once_then_read_from_disk(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("STRAPCAL_CACHE_DIR", str(tmp_path))
    calls: list[str] = []

    def derive(kind: str) -> list[str]:
        calls.append(kind)
        return [f"beta n_{kind}", 'quote " and back\\slash']

    derived.clear_memory()
    first = printed_reading_terms("gyro", derive)
    derived.clear_memory()  # a new process: only the disk remains
    second = printed_reading_terms("gyro", derive)
    assert first == second == ["beta n_gyro", 'quote " and back\\slash']
    assert calls == ["gyro"]
    (cached,) = tmp_path.glob("docs-reading-*.py")
    cached.write_bytes(cached.read_bytes().replace(b"beta", b"BETA"))
    derived.clear_memory()
    assert printed_reading_terms("gyro", derive) == first  # altered: not read, derived
    assert calls == ["gyro", "gyro"]
    derived.clear_memory()
