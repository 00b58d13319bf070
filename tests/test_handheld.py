"""Hand-held plans (issue 12, item 1): static faces of unknown heading and turns of
unknown angle (Tedaldi, Pretto, Menegatti, ICRA 2014). The simulated twin of the
MPU-6050 session (same plan; rates swinging ±50 % within each turn, placements off
their faces by 1–2° at random headings) recovers its truth without noise, and with
noise the printed σ matches the spread of a few runs (benchmarks/handheld.py runs
the full Monte Carlo); plans the method cannot calibrate are refused."""

from __future__ import annotations

import dataclasses
from functools import cache
from pathlib import Path

import numpy as np
import pytest
from conftest import EXAMPLES
from strapcal.analysis.handheld import handheld_results
from strapcal.errors import StrapcalError
from strapcal.service import ServiceFile
from strapcal.service.loader import load_service_file
from strapcal.simulate.handheld import HandheldTruth, truth_parameters, twin_raw

SERVICE = EXAMPLES / "mpu6050-handheld" / "service.xml"
# An MPU-6050-like truth in the accelerometer triad's frame (A lower triangular:
# AX along body x, AY in the x-y plane), noise as the real session's statics show.
TRUTH = HandheldTruth(
    c=np.array([728.0, -356.0, -1833.0]),
    A=np.array([[1666.7, 0.0, 0.0], [3.0, 1677.0, 0.0], [-2.0, 4.0, 1705.0]]),
    k=np.array([-427.0, 148.0, -81.0]),
    G=np.array([[7400.0, -40.0, -35.0], [30.0, 7530.0, 28.0], [-24.0, 20.0, 7460.0]]),
    sigma=np.array([58.0, 56.0, 86.0, 24.0, 28.0, 15.0]),
)
RUNS = 10


@cache
def _service() -> ServiceFile:
    # The twin leaves the turns unsaturated: the real session's saturation limit is moot.
    return load_service_file(str(SERVICE))


def _run(truth: HandheldTruth, seed: int) -> dict[tuple[str, str], tuple[float, float]]:
    results, _ = handheld_results(_service(), twin_raw(_service(), truth, seed), None, [])
    return {
        (f.channel, p.name): (p.value, p.sigma)
        for f in results.fits
        for p in f.parameters
        if p.name in ("mu", "beta", "delta_1", "delta_2")
    }


def test_noise_free_twin_recovers_the_truth() -> None:
    """Noise 1e-9 of the real one: every parameter to 1e-9 (relative for β and μ)."""
    tiny = dataclasses.replace(TRUTH, sigma=TRUTH.sigma * 1e-9)
    want = truth_parameters(_service(), TRUTH)
    got = _run(tiny, 3)
    for key, (value, _) in got.items():
        scale = abs(want[key]) if key[1] in ("mu", "beta") else 1.0
        assert abs(value - want[key]) <= 1e-9 * scale + 1e-15, (key, value, want[key])


def test_printed_sigma_matches_the_spread_of_twin_runs() -> None:
    """RUNS noisy twins (new placements, headings and noise each): the pooled RMS of
    z = (estimate − truth)/σ over every free parameter within 0.85–1.15, and each
    parameter's RMS z within 0.45–1.7 (what 10 runs can resolve). z, not spread over
    mean σ: the printed σ follows each run's own placements (the x-y coupling of the
    accelerometers rests on a few tilted faces), so σ itself varies between runs."""
    want = truth_parameters(_service(), TRUTH)
    errors: dict[tuple[str, str], list[tuple[float, float]]] = {}
    for seed in range(RUNS):
        for key, (value, sigma) in _run(TRUTH, 100 + seed).items():
            if sigma > 1e-12:  # the triad's own frame: AX's δ1, δ2 and AY's δ2 are 0
                errors.setdefault(key, []).append((value - want[key], sigma))
    assert len(errors) == 21
    z = np.concatenate([[e / s for e, s in v] for v in errors.values()])
    assert 0.85 <= float(np.sqrt(np.mean(z**2))) <= 1.15
    for key, v in errors.items():
        e = np.array(v)
        ratio = float(np.sqrt(np.mean((e[:, 0] / e[:, 1]) ** 2)))
        assert 0.45 <= ratio <= 1.7, (key, ratio)


def _edited(tmp_path: Path, old: str, new: str) -> str:
    text = SERVICE.read_text(encoding="utf-8")
    assert old in text
    path = tmp_path / "service.xml"
    path.write_text(text.replace(old, new, 1), encoding="utf-8")
    return str(path)


def test_a_turn_needs_a_hand_held_plan(tmp_path: Path) -> None:
    path = _edited(tmp_path, '<plan kind="hand-held">', "<plan>")
    with pytest.raises(StrapcalError, match='a turn position needs <plan kind="hand-held">'):
        load_service_file(path)


def test_a_hand_held_plan_starts_at_rest(tmp_path: Path) -> None:
    path = _edited(tmp_path, '<position kind="static" name="S1" direction="+z">',
                   '<position kind="turn" name="S1">')  # fmt: skip
    with pytest.raises(StrapcalError, match="starts at rest"):
        load_service_file(path)


def test_two_turns_in_a_row_are_refused(tmp_path: Path) -> None:
    path = _edited(tmp_path, '<position kind="static" name="S2" direction="-z">',
                   '<position kind="turn" name="S2">')  # fmt: skip
    with pytest.raises(StrapcalError, match="turn T1 must lie between two static positions"):
        load_service_file(path)


def test_a_wrong_face_is_refused() -> None:
    """S3 entered as +x up instead of −x: the fitted up direction is ~180° off."""
    text = SERVICE.read_text(encoding="utf-8")
    import tempfile

    path = Path(tempfile.mkdtemp(prefix="strapcal-hh-")) / "service.xml"
    path.write_text(text.replace('name="S3" direction="-x"', 'name="S3" direction="+x"'), "utf-8")
    service = load_service_file(str(path))
    with pytest.raises(StrapcalError, match="position S3: the calibrated up direction is 1"):
        handheld_results(service, twin_raw(_service(), TRUTH, 1), None, [])


def test_stand_analyses_refuse_a_hand_held_plan(capsys) -> None:
    from strapcal.cli.app import main

    assert main(["budget", str(SERVICE)]) == 1
    assert "a hand-held plan has none" in capsys.readouterr().err
