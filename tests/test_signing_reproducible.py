"""Signed bytes are reproducible when the clock is pinned: pyHanko's random /ID and
resource names come from the signed input, and the revision's /ModDate is the
signing time. The reproducible signature still verifies."""

from __future__ import annotations

import datetime as dt
import re
from pathlib import Path

import pytest
from strapcal.render.signing import make_demo_identity, sign_pdf, verify_pdf
from strapcal.render.signing.clock import TEST_CLOCK_ENV
from strapcal.render.typst.compile import compile_pdf

T0 = dt.datetime(2025, 3, 4, 9, 30, tzinfo=dt.UTC)
SOURCE = (
    '#import "lib.typ": *\n#show: protocol.with(title: [P], device-type: [B], serial: [1])\nText.\n'
)


@pytest.fixture(scope="module")
def ids(tmp_path_factory) -> dict[str, Path]:
    d = tmp_path_factory.mktemp("repro")
    pdf = d / "p.pdf"
    pdf.write_bytes(compile_pdf(SOURCE, date=T0))
    p12, ca = make_demo_identity(d / "ids", "Eng", passphrase=b"pw")
    return {"dir": d, "pdf": pdf, "p12": p12, "ca": ca}


def _sign(ids, name: str, when: dt.datetime, monkeypatch) -> bytes:
    monkeypatch.setenv(TEST_CLOCK_ENV, when.isoformat())
    out = ids["dir"] / name
    sign_pdf(ids["pdf"], out, ids["p12"], b"pw", "engineer", "Calibration", "Lab", "Engineer")
    return out.read_bytes()


def test_same_inputs_and_time_same_bytes(ids, monkeypatch) -> None:
    a = _sign(ids, "a.pdf", T0, monkeypatch)
    b = _sign(ids, "b.pdf", T0, monkeypatch)
    assert a == b
    later = _sign(ids, "c.pdf", T0 + dt.timedelta(seconds=1), monkeypatch)
    assert later != a
    # the update's modification date is the signing time, not the local clock
    assert b"/ModDate (D\\07220250304093000Z)" in a
    pattern = rb"/ID \[ ?<([0-9a-f]+)> <([0-9a-f]+)> ?\]"
    ids_a, ids_l = re.findall(pattern, a, re.I), re.findall(pattern, later, re.I)
    assert ids_a and ids_l
    assert ids_a[-1][0] == ids_l[-1][0]  # the document's permanent ID is kept
    assert ids_a[-1][1] != ids_l[-1][1]  # a new revision has a new second part
    (report,) = verify_pdf(ids["dir"] / "a.pdf", ids["ca"])
    assert report.ok, report.reason
