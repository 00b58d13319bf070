"""Continuous logs segmented automatically (issue 12, item 5): a real hand-held
MPU-6050 session against its published section table, simulated logs with random
transition times to the sample, and `strapcal segment` writing the fragment."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest
from lxml import etree
from strapcal.cli.app import main
from strapcal.errors import StrapcalError
from strapcal.readers.continuous import detect, match, read_log
from strapcal.service.loader import load_service_file

DATA = Path(__file__).parent / "data" / "mpu6050"
LOG = DATA / "example_data_calibration.csv"
# Static spells of the README's section table (0-based data rows, end excluded).
TABLE = [
    (0, 3753),
    (4186, 4416),
    (4754, 5079),
    (5465, 5820),
    (6059, 6508),
    (6892, 7186),
    (7465, 7898),
    (8163, 8588),
    (8985, 9300),
    (9521, 10245),
]


def test_real_session_matches_the_section_table() -> None:
    service = load_service_file(str(DATA / "service.xml"))
    N = read_log(service, LOG)
    assert N.shape == (10245, 6)
    found = match(service, N, detect(service, N))
    statics = [s for s in found if s.kind == "static"]
    assert [s.position for s in statics] == [f"S{k}" for k in range(1, 11)]
    for s, (first, end) in zip(statics, TABLE):
        assert abs(s.first - first) <= 50 and abs(s.first + s.count - end) <= 50, (s, first, end)
    flips = {s.position: s for s in found if s.kind == "motion" and s.position}
    assert sorted(flips) == ["F1", "F2", "F3"]
    # F1 is the motion S1 → S2 of the table (rows 3753..4186).
    assert abs(flips["F1"].first - 3753) <= 50 and abs(flips["F1"].count - 433) <= 100


def test_a_wrong_face_is_refused(tmp_path: Path) -> None:
    text = (DATA / "service.xml").read_text(encoding="utf-8")
    bad = tmp_path / "service.xml"
    bad.write_text(text.replace('name="S2" direction="-z"', 'name="S2" direction="+x"'), "utf-8")
    service = load_service_file(str(bad))
    N = read_log(service, LOG)
    with pytest.raises(StrapcalError, match="position S2: the static section at samples 41"):
        match(service, N, detect(service, N))


def test_simulated_log_is_cut_to_the_sample() -> None:
    """Statics of random length (1.5–6 s) and turns about the vertical at 20–90 °/s
    (a rate table's step) of random length: every boundary found exactly."""
    service = load_service_file(str(DATA / "service.xml"))
    rng = np.random.default_rng(12)
    fs = service.interface.sample_rate
    scale = np.array([ch.scale for ch in service.device.channels])
    rows, truth, k = [], [], 0
    for seg in range(15):
        static = seg % 2 == 0
        n = int(rng.uniform(1.5, 6.0) * fs) if static else int(rng.uniform(0.5, 3.0) * fs)
        w = np.zeros((n, 3))
        if not static:
            w[:, 2] = math.radians(rng.uniform(20, 90)) * rng.choice([-1, 1])
        a = np.tile([0.0, 0.0, 9.80665], (n, 1))
        phys = np.hstack([a, w]) + rng.normal(size=(n, 6)) * np.array([0.02] * 3 + [1e-3] * 3)
        rows.append(np.rint(phys / scale))
        if static:
            truth.append((k, n))
        k += n
    N = np.vstack(rows)
    found = [(s.first, s.count) for s in detect(service, N) if s.kind == "static"]
    assert found == truth


def test_segment_command_writes_the_fragment(tmp_path: Path, capsys) -> None:
    out = tmp_path / "sections.xml"
    rc = main(["segment", str(DATA / "service.xml"), "--data", str(LOG), "--out", str(out)])
    assert rc == 0
    printed = capsys.readouterr().out
    assert out.read_text(encoding="utf-8") == printed
    frag = etree.fromstring(printed.split("\n<!--")[0].encode())
    ranges = [
        (r.get("position"), int(r.get("first")), int(r.get("count")))
        for r in frag
        if r.tag == "range"
    ]
    assert [r[0] for r in ranges][:3] == ["S1", "F1", "S2"] and len(ranges) == 13
    # The fragment is a layout the service file accepts as it stands.
    text = (DATA / "service.xml").read_text(encoding="utf-8")
    layout = '<layout><file-per-position pattern="pos{index:03d}.csv"/></layout>'
    body = "\n".join(line for line in printed.split("\n<!--")[0].splitlines())
    dwell = {name: count / 100 for name, _, count in ranges}
    for name in ("F1", "F2", "F3"):
        start = text.index(f'name="{name}"')
        stop = text.index("</position>", start)
        seg = text[start:stop]
        old = seg[seg.index("<dwell") : seg.index("</dwell>") + len("</dwell>")]
        text = (
            text[:start]
            + seg.replace(old, f'<dwell unit="s">{dwell[name]:g}</dwell>')
            + text[stop:]
        )
    kept = tmp_path / "kept.xml"
    kept.write_text(text.replace(layout, f"<layout>{body}</layout>"), encoding="utf-8")
    service = load_service_file(str(kept))
    assert service.interface.layout.ranges[0] == ("S1", ranges[0][1], ranges[0][2])
    assert dataclasses.is_dataclass(service)
