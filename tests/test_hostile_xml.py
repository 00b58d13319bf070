"""Hostile XML (h55): a comment or processing instruction inside a number must not
change the number read. XML's value of `<scale>3<!-- x -->0</scale>` is "30" (the
schema checks that, the seal's C14N hashes that); the readers took only the text
before the comment, "3", so a file passed its schema and seal and was read wrong."""

from __future__ import annotations

from pathlib import Path

import pytest
from strapcal.results.read import load_results
from strapcal.service.loader import load_service_file

ROOT = Path(__file__).resolve().parent.parent
BIB = ROOT / "examples" / "bib"
COEFFS = b"<coefficients>0.49990723035031454 "


@pytest.mark.parametrize("insert", [b"<!-- a comment -->", b"<?pi data?>"])
def test_a_comment_inside_a_service_number_does_not_change_it(
    tmp_path: Path, insert: bytes
) -> None:
    clean = (BIB / "service.xml").read_bytes()
    old = b'<scale unit="m/s^2">30</scale>'
    assert old in clean
    path = tmp_path / "service.xml"
    path.write_bytes(clean.replace(old, b'<scale unit="m/s^2">3' + insert + b"0</scale>", 1))
    got = load_service_file(str(path)).device.channels[0].scale
    assert got == load_service_file(str(BIB / "service.xml")).device.channels[0].scale


def test_a_comment_inside_a_results_list_does_not_change_it(tmp_path: Path) -> None:
    clean = (BIB / "results.xml").read_bytes()
    assert COEFFS in clean
    path = tmp_path / "results.xml"
    # the seal is over C14N without comments: it still matches, so the value must too
    path.write_bytes(clean.replace(COEFFS, b"<coefficients>0.4999<!-- x -->0723035031454 ", 1))
    got = load_results(path).fits[0].coefficients
    assert got == load_results(BIB / "results.xml").fits[0].coefficients


def test_archive_refuses_a_resealed_results_file_no_output_can_show(tmp_path: Path) -> None:
    """A coefficient removed and the seal computed again: codegen and protocol refused it
    (13 features, 12 coefficients), `archive add` stored it as the record (h55)."""
    import sys

    sys.path.insert(0, str(Path(__file__).parent))
    from clifuzz_run import run
    from lxml import etree
    from strapcal.results.seal import apply_seal

    root = etree.fromstring((BIB / "results.xml").read_bytes())
    ns = {"r": "urn:strapcal:results:1"}
    coefficients = root.xpath("//r:coefficients", namespaces=ns)[0]
    coefficients.text = " ".join(coefficients.text.split()[:-1])
    apply_seal(root)
    path = tmp_path / "results.xml"
    path.write_bytes(etree.tostring(root, xml_declaration=True, encoding="UTF-8"))
    db = tmp_path / "a.sqlite"
    o = run(["archive", "add", str(path), "--archive", str(db), "--test-date", "2026-11-20"],
            tmp_path)  # fmt: skip
    assert o.code == 1 and f"{path}: refused: channel A1 has 13 features, 12 coef" in o.stderr, (
        o.stderr
    )


@pytest.mark.parametrize("delimiter", [",,", "", "1", "e", "tab x"])
def test_a_delimiter_no_reader_can_split_on_is_refused_by_validate(
    tmp_path: Path, delimiter: str
) -> None:
    """A two-character delimiter passed validate and made `inspect` an internal error
    (NumPy: "control character must be a single unicode character") (h55)."""
    from strapcal.errors import StrapcalError

    text = (BIB / "service.xml").read_text(encoding="utf-8")
    assert text.count('delimiter=","') == 1
    path = tmp_path / "service.xml"
    path.write_text(text.replace('delimiter=","', f'delimiter="{delimiter}"'), encoding="utf-8")
    with pytest.raises(StrapcalError, match="interface/text attribute delimiter: .* no delimiter"):
        load_service_file(str(path))


def test_a_serial_longer_than_any_field_needs_is_refused_where_it_is_read(
    tmp_path: Path,
) -> None:
    """A 20 000-character serial passed validate and made the protocol fail inside Typst
    ("<typst source>: … a PDF string is longer than 32767 characters") (h55)."""
    from strapcal.errors import StrapcalError
    from strapcal.results.read import results_from_bytes

    text = (BIB / "service.xml").read_text(encoding="utf-8")
    path = tmp_path / "service.xml"
    path.write_text(text.replace('serial="0001"', 'serial="' + "9" * 20_000 + '"'), "utf-8")
    with pytest.raises(StrapcalError, match=r"line 5: attribute serial holds 20000 characters"):
        load_service_file(str(path))
    data = (
        (BIB / "results.xml")
        .read_bytes()
        .replace(b'serial="0001"', b'serial="' + b"9" * 20_000 + b'"', 1)
    )
    with pytest.raises(StrapcalError, match=r"attribute serial holds 20000 characters"):
        results_from_bytes(data, "r.xml")


def test_an_id_too_long_to_name_a_file_is_refused_by_validate(tmp_path: Path) -> None:
    """A 300-character device id passed validate; codegen then failed with "File name too
    long" naming only its output folder (h55)."""
    from strapcal.errors import StrapcalError

    text = (BIB / "service.xml").read_text(encoding="utf-8")
    path = tmp_path / "service.xml"
    path.write_text(text.replace('<device id="bib"', '<device id="' + "x" * 300 + '"'), "utf-8")
    with pytest.raises(StrapcalError, match=r"line 5, /service-file/device: id of 300 char"):
        load_service_file(str(path))


@pytest.mark.parametrize("scale", ["1e308", "0", "1e-40"])
def test_a_field_scale_that_overflows_or_erases_the_raw_values_is_refused(
    tmp_path: Path, scale: str
) -> None:
    """scale="1e308" on the timestamp column passed validate; `inspect` then raised
    NumPy's "overflow encountered in multiply" (the attribute sweep, h55)."""
    from strapcal.errors import StrapcalError

    text = (BIB / "service.xml").read_text(encoding="utf-8")
    old = 'scale="1e-3" unit="s"'
    assert text.count(old) == 1
    path = tmp_path / "service.xml"
    path.write_text(text.replace(old, f'scale="{scale}" unit="s"'), encoding="utf-8")
    with pytest.raises(StrapcalError, match=r"column\[1\]: field 't_ms' \(timestamp\): scale"):
        load_service_file(str(path))


@pytest.mark.parametrize("name", ["", "_checksum"])
def test_a_binary_field_name_the_reader_cannot_use_is_refused(tmp_path: Path, name: str) -> None:
    """An empty field name passed validate and made `inspect` a NumPy ValueError ("no
    field of name"); "_checksum" would collide with the reader's own column (h55)."""
    from strapcal.errors import StrapcalError

    text = (ROOT / "examples" / "bdus-v" / "service.xml").read_text(encoding="utf-8")
    path = tmp_path / "service.xml"
    path.write_text(text.replace('<field name="G1"', f'<field name="{name}"', 1), "utf-8")
    with pytest.raises(StrapcalError, match=r"binary/field\[2\]: field name"):
        load_service_file(str(path))
