"""Issue 15: the results file is sealed, and every consumer recomputes what it
shows from the values; an edited file is refused by protocol, docs, codegen and
the API, or with --accept-edited shown as EDITED. Plus a fixed-seed fuzz of the
three examples' results files."""

from __future__ import annotations

import re
from functools import cache
from pathlib import Path

import numpy as np
import pytest
from lxml import etree
from strapcal.errors import StrapcalError
from strapcal.results.read import results_from_bytes
from strapcal.results.seal import apply_seal
from strapcal.results.trust import accept_edited, checked_results
from strapcal.results.write import results_to_bytes

ROOT = Path(__file__).resolve().parent.parent


@cache
def sealed(example: str) -> bytes:
    """The example's shipped results, written (and so sealed) by this version."""
    shipped = (ROOT / "examples" / example / "results.xml").read_bytes()
    return results_to_bytes(results_from_bytes(shipped, example))


def _reseal(data: bytes) -> bytes:
    """What a careful forger does: edit, then recompute the seal."""
    root = etree.fromstring(data)
    apply_seal(root)
    return etree.tostring(root, xml_declaration=True, encoding="UTF-8")


def _edit(data: bytes, pattern: bytes, repl: bytes) -> bytes:
    out, n = re.subn(pattern, repl, data, count=1)
    assert n == 1
    return out


_MU = (
    rb'(<physical-parameter name="mu" value=")[^"]*(" sigma="[^"]*" unit="rad/s" '
    rb'nominal="0.0" tolerance=")([^"]*)(" passed=")true"'
)


def test_clean_file_passes_and_reindenting_keeps_the_seal() -> None:
    data = sealed("bdus-v")
    assert checked_results(data, "r.xml").verdict.passed
    flat = etree.tostring(etree.fromstring(data, etree.XMLParser(remove_blank_text=True)))
    assert checked_results(flat, "r.xml").fits


def test_any_edit_breaks_the_seal() -> None:
    data = _edit(sealed("bdus-v"), rb'serial="0001"', b'serial="0002"')
    with pytest.raises(StrapcalError, match="seal does not match its content: the file was edited"):
        checked_results(data, "r.xml")


def test_missing_seal() -> None:
    data = _edit(sealed("bdus-v"), rb' seal="[0-9a-f]{64}"', b"")
    with pytest.raises(StrapcalError, match="carries no seal"):
        checked_results(data, "r.xml")


def test_mu_far_out_with_passed_true_is_refused_even_resealed() -> None:
    data = _reseal(_edit(sealed("bdus-v"), _MU, rb'\g<1>0.97\g<2>\g<3>\g<4>true"'))
    with pytest.raises(
        StrapcalError, match=r"channel G1 mu = 0\.97 .* passed=True but the rule gives False"
    ):
        checked_results(data, "r.xml")


def test_nan_estimate_with_pass_is_refused() -> None:
    data = _reseal(_edit(sealed("bdus-v"), _MU, rb'\g<1>NaN\g<2>\g<3>\g<4>true"'))
    with pytest.raises(StrapcalError, match=r"mu = nan .* the rule gives False"):
        checked_results(data, "r.xml")


def test_edited_apply_model_is_refused_by_codegen(tmp_path: Path) -> None:
    from strapcal.codegen.run import generate_code

    path = tmp_path / "results.xml"
    path.write_bytes(
        re.sub(
            rb"(?s)(<apply-row channel=\"G1\">.*?<coefficients>)(\S+)",
            rb"\g<1>-1234.5",
            sealed("bdus-v"),
            count=1,
        )
    )
    path.write_bytes(_reseal(path.read_bytes()))
    with pytest.raises(
        StrapcalError, match="apply model's row of channel G1 is not its fitted K row"
    ):
        generate_code(path, "c", tmp_path / "c")
    assert not (tmp_path / "c").exists()


def test_accept_edited_marks_edited_and_recomputes_the_verdict() -> None:
    data = _reseal(_edit(sealed("bdus-v"), _MU, rb'\g<1>0.97\g<2>\g<3>\g<4>true"'))
    accept_edited(True)
    try:
        r = checked_results(data, "r.xml")
    finally:
        accept_edited(False)
    assert r.header.device.type.startswith("[EDITED] ")
    assert r.header.created_from.startswith("EDITED: ")
    assert not r.verdict.passed and r.verdict.channels[0].failed_parameters == ("mu",)


def test_protocol_may_not_overwrite_its_input(tmp_path: Path, capsys) -> None:
    from strapcal.cli.app import main

    path = tmp_path / "r.xml"
    path.write_bytes(sealed("bdus-v"))
    assert main(["protocol", str(path), "--out", str(path)]) == 1
    assert "would overwrite its own input" in capsys.readouterr().err
    assert path.read_bytes() == sealed("bdus-v")


def test_readme_says_the_seal_is_not_a_signature() -> None:
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    assert re.search(r"seal is\s+not\s+a\s+signature", text)


# ---------------------------------------------------------------- fuzz
def _mutate(data: bytes, kind: str, rng: np.random.Generator) -> bytes:
    if kind == "truncate":
        return data[: int(rng.integers(0, len(data)))]
    if kind == "bitflip":
        buf = bytearray(data)
        i = int(rng.integers(0, len(buf)))
        buf[i] ^= 1 << int(rng.integers(0, 8))
        return bytes(buf)
    digits = [m.start() for m in re.finditer(rb'="-?\d', data)]
    i = digits[int(rng.integers(0, len(digits)))] + 2
    i += data[i] == ord("-")
    return data[:i] + bytes([ord("0") + (data[i] - ord("0") + 1) % 10]) + data[i + 1 :]


RESULT_CASES = [
    (ex, kind, s)
    for ex in ("bib", "bdus-d", "bdus-v", "mpu6050-handheld")
    for kind in ("truncate", "bitflip", "digit")
    for s in range(3)
]


@cache
def _clean_checked(example: str):
    return checked_results(sealed(example), "r.xml")


@pytest.mark.parametrize(("example", "kind", "seed"), RESULT_CASES)
def test_fuzzed_results_file_is_refused_or_unchanged(example: str, kind: str, seed: int) -> None:
    data = sealed(example)
    bad = _mutate(data, kind, np.random.default_rng([15, seed, len(kind)]))
    try:
        got = checked_results(bad, "r.xml")
    except StrapcalError as err:
        assert str(err).startswith("r.xml")
        return
    assert got == _clean_checked(example)
