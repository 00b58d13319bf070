"""The imu_tk Xsens hand-held recording (BSD; ../shared/realdata/imu_tk_xsens_handheld)
as a strapcal run: a hand-held service file of its 38 static positions (each
entered as the axis face its README names closest, with a placement error of
10°: twelve positions are tilted 17–45° by hand) and a turn between each two, and
the two ASCII files (t x y z, accelerometer and gyro) as one in-memory log
segmented by strapcal's own detector; the unsigned ADC counts read less 32768
(the columns' offset). Nominal scales are imu_tk's example seeds
(gyro 1/6258 rad/s per count) and 1 g per 3666 counts (the accelerometer's
+z rest); no Earth rate (the site's latitude is not published)."""

from __future__ import annotations

import re
from collections.abc import Iterator
from functools import cache
from pathlib import Path

import numpy as np
from strapcal.readers import ServiceRawData
from strapcal.readers.continuous import Settings, detect, match
from strapcal.readers.samples import PositionSamples, Quality, SampleChunk
from strapcal.service import ServiceFile
from strapcal.service.loader import load_service_file

XSENS = Path(__file__).resolve().parents[2] / "shared" / "realdata" / "imu_tk_xsens_handheld"
G = 9.81744  # imu_tk's example gravity
ROW = re.compile(r"^\| S(\d+) \| static \| (\d+)-(\d+) \|.*\*\*(?:tilted \(closest )?([+-][xyz])")


def available() -> bool:
    """Whether the recording is present (tests may read ../shared/)."""
    return (XSENS / "xsens_acc.mat").is_file() and (XSENS / "xsens_gyro.mat").is_file()


def readme_statics() -> list[tuple[int, int, str]]:
    """The README's static sections: (first row, end row, closest face)."""
    out = []
    for line in (XSENS / "README.md").read_text(encoding="utf-8").splitlines():
        m = ROW.match(line)
        if m:
            out.append((int(m.group(2)), int(m.group(3)), m.group(4)))
    return out


def _service_text(faces: list[str], dwells: dict[str, float] | None = None) -> str:
    chans = []
    for kind, p, scale, unit, noise in (
        ("accelerometer", "A", f"{G / 3666:.9g}", "m/s^2", "m/s^2/sqrt(Hz)"),
        ("gyro", "G", f"{1 / 6258:.9g}", "rad/s", "rad/s/sqrt(Hz)"),
    ):
        for ax, (a_x, a_z) in zip("XYZ", ((0, 0), (180, 90), (90, 90))):
            chans.append(
                f'<channel id="{p}{ax}" kind="{kind}"><alpha-x unit="deg">{a_x}</alpha-x>'
                f'<alpha-z unit="deg">{a_z}</alpha-z><scale unit="{unit}">{scale}</scale>'
                f'<noise-density unit="{noise}">0.001</noise-density></channel>'
            )
    cols = "".join(
        f'<column name="{c.lower()}" type="float64" role="reading" channel="{c}" offset="-32768"/>'
        for c in ("AX", "AY", "AZ", "GX", "GY", "GZ")
    )
    plan = []
    for k, face in enumerate(faces, 1):
        plan.append(
            f'<position kind="static" name="S{k}" direction="{face}">'
            f'<dwell unit="s">{(dwells or {}).get(f"S{k}", 1.0):g}</dwell></position>'
        )
        if k < len(faces):
            plan.append(
                f'<position kind="turn" name="T{k}"><dwell unit="s">'
                f"{(dwells or {}).get(f'T{k}', 1.0):g}</dwell></position>"
            )
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<service-file xmlns="urn:strapcal:service:1" format="1">
  <device id="xsens" type="MEMS IMU" model="Xsens (imu_tk test data)" serial="imu_tk">
    {"".join(chans)}
  </device>
  <interface>
    <sample-rate unit="Hz">100</sample-rate>
    <layout><file-per-position pattern="pos{{index:03d}}.txt"/></layout>
    <text>{cols}</text>
  </interface>
  <stand name="hand">
    <g unit="m/s^2">{G}</g>
    <earth-rate unit="rad/s">0</earth-rate>
    <kinematics gravity-convention="specific-force">
      <rotation axis="x" angle="O"/><rotation axis="y" angle="M"/><rotation axis="x" angle="I"/>
    </kinematics>
  </stand>
  <plan kind="hand-held">
    <placement-error unit="deg">10</placement-error>
    {"".join(plan)}
  </plan>
  <model><averaging-time unit="s">1</averaging-time></model>
</service-file>
"""


@cache
def service() -> ServiceFile:
    """The Xsens session's hand-held service file (module doc)."""
    import tempfile

    path = Path(tempfile.mkdtemp(prefix="strapcal-xsens-")) / "service.xml"
    path.write_text(_service_text([face for _, _, face in readme_statics()]), encoding="utf-8")
    return load_service_file(str(path))


def twin_service() -> ServiceFile:
    """The same plan with each position's dwell its section's length (for the
    simulated twin of the session, `benchmarks/handheld.py`)."""
    import tempfile

    dwells = {name: count / 100.0 for name, _, count in sections()}
    path = Path(tempfile.mkdtemp(prefix="strapcal-xsens-twin-")) / "service.xml"
    faces = [face for _, _, face in readme_statics()]
    path.write_text(_service_text(faces, dwells), encoding="utf-8")
    return load_service_file(str(path))


@cache
def log() -> tuple[np.ndarray, np.ndarray]:
    """(time s, readings (n, 6) counts less 32768, the columns' offset: the ADC's zero
    is mid-range): accelerometer then gyro columns."""
    acc = np.loadtxt(XSENS / "xsens_acc.mat")
    gyro = np.loadtxt(XSENS / "xsens_gyro.mat")
    return acc[:, 0], np.hstack([acc[:, 1:], gyro[:, 1:]]) - 32768.0


def sections() -> list[tuple[str, int, int]]:
    """(position, first, count) as strapcal's segmenter finds them in the log."""
    sf = service()
    _, N = log()
    # faces up to 45° off their closest axis: the tilt check at 5 placement σ
    settings = Settings(max_tilt=5 * sf.plan.placement_error)
    found = match(sf, N, detect(sf, N, settings), settings)
    return [(s.position, s.first, s.count) for s in found if s.position]


def raw() -> ServiceRawData:
    """The segmented log as a run's raw data (timestamps from the files)."""
    t, N = log()
    positions = []
    for name, first, count in sections():
        rows = slice(first, first + count)

        def chunks(rows: slice = rows) -> Iterator[SampleChunk]:
            yield SampleChunk(readings=N[rows], time=t[rows] - t[rows.start])

        q = Quality(name, source="xsens_acc.mat + xsens_gyro.mat", frames=count,
                    samples_kept=count)  # fmt: skip
        positions.append(PositionSamples(name, q, chunks))
    return ServiceRawData(directory=str(XSENS), file_sha256={}, positions=positions)
