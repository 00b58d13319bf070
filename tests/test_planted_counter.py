"""A binary position written in reverse (benchmarks/planted_faults.py): every frame's
counter steps back by one, which the reader counts as a gap of nearly the counter's
whole range. The refusal says so, instead of only a sample count in the millions."""

from __future__ import annotations

from pathlib import Path

import pytest
from conftest import EXAMPLES
from planted_edit import RunFiles
from strapcal.errors import StrapcalError
from strapcal.readers import read_data
from strapcal.service.loader import load_service_file


def test_a_reversed_binary_position_is_refused_as_frames_out_of_order(tmp_path: Path) -> None:
    sf = load_service_file(str(EXAMPLES / "bdus-v" / "service.xml"))
    run = RunFiles.read(sf, EXAMPLES / "bdus-v" / "data")
    run.set_records("D001", run.records("D001")[::-1])
    run.write(tmp_path)
    raw = read_data(sf, tmp_path)
    with pytest.raises(StrapcalError) as err:
        for samples in raw.positions:
            samples.load()
            raw.check(samples.quality)
    text = str(err.value)
    assert err.value.file == "pos025.bin" and "position D001: incomplete" in text
    assert "899 jumps, first at byte 25" in text and "a counter that runs backwards?" in text
