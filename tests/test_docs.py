"""Documentation sections: from a service file and from a results file, user
template override, deterministic bytes, equations from SymPy."""

from __future__ import annotations

import subprocess
from pathlib import Path

import pytest
from strapcal.errors import StrapcalError
from strapcal.model.symbolic import k_row
from strapcal.render.docs.document import write_docs
from strapcal.render.typst.math import typst_math
from test_protocol import results_files


@pytest.fixture(scope="module")
def files(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    base = tmp_path_factory.getbasetemp() / "protocol-results"
    base.mkdir(exist_ok=True)
    return results_files(base)


def _text(pdf: Path) -> str:
    return subprocess.run(
        ["pdftotext", str(pdf), "-"], capture_output=True, text=True, check=True
    ).stdout


def test_docs_from_results(files, tmp_path) -> None:
    paths = write_docs(files["hostile"], tmp_path / "d", "en")
    names = {p.name for p in paths}
    assert {"model.typ", "parameters.typ", "stand.typ", "docs.typ", "lib.typ", "docs.pdf"} <= names
    model = (tmp_path / "d" / "model.typ").read_text()
    # the K row of eq. 9 printed from SymPy, for both kinds
    for kind in ("accelerometer", "gyro"):
        assert typst_math(k_row(kind)[0]) in model
    assert "Unified row over the fitted features, channel A1" in model
    text = _text(tmp_path / "d" / "docs.pdf")
    assert "Measurement model" in text and "Stand requirements" in text
    assert '#read("x")' in text  # hostile device type, escaped
    # the .typ files compile on their own from the output folder
    import typst

    typst.compile(
        str(tmp_path / "d" / "docs.typ"), root=str(tmp_path / "d"), ignore_system_fonts=True
    )


def test_docs_from_service_file_in_russian(files, tmp_path) -> None:
    paths = write_docs(files["service"], tmp_path / "s", "ru")
    names = {p.name for p in paths}
    assert "stand.typ" not in names and "parameters.typ" in names
    text = _text(tmp_path / "s" / "docs.pdf")
    assert "Номинальные параметры и допуски" in text and "Модель измерений" in text
    assert "Спектральная плотность шума" in text


def test_same_input_same_bytes(files, tmp_path) -> None:
    write_docs(files["service"], tmp_path / "a", "en")
    write_docs(files["service"], tmp_path / "b", "en")
    for name in ("model.typ", "parameters.typ", "docs.typ", "docs.pdf"):
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes(), name


def test_user_template_overrides_by_name(files, tmp_path) -> None:
    user = tmp_path / "tpl"
    user.mkdir()
    (user / "stand.typ.j2").write_text(
        '#import "lib.typ": *\n= Our own stand page\n{{ table.typst }}\n', encoding="utf-8"
    )
    write_docs(files["hostile"], tmp_path / "o", "en", user)
    assert "Our own stand page" in (tmp_path / "o" / "stand.typ").read_text()
    assert "Our own stand page" in _text(tmp_path / "o" / "docs.pdf")
    # the other sections still come from the bundled templates
    assert "Measurement model" in (tmp_path / "o" / "model.typ").read_text()


def test_broken_user_template_names_file_and_line(files, tmp_path) -> None:
    user = tmp_path / "bad"
    user.mkdir()
    (user / "model.typ.j2").write_text("line one\n{% if %}\n", encoding="utf-8")
    with pytest.raises(StrapcalError) as err:
        write_docs(files["service"], tmp_path / "x", "en", user)
    assert "model.typ.j2" in str(err.value) and "line 2" in str(err.value)


def test_missing_template_folder_is_a_user_error(files, tmp_path) -> None:
    with pytest.raises(StrapcalError, match="template folder does not exist"):
        write_docs(files["service"], tmp_path / "x", "en", tmp_path / "nope")
