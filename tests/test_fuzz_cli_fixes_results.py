"""Regression tests for the failures `benchmarks/fuzz.py` found in the readers of
results files, signed PDFs and trust certificates, and in `archive add` (h34)."""

from __future__ import annotations

from pathlib import Path

from clifuzz_run import EXAMPLES, run


def test_results_with_a_parameter_unit_edited_and_resealed_are_refused(tmp_path: Path) -> None:
    """bib's results with one parameter's unit set to '°' and the seal recomputed:
    `protocol` failed in the DCC writer with "fits[1].parameters[1].unit: no D-SI unit
    for '°'", naming no file; now every renderer refuses it, even with --accept-edited."""
    from lxml import etree
    from strapcal.results.seal import apply_seal

    root = etree.fromstring((EXAMPLES / "bib" / "results.xml").read_bytes())
    ns = {"r": "urn:strapcal:results:1"}
    p = root.findall(".//r:channel-fit", ns)[1].findall(".//r:physical-parameter", ns)[1]
    p.set("unit", "°")
    apply_seal(root)
    path = tmp_path / "results.xml"
    path.write_bytes(etree.tostring(root, xml_declaration=True, encoding="UTF-8"))
    for argv in (
        ["protocol", str(path), "--out", str(tmp_path / "p.pdf")],
        ["protocol", str(path), "--out", str(tmp_path / "p.pdf"), "--accept-edited"],
        ["codegen", str(path), "--lang", "c", "--out", str(tmp_path / "c")],
        ["docs", str(path), "--out", str(tmp_path / "d"), "--accept-edited"],
    ):
        o = run(argv, tmp_path)
        assert o.code == 1, (argv, o.stderr)
        assert f"{path}: refused: channel A2 " in o.stderr and "'°'" in o.stderr, o.stderr
    assert not (tmp_path / "p.pdf").exists() and not (tmp_path / "c").exists()


def _resealed(tmp_path: Path, example: str, edit) -> Path:
    from lxml import etree
    from strapcal.results.seal import apply_seal

    root = etree.fromstring((EXAMPLES / example / "results.xml").read_bytes())
    edit(root, {"r": "urn:strapcal:results:1"})
    apply_seal(root)
    path = tmp_path / "results.xml"
    path.write_bytes(etree.tostring(root, xml_declaration=True, encoding="UTF-8"))
    return path


def test_results_with_a_covariance_row_duplicated_and_resealed_are_refused(
    tmp_path: Path,
) -> None:
    """bdus-d's results with one row of G2's covariance repeated, seal recomputed:
    `docs` and `protocol` stopped with "internal error … TypeError: float() argument
    must be … not 'complex'" (the σ of a shifted diagonal entry < 0)."""
    import copy

    def edit(root, ns):
        row = root.findall(".//r:channel-fit", ns)[1].find(".//r:covariance", ns)[3]
        row.addnext(copy.deepcopy(row))

    path = _resealed(tmp_path, "bdus-d", edit)
    for argv in (
        ["docs", str(path), "--out", str(tmp_path / "d")],
        ["protocol", str(path), "--out", str(tmp_path / "p.pdf"), "--accept-edited"],
    ):
        o = run(argv, tmp_path)
        assert o.code == 1, (argv, o.stderr)
        assert f"{path}: refused: channel G2 has 23 features, 23 coefficients and a 24-row" in (
            o.stderr
        ), o.stderr


def test_results_with_a_negative_variance_are_refused(tmp_path: Path) -> None:
    def edit(root, ns):
        row = root.findall(".//r:channel-fit", ns)[0].find(".//r:covariance", ns)[0]
        vals = row.text.split()
        vals[0] = "-" + vals[0]
        row.text = " ".join(vals)

    path = _resealed(tmp_path, "bib", edit)
    o = run(["codegen", str(path), "--lang", "c", "--out", str(tmp_path / "c")], tmp_path)
    assert o.code == 1 and "channel A1's covariance is not symmetric with a diagonal" in o.stderr


def test_results_with_a_noise_curve_shortened_and_resealed_are_refused(tmp_path: Path) -> None:
    """bdus-d's results with one Allan deviation of its first noise channel deleted, seal
    recomputed (`benchmarks/fuzz.py`, seed 31): `protocol` stopped with "internal error …
    inhomogeneous shape" drawing Fig. 1; now protocol, docs and the archive refuse it,
    even with --accept-edited, naming the file and the channel."""

    def edit(root, ns):
        curve = root.find(".//r:noise-channel", ns).find("r:allan-deviation", ns)
        curve.text = " ".join(curve.text.split()[:-1])

    path = _resealed(tmp_path, "bdus-d", edit)
    for argv in (
        ["protocol", str(path), "--out", str(tmp_path / "p.pdf"), "--accept-edited"],
        ["docs", str(path), "--out", str(tmp_path / "d")],
        ["archive", "add", str(path), "--archive", str(tmp_path / "a.sqlite")],
    ):
        o = run(argv, tmp_path)
        assert o.code == 1, (argv, o.stderr)
        assert f"{path}: refused: noise channel G1 has 6 averaging times, 6 σ of the mean " in (
            o.stderr
        ), (argv, o.stderr)
    assert not (tmp_path / "p.pdf").exists()


def test_damaged_trust_certificate_is_named_without_library_noise(tmp_path: Path) -> None:
    """A truncated CA certificate given to `verify --trust` printed the library's
    "Unable to load PEM file. See https://cryptography.io/… MalformedFraming"."""
    pem = tmp_path / "ca.pem"
    pem.write_bytes(b"-----BEGIN CERTIFICATE-----\nMIIB")
    pdf = tmp_path / "x.pdf"
    pdf.write_bytes(b"%PDF-1.7\n%%EOF\n")
    o = run(["verify", str(pdf), "--trust", str(pem)], tmp_path)
    assert o.code == 1
    assert f"{pem}: line 1 (a BEGIN line with no END line after it): not a PEM certificate" in (
        o.stderr
    ), o.stderr
    assert "cryptography.io" not in o.stderr


def test_archive_add_refuses_a_results_file_edited_after_it_was_written(tmp_path: Path) -> None:
    """bdus-d's results with one unit edited (seal left as written): `archive add`
    stored it without a word, while protocol, docs and codegen refuse it."""
    text = (EXAMPLES / "bdus-d" / "results.xml").read_text("utf-8")
    path = tmp_path / "results.xml"
    path.write_text(text.replace('unit="rad"', 'unit="deg"', 1), "utf-8")
    db = tmp_path / "a.sqlite"
    o = run(["archive", "add", str(path), "--archive", str(db)], tmp_path)
    assert o.code == 1
    assert f"{path}: seal: refused: its seal does not match its content" in o.stderr, o.stderr
    o = run(
        ["archive", "add", str(EXAMPLES / "bdus-d" / "results.xml"), "--archive", str(db)], tmp_path
    )
    assert o.code == 0, o.stderr


def test_results_with_one_budget_part_edited_and_resealed_are_refused(tmp_path: Path) -> None:
    """bib's results with G1's stand part at S111 set to 1e30 and the seal recomputed:
    protocol, docs and codegen rendered it (exit 0); the entry's σ no longer are the
    sums of its parts (eq. 11–15), so it is refused, and rendered EDITED on request."""
    from lxml import etree
    from strapcal.results.seal import apply_seal

    root = etree.fromstring((EXAMPLES / "bib" / "results.xml").read_bytes())
    ns = {"r": "urn:strapcal:results:1"}
    entry = root.find(".//r:budget-entry[@position='S111'][@channel='G1']", ns)
    stand = entry.find("r:stand", ns)
    vals = stand.text.split()
    vals[1] = "1e30"
    stand.text = " ".join(vals)
    apply_seal(root)
    path = tmp_path / "results.xml"
    path.write_bytes(etree.tostring(root, xml_declaration=True, encoding="UTF-8"))
    o = run(["codegen", str(path), "--lang", "c", "--out", str(tmp_path / "c")], tmp_path)
    assert o.code == 1
    assert "refused: budget of G1 at S111: its σ are not the sums of its parts" in o.stderr
    o = run(
        ["codegen", str(path), "--lang", "c", "--out", str(tmp_path / "c"), "--accept-edited"],
        tmp_path,
    )
    assert o.code == 0, o.stderr
    assert "EDITED" in (tmp_path / "c" / "bib_apply.c").read_text("utf-8")


def test_results_with_a_residual_duplicated_and_resealed_are_refused(tmp_path: Path) -> None:
    """bib's results with G2's residual of D54 repeated, seal recomputed: rendered
    with the position twice (exit 0); the schema now holds residual positions, degree
    scores and budget entries unique."""
    import copy

    from lxml import etree
    from strapcal.results.seal import apply_seal

    root = etree.fromstring((EXAMPLES / "bib" / "results.xml").read_bytes())
    ns = {"r": "urn:strapcal:results:1"}
    res = root.findall(".//r:channel-fit", ns)[4].find(
        ".//r:position-residual[@position='D54']", ns
    )
    res.addnext(copy.deepcopy(res))
    apply_seal(root)
    path = tmp_path / "results.xml"
    path.write_bytes(etree.tostring(root, xml_declaration=True, encoding="UTF-8"))
    o = run(["codegen", str(path), "--lang", "c", "--out", str(tmp_path / "c")], tmp_path)
    assert o.code == 1
    assert "position-residual[201]: duplicated value ('D54',)" in o.stderr, o.stderr
