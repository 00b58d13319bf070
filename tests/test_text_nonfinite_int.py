"""A text log's NaN / Inf token in an integer column (`readers.text._token`: a device's
missing value) is counted as a non-finite sample and left out, not passed on as −inf:
`benchmarks/fuzz.py --target data --seed 41` put "-inf" into the MPU-6050 log and
`calibrate` stopped with an internal error in the hand-held accelerometer fit."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
from conftest import EXAMPLES
from strapcal.readers import read_data
from strapcal.service.loader import load_service_file

FILE = "example_data_calibration.csv"


def test_an_inf_token_in_an_int16_column_is_counted_and_left_out(tmp_path: Path) -> None:
    src = EXAMPLES / "mpu6050-handheld"
    shutil.copytree(src / "data", tmp_path / "data")
    lines = (tmp_path / "data" / FILE).read_text(encoding="utf-8").splitlines(keepends=True)
    k = next(i for i in range(len(lines) // 2, len(lines)) if lines[i].count(",") == 5)
    fields = lines[k].split(",")
    fields[1] = "-inf"
    lines[k] = ",".join(fields)
    (tmp_path / "data" / FILE).write_text("".join(lines), encoding="utf-8")
    sf = load_service_file(str(src / "service.xml"))
    clean = read_data(sf, src / "data")
    raw = read_data(sf, tmp_path / "data")
    n_clean = sum(len(c) for p in clean.positions for c in p.chunks())
    n = sum(len(c) for p in raw.positions for c in p.chunks())
    assert n == n_clean - 1  # the sample left out
    assert sum(p.quality.nonfinite for p in raw.positions) == 1
    assert all(np.isfinite(c.readings).all() for p in raw.positions for c in p.chunks())
