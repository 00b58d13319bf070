"""A bias-instability note quotes the datasheet figure in the unit the service file
writes it in (deg/h, ug …), not only in reading units: read back, every channel's
figure is the text of its <bias-instability> element."""

from __future__ import annotations

from conftest import EXAMPLES
from lxml import etree
from strapcal.service.loader import load_service_file


def test_bias_instability_reads_back_in_its_written_unit() -> None:
    checked = 0
    for name in ("bib", "bdus-v", "bdus-d"):
        path = EXAMPLES / name / "service.xml"
        service = load_service_file(str(path))
        written = {
            e.getparent().get("id"): e
            for e in etree.parse(str(path)).iter("{*}bias-instability", "bias-instability")
        }
        for ch in service.device.channels:
            if ch.id not in written:
                assert ch.in_datasheet_unit(1.0) == ""
                continue
            elem = written[ch.id]
            readings = ch.bias_instability / abs(ch.scale)
            assert ch.in_datasheet_unit(readings) == f"{float(elem.text):.3g} {elem.get('unit')}"
            checked += 1
    assert checked >= 9
