"""Dates and environment of the certificate: the date the item was received (service
file), the temperature the data log (min/mean/max, in the results), a traceability
row that names the certificate's dates instead of "undated", and a plan total that
counts the settle time as `strapcal plan` does."""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest
from conftest import EXAMPLES
from strapcal.errors import StrapcalError
from strapcal.fit.temperature_log import TemperatureLog
from strapcal.render import i18n
from strapcal.render.protocol.analysis import provenance_rows
from strapcal.render.protocol.certificate import certificate_section, logged_temperature
from strapcal.render.protocol.format import Formatter, resolve
from strapcal.render.protocol.tables import plan_table
from strapcal.render.typst.escape import markup
from strapcal.results.read import load_results
from strapcal.service.loader import load_service_file
from strapcal.service.program import total_time


def _w(lang: str):
    return lambda key: markup(i18n.word(key, lang))


def test_temperature_log_skips_nonfinite_values() -> None:
    log = TemperatureLog()
    assert log.record() is None
    log.add(np.array([293.0, np.nan, 294.0]))
    log.add(np.array([np.inf, 292.5]))
    rec = log.record()
    assert rec is not None
    assert (rec.minimum, rec.maximum, rec.samples) == (292.5, 294.0, 3)
    assert rec.mean == pytest.approx((293.0 + 294.0 + 292.5) / 3)


def test_received_date_is_read_and_checked(tmp_path) -> None:
    path = EXAMPLES / "bdus-d" / "service.xml"
    c = load_service_file(str(path)).certificate
    assert c is not None and c.received == "2025-01-28" <= c.test_start
    bad = tmp_path / "service.xml"
    bad.write_text(
        path.read_text(encoding="utf-8").replace('received="2025-01-28"', 'received="2025-02-04"'),
        encoding="utf-8",
    )
    with pytest.raises(StrapcalError, match=r"received 2025-02-04 is after the first date"):
        load_service_file(str(bad))


def _logged_column(path: Path, columns: int, col: int) -> np.ndarray:
    """The temperature column of a whitespace text log, read without strapcal (°C)."""
    out = []
    for line in path.read_text(encoding="utf-8").splitlines():
        parts = line.split()
        if len(parts) == columns and not line.startswith("#"):
            try:
                out.append(float(parts[col]))
            except ValueError:
                continue
    return np.array(out)


def test_results_record_the_logged_temperature() -> None:
    r = load_results(EXAMPLES / "bdus-d" / "results.xml")
    t = r.header.logged_temperature
    assert t is not None and t.minimum <= t.mean <= t.maximum
    # an independent reading of the raw file's temp_c column (°C → K)
    temp_k = _logged_column(EXAMPLES / "bdus-d" / "data" / "bdus_d_run.txt", 6, 5) + 273.15
    assert t.samples == temp_k.size
    assert t.minimum == pytest.approx(temp_k.min(), abs=1e-9)
    assert t.maximum == pytest.approx(temp_k.max(), abs=1e-9)
    assert t.mean == pytest.approx(temp_k.mean(), abs=1e-9)
    # a unit that logs no temperature has none
    assert load_results(EXAMPLES / "bib" / "results.xml").header.logged_temperature is None


@pytest.mark.parametrize("lang", ["en", "ru"])
def test_certificate_prints_receipt_and_measured_temperature(lang) -> None:
    r = load_results(EXAMPLES / "bdus-d" / "results.xml")
    f, w = Formatter(decimal="," if lang == "ru" else "."), _w(lang)
    rows = certificate_section(r, f, w, False)
    assert rows is not None
    text = str(rows["rows"])
    assert str(w("received-date")) in text and str(markup("2025-01-28")) in text
    logged = logged_temperature(r, f, w)
    assert logged is not None and str(logged) in text
    t = r.header.logged_temperature
    assert t is not None
    sources = {n.source for n in f.numbers}
    for k in ("minimum", "mean", "maximum", "samples"):
        assert f"header.logged_temperature.{k}" in sources
    assert f"({t.samples} " in str(logged)


@pytest.mark.parametrize("lang", ["en", "ru"])
def test_traceability_names_the_certificate_dates(lang) -> None:
    r = load_results(EXAMPLES / "bib" / "results.xml")
    assert r.header.created_from.startswith("undated")  # the shipped examples are undated
    text = str(provenance_rows(r, Formatter(), _w(lang), "0" * 64))
    assert "SOURCE_DATE_EPOCH" not in text
    assert str(_w(lang)("dated-by-certificate")) in text and str(markup("2025-02-03")) in text


@pytest.mark.parametrize("example", ["bib", "bdus-d"])
def test_plan_total_counts_the_settle_time(example) -> None:
    r = load_results(EXAMPLES / example / "results.xml")
    sf = load_service_file(str(EXAMPLES / example / "service.xml"))
    f = Formatter()
    table = plan_table(r, f, _w("en"))
    source = "sum(header.plan[*].duration) + sum(header.plan[*].settle_time)"
    assert math.isclose(resolve(r, source), total_time(sf), rel_tol=1e-12)
    printed = [e for e in f.numbers if e.source == source]
    assert printed and str(table.rows).count(printed[0].text) >= 1
    if sf.plan.settle_time > 0:
        assert total_time(sf) > sum(p.duration for p in sf.plan.positions)
    assert re.search(r"\d", printed[0].text)
