"""The simulated twin of the imu_tk Xsens hand-held session as an example on disk
(service file, one text file per position, the clean run's results), for
`planted_faults.py` and the hand-held false-refusal count.

The twin (`strapcal.simulate.handheld.twin_raw`) follows the recording's plan: its
38 faces with each section's real length and 37 turns, the truth the recording's own
calibration found, its white noise; one seed. It needs ../shared/realdata.
"""

from __future__ import annotations

import sys
from pathlib import Path

from strapcal.readers import ServiceRawData
from strapcal.readers.writers import write_raw
from strapcal.service import ServiceFile
from strapcal.service.loader import load_service_file

ROOT = Path(__file__).resolve().parents[1]


def write_run(sf: ServiceFile, raw: ServiceRawData, folder: Path) -> None:
    """Write in-memory raw data as the service's raw files (field = (reading −
    offset) / scale, the column's declared scale and offset)."""
    fields = [f for f in sf.interface.text.columns if f.role == "reading"]
    index = {c.id: k for k, c in enumerate(sf.device.channels)}
    values = {}
    for pos in raw.positions:
        N = pos.load().readings
        values[pos.position] = {
            f.name: (N[:, index[f.channel]] - f.offset) / f.scale for f in fields
        }
    write_raw(sf.interface, sf.plan, folder, values)


def twin_example(folder: Path, seed: int = 1000):
    """The xsens twin in `folder` (written once): an `Example` of planted_faults."""
    from planted_faults import Example, run_cli_clean

    ex = Example("xsens-twin", folder / "service.xml", folder / "data", folder / "results.xml")
    if ex.results.is_file():
        return ex
    sys.path.insert(0, str(ROOT / "tests"))
    import xsens_session
    from handheld import _truth

    dwells = {name: count / 100.0 for name, _, count in xsens_session.sections()}
    faces = [face for _, _, face in xsens_session.readme_statics()]
    folder.mkdir(parents=True, exist_ok=True)
    ex.service.write_text(xsens_session._service_text(faces, dwells), encoding="utf-8")
    sf = load_service_file(str(ex.service))
    twin, truth = _truth("xsens")
    from strapcal.simulate.handheld import twin_raw

    write_run(sf, twin_raw(sf, truth, seed), ex.data)
    run_cli_clean(ex)
    return ex
