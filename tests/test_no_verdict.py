"""A unit without tolerances has no verdict, stored as such: the results file (writer,
reader, XSD), old files that said passed="true" for it, and the archive, whose
migration 0002 is tested on a database made by revision 0001, on SQLite and on a real
PostgreSQL cluster (tests/archive_backends.py)."""

from __future__ import annotations

import dataclasses
import datetime as dt

import pytest
from alembic import command
from archive_backends import archive_url  # noqa: F401
from conftest import EXAMPLES
from sqlalchemy import text
from sqlalchemy.exc import IntegrityError
from strapcal.archive import open as open_archive
from strapcal.archive.engine import (
    _alembic_config,
    head_revision,
    make_engine,
    migrate,
    resolve_url,
)
from strapcal.archive.verify import verify
from strapcal.results import ChannelVerdict, Verdict
from strapcal.results.read import load_results, results_from_bytes
from strapcal.results.rule import verdict_from
from strapcal.results.trust import recomputed_verdict
from strapcal.results.write import write_results

HANDHELD = EXAMPLES / "mpu6050-handheld" / "results.xml"  # no parameter has a tolerance
TOLERANCED = EXAMPLES / "bdus-v" / "results.xml"


def test_the_rule_gives_no_verdict_without_a_tolerance() -> None:
    v = verdict_from([("A", [("mu", None), ("beta", None)]), ("B", [("mu", None)])])
    assert v.passed is None and all(c.passed is None for c in v.channels)
    mixed = verdict_from([("A", [("mu", None)]), ("B", [("mu", True), ("beta", False)])])
    assert mixed.passed is False
    assert mixed.channels == (ChannelVerdict("A", None), ChannelVerdict("B", False, ("beta",)))
    assert verdict_from([("A", [("mu", None)]), ("B", [("mu", True)])]).passed is True


def test_no_verdict_is_written_and_read_back(tmp_path) -> None:
    r = load_results(HANDHELD)
    assert r.verdict.passed is None  # an old file's passed="true" reads as no verdict
    assert r.verdict == recomputed_verdict(r)
    out = tmp_path / "results.xml"
    write_results(r, out)
    data = out.read_bytes()
    assert b"<verdict>" in data and b'passed="true"' not in data.split(b"<verdict")[1]
    back = results_from_bytes(data)
    assert back.verdict.passed is None
    assert all(c.passed is None for c in back.verdict.channels)


def test_a_decided_verdict_is_kept_as_stored(tmp_path) -> None:
    r = load_results(TOLERANCED)
    assert r.verdict.passed is True
    fit = r.fits[0]
    # a failing parameter on an otherwise untoleranced unit: FAIL, never no verdict
    bad = dataclasses.replace(fit.parameters[0], tolerance=1e-30, passed=False)
    fits = (dataclasses.replace(fit, parameters=(bad, *fit.parameters[1:])), *r.fits[1:])
    edited = dataclasses.replace(r, fits=fits, verdict=Verdict(False, r.verdict.channels))
    assert recomputed_verdict(edited).passed is False


def _insert_0001(conn, cal_id: int, passed: bool, tolerances: list[float | None]) -> None:
    """One calibration row and its parameter rows as revision 0001 stored them."""
    conn.execute(
        text("INSERT INTO blob (id, sha256, size, data) VALUES (:i, :s, 1, :d)"),
        {"i": cal_id, "s": f"{cal_id:064d}", "d": b"\x00"},
    )
    conn.execute(
        text(
            "INSERT INTO calibration (id, results_blob_id, results_sha256, device_type, "
            "device_id, model, serial, test_date, stand, operator, passed, service_sha256, "
            "model_hash, tool_version, recorded_at) VALUES (:i, :i, :s, 't', 'd', 'm', :n, "
            ":day, 'st', 'op', :p, 'x', 'y', '0.1.0', :now)"
        ),
        {
            "i": cal_id,
            "s": f"{cal_id:064d}",
            "n": f"S{cal_id}",
            "p": passed,
            "day": dt.date(2025, 1, cal_id),
            "now": dt.datetime(2025, 1, cal_id),
        },
    )
    for k, tol in enumerate(tolerances):
        conn.execute(
            text(
                "INSERT INTO parameter (calibration_id, channel, name, value, sigma, unit, "
                "nominal, tolerance, passed) VALUES (:c, 'G1', :n, 0.0, 1.0, 'rad', 0.0, :t, :p)"
            ),
            {"c": cal_id, "n": f"p{k}", "t": tol, "p": None if tol is None else passed},
        )


def _dangling_references(conn) -> list:  # type: ignore[no-untyped-def]
    """Parameter rows whose calibration is gone, asked the same way on both backends."""
    return conn.execute(
        text("SELECT p.id FROM parameter p LEFT JOIN calibration c ON c.id = p.calibration_id "
             "WHERE c.id IS NULL")
    ).fetchall()  # fmt: skip


def test_migration_0002_on_a_revision_0001_database(archive_url) -> None:  # noqa: F811
    engine = make_engine(resolve_url(archive_url), create=True)
    with engine.begin() as conn:
        command.upgrade(_alembic_config(conn), "0001")
        _insert_0001(conn, 1, True, [None, None])  # no tolerance: stored "true" before
        _insert_0001(conn, 2, True, [None, 0.1])  # toleranced, passed
        _insert_0001(conn, 3, False, [0.1])  # toleranced, failed
    engine.dispose()
    with open_archive(archive_url) as archive:  # opening runs the upgrade to head
        got = {c.id: c.passed for s in ("S1", "S2", "S3") for c in archive.history(s)}
        assert got == {1: None, 2: True, 3: False}
        assert len(archive.history("S1")[0].parameters) == 2  # rows survived the copy
        sqlite = archive.engine.dialect.name == "sqlite"
        if sqlite:
            with archive.engine.connect() as conn:  # the foreign keys are on again
                assert conn.exec_driver_sql("PRAGMA foreign_keys").scalar() == 1
        with archive.engine.begin() as conn:  # NULL is stored, not only read back so
            stored = conn.execute(text("SELECT id FROM calibration WHERE passed IS NULL"))
            assert [i for (i,) in stored] == [1]
        with archive.engine.begin() as conn:
            rev = conn.execute(text("SELECT version_num FROM alembic_version")).scalar()
            assert rev == head_revision()
        migrate(archive.engine, "test", lambda cfg: command.downgrade(cfg, "0001"))
        with archive.engine.begin() as conn:
            back = conn.execute(text("SELECT id, passed FROM calibration ORDER BY id")).all()
            assert [(i, bool(p)) for i, p in back] == [(1, True), (2, True), (3, False)]
            n = conn.execute(text("SELECT count(*) FROM parameter")).scalar()
            assert n == 5 and not _dangling_references(conn)
            if sqlite:
                assert not conn.exec_driver_sql("PRAGMA foreign_key_check").fetchall()
        with archive.engine.begin() as conn:  # NOT NULL is back after the downgrade
            with pytest.raises(IntegrityError, match="(?i)null"):
                with conn.begin_nested():
                    conn.execute(text("UPDATE calibration SET passed = NULL WHERE id = 1"))


@pytest.mark.parametrize("example", [HANDHELD, TOLERANCED])
def test_archive_stores_and_verifies_the_verdict(tmp_path, example) -> None:
    with open_archive(tmp_path / "a.sqlite") as archive:
        archive.add(example, test_date="2025-01-01")
        (cal,) = archive.latest()
        assert cal.passed is (None if example == HANDHELD else True)
        report = verify(archive)
        assert not report.problems, report.problems
