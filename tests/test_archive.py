"""The archive's storage on SQLite and PostgreSQL (the same tests on both): the
migration matches the models, adds are idempotent, a replaced certificate is an
amendment, corrupted blobs and tampered records are named by verify, bad input
leaves the archive untouched."""

from __future__ import annotations

import datetime as dt
from pathlib import Path

import pytest
import strapcal.archive
from alembic.autogenerate import compare_metadata
from alembic.runtime.migration import MigrationContext
from archive_backends import archive_url  # noqa: F401
from archive_fleet import parameter_count, small_copy
from sqlalchemy import text
from strapcal.archive.engine import head_revision
from strapcal.archive.models import Base
from strapcal.archive.verify import verify
from strapcal.cli.app import main
from strapcal.errors import StrapcalError

ROOT = Path(__file__).resolve().parent.parent
DTG_TYPE = "DTG rate-sensor unit"


@pytest.fixture(scope="module")
def small(tmp_path_factory):
    """Small copies of two examples' results (loading the full ones takes ~1 s each):
    bdus-d records its test date, bib records none."""
    folder = tmp_path_factory.mktemp("small")
    examples = ROOT / "examples"
    return (
        small_copy(examples / "bdus-d" / "results.xml", folder / "bdus-d.xml"),
        small_copy(examples / "bib" / "results.xml", folder / "bib.xml"),
    )


def _pdf(path: Path, body: bytes) -> Path:
    path.write_bytes(b"%PDF-1.4\n" + body + b"\n%%EOF\n")
    return path


def test_migration_creates_exactly_the_models(archive_url):  # noqa: F811
    with strapcal.archive.open(archive_url) as archive:
        with archive.engine.connect() as conn:
            ctx = MigrationContext.configure(conn)
            assert ctx.get_current_revision() == head_revision()
            assert compare_metadata(ctx, Base.metadata) == []
    # Opening again migrates nothing and keeps the revision.
    with strapcal.archive.open(archive_url) as archive, archive.engine.connect() as conn:
        assert MigrationContext.configure(conn).get_current_revision() == head_revision()


def test_add_is_idempotent_and_a_new_certificate_is_an_amendment(archive_url, tmp_path, small):  # noqa: F811
    DTG, _ = small
    first, second = _pdf(tmp_path / "a.pdf", b"first"), _pdf(tmp_path / "b.pdf", b"second")
    with strapcal.archive.open(archive_url) as archive:
        out = archive.add(DTG, certificate=first)
        assert out.new and out.stored == ("certificate",) and out.amended == ()
        again = archive.add(DTG, certificate=first)
        assert not again.new and again.calibration_id == out.calibration_id and again.stored == ()
        amended = archive.add(DTG, certificate=second)
        assert amended.amended == ("certificate",)
        assert archive.count() == 1
        (rec,) = archive.history("0001")
        a, b = rec.documents
        assert (a.current, b.current) == (False, True) and b.supersedes == a.id
        # Nothing was overwritten: both issues are still there, byte for byte.
        assert archive.document_bytes(a.id) == first.read_bytes()
        assert archive.document_bytes(b.id) == second.read_bytes()
        assert rec.serial == "0001" and rec.device_type == DTG_TYPE
        assert rec.test_date == dt.date(2026, 11, 20) and rec.passed
        assert archive.results_bytes(rec.id) == DTG.read_bytes()
        assert len(rec.parameters) == parameter_count(DTG)
        assert rec.parameter("G1", "mu").unit == "rad/s"


def test_find_gives_the_calibration_in_force(archive_url, small):  # noqa: F811
    DTG, BIB = small
    with strapcal.archive.open(archive_url, default_interval_days=365) as archive:
        archive.add(DTG)
        assert archive.find("0001", dt.date(2026, 11, 19)) is None  # before the test
        assert archive.find("0001", dt.date(2026, 11, 20)).test_date == dt.date(2026, 11, 20)
        assert archive.find("0001", dt.date(2027, 11, 19)) is not None
        assert archive.find("0001", dt.date(2027, 11, 20)) is None  # expired on its due date


def test_a_serial_of_two_types_needs_the_type(archive_url, small):  # noqa: F811
    DTG, BIB = small
    with strapcal.archive.open(archive_url) as archive:
        archive.add(DTG)
        archive.add(BIB, test_date="2026-10-01")
        with pytest.raises(StrapcalError, match="several types"):
            archive.history("0001")
        assert [r.model for r in archive.history("0001", "precision strapdown IMU")] == ["BIB-1"]


def test_bad_input_is_named_and_leaves_the_archive_as_it_was(archive_url, tmp_path, small):  # noqa: F811
    DTG, BIB = small
    not_pdf = tmp_path / "cert.pdf"
    not_pdf.write_text("hello")
    bad_dcc = tmp_path / "dcc.xml"
    bad_dcc.write_text('<?xml version="1.0"?>\n<!DOCTYPE x [<!ENTITY e "x">]>\n<dcc/>')
    with strapcal.archive.open(archive_url) as archive:
        with pytest.raises(StrapcalError, match="must be a PDF"):
            archive.add(DTG, certificate=not_pdf)
        with pytest.raises(StrapcalError, match="line 2.*DOCTYPE"):
            archive.add(DTG, dcc=bad_dcc)
        with pytest.raises(StrapcalError, match="no date of test; give --test-date"):
            archive.add(BIB)
        with pytest.raises(StrapcalError, match="not a date"):
            archive.add(BIB, test_date="2026-13-01")
        with pytest.raises(StrapcalError, match="SHA-256 differs"):
            archive.add(DTG, service=ROOT / "examples" / "bib" / "service.xml")
        with pytest.raises(StrapcalError, match="cannot read the raw file"):
            archive.add(DTG, raw_dir=tmp_path)
        assert archive.count() == 0


def test_corrupted_blob_is_named_on_read_and_by_verify(archive_url, tmp_path, small):  # noqa: F811
    DTG, BIB = small
    with strapcal.archive.open(archive_url) as archive:
        out = archive.add(DTG, certificate=_pdf(tmp_path / "c.pdf", b"cert"))
        assert verify(archive).problems == ()
        (rec,) = archive.history("0001")
        doc = rec.documents[0].id
        with archive.engine.begin() as conn:
            blob = conn.execute(text("SELECT blob_id FROM document WHERE id = :d"), {"d": doc})
            blob_id = blob.scalar_one()
            conn.execute(
                text("UPDATE blob SET data = :x WHERE id = :b"),
                {"x": b"%PDF-1.4 forged", "b": blob_id},
            )
        with pytest.raises(
            StrapcalError, match=f"document {doc}: blob {blob_id} fails its SHA-256"
        ):
            archive.document_bytes(doc)
        assert archive.results_bytes(out.calibration_id) == DTG.read_bytes()
        records = {p.record.split(" (")[0] for p in verify(archive).problems}
        assert records == {f"blob {blob_id}", f"document {doc}"}


def test_tampered_record_is_named_by_verify(archive_url, small):  # noqa: F811
    DTG, BIB = small
    with strapcal.archive.open(archive_url) as archive:
        cal = archive.add(DTG).calibration_id
        with archive.engine.begin() as conn:
            conn.execute(text("UPDATE calibration SET passed = :f"), {"f": False})
            conn.execute(text("UPDATE parameter SET value = value * 2 WHERE name = 'mu'"))
        problems = verify(archive).problems
    reasons = [p.reason for p in problems]
    assert all(p.record.startswith(f"calibration {cal} ") for p in problems)
    assert any(r.startswith("passed is False, the results file says True") for r in reasons)
    assert sum("parameter row" in r for r in reasons) == 4  # G1..G4 mu


def test_cli_add_verify_and_errors(archive_url, tmp_path, capsys, small):  # noqa: F811
    DTG, BIB = small
    dcc = tmp_path / "dcc.xml"
    dcc.write_text('<?xml version="1.0"?>\n<dcc/>\n')
    assert main(["archive", "add", str(DTG), "--dcc", str(dcc), "--archive", archive_url]) == 0
    assert "archived as calibration 1; stored dcc" in capsys.readouterr().out
    assert main(["archive", "verify", "--archive", archive_url]) == 0
    assert "1 calibration(s), 1 document(s)" in capsys.readouterr().out
    assert main(["archive", "add", str(BIB), "--archive", archive_url]) == 1
    err = capsys.readouterr().err
    assert err.startswith("strapcal: ") and "--test-date" in err and "Traceback" not in err
    missing = tmp_path / "none.sqlite"
    assert main(["due", "--archive", str(missing)]) == 1
    assert "no archive here" in capsys.readouterr().err
    # A failed first add creates no archive: the files are checked before it is opened.
    assert main(["archive", "add", str(tmp_path / "no.xml"), "--archive", str(missing)]) == 1
    assert "no.xml: cannot read the results file" in capsys.readouterr().err
    assert not missing.exists()


def test_verify_checks_certificate_signatures_against_the_trust_anchors(tmp_path, small):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from strapcal.render.signing import make_demo_identity, sign_pdf

    DTG, _ = small
    fig = plt.figure(figsize=(8.27, 11.69))
    fig.text(0.1, 0.9, "Calibration certificate")
    fig.savefig(tmp_path / "plain.pdf")
    plt.close(fig)
    key, ca = make_demo_identity(tmp_path / "lab", "Lab engineer", b"pw")
    _, other_ca = make_demo_identity(tmp_path / "other", "Someone else", b"pw")
    signed = tmp_path / "certificate.pdf"
    sign_pdf(tmp_path / "plain.pdf", signed, key, b"pw", "Engineer", "issued", "lab", "Eng")
    url = str(tmp_path / "a.sqlite")
    with strapcal.archive.open(url) as archive:
        archive.add(DTG, certificate=signed)
        good = verify(archive, [ca])
        assert good.signatures == 1 and good.problems == ()
        bad = verify(archive, [other_ca])
        (problem,) = bad.problems
        assert problem.record.startswith("document 1 (certificate certificate.pdf")
        assert "does not chain to a trusted CA certificate" in problem.reason
        archive.add(DTG, certificate=tmp_path / "plain.pdf")  # an unsigned amendment
        (unsigned,) = verify(archive, [ca]).problems
        assert unsigned.record.startswith("document 2 (certificate plain.pdf")
        assert unsigned.reason == "the certificate carries no signature"


def test_raw_files_stored_on_request_and_checked_by_verify(archive_url, small):  # noqa: F811
    DTG, _ = small
    raw = ROOT / "examples" / "bdus-d" / "data"
    with strapcal.archive.open(archive_url) as archive:
        archive.add(DTG, raw_dir=raw, service=ROOT / "examples" / "bdus-d" / "service.xml")
        (rec,) = archive.history("0001")
        assert [d.kind for d in rec.documents] == ["service"]
        with archive.engine.begin() as conn:
            # The data folder holds the run's file and the simulator's SIMULATED marker.
            query = text("SELECT blob_id FROM raw_file WHERE path = :p")
            blob_id = conn.execute(query, {"p": "bdus_d_run.txt"}).scalar_one()
            stored = conn.execute(text("SELECT data FROM blob WHERE id = :b"), {"b": blob_id})
            assert stored.scalar_one() == (raw / "bdus_d_run.txt").read_bytes()
            conn.execute(text("UPDATE blob SET data = :d WHERE id = :b"), {"d": b"x", "b": blob_id})
        reasons = {p.record.split(" (")[0]: p.reason for p in verify(archive).problems}
    assert reasons == {
        f"blob {blob_id}": "SHA-256 of the bytes differs",
        "calibration 1": "raw file bdus_d_run.txt fails its SHA-256",
    }
