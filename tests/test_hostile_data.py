"""Hostile raw data (h55): every refusal names the raw file by the path the user typed
through --data, not by its bare name inside the folder."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
from strapcal.cli.app import main

ROOT = Path(__file__).resolve().parent.parent


def _copy(tmp_path: Path, example: str) -> tuple[Path, Path]:
    src = ROOT / "examples" / example
    shutil.copy(src / "service.xml", tmp_path / "service.xml")
    shutil.copytree(src / "data", tmp_path / "run" / "data")
    return tmp_path / "service.xml", tmp_path / "run" / "data"


@pytest.mark.parametrize("command", ["inspect", "calibrate"])
def test_a_bad_raw_file_is_named_by_the_path_typed(tmp_path: Path, command: str, capsys) -> None:
    service, data = _copy(tmp_path, "bib")
    bad = data / "bib_106.csv"
    bad.write_bytes(bad.read_bytes().replace(b",", b"\t"))  # tabs where commas belong
    argv = [command, str(service), "--data", str(data)]
    if command == "calibrate":
        argv += ["--out", str(tmp_path / "out"), "--quiet"]
    assert main(argv) == 1
    err = capsys.readouterr().err
    assert f"strapcal: {bad}: position S106: " in err and "line 2" in err, err


def test_a_relative_data_folder_is_named_as_typed(tmp_path: Path, capsys, monkeypatch) -> None:
    service, data = _copy(tmp_path, "bdus-v")
    (data / "pos009.bin").unlink()
    monkeypatch.chdir(tmp_path)
    assert main(["inspect", "service.xml", "--data", "run/data"]) == 1
    err = capsys.readouterr().err
    assert "strapcal: run/data/pos009.bin: " in err and "missing" in err, err


def test_a_temperature_logged_in_kelvin_where_the_file_says_celsius_is_refused(
    tmp_path: Path, capsys
) -> None:
    service, data = _copy(tmp_path, "bdus-d")
    log = data / "bdus_d_run.txt"
    lines = log.read_bytes().split(b"\n")
    i = 6 + 206 * 3 + 10  # a data line of the fourth block (each: 6 header + 200 data lines)
    toks = lines[i].split(b" ")
    assert toks[-1] == b"25.0", lines[i]
    toks[-1] = b"298.15"  # kelvin in the degC column: 571 K
    lines[i] = b" ".join(toks)
    log.write_bytes(b"\n".join(lines))
    assert main(["inspect", str(service), "--data", str(data)]) == 1
    err = capsys.readouterr().err
    assert f"{log} line 619: position S04, line {i + 1}: logged temperature 298.15 °C" in err, err


def test_a_block_whose_header_names_another_position_is_refused(tmp_path: Path, capsys) -> None:
    service, data = _copy(tmp_path, "bdus-d")
    log = data / "bdus_d_run.txt"
    text = log.read_bytes()
    assert text.count(b"Name: S05\n") == 1
    log.write_bytes(text.replace(b"Name: S05\n", b"Name: S06\n"))
    assert main(["inspect", str(service), "--data", str(data)]) == 1
    err = capsys.readouterr().err
    assert f"{log}: line 825: the block of position S05 (marker '5') names itself 'S06'" in err


@pytest.mark.parametrize("bad", ["missing", "file"])
def test_a_data_folder_that_is_no_folder_is_named_itself(tmp_path: Path, capsys, bad: str) -> None:
    """--data naming a file or nothing said "bib_001.csv: raw data file is missing" (h55)."""
    service, _ = _copy(tmp_path, "bib")
    data = tmp_path / "nothing-here"
    if bad == "file":
        data.write_text("x", encoding="utf-8")
    assert main(["inspect", str(service), "--data", str(data)]) == 1
    err = capsys.readouterr().err
    what = "is a file" if bad == "file" else "does not exist"
    assert err == f"strapcal: {data}: {what}: give the folder of the raw data\n", err


def test_a_raw_file_whose_name_starts_with_a_dash_is_named_through_the_folder(
    tmp_path: Path,
) -> None:
    """A layout naming the raw file "-1" said "-1: raw data file is missing" (h55)."""
    import argparse

    from strapcal.cli.data_paths import in_data_folder
    from strapcal.errors import StrapcalError

    args = argparse.Namespace(data=str(tmp_path), service="s.xml")
    err = in_data_folder(StrapcalError("-1", "", "raw data file is missing"), args)
    assert str(err) == f"{tmp_path}/-1: raw data file is missing"
    option = in_data_folder(StrapcalError("--interval", "", "bad"), args)
    assert str(option) == "--interval: bad"
