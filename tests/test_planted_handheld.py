"""Hand-held data with two accelerometer columns swapped and no header to say so
(benchmarks/planted_faults.py): the face check refuses it, naming the position's data
(file and records) rather than only the service file."""

from __future__ import annotations

from pathlib import Path

import pytest
from conftest import EXAMPLES
from planted_edit import RunFiles
from strapcal.errors import StrapcalError
from strapcal.fit.handheld.run import fit_handheld
from strapcal.readers import read_data
from strapcal.service.loader import load_service_file


@pytest.mark.parametrize(("a", "b"), [("AX", "AY"), ("AY", "AZ")])
def test_swapped_accelerometer_columns_are_refused_naming_the_data(
    tmp_path: Path, a: str, b: str
) -> None:
    ex = EXAMPLES / "mpu6050-handheld"
    sf = load_service_file(str(ex / "service.xml"))
    run = RunFiles.read(sf, ex / "data")
    i, j = run.column(a), run.column(b)
    for p in run.where:
        recs = run.records(p)
        run.set_records(p, [run.put(r, {i: run.get(r, j), j: run.get(r, i)}) for r in recs])
    run.write(tmp_path / "data")
    with pytest.raises(StrapcalError) as err:
        fit_handheld(sf, read_data(sf, tmp_path / "data"))
    assert err.value.file.startswith("example_data_calibration.csv records ")
    text = str(err.value)
    assert "the calibrated up direction is" in text and "service.xml line " in text
    assert "swapped, sign-flipped or mislabelled data?" in text


def test_a_reversed_turn_is_refused_naming_the_turn_and_its_records(tmp_path: Path) -> None:
    """T2's rows in reverse order: the gyro fit cannot converge, and the message
    names T2 (the turn that misses its faces most at the nominal gains), not only
    the service file."""
    ex = EXAMPLES / "mpu6050-handheld"
    sf = load_service_file(str(ex / "service.xml"))
    run = RunFiles.read(sf, ex / "data")
    run.set_records("T2", run.records("T2")[::-1])
    run.write(tmp_path / "data")
    with pytest.raises(StrapcalError) as err:
        fit_handheld(sf, read_data(sf, tmp_path / "data"))
    assert err.value.file == "example_data_calibration.csv records 4406..4773"
    assert str(err.value).startswith(
        "example_data_calibration.csv records 4406..4773: position T2: gyro triad: "
    )
    assert "turn T2 misses the face after it by" in str(err.value)


def test_accelerometer_and_gyro_columns_exchanged_name_the_worst_face(tmp_path: Path) -> None:
    """AX ↔ GX: no triad fits the faces; the message names the face whose nominal
    specific force is furthest from g (S4, the +x face, where AX carries gravity)."""
    ex = EXAMPLES / "mpu6050-handheld"
    sf = load_service_file(str(ex / "service.xml"))
    run = RunFiles.read(sf, ex / "data")
    i, j = run.column("AX"), run.column("GX")
    for p in run.where:
        recs = run.records(p)
        run.set_records(p, [run.put(r, {i: run.get(r, j), j: run.get(r, i)}) for r in recs])
    run.write(tmp_path / "data")
    with pytest.raises(StrapcalError) as err:
        fit_handheld(sf, read_data(sf, tmp_path / "data"))
    assert err.value.file == "example_data_calibration.csv records 5473..5819"
    text = str(err.value)
    assert "position S4: accelerometer triad: the static-face fit did not converge" in text
    assert "face S4 reads a specific force of 0.7697 m/s^2 where every face needs 9.80665" in text


def test_a_channel_constant_in_every_static_names_the_data(tmp_path: Path) -> None:
    ex = EXAMPLES / "mpu6050-handheld"
    sf = load_service_file(str(ex / "service.xml"))
    run = RunFiles.read(sf, ex / "data")
    i = run.column("GX")
    for p in run.where:
        run.set_records(p, [run.put(r, {i: -447}) for r in run.records(p)])
    run.write(tmp_path / "data")
    with pytest.raises(StrapcalError) as err:
        fit_handheld(sf, read_data(sf, tmp_path / "data"))
    assert err.value.file == "example_data_calibration.csv records 0..3760"
    assert str(err.value).endswith(
        "position S1: channel GX: no noise in the static positions (constant readings): "
        "a stuck or disconnected channel?"
    )
