"""The archive keeps each parameter's coverage factor: the history prints the U the
certificate printed (U = k·σ, k = t_95.45(ν_eff), strapcal.results.coverage), verify
names a row whose k differs from its results file, and migration 0003 reads rows
archived before k was kept as k = 2 (what their results files meant)."""

from __future__ import annotations

from dataclasses import replace

import pytest
import strapcal.archive
from alembic import command
from archive_backends import archive_url  # noqa: F401
from archive_fleet import small_copy
from mems6_biased import mems6_biased
from sqlalchemy import text
from strapcal.archive.engine import migrate
from strapcal.archive.report import history_text
from strapcal.archive.verify import verify
from strapcal.results.read import load_results
from strapcal.results.write import write_results


@pytest.fixture(scope="module")
def dtg(tmp_path_factory):
    """A calibration whose accelerometers carry k > 2 (the data's bias on few dof:
    mems6 at 5× its datasheet bias instability), written small; its gyros k = 2."""
    folder = tmp_path_factory.mktemp("k")
    r = mems6_biased()  # simulated in memory: the date a lab's data would carry
    write_results(replace(r, header=replace(r.header, test_date="2026-12-01")), folder / "f.xml")
    return small_copy(folder / "f.xml", folder / "d.xml")


def _serial(path) -> str:
    return load_results(path).header.device.serial


def _ks(path) -> dict[tuple[str, str], float]:
    return {
        (f.channel, p.name): p.coverage_factor
        for f in load_results(path).fits
        for p in f.parameters
    }


def test_history_gives_each_parameter_its_certificate_k(archive_url, dtg) -> None:  # noqa: F811
    ks = _ks(dtg)
    assert any(k > 2.0 for k in ks.values()) and any(k == 2.0 for k in ks.values())
    with strapcal.archive.open(archive_url) as archive:
        archive.add(dtg)
        (rec,) = archive.history(_serial(dtg))
        for p in rec.parameters:
            assert p.coverage_factor == ks[(p.channel, p.name)]
            assert p.expanded == pytest.approx(ks[(p.channel, p.name)] * p.sigma, rel=1e-15)
        report = "\n".join(history_text(archive.history(_serial(dtg)), []))
        big = next(p for p in rec.parameters if p.coverage_factor > 2.0)
        assert f"(k = {big.coverage_factor:g})" in report
        assert not verify(archive).problems


def test_verify_names_a_row_whose_k_differs(archive_url, dtg) -> None:  # noqa: F811
    with strapcal.archive.open(archive_url) as archive:
        archive.add(dtg)
        with archive.engine.begin() as conn:  # an index row edited behind strapcal's back
            conn.execute(text("UPDATE parameter SET coverage_factor = 2.0"))
        problems = verify(archive).problems
        assert problems and all("differs from the results" in p.reason for p in problems)


def test_rows_before_migration_0003_read_as_k_2(archive_url, dtg) -> None:  # noqa: F811
    with strapcal.archive.open(archive_url) as archive:
        archive.add(dtg)
        migrate(archive.engine, "test", lambda cfg: command.downgrade(cfg, "0002"))
        with archive.engine.begin() as conn:
            cols = conn.execute(text("SELECT * FROM parameter")).keys()
            assert "coverage_factor" not in cols
        migrate(archive.engine, "test", lambda cfg: command.upgrade(cfg, "head"))
        (rec,) = archive.history(_serial(dtg))
        assert {p.coverage_factor for p in rec.parameters} == {2.0}
        # the file's k > 2 no longer matches the row's k = 2: verify says so
        assert verify(archive).problems
