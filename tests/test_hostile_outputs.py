"""Hostile output paths (h55): a file output that is a folder, a folder output that is
a file, an existing file of another kind, a folder the system refuses. Each is refused
by name and option before any work, exit 1, and nothing already there is changed."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
from strapcal.cli.app import main

ROOT = Path(__file__).resolve().parent.parent
BIB = ROOT / "examples" / "bib"


@pytest.fixture
def work(tmp_path: Path) -> Path:
    for name in ("service.xml", "results.xml"):
        shutil.copy(BIB / name, tmp_path / name)
    (tmp_path / "folder").mkdir()
    (tmp_path / "folder" / "keep.txt").write_text("keep", encoding="utf-8")
    (tmp_path / "notes.txt").write_text("keep", encoding="utf-8")
    return tmp_path


def _refused(argv: list[str], capsys, *expect: str) -> str:
    assert main(argv) == 1
    err = capsys.readouterr().err
    assert err.startswith("strapcal: ") and "internal error" not in err, err
    for text in expect:
        assert text in err, err
    return err


def test_file_outputs_that_are_folders_are_refused(work: Path, capsys) -> None:
    s, r, d = str(work / "service.xml"), str(work / "results.xml"), str(work / "folder")
    _refused(["plan", s, "--out", d], capsys, f"{d}: --out: is a folder")
    _refused(["protocol", r, "--out", d], capsys, f"{d}: --out: is a folder")
    assert (work / "folder" / "keep.txt").read_text(encoding="utf-8") == "keep"


def test_folder_outputs_that_are_files_are_refused(work: Path, capsys) -> None:
    s, r, f = str(work / "service.xml"), str(work / "results.xml"), str(work / "notes.txt")
    _refused(["docs", r, "--out", f], capsys, f"{f}: --out: is a file")
    data = str(BIB / "data")
    _refused(["calibrate", s, "--data", data, "--out", f, "--quiet"], capsys, "is a file")
    _refused(["plan", s, "--out", f + "/plan.csv"], capsys, f"{f} is a file")
    assert (work / "notes.txt").read_text(encoding="utf-8") == "keep"


def test_a_protocol_never_replaces_a_file_of_another_kind(work: Path, capsys) -> None:
    service = work / "service.xml"
    before = service.read_bytes()
    _refused(["protocol", str(work / "results.xml"), "--out", str(service)], capsys, "no PDF")
    _refused(["plan", str(service), "--out", str(work / "notes.txt")], capsys, "no stand program")
    assert service.read_bytes() == before
    assert (work / "notes.txt").read_text(encoding="utf-8") == "keep"


def test_a_plan_replaces_its_own_earlier_program(work: Path, capsys) -> None:
    out = work / "plan.csv"
    assert main(["plan", str(work / "service.xml"), "--out", str(out)]) == 0
    first = out.read_bytes()
    assert main(["plan", str(work / "service.xml"), "--out", str(out)]) == 0
    assert out.read_bytes() == first


def test_a_folder_the_system_refuses_is_a_user_error(work: Path, capsys) -> None:
    # /proc takes no new files, even for root (a read-only folder would not stop root)
    _refused(["plan", str(work / "service.xml"), "--out", "/proc/plan.csv"], capsys,
             "strapcal: /proc/plan.csv: --out: cannot read or write")  # fmt: skip
